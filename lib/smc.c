/* smc.c: see smc.h. */
#include "smc.h"

#include <complex.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_multimin.h>

#include "eig.h"

/* dl_smc_output_design's simplex: converged when its size is below
 * OF_SIZE_TOL of the largest |G| entry, at most OF_MAX_ITER iterations
 * (the objective is a spectral abscissa: non-smooth, so no gradient). */
#define OF_SIZE_TOL 1e-9
#define OF_MAX_ITER 5000

/* the nr x nc block at (r0, c0) of X (leading dimension rows) into Y (nr x nc) */
static void sub(const double *X, int rows, int r0, int nr, int c0, int nc, double *Y)
{
	for (int j = 0; j < nc; j++)
		for (int i = 0; i < nr; i++)
			Y[i + (long)j * nr] = X[r0 + i + (long)(c0 + j) * rows];
}

static double *identity(int k)
{
	double *id = calloc((size_t)k * k, sizeof *id);
	if (id)
		for (int i = 0; i < k; i++)
			id[i + (long)i * k] = 1;
	return id;
}

void dl_smc_free(dl_smc *d)
{
	if (!d)
		return;
	free(d->T);  /* one block holds every real array */
	free(d->poles);
	memset(d, 0, sizeof *d);
}

/* The reduced LQR from weights on the full state (smc.h,
 * dl_smc_design_state): Qz = T Qx T' = [Q11 N; N' Q22], the cross term
 * removed by X = Q22^-1 N': the standard problem (A11 - A12 X, A12,
 * Q11 - N X, Q22), whose gain K0 gives K = K0 + X. */
static int lqr_state(dl_smc *d, const double *Qx, dl_err *e)
{
	int n = d->n, m = d->m, r = d->r, code, *piv = malloc((size_t)m * sizeof *piv);
	size_t nn = (size_t)n * n;
	double *w = malloc((2 * nn + 3 * (size_t)r * r + 3 * (size_t)r * m + 2 * (size_t)m * m) * sizeof *w);
	double *tq, *Qz, *Q11, *N, *Rz, *Rl, *X, *Ah, *Qh;
	if (!w || !piv) {
		free(w);
		free(piv);
		return dl_err_set(e, DL_ENOMEM, "out of memory for the state weights");
	}
	tq = w;
	Qz = tq + nn;
	Q11 = Qz + nn;
	Ah = Q11 + (size_t)r * r;
	Qh = Ah + (size_t)r * r;
	N = Qh + (size_t)r * r;
	X = N + (size_t)r * m;
	Rz = X + (size_t)r * m;
	Rl = Rz + (size_t)m * m;
	dl_mat_mul(n, n, n, 1, d->T, 0, Qx, 0, 0, tq);
	dl_mat_mul(n, n, n, 1, tq, 0, d->T, 1, 0, Qz);
	sub(Qz, n, 0, r, 0, r, Q11);
	sub(Qz, n, 0, r, r, m, N);
	sub(Qz, n, r, m, r, m, Rz);
	for (int i = 0; i < m; i++)  /* X = Q22^-1 N' */
		for (int j = 0; j < r; j++)
			X[i + (long)j * m] = N[j + (long)i * r];
	memcpy(Rl, Rz, (size_t)m * m * sizeof *Rl);
	if (dl_eig_solve(m, r, Rl, X, piv) != 0) {
		code = dl_err_set(e, DL_EDATA, "state weights: the virtual input's weight Q22 = T2 Q_x T2' is singular "
		                  "(give the rates, which the input drives, weights > 0)");
		goto out;
	}
	memcpy(Ah, d->A11, (size_t)r * r * sizeof *Ah);
	dl_mat_mul(r, r, m, -1, d->A12, 0, X, 0, 1, Ah);
	memcpy(Qh, Q11, (size_t)r * r * sizeof *Qh);
	dl_mat_mul(r, r, m, -1, N, 0, X, 0, 1, Qh);
	for (int i = 0; i < r; i++)  /* symmetric to rounding: make it exactly so */
		for (int j = 0; j < i; j++)
			Qh[i + (long)j * r] = Qh[j + (long)i * r] = 0.5 * (Qh[i + (long)j * r] + Qh[j + (long)i * r]);
	code = dl_lqr(DL_MAT(r, r, Ah), DL_MAT(r, m, d->A12), DL_MAT(r, r, Qh), DL_MAT(m, m, Rz), d->K, d->poles, d->P,
	              &d->care, e);
	if (code == DL_OK)
		for (size_t k = 0; k < (size_t)m * r; k++)
			d->K[k] += X[k];
out:
	free(w);
	free(piv);
	return code;
}

