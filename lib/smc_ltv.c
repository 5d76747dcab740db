/* smc_ltv.c: see smc_ltv.h. */
#include "smc_ltv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drive.h"
#include "drive_ltv.h"
#include "eig.h"
#include "mat.h"
#include "num.h"

#define MAXN DL_LTV_MAXDOF
#define MAXX (2 * MAXN)
#define MAXM 4  /* inputs handled here: the drives have one */

/* From the entry vector v (row-major M C K f) and B (row-major n x m):
 * A, B, F of the first-order form, column-major. */
static int first_order(int n, int m, const double *v, const double *Bv, double *A, double *B, double *F, double t,
                       dl_err *e)
{
	int nx = 2 * n, nr = 2 * n + 1 + m, ipiv[MAXN];
	double Mc[MAXN * MAXN], X[MAXN * (2 * MAXN + 1 + MAXM)];
	/* M X = [K C f B], column-major */
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			Mc[i + j * n] = v[DL_LTV_OFF(DL_LTV_M, n) + i * n + j];
			X[i + j * n] = v[DL_LTV_OFF(DL_LTV_K, n) + i * n + j];
			X[i + (n + j) * n] = v[DL_LTV_OFF(DL_LTV_C, n) + i * n + j];
		}
	for (int i = 0; i < n; i++) {
		X[i + 2 * n * n] = v[DL_LTV_OFF(DL_LTV_F, n) + i];
		for (int k = 0; k < m; k++)
			X[i + (2 * n + 1 + k) * n] = Bv[i * m + k];
	}
	if (dl_eig_solve(n, nr, Mc, X, ipiv) != 0)
		return dl_err_set(e, DL_ENUM, "M(t) is singular at t = %.9g s", t);
	if (A) {
		memset(A, 0, (size_t)nx * nx * sizeof *A);
		for (int i = 0; i < n; i++) {
			A[i + (n + i) * nx] = 1;
			for (int j = 0; j < n; j++) {
				A[n + i + j * nx] = -X[i + j * n];
				A[n + i + (n + j) * nx] = -X[i + (n + j) * n];
			}
		}
	}
	if (B) {
		memset(B, 0, (size_t)nx * m * sizeof *B);
		for (int i = 0; i < n; i++)
			for (int k = 0; k < m; k++)
				B[n + i + k * nx] = X[i + (2 * n + 1 + k) * n];
	}
	if (F)
		for (int i = 0; i < n; i++) {
			F[i] = 0;
			F[n + i] = X[i + 2 * n * n];
		}
	return DL_OK;
}

static int check_inputs(const dl_ltv *L, dl_err *e)
{
	if (L->m < 1 || L->m > MAXM)
		return dl_err_set(e, DL_EDATA, "the system has %d inputs: a sliding-mode design needs 1..%d (columns B_i_j, "
		                  "linearize --drive)", L->m, MAXM);
	if (L->order < 0)
		return dl_err_set(e, DL_EDATA, "the system has no Fourier form");
	return DL_OK;
}

int dl_smc_ltv_at(const dl_ltv *L, double t, double *A, double *B, double *F, dl_err *e)
{
	double v[DL_LTV_NENT(MAXN)], Bv[MAXN * MAXM];
	int code;
	if ((code = check_inputs(L, e)) != DL_OK)
		return code;
	dl_ltv_eval(L, t, v);
	dl_ltv_eval_input(L, t, Bv);
	return first_order(L->n, L->m, v, Bv, A, B, F, t, e);
}

int dl_smc_ltv_mean(const dl_ltv *L, double *A, double *B, double *F0, dl_err *e)
{
	int code;
	if ((code = check_inputs(L, e)) != DL_OK)
		return code;
	return first_order(L->n, L->m, L->cc, L->bcc, A, B, F0, NAN, e);
}

/* ||(I - B (B'B)^-1 B') X||_F for X nx x k (B nx x m): the unmatched part. */
static double unmatched(int nx, int m, const double *B, int k, const double *X)
{
	double G[MAXM * MAXM], Y[MAXM * MAXX], R[MAXX * MAXX];
	int ipiv[MAXM];
	dl_mat_mul(m, m, nx, 1, B, 1, B, 0, 0, G);
	dl_mat_mul(m, k, nx, 1, B, 1, X, 0, 0, Y);
	if (dl_eig_solve(m, k, G, Y, ipiv) != 0)
		return NAN;
	memcpy(R, X, (size_t)nx * k * sizeof *R);
	dl_mat_mul(nx, k, m, -1, B, 0, Y, 0, 1, R);
	return dl_mat_fro(nx, k, R);
}

