/* critical-angle: the critical static misalignment delta0 below which a
 * torque-driven spin-up passes the first torsional resonance (seed section
 * 3.2.2, Table 3.2), by the seed's slope method, by bisection on simulated
 * spin-ups, or by bisection on the torque-speed characteristic (orbit);
 * or (--for voltage, torque) the smallest constant supply voltage of the DC
 * motor or drive torque for which the spin-up at the case's delta0 passes.
 *
 * Synopsis
 *   critical-angle --method slope|bisect|orbit [--for delta0|voltage|torque]
 *                  [--model 2dof|3dof] [-p FILE]...
 *                  [--set key=value]... [--dg-multiples 1,2,3] [--case NAME]
 *                  [--torque NM | --accel A] [--no-compensation]
 *                  [--drive torque|dc --voltage V]
 *                  [--delta-init-deg D] [--twist-init-deg P] [--speed-init W]
 *                  [--t-end S] [--rate HZ] [--rtol R] [--atol A]
 *                  [--integrator M] [--max-steps N] [--max-order N]
 *                  [--omega-r W] [--margin F] [--window S]
 *                  [--steady-window S --steady-accel A]
 *                  [--lo-deg D] [--hi-deg D] [--tol-deg D]
 *                  [--lo X] [--hi X] [--tol X] (--for voltage, torque)
 *                  [--bracket-from-orbit | --guess-deg D | --guess X]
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
 * --for voltage (drive dc) and torque: bisect as above with the bracket
 * reversed (lo captured, hi passes; --lo, --hi, --tol in V or N m); orbit:
 * the peak of Tm_req itself, as a voltage R_a/k_t x peak under the motor
 * (and the quasi-static V_line beside it), or as T0 = peak + T_Lc.
 *
 * Output: a table, one row per case (parameter set x Dg multiple).  Text
 * columns are `case` and `method`; the others are numbers:
 *   case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg
 *   t_horizon[s] omega_r[rad/s] runs
 * bracket_deg is the width hi_deg - lo_deg; lo_deg passes and hi_deg is
 * captured within t_horizon (bisect), or the knee's delta0 range (slope).
 * --for voltage: case Dg_multiple V_crit[V] method bracket[V] lo[V] hi[V]
 *   t_horizon[s] omega_r[rad/s] runs V_line[V] dV[V]
 * --for torque: case Dg_multiple T_crit[N*m] method bracket[N*m] lo[N*m]
 *   hi[N*m] t_horizon[s] omega_r[rad/s] runs
 * (lo is captured, hi passes; orbit rows: lo = hi = the peak's value).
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
	const dl_crit_quantity *q;    /* --for (default delta0) */
	dl_crit_opts crit;            /* run options (shared with simulate), rule, bracket, slope */
	double br[4];                 /* --lo, --hi, --tol, --guess (or their -deg forms) */
	const char *br_opt[4];        /* the option that gave each (NULL: none) */
	double dg[MAX_DG];
	int ndg;
	const char *casename;
	int digits, progress, timings, margin_given;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: critical-angle --method slope|bisect|orbit [options]\n"
	        "Critical static misalignment below which the spin-up passes the torsional resonance.\n\n"
	        "  --method M              slope (the seed's), bisect (simulated spin-ups), orbit (periodic orbits)\n"
	        "  --for Q                 delta0 (default), voltage (drive dc: the smallest passing supply voltage)\n"
	        "                          or torque (the smallest passing drive torque T0)\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --dg-multiples LIST     Dg multiples, one row each (default 1; e.g. 1,2,3)\n"
	        "  --case NAME             case name of the rows (default: last -p file's base name)\n"
	        "drive and integration (as simulate):\n"
	        "  --torque NM             constant drive torque T0 [N m] (default 31.168, the seed's)\n"
	        "  --accel A               T0 = A (J1+J2+J3)\n"
	        "  --no-compensation       Tm = T0 (default Tm = T0 - T_Lc, seed eq. 3.6)\n"
	        "  --drive torque|dc       the drive (default torque; --for voltage: dc)\n"
	        "  --voltage V             dc: the supply voltage (not with --for voltage)\n"
	        "  --delta-init-deg D      delta(0) (3-DOF; default each run's delta0)\n"
	        "  --twist-init-deg P      twist(0) (default twist0)\n"
	        "  --speed-init W          initial input speed [rad/s] (default 0)\n"
	        "  --t-end S               horizon [s] (bisect: default 150; slope: the time delta0 takes\n"
	        "                          to drift from delta0_deg to --lo-deg)\n"
	        "  --rate HZ               classification samples per second (default 10)\n"
	        "  --rtol R, --atol A      integrator tolerances (default 1e-9, 1e-13)\n"
	        "  --integrator M          cvode-adams (default), cvode-bdf, arkode-erk\n"
	        "  --max-steps N           steps allowed between two samples (default 100000)\n"
	        "  --max-order N           cap CVODE's order (Adams 1..12, BDF 1..5; default: no cap)\n"
	        "classification rule:\n"
	        "  --omega-r W             resonance speed [rad/s] (default: omega_t/2 of the time-averaged model)\n"
	        "  --margin F              passage when the mean speed exceeds (1+F) Omega_r (default 0.05;\n"
	        "                          --for voltage, torque: 0.15)\n"
	        "  --window S              running-mean window [s], at most the horizon (default 1)\n"
	        "  --steady-window S       also call capture when steady below Omega_r for S s (default 0: off)\n"
	        "  --steady-accel A        steady: |mean acceleration| over S below A [rad/s^2]\n"
	        "bisect, orbit:\n"
	        "  --lo-deg D, --hi-deg D  bracket (default 2, 15)\n"
	        "  --tol-deg D             final bracket width (default 0.05)\n"
	        "  --bracket-from-orbit    start from two leaves around the orbit criterion's root, widened until\n"
	        "                          they straddle: the same answer in fewer runs\n"
	        "  --guess-deg D           the same around D (e.g. an orbit row's delta0_crit_deg)\n"
	        "  --lo X, --hi X, --tol X --for voltage, torque: bracket [V or N m] (lo captured, hi passes;\n"
	        "                          default 0, 500, 0.5 V or 0, 10000, 1 N m)\n"
	        "  --guess X               --for voltage, torque: start around X (--bracket-from-orbit: the orbit's)\n"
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

