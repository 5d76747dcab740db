/* test_orbit.c: periodic orbits of the torque-driven driveline, their
 * Floquet multipliers, and the torque-speed characteristic against
 * simulation (an independent method: quasi-static theory vs spin-up). */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "integ.h"
#include "orbit.h"
#include "setup.h"
#include "sim.h"
#include "tap.h"
#include "testmodel.h"

static dl_model make(const char *pfile, const char *const *sets, int nset)
{
	return test_model("3dof", pfile, sets, nset);
}

typedef struct {
	const dl_model *m;
	double Tm;
} plain;

static int plain_rhs(double t, const double *y, double *yd, void *user)
{
	const plain *p = user;
	int n = p->m->def->ndof;
	memcpy(yd, y + n, n * sizeof *y);
	return dl_model_accel(p->m, t, y, y + n, p->Tm, yd + n, NULL) == 0 ? 0 : 1;
}

/* The orbit is a solution: integrating the nonlinear model from its first
 * sample with its torque for one period returns to it (phi + pi).  The
 * shooting converged to a scaled residual below 1e-9 (1e-13 rad on
 * angles); an independent integration at rtol 1e-12 agrees to 1e-9 of the
 * signals' size. */
static void test_orbit(const char *pfile, const char *model, double W)
{
	const char *sets[] = {"delta0_deg=15"};
	dl_model m0 = make(pfile, sets, 1);
	const dl_model_def *def = dl_model_find(model);
	dl_model m = m0;
	dl_orbit o;
	dl_err e = {0};
	m.def = def;
	int code = dl_orbit_find(&m, W, 16, &o, &e);
	ok(code == DL_OK, "%s %s: orbit at %g rad/s found (%s)", pfile, model, W, code ? e.msg : "ok");
	if (code)
		return;
	int n = o.n;
	double y[2 * DL_MAX_DOF], y0[2 * DL_MAX_DOF];
	plain pl = {&m, o.Tm};
	memcpy(y0, o.q, n * sizeof *y0);
	memcpy(y0 + n, o.qd, n * sizeof *y0);
	dl_integ_opts io = {DL_CVODE_ADAMS, 1e-12, 1e-15, 100000, 0, -1, 0};
	dl_integ *it = dl_integ_alloc(2 * n, plain_rhs, &pl, 0, y0, &io, &e);
	dl_integ_to_exact(it, o.T, y, &e);
	dl_integ_free(it);
	double worst = 0;
	for (int i = 0; i < 2 * n; i++) {
		double want = y0[i] + (i == 0 ? M_PI : 0), scale = i < n ? 1e-4 : 1e-4 * W;
		if (i == n)
			scale = W;
		worst = fmax(worst, fabs(y[i] - want) / scale);
	}
	ok(worst < 1e-6, "%s %s: one period of the nonlinear model returns to the orbit (scaled %.2g)", pfile, model,
	   worst);
	double complex mu[6];
	double smu, mmu;
	dl_orbit_multipliers(&o, mu, &smu, &mmu, &e);
	double phase = HUGE_VAL;
	for (int i = 0; i < 2 * n; i++)
		phase = fmin(phase, cabs(mu[i] - 1));
	ok(phase < 1e-8, "%s %s: the phase multiplier is 1 (|mu - 1| = %.2g)", pfile, model, phase);
	/* Liouville: det Phi = exp(int tr A) and tr A = -trace(M^-1 C) along the
	 * orbit; compare with a trapezoid over 16 samples (smooth periodic
	 * integrand: spectrally accurate) */
	{
		/* det Phi as the product of its eigenvalues */
		double complex d = 1;
		for (int i = 0; i < 2 * n; i++)
			d *= mu[i];
		double detP = creal(d);
		double integ = 0;
		for (int j = 0; j < o.ns; j++) {
			double M[9], C[9], K[9], r, MiC = 0;
			dl_orbit_ltv(&m, &o, j, M, C, K, &r);
			/* trace(M^-1 C) for n <= 3 via solving columns: small Gauss-Jordan */
			double Aug[3][6];
			for (int a = 0; a < n; a++)
				for (int b = 0; b < n; b++) {
					Aug[a][b] = M[a * n + b];
					Aug[a][n + b] = C[a * n + b];
				}
			for (int k = 0; k < n; k++) {
				double piv = Aug[k][k];
				for (int b = 0; b < 2 * n; b++)
					Aug[k][b] /= piv;
				for (int a = 0; a < n; a++)
					if (a != k) {
						double f = Aug[a][k];
						for (int b = 0; b < 2 * n; b++)
							Aug[a][b] -= f * Aug[k][b];
					}
			}
			for (int k = 0; k < n; k++)
				MiC += Aug[k][n + k];
			integ -= MiC * o.T / o.ns;
		}
		ok_rel(detP, exp(integ), 1e-7, "%s %s: Liouville det Phi = exp(int tr A dt) (%.10g)", pfile, model, detP);
	}
	dl_orbit_free(&o);
}

/* Sommerfeld: on the rising branch of Tm_req(Omega) the rotation is stable
 * under a torque drive (speed multiplier < 1), on the falling branch
 * unstable (> 1). */
