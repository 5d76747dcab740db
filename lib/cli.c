/* cli.c: see cli.h. */
#include "cli.h"

#include <stdarg.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "num.h"

static const char *prog_name = "driveline";
static int usage_problems;

void dl_init(void)
{
	/* GSL's default handler aborts the process; every GSL call in lib/
	 * checks its status, so the handler is switched off once here. */
	gsl_set_error_handler_off();
}

void dl_cli_init(const char *prog)
{
	prog_name = prog;
	usage_problems = 0;
	dl_init();
}

const char *dl_prog(void) { return prog_name; }

int dl_cli_double(const char *name, const char *arg, double *v, dl_err *e)
{
	if (dl_parse_double(arg, v) != 0)
		return dl_err_set(e, DL_EUSAGE, "--%s '%s': not a finite number", name, arg), -1;
	return 0;
}

int dl_cli_positive(const char *name, const char *arg, double *v, int strict, dl_err *e)
{
	if (dl_cli_double(name, arg, v, e) != 0)
		return -1;
	if (!(strict ? *v > 0 : *v >= 0))
		return dl_err_set(e, DL_EUSAGE, "--%s %s: must be %s", name, arg, strict ? "positive" : ">= 0"), -1;
	return 0;
}

int dl_cli_range(const char *name, const char *arg, double lo, double hi, double *v, dl_err *e)
{
	if (dl_cli_double(name, arg, v, e) != 0)
		return -1;
	if (!(*v >= lo && *v <= hi))
		return dl_err_set(e, DL_EUSAGE, "--%s %s: must be in [%g, %g]", name, arg, lo, hi), -1;
	return 0;
}

int dl_cli_long(const char *name, const char *arg, long lo, long hi, long *v, dl_err *e)
{
	long l;
	if (dl_parse_long(arg, &l) != 0 || l < lo || l > hi)
		return dl_err_set(e, DL_EUSAGE, "--%s '%s': want an integer in %ld..%ld", name, arg, lo, hi), -1;
	*v = l;
	return 0;
}

int dl_cli_int(const char *name, const char *arg, int lo, int hi, int *v, dl_err *e)
{
	long l;
	if (dl_cli_long(name, arg, lo, hi, &l, e) != 0)
		return -1;
	*v = (int)l;
	return 0;
}

int dl_cli_digits(const char *arg, int *digits, dl_err *e) { return dl_cli_int("digits", arg, 1, 17, digits, e); }

/* The number in the len characters at p (a list item, a side of LO:HI):
 * 0, or -1 when malformed or too long to be a number. */
static int token_double(const char *p, size_t len, double *v)
{
	char tok[64];
	if (len >= sizeof tok)
		return -1;
	memcpy(tok, p, len);
	tok[len] = '\0';
	return dl_parse_double(tok, v);
}

int dl_cli_list(const char *name, const char *arg, double lo, double *v, int max, int *n, dl_err *e)
{
	const char *p = arg;
	*n = 0;
	for (;;) {
		size_t len = strcspn(p, ",");
		if (*n == max || token_double(p, len, &v[*n]) != 0 || !(v[*n] >= lo))
			return dl_err_set(e, DL_EUSAGE, "--%s '%s': want 1 to %d numbers >= %g, comma-separated", name, arg,
			                  max, lo), -1;
		++*n;
		if (p[len] == '\0')
			return 0;
		p += len + 1;
	}
}

int dl_cli_interval(const char *name, const char *arg, double lo_min, double *lo, double *hi, dl_err *e)
{
	const char *colon = strchr(arg, ':');
	if (!colon || token_double(arg, (size_t)(colon - arg), lo) != 0 || token_double(colon + 1, strlen(colon + 1), hi) != 0 ||
	    !(*lo > lo_min && *hi >= *lo))
		return dl_err_set(e, DL_EUSAGE, "--%s '%s': want LO:HI with %g < LO <= HI", name, arg, lo_min), -1;
	return 0;
}

int dl_cli_choice(const char *name, const char *arg, const char *const *choices, int *v, dl_err *e)
{
	char want[256] = "";
	int n = 0;
	for (; choices[n]; n++)
		if (strcmp(arg, choices[n]) == 0)
			return *v = n, 0;
	for (int i = 0; i < n; i++)
		snprintf(want + strlen(want), sizeof want - strlen(want), "%s%s", i == 0 ? "" : i < n - 1 ? ", " : " or ",
		         choices[i]);
	return dl_err_set(e, DL_EUSAGE, "--%s %s: want %s", name, arg, want), -1;
}

void dl_cli_usage(const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: ", prog_name);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	usage_problems++;
}

void dl_cli_error(const dl_err *e)
{
	fprintf(stderr, "%s: %s\n", prog_name, e->msg[0] ? e->msg : "unknown error");
}

static void refused(const dl_err *e)
{
	dl_cli_error(e);
	usage_problems++;
}

int dl_cli_parse(const dl_cli_def *d, int argc, char **argv, dl_cli_option_fn option, void *ctx)
{
	char shortopts[64];
	int c, r, nop = 0;
	dl_err e = {0};

	snprintf(shortopts, sizeof shortopts, ":%sh", d->shortopts ? d->shortopts : "");
	opterr = 0;  /* getopt's own messages would not carry our format */
	while ((c = getopt_long(argc, argv, shortopts, d->longopts, NULL)) != -1) {
		switch (c) {
		case 'h': d->usage(stdout); return DL_CLI_DONE;
		case DL_OPT_VERSION: printf("%s %s\n", prog_name, DL_VERSION); return DL_CLI_DONE;
		case ':': dl_cli_usage("option '%s' needs a value", argv[optind - 1]); continue;
		case '?':
			if (optopt)
				dl_cli_usage("unknown option '-%c'", optopt);
			else
				dl_cli_usage("unknown option '%s'", argv[optind - 1]);
			continue;
		}
		dl_err_clear(&e);
		if ((r = option(c, optarg, ctx, &e)) < 0)
			refused(&e);
		else if (r == 0)
			dl_cli_usage("option '%s' is not handled (internal error)", argv[optind - 1]);
	}
	for (; optind < argc; optind++) {
		if (nop < d->max_operands)
			d->operands[nop++] = argv[optind];
		else if (d->max_operands == 0)
			dl_cli_usage("unexpected argument '%s'", argv[optind]);
		else
			dl_cli_usage("at most %d input file%s ('%s')", d->max_operands, d->max_operands > 1 ? "s" : "",
			             argv[optind]);
	}
	if (nop < d->min_operands)
		dl_cli_usage("%d input file%s needed", d->min_operands, d->min_operands > 1 ? "s" : "");
	if (d->noperands)
		*d->noperands = nop;
	dl_err_clear(&e);
	if (option(DL_OPT_END, NULL, ctx, &e) < 0)
		refused(&e);
	if (usage_problems) {
		fprintf(stderr, "%s: try '%s --help'\n", prog_name, prog_name);
		return DL_EUSAGE;
	}
	return DL_OK;
}

int dl_cli_exit(dl_writer *w, int code, dl_err *e)
{
	code = dl_writer_finish(w, code, e);
	if (code != DL_OK)
		dl_cli_error(e);
	return code;
}

static double wall(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void dl_cli_progress(double t, double t_end, void *unused)
{
	static double last;
	double w = wall();
	(void)unused;
	if (last == 0)
		last = w;
	if (w - last > 1.0) {
		fprintf(stderr, "%s: t = %.1f of %.1f s (%.0f%%)\n", prog_name, t, t_end, 100 * t / t_end);
		last = w;
	}
}