enum { O_METHOD = 256, O_DG, O_CASE, O_OMEGAR, O_MARGIN, O_WINDOW, O_SWIN, O_SACC, O_LO, O_HI, O_TOL, O_GUESS_DEG,
       O_LOX, O_HIX, O_TOLX, O_GUESSX, O_GUESS, O_FOR, O_DRIFT, O_BLOCK, O_AFTER, O_DIGITS, O_PROGRESS, O_TIMINGS };
static const char *const br_name[8] = {"lo-deg", "hi-deg", "tol-deg", "guess-deg", "lo", "hi", "tol", "guess"};

/* --lo-deg .. --guess (i = 0..7): the value and the option's name; the
 * tolerance must be positive. */
static int bracket_opt(options *o, int i, const char *arg, dl_err *e)
{
	if (dl_cli_double(br_name[i], arg, &o->br[i % 4], e) != 0)
		return -1;
	if (i % 4 == 2 && !(o->br[2] > 0))
		return dl_err_set(e, DL_EUSAGE, "--%s %s: must be positive", br_name[i], arg), -1;
	o->br_opt[i % 4] = br_name[i];
	return 1;
}

/* The quantity and its bracket: the -deg options go with delta0, the
 * others with voltage and torque. */
static int bracket_end(options *o, dl_err *e)
{
	dl_crit_opts *k = &o->crit;
	const int deg = o->q->id == DL_CRIT_FOR_DELTA0;
	double *dst[4] = {&k->lo, &k->hi, &k->tol, &k->guess_deg};
	double margin = k->rule.margin;
	dl_crit_opts_for(k, o->q);
	if (o->margin_given)
		k->rule.margin = margin;
	for (int i = 0; i < 4; i++) {
		if (!o->br_opt[i])
			continue;
		if (deg != (strstr(o->br_opt[i], "-deg") != NULL))
			return dl_err_set(e, DL_EUSAGE, "--%s goes with --for %s, not --for %s (use --%s)", o->br_opt[i],
			                  deg ? "voltage or torque" : "delta0", o->q->name, br_name[deg ? i : i + 4]);
		*dst[i] = o->br[i];
	}
	return DL_OK;
}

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
		if (!o->method)
			return dl_err_set(e, DL_EUSAGE, "--method slope|bisect|orbit is required"), -1;
		if (bracket_end(o, e) != DL_OK)
			return -1;
		return dl_crit_opts_end(o->method, k, e) == DL_OK ? 1 : -1;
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
	case O_MARGIN: o->margin_given = 1; CHECKED(dl_cli_positive("margin", arg, &k->rule.margin, 0, e));
	case O_WINDOW: CHECKED(dl_cli_positive("window", arg, &k->rule.window, 1, e));
	case O_SWIN: CHECKED(dl_cli_positive("steady-window", arg, &k->rule.steady, 0, e));
	case O_SACC: CHECKED(dl_cli_positive("steady-accel", arg, &k->rule.steady_accel, 1, e));
	case O_LO: case O_HI: case O_TOL: case O_GUESS_DEG: case O_LOX: case O_HIX: case O_TOLX: case O_GUESSX:
		return bracket_opt(o, c - O_LO, arg, e);
	case O_GUESS: k->guess = 1; return 1;
	case O_FOR: {
		const dl_crit_quantity *q = dl_crit_quantity_find(arg);
		if (!q)
			return dl_err_set(e, DL_EUSAGE, "--for %s: use %s", arg, dl_crit_quantity_names()), -1;
		o->q = q;
		return 1;
	}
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
	{"lo-deg", 1, 0, O_LO}, {"hi-deg", 1, 0, O_HI}, {"tol-deg", 1, 0, O_TOL}, {"lo", 1, 0, O_LOX},
	{"hi", 1, 0, O_HIX}, {"tol", 1, 0, O_TOLX}, {"guess", 1, 0, O_GUESSX}, {"for", 1, 0, O_FOR},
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
	options o = {.digits = 17, .dg = {1}, .ndg = 1, .q = &dl_crit_quantities[DL_CRIT_FOR_DELTA0]};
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
	o.setup.drive = dl_crit_drive(&o.crit);  /* its keys join the model's */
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
	dl_writer_columns(w, o.crit.q->columns);
	for (int i = 0; i < o.ndg && code == DL_OK; i++) {
		dl_crit_result r;
		double c0 = (double)clock() / CLOCKS_PER_SEC, w0 = wall_now();
		cc.dg_multiple = o.dg[i];
		if ((code = dl_crit_find(o.method, &cc, &o.crit, &r, &e)) != DL_OK)
			break;
		dl_crit_write_row(w, o.digits, &o.crit, o.method, &cc, &r);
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
