/* test_floquet.c: lib/floquet and lib/ltv against oracles, both monodromy
 * schemes (gauss, the default, and cvode, the reference).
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
 *  - gauss against cvode on the driveline (3-DOF, supercritical and
 *    subcritical parameter sets; linearize's 64 samples at full order) and
 *    on datasets/mathieu: frequencies within the 1e-6 Hz the sweeps need.
 *  - gauss's order under refinement (8: order 6 extrapolated once) and its
 *    error estimate against the actual error.
 *  - Liouville in logarithms: y'' + 1000 y' + y = 0 is stable, not marginal
 *    (issue 10, fault G: exp(int tr A) = e^{-3142} underflowed to 0).
 *  - The mode-sample rule (issue 7: moved from tools/natfreq.c).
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
#include "testmodel.h"
#include "drive_ltv.h"

static double rtol_test = 0;   /* 0: library default */
static dl_floquet_scheme scheme_test = DL_FLOQ_GAUSS;

static double half_trace(double a, double q, double c, dl_floquet *F)
{
	dl_ltv L;
	dl_err e = {0};
	dl_floquet_opts o;
	double d = NAN;
	dl_floquet_opts_default(&o);
	o.scheme = scheme_test;
	if (rtol_test > 0)
		o.rtol = o.tol = rtol_test, o.atol = rtol_test * 1e-2;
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
	diag("%s: boundaries: worst |tr/2 -+ 1| / tolerance = %.3f, worst |mu -+ 1| = %.2e", dl_floquet_scheme_name(scheme_test), worst_D,
	     worst_mu);
}

