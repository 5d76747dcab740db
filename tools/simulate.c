/* simulate: time response of the torque-driven misaligned Cardan driveline.
 *
 * Synopsis
 *   simulate [--model 2dof|3dof] [-p FILE]... [--set key=value]...
 *            [--torque NM | --accel A] [--no-compensation]
 *            [--delta-init-deg D] [--twist-init-deg P] [--speed-init W]
 *            [--t-end S] [--rate HZ] [--rtol R] [--atol A]
 *            [--method cvode-adams|cvode-bdf|arkode-erk] [--max-steps N]
 *            [--digits N] [--stats] [--progress] [-o FILE]
 *
 * The maths (docs/model.md): Lagrange's equations of the 3-DOF model
 * q = (phi, delta, twist) or the 2-DOF model q = (phi, twist), delta
 * prescribed, under a constant drive torque Tm = T0 - T_Lc (seed eq. 3.6;
 * T0 from --torque, or --accel a: T0 = a (J1 + J2 + J3)) against the load
 * T_L = -Dg dthetaL + T_Lc.  delta0(t) = delta0 + delta0_rate t.
 *
 * Output columns (SI, radians), one row per sample at t = i / rate:
 *   t phi dphi delta ddelta twist dtwist thetaL dthetaL Tm TL
 *   deltah delta0 T V Pin Pload Pdiss
 * delta is the full misalignment, deltah = delta - delta0(t); T, V kinetic
 * and potential energy; Pin = Tm dphi, Pload = TL dthetaL, Pdiss = 2 D.
 *
 * Example
 *   simulate -p datasets/params/supercritical.par --set delta0_deg=15 \
 *            --torque 31.168 --t-end 60 | stft -c dthetaL > spec.txt
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "num.h"
#include "runopt.h"
#include "setup.h"
#include "sim.h"
#include "stream.h"

static const char *prog = "simulate";

typedef struct {
	dl_setup setup;
	dl_runopt run;      /* drive, start, horizon, integrator (shared with critical-angle) */
	int stats, digits;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: %s [options]\n"
	        "Time response of the torque-driven misaligned Cardan driveline.\n\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --torque NM             constant drive torque T0 [N m] (default 31.168, the seed's)\n"
	        "  --accel A               T0 = A (J1+J2+J3): torque accelerating the rigid driveline at A rad/s^2\n"
	        "  --no-compensation       Tm = T0 (default Tm = T0 - T_Lc, seed eq. 3.6)\n"
	        "  --delta-init-deg D      delta(0) (3-DOF; default delta0)\n"
	        "  --twist-init-deg P      twist(0) (default twist0)\n"
	        "  --speed-init W          initial input speed [rad/s] (default 0)\n"
	        "  --t-end S               end time [s] (default 60)\n"
	        "  --rate HZ               samples per second (default 1000)\n"
	        "  --rtol R, --atol A      integrator tolerances (default 1e-9, 1e-13)\n"
	        "  --method M              cvode-adams (default), cvode-bdf, arkode-erk\n"
	        "  --max-steps N           steps allowed between two samples (default 100000)\n"
	        "  --digits N              significant digits of the output (default 17)\n"
	        "  --stats                 integrator statistics on stderr\n"
	        "  --progress              progress on stderr (default when stderr is a terminal)\n"
	        "  -o, --output FILE       write to FILE (default stdout)\n"
	        "  -h, --help, --version\n"
	        "Parameters: see docs/model.md and datasets/params/*.par.\n",
	        prog);
}

enum { O_FIRST = 256, O_DINIT, O_DIGITS, O_STATS, O_PROGRESS, O_VERSION };

