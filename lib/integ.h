/* integ.h: time integration of y' = f(t, y).  The only module that includes
 * SUNDIALS (6.4.1); every other file sees this interface.
 *
 * Methods (dl_integ_method):
 *   DL_CVODE_ADAMS  CVODE, variable-order Adams-Moulton, functional
 *                   (fixed-point) iteration: for the non-stiff driveline
 *   DL_CVODE_BDF    CVODE, BDF with a dense Newton solver (difference-
 *                   quotient Jacobian): for stiff cases
 *   DL_ARKODE_ERK   ARKODE ERKStep, explicit Runge-Kutta (default table
 *                   Verner 8(5,6), or table_id)
 * bench/ measures which is fastest at equal accuracy (docs/performance.md).
 *
 * Output at fixed times comes from the integrator's own interpolant
 * (CVodeGetDky / ERKStepGetDky): steps are never shortened to hit a sample
 * time.  dl_integ_to_exact() instead stops exactly at t (for monodromy
 * matrices and events).
 */
#ifndef DL_INTEG_H
#define DL_INTEG_H

#include "err.h"

typedef enum { DL_CVODE_ADAMS, DL_CVODE_BDF, DL_ARKODE_ERK } dl_integ_method;

/* f returns 0 on success, > 0 for a recoverable failure (step is retried
 * smaller), < 0 for an unrecoverable one. */
typedef int (*dl_rhs_fn)(double t, const double *y, double *ydot, void *user);

typedef struct dl_integ_opts {
	dl_integ_method method;
	double rtol, atol;   /* scalar tolerances */
	long max_steps;      /* between two outputs; <= 0: 100000 */
	double h_max;        /* 0: unlimited */
	int erk_table;       /* ARKODE ERK table id; < 0: Verner 8(5,6) */
} dl_integ_opts;

typedef struct dl_integ_stats {
	long steps, rhs_evals, err_fails, nonlin_fails, jac_evals;
	double h_last;
} dl_integ_stats;

typedef struct dl_integ dl_integ;

/* Parse a method name ("cvode-adams", "cvode-bdf", "arkode-erk"). */
int dl_integ_method_parse(const char *s, dl_integ_method *m);
const char *dl_integ_method_name(dl_integ_method m);

dl_integ *dl_integ_alloc(int n, dl_rhs_fn f, void *user, double t0, const double *y0,
                         const dl_integ_opts *o, dl_err *e);
/* Restart from (t0, y0) keeping sizes and options. */
int dl_integ_reinit(dl_integ *it, double t0, const double *y0, dl_err *e);
/* Advance to (at least) tout and interpolate y(tout) into y. */
int dl_integ_to(dl_integ *it, double tout, double *y, dl_err *e);
/* Advance exactly to tout (stop time), y(tout) into y. */
int dl_integ_to_exact(dl_integ *it, double tout, double *y, dl_err *e);
/* Never step past tstop (until it is reached): later dl_integ_to() calls
 * before tstop interpolate, and dl_integ_to(tstop) lands on it exactly.
 * One call instead of an exact stop at every output time. */
int dl_integ_set_stop(dl_integ *it, double tstop, dl_err *e);
double dl_integ_time(const dl_integ *it);   /* integrator's internal time */
void dl_integ_get_stats(const dl_integ *it, dl_integ_stats *s);
void dl_integ_free(dl_integ *it);

#endif