int dl_smc_ltv_bounds(const dl_ltv *L, const double *A, const double *B, const double *S, double lambda, int nt,
                      dl_smc_bounds *b, dl_err *e)
{
	int n = L->n, nx = 2 * n, m = L->m, code;
	double At[MAXX * MAXX], Bt[MAXX * MAXM], Ft[MAXX], row[MAXM * MAXX], xi[MAXM * MAXM];
	double T = dl_ltv_period(L), bn = dl_mat_fro(nx, m, B);

	memset(b, 0, sizeof *b);
	b->L = INFINITY;
	if ((code = check_inputs(L, e)) != DL_OK)
		return code;
	if (nt < 2)
		return dl_err_set(e, DL_EUSAGE, "%d times per period: want at least 2", nt);
	for (int j = 0; j < nt; j++) {
		double t = T * j / nt, h, a2, lo;
		if ((code = dl_smc_ltv_at(L, t, At, Bt, Ft, e)) != DL_OK)
			return code;
		for (int q = 0; q < nx * m; q++)
			Bt[q] -= B[q];  /* dB_N(t) */
		dl_mat_mul(m, m, nx, 1, S, 0, Bt, 0, 0, xi);
		/* S A(t) - lambda (I + xi) S */
		dl_mat_mul(m, nx, nx, 1, S, 0, At, 0, 0, row);
		dl_mat_mul(m, nx, m, -lambda, xi, 0, S, 0, 1, row);
		for (int q = 0; q < m * nx; q++)
			row[q] -= lambda * S[q];
		a2 = dl_mat_fro(m, nx, row);
		for (int q = 0; q < nx * nx; q++)
			At[q] -= A[q];  /* H(t) */
		dl_mat_mul(m, 1, nx, 1, S, 0, Ft, 0, 0, row);
		b->alpha1 = fmax(b->alpha1, dl_mat_fro(m, 1, row));
		b->alpha2 = fmax(b->alpha2, a2);
		b->xi_max = fmax(b->xi_max, dl_mat_fro(m, m, xi));
		/* L: 1 + xi for one input (its sign matters), else 1 - ||xi||_F */
		lo = m == 1 ? 1 + xi[0] : 1 - dl_mat_fro(m, m, xi);
		b->L = fmin(b->L, lo);
		h = dl_mat_fro(nx, nx, At);
		b->h_max = fmax(b->h_max, h);
		if (h > 0)
			b->h_unmatched = fmax(b->h_unmatched, unmatched(nx, m, B, nx, At) / h);
		h = dl_mat_fro(nx, 1, Ft);
		b->f_max = fmax(b->f_max, h);
		if (h > 0)
			b->f_unmatched = fmax(b->f_unmatched, unmatched(nx, m, B, 1, Ft) / h);
		if (bn > 0)
			b->b_unmatched = fmax(b->b_unmatched, unmatched(nx, m, B, m, Bt) / bn);
	}
	return DL_OK;
}

int dl_smc_ltv_closed(const dl_ltv *L, const double *G, int ns, dl_ltv *Lc, dl_err *e)
{
	int n = L->n, m = L->m, code;
	double T = dl_ltv_period(L), Bv[MAXN * MAXM];

	if ((code = check_inputs(L, e)) != DL_OK || (code = dl_ltv_init(Lc, n, L->omega, e)) != DL_OK ||
	    (code = dl_ltv_alloc_samples(Lc, ns, e)) != DL_OK)
		return code;
	for (int b = 0; b < 4; b++)
		memcpy(Lc->unit[b], L->unit[b], sizeof Lc->unit[b]);
	for (int j = 0; j < ns; j++) {
		double *v = Lc->s + (size_t)j * DL_LTV_NENT(n);
		dl_ltv_eval(L, T * j / ns, v);
		dl_ltv_eval_input(L, T * j / ns, Bv);
		for (int i = 0; i < n; i++)
			for (int c = 0; c < n; c++)
				for (int k = 0; k < m; k++) {
					v[DL_LTV_OFF(DL_LTV_K, n) + i * n + c] += Bv[i * m + k] * G[k + c * m];
					v[DL_LTV_OFF(DL_LTV_C, n) + i * n + c] += Bv[i * m + k] * G[k + (n + c) * m];
				}
	}
	return dl_ltv_fourier(Lc, L->order < ns / 2 ? L->order : ns / 2, e);
}

