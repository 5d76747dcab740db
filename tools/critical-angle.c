/* critical-angle: the critical static misalignment delta0 below which a
 * torque-driven spin-up passes the first torsional resonance (seed section
 * 3.2.2, Table 3.2), by the seed's slope method, by bisection on simulated
 * spin-ups, or by bisection on the torque-speed characteristic (orbit).
 *
 * Synopsis
 *   critical-angle --method slope|bisect|orbit [--model 2dof|3dof] [-p FILE]...
 *                  [--set key=value]... [--dg-multiples 1,2,3] [--case NAME]
 *                  [--torque NM | --accel A] [--no-compensation]
 *                  [--delta-init-deg D] [--twist-init-deg P] [--speed-init W]
 *                  [--t-end S] [--rate HZ] [--rtol R] [--atol A]
 *                  [--integrator M] [--max-steps N]
 *                  [--omega-r W] [--margin F] [--window S]
 *                  [--steady-window S --steady-accel A]
 *                  [--lo-deg D] [--hi-deg D] [--tol-deg D]
 *                  [--bracket-from-orbit | --guess-deg D]
 *                  [--drift R] [--block S] [--after S]
 *                  [--digits N] [--progress] [--timings] [-o FILE]
 *
 * The maths is lib/critical.h's (docs/critical-angle.md): the resonance
 * speed Omega_r = omega_t / 2 of the time-averaged linearised model, the
 * passage/capture rule on the running mean output speed within the horizon
 * --t-end, and the methods of its table dl_crit_methods:
 *   bisect: bisection on delta0 over simulated spin-ups to --tol-deg, from
 *           [--lo-deg, --hi-deg], or from two leaves around the orbit
 *           criterion's root (--bracket-from-orbit) or around --guess-deg;
 *   slope:  the seed's eqs. 3.7-3.10 on block means of one run with delta0
 *           drifting down (--drift, --block, --after);
 *   orbit:  bisection on Tm > peak of Tm_req(Omega) (periodic orbits).
 *
 * Output: a table, one row per case (parameter set x Dg multiple).  Text
 * columns are `case` and `method`; the others are numbers:
 *   case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg
 *   t_horizon[s] omega_r[rad/s] runs
 * bracket_deg is the width hi_deg - lo_deg; lo_deg passes and hi_deg is
 * captured within t_horizon (bisect), or the knee's delta0 range (slope).
 * Run times go to stderr (--timings, --progress), never into the table.
 *
 * Example
 *   critical-angle --method bisect -p datasets/params/supercritical.par \
 *                  --dg-multiples 1,2,3 --t-end 150
 */
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "critical.h"
#include "num.h"
#include "setup.h"

#define MAX_DG 32  /* rows of one call; more is surely a typo */

typedef struct {
	dl_setup setup;
	const dl_crit_method *method;
	dl_crit_opts crit;            /* run options (shared with simulate), rule, bracket, slope */
	double dg[MAX_DG];
	int ndg;
	const char *casename;
	int digits, progress, timings;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: critical-angle --method slope|bisect|orbit [options]\n"
	        "Critical static misalignment below which the spin-up passes the torsional resonance.\n\n"
	        "  --method M              slope (the seed's), bisect (simulated spin-ups), orbit (periodic orbits)\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --dg-multiples LIST     Dg multiples, one row each (default 1; e.g. 1,2,3)\n"
	        "  --case NAME             case name of the rows (default: last -p file's base name)\n"
	        "drive and integration (as simulate):\n"
	        "  --torque NM             constant drive torque T0 [N m] (default 31.168, the seed's)\n"
	        "  --accel A               T0 = A (J1+J2+J3)\n"
	        "  --no-compensation       Tm = T0 (default Tm = T0 - T_Lc, seed eq. 3.6)\n"
	        "  --delta-init-deg D      delta(0) (3-DOF; default each run's delta0)\n"
	        "  --twist-init-deg P      twist(0) (default twist0)\n"
	        "  --speed-init W          initial input speed [rad/s] (default 0)\n"
	        "  --t-end S               horizon [s] (bisect: default 150; slope: the time delta0 takes\n"
	        "                          to drift from delta0_deg to --lo-deg)\n"
	        "  --rate HZ               classification samples per second (default 10)\n"
	        "  --rtol R, --atol A      integrator tolerances (default 1e-9, 1e-13)\n"
	        "  --integrator M          cvode-adams (default), cvode-bdf, arkode-erk\n"
	        "  --max-steps N           steps allowed between two samples (default 100000)\n"
	        "classification rule:\n"
	        "  --omega-r W             resonance speed [rad/s] (default: omega_t/2 of the time-averaged model)\n"
	        "  --margin F              passage when the mean speed exceeds (1+F) Omega_r (default 0.05)\n"
	        "  --window S              running-mean window [s], at most the horizon (default 1)\n"
	        "  --steady-window S       also call capture when steady below Omega_r for S s (default 0: off)\n"
	        "  --steady-accel A        steady: |mean acceleration| over S below A [rad/s^2]\n"
	        "bisect, orbit:\n"
	        "  --lo-deg D, --hi-deg D  bracket (default 2, 15)\n"
	        "  --tol-deg D             final bracket width (default 0.05)\n"
	        "  --bracket-from-orbit    start from two leaves around the orbit criterion's root, widened until\n"
	        "                          they straddle: the same answer in fewer runs\n"
	        "  --guess-deg D           the same around D (e.g. an orbit row's delta0_crit_deg)\n"
	        "slope:\n"
	        "  --drift R               d delta0/dt [deg/s] (default delta0_rate_deg if set, else -0.05)\n"
	        "  --block S               block width of the speed means [s] (default 1)\n"
	        "  --after S               search the knee up to S s after the passage (default 20)\n"
	        "output:\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  --progress              one line per run on stderr, and the row times (default on a terminal)\n"
	        "  --timings               CPU and wall time of each row on stderr\n"
	        "  -o, --output FILE       write to FILE (default stdout)\n"
	        "  -h, --help, --version\n");
}

