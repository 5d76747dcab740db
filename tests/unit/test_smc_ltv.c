/* test_smc_ltv.c: lib/smc_ltv and the input matrix of lib/ltv.
 *
 *   - B in the LTV streams: write and read back both forms (the numbers
 *     round-trip exactly: %.17g), a time-varying B's Fourier coefficients
 *     from its samples (a trigonometric polynomial of degree 2 from 8
 *     samples: exact to 1e-15);
 *   - the state-space form of an LTI plant against its closed form;
 *   - the design on an LTI plant (one dof, mass-spring-damper; two dofs,
 *     the two-mass spring of test_smc.c): the closed loop's Floquet
 *     multipliers against exp(eig(A - B G) T) (1e-9: an integration at
 *     rtol 1e-13 over one period, eigenvalues of a 4 x 4 matrix), and the
 *     bounds alpha1 = 0 (no forcing), L = 1 (constant B);
 *   - the law simulated on the LTI plant (lib/integ, rtol 1e-11) from a
 *     state far off the surface: s reaches the layer |s| <= eps in finite
 *     time, before the bound |s(0)| / (sigma - ...) allows, and stays in
 *     it; then the motion is the reduced loop's: the one-dof plant's
 *     reduced state decays at the slow eigenvalue of the law's linear
 *     form in the layer (the log-slope over 3 s: 1e-6 relative, the
 *     integration's error), which is the reduced pole p = eig(A11 - A12 K)
 *     to O(||A|| eps / k) (the boundary layer's own error; 2x that allowed);
 *   - refusals: no input, a design read from a file of another size.
 */
#include "smc_ltv.h"   /* before <complex.h>: integ.h names a parameter I */

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "eig.h"
#include "mat.h"
#include "cli.h"
#include "integ.h"
#include "tap.h"

/* An LTI system of n dofs as a Fourier form of order 0 with one input. */
static void lti(dl_ltv *L, int n, const double *M, const double *C, const double *K, const double *B)
{
	dl_ltv_init(L, n, 1.0, NULL);
	dl_ltv_alloc_fourier(L, 0, NULL);
	dl_ltv_set_inputs(L, 1, "1", NULL);
	memcpy(L->cc + DL_LTV_OFF(DL_LTV_M, n), M, n * n * sizeof *M);
	memcpy(L->cc + DL_LTV_OFF(DL_LTV_C, n), C, n * n * sizeof *C);
	memcpy(L->cc + DL_LTV_OFF(DL_LTV_K, n), K, n * n * sizeof *K);
	memcpy(L->bcc, B, n * sizeof *B);
}

static void test_roundtrip(void)
{
	char path[] = "/tmp/test_smc_ltv_XXXXXX";
	int fd = mkstemp(path), ok1 = 1;
	dl_ltv L, R;
	dl_err e = {0};
	dl_writer *w;
	double T;

	close(fd);
	/* a 2-dof system with a time-varying B: B_21(t) = 1 + 0.5 cos 2wt - 0.25 sin wt */
	dl_ltv_init(&L, 2, 3.0, &e);
	dl_ltv_alloc_samples(&L, 8, &e);
	dl_ltv_set_inputs(&L, 2, "N.m/V", &e);
	T = dl_ltv_period(&L);
	for (int j = 0; j < 8; j++) {
		double t = T * j / 8, *v = L.s + j * DL_LTV_NENT(2), *b = L.bs + j * 4;
		v[0] = v[3] = 1;
		v[DL_LTV_OFF(DL_LTV_K, 2)] = v[DL_LTV_OFF(DL_LTV_K, 2) + 3] = 2;
		b[0] = 1;
		b[2] = 1 + 0.5 * cos(2 * 3.0 * t) - 0.25 * sin(3.0 * t);
		b[3] = -0.125 * j;  /* not a low-order polynomial: interpolated */
	}
	ok(dl_ltv_fourier(&L, 2, &e) == DL_OK, "Fourier form of a system with B (order 2 of 8 samples)");
	ok_near(L.bcc[2], 1, 1e-15, "B_21: mean 1");
	ok_near(L.bcc[2 * 4 + 2], 0.5, 1e-15, "B_21: cos 2wt coefficient 0.5");
	ok_near(L.bcs[1 * 4 + 2], -0.25, 1e-15, "B_21: sin wt coefficient -0.25");
	w = dl_writer_open(path, 17, &e);
	dl_ltv_write(w, &L, "samples", &e);
	dl_writer_close(w, 1, &e);
	ok(dl_ltv_read(path, &R, &e) == DL_OK && R.m == 2 && R.n == 2, "samples with B_i_j read back: m = 2 (%s)", e.msg);
	for (int q = 0; R.bs && q < 8 * 4; q++)
		ok1 &= R.bs[q] == L.bs[q];
	ok(ok1 && strcmp(R.unit_b, "N.m/V") == 0, "B samples and unit round-trip exactly");
	dl_ltv_free(&R);
	w = dl_writer_open(path, 17, &e);
	dl_ltv_write(w, &L, "fourier", &e);
	dl_writer_close(w, 1, &e);
	ok(dl_ltv_read(path, &R, &e) == DL_OK && R.m == 2 && R.order == 2, "fourier with Bc, Bs read back (%s)", e.msg);
	ok1 = R.bcc != NULL;
	for (int q = 0; R.bcc && q < 3 * 4; q++)
		ok1 &= R.bcc[q] == L.bcc[q] && R.bcs[q] == L.bcs[q];
	ok(ok1, "B coefficients round-trip exactly");
	dl_ltv_free(&R);
	/* a stream without B: m = 0 */
	dl_ltv_free(&L);
	dl_ltv_mathieu(&L, 1, 0.5, 0.1, &e);
	w = dl_writer_open(path, 17, &e);
	dl_ltv_write(w, &L, "fourier", &e);
	dl_writer_close(w, 1, &e);
	ok(dl_ltv_read(path, &R, &e) == DL_OK && R.m == 0 && !R.bcc, "a stream without B has no input");
	dl_ltv_free(&R);
	dl_ltv_free(&L);
	unlink(path);
}

