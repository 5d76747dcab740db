/* natfreq: natural frequencies and stability of the driveline's periodic
 * linear model over a sweep of delta0 or of the speed, in one process
 * (Figs. 4.1-4.4, Campbell diagrams, stability maps).
 *
 * Synopsis
 *   natfreq [--model 2dof|3dof] [-p FILE]... [--set key=value]...
 *           --sweep delta0|omega --from A --to B [--points N]
 *           [--omega W] [--about steady|orbit] [--samples N]
 *           [--solver floquet|hill] [-H N] [--mode-samples N]
 *           [--scheme gauss|cvode] [--rtol R]
 *           [--digits N] [--progress] [-o FILE]
 *
 * The maths: at each point the system of linearize (steady spin q0 =
 * (Omega t, delta0, phi0), or the exact periodic orbit with --about orbit;
 * lib/drive_ltv.h), then floquet's monodromy, multipliers and branch rule
 * (lib/floquet.h) or Hill's method with harmonics 0..H (lib/hill.h): the
 * same numbers as `linearize ... | floquet` or `| harmonic-balance -H N`,
 * without a process and a text round trip per point.
 *
 * Output: one block per sweep point (blank line between), one row per
 * exponent:
 *   delta0_deg[deg] Omega[rad/s] re_lambda[1/s] im_lambda[rad/s] f_hz[Hz]
 *   abs_mu[1] weight[1]
 * weight: Floquet's dominance of the mode's harmonic, or Hill's share of the
 * eigenvector on its central harmonic.  Header: per-point mean times of the
 * system build, the integration and the eigen-solution.
 *
 * Example
 *   natfreq -p datasets/params/supercritical.par --sweep delta0 --from 0 \
 *           --to 45 --points 200 --omega 300 > curve.txt
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "drive_ltv.h"
#include "num.h"
#include "runopt.h"
#include "setup.h"
#include "stream.h"

typedef struct {
	dl_setup setup;
	int sweep_omega;        /* 0: delta0, 1: omega */
	int have_sweep, have_from, have_to, progress, digits;
	double from, to, omega;
	long points;
	dl_drive_modes_opts mo; /* mo.fo.nsamp 0: chosen per point (lib/floquet's rule) */
	const char *out;
} options;

/* Defaults: the seed gives no reference speed; 300 rad/s is inside the range
 * where its spin-ups are captured (docs/ch4.md, "Which speed"). */
#define DEFAULT_OMEGA 300
#define DEFAULT_POINTS 50
/* Caps against typos: a point costs about 5 ms (Floquet, 3-DOF), so
 * MAX_POINTS is 1.4 hours; Hill's pencil, 2 ndof (2H + 1) rows, is 774 at
 * MAX_H (a second of dggev; past H = 8 it loses accuracy, docs/ch4.md).  At
 * least 4 samples hold the 2 Omega harmonic and its Nyquist term; mode
 * samples are floquet's powers of 2 >= 8.  Looser than MAX_RTOL the
 * monodromy has no digit left for the small damping exponents.  90 deg
 * folds a Cardan joint's shafts onto each other. */
#define MAX_POINTS 1000000
#define MIN_SAMPLES 4
#define MAX_SAMPLES (1 << 16)
#define MAX_H 64
#define MIN_MODE_SAMPLES 8
#define MAX_RTOL 1e-3
#define MAX_DELTA0_DEG 90

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: natfreq --sweep delta0|omega --from A --to B [options]\n"
	        "Natural frequencies and stability of the periodic linear model over a sweep.\n\n"
	        "  --model 2dof|3dof       model (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter\n"
	        "  --sweep delta0|omega    what varies: delta0 [deg] or the speed Omega [rad/s]\n"
	        "  --from A, --to B        its range\n"
	        "  --points N              points, ends included (default 50)\n"
	        "  --omega W               speed of a delta0 sweep [rad/s] (default 300)\n"
	        "  --about steady|orbit    reference: steady spin (default, the seed's) or the periodic orbit\n"
	        "  --samples N             samples of the system per period (default 64)\n"
	        "  --order N               Fourier order kept (default 16; -1: all, samples/2)\n"
	        "  --solver floquet|hill   monodromy (default) or Hill's method\n"
	        "  -H N                    Hill's highest harmonic (default 8)\n"
	        "  --mode-samples N        Floquet mode samples, power of 2 (default: 64, more at low speed)\n"
	        "  --scheme gauss|cvode    Floquet monodromy: Gauss-Legendre (default) or CVODE (the reference)\n"
	        "  --rtol R                Floquet tolerance (gauss: estimated error of Phi(T), default 1e-12;\n"
	        "                          cvode: rtol, default 1e-13)\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  --progress              progress on stderr\n"
	        "  -o, --output FILE       write FILE instead of stdout\n"
	        "  -h, --help, --version\n");
}

