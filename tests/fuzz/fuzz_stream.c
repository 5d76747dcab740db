/* fuzz_stream: the stream reader (lib/stream.c, lib/text.c) on any bytes.
 *
 * Properties: no crash, no leak, no undefined behaviour (ASan, LSan,
 * UBSan); a failure is DL_EDATA, DL_EIO or DL_ENOMEM with a non-empty
 * message of printable ASCII only (every echoed byte escaped); every record
 * has the header's column count, finite fields; dl_table_read agrees with
 * the record-by-record reader on the record count and the outcome.
 */
#include "fuzz.h"

#include <math.h>
#include <string.h>

#include "stream.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_memfile(data, size);
	double row[DL_MAX_COLS], v;
	dl_err e = {0}, te = {0};
	dl_table t;
	long nrec = 0;
	int st = 0, tst, blank;
	dl_reader *r = dl_reader_open(path, &e);

	if (!r) {
		fuzz_check_msg(&e, DL_EDATA, DL_EIO, DL_EDATA);
	} else {
		int nc = dl_reader_ncols(r);
		if (nc < 0 || nc > DL_MAX_COLS)
			fuzz_fail("column count", NULL);
		for (int i = 0; i < nc; i++)
			if (!dl_reader_col(r, i) || !dl_reader_unit(r, i))
				fuzz_fail("column name", NULL);
		for (int i = 0; i < dl_reader_nmeta(r); i++) {
			const char *k, *val;
			dl_reader_meta_at(r, i, &k, &val);
			if (dl_reader_meta(r, k) != val)
				fuzz_fail("meta lookup", k);
			if (dl_reader_meta_double(r, k, &v, &e) == DL_OK && !isfinite(v))
				fuzz_fail("meta value not finite", k);
		}
		dl_reader_find_col(r, "t", &e);
		while ((st = dl_reader_next(r, row, &blank, &e)) == 1) {
			for (int i = 0; i < nc; i++)
				if (!isfinite(row[i]))
					fuzz_fail("record field not finite", NULL);
			if (blank < 0)
				fuzz_fail("blank count", NULL);
			nrec++;
		}
		if (st < 0)
			fuzz_check_msg(&e, DL_EDATA, DL_EIO, DL_EDATA);
		dl_reader_free(r);
	}
	tst = dl_table_read(path, &t, &te);
	if ((tst == DL_OK) != (r && st == 0))
		fuzz_fail("dl_table_read and dl_reader disagree on the outcome", te.msg);
	if (tst == DL_OK) {
		if (t.nrows != nrec)
			fuzz_fail("dl_table_read and dl_reader disagree on the records", NULL);
		dl_table_free(&t);
	}
	return 0;
}
