/* test_sim.c: the simulator against conservation laws, linear theory,
 * the 2-DOF limit and its own refinement.
 *
 * Tolerances are stated at each test with the reason. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "setup.h"
#include "sim.h"
#include "tap.h"
#include "testmodel.h"

static dl_model make(const char *name, const char *const *sets, int nset)
{
	return test_model(name, NULL, sets, nset);
}

static dl_sim_opts opts2(double Tm, double t_end, double rate, double rtol, double atol)
{
	dl_sim_opts o;
	dl_sim_opts_default(&o);
	o.Tm = Tm;
	o.t_end = t_end;
	o.rate = rate;
	o.integ.rtol = rtol;
	o.integ.atol = atol;
	return o;
}

static dl_sim_opts opts(double Tm, double t_end, double rate, double rtol)
{
	return opts2(Tm, t_end, rate, rtol, rtol);
}

/* a sink that stores rows */
typedef struct {
	const dl_model *m;
	const dl_sim_opts *o;
	long n, cap;
	double *rows;
} store;

static int keep(const dl_sim_sample *smp, void *user)
{
	store *s = user;
	if (s->n == s->cap) {
		s->cap = s->cap ? 2 * s->cap : 4096;
		s->rows = realloc(s->rows, s->cap * DL_NCOLS * sizeof *s->rows);
	}
	dl_sim_row(s->m, smp, s->rows + s->n * DL_NCOLS);
	s->n++;
	return 0;
}

static store run(const dl_model *m, const dl_sim_opts *o)
{
	store s = {m, o, 0, 0, NULL};
	dl_err e = {0};
	if (dl_sim_run(m, o, keep, &s, NULL, NULL, &e) != DL_OK)
		printf("# run failed: %s\n", e.msg);
	return s;
}

#define COL(s, i, c) ((s).rows[(i) * DL_NCOLS + (c)])
/* the column table's indices under this file's short names */
enum { C_T = DL_COL_T, C_PHI = DL_COL_PHI, C_DPHI = DL_COL_DPHI, C_DELTA = DL_COL_DELTA, C_DDELTA = DL_COL_DDELTA,
       C_TWIST = DL_COL_TWIST, C_DTWIST = DL_COL_DTWIST, C_THL = DL_COL_THL, C_DTHL = DL_COL_DTHL, C_TM = DL_COL_TM,
       C_TL = DL_COL_TL, C_DH = DL_COL_DELTAH, C_D0 = DL_COL_DELTA0, C_KE = DL_COL_KE, C_PE = DL_COL_PE,
       C_PIN = DL_COL_PIN, C_PLOAD = DL_COL_PLOAD, C_PDISS = DL_COL_PDISS };

/* No drive, load or damping: T + V is constant.  The integrator keeps the
 * local error below rtol; over 2 s (about 250 torsional periods) the drift
 * stays well below 1e-8 of E at rtol 1e-11. */
static void test_energy(const char *name)
{
	const char *sets[] = {"delta0_deg=20", "Dg=0", "xi=0", "cL=0", "twist0_deg=0"};
	dl_model m = make(name, sets, 5);
	dl_sim_opts o = opts(0, 2, 200, 1e-11);
	o.speed_init = 80;
	o.delta_init = 21 * M_PI / 180;
	o.twist_init = 0.002;
	store s = run(&m, &o);
	double E0 = COL(s, 0, C_KE) + COL(s, 0, C_PE), worst = 0;
	for (long i = 0; i < s.n; i++)
		worst = fmax(worst, fabs(COL(s, i, C_KE) + COL(s, i, C_PE) - E0) / E0);
	ok(s.n == 401, "%s: 401 samples over 2 s at 200 Hz (%ld)", name, s.n);
	ok_near(worst, 0, 1e-8, "%s: energy conserved without drive, load, damping (max rel drift %.2g)", name, worst);
	free(s.rows);
}

/* With drive, load and damping: E(t) - E(0) = integral of Pin + Pload - Pdiss.
 * Simpson's rule on 2 kHz samples of a 2 s run resolves the 130 Hz
 * oscillation to about 1e-6 of the energy input. */
static void test_work(const char *name)
{
	const char *sets[] = {"delta0_deg=20", "twist0_deg=0.01"};
	dl_model m = make(name, sets, 2);
	dl_sim_opts o = opts(31.168 - m.p.TLc, 2, 4000, 1e-11);
	store s = run(&m, &o);
	double work = 0, h = 1.0 / o.rate;
	long N = s.n - 1;  /* even */
	for (long i = 0; i <= N; i++) {
		double P = COL(s, i, C_PIN) + COL(s, i, C_PLOAD) - COL(s, i, C_PDISS);
		work += P * (i == 0 || i == N ? 1 : (i % 2 ? 4 : 2));
	}
	work *= h / 3;
	double dE = COL(s, N, C_KE) + COL(s, N, C_PE) - COL(s, 0, C_KE) - COL(s, 0, C_PE);
	ok_rel(dE, work, 1e-6, "%s: energy change = work of drive, load and damping (%.9g J vs %.9g J)", name, dE, work);
	free(s.rows);
}

/* Free small oscillation at delta0 = 0 (no damping, no drive, no load):
 * frequencies from zero crossings of deltah and twist against the analytic
 * ones of test_model.  Linear interpolation of crossings at 20 kHz sampling
 * and a 1e-6 rad amplitude: frequency error below 1e-5 relative. */
static double crossing_freq(const store *s, int col)
{
	double first = NAN, last = NAN;
	int n = 0;
	for (long i = 1; i < s->n; i++) {
		double a = COL(*s, i - 1, col), b = COL(*s, i, col);
		if (a < 0 && b >= 0) {
			double t = COL(*s, i - 1, C_T) + (COL(*s, i, C_T) - COL(*s, i - 1, C_T)) * (-a) / (b - a);
			if (isnan(first))
				first = t;
			last = t;
			n++;
		}
	}
	return (n - 1) / (last - first);
}

