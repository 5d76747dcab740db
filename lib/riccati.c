/* riccati.c: see riccati.h.  All SLICOT calls of the project are in this file. */
#include "riccati.h"

#include <complex.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eig.h"

/* SLICOT's Fortran interface (no C header ships with libslicot-dev).
 * gfortran: INTEGER and LOGICAL are int, a CHARACTER*1 argument adds a
 * hidden size_t length after the last argument, in order. */
typedef int f_int;
void sb02od_(const char *dico, const char *jobb, const char *fact, const char *uplo, const char *jobl,
             const char *sort, const f_int *n, const f_int *m, const f_int *p, const double *a, const f_int *lda,
             const double *b, const f_int *ldb, const double *q, const f_int *ldq, const double *r, const f_int *ldr,
             const double *l, const f_int *ldl, double *rcond, double *x, const f_int *ldx, double *alfar,
             double *alfai, double *beta, double *s, const f_int *lds, double *t, const f_int *ldt, double *u,
             const f_int *ldu, const double *tol, f_int *iwork, double *dwork, const f_int *ldwork, f_int *bwork,
             f_int *info, size_t, size_t, size_t, size_t, size_t, size_t);
void sb02qd_(const char *job, const char *fact, const char *trana, const char *uplo, const char *lyapun,
             const f_int *n, const double *a, const f_int *lda, double *t, const f_int *ldt, double *u,
             const f_int *ldu, const double *g, const f_int *ldg, const double *q, const f_int *ldq, const double *x,
             const f_int *ldx, double *sep, double *rcond, double *ferr, f_int *iwork, double *dwork,
             const f_int *ldwork, f_int *info, size_t, size_t, size_t, size_t, size_t);

static int imax(int a, int b) { return a > b ? a : b; }

/* copy of the symmetric part (X + X')/2 of the n x n X into S */
static void sym_part(int n, const double *X, double *S)
{
	for (int j = 0; j < n; j++)
		for (int i = 0; i < n; i++)
			S[i + (long)j * n] = 0.5 * (X[i + (long)j * n] + X[j + (long)i * n]);
}

/* shapes and values of the four arguments; *n, *m from A and B */
static int check_args(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, int *n, int *m, dl_err *e)
{
	int code;
	if ((code = dl_mat_check(A, A.rows, A.rows, "A", e)) || (code = dl_mat_check(B, A.rows, B.cols, "B", e)) ||
	    (code = dl_mat_check(Q, A.rows, A.rows, "Q", e)) || (code = dl_mat_check(R, B.cols, B.cols, "R", e)))
		return code;
	*n = A.rows;
	*m = B.cols;
	return DL_OK;
}

/* symmetric weight W (k x k) into Ws: refuses asymmetry beyond
 * DL_RIC_SYM_TOL; definite = 1: W > 0, 0: W >= 0 (relative DL_RIC_PD_TOL) */
static int weight(const char *name, int k, const double *W, int definite, double *Ws, dl_err *e)
{
	double a = dl_mat_asym(k, W), *w;
	int code;

	if (a > DL_RIC_SYM_TOL)
		return dl_err_set(e, DL_EDATA, "%s is not symmetric: max |%s_ij - %s_ji| = %.3g of max |%s_ij| (> %.0e)", name,
		                  name, name, a, name, DL_RIC_SYM_TOL);
	sym_part(k, W, Ws);
	if (!(w = malloc((size_t)k * sizeof *w)))
		return dl_err_set(e, DL_ENOMEM, "out of memory for the eigenvalues of %s", name);
	code = dl_eig_symmetric(k, Ws, w, e);
	if (code == DL_OK && definite && !(w[k - 1] > 0 && w[0] > DL_RIC_PD_TOL * w[k - 1]))
		code = dl_err_set(e, DL_EDATA, "%s is not positive definite: eigenvalues from %.6g to %.6g (the smallest must "
		                  "exceed %.0e of the largest)", name, w[0], w[k - 1], DL_RIC_PD_TOL);
	if (code == DL_OK && !definite && w[0] < -DL_RIC_PD_TOL * fmax(w[k - 1], 0))
		code = dl_err_set(e, DL_EDATA, "%s is not positive semidefinite: smallest eigenvalue %.6g (largest %.6g)", name,
		                  w[0], w[k - 1]);
	free(w);
	return code;
}

