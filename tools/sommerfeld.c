/* sommerfeld: the torque-speed characteristic of the driveline's steady
 * rotation, and the capture speed it predicts for a given drive torque.
 *
 * Synopsis
 *   sommerfeld [--model 2dof|3dof] [-p FILE]... [--set key=value]...
 *              [--from W0] [--to W1] [--step DW] [--torque NM]
 *              [--no-compensation] [--digits N] [-o FILE]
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
 * Output columns: Omega[rad/s] Tm_req[N*m] speed_mu[1] max_abs_mu[1]
 *   stable[1] iterations[1]
 * Header: peak_Tm_req, peak_Omega, and for --torque (default 31.168, with
 * the seed's compensation Tm = T0 - T_Lc as simulate): capture_Omega (first
 * crossing, linearly interpolated) or "passes".
 *
 * Example
 *   sommerfeld -p datasets/params/supercritical.par --set delta0_deg=15 \
 *       --from 50 --to 600 --step 5 > tq.txt
 */
#include <complex.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "num.h"
#include "orbit.h"
#include "setup.h"
#include "sim.h"
#include "stream.h"

static const char *prog = "sommerfeld";

typedef struct {
	dl_setup setup;
	double from, to, step, torque;
	int compensate, digits;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: %s [options]\n"
	        "Torque-speed characteristic of the steady rotation and the predicted capture speed.\n\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --from W0, --to W1      mean input speeds [rad/s] (default 20 .. 600)\n"
	        "  --step DW               speed step [rad/s] (default 5)\n"
	        "  --torque NM             available drive torque T0 (default 31.168, the seed's)\n"
	        "  --no-compensation       Tm = T0 (default T0 - T_Lc, as simulate)\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  -o, --output FILE       write FILE instead of stdout\n"
	        "  -h, --help, --version\n",
	        prog);
}

enum { O_FIRST = 256, O_FROM, O_TO, O_STEP, O_TORQUE, O_NOCOMP, O_DIGITS, O_VERSION };

