/* cli.h: the option checks every tool repeats.  Each prints
 * "prog: --name 'arg': why" on a bad value, counts it in *bad and returns
 * -1; 0 when the value was taken. */
#ifndef DL_CLI_H
#define DL_CLI_H

/* A finite double. */
int dl_cli_double(const char *prog, const char *name, const char *arg, double *v, int *bad);
/* A finite double, > 0 (strict) or >= 0. */
int dl_cli_positive(const char *prog, const char *name, const char *arg, double *v, int strict, int *bad);
/* --digits: significant digits 1..17 of the output. */
int dl_cli_digits(const char *prog, const char *arg, int *digits, int *bad);

#endif
