/* integ.h: time integration of y' = f(t, y).  The only module that includes
 * SUNDIALS (6.4.1); every other file sees this interface.
 *
 * Methods (dl_integ_method):
 *   DL_CVODE_ADAMS  CVODE, variable-order Adams-Moulton, functional
 *                   (fixed-point) iteration: for the non-stiff driveline
 *   DL_CVODE_BDF    CVODE, BDF with a dense Newton solver (difference-
 *                   quotient Jacobian): for stiff cases
 *   DL_ARKODE_ERK   ARKODE ERKStep, explicit Runge-Kutta (default table
 *                   Fehlberg 13(7,8), order 8, or table_id; ARKODE's
 *                   Verner 8(5,6) is 8 stages of order 6: on the 20 s
 *                   spin-up it is 250x less accurate at rtol 1e-8)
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

/* Default step budget between two outputs: a 1 kHz output of the driveline
 * takes about 10 steps a sample; 1e5 stops a run that has stalled on a
 * discontinuity or a singularity within a second or so. */
#define DL_INTEG_MAX_STEPS 100000

typedef struct dl_integ_opts {
	dl_integ_method method;
	double rtol, atol;   /* scalar tolerances */
	long max_steps;      /* between two outputs; <= 0: DL_INTEG_MAX_STEPS */
	double h_max;        /* 0: unlimited */
	int erk_table;       /* ARKODE ERK table id; < 0: Fehlberg 13(7,8) */
	int max_order;       /* CVODE's order cap (Adams 1..12, BDF 1..5); 0: the method's own */
} dl_integ_opts;

typedef struct dl_integ_stats {
	long steps, rhs_evals, err_fails, nonlin_fails, jac_evals;
	double h_last;
	long switches;   /* lib/sim: switches of a drive's mode (restarts) */
} dl_integ_stats;

typedef struct dl_integ dl_integ;

/* Parse a method name ("cvode-adams", "cvode-bdf", "arkode-erk"). */
int dl_integ_method_parse(const char *s, dl_integ_method *m);
const char *dl_integ_method_name(dl_integ_method m);

dl_integ *dl_integ_alloc(int n, dl_rhs_fn f, void *user, double t0, const double *y0,
                         const dl_integ_opts *o, dl_err *e);
/* Restart from (t0, y0) keeping sizes, options and switching functions:
 * after a discontinuity of the right-hand side (the method's history is
 * dropped, the step size is chosen afresh). */
int dl_integ_reinit(dl_integ *it, double t0, const double *y0, dl_err *e);
/* Advance to (at least) tout and interpolate y(tout) into y. */
int dl_integ_to(dl_integ *it, double tout, double *y, dl_err *e);
/* Advance exactly to tout (stop time), y(tout) into y. */
int dl_integ_to_exact(dl_integ *it, double tout, double *y, dl_err *e);
/* Switching surfaces g_i(t, y) = 0 (at most DL_INTEG_MAX_ROOTS), located
 * by the integrator's root finding (CVODE's CVodeRootInit, ARKODE's
 * ERKStepRootInit) to within a few ulp of t.  g gets the rhs's user data;
 * it returns 0, or non-zero to stop the integration as a failure.  nroots 0
 * or g NULL removes them. */
#define DL_INTEG_MAX_ROOTS 8
typedef int (*dl_root_fn)(double t, const double *y, double *g, void *user);
int dl_integ_set_roots(dl_integ *it, int nroots, dl_root_fn g, dl_err *e);
/* Advance to tout, stopping early at the first zero of a switching
 * function.  Returns DL_OK with *t = tout and y = y(tout); or DL_INTEG_ROOT
 * with *t the zero's time, y the state there, and dir[i] (NULL allowed)
 * +1 / -1 for the functions that crossed upward / downward, 0 for the
 * others.  A discontinuity there (a limit switching on) is the caller's
 * business: change its right-hand side, then dl_integ_reinit(it, *t, y').
 * Otherwise an error code (DL_ENUM, ...) with e filled. */
#define DL_INTEG_ROOT (-100)
int dl_integ_to_event(dl_integ *it, double tout, double *t, double *y, int *dir, dl_err *e);
/* Never step past tstop (until it is reached): later dl_integ_to() calls
 * before tstop interpolate, and dl_integ_to(tstop) lands on it exactly.
 * One call instead of an exact stop at every output time. */
int dl_integ_set_stop(dl_integ *it, double tstop, dl_err *e);
double dl_integ_time(const dl_integ *it);   /* integrator's internal time */
void dl_integ_get_stats(const dl_integ *it, dl_integ_stats *s);
void dl_integ_free(dl_integ *it);

#endif
