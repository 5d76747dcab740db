/* floquet.c: see floquet.h. */
#include "floquet.h"   /* before <complex.h>: integ.h names a parameter I */

#include <complex.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eig.h"
#include "fft.h"

void dl_floquet_opts_default(dl_floquet_opts *o)
{
	memset(o, 0, sizeof *o);
	o->scheme = DL_FLOQ_GAUSS;
	o->method = DL_CVODE_ADAMS;  /* at 1e-13 ~4x fewer RHS calls than Verner 8(5,6) (docs/floquet.md) */
	o->rtol = 1e-13;
	o->atol = 1e-15;
	o->max_steps = 0;
	o->tol = 1e-12;
	o->nsamp = 64;
}

const char *const dl_floquet_scheme_names[] = { [DL_FLOQ_GAUSS] = "gauss", [DL_FLOQ_CVODE] = "cvode", NULL };

const char *dl_floquet_scheme_name(dl_floquet_scheme sc)
{
	return (unsigned)sc <= DL_FLOQ_CVODE ? dl_floquet_scheme_names[sc] : "?";
}

int dl_floquet_mode_samples(double omega, double f_max_hz)
{
	int ns = 64;
	while (ns * omega < 8 * M_PI * f_max_hz && ns < 1 << 16)
		ns *= 2;
	return ns;
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Right-hand side of Phi' = A(t) Phi, Phi column-major n2 x n2: column j is
 * (x_j, v_j); x_j' = v_j, v_j' = -M^-1 (K x_j + C v_j). */
typedef struct rhs_ctx {
	const dl_ltv *L;
	int n;
	double *ent, *Mc, *R;  /* entries at t; M column-major; K x + C v, n x 2n column-major */
	int *ipiv;
	double t_singular;     /* NAN unless M(t) was singular */
} rhs_ctx;

static int rhs(double t, const double *y, double *yd, void *user)
{
	rhs_ctx *c = user;
	int n = c->n, n2 = 2 * n;
	const double *M = c->ent, *C = c->ent + DL_LTV_OFF(1, n), *K = c->ent + DL_LTV_OFF(2, n);

	dl_ltv_eval(c->L, t, c->ent);
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			c->Mc[i + j * n] = M[i * n + j];      /* row-major stream -> column-major LAPACK */
	for (int j = 0; j < n2; j++) {
		const double *x = y + j * n2, *v = x + n;
		double *r = c->R + j * n;
		for (int i = 0; i < n; i++) {
			double s = 0;
			for (int k = 0; k < n; k++)
				s += K[i * n + k] * x[k] + C[i * n + k] * v[k];
			r[i] = s;
		}
	}
	if (dl_eig_solve(n, n2, c->Mc, c->R, c->ipiv) != 0) {
		c->t_singular = t;
		return -1;
	}
	for (int j = 0; j < n2; j++) {
		memcpy(yd + j * n2, y + j * n2 + n, n * sizeof *yd);
		for (int i = 0; i < n; i++)
			yd[j * n2 + n + i] = -c->R[j * n + i];
	}
	return 0;
}

/* tr A(t) = -tr(M^-1 C) at t, and sign and log|.| of det M(t) from the
 * same LU; -1 when M(t) is singular. */
static int trace_at(const dl_ltv *L, double t, double *ent, double *Mc, double *Cc, int *ipiv, double *tr,
                    int *dsign, double *dlog)
{
	int n = L->n;
	dl_ltv_eval(L, t, ent);
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			Mc[i + j * n] = ent[i * n + j];
			Cc[i + j * n] = ent[DL_LTV_OFF(1, n) + i * n + j];
		}
	if (dl_eig_solve(n, n, Mc, Cc, ipiv) != 0)
		return -1;
	*tr = 0;
	*dsign = 1;
	*dlog = 0;
	for (int i = 0; i < n; i++) {
		double u = Mc[i + i * n];  /* LU's diagonal; ipiv[i] != i + 1 is a row swap */
		*tr -= Cc[i + i * n];
		*dsign *= (u < 0 ? -1 : 1) * (ipiv[i] != i + 1 ? -1 : 1);
		*dlog += log(fabs(u));
	}
	return 0;
}

/* det M(t) this far below its largest on the grid (relative, in log) is
 * singular to working precision. */
#define DET_LOG_FLOOR (-30.0)

