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
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "drive_ltv.h"
#include "floquet.h"
#include "hill.h"
#include "cli.h"
#include "num.h"
#include "setup.h"
#include "stream.h"

static const char *prog = "natfreq";

typedef struct {
	dl_setup setup;
	int sweep_omega;        /* 0: delta0, 1: omega */
	int have_sweep, orbit, hill, H, progress, digits;
	double from, to, omega;
	long points, samples;
	int order;              /* Fourier order of the system, -1: all the samples allow */
	dl_floquet_opts fo;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: %s --sweep delta0|omega --from A --to B [options]\n"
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
	        "  -h, --help, --version\n",
	        prog);
}

enum { O_FIRST = 256, O_ORDER, O_SWEEP, O_FROM, O_TO, O_POINTS, O_OMEGA, O_ABOUT, O_SAMPLES, O_SOLVER, O_MSAMP, O_RTOL,
       O_DIGITS, O_PROGRESS, O_VERSION, O_SCHEME };

static int parse(int argc, char **argv, options *o)
{
	static const struct option lo[] = {
		DL_SETUP_LONGOPTS, {"sweep", 1, 0, O_SWEEP}, {"from", 1, 0, O_FROM}, {"to", 1, 0, O_TO},
		{"points", 1, 0, O_POINTS}, {"omega", 1, 0, O_OMEGA}, {"about", 1, 0, O_ABOUT},
		{"samples", 1, 0, O_SAMPLES}, {"order", 1, 0, O_ORDER}, {"solver", 1, 0, O_SOLVER}, {"mode-samples", 1, 0, O_MSAMP},
		{"rtol", 1, 0, O_RTOL}, {"scheme", 1, 0, O_SCHEME}, {"digits", 1, 0, O_DIGITS}, {"progress", 0, 0, O_PROGRESS},
		{"output", 1, 0, 'o'}, {"help", 0, 0, 'h'}, {"version", 0, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, bad = 0, have_from = 0, have_to = 0;
	long l;

	memset(o, 0, sizeof *o);
	o->points = 50;
	o->omega = 300;
	o->samples = 64;
	o->order = 16;
	o->H = 8;
	o->digits = 17;
	dl_floquet_opts_default(&o->fo);
	o->fo.nsamp = 0;  /* 0: chosen per point */
	while ((c = getopt_long(argc, argv, "p:s:o:hH:", lo, NULL)) != -1) {
		if (dl_setup_option(&o->setup, c, optarg, prog, &bad))
			continue;
		switch (c) {
		case O_SWEEP:
			o->have_sweep = 1;
			if (!strcmp(optarg, "delta0"))
				o->sweep_omega = 0;
			else if (!strcmp(optarg, "omega"))
				o->sweep_omega = 1;
			else
				fprintf(stderr, "%s: --sweep %s: want delta0 or omega\n", prog, optarg), bad++;
			break;
		case O_FROM:
			if (dl_parse_double(optarg, &o->from) != 0)
				fprintf(stderr, "%s: --from '%s': not a finite number\n", prog, optarg), bad++;
			have_from = 1;
			break;
		case O_TO:
			if (dl_parse_double(optarg, &o->to) != 0)
				fprintf(stderr, "%s: --to '%s': not a finite number\n", prog, optarg), bad++;
			have_to = 1;
			break;
		case O_POINTS:
			if (dl_parse_long(optarg, &l) != 0 || l < 1 || l > 1000000)
				fprintf(stderr, "%s: --points %s: want 1..1000000\n", prog, optarg), bad++;
			else
				o->points = l;
			break;
		case O_OMEGA:
			if (dl_parse_double(optarg, &o->omega) != 0 || !(o->omega > 0))
				fprintf(stderr, "%s: --omega %s: want a positive speed in rad/s\n", prog, optarg), bad++;
			break;
		case O_ABOUT:
			if (!strcmp(optarg, "steady"))
				o->orbit = 0;
			else if (!strcmp(optarg, "orbit"))
				o->orbit = 1;
			else
				fprintf(stderr, "%s: --about %s: want steady or orbit\n", prog, optarg), bad++;
			break;
		case O_SAMPLES:
			if (dl_parse_long(optarg, &l) != 0 || l < 4 || l > 1 << 16)
				fprintf(stderr, "%s: --samples %s: want 4..65536\n", prog, optarg), bad++;
			else
				o->samples = l;
			break;
		case O_ORDER:
			if (dl_parse_long(optarg, &l) != 0 || l < -1 || l > 1 << 15)
				fprintf(stderr, "%s: --order %s: want -1 or 0..32768\n", prog, optarg), bad++;
			else
				o->order = (int)l;
			break;
		case O_SOLVER:
			if (!strcmp(optarg, "floquet"))
				o->hill = 0;
			else if (!strcmp(optarg, "hill"))
				o->hill = 1;
			else
				fprintf(stderr, "%s: --solver %s: want floquet or hill\n", prog, optarg), bad++;
			break;
		case 'H':
			if (dl_parse_long(optarg, &l) != 0 || l < 0 || l > 64)
				fprintf(stderr, "%s: -H %s: want 0..64\n", prog, optarg), bad++;
			else
				o->H = (int)l;
			break;
		case O_MSAMP:
			if (dl_parse_long(optarg, &l) != 0 || l < 8 || (l & (l - 1)) || l > 1 << 16)
				fprintf(stderr, "%s: --mode-samples %s: want a power of 2, 8..65536\n", prog, optarg), bad++;
			else
				o->fo.nsamp = (int)l;
			break;
		case O_RTOL:
			if (dl_parse_double(optarg, &o->fo.rtol) != 0 || !(o->fo.rtol >= 1e-15 && o->fo.rtol < 1e-3))
				fprintf(stderr, "%s: --rtol %s: want 1e-15 .. 1e-3\n", prog, optarg), bad++;
			o->fo.tol = o->fo.rtol;
			break;
		case O_SCHEME:
			if (dl_floquet_scheme_parse(optarg, &o->fo.scheme) != 0)
				fprintf(stderr, "%s: --scheme %s: want gauss or cvode\n", prog, optarg), bad++;
			break;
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
	if (!o->have_sweep || !have_from || !have_to)
		fprintf(stderr, "%s: --sweep, --from and --to are required\n", prog), bad++;
	else if (o->to < o->from)
		fprintf(stderr, "%s: --to %g is below --from %g\n", prog, o->to, o->from), bad++;
	else if (o->sweep_omega && !(o->from > 0))
		fprintf(stderr, "%s: a speed sweep needs --from > 0\n", prog), bad++;
	else if (!o->sweep_omega && !(o->from >= 0 && o->to < 90))
		fprintf(stderr, "%s: delta0 must stay within [0, 90) deg\n", prog), bad++;
	if (o->order > o->samples / 2)
		fprintf(stderr, "%s: --order %d above samples/2 = %ld\n", prog, o->order, o->samples / 2), bad++;
	if (bad)
		fprintf(stderr, "%s: try '%s --help'\n", prog, prog);
	return bad ? DL_EUSAGE : DL_OK;
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
	options o;
	dl_params par = {0};
	dl_model m;
	dl_err e = {0};
	dl_writer *w = NULL;
	double t_build = 0, t_integ = 0, t_eig = 0;
	int code;

	if ((code = parse(argc, argv, &o)) != DL_OK)
		return code;
	if ((code = dl_setup_model(&o.setup, &par, &m, &e)) != DL_OK) {
		dl_err_print(prog, &e);
		return code;
	}
	if (!(w = dl_writer_open_tool(o.out, o.digits, prog, DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_setup_write_header(w, &par, &m);
	dl_writer_meta(w, "sweep", "%s", o.sweep_omega ? "omega" : "delta0");
	dl_writer_meta_double(w, "from", o.from);
	dl_writer_meta_double(w, "to", o.to);
	dl_writer_meta(w, "points", "%ld", o.points);
	if (!o.sweep_omega)
		dl_writer_meta_double(w, "Omega", o.omega);
	dl_writer_meta(w, "about", "%s", o.orbit ? "orbit" : "steady");
	dl_writer_meta(w, "solver", "%s", o.hill ? "hill" : "floquet");
	if (o.hill)
		dl_writer_meta(w, "harmonics", "%d", o.H);
	else {
		dl_writer_meta(w, "scheme", "%s", dl_floquet_scheme_name(o.fo.scheme));
		dl_writer_meta_double(w, "rtol", o.fo.scheme == DL_FLOQ_CVODE ? o.fo.rtol : o.fo.tol);
	}
	dl_writer_meta(w, "samples", "%ld", o.samples);
	dl_writer_meta(w, "order", "%d", o.order < 0 ? (int)(o.samples / 2) : o.order);
	dl_writer_columns(w, "delta0_deg[deg] Omega[rad/s] re_lambda[1/s] im_lambda[rad/s] f_hz[Hz] abs_mu[1] weight[1]");
	for (long i = 0; i < o.points && code == DL_OK; i++) {
		double x = o.points == 1 ? o.from : o.from + (o.to - o.from) * i / (o.points - 1);
		double d0 = o.sweep_omega ? m.p.delta0 * 180 / M_PI : x, W = o.sweep_omega ? x : o.omega, T, t0;
		dl_model mi = m;
		dl_ltv L;
		mi.p.delta0 = d0 * M_PI / 180;
		t0 = now();
		if ((code = dl_drive_ltv(&mi, W, NAN, o.orbit, (int)o.samples, &L, NULL, &e)) != DL_OK ||
		    (code = dl_ltv_fourier(&L, o.order, &e)) != DL_OK) {
			dl_ltv_free(&L);
			dl_err_prefix(&e, "delta0 = %g deg, Omega = %g rad/s", d0, W);
			break;
		}
		t_build += now() - t0;
		T = dl_ltv_period(&L);
		if (i)
			dl_writer_blank(w, 1);
		if (o.hill) {
			dl_hill R;
			dl_hill_opts ho = {o.H, 0};
			t0 = now();
			code = dl_hill_compute(&L, &ho, &R, &e);
			t_eig += now() - t0;
			for (int k = 0; code == DL_OK && k < R.nphys; k++) {
				double complex lam = R.lambda[R.phys[k]];
				double row[7] = {d0, W, creal(lam), cimag(lam), cimag(lam) / (2 * M_PI), exp(creal(lam) * T),
				                 R.central[R.phys[k]]};
				dl_writer_row(w, row, 7);
			}
			dl_hill_free(&R);
		} else {
			dl_floquet F;
			dl_floquet_opts fo = o.fo;
			if (fo.nsamp == 0)
				fo.nsamp = dl_floquet_mode_samples(L.omega, DL_FLOQUET_F_MAX_HZ);
			code = dl_floquet_compute(&L, &fo, &F, &e);
			t_integ += F.secs_integ;
			t_eig += F.secs_eig;
			for (int k = 0; code == DL_OK && k < F.n2; k++) {
				double row[7] = {d0, W, creal(F.lambda[k]), cimag(F.lambda[k]), cimag(F.lambda[k]) / (2 * M_PI),
				                 cabs(F.mu[k]), F.dominance[k]};
				dl_writer_row(w, row, 7);
			}
			dl_floquet_free(&F);
		}
		dl_ltv_free(&L);
		if (code != DL_OK)
			dl_err_prefix(&e, "delta0 = %g deg, Omega = %g rad/s", d0, W);
		if (o.progress)
			fprintf(stderr, "%s: point %ld of %ld\n", prog, i + 1, o.points);
	}
	if (code == DL_OK)
		dl_writer_comment(w, "time per point: system %.3g s, integration %.3g s, eigen %.3g s", t_build / o.points,
		                  t_integ / o.points, t_eig / o.points);
	else
		dl_writer_comment(w, "FAILED: %s", e.msg);
out:
	code = dl_writer_finish(w, code, &e);
	if (code != DL_OK)
		dl_err_print(prog, &e);
	dl_params_free(&par);
	return code;
}
