/* linearize: the periodic linear (LTV) model of a system, sampled over one
 * period, as a stream for fourier-approx, floquet and harmonic-balance.
 *
 * Synopsis
 *   linearize --model mathieu [--set a=A] [--set q=Q] [--set c=C] [options]
 *   linearize --model 2dof|3dof [-p FILE]... [--set key=value]...
 *             --omega RAD_S [--torque NM] [options]
 *   options: [--samples N] [--digits N] [-o FILE]
 *
 * The maths (docs/ltv-format.md, docs/floquet.md, model.md section 5)
 *   mathieu   y'' + c y' + (a - 2 q cos 2t) y = 0: M = 1, C = c,
 *             K = a - 2 q cos 2t, f = 0; base frequency omega = 2, T = pi.
 *   2dof/3dof the driveline linearised about the steady spin
 *             q0(t) = (Omega t, delta0, twist0) under a constant drive torque
 *             Tm (default the mean load torque Dg Omega - T_Lc):
 *             M(t) x'' + C(t) x' + K(t) x = f(t), x = q - q0(t), with the
 *             exact Jacobians of the model's residual (lib/model.h):
 *             M = dr/dqdd, C = dr/dqd, K = dr/dq, f = -r(q0).
 *             Base frequency omega = 2 Omega, period T = pi / Omega.
 *
 * Output: the "samples" form of docs/ltv-format.md, N records (default 64)
 * at t_j = j T / N, j = 0..N-1:
 *   t[s] M_i_j C_i_j K_i_j (row-major, i, j = 1..n) f_i
 * units kg m^2, N m s/rad, N m/rad, N m for the driveline (all coordinates
 * are angles), 1 for Mathieu.  Header: every parameter, omega, period, and
 * "fixed_multipliers" (theory's multipliers, checked by floquet).
 *
 * Example
 *   linearize --model mathieu --set a=1 --set q=0.5 --set c=0.1 \
 *     | fourier-approx --order 4 | floquet
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ltv.h"
#include "model.h"
#include "drive_ltv.h"
#include "cli.h"
#include "num.h"
#include "params.h"
#include "setup.h"
#include "stream.h"

static const char *prog = "linearize";

typedef struct {
	dl_setup setup;          /* --model, -p, --set (driveline and mathieu alike) */
	double omega, torque;
	int have_omega, have_torque;
	int orbit;               /* --about orbit: linearise about the periodic orbit */
	long samples;
	int digits;
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: %s --model mathieu|2dof|3dof [options]\n"
	        "The periodic linear model M(t)x'' + C(t)x' + K(t)x = f(t), sampled over one period.\n\n"
	        "  --model NAME            mathieu, 2dof or 3dof (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter (mathieu: a, q, c)\n"
	        "  --omega RAD_S           driveline: steady input speed Omega [rad/s] (required)\n"
	        "  --torque NM             driveline: drive torque (default Dg*Omega - T_Lc, the mean load)\n"
	        "  --about steady|orbit    driveline: linearise about the steady spin q0 = (Omega t, delta0, phi0)\n"
	        "                          (default, the seed's) or about the exact periodic orbit at mean speed\n"
	        "                          Omega, whose sustaining torque is found too (no --torque)\n"
	        "  --samples N             records per period (default 64, >= 2)\n"
	        "  --digits N              significant digits (default 17: round trip)\n"
	        "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	        "  -h, --help              this text\n"
	        "  --version               version\n\n"
	        "Example: %s --model mathieu --set a=1 --set q=0.5 | fourier-approx --order 4 | floquet\n",
	        prog, prog);
}

enum { O_FIRST = 256, O_OMEGA, O_TORQUE, O_SAMPLES, O_DIGITS, O_VERSION, O_ABOUT };

static int parse(int argc, char **argv, options *o)
{
	static const struct option lo[] = {
		DL_SETUP_LONGOPTS,                            {"omega", required_argument, 0, O_OMEGA},
		{"torque", required_argument, 0, O_TORQUE},   {"samples", required_argument, 0, O_SAMPLES},
		{"digits", required_argument, 0, O_DIGITS},   {"output", required_argument, 0, 'o'},
		{"help", no_argument, 0, 'h'},                {"version", no_argument, 0, O_VERSION},
		{"about", required_argument, 0, O_ABOUT},     {0, 0, 0, 0}};
	int c, bad = 0;
	long l;

	memset(o, 0, sizeof *o);
	o->samples = 64;
	o->digits = 17;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":p:s:o:h", lo, NULL)) != -1) {
		if (dl_setup_option(&o->setup, c, optarg, prog, &bad))
			continue;
		switch (c) {
		case O_OMEGA:
			if (dl_parse_double(optarg, &o->omega) != 0 || !(o->omega > 0))
				fprintf(stderr, "%s: --omega %s: want a positive speed in rad/s\n", prog, optarg), bad = 1;
			o->have_omega = 1;
			break;
		case O_TORQUE:
			if (dl_parse_double(optarg, &o->torque) != 0)
				fprintf(stderr, "%s: --torque %s: not a number\n", prog, optarg), bad = 1;
			o->have_torque = 1;
			break;
		case O_SAMPLES:
			if (dl_parse_long(optarg, &l) != 0 || l < 2 || l > 1 << 20)
				fprintf(stderr, "%s: --samples %s: want an integer 2..1048576\n", prog, optarg), bad = 1;
			else
				o->samples = l;
			break;
		case O_DIGITS: dl_cli_digits(prog, optarg, &o->digits, &bad); break;
		case O_ABOUT:
			if (strcmp(optarg, "steady") == 0)
				o->orbit = 0;
			else if (strcmp(optarg, "orbit") == 0)
				o->orbit = 1;
			else
				fprintf(stderr, "%s: --about %s: want steady or orbit\n", prog, optarg), bad = 1;
			break;
		case 'o': o->out = optarg; break;
		case 'h': usage(stdout); exit(0);
		case O_VERSION: printf("%s %s\n", prog, DL_VERSION); exit(0);
		case ':': fprintf(stderr, "%s: option %s needs a value\n", prog, argv[optind - 1]); bad = 1; break;
		default: fprintf(stderr, "%s: unknown option %s\n", prog, argv[optind - 1]); bad = 1; break;
		}
	}
	if (optind < argc)
		fprintf(stderr, "%s: unexpected argument '%s'\n", prog, argv[optind]), bad = 1;
	if (!o->setup.model)
		o->setup.model = "3dof";
	if (strcmp(o->setup.model, "mathieu") == 0) {
		if (o->have_omega || o->have_torque || o->orbit)
			fprintf(stderr, "%s: --omega and --torque are for the driveline models, not mathieu\n", prog), bad = 1;
	} else if (!dl_model_find(o->setup.model)) {
		fprintf(stderr, "%s: --model %s: unknown model (mathieu, 2dof, 3dof)\n", prog, o->setup.model);
		bad = 1;
	} else if (!o->have_omega) {
		fprintf(stderr, "%s: --model %s needs --omega RAD_S (the steady input speed)\n", prog, o->setup.model);
		bad = 1;
	}
	if (bad)
		fprintf(stderr, "%s: try '%s --help'\n", prog, prog);
	return bad ? DL_EUSAGE : DL_OK;
}

