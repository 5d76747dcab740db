/* test_floquet.c: lib/floquet and lib/ltv against oracles.
 *
 *  - Mathieu characteristic values (datasets/reference, 10 decimals): on
 *    each boundary the multipliers are +1 (a0, b2, a2) or -1 (b1, a1),
 *    double.  Tolerance from the sensitivity: with D(a) = tr Phi(T) / 2
 *    and the data's error da = 5e-11, |D - (+-1)| <= |D'(a)| da + eps_int
 *    (D' by a central difference of our own D), and since mu = D +-
 *    sqrt(D^2 - 1), |mu -+ 1| <= sqrt(2 tol_D) + tol_D.
 *    Inside each tongue max |mu| > 1; in the stable bands |mu| = 1.
 *  - Liouville for the damped Mathieu equation: det Phi = exp(-c pi).
 *  - A constant-coefficient 2-dof system with exact eigenvalues, one above
 *    omega/2 (the branch rule must find it).
 *  - Fourier form of a trigonometric polynomial exact; stream round trip.
 */
#include "cli.h"
#include "floquet.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tap.h"

static double rtol_test = 0;   /* 0: library default */

static double half_trace(double a, double q, double c, dl_floquet *F)
{
	dl_ltv L;
	dl_err e = {0};
	dl_floquet_opts o;
	double d = NAN;
	dl_floquet_opts_default(&o);
	if (rtol_test > 0)
		o.rtol = rtol_test, o.atol = rtol_test * 1e-2;
	dl_ltv_mathieu(&L, a, q, c, &e);
	if (dl_floquet_compute(&L, &o, F, &e) == DL_OK)
		d = 0.5 * (F->Phi[0] + F->Phi[3]);
	else
		diag("floquet failed: %s", e.msg);
	dl_ltv_free(&L);
	return d;
}

static void mathieu_boundaries(void)
{
	char path[1024], line[512];
	const char *top = getenv("DL_TOP");
	const char *name[5] = { "a0", "b1", "a1", "b2", "a2" };
	const double sign[5] = { 1, -1, -1, 1, 1 };
	const double da = 5e-11;
	double worst_D = 0, worst_mu = 0;
	FILE *f;
	int rows = 0;

	snprintf(path, sizeof path, "%s/datasets/reference/mathieu-characteristic-values.txt", top ? top : ".");
	f = fopen(path, "r");
	if (!ok(f != NULL, "open %s", path))
		return;
	while (fgets(line, sizeof line, f)) {
		double v[6];
		if (line[0] == '#' || sscanf(line, "%lf %lf %lf %lf %lf %lf", v, v + 1, v + 2, v + 3, v + 4, v + 5) != 6)
			continue;
		rows++;
		for (int r = 0; r < 5; r++) {
			dl_floquet F, G;
			double q = v[0], a = v[r + 1], h = 1e-6;
			double D, D1, Dp, tolD, tolmu, emu = 0;
			/* integration error: 3x the change from rtol 1e-13 to 1e-14 */
			rtol_test = 1e-13;
			D1 = half_trace(a, q, 0, &F);
			dl_floquet_free(&F);
			rtol_test = 1e-14;
			D = half_trace(a, q, 0, &F);
			rtol_test = 0;
			Dp = half_trace(a + h, q, 0, &G);
			dl_floquet_free(&G);
			Dp = (Dp - half_trace(a - h, q, 0, &G)) / (2 * h);
			tolD = fabs(Dp) * da + 3 * fabs(D - D1) + 1e-13;
			tolmu = sqrt(2 * tolD) + 2 * tolD;   /* D = +-(1 + d): |mu -+ 1| = d + sqrt(2d + d^2) */
			dl_floquet_free(&G);
			for (int j = 0; j < 2; j++)
				emu = fmax(emu, cabs(F.mu[j] - sign[r]));
			ok(fabs(D - sign[r]) <= tolD, "q = %g, %s = %.10f: tr/2 = %+.12f, |tr/2 -+ 1| = %.2e <= %.2e "
			   "(D' = %.3g, integration %.1e)", q, name[r], a, D, fabs(D - sign[r]), tolD, Dp, fabs(D - D1));
			ok(emu <= tolmu, "q = %g, %s: both multipliers within %.2e of %+g (err %.2e)", q, name[r], tolmu, sign[r], emu);
			worst_D = fmax(worst_D, fabs(D - sign[r]) / tolD);
			worst_mu = fmax(worst_mu, emu);
			dl_floquet_free(&F);
		}
		/* tongues: a < a0, (b1, a1), (b2, a2) unstable; (a0, b1), (a1, b2) stable */
		{
			double tongue[3] = { v[1] - 0.5, 0.5 * (v[2] + v[3]), 0.5 * (v[4] + v[5]) };
			double band[2] = { 0.5 * (v[1] + v[2]), 0.5 * (v[3] + v[4]) };
			for (int i = 0; i < 3; i++) {
				dl_floquet F;
				half_trace(tongue[i], v[0], 0, &F);
				ok(F.max_abs_mu > 1 + 1e-6, "q = %g, a = %.6g inside a tongue: max |mu| = %.9g > 1", v[0], tongue[i],
				   F.max_abs_mu);
				dl_floquet_free(&F);
			}
			for (int i = 0; i < 2; i++) {
				dl_floquet F;
				half_trace(band[i], v[0], 0, &F);
				ok(fabs(F.max_abs_mu - 1) < 1e-9, "q = %g, a = %.6g in a stable band: max |mu| - 1 = %.1e", v[0],
				   band[i], F.max_abs_mu - 1);
				dl_floquet_free(&F);
			}
		}
	}
	fclose(f);
	ok(rows == 5, "%d rows of characteristic values", rows);
	diag("boundaries: worst |tr/2 -+ 1| / tolerance = %.3f, worst |mu -+ 1| = %.2e", worst_D, worst_mu);
}

