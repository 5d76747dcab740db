/* floquet.h: Floquet analysis of a periodic linear system (lib/ltv.h).
 *
 * First-order form, state s = (x, x'), size n2 = 2n:
 *     s' = A(t) s,   A = [ 0  I ; -M^-1 K  -M^-1 C ],   A(t + T) = A(t).
 * The monodromy matrix Phi(T) solves Phi' = A Phi, Phi(0) = I, all n2
 * columns together, by one of two schemes (dl_floquet_scheme):
 *
 *   gauss  fixed-step Gauss-Legendre collocation, 3 stages (order 6), on
 *          N equal steps per period; N doubled until the Richardson
 *          estimate of the error of Phi(T) meets the tolerance (below).
 *   cvode  one ODE of size n2^2 (lib/integ.h), adaptive, stopped exactly
 *          at T (stop time, no interpolation): the reference.
 *
 * Multipliers mu = eig Phi(T) (dgeev, lib/eig.h).  Exponents lambda =
 * Log(mu) / T + i k omega: the logarithm fixes lambda only up to i k omega.
 *
 * Why Gauss collocation.  The coefficients are trigonometric polynomials
 * known in closed form (the Fourier form), so A(t) is available at any
 * node and the system is linear: an s-stage Gauss method is then one
 * linear solve per step, of order 2s (superconvergent at the step ends),
 * A-stable (a strongly damped mode decays instead of blowing up, whatever
 * h |lambda|), symplectic (an undamped system keeps |mu| = 1 on its stable
 * bands to rounding) and symmetric (its error expands in even powers of h,
 * so step doubling gives a clean estimate and one extrapolation gains two
 * orders).  Its stages need no matrix exponential (a Magnus scheme of the
 * same order needs nested commutators and an exponential of a badly
 * scaled A: ||M^-1 K|| ~ 1e6 against ||I|| = 1 for the driveline) and no
 * M^-1: written for the second-order form (Nystrom form of collocation,
 * Hairer, Norsett & Wanner I, II.14), the stage accelerations Z_i (n x n2)
 * at the nodes t + c_i h solve the (s n) x (s n) system
 *     M_i Z_i + h sum_j a_ij C_i Z_j + h^2 sum_j (a a)_ij K_i Z_j
 *         = -C_i Yv - K_i (Yx + h c_i Yv)
 * (collocation M x'' + C x' + K x = 0 at node i, with stage velocities
 * V_i = Yv + h sum_j a_ij Z_j and positions X_i = Yx + h sum_j a_ij V_j),
 * and the step is Yv += h sum_i b_i Z_i, Yx += h Yv + h^2 sum_j (b^T a)_j
 * Z_j: exactly the collocation step of the first-order form, one LU of a
 * 3n x 3n matrix (9 x 9 for the driveline) per step.  Tableau: Hairer &
 * Wanner II, Table IV.5.2 (s = 3, order 6).
 *
 * Step count (gauss).  N0 = nsamp steps (the mode samples fall on step
 * ends), with N/2 and N/4 steps beside it.  Richardson: Phi_N has the error
 * C h^6 + O(h^8), so E_N = Phi_N + (Phi_N - Phi_{N/2}) / (2^6 - 1) is of
 * order 8, and the error of E_N is estimated as |E_N - E_{N/2}| / (2^8 -
 * 1).  The norm: max norm of the balanced matrix diag(1, 1/s) Phi diag(1,
 * s) (x and x' blocks brought to one scale, s^2 = max|Phi_vx| /
 * max|Phi_xv|: multipliers are invariant under that similarity, entries
 * are not), relative to its largest entry.  N doubles (one new run; the
 * other two levels are kept) until the estimate is <= tol; E_N, whose
 * error the estimate bounds, is returned (measured: the estimate is 0.8 to
 * 2 times the actual error).  A non-asymptotic coarse level (h |lambda| >
 * 1 on an oscillating mode) differs at O(1) and forces a doubling.  At the
 * rounding floor (after a fall by 2^6 or more, a doubling that does not
 * halve the estimate) the result is kept with its estimate, which then
 * exceeds tol.  No half-period symmetry is used: the classical half-period
 * trick for Hill's equation needs R A(-t) R = -A(t), R = diag(I, -I),
 * i.e. B = M^-1 K even and D = M^-1 C odd in t; a constant damping D != 0
 * is even, so it fails for every system here (all are damped).  Nor is
 * A(t + T/2) = A(t): the odd harmonics would have to vanish, and the first
 * is the largest.
 *
 * Branch rule (docs/floquet.md).  The Floquet solution of mu with Phi(T) v =
 * mu v is s(t) = Phi(t) v = e^{lambda0 t} p(t), lambda0 = Log(mu)/T
 * (principal), p periodic.  Writing p(t) = sum_k P_k e^{i k omega t}, the
 * mode is sum_k P_k e^{(lambda0 + i k omega) t}: we report the branch
 * lambda = lambda0 + i k* omega whose harmonic k* carries the most energy
 * sum_i |P_{k,i}|^2 of the displacement part (first n rows), so that the
 * reported mode's periodic part e^{-lambda t} s(t) is dominated by its mean.
 * As the modulation vanishes this is the time-averaged system's own
 * eigenvalue.  The dominance (energy share of that harmonic, 1 = pure) is
 * reported.  Ties (real multipliers: real modes have a spectrum symmetric
 * about k* = 0 or about -1/2) go to the smallest |Im lambda|, then to
 * Im lambda >= 0.  P_k come from nsamp samples of p over one period, taken
 * during the same integration, and two real FFTs (lib/fft.h) per component.
 *
 * Liouville check, in logarithms: log|det Phi(T)| = int_0^T tr A dt, tr A
 * = -tr(M^-1 C), the integral by the periodic trapezoidal rule (spectrally
 * accurate for smooth periodic integrands), doubled until it settles;
 * log|det| from the LU (never det itself, which underflows for a strongly
 * damped system: y'' + 1000 y' + y = 0 over T = pi has det = e^{-3142}).
 * The residual rel = |exp(log|det| - int tr A) - 1| is sum_i d log|mu_i|;
 * an error u max|mu| in the multipliers moves log|mu_i| by u max|mu| /
 * |mu_i|, so the residual implies the accuracy rel / S, S = sum_i max|mu|
 * / |mu_i|, and |mu| = 1 is decided within mu_tol = max(10 n2 rel / S, u),
 * u the monodromy's relative accuracy: cvode 100 rtol (its global error
 * under local error control), gauss 10 max(tol, err_est) (for multipliers
 * of one modulus the rule is max(10 rel, u), the former one).  A multiplier at or below 1e3 u max|mu|
 * carries fewer than 3 digits (unresolved), and then so does det: the
 * identity gives only the bound int tr A <= sum of the resolved log|mu|
 * + (unresolved count) log(1e3 u max|mu|), checked instead; rel is then
 * the bound's shortfall (0 when it holds).
 */
