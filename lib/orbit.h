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

typedef struct dl_orbit {
	int n;              /* ndof */
	int ns;             /* samples over one period */
	double Omega, T;    /* mean input speed, period pi / Omega */
	double Tm;          /* drive torque that sustains the orbit */
	double *q, *qd, *qdd; /* ns x n, at t_j = j T / ns */
	int iterations;
	double residual;    /* max scaled |R| at the solution */
	double Phi[36];     /* monodromy: d y(T) / d y(0), 2n x 2n row-major,
	                       y = (q, qd); its eigenvalues are the orbit's
	                       Floquet multipliers (one is exactly 1: phase) */
	double dyT_dTm[6];  /* d y(T) / d Tm */
} dl_orbit;

/* Find the orbit; ns >= 2 samples are stored.  Starts from the steady spin
 * with Tm = Dg Omega - T_Lc.  DL_ENUM when Newton does not converge (with
 * the residual and iteration count in the message). */
int dl_orbit_find(const dl_model *m, double Omega, int ns, dl_orbit *o, dl_err *e);
void dl_orbit_free(dl_orbit *o);
/* The same, starting Newton from a neighbouring orbit (continuation along
 * a sweep in Omega); guess NULL or without samples: the steady spin. */
int dl_orbit_find_from(const dl_model *m, double Omega, int ns, const dl_orbit *guess, dl_orbit *o, dl_err *e);

/* Floquet multipliers of the orbit (eigenvalues of Phi, 2n of them), the
 * one closest to 1 (the phase of the rotation) removed from the
 * classification: *speed_mu receives the largest real multiplier left
 * (the speed mode: < 1 stable under the torque drive), *max_mu the
 * largest modulus of the others.  DL_ENUM if the eigen-solver fails. */
int dl_orbit_multipliers(const dl_orbit *o, double _Complex *mu, double *speed_mu, double *max_mu, dl_err *e);

/* Coefficients of the variational equation at sample j (forcing is zero:
 * the orbit is a solution; *resid receives max |r| as a check). */
void dl_orbit_ltv(const dl_model *m, const dl_orbit *o, int j, double *M, double *C, double *K, double *resid);



/* The peak of the torque-speed characteristic Tm_req(Omega) over
 * [W_lo, W_hi]: a scan of ngrid >= 3 points, then Brent's method (GSL) on
 * the bracket around the largest, to 1e-6 relative in Omega.  A constant
 * drive torque above *Tpk carries a slow spin-up through [W_lo, W_hi]
 * (quasi-statically); below it the spin-up is captured at the first
 * crossing.  DL_ENUM when an orbit fails. */
int dl_orbit_peak_torque(const dl_model *m, double W_lo, double W_hi, int ngrid, double *Tpk, double *Wpk,
                         dl_err *e);
#endif