static void test_branches(void)
{
	const char *sets[] = {"delta0_deg=15"};
	dl_model m = make("supercritical.par", sets, 1);
	dl_orbit a, b;
	dl_err e = {0};
	double complex mu[6];
	double sa, sb, mm;
	dl_orbit_find(&m, 360, 2, &a, &e);
	dl_orbit_find(&m, 430, 2, &b, &e);
	dl_orbit_multipliers(&a, mu, &sa, &mm, &e);
	dl_orbit_multipliers(&b, mu, &sb, &mm, &e);
	ok(a.Tm < 60 && b.Tm > 100, "Tm_req(360) = %.4g N m below Tm_req(430) = %.4g N m (resonance between)", a.Tm, b.Tm);
	ok(sa < 1 && sb > 1, "speed multiplier %.6f at 360 rad/s (stable), %.6f at 430 rad/s (unstable)", sa, sb);
	dl_orbit_free(&a);
	dl_orbit_free(&b);
}

/* The capture speed predicted by Tm_req(Omega) = Tm against a simulated
 * spin-up: subcritical, 40 deg, captured by about 20 s; the mean output
 * speed over 30..35 s carries the captured state's slow beat (+-0.05 %),
 * so the tolerance is 0.1 %. */
typedef struct {
	double s, n;
} mean_ctx;

static int mean_sink(const dl_sim_sample *smp, void *user)
{
	mean_ctx *c = user;
	if (smp->t >= 30) {
		c->s += smp->aux->dthL;
		c->n++;
	}
	return 0;
}

static void test_capture_prediction(void)
{
	const char *sets[] = {"delta0_deg=40"};
	dl_model m = make("subcritical.par", sets, 1);
	dl_err e = {0};
	double Tm = 31.168, lo = 150, hi = 180;
	dl_orbit o;
	for (int it = 0; it < 18; it++) {  /* bisection (to 1e-4 rad/s) on Tm_req(W) = Tm on the rising branch */
		double W = 0.5 * (lo + hi);
		if (dl_orbit_find(&m, W, 2, &o, &e) != DL_OK)
			break;
		if (o.Tm < Tm)
			lo = W;
		else
			hi = W;
		dl_orbit_free(&o);
	}
	double pred = 0.5 * (lo + hi);
	dl_sim_opts so;
	dl_sim_opts_default(&so);  /* CVODE Adams, rtol 1e-9, atol 1e-13, from rest */
	so.Tm = Tm;
	so.t_end = 35;
	so.rate = 100;
	mean_ctx mc = {0, 0};
	int code = dl_sim_run(&m, &so, mean_sink, &mc, NULL, NULL, &e);
	double sim = mc.s / mc.n;
	ok(code == DL_OK, "spin-up ran (%s)", code ? e.msg : "ok");
	ok_rel(sim, pred, 1e-3, "captured speed %.6g rad/s (simulation) = %.6g rad/s (torque-speed curve)", sim, pred);
}

/* The options reach the shooting: the defaults given explicitly give the
 * same orbit bit for bit as NULL, and a Newton budget of one iteration
 * from the steady spin (it needs 4-10) is a DL_ENUM failure that says so. */
static void test_opts(void)
{
	const char *sets[] = {"delta0_deg=15"};
	dl_model m = make("supercritical.par", sets, 1);
	dl_orbit_opts op;
	dl_orbit a, b, c;
	dl_err e = {0};
	dl_orbit_opts_default(&op);
	int ca = dl_orbit_find_from(&m, 300, DL_ORBIT_MIN_SAMPLES, NULL, NULL, &a, &e);
	int cb = dl_orbit_find_from(&m, 300, DL_ORBIT_MIN_SAMPLES, NULL, &op, &b, &e);
	ok(ca == DL_OK && cb == DL_OK && a.Tm == b.Tm && a.iterations == b.iterations,
	   "explicit default options = NULL (Tm %.17g, %d iterations)", a.Tm, a.iterations);
	op.max_iter = 1;
	op.accept = op.tol;  /* no acceptance at the noise floor either */
	int cc = dl_orbit_find_from(&m, 300, DL_ORBIT_MIN_SAMPLES, NULL, &op, &c, &e);
	ok(cc == DL_ENUM && strstr(e.msg, "after 1 iterations"), "max_iter = 1: %s", cc ? e.msg : "converged");
	dl_orbit_free(&a);
	dl_orbit_free(&b);
}

/* Peak and capture of a sampled characteristic: Treq = 1, 3, 5, 4 on
 * W = 10, 20, 30, 40.  Tm = 4 crosses between 20 and 30 at 25 (linear),
 * Tm = 6 passes, Tm = 0.5 is captured below the grid; the peak is at 30. */
static void test_capture(void)
{
	const double W[] = {10, 20, 30, 40}, Tr[] = {1, 3, 5, 4};
	long ip = -1;
	double Wc = NAN;
	int r = dl_orbit_capture(W, Tr, 4, 4, &ip, &Wc);
	ok(r == DL_ORBIT_CAPTURED && ip == 2 && Wc == 25, "capture at %g (want 25), peak index %ld (want 2)", Wc, ip);
	ok(dl_orbit_capture(W, Tr, 4, 6, &ip, &Wc) == DL_ORBIT_PASSES, "Tm above the peak passes");
	ok(dl_orbit_capture(W, Tr, 4, 0.5, &ip, &Wc) == DL_ORBIT_BELOW_GRID, "Tm below Treq(W0): below the grid");
}

int main(void)
{
	dl_init();
	test_orbit("supercritical.par", "3dof", 347);
	test_orbit("subcritical.par", "3dof", 200);
	test_orbit("supercritical.par", "2dof", 300);
	test_branches();
	test_capture_prediction();
	test_opts();
	test_capture();
	return done_testing();
}