int dl_care_stabilisable(dl_mat A, dl_mat B, double *pbh_min, dl_err *e)
{
	int code, n, m;
	double complex *lam = NULL;
	double *M = NULL, *E, na, nab, worst = 1;

	if ((code = dl_mat_check(A, A.rows, A.rows, "A", e)) || (code = dl_mat_check(B, A.rows, B.cols, "B", e)))
		return code;
	n = A.rows;
	m = B.cols;
	na = dl_mat_fro(n, n, A.v);
	nab = hypot(na, dl_mat_fro(n, m, B.v));
	lam = malloc((size_t)n * sizeof *lam);
	M = calloc(2 * (size_t)n * (n + m), sizeof *M);
	if (!lam || !M) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for the PBH test of a %d-state pair", n);
		goto out;
	}
	/* [A B] - lambda [I 0] */
	E = M + (size_t)n * (n + m);
	memcpy(M, A.v, (size_t)n * n * sizeof *M);
	memcpy(M + (size_t)n * n, B.v, (size_t)n * m * sizeof *M);
	for (int i = 0; i < n; i++)
		E[i + (long)i * n] = 1;
	if ((code = dl_eig_general(n, A.v, lam, NULL, e)))
		goto out;
	for (int k = 0; k < n; k++) {
		double re = creal(lam[k]), im = cimag(lam[k]), smin;
		if (re < -DL_RIC_AXIS_TOL * na || im < 0)  /* stable, or the conjugate of one tested */
			continue;
		if ((code = dl_eig_svd_shift(n, n + m, M, E, lam[k], &smin, NULL, e)))
			goto out;
		smin = nab > 0 ? smin / nab : 0;
		worst = fmin(worst, smin);
		if (smin <= DL_RIC_PBH_TOL) {
			code = dl_err_set(e, DL_EDATA, "(A, B) is not stabilisable: the mode lambda = %.6g%+.6gi of A (%s) is not "
			                  "controllable: sigma_min([A - lambda I, B]) = %.3g of ||[A B]||_F (PBH test, limit %.0e); "
			                  "no feedback u = -K x can move it", re, im,
			                  re > DL_RIC_AXIS_TOL * na ? "unstable" : "on the imaginary axis", smin, DL_RIC_PBH_TOL);
			goto out;
		}
	}
out:
	if (pbh_min)
		*pbh_min = worst;
	free(lam);
	free(M);
	return code;
}

static const char *sb02od_reason(int info)
{
	switch (info) {
	case 1: return "the extended Hamiltonian pencil is singular (possibly by rounding)";
	case 2: return "the QZ algorithm failed";
	case 3: return "the reordering of the generalised Schur form failed";
	case 4: return "after reordering, rounding moved eigenvalues across the imaginary axis (eigenvalues too close to it)";
	case 5: return "the Hamiltonian pencil does not have n stable eigenvalues: it has eigenvalues on (or within rounding "
		       "of) the imaginary axis, so no stabilising solution exists (is (Q, A) detectable, i.e. does Q weight "
		       "every mode of A on the axis?)";
	case 6: return "U11 is singular (rcond < eps): no stabilising solution P = U21 U11^-1";
	default: return "unexpected INFO";
	}
}

/* SB02QD's condition and error estimates for Ac = A - G P, G = B R^-1 B' */
static int care_cond(int n, const double *A, const double *G, const double *Q, const double *P, dl_care_info *info,
                     dl_err *e)
{
	f_int N = n, info_q = 0, ldw = imax(n * n + 5 * n, 4 * n * n) + 8 * n, *iw;
	double *t = malloc(((size_t)2 * n * n + (size_t)ldw) * sizeof *t), *u, *w;
	iw = malloc((size_t)n * n * sizeof *iw);
	if (!t || !iw) {
		free(t);
		free(iw);
		return dl_err_set(e, DL_ENOMEM, "out of memory for SB02QD's workspace");
	}
	u = t + (size_t)n * n;
	w = u + (size_t)n * n;
	sb02qd_("B", "N", "N", "U", "O", &N, A, &N, t, &N, u, &N, G, &N, Q, &N, P, &N, &info->sep, &info->rcond,
	        &info->ferr, iw, w, &ldw, &info_q, 1, 1, 1, 1, 1);
	free(t);
	free(iw);
	/* INFO = n+1: Ac and -Ac' share eigenvalues within rounding (Ac nearly
	 * singular on the axis); the estimates come from perturbed Lyapunov
	 * solves and are still the best available: kept, and the Hurwitz test
	 * below judges Ac. */
	if (info_q < 0 || (info_q > 0 && info_q <= n))
		return dl_err_set(e, DL_ENUM, "SB02QD: %s (INFO = %d)",
		                  info_q < 0 ? "an argument is invalid (a bug in riccati.c)" : "the QR algorithm failed on A - B K",
		                  (int)info_q);
	return DL_OK;
}

