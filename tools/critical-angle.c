/* critical-angle: the critical static misalignment delta0 below which a
 * torque-driven spin-up passes the first torsional resonance (seed section
 * 3.2.2, Table 3.2), by the seed's slope method, by bisection on simulated
 * spin-ups, or by bisection on the torque-speed characteristic (orbit).
 *
 * Synopsis
 *   critical-angle --method slope|bisect|orbit [--model 2dof|3dof] [-p FILE]...
 *                  [--set key=value]... [--dg-multiples 1,2,3] [--case NAME]
 *                  [--torque NM | --accel A] [--no-compensation]
 *                  [--twist-init-deg P] [--speed-init W]
 *                  [--t-end S] [--rate HZ] [--rtol R] [--atol A]
 *                  [--integrator M] [--max-steps N]
 *                  [--omega-r W] [--margin F] [--window S]
 *                  [--steady-window S --steady-accel A]
 *                  [--lo-deg D] [--hi-deg D] [--tol-deg D]
 *                  [--drift R] [--block S] [--after S] [--digits N] [--progress] [-o FILE]
 *
 * The maths (lib/critical.h, docs/critical-angle.md).  The spin-up meets the
 * torsional mode at Omega_r = omega_t / 2, omega_t from the time-averaged
 * linearised model at the run's delta0 (or --omega-r).  A run is a passage
 * when the running mean output speed over --window seconds (the angle
 * increment, exact) exceeds (1 + margin) Omega_r, a capture when it does not
 * by the horizon --t-end (or, with --steady-window, when it is steady below
 * Omega_r first).
 *   bisect: passage at --lo-deg and capture at --hi-deg are checked, then
 *           the bracket is halved to --tol-deg; delta0_crit is its middle.
 *   slope:  delta0(t) = delta0 + drift t from the parameter delta0_deg; the
 *           block means of the output speed (--block seconds) go through
 *           seed eqs. 3.7-3.10, the knee t_k is where s_a peaks (refined
 *           between blocks; searched up to --after s past the passage),
 *           delta0_crit = delta0(t_k), the bracket delta0(t_k -+ block/2).
 *   orbit:  quasi-static: delta0 passes when the drive torque exceeds the
 *           peak of Tm_req(Omega), the torque sustaining the periodic orbit
 *           at mean speed Omega (lib/orbit.h), over [0.5, 1.15] Omega_r;
 *           bisection as for bisect, no time horizon (t_horizon = 0).
 *
 * Output: a table, one row per case (parameter set x Dg multiple).  Text
 * columns are `case` and `method`; the others are numbers:
 *   case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg
 *   t_horizon[s] omega_r[rad/s] runs cpu[s]
 * bracket_deg is the width hi_deg - lo_deg; lo_deg passes and hi_deg is
 * captured within t_horizon (bisect), or the knee's delta0 range (slope).
 *
 * Example
 *   critical-angle --method bisect -p datasets/params/supercritical.par \
 *                  --dg-multiples 1,2,3 --t-end 150
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "critical.h"
#include "cli.h"
#include "num.h"
#include "runopt.h"
#include "orbit.h"
#include "setup.h"
#include "sim.h"
#include "stream.h"

static const char *prog = "critical-angle";

#define MAX_DG 32

typedef struct {
	dl_setup setup;
	int method;                   /* 0 none, 1 slope, 2 bisect */
	double dg[MAX_DG];
	int ndg;
	const char *casename;
	int digits, progress;
	dl_runopt run;                /* drive, start, horizon, integrator (shared with simulate) */
	double omega_r;               /* 0: computed */
	dl_crit_rule rule;            /* Omega_r filled per run */
	double lo, hi, tol;           /* bisect [deg] */
	double drift, block, after;   /* slope [deg/s], [s], [s] */
	int have_drift;
	const char *out;
} options;

