/* test_stream.c: the stream reader (lib/stream.c, lib/text.c) on bad input.
 *
 * Each case is a file with a known fault; the oracle is the documented
 * outcome (docs/streams.md, "Bad input"): the code, and the words of the
 * message that name the fault and its place.  Faults of issue 10 tested
 * here: F (a "# FAILED:" line is an upstream failure, not a comment), K
 * (a bad or too long "# columns:" line frees what it allocated: the
 * sanitized pass of make check and make valgrind see the leak), and the
 * reader's weak spots (empty header value, NUL, BOM, UTF-16, escaped bytes,
 * the line cap, a 1 MB header value, the number syntax, a directory).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "scratch.h"
#include "stream.h"
#include "tap.h"
#include "text.h"

/* Read all of path; returns the status of the first failure (DL_OK when
 * none) with its message in e, and the record count in *nrec. */
static int read_all(const char *path, dl_err *e, long *nrec)
{
	double row[DL_MAX_COLS];
	dl_reader *r = dl_reader_open(path, e);
	int st;
	*nrec = 0;
	if (!r)
		return e->code;
	while ((st = dl_reader_next(r, row, NULL, e)) == 1)
		(*nrec)++;
	dl_reader_free(r);
	return st < 0 ? e->code : DL_OK;
}

/* A case: code want, every one of the substrings in the message. */
static void expect(const char *name, const void *data, size_t n, int want, const char *sub1, const char *sub2)
{
	dl_err e = {0};
	long nrec;
	const char *p = t_file(name, data, n);
	int code = read_all(p, &e, &nrec);
	int good = code == want && (!sub1 || strstr(e.msg, sub1)) && (!sub2 || strstr(e.msg, sub2));
	if (!ok(good, "%s: code %d (want %d)", name, code, want))
		diag("message: %s", e.msg);
}
#define EXPECT(name, lit, want, s1, s2) expect(name, lit, sizeof lit - 1, want, s1, s2)

static int has_raw_control(const char *s)
{
	for (; *s; s++)
		if ((unsigned char)*s < 0x20 || (unsigned char)*s >= 0x7f)
			return 1;
	return 0;
}

static void upstream_failure(void)
{
	/* F: a stream cut short by its producer (dl_writer_finish) */
	EXPECT("failed-rows", "# tool = simulate\n# columns: t[s] x\n0 1\n0.001 2\n"
	       "# FAILED: t = 0.002: the integrator failed\n",
	       DL_EDATA, "failed-rows:5: the input was cut short by a failure upstream (simulate)",
	       "t = 0.002: the integrator failed");
	/* before the first record: dl_reader_open itself fails */
	{
		dl_err e = {0};
		const char *p = t_text("failed-header", "# tool = linearize\n# FAILED: omega = -1: must be positive\n");
		dl_reader *r = dl_reader_open(p, &e);
		ok(!r && e.code == DL_EDATA && strstr(e.msg, "failed-header:2: the input was cut short by a failure "
		                                      "upstream (linearize): omega = -1"), "FAILED in the header: %s", e.msg);
		dl_reader_free(r);
	}
	/* after blank lines and comments, without a tool line */
	EXPECT("failed-notool", "1 2\n\n# a comment\n#   FAILED: why\n", DL_EDATA, ":4: the input was cut short",
	       "(its producer): why");
	/* an ordinary comment that mentions FAILED is still a comment */
	EXPECT("failed-comment", "1 2\n# the run FAILED: no\n3 4\n", DL_OK, NULL, NULL);
}

static void columns_line(void)
{
	char big[4096];
	size_t len;
	/* K: these fail part-way through the names (the leak was the names
	 * already copied); LeakSanitizer and valgrind check the frees */
	EXPECT("cols-bracket", "# columns: t[s] x[m y\n0 1 2\n", DL_EDATA, ":1: bad column 'x[m'", NULL);
	EXPECT("cols-after", "# columns: t[s] x[m]z\n0 1\n", DL_EDATA, "bad column 'x[m]z'", NULL);
	len = (size_t)snprintf(big, sizeof big, "# columns:");
	for (int i = 0; i <= DL_MAX_COLS; i++)
		len += (size_t)snprintf(big + len, sizeof big - len, " c%d[u]", i);
	len += (size_t)snprintf(big + len, sizeof big - len, "\n");
	expect("cols-257", big, len, DL_EDATA, ":1: more than 256 columns", NULL);
	/* a second columns line replaces the first (its names freed) */
	EXPECT("cols-twice", "# columns: a b c\n# columns: t x\n0 1\n", DL_OK, NULL, NULL);
	EXPECT("cols-empty", "# columns:   \n0 1\n", DL_EDATA, "empty '# columns:' line", NULL);
}

