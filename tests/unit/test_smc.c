/* test_smc.c: lib/smc on a two-mass spring (4 states, 1 input) and a
 * random 6-state, 2-input plant: the regular form, the reduced LQR, the
 * surface, the motion under the equivalent control, the invariant zeros
 * against closed forms, the output-feedback check and the refusals.
 *
 * Tolerances, and why:
 *   T T' = I, T B_N = [0; B2], S B_N = I: 1e-14 relative (Householder QR
 *     is backward stable: a few eps times sqrt(n));
 *   eig(A - B (S B)^-1 S A) = eig(A11 - A12 K) + m zeros: 1e-10 (two
 *     eigenvalue problems of matrices of norm ~ 100, eigenvalue condition
 *     numbers ~ 10: 1e-12 expected);
 *   invariant zeros: 1e-10 against the roots of the numerator (QZ on a
 *     pencil of order n + m; the zeros are simple and well separated).
 */
#include "smc.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eig.h"
#include "tap.h"

/* greedy match of want[0..k) among got[0..n) (each used once); returns the
 * largest distance, and marks the used ones */
static double match(const double complex *got, int n, const double complex *want, int k, int *used)
{
	double worst = 0;
	for (int j = 0; j < k; j++) {
		int best = -1;
		for (int i = 0; i < n; i++)
			if (!used[i] && (best < 0 || cabs(got[i] - want[j]) < cabs(got[best] - want[j])))
				best = i;
		if (best < 0)
			return INFINITY;
		used[best] = 1;
		worst = fmax(worst, cabs(got[best] - want[j]));
	}
	return worst;
}

/* every property of a design d of (A, B): computed here, independently of
 * the values smc.c reports about itself */
