/* test_series.c: the spectrogram helpers of lib/stream.c.
 *
 *  - dl_reader_series: a uniform grid gives its step (to rounding of the
 *    printed times) and every sample exactly; a jitter inside the tolerance
 *    passes, one outside it, a dropped sample, a time that does not
 *    increase, a subnormal step and a single record are refused naming the
 *    line; with no tolerance the times are only read.
 *  - dl_reader_pick_col: by name, the only candidate, several (listed),
 *    none.
 *  - dl_blocks and dl_reader_block: blocks written as text read back
 *    exactly (17 digits round-trip), split on blank lines and on a change
 *    of t; the binary records hold (t, y, v...); y must increase.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "stream.h"
#include "tap.h"

static char text[1 << 16];

/* Write text to a new file under /tmp; its path in path (32 bytes). */
static void put(char *path)
{
	int fd;
	strcpy(path, "/tmp/test_series_XXXXXX");
	if ((fd = mkstemp(path)) < 0 || write(fd, text, strlen(text)) != (ssize_t)strlen(text)) {
		diag("cannot write %s", path);
		exit(1);
	}
	close(fd);
}

/* A stream "t x" of n records, t_i = t0 + i dt, plus jit dt on the odd i,
 * without the sample at index drop (-1: none), x_i = i / 7.  (The grid is
 * anchored on t_0 with the mean step so far: an offset e on t_1 puts t_2
 * 2e off, so a jitter passes up to about half the tolerance.) */
static void grid(int n, double t0, double dt, double jit, int drop)
{
	size_t len = (size_t)snprintf(text, sizeof text, "# columns: t[s] x[m]\n");
	for (int i = 0, k = 0; k < n; i++) {
		if (i == drop)
			continue;
		len += (size_t)snprintf(text + len, sizeof text - len, "%.17g %.17g\n",
		                        t0 + i * dt + (i % 2 ? jit * dt : 0), k++ / 7.0);
	}
}

/* dl_reader_series on the current text. */
static int series(double tol, int it, dl_series *s, dl_err *e)
{
	char path[32];
	dl_reader *r;
	int code;
	put(path);
	if (!(r = dl_reader_open(path, e)))
		return remove(path), e->code;
	code = dl_reader_series(r, 1, it, tol, "try this", s, e);
	dl_reader_free(r);
	remove(path);
	return code;
}

static void test_series(void)
{
	dl_series s;
	dl_err e = {0};
	int exact = 1;

	grid(1000, 2.5, 1e-3, 0, -1);
	ok(series(1e-4, 0, &s, &e) == DL_OK && s.n == 1000 && s.t0 == 2.5, "uniform grid read: 1000 samples, t0 2.5");
	ok(fabs(s.dt / 1e-3 - 1) < 1e-12, "... its step 1e-3 s (%.17g)", s.dt);
	for (long i = 0; i < s.n; i++)
		exact &= s.x[i] == i / 7.0;
	ok(exact, "... every sample exactly");
	dl_series_free(&s);
	grid(1000, 0, 1e-3, 0.25e-4, -1);
	ok(series(1e-4, 0, &s, &e) == DL_OK, "a jitter of a quarter of the tolerance passes: %s", e.msg);
	dl_series_free(&s);
	grid(1000, 0, 1e-3, 2e-4, -1);
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, ":4: time 0.002 is off the uniform grid")
	   && strstr(e.msg, "): try this"), "twice the tolerance refused at line 4 (the 3rd record): %s", e.msg);
	grid(1000, 0, 1e-3, 0, 500);
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, ":502: time 0.501 is off the uniform grid (expected 0.5"),
	   "a dropped sample refused on its line: %s", e.msg);
	snprintf(text, sizeof text, "# columns: t x\n1 0\n0.5 0\n");
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, ":3: time 0.5 does not increase (previous 1)"), "%s",
	   e.msg);
	snprintf(text, sizeof text, "# columns: t x\n0 0\n5e-324 0\n");
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, ":3: time step 4.94e-324 s is below the smallest normal"),
	   "a subnormal step refused: %s", e.msg);
	snprintf(text, sizeof text, "# columns: t x\n0 0\n");
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, "1 record: a time grid needs two: try this"), "%s", e.msg);
	grid(10, 3, 1, 0.3, 4);
	ok(series(0, 0, &s, &e) == DL_OK && s.n == 10 && s.t0 == 3 && s.dt == 0, "no tolerance: times not checked");
	dl_series_free(&s);
	ok(series(1e-4, -1, &s, &e) == DL_OK && s.n == 10 && s.t0 == 0, "no time column: t0 0, nothing checked");
	dl_series_free(&s);
	snprintf(text, sizeof text, "# columns: t x\n");
	ok(series(1e-4, 0, &s, &e) == DL_EDATA && strstr(e.msg, "0 records"), "no record: %s", e.msg);
}

