/* test_critical.c: the slope method on synthetic speed curves with a known
 * knee, the passage/capture classifier on synthetic passage, capture and
 * lingering curves, bisection on a toy model with a known threshold, the
 * resonance speed against the closed-form torsional frequency at small
 * delta0, and one short run of the real model.
 *
 * Tolerances are stated at each test with the reason. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "critical.h"
#include "setup.h"
#include "tap.h"
#include "testmodel.h"

/* ---- slope method ---- */

/* speed: w0 until tk, then a ramp of slope a */
static double knee_speed(double t, double w0, double a, double tk) { return t < tk ? w0 : w0 + a * (t - tk); }
static double knee_angle(double t, double w0, double a, double tk)
{
	return w0 * t + (t < tk ? 0 : 0.5 * a * (t - tk) * (t - tk));
}

static void test_slope_ideal(void)
{
	const long n = 601;  /* 0..60 s at 10 Hz */
	double *t = malloc(n * sizeof *t), *x = malloc(n * sizeof *x);
	int all_in = 1, all_exact = 1;
	double worst = 0;
	dl_err e = {0};
	/* knee positions across one block, so every offset d of the peak
	 * sample is met */
	for (int j = 0; j <= 20; j++) {
		double tk = 30.0 + j * 0.05;
		dl_crit_slope r;
		for (long i = 0; i < n; i++)
			t[i] = i / 10.0, x[i] = knee_angle(t[i], 100, 5, tk);
		if (dl_crit_slope_find(t, x, n, DL_CRIT_ANGLE, 1.0, 3, 60, &r, &e) != DL_OK) {
			ok(0, "slope on an ideal knee: %s", e.msg);
			return;
		}
		/* unrefined: the peak sample is the block centre nearest the knee */
		if (fabs(r.t_peak - tk) > 0.5 + 1e-9)
			all_in = 0;
		/* refined: exact for an ideal knee up to rounding of the
		 * differences (third differences of 1e4-size angles: 1e-9) */
		if (fabs(r.t_knee - tk) > 1e-6)
			all_exact = 0;
		if (fabs(r.t_knee - tk) > worst)
			worst = fabs(r.t_knee - tk);
		dl_crit_slope_free(&r);
	}
	ok(all_in, "slope, ideal knee at 21 offsets: s_a peak within half a block of the knee");
	ok(all_exact, "slope, ideal knee: refined knee exact (worst error %.3g s, tolerance 1e-6 s)", worst);
	free(t);
	free(x);
}

static void test_slope_speed_and_ripple(void)
{
	/* the seed's input: a speed sampled at 1 kHz, with the 2 Omega ripple
	 * of the U-joints (here 127 Hz, 3 rad/s) on a knee at 41.37 s.  Eqs.
	 * 3.7-3.10 on the raw samples would see the ripple's third derivative,
	 * 3 (2 pi 127)^3 = 1.5e9 rad/s^4; on 1 s block means it averages out. */
	const long n = 80001;
	const double tk = 41.37;
	double *t = malloc(n * sizeof *t), *x = malloc(n * sizeof *x);
	dl_crit_slope r;
	dl_err e = {0};
	for (long i = 0; i < n; i++) {
		t[i] = i / 1000.0;
		x[i] = knee_speed(t[i], 380, 10, tk) + 3 * sin(2 * M_PI * 127 * t[i]);
	}
	if (dl_crit_slope_find(t, x, n, DL_CRIT_SPEED, 1.0, 3, 80, &r, &e) != DL_OK) {
		ok(0, "slope on a rippled speed: %s", e.msg);
	} else {
		/* ripple residue in a 1 s block mean: at most 3 / (pi 127) = 0.0075
		 * rad/s against the knee's s_a peak 10 * 3/4 = 7.5: the knee moves by
		 * far less than 0.01 s */
		ok_near(r.t_knee, tk, 0.01, "slope on a 1 kHz speed with 2 Omega ripple: knee at %.4f s", r.t_knee);
		/* s_a peak = a B2(d) / h = a (3/4 - d^2), |d| <= 1/2: in [a/2, 3a/4] */
		ok(r.s_max >= 5 - 0.05 && r.s_max <= 7.5 + 0.05, "slope: s_a peak %.4f in [a/2, 3a/4] = [5, 7.5]", r.s_max);
		dl_crit_slope_free(&r);
	}
	free(t);
	free(x);
}

