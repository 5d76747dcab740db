/* tap.h: minimal TAP producer for the unit tests (read by prove). */
#ifndef DL_TAP_H
#define DL_TAP_H

/* ok(cond, "name %d", ...): one test point.  Returns cond. */
int ok(int cond, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* |got - want| <= tol: prints both on failure. */
int ok_near(double got, double want, double tol, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* relative: |got - want| <= rtol * |want| */
int ok_rel(double got, double want, double rtol, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
void diag(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* One test point that was not run, with the reason (TAP "# skip"). */
void skip(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Print the plan "1..N" and return the exit status (0 when all passed). */
int done_testing(void);

#endif
