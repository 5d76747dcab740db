/* test_params.c: parameter files (lib/params.c) on bad input.
 *
 * Faults of issue 10: A (a NUL byte silently ended the value: "1\0005"
 * read as 1) and E (a duplicated key in a file whose path is 95 bytes or
 * longer crashed, the "file:line" of the first assignment cut to 96 bytes
 * and searched for a ':' it no longer held; at 94 the message was cut).
 * Then the weak spots shared with the stream reader: a directory, BOM,
 * UTF-16, escaped bytes, the number syntax, an empty value.  The oracle is
 * the documented outcome (docs/streams.md, "Bad input").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "params.h"
#include "scratch.h"
#include "tap.h"

static const dl_param_spec spec[] = {
	{"delta0_deg", 10, 0, 90, DL_P_LT, "deg", "static misalignment"},
	{"L", 1, 0, INFINITY, DL_P_GT, "m", "length"},
	{"c", 0, -INFINITY, INFINITY, 0, "1", "any"},
};

/* Load data (n bytes) from a file called name; the code and message. */
static int load(const char *name, const void *data, size_t n, dl_params *p, dl_err *e)
{
	const char *path = t_file(name, data, n);
	dl_params_init(p, spec, 3, e);
	return dl_params_load(p, path, e);
}

static void expect(const char *name, const void *data, size_t n, int want, const char *sub1, const char *sub2)
{
	dl_params p;
	dl_err e = {0};
	int code = load(name, data, n, &p, &e);
	int good = code == want && (!sub1 || strstr(e.msg, sub1)) && (!sub2 || strstr(e.msg, sub2));
	if (!ok(good, "%s: code %d (want %d)", name, code, want))
		diag("message: %s", e.msg);
	dl_params_free(&p);
}
#define EXPECT(name, lit, want, s1, s2) expect(name, lit, sizeof lit - 1, want, s1, s2)

static void nul_byte(void)
{
	/* A: "1\0005" was read as 1 with exit 0 */
	EXPECT("nul.par", "delta0_deg = 1\0005\n", DL_EDATA, "nul.par:1: NUL byte at byte 15", NULL);
	EXPECT("nul2.par", "L = 2\n# c\0mment\n", DL_EDATA, "nul2.par:2: NUL byte", NULL);
}

/* A path of exactly len bytes under t_dir() (nested directories, each name
 * at most 100 bytes). */
static const char *long_path(size_t len, const char *text)
{
	char rel[4096];
	size_t base = strlen(t_dir()) + 1, n = 0;
	static int k;
	n += (size_t)snprintf(rel, sizeof rel, "p%d/", k++);
	while (base + n + 100 < len) {
		memset(rel + n, 'd', 99);
		rel[n + 99] = '/';
		n += 100;
	}
	while (base + n < len - 4)  /* the last name: "xx...x.par" */
		rel[n++] = 'x';
	memcpy(rel + n, ".par", 5);
	return t_text(rel, text);
}

static void duplicate_key_long_path(void)
{
	/* E: 94 bytes (cut message), 95 and 96 (the crash), and far beyond */
	const size_t lens[] = { 60, 94, 95, 96, 97, 200, 1000, 3000 };
	for (size_t i = 0; i < sizeof lens / sizeof *lens; i++) {
		const char *path = long_path(lens[i], "L = 2\ndelta0_deg = 5\n\nL = 3\n");
		char want[64];
		dl_params p;
		dl_err e = {0};
		int code;
		dl_params_init(&p, spec, 3, &e);
		code = dl_params_load(&p, path, &e);
		snprintf(want, sizeof want, ":4: L given twice in this file (first at line 1)");
		/* the path is in the message whole up to DL_TEXT_NAME_MAX (512) bytes,
		 * its head and tail beyond */
		ok(strlen(path) == lens[i] && code == DL_EDATA && strstr(e.msg, want) &&
		   (lens[i] > 512 ? strncmp(e.msg, path, 128) == 0 && strstr(e.msg, "...") :
		                    strncmp(e.msg, path, lens[i]) == 0),
		   "duplicate key, path of %zu bytes: ...%s", lens[i], e.msg + (strlen(e.msg) > 60 ? strlen(e.msg) - 60 : 0));
		dl_params_free(&p);
	}
	/* where a value came from is kept whole too */
	{
		const char *path = long_path(300, "c = 7\n");
		dl_params p;
		dl_err e = {0};
		char want[400];
		dl_params_init(&p, spec, 3, &e);
		ok(dl_params_load(&p, path, &e) == DL_OK && p.val[2] == 7, "long path loads");
		snprintf(want, sizeof want, "%s:1", path);
		ok(strcmp(p.from[2], want) == 0, "from = file:line, whole (%zu bytes)", strlen(p.from[2]));
		dl_params_free(&p);
	}
}

static void weak_spots(void)
{
	dl_params p;
	dl_err e = {0};
	dl_params_init(&p, spec, 3, &e);
	ok(dl_params_load(&p, t_dir(), &e) == DL_EDATA && strstr(e.msg, ": is a directory, not a parameter file"),
	   "-p DIRECTORY: %s", e.msg);
	ok(dl_params_load(&p, "/nonexistent.par", &e) == DL_EDATA && strstr(e.msg, "cannot open parameter file"),
	   "missing file: %s", e.msg);
	dl_params_free(&p);
	EXPECT("bom.par", "\xEF\xBB\xBFL = 2\n", DL_EDATA, "bom.par:1: the file starts with a UTF-8 byte-order mark", NULL);
	EXPECT("utf16.par", "\xFF\xFEL\0 \0=\0 \0002\0\n\0", DL_EDATA, "UTF-16 text", NULL);
	EXPECT("utf16nobom.par", "L\0 \0=\0 \0002\0\n\0", DL_EDATA, "utf16nobom.par:1: UTF-16 text", NULL);
	EXPECT("binary.par", "L = \x01\x02\x7f\n", DL_EDATA, "L: '\\x01\\x02\\x7F' is not a finite number", NULL);
	EXPECT("binkey.par", "\x1b[2J = 1\n", DL_EDATA, "unknown parameter '\\x1B[2J'", NULL);
	EXPECT("noeq.par", "L 2 \x80\n", DL_EDATA, "expected 'key = value', got 'L 2 \\x80'", NULL);
	EXPECT("hex.par", "L = 0x10\n", DL_EDATA, "L: '0x10' is not a finite number", NULL);
	EXPECT("hexf.par", "L = 0x1p3\n", DL_EDATA, "'0x1p3' is not a finite number", NULL);
	EXPECT("inf.par", "L = inf\n", DL_EDATA, "'inf' is not a finite number", NULL);
	EXPECT("nan.par", "c = nan\n", DL_EDATA, "'nan' is not a finite number", NULL);
	EXPECT("empty.par", "L =\n", DL_EDATA, "empty.par:1: L has no value", NULL);
	EXPECT("range.par", "delta0_deg = 90\n", DL_EDATA, "delta0_deg = 90 is outside its range [0, 90)", NULL);
	EXPECT("good.par", "# comment\n\nL = 2.5 # trailing\r\ndelta0_deg=+1e1\n", DL_OK, NULL, NULL);
	{
		size_t n = 2u << 20;
		char *big = malloc(n);
		memset(big, ' ', n);
		expect("long.par", big, n, DL_EDATA, "long.par:1: line longer than", NULL);
		free(big);
	}
}

int main(void)
{
	nul_byte();
	duplicate_key_long_path();
	weak_spots();
	return done_testing();
}