int dl_floquet_trace_integral(const dl_ltv *L, double *val, dl_err *e)
{
	int n = L->n;
	double T = dl_ltv_period(L), prev = NAN, sum = 0, tr;
	double *ent = malloc((DL_LTV_NENT(n) + 2 * n * n) * sizeof *ent);
	int *ipiv = malloc(n * sizeof *ipiv), code = DL_OK;

	if (!ent || !ipiv) {
		free(ent);
		free(ipiv);
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	}
	/* Periodic trapezoid on m points, m doubling (reusing the old points)
	 * until two estimates agree to a few ulps or m = 2^16. */
	int sign0 = 0, dsign;
	double dlog, dmax = -HUGE_VAL, dmin = HUGE_VAL, tmin = 0;
	for (long m = 16, have = 0; m <= 65536; m *= 2) {
		for (long j = have ? 1 : 0; j < m; j += have ? 2 : 1) {
			double t = T * j / m;
			if (trace_at(L, t, ent, ent + DL_LTV_NENT(n), ent + DL_LTV_NENT(n) + n * n, ipiv, &tr, &dsign, &dlog) != 0) {
				code = dl_err_set(e, DL_ENUM, "M(t) is singular at t = %.9g (mass matrix must be invertible)", t);
				goto out;
			}
			/* det M(t) is continuous: a change of sign means a zero in between */
			if (!sign0)
				sign0 = dsign;
			else if (dsign != sign0) {
				code = dl_err_set(e, DL_ENUM, "M(t) is singular within the period: det M(t) changes sign by t = %.9g "
				                  "(of T = %.9g; the mass matrix must stay invertible)", t, T);
				goto out;
			}
			dmax = fmax(dmax, dlog);
			if (dlog < dmin)
				dmin = dlog, tmin = t;
			sum += tr;
		}
		if (dmin - dmax < DET_LOG_FLOOR) {
			code = dl_err_set(e, DL_ENUM, "M(t) is singular to working precision near t = %.9g: |det M| is e^%.0f "
			                  "of its largest over the period", tmin, dmin - dmax);
			goto out;
		}
		have = 1;
		*val = sum * T / m;
		if (fabs(*val - prev) <= 8 * DBL_EPSILON * (fabs(*val) + 1e-300) || *val == prev)
			break;
		prev = *val;
	}
out:
	free(ent);
	free(ipiv);
	return code;
}

void dl_floquet_free(dl_floquet *F)
{
	free(F->Phi);
	free(F->mu);
	free(F->lambda);
	free(F->branch);
	free(F->dominance);
	memset(F, 0, sizeof *F);
}

int dl_floquet_nearest(const dl_floquet *F, double complex mu0)
{
	int best = 0;
	for (int j = 1; j < F->n2; j++)
		if (cabs(F->mu[j] - mu0) < cabs(F->mu[best] - mu0))
			best = j;
	return best;
}

