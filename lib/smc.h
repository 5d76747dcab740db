/* smc.h: the sliding-surface design core (Edwards & Spurgeon's regular
 * form with an LQR on the reduced-order system), for a constant pair (A,
 * B_N): n states, m inputs, reduced order r = n - m >= 1.  docs/smc.md
 * states the whole derivation; in short:
 *
 * Regular form.  QR of B_N (dgeqrf + dorgqr, lib/eig.h): B_N = Qf [B2; 0],
 * Qf = [Q1 Q2] n x n orthogonal, Q1 its first m columns, B2 m x m upper
 * triangular.  T = [Q2'; Q1'] (the rows of Qf' permuted so the zero block
 * comes first) is orthogonal and
 *     T B_N = [0; B2],   At = T A T' = [A11 A12; A21 A22],
 * A11 r x r, A12 r x m, A21 m x r, A22 m x m.  In z = T x = (x1, x2), x1 in
 * R^r, x2 in R^m: x1' = A11 x1 + A12 x2, x2' = A21 x1 + A22 x2 + B2 u.
 *
 * Reduced-order design.  x2 is the virtual input of x1' = A11 x1 + A12 x2;
 * the LQR on (A11, A12) with weights Q (r x r) and R (m x m) (lib/riccati.h;
 * both default to the identity) gives K (m x r), x2 = -K x1, so that on
 * the surface the motion is x1' = (A11 - A12 K) x1: eigenvalues `poles`,
 * Hurwitz by the Riccati solution's construction (and checked).  (A11, A12)
 * is stabilisable exactly when (A, B_N) is: the PBH test of lib/riccati.h
 * refuses it otherwise, its message prefixed with "reduced-order pair".
 *
 * Surface.  s = S x with
 *     S = B2^-1 [K I_m] T,   so that S B_N = I_m
 * (the normalisation chosen here: s' = S A x + u + S (terms) with the input
 * entering with unit gain, so the reaching law and the boundary layer
 * sat(s / eps) are per unit of input; the other common scaling, S B_N =
 * B2, is B2 S).  s = 0 exactly when x2 = -K x1 (B2 nonsingular).
 *
 * Equivalent control.  On s = 0, s' = S A x + S B_N u = 0 gives u_eq =
 * -(S B_N)^-1 S A x and x' = (I - B_N (S B_N)^-1 S) A x: its n eigenvalues
 * are the r poles and m zeros (the surface's own directions:
 * S (I - B_N (S B_N)^-1 S) = 0).
 *
 * Output feedback (s = G y, y = C x, C p x n).  A G (m x p) with G C = S
 * needs (i) p >= m, (ii) rank C B_N = m (then S B_N = G C B_N can be I),
 * (iii) every invariant zero of (A, B_N, C) in the open left half-plane:
 * the zeros are eigenvalues of the sliding motion of ANY output surface
 * (Edwards & Spurgeon ch. 5), and (iv) S itself in the row space of C:
 * ||G C - S||_F <= DL_SMC_ROW_TOL ||S||_F with G the least-squares
 * solution (dgelsd).  dl_smc_output checks them in that order and says
 * which fails.  When (i)-(iii) hold and (iv) does not, an output surface
 * exists in principle but must be designed on the outputs (E&S's output
 * canonical form), not taken from the full-state LQR: the message says so.
 *
 * Invariant zeros: the z where the Rosenbrock matrix [A - zI, B; C, 0]
 * ((n+p) x (n+m)) loses rank.  With rank C B_N = m, W = (C B_N)^+ (m x p)
 * squares the system down: W C B_N = I_m, so the square pencil
 *     [A B; W C 0] - z [I 0; 0 0]   (order n + m, dggev through lib/eig.h)
 * has exactly r finite eigenvalues, and every zero of (A, B, C) is among
 * them (a null vector of the tall matrix is one of the square one).  For p
 * = m they are the zeros; for p > m each candidate is kept only if
 * sigma_min of the tall Rosenbrock matrix at z is <= DL_SMC_ZERO_TOL times
 * its sigma_max (lib/eig.h dl_eig_svd_shift), which drops the zeros that
 * the squaring-down added.  Candidates with |z| > DL_SMC_ZERO_INF
 * max(||A||_F, 1) are dggev's infinite eigenvalues made finite by rounding
 * (seen on the driveline under the motor: z ~ 7e16 with ||A|| ~ 1e6) and
 * are dropped: there the relative rank test cannot separate them.
 *
 * Layout: every matrix COLUMN-major (lib/mat.h).
 */
#ifndef DL_SMC_H
#define DL_SMC_H

#include "err.h"
#include "mat.h"
#include "riccati.h"

#define DL_SMC_RANK_TOL 1e-10  /* sigma_min / sigma_max below this: rank lost (B_N, C B_N) */
#define DL_SMC_ZERO_TOL 1e-8   /* sigma_min / sigma_max of the tall Rosenbrock matrix at a zero */
#define DL_SMC_ROW_TOL 1e-10   /* ||G C - S||_F / ||S||_F accepted as S = G C */
#define DL_SMC_ZERO_INF 1e8    /* a pencil eigenvalue |z| > this ||A||_F is an infinite one rounded finite */

typedef struct dl_smc {
	int n, m, r;             /* states, inputs, reduced order r = n - m */
	double *T;               /* n x n orthogonal, T B_N = [0; B2] */
	double *B2;              /* m x m upper triangular, nonsingular */
	double *At;              /* T A T', n x n */
	double *A11, *A12, *A21, *A22;  /* its blocks: r x r, r x m, m x r, m x m */
	double *K;               /* m x r: x2 = -K x1 on the surface */
	double *P;               /* r x r: the reduced Riccati solution */
	double *S;               /* m x n: s = S x, S B_N = I_m */
	double _Complex *poles;  /* r: eig(A11 - A12 K) */
	double max_re_pole;      /* < 0 */
	dl_care_info care;       /* the reduced LQR's diagnostics */
	double orth_err;         /* ||T T' - I||_F */
	double tb_err;           /* ||first r rows of T B_N||_F / ||B_N||_F */
	double sb_err;           /* ||S B_N - I_m||_F */
	double b_rcond;          /* sigma_min / sigma_max of B_N (= of B2) */
} dl_smc;