static int design(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, const double *Qx, dl_smc *d, dl_err *e);

int dl_smc_design(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, dl_smc *d, dl_err *e)
{
	return design(A, B, Q, R, NULL, d, e);
}

int dl_smc_design_state(dl_mat A, dl_mat B, dl_mat Qx, dl_smc *d, dl_err *e)
{
	int code;
	memset(d, 0, sizeof *d);
	if ((code = dl_mat_check(A, A.rows, A.rows, "A", e)) || (code = dl_mat_check(Qx, A.rows, A.rows, "Q_x", e)))
		return code;
	return design(A, B, DL_MAT_NONE, DL_MAT_NONE, Qx.v, d, e);
}

static int design(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, const double *Qx, dl_smc *d, dl_err *e)
{
	int code, n, m, r, *piv = NULL;
	double *w = NULL, *Qf = NULL, *Rf, *t1, *t2, *tb, *ta, *sx, *sv, *Iq = NULL, *Ir = NULL;
	size_t nn, need;

	memset(d, 0, sizeof *d);
	if ((code = dl_mat_check(A, A.rows, A.rows, "A", e)) || (code = dl_mat_check(B, A.rows, B.cols, "B_N", e)))
		return code;
	n = A.rows;
	m = B.cols;
	if (m >= n)
		return dl_err_set(e, DL_EUSAGE, "B_N is %d x %d: a sliding surface needs fewer inputs than states (m < n)", n,
		                  m);
	r = n - m;
	nn = (size_t)n * n;
	need = 2 * nn + (size_t)m * m + (size_t)r * r + 2 * (size_t)r * m + (size_t)m * m + (size_t)m * r + (size_t)r * r
	       + (size_t)m * n;
	d->T = malloc(need * sizeof *d->T);
	d->poles = malloc((size_t)r * sizeof *d->poles);
	/* scratch: Qf Rf t1 t2 ta (n x n or n x m each), tb, sx, sv */
	w = malloc((4 * nn + 3 * (size_t)n * m + (size_t)m) * sizeof *w);
	if (!d->T || !d->poles || !w) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a sliding surface of %d states", n);
		goto fail;
	}
	d->n = n;
	d->m = m;
	d->r = r;
	d->B2 = d->T + nn;
	d->At = d->B2 + (size_t)m * m;
	d->A11 = d->At + nn;
	d->A12 = d->A11 + (size_t)r * r;
	d->A21 = d->A12 + (size_t)r * m;
	d->A22 = d->A21 + (size_t)m * r;
	d->K = d->A22 + (size_t)m * m;
	d->P = d->K + (size_t)m * r;
	d->S = d->P + (size_t)r * r;
	Qf = w;
	Rf = Qf + nn;
	t1 = Rf + (size_t)n * m;
	t2 = t1 + nn;
	ta = t2 + nn;
	tb = ta + nn;
	sx = tb + (size_t)n * m;
	sv = sx + (size_t)m * n;

	/* rank of B_N */
	if ((code = dl_eig_svd(n, m, B.v, sv, e)))
		goto fail;
	d->b_rcond = sv[0] > 0 ? sv[m - 1] / sv[0] : 0;
	if (!(d->b_rcond > DL_SMC_RANK_TOL)) {
		code = dl_err_set(e, DL_EDATA, "B_N has rank < m = %d: sigma_min / sigma_max = %.3g (limit %.0e); its columns "
		                  "must be independent inputs", m, d->b_rcond, DL_SMC_RANK_TOL);
		goto fail;
	}
	/* T = [Q2'; Q1'] from B_N = [Q1 Q2] [B2; 0] */
	if ((code = dl_eig_qr(n, m, B.v, Qf, Rf, e)))
		goto fail;
	for (int j = 0; j < n; j++) {
		for (int i = 0; i < r; i++)
			d->T[i + (long)j * n] = Qf[j + (long)(m + i) * n];
		for (int k = 0; k < m; k++)
			d->T[r + k + (long)j * n] = Qf[j + (long)k * n];
	}
	sub(Rf, n, 0, m, 0, m, d->B2);
	/* checks of the transformation: T T' = I, T B_N = [0; B2] */
	dl_mat_mul(n, n, n, 1, d->T, 0, d->T, 1, 0, t1);
	for (int i = 0; i < n; i++)
		t1[i + (long)i * n] -= 1;
	d->orth_err = dl_mat_fro(n, n, t1);
	dl_mat_mul(n, m, n, 1, d->T, 0, B.v, 0, 0, tb);
	sub(tb, n, 0, r, 0, m, t1);
	d->tb_err = dl_mat_fro(r, m, t1) / dl_mat_fro(n, m, B.v);
	/* At = T A T' and its blocks */
	dl_mat_mul(n, n, n, 1, d->T, 0, A.v, 0, 0, ta);
	dl_mat_mul(n, n, n, 1, ta, 0, d->T, 1, 0, d->At);
	sub(d->At, n, 0, r, 0, r, d->A11);
	sub(d->At, n, 0, r, r, m, d->A12);
	sub(d->At, n, r, m, 0, r, d->A21);
	sub(d->At, n, r, m, r, m, d->A22);

	/* LQR on (A11, A12) */
	if (Qx)
		code = lqr_state(d, Qx, e);
	else if ((!Q.v && !(Iq = identity(r))) || (!R.v && !(Ir = identity(m)))) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the default weights");
		goto fail;
	} else
		code = dl_lqr(DL_MAT(r, r, d->A11), DL_MAT(r, m, d->A12), Q.v ? Q : DL_MAT(r, r, Iq),
		              R.v ? R : DL_MAT(m, m, Ir), d->K, d->poles, d->P, &d->care, e);
	if (code) {
		dl_err_prefix(e, "reduced-order pair (A11, A12) (%d states, %d virtual inputs)", r, m);
		goto fail;
	}
	d->max_re_pole = d->care.cl_max_re;

	/* S = B2^-1 [K I] T: sx = K T(1:r, :) + T(r+1:n, :), then B2 S = sx */
	sub(d->T, n, 0, r, 0, n, t1);
	sub(d->T, n, r, m, 0, n, sx);
	dl_mat_mul(m, n, r, 1, d->K, 0, t1, 0, 1, sx);
	memcpy(t2, d->B2, (size_t)m * m * sizeof *t2);
	if (!(piv = malloc((size_t)m * sizeof *piv))) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the surface");
		goto fail;
	}
	if (dl_eig_solve(m, n, t2, sx, piv) != 0) {
		code = dl_err_set(e, DL_ENUM, "B2 is singular in its LU factorisation (B_N passed the rank test)");
		goto fail;
	}
	memcpy(d->S, sx, (size_t)m * n * sizeof *d->S);
	dl_mat_mul(m, m, n, 1, d->S, 0, B.v, 0, 0, t1);
	for (int i = 0; i < m; i++)
		t1[i + (long)i * m] -= 1;
	d->sb_err = dl_mat_fro(m, m, t1);
	free(piv);
	free(w);
	free(Iq);
	free(Ir);
	return DL_OK;
