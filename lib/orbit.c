/* orbit.c: see orbit.h. */
#include "orbit.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eig.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_multiroots.h>

/* The noise floor rule of the Newton loop (orbit.h): a residual below
 * FLOOR_TOL times the target that no longer halves is converged. */
#define FLOOR_TOL 10

/* max_i |f_i|: the scaled residual's size */
static double max_abs(const gsl_vector *f)
{
	double r = 0;
	for (size_t i = 0; i < f->size; i++)
		r = fmax(r, fabs(gsl_vector_get(f, i)));
	return r;
}

/* Largest sizes: y = (q, qd), the sensitivity S of y to (y(0), Tm). */
#define NY (2 * DL_MAX_DOF)
#define NP (NY + 1)

void dl_orbit_opts_default(dl_orbit_opts *o)
{
	memset(o, 0, sizeof *o);
	o->integ = (dl_integ_opts){.method = DL_CVODE_ADAMS, .rtol = 1e-12, .atol = 1e-15, .max_steps = 200000,
	                           .h_max = 0, .erk_table = -1};
	o->max_iter = 50;
	o->tol = 1e-9;
	o->accept = 1e-7;
	o->angle_scale = 1e-4;
}

/* The integrated state: u = (y, S), y = (q, qd) as lib/state.h carries it
 * (delta as delta_h = delta - delta0 in the 3-DOF model; the model copy
 * has delta0_rate = 0, so the map is the same at every t), S the 2n x
 * (2n+1) sensitivity of y to (y(0), Tm), row-major. */
typedef struct {
	const dl_model *m;
	const dl_orbit_opts *opts;
	dl_state_map map;
	int n, N;            /* ndof, 2 ndof */
	double Tm;
	double scale[NY];    /* natural size of each state component */
	double tscale;       /* of Tm */
	dl_err *e;
} shoot;

/* qdd and its Jacobians: M dqdd = -Jq dq - Jqd dqd + e_phi dTm */
static int accel_jac(const shoot *s, const double *q, const double *qd, double *qdd, double *Aq, double *Aqd,
                     double *ATm)
{
	int n = s->n, ipiv[DL_MAX_DOF];
	double Jq[DL_MAX_DOF * DL_MAX_DOF], Jqd[DL_MAX_DOF * DL_MAX_DOF], M[DL_MAX_DOF * DL_MAX_DOF], r[DL_MAX_DOF];
	double A[DL_MAX_DOF * DL_MAX_DOF], X[DL_MAX_DOF * NP];
	double Tin = s->Tm - s->opts->c_in * qd[0];  /* the drive's torque on the input */
	if (dl_model_accel(s->m, 0, q, qd, Tin, qdd, NULL) != 0)
		return -1;
	if (!Aq)
		return 0;
	dl_model_residual(s->m, 0, q, qd, qdd, Tin, r, Jq, Jqd, M);
	Jqd[0] += s->opts->c_in;  /* r_phi holds -Tin = -Tm + c_in dphi */
	/* M X = [-Jq | -Jqd | e_phi], column-major for LAPACK */
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++) {
			A[i + j * n] = M[i * n + j];
			X[i + j * n] = -Jq[i * n + j];
			X[i + (n + j) * n] = -Jqd[i * n + j];
		}
		X[i + 2 * n * n] = i == 0 ? 1 : 0;
	}
	if (dl_eig_solve(n, 2 * n + 1, A, X, ipiv) != 0)
		return -1;
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++) {
			Aq[i * n + j] = X[i + j * n];
			Aqd[i * n + j] = X[i + (n + j) * n];
		}
		ATm[i] = X[i + 2 * n * n];
	}
	return 0;
}