static void test_slope_smooth(void)
{
	/* a smooth knee: w = w0 + a tau softplus((t - tk) / tau), tau = 0.4 s;
	 * its jerk peaks at tk, and the box averages keep the peak symmetric
	 * about tk, so the knee is found to a small fraction of a block */
	const long n = 1201;
	const double tk = 52.23, tau = 0.4;
	double *t = malloc(n * sizeof *t), *x = malloc(n * sizeof *x);
	dl_crit_slope r;
	dl_err e = {0};
	for (long i = 0; i < n; i++) {
		double z;
		t[i] = i / 10.0;
		z = (t[i] - tk) / tau;
		x[i] = 300 + 8 * tau * (z > 30 ? z : log1p(exp(z)));
	}
	if (dl_crit_slope_find(t, x, n, DL_CRIT_SPEED, 1.0, 3, 120, &r, &e) != DL_OK)
		ok(0, "slope on a smooth knee: %s", e.msg);
	else {
		ok_near(r.t_knee, tk, 0.15, "slope, smooth knee (tau = 0.4 s): within 0.15 block (got %.4f s)", r.t_knee);
		dl_crit_slope_free(&r);
	}
	free(t);
	free(x);
}

static void test_slope_errors(void)
{
	double t[5] = {0, 1, 2, 3, 4}, x[5] = {0, 1, 2, 3, 4}, tb[3] = {0, 1, 1}, xb[3] = {0, 1, 2};
	dl_crit_slope r;
	dl_err e = {0};
	ok(dl_crit_slope_find(t, x, 5, DL_CRIT_SPEED, 2.0, 0, 10, &r, &e) == DL_EDATA && strstr(e.msg, "need at least 4"),
	   "slope: too few blocks is bad data (%s)", e.msg);
	ok(dl_crit_slope_find(tb, xb, 3, DL_CRIT_SPEED, 0.1, 0, 10, &r, &e) == DL_EDATA &&
	       strstr(e.msg, "time not increasing"),
	   "slope: time not increasing is bad data (%s)", e.msg);
	ok(dl_crit_slope_find(t, x, 5, DL_CRIT_SPEED, 1.0, 100, 200, &r, &e) == DL_EDATA && strstr(e.msg, "no slope sample"),
	   "slope: empty search range is bad data (%s)", e.msg);
}

/* ---- classifier ---- */

/* Feed t = 0, dt, ... t_end of angle(t) to a classifier; return the verdict. */
typedef double (*angle_fn)(double t, const double *par);

static int classify_curve(const dl_crit_rule *r, angle_fn th, const double *par, double dt, double t_end,
                          dl_crit_verdict *v)
{
	dl_err e = {0};
	dl_crit_classifier *c = dl_crit_classifier_alloc(r, &e);
	long N = (long)floor(t_end / dt + 1e-9);
	if (!c)
		return -1;
	for (long i = 0; i <= N; i++) {
		double t = i * dt;
		int cls = dl_crit_classifier_push(c, t, th(t, par), &e);
		if (cls < 0) {
			dl_crit_classifier_free(c);
			return -1;
		}
		if (cls != DL_CRIT_UNDECIDED)
			break;
	}
	if (dl_crit_classifier_verdict(c, t_end, v, &e) != DL_OK) {
		dl_crit_classifier_free(c);
		return -1;
	}
	dl_crit_classifier_free(c);
	return 0;
}

/* ramp from rest: w = a t (par[0] = a) */
static double ramp_angle(double t, const double *p) { return 0.5 * p[0] * t * t; }
/* capture: w = wc (1 - exp(-t / T)) + ripple (par: wc, T) */
static double capture_angle(double t, const double *p)
{
	return p[0] * (t - p[1] * (1 - exp(-t / p[1]))) - 0.01 * cos(2 * M_PI * 127 * t);
}
/* linger: ramp a up to wc, plateau until t1, then ramp a again (par: a, wc, t1) */
static double linger_angle(double t, const double *p)
{
	double a = p[0], wc = p[1], t1 = p[2], tc = wc / a;
	if (t < tc)
		return 0.5 * a * t * t;
	if (t < t1)
		return 0.5 * a * tc * tc + wc * (t - tc);
	return 0.5 * a * tc * tc + wc * (t - tc) + 0.5 * a * (t - t1) * (t - t1);
}

