/* floquet.h: Floquet analysis of a periodic linear system (lib/ltv.h).
 *
 * First-order form, state s = (x, x'), size n2 = 2n:
 *     s' = A(t) s,   A = [ 0  I ; -M^-1 K  -M^-1 C ],   A(t + T) = A(t).
 * The monodromy matrix Phi(T) comes from integrating Phi' = A Phi, Phi(0) =
 * I: all n2 columns together, one ODE of size n2^2 (lib/integ.h), stopped
 * exactly at T (stop time, no interpolation).  Multipliers mu = eig Phi(T)
 * (dgeev, lib/eig.h).  Exponents lambda = Log(mu) / T + i k omega: the
 * logarithm fixes lambda only up to i k omega.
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
 * Liouville check: det Phi(T) = exp(int_0^T tr A dt), tr A = -tr(M^-1 C),
 * with the integral by the periodic trapezoidal rule (spectrally accurate
 * for smooth periodic integrands), doubled until it settles.
 */
#ifndef DL_FLOQUET_H
#define DL_FLOQUET_H


#include "err.h"
#include "integ.h"
#include "ltv.h"

typedef struct dl_floquet_opts {
	dl_integ_method method;  /* default cvode-adams */
	double rtol, atol;       /* default 1e-13, 1e-15 (Phi(0) = I: entries O(1)) */
	long max_steps;          /* between two samples; <= 0: integrator default */
	int nsamp;               /* samples of each mode's periodic part, power of 2, >= 8; default 64 */
} dl_floquet_opts;

void dl_floquet_opts_default(dl_floquet_opts *o);

typedef struct dl_floquet {
	int n, n2;               /* dofs, state size 2n */
	double T, omega;         /* period, base angular frequency */
	double *Phi;             /* monodromy n2 x n2, COLUMN-major */
	double _Complex *mu;      /* multipliers, sorted by f_hz then Re lambda */
	double _Complex *lambda;  /* exponents on the branch of the rule above */
	int *branch;             /* k*: lambda = Log(mu)/T + i k* omega */
	double *dominance;       /* energy share of harmonic k* in p (0..1) */
	double det;              /* det Phi(T) */
	double trA_int;          /* int_0^T tr A dt */
	double liouville_rel;    /* |det - exp(trA_int)| / exp(trA_int) */
	double max_abs_mu;
	dl_integ_stats stats;
	double secs_integ, secs_eig;  /* wall time: integration, eigen + modes */
} dl_floquet;

/* Monodromy, multipliers, exponents of L (needs its Fourier form).  F is
 * filled (free with dl_floquet_free, also after a failure).  Failures:
 * DL_ENUM for a singular M(t) (with the time), an integrator failure, or
 * dgeev; DL_ENOMEM. */
int dl_floquet_compute(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, dl_err *e);
void dl_floquet_free(dl_floquet *F);

/* Index of the multiplier nearest mu0 (for the drift of theory-fixed ones). */
int dl_floquet_nearest(const dl_floquet *F, double _Complex mu0);

/* int_0^T tr A dt of L alone (the Liouville reference); DL_ENUM if M(t) is
 * singular somewhere on the quadrature grid. */
int dl_floquet_trace_integral(const dl_ltv *L, double *val, dl_err *e);

#endif