/* Branch and dominance of each mode from Phi(t_m), m < ns (column-major). */
static int modes(dl_floquet *F, const double *Phis, int ns, const double complex *V, dl_err *e)
{
	int n = F->n, n2 = F->n2, nk = ns / 2 + 1;
	double *E = malloc(ns * sizeof *E);
	double complex *p = malloc((size_t)n * ns * sizeof *p), *Z = malloc((size_t)ns * sizeof *Z);
	dl_fft *f = dl_fft_alloc(ns, DL_FFT_FORWARD, 0, e);
	int code = DL_OK;

	if (!E || !p || !Z || !f) {
		code = f ? dl_err_set(e, DL_ENOMEM, "out of memory") : (e ? e->code : DL_ENOMEM);
		goto out;
	}
	for (int j = 0; j < n2; j++) {
		double complex l0 = clog(F->mu[j]) / F->T;
		double tot = 0, emax = 0;
		int kbest = 0;
		const double complex *v = V + (size_t)j * n2;
		for (int m = 0; m < ns; m++) {
			const double *P = Phis + (size_t)m * n2 * n2;
			double complex w = cexp(-l0 * (F->T * m / ns));
			for (int i = 0; i < n; i++) {
				double complex s = 0;
				for (int k = 0; k < n2; k++)
					s += P[i + k * n2] * v[k];
				p[(size_t)i * ns + m] = w * s;
			}
		}
		for (int k = 0; k < ns; k++)
			E[k] = 0;
		for (int i = 0; i < n; i++) {
			double *x = dl_fft_real(f), *X = dl_fft_cplx(f);
			/* Z_k = DFT(Re p)_k + i DFT(Im p)_k; negative k from Hermitian symmetry */
			for (int part = 0; part < 2; part++) {
				for (int m = 0; m < ns; m++)
					x[m] = part ? cimag(p[(size_t)i * ns + m]) : creal(p[(size_t)i * ns + m]);
				dl_fft_exec(f);
				for (int k = 0; k < nk; k++) {
					double complex A = X[2 * k] + I * X[2 * k + 1];
					double complex u = part ? I : 1;
					if (part == 0) {
						Z[k] = A;
						if (k > 0 && k < ns - k)
							Z[ns - k] = conj(A);
					} else {
						Z[k] += u * A;
						if (k > 0 && k < ns - k)
							Z[ns - k] += u * conj(A);
					}
				}
			}
			for (int k = 0; k < ns; k++)
				E[k] += creal(Z[k] * conj(Z[k]));
		}
		for (int k = 0; k < ns; k++) {
			tot += E[k];
			if (E[k] > emax)
				emax = E[k];
		}
		/* candidates within 1e-8 of the maximum: smallest |Im lambda|, then Im >= 0 */
		double bestim = INFINITY;
		for (int k = 0; k < ns; k++) {
			int ks = k <= ns / 2 ? k : k - ns;   /* signed harmonic */
			if (E[k] < emax * (1 - 1e-8))
				continue;
			double im = cimag(l0) + ks * F->omega;
			if (fabs(im) < fabs(bestim) * (1 - 1e-12) || (fabs(fabs(im) - fabs(bestim)) <= 1e-12 * fabs(im) && im > bestim)) {
				bestim = im;
				kbest = ks;
			}
		}
		F->branch[j] = kbest;
		F->lambda[j] = l0 + I * kbest * F->omega;
		F->dominance[j] = tot > 0 ? E[(kbest + ns) % ns] / tot : 0;
	}
out:
	dl_fft_free(f);
	free(E);
	free(p);
	free(Z);
	return code;
}

static const dl_floquet *sort_F;
static int cmp_idx(const void *a, const void *b)
{
	int i = *(const int *)a, j = *(const int *)b;
	double fi = cimag(sort_F->lambda[i]), fj = cimag(sort_F->lambda[j]);
	if (fi != fj)
		return fi < fj ? -1 : 1;
	fi = creal(sort_F->lambda[i]);
	fj = creal(sort_F->lambda[j]);
	return fi < fj ? -1 : fi > fj;
}

static void sort_modes(dl_floquet *F)
{
	int n2 = F->n2, *idx = malloc(n2 * sizeof *idx);
	double complex *mu = malloc(2 * n2 * sizeof *mu);
	double *dom = malloc(n2 * sizeof *dom);
	int *br = malloc(n2 * sizeof *br);
	if (!idx || !mu || !dom || !br)
		goto out;   /* unsorted is still correct */
	for (int j = 0; j < n2; j++)
		idx[j] = j;
	sort_F = F;
	qsort(idx, n2, sizeof *idx, cmp_idx);
	for (int j = 0; j < n2; j++) {
		mu[j] = F->mu[idx[j]];
		mu[n2 + j] = F->lambda[idx[j]];
		dom[j] = F->dominance[idx[j]];
		br[j] = F->branch[idx[j]];
	}
	memcpy(F->mu, mu, n2 * sizeof *mu);
	memcpy(F->lambda, mu + n2, n2 * sizeof *mu);
	memcpy(F->dominance, dom, n2 * sizeof *dom);
	memcpy(F->branch, br, n2 * sizeof *br);
out:
	free(idx);
	free(mu);
	free(dom);
	free(br);
}

/* ---- the gauss scheme (floquet.h: the step, the step count) ---- */

/* Gauss-Legendre collocation, 3 stages, order 6: nodes c = 1/2 -+ sqrt(15)/10,
 * 1/2 and the collocation tableau (Hairer & Wanner II, Table IV.5.2). */