static void test_classifier(void)
{
	dl_crit_rule r = dl_crit_rule_default(400);
	dl_crit_verdict v;
	double ramp[1] = {12}, cap[2] = {385, 10}, lin[3] = {12, 395, 80};

	/* mean over [t - 1, t] of 12 t is 12 (t - 1/2): it reaches 420 at t =
	 * 35.5; the decision is at the first sample at or after that */
	classify_curve(&r, ramp_angle, ramp, 0.1, 100, &v);
	ok(v.cls == DL_CRIT_PASSAGE && v.t >= 35.5 - 1e-9 && v.t <= 35.6 + 1e-9,
	   "classifier: ramp 12 rad/s^2 passes at t = 35.5..35.6 s (got %s at %.4f, %s)", dl_crit_class_name(v.cls), v.t,
	   v.why);
	ok_near(v.wbar, 12 * (v.t - 0.5), 1e-9, "classifier: running mean is the exact angle increment");

	classify_curve(&r, capture_angle, cap, 0.1, 100, &v);
	ok(v.cls == DL_CRIT_CAPTURE && v.t == 100 && !strcmp(v.why, "no passage by the horizon"),
	   "classifier: plateau at 385 rad/s is a capture by the horizon (got %s at %g, %s)", dl_crit_class_name(v.cls),
	   v.t, v.why);
	ok_near(v.wbar, 385, 0.05, "classifier: captured mean speed at the horizon (%.4f)", v.wbar);

	/* steady test: mean acceleration over S = 10 s below 0.05 rad/s^2.
	 * The 1 s means differ by about 385 (1 - e^-1) e^{-(t-10)/10} over
	 * 10 s, below 0.5 rad/s for t > 10 ln(243) + 10 = 65 s */
	r.steady = 10;
	r.steady_accel = 0.05;
	classify_curve(&r, capture_angle, cap, 0.1, 200, &v);
	ok(v.cls == DL_CRIT_CAPTURE && !strcmp(v.why, "steady below Omega_r") && v.t > 60 && v.t < 75,
	   "classifier: steady test calls the capture at 60..75 s (got %s at %.2f, %s)", dl_crit_class_name(v.cls), v.t,
	   v.why);
	classify_curve(&r, ramp_angle, ramp, 0.1, 100, &v);
	ok(v.cls == DL_CRIT_PASSAGE, "classifier: steady test leaves a ramp alone");

	/* lingering at 395 until 80 s: a capture within a 60 s horizon, a
	 * passage within 120 s (the horizon is part of the answer).  The
	 * steady test calls it a capture early: its price. */
	r.steady = 0;
	classify_curve(&r, linger_angle, lin, 0.1, 60, &v);
	ok(v.cls == DL_CRIT_CAPTURE, "classifier: lingering spin-up, 60 s horizon: capture");
	classify_curve(&r, linger_angle, lin, 0.1, 120, &v);
	ok(v.cls == DL_CRIT_PASSAGE && v.t > 80 && v.t < 84,
	   "classifier: lingering spin-up, 120 s horizon: passage at %.2f s", v.t);
	r.steady = 10;
	classify_curve(&r, linger_angle, lin, 0.1, 120, &v);
	ok(v.cls == DL_CRIT_CAPTURE && v.t < 80, "classifier: lingering, steady test: capture at %.1f s", v.t);

	/* bad samples */
	{
		dl_err e = {0};
		dl_crit_rule r0 = dl_crit_rule_default(400);
		dl_crit_classifier *c = dl_crit_classifier_alloc(&r0, &e);
		dl_crit_classifier_push(c, 0, 0, &e);
		dl_crit_classifier_push(c, 0.1, 1, &e);
		ok(dl_crit_classifier_push(c, 0.1, 2, &e) == -1 && e.code == DL_EDATA && strstr(e.msg, "not increasing"),
		   "classifier: repeated time is bad data (%s)", e.msg);
		ok(dl_crit_classifier_push(c, 0.2, NAN, &e) == -1 && strstr(e.msg, "not a finite number"),
		   "classifier: NaN is bad data (%s)", e.msg);
		dl_crit_classifier_free(c);
		r0.window = 0;
		ok(dl_crit_classifier_alloc(&r0, &e) == NULL && e.code == DL_EUSAGE && strstr(e.msg, "window"),
		   "classifier: zero window refused (%s)", e.msg);
	}
}

