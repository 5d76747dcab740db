/* cli.h: the command-line layer every tool shares (the skeleton of a GMT
 * module): the program name stored once, option values checked with a
 * message naming the option, every usage problem reported before stopping,
 * "try --help" and exit 2, and one exit path that closes the output and
 * prints the failure.
 *
 * Division of labour.  The option checkers (dl_cli_double, ...) and the
 * option handlers of other modules (dl_setup_option, dl_runopt_option) never
 * print: they fill a dl_err and return -1.  dl_cli_parse() runs getopt_long,
 * hands every option to the tool's handler, prints each refusal as
 * "prog: message" and counts it.  Together with the stream writer
 * (lib/stream.c) this file is the only part of lib/ that writes to a
 * standard stream: stderr for messages and progress, stdout for --help and
 * --version.
 *
 * A tool's main() reads:
 *     dl_cli_init("simulate");
 *     if ((code = dl_cli_parse(&def, argc, argv, option, &o)) != DL_OK)
 *             return code == DL_CLI_DONE ? 0 : code;
 *     ... the work, errors into e ...
 *     return dl_cli_exit(w, code, &e);
 */
#ifndef DL_CLI_H
#define DL_CLI_H

#include <getopt.h>
#include <stdio.h>

#include "err.h"
#include "stream.h"

/* Process start-up for every tool and test: the program name (a fixed
 * name, not argv[0]), GSL's error handler switched off once (the library
 * checks every GSL status itself), stdout line buffering left as is. */
void dl_cli_init(const char *prog);
/* The same without a name (unit tests): GSL's handler off. */
void dl_init(void);
const char *dl_prog(void);

/* Option values.  Each returns 0 when arg was taken into *v, or -1 with e
 * saying "--name 'arg': why" (the range stated, caps included). */
int dl_cli_double(const char *name, const char *arg, double *v, dl_err *e);
/* A finite double > 0 (strict) or >= 0. */
int dl_cli_positive(const char *name, const char *arg, double *v, int strict, dl_err *e);
/* A finite double in [lo, hi]. */
int dl_cli_range(const char *name, const char *arg, double lo, double hi, double *v, dl_err *e);
/* A decimal integer in [lo, hi]. */
int dl_cli_long(const char *name, const char *arg, long lo, long hi, long *v, dl_err *e);
/* The same into an int (lo, hi within int's range). */
int dl_cli_int(const char *name, const char *arg, int lo, int hi, int *v, dl_err *e);
/* --digits: significant digits 1..17 of the output. */
int dl_cli_digits(const char *arg, int *digits, dl_err *e);
/* A comma-separated list of 1..max finite doubles >= lo into v[0..*n). */
int dl_cli_list(const char *name, const char *arg, double lo, double *v, int max, int *n, dl_err *e);
/* "LO:HI" with lo_min < LO <= HI (finite) into *lo, *hi. */
int dl_cli_interval(const char *name, const char *arg, double lo_min, double *lo, double *hi, dl_err *e);
/* One of the words of choices (NULL-terminated): *v its index, or -1 with
 * e saying "--name arg: want a, b or c". */
int dl_cli_choice(const char *name, const char *arg, const char *const *choices, int *v, dl_err *e);

/* The options every tool has, for its getopt_long table. */
#define DL_OPT_VERSION 0x7600
#define DL_CLI_LONGOPTS {"help", 0, 0, 'h'}, {"version", 0, 0, DL_OPT_VERSION}

/* A tool's option handler: c and arg from getopt_long.  Returns 1 when it
 * took c, 0 when c is not its own, -1 when the value was refused (e
 * filled).  After the last option it is called once more with c =
 * DL_OPT_END and arg NULL for checks across options: it may then report one
 * problem through e, and more through dl_cli_usage(). */
#define DL_OPT_END (-2)
typedef int (*dl_cli_option_fn)(int c, const char *arg, void *ctx, dl_err *e);

typedef struct dl_cli_def {
	const char *shortopts;          /* getopt's, without ':' or 'h' */
	const struct option *longopts;  /* must include DL_CLI_LONGOPTS */
	void (*usage)(FILE *f);         /* --help text */
	int min_operands, max_operands; /* file operands allowed */
	const char **operands;          /* receives them (max_operands entries) */
	int *noperands;
} dl_cli_def;

/* Parse argv.  Returns DL_OK; DL_CLI_DONE when --help or --version was
 * answered (exit 0); DL_EUSAGE after every problem was reported and
 * "prog: try 'prog --help'" printed. */
#define DL_CLI_DONE (-1)
int dl_cli_parse(const dl_cli_def *d, int argc, char **argv, dl_cli_option_fn option, void *ctx);

/* Report one more usage problem (counted by dl_cli_parse when called from a
 * handler). */
void dl_cli_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The one exit path of a tool: close w (NULL allowed; kept only when code
 * is DL_OK, and on stdout a stream cut short ends with "# FAILED: why"),
 * print "prog: message" when anything failed, return the exit status. */
int dl_cli_exit(dl_writer *w, int code, dl_err *e);
/* Print "prog: message" for e (tools that fail before opening a writer). */
void dl_cli_error(const dl_err *e);

/* A progress callback for long runs (lib/sim.h): "prog: t = x of y s (p%)"
 * on stderr, at most once a second of wall time. */
void dl_cli_progress(double t, double t_end, void *unused);

#endif