static int parse(int argc, char **argv, options *o)
{
	static const struct option lo[] = {
		DL_SETUP_LONGOPTS, DL_RUNOPT_LONGOPTS, {"method", 1, 0, DL_OPT_METHOD},
		{"delta-init-deg", 1, 0, O_DINIT}, {"digits", 1, 0, O_DIGITS}, {"stats", 0, 0, O_STATS},
		{"progress", 0, 0, O_PROGRESS}, {"output", 1, 0, 'o'}, {"help", 0, 0, 'h'},
		{"version", 0, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, bad = 0;
	double v;

	memset(o, 0, sizeof *o);
	o->digits = 17;
	dl_runopt_default(&o->run);
	o->run.sim.progress = isatty(2);
	o->run.sim.prog = prog;
	while ((c = getopt_long(argc, argv, "p:s:o:h", lo, NULL)) != -1) {
		if (dl_setup_option(&o->setup, c, optarg, prog, &bad) ||
		    dl_runopt_option(&o->run, c, optarg, prog, &bad))
			continue;
		switch (c) {
		case O_DINIT:
			if (dl_cli_double(prog, "delta-init-deg", optarg, &v, &bad) == 0) {
				if (!(fabs(v) < 90))
					fprintf(stderr, "%s: --delta-init-deg %s: must be within (-90, 90)\n", prog, optarg), bad++;
				o->run.sim.delta_init = v * M_PI / 180;
			}
			break;
		case O_DIGITS: dl_cli_digits(prog, optarg, &o->digits, &bad); break;
		case O_STATS: o->stats = 1; break;
		case O_PROGRESS: o->run.sim.progress = 1; break;
		case 'o': o->out = optarg; break;
		case 'h': usage(stdout); exit(0);
		case O_VERSION: printf("%s %s\n", prog, DL_VERSION); exit(0);
		default: bad++; break;
		}
	}
	if (optind < argc)
		fprintf(stderr, "%s: unexpected argument '%s'\n", prog, argv[optind]), bad++;
	dl_runopt_finish(&o->run, prog, &bad);
	if (o->run.sim.t_end * o->run.sim.rate > 1e9)
		fprintf(stderr, "%s: --t-end times --rate is over 1e9 samples\n", prog), bad++;
	if (bad)
		fprintf(stderr, "%s: try '%s --help'\n", prog, prog);
	return bad ? DL_EUSAGE : DL_OK;
}

typedef struct {
	dl_writer *w;
	const dl_model *m;
	const dl_sim_opts *o;
	double row[32];
} sink_ctx;

static int sink(double t, const double *y, const dl_model_aux *aux, void *user)
{
	sink_ctx *s = user;
	dl_sim_row(s->m, s->o, t, y, aux, s->row);
	dl_writer_row(s->w, s->row, dl_sim_ncols());
	return 0;
}

int main(int argc, char **argv)
{
	options o;
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	dl_integ_stats st;
	sink_ctx sc;
	int code;

	if ((code = parse(argc, argv, &o)) != DL_OK)
		return code;
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK) {
		dl_err_print(prog, &e);
		return code;
	}
	o.run.sim.Tm = dl_runopt_torque(&o.run, &m);
	if (!(w = dl_writer_open_tool(o.out, o.digits, prog, DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_setup_write_header(w, &par, &m);
	dl_runopt_header(w, &o.run, &m);
	dl_writer_meta_double(w, "t_end", o.run.sim.t_end);
	dl_writer_meta_double(w, "rate", o.run.sim.rate);
	dl_writer_meta_double(w, "delta_init", isnan(o.run.sim.delta_init) ? m.p.delta0 : o.run.sim.delta_init);
	dl_writer_meta_double(w, "speed_init", o.run.sim.speed_init);
	dl_writer_columns(w, dl_sim_columns);
	sc.w = w;
	sc.m = &m;
	sc.o = &o.run.sim;
	code = dl_sim_run(&m, &o.run.sim, sink, &sc, NULL, &st, &e);
	if (code != DL_OK)
		/* a stream cut short says so in-band, for readers of stdout */
		dl_writer_comment(w, "FAILED: %s", e.msg);
	if (o.stats)
		fprintf(stderr, "%s: %s: %ld steps, %ld rhs evaluations, %ld error-test failures, last step %.3g s\n",
		        prog, dl_integ_method_name(o.run.sim.integ.method), st.steps, st.rhs_evals, st.err_fails, st.h_last);
out:
	code = dl_writer_finish(w, code, &e);
	if (code != DL_OK)
		dl_err_print(prog, &e);
	dl_params_free(&par);
	return code;
}