static void check_design(const char *name, int n, int m, const double *A, const double *B, const dl_smc *d)
{
	int r = n - m, used[16] = { 0 };
	double tt[256], tb[64], sb[16], aeq[256], acl[64], t1[256], nb = 0, worst = 0, worst0 = 0;
	double complex w[16], wr[16];
	dl_err e = { 0 };

	/* T T' = I */
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double s = 0;
			for (int k = 0; k < n; k++)
				s += d->T[i + k * n] * d->T[j + k * n];
			worst = fmax(worst, fabs(s - (i == j)));
		}
	ok(worst < 1e-14, "%s: T orthogonal, max |T T' - I| = %.2e", name, worst);
	/* T B_N = [0; B2] */
	worst = 0;
	for (int j = 0; j < m; j++)
		for (int i = 0; i < n; i++) {
			double s = 0;
			for (int k = 0; k < n; k++)
				s += d->T[i + k * n] * B[k + j * n];
			tb[i + j * n] = s;
			nb = fmax(nb, fabs(B[i + j * n]));
		}
	for (int j = 0; j < m; j++) {
		for (int i = 0; i < r; i++)
			worst = fmax(worst, fabs(tb[i + j * n]));
		for (int i = 0; i < m; i++)
			worst0 = fmax(worst0, fabs(tb[r + i + j * n] - d->B2[i + j * m]));
	}
	ok(worst < 1e-14 * nb && worst0 < 1e-14 * nb, "%s: T B_N = [0; B2]: top block %.2e, bottom - B2 %.2e (of %.3g)", name,
	   worst, worst0, nb);
	{
		double det;
		dl_eig_det(m, d->B2, &det, &e);
		ok(fabs(det) > 1e-3 * pow(nb, m), "%s: B2 nonsingular, det %.6g", name, det);
	}
	/* S B_N = I */
	worst = 0;
	dl_mat_mul(m, m, n, 1, d->S, 0, B, 0, 0, sb);
	for (int j = 0; j < m; j++)
		for (int i = 0; i < m; i++)
			worst = fmax(worst, fabs(sb[i + j * m] - (i == j)));
	ok(worst < 1e-14 * fmax(1, nb * dl_mat_maxabs(m, n, d->S)), "%s: S B_N = I, max diff %.2e", name, worst);
	/* blocks of T A T' */
	dl_mat_mul(n, n, n, 1, d->T, 0, A, 0, 0, t1);
	dl_mat_mul(n, n, n, 1, t1, 0, d->T, 1, 0, tt);
	worst = 0;
	for (int j = 0; j < r; j++)
		for (int i = 0; i < r; i++)
			worst = fmax(worst, fabs(tt[i + j * n] - d->A11[i + j * r]));
	for (int j = 0; j < m; j++)
		for (int i = 0; i < r; i++)
			worst = fmax(worst, fabs(tt[i + (r + j) * n] - d->A12[i + j * r]));
	ok(worst < 1e-13 * dl_mat_maxabs(n, n, A), "%s: A11, A12 are the blocks of T A T' (%.2e)", name, worst);
	/* reduced closed loop Hurwitz, and what smc.c says it is */
	memcpy(acl, d->A11, (size_t)r * r * sizeof *acl);
	dl_mat_mul(r, r, m, -1, d->A12, 0, d->K, 0, 1, acl);
	dl_eig_general(r, acl, w, NULL, &e);
	worst = -INFINITY;
	for (int i = 0; i < r; i++)
		worst = fmax(worst, creal(w[i]));
	ok(worst < 0 && worst == d->max_re_pole, "%s: eig(A11 - A12 K) Hurwitz, max Re %.6g", name, worst);
	ok(match(d->poles, r, w, r, used) < 1e-12, "%s: the reported poles are eig(A11 - A12 K)", name);
	/* equivalent control: eig(A - B (SB)^-1 S A) = poles + m zeros */
	ok(dl_smc_equivalent(n, m, A, B, d->S, aeq, &e) == DL_OK, "%s: equivalent control", name);
	dl_eig_general(n, aeq, wr, NULL, &e);
	memset(used, 0, sizeof used);
	worst = match(wr, n, w, r, used);
	worst0 = 0;
	for (int i = 0; i < n; i++)
		if (!used[i])
			worst0 = fmax(worst0, cabs(wr[i]));
	ok(worst < 1e-10 && worst0 < 1e-10, "%s: eig of the motion on s = 0: the %d poles (%.2e) and %d zeros (%.2e)", name,
	   r, worst, m, worst0);
	/* a state on the surface: x = T' [x1; -K x1] has S x = 0 */
	{
		double z[16], x[16], s[8], x1[16];
		for (int i = 0; i < r; i++)
			x1[i] = z[i] = 1.0 / (i + 1);
		dl_mat_mul(m, 1, r, -1, d->K, 0, x1, 0, 0, z + r);
		dl_mat_mul(n, 1, n, 1, d->T, 1, z, 0, 0, x);
		dl_mat_mul(m, 1, n, 1, d->S, 0, x, 0, 0, s);
		ok(dl_mat_maxabs(m, 1, s) < 1e-13 * dl_mat_maxabs(n, 1, x) * dl_mat_maxabs(m, n, d->S),
		   "%s: x2 = -K x1 lies on s = 0 (|S x| = %.2e)", name, dl_mat_maxabs(m, 1, s));
	}
}

/* two masses m1, m2, spring k, damper c, force on mass 1; x = (x1, x2, v1, v2) */
static void two_mass(double *A, double *B)
{
	double m1 = 1, m2 = 0.5, k = 50, c = 0.2;
	double a[16] = { 0, 0, -k / m1, k / m2,  0, 0, k / m1, -k / m2,  1, 0, -c / m1, c / m2,  0, 1, c / m1, -c / m2 };
	memcpy(A, a, sizeof a);
	B[0] = B[1] = B[3] = 0;
	B[2] = 1 / m1;
}

/* dl_smc_design_state: weights on the full state, checked against the
 * cross-term LQR's own equations (not the cross term's removal the library
 * uses): with T Q_x T' = [Q11 N; N' Q22], P solves A11'P + P A11 - (P A12 +
 * N) Q22^-1 (A12'P + N') + Q11 = 0 and K = Q22^-1 (A12'P + N'). */
