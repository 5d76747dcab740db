/* mat.h: small dense matrices as arguments, and the few products and norms
 * the control modules (lib/riccati.h, lib/smc.h) need around their LAPACK
 * and SLICOT calls.
 *
 * Layout: COLUMN-major, as lib/eig.h: a(i, j) = v[i + j*rows].
 *
 * The product is plain loops, not BLAS dgemm: the matrices here are a few
 * states across (n <= tens), the result is checked by residuals, and one
 * loop keeps every operand's transposition explicit at the call.
 */
#ifndef DL_MAT_H
#define DL_MAT_H

#include "err.h"

/* A matrix argument: rows x cols, COLUMN-major, leading dimension rows.
 * DL_MAT(r, c, v) builds one in place; DL_MAT_NONE (rows = cols = 0, v =
 * NULL) stands for "not given" where a function documents a default. */
typedef struct dl_mat {
	int rows, cols;
	const double *v;
} dl_mat;
#define DL_MAT(r, c, v) ((dl_mat){ (r), (c), (v) })
#define DL_MAT_NONE ((dl_mat){ 0, 0, 0 })

/* C = alpha op(A) op(B) + beta C, C m x n, op(A) m x k, op(B) k x n; op(X)
 * = X' when tX is nonzero (then X is stored k x m, resp. n x k).  beta = 0
 * ignores C's old contents.  C must not overlap A or B. */
void dl_mat_mul(int m, int n, int k, double alpha, const double *A, int tA, const double *B, int tB, double beta,
                double *C);

/* Frobenius norm and largest |entry| of the m x n matrix A. */
double dl_mat_fro(int m, int n, const double *A);
double dl_mat_maxabs(int m, int n, const double *A);

/* max |A_ij - A_ji| / max |A_ij| of a square A (0 for A = 0). */
double dl_mat_asym(int n, const double *A);

/* Is M a rows x cols matrix with finite entries?  DL_OK, DL_EUSAGE naming
 * `name` (M empty or NULL, or not rows x cols: both shapes said), or
 * DL_EDATA naming the first entry that is NaN or infinite. */
int dl_mat_check(dl_mat M, int rows, int cols, const char *name, dl_err *e);

#endif