const char *dl_smc_meta(const dl_reader *r, const char *key)
{
	char k[160];
	for (int depth = 0; depth < 4; depth++) {
		const char *v;
		snprintf(k, sizeof k, "%.*s%s", 3 * depth, "in.in.in.", key);
		if ((v = dl_reader_meta(r, k)))
			return v;
	}
	return NULL;
}

/* The header's value of p's key i: *v (NAN for "derived"), 0; -1 if
 * missing or not a number. */
static int header_value(const dl_reader *r, const dl_params *p, int i, double *v)
{
	const char *s = dl_smc_meta(r, p->spec[i].key);
	if (!s)
		return -1;
	if (strcmp(s, "derived") == 0) {
		*v = NAN;
		return 0;
	}
	return dl_parse_double(s, v) == 0 ? 0 : -1;
}

int dl_smc_params_from(const dl_reader *r, dl_params *p, dl_err *e)
{
	for (int i = 0; i < p->n; i++) {
		double v;
		if (header_value(r, p, i, &v) != 0)
			return dl_err_set(e, DL_EDATA, "%s: header has no number for parameter %s (a stream of linearize "
			                  "carries every parameter)", dl_reader_name(r), p->spec[i].key);
		/* "derived" (NAN) is the default of an optional key: nothing to set */
		if (!isnan(v) && dl_params_set(p, p->spec[i].key, v, dl_reader_name(r), e) != DL_OK)
			return e ? e->code : DL_EDATA;
	}
	return DL_OK;
}

int dl_smc_params_match(const dl_reader *r, const dl_params *p, const char *const *skip, dl_err *e)
{
	for (int i = 0; i < p->n; i++) {
		double v, w = p->val[i];
		int skipped = 0;
		for (int k = 0; skip && skip[k]; k++)
			skipped |= strcmp(skip[k], p->spec[i].key) == 0;
		if (skipped)
			continue;
		if (header_value(r, p, i, &v) != 0)
			return dl_err_set(e, DL_EDATA, "%s: the design has no value of parameter %s: designed for another "
			                  "model or drive", dl_reader_name(r), p->spec[i].key);
		if (isnan(v) != isnan(w) || (!isnan(v) && fabs(v - w) > 1e-12 * fmax(fabs(v), fabs(w))))
			return dl_err_set(e, DL_EDATA, "%s: designed for %s = %.10g, this run has %.10g: a design holds for "
			                  "the model it was made on (run smc-design on this case)", dl_reader_name(r),
			                  p->spec[i].key, v, w);
	}
	return DL_OK;
}

int dl_smc_ltv_relinearize(const dl_reader *hdr, double Omega, int ns, int order, dl_ltv *L, dl_err *e)
{
	const char *mname = dl_smc_meta(hdr, "model"), *dname = dl_smc_meta(hdr, "drive"), *about;
	const dl_model_def *def = mname ? dl_model_find(mname) : NULL;
	const dl_drive_def *dd = dname ? dl_drive_find(dname) : NULL;
	dl_param_table t[3] = {{dl_model_param_spec, dl_model_nparams}};
	dl_params p = {0};
	dl_model m;
	dl_drive d;
	int code, nt;

	memset(L, 0, sizeof *L);
	L->order = -1;
	if (!def || !dd)
		return dl_err_set(e, DL_EDATA, "%s: header names no %s (want a stream of linearize --drive)",
		                  dl_reader_name(hdr), !def ? "driveline model" : "drive");
	if ((about = dl_smc_meta(hdr, "about")) && strcmp(about, "steady") != 0)
		return dl_err_set(e, DL_EDATA, "%s: linearised about the %s: other speeds are linearised about the steady "
		                  "spin only", dl_reader_name(hdr), about);
	nt = 1 + dl_drive_param_tables(dd, t + 1);
	if ((code = dl_params_init_tables(&p, t, nt, e)) != DL_OK)
		return code;
	if ((code = dl_smc_params_from(hdr, &p, e)) != DL_OK || (code = dl_model_init(&m, def, &p, e)) != DL_OK ||
	    (code = dl_drive_init(&d, dd, &p, &m, 0, 0, 0, INFINITY, e)) != DL_OK ||
	    (code = dl_drive_ltv(&m, Omega, NAN, 0, ns, L, NULL, e)) != DL_OK ||
	    (code = dl_drive_ltv_input(&d, L, e)) != DL_OK || (code = dl_ltv_fourier(L, order, e)) != DL_OK)
		dl_ltv_free(L);
	dl_params_free(&p);
	return code;
}

