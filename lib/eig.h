/* eig.h: dense eigenproblems and small linear solves.  The only module that
 * calls LAPACK (Fortran interface through <lapack.h>; no LAPACKE, so no
 * hidden row-major transposes or allocations around the calls we time).
 *
 * Complex values are C99 double _Complex (no <complex.h> here: its macro I
 * would clash with parameter names in other headers).
 *
 * Layout: every matrix here is COLUMN-MAJOR, as LAPACK: a(i, j) =
 * a[i + j*n].  (The streams of lib/ltv.h are row-major per record; the
 * callers convert.)  Eigenvectors come back the same way, one per column.
 *
 *   dl_eig_general  A v = mu v                  dgeev, right vectors
 *   dl_eig_pencil   A v = lambda B v            dggev, right vectors;
 *                   lambda = alpha / beta only when beta is not ~0
 *   dl_eig_det      det A                       dgetrf
 *   dl_eig_logdet   log|det A| and its sign     dgetrf (no under/overflow)
 *   dl_eig_solve    A X = B in place            dgetrf + dgetrs, no malloc
 *   dl_eig_symmetric  eigenvalues of A = A'     dsyev, ascending
 *   dl_eig_svd      singular values             dgesvd, descending
 *   dl_eig_qr       A = Q R, Q square           dgeqrf + dorgqr
 *   dl_eig_lstsq    min ||A X - B||, min ||X||  dgelsd (SVD, rank by rcond)
 *   dl_eig_svd_shift  sigma_min, sigma_max of A - z E, z complex   dgesvd
 *
 * Infinite eigenvalues of a pencil: LAPACK returns (alpha, beta) with beta
 * exactly or nearly zero when B is singular.  We call an eigenvalue infinite
 * when |beta| * ||A||_F <= DL_EIG_INF_TOL * eps * |alpha| * ||B||_F, i.e.
 * when |lambda| exceeds ||A|| / (DL_EIG_INF_TOL eps ||B||): beyond that a
 * backward-stable result cannot tell it from infinity.  Such entries get
 * finite[j] = 0 and lambda[j] = INFINITY (real part), never alpha/0.
 *
 * Singular pencils: when det(A - lambda B) vanishes for every lambda (a
 * common null vector of A and B, all-zero coefficients), QZ returns a pair
 * with alpha = beta = 0.  dl_eig_pencil refuses the pencil (DL_ENUM) when
 * some pair has |alpha| <= n DL_EIG_INF_TOL eps ||A||_F and |beta| <=
 * n DL_EIG_INF_TOL eps ||B||_F: QZ is backward stable with an error of a
 * modest multiple of n eps ||.||, so such a pair is that of an exactly
 * singular pencil within rounding.  Inf or NaN entries are refused too.
 */
#ifndef DL_EIG_H
#define DL_EIG_H


#include "err.h"

#define DL_EIG_INF_TOL 64.0

/* Eigenvalues w[0..n) of the n x n matrix A (not modified) and, when V is
 * not NULL, right eigenvectors V (n x n complex, column j for w[j], unit
 * 2-norm).  DL_ENUM when dgeev fails to converge (INFO > 0), DL_ENOMEM. */
int dl_eig_general(int n, const double *A, double _Complex *w, double _Complex *V, dl_err *e);

/* Generalised eigenvalues of the pencil (A, B), both n x n, not modified.
 * lambda[j] finite when finite[j] = 1 (see the rule above), V as for
 * dl_eig_general (may be NULL).  *ninf (may be NULL) receives the count of
 * infinite ones.  DL_ENUM when dggev fails (INFO > 0: QZ iteration failed,
 * or INFO = n+1, n+2: dhgeqz or dtgevc failed), when the pencil is singular
 * or has a non-finite entry (above). */
int dl_eig_pencil(int n, const double *A, const double *B, double _Complex *lambda, int *finite,
                  double _Complex *V, int *ninf, dl_err *e);

/* Determinant of A (n x n, not modified) by LU with partial pivoting.
 * Returns DL_OK (det 0 for an exactly singular A) or DL_ENOMEM. */
int dl_eig_det(int n, const double *A, double *det, dl_err *e);

/* log|det A| and sign (+1, -1; 0 with -INFINITY for an exactly singular A)
 * from the same LU: sum of log|u_ii|, for determinants outside the range
 * of a double (monodromies of strongly damped systems).  DL_OK or
 * DL_ENOMEM. */
int dl_eig_logdet(int n, const double *A, double *logabs, int *sign, dl_err *e);

/* Solve A X = B for X: A n x n overwritten by its LU factors, B n x nrhs
 * (leading dimension n) overwritten by X, ipiv n ints of scratch.  For the
 * right-hand sides of integrators: no allocation, no message.  Returns 0,
 * or k > 0 when U(k,k) is exactly zero (A singular). */
int dl_eig_solve(int n, int nrhs, double *A, double *B, int *ipiv);

/* Eigenvalues w[0..n) (ascending) of the symmetric n x n matrix A (not
 * modified; only its upper triangle is read).  DL_ENUM when dsyev fails. */
int dl_eig_symmetric(int n, const double *A, double *w, dl_err *e);

/* Singular values s[0..min(m,n)) (descending) of the m x n matrix A (not
 * modified).  DL_ENUM when dgesvd fails to converge. */
int dl_eig_svd(int m, int n, const double *A, double *s, dl_err *e);

/* Householder QR of the m x n matrix A (m >= n >= 1, not modified): Q is m
 * x m orthogonal (the full basis: its last m - n columns span the
 * orthogonal complement of range A when A has rank n), R is m x n, upper
 * triangular, zero below the diagonal, A = Q R.  No pivoting: the signs of
 * diag R are LAPACK's. */
int dl_eig_qr(int m, int n, const double *A, double *Q, double *R, dl_err *e);

/* Minimum-norm least-squares solution X (n x nrhs) of A X = B, A m x n, B m
 * x nrhs (neither modified), by the SVD (dgelsd): singular values below
 * rcond * sigma_max count as zero (rcond < 0: machine precision).  *rank
 * (may be NULL) receives the effective rank. */
int dl_eig_lstsq(int m, int n, int nrhs, const double *A, const double *B, double *X, double rcond, int *rank,
                 dl_err *e);

/* Extreme singular values of the complex m x n matrix A - z E (A, E real,
 * not modified; z complex), for rank tests of pencils (PBH, Rosenbrock).
 * For Im z != 0 through the real embedding [[X_r, -X_i], [X_i, X_r]] (2m x
 * 2n), whose singular values are those of X = X_r + i X_i, each twice: no
 * complex LAPACK needed.  smin = the min(m, n)-th, smax = the largest (either
 * may be NULL). */
int dl_eig_svd_shift(int m, int n, const double *A, const double *E, double _Complex z, double *smin, double *smax,
                     dl_err *e);

#endif
