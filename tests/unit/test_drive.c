/* test_drive.c: the drives against closed forms on the rigid line.
 *
 * At delta0 = 0 the Cardan pair is a constant-velocity joint, so once the
 * start-up twist oscillation (127 Hz, damping ratio 0.08: gone in 0.1 s)
 * has died the driveline turns as one rigid body of inertia
 * J = J1 + J2 + J3 under its drive and the load Dg on the output:
 *   J w' = Tm(w) - Dg w.
 * Every test below compares a spin-up of the full 3-DOF model with the
 * solution of that scalar equation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "orbit.h"
#include "runopt.h"
#include "sim.h"
#include "tap.h"

typedef struct {
	dl_runopt r;
	dl_setup s;
	dl_params p;
	dl_model m;
	long n, cap;
	double *rows;  /* DL_NCOLS_ALL a row */
} run;

static int keep(const dl_sim_sample *smp, void *user)
{
	run *R = user;
	if (R->n == R->cap) {
		R->cap = R->cap ? 2 * R->cap : 1024;
		R->rows = realloc(R->rows, R->cap * DL_NCOLS_ALL * sizeof *R->rows);
	}
	dl_sim_row(&R->m, smp, R->rows + R->n * DL_NCOLS_ALL);
	R->n++;
	return 0;
}

#define AT(R, i, c) ((R)->rows[(i) * DL_NCOLS_ALL + (c)])

/* A run of drive `drive` with overrides sets[], t_end, rate. */
static int simulate(run *R, const char *drive, const char *const *sets, int nset, double V, double t_end, double rate,
                    dl_integ_stats *st)
{
	dl_err e = {0};
	memset(R, 0, sizeof *R);
	dl_runopt_default(&R->r);
	R->r.drive_def = dl_drive_find(drive);
	R->r.voltage = V;
	R->r.sim.t_end = t_end;
	R->r.sim.rate = rate;
	R->r.sim.integ.rtol = 1e-11;
	R->r.sim.integ.atol = 1e-13;
	dl_setup_add_set(&R->s, "delta0_deg=0", &e);
	for (int i = 0; i < nset; i++)
		dl_setup_add_set(&R->s, sets[i], &e);
	if (dl_runopt_setup(&R->r, &R->s, &R->p, &R->m, &e) != DL_OK ||
	    dl_sim_run(&R->m, &R->r.sim, keep, R, NULL, st, &e) != DL_OK) {
		diag("run failed: %s", e.msg);
		return -1;
	}
	return 0;
}

static void done(run *R)
{
	dl_params_free(&R->p);
	free(R->rows);
}

/* DC motor, quasi-static (eq. 7.16): Tm = (kt V - kt kb w)/Ra, so
 *   w(t) = w_ss (1 - exp(-t/tau)),  w_ss = kt V / (kt kb + Ra Dg),
 *   tau = J Ra / (kt kb + Ra Dg).
 * Tolerance 1e-6 of w_ss: the twist transient is 1e-4 of w_ss at its
 * start and decays by e^-64 a second; the integrator is at rtol 1e-11. */
static void test_dc(void)
{
	run R;
	const double V = 5;
	if (simulate(&R, "dc", NULL, 0, V, 12, 10, NULL) != 0) {
		ok(0, "dc run");
		return;
	}
	const dl_drive *d = &R.r.drive;
	double J = dl_model_rigid_inertia(&R.m), den = d->kt * d->kb + d->Ra * R.m.p.Dg;
	double wss = d->kt * V / den, tau = J * d->Ra / den, maxerr = 0, maxbal = 0;
	for (long i = 5; i < R.n; i++) {
		double t = AT(&R, i, DL_COL_T), w = wss * (1 - exp(-t / tau));
		maxerr = fmax(maxerr, fabs(AT(&R, i, DL_COL_DTHL) - w));
		/* the motor's books: Pel - Pcu = ia kb dphi = Pmech kb / kt */
		maxbal = fmax(maxbal, fabs(AT(&R, i, DL_DCOL_PEL) - AT(&R, i, DL_DCOL_PCU) -
		                           AT(&R, i, DL_DCOL_PMECH) * d->kb / d->kt));
	}
	ok(maxerr < 1e-6 * wss, "dc %g V at delta0 = 0: output speed = w_ss (1 - e^(-t/tau)), w_ss = %.6g rad/s, "
	   "tau = %.6g s, to %.2g rad/s (< 1e-6 w_ss)", V, wss, tau, maxerr);
	ok(maxbal < 1e-9 * wss * wss, "dc: Pel - Pcu = Pmech kb/kt to %.2g W (the Table 7.1 motor makes kt/kb = 1000 "
	   "times the power it converts)", maxbal);
	done(&R);
}

/* Armature equation: as La -> 0 the current follows the quasi-static value
 * with a lag La/Ra, so the speed difference falls in proportion to La. */
