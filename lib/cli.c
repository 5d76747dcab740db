/* cli.c: see cli.h. */
#include "cli.h"

#include <stdio.h>

#include "num.h"

int dl_cli_double(const char *prog, const char *name, const char *arg, double *v, int *bad)
{
	if (dl_parse_double(arg, v) != 0) {
		fprintf(stderr, "%s: --%s '%s': not a finite number\n", prog, name, arg);
		(*bad)++;
		return -1;
	}
	return 0;
}

int dl_cli_positive(const char *prog, const char *name, const char *arg, double *v, int strict, int *bad)
{
	if (dl_cli_double(prog, name, arg, v, bad) != 0)
		return -1;
	if (!(strict ? *v > 0 : *v >= 0)) {
		fprintf(stderr, "%s: --%s %s: must be %s\n", prog, name, arg, strict ? "positive" : ">= 0");
		(*bad)++;
		return -1;
	}
	return 0;
}

int dl_cli_digits(const char *prog, const char *arg, int *digits, int *bad)
{
	long l;
	if (dl_parse_long(arg, &l) != 0 || l < 1 || l > 17) {
		fprintf(stderr, "%s: --digits %s: must be 1..17\n", prog, arg);
		(*bad)++;
		return -1;
	}
	*digits = (int)l;
	return 0;
}
