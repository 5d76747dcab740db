/* eig.c: see eig.h.  All LAPACK calls of the project are in this file. */
#include "eig.h"

#include <complex.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapack.h>

static double fro(int n, const double *A)
{
	double s = 0;
	for (long i = 0; i < (long)n * n; i++)
		s += A[i] * A[i];
	return sqrt(s);
}

/* LAPACK's real eigenvector storage to complex columns: a complex pair
 * (wi[j] > 0, wi[j+1] < 0) is v_j = VR(:,j) + i VR(:,j+1), v_{j+1} its
 * conjugate.  Each column scaled to unit 2-norm. */
static void unpack_vectors(int n, const double *wi, const double *VR, double complex *V)
{
	for (int j = 0; j < n; j++) {
		double s = 0;
		if (wi[j] != 0 && j + 1 < n) {
			for (int i = 0; i < n; i++) {
				V[i + (long)j * n] = VR[i + (long)j * n] + I * VR[i + (long)(j + 1) * n];
				V[i + (long)(j + 1) * n] = VR[i + (long)j * n] - I * VR[i + (long)(j + 1) * n];
			}
			for (int i = 0; i < n; i++)
				s += creal(V[i + (long)j * n] * conj(V[i + (long)j * n]));
			s = s > 0 ? 1 / sqrt(s) : 1;
			for (int i = 0; i < n; i++) {
				V[i + (long)j * n] *= s;
				V[i + (long)(j + 1) * n] *= s;
			}
			j++;
			continue;
		}
		for (int i = 0; i < n; i++) {
			V[i + (long)j * n] = VR[i + (long)j * n];
			s += VR[i + (long)j * n] * VR[i + (long)j * n];
		}
		s = s > 0 ? 1 / sqrt(s) : 1;
		for (int i = 0; i < n; i++)
			V[i + (long)j * n] *= s;
	}
}

int dl_eig_general(int n, const double *A, double complex *w, double complex *V, dl_err *e)
{
	lapack_int N = n, lda = n, ldvl = 1, ldvr = n, lwork = -1, info = 0;
	double q, *a = NULL, *wr = NULL, *wi = NULL, *vr = NULL, *work = NULL;
	char jl = 'N', jr = V ? 'V' : 'N';
	int code = DL_OK;

	if (n <= 0)
		return dl_err_set(e, DL_EUSAGE, "eigenproblem of size %d", n);
	a = malloc((size_t)n * n * sizeof *a);
	wr = malloc(2 * (size_t)n * sizeof *wr);
	vr = V ? malloc((size_t)n * n * sizeof *vr) : NULL;
	if (!a || !wr || (V && !vr)) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d eigenproblem", n, n);
		goto out;
	}
	wi = wr + n;
	memcpy(a, A, (size_t)n * n * sizeof *a);
	LAPACK_dgeev(&jl, &jr, &N, a, &lda, wr, wi, NULL, &ldvl, vr, &ldvr, &q, &lwork, &info);
	lwork = info == 0 ? (lapack_int)q : 4 * n;
	work = malloc((size_t)lwork * sizeof *work);
	if (!work) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dgeev's workspace");
		goto out;
	}
	LAPACK_dgeev(&jl, &jr, &N, a, &lda, wr, wi, NULL, &ldvl, vr, &ldvr, work, &lwork, &info);
	if (info < 0) {
		code = dl_err_set(e, DL_ENUM, "dgeev: argument %d is invalid (a bug in eig.c)", (int)-info);
		goto out;
	}
	if (info > 0) {
		code = dl_err_set(e, DL_ENUM, "dgeev: the QR algorithm failed to converge (%d eigenvalues not computed)",
		                  (int)info);
		goto out;
	}
	for (int j = 0; j < n; j++)
		w[j] = wr[j] + I * wi[j];
	if (V)
		unpack_vectors(n, wi, vr, V);
out:
	free(a);
	free(wr);
	free(vr);
	free(work);
	return code;
}