enum { M_SLOPE = 1, M_BISECT = 2, M_ORBIT = 3 };
static const char *method_name[] = {"", "slope", "bisect", "orbit"};

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: %s --method slope|bisect [options]\n"
	        "Critical static misalignment below which the spin-up passes the torsional resonance.\n\n"
	        "  --method slope|bisect   seed's acceleration-slope method, or bisection on delta0\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --dg-multiples LIST     Dg multiples, one row each (default 1; e.g. 1,2,3)\n"
	        "  --case NAME             case name of the rows (default: last -p file's base name)\n"
	        "drive and integration (as simulate):\n"
	        "  --torque NM             constant drive torque T0 [N m] (default 31.168, the seed's)\n"
	        "  --accel A               T0 = A (J1+J2+J3)\n"
	        "  --no-compensation       Tm = T0 (default Tm = T0 - T_Lc, seed eq. 3.6)\n"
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
	        "  --window S              running-mean window [s] (default 1)\n"
	        "  --steady-window S       also call capture when steady below Omega_r for S s (default 0: off)\n"
	        "  --steady-accel A        steady: |mean acceleration| over S below A [rad/s^2]\n"
	        "bisect:\n"
	        "  --lo-deg D, --hi-deg D  initial bracket (default 2, 15)\n"
	        "  --tol-deg D             final bracket width (default 0.05)\n"
	        "slope:\n"
	        "  --drift R               d delta0/dt [deg/s] (default delta0_rate_deg if set, else -0.05)\n"
	        "  --block S               block width of the speed means [s] (default 1)\n"
	        "  --after S               search the knee up to S s after the passage (default 20)\n"
	        "output:\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  --progress              one line per run on stderr (default when stderr is a terminal)\n"
	        "  -o, --output FILE       write to FILE (default stdout)\n"
	        "  -h, --help, --version\n",
	        prog);
}

enum { O_FIRST = 256, O_METHOD, O_DG, O_CASE, O_OMEGAR, O_MARGIN, O_WINDOW, O_SWIN, O_SACC, O_LO, O_HI, O_TOL,
       O_DRIFT, O_BLOCK, O_AFTER, O_DIGITS, O_PROGRESS, O_VERSION };

static int num_opt(const char *name, const char *arg, double *v, int *bad)
{
	return dl_cli_double(prog, name, arg, v, bad);
}

