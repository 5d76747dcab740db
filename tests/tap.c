/* tap.c: see tap.h. */
#include "tap.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

static int n_run, n_fail;

static int report(int cond, const char *fmt, va_list ap)
{
	n_run++;
	if (!cond)
		n_fail++;
	printf("%sok %d - ", cond ? "" : "not ", n_run);
	vprintf(fmt, ap);
	putchar('\n');
	fflush(stdout);
	return cond;
}

int ok(int cond, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(cond, fmt, ap);
	va_end(ap);
	return cond;
}

int ok_near(double got, double want, double tol, const char *fmt, ...)
{
	va_list ap;
	int cond = fabs(got - want) <= tol;
	va_start(ap, fmt);
	report(cond, fmt, ap);
	va_end(ap);
	if (!cond)
		printf("#   got %.17g, want %.17g, |diff| %.3g > tol %.3g\n", got, want, fabs(got - want), tol);
	return cond;
}

int ok_rel(double got, double want, double rtol, const char *fmt, ...)
{
	va_list ap;
	int cond = fabs(got - want) <= rtol * fabs(want);
	va_start(ap, fmt);
	report(cond, fmt, ap);
	va_end(ap);
	if (!cond)
		printf("#   got %.17g, want %.17g, rel diff %.3g > rtol %.3g\n", got, want,
		       fabs(got - want) / fabs(want), rtol);
	return cond;
}

void diag(const char *fmt, ...)
{
	va_list ap;
	fputs("# ", stdout);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
}

void skip(const char *fmt, ...)
{
	va_list ap;
	printf("ok %d # skip ", ++n_run);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	fflush(stdout);
}

int done_testing(void)
{
	printf("1..%d\n", n_run);
	return n_fail ? 1 : 0;
}
