/* test_hill.c: lib/hill against exact eigenvalues and against floquet.
 *  - constant coefficients: Hill is exact at any H (physical set = exact);
 *  - seed form at q = 0: eigenvalues i(+-sqrt(a) +- omega), size 2n;
 *  - damped Mathieu: Hill's physical exponents converge to floquet's as H
 *    grows (the table and the rate printed as diagnostics);
 *  - a too-small H is flagged. */
#include "cli.h"
#include "floquet.h"
#include "hill.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "tap.h"

static void constant(void)
{
	const double S[4] = { 1, 0.4, -0.3, 1.2 }, c[2] = { 0.1, 0.2 }, k[2] = { 1, 30 };
	dl_ltv L;
	dl_err e = {0};
	dl_ltv_init(&L, 2, 2.0, &e);
	dl_ltv_alloc_fourier(&L, 0, &e);
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++)
			for (int r = 0; r < 2; r++) {
				L.cc[i * 2 + j] += S[r * 2 + i] * S[r * 2 + j];
				L.cc[4 + i * 2 + j] += S[r * 2 + i] * c[r] * S[r * 2 + j];
				L.cc[8 + i * 2 + j] += S[r * 2 + i] * k[r] * S[r * 2 + j];
			}
	for (int H = 0; H <= 3; H += 3) {
		dl_hill R;
		dl_hill_opts o = { H, 0 };
		double err = 0;
		ok(dl_hill_compute(&L, &o, &R, &e) == DL_OK, "constant system, H = %d", H);
		ok(R.nphys == 4 && !R.too_small, "4 physical eigenvalues, H not too small (%d)", R.nphys);
		for (int r = 0; r < 2; r++)
			for (int s = -1; s <= 1; s += 2) {
				double complex ex = (-c[r] + s * csqrt(c[r] * c[r] - 4 * k[r])) / 2;
				err = fmax(err, cabs(dl_hill_nearest(&R, ex) - ex));
			}
		ok(err < 1e-12, "H = %d: exact eigenvalues (one at 5.47 rad/s > omega/2) to %.1e", H, err);
		dl_hill_free(&R);
	}
	dl_ltv_free(&L);
}

static void seed_form(void)
{
	dl_ltv L;
	dl_err e = {0};
	dl_hill R;
	dl_hill_opts o = { 0, 1 };
	double a = 1.7, err = 0;
	dl_ltv_mathieu(&L, a, 0, 0, &e);
	ok(dl_hill_compute(&L, &o, &R, &e) == DL_OK, "seed form");
	ok(R.size == 2 && R.np == 4 && R.nphys == 4, "size 2n = 2, pencil 4n = 4, %d finite", R.nphys);
	for (int i = 0; i < R.nphys; i++) {
		int j = R.phys[i];
		double w = cimag(R.lambda[j]), best = INFINITY;
		for (int s1 = -1; s1 <= 1; s1 += 2)
			for (int s2 = -1; s2 <= 1; s2 += 2)
				best = fmin(best, fabs(w - (s1 * sqrt(a) + s2 * 2)));
		err = fmax(err, best);
		err = fmax(err, fabs(fabs(w + R.kdom[j] * 2) - sqrt(a)));   /* shifted back: +-sqrt(a) */
	}
	ok(err < 1e-13, "q = 0: i(+-sqrt a +- 2), physical shift +-sqrt a: %.1e", err);
	dl_hill_free(&R);
	dl_ltv_free(&L);
}

static void convergence(void)
{
	const double a = 4.5, q = 1, c = 0.1;
	dl_ltv L;
	dl_err e = {0};
	dl_floquet F;
	dl_floquet_opts fo;
	double prev = NAN, errs[11];
	dl_ltv_mathieu(&L, a, q, c, &e);
	dl_floquet_opts_default(&fo);
	ok(dl_floquet_compute(&L, &fo, &F, &e) == DL_OK, "floquet reference (a = 4.5, q = 1, c = 0.1)");
	diag("   H  pencil  max|lambda_H - lambda_F|  ratio   edge");
	for (int H = 0; H <= 10; H++) {
		dl_hill R;
		dl_hill_opts o = { H, 0 };
		double err = 0;
		dl_hill_compute(&L, &o, &R, &e);
		for (int j = 0; j < 2; j++)
			err = fmax(err, cabs(dl_hill_nearest(&R, F.lambda[j]) - F.lambda[j]));
		errs[H] = err;
		diag("  %2d  %6d  %.3e  %8.2e  %.1e%s", H, R.np, err, H ? err / prev : NAN, R.max_edge,
		     R.too_small ? "  (H too small)" : "");
		if (H == 1)
			ok(R.too_small, "H = 1 flagged too small");
		if (H == 8)
			ok(!R.too_small, "H = 8 not flagged");
		prev = err;
		dl_hill_free(&R);
	}
	ok(errs[3] < errs[2] && errs[4] < errs[3] && errs[5] < errs[4], "error decreases with H");
	ok(errs[4] < 1e-7 && errs[6] < 1e-11, "H = 4: %.1e, H = 6: %.1e (super-exponential)", errs[4], errs[6]);
	dl_floquet_free(&F);
	dl_ltv_free(&L);
}

int main(void)
{
	dl_init();
	constant();
	seed_form();
	convergence();
	return done_testing();
}