int dl_eig_pencil(int n, const double *A, const double *B, double complex *lambda, int *finite,
                  double complex *V, int *ninf, dl_err *e)
{
	lapack_int N = n, ld = n, ldvl = 1, lwork = -1, info = 0;
	double q, *a = NULL, *b = NULL, *ar = NULL, *ai, *be, *vr = NULL, *work = NULL;
	char jl = 'N', jr = V ? 'V' : 'N';
	int code = DL_OK, count = 0;
	double na, nb;

	if (n <= 0)
		return dl_err_set(e, DL_EUSAGE, "pencil of size %d", n);
	a = malloc(2 * (size_t)n * n * sizeof *a);
	ar = malloc(3 * (size_t)n * sizeof *ar);
	vr = V ? malloc((size_t)n * n * sizeof *vr) : NULL;
	if (!a || !ar || (V && !vr)) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a pencil of size %d", n);
		goto out;
	}
	b = a + (size_t)n * n;
	ai = ar + n;
	be = ai + n;
	memcpy(a, A, (size_t)n * n * sizeof *a);
	memcpy(b, B, (size_t)n * n * sizeof *b);
	na = fro(n, A);
	nb = fro(n, B);
	if (!isfinite(na) || !isfinite(nb)) {  /* dggev's result on inf or nan entries is meaningless */
		code = dl_err_set(e, DL_ENUM, "the pencil has an infinite or NaN entry (an overflow upstream)");
		goto out;
	}
	LAPACK_dggev(&jl, &jr, &N, a, &ld, b, &ld, ar, ai, be, NULL, &ldvl, vr, &ld, &q, &lwork, &info);
	lwork = info == 0 ? (lapack_int)q : 8 * n;
	if (lwork < 8 * n)
		lwork = 8 * n;
	work = malloc((size_t)lwork * sizeof *work);
	if (!work) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dggev's workspace");
		goto out;
	}
	LAPACK_dggev(&jl, &jr, &N, a, &ld, b, &ld, ar, ai, be, NULL, &ldvl, vr, &ld, work, &lwork, &info);
	if (info < 0) {
		code = dl_err_set(e, DL_ENUM, "dggev: argument %d is invalid (a bug in eig.c)", (int)-info);
		goto out;
	}
	if (info > 0) {
		if (info <= n)
			code = dl_err_set(e, DL_ENUM, "dggev: the QZ iteration failed (eigenvalues %d..%d not computed); "
			                  "the pencil may be singular (det(A - lambda B) = 0 for all lambda)", 1, (int)info);
		else
			code = dl_err_set(e, DL_ENUM, "dggev: %s failed (INFO = %d)", info == n + 1 ? "dhgeqz" : "dtgevc",
			                  (int)info);
		goto out;
	}
	for (int j = 0; j < n; j++) {
		/* alpha = beta = 0 (to working precision): det(A - lambda B) vanishes
		 * for every lambda, and no eigenvalue means anything */
		if (cabs(ar[j] + I * ai[j]) <= n * DL_EIG_INF_TOL * DBL_EPSILON * na &&
		    fabs(be[j]) <= n * DL_EIG_INF_TOL * DBL_EPSILON * nb) {
			code = dl_err_set(e, DL_ENUM, "the pencil is singular: det(A - lambda B) = 0 for every lambda "
			                  "(alpha = beta = 0 at eigenvalue %d of %d)", j + 1, n);
			goto out;
		}
	}
	for (int j = 0; j < n; j++) {
		double complex al = ar[j] + I * ai[j];
		/* beta ~ 0 relative to alpha and the scales of A and B: infinite */
		if (fabs(be[j]) * na <= DL_EIG_INF_TOL * DBL_EPSILON * cabs(al) * nb || be[j] == 0) {
			finite[j] = 0;
			lambda[j] = INFINITY;
			count++;
		} else {
			finite[j] = 1;
			lambda[j] = al / be[j];
		}
	}
	if (ninf)
		*ninf = count;
	if (V)
		unpack_vectors(n, ai, vr, V);