fail:
	free(piv);
	free(w);
	free(Iq);
	free(Ir);
	dl_smc_free(d);
	return code;
}

int dl_smc_equivalent(int n, int m, const double *A, const double *B, const double *S, double *Aeq, dl_err *e)
{
	double *sb = malloc(((size_t)m * m + (size_t)m * n) * sizeof *sb), *sa;
	int *piv = malloc((size_t)m * sizeof *piv), code = DL_OK;

	if (!sb || !piv) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the equivalent control");
		goto out;
	}
	sa = sb + (size_t)m * m;
	dl_mat_mul(m, m, n, 1, S, 0, B, 0, 0, sb);
	dl_mat_mul(m, n, n, 1, S, 0, A, 0, 0, sa);
	if (dl_eig_solve(m, n, sb, sa, piv) != 0) {
		code = dl_err_set(e, DL_ENUM, "S B is singular: no equivalent control");
		goto out;
	}
	memcpy(Aeq, A, (size_t)n * n * sizeof *Aeq);
	dl_mat_mul(n, n, m, -1, B, 0, sa, 0, 1, Aeq);
out:
	free(sb);
	free(piv);
	return code;
}

/* shapes of (A, B_N, C); n, m, p from them */
static int check_abc(dl_mat A, dl_mat B, dl_mat C, int *n, int *m, int *p, dl_err *e)
{
	int code;
	if ((code = dl_mat_check(A, A.rows, A.rows, "A", e)) || (code = dl_mat_check(B, A.rows, B.cols, "B_N", e)) ||
	    (code = dl_mat_check(C, C.rows, A.rows, "C", e)))
		return code;
	*n = A.rows;
	*m = B.cols;
	*p = C.rows;
	return DL_OK;
}