/* Design the surface for (A n x n, B n x m, 1 <= m < n) with the reduced
 * LQR weights Q (r x r) and R (m x m), either DL_MAT_NONE for the
 * identity.  Fills *d (its arrays allocated here; dl_smc_free releases
 * them; on failure nothing is left allocated).  DL_EUSAGE (shapes, m >= n),
 * DL_EDATA (B_N of rank < m, weights, (A11, A12) not stabilisable), DL_ENUM,
 * DL_ENOMEM. */
int dl_smc_design(dl_mat A, dl_mat B, dl_mat Q, dl_mat R, dl_smc *d, dl_err *e);
/* The same with the weights on the full state x (Q_x n x n, symmetric
 * PSD), as a designer states them (Utkin and Young's choice; Edwards and
 * Spurgeon 4.2.2): the integral of x' Q_x x over the sliding motion.  In
 * the regular form z = T x, T Q_x T' = [Q11 N; N' Q22]: the reduced LQR
 * minimises z1' Q11 z1 + 2 z1' N z2 + z2' Q22 z2 with z2 the virtual input,
 * K = Q22^-1 (A12' P + N').  Q22 must be positive definite (weights on the
 * states the input drives); DL_EDATA otherwise.  d->P is the Riccati
 * solution of the problem with the cross term removed (the same P). */
int dl_smc_design_state(dl_mat A, dl_mat B, dl_mat Qx, dl_smc *d, dl_err *e);
void dl_smc_free(dl_smc *d);

/* Aeq = A - B (S B)^-1 S A (n x n, caller's array): the motion on s = 0
 * under the equivalent control.  A n x n, B n x m, S m x n.  DL_ENUM when
 * S B is singular. */
int dl_smc_equivalent(int n, int m, const double *A, const double *B, const double *S, double *Aeq, dl_err *e);

/* Invariant zeros of (A n x n, B n x m, C p x n), p >= m, rank C B = m (as
 * above): zeros[0..*nz), *nz <= n - m, caller's array of n - m.  DL_EDATA
 * when p < m or rank C B < m (the squaring-down above needs it). */
int dl_smc_zeros(dl_mat A, dl_mat B, dl_mat C, double _Complex *zeros, int *nz, dl_err *e);

enum {
	DL_SMC_OF_OK = 0,       /* G C = S: the designed surface is s = G y */
	DL_SMC_OF_FEW_OUTPUTS,  /* p < m */
	DL_SMC_OF_RANK_CB,      /* rank C B_N < m */
	DL_SMC_OF_ZEROS,        /* an invariant zero with Re >= 0 (within DL_RIC_AXIS_TOL ||A||_F) */
	DL_SMC_OF_ROWSPACE      /* (i)-(iii) hold, but S is not of the form G C */
};

typedef struct dl_smc_of {
	int p;                   /* outputs */
	int status;              /* DL_SMC_OF_*: the first condition that fails */
	char msg[512];           /* one line: what holds, what fails and why */
	int rank_cb;
	double cb_rcond;         /* sigma_m / sigma_1 of C B_N (0 when p < m) */
	int nzeros;
	double _Complex *zeros;  /* invariant zeros (when rank C B_N = m) */
	double zero_max_re;      /* max Re of the zeros; -INFINITY when none */
	double *G;               /* m x p, least-squares G C = S (when p >= 1) */
	double g_resid;          /* ||G C - S||_F / ||S||_F */
} dl_smc_of;

/* The output-feedback check for the design d of (A, B) and the outputs C
 * (p x n).  Fills *of (arrays allocated here; dl_smc_of_free).  A failed
 * condition is a result (of->status, of->msg), not an error: DL_OK.
 * Errors: DL_EUSAGE (shapes, d not a design for this n, m), DL_EDATA (C not
 * finite), DL_ENUM, DL_ENOMEM. */
int dl_smc_output(dl_mat A, dl_mat B, dl_mat C, const dl_smc *d, dl_smc_of *of, dl_err *e);

/* The surface designed on the outputs (docs/smc.md, "Output feedback"),
 * where dl_smc_output found conditions 1-3 to hold (of->status OK or
 * ROWSPACE): s = G y with G (m x p) chosen so that the sliding motion,
 * z1' = (A11 - A12 (G C T2')^-1 G C T1') z1 in the regular form, is as
 * stable as the outputs allow: its spectral abscissa minimised over G by
 * GSL's Nelder-Mead simplex (nmsimplex2) from the least-squares G of the
 * full-state surface (a static output-feedback problem has no closed form;
 * the invariant zeros stay among the eigenvalues whatever G).  On success
 * d->S = (G C B_N)^-1 G C (S B_N = I), d->K, d->poles, d->max_re_pole are
 * the output surface's (d->P stays the full-state LQR's), of->G the
 * normalised G, of->status OK, of->msg says how it was found.  DL_EDATA
 * when the conditions fail (of->msg) or no G gives a stable sliding motion
 * (the best abscissa reported); DL_ENOMEM. */
int dl_smc_output_design(dl_mat A, dl_mat B, dl_mat C, dl_smc *d, dl_smc_of *of, dl_err *e);
void dl_smc_of_free(dl_smc_of *of);

#endif