/* ---- bisection on a toy model ---- */

/* Toy: the spin-up ramps at 12 rad/s^2 and is captured at a plateau
 * 400 (1 + 0.2 (7.3 - d)) rad/s (higher delta0, lower plateau).  It passes
 * when the plateau exceeds 1.05 x 400, i.e. exactly for d < 7.05. */
typedef struct {
	int calls;
	int all_capture;
} toy;

static double toy_angle(double t, const double *p)
{
	double a = 12, wc = p[0], tc = wc / a;
	return t < tc ? 0.5 * a * t * t : 0.5 * a * tc * tc + wc * (t - tc);
}

static int toy_classify(double d, dl_crit_verdict *v, void *user, dl_err *e)
{
	toy *ty = user;
	dl_crit_rule r = dl_crit_rule_default(400);
	double wc[1];
	ty->calls++;
	wc[0] = ty->all_capture ? 300 : 400 * (1 + 0.2 * (7.3 - d));
	if (classify_curve(&r, toy_angle, wc, 0.1, 120, v) != 0)
		return dl_err_set(e, DL_EDATA, "toy failed");
	return DL_OK;
}

static void test_bisect(void)
{
	toy ty = {0, 0};
	dl_crit_bisect_result br;
	dl_err e = {0};
	int code = dl_crit_bisect(toy_classify, &ty, 2, 15, 0.01, &br, &e);
	ok(code == DL_OK, "bisect on the toy: %s", code ? e.msg : "ok");
	ok(br.lo <= 7.05 && br.hi >= 7.05 && br.hi - br.lo <= 0.01,
	   "bisect: bracket [%.5f, %.5f] holds the threshold 7.05 and is at most 0.01 wide", br.lo, br.hi);
	/* 13 / 2^k <= 0.01: k = 11 halvings, plus the two ends */
	ok(br.runs == 13 && ty.calls == 13, "bisect: 2 + ceil(log2(13 / 0.01)) = 13 classifications (got %d)", br.runs);
	ok(br.vlo.cls == DL_CRIT_PASSAGE && br.vhi.cls == DL_CRIT_CAPTURE, "bisect: verdicts at the bracket ends");

	ty.all_capture = 1;
	code = dl_crit_bisect(toy_classify, &ty, 2, 15, 0.01, &br, &e);
	ok(code == DL_ENUM && strstr(e.msg, "does not straddle") && strstr(e.msg, "delta0 = 2 deg: capture") &&
	       strstr(e.msg, "delta0 = 15 deg: capture"),
	   "bisect: a bracket that does not straddle is a numerical failure naming both ends (%s)", e.msg);
	ok(dl_crit_bisect(toy_classify, &ty, 5, 5, 0.01, &br, &e) == DL_EUSAGE, "bisect: empty bracket refused");
}

/* ---- bisection from a guess (critical.h section 4) ---- */