static int rhs(double t, const double *u, double *du, void *user)
{
	const shoot *s = user;
	int n = s->n, N = s->N, P = N + 1;
	double q[DL_MAX_DOF], qd[DL_MAX_DOF], qdd[DL_MAX_DOF], Aq[DL_MAX_DOF * DL_MAX_DOF], Aqd[DL_MAX_DOF * DL_MAX_DOF];
	double ATm[DL_MAX_DOF];
	(void)t;
	dl_state_unpack(&s->map, 0, u, q, qd);
	if (accel_jac(s, q, qd, qdd, Aq, Aqd, ATm) != 0)
		return 1;
	memcpy(du, u + n, n * sizeof *u);
	memcpy(du + n, qdd, n * sizeof *u);
	/* dS/dt = A S + [0 ... 0 | b] with A = [[0, I], [Aq, Aqd]], b = (0, ATm) */
	const double *S = u + N;
	double *dS = du + N;
	for (int j = 0; j < P; j++) {
		for (int i = 0; i < n; i++)
			dS[i * P + j] = S[(n + i) * P + j];
		for (int i = 0; i < n; i++) {
			double v = j == N ? ATm[i] : 0;
			for (int k = 0; k < n; k++)
				v += Aq[i * n + k] * S[k * P + j] + Aqd[i * n + k] * S[(n + k) * P + j];
			dS[(n + i) * P + j] = v;
		}
	}
	return 0;
}

/* Integrate one period from y0 with torque Tm; y(T) and S(T) out.  (The
 * residual alone, hybridsj's trial steps, could integrate the 2n states
 * without S: 20 % faster on a sweep, but its steps are not those of the
 * Jacobian's integration, and the mismatch moves Tm_req by 5e-9.) */
static int period(shoot *s, double T, const double *y0, double *yT, double *ST)
{
	int N = s->N, P = N + 1, nu = N + N * P;
	double u[NY + NY * NP];
	memcpy(u, y0, N * sizeof *u);
	memset(u + N, 0, N * P * sizeof *u);
	for (int i = 0; i < N; i++)
		u[N + i * P + i] = 1;
	dl_integ *it = dl_integ_alloc(nu, rhs, s, 0, u, &s->opts->integ, s->e);
	if (!it)
		return -1;
	int code = dl_integ_to_exact(it, T, u, s->e);
	dl_integ_free(it);
	if (code != DL_OK)
		return -1;
	memcpy(yT, u, N * sizeof *u);
	memcpy(ST, u + N, N * P * sizeof *u);
	return 0;
}

/* x (scaled unknowns) -> y0, Tm: x_i = y0_{i+1} / scale_{i+1}, x_{N-1} = Tm / tscale */
static void unpack(const shoot *s, const gsl_vector *x, double *y0)
{
	y0[0] = 0;
	for (int i = 1; i < s->N; i++)
		y0[i] = gsl_vector_get(x, i - 1) * s->scale[i];
}

typedef struct {
	shoot *s;
	double T;
} fparams;

static int fdf(const gsl_vector *x, void *par, gsl_vector *f, gsl_matrix *J)
{
	fparams *fp = par;
	shoot *s = fp->s;
	int N = s->N, P = N + 1;
	double y0[NY], yT[NY], ST[NY * NP];
	unpack(s, x, y0);
	s->Tm = gsl_vector_get(x, N - 1) * s->tscale;
	if (period(s, fp->T, y0, yT, ST) != 0)
		return GSL_EBADFUNC;
	for (int i = 0; i < N; i++) {
		double R = yT[i] - y0[i] - (i == 0 ? M_PI : 0);
		if (f)
			gsl_vector_set(f, i, R / s->scale[i]);
		if (J) {
			for (int j = 1; j < N; j++)  /* d/d y0_j, scaled */
				gsl_matrix_set(J, i, j - 1, (ST[i * P + j] - (i == j ? 1 : 0)) * s->scale[j] / s->scale[i]);
			gsl_matrix_set(J, i, N - 1, ST[i * P + N] * s->tscale / s->scale[i]);
		}
	}
	return GSL_SUCCESS;
}