#ifndef DL_FLOQUET_H
#define DL_FLOQUET_H


#include "err.h"
#include "integ.h"
#include "ltv.h"

typedef enum { DL_FLOQ_GAUSS = 0, DL_FLOQ_CVODE = 1 } dl_floquet_scheme;

typedef struct dl_floquet_opts {
	dl_floquet_scheme scheme;  /* default gauss */
	dl_integ_method method;  /* cvode scheme: default cvode-adams */
	double rtol, atol;       /* cvode: 1e-13, 1e-15 (Phi(0) = I: entries O(1)) */
	double tol;              /* gauss: bound on the estimated relative error of Phi(T); 1e-12 */
	long max_steps;          /* cvode: between two samples; gauss: per period; <= 0: default */
	int nsamp;               /* samples of each mode's periodic part, power of 2, >= 8; default 64 */
} dl_floquet_opts;

void dl_floquet_opts_default(dl_floquet_opts *o);

/* Scheme names in enum order, NULL-terminated (for dl_cli_choice). */
extern const char *const dl_floquet_scheme_names[];
const char *dl_floquet_scheme_name(dl_floquet_scheme sc);

/* Highest natural frequency the driveline's sweeps resolve by default: its
 * torsional mode (127 Hz) with margin. */
#define DL_FLOQUET_F_MAX_HZ 200.0

/* Mode samples for the branch rule at base angular frequency omega [rad/s]
 * (the driveline's 2 Omega): the smallest power of 2, at least 64 and at
 * most 65536, with nsamp omega >= 8 pi f_max_hz.  Why: the samples resolve
 * harmonics |k| < nsamp/2 of omega, and a mode at f_max sits at harmonic
 * k* ~ 2 pi f_max / omega of its periodic part; keeping |k*| <= nsamp/4
 * leaves the other half of the band to the sidebands the modulation puts
 * around it, so they do not alias onto the dominant harmonic (64 samples
 * at Omega = 10 rad/s reported the 127 Hz mode at 76.5 Hz, docs/ch4.md).
 * For the driveline, nsamp Omega >= 2513 at f_max = 200 Hz. */
int dl_floquet_mode_samples(double omega, double f_max_hz);

typedef struct dl_floquet {
	int n, n2;               /* dofs, state size 2n */
	double T, omega;         /* period, base angular frequency */
	double *Phi;             /* monodromy n2 x n2, COLUMN-major */
	double _Complex *mu;      /* multipliers, sorted by f_hz then Re lambda */
	double _Complex *lambda;  /* exponents on the branch of the rule above */
	int *branch;             /* k*: lambda = Log(mu)/T + i k* omega */
	double *dominance;       /* energy share of harmonic k* in p (0..1) */
	double det;              /* det Phi(T) (may underflow: log_det holds it) */
	double log_det;          /* log|det Phi(T)| */
	int det_sign;            /* sign of det Phi(T): +1 in theory */
	double trA_int;          /* int_0^T tr A dt */
	double liouville_rel;    /* |det / exp(trA_int) - 1|, computed in logs; with unresolved
	                          * multipliers, the shortfall of the bound (0 if it holds) */
	int liouville_unresolved; /* multipliers below the resolution of Phi (see above) */
	double mu_tol;           /* |mu| = 1 within this (rule above) */
	double err_est;          /* gauss: estimated relative error of Phi(T); cvode: NAN */
	double max_abs_mu;
	dl_integ_stats stats;    /* gauss: steps = N, rhs_evals = evaluations of A(t), all runs */
	double secs_integ, secs_eig;  /* wall time: monodromy (all runs), eigen + modes */
} dl_floquet;

/* Monodromy, multipliers, exponents of L (needs its Fourier form).  F is
 * filled (free with dl_floquet_free, also after a failure).  Failures:
 * DL_ENUM for a singular M(t) (with the time), an integrator failure, the
 * gauss estimate not met within max_steps, or dgeev; DL_ENOMEM. */
int dl_floquet_compute(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, dl_err *e);
void dl_floquet_free(dl_floquet *F);

/* Index of the multiplier nearest mu0 (for the drift of theory-fixed ones). */
int dl_floquet_nearest(const dl_floquet *F, double _Complex mu0);

/* int_0^T tr A dt of L alone (the Liouville reference); DL_ENUM if M(t) is
 * singular somewhere on the quadrature grid. */
int dl_floquet_trace_integral(const dl_ltv *L, double *val, dl_err *e);

#endif