enum { O_ORDER = 256, O_SWEEP, O_FROM, O_TO, O_POINTS, O_OMEGA, O_ABOUT, O_SAMPLES, O_SOLVER, O_MSAMP, O_RTOL,
       O_DIGITS, O_PROGRESS, O_SCHEME };

static const char *const sweep_names[] = {"delta0", "omega", NULL};

/* The checks across options, after the last one. */
static int finish(options *o, dl_err *e)
{
	if (o->mo.order > o->mo.samples / 2)
		dl_cli_usage("--order %d above samples/2 = %d", o->mo.order, o->mo.samples / 2);
	if (!o->have_sweep || !o->have_from || !o->have_to)
		return dl_err_set(e, DL_EUSAGE, "--sweep, --from and --to are required"), -1;
	if (o->to < o->from)
		return dl_err_set(e, DL_EUSAGE, "--to %g is below --from %g", o->to, o->from), -1;
	if (o->sweep_omega && !(o->from > 0))
		return dl_err_set(e, DL_EUSAGE, "a speed sweep needs --from > 0"), -1;
	if (!o->sweep_omega && !(o->from >= 0 && o->to < MAX_DELTA0_DEG))
		return dl_err_set(e, DL_EUSAGE, "delta0 must stay within [0, %d) deg", MAX_DELTA0_DEG), -1;
	return 1;
}

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	long l;
	int r;
	if ((r = dl_setup_option(&o->setup, c, arg, e)))
		return r;
	switch (c) {
	case O_SWEEP: o->have_sweep = 1; return dl_cli_choice("sweep", arg, sweep_names, &o->sweep_omega, e) == 0 ? 1 : -1;
	case O_FROM: o->have_from = 1; return dl_cli_double("from", arg, &o->from, e) == 0 ? 1 : -1;
	case O_TO: o->have_to = 1; return dl_cli_double("to", arg, &o->to, e) == 0 ? 1 : -1;
	case O_POINTS: return dl_cli_long("points", arg, 1, MAX_POINTS, &o->points, e) == 0 ? 1 : -1;
	case O_OMEGA: return dl_cli_positive("omega", arg, &o->omega, 1, e) == 0 ? 1 : -1;
	case O_ABOUT: return dl_cli_choice("about", arg, dl_drive_about_names, &o->mo.about_orbit, e) == 0 ? 1 : -1;
	case O_SAMPLES: return dl_cli_int("samples", arg, MIN_SAMPLES, MAX_SAMPLES, &o->mo.samples, e) == 0 ? 1 : -1;
	case O_ORDER: return dl_cli_int("order", arg, -1, MAX_SAMPLES / 2, &o->mo.order, e) == 0 ? 1 : -1;
	case O_SOLVER: return dl_cli_choice("solver", arg, dl_drive_solver_names, &o->mo.hill, e) == 0 ? 1 : -1;
	case 'H':
		if (dl_parse_long(arg, &l) != 0 || l < 0 || l > MAX_H)
			return dl_err_set(e, DL_EUSAGE, "-H %s: want an integer in 0..%d", arg, MAX_H), -1;
		o->mo.H = (int)l;
		return 1;
	case O_MSAMP:
		if (dl_parse_long(arg, &l) != 0 || l < MIN_MODE_SAMPLES || (l & (l - 1)) || l > MAX_SAMPLES)
			return dl_err_set(e, DL_EUSAGE, "--mode-samples %s: want a power of 2, %d..%d", arg, MIN_MODE_SAMPLES,
			                  MAX_SAMPLES), -1;
		o->mo.fo.nsamp = (int)l;
		return 1;
	case O_RTOL:
		if (dl_cli_double("rtol", arg, &o->mo.fo.rtol, e) != 0)
			return -1;
		if (!(o->mo.fo.rtol >= DL_RTOL_MIN && o->mo.fo.rtol < MAX_RTOL))
			return dl_err_set(e, DL_EUSAGE, "--rtol %s: want %g .. %g", arg, DL_RTOL_MIN, MAX_RTOL), -1;
		o->mo.fo.tol = o->mo.fo.rtol;   /* each scheme reads its own */
		return 1;
	case O_SCHEME:
		if (dl_cli_choice("scheme", arg, dl_floquet_scheme_names, &r, e) != 0)
			return -1;
		o->mo.fo.scheme = (dl_floquet_scheme)r;
		return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_PROGRESS: o->progress = 1; return 1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END: return finish(o, e);
	}
	return 0;
}