static int f_only(const gsl_vector *x, void *par, gsl_vector *f) { return fdf(x, par, f, NULL); }
static int df_only(const gsl_vector *x, void *par, gsl_matrix *J)
{
	gsl_vector *f = gsl_vector_alloc(J->size1);
	int r = fdf(x, par, f, J);
	gsl_vector_free(f);
	return r;
}

int dl_orbit_find(const dl_model *m, double Omega, int ns, dl_orbit *o, dl_err *e)
{
	return dl_orbit_find_from(m, Omega, ns, NULL, NULL, o, e);
}

int dl_orbit_find_from(const dl_model *m, double Omega, int ns, const dl_orbit *guess, const dl_orbit_opts *opts,
                       dl_orbit *o, dl_err *e)
{
	dl_model mm = *m;
	dl_orbit_opts dflt;
	shoot s;
	fparams fp;
	int n = m->def->ndof, N = 2 * n, status, iter = 0;

	memset(o, 0, sizeof *o);
	if (!(Omega > 0) || ns < DL_ORBIT_MIN_SAMPLES)
		return dl_err_set(e, DL_EUSAGE, "orbit: Omega = %g must be positive and ns = %d >= %d", Omega, ns,
		                  DL_ORBIT_MIN_SAMPLES);
	if (!opts) {
		dl_orbit_opts_default(&dflt);
		opts = &dflt;
	}
	mm.p.delta0_rate = 0;
	s.m = &mm;
	s.opts = opts;
	dl_state_map_init(&s.map, &mm, 0);
	s.n = n;
	s.N = N;
	s.e = e;
	/* natural sizes: the angles' fluctuation, their rates at the 2 Omega beat */
	for (int i = 0; i < n; i++) {
		s.scale[i] = opts->angle_scale;
		s.scale[n + i] = opts->angle_scale * 2 * Omega;
	}
	s.scale[n] = Omega;  /* input speed */
	s.tscale = 1 + fabs((m->p.Dg + opts->c_in) * Omega - m->p.TLc);
	fp.s = &s;
	fp.T = M_PI / Omega;

	gsl_multiroot_function_fdf F = {f_only, df_only, fdf, (size_t)N, &fp};
	gsl_vector *x = gsl_vector_alloc(N);
	gsl_multiroot_fdfsolver *sol = gsl_multiroot_fdfsolver_alloc(gsl_multiroot_fdfsolver_hybridsj, N);
	int code = DL_OK;
	if (!x || !sol) {
		code = dl_err_set(e, DL_ENOMEM, "orbit: out of memory");
		goto out;
	}
	/* initial guess: the steady spin, twist at the static value */
	gsl_vector_set_zero(x);
	gsl_vector_set(x, n - 1, Omega / s.scale[n]);           /* phid(0) */
	gsl_vector_set(x, n - 2, m->p.twist0 / s.scale[n - 1]); /* twist(0), the last coordinate */
	gsl_vector_set(x, N - 1, ((m->p.Dg + opts->c_in) * Omega - m->p.TLc) / s.tscale);
	if (guess && guess->q && guess->n == n) {
		/* continuation: the neighbour's initial state, rates scaled by the
		 * speed ratio, and its torque */
		double k = Omega / guess->Omega, y0[NY];
		dl_state_pack(&s.map, 0, guess->q, guess->qd, y0);
		for (int i = 1; i < n; i++)
			gsl_vector_set(x, i - 1, y0[i] / s.scale[i]);
		for (int i = 0; i < n; i++)
			gsl_vector_set(x, n - 1 + i, k * y0[n + i] / s.scale[n + i]);
		gsl_vector_set(x, N - 1, guess->Tm / s.tscale);
	}
	if ((status = gsl_multiroot_fdfsolver_set(sol, &F, x)) != GSL_SUCCESS) {
		if (e && e->code == DL_OK)
			dl_err_set(e, DL_ENUM, "orbit: first period failed: %s", gsl_strerror(status));
		code = e ? e->code : DL_ENUM;
		goto out;
	}
	{
		double rlast = INFINITY;
		do {
			double r;
			iter++;
			status = gsl_multiroot_fdfsolver_iterate(sol);
			if (status)
				break;
			status = gsl_multiroot_test_residual(sol->f, opts->tol);
			/* at the integration's noise floor (orbit.h: floor): within
			 * FLOOR_TOL of the target and no longer halving, more
			 * iterations only wander in the noise (hybridsj would take
			 * ten of them to say "no progress") */
			r = max_abs(sol->f);
			if (status == GSL_CONTINUE && r < FLOOR_TOL * opts->tol && r > 0.5 * rlast)
				status = GSL_SUCCESS;
			rlast = r;
		} while (status == GSL_CONTINUE && iter < opts->max_iter);
	}
	{
		double rmax = max_abs(sol->f);
		o->residual = rmax;
		/* stalled at the noise floor, or at the iteration limit (orbit.h);
		 * or a trial step whose period failed (GSL_EBADFUNC: hybridsj keeps
		 * the last good x and f, so their residual is what we judge) */
		char why[600];
		snprintf(why, sizeof why, "%s", gsl_strerror(status));
		if (status == GSL_EBADFUNC && e && e->msg[0])
			snprintf(why, sizeof why, "a trial step's period failed: %s", e->msg);
		if ((status == GSL_ENOPROG || status == GSL_ENOPROGJ || status == GSL_CONTINUE || status == GSL_EBADFUNC) &&
		    rmax < opts->accept) {
			status = GSL_SUCCESS;
			if (e)
				dl_err_clear(e);
		}
		if (status != GSL_SUCCESS) {
			code = dl_err_set(e, DL_ENUM,
			                  "orbit at Omega = %g rad/s: Newton did not converge (%s) after %d iterations, "
			                  "scaled residual %.3g; near a resonance try a nearby speed",
			                  Omega, why, iter, rmax);
			goto out;
		}
	}
	o->iterations = iter;
	{	/* monodromy at the solution */
		double y0[NY], yT[NY], ST[NY * NP];
		int P = N + 1;
		unpack(&s, sol->x, y0);
		s.Tm = gsl_vector_get(sol->x, N - 1) * s.tscale;
		if (period(&s, fp.T, y0, yT, ST) != 0) {
			code = e ? e->code : DL_ENUM;
			goto out;
		}
		for (int i = 0; i < N; i++)
			for (int j = 0; j < N; j++)
				o->Phi[i * N + j] = ST[i * P + j];
	}
	o->n = n;
	o->ns = ns;
	o->Omega = Omega;
	o->T = fp.T;
	o->Tm = gsl_vector_get(sol->x, N - 1) * s.tscale;
	o->q = malloc(3 * (size_t)ns * n * sizeof *o->q);
	if (!o->q) {
		code = dl_err_set(e, DL_ENOMEM, "orbit: out of memory");
		goto out;
	}
	o->qd = o->q + (size_t)ns * n;
	o->qdd = o->qd + (size_t)ns * n;
	{	/* sample the orbit at t_j = j T / ns (with the sensitivity columns
		 * along: one right-hand side for both uses, cheap at n <= 3) */
		double y0[NY], uf[NY + NY * NP];
		int P = N + 1;
		unpack(&s, sol->x, y0);
		s.Tm = o->Tm;
		memcpy(uf, y0, N * sizeof *uf);
		memset(uf + N, 0, N * P * sizeof *uf);
		dl_integ *it = dl_integ_alloc(N + N * P, rhs, &s, 0, uf, &opts->integ, e);
		if (!it) {
			code = e ? e->code : DL_ENUM;
			goto out;
		}
		for (int j = 0; j < ns; j++) {
			double t = o->T * j / ns, q[DL_MAX_DOF], qd[DL_MAX_DOF];
			if (j > 0 && (code = dl_integ_to_exact(it, t, uf, e)) != DL_OK)
				break;
			dl_state_unpack(&s.map, 0, uf, q, qd);
			memcpy(o->q + j * n, q, n * sizeof *q);
			memcpy(o->qd + j * n, qd, n * sizeof *q);
			dl_model_accel(&mm, 0, q, qd, o->Tm, o->qdd + j * n, NULL);
		}
		dl_integ_free(it);
	}
out:
	if (sol)
		gsl_multiroot_fdfsolver_free(sol);
	if (x)
		gsl_vector_free(x);
	if (code != DL_OK)
		dl_orbit_free(o);
	return code;
}