static void header_values(void)
{
	dl_err e = {0};
	double v;
	const char *p = t_text("empty-value", "# fs =\n# omega = \n# tool = x\n# columns: t\n0\n");
	dl_reader *r = dl_reader_open(p, &e);
	ok(r != NULL, "header with empty values opens");
	if (!r)
		return;
	ok(dl_reader_meta(r, "fs") && dl_reader_meta(r, "fs")[0] == '\0', "'# fs =' is an empty value, not a missing one");
	ok(dl_reader_meta_double(r, "omega", &v, &e) == DL_EDATA && strstr(e.msg, "header value omega is empty"),
	   "empty value named as empty: %s", e.msg);
	ok(dl_reader_meta_double(r, "period", &v, &e) == DL_EDATA && strstr(e.msg, "no '# period = ...' line"),
	   "missing key named as missing: %s", e.msg);
	dl_reader_free(r);

	/* a 1 MB header value is kept whole, and copied whole by the writer */
	{
		size_t n = 1000000, len = 0;
		char *text = malloc(n + 64), *copy = NULL;
		const char *out;
		dl_writer *w;
		FILE *f;
		long got = 0;
		len += (size_t)sprintf(text, "# big = ");
		memset(text + len, 'v', n);
		len += n;
		len += (size_t)sprintf(text + len, "\n1\n");
		p = t_file("big-value", text, len);
		r = dl_reader_open(p, &e);
		ok(r && dl_reader_meta(r, "big") && strlen(dl_reader_meta(r, "big")) == n, "1 MB header value read whole");
		out = t_text("big-copy", "");
		if (r && (w = dl_writer_open(out, 17, &e))) {
			dl_writer_meta_from(w, r, "in.");
			ok(dl_writer_close(w, 1, &e) == DL_OK, "copied by dl_writer_meta_from");
			if ((f = fopen(out, "r"))) {
				size_t cap = 0;
				got = (long)getline(&copy, &cap, f);
				fclose(f);
			}
			ok(got == (long)(n + strlen("# in.big = \n")), "the copy is whole: %ld bytes", got);
		}
		free(copy);
		free(text);
		dl_reader_free(r);
	}
}

static void encodings(void)
{
	dl_err e = {0};
	long nrec;
	EXPECT("nul", "# columns: t x\n0 1\n1 2\0 3\n", DL_EDATA, "nul:3: NUL byte at byte 4", NULL);
	EXPECT("nul-header", "# tool = a\0b\n0\n", DL_EDATA, "nul-header:1: NUL byte", NULL);
	EXPECT("bom", "\xEF\xBB\xBF# columns: t x\n0 1\n", DL_EDATA, "bom:1: the file starts with a UTF-8 byte-order mark",
	       NULL);
	EXPECT("utf16le-bom", "\xFF\xFE#\0 \0c\0\n\0", DL_EDATA, "UTF-16 text (byte-order mark FF FE)", NULL);
	EXPECT("utf16be-bom", "\xFE\xFF\0#\0 \0c\0\n", DL_EDATA, "UTF-16 text (byte-order mark FE FF)", NULL);
	EXPECT("utf16le", "0\0 \0001\0\n\0001\0 \0002\0\n\0", DL_EDATA, "utf16le:1: UTF-16 text (NUL bytes between", NULL);
	/* non-printable bytes in a field are escaped in the message */
	EXPECT("binary", "# columns: t x\n0 \x01\x1b[31m\xff\n", DL_EDATA, "field 2 (x): '\\x01\\x1B[31m\\xFF' is not a number",
	       NULL);
	{
		const char *p = t_text("binary2", "# columns: t x\n0 \x01\x1b[31m\xff\n");
		read_all(p, &e, &nrec);
		ok(!has_raw_control(e.msg), "no raw control byte in the message");
	}
	/* UTF-8 in comments and header values passes */
	EXPECT("utf8-comment", "# note = δ0 in °\n# columns: t x\n0 1\n", DL_OK, NULL, NULL);
}