/* C B (p x m) and its singular values sv[0..min(p,m)) */
static int cb_rank(int n, int m, int p, const double *B, const double *C, double *cb, double *sv, int *rank,
                   double *rc, dl_err *e)
{
	int k = p < m ? p : m, code;
	dl_mat_mul(p, m, n, 1, C, 0, B, 0, 0, cb);
	if ((code = dl_eig_svd(p, m, cb, sv, e)))
		return code;
	*rank = 0;
	for (int i = 0; i < k; i++)
		*rank += sv[0] > 0 && sv[i] > DL_SMC_RANK_TOL * sv[0];
	*rc = p >= m && sv[0] > 0 ? sv[m - 1] / sv[0] : 0;
	return DL_OK;
}

int dl_smc_zeros(dl_mat A, dl_mat B, dl_mat C, double complex *zeros, int *nz, dl_err *e)
{
	int code, n, m, p, np, nm, rank, N, ninf = 0, *fin = NULL, count = 0;
	double *cb = NULL, *sv, *W, *id, *M = NULL, *E, *Mt, *Et, rc, anorm;
	double complex *lam = NULL;

	*nz = 0;
	if ((code = check_abc(A, B, C, &n, &m, &p, e)))
		return code;
	if (p < m)
		return dl_err_set(e, DL_EDATA, "invariant zeros: %d outputs for %d inputs (need p >= m)", p, m);
	N = n + m;
	np = n + p;
	nm = n + m;
	cb = malloc(((size_t)p * m + (size_t)m + (size_t)m * p + (size_t)p * p) * sizeof *cb);
	M = calloc(2 * (size_t)N * N + 2 * (size_t)np * nm, sizeof *M);
	lam = malloc((size_t)N * sizeof *lam);
	fin = malloc((size_t)N * sizeof *fin);
	if (!cb || !M || !lam || !fin) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the invariant zeros of a %d-state system", n);
		goto out;
	}
	sv = cb + (size_t)p * m;
	W = sv + m;
	id = W + (size_t)m * p;
	E = M + (size_t)N * N;
	Mt = E + (size_t)N * N;
	Et = Mt + (size_t)np * nm;
	if ((code = cb_rank(n, m, p, B.v, C.v, cb, sv, &rank, &rc, e)))
		goto out;
	if (rank < m) {
		code = dl_err_set(e, DL_EDATA, "invariant zeros: rank C B = %d < m = %d (sigma ratio %.3g)", rank, m, rc);
		goto out;
	}
	/* W = (C B)^+ = lstsq(C B, I_p) */
	memset(id, 0, (size_t)p * p * sizeof *id);
	for (int i = 0; i < p; i++)
		id[i + (long)i * p] = 1;
	if ((code = dl_eig_lstsq(p, m, p, cb, id, W, -1, NULL, e)))
		goto out;
	/* square pencil [A B; W C 0] - z [I 0; 0 0], and the tall [A B; C 0] - z [I 0; 0 0] */
	for (int j = 0; j < n; j++) {
		for (int i = 0; i < n; i++) {
			M[i + (long)j * N] = A.v[i + (long)j * n];
			Mt[i + (long)j * np] = A.v[i + (long)j * n];
		}
		E[j + (long)j * N] = 1;
		Et[j + (long)j * np] = 1;
		for (int i = 0; i < p; i++)
			Mt[n + i + (long)j * np] = C.v[i + (long)j * p];
	}
	for (int j = 0; j < m; j++)
		for (int i = 0; i < n; i++) {
			M[i + (long)(n + j) * N] = B.v[i + (long)j * n];
			Mt[i + (long)(n + j) * np] = B.v[i + (long)j * n];
		}
	for (int j = 0; j < n; j++)
		for (int i = 0; i < m; i++) {
			double s = 0;
			for (int k = 0; k < p; k++)
				s += W[i + (long)k * m] * C.v[k + (long)j * p];
			M[n + i + (long)j * N] = s;
		}
	if ((code = dl_eig_pencil(N, M, E, lam, fin, NULL, &ninf, e)))
		goto out;
	anorm = dl_mat_fro(n, n, A.v);
	for (int k = 0; k < N; k++) {
		double smin, smax;
		if (!fin[k])
			continue;
		/* an infinite eigenvalue that rounding made finite (beta ~ eps): at |z| >> ||A|| the relative
		 * rank test below cannot tell it from a zero, as [A - zI, B; C, 0] is then ~ z [-I 0; 0 0] */
		if (cabs(lam[k]) > DL_SMC_ZERO_INF * fmax(anorm, 1))
			continue;
		if (p > m) {
			if ((code = dl_eig_svd_shift(np, nm, Mt, Et, lam[k], &smin, &smax, e)))
				goto out;
			if (!(smin <= DL_SMC_ZERO_TOL * smax))
				continue;  /* a zero of the squared-down system only */
		}
		if (count == n - m) {
			code = dl_err_set(e, DL_ENUM, "invariant zeros: the squared-down pencil has more than n - m = %d finite "
			                  "eigenvalues (rounding in dggev's infinite ones?)", n - m);
			goto out;
		}
		zeros[count++] = lam[k];
	}
	*nz = count;