enum { GS = 3 };
#define SQRT15 3.8729833462074168852
static const double gl_c[GS] = { 0.5 - SQRT15 / 10, 0.5, 0.5 + SQRT15 / 10 };
static const double gl_b[GS] = { 5.0 / 18, 4.0 / 9, 5.0 / 18 };
static const double gl_a[GS][GS] = {
	{ 5.0 / 36, 2.0 / 9 - SQRT15 / 15, 5.0 / 36 - SQRT15 / 30 },
	{ 5.0 / 36 + SQRT15 / 24, 2.0 / 9, 5.0 / 36 - SQRT15 / 24 },
	{ 5.0 / 36 + SQRT15 / 30, 2.0 / 9 + SQRT15 / 15, 5.0 / 36 },
};
#define GAUSS_ORDER 6
#define GAUSS_MAX_STEPS (1L << 20)   /* per period, default: ~3 s of steps for 3 dofs */

typedef struct gauss {
	const dl_ltv *L;
	int n, n2;
	double *ent;       /* entries at a node */
	double *G, *R;     /* the stage system (GS n)^2 and its right-hand sides / stage accelerations, GS n x n2 */
	double *Z;         /* n x n2: Yx + h c_i Yv */
	int *ipiv;         /* GS n */
	double aa[GS][GS], ba[GS];  /* (a a)_ij, (b^T a)_j */
	long nevals;
	double t_fail;     /* start of the step whose stage system was singular */
} gauss;

static void gauss_free(gauss *g)
{
	free(g->ent);
	free(g->ipiv);
}

static int gauss_alloc(gauss *g, const dl_ltv *L)
{
	int n = L->n, n2 = 2 * n, sn = GS * n;
	memset(g, 0, sizeof *g);
	g->L = L;
	g->n = n;
	g->n2 = n2;
	g->ent = malloc((DL_LTV_NENT(n) + (size_t)sn * sn + (size_t)sn * n2 + (size_t)n * n2) * sizeof *g->ent);
	g->ipiv = malloc(sn * sizeof *g->ipiv);
	if (!g->ent || !g->ipiv) {
		gauss_free(g);
		return -1;
	}
	g->G = g->ent + DL_LTV_NENT(n);
	g->R = g->G + (size_t)sn * sn;
	g->Z = g->R + (size_t)sn * n2;
	for (int i = 0; i < GS; i++)
		for (int j = 0; j < GS; j++) {
			g->aa[i][j] = 0;
			for (int l = 0; l < GS; l++)
				g->aa[i][j] += gl_a[i][l] * gl_a[l][j];
		}
	for (int j = 0; j < GS; j++) {
		g->ba[j] = 0;
		for (int i = 0; i < GS; i++)
			g->ba[j] += gl_b[i] * gl_a[i][j];
	}
	return 0;
}

/* One step from t to t + h of Y = (Yx; Yv), n2 x n2 column-major, in place
 * (the stage system of floquet.h; R holds the right-hand sides, then the
 * stage accelerations Z).  -1: the stage system is singular. */
static int gauss_step(gauss *g, double t, double h, double *Y)
{
	int n = g->n, n2 = g->n2, sn = GS * n;
	const double *M = g->ent, *C = g->ent + DL_LTV_OFF(1, n), *K = g->ent + DL_LTV_OFF(2, n);
	double *G = g->G, *R = g->R, *Z = g->Z;

	for (int i = 0; i < GS; i++) {
		dl_ltv_eval(g->L, t + gl_c[i] * h, g->ent);
		g->nevals++;
		/* block row i: G_ij = delta_ij M_i + h a_ij C_i + h^2 (a a)_ij K_i (row-major entries) */
		for (int j = 0; j < GS; j++) {
			double ha = h * gl_a[i][j], hha = h * h * g->aa[i][j];
			for (int c = 0; c < n; c++)
				for (int r = 0; r < n; r++)
					G[(i * n + r) + (size_t)(j * n + c) * sn] =
						(i == j ? M[r * n + c] : 0) + ha * C[r * n + c] + hha * K[r * n + c];
		}
		/* R_i = -(C_i Yv + K_i (Yx + h c_i Yv)) */
		for (int c = 0; c < n2; c++)
			for (int r = 0; r < n; r++)
				Z[r + c * n] = Y[r + c * n2] + h * gl_c[i] * Y[n + r + c * n2];
		for (int c = 0; c < n2; c++)
			for (int r = 0; r < n; r++) {
				double s = 0;
				for (int k = 0; k < n; k++)
					s += C[r * n + k] * Y[n + k + c * n2] + K[r * n + k] * Z[k + c * n];
				R[(i * n + r) + (size_t)c * sn] = -s;
			}
	}
	if (dl_eig_solve(sn, n2, G, R, g->ipiv) != 0)
		return -1;
	/* Yx += h Yv + h^2 sum_j (b^T a)_j Z_j;  Yv += h sum_i b_i Z_i */
	for (int c = 0; c < n2; c++)
		for (int r = 0; r < n; r++) {
			double sx = 0, sv = 0;
			for (int i = 0; i < GS; i++) {
				double acc = R[(i * n + r) + (size_t)c * sn];
				sx += g->ba[i] * acc;
				sv += gl_b[i] * acc;
			}
			Y[r + c * n2] += h * (Y[n + r + c * n2] + h * sx);
			Y[n + r + c * n2] += h * sv;
		}
	return 0;
}