static void test_bisect_from(void)
{
	/* Every start must end in the full bisection's leaf, bit for bit:
	 * the leaves are nodes of one tree, and the toy is monotone. */
	static const double starts[][2] = {
		{7.0, 7.1},    /* straddles */
		{7.04, 7.06},  /* straddles narrowly */
		{3, 3.5},      /* both pass: widened upwards */
		{12, 13},      /* both captured: widened downwards */
		{2, 15},       /* the full bracket */
		{14.9, 15},    /* at the top end */
	};
	toy ty = {0, 0};
	dl_crit_bisect_result full, br;
	dl_err e = {0};
	double L, H;
	int same = 1, code;

	dl_crit_bisect(toy_classify, &ty, 2, 15, 0.01, &full, &e);
	dl_crit_bisect_leaf(2, 15, 0.01, 7.05, &L, &H);
	ok(L == full.lo && H == full.hi, "bisect leaf of 7.05: [%.17g, %.17g], the full bisection's bracket exactly", L,
	   H);
	for (size_t i = 0; i < sizeof starts / sizeof starts[0]; i++) {
		ty.calls = 0;
		code = dl_crit_bisect_from(toy_classify, &ty, 2, 15, 0.01, starts[i][0], starts[i][1], &br, &e);
		if (code != DL_OK || br.lo != full.lo || br.hi != full.hi || br.runs != ty.calls ||
		    br.vlo.cls != DL_CRIT_PASSAGE || br.vhi.cls != DL_CRIT_CAPTURE) {
			same = 0;
			diag("start [%g, %g]: code %d (%s), [%.17g, %.17g], %d runs", starts[i][0], starts[i][1], code,
			     code ? e.msg : "", br.lo, br.hi, br.runs);
		}
		if (i == 0)  /* a, b on leaf ends 787 and 804 of 2048 (width 13/2048): 17 leaves between */
			ok(br.runs <= 2 + 5, "bisect from [7.0, 7.1]: at most 2 + ceil(log2 17) = 7 runs instead of 13 (got %d)",
			   br.runs);
		if (i == 4)
			ok(br.runs == 13, "bisect from the full bracket: the 13 runs of dl_crit_bisect (got %d)", br.runs);
	}
	ok(same, "bisect from 6 starts (straddling, below, above, full, at the end): the full bisection's leaf, "
	   "verdicts of its ends run");
	ty.all_capture = 1;
	code = dl_crit_bisect_from(toy_classify, &ty, 2, 15, 0.01, 7, 7.1, &br, &e);
	ok(code == DL_ENUM && strstr(e.msg, "does not straddle") && strstr(e.msg, "delta0 = 2 deg: capture"),
	   "bisect from a guess, no threshold: widened to lo, then refused naming lo (%s)", e.msg);
	ok(dl_crit_bisect_from(toy_classify, &ty, 2, 15, 0.01, 7.1, 7, &br, &e) == DL_EUSAGE &&
	       dl_crit_bisect_from(toy_classify, &ty, 2, 15, 0.01, 1, 7, &br, &e) == DL_EUSAGE,
	   "bisect from a guess: a >= b, or a start outside [lo, hi], refused");
}

/* ---- options and NaN-free decisions ---- */

static void test_opts(void)
{
	const dl_crit_method *bis = dl_crit_method_find("bisect"), *slope = dl_crit_method_find("slope");
	dl_crit_opts o;
	dl_err e = {0};
	char name[64];

	ok(bis && slope && dl_crit_method_find("orbit") && !dl_crit_method_find("rk4") && dl_crit_nmethods == 3,
	   "method table: slope, bisect, orbit");
	dl_crit_opts_default(&o);
	ok(dl_crit_opts_check(bis, &o, &e) == DL_OK && o.run.sim.t_end == DL_CRIT_T_END && o.lo == DL_CRIT_LO_DEG,
	   "default options pass the checks");
	o.rule.window = 200;
	ok(dl_crit_opts_check(bis, &o, &e) == DL_EUSAGE && strstr(e.msg, "--window 200 s is longer than the horizon"),
	   "a window longer than the horizon is refused (%s)", e.msg);
	dl_crit_opts_default(&o);
	o.guess = 1;
	ok(dl_crit_opts_check(slope, &o, &e) == DL_EUSAGE && strstr(e.msg, "not slope"),
	   "--bracket-from-orbit with slope refused (%s)", e.msg);
	dl_crit_opts_default(&o);
	o.guess_deg = 20;
	ok(dl_crit_opts_check(bis, &o, &e) == DL_EUSAGE && strstr(e.msg, "outside the bracket"),
	   "--guess-deg outside [lo, hi] refused (%s)", e.msg);

	dl_crit_case_name(name, sizeof name, NULL, "datasets/params/supercritical.par");
	ok(!strcmp(name, "supercritical"), "case name: the -p file's base name without .par (%s)", name);
	dl_crit_case_name(name, sizeof name, "mine", "x.par");
	ok(!strcmp(name, "mine"), "case name: --case wins");
	dl_crit_case_name(name, sizeof name, NULL, NULL);
	ok(!strcmp(name, "default"), "case name: default without -p");
	dl_crit_case_name(name, sizeof name, NULL, "dir/a b.par");
	ok(!strcmp(name, "case"), "case name: a blank in the file name gives 'case'");

	/* no verdict without one running mean (the decision would be on NaN) */
	{
		dl_crit_rule r = dl_crit_rule_default(400);
		dl_crit_classifier *c = dl_crit_classifier_alloc(&r, &e);
		dl_crit_verdict v;
		for (int i = 0; i < 5; i++)
			dl_crit_classifier_push(c, 0.1 * i, 10.0 * i, &e);
		ok(dl_crit_classifier_verdict(c, 0.4, &v, &e) == DL_EUSAGE && strstr(e.msg, "no verdict"),
		   "classifier: 0.4 s of samples, 1 s window: no verdict (%s)", e.msg);
		dl_crit_classifier_free(c);
	}
}

