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
 *   dl_eig_solve    A X = B in place            dgetrf + dgetrs, no malloc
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

/* Solve A X = B for X: A n x n overwritten by its LU factors, B n x nrhs
 * (leading dimension n) overwritten by X, ipiv n ints of scratch.  For the
 * right-hand sides of integrators: no allocation, no message.  Returns 0,
 * or k > 0 when U(k,k) is exactly zero (A singular). */
int dl_eig_solve(int n, int nrhs, double *A, double *B, int *ipiv);

#endif