int dl_orbit_predict(const dl_orbit *a, const dl_orbit *b, double Omega, dl_orbit *g, dl_err *e)
{
	int n = a->n, sec = b && b->q && b->n == n && b->Omega != a->Omega;
	double w = sec ? (Omega - a->Omega) / (a->Omega - b->Omega) : 0;
	if (!sec)
		b = a;  /* w (a - b) = 0: a's copy */
	memset(g, 0, sizeof *g);
	if (!(g->q = malloc(3 * (size_t)n * sizeof *g->q)))
		return dl_err_set(e, DL_ENOMEM, "orbit: out of memory");
	g->qd = g->q + n;
	g->qdd = g->qd + n;
	g->n = n;
	g->ns = 1;
	g->Omega = sec ? Omega : a->Omega;  /* without a secant, find_from scales a's rates */
	g->T = M_PI / g->Omega;
	g->Tm = a->Tm + w * (a->Tm - b->Tm);
	for (int i = 0; i < n; i++) {
		g->q[i] = a->q[i] + w * (a->q[i] - b->q[i]);
		g->qd[i] = a->qd[i] + w * (a->qd[i] - b->qd[i]);
		g->qdd[i] = 0;
	}
	return DL_OK;
}

void dl_orbit_free(dl_orbit *o)
{
	free(o->q);
	o->q = o->qd = o->qdd = NULL;
}