out:
	free(cb);
	free(M);
	free(lam);
	free(fin);
	return code;
}

void dl_smc_of_free(dl_smc_of *of)
{
	if (!of)
		return;
	free(of->zeros);
	free(of->G);
	memset(of, 0, sizeof *of);
}

int dl_smc_output(dl_mat A, dl_mat B, dl_mat C, const dl_smc *d, dl_smc_of *of, dl_err *e)
{
	int code, n, m, p;
	double *cb = NULL, *sv, *ct, *st, *gt, *gc, na;

	memset(of, 0, sizeof *of);
	of->zero_max_re = -INFINITY;
	if ((code = check_abc(A, B, C, &n, &m, &p, e)))
		return code;
	if (!d || !d->S || d->n != n || d->m != m)
		return dl_err_set(e, DL_EUSAGE, "the design is for %d states and %d inputs, the system has %d and %d",
		                  d ? d->n : 0, d ? d->m : 0, n, m);
	of->p = p;
	na = dl_mat_fro(n, n, A.v);
	of->zeros = malloc((size_t)d->r * sizeof *of->zeros);
	of->G = malloc((size_t)m * p * sizeof *of->G);
	cb = malloc(((size_t)p * m + (size_t)(p < m ? p : m) + 2 * (size_t)n * p + (size_t)n * m + (size_t)p * m
	             + (size_t)m * n) * sizeof *cb);
	if (!of->zeros || !of->G || !cb) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the output-feedback check");
		goto out;
	}
	sv = cb + (size_t)p * m;
	ct = sv + (p < m ? p : m);
	st = ct + (size_t)n * p;
	gt = st + (size_t)n * m;
	gc = gt + (size_t)p * m;
	if ((code = cb_rank(n, m, p, B.v, C.v, cb, sv, &of->rank_cb, &of->cb_rcond, e)))
		goto out;
	/* G: least squares C' G' = S' */
	for (int j = 0; j < n; j++) {
		for (int i = 0; i < p; i++)
			ct[j + (long)i * n] = C.v[i + (long)j * p];
		for (int i = 0; i < m; i++)
			st[j + (long)i * n] = d->S[i + (long)j * m];
	}
	if ((code = dl_eig_lstsq(n, p, m, ct, st, gt, -1, NULL, e)))
		goto out;
	for (int j = 0; j < p; j++)
		for (int i = 0; i < m; i++)
			of->G[i + (long)j * m] = gt[j + (long)i * p];
	dl_mat_mul(m, n, p, 1, of->G, 0, C.v, 0, 0, gc);
	for (long i = 0; i < (long)m * n; i++)
		gc[i] -= d->S[i];
	of->g_resid = dl_mat_fro(m, n, gc) / dl_mat_fro(m, n, d->S);
	if (p >= m && of->rank_cb == m) {
		if ((code = dl_smc_zeros(A, B, C, of->zeros, &of->nzeros, e)))
			goto out;
		for (int k = 0; k < of->nzeros; k++)
			of->zero_max_re = fmax(of->zero_max_re, creal(of->zeros[k]));
	}

	if (p < m) {
		of->status = DL_SMC_OF_FEW_OUTPUTS;
		snprintf(of->msg, sizeof of->msg, "no output-feedback surface: %d outputs for %d inputs (s = G y needs p >= m)",
		         p, m);
	} else if (of->rank_cb < m) {
		of->status = DL_SMC_OF_RANK_CB;
		snprintf(of->msg, sizeof of->msg, "no output-feedback surface: rank C B_N = %d < m = %d (sigma ratio %.3g): "
		         "G C B_N cannot be invertible; the outputs do not see the inputs at relative degree one", of->rank_cb, m,
		         of->cb_rcond);
	} else if (of->zero_max_re >= -DL_RIC_AXIS_TOL * na) {
		of->status = DL_SMC_OF_ZEROS;
		snprintf(of->msg, sizeof of->msg, "no output-feedback surface with a stable sliding motion: (A, B_N, C) has an "
		         "invariant zero with Re = %.6g >= 0 (%d zeros), and every surface s = G y keeps the zeros in its "
		         "sliding motion", of->zero_max_re, of->nzeros);
	} else if (!(of->g_resid <= DL_SMC_ROW_TOL)) {
		of->status = DL_SMC_OF_ROWSPACE;
		snprintf(of->msg, sizeof of->msg, "the full-state surface S is not of the form G C: ||G C - S|| = %.3g of ||S|| "
		         "(least squares); rank C B_N = m and the %d invariant zeros are stable (max Re %.6g), so an output "
		         "surface exists in principle, but it must be designed on the outputs, not taken from the full-state "
		         "LQR", of->g_resid, of->nzeros, of->nzeros ? of->zero_max_re : 0.0);
	} else {
		of->status = DL_SMC_OF_OK;
		snprintf(of->msg, sizeof of->msg, "s = G y realises the surface: ||G C - S|| = %.3g of ||S||, rank C B_N = m, "
		         "%s", of->g_resid, of->nzeros ? "every invariant zero stable" : "no invariant zeros");
	}