static void test_armature(void)
{
	run R0, R1, R2;
	const char *s1[] = {"motor_La=1e-3"}, *s2[] = {"motor_La=1e-4"};
	double d1 = 0, d2 = 0;
	if (simulate(&R0, "dc", NULL, 0, 5, 2, 50, NULL) || simulate(&R1, "dc", s1, 1, 5, 2, 50, NULL) ||
	    simulate(&R2, "dc", s2, 1, 5, 2, 50, NULL)) {
		ok(0, "armature runs");
		return;
	}
	for (long i = 5; i < R0.n; i++) {
		d1 = fmax(d1, fabs(AT(&R1, i, DL_COL_DTHL) - AT(&R0, i, DL_COL_DTHL)));
		d2 = fmax(d2, fabs(AT(&R2, i, DL_COL_DTHL) - AT(&R0, i, DL_COL_DTHL)));
	}
	ok(d2 < d1 && fabs(d1 / d2 - 10) < 1, "armature model -> quasi-static as La -> 0: speed difference %.3g "
	   "(La = 1e-3 H), %.3g (1e-4 H), ratio %.3g (first order: 10)", d1, d2, d1 / d2);
	done(&R0), done(&R1), done(&R2);
}

/* PID on a ramp w_ref = a t.  With the integral: the steady error is
 * a Dg / Ki.  Without it (Ki = 0): e = c0 + c1 t with
 * c1 = Dg a / (Kp + Dg), c0 = (J (a - c1) - Kd c1) / (Kp + Dg).  The loop
 * settles with both poles at -2 pi (f_c = 1 Hz): after 20 s the transient
 * is e^-125.  Tolerance 1e-7 rad/s: the integrator's error on a 40 rad/s
 * speed at rtol 1e-11, times the loop's gain. */
static void test_pid_ramp(void)
{
	run R;
	const char *noI[] = {"Ki=0", "Kd=0.2"};
	if (simulate(&R, "pid", NULL, 0, 0, 30, 10, NULL) == 0) {
		const dl_drive *d = &R.r.drive;
		double a = d->ref_accel, ess = a * R.m.p.Dg / d->Ki, e20 = AT(&R, 200, DL_DCOL_ERR);
		ok(fabs(e20 - ess) < 1e-7, "PID I on a ramp: steady error a Dg / Ki = %.6g rad/s, simulated %.6g",
		   ess, e20);
		ok(d->rule_p && d->rule_i &&
		   fabs(d->Kp - (4 * M_PI * d->J - R.m.p.Dg)) < 1e-12 * d->Kp && fabs(d->Ki - 4 * M_PI * M_PI * d->J) < 1e-12 * d->Ki,
		   "default gains from the rule: Kp = 2 wc J - Dg = %.6g, Ki = wc^2 J = %.6g (f_c = 1 Hz)", d->Kp, d->Ki);
		done(&R);
	} else
		ok(0, "pid run");
	if (simulate(&R, "pid", noI, 2, 0, 30, 10, NULL) == 0) {
		const dl_drive *d = &R.r.drive;
		double a = d->ref_accel, J = dl_model_rigid_inertia(&R.m), Dg = R.m.p.Dg;
		double c1 = Dg * a / (d->Kp + Dg), c0 = (J * (a - c1) - d->Kd * c1) / (d->Kp + Dg), worst = 0;
		for (long i = 200; i < R.n; i++)
			worst = fmax(worst, fabs(AT(&R, i, DL_DCOL_ERR) - (c0 + c1 * AT(&R, i, DL_COL_T))));
		ok(worst < 1e-7, "PD on a ramp (Ki = 0): error = c0 + c1 t, c0 = %.6g rad/s, c1 = %.3g rad/s^2, to %.2g",
		   c0, c1, worst);
		done(&R);
	} else
		ok(0, "pd run");
}

/* Torque limit below what the ramp needs: the drive saturates at once and
 * stays there, so w(t) = (Tmax/Dg)(1 - exp(-Dg t/J)) exactly (the
 * saturated torque is constant); the clamp holds the integral, so
 * u - Kp e stays constant.  With a hold of the reference at 4 rad/s the
 * speed catches up, the drive leaves saturation and settles on it. */