/* ---- the law on an LTI plant x' = A x + B u ---- */

typedef struct {
	int nx;
	const double *A, *B;
	const dl_smc_law *law;
} plant;

static int rhs(double t, const double *y, double *yd, void *user)
{
	const plant *p = user;
	dl_smc_law_out o;
	int nx = p->nx;
	double s = 0;
	(void)t;
	for (int j = 0; j < nx; j++)
		s += p->law->S[j] * y[j];
	/* the mode from the state: a smooth enough law for a tight error control */
	dl_smc_law_eval(p->law, y, y[nx], fabs(s) <= p->law->eps ? 0 : (s > 0 ? 1 : -1), &o);
	for (int i = 0; i < nx; i++) {
		yd[i] = p->B[i] * o.u;
		for (int j = 0; j < nx; j++)
			yd[i] += p->A[i + j * nx] * y[j];
	}
	yd[nx] = o.dhat_rate;
	return 0;
}

static void test_lti_law(void)
{
	const double M[1] = {1}, C[1] = {0.2}, K[1] = {4}, B[1] = {1}, q[1] = {4};
	dl_ltv L;
	dl_err e = {0};
	dl_smc_ltv_opts o = {0};
	dl_smc_ltv_design D;
	dl_smc_law law = {0};
	dl_integ_opts io = {DL_CVODE_BDF, 1e-11, 1e-13, 0, 0, -1, 0};
	double y[3] = {1, 3, 0}, t_reach = -1, p, z1a = 0, z1b = 0, smax_after = 0, dhat_end;
	plant pl;
	dl_integ *it;

	lti(&L, 1, M, C, K, B);
	o.q = q;
	o.lambda = 1;
	o.sigma = 1;
	o.eps = 1e-3;
	o.nt = 8;
	o.Omega = 1;
	dl_floquet_opts_default(&o.fo);
	ok(dl_smc_ltv_design_run(&L, &o, &D, &e) == DL_OK, "design on the mass-spring-damper (%s)", e.msg);
	p = creal(D.d.poles[0]);
	ok_near(p, -2, 1e-12, "reduced pole: -sqrt(q) = -2 (A11 = 0, |A12| = 1, R = 1)");
	ok_near(D.alpha1, 0, 1e-15, "alpha1 = 0: no forcing");
	ok_near(D.L, 1, 1e-15, "L = 1: B constant");
	law.n = 1;
	law.nx = 2;
	law.m = 1;
	memcpy(law.S, D.d.S, 2 * sizeof *law.S);
	law.lambda = 1;
	law.alpha1 = D.alpha1;
	law.alpha2 = D.alpha2;
	law.L = D.L;
	law.sigma = 1;
	law.eps = 1e-3;
	law.gamma = 1;
	pl = (plant){2, D.A, D.B, &law};
	it = dl_integ_alloc(3, rhs, &pl, 0, y, &io, &e);
	ok(it != NULL, "integrator");
	for (int i = 1; it && i <= 1000; i++) {
		double t = 0.01 * i, s;
		if (dl_integ_to(it, t, y, &e) != DL_OK)
			break;
		s = law.S[0] * y[0] + law.S[1] * y[1];
		if (t_reach < 0 && fabs(s) <= law.eps)
			t_reach = t;
		else if (t_reach >= 0)
			smax_after = fmax(smax_after, fabs(s));
		/* z1 = first row of T x: on the surface z1' = p z1 */
		if (i == 500)
			z1a = D.d.T[0] * y[0] + D.d.T[2] * y[1];
		if (i == 800)
			z1b = D.d.T[0] * y[0] + D.d.T[2] * y[1];
	}
	dhat_end = y[2];
	ok(t_reach > 0 && t_reach < 2, "s reaches the layer |s| <= eps in finite time: t = %g s", t_reach);
	ok(smax_after <= law.eps * (1 + 1e-6), "and stays in it: max |s| after = %g (eps %g)", smax_after, law.eps);
	ok(dhat_end > 0 && isfinite(dhat_end), "the adaptive bound grew while outside and stopped: dhat = %g", dhat_end);
	{
		/* in the layer the law is linear: x' = (A - B (lambda + k/eps) S) x, whose slow eigenvalue tends to
		 * the reduced pole as the gain k/eps grows (the other to -gain) */
		double k = (law.alpha1 + law.alpha2 * dhat_end) / law.L + law.sigma, Acl[4], slow = -INFINITY;
		double complex w[2];
		for (int c = 0; c < 4; c++)
			Acl[c] = D.A[c] - D.B[c % 2] * (law.lambda + k / law.eps) * law.S[c / 2];
		dl_eig_general(2, Acl, w, NULL, &e);
		for (int c = 0; c < 2; c++)
			slow = fmax(slow, creal(w[c]));
		ok_rel(log(z1b / z1a) / 3.0, slow, 1e-6, "motion in the layer decays at the slow eigenvalue of the linear "
		       "law: %.10g vs %.10g", log(z1b / z1a) / 3.0, slow);
		/* first-order perturbation of the slow eigenvalue by 1/gain: of size ||A|| eps / k */
		ok_rel(log(z1b / z1a) / 3.0, p, 2 * dl_mat_fro(2, 2, D.A) * law.eps / k, "... which is the reduced pole %g to "
		       "O(||A|| eps/k) = %.2g", p, dl_mat_fro(2, 2, D.A) * law.eps / k);
	}
	dl_integ_free(it);
	dl_smc_ltv_design_free(&D);
	dl_ltv_free(&L);
}