out:
	free(cb);
	if (code)
		dl_smc_of_free(of);
	return code;
}

/* dl_smc_output_design's objective: the spectral abscissa of the sliding
 * motion of s = G C x, z1' = (A11 - A12 K_G) z1, K_G = (G C T2')^-1 G C T1'. */
typedef struct {
	const dl_smc *d;
	const double *C;  /* p x n */
	int p;
	double *w;        /* scratch: GC (m x n), GCT' (m x n), G C T2' (m x m), K (m x r), M (r x r), m x n */
	int *piv;
	double _Complex *ev;
} of_ctx;

/* K_G into K (m x r); -1 when G C T2' is singular */
static int output_gain(const of_ctx *c, const double *G, double *K)
{
	const dl_smc *d = c->d;
	int n = d->n, m = d->m, r = d->r;
	double *gc = c->w, *gct = gc + (size_t)m * n, *s2 = gct + (size_t)m * n;
	dl_mat_mul(m, n, c->p, 1, G, 0, c->C, 0, 0, gc);
	dl_mat_mul(m, n, n, 1, gc, 0, d->T, 1, 0, gct);  /* [G C T1' | G C T2'] */
	for (int j = 0; j < m; j++)
		for (int i = 0; i < m; i++)
			s2[i + (long)j * m] = gct[i + (long)(r + j) * m];
	memcpy(K, gct, (size_t)m * r * sizeof *K);
	return dl_eig_solve(m, r, s2, K, c->piv) != 0 ? -1 : 0;
}