static void test_saturation(void)
{
	run R;
	dl_integ_stats st;
	const char *s[] = {"Tmax=2"};
	if (simulate(&R, "pid", s, 1, 0, 20, 10, &st) != 0) {
		ok(0, "saturation run");
		return;
	}
	const dl_drive *d = &R.r.drive;
	double J = dl_model_rigid_inertia(&R.m), Dg = R.m.p.Dg, worst = 0, drift = 0;
	double I0 = AT(&R, 10, DL_DCOL_U) - d->Kp * AT(&R, 10, DL_DCOL_ERR);
	/* the saturation starts within the first sample; compare from 1 s, where
	 * the offset of the start (< 1 ms of torque below Tmax) is 1e-4 relative */
	for (long i = 10; i < R.n; i++) {
		double t = AT(&R, i, DL_COL_T), w0 = AT(&R, 10, DL_COL_DTHL), t0 = 1;
		double winf = 2 / Dg, wt = winf + (w0 - winf) * exp(-Dg * (t - t0) / J);
		worst = fmax(worst, fabs(AT(&R, i, DL_COL_DTHL) - wt));
		drift = fmax(drift, fabs(AT(&R, i, DL_DCOL_U) - d->Kp * AT(&R, i, DL_DCOL_ERR) - I0));
		if (AT(&R, i, DL_COL_TM) != 2)
			worst = INFINITY;
	}
	ok(worst < 1e-7, "Tmax = 2 N m: Tm = Tmax throughout, speed = the saturated closed form to %.2g rad/s", worst);
	ok(drift < 1e-9 * fabs(I0) + 1e-12, "anti-windup: Ki * integral held at %.6g N m while saturated (drift %.2g)",
	   I0, drift);
	ok(st.switches >= 1, "the saturation is a located switch (%ld switches)", st.switches);
	done(&R);

	const char *s2[] = {"Tmax=2"};
	memset(&R, 0, sizeof R);
	dl_err e = {0};
	dl_runopt_default(&R.r);
	R.r.drive_def = dl_drive_find("pid");
	R.r.ref_max = 4;
	R.r.sim.t_end = 20;
	R.r.sim.rate = 10;
	dl_setup_add_set(&R.s, "delta0_deg=0", &e);
	dl_setup_add_set(&R.s, s2[0], &e);
	if (dl_runopt_setup(&R.r, &R.s, &R.p, &R.m, &e) != DL_OK ||
	    dl_sim_run(&R.m, &R.r.sim, keep, &R, NULL, &st, &e) != DL_OK) {
		ok(0, "hold run: %s", e.msg);
		return;
	}
	double eend = AT(&R, R.n - 1, DL_DCOL_ERR), Tend = AT(&R, R.n - 1, DL_COL_TM);
	ok(fabs(eend) < 1e-6 && fabs(Tend - Dg * 4) < 1e-4 && st.switches >= 2,
	   "reference held at 4 rad/s: leaves saturation (%ld switches), error %.2g, torque %.6g = Dg 4", st.switches,
	   eend, Tend);
	done(&R);
}

/* The orbit under the motor: the periodic orbit at Omega with the drive
 * torque k_t V / R_a - (k_t k_b / R_a) dphi (dl_orbit_opts.c_in) gives the
 * voltage that holds Omega; a dc spin-up at that voltage settles there.
 * Supercritical, delta0 = 15 deg, Omega = 100 pi rad/s (below the
 * resonance, where the orbit is stable under the motor): the period is
 * 10 ms, so a 100 Hz output samples one phase of the orbit and the input
 * angle over the last second advances by exactly 100 pi.  The approach is
 * exponential with tau = 4 s: after 80 s, e^-20 of the start; tolerance
 * 1e-7 of Omega. */
static void test_orbit_voltage(void)
{
	run R;
	dl_orbit_opts oo;
	dl_orbit orb;
	dl_err e = {0};
	const char *sets[] = {"delta0_deg=15"};
	double W = 100 * M_PI;
	/* a first run only to build the model and the motor as the tools do */
	if (simulate(&R, "dc", sets, 1, 1, 0.1, 10, NULL) != 0) {
		ok(0, "setup");
		return;
	}
	const dl_drive d = R.r.drive;
	dl_model m = R.m;
	done(&R);
	dl_orbit_opts_default(&oo);
	oo.c_in = d.kt * d.kb / d.Ra + d.bm;
	if (dl_orbit_find_from(&m, W, DL_ORBIT_MIN_SAMPLES, NULL, &oo, &orb, &e) != DL_OK) {
		ok(0, "orbit under the motor: %s", e.msg);
		return;
	}
	double V = orb.Tm * d.Ra / d.kt;
	dl_orbit_free(&orb);
	/* note simulate() forces delta0_deg=0 first; the later --set wins */
	if (simulate(&R, "dc", sets, 1, V, 80, 100, NULL) != 0) {
		ok(0, "dc run at the orbit's voltage");
		return;
	}
	double wbar = (AT(&R, R.n - 1, DL_COL_PHI) - AT(&R, R.n - 101, DL_COL_PHI)) / 1.0;
	ok(fabs(wbar - W) < 1e-7 * W, "orbit under the motor: V = %.9g V holds %g rad/s; a dc spin-up at V settles at "
	   "%.9g rad/s (mean over the last second)", V, W, wbar);
	done(&R);
}

int main(void)
{
	dl_init();
	test_dc();
	test_armature();
	test_pid_ramp();
	test_saturation();
	test_orbit_voltage();
	return done_testing();
}