void dl_orbit_ltv(const dl_model *m, const dl_orbit *o, int j, double *M, double *C, double *K, double *resid)
{
	dl_model mm = *m;
	int n = o->n;
	double r[DL_MAX_DOF];
	mm.p.delta0_rate = 0;
	dl_model_residual(&mm, 0, o->q + j * n, o->qd + j * n, o->qdd + j * n, o->Tm, r, K, C, M);
	if (resid) {
		*resid = 0;
		for (int i = 0; i < n; i++)
			*resid = fmax(*resid, fabs(r[i]));
	}
}

int dl_orbit_multipliers(const dl_orbit *o, double _Complex *mu, double *speed_mu, double *max_mu, dl_err *e)
{
	int N = 2 * o->n, phase = -1, code;
	double A[4 * DL_MAX_DOF * DL_MAX_DOF] = {0};
	for (int i = 0; i < N; i++)  /* row-major -> column-major */
		for (int j = 0; j < N; j++)
			A[i + j * N] = o->Phi[i * N + j];
	if ((code = dl_eig_general(N, A, mu, NULL, e)) != DL_OK)
		return code;
	for (int i = 0; i < N; i++)
		if (phase < 0 || cabs(mu[i] - 1) < cabs(mu[phase] - 1))
			phase = i;
	*speed_mu = -HUGE_VAL;
	*max_mu = 0;
	for (int i = 0; i < N; i++) {
		if (i == phase)
			continue;
		if (fabs(cimag(mu[i])) <= DL_ORBIT_REAL_TOL * cabs(mu[i]) && creal(mu[i]) > *speed_mu)
			*speed_mu = creal(mu[i]);
		*max_mu = fmax(*max_mu, cabs(mu[i]));
	}
	return DL_OK;
}

typedef struct {
	const dl_model *m;
	const dl_orbit_opts *opts;
	dl_err *e;
	int failed;
} peak_ctx;

