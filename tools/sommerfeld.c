/* sommerfeld: the torque-speed characteristic of the driveline's steady
 * rotation, and the capture speed it predicts for a given drive torque.
 *
 * Synopsis
 *   sommerfeld [--model 2dof|3dof] [-p FILE]... [--set key=value]...
 *              [--from W0] [--to W1] [--step DW] [--torque NM]
 *              [--no-compensation] [--drive torque|dc --voltage V]
 *              [--digits N] [-o FILE]
 *
 * The maths (lib/orbit.h, docs/sommerfeld.md): for each mean input speed
 * Omega the periodic orbit of the nonlinear model (input angle advancing by
 * pi per period pi/Omega, every other state periodic) and the constant drive
 * torque Tm_req(Omega) that sustains it, by shooting with exact
 * sensitivities.  The orbit's Floquet multipliers come from the same
 * monodromy: one is 1 (the phase), the "speed" multiplier mu_s tells whether
 * the rotation at Omega is stable under a torque drive (mu_s < 1: a torque
 * slightly above Tm_req accelerates it to a nearby speed).  A spin-up under
 * a constant torque Tm stalls, quasi-statically, at the first Omega where
 * Tm_req(Omega) reaches Tm (the Sommerfeld capture); it passes when Tm
 * exceeds the peak of Tm_req below the resonance.
 *
 * With --drive dc (the DC motor of lib/drive.h at a constant voltage,
 * quasi-static) the orbit is the one under the motor: the input torque is
 * k_t V / R_a - c_in dphi, c_in = k_t k_b / R_a + b_m, and its back-EMF acts
 * on the speed ripple too.  V_req = R_a Tm_req / k_t is the voltage that
 * holds Omega; V_line = R_a (Tm_req,torque + c_in Omega) / k_t is the torque
 * drive's characteristic drawn under the motor line (the quasi-static
 * estimate): both are columns, and the capture is predicted at --voltage.
 *
 * Output columns: Omega[rad/s] Tm_req[N*m] speed_mu[1] max_abs_mu[1]
 *   stable[1] iterations[1], and with --drive dc: V_req[V] V_line[V]
 * Header: peak_Tm_req, peak_Omega, and for --torque (default 31.168, with
 * the seed's compensation Tm = T0 - T_Lc as simulate): capture_Omega (first
 * crossing, linearly interpolated) or "passes".
 *
 * Example
 *   sommerfeld -p datasets/params/supercritical.par --set delta0_deg=15 \
 *       --from 50 --to 600 --step 5 > tq.txt
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "orbit.h"
#include "runopt.h"
#include "setup.h"
#include "stream.h"

typedef struct {
	dl_setup setup;
	dl_runopt run;          /* --torque, --no-compensation, as simulate */
	double from, to, step;
	int digits;
	const char *out;
} options;

/* Defaults: from below the first resonance to past the supercritical
 * case's capture range, on a grid fine enough for a 1 rad/s capture
 * estimate by interpolation. */
#define DEFAULT_FROM 20
#define DEFAULT_TO 600
#define DEFAULT_STEP 5
/* A cap against typos: a point costs about 30 ms (docs/sommerfeld.md). */
#define MAX_POINTS 1e6
/* (to - from) / step one part in 1e12 short of an integer is that integer:
 * the last grid point is not lost to rounding in the division. */
#define GRID_SLACK 1e-12

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: sommerfeld [options]\n"
	        "Torque-speed characteristic of the steady rotation and the predicted capture speed.\n\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --from W0, --to W1      mean input speeds [rad/s] (default 20 .. 600)\n"
	        "  --step DW               speed step [rad/s] (default 5)\n"
	        "  --torque NM             available drive torque T0 (default 31.168, the seed's)\n"
	        "  --no-compensation       Tm = T0 (default T0 - T_Lc, as simulate)\n"
	        "  --drive torque|dc       the drive (default torque); dc: the orbits under the DC motor\n"
	        "  --voltage V             dc: the supply voltage whose capture speed is predicted\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  -o, --output FILE       write FILE instead of stdout\n"
	        "  -h, --help, --version\n");
}