/* The sliding motion of s = G C x: K = K_G, its eigenvalues eig(A11 - A12
 * K) into ev (r) and their largest real part; +inf when G C T2' is
 * singular or the eigenvalues fail. */
static double sliding_poles(const of_ctx *c, const double *G, double *K, double _Complex *ev)
{
	const dl_smc *d = c->d;
	int m = d->m, r = d->r;
	double *M = c->w + 2 * (size_t)m * d->n + (size_t)m * m + (size_t)m * r, a = -INFINITY;
	if (output_gain(c, G, K) != 0)
		return GSL_POSINF;
	memcpy(M, d->A11, (size_t)r * r * sizeof *M);
	dl_mat_mul(r, r, m, -1, d->A12, 0, K, 0, 1, M);
	if (dl_eig_general(r, M, ev, NULL, NULL) != DL_OK)
		return GSL_POSINF;
	for (int i = 0; i < r; i++)
		a = fmax(a, creal(ev[i]));
	return isfinite(a) ? a : GSL_POSINF;
}

static double output_abscissa(const gsl_vector *x, void *par)
{
	const of_ctx *c = par;
	return sliding_poles(c, x->data, c->w + 2 * (size_t)c->d->m * c->d->n + (size_t)c->d->m * c->d->m, c->ev);
}