/* A list of count numbers under key into v. */
static int meta_list(const dl_reader *r, const char *key, int count, double *v, dl_err *e)
{
	const char *s = dl_reader_meta(r, key);
	char buf[4096], *tok, *save = NULL;
	int k = 0;
	if (!s)
		return dl_err_set(e, DL_EDATA, "%s: not a design stream of smc-design: no header key %s", dl_reader_name(r),
		                  key);
	snprintf(buf, sizeof buf, "%s", s);
	for (tok = strtok_r(buf, " ", &save); tok; tok = strtok_r(NULL, " ", &save)) {
		if (k == count || dl_parse_double(tok, &v[k]) != 0)
			return dl_err_set(e, DL_EDATA, "%s: %s: want %d numbers, found '%s'", dl_reader_name(r), key, count, s);
		k++;
	}
	if (k != count)
		return dl_err_set(e, DL_EDATA, "%s: %s: want %d numbers, found %d", dl_reader_name(r), key, count, k);
	return DL_OK;
}

int dl_smc_law_read(const char *path, dl_smc_law *law, dl_reader **hdr, dl_err *e)
{
	dl_reader *r = dl_reader_open(path, e);
	const char *v;
	double dims[3];
	int code = DL_OK;

	memset(law, 0, sizeof *law);
	*hdr = NULL;
	if (!r)
		return e ? e->code : DL_EDATA;
	if (!(v = dl_reader_meta(r, "design")) || strcmp(v, "smc") != 0) {
		code = dl_err_set(e, DL_EDATA, "%s: not a design stream: header has no '# design = smc' (make one with "
		                  "smc-design; docs/smc.md)", dl_reader_name(r));
		goto out;
	}
	if ((code = meta_list(r, "ndof", 1, dims, e)) || (code = meta_list(r, "nstate", 1, dims + 1, e)) ||
	    (code = meta_list(r, "ninputs", 1, dims + 2, e)))
		goto out;
	law->n = (int)dims[0];
	law->nx = (int)dims[1];
	law->m = (int)dims[2];
	if (dims[0] != law->n || law->n < 1 || law->n > DL_LTV_MAXDOF || law->nx != 2 * law->n || law->m != 1 ||
	    dims[1] != law->nx || dims[2] != law->m) {
		code = dl_err_set(e, DL_EDATA, "%s: ndof = %g, nstate = %g, ninputs = %g: want n in 1..%d, 2n states and "
		                  "one input", dl_reader_name(r), dims[0], dims[1], dims[2], DL_LTV_MAXDOF);
		goto out;
	}
	if ((code = meta_list(r, "smc.S", law->nx, law->S, e)) || (code = meta_list(r, "reach.lambda", 1, &law->lambda, e)) ||
	    (code = meta_list(r, "reach.alpha1", 1, &law->alpha1, e)) ||
	    (code = meta_list(r, "reach.alpha2", 1, &law->alpha2, e)) ||
	    (code = meta_list(r, "reach.L", 1, &law->L, e)) || (code = meta_list(r, "reach.sigma", 1, &law->sigma, e)) ||
	    (code = meta_list(r, "reach.eps", 1, &law->eps, e)) ||
	    (code = meta_list(r, "reach.gamma", 1, &law->gamma, e)) ||
	    (code = meta_list(r, "reach.delta_hat0", 1, &law->delta_hat0, e)) ||
	    (code = meta_list(r, "Omega", 1, &law->Omega, e)))
		goto out;
	if (!(law->L > 0) || !(law->eps > 0) || !(law->sigma > 0) || !(law->gamma >= 0) || !(law->alpha1 >= 0) ||
	    !(law->alpha2 >= 0) || !(law->delta_hat0 >= 0) || !(law->lambda >= 0)) {
		code = dl_err_set(e, DL_EDATA, "%s: reach.L = %g, eps = %g, sigma = %g must be > 0, gamma, alpha1, alpha2, "
		                  "delta_hat0, lambda >= 0", dl_reader_name(r), law->L, law->eps, law->sigma);
		goto out;
	}
	snprintf(law->model, sizeof law->model, "%s", (v = dl_smc_meta(r, "model")) ? v : "");
	snprintf(law->drive, sizeof law->drive, "%s", (v = dl_smc_meta(r, "drive")) ? v : "");
out:
	if (code != DL_OK)
		dl_reader_free(r);
	else
		*hdr = r;
	return code;
}