static void liouville(void)
{
	dl_floquet F;
	double c = 0.3;
	half_trace(2, 1, c, &F);
	ok_near(F.trA_int, -c * M_PI, 1e-14, "%s: int tr A dt = -c pi", dl_floquet_scheme_name(scheme_test));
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
	o.scheme = scheme_test;
	if (!ok(dl_floquet_compute(&L, &o, &F, &e) == DL_OK, "%s: constant 2-dof system: %s",
	        dl_floquet_scheme_name(o.scheme), e.msg)) {
		dl_ltv_free(&L);
		return;
	}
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

/* The two schemes on one system: frequencies f = Im lambda / 2 pi row by
 * row (both sorted the same way) within tol_hz, multipliers within
 * tol_mu, branches equal.  Returns the largest |df|. */
static double schemes_agree(const char *what, const dl_ltv *L, int nsamp, double tol_hz, double tol_mu)
{
	dl_floquet F[2];
	dl_err e = {0};
	double df = 0, dmu = 0;
	int same = 1;
	for (int s = 0; s < 2; s++) {
		dl_floquet_opts o;
		dl_floquet_opts_default(&o);
		o.scheme = s ? DL_FLOQ_CVODE : DL_FLOQ_GAUSS;
		o.nsamp = nsamp;
		if (!ok(dl_floquet_compute(L, &o, &F[s], &e) == DL_OK, "%s: %s runs (%s)", what, dl_floquet_scheme_name(o.scheme),
		        e.msg)) {
			dl_floquet_free(&F[0]);
			return INFINITY;
		}
	}
	for (int j = 0; j < F[0].n2; j++) {
		df = fmax(df, fabs(cimag(F[0].lambda[j]) - cimag(F[1].lambda[j])) / (2 * M_PI));
		dmu = fmax(dmu, cabs(F[0].mu[j] - F[1].mu[j]));
		same = same && F[0].branch[j] == F[1].branch[j];
	}
	ok(df <= tol_hz, "%s: gauss (%ld steps, estimate %.1e) and cvode frequencies agree: max |df| = %.2e Hz <= %.0e",
	   what, F[0].stats.steps, F[0].err_est, df, tol_hz);
	ok(dmu <= tol_mu, "%s: multipliers agree: max |dmu| = %.2e <= %.0e", what, dmu, tol_mu);
	ok(same, "%s: same branches", what);
	dl_floquet_free(&F[0]);
	dl_floquet_free(&F[1]);
	return df;
}

/* The driveline as natfreq builds it (lib/drive_ltv, 64 samples, full
 * Fourier order, the mode-sample rule).  Tolerance: the 1e-6 Hz the sweeps
 * need; the multipliers within 1e-9 (both schemes are accurate to ~1e-12:
 * CVODE's rtol 1e-13, gauss's estimate 1e-12; measured 4e-13). */
static void driveline(void)
{
	const char *par[2] = { "supercritical.par", "subcritical.par" };
	const double W[3] = { 300, 100, 40 }, d0[3] = { 15, 45, 30 };
	double worst = 0;
	for (int p = 0; p < 2; p++)
		for (int k = 0; k < 3; k++) {
			char set[64], what[96];
			const char *sets[1] = { set };
			dl_model m;
			dl_ltv L;
			dl_err e = {0};
			snprintf(set, sizeof set, "delta0_deg=%g", d0[k]);
			m = test_model("3dof", par[p], sets, 1);
			snprintf(what, sizeof what, "%s, Omega = %g, delta0 = %g", par[p], W[k], d0[k]);
			if (!ok(dl_drive_ltv(&m, W[k], NAN, 0, 64, &L, NULL, &e) == DL_OK && dl_ltv_fourier(&L, -1, &e) == DL_OK,
			        "%s: system (%s)", what, e.msg)) {
				dl_ltv_free(&L);
				continue;
			}
			worst = fmax(worst, schemes_agree(what, &L, dl_floquet_mode_samples(L.omega, DL_FLOQUET_F_MAX_HZ), 1e-6, 1e-9));
			dl_ltv_free(&L);
		}
	diag("driveline: gauss against cvode, worst |df| = %.2e Hz", worst);
}

/* datasets/mathieu/damped-tongue.ltv: the schemes agree, and its header's
 * numbers (mu = -1.8358, det Phi(pi) = exp(-c pi) = 0.730403). */
static void mathieu_dataset(void)
{
	char path[1024];
	const char *top = getenv("DL_TOP");
	dl_ltv L;
	dl_floquet F;
	dl_floquet_opts o;
	dl_err e = {0};
	snprintf(path, sizeof path, "%s/datasets/mathieu/damped-tongue.ltv", top ? top : ".");
	if (!ok(dl_ltv_read(path, &L, &e) == DL_OK, "read %s (%s)", path, e.msg))
		return;
	schemes_agree("damped-tongue.ltv", &L, 64, 1e-9, 1e-11);
	dl_floquet_opts_default(&o);
	if (ok(dl_floquet_compute(&L, &o, &F, &e) == DL_OK, "damped-tongue.ltv: default scheme")) {
		int j = dl_floquet_nearest(&F, -1.8358);
		ok(fabs(creal(F.mu[j]) + 1.8358) < 5e-5 && fabs(cimag(F.mu[j])) < 1e-12, "mu = %.6f (header: -1.8358)", creal(F.mu[j]));
		ok(fabs(exp(F.log_det) - 0.730403) < 5e-7 && F.liouville_rel < 1e-11, "det Phi = %.7f (header: 0.730403), "
		   "Liouville %.1e", exp(F.log_det), F.liouville_rel);
	}
	dl_floquet_free(&F);
	dl_ltv_free(&L);
}

/* gauss at fixed N (tol = 1 takes the first level, N = nsamp) against a
 * converged reference: the error falls by about 2^8 per doubling (order
 * 6, extrapolated once: 2^6 would mean the extrapolation did nothing;
 * measured 416 from N = 8, still pre-asymptotic, and 250 from 16), and
 * the estimate is within a factor 2 of the error (measured: estimate /
 * error = 1.1..2.1 here; both relative to the largest entry). */
static void convergence(void)
{
	dl_ltv L;
	dl_floquet R, F;
	dl_floquet_opts o;
	dl_err e = {0};
	double prev = NAN;
	dl_ltv_mathieu(&L, 4.5, 1, 0.1, &e);
	dl_floquet_opts_default(&o);
	o.tol = 1e-16;
	if (!ok(dl_floquet_compute(&L, &o, &R, &e) == DL_OK && R.err_est <= 1e-16, "reference: %ld steps, estimate %.1e",
	        R.stats.steps, R.err_est))
		return;
	for (int N = 8; N <= 32; N *= 2) {
		double err = 0, scale = 0;
		o.tol = 1;
		o.nsamp = N;
		dl_floquet_compute(&L, &o, &F, &e);
		for (int i = 0; i < 4; i++) {
			err = fmax(err, fabs(F.Phi[i] - R.Phi[i]));
			scale = fmax(scale, fabs(R.Phi[i]));
		}
		err /= scale;
		ok(F.stats.steps == N && err <= 2 * F.err_est && F.err_est <= 4 * err,
		   "N = %d: error %.2e, estimate %.2e (within a factor 2)", N, err, F.err_est);
		if (N > 8)
			ok(prev / err > 150, "N = %d: error ratio %.0f > 150 (2^8 = 256)", N, prev / err);
		prev = err;
		dl_floquet_free(&F);
	}
	dl_floquet_free(&R);
	dl_ltv_free(&L);
}

/* y'' + 1000 y' + y = 0 as a system of period pi: exponents (-1000 +-
 * sqrt(1e6 - 4)) / 2, multipliers e^{-0.0031416} and e^{-3141.6} (= 0 in
 * a double); det Phi = e^{-1000 pi} underflows.  The small multiplier is
 * unresolved, the Liouville bound holds, and |mu| = 1 is decided within
 * the scheme's own accuracy: stable, with margin 3.1e-3. */
static void strongly_damped(void)
{
	for (int s = 0; s < 2; s++) {
		dl_ltv L;
		dl_floquet F;
		dl_floquet_opts o;
		dl_err e = {0};
		double l1 = (-1000 + sqrt(1e6 - 4)) / 2, mu1 = exp(l1 * M_PI);
		const char *name;
		dl_ltv_init(&L, 1, 2.0, &e);
		dl_ltv_alloc_fourier(&L, 0, &e);
		L.cc[0] = 1;      /* M */
		L.cc[1] = 1000;   /* C */
		L.cc[2] = 1;      /* K */
		dl_floquet_opts_default(&o);
		o.scheme = s ? DL_FLOQ_CVODE : DL_FLOQ_GAUSS;
		name = dl_floquet_scheme_name(o.scheme);
		if (ok(dl_floquet_compute(&L, &o, &F, &e) == DL_OK, "%s: y'' + 1000 y' + y (%s)", name, e.msg)) {
			ok(fabs(F.max_abs_mu / mu1 - 1) < 1e-10, "%s: max |mu| = %.15f, exact %.15f", name, F.max_abs_mu, mu1);
			ok_near(F.trA_int, -1000 * M_PI, 1e-9, "%s: int tr A = -1000 pi", name);
			ok(F.liouville_unresolved == 1 && F.liouville_rel == 0, "%s: one multiplier unresolved, the Liouville bound "
			   "holds (log|det| = %.1f >= %.1f)", name, F.log_det, F.trA_int);
			ok(F.mu_tol <= 1e-10 && F.max_abs_mu < 1 - F.mu_tol, "%s: stable, not marginal: 1 - max|mu| = %.2e > "
			   "tolerance %.1e", name, 1 - F.max_abs_mu, F.mu_tol);
		}
		dl_floquet_free(&F);
		dl_ltv_free(&L);
	}
}

/* The rule natfreq used (ns Omega >= 2513, doubling from 64), now in the
 * library as nsamp omega >= 8 pi f_max with omega = 2 Omega. */
static void mode_samples(void)
{
	const double W[] = { 5, 10, 20, 30, 39, 40, 78, 80, 300, 600, 1e-3 };
	int same = 1;
	for (int i = 0; i < (int)(sizeof W / sizeof *W); i++) {
		int ns = 64;
		while (ns * W[i] < 2513 && ns < 1 << 16)
			ns *= 2;
		if (dl_floquet_mode_samples(2 * W[i], DL_FLOQUET_F_MAX_HZ) != ns)
			same = 0, diag("Omega = %g: %d, natfreq's rule %d", W[i], dl_floquet_mode_samples(2 * W[i], 200), ns);
	}
	ok(same, "mode samples: natfreq's former rule at 11 speeds");
	ok(dl_floquet_mode_samples(600, 200) == 64 && dl_floquet_mode_samples(40, 200) == 128, "64 at 300 rad/s, 128 at 20");
}

/* A singular M: DL_ENUM naming the time, before any stepping. */
static void singular_mass(void)
{
	dl_ltv L;
	dl_floquet F;
	dl_floquet_opts o;
	dl_err e = {0};
	dl_ltv_init(&L, 1, 2.0, &e);
	dl_ltv_alloc_fourier(&L, 0, &e);
	L.cc[2] = 1;   /* M = 0, C = 0, K = 1 */
	dl_floquet_opts_default(&o);
	ok(dl_floquet_compute(&L, &o, &F, &e) == DL_ENUM && strstr(e.msg, "singular at t = 0"), "singular M: %s", e.msg);
	dl_floquet_free(&F);
	dl_ltv_free(&L);
}

int main(void)
{
	dl_init();
	for (int s = 0; s < 2; s++) {
		scheme_test = s ? DL_FLOQ_CVODE : DL_FLOQ_GAUSS;
		mathieu_boundaries();
		liouville();
		constant_coefficients();
	}
	fourier_exact();
	driveline();
	mathieu_dataset();
	convergence();
	strongly_damped();
	mode_samples();
	singular_mass();
	return done_testing();
}
