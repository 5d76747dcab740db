/* riccati.h: the continuous algebraic Riccati equation and the LQR gain.
 *
 *     A'P + P A - P B R^-1 B' P + Q = 0,   K = R^-1 B' P,   A - B K Hurwitz
 *
 * A n x n, B n x m, Q = Q' >= 0 n x n, R = R' > 0 m x m; P = P' >= 0 is the
 * stabilising solution (the one that makes A - B K Hurwitz), K the optimal
 * state feedback u = -K x of min int x'Qx + u'Ru dt.
 *
 * Solver: SLICOT SB02OD (Debian's libslicot-dev), the only module that
 * calls SLICOT.  Why SLICOT and not LAPACK's Schur method on the Hamiltonian
 * [A -BR^-1B'; -Q -A'] (dgees ordered, P = U21 U11^-1):
 *   - SB02OD is Van Dooren's deflating-subspace method on the extended
 *     (2n+m) pencil [A 0 B; Q A' 0; 0 B' R] - s [I 0 0; 0 -I 0; 0 0 0],
 *     compressed to order 2n by an orthogonal factorisation of [B; 0; R]:
 *     R is never inverted, so an ill-conditioned R (cheap control, the
 *     regime of a sliding-surface design that wants a fast reduced loop)
 *     costs accuracy only through its own condition, not through B R^-1 B'
 *     formed in floating point;
 *   - it scales Q and R, orders the generalised Schur form (dgges with its
 *     own select functions), checks that exactly n eigenvalues are stable
 *     (INFO = 5 otherwise: eigenvalues on the imaginary axis, no
 *     stabilising solution) and estimates rcond(U11) (dgecon), all in a
 *     library that Octave's control package and python-control rest on;
 *   - SLICOT SB02QD then gives what rcond(U11) does not: the condition
 *     number of the equation itself (Byers / Ghavimi-Laub: sep(Ac, -Ac'),
 *     the norms of the Lyapunov operators) and a forward error bound.
 * The price is one Debian package and Fortran prototypes declared in
 * riccati.c (gfortran convention: everything by reference, INTEGER and
 * LOGICAL 32-bit, one hidden size_t length per CHARACTER argument at the
 * end).  SLICOT reports illegal arguments through XERBLA, which stops the
 * process: riccati.c checks every dimension before calling, so that can
 * only be a bug here.  The rest (matrix products for the residual and K,
 * the checks) is plain loops over n <= tens: no BLAS call is worth its
 * interface at these sizes.
 *
 * Checks, in order, each refusal a one-line dl_err:
 *   shapes: A square n x n (n >= 1), B n x m (m >= 1), Q n x n, R m x m,
 *     every entry finite (DL_EUSAGE for a shape, DL_EDATA for a value);
 *   symmetry: max |Q_ij - Q_ji| <= DL_RIC_SYM_TOL max |Q_ij|, same for R;
 *     then the symmetric parts are used (DL_EDATA);
 *   R > 0: lambda_min(R) > DL_RIC_PD_TOL lambda_max(R) (dsyev; DL_EDATA);
 *   Q >= 0: lambda_min(Q) >= -DL_RIC_PD_TOL max(lambda_max(Q), 0) (DL_EDATA:
 *     an indefinite Q is not an LQR weight and its P need not be >= 0);
 *   stabilisable (PBH): every eigenvalue lambda of A with Re lambda >=
 *     -DL_RIC_AXIS_TOL ||A||_F (the axis and the right half-plane, with a
 *     margin for the eigenvalue's rounding) must have
 *         sigma_min([A - lambda I, B]) > DL_RIC_PBH_TOL ||[A B]||_F
 *     (the complex matrix through its real embedding [[Re -Im], [Im Re]],
 *     whose singular values are those of [A - lambda I, B] twice; DL_EDATA,
 *     naming the mode);
 *   the solve (DL_ENUM with SB02OD's reason: no stabilising solution when
 *     (Q, A) has unobservable modes on the imaginary axis, singular U11);
 *   the result: A - B K Hurwitz (max Re < 0); P symmetric to
 *     DL_RIC_SYM_TOL (SB02OD returns (X + X')/2 already: a guard); P >= 0:
 *     lambda_min(P) >= -(DL_RIC_PD_TOL + n ferr) lambda_max(P), the
 *     eigenvalue floor widened by SB02QD's forward error bound (a singular
 *     P, from a Q that weights no stable mode, has eigenvalues at rounding
 *     level of either sign) (DL_ENUM otherwise).
 *
 * Layout: every matrix is COLUMN-major, as lib/eig.h: a(i, j) = v[i + j*rows].
 */
#ifndef DL_RICCATI_H
#define DL_RICCATI_H

#include "err.h"
#include "mat.h"

#define DL_RIC_SYM_TOL 1e-12   /* relative asymmetry accepted in Q, R and P */
#define DL_RIC_PD_TOL 1e-13    /* relative eigenvalue floor for R > 0, Q >= 0, P >= 0 */
#define DL_RIC_AXIS_TOL 1e-10  /* |Re lambda| / ||A||_F below this counts as on the axis */
#define DL_RIC_PBH_TOL 1e-10   /* relative sigma_min of [A - lambda I, B] taken as rank loss */

/* What the solve measured. */
typedef struct dl_care_info {
	int n, m;
	double residual;   /* ||A'P + PA - P B R^-1 B' P + Q||_F / ||P||_F (absolute when P = 0) */
	double residual_scaled;  /* the same over 2||A||_F||P||_F + ||Q||_F + ||PB||_F||K||_F: the
	                            backward-error scale, free of the units of A (residual grows with ||A||) */
	double rcond_u11;  /* SB02OD: reciprocal 1-norm condition of U11 (P = U21 U11^-1) */
	double rcond_r;    /* SB02OD: of the m x m factor that compresses the pencil (R's part) */
	double rcond;      /* SB02QD: reciprocal condition number of the equation */
	double sep;        /* SB02QD: sep(Ac, -Ac'), Ac = A - B K */
	double ferr;       /* SB02QD: bound on max|P - P_true| / max|P| */
	double asym;       /* ||P - P'||_F / ||P||_F as SB02OD returned it */
	double p_min, p_max;  /* extreme eigenvalues of P (symmetrised) */
	double cl_max_re;  /* max Re eig(A - B K) (< 0) */
	double pbh_min;    /* smallest sigma_min([A - lambda I, B]) / ||[A B]||_F over the tested modes (1 if none) */
} dl_care_info;

/* Is (A, B) stabilisable?  The PBH test above.  DL_OK, or DL_EDATA with a
 * message naming the first mode that fails and its sigma_min; *pbh_min
 * (may be NULL) as in dl_care_info.  Shapes as dl_care. */
int dl_care_stabilisable(dl_mat A, dl_mat B, double *pbh_min, dl_err *e);

/* The stabilising solution P (n x n, caller's array) of the equation above,
 * after every check above.  info (may be NULL) receives the diagnostics.
 * Returns DL_OK, DL_EUSAGE (shapes), DL_EDATA (values, symmetry,
 * definiteness, stabilisability), DL_ENUM (solver), DL_ENOMEM. */
int dl_care(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, double *P, dl_care_info *info, dl_err *e);

/* LQR: dl_care, then K = R^-1 B' P (m x n) and the closed-loop eigenvalues
 * cl[0..n) of A - B K (dgeev; any order).  P (n x n) and cl may be NULL. */
int dl_lqr(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, double *K, double _Complex *cl, double *P, dl_care_info *info,
           dl_err *e);

#endif