void dl_smc_ltv_design_free(dl_smc_ltv_design *res)
{
	free(res->A);
	free(res->speed);
	dl_smc_free(&res->d);
	dl_smc_of_free(&res->of);
	memset(res, 0, sizeof *res);
}

/* The bounds and the closed loop's multipliers of the design on L. */
static int at_speed(const dl_ltv *L, const dl_smc_ltv_opts *o, const dl_smc_ltv_design *res, dl_smc_ltv_speed *sp,
                    dl_err *e)
{
	dl_ltv Lc;
	dl_floquet F;
	int code;
	if ((code = dl_smc_ltv_closed(L, res->G, 2 * L->order + 2, &Lc, e)) != DL_OK)
		return code;
	code = dl_floquet_compute(&Lc, &o->fo, &F, e);
	if (code == DL_OK) {
		sp->max_abs_mu = F.max_abs_mu;
		sp->max_re_lambda = log(F.max_abs_mu) / F.T;
		sp->liouville_rel = F.liouville_rel;
	}
	dl_floquet_free(&F);
	dl_ltv_free(&Lc);
	return code;
}

int dl_smc_ltv_design_run(const dl_ltv *L, const dl_smc_ltv_opts *o, dl_smc_ltv_design *res, dl_err *e)
{
	int n = L->n, nx = 2 * n, m = L->m, r = nx - m, code, ns = o->nomega ? o->nomega : 1;
	double *Q = NULL, *R = NULL;

	memset(res, 0, sizeof *res);
	res->n = n;
	res->nx = nx;
	res->m = m;
	if (!(o->sigma > 0) || !(o->eps > 0) || !(o->lambda >= 0) || !(o->delta_hat0 >= 0))
		return dl_err_set(e, DL_EUSAGE, "sigma = %g, eps = %g must be > 0, lambda = %g, delta_hat0 = %g >= 0",
		                  o->sigma, o->eps, o->lambda, o->delta_hat0);
	res->A = calloc((size_t)nx * nx + (size_t)nx * m + nx + 2 * (size_t)m * nx + (size_t)r * r + (size_t)m * m,
	                sizeof *res->A);
	res->speed = calloc(ns, sizeof *res->speed);
	if (!res->A || !res->speed)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	res->B = res->A + nx * nx;
	res->F0 = res->B + nx * m;
	res->SA = res->F0 + nx;
	res->G = res->SA + m * nx;
	Q = res->G + m * nx;
	R = Q + r * r;
	for (int i = 0; i < r; i++)
		Q[i + i * r] = o->q ? o->q[i] : 1;
	for (int i = 0; i < m; i++)
		R[i + i * m] = o->r ? o->r[i] : 1;
	if ((code = dl_smc_ltv_mean(L, res->A, res->B, res->F0, e)) != DL_OK)
		return code;
	if (o->qx) {
		double Qx[4 * DL_LTV_MAXDOF * DL_LTV_MAXDOF] = {0};
		for (int i = 0; i < nx; i++)
			Qx[i + i * nx] = o->qx[i];
		code = dl_smc_design_state(DL_MAT(nx, nx, res->A), DL_MAT(nx, m, res->B), DL_MAT(nx, nx, Qx), &res->d, e);
	} else
		code = dl_smc_design(DL_MAT(nx, nx, res->A), DL_MAT(nx, m, res->B), DL_MAT(r, r, Q), DL_MAT(m, m, R), &res->d,
		                     e);
	if (code != DL_OK)
		return code;
	if (o->C && (code = dl_smc_output(DL_MAT(nx, nx, res->A), DL_MAT(nx, m, res->B), DL_MAT(o->p, nx, o->C), &res->d,
	                                  &res->of, e)) != DL_OK)
		return code;
	if (o->output_surface && (!o->C || (code = dl_smc_output_design(DL_MAT(nx, nx, res->A), DL_MAT(nx, m, res->B),
	                                                               DL_MAT(o->p, nx, o->C), &res->d, &res->of, e)) != DL_OK))
		return o->C ? code : dl_err_set(e, DL_EUSAGE, "a surface on the outputs needs the outputs");
	dl_mat_mul(m, nx, nx, 1, res->d.S, 0, res->A, 0, 0, res->SA);
	res->nspeed = ns;
	/* two passes over the speeds: the bounds (which fix k_min), then the
	 * closed loop with the gain k_min gives */
	for (int pass = 0; pass < 2; pass++) {
		if (pass == 0) {
			res->alpha1 = res->alpha2 = 0;
			res->L = INFINITY;
		} else {
			if (!(res->L > 0))
				return dl_err_set(e, DL_EDATA, "L = min (1 + S dB_N(t)) = %g <= 0: the input's gain changes sign "
				                  "over the period, no switching gain reaches the surface", res->L);
			res->k_min = (res->alpha1 + res->alpha2 * o->delta_hat0) / res->L + o->sigma;
			for (int q = 0; q < m * nx; q++)
				res->G[q] = (o->lambda + res->k_min / o->eps) * res->d.S[q];
		}
		for (int k = 0; k < ns; k++) {
			dl_smc_ltv_speed *sp = &res->speed[k];
			dl_ltv Lk;
			const dl_ltv *Ls = L;
			sp->Omega = o->nomega ? o->omegas[k] : o->Omega;
			code = DL_OK;
			if (o->nomega && fabs(sp->Omega - o->Omega) > 1e-12 * o->Omega) {
				if (!L->hdr)
					code = dl_err_set(e, DL_EUSAGE, "other speeds need a system read from a linearize stream");
				else if ((code = dl_smc_ltv_relinearize(L->hdr, sp->Omega, L->ns ? L->ns : 2 * L->order + 2, L->order,
				                                        &Lk, e)) == DL_OK)
					Ls = &Lk;
			}
			if (code == DL_OK)
				code = pass == 0 ? dl_smc_ltv_bounds(Ls, res->A, res->B, res->d.S, o->lambda, o->nt, &sp->b, e)
				                 : at_speed(Ls, o, res, sp, e);
			if (Ls != L)
				dl_ltv_free(&Lk);
			if (code != DL_OK) {
				dl_err_prefix(e, "at Omega = %g rad/s", sp->Omega);
				return code;
			}
			if (pass == 0) {
				res->alpha1 = fmax(res->alpha1, sp->b.alpha1);
				res->alpha2 = fmax(res->alpha2, sp->b.alpha2);
				res->L = fmin(res->L, sp->b.L);
			} else {
				res->max_abs_mu = fmax(res->max_abs_mu, sp->max_abs_mu);
			}
		}
	}
	return DL_OK;
}

