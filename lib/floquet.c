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
	o->method = DL_CVODE_ADAMS;  /* at 1e-13 ~4x fewer RHS calls than Verner 8(5,6) (docs/floquet.md) */
	o->rtol = 1e-13;
	o->atol = 1e-15;
	o->max_steps = 0;
	o->nsamp = 64;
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

/* tr A(t) = -tr(M^-1 C) at t; -1 when M(t) is singular. */
static int trace_at(const dl_ltv *L, double t, double *ent, double *Mc, double *Cc, int *ipiv, double *tr)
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
	for (int i = 0; i < n; i++)
		*tr -= Cc[i + i * n];
	return 0;
}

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
	for (long m = 16, have = 0; m <= 65536; m *= 2) {
		for (long j = have ? 1 : 0; j < m; j += have ? 2 : 1) {
			if (trace_at(L, T * j / m, ent, ent + DL_LTV_NENT(n), ent + DL_LTV_NENT(n) + n * n, ipiv, &tr) != 0) {
				code = dl_err_set(e, DL_ENUM, "M(t) is singular at t = %.9g (mass matrix must be invertible)", T * j / m);
				goto out;
			}
			sum += tr;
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

int dl_floquet_compute(const dl_ltv *L, const dl_floquet_opts *o, dl_floquet *F, dl_err *e)
{
	int n = L->n, n2 = 2 * n, ny = n2 * n2, ns = o->nsamp, code = DL_OK;
	rhs_ctx c = { 0 };
	dl_integ_opts io = { 0 };
	dl_integ *ig = NULL;
	double *Phis = NULL, *y0 = NULL, t0;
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
	F->Phi = malloc(ny * sizeof *F->Phi);
	F->mu = malloc(n2 * sizeof *F->mu);
	F->lambda = malloc(n2 * sizeof *F->lambda);
	F->branch = malloc(n2 * sizeof *F->branch);
	F->dominance = malloc(n2 * sizeof *F->dominance);
	Phis = malloc((size_t)ns * ny * sizeof *Phis);
	V = malloc(ny * sizeof *V);
	c.ent = malloc((DL_LTV_NENT(n) + n * n + n * n2) * sizeof *c.ent);
	c.ipiv = malloc(n * sizeof *c.ipiv);
	if (!F->Phi || !F->mu || !F->lambda || !F->branch || !F->dominance || !Phis || !V || !c.ent || !c.ipiv) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d monodromy", n2, n2);
		goto out;
	}
	c.L = L;
	c.n = n;
	c.Mc = c.ent + DL_LTV_NENT(n);
	c.R = c.Mc + n * n;
	c.t_singular = NAN;

	y0 = Phis;   /* Phi(t_0 = 0) = I */
	memset(y0, 0, ny * sizeof *y0);
	for (int i = 0; i < n2; i++)
		y0[i + i * n2] = 1;
	io.method = o->method;
	io.rtol = o->rtol;
	io.atol = o->atol;
	io.max_steps = o->max_steps;
	io.erk_table = -1;
	t0 = now();
	ig = dl_integ_alloc(ny, rhs, &c, 0, y0, &io, e);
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
	F->secs_integ = now() - t0;

	t0 = now();
	if ((code = dl_eig_general(n2, F->Phi, F->mu, V, e)) != DL_OK) {
		dl_err_prefix(e, "monodromy eigenvalues");
		goto out;
	}
	if ((code = modes(F, Phis, ns, V, e)) != DL_OK)
		goto out;
	if ((code = dl_eig_det(n2, F->Phi, &F->det, e)) != DL_OK)
		goto out;
	F->secs_eig = now() - t0;
	if ((code = dl_floquet_trace_integral(L, &F->trA_int, e)) != DL_OK)
		goto out;
	F->liouville_rel = fabs(F->det - exp(F->trA_int)) / exp(F->trA_int);
	sort_modes(F);
	F->max_abs_mu = 0;
	for (int j = 0; j < n2; j++)
		if (cabs(F->mu[j]) > F->max_abs_mu)
			F->max_abs_mu = cabs(F->mu[j]);
out:
	dl_integ_free(ig);
	free(Phis);
	free(V);
	free(c.ent);
	free(c.ipiv);
	return code;
}
