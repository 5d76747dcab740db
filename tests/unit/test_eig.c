/* test_eig.c: lib/eig against matrices with known eigenvalues. */
#include "eig.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>

#include "tap.h"

/* is z among w[0..n) within tol? */
static int has(const double complex *w, int n, double complex z, double tol)
{
	for (int i = 0; i < n; i++)
		if (cabs(w[i] - z) <= tol)
			return 1;
	return 0;
}

int main(void)
{
	dl_err e = {0};
	/* companion of (x-1)(x-2)(x+3) = x^3 - 7x + 6, column-major */
	double A[9] = { 0, 1, 0,  0, 0, 1,  -6, 7, 0 };
	double complex w[3], V[9];
	ok(dl_eig_general(3, A, w, V, &e) == DL_OK, "dgeev on a companion matrix");
	ok(has(w, 3, 1, 1e-13) && has(w, 3, 2, 1e-13) && has(w, 3, -3, 1e-13), "roots 1, 2, -3");
	{
		double r = 0;
		for (int j = 0; j < 3; j++)
			for (int i = 0; i < 3; i++) {
				double complex s = 0;
				for (int k = 0; k < 3; k++)
					s += A[i + 3 * k] * V[k + 3 * j];
				r = fmax(r, cabs(s - w[j] * V[i + 3 * j]));
			}
		ok(r < 1e-13, "eigenvector residual %.2e", r);
	}
	/* rotation by 0.3 rad: e^{+-0.3 i}, complex pair and conjugate vectors */
	double R[4] = { cos(0.3), sin(0.3), -sin(0.3), cos(0.3) };
	double complex wr[2], VR[4];
	ok(dl_eig_general(2, R, wr, VR, &e) == DL_OK && has(wr, 2, cexp(0.3 * I), 1e-15) && has(wr, 2, cexp(-0.3 * I), 1e-15),
	   "rotation: e^{+-0.3i}");
	ok(cabs(VR[0] - conj(VR[2])) < 1e-15 && cabs(VR[1] - conj(VR[3])) < 1e-15, "conjugate pair of vectors");

	/* pencil diag(1,2,3) v = lambda diag(1,1,0) v: 1, 2 and one infinite */
	double P[9] = { 1, 0, 0, 0, 2, 0, 0, 0, 3 }, Q[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 0 };
	double complex l[3];
	int fin[3], ninf = -1;
	ok(dl_eig_pencil(3, P, Q, l, fin, NULL, &ninf, &e) == DL_OK, "dggev on a singular B");
	ok(ninf == 1, "one infinite eigenvalue (beta = 0 flagged, not divided): %d", ninf);
	{
		int good = 0;
		for (int j = 0; j < 3; j++)
			good += fin[j] && (cabs(l[j] - 1) < 1e-14 || cabs(l[j] - 2) < 1e-14);
		ok(good == 2, "finite ones are 1 and 2");
	}
	/* a nearly singular B: beta ~ 1e-300 relative is infinite too */
	Q[8] = 1e-300;
	ok(dl_eig_pencil(3, P, Q, l, fin, NULL, &ninf, &e) == DL_OK && ninf == 1, "beta ~ 0 (1e-300) is infinite");
	/* a general pencil: residual of A v - lambda B v */
	double G[9] = { 2, -1, 0.5, 1, 3, -2, 0, 1, 1 }, H[9] = { 1, 0.2, 0, 0.1, 2, 0.3, 0, 0, 1.5 };
	double complex Vp[9];
	ok(dl_eig_pencil(3, G, H, l, fin, Vp, &ninf, &e) == DL_OK && ninf == 0, "general pencil");
	{
		double r = 0;
		for (int j = 0; j < 3; j++)
			for (int i = 0; i < 3; i++) {
				double complex s = 0;
				for (int k = 0; k < 3; k++)
					s += (G[i + 3 * k] - l[j] * H[i + 3 * k]) * Vp[k + 3 * j];
				r = fmax(r, cabs(s));
			}
		ok(r < 1e-13, "pencil residual %.2e", r);
	}
	double d;
	ok(dl_eig_det(3, G, &d, &e) == DL_OK, "det");
	/* rows [2 1 0; -1 3 1; 0.5 -2 1] */
	ok_near(d, 2 * (3 * 1 - 1 * -2) - 1 * (-1 * 1 - 1 * 0.5), 1e-13, "det by LU against cofactors");
	/* solve */
	double S[4] = { 4, 1, 2, 3 }, b[2] = { 1, 2 };   /* [4 2; 1 3] x = (1, 2) */
	int ipiv[2];
	ok(dl_eig_solve(2, 1, S, b, ipiv) == 0, "solve");
	ok(fabs(b[0] - (-0.1)) < 1e-15 && fabs(b[1] - 0.7) < 1e-15, "x = (-0.1, 0.7)");
	double Z[4] = { 1, 2, 2, 4 }, z[2] = { 1, 1 };
	ok(dl_eig_solve(2, 1, Z, z, ipiv) > 0, "singular matrix reported");
	return done_testing();
}