static void state_weights(void)
{
	dl_err e = { 0 };
	dl_smc d, d0;
	double A[16], B[4], I4[16] = { 0 }, Qx[16] = { 0 }, w[4] = { 1, 5, 20, 0.5 };
	double tq[16], Qz[16], Q11[9], N[3], q22, res[9], g[3], kk[3];
	two_mass(A, B);
	for (int i = 0; i < 4; i++)
		I4[i + 4 * i] = 1;
	if (dl_smc_design_state(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(4, 4, I4), &d, &e) == DL_OK &&
	    dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT_NONE, DL_MAT_NONE, &d0, &e) == DL_OK) {
		double dk = 0;
		for (int j = 0; j < 4; j++)
			dk = fmax(dk, fabs(d.S[j] - d0.S[j]) / dl_mat_maxabs(1, 4, d0.S));
		ok(dk < 1e-12, "Q_x = I is the reduced Q = I, R = 1 (T is orthogonal): S to %.2g", dk);
		dl_smc_free(&d);
		dl_smc_free(&d0);
	} else
		ok(0, "Q_x = I: %s", e.msg);
	for (int i = 0; i < 4; i++)
		Qx[i + 4 * i] = w[i];
	if (dl_smc_design_state(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(4, 4, Qx), &d, &e) != DL_OK) {
		ok(0, "Q_x = diag(1, 5, 20, 0.5): %s", e.msg);
		return;
	}
	dl_mat_mul(4, 4, 4, 1, d.T, 0, Qx, 0, 0, tq);
	dl_mat_mul(4, 4, 4, 1, tq, 0, d.T, 1, 0, Qz);
	for (int j = 0; j < 3; j++) {
		for (int i = 0; i < 3; i++)
			Q11[i + 3 * j] = Qz[i + 4 * j];
		N[j] = Qz[j + 4 * 3];
	}
	q22 = Qz[3 + 4 * 3];
	/* g = P A12 + N (3 x 1); residual A11'P + P A11 - g g' / q22 + Q11 */
	memcpy(g, N, sizeof g);
	dl_mat_mul(3, 1, 3, 1, d.P, 0, d.A12, 0, 1, g);
	memcpy(res, Q11, sizeof res);
	dl_mat_mul(3, 3, 3, 1, d.A11, 1, d.P, 0, 1, res);
	dl_mat_mul(3, 3, 3, 1, d.P, 0, d.A11, 0, 1, res);
	dl_mat_mul(3, 3, 1, -1 / q22, g, 0, g, 1, 1, res);
	double scale = 6 * dl_mat_maxabs(3, 3, d.A11) * dl_mat_maxabs(3, 3, d.P) + dl_mat_maxabs(3, 3, Q11) +
	               3 * pow(dl_mat_maxabs(3, 1, g), 2) / q22;
	for (int i = 0; i < 3; i++)
		kk[i] = g[i] / q22;
	double dk = fabs(kk[0] - d.K[0]) + fabs(kk[1] - d.K[1]) + fabs(kk[2] - d.K[2]);
	ok(dl_mat_maxabs(3, 3, res) < 1e-13 * scale && dk < 1e-12 * dl_mat_maxabs(1, 3, kk) && d.max_re_pole < 0,
	   "Q_x = diag(1, 5, 20, 0.5): P solves the cross-term CARE (max |residual| %.2e of terms %.3g), K = Q22^-1 "
	   "(A12'P + N') to %.2g, the reduced loop Hurwitz (max Re %.4g)", dl_mat_maxabs(3, 3, res), scale, dk,
	   d.max_re_pole);
	check_design("two-mass, state weights", 4, 1, A, B, &d);
	dl_smc_free(&d);
	/* weights on the positions only: the input drives v1, the virtual input's weight is 0 */
	for (int i = 0; i < 16; i++)
		Qx[i] = 0;
	Qx[0] = Qx[5] = 1;
	ok(dl_smc_design_state(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(4, 4, Qx), &d, &e) == DL_EDATA &&
	   strstr(e.msg, "Q22") != NULL, "Q_x on the positions only refused: %s", e.msg);
	ok(dl_smc_design_state(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(3, 3, Qx), &d, &e) == DL_EUSAGE,
	   "Q_x of the wrong size refused: %s", e.msg);
}

