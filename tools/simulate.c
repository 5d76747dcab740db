/* simulate: time response of the torque-driven misaligned Cardan driveline.
 *
 * Synopsis
 *   simulate [--model 2dof|3dof] [-p FILE]... [--set key=value]...
 *            [--torque NM | --accel A] [--no-compensation]
 *            [--drive torque|dc|pid|pid-dc] [--voltage V] [--ref-accel A] [--ref-max W]
 *            [--delta-init-deg D] [--twist-init-deg P] [--speed-init W]
 *            [--t-end S] [--rate HZ] [--rtol R] [--atol A]
 *            [--method cvode-adams|cvode-bdf|arkode-erk] [--max-steps N] [--max-order N]
 *            [--digits N] [--stats] [--progress] [-o FILE]
 *
 * The maths (docs/model.md): Lagrange's equations of the 3-DOF model
 * q = (phi, delta, twist) or the 2-DOF model q = (phi, twist), delta
 * prescribed, under a constant drive torque Tm = T0 - T_Lc (seed eq. 3.6;
 * T0 from --torque, or --accel a: T0 = a (J1 + J2 + J3)) or another drive
 * of lib/drive.h (a DC motor, a PID on the torque or on the voltage; their
 * columns Omega_ref err Va ia u Pel Pcu Pmech follow) against the load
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
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "cli.h"
#include "runopt.h"
#include "setup.h"
#include "sim.h"
#include "stream.h"

typedef struct {
	dl_setup setup;
	dl_runopt run;      /* drive, start, horizon, integrator (shared with critical-angle) */
	int stats, digits;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: simulate [options]\n"
	        "Time response of the driven misaligned Cardan driveline.\n\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --torque NM             constant drive torque T0 [N m] (default 31.168, the seed's)\n"
	        "  --accel A               T0 = A (J1+J2+J3): torque accelerating the rigid driveline at A rad/s^2\n"
	        "  --no-compensation       Tm = T0 (default Tm = T0 - T_Lc, seed eq. 3.6)\n"
	        "  --drive NAME            torque (default), dc, pid, pid-dc, smc, smc-dc (lib/drive.h, docs/drives.md,\n"
	        "                          docs/smc.md)\n"
	        "  --voltage V             dc: the constant supply voltage [V]\n"
	        "  --ref-accel A           controllers: reference ramp Omega_ref = W0 + A t [rad/s^2] (default 2)\n"
	        "  --ref-max W             controllers: hold the reference at W [rad/s] (default: no hold)\n"
	        "  --ref-start W0          controllers: Omega_ref(0) = W0, and the run starts at speed W0 (default 0)\n"
	        "  --design FILE           smc, smc-dc: the design of smc-design (docs/smc.md)\n"
	        "  --delta-init-deg D      delta(0) (3-DOF; default delta0)\n"
	        "  --twist-init-deg P      twist(0) (default twist0)\n"
	        "  --speed-init W          initial input speed [rad/s] (default 0)\n"
	        "  --t-end S               end time [s] (default 60)\n"
	        "  --rate HZ               samples per second (default 1000)\n"
	        "  --rtol R, --atol A      integrator tolerances (default 1e-9, 1e-13)\n"
	        "  --method M              cvode-adams (default), cvode-bdf, arkode-erk\n"
	        "  --max-steps N           steps allowed between two samples (default 100000)\n"
	        "  --max-order N           cap CVODE's order (Adams 1..12, BDF 1..5; default: no cap)\n"
	        "  --digits N              significant digits of the output (default 17)\n"
	        "  --stats                 integrator statistics on stderr\n"
	        "  --progress              progress on stderr (default when stderr is a terminal)\n"
	        "  -o, --output FILE       write to FILE (default stdout)\n"
	        "  -h, --help, --version\n"
	        "Parameters: see docs/model.md and datasets/params/*.par.\n");
}

enum { O_DIGITS = 256, O_STATS, O_PROGRESS };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	int r;
	if ((r = dl_setup_option(&o->setup, c, arg, e)) || (r = dl_runopt_option(&o->run, c, arg, e)))
		return r;
	switch (c) {
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_STATS: o->stats = 1; return 1;
	case O_PROGRESS: o->run.sim.progress = dl_cli_progress; return 1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END: return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	DL_SETUP_LONGOPTS, DL_RUNOPT_LONGOPTS, {"method", 1, 0, DL_OPT_METHOD}, {"digits", 1, 0, O_DIGITS},
	{"stats", 0, 0, O_STATS}, {"progress", 0, 0, O_PROGRESS}, {"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};
static const dl_cli_def cli = {"p:s:o:", longopts, usage, 0, 0, NULL, NULL};

typedef struct {
	dl_writer *w;
	const dl_model *m;
	int ncols;
	double row[DL_NCOLS_ALL];
} sink_ctx;

static int sink(const dl_sim_sample *smp, void *user)
{
	sink_ctx *s = user;
	dl_sim_row(s->m, smp, s->row);
	dl_writer_row(s->w, s->row, s->ncols);
	return 0;
}

int main(int argc, char **argv)
{
	options o = {.digits = 17};
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	dl_integ_stats st;
	sink_ctx sc;
	char cols[DL_SIM_COLSPEC_MAX];
	int code;

	dl_cli_init("simulate");
	dl_runopt_default(&o.run);
	if (isatty(2))
		o.run.sim.progress = dl_cli_progress;
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_runopt_setup(&o.run, &o.setup, &par, &m, &e)) != DL_OK)
		goto out;
	if (!(w = dl_writer_open_tool(o.out, o.digits, "simulate", DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_setup_write_header(w, &par, &m);
	dl_runopt_header(w, &o.run, &m);
	dl_sim_colspec(&o.run.sim, cols);
	dl_writer_columns(w, cols);
	sc.w = w;
	sc.m = &m;
	sc.ncols = dl_sim_ncols(&o.run.sim);
	code = dl_sim_run(&m, &o.run.sim, sink, &sc, NULL, &st, &e);
	if (o.stats)
		fprintf(stderr, "simulate: %s: %ld steps, %ld rhs evaluations, %ld error-test failures, last step %.3g s\n",
		        dl_integ_method_name(o.run.sim.integ.method), st.steps, st.rhs_evals, st.err_fails, st.h_last);
out:
	code = dl_cli_exit(w, code, &e);
	dl_params_free(&par);
	return code;
}