static void test_pick(void)
{
	char path[32];
	dl_reader *r;
	dl_err e = {0};

	snprintf(text, sizeof text, "# columns: t[s] a b c\n0 1 2 3\n");
	put(path);
	r = dl_reader_open(path, &e);
	ok(dl_reader_pick_col(r, "b", 0, "one", &e) == 2, "by name");
	ok(dl_reader_pick_col(r, "d", 0, "one", &e) == -1 && e.code == DL_EDATA && strstr(e.msg, "no column 'd'"), "%s",
	   e.msg);
	ok(dl_reader_pick_col(r, NULL, 0, "the one with -c", &e) == -1 && e.code == DL_EUSAGE &&
	   strstr(e.msg, "choose the one with -c (one of: a b c)"), "three candidates, none chosen: %s", e.msg);
	dl_reader_free(r);
	remove(path);
	snprintf(text, sizeof text, "# columns: t[s] a\n0 1\n");
	put(path);
	r = dl_reader_open(path, &e);
	ok(dl_reader_pick_col(r, NULL, 0, "x", &e) == 1, "the only one besides t");
	ok(dl_reader_pick_col(r, NULL, -1, "x", &e) == -1 && e.code == DL_EUSAGE, "two when none is skipped");
	dl_reader_free(r);
	remove(path);
	snprintf(text, sizeof text, "# columns: t[s]\n0\n");
	put(path);
	r = dl_reader_open(path, &e);
	ok(dl_reader_pick_col(r, NULL, 0, "x", &e) == -1 && e.code == DL_EDATA && strstr(e.msg, "no column besides 't'"),
	   "%s", e.msg);
	dl_reader_free(r);
	remove(path);
}

static void test_blocks(void)
{
	const double y[4] = {0, 0.1, 1.0 / 3, 7}, v[8] = {1e-300, -2, M_PI, 4, 5, 6, 7, 8};
	char path[] = "/tmp/test_series_XXXXXX";
	dl_block b = {0};
	dl_reader *r;
	dl_writer *w;
	dl_blocks *bl;
	dl_err e = {0};
	int fd = mkstemp(path), same = 1, nb = 0;

	close(fd);
	w = dl_writer_open(path, 17, &e);
	dl_writer_columns(w, "t[s] f[Hz] p");
	bl = dl_blocks_alloc(w, y, 4, 1, 0, &e);
	for (int j = 0; j < 3; j++)
		dl_blocks_put(bl, 0.5 * j, v + j);
	dl_blocks_free(bl);
	ok(dl_writer_close(w, 1, &e) == DL_OK, "three text blocks written");
	r = dl_reader_open(path, &e);
	while (dl_reader_block(r, &b, &e) == 1) {
		same &= b.n == 4 && b.t == 0.5 * nb;
		for (int k = 0; k < b.n; k++)
			same &= b.y[k] == y[k] && b.v[k] == v[nb + k];
		nb++;
	}
	ok(same && nb == 3, "... read back block by block, exactly (%d blocks)", nb);
	dl_reader_free(r);
	dl_block_free(&b);

	snprintf(text, sizeof text, "# columns: t f p\n0 1 1\n0 2 1\n1 1 1\n1 2 1\n1 3 1\n2 5 1\n");
	remove(path);
	put(path);
	r = dl_reader_open(path, &e);
	nb = 0;
	while (dl_reader_block(r, &b, &e) == 1)
		same &= b.n == (nb == 1 ? 3 : nb == 0 ? 2 : 1), nb++;
	ok(same && nb == 3, "blocks split on a change of t without blank lines: 2, 3, 1 rows");
	dl_reader_free(r);
	remove(path);
	snprintf(text, sizeof text, "# columns: t f p\n0 1 1\n0 2 1\n0 2 1\n");
	put(path);
	r = dl_reader_open(path, &e);
	ok(dl_reader_block(r, &b, &e) == -1 && strstr(e.msg, ":4: f 2 does not increase within the block"), "%s", e.msg);
	dl_reader_free(r);
	remove(path);
	dl_block_free(&b);

	/* binary: ny records (t, y, v0, v1) per block */
	{
		char bpath[] = "/tmp/test_series_XXXXXX";
		double rec[2 * 4 * 4];
		FILE *f;
		close(mkstemp(bpath));
		w = dl_writer_open(bpath, 17, &e);
		bl = dl_blocks_alloc(w, y, 4, 2, 1, &e);
		dl_blocks_put(bl, 1.5, v);
		dl_blocks_put(bl, 2.5, v);
		dl_blocks_free(bl);
		dl_writer_close(w, 1, &e);
		f = fopen(bpath, "rb");
		same = fread(rec, sizeof *rec, 33, f) == 32;
		fclose(f);
		for (int j = 0; j < 2; j++)
			for (int k = 0; k < 4; k++) {
				const double *p = rec + (j * 4 + k) * 4;
				same &= p[0] == 1.5 + j && p[1] == y[k] && p[2] == v[2 * k] && p[3] == v[2 * k + 1];
			}
		ok(same, "binary: 2 blocks of 4 records (t, y, re, im), nothing else");
		remove(bpath);
	}
}

int main(void)
{
	test_series();
	test_pick();
	test_blocks();
	return done_testing();
}
