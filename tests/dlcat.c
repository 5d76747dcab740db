/* dlcat: a test driver (not an installed tool) that puts one library reader
 * behind the command line of a tool, so that tests/cli/badinput.sh and
 * make valgrind can walk the bad-input catalogue through each parser with
 * a tool's exit path (codes, "prog: message", -o left untouched on
 * failure, "# FAILED:" on a cut stdout).
 *
 *   dlcat stream [-o FILE] [FILE]   dl_reader: header (copied as in.*), columns, records
 *   dlcat table  [-o FILE] [FILE]   dl_table_read, then the same
 *   dlcat ltv    [-o FILE] [FILE]   dl_ltv_read, written back in the Fourier form
 *   dlcat params [-o FILE] FILE...  dl_params_load of each into the model's
 *                                   table, the values written as a header
 *   dlcat num    STRING...          dl_parse_double of each, printed back
 *   dlcat long   STRING...          dl_parse_long of each
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "ltv.h"
#include "model.h"
#include "num.h"
#include "params.h"
#include "stream.h"
#include "text.h"

typedef struct {
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f, "usage: dlcat stream|table|ltv|params|num|long [-o FILE] [ARG...]\n"
	           "A test driver: one library reader behind a tool's command line (tests/dlcat.c).\n");
}

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	(void)e;
	switch (c) {
	case 'o': o->out = arg; return 1;
	case DL_OPT_END: return 1;
	}
	return 0;
}

static const struct option longopts[] = {{"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};

static void columns_of(dl_writer *w, const dl_reader *r)
{
	size_t cap = 64, len = 0;
	char *spec = malloc(cap);
	if (!spec)
		return;
	spec[0] = '\0';
	for (int i = 0; i < dl_reader_ncols(r); i++) {
		const char *c = dl_reader_col(r, i), *u = dl_reader_unit(r, i);
		size_t need = strlen(c) + strlen(u) + 4;
		if (len + need >= cap) {
			char *s = realloc(spec, cap = 2 * (len + need));
			if (!s)
				break;
			spec = s;
		}
		len += (size_t)sprintf(spec + len, "%s%s%s%s%s", i ? " " : "", c, *u ? "[" : "", u, *u ? "]" : "");
	}
	dl_writer_columns(w, spec);
	free(spec);
}

static int cat_stream(const char *in, dl_writer *w, dl_err *e)
{
	double row[DL_MAX_COLS];
	int st, blank;
	dl_reader *r = dl_reader_open(in, e);
	if (!r)
		return e->code;
	dl_writer_meta_from(w, r, "in.");
	columns_of(w, r);
	while ((st = dl_reader_next(r, row, &blank, e)) == 1) {
		dl_writer_blank(w, blank);
		dl_writer_row(w, row, dl_reader_ncols(r));
	}
	dl_reader_free(r);
	return st < 0 ? e->code : DL_OK;
}

static int cat_table(const char *in, dl_writer *w, dl_err *e)
{
	dl_table t;
	int code = dl_table_read(in, &t, e);
	if (code != DL_OK)
		return code;
	dl_writer_meta_from(w, t.r, "in.");
	columns_of(w, t.r);
	for (long i = 0; i < t.nrows; i++) {
		dl_writer_blank(w, t.blank[i]);
		dl_writer_row(w, t.v + i * t.ncols, t.ncols);
	}
	dl_table_free(&t);
	return DL_OK;
}

static int cat_ltv(const char *in, dl_writer *w, dl_err *e)
{
	dl_ltv L;
	int code = dl_ltv_read(in, &L, e);
	if (code != DL_OK)
		return code;
	dl_writer_meta_from(w, L.hdr, "in.");
	code = dl_ltv_write(w, &L, "fourier", e);
	dl_ltv_free(&L);
	return code;
}

static int cat_params(const char **files, int n, dl_writer *w, dl_err *e)
{
	dl_params p;
	int code = dl_params_init(&p, dl_model_param_spec, dl_model_nparams, e);
	for (int i = 0; code == DL_OK && i < n; i++)
		code = dl_params_load(&p, files[i], e);
	for (int i = 0; code == DL_OK && i < p.n; i++)
		dl_writer_meta_double(w, p.spec[i].key, p.val[i]);
	dl_params_free(&p);
	return code;
}

static int numbers(int integer, const char **args, int n, dl_writer *w, dl_err *e)
{
	for (int i = 0; i < n; i++) {
		double v;
		long l;
		char q[80];
		if (integer ? dl_parse_long(args[i], &l) : dl_parse_double(args[i], &v))
			return dl_err_set(e, DL_EDATA, "'%s' is not %s", dl_text_quotes(q, sizeof q, args[i]),
			                  integer ? "an integer" : "a finite number");
		if (integer)
			dl_writer_meta(w, "value", "%ld", l);
		else
			dl_writer_meta_double(w, "value", v);
	}
	return DL_OK;
}

int main(int argc, char **argv)
{
	options o = {0};
	const char *ops[64];
	int nop = 0, code;
	dl_cli_def def = {"o:", longopts, usage, 1, 64, ops, &nop};
	dl_writer *w = NULL;
	dl_err e = {0};

	dl_cli_init("dlcat");
	if ((code = dl_cli_parse(&def, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if (!(w = dl_writer_open_tool(o.out, 17, "dlcat", DL_VERSION, &e)))
		return dl_cli_exit(NULL, e.code, &e);
	if (strcmp(ops[0], "stream") == 0 && nop <= 2)
		code = cat_stream(nop > 1 ? ops[1] : NULL, w, &e);
	else if (strcmp(ops[0], "table") == 0 && nop <= 2)
		code = cat_table(nop > 1 ? ops[1] : NULL, w, &e);
	else if (strcmp(ops[0], "ltv") == 0 && nop <= 2)
		code = cat_ltv(nop > 1 ? ops[1] : NULL, w, &e);
	else if (strcmp(ops[0], "params") == 0)
		code = cat_params(ops + 1, nop - 1, w, &e);
	else if (strcmp(ops[0], "num") == 0 || strcmp(ops[0], "long") == 0)
		code = numbers(ops[0][0] == 'l', ops + 1, nop - 1, w, &e);
	else
		code = dl_err_set(&e, DL_EUSAGE, "unknown mode '%s' or too many files (dlcat --help)", ops[0]);
	return dl_cli_exit(w, code, &e);
}