/* ---- resonance speed and a real run ---- */

static dl_model make(const char *name, const char *const *sets, int nset)
{
	return test_model(name, NULL, sets, nset);
}

static void test_resonance(void)
{
	static const char *const small[] = {"delta0_deg=0.01", "G=27e9", "kL=1e7"};
	const char *names[2] = {"2dof", "3dof"};
	for (int k = 0; k < 2; k++) {
		dl_model m = make(names[k], small, 3);
		dl_err e = {0};
		double W, wt, Jin = m.p.J[0] + m.p.J[1], Jout = m.p.J[2];
		/* closed form at delta0 -> 0: two inertias on the shaft spring;
		 * delta0 = 0.01 deg changes it by O(delta0^2) = 3e-8 */
		double want = sqrt(m.p.kt * (Jin + Jout) / (Jin * Jout));
		int code = dl_crit_resonance(&m, 31.168, &W, &wt, &e);
		ok(code == DL_OK, "resonance %s: %s", names[k], code ? e.msg : "ok");
		ok_rel(wt, want, 1e-6, "resonance %s, delta0 -> 0: omega_t = sqrt(kt (Jin + Jout) / (Jin Jout)) = %.6g rad/s",
		       names[k], want);
		ok_near(W, wt / 2, 1e-12 * wt, "resonance %s: Omega_r = omega_t / 2 (seed eq. 3.11)", names[k]);
	}
}

static void test_run(void)
{
	static const char *const sets[] = {"delta0_deg=2"};
	dl_model m = make("3dof", sets, 1);
	dl_sim_opts o;
	dl_crit_rule r = dl_crit_rule_default(50);
	dl_crit_verdict v;
	dl_err e = {0};
	int code;
	memset(&o, 0, sizeof o);
	o.Tm = 31.168;
	o.t_end = 20;
	o.rate = 10;
	o.delta_init = o.twist_init = NAN;
	o.integ.method = DL_CVODE_ADAMS;
	o.integ.rtol = 1e-7;
	o.integ.atol = 1e-10;
	o.integ.erk_table = -1;
	/* a toy resonance speed of 50 rad/s: the rigid driveline at
	 * Tm / J = 12.8 rad/s^2 passes 52.5 rad/s at about 4.6 s, and the run
	 * stops there */
	code = dl_crit_run(&m, &o, &r, &v, &e);
	ok(code == DL_OK && v.cls == DL_CRIT_PASSAGE && v.t > 4 && v.t < 5.5,
	   "dl_crit_run: real 3-DOF run, Omega_r 50: passage at %.2f s, stopped early", v.t);
	r.Omega_r = 1e4;
	o.t_end = 2;
	code = dl_crit_run(&m, &o, &r, &v, &e);
	ok(code == DL_OK && v.cls == DL_CRIT_CAPTURE && v.t == 2, "dl_crit_run: no passage by a 2 s horizon: capture");
	ok(code == DL_OK && isfinite(v.wbar), "dl_crit_run: the capture's mean speed is a number (%g rad/s)", v.wbar);
	r.window = 3;
	code = dl_crit_run(&m, &o, &r, &v, &e);
	ok(code == DL_EUSAGE && strstr(e.msg, "shorter than the running-mean window"),
	   "dl_crit_run: a 3 s window on a 2 s horizon is refused before the run (%s)", e.msg);
}

int main(void)
{
	test_slope_ideal();
	test_slope_speed_and_ripple();
	test_slope_smooth();
	test_slope_errors();
	test_classifier();
	test_bisect();
	test_bisect_from();
	test_opts();
	test_resonance();
	test_run();
	return done_testing();
}