enum { O_METHOD = 256, O_DG, O_CASE, O_OMEGAR, O_MARGIN, O_WINDOW, O_SWIN, O_SACC, O_LO, O_HI, O_TOL, O_GUESS,
       O_GUESS_DEG, O_DRIFT, O_BLOCK, O_AFTER, O_DIGITS, O_PROGRESS, O_TIMINGS };

/* --dg-multiples LIST */
static int dg_list(options *o, const char *arg, dl_err *e)
{
	o->ndg = dl_parse_list(arg, o->dg, MAX_DG);
	if (o->ndg < 1)
		return dl_err_set(e, DL_EUSAGE, "--dg-multiples '%s': want a comma-separated list of up to %d numbers", arg,
		                  MAX_DG), -1;
	for (int i = 0; i < o->ndg; i++)
		if (!(o->dg[i] > 0))
			return dl_err_set(e, DL_EUSAGE, "--dg-multiples: %g is not positive", o->dg[i]), -1;
	return 1;
}

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	dl_crit_opts *k = &o->crit;
	int r;
	if (c == DL_OPT_END) {
		if (dl_runopt_option(&k->run, c, arg, e) < 0)
			return -1;
		if (!o->method)
			return dl_err_set(e, DL_EUSAGE, "--method slope|bisect|orbit is required"), -1;
		return dl_crit_opts_check(o->method, k, e) == DL_OK ? 1 : -1;
	}
	if ((r = dl_setup_option(&o->setup, c, arg, e)) || (r = dl_runopt_option(&k->run, c, arg, e)))
		return r;
#define CHECKED(call) return (call) == 0 ? 1 : -1
	switch (c) {
	case O_METHOD:
		if (!(o->method = dl_crit_method_find(arg)))
			return dl_err_set(e, DL_EUSAGE, "--method %s: use %s", arg, dl_crit_method_names()), -1;
		return 1;
	case O_DG: return dg_list(o, arg, e);
	case O_CASE:
		if (!*arg || strpbrk(arg, " \t\n#"))
			return dl_err_set(e, DL_EUSAGE, "--case '%s': want one word", arg), -1;
		o->casename = arg;
		return 1;
	case O_OMEGAR: CHECKED(dl_cli_positive("omega-r", arg, &k->omega_r, 1, e));
	case O_MARGIN: CHECKED(dl_cli_positive("margin", arg, &k->rule.margin, 0, e));
	case O_WINDOW: CHECKED(dl_cli_positive("window", arg, &k->rule.window, 1, e));
	case O_SWIN: CHECKED(dl_cli_positive("steady-window", arg, &k->rule.steady, 0, e));
	case O_SACC: CHECKED(dl_cli_positive("steady-accel", arg, &k->rule.steady_accel, 1, e));
	case O_LO: CHECKED(dl_cli_double("lo-deg", arg, &k->lo, e));
	case O_HI: CHECKED(dl_cli_double("hi-deg", arg, &k->hi, e));
	case O_TOL: CHECKED(dl_cli_positive("tol-deg", arg, &k->tol, 1, e));
	case O_GUESS: k->guess = 1; return 1;
	case O_GUESS_DEG: CHECKED(dl_cli_double("guess-deg", arg, &k->guess_deg, e));
	case O_DRIFT:
		if (dl_cli_double("drift", arg, &k->drift, e) != 0)
			return -1;
		if (!(k->drift < 0))
			return dl_err_set(e, DL_EUSAGE, "--drift %s: must be negative (delta0 decreasing)", arg), -1;
		return 1;
	case O_BLOCK: CHECKED(dl_cli_positive("block", arg, &k->block, 1, e));
	case O_AFTER: CHECKED(dl_cli_positive("after", arg, &k->after, 1, e));
	case O_DIGITS: CHECKED(dl_cli_digits(arg, &o->digits, e));
	case O_PROGRESS: o->progress = 1; return 1;
	case O_TIMINGS: o->timings = 1; return 1;
	case 'o': o->out = arg; return 1;
	}
