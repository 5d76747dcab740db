/* hill.h: harmonic balance for a periodic linear system (lib/ltv.h).
 *
 * Ansatz x(t) = e^{lambda t} q(t), q(t) = sum over a basis of harmonics
 * (cos k w t, sin k w t; w = omega, the base frequency).  Then
 *     M (lambda^2 q + 2 lambda q' + q'') + C (lambda q + q') + K q = 0
 * projected (Galerkin) on the same basis gives the quadratic eigenproblem
 *     (M_L lambda^2 + C_L lambda + K_L) Q = 0,
 *     M_L = P[M],  C_L = 2 P[M] D + P[C],  K_L = P[M] D^2 + P[C] D + P[K],
 * with P[X] the matrix of multiplication by X(t) truncated to the basis and
 * D the derivative on coefficients (exact: the basis is closed under d/dt).
 * Linearised with z = (Q, lambda Q):
 *     [ 0  I ; -K_L  -C_L ] z = lambda [ I  0 ; 0  M_L ] z,
 * solved by dggev (lib/eig.h; infinite eigenvalues flagged, not divided).
 *
 * Forms:
 *   Hill (harmonics 0..H): basis 1, cos k w t, sin k w t (k = 1..H),
 *        size n (2H + 1), pencil 2 n (2H + 1).  Exact for constant M, C,
 *        K; converges to the Floquet exponents as H grows.
 *   seed (the seed's eqs. 4.20-4.26): basis cos w t, sin w t only, no
 *        constant term, size 2n, pencil 4n.
 *
 * Each eigenvalue comes with copies lambda + i k w (the truncation breaks
 * the symmetry only near the edge).  Selection: the eigenvector's weight is
 * split over signed harmonics k = -H..H (complex exponentials e^{i k w t},
 * the weight of a dof's q_k = (Qc_k -+ i Qs_k)/2); k_dom is the one with the
 * most weight.  Physical (Hill form) = k_dom = 0: the copy whose mode is
 * dominated by its mean, the same rule as floquet's branch.  edge = weight
 * share on |k| = H: when a physical mode has edge > DL_HILL_EDGE_TOL, or the
 * count of physical eigenvalues is not 2n, H is too small (flag set).
 */
#ifndef DL_HILL_H
#define DL_HILL_H

#include "err.h"
#include "ltv.h"

#define DL_HILL_EDGE_TOL 1e-6

typedef struct dl_hill_opts {
	int H;            /* highest harmonic (Hill form), >= 0 */
	int seed_form;    /* 1: the seed's cos/sin w t basis, H ignored */
} dl_hill_opts;

typedef struct dl_hill {
	int n, nb, size, np;      /* dofs, basis functions, n*nb, pencil 2*size */
	int H;                    /* highest harmonic in the basis */
	double omega;
	double _Complex *lambda;  /* np eigenvalues (INFINITY when !finite) */
	int *finite;
	int *kdom;                /* dominant signed harmonic of each eigenvector */
	double *central;          /* weight share of k_dom */
	double *edge;             /* weight share of |k| = H */
	int *phys, nphys;         /* indices of the selected ones, by Im then Re */
	int ninf;
	int too_small;            /* 1: H too small (see above) */
	double max_edge;          /* largest edge share among the selected */
	double secs_build, secs_eig;
} dl_hill;

/* Build the pencil (A, B), column-major np x np, allocated here (free()). */
int dl_hill_pencil(const dl_ltv *L, const dl_hill_opts *o, double **A, double **B, int *np, dl_err *e);

/* Build, solve, select.  R freed by dl_hill_free (also after a failure).
 * DL_ENUM when dggev fails (message says why), when the pencil is singular
 * (det(M_L lambda^2 + C_L lambda + K_L) = 0 for every lambda: M, C, K all
 * zero, or with a common null vector, as rank-deficient M and K with C = 0)
 * or overflows (a huge omega or H: lib/eig.h); DL_ENOMEM. */
int dl_hill_compute(const dl_ltv *L, const dl_hill_opts *o, dl_hill *R, dl_err *e);
void dl_hill_free(dl_hill *R);

/* The physical eigenvalue nearest z (INFINITY when there is none): the
 * error of a Floquet exponent z against Hill's (harmonic-balance
 * --compare). */
double _Complex dl_hill_nearest(const dl_hill *R, double _Complex z);

#endif