out:
	free(a);
	free(ar);
	free(vr);
	free(work);
	return code;
}

/* log|det A| and the sign of det A from one LU (dgetrf) of a copy of A:
 * log|det| = sum log|u_ii|, never a product that under- or overflows.  An
 * exactly singular A gives *sign = 0 and *logabs = -INFINITY. */
int dl_eig_logdet(int n, const double *A, double *logabs, int *sign, dl_err *e)
{
	lapack_int N = n, info = 0, *ipiv;
	double *a, l = 0;
	int s = 1;

	a = malloc((size_t)n * n * sizeof *a);
	ipiv = malloc((size_t)n * sizeof *ipiv);
	if (!a || !ipiv) {
		free(a);
		free(ipiv);
		return dl_err_set(e, DL_ENOMEM, "out of memory for a determinant");
	}
	memcpy(a, A, (size_t)n * n * sizeof *a);
	LAPACK_dgetrf(&N, &N, a, &N, ipiv, &info);
	if (info < 0) {
		free(a);
		free(ipiv);
		return dl_err_set(e, DL_ENUM, "dgetrf: argument %d is invalid (a bug in eig.c)", (int)-info);
	}
	for (int i = 0; i < n; i++) {
		double u = a[i + (long)i * n];
		if (ipiv[i] != i + 1)
			s = -s;
		if (u < 0)
			s = -s;
		if (u == 0)
			s = 0;
		l += log(fabs(u));
	}
	*logabs = s ? l : -INFINITY;
	*sign = s;
	free(a);
	free(ipiv);
	return DL_OK;
}

int dl_eig_det(int n, const double *A, double *det, dl_err *e)
{
	double l;
	int s, code = dl_eig_logdet(n, A, &l, &s, e);
	if (code == DL_OK)
		*det = s * exp(l);
	return code;
}

int dl_eig_solve(int n, int nrhs, double *A, double *B, int *ipiv)
{
	lapack_int N = n, R = nrhs, info = 0;
	char tr = 'N';
	LAPACK_dgetrf(&N, &N, A, &N, (lapack_int *)ipiv, &info);
	if (info != 0)
		return info > 0 ? (int)info : -1;
	LAPACK_dgetrs(&tr, &N, &R, A, &N, (lapack_int *)ipiv, B, &N, &info);
	return info == 0 ? 0 : -1;
}

int dl_eig_symmetric(int n, const double *A, double *w, dl_err *e)
{
	lapack_int N = n, lwork = -1, info = 0;
	double q, *a = NULL, *work = NULL;
	char jobz = 'N', uplo = 'U';
	int code = DL_OK;

	if (n <= 0)
		return dl_err_set(e, DL_EUSAGE, "symmetric eigenproblem of size %d", n);
	a = malloc((size_t)n * n * sizeof *a);
	if (!a)
		return dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d symmetric eigenproblem", n, n);
	memcpy(a, A, (size_t)n * n * sizeof *a);
	LAPACK_dsyev(&jobz, &uplo, &N, a, &N, w, &q, &lwork, &info);
	lwork = info == 0 ? (lapack_int)q : 3 * n;
	if (lwork < 3 * n)
		lwork = 3 * n;
	work = malloc((size_t)lwork * sizeof *work);
	if (!work) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dsyev's workspace");
		goto out;
	}
	LAPACK_dsyev(&jobz, &uplo, &N, a, &N, w, work, &lwork, &info);
	if (info < 0)
		code = dl_err_set(e, DL_ENUM, "dsyev: argument %d is invalid (a bug in eig.c)", (int)-info);
	else if (info > 0)
		code = dl_err_set(e, DL_ENUM, "dsyev: the QL/QR iteration failed to converge (%d off-diagonal elements)",
		                  (int)info);
