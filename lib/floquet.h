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
 * h |lambda|), and symmetric (its error expands in even powers of h, so
 * step doubling gives a clean estimate).  Its stages need no matrix
 * exponential (a Magnus scheme of the same order needs nested commutators
 * and an exponential of a badly scaled A: ||M^-1 K|| ~ 1e6 against ||I|| =
 * 1 for the driveline).  The second-order structure halves the solve:
 * with B = M^-1 K, D = M^-1 C at the nodes t + c_j h, the stage velocities
 * V_i (n x n2 each) solve the (s n) x (s n) system
 *     V_i + h sum_l a_il D_l V_l + h^2 sum_l (sum_j a_ij a_jl B_j) V_l
 *         = Yv - h sum_j a_ij B_j Yx,
 * stage positions X_i = Yx + h sum_l a_il V_l, and the step is
 *     Yx += h sum_i b_i V_i,   Yv -= h sum_i b_i (B_i X_i + D_i V_i),
 * exactly the collocation step of the first-order form (substitute X into
 * V; Hairer, Norsett & Wanner I, II.7; tableau Hairer & Wanner II, IV.5).
 *
 * Step count (gauss).  N0 = nsamp steps (the mode samples fall on step
 * ends), then Phi_N and Phi_{N/2}; the error of Phi_N is estimated as
 * |Phi_N - Phi_{N/2}| / (2^6 - 1) (Richardson: leading error term C h^6),
 * in the max norm of the balanced matrix diag(1, s) Phi diag(1, 1/s) (x
 * and x' blocks brought to one scale, s^2 = max|Phi_xv| / max|Phi_vx|:
 * multipliers are invariant under that similarity, entries are not)
 * relative to its largest entry.  N doubles until the estimate is <= rtol
 * (the fine result is returned, not the extrapolated one, so the estimate
 * bounds what is reported).  A non-asymptotic coarse result (h |lambda| >
 * 1 on an oscillating mode) differs at O(1) and forces a doubling.  No
 * half-period symmetry is used: for the damped systems here A(t + T/2) is
 * not similar to A(t) or to -A(-t) (time reversal flips the sign of C), so
 * Phi(T) is not a square of a half-period map in general.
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
 * u = 100 rtol, the monodromy's relative accuracy (for multipliers of one
 * modulus this is max(10 rel, u)).  A multiplier at or below 1e3 u max|mu|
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

/* Scheme names "gauss", "cvode"; parse returns 0 or -1. */
int dl_floquet_scheme_parse(const char *s, dl_floquet_scheme *sc);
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