/* Phi(T) into P in N steps from Phi(0) = I; with Phis, the samples Phi(m T
 * / ns), m = 1..ns-1, at every (N / ns)-th step end (ns divides N). */
static int gauss_run(gauss *g, double T, long N, double *Phis, int ns, double *P)
{
	int n2 = g->n2, ny = n2 * n2, rc;
	long every = Phis ? N / ns : 0;
	double h = T / N;
	memset(P, 0, ny * sizeof *P);
	for (int i = 0; i < n2; i++)
		P[i + i * n2] = 1;
	for (long k = 0; k < N; k++) {
		if ((rc = gauss_step(g, T * k / N, h, P)) != 0) {   /* t_k = T k / N: computed, not accumulated */
			g->t_fail = T * k / N;
			return rc;
		}
		if (Phis && (k + 1) % every == 0 && (k + 1) / every < ns)
			memcpy(Phis + (size_t)((k + 1) / every) * ny, P, ny * sizeof *P);
	}
	return 0;
}

/* max|S^-1 (P - Q) S| / max|S^-1 P S|, S = diag(1 (x), s (x')), s^2 =
 * max|P_vx| / max|P_xv| (the balancing of floquet.h). */
static double balanced_diff(int n, const double *P, const double *Q)
{
	int n2 = 2 * n;
	double xv = 0, vx = 0, s = 1, num = 0, den = 0;
	for (int c = 0; c < n; c++)
		for (int r = 0; r < n; r++) {
			xv = fmax(xv, fabs(P[r + (n + c) * n2]));
			vx = fmax(vx, fabs(P[n + r + c * n2]));
		}
	if (xv > 0 && vx > 0)
		s = sqrt(vx / xv);
	for (int c = 0; c < n2; c++)
		for (int r = 0; r < n2; r++) {
			double w = (c >= n ? s : 1) / (r >= n ? s : 1);
			num = fmax(num, w * fabs(P[r + c * n2] - Q[r + c * n2]));
			den = fmax(den, w * fabs(P[r + c * n2]));
		}
	return den > 0 ? num / den : INFINITY;
}

static int gauss_error(double t, dl_err *e)
{
	return dl_err_set(e, DL_ENUM, "the Gauss stage system is singular in the step from t = %.9g "
	                  "(M(t) singular or nearly so there?)", t);
}

/* Phi_N extrapolated with Phi_{N/2}: E = P + (P - Q) / (2^6 - 1), into E. */
static void extrapolate(int ny, const double *P, const double *Q, double *E)
{
	for (int i = 0; i < ny; i++)
		E[i] = P[i] + (P[i] - Q[i]) / ((1 << GAUSS_ORDER) - 1);
}