void dl_smc_law_eval(const dl_smc_law *law, const double *x, double dhat, int layer, dl_smc_law_out *o)
{
	o->s = 0;
	for (int j = 0; j < law->nx; j++)
		o->s += law->S[j] * x[j];
	o->eta = (law->alpha1 + law->alpha2 * dhat) / law->L;
	o->k = o->eta + law->sigma;
	o->u = -law->lambda * o->s - o->k * (layer ? layer : o->s / law->eps);
	o->dhat_rate = layer ? law->gamma * (fabs(o->s) - law->eps) : 0;
}

const char *dl_smc_ltv_default_outputs(int ndof) { return ndof == 3 ? "phi,dphi,delta,ddelta" : "phi,dphi"; }

int dl_smc_ltv_outputs(const dl_ltv *L, const char *list, double *C, int maxp, int *p, dl_err *e)
{
	const char *coords = dl_smc_meta(L->hdr, "coordinates"), *q;
	char names[2 * DL_LTV_MAXDOF][24];
	int n = L->n, nx = 2 * n, k = 0, idx[2 * DL_LTV_MAXDOF];
	for (q = coords ? coords : ""; k < n && *(q += strspn(q, " ")); k++) {
		int len = (int)strcspn(q, " ");
		snprintf(names[k], sizeof names[k], "%.*s", len, q);
		snprintf(names[n + k], sizeof names[n + k], "d%.*s", len, q);
		q += len;
	}
	if (k != n)
		return dl_err_set(e, DL_EDATA, "%s: header names %d coordinates, want %d (a stream of linearize)",
		                  dl_reader_name(L->hdr), k, n);
	if (maxp > nx)
		maxp = nx;
	for (*p = 0, q = list ? list : dl_smc_ltv_default_outputs(n);; q++) {
		size_t len = strcspn(q, ",");
		int j = 0;
		while (j < nx && !(strlen(names[j]) == len && strncmp(names[j], q, len) == 0))
			j++;
		if (j == nx || *p == maxp)
			return dl_err_set(e, DL_EUSAGE, "--outputs: '%.*s' is not a state of this %d-dof model (%s and their "
			                  "rates), or one more than %d", (int)len, q, n, coords, maxp);
		idx[(*p)++] = j;
		if (!*(q += len))
			break;
	}
	memset(C, 0, sizeof *C * (size_t)*p * nx);
	for (int i = 0; i < *p; i++)
		C[i + (size_t)idx[i] * *p] = 1;
	return DL_OK;
}