out:
	free(a);
	free(work);
	return code;
}

int dl_eig_svd(int m, int n, const double *A, double *s, dl_err *e)
{
	lapack_int M = m, N = n, ldu = 1, lwork = -1, info = 0;
	double q, *a = NULL, *work = NULL;
	char ju = 'N', jv = 'N';
	int code = DL_OK, k = m < n ? m : n;

	if (m <= 0 || n <= 0)
		return dl_err_set(e, DL_EUSAGE, "singular values of a %d x %d matrix", m, n);
	a = malloc((size_t)m * n * sizeof *a);
	if (!a)
		return dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d SVD", m, n);
	memcpy(a, A, (size_t)m * n * sizeof *a);
	LAPACK_dgesvd(&ju, &jv, &M, &N, a, &M, s, NULL, &ldu, NULL, &ldu, &q, &lwork, &info);
	lwork = info == 0 ? (lapack_int)q : 5 * (m > n ? m : n);
	if (lwork < 5 * k + (m > n ? m : n))
		lwork = 5 * k + (m > n ? m : n);
	work = malloc((size_t)lwork * sizeof *work);
	if (!work) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dgesvd's workspace");
		goto out;
	}
	LAPACK_dgesvd(&ju, &jv, &M, &N, a, &M, s, NULL, &ldu, NULL, &ldu, work, &lwork, &info);
	if (info < 0)
		code = dl_err_set(e, DL_ENUM, "dgesvd: argument %d is invalid (a bug in eig.c)", (int)-info);
	else if (info > 0)
		code = dl_err_set(e, DL_ENUM, "dgesvd: the bidiagonal QR iteration failed (%d superdiagonals)", (int)info);
out:
	free(a);
	free(work);
	return code;
}

int dl_eig_qr(int m, int n, const double *A, double *Q, double *R, dl_err *e)
{
	lapack_int M = m, N = n, K = n, lwork = -1, info = 0;
	double q1, q2, *tau = NULL, *work = NULL;
	int code = DL_OK;

	if (n <= 0 || m < n)
		return dl_err_set(e, DL_EUSAGE, "QR of a %d x %d matrix (need rows >= columns >= 1)", m, n);
	tau = malloc((size_t)n * sizeof *tau);
	if (!tau)
		return dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d QR", m, n);
	/* the reflectors are built in Q's first n columns, then expanded in place */
	memcpy(Q, A, (size_t)m * n * sizeof *Q);
	LAPACK_dgeqrf(&M, &N, Q, &M, tau, &q1, &lwork, &info);
	LAPACK_dorgqr(&M, &M, &K, Q, &M, tau, &q2, &lwork, &info);
	lwork = (lapack_int)fmax(fmax(q1, q2), (double)m);
	work = malloc((size_t)lwork * sizeof *work);
	if (!work) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dgeqrf's workspace");
		goto out;
	}
	LAPACK_dgeqrf(&M, &N, Q, &M, tau, work, &lwork, &info);
	if (info != 0) {
		code = dl_err_set(e, DL_ENUM, "dgeqrf: argument %d is invalid (a bug in eig.c)", (int)-info);
		goto out;
	}
	for (int j = 0; j < n; j++)
		for (int i = 0; i < m; i++)
			R[i + (long)j * m] = i <= j ? Q[i + (long)j * m] : 0;
	LAPACK_dorgqr(&M, &M, &K, Q, &M, tau, work, &lwork, &info);
	if (info != 0)
		code = dl_err_set(e, DL_ENUM, "dorgqr: argument %d is invalid (a bug in eig.c)", (int)-info);
out:
	free(tau);
	free(work);
	return code;
}