static int monodromy_gauss(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, double *Phis, dl_err *e)
{
	int ny = F->n2 * F->n2, ns = o->nsamp, rc = 0, code = DL_OK;
	long N = ns, nmax = o->max_steps > 0 ? o->max_steps : GAUSS_MAX_STEPS;
	double *P = malloc(4 * ny * sizeof *P), *P2 = P + ny, *P4 = P2 + ny, *E2 = P4 + ny;   /* Phi_N, Phi_N/2, Phi_N/4 */
	gauss g;

	if (!P || gauss_alloc(&g, L) != 0) {
		free(P);
		return dl_err_set(e, DL_ENOMEM, "out of memory for the Gauss scheme");
	}
	if ((rc = gauss_run(&g, F->T, N, Phis, ns, P)) != 0 || (rc = gauss_run(&g, F->T, N / 2, NULL, ns, P2)) != 0 ||
	    (rc = gauss_run(&g, F->T, N / 4, NULL, ns, P4)) != 0)
		goto out;
	int asymptotic = 0;
	for (double prev = INFINITY;; prev = F->err_est) {
		extrapolate(ny, P, P2, F->Phi);
		extrapolate(ny, P2, P4, E2);
		F->err_est = balanced_diff(F->n, F->Phi, E2) / ((1 << (GAUSS_ORDER + 2)) - 1);
		if (F->err_est <= o->tol)
			break;
		/* the rounding floor: after a fall by 2^6 or more (the asymptotic
		 * regime, 2^8 expected), a doubling that does not halve the
		 * estimate only adds rounding; keep this result and its estimate */
		if (asymptotic && F->err_est > prev / 2)
			break;
		asymptotic = asymptotic || F->err_est <= prev / (1 << GAUSS_ORDER);
		if (!isfinite(F->err_est) || 2 * N > nmax) {
			code = dl_err_set(e, DL_ENUM, "%s: estimated error %.3g of Phi(T) above the tolerance %.3g at %ld steps "
			                  "per period", isfinite(F->err_est) ? "no convergence" : "Phi(T) not finite", F->err_est,
			                  o->tol, N);
			goto out;
		}
		memcpy(P4, P2, ny * sizeof *P);
		memcpy(P2, P, ny * sizeof *P);
		N *= 2;
		if ((rc = gauss_run(&g, F->T, N, Phis, ns, P)) != 0)
			goto out;
	}
	F->stats.steps = N;
	F->stats.rhs_evals = g.nevals;
out:
	if (rc != 0)
		code = gauss_error(g.t_fail, e);
	gauss_free(&g);
	free(P);
	return code;
}

/* ---- the cvode scheme ---- */

static int monodromy_cvode(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, double *Phis, dl_err *e)
{
	int n = L->n, n2 = 2 * n, ny = n2 * n2, ns = o->nsamp, code = DL_OK;
	rhs_ctx c = { 0 };
	dl_integ_opts io = { 0 };
	dl_integ *ig = NULL;

	c.ent = malloc((DL_LTV_NENT(n) + n * n + n * n2) * sizeof *c.ent);
	c.ipiv = malloc(n * sizeof *c.ipiv);
	if (!c.ent || !c.ipiv) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d monodromy", n2, n2);
		goto out;
	}
	c.L = L;
	c.n = n;
	c.Mc = c.ent + DL_LTV_NENT(n);
	c.R = c.Mc + n * n;
	c.t_singular = NAN;
	io.method = o->method;
	io.rtol = o->rtol;
	io.atol = o->atol;
	io.max_steps = o->max_steps;
	io.erk_table = -1;
	ig = dl_integ_alloc(ny, rhs, &c, 0, Phis, &io, e);   /* Phis[0] = Phi(0) = I */
	if (!ig) {
		code = e ? e->code : DL_ENUM;
		goto out;
	}
	/* The samples come from the integrator's interpolant; it never steps
	 * past T (one stop time), and the last call lands on T exactly.
	 * (Exact stops at all 64 samples cost 1.5x the steps.) */
	if ((code = dl_integ_set_stop(ig, F->T, e)) != DL_OK)
		goto out;
	for (int m = 1; m <= ns; m++) {
		double tm = m < ns ? F->T * m / ns : F->T;
		if ((code = dl_integ_to(ig, tm, m < ns ? Phis + (size_t)m * ny : F->Phi, e)) != DL_OK) {
			if (!isnan(c.t_singular))
				code = dl_err_set(e, DL_ENUM, "M(t) is singular at t = %.9g: the mass matrix must be invertible",
				                  c.t_singular);
			goto out;
		}
	}
	dl_integ_get_stats(ig, &F->stats);
out:
	dl_integ_free(ig);
	free(c.ent);
	free(c.ipiv);
	return code;
}

/* The Liouville check of floquet.h for a monodromy of relative accuracy u:
 * log_det, liouville_rel, liouville_unresolved, mu_tol (needs Phi, mu,
 * max_abs_mu, trA_int). */