static void zeros_closed_forms(void)
{
	dl_err e = { 0 };
	double complex z[4];
	int nz;
	/* (s - 2) / (s^2 + 4s + 3): A companion, C = [-2 1]: one zero at +2 */
	{
		double A[4] = { 0, -3, 1, -4 }, B[2] = { 0, 1 }, C[2] = { -2, 1 };
		int c = dl_smc_zeros(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(1, 2, C), z, &nz, &e);
		ok(c == DL_OK && nz == 1 && cabs(z[0] - 2) < 1e-12, "square system: the zero at +2 (%d zeros, %.15g)", nz, nz ? creal(z[0]) : 0.0);
	}
	/* tall: A = diag(-1,-2,-4), B = 1, C = [e1'; e2']: only -4 (unobservable); the
	 * squared-down system's other zero, -1.5, is no zero of (A, B, C) */
	{
		double A[9] = { -1, 0, 0, 0, -2, 0, 0, 0, -4 }, B[3] = { 1, 1, 1 }, C[6] = { 1, 0, 0, 1, 0, 0 };
		int c = dl_smc_zeros(DL_MAT(3, 3, A), DL_MAT(3, 1, B), DL_MAT(2, 3, C), z, &nz, &e);
		ok(c == DL_OK && nz == 1 && cabs(z[0] + 4) < 1e-12, "tall system: the zero at -4 only, -1.5 of the squared-down system dropped (%d)", nz);
	}
	/* two-mass, outputs x1 and v1: zeros of m2 s^2 + c s + k */
	{
		double A[16], B[4], C[8] = { 1, 0, 0, 0, 0, 1, 0, 0 };  /* rows e1', e3' */
		double complex r1 = (-0.2 + csqrt(0.04 - 4 * 0.5 * 50)) / (2 * 0.5), want[2] = { r1, conj(r1) };
		int used[4] = { 0 };
		two_mass(A, B);
		int c = dl_smc_zeros(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), z, &nz, &e);
		ok(c == DL_OK && nz == 2 && match(z, nz, want, 2, used) < 1e-10, "two-mass, y = (x1, v1): the zeros of m2 s^2 + c s + k (%d: %.12g%+.12gi)",
		   nz, nz ? creal(z[0]) : 0.0, nz ? cimag(z[0]) : 0.0);
	}
	{
		double A[4] = { 0, -3, 1, -4 }, B[4] = { 0, 1, 1, 0 }, C[2] = { 1, 0 };
		ok(dl_smc_zeros(DL_MAT(2, 2, A), DL_MAT(2, 2, B), DL_MAT(1, 2, C), z, &nz, &e) == DL_EDATA,
		   "p < m refused: %s", e.msg);
	}
}