static void sizes(void)
{
	/* an unterminated line longer than the cap: refused with the cap stated,
	 * after reading about the cap (not the whole 3 MB) */
	size_t n = 3u << 20;
	char *big = malloc(n), msg[64];
	memset(big, '1', n);
	snprintf(msg, sizeof msg, "line longer than %ld bytes", (long)DL_LINE_MAX);
	expect("long-line", big, n, DL_EDATA, "long-line:1: ", msg);
	/* a line of exactly the cap is fine */
	big[0] = '#';
	big[DL_LINE_MAX] = '\n';  /* a comment of exactly DL_LINE_MAX bytes */
	memcpy(big + DL_LINE_MAX + 1, "1 2\n", 4);
	expect("cap-line", big, (size_t)DL_LINE_MAX + 5, DL_OK, NULL, NULL);
	/* the cap counts per line: the second line is the long one */
	memcpy(big, "# columns: t\n", 13);
	memset(big + 13, '2', n - 13);
	expect("long-line2", big, n, DL_EDATA, "long-line2:2: line longer than", NULL);
	free(big);
}

static void numbers(void)
{
	/* one number policy (lib/num.h): decimal only, in data as in options */
	EXPECT("hex", "# columns: t x\n0 0x1p3\n", DL_EDATA, "field 2 (x): '0x1p3' is not a number", NULL);
	EXPECT("hexint", "# columns: t x\n0 0x10\n", DL_EDATA, "'0x10' is not a number", NULL);
	EXPECT("inf", "# columns: t x\n0 inf\n", DL_EDATA, "'inf' is not a number", NULL);
	EXPECT("infinity", "# columns: t x\n0 -Infinity\n", DL_EDATA, "'-Infinity' is not a number", NULL);
	EXPECT("nan", "# columns: t x\n0 nan\n", DL_EDATA, "'nan' is not a number", NULL);
	EXPECT("nanpay", "# columns: t x\n0 nan(0x1)\n", DL_EDATA, "'nan(0x1)' is not a number", NULL);
	EXPECT("overflow", "# columns: t x\n0 1e309\n", DL_EDATA, "'1e309' is not finite", NULL);
	EXPECT("exp-cut", "# columns: t x\n0 1e\n", DL_EDATA, "'1e' is not a number", NULL);
	EXPECT("decimals", "# columns: t x y z\n+1 -.5 5. 1E-3\n0 4.9e-324 1e-400 -0\n", DL_OK, NULL, NULL);
	EXPECT("crlf", "# columns: t x\r\n0 1\r\n", DL_OK, NULL, NULL);
	EXPECT("ragged", "# columns: t x\n0 1 2\n", DL_EDATA, ":2: 3 fields, the header has 2 columns", NULL);
}

static void paths(void)
{
	dl_err e = {0};
	long nrec;
	ok(read_all(t_dir(), &e, &nrec) == DL_EDATA && strstr(e.msg, ": is a directory, not a stream file"),
	   "a directory: %s", e.msg);
	ok(read_all("/nonexistent/x", &e, &nrec) == DL_EDATA && strstr(e.msg, "/nonexistent/x: cannot open: "),
	   "a missing file: %s", e.msg);
	/* a name with control bytes is escaped in messages */
	{
		const char *p = t_text("we\x1bird", "0 x\n");
		ok(read_all(p, &e, &nrec) == DL_EDATA && strstr(e.msg, "we\\x1Bird:1:") && !has_raw_control(e.msg),
		   "the file name escaped: %s", e.msg);
	}
}

int main(void)
{
	upstream_failure();
	columns_line();
	header_values();
	encodings();
	sizes();
	numbers();
	paths();
	return done_testing();
}