static int liouville(double u, dl_floquet *F, dl_err *e)
{
	int n2 = F->n2, code;
	double thr = 1e3 * u * F->max_abs_mu, S = 0, sum_res = 0;

	if ((code = dl_eig_logdet(n2, F->Phi, &F->log_det, &F->det_sign, e)) != DL_OK)
		return code;
	F->det = F->det_sign * exp(F->log_det);
	F->liouville_unresolved = 0;
	for (int j = 0; j < n2; j++) {
		double a = cabs(F->mu[j]);
		if (a <= thr)
			F->liouville_unresolved++;
		else {
			S += F->max_abs_mu / a;
			sum_res += log(a);
		}
	}
	if (F->liouville_unresolved == 0) {
		double d = F->log_det - F->trA_int;
		F->liouville_rel = F->det_sign > 0 ? fabs(expm1(d)) : 1 + exp(d);   /* |-e^d - 1| for det < 0 */
	} else {
		double v = F->trA_int - (sum_res + F->liouville_unresolved * log(thr));
		F->liouville_rel = v > 0 ? expm1(v) : 0;
	}
	F->mu_tol = fmax(S > 0 ? 10 * n2 * F->liouville_rel / S : 10 * F->liouville_rel, u);
	return DL_OK;
}

int dl_floquet_compute(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, dl_err *e)
{
	int n = L->n, n2 = 2 * n, ny = n2 * n2, ns = o->nsamp, code = DL_OK;
	double *Phis = NULL, t0;
	double complex *V = NULL;

	memset(F, 0, sizeof *F);
	if (L->order < 0)
		return dl_err_set(e, DL_EDATA, "the system has no Fourier form to evaluate");
	if (ns < 8 || (ns & (ns - 1)))
		return dl_err_set(e, DL_EUSAGE, "%d mode samples: want a power of 2, at least 8", ns);
	F->n = n;
	F->n2 = n2;
	F->omega = L->omega;
	F->T = dl_ltv_period(L);
	F->err_est = NAN;
	F->Phi = malloc(ny * sizeof *F->Phi);
	F->mu = malloc(n2 * sizeof *F->mu);
	F->lambda = malloc(n2 * sizeof *F->lambda);
	F->branch = malloc(n2 * sizeof *F->branch);
	F->dominance = malloc(n2 * sizeof *F->dominance);
	Phis = malloc((size_t)ns * ny * sizeof *Phis);
	V = malloc(ny * sizeof *V);
	if (!F->Phi || !F->mu || !F->lambda || !F->branch || !F->dominance || !Phis || !V) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d monodromy", n2, n2);
		goto out;
	}
	memset(Phis, 0, ny * sizeof *Phis);   /* Phis[0] = Phi(0) = I */
	for (int i = 0; i < n2; i++)
		Phis[i + i * n2] = 1;

	/* first: it also finds a singular M(t) before any stepping */
	if ((code = dl_floquet_trace_integral(L, &F->trA_int, e)) != DL_OK)
		goto out;
	t0 = now();
	code = o->scheme == DL_FLOQ_CVODE ? monodromy_cvode(L, o, F, Phis, e) : monodromy_gauss(L, o, F, Phis, e);
	if (code != DL_OK)
		goto out;
	F->secs_integ = now() - t0;

	t0 = now();
	if ((code = dl_eig_general(n2, F->Phi, F->mu, V, e)) != DL_OK) {
		dl_err_prefix(e, "monodromy eigenvalues");
		goto out;
	}
	if ((code = modes(F, Phis, ns, V, e)) != DL_OK)
		goto out;
	F->secs_eig = now() - t0;
	F->max_abs_mu = 0;
	for (int j = 0; j < n2; j++)
		if (cabs(F->mu[j]) > F->max_abs_mu)
			F->max_abs_mu = cabs(F->mu[j]);
	/* the monodromy's accuracy: cvode's global error ~ 100 rtol (local control), gauss's estimate is global */
	if ((code = liouville(o->scheme == DL_FLOQ_CVODE ? 100 * o->rtol : 10 * fmax(o->tol, F->err_est), F, e)) != DL_OK)
		goto out;
	sort_modes(F);
out:
	free(Phis);
	free(V);
	return code;
}