static void liouville(void)
{
	dl_floquet F;
	double c = 0.3;
	half_trace(2, 1, c, &F);
	ok_near(F.trA_int, -c * M_PI, 1e-14, "int tr A dt = -c pi");
	ok(F.liouville_rel < 1e-10, "damped Mathieu: |det Phi - exp(-c pi)| / exp(-c pi) = %.2e", F.liouville_rel);
	ok(fabs(F.det / exp(-c * M_PI) - 1) < 1e-10, "det Phi(T) = %.15g, exp(-c pi) = %.15g", F.det, exp(-c * M_PI));
	dl_floquet_free(&F);
}

/* M = S'S, C = S' diag(c) S, K = S' diag(k) S: eigenvalues of the diagonal
 * system, (-c_i +- sqrt(c_i^2 - 4 k_i)) / 2. */
static void constant_system(dl_ltv *L, double complex *exact)
{
	const double S[4] = { 1, 0.4, -0.3, 1.2 }, c[2] = { 0.1, 0.2 }, k[2] = { 1, 30 };
	dl_err e = {0};
	dl_ltv_init(L, 2, 2.0, &e);
	dl_ltv_alloc_fourier(L, 0, &e);
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++)
			for (int r = 0; r < 2; r++) {
				L->cc[i * 2 + j] += S[r * 2 + i] * S[r * 2 + j];
				L->cc[4 + i * 2 + j] += S[r * 2 + i] * c[r] * S[r * 2 + j];
				L->cc[8 + i * 2 + j] += S[r * 2 + i] * k[r] * S[r * 2 + j];
			}
	for (int r = 0; r < 2; r++) {
		double complex s = csqrt(c[r] * c[r] - 4 * k[r]);
		exact[2 * r] = (-c[r] + s) / 2;
		exact[2 * r + 1] = (-c[r] - s) / 2;
	}
}