static void test_free_vibration(void)
{
	const char *sets[] = {"delta0_deg=0", "Dg=0", "xi=0", "cL=0"};
	dl_model m = make("3dof", sets, 4);
	const dl_phys *p = &m.p;
	dl_sim_opts o = opts(0, 1, 20000, 1e-12);
	o.delta_init = 1e-6;
	o.twist_init = 1e-6;
	store s = run(&m, &o);
	double fl = sqrt(p->kL * p->L * p->L / p->mdelta) / (2 * M_PI);
	double ft = sqrt(p->kt * (1 / (p->J[0] + p->J[1]) + 1 / p->J[2])) / (2 * M_PI);
	ok_rel(crossing_freq(&s, C_DELTA), fl, 1e-5, "lateral free vibration at %.6g Hz (analytic)", fl);
	ok_rel(crossing_freq(&s, C_TWIST), ft, 1e-5, "torsional free vibration at %.6g Hz (analytic)", ft);
	free(s.rows);
}

/* The 3-DOF model tends to the 2-DOF one as kL grows: output speed after a
 * 1 s spin-up differs by O(1/kL). */
static void test_rigid_limit(void)
{
	const char *s2[] = {"delta0_deg=20", "cL=0"};
	dl_model m2 = make("2dof", s2, 2);
	dl_sim_opts o = opts2(31.168, 0.5, 200, 1e-11, 1e-14);
	o.speed_init = 300;  /* fast enough that the lateral compliance shows */
	o.integ.method = DL_CVODE_BDF;  /* the lateral mode becomes very stiff */
	store r2 = run(&m2, &o);
	double prev = HUGE_VAL, diff[3];
	int monotone = 1;
	const char *kl[3] = {"kL=1e7", "kL=1e8", "kL=1e9"};
	for (int i = 0; i < 3; i++) {
		const char *s3[] = {"delta0_deg=20", "cL=0", kl[i]};
		dl_model m3 = make("3dof", s3, 3);
		store r3 = run(&m3, &o);
		double d = 0;
		for (long j = 0; j < r3.n && j < r2.n; j++)
			d = fmax(d, fabs(COL(r3, j, C_DTHL) - COL(r2, j, C_DTHL)));
		diff[i] = d;
		if (!(d < prev))
			monotone = 0;
		prev = d;
		free(r3.rows);
	}
	ok(monotone && diff[2] < 0.03 * diff[0],
	   "3-DOF -> 2-DOF as kL grows: max |dthetaL diff| %.3g, %.3g, %.3g rad/s for kL 1e7, 1e8, 1e9", diff[0],
	   diff[1], diff[2]);
	free(r2.rows);
}

/* Convergence under tighter tolerance, and the default tolerance (rtol =
 * atol = 1e-13) giving 1e-6 relative accuracy: the error of the output
 * speed, twist and deltah over a 10 s supercritical spin-up at delta0 = 15
 * deg, against a 1e-12 reference, relative to each signal's range. */
static void test_tolerance(void)
{
	const char *sets[] = {"delta0_deg=15"};
	dl_model m = make("3dof", sets, 1);
	dl_sim_opts o = opts2(31.168, 10, 100, 1e-12, 1e-16);
	store ref = run(&m, &o);
	double err[4];
	const double tols[4] = {1e-6, 1e-8, 1e-9, 1e-10};
	int cols[3] = {C_DTHL, C_TWIST, C_DH};
	for (int k = 0; k < 4; k++) {
		dl_sim_opts ok_ = opts2(31.168, 10, 100, tols[k], 1e-4 * tols[k]);
		store s = run(&m, &ok_);
		err[k] = 0;
		for (int c = 0; c < 3; c++) {
			double lo = HUGE_VAL, hi = -HUGE_VAL, e = 0;
			for (long i = 0; i < ref.n; i++) {
				lo = fmin(lo, COL(ref, i, cols[c]));
				hi = fmax(hi, COL(ref, i, cols[c]));
				e = fmax(e, fabs(COL(s, i, cols[c]) - COL(ref, i, cols[c])));
			}
			err[k] = fmax(err[k], e / (hi - lo));
		}
		free(s.rows);
	}
	ok(err[0] > err[1] && err[1] > err[2] && err[2] > err[3],
	   "error falls as rtol tightens: %.2g, %.2g, %.2g, %.2g at rtol 1e-6, 1e-8, 1e-9, 1e-10", err[0], err[1], err[2],
	   err[3]);
	{
		dl_sim_opts od = opts2(31.168, 10, 100, 1e-9, 1e-13);  /* simulate's defaults */
		store s = run(&m, &od);
		double e = 0;
		for (int c = 0; c < 3; c++) {
			double lo = HUGE_VAL, hi = -HUGE_VAL, ec = 0;
			for (long i = 0; i < ref.n; i++) {
				lo = fmin(lo, COL(ref, i, cols[c]));
				hi = fmax(hi, COL(ref, i, cols[c]));
				ec = fmax(ec, fabs(COL(s, i, cols[c]) - COL(ref, i, cols[c])));
			}
			e = fmax(e, ec / (hi - lo));
		}
		ok(e < 1e-6, "default tolerances (rtol 1e-9, atol 1e-13): output error %.2g < 1e-6 of the signal range", e);
		free(s.rows);
	}
	free(ref.rows);
}

int main(void)
{
	test_energy("3dof");
	test_energy("2dof");
	test_work("3dof");
	test_work("2dof");
	test_free_vibration();
	test_rigid_limit();
	test_tolerance();
	return done_testing();
}