static void test_floquet_lti(void)
{
	/* two-mass spring: m1 = 1, m2 = 0.5, k = 50, c = 0.2, force on mass 1 */
	const double M[4] = {1, 0, 0, 0.5}, C[4] = {0.2, -0.2, -0.2, 0.2}, K[4] = {50, -50, -50, 50}, B[2] = {1, 0};
	dl_ltv L;
	dl_err e = {0};
	dl_smc_ltv_opts o = {0};
	dl_smc_ltv_design D;
	double Acl[16], Tp;
	double complex w[4];
	double mre = -INFINITY;

	lti(&L, 2, M, C, K, B);
	o.lambda = 1;
	o.sigma = 1;
	o.eps = 0.5;
	o.nt = 8;
	o.Omega = 1;
	dl_floquet_opts_default(&o.fo);
	ok(dl_smc_ltv_design_run(&L, &o, &D, &e) == DL_OK, "design on the two-mass spring (%s)", e.msg);
	/* A - B G */
	memcpy(Acl, D.A, sizeof Acl);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++)
			Acl[i + 4 * j] -= D.B[i] * D.G[j];
	dl_eig_general(4, Acl, w, NULL, &e);
	for (int i = 0; i < 4; i++)
		mre = fmax(mre, creal(w[i]));
	Tp = dl_ltv_period(&L);
	ok_rel(D.speed[0].max_abs_mu, exp(mre * Tp), 1e-9, "closed-loop Floquet multiplier = exp(max Re eig(A - B G) T): "
	       "%.12g vs %.12g", D.speed[0].max_abs_mu, exp(mre * Tp));
	ok(D.max_abs_mu < 1, "the closed loop is stable");
	ok_near(D.k_min, D.alpha1 / D.L + 1, 1e-12, "k_min = alpha1 / L + sigma with dhat0 = 0");
	dl_smc_ltv_design_free(&D);
	dl_ltv_free(&L);
}

static void test_refusals(void)
{
	dl_ltv L;
	dl_err e = {0};
	dl_smc_ltv_opts o = {.lambda = 1, .sigma = 1, .eps = 1, .nt = 8, .Omega = 1};
	dl_smc_ltv_design D;
	char path[] = "/tmp/test_smc_ltv_XXXXXX";
	int fd = mkstemp(path);
	dl_smc_law law;
	dl_reader *h;
	FILE *f = fdopen(fd, "w");

	dl_floquet_opts_default(&o.fo);
	dl_ltv_mathieu(&L, 1, 0, 0, &e);
	ok(dl_smc_ltv_design_run(&L, &o, &D, &e) == DL_EDATA && strstr(e.msg, "0 inputs") != NULL,
	   "a system without input is refused: %s", e.msg);
	dl_smc_ltv_design_free(&D);
	dl_ltv_free(&L);
	fprintf(f, "# design = smc\n# ndof = 3\n# nstate = 5\n# ninputs = 1\n# columns: Omega\n300\n");
	fclose(f);
	ok(dl_smc_law_read(path, &law, &h, &e) == DL_EDATA && strstr(e.msg, "nstate = 5"), "a design of the wrong size is "
	   "refused: %s", e.msg);
	f = fopen(path, "w");
	fprintf(f, "# ltv = samples\n# columns: t\n0\n");
	fclose(f);
	ok(dl_smc_law_read(path, &law, &h, &e) == DL_EDATA && strstr(e.msg, "not a design stream"), "a stream that is not a "
	   "design is refused: %s", e.msg);
	unlink(path);
}

int main(void)
{
	dl_init();
	test_roundtrip();
	test_lti_law();
	test_floquet_lti();
	test_refusals();
	return done_testing();
}