int dl_eig_lstsq(int m, int n, int nrhs, const double *A, const double *B, double *X, double rcond, int *rank,
                 dl_err *e)
{
	lapack_int M = m, N = n, R = nrhs, ldb = m > n ? m : n, lwork = -1, liwork = 0, info = 0, rk = 0;
	lapack_int *iwork = NULL;
	double q, *a = NULL, *b = NULL, *s = NULL, *work = NULL;
	int code = DL_OK, k = m < n ? m : n;

	if (m <= 0 || n <= 0 || nrhs <= 0)
		return dl_err_set(e, DL_EUSAGE, "least squares with a %d x %d matrix and %d right-hand sides", m, n, nrhs);
	a = malloc((size_t)m * n * sizeof *a);
	b = calloc((size_t)ldb * nrhs, sizeof *b);
	s = malloc((size_t)k * sizeof *s);
	if (!a || !b || !s) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d least-squares problem", m, n);
		goto out;
	}
	memcpy(a, A, (size_t)m * n * sizeof *a);
	for (int j = 0; j < nrhs; j++)
		memcpy(b + (long)j * ldb, B + (long)j * m, (size_t)m * sizeof *b);
	LAPACK_dgelsd(&M, &N, &R, a, &M, b, &ldb, s, &rcond, &rk, &q, &lwork, &liwork, &info);
	if (info != 0) {
		code = dl_err_set(e, DL_ENUM, "dgelsd (workspace query): INFO = %d (a bug in eig.c)", (int)info);
		goto out;
	}
	lwork = (lapack_int)q;
	work = malloc((size_t)lwork * sizeof *work);
	iwork = malloc((size_t)(liwork > 1 ? liwork : 1) * sizeof *iwork);
	if (!work || !iwork) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for dgelsd's workspace");
		goto out;
	}
	LAPACK_dgelsd(&M, &N, &R, a, &M, b, &ldb, s, &rcond, &rk, work, &lwork, iwork, &info);
	if (info < 0) {
		code = dl_err_set(e, DL_ENUM, "dgelsd: argument %d is invalid (a bug in eig.c)", (int)-info);
		goto out;
	}
	if (info > 0) {
		code = dl_err_set(e, DL_ENUM, "dgelsd: the SVD failed to converge (%d superdiagonals)", (int)info);
		goto out;
	}
	for (int j = 0; j < nrhs; j++)
		memcpy(X + (long)j * n, b + (long)j * ldb, (size_t)n * sizeof *X);
	if (rank)
		*rank = (int)rk;
out:
	free(a);
	free(b);
	free(s);
	free(work);
	free(iwork);
	return code;
}

int dl_eig_svd_shift(int m, int n, const double *A, const double *E, double complex z, double *smin, double *smax,
                     dl_err *e)
{
	int cplx = cimag(z) != 0, r = cplx ? 2 * m : m, c = cplx ? 2 * n : n, k = r < c ? r : c, code;
	double re = creal(z), im = cimag(z), *M, *s;

	if (m <= 0 || n <= 0)
		return dl_err_set(e, DL_EUSAGE, "singular values of a %d x %d pencil", m, n);
	M = malloc(((size_t)r * c + (size_t)k) * sizeof *M);
	if (!M)
		return dl_err_set(e, DL_ENOMEM, "out of memory for a %d x %d SVD", r, c);
	s = M + (size_t)r * c;
	/* A - z E = (A - re E) - i im E; complex: [[Xr -Xi]; [Xi Xr]], Xi = -im E */
	for (int blk = 0; blk < (cplx ? 2 : 1); blk++)
		for (int j = 0; j < n; j++)
			for (int i = 0; i < m; i++) {
				double xr = A[i + (long)j * m] - re * E[i + (long)j * m], xi = -im * E[i + (long)j * m];
				M[blk * m + i + (long)(blk * n + j) * r] = xr;
				if (cplx)
					M[(1 - blk) * m + i + (long)(blk * n + j) * r] = blk ? -xi : xi;
			}
	code = dl_eig_svd(r, c, M, s, e);
	if (code == DL_OK) {
		if (smin)
			*smin = s[k - 1];
		if (smax)
			*smax = s[0];
	}
	free(M);
	return code;
}