static int parse(int argc, char **argv, options *o)
{
	static const struct option lo[] = {
		DL_SETUP_LONGOPTS, DL_RUNOPT_LONGOPTS, {"integrator", 1, 0, DL_OPT_INTEGRATOR},
		{"method", 1, 0, O_METHOD}, {"dg-multiples", 1, 0, O_DG}, {"case", 1, 0, O_CASE},
		{"omega-r", 1, 0, O_OMEGAR}, {"margin", 1, 0, O_MARGIN},
		{"window", 1, 0, O_WINDOW}, {"steady-window", 1, 0, O_SWIN}, {"steady-accel", 1, 0, O_SACC},
		{"lo-deg", 1, 0, O_LO}, {"hi-deg", 1, 0, O_HI}, {"tol-deg", 1, 0, O_TOL}, {"drift", 1, 0, O_DRIFT},
		{"block", 1, 0, O_BLOCK}, {"after", 1, 0, O_AFTER}, {"digits", 1, 0, O_DIGITS}, {"progress", 0, 0, O_PROGRESS},
		{"output", 1, 0, 'o'}, {"help", 0, 0, 'h'}, {"version", 0, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, bad = 0;

	memset(o, 0, sizeof *o);
	o->dg[0] = 1;
	o->ndg = 1;
	o->digits = 17;
	dl_runopt_default(&o->run);
	o->run.sim.t_end = 150;  /* the classification horizon */
	o->run.sim.rate = 10;    /* the classifier uses angle increments: exact at any rate */
	o->run.sim.prog = prog;
	o->progress = isatty(2);
	o->rule = dl_crit_rule_default(1);
	o->lo = 2;
	o->hi = 15;
	o->tol = 0.05;
	o->drift = -0.05;
	o->block = 1;
	o->after = 20;
	while ((c = getopt_long(argc, argv, "p:s:o:h", lo, NULL)) != -1) {
		if (dl_setup_option(&o->setup, c, optarg, prog, &bad) ||
		    dl_runopt_option(&o->run, c, optarg, prog, &bad))
			continue;
		switch (c) {
		case O_METHOD:
			if (!strcmp(optarg, "slope"))
				o->method = M_SLOPE;
			else if (!strcmp(optarg, "bisect"))
				o->method = M_BISECT;
			else if (!strcmp(optarg, "orbit"))
				o->method = M_ORBIT;
			else
				fprintf(stderr, "%s: --method %s: use slope, bisect or orbit\n", prog, optarg), bad++;
			break;
		case O_DG:
			o->ndg = dl_parse_list(optarg, o->dg, MAX_DG);
			if (o->ndg < 1) {
				fprintf(stderr, "%s: --dg-multiples '%s': want a comma-separated list of up to %d numbers\n", prog,
				        optarg, MAX_DG), bad++;
				o->ndg = 0;
			}
			for (int i = 0; i < o->ndg; i++)
				if (!(o->dg[i] > 0))
					fprintf(stderr, "%s: --dg-multiples: %g is not positive\n", prog, o->dg[i]), bad++;
			break;
		case O_CASE:
			if (!*optarg || strpbrk(optarg, " \t\n#"))
				fprintf(stderr, "%s: --case '%s': want one word\n", prog, optarg), bad++;
			o->casename = optarg;
			break;
		case O_OMEGAR: dl_cli_positive(prog, "omega-r", optarg, &o->omega_r, 1, &bad); break;
		case O_MARGIN: dl_cli_positive(prog, "margin", optarg, &o->rule.margin, 0, &bad); break;
		case O_WINDOW: dl_cli_positive(prog, "window", optarg, &o->rule.window, 1, &bad); break;
		case O_SWIN: dl_cli_positive(prog, "steady-window", optarg, &o->rule.steady, 0, &bad); break;
		case O_SACC: dl_cli_positive(prog, "steady-accel", optarg, &o->rule.steady_accel, 1, &bad); break;
		case O_LO: num_opt("lo-deg", optarg, &o->lo, &bad); break;
		case O_HI: num_opt("hi-deg", optarg, &o->hi, &bad); break;
		case O_TOL: dl_cli_positive(prog, "tol-deg", optarg, &o->tol, 1, &bad); break;
		case O_DRIFT:
			if (num_opt("drift", optarg, &o->drift, &bad) == 0) {
				o->have_drift = 1;
				if (!(o->drift < 0))
					fprintf(stderr, "%s: --drift %s: must be negative (delta0 decreasing)\n", prog, optarg), bad++;
			}
			break;
		case O_BLOCK: dl_cli_positive(prog, "block", optarg, &o->block, 1, &bad); break;
		case O_AFTER: dl_cli_positive(prog, "after", optarg, &o->after, 1, &bad); break;
		case O_DIGITS: dl_cli_digits(prog, optarg, &o->digits, &bad); break;
		case O_PROGRESS: o->progress = 1; break;
		case 'o': o->out = optarg; break;
		case 'h': usage(stdout); exit(0);
		case O_VERSION: printf("%s %s\n", prog, DL_VERSION); exit(0);
		default: bad++; break;
		}
	}
	if (optind < argc)
		fprintf(stderr, "%s: unexpected argument '%s'\n", prog, argv[optind]), bad++;
	if (!o->method)
		fprintf(stderr, "%s: --method slope|bisect|orbit is required\n", prog), bad++;
	dl_runopt_finish(&o->run, prog, &bad);
	if (!(o->lo < o->hi && o->lo >= 0 && o->hi < 90))
		fprintf(stderr, "%s: --lo-deg %g, --hi-deg %g: want 0 <= lo < hi < 90\n", prog, o->lo, o->hi), bad++;
	if (o->rule.steady > 0 && !(o->rule.steady_accel > 0))
		fprintf(stderr, "%s: --steady-window needs --steady-accel\n", prog), bad++;
	if (o->run.sim.t_end * o->run.sim.rate > 1e8)
		fprintf(stderr, "%s: --t-end times --rate is over 1e8 samples\n", prog), bad++;
	if (o->method == M_SLOPE && fabs(o->block * o->run.sim.rate - floor(o->block * o->run.sim.rate + 0.5)) > 1e-9)
		fprintf(stderr, "%s: --block times --rate must be a whole number of samples\n", prog), bad++;
	if (bad)
		fprintf(stderr, "%s: try '%s --help'\n", prog, prog);
	return bad ? DL_EUSAGE : DL_OK;
}

static double cpu_now(void) { return (double)clock() / CLOCKS_PER_SEC; }

/* One case: the parameters with Dg scaled. */
typedef struct {
	const options *o;
	dl_params *par;
	const dl_model_def *def;
	double dg0, dgk;
	double d0_deg;     /* delta0_deg of the parameters: the slope's start */
	const char *casename;
	double Omega_r_last;
} case_ctx;

/* Model with delta0 = d [deg] (NAN: as the parameters say) and Dg = k Dg0. */
static int case_model(case_ctx *cc, double d, dl_model *m, dl_err *e)
{
	int code;
	if (!isnan(d) && (code = dl_params_set(cc->par, "delta0_deg", d, "critical-angle", e)) != DL_OK)
		return code;
	if ((code = dl_params_set(cc->par, "Dg", cc->dgk * cc->dg0, "--dg-multiples", e)) != DL_OK)
		return code;
	return dl_model_init(m, cc->def, cc->par, e);
}

static int case_rule(case_ctx *cc, const dl_model *m, double Tm, dl_crit_rule *r, dl_err *e)
{
	int code;
	*r = cc->o->rule;
	if (cc->o->omega_r > 0)
		r->Omega_r = cc->o->omega_r;
	else if ((code = dl_crit_resonance(m, Tm, &r->Omega_r, NULL, e)) != DL_OK)
		return code;
	cc->Omega_r_last = r->Omega_r;
	return DL_OK;
}

static int classify(double d, dl_crit_verdict *v, void *user, dl_err *e)
{
	case_ctx *cc = user;
	const options *o = cc->o;
	dl_model m;
	dl_sim_opts so = o->run.sim;
	dl_crit_rule r;
	int code;

	if ((code = case_model(cc, d, &m, e)) != DL_OK)
		return code;
	so.Tm = dl_runopt_torque(&o->run, &m);
	so.progress = 0;
	if ((code = case_rule(cc, &m, so.Tm, &r, e)) != DL_OK)
		return code;
	if ((code = dl_crit_run(&m, &so, &r, v, e)) != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, delta0 = %g deg", cc->casename, cc->dgk, d);
	if (o->progress)
		fprintf(stderr, "%s: %s Dg x %g: delta0 = %.6g deg: %s at t = %.4g s (%s)\n", prog, cc->casename, cc->dgk,
		        d, dl_crit_class_name(v->cls), v->t, v->why);
	return DL_OK;
}

/* Slope method: one run with delta0 drifting down, classified on the fly
 * (the classifier keeps every sample); stopped --after seconds and three
 * blocks past the passage. */
typedef struct {
	dl_crit_classifier *c;
	double t_stop;     /* stop when t >= this (set at passage) */
	double extra;      /* seconds kept after the passage */
	dl_err err;
	int failed;
} slope_ctx;

static int slope_sink(const dl_sim_sample *smp, void *user)
{
	slope_ctx *s = user;
	double t = smp->t;
	int cls = dl_crit_classifier_push(s->c, t, smp->aux->thL, &s->err);
	if (cls < 0) {
		s->failed = 1;
		return 1;
	}
	if (cls == DL_CRIT_PASSAGE && isnan(s->t_stop))
		s->t_stop = t + s->extra;
	return !isnan(s->t_stop) && t >= s->t_stop;
}

typedef struct {
	double crit, lo, hi, t_horizon, Omega_r, cpu;
	int runs;
} row;

static int run_slope(case_ctx *cc, row *rw, dl_writer *w, dl_err *e)
{
	const options *o = cc->o;
	dl_model m;
	dl_sim_opts so = o->run.sim;
	dl_crit_rule r;
	slope_ctx s = {0};
	dl_crit_verdict v;
	dl_crit_slope sl;
	double d_start, rate, t_pass;
	const double *ts, *ths;
	long ns;
	int code;

	rate = o->drift;
	d_start = cc->d0_deg;
	if ((code = dl_params_set(cc->par, "delta0_rate_deg", rate, "--drift", e)) != DL_OK ||
	    (code = case_model(cc, d_start, &m, e)) != DL_OK)
		return code;
	if (!(d_start > o->lo))
		return dl_err_set(e, DL_EUSAGE, "slope: delta0_deg = %g must start above --lo-deg %g", d_start, o->lo);
	if (!o->run.have_tend)
		so.t_end = (d_start - o->lo) / -rate;
	so.Tm = dl_runopt_torque(&o->run, &m);
	so.progress = o->progress;
	/* the stop rule's resonance speed: at the start of the drift */
	if ((code = case_rule(cc, &m, so.Tm, &r, e)) != DL_OK)
		return code;
	if (!(s.c = dl_crit_classifier_alloc(&r, e)))
		return e->code;
	s.t_stop = NAN;
	s.extra = o->after + 3 * o->block;
	code = dl_sim_run(&m, &so, slope_sink, &s, NULL, NULL, e);
	if (code == DL_OK && s.failed)
		*e = s.err, code = s.err.code;
	if (code != DL_OK) {
		dl_err_prefix(e, "%s, Dg x %g, slope run", cc->casename, cc->dgk);
		goto out;
	}
	dl_crit_classifier_verdict(s.c, so.t_end, &v);
	if (v.cls != DL_CRIT_PASSAGE) {
		code = dl_err_set(e, DL_ENUM,
		                  "%s, Dg x %g: slope: no passage by t = %g s (delta0 down to %.6g deg; largest mean speed "
		                  "%.6g rad/s, Omega_r %.6g rad/s): lower --lo-deg or lengthen --t-end",
		                  cc->casename, cc->dgk, so.t_end, d_start + rate * so.t_end, v.peak, v.Omega_r);
		goto out;
	}
	t_pass = v.t;
	dl_crit_classifier_samples(s.c, &ts, &ths, &ns);
	/* The escape is gradual: the jerk s_a peaks after the mean speed has
	 * crossed (1 + margin) Omega_r (docs/critical-angle.md), so the knee is
	 * searched from the fourth block (the start from rest has no knee) to
	 * --after seconds past the passage. */
	code = dl_crit_slope_find(ts, ths, ns, DL_CRIT_ANGLE, o->block, ts[0] + 3 * o->block, t_pass + o->after,
	                          &sl, e);
	if (code != DL_OK) {
		dl_err_prefix(e, "%s, Dg x %g", cc->casename, cc->dgk);
		goto out;
	}
	if (sl.t_peak > t_pass + o->after - o->block) {
		code = dl_err_set(e, DL_ENUM, "%s, Dg x %g: slope: s_a still rising %g s after the passage (t = %.6g s): "
		                  "lengthen --after",
		                  cc->casename, cc->dgk, o->after, sl.t_peak);
		dl_crit_slope_free(&sl);
		goto out;
	}
	rw->crit = d_start + rate * sl.t_knee;
	rw->hi = d_start + rate * (sl.t_knee - 0.5 * o->block);
	rw->lo = d_start + rate * (sl.t_knee + 0.5 * o->block);
	rw->t_horizon = so.t_end;
	rw->runs = 1;
	dl_writer_comment(w, "%s Dg x %g: slope: knee t_k = %.6g s (s_a peak %.6g rad/s^3 at t_s = %.6g s), passage "
	                  "detected at t = %.6g s, drift %g deg/s from %g deg",
	                  cc->casename, cc->dgk, sl.t_knee, sl.s_max, sl.t_peak, t_pass, rate, d_start);
	dl_crit_slope_free(&sl);
	/* report the resonance speed at the critical angle found */
	{
		dl_model mc;
		dl_crit_rule rc;
		if (dl_params_set(cc->par, "delta0_rate_deg", 0, "critical-angle", e) == DL_OK &&
		    case_model(cc, rw->crit, &mc, e) == DL_OK && case_rule(cc, &mc, so.Tm, &rc, e) == DL_OK)
			rw->Omega_r = rc.Omega_r;
		else
			rw->Omega_r = r.Omega_r;
		dl_err_clear(e);
	}
out:
	dl_crit_classifier_free(s.c);
	return code;
}

static int run_bisect(case_ctx *cc, row *rw, dl_writer *w, dl_err *e)
{
	const options *o = cc->o;
	dl_crit_bisect_result br;
	int code;

	if ((code = dl_params_set(cc->par, "delta0_rate_deg", 0, "critical-angle", e)) != DL_OK)
		return code;
	if ((code = dl_crit_bisect(classify, cc, o->lo, o->hi, o->tol, &br, e)) != DL_OK) {
		if (code == DL_ENUM)
			dl_err_prefix(e, "%s, Dg x %g, horizon %g s", cc->casename, cc->dgk, o->run.sim.t_end);
		return code;
	}
	rw->crit = br.crit;
	rw->lo = br.lo;
	rw->hi = br.hi;
	rw->t_horizon = o->run.sim.t_end;
	rw->runs = br.runs;
	rw->Omega_r = br.vhi.Omega_r;
	dl_writer_comment(w, "%s Dg x %g: bisect: lo %.9g deg passes at t = %.6g s; hi %.9g deg: capture (%s, t = "
	                  "%.6g s, mean speed %.6g rad/s)",
	                  cc->casename, cc->dgk, br.lo, br.vlo.t, br.hi, br.vhi.why, br.vhi.t, br.vhi.wbar);
	return DL_OK;
}

/* Quasi-static classification: the peak of the torque-speed
 * characteristic against the drive torque. */
static int classify_orbit(double d, dl_crit_verdict *v, void *user, dl_err *e)
{
	case_ctx *cc = user;
	const options *o = cc->o;
	dl_model m;
	dl_crit_rule r;
	double Tm, Tpk, Wpk;
	int code;

	if ((code = case_model(cc, d, &m, e)) != DL_OK)
		return code;
	Tm = dl_runopt_torque(&o->run, &m);
	if ((code = case_rule(cc, &m, Tm, &r, e)) != DL_OK)
		return code;
	if ((code = dl_orbit_peak_torque(&m, 0.5 * r.Omega_r, 1.15 * r.Omega_r, 40, &Tpk, &Wpk, e)) != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, delta0 = %g deg", cc->casename, cc->dgk, d);
	memset(v, 0, sizeof *v);
	v->cls = Tm > Tpk ? DL_CRIT_PASSAGE : DL_CRIT_CAPTURE;
	v->t = 0;
	v->wbar = Wpk;
	v->peak = Tpk;
	v->Omega_r = r.Omega_r;
	v->why = Tm > Tpk ? "drive torque above the peak of Tm_req" : "drive torque below the peak of Tm_req";
	if (o->progress)
		fprintf(stderr, "%s: %s Dg x %g: delta0 = %.6g deg: peak Tm_req %.6g N m at %.6g rad/s: %s\n", prog,
		        cc->casename, cc->dgk, d, Tpk, Wpk, dl_crit_class_name(v->cls));
	return DL_OK;
}

static int run_orbit(case_ctx *cc, row *rw, dl_writer *w, dl_err *e)
{
	const options *o = cc->o;
	dl_crit_bisect_result br;
	int code;

	if ((code = dl_params_set(cc->par, "delta0_rate_deg", 0, "critical-angle", e)) != DL_OK)
		return code;
	if ((code = dl_crit_bisect(classify_orbit, cc, o->lo, o->hi, o->tol, &br, e)) != DL_OK)
		return code;
	rw->crit = br.crit;
	rw->lo = br.lo;
	rw->hi = br.hi;
	rw->t_horizon = 0;
	rw->runs = br.runs;
	rw->Omega_r = br.vhi.Omega_r;
	dl_writer_comment(w, "%s Dg x %g: orbit: lo %.9g deg: peak Tm_req %.9g N m at %.9g rad/s; hi %.9g deg: "
	                  "peak %.9g N m at %.9g rad/s",
	                  cc->casename, cc->dgk, br.lo, br.vlo.peak, br.vlo.wbar, br.hi, br.vhi.peak, br.vhi.wbar);
	return DL_OK;
}

/* base name of path without directory and ".par" */
static void base_name(const char *path, char *buf, size_t n)
{
	const char *b = strrchr(path, '/');
	size_t len;
	b = b ? b + 1 : path;
	len = strlen(b);
	if (len > 4 && !strcmp(b + len - 4, ".par"))
		len -= 4;
	if (len >= n)
		len = n - 1;
	memcpy(buf, b, len);
	buf[len] = 0;
}

static void put_num(FILE *f, double x, int digits)
{
	char b[40];
	dl_format_double(b, x, digits);
	fprintf(f, " %s", b);
}

int main(int argc, char **argv)
{
	options o;
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	char cname[128];
	case_ctx cc;
	int code;

	if ((code = parse(argc, argv, &o)) != DL_OK)
		return code;
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK) {
		dl_err_print(prog, &e);
		return code;
	}
	if (o.casename)
		snprintf(cname, sizeof cname, "%s", o.casename);
	else if (o.setup.npfile > 0)
		base_name(o.setup.pfile[o.setup.npfile - 1], cname, sizeof cname);
	else
		snprintf(cname, sizeof cname, "default");
	if (strpbrk(cname, " \t") || !*cname)
		snprintf(cname, sizeof cname, "case");
	cc.o = &o;
	cc.par = &par;
	cc.def = m.def;
	cc.dg0 = dl_params_get(&par, "Dg");
	cc.d0_deg = dl_params_get(&par, "delta0_deg");
	cc.casename = cname;
	if (!o.have_drift && m.p.delta0_rate != 0)
		o.drift = m.p.delta0_rate * 180 / M_PI;  /* the parameters' drift */
	if (o.method == M_SLOPE && !(o.drift < 0)) {
		code = dl_err_set(&e, DL_EUSAGE, "slope: delta0_rate_deg = %g: the drift must be negative", o.drift);
		goto out;
	}
	cc.Omega_r_last = NAN;
	if (!(w = dl_writer_open_tool(o.out, o.digits, prog, DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_writer_meta(w, "case", "%s", cname);
	dl_setup_write_header(w, &par, &m);
	dl_writer_comment(w, "Dg_multiple scales Dg above; each row is one case");
	dl_runopt_header(w, &o.run, &m);
	dl_writer_meta(w, "method", "%s", method_name[o.method]);
	dl_writer_meta_double(w, "rate", o.run.sim.rate);
	if (o.omega_r > 0)
		dl_writer_meta_double(w, "omega_r", o.omega_r);
	else
		dl_writer_meta(w, "omega_r", "%s", "omega_t/2 of the time-averaged linearised model at the run's delta0");
	dl_writer_meta_double(w, "margin", o.rule.margin);
	dl_writer_meta_double(w, "window", o.rule.window);
	dl_writer_meta_double(w, "steady_window", o.rule.steady);
	if (o.rule.steady > 0)
		dl_writer_meta_double(w, "steady_accel", o.rule.steady_accel);
	if (o.method == M_ORBIT) {
		dl_writer_meta_double(w, "t_horizon", 0);
		dl_writer_meta_double(w, "lo_deg", o.lo);
		dl_writer_meta_double(w, "hi_deg", o.hi);
		dl_writer_meta_double(w, "tol_deg", o.tol);
		dl_writer_comment(w, "rule: passage when Tm exceeds the peak of Tm_req(Omega) over [0.5, 1.15] Omega_r "
		                  "(periodic orbits, quasi-static: no horizon)");
		dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg: lo_deg passes, hi_deg is captured");
	} else if (o.method == M_BISECT) {
		dl_writer_meta_double(w, "t_horizon", o.run.sim.t_end);
		dl_writer_meta_double(w, "lo_deg", o.lo);
		dl_writer_meta_double(w, "hi_deg", o.hi);
		dl_writer_meta_double(w, "tol_deg", o.tol);
		dl_writer_comment(w, "rule: passage when the mean output speed over %g s exceeds (1 + %g) Omega_r before "
		                  "t_horizon = %g s; capture otherwise%s",
		                  o.rule.window, o.rule.margin, o.run.sim.t_end,
		                  o.rule.steady > 0 ? ", or earlier when steady below Omega_r" : "");
		dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg: lo_deg passes, hi_deg is captured within t_horizon");
	} else {
		if (o.run.have_tend)
			dl_writer_meta_double(w, "t_horizon", o.run.sim.t_end);
		else
			dl_writer_meta(w, "t_horizon", "%s", "time for delta0 to drift down to lo_deg (per row)");
		dl_writer_meta_double(w, "lo_deg", o.lo);
		dl_writer_meta_double(w, "block", o.block);
		dl_writer_meta_double(w, "drift_deg_per_s", o.drift);
		dl_writer_comment(w, "rule: the knee where s_a (seed eqs. 3.7-3.10 on %g s block means) peaks, up to %g s "
		                  "after the passage (mean speed over (1 + %g) Omega_r)",
		                  o.block, o.after, o.rule.margin);
		dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg = |drift| x block: delta0 over the block of the knee");
	}
	dl_writer_columns(w, "case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg t_horizon[s] "
	                     "omega_r[rad/s] runs cpu[s]");
	for (int i = 0; i < o.ndg; i++) {
		row rw = {0};
		double c0 = cpu_now();
		FILE *f = dl_writer_file(w);
		cc.dgk = o.dg[i];
		code = o.method == M_SLOPE ? run_slope(&cc, &rw, w, &e)
		     : o.method == M_ORBIT ? run_orbit(&cc, &rw, w, &e) : run_bisect(&cc, &rw, w, &e);
		if (code != DL_OK)
			break;
		rw.cpu = cpu_now() - c0;
		fprintf(f, "%s", cname);
		put_num(f, cc.dgk, o.digits);
		put_num(f, rw.crit, o.digits);
		fprintf(f, " %s", method_name[o.method]);
		put_num(f, rw.hi - rw.lo, o.digits);
		put_num(f, rw.lo, o.digits);
		put_num(f, rw.hi, o.digits);
		put_num(f, rw.t_horizon, o.digits);
		put_num(f, rw.Omega_r, o.digits);
		fprintf(f, " %d", rw.runs);
		put_num(f, rw.cpu, 3);
		fputc('\n', f);
		fflush(f);
	}
	if (code != DL_OK)
		dl_writer_comment(w, "FAILED: %s", e.msg);
out:
	code = dl_writer_finish(w, code, &e);
	if (code != DL_OK)
		dl_err_print(prog, &e);
	dl_params_free(&par);
	return code;
}