static const struct option longopts[] = {
	DL_SETUP_LONGOPTS, {"sweep", 1, 0, O_SWEEP}, {"from", 1, 0, O_FROM}, {"to", 1, 0, O_TO},
	{"points", 1, 0, O_POINTS}, {"omega", 1, 0, O_OMEGA}, {"about", 1, 0, O_ABOUT}, {"samples", 1, 0, O_SAMPLES},
	{"order", 1, 0, O_ORDER}, {"solver", 1, 0, O_SOLVER}, {"mode-samples", 1, 0, O_MSAMP}, {"rtol", 1, 0, O_RTOL},
	{"scheme", 1, 0, O_SCHEME},
	{"digits", 1, 0, O_DIGITS}, {"progress", 0, 0, O_PROGRESS}, {"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};
static const dl_cli_def cli = {"p:s:o:H:", longopts, usage, 0, 0, NULL, NULL};

static void header(dl_writer *w, const options *o, const dl_params *par, const dl_model *m)
{
	dl_setup_write_header(w, par, m);
	dl_writer_meta(w, "sweep", "%s", sweep_names[o->sweep_omega]);
	dl_writer_meta_double(w, "from", o->from);
	dl_writer_meta_double(w, "to", o->to);
	dl_writer_meta(w, "points", "%ld", o->points);
	if (!o->sweep_omega)
		dl_writer_meta_double(w, "Omega", o->omega);
	dl_drive_modes_header(w, &o->mo);
	dl_writer_columns(w, "delta0_deg[deg] Omega[rad/s] re_lambda[1/s] im_lambda[rad/s] f_hz[Hz] abs_mu[1] weight[1]");
}

int main(int argc, char **argv)
{
	options o = {.points = DEFAULT_POINTS, .omega = DEFAULT_OMEGA, .digits = 17};
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	double t_build = 0, t_integ = 0, t_eig = 0;
	int code;

	dl_cli_init("natfreq");
	dl_drive_modes_opts_default(&o.mo);
	o.mo.fo.nsamp = 0;  /* 0: chosen per point */
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK)
		return dl_cli_exit(NULL, code, &e);
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	header(w, &o, &par, &m);
	for (long i = 0; i < o.points && code == DL_OK; i++) {
		double x = o.points == 1 ? o.from : o.from + (o.to - o.from) * i / (o.points - 1);
		double d0 = o.sweep_omega ? m.p.delta0 * 180 / M_PI : x, W = o.sweep_omega ? x : o.omega;
		dl_model mi = m;
		dl_drive_modes r;
		mi.p.delta0 = d0 * M_PI / 180;
		code = dl_drive_modes_at(&mi, W, &o.mo, &r, &e);
		t_build += r.secs_build;
		t_integ += r.secs_integ;
		t_eig += r.secs_eig;
		if (code == DL_OK && i)
			dl_writer_blank(w, 1);
		for (int k = 0; code == DL_OK && k < r.count; k++) {
			double complex lam = r.mode[k].lambda;
			double row[7] = {d0, W, creal(lam), cimag(lam), cimag(lam) / (2 * M_PI), r.mode[k].abs_mu, r.mode[k].weight};
			dl_writer_row(w, row, 7);
		}
		dl_drive_modes_free(&r);
		if (code != DL_OK)
			dl_err_prefix(&e, "delta0 = %g deg, Omega = %g rad/s", d0, W);
		if (o.progress)
			fprintf(stderr, "%s: point %ld of %ld\n", dl_prog(), i + 1, o.points);
	}
	if (code == DL_OK)
		dl_writer_comment(w, "time per point: system %.3g s, integration %.3g s, eigen %.3g s", t_build / o.points,
		                  t_integ / o.points, t_eig / o.points);
out:
	code = dl_cli_exit(w, code, &e);
	dl_params_free(&par);
	return code;
}