static void output_checks(void)
{
	dl_err e = { 0 };
	dl_smc d;
	dl_smc_of of;
	double A[16], B[4];
	two_mass(A, B);
	if (dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT_NONE, DL_MAT_NONE, &d, &e) != DL_OK) {
		ok(0, "two-mass design for the output checks: %s", e.msg);
		return;
	}
	{
		double C[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
		ok(dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(4, 4, C), &d, &of, &e) == DL_OK &&
		   of.status == DL_SMC_OF_OK && of.g_resid < 1e-14, "C = I: s = G y, G = S (%s)", of.msg);
		dl_smc_of_free(&of);
	}
	{
		/* y = (S x, x1): S is in the row space */
		double C[8];
		for (int j = 0; j < 4; j++) {
			C[0 + 2 * j] = d.S[j];
			C[1 + 2 * j] = j == 0;
		}
		ok(dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &d, &of, &e) == DL_OK &&
		   of.status == DL_SMC_OF_OK && fabs(of.G[0] - 1) < 1e-12 && fabs(of.G[1]) < 1e-12,
		   "y = (S x, x1): G = [1 0] (%s)", of.msg);
		dl_smc_of_free(&of);
	}
	{
		double C[8] = { 1, 0, 0, 0, 0, 1, 0, 0 };  /* x1, v1 */
		ok(dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &d, &of, &e) == DL_OK &&
		   of.status == DL_SMC_OF_ROWSPACE && of.nzeros == 2 && of.zero_max_re < 0,
		   "y = (x1, v1): conditions hold, S is not G C: %s", of.msg);
		/* designed on the outputs: S = G C (no x2, v2 columns), S B = 1, the
		 * zeros of m2 s^2 + c s + k among the sliding poles, all stable */
		double complex zw[2];
		int used[4] = { 0 };
		memcpy(zw, of.zeros, sizeof zw);
		dl_smc od = d;
		double S0[4], K0[3];
		double complex P0[3];
		memcpy(S0, d.S, sizeof S0);
		memcpy(K0, d.K, sizeof K0);
		memcpy(P0, d.poles, sizeof P0);
		int c = dl_smc_output_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &od, &of, &e);
		ok(c == DL_OK && of.status == DL_SMC_OF_OK && od.S[1] == 0 && od.S[3] == 0 && od.sb_err < 1e-14 &&
		   match(od.poles, 3, zw, 2, used) < 1e-8 && od.max_re_pole < 0,
		   "y = (x1, v1): s = G y designed on the outputs, S = G C, S B = 1, the zeros among the poles, "
		   "max Re %.6g (%s)", od.max_re_pole, c == DL_OK ? of.msg : e.msg);
		dl_smc_of_free(&of);
		/* a full-state surface whose projection slides unstably (s = v1 - x1:
		 * x1' = x1): the simplex must find a stable G */
		double Sbad[4] = { -1, 0, 1, 0 };
		memcpy(d.S, Sbad, sizeof Sbad);
		dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &d, &of, &e);
		c = dl_smc_output_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &d, &of, &e);
		ok(c == DL_OK && strstr(of.msg, "Nelder-Mead") && strstr(of.msg, "least-squares G: 1") && d.max_re_pole < 0 &&
		   d.S[1] == 0 && d.S[3] == 0, "from an unstable projection (abscissa 1): the simplex finds max Re %.6g (%s)",
		   d.max_re_pole, c == DL_OK ? of.msg : e.msg);
		dl_smc_of_free(&of);
		memcpy(d.S, S0, sizeof S0);
		memcpy(d.K, K0, sizeof K0);
		memcpy(d.poles, P0, sizeof P0);
	}
	{
		double C[4] = { 0, 0, 1, 0 };  /* v1 alone: a zero at s = 0 */
		dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(1, 4, C), &d, &of, &e);
		ok(dl_smc_output_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(1, 4, C), &d, &of, &e) == DL_EDATA &&
		   strstr(e.msg, "no surface on the outputs") != NULL, "y = v1: no output surface: %s", e.msg);
		dl_smc_of_free(&of);
	}
	{
		double C[8] = { 0, 0, 1, 0, 0, 0, 0, 1 };  /* rows e2', e4' = x2, v2: C B = 0 */
		ok(dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 4, C), &d, &of, &e) == DL_OK &&
		   of.status == DL_SMC_OF_RANK_CB && of.rank_cb == 0, "y = (x2, v2): %s", of.msg);
		dl_smc_of_free(&of);
	}
	{
		double C[4] = { 0, 0, 1, 0 };  /* v1 alone: a zero at s = 0 */
		ok(dl_smc_output(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(1, 4, C), &d, &of, &e) == DL_OK &&
		   of.status == DL_SMC_OF_ZEROS && of.nzeros == 3, "y = v1: %s", of.msg);
		dl_smc_of_free(&of);
	}
	{
		double C[3] = { 0 };
		ok(dl_smc_output(DL_MAT(3, 3, A), DL_MAT(3, 1, B), DL_MAT(1, 3, C), &d, &of, &e) == DL_EUSAGE,
		   "a design for another system refused: %s", e.msg);
	}
	dl_smc_free(&d);
}