static int care_core(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, double *P, double *K, double complex *cl,
                     dl_care_info *info, dl_err *e)
{
	int code, n = 0, m = 0;
	f_int N, M, one = 1, lds, ldu, ldw, info_o = 0, *iw = NULL, *bw = NULL;
	double *ws = NULL, *qs, *rs, *ru, *x, *rb, *g, *pb, *res, *ac, *al, *ai, *be, *s, *t, *u, *dw, *pe;
	double complex *lam = NULL;
	dl_care_info in = { 0 };
	size_t nn, need;

	if ((code = check_args(A, B, Q, R, &n, &m, e)))
		return code;
	in.n = n;
	in.m = m;
	N = n;
	M = m;
	lds = 2 * n + m;
	ldu = 2 * n;
	ldw = imax(imax(14 * n + 23, 16 * n), imax(2 * n + m, 3 * m)) + 32 * lds;
	nn = (size_t)n * n;
	/* one block: Qs Rs Ru X RB G PB Res Ac | alfar alfai beta | S T U | dwork | eig(P) */
	need = 6 * nn + 2 * (size_t)m * m + 3 * (size_t)n * m + 6 * (size_t)n + (size_t)lds * lds + (size_t)lds * 2 * n
	       + (size_t)ldu * ldu + (size_t)ldw + n;
	ws = malloc(need * sizeof *ws);
	iw = malloc((size_t)imax(imax(1, m), 2 * n) * sizeof *iw);
	bw = malloc(2 * (size_t)n * sizeof *bw);
	lam = malloc((size_t)n * sizeof *lam);
	if (!ws || !iw || !bw || !lam) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a Riccati equation with %d states, %d inputs", n, m);
		goto out;
	}
	qs = ws;
	x = qs + nn;              /* B'P, then R^-1 B'P = K */
	rs = x + (size_t)m * n;
	ru = rs + (size_t)m * m;  /* LU of R */
	rb = ru + (size_t)m * m;  /* R^-1 B', m x n */
	g = rb + (size_t)m * n;   /* B R^-1 B' */
	pb = g + nn;              /* P B, n x m */
	res = pb + (size_t)n * m;
	ac = res + nn;
	al = ac + nn;
	ai = al + 2 * n;
	be = ai + 2 * n;
	s = be + 2 * n;
	t = s + (size_t)lds * lds;
	u = t + (size_t)lds * 2 * n;
	dw = u + (size_t)ldu * ldu;
	pe = dw + ldw;
	if ((code = weight("R", m, R.v, 1, rs, e)) || (code = weight("Q", n, Q.v, 0, qs, e)) ||
	    (code = dl_care_stabilisable(A, B, &in.pbh_min, e)))
		goto out;

	{
		double tol = 0, zero = 0;  /* TOL <= 0: SB02OD's default, eps */
		sb02od_("C", "B", "N", "U", "Z", "S", &N, &M, &M, A.v, &N, B.v, &N, qs, &N, rs, &M, &zero, &one,
		        &in.rcond_u11, P, &N, al, ai, be, s, &lds, t, &lds, u, &ldu, &tol, iw, dw, &ldw, bw, &info_o,
		        1, 1, 1, 1, 1, 1);
	}
	if (info_o < 0) {
		code = dl_err_set(e, DL_ENUM, "SB02OD: argument %d is invalid (a bug in riccati.c)", (int)-info_o);
		goto out;
	}
	if (info_o > 0) {
		code = dl_err_set(e, DL_ENUM, "Riccati equation (SB02OD, INFO = %d): %s", (int)info_o, sb02od_reason(info_o));
		goto out;
	}
	in.rcond_r = dw[1];
	in.asym = dl_mat_asym(n, P);
	sym_part(n, P, res);
	memcpy(P, res, nn * sizeof *P);

	/* K = R^-1 B' P, and R^-1 B' for G: R X = [B'P, B'] in one LU */
	{
		double *rhs = malloc((size_t)m * 2 * n * sizeof *rhs);
		int *piv = malloc((size_t)m * sizeof *piv);
		if (!rhs || !piv) {
			free(rhs);
			free(piv);
			code = dl_err_set(e, DL_ENOMEM, "out of memory for the LQR gain");
			goto out;
		}
		dl_mat_mul(m, n, n, 1, B.v, 1, P, 0, 0, rhs);
		for (int j = 0; j < n; j++)
			for (int i = 0; i < m; i++)
				rhs[i + (long)(n + j) * m] = B.v[j + (long)i * n];
		memcpy(ru, rs, (size_t)m * m * sizeof *ru);
		if (dl_eig_solve(m, 2 * n, ru, rhs, piv) != 0)
			code = dl_err_set(e, DL_ENUM, "R is singular in its LU factorisation (passed the eigenvalue test)");
		memcpy(x, rhs, (size_t)m * n * sizeof *x);
		memcpy(rb, rhs + (size_t)m * n, (size_t)m * n * sizeof *rb);
		free(rhs);
		free(piv);
		if (code)
			goto out;
	}
	dl_mat_mul(n, n, m, 1, B.v, 0, rb, 0, 0, g);
	/* closed loop A - B K */
	memcpy(ac, A.v, nn * sizeof *ac);
	dl_mat_mul(n, n, m, -1, B.v, 0, x, 0, 1, ac);
	if ((code = dl_eig_general(n, ac, lam, NULL, e)))
		goto out;
	in.cl_max_re = -INFINITY;
	for (int k = 0; k < n; k++)
		in.cl_max_re = fmax(in.cl_max_re, creal(lam[k]));
	/* residual A'P + PA - (PB) K + Q */
	memcpy(res, qs, nn * sizeof *res);
	dl_mat_mul(n, n, n, 1, A.v, 1, P, 0, 1, res);
	dl_mat_mul(n, n, n, 1, P, 0, A.v, 0, 1, res);
	dl_mat_mul(n, m, n, 1, P, 0, B.v, 0, 0, pb);
	dl_mat_mul(n, n, m, -1, pb, 0, x, 0, 1, res);
	{
		double np = dl_mat_fro(n, n, P), nr = dl_mat_fro(n, n, res);
		double sc = 2 * dl_mat_fro(n, n, A.v) * np + dl_mat_fro(n, n, qs) + dl_mat_fro(n, m, pb) * dl_mat_fro(m, n, x);
		in.residual = np > 0 ? nr / np : nr;
		in.residual_scaled = sc > 0 ? nr / sc : nr;
	}
	if ((code = care_cond(n, A.v, g, qs, P, &in, e)) || (code = dl_eig_symmetric(n, P, pe, e)))
		goto out;
	in.p_min = pe[0];
	in.p_max = pe[n - 1];

	if (!(in.cl_max_re < 0)) {
		code = dl_err_set(e, DL_ENUM, "the Riccati solution does not stabilise: max Re eig(A - B K) = %.3g "
		                  "(eigenvalues on the imaginary axis that Q does not weight?)", in.cl_max_re);
		goto out;
	}
	if (in.asym > DL_RIC_SYM_TOL) {
		code = dl_err_set(e, DL_ENUM, "the Riccati solution is not symmetric: %.3g relative (> %.0e)", in.asym,
		                  DL_RIC_SYM_TOL);
		goto out;
	}
	if (in.p_min < -(DL_RIC_PD_TOL + n * in.ferr) * fmax(in.p_max, 0)) {
		code = dl_err_set(e, DL_ENUM, "the Riccati solution is not positive semidefinite: eigenvalues from %.6g to "
		                  "%.6g (forward error bound %.3g)", in.p_min, in.p_max, in.ferr);
		goto out;
	}
	if (K)
		memcpy(K, x, (size_t)m * n * sizeof *K);
	if (cl)
		memcpy(cl, lam, (size_t)n * sizeof *cl);
out:
	if (info)
		*info = in;
	free(ws);
	free(iw);
	free(bw);
	free(lam);
	return code;
}

int dl_care(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, double *P, dl_care_info *info, dl_err *e)
{
	return care_core(A, B, Q, R, P, NULL, NULL, info, e);
}

int dl_lqr(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, double *K, double complex *cl, double *P, dl_care_info *info,
           dl_err *e)
{
	double *p = P;
	int code;
	if (!P && (A.rows < 1 || !(p = malloc((size_t)A.rows * A.rows * sizeof *p))))
		return A.rows < 1 ? dl_mat_check(A, A.rows, A.rows, "A", e)
		                  : dl_err_set(e, DL_ENOMEM, "out of memory for the Riccati solution");
	code = care_core(A, B, Q, R, p, K, cl, info, e);
	if (!P)
		free(p);
	return code;
}