static void constant_coefficients(void)
{
	dl_ltv L;
	dl_floquet F;
	dl_floquet_opts o;
	dl_err e = {0};
	double complex ex[4];
	constant_system(&L, ex);
	dl_floquet_opts_default(&o);
	if (!ok(dl_floquet_compute(&L, &o, &F, &e) == DL_OK, "constant 2-dof system: %s", e.msg))
		return;
	for (int r = 0; r < 4; r++) {
		int j = 0;
		for (int i = 1; i < 4; i++)
			if (cabs(F.lambda[i] - ex[r]) < cabs(F.lambda[j] - ex[r]))
				j = i;
		ok(cabs(F.lambda[j] - ex[r]) < 1e-9, "exact lambda %.6f%+.6fi: got %.12f%+.12fi (branch %d, dominance %.12f)",
		   creal(ex[r]), cimag(ex[r]), creal(F.lambda[j]), cimag(F.lambda[j]), F.branch[j], F.dominance[j]);
		ok(F.dominance[j] > 1 - 1e-9, "pure mode: dominance 1 - %.1e", 1 - F.dominance[j]);
	}
	dl_floquet_free(&F);
	dl_ltv_free(&L);
}

static void fourier_exact(void)
{
	dl_ltv L;
	dl_err e = {0};
	double w = 3.0, T, maxerr = 0, v[4];
	/* 1-dof: M = 2 + 0.5 cos wt, C = 0.1 sin 2wt, K = 5 - cos 3wt + 0.25 sin wt, f = 1 */
	dl_ltv_init(&L, 1, w, &e);
	dl_ltv_alloc_samples(&L, 16, &e);
	T = dl_ltv_period(&L);
	for (int j = 0; j < 16; j++) {
		double t = T * j / 16;
		L.s[4 * j + 0] = 2 + 0.5 * cos(w * t);
		L.s[4 * j + 1] = 0.1 * sin(2 * w * t);
		L.s[4 * j + 2] = 5 - cos(3 * w * t) + 0.25 * sin(w * t);
		L.s[4 * j + 3] = 1;
	}
	ok(dl_ltv_fourier(&L, 3, &e) == DL_OK, "fourier of 16 samples, order 3");
	maxerr = fmax(maxerr, fabs(L.cc[0] - 2));
	maxerr = fmax(maxerr, fabs(L.cc[4 + 0] - 0.5));
	maxerr = fmax(maxerr, fabs(L.cs[8 + 1] - 0.1));
	maxerr = fmax(maxerr, fabs(L.cc[2] - 5));
	maxerr = fmax(maxerr, fabs(L.cc[12 + 2] + 1));
	maxerr = fmax(maxerr, fabs(L.cs[4 + 2] - 0.25));
	maxerr = fmax(maxerr, fabs(L.cc[3] - 1));
	ok(maxerr < 1e-15, "coefficients of a trigonometric polynomial exact: %.1e", maxerr);
	dl_ltv_eval(&L, 0.123, v);
	ok(fabs(v[2] - (5 - cos(3 * w * 0.123) + 0.25 * sin(w * 0.123))) < 1e-14, "evaluation between samples");
	{
		double er[4], sc[4];
		dl_ltv_recon_error(&L, er, sc);
		ok(er[0] < 1e-15 && er[2] < 1e-14, "reconstruction error ~ 0: %.1e", er[2]);
		dl_ltv_fourier(&L, 2, &e);
		dl_ltv_recon_error(&L, er, sc);
		ok_near(er[2], 1, 1e-14, "order 2 drops cos 3wt: error 1 = its amplitude");
	}
	/* round trip through a stream */
	{
		char path[] = "/tmp/test_floquet_XXXXXX";
		int fd = mkstemp(path);
		dl_writer *wr;
		dl_ltv R;
		close(fd);
		wr = dl_writer_open(path, 17, &e);
		ok(wr && dl_ltv_write(wr, &L, "fourier", &e) == DL_OK && dl_writer_close(wr, 1, &e) == DL_OK, "write");
		if (dl_ltv_read(path, &R, &e) != DL_OK)
			diag("%s", e.msg);
		{
			int same = R.order == 2;
			for (int i = 0; same && i < 3 * 4; i++)
				same = R.cc[i] == L.cc[i] && R.cs[i] == L.cs[i];   /* == : the writer prints -0 as 0 */
			ok(same, "read back exactly (%%.17g)");
		}
		dl_ltv_free(&R);
		remove(path);
	}
	dl_ltv_free(&L);
}

int main(void)
{
	dl_init();
	mathieu_boundaries();
	liouville();
	constant_coefficients();
	fourier_exact();
	return done_testing();
}
