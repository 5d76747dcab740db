/* orbit.h: the periodic orbit of the torque-driven driveline at a mean
 * input speed Omega, found by shooting: the steady motion whose input angle
 * advances by pi per period T = pi / Omega while every other state returns,
 * and the constant drive torque Tm that sustains it.
 *
 * The seed (and dl_model_ltv) linearises about q0(t) = (Omega t, delta0,
 * phi0), which is not a solution of the nonlinear equations: the Cardan
 * joints make the speeds fluctuate at 2 Omega.  The variational equation
 * about q0 then lacks the exact rigid-body multiplier 1 (floquet reports a
 * drift of about 0.05 at Omega = 347 rad/s, supercritical, 15 deg).  About
 * the true orbit the phase multiplier is exactly 1, and the other rigid
 * multiplier tells whether the steady rotation at Omega is stable under the
 * torque drive (the Sommerfeld question), with Tm(Omega) the torque-speed
 * characteristic.
 *
 * Unknowns p = (y(0) without phi(0) = 0, Tm), 2 ndof of them; equations
 * R(p) = y(T) - y(0) - pi e_phi = 0.  Newton (GSL's hybridsj) with the exact
 * Jacobian from the variational equations integrated beside the state
 * (lib/integ.h), which use the model's exact residual Jacobians. */
#ifndef DL_ORBIT_H
#define DL_ORBIT_H

#include "integ.h"
#include "model.h"
#include "state.h"

/* The numerical policy of the shooting (dl_orbit_opts_default):
 *   integ        CVODE Adams, rtol 1e-12, atol 1e-15, 200000 steps: the
 *                integration error must sit well below the Newton target
 *                (1e-9 scaled, 1e-13 rad on the angles); atol 1e-15 acts
 *                only on the sensitivities that start at 0.  A period
 *                takes 250 (600 rad/s) to 3500 steps (20 rad/s), so the
 *                budget only stops a stalled run.
 *   max_iter     50 Newton (hybridsj) iterations: from the steady spin it
 *                converges in 4-10 (docs/sommerfeld.md).
 *   tol          1e-9: target of the largest scaled residual component.
 *   floor        a residual below 10 tol that an iteration no longer
 *                halves is taken as converged: the integration noise in
 *                the residual is 1e-10 to 2e-9 scaled (higher at high
 *                speed), and below 10 tol Newton only wanders in it.
 *   accept       1e-7: hybridsj may stop "without progress" (or at
 *                max_iter) once the residual is at the integration noise
 *                floor, about 1e-10 scaled: accepted within 100 times the
 *                target.
 *   angle_scale  1e-4 rad: the natural size of the angles' fluctuation
 *                along an orbit (delta and the twist swing by micro- to
 *                milli-radians), the unit of the scaled residual; their
 *                rates scale with the 2 Omega beat of the joints, the input
 *                speed with Omega, the torque with 1 + |Dg Omega - T_Lc|
 *                (the 1 N m keeps it positive where the mean load is 0). */
typedef struct dl_orbit_opts {
	dl_integ_opts integ;
	int max_iter;
	double tol, accept;
	double angle_scale;
	/* The drive's own damping on the input shaft [N m s/rad], default 0:
	 * the torque on the input is Tm - c_in dphi with Tm the constant
	 * solved for.  A DC motor at a constant voltage V (quasi-static, eq.
	 * 7.16) is Tm = k_t V / R_a, c_in = k_t k_b / R_a + b_m: its back-EMF
	 * acts on the speed ripple along the orbit too, and the orbit's
	 * multipliers are those under the motor. */
	double c_in;
	/* dl_orbit_peak_torque_opts only: the peak of Tm_req(Omega) +
	 * peak_slope Omega instead of Tm_req's [N m s/rad], default 0.  The
	 * torque drive's characteristic (c_in = 0) drawn under a motor line of
	 * slope c (peak_slope = c) is the quasi-static estimate of the motor's
	 * constant torque k_t V / R_a that holds Omega (lib/critical.h). */
	double peak_slope;
} dl_orbit_opts;

void dl_orbit_opts_default(dl_orbit_opts *o);

/* A multiplier counts as real (the speed mode) when |Im mu| <= this times
 * |mu|: dgeev returns a real eigenvalue with Im exactly 0 (a 1 x 1 block of
 * its Schur form), so the tolerance allows for rounding on top of that and
 * nothing more. */
#define DL_ORBIT_REAL_TOL 1e-12
/* dl_orbit_peak_torque: Brent's method to this relative width in Omega,
 * at most DL_ORBIT_PEAK_MAX_ITER iterations (it needs 7-8 on 40 points). */
#define DL_ORBIT_PEAK_RTOL 1e-6
#define DL_ORBIT_PEAK_MAX_ITER 100