static void refusals(void)
{
	dl_err e = { 0 };
	dl_smc d;
	double A[16], B[4], B2[8], Q2[4] = { 1, 0, 0, 1 };
	two_mass(A, B);
	ok(dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 4, A), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_EUSAGE &&
	   strstr(e.msg, "fewer inputs than states"), "m = n refused: %s", e.msg);
	for (int i = 0; i < 4; i++)
		B2[i] = B2[4 + i] = B[i];
	ok(dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 2, B2), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_EDATA &&
	   strstr(e.msg, "rank < m"), "B_N of rank 1 with 2 columns refused: %s", e.msg);
	ok(dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(2, 2, Q2), DL_MAT_NONE, &d, &e) == DL_EUSAGE &&
	   strstr(e.msg, "Q is 2 x 2, must be 3 x 3"), "Q of the wrong order refused: %s", e.msg);
	ok(dl_smc_design(DL_MAT(4, 4, A), DL_MAT(3, 1, B), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_EUSAGE,
	   "B_N with the wrong rows refused: %s", e.msg);
	{
		/* an unstable mode out of B's reach: A = diag(1, -1, -2), B = e3 */
		double Au[9] = { 1, 0, 0, 0, -1, 0, 0, 0, -2 }, Bu[3] = { 0, 0, 1 };
		ok(dl_smc_design(DL_MAT(3, 3, Au), DL_MAT(3, 1, Bu), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_EDATA &&
		   strstr(e.msg, "reduced-order pair (A11, A12)") && strstr(e.msg, "not stabilisable"),
		   "unstabilisable plant refused: %s", e.msg);
	}
}

int main(void)
{
	dl_err e = { 0 };
	dl_smc d;
	double A[36], B[12];

	two_mass(A, B);
	ok(dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_OK,
	   "two-mass design, Q = I, R = 1 (%s)", e.msg);
	if (d.S) {
		check_design("two-mass", 4, 1, A, B, &d);
		ok(d.care.residual < 1e-13, "reduced Riccati residual %.2e, rcond %.3g", d.care.residual, d.care.rcond);
		diag("two-mass poles: %.6g%+.6gi %.6g%+.6gi %.6g%+.6gi", creal(d.poles[0]), cimag(d.poles[0]),
		     creal(d.poles[1]), cimag(d.poles[1]), creal(d.poles[2]), cimag(d.poles[2]));
		dl_smc_free(&d);
	}
	/* heavier weight on the first reduced state: the reduced CARE with that Q, checked here */
	{
		double Q[9] = { 10, 0, 0, 0, 1, 0, 0, 0, 1 }, R = 0.1, res[9], pa[9], pb[3];
		if (dl_smc_design(DL_MAT(4, 4, A), DL_MAT(4, 1, B), DL_MAT(3, 3, Q), DL_MAT(1, 1, &R), &d, &e) == DL_OK) {
			/* A11'P + P A11 - P A12 R^-1 A12' P + Q */
			memcpy(res, Q, sizeof res);
			dl_mat_mul(3, 3, 3, 1, d.A11, 1, d.P, 0, 1, res);
			dl_mat_mul(3, 3, 3, 1, d.P, 0, d.A11, 0, 1, res);
			dl_mat_mul(3, 1, 3, 1, d.P, 0, d.A12, 0, 0, pb);
			dl_mat_mul(3, 3, 1, -1 / R, pb, 0, pb, 1, 1, res);
			/* K = R^-1 A12' P */
			dl_mat_mul(1, 3, 3, 1 / R, d.A12, 1, d.P, 0, 0, pa);
			/* rounding scale: the sizes of the terms that cancel */
			double scale = 6 * dl_mat_maxabs(3, 3, d.A11) * dl_mat_maxabs(3, 3, d.P) + 10
			               + 3 * pow(dl_mat_maxabs(3, 1, pb), 2) / R;
			ok(dl_mat_maxabs(3, 3, res) < 1e-13 * scale && dl_mat_maxabs(1, 3, pa) > 0 &&
			   fabs(pa[0] - d.K[0]) + fabs(pa[1] - d.K[1]) + fabs(pa[2] - d.K[2]) < 1e-12 * dl_mat_maxabs(1, 3, pa),
			   "weights Q = diag(10,1,1), R = 0.1: P solves the reduced CARE (max |residual| %.2e of terms %.3g), "
			   "K = R^-1 A12' P", dl_mat_maxabs(3, 3, res), scale);
			check_design("two-mass weighted", 4, 1, A, B, &d);
			dl_smc_free(&d);
		} else
			ok(0, "weighted design: %s", e.msg);
	}
	/* a random 6-state, 2-input plant (fixed LCG) */
	{
		unsigned long s = 12345;
		for (int i = 0; i < 36; i++) {
			s = s * 6364136223846793005UL + 1442695040888963407UL;
			A[i] = (double)(s >> 11) / 9007199254740992.0 * 4 - 2;
		}
		for (int i = 0; i < 12; i++) {
			s = s * 6364136223846793005UL + 1442695040888963407UL;
			B[i] = (double)(s >> 11) / 9007199254740992.0 * 2 - 1;
		}
		ok(dl_smc_design(DL_MAT(6, 6, A), DL_MAT(6, 2, B), DL_MAT_NONE, DL_MAT_NONE, &d, &e) == DL_OK,
		   "random 6 x 2 design (%s)", e.msg);
		if (d.S) {
			check_design("random 6x2", 6, 2, A, B, &d);
			dl_smc_free(&d);
		}
	}
	state_weights();
	zeros_closed_forms();
	output_checks();
	refusals();
	return done_testing();
}