enum { O_FROM = 256, O_TO, O_STEP, O_DIGITS };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	int r;
	if (c == DL_OPT_END) {  /* then runopt's own checks (the torque) */
		if (!(o->from > 0) || !(o->to >= o->from))
			dl_cli_usage("want 0 < --from <= --to (got %g, %g)", o->from, o->to);
		if (!(o->step > 0) || (o->to - o->from) / o->step > MAX_POINTS)
			dl_cli_usage("--step %g: must be positive, at most %.0f points", o->step, MAX_POINTS);
	}
	if ((r = dl_setup_option(&o->setup, c, arg, e)) || (r = dl_runopt_option(&o->run, c, arg, e)))
		return r;
	switch (c) {
	case O_FROM: return dl_cli_double("from", arg, &o->from, e) == 0 ? 1 : -1;
	case O_TO: return dl_cli_double("to", arg, &o->to, e) == 0 ? 1 : -1;
	case O_STEP: return dl_cli_double("step", arg, &o->step, e) == 0 ? 1 : -1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case 'o': o->out = arg; return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	DL_SETUP_LONGOPTS, {"from", 1, 0, O_FROM}, {"to", 1, 0, O_TO}, {"step", 1, 0, O_STEP},
	{"torque", 1, 0, DL_OPT_TORQUE}, {"no-compensation", 0, 0, DL_OPT_NOCOMP}, {"drive", 1, 0, DL_OPT_DRIVE},
	{"voltage", 1, 0, DL_OPT_VOLTAGE}, {"digits", 1, 0, O_DIGITS},
	{"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};
static const dl_cli_def cli = {"p:s:o:", longopts, usage, 0, 0, NULL, NULL};

static void header(dl_writer *w, const options *o, const dl_params *par, const dl_model *m, double Tm, int dc)
{
	dl_setup_write_header(w, par, m);
	if (dc) {
		dl_drive_header(w, &o->run.drive);
		dl_writer_meta_double(w, "c_in", o->run.drive.kt * o->run.drive.kb / o->run.drive.Ra + o->run.drive.bm);
		dl_writer_comment(w, "dc: orbits under the motor, input torque Tm - c_in dphi with Tm = kt V / Ra; "
		                     "V_req = Ra Tm_req / kt; V_line = Ra (Tm_req of the torque drive + c_in Omega) / kt");
		dl_writer_comment(w, "Tm_req: the constant part kt V / Ra of the motor's torque that sustains the orbit");
		dl_writer_meta_double(w, "Tm", Tm);
	} else {
		dl_writer_meta_double(w, "torque", o->run.torque);
		dl_writer_meta_double(w, "Tm", Tm);
	}
	dl_writer_comment(w, "Tm_req: constant drive torque sustaining the periodic orbit at mean input speed Omega");
	dl_writer_comment(w, "speed_mu: Floquet multiplier of the speed mode (< 1: stable under torque drive); "
	                     "max_abs_mu: largest of all but the phase multiplier 1");
	dl_writer_columns(w, dc ? "Omega[rad/s] Tm_req[N*m] speed_mu[1] max_abs_mu[1] stable[1] iterations[1] V_req[V] "
	                          "V_line[V]"
	                        : "Omega[rad/s] Tm_req[N*m] speed_mu[1] max_abs_mu[1] stable[1] iterations[1]");
}

/* The peak of the curve and the capture speed it predicts, in the header. */
static void capture(dl_writer *w, const double *W, const double *Treq, long n, double Tm)
{
	long ip;
	double Wc;
	int where = dl_orbit_capture(W, Treq, n, Tm, &ip, &Wc);
	dl_writer_meta_double(w, "peak_Tm_req", Treq[ip]);
	dl_writer_meta_double(w, "peak_Omega", W[ip]);
	if (where == DL_ORBIT_PASSES)
		dl_writer_meta(w, "capture_Omega", "none: Tm exceeds Tm_req everywhere on the grid (passes)");
	else if (where == DL_ORBIT_BELOW_GRID)
		dl_writer_meta(w, "capture_Omega", "below the grid (Tm_req(from) >= Tm)");
	else
		dl_writer_meta_double(w, "capture_Omega", Wc);
}

/* The orbit at W continued from the sweep's last two (prev[0] the
 * nearer; none yet: the steady spin), by the secant predictor. */
static int next_orbit(const dl_model *m, double W, const dl_orbit_opts *oo, const dl_orbit prev[2], dl_orbit *o,
                      dl_err *e)
{
	dl_orbit g = {0};
	int code;
	if (prev[0].q && (code = dl_orbit_predict(&prev[0], &prev[1], W, &g, e)) != DL_OK)
		return code;
	code = dl_orbit_find_from(m, W, DL_ORBIT_MIN_SAMPLES, &g, oo, o, e);
	dl_orbit_free(&g);
	return code;
}

int main(int argc, char **argv)
{
	options o = {.from = DEFAULT_FROM, .to = DEFAULT_TO, .step = DEFAULT_STEP, .digits = 17};
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	dl_orbit prev[2] = {{0}}, prevt[2] = {{0}};  /* the last two orbits of each curve */
	dl_orbit_opts oo;
	int code, dc;
	long npts;
	double *W = NULL, *Treq = NULL, Tm, kv = 1, dmax = 0;

	dl_cli_init("sommerfeld");
	dl_runopt_default(&o.run);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if (o.run.drive_def->id != DL_DRIVE_TORQUE && o.run.drive_def->id != DL_DRIVE_DC) {
		dl_cli_usage("--drive %s: the orbits are those of a constant torque or a constant voltage (torque, dc)",
		             o.run.drive_def->name);
		return DL_EUSAGE;
	}
	if ((code = dl_runopt_setup(&o.run, &o.setup, &par, &m, &e)) != DL_OK)
		goto out;
	dl_orbit_opts_default(&oo);
	Tm = o.run.sim.Tm;
	if ((dc = o.run.drive_def->id == DL_DRIVE_DC)) {
		const dl_drive *d = &o.run.drive;
		oo.c_in = d->kt * d->kb / d->Ra + d->bm;
		kv = d->Ra / d->kt;        /* volts per newton metre of kt V / Ra */
		Tm = d->V / kv;            /* the capture at the given voltage */
	}
	npts = (long)floor((o.to - o.from) / o.step * (1 + GRID_SLACK)) + 1;
	W = malloc(npts * sizeof *W);
	Treq = malloc(npts * sizeof *Treq);
	if (!W || !Treq) {
		code = dl_err_set(&e, DL_ENOMEM, "out of memory");
		goto out;
	}
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	header(w, &o, &par, &m, Tm, dc);
	for (long i = 0; i < npts; i++) {
		dl_orbit orb;
		double complex mu[2 * DL_MAX_DOF];
		double smu, mmu;
		W[i] = o.from + i * o.step;
		dl_orbit orbt;
		if ((code = next_orbit(&m, W[i], &oo, prev, &orb, &e)) != DL_OK ||
		    (code = dl_orbit_multipliers(&orb, mu, &smu, &mmu, &e)) != DL_OK) {
			dl_err_prefix(&e, "Omega = %g rad/s", W[i]);
			goto out;
		}
		Treq[i] = orb.Tm;
		double row[8] = {W[i], orb.Tm, smu, mmu, mmu < 1 + DL_ORBIT_STABLE_TOL, orb.iterations, kv * orb.Tm, 0};
		dl_orbit_free(&prev[1]);
		prev[1] = prev[0];
		prev[0] = orb;
		if (dc) {  /* the torque drive's orbit, for the quasi-static estimate */
			if ((code = next_orbit(&m, W[i], NULL, prevt, &orbt, &e)) != DL_OK) {
				dl_err_prefix(&e, "Omega = %g rad/s (torque drive)", W[i]);
				goto out;
			}
			row[7] = kv * (orbt.Tm + oo.c_in * W[i]);
			dmax = fmax(dmax, fabs(row[7] - row[6]));
			dl_orbit_free(&prevt[1]);
			prevt[1] = prevt[0];
			prevt[0] = orbt;
		}
		dl_writer_row(w, row, dc ? 8 : 6);
	}
	capture(w, W, Treq, npts, Tm);
	if (dc) {
		long ip = 0;
		for (long i = 1; i < npts; i++)
			if (Treq[i] > Treq[ip])
				ip = i;
		dl_writer_meta_double(w, "peak_V_req", kv * Treq[ip]);
		dl_writer_meta_double(w, "max_abs_V_line_minus_V_req", dmax);
	}
out:
	for (int k = 0; k < 2; k++) {
		dl_orbit_free(&prev[k]);
		dl_orbit_free(&prevt[k]);
	}
	code = dl_cli_exit(w, code, &e);
	free(W);
	free(Treq);
	dl_params_free(&par);
	return code;
}