#undef CHECKED
	return 0;
}

static const struct option longopts[] = {
	DL_SETUP_LONGOPTS, DL_RUNOPT_LONGOPTS, {"integrator", 1, 0, DL_OPT_INTEGRATOR}, {"method", 1, 0, O_METHOD},
	{"dg-multiples", 1, 0, O_DG}, {"case", 1, 0, O_CASE}, {"omega-r", 1, 0, O_OMEGAR}, {"margin", 1, 0, O_MARGIN},
	{"window", 1, 0, O_WINDOW}, {"steady-window", 1, 0, O_SWIN}, {"steady-accel", 1, 0, O_SACC},
	{"lo-deg", 1, 0, O_LO}, {"hi-deg", 1, 0, O_HI}, {"tol-deg", 1, 0, O_TOL},
	{"bracket-from-orbit", 0, 0, O_GUESS}, {"guess-deg", 1, 0, O_GUESS_DEG}, {"drift", 1, 0, O_DRIFT},
	{"block", 1, 0, O_BLOCK}, {"after", 1, 0, O_AFTER}, {"digits", 1, 0, O_DIGITS},
	{"progress", 0, 0, O_PROGRESS}, {"timings", 0, 0, O_TIMINGS}, {"output", 1, 0, 'o'}, DL_CLI_LONGOPTS,
	{0, 0, 0, 0}};
static const dl_cli_def cli = {"p:s:o:", longopts, usage, 0, 0, NULL, NULL};

static void report(const char *line, void *user)
{
	(void)user;
	fprintf(stderr, "%s: %s\n", dl_prog(), line);
}

static double wall_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
	options o = {.digits = 17, .dg = {1}, .ndg = 1};
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	dl_crit_case cc;
	char cname[128];
	int code;

	dl_cli_init("critical-angle");
	dl_crit_opts_default(&o.crit);
	o.progress = isatty(2);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if (o.progress) {
		o.crit.report = report;
		o.crit.run.sim.progress = dl_cli_progress;
	}
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK)
		return dl_cli_exit(NULL, code, &e);
	dl_crit_case_name(cname, sizeof cname, o.casename,
	                  o.setup.npfile ? o.setup.pfile[o.setup.npfile - 1] : NULL);
	dl_crit_case_init(&cc, &par, &m, cname);
	if ((code = dl_crit_prepare(o.method, &o.crit, &cc, &e)) != DL_OK)
		goto out;
	if (!(w = dl_writer_open_tool(o.out, o.digits, "critical-angle", DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_writer_meta(w, "case", "%s", cname);
	dl_setup_write_header(w, &par, &m);
	dl_writer_comment(w, "Dg_multiple scales Dg above; each row is one case");
	dl_runopt_header(w, &o.crit.run, &m);
	dl_crit_header(w, o.method, &o.crit, &cc);
	dl_writer_columns(w, DL_CRIT_COLUMNS);
	for (int i = 0; i < o.ndg && code == DL_OK; i++) {
		dl_crit_result r;
		double c0 = (double)clock() / CLOCKS_PER_SEC, w0 = wall_now();
		cc.dg_multiple = o.dg[i];
		if ((code = dl_crit_find(o.method, &cc, &o.crit, &r, &e)) != DL_OK)
			break;
		dl_crit_write_row(w, o.digits, o.method, &cc, &r);
		if (o.timings || o.progress)  /* times stay out of the table: it is the same every run */
			fprintf(stderr, "%s: %s Dg x %g: %s: %d runs, %d orbit peak searches for the start, %.3g s CPU, "
			        "%.3g s wall\n", dl_prog(), cname, cc.dg_multiple, o.method->name, r.runs, r.guess_evals,
			        (double)clock() / CLOCKS_PER_SEC - c0, wall_now() - w0);
	}
out:
	code = dl_cli_exit(w, code, &e);
	dl_params_free(&par);
	return code;
}