static int parse(int argc, char **argv, options *o)
{
	static const struct option lo[] = {
		DL_SETUP_LONGOPTS, {"from", 1, 0, O_FROM},
		{"to", 1, 0, O_TO}, {"step", 1, 0, O_STEP}, {"torque", 1, 0, O_TORQUE},
		{"no-compensation", 0, 0, O_NOCOMP}, {"digits", 1, 0, O_DIGITS}, {"output", 1, 0, 'o'},
		{"help", 0, 0, 'h'}, {"version", 0, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, bad = 0;
	double *dst;
	const char *name;

	memset(o, 0, sizeof *o);
	o->from = 20;
	o->to = 600;
	o->step = 5;
	o->torque = 31.168;
	o->compensate = 1;
	o->digits = 17;
	while ((c = getopt_long(argc, argv, "p:s:o:h", lo, NULL)) != -1) {
		dst = NULL;
		if (dl_setup_option(&o->setup, c, optarg, prog, &bad))
			continue;
		switch (c) {
		case O_FROM: dst = &o->from, name = "from"; break;
		case O_TO: dst = &o->to, name = "to"; break;
		case O_STEP: dst = &o->step, name = "step"; break;
		case O_TORQUE: dst = &o->torque, name = "torque"; break;
		case O_NOCOMP: o->compensate = 0; break;
		case O_DIGITS: dl_cli_digits(prog, optarg, &o->digits, &bad); break;
		case 'o': o->out = optarg; break;
		case 'h': usage(stdout); exit(0);
		case O_VERSION: printf("%s %s\n", prog, DL_VERSION); exit(0);
		default: bad++; break;
		}
		if (dst && dl_parse_double(optarg, dst) != 0)
			fprintf(stderr, "%s: --%s '%s': not a finite number\n", prog, name, optarg), bad++;
	}
	if (optind < argc)
		fprintf(stderr, "%s: unexpected argument '%s'\n", prog, argv[optind]), bad++;
	if (!(o->from > 0) || !(o->to >= o->from))
		fprintf(stderr, "%s: want 0 < --from <= --to (got %g, %g)\n", prog, o->from, o->to), bad++;
	if (!(o->step > 0) || (o->to - o->from) / o->step > 1e6)
		fprintf(stderr, "%s: --step %g: must be positive, at most 1e6 points\n", prog, o->step), bad++;
	if (bad)
		fprintf(stderr, "%s: try '%s --help'\n", prog, prog);
	return bad ? DL_EUSAGE : DL_OK;
}

int main(int argc, char **argv)
{
	options o;
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	int code;
	long npts;
	double *W = NULL, *Treq = NULL, Tm;

	if ((code = parse(argc, argv, &o)) != DL_OK)
		return code;
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK) {
		dl_err_print(prog, &e);
		return code;
	}
	Tm = dl_sim_torque(&m, 1, o.torque, 0, o.compensate);
	npts = (long)floor((o.to - o.from) / o.step * (1 + 1e-12)) + 1;
	W = malloc(npts * sizeof *W);
	Treq = malloc(npts * sizeof *Treq);
	if (!W || !Treq) {
		code = dl_err_set(&e, DL_ENOMEM, "out of memory");
		goto out;
	}
	if (!(w = dl_writer_open_tool(o.out, o.digits, prog, DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_setup_write_header(w, &par, &m);
	dl_writer_meta_double(w, "torque", o.torque);
	dl_writer_meta_double(w, "Tm", Tm);
	dl_writer_comment(w, "Tm_req: constant drive torque sustaining the periodic orbit at mean input speed Omega");
	dl_writer_comment(w, "speed_mu: Floquet multiplier of the speed mode (< 1: stable under torque drive); "
	                     "max_abs_mu: largest of all but the phase multiplier 1");
	dl_writer_columns(w, "Omega[rad/s] Tm_req[N*m] speed_mu[1] max_abs_mu[1] stable[1] iterations[1]");
	dl_orbit prev = {0};
	for (long i = 0; i < npts; i++) {
		dl_orbit orb;
		double complex mu[6];
		double smu, mmu, row[6];
		W[i] = o.from + i * o.step;
		if ((code = dl_orbit_find_from(&m, W[i], 2, &prev, &orb, &e)) != DL_OK ||
		    (code = dl_orbit_multipliers(&orb, mu, &smu, &mmu, &e)) != DL_OK) {
			dl_err_prefix(&e, "Omega = %g rad/s", W[i]);
			dl_writer_comment(w, "FAILED: %s", e.msg);
			dl_orbit_free(&prev);
			goto out;
		}
		Treq[i] = orb.Tm;
		row[0] = W[i];
		row[1] = orb.Tm;
		row[2] = smu;
		row[3] = mmu;
		row[4] = mmu < 1 + 1e-9;
		row[5] = orb.iterations;
		dl_writer_row(w, row, 6);
		dl_orbit_free(&prev);
		prev = orb;
	}
	dl_orbit_free(&prev);
	{
		long ip = 0, ic = -1;
		for (long i = 1; i < npts; i++)
			if (Treq[i] > Treq[ip])
				ip = i;
		for (long i = 0; i < npts; i++)
			if (Treq[i] >= Tm) {
				ic = i;
				break;
			}
		dl_writer_meta_double(w, "peak_Tm_req", Treq[ip]);
		dl_writer_meta_double(w, "peak_Omega", W[ip]);
		if (ic < 0)
			dl_writer_meta(w, "capture_Omega", "none: Tm exceeds Tm_req everywhere on the grid (passes)");
		else if (ic == 0)
			dl_writer_meta(w, "capture_Omega", "below the grid (Tm_req(from) >= Tm)");
		else {
			/* linear interpolation between the grid points that bracket the crossing */
			double f = (Tm - Treq[ic - 1]) / (Treq[ic] - Treq[ic - 1]);
			dl_writer_meta_double(w, "capture_Omega", W[ic - 1] + f * (W[ic] - W[ic - 1]));
		}
	}
out:
	code = dl_writer_finish(w, code, &e);
	if (code != DL_OK)
		dl_err_print(prog, &e);
	free(W);
	free(Treq);
	dl_params_free(&par);
	return code;
}
