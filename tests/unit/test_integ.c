/* test_integ.c: the integrator layer on small problems with known answers:
 * exact stops, switching surfaces (root finding), re-initialisation after
 * a discontinuity, and SUNDIALS' messages routed into dl_err.
 *
 * Tolerances: at rtol 1e-12 the global error of these smooth problems over
 * a few units of time stays below 1e-9; root times are located by CVODE to
 * a few ulp of the step, so the same bound applies. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "integ.h"
#include "tap.h"

static const dl_integ_method methods[] = {DL_CVODE_ADAMS, DL_CVODE_BDF, DL_ARKODE_ERK};

static dl_integ_opts opts(dl_integ_method m)
{
	dl_integ_opts o = {m, 1e-12, 1e-14, 0, 0, -1};
	return o;
}

static int decay(double t, const double *y, double *yd, void *u)
{
	(void)t, (void)u;
	yd[0] = -y[0];
	return 0;
}

/* exact stop: y' = -y, y(0) = 1 lands on t = 1 exactly, y = 1/e */
static void test_exact(dl_integ_method m)
{
	double y = 1;
	dl_err e = {0};
	dl_integ_opts o = opts(m);
	dl_integ *I = dl_integ_alloc(1, decay, NULL, 0, &y, &o, &e);
	int code = dl_integ_to_exact(I, 1.0, &y, &e);
	ok(code == DL_OK && dl_integ_time(I) == 1.0, "%s: exact stop lands on t = 1 (got %.17g)",
	   dl_integ_method_name(m), dl_integ_time(I));
	/* global error: about 100 steps each within rtol 1e-12 */
	ok_rel(y, exp(-1), 1e-9, "%s: y(1) = 1/e", dl_integ_method_name(m));
	dl_integ_free(I);
}

/* Bouncing ball: x'' = -g from height h at rest; at x = 0 (falling) the
 * speed reverses with restitution r.  Impact k (k = 1, 2, ...) is at
 * t_k = t1 (1 + 2 r (1 - r^(k-1)) / (1 - r)), t1 = sqrt(2 h / g). */
static const double g = 9.81, h = 2.0, rest = 0.8;

static int ball(double t, const double *y, double *yd, void *u)
{
	(void)t, (void)u;
	yd[0] = y[1];
	yd[1] = -g;
	return 0;
}

static int ground(double t, const double *y, double *gout, void *u)
{
	(void)t, (void)u;
	gout[0] = y[0];
	return 0;
}

static void test_bounce(dl_integ_method m)
{
	double y[2] = {h, 0}, t = 0, t1 = sqrt(2 * h / g), maxerr = 0, maxv = 0;
	dl_err e = {0};
	dl_integ_opts o = opts(m);
	dl_integ *I = dl_integ_alloc(2, ball, NULL, 0, y, &o, &e);
	int k = 0, code = dl_integ_set_roots(I, 1, ground, &e), dir = 0, bad = 0;
	ok(code == DL_OK, "%s: root function installed", dl_integ_method_name(m));
	while (k < 5) {
		code = dl_integ_to_event(I, 100, &t, y, &dir, &e);
		if (code != DL_INTEG_ROOT || dir != -1) {
			bad = 1;
			break;
		}
		k++;
		double want = t1 * (1 + 2 * rest * (1 - pow(rest, k - 1)) / (1 - rest));
		maxerr = fmax(maxerr, fabs(t - want));
		/* speed at impact k: sqrt(2 g h) r^(k-1) */
		maxv = fmax(maxv, fabs(fabs(y[1]) - sqrt(2 * g * h) * pow(rest, k - 1)));
		y[0] = 0;
		y[1] = -rest * y[1];
		if (dl_integ_reinit(I, t, y, &e) != DL_OK) {
			bad = 1;
			break;
		}
	}
	ok(!bad && k == 5, "%s: five impacts found, each falling (dir -1) and re-initialised after (%s)",
	   dl_integ_method_name(m), bad ? e.msg : "ok");
	ok(maxerr < 1e-9, "%s: impact times = closed form to %.2g s (< 1e-9)", dl_integ_method_name(m), maxerr);
	ok(maxv < 1e-8, "%s: impact speeds = sqrt(2 g h) r^(k-1) to %.2g m/s (< 1e-8)", dl_integ_method_name(m), maxv);
	/* no root before tout: DL_OK at tout exactly */
	dl_integ_set_roots(I, 0, NULL, &e);
	code = dl_integ_to_event(I, t + 0.01, &t, y, &dir, &e);
	ok(code == DL_OK, "%s: without roots the event call returns at tout", dl_integ_method_name(m));
	dl_integ_free(I);
}

/* SUNDIALS' own text goes into the message, nothing to stderr */
static void test_message(void)
{
	double y = 1;
	dl_err e = {0};
	dl_integ_opts o = opts(DL_CVODE_ADAMS);
	o.max_steps = 3;
	dl_integ *I = dl_integ_alloc(1, decay, NULL, 0, &y, &o, &e);
	int code = dl_integ_to(I, 10, &y, &e);
	ok(code == DL_ENUM && strstr(e.msg, "mxstep") && strstr(e.msg, "too many steps"),
	   "too many steps: our explanation and CVODE's text in one message (%s)", e.msg);
	dl_integ_free(I);
}

int main(void)
{
	dl_init();
	for (unsigned i = 0; i < sizeof methods / sizeof methods[0]; i++) {
		test_exact(methods[i]);
		test_bounce(methods[i]);
	}
	test_message();
	return done_testing();
}