/* ---- Mathieu ---- */

static int mathieu(const options *o, dl_ltv *L, dl_writer *w, dl_err *e)
{
	dl_params p;
	int code;
	double a, q, c;

	if ((code = dl_params_init(&p, dl_ltv_mathieu_spec, dl_ltv_mathieu_nparams, e)) != DL_OK)
		return code;
	for (int i = 0; i < o->setup.npfile && code == DL_OK; i++)
		code = dl_params_load(&p, o->setup.pfile[i], e);
	for (int i = 0; i < o->setup.nset && code == DL_OK; i++)
		code = dl_params_set_arg(&p, o->setup.set[i], e);
	if (code != DL_OK)
		goto out;
	a = dl_params_get(&p, "a");
	q = dl_params_get(&p, "q");
	c = dl_params_get(&p, "c");
	if ((code = dl_ltv_mathieu(L, a, q, c, e)) != DL_OK || (code = dl_ltv_alloc_samples(L, (int)o->samples, e)) != DL_OK)
		goto out;
	dl_ltv_sample_fourier(L);
	dl_writer_meta(w, "model", "mathieu");
	dl_writer_meta(w, "equation", "y'' + c y' + (a - 2 q cos 2t) y = 0");
	dl_writer_meta_double(w, "a", a);
	dl_writer_meta_double(w, "q", q);
	dl_writer_meta_double(w, "c", c);
out:
	dl_params_free(&p);
	return code;
}

/* ---- driveline ---- */

static int driveline(const options *o, dl_ltv *L, dl_writer *w, dl_err *e)
{
	dl_params p;
	dl_model m;
	dl_drive_ltv_info d;
	int code;

	if ((code = dl_setup_model(&o->setup, &p, &m, e)) != DL_OK)
		return code;
	if ((code = dl_drive_ltv(&m, o->omega, o->have_torque ? o->torque : NAN, o->orbit, (int)o->samples, L, &d, e)) !=
	    DL_OK)
		goto out;
	dl_setup_write_header(w, &p, &m);
	dl_writer_meta_double(w, "Omega", o->omega);
	dl_writer_meta_double(w, "torque", d.Tm);
	dl_writer_meta(w, "about", "%s", o->orbit ? "orbit" : "steady");
	if (o->orbit) {
		dl_writer_meta(w, "torque_from", "the periodic orbit at mean speed Omega (shooting)");
		dl_writer_meta(w, "orbit_iterations", "%d", d.orbit_iterations);
		dl_writer_meta_double(w, "orbit_scaled_residual", d.orbit_residual);
		dl_writer_meta_double(w, "orbit_max_equation_residual", d.max_eq_residual);
	} else
		dl_writer_meta(w, "torque_from", "%s", o->have_torque ? "--torque" : "Dg*Omega - T_Lc (mean load)");
	{
		char coords[64] = "";
		for (int i = 0; i < m.def->ndof; i++)
			snprintf(coords + strlen(coords), sizeof coords - strlen(coords), "%s%s", i ? " " : "", m.def->coord[i]);
		dl_writer_meta(w, "coordinates", "%s", coords);
	}
	dl_writer_meta(w, "fixed_multipliers", "1");   /* rigid-body rotation of the free input shaft */
out:
	dl_params_free(&p);
	return code;
}

int main(int argc, char **argv)
{
	options o;
	dl_err e = {0};
	dl_ltv L;
	dl_writer *w = NULL;
	int code;

	memset(&L, 0, sizeof L);
	if ((code = parse(argc, argv, &o)) != DL_OK)
		return code;
	if (!(w = dl_writer_open_tool(o.out, o.digits, prog, DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	if (strcmp(o.setup.model, "mathieu") == 0)
		code = mathieu(&o, &L, w, &e);
	else
		code = driveline(&o, &L, w, &e);
	if (code == DL_OK)
		code = dl_ltv_write(w, &L, "samples", &e);
out:
	code = dl_writer_finish(w, code, &e);
	if (code != DL_OK)
		dl_err_print(prog, &e);
	dl_ltv_free(&L);
	return code;
}