typedef struct dl_orbit {
	int n;              /* ndof */
	int ns;             /* samples over one period */
	double Omega, T;    /* mean input speed, period pi / Omega */
	double Tm;          /* drive torque that sustains the orbit */
	double *q, *qd, *qdd; /* ns x n, at t_j = j T / ns */
	int iterations;
	double residual;    /* max scaled |R| at the solution */
	double Phi[4 * DL_MAX_DOF * DL_MAX_DOF];  /* monodromy: d y(T) / d y(0), 2n x 2n
	                       row-major, y = (q, qd); its eigenvalues are the
	                       orbit's Floquet multipliers (one is exactly 1: phase) */
} dl_orbit;

/* The fewest samples an orbit stores: callers that need only Tm, the
 * monodromy or the initial state (continuation) ask for these. */
#define DL_ORBIT_MIN_SAMPLES 2

/* Find the orbit with the default options; ns >= DL_ORBIT_MIN_SAMPLES
 * samples are stored.  Starts from the steady spin with Tm = Dg Omega -
 * T_Lc.  DL_ENUM when Newton does not converge (with the residual and
 * iteration count in the message). */
int dl_orbit_find(const dl_model *m, double Omega, int ns, dl_orbit *o, dl_err *e);
void dl_orbit_free(dl_orbit *o);
/* The same with options opts (NULL: the defaults), starting Newton from a
 * neighbouring orbit (continuation along a sweep in Omega); guess NULL or
 * without samples: the steady spin. */
int dl_orbit_find_from(const dl_model *m, double Omega, int ns, const dl_orbit *guess, const dl_orbit_opts *opts,
                       dl_orbit *o, dl_err *e);

/* The secant predictor of a continuation: the initial state and torque of
 * the orbits a (the nearer) and b linearly extrapolated in Omega to Omega,
 * as a guess for dl_orbit_find_from (g: one sample, its Omega = Omega;
 * dl_orbit_free).  When b has no samples (the sweep's second point) g is
 * a's copy.  DL_ENOMEM only. */
int dl_orbit_predict(const dl_orbit *a, const dl_orbit *b, double Omega, dl_orbit *g, dl_err *e);

/* Floquet multipliers of the orbit (eigenvalues of Phi, 2n of them), the
 * one closest to 1 (the phase of the rotation) removed from the
 * classification: *speed_mu receives the largest real multiplier left
 * (the speed mode: < 1 stable under the torque drive), *max_mu the
 * largest modulus of the others.  DL_ENUM if the eigen-solver fails.  The
 * rotation counts as stable under the torque drive when max_mu < 1 +
 * DL_ORBIT_STABLE_TOL: the monodromy at rtol 1e-12 puts the exact phase
 * multiplier within 2e-10 of 1 (tests/unit/test_orbit.c: 2e-12 to 2e-10),
 * so 1e-9 tells a marginal multiplier from a growing one. */
#define DL_ORBIT_STABLE_TOL 1e-9
int dl_orbit_multipliers(const dl_orbit *o, double _Complex *mu, double *speed_mu, double *max_mu, dl_err *e);

/* Coefficients of the variational equation at sample j (forcing is zero:
 * the orbit is a solution; *resid receives max |r| as a check). */
void dl_orbit_ltv(const dl_model *m, const dl_orbit *o, int j, double *M, double *C, double *K, double *resid);

/* The peak of the torque-speed characteristic Tm_req(Omega) over
 * [W_lo, W_hi]: a scan of ngrid >= 3 points, then Brent's method (GSL) on
 * the bracket around the largest, to DL_ORBIT_PEAK_RTOL in Omega.  A constant
 * drive torque above *Tpk carries a slow spin-up through [W_lo, W_hi]
 * (quasi-statically); below it the spin-up is captured at the first
 * crossing.  DL_ENUM when an orbit fails. */
int dl_orbit_peak_torque(const dl_model *m, double W_lo, double W_hi, int ngrid, double *Tpk, double *Wpk,
                         dl_err *e);
/* The same with options (NULL: the defaults; c_in > 0: the peak of the
 * constant part Tm of a drive Tm - c_in dphi). */
int dl_orbit_peak_torque_opts(const dl_model *m, const dl_orbit_opts *opts, double W_lo, double W_hi, int ngrid,
                              double *Tpk, double *Wpk, dl_err *e);

/* A torque-speed characteristic Treq[0..n) sampled on increasing speeds
 * W[0..n), n >= 1, against a drive torque Tm: *ipeak receives the index
 * of its largest value, and the result says where a slow spin-up under Tm
 * is captured: DL_ORBIT_CAPTURED at the first crossing Treq = Tm, *W_cap
 * linearly interpolated between the grid points that bracket it;
 * DL_ORBIT_PASSES when Tm exceeds Treq everywhere on the grid;
 * DL_ORBIT_BELOW_GRID when Treq(W[0]) >= Tm already. */
enum { DL_ORBIT_CAPTURED, DL_ORBIT_PASSES, DL_ORBIT_BELOW_GRID };
int dl_orbit_capture(const double *W, const double *Treq, long n, double Tm, long *ipeak, double *W_cap);

#endif