int dl_smc_output_design(dl_mat A, dl_mat B, dl_mat C, dl_smc *d, dl_smc_of *of, dl_err *e)
{
	int n = d->n, m = d->m, r = d->r, p = of->p, k = m * p, code = DL_OK, iter = 0, status;
	of_ctx c = {d, C.v, p, NULL, NULL, NULL};
	gsl_multimin_fminimizer *mn = NULL;
	gsl_vector *x = NULL, *step = NULL;
	double f0, best;
	(void)A;
	if (of->status != DL_SMC_OF_OK && of->status != DL_SMC_OF_ROWSPACE)
		return dl_err_set(e, DL_EDATA, "no surface on the outputs: %s", of->msg);
	c.w = malloc((2 * (size_t)m * n + (size_t)m * m + (size_t)m * r + (size_t)r * r + (size_t)m * n) * sizeof *c.w);
	c.piv = malloc((size_t)m * sizeof *c.piv);
	c.ev = malloc((size_t)r * sizeof *c.ev);
	x = gsl_vector_alloc(k);
	step = gsl_vector_alloc(k);
	mn = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, k);
	if (!c.w || !c.piv || !c.ev || !x || !step || !mn) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the output surface");
		goto out;
	}
	/* start: the least-squares G of the full-state surface, steps of a
	 * tenth of its size in every entry (the objective is invariant to G's
	 * scale for m = 1, so one direction is flat: harmless to the simplex) */
	double gmax = dl_mat_maxabs(m, p, of->G);
	for (int i = 0; i < k; i++) {
		gsl_vector_set(x, i, of->G[i]);
		gsl_vector_set(step, i, 0.1 * (gmax > 0 ? gmax : 1));
	}
	gsl_multimin_function F = {output_abscissa, (size_t)k, &c};
	/* the output surface nearest the full-state one (least squares) when
	 * its sliding motion is stable; else the simplex, stopped as soon as
	 * the abscissa is below the full-state design's (a surface as stable
	 * as the LQR's, no more: pushing further drives G to extreme entries
	 * whose input gain S dB_N(t) changes sign over the period) */
	f0 = output_abscissa(x, &c);
	best = f0;
	if (!(f0 < 0)) {
		double target = d->max_re_pole;
		gsl_multimin_fminimizer_set(mn, &F, x, step);
		do {
			iter++;
			if ((status = gsl_multimin_fminimizer_iterate(mn)))
				break;
			status = gsl_multimin_test_size(gsl_multimin_fminimizer_size(mn), OF_SIZE_TOL * gmax);
		} while (status == GSL_CONTINUE && iter < OF_MAX_ITER && !(mn->fval < target));
		best = mn->fval;
		gsl_vector_memcpy(x, mn->x);
	}
	if (!(best < 0)) {
		code = dl_err_set(e, DL_EDATA, "no surface on the outputs found with a stable sliding motion: the best spectral "
		                  "abscissa over G is %.6g (from %.6g at the least-squares G, %d simplex iterations)", best, f0,
		                  iter);
		goto out;
	}
	{	/* the surface: G normalised by (G C B)^-1, S = G C (S B = I), K, poles */
		double *gc = c.w, *sb = c.w + 2 * (size_t)m * n + (size_t)m * m + (size_t)m * r + (size_t)r * r;
		memcpy(of->G, x->data, (size_t)m * p * sizeof *of->G);
		dl_mat_mul(m, n, p, 1, of->G, 0, C.v, 0, 0, gc);
		dl_mat_mul(m, m, n, 1, gc, 0, B.v, 0, 0, sb);
		if (dl_eig_solve(m, p, sb, of->G, c.piv) != 0) {
			code = dl_err_set(e, DL_ENUM, "the output surface's G C B_N is singular");
			goto out;
		}
		dl_mat_mul(m, n, p, 1, of->G, 0, C.v, 0, 0, d->S);
		if (!isfinite(d->max_re_pole = sliding_poles(&c, of->G, d->K, d->poles))) {
			code = dl_err_set(e, DL_ENUM, "the output surface's sliding motion: G C T2' singular or no eigenvalues");
			goto out;
		}
		dl_mat_mul(m, m, n, 1, d->S, 0, B.v, 0, 0, sb);
		for (int i = 0; i < m; i++)
			sb[i + (long)i * m] -= 1;
		d->sb_err = dl_mat_fro(m, m, sb);
		of->g_resid = 0;
		of->status = DL_SMC_OF_OK;
		snprintf(of->msg, sizeof of->msg, "s = G y designed on the outputs: %s; the sliding motion's spectral "
		         "abscissa %.6g (the full-state surface's least-squares G: %.6g); the %d invariant zeros are among its "
		         "eigenvalues", iter ? "Nelder-Mead on the abscissa" : "the least-squares G of the full-state surface",
		         d->max_re_pole, f0, of->nzeros);
	}
out:
	if (mn)
		gsl_multimin_fminimizer_free(mn);
	if (x)
		gsl_vector_free(x);
	if (step)
		gsl_vector_free(step);
	free(c.w);
	free(c.piv);
	free(c.ev);
	return code;
}