static double neg_torque(double W, void *user)
{
	peak_ctx *p = user;
	dl_orbit o;
	if (dl_orbit_find_from(p->m, W, DL_ORBIT_MIN_SAMPLES, NULL, p->opts, &o, p->e) != DL_OK) {
		p->failed = 1;
		return GSL_NAN;
	}
	dl_orbit_free(&o);
	return -(o.Tm + (p->opts ? p->opts->peak_slope * W : 0));
}

int dl_orbit_peak_torque(const dl_model *m, double W_lo, double W_hi, int ngrid, double *Tpk, double *Wpk,
                         dl_err *e)
{
	return dl_orbit_peak_torque_opts(m, NULL, W_lo, W_hi, ngrid, Tpk, Wpk, e);
}

int dl_orbit_peak_torque_opts(const dl_model *m, const dl_orbit_opts *opts, double W_lo, double W_hi, int ngrid,
                              double *Tpk, double *Wpk, dl_err *e)
{
	peak_ctx pc = {m, opts, e, 0};
	double best = -HUGE_VAL, Wb = W_lo, fb = 0, fl, fr;
	int kb = 0, code = DL_OK;

	if (ngrid < 3 || !(W_hi > W_lo) || !(W_lo > 0))
		return dl_err_set(e, DL_EUSAGE, "orbit peak: want 0 < W_lo < W_hi and ngrid >= 3");
	for (int k = 0; k < ngrid; k++) {
		double W = W_lo + (W_hi - W_lo) * k / (ngrid - 1), f = neg_torque(W, &pc);
		if (pc.failed)
			return dl_err_prefix(e, "torque-speed peak search");
		if (-f > best) {
			best = -f;
			kb = k;
			Wb = W;
			fb = f;
		}
	}
	*Tpk = best;
	*Wpk = Wb;
	if (kb == 0 || kb == ngrid - 1)
		return DL_OK;  /* the largest is at an end of the range */
	{
		double h = (W_hi - W_lo) / (ngrid - 1), a = Wb - h, b = Wb + h;
		gsl_function F = {neg_torque, &pc};
		gsl_min_fminimizer *s = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
		int status, it = 0;
		if (!s)
			return dl_err_set(e, DL_ENOMEM, "orbit peak: out of memory");
		fl = neg_torque(a, &pc);
		fr = neg_torque(b, &pc);
		if (pc.failed || gsl_min_fminimizer_set_with_values(s, &F, Wb, fb, a, fl, b, fr) != GSL_SUCCESS) {
			code = pc.failed ? (e ? e->code : DL_ENUM)
			                 : dl_err_set(e, DL_ENUM, "orbit peak: no bracket around %g rad/s", Wb);
			goto done;
		}
		do {
			it++;
			status = gsl_min_fminimizer_iterate(s);
			if (pc.failed) {
				code = e ? e->code : DL_ENUM;
				goto done;
			}
			if (status)
				break;
			status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(s), gsl_min_fminimizer_x_upper(s), 0,
			                               DL_ORBIT_PEAK_RTOL);
		} while (status == GSL_CONTINUE && it < DL_ORBIT_PEAK_MAX_ITER);
		*Wpk = gsl_min_fminimizer_x_minimum(s);
		*Tpk = -gsl_min_fminimizer_f_minimum(s);
	done:
		gsl_min_fminimizer_free(s);
	}
	return code;
}

int dl_orbit_capture(const double *W, const double *Treq, long n, double Tm, long *ipeak, double *W_cap)
{
	long ic = -1;
	*ipeak = 0;
	for (long i = 1; i < n; i++)
		if (Treq[i] > Treq[*ipeak])
			*ipeak = i;
	for (long i = 0; i < n && ic < 0; i++)
		if (Treq[i] >= Tm)
			ic = i;
	if (ic < 0)
		return DL_ORBIT_PASSES;
	if (ic == 0)
		return DL_ORBIT_BELOW_GRID;
	*W_cap = W[ic - 1] + (Tm - Treq[ic - 1]) / (Treq[ic] - Treq[ic - 1]) * (W[ic] - W[ic - 1]);
	return DL_ORBIT_CAPTURED;
}
