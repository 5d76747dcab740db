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
 *             --drive torque|dc adds the input: M x'' + C x' + K x = f + B u,
 *             B = e_phi for the torque's deviation u, or for the motor's
 *             voltage deviation B = (k_t/R_a) e_phi with the back-EMF
 *             damping k_t k_b/R_a + b_m in C_11 (seed eqs. 7.17, 7.19);
 *             header input_ref = the reference input (torque or V0).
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
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "drive_ltv.h"
#include "ltv.h"
#include "model.h"
#include "params.h"
#include "setup.h"
#include "stream.h"

typedef struct {
	dl_setup setup;          /* --model, -p, --set (driveline and mathieu alike) */
	double omega, torque;
	int have_omega, have_torque;
	int mathieu;             /* --model mathieu */
	int orbit;               /* --about orbit: linearise about the periodic orbit */
	int samples, digits;
	const dl_drive_def *drive;  /* --drive torque|dc: the input matrix B; NULL: none */
	const char *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: linearize --model mathieu|2dof|3dof [options]\n"
	        "The periodic linear model M(t)x'' + C(t)x' + K(t)x = f(t), sampled over one period.\n\n"
	        "  --model NAME            mathieu, 2dof or 3dof (default 3dof)\n"
	        "  -p, --params FILE       parameter file (several stack, later wins)\n"
	        "  -s, --set KEY=VALUE     override one parameter (mathieu: a, q, c)\n"
	        "  --omega RAD_S           driveline: steady input speed Omega [rad/s] (required)\n"
	        "  --torque NM             driveline: drive torque (default Dg*Omega - T_Lc, the mean load)\n"
	        "  --about steady|orbit    driveline: linearise about the steady spin q0 = (Omega t, delta0, phi0)\n"
	        "                          (default, the seed's) or about the exact periodic orbit at mean speed\n"
	        "                          Omega, whose sustaining torque is found too (no --torque)\n"
	        "  --drive torque|dc       driveline: write the input matrix B (columns B_i_j): torque, B = e_phi;\n"
	        "                          dc, the motor's voltage (keys motor_*), B = k_t/R_a e_phi and its\n"
	        "                          damping k_t k_b/R_a + b_m in C_11 (default: no input)\n"
	        "  --samples N             records per period (default 64, >= 2)\n"
	        "  --digits N              significant digits (default 17: round trip)\n"
	        "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	        "  -h, --help              this text\n"
	        "  --version               version\n\n"
	        "Example: linearize --model mathieu --set a=1 --set q=0.5 | fourier-approx --order 4 | floquet\n");
}

enum { O_OMEGA = 256, O_TORQUE, O_SAMPLES, O_DIGITS, O_ABOUT, O_DRIVE };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	int r;
	if ((r = dl_setup_option(&o->setup, c, arg, e)))
		return r;
	switch (c) {
	case O_OMEGA: o->have_omega = 1; return dl_cli_positive("omega", arg, &o->omega, 1, e) == 0 ? 1 : -1;
	case O_TORQUE: o->have_torque = 1; return dl_cli_double("torque", arg, &o->torque, e) == 0 ? 1 : -1;
	case O_SAMPLES: return dl_cli_int("samples", arg, 2, 1 << 20, &o->samples, e) == 0 ? 1 : -1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_ABOUT: return dl_cli_choice("about", arg, dl_drive_about_names, &o->orbit, e) == 0 ? 1 : -1;
	case O_DRIVE:
		if (!(o->drive = dl_drive_find(arg)) ||
		    (o->drive->id != DL_DRIVE_TORQUE && o->drive->id != DL_DRIVE_DC))
			return dl_err_set(e, DL_EUSAGE, "--drive %s: want torque or dc (the input of the periodic model)", arg), -1;
		o->setup.drive = o->drive;
		return 1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END:
		if (!o->setup.model)
			o->setup.model = "3dof";
		o->mathieu = strcmp(o->setup.model, "mathieu") == 0;
		if (o->mathieu && (o->have_omega || o->have_torque || o->orbit))
			return dl_err_set(e, DL_EUSAGE, "--omega, --torque and --about are for the driveline models, not mathieu"), -1;
		if (!o->mathieu && !dl_model_find(o->setup.model))
			return dl_err_set(e, DL_EUSAGE, "--model %s: unknown model (mathieu, 2dof, 3dof)", o->setup.model), -1;
		if (!o->mathieu && !o->have_omega)
			return dl_err_set(e, DL_EUSAGE, "--model %s needs --omega RAD_S (the steady input speed)", o->setup.model), -1;
		if (o->mathieu && o->drive)
			return dl_err_set(e, DL_EUSAGE, "--drive is for the driveline models, not mathieu"), -1;
		if (o->orbit && o->drive && o->drive->id == DL_DRIVE_DC)
			return dl_err_set(e, DL_EUSAGE, "--drive dc linearises about the steady spin only (not --about orbit)"), -1;
		if (o->orbit && o->have_torque)
			return dl_err_set(e, DL_EUSAGE, "--about orbit finds the torque, it is not given (drop --torque)"), -1;
		return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	DL_SETUP_LONGOPTS, {"omega", 1, 0, O_OMEGA}, {"torque", 1, 0, O_TORQUE}, {"samples", 1, 0, O_SAMPLES},
	{"digits", 1, 0, O_DIGITS}, {"output", 1, 0, 'o'}, {"about", 1, 0, O_ABOUT}, {"drive", 1, 0, O_DRIVE}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};
static const dl_cli_def cli = {"p:s:o:", longopts, usage, 0, 0, NULL, NULL};

/* The output, opened once the system is built: a failure before leaves
 * no stream behind. */
static int open_out(const options *o, dl_writer **w, dl_err *e)
{
	return (*w = dl_writer_open_tool(o->out, o->digits, dl_prog(), DL_VERSION, e)) ? DL_OK : e->code;
}

/* ---- Mathieu ---- */

static int mathieu(const options *o, dl_ltv *L, dl_writer **wp, dl_err *e)
{
	dl_writer *w;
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
	if ((code = dl_ltv_mathieu(L, a, q, c, e)) != DL_OK ||
	    (code = dl_ltv_alloc_samples(L, o->samples, e)) != DL_OK || (code = open_out(o, wp, e)) != DL_OK)
		goto out;
	dl_ltv_sample_fourier(L);
	w = *wp;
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

static int driveline(const options *o, dl_ltv *L, dl_writer **wp, dl_err *e)
{
	dl_writer *w;
	dl_params p;
	dl_model m;
	dl_drive_ltv_info d;
	dl_drive dr;
	int code;

	if ((code = dl_setup_model(&o->setup, &p, &m, e)) != DL_OK)
		return code;
	/* the drive first: a motor's rotor inertia joins J1 */
	if (o->drive && (code = dl_drive_init(&dr, o->drive, &p, &m, 0, 0, 0, INFINITY, e)) != DL_OK)
		goto out;
	if ((code = dl_drive_ltv(&m, o->omega, o->have_torque ? o->torque : NAN, o->orbit, o->samples, L, &d, e)) !=
	    DL_OK || (o->drive && (code = dl_drive_ltv_input(&dr, L, e)) != DL_OK) || (code = open_out(o, wp, e)) != DL_OK)
		goto out;
	w = *wp;
	dl_setup_write_header(w, &p, &m);
	dl_writer_meta_double(w, "Omega", o->omega);
	dl_writer_meta_double(w, "torque", d.Tm);
	dl_writer_meta(w, "about", "%s", dl_drive_about_names[o->orbit]);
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
	if (o->drive) {
		dl_param_table t[2];
		int nt = dl_drive_param_tables(o->drive, t);
		dl_writer_meta(w, "drive", "%s", o->drive->name);
		/* the drive's keys (dl_setup_write_header leaves them to the drive): a design checks them */
		for (int k = 0; k < nt; k++)
			for (int j = 0; j < t[k].n; j++)
				dl_writer_meta_double(w, t[k].spec[j].key, dl_params_get(&p, t[k].spec[j].key));
		dl_writer_meta(w, "input", "%s", o->drive->id == DL_DRIVE_DC ? "Va - V0 [V]: the motor voltage's deviation"
		                                                            : "Tm - torque [N m]: the torque's deviation");
		dl_writer_meta_double(w, "input_ref", dl_drive_input_ref(&dr, d.Tm, o->omega));
		dl_writer_meta_double(w, "input_damping", dl_drive_input_damping(&dr));
	}
	dl_writer_meta(w, "fixed_multipliers", "1");   /* rigid-body rotation of the free input shaft */
out:
	dl_params_free(&p);
	return code;
}

int main(int argc, char **argv)
{
	options o = {.samples = 64, .digits = 17};
	dl_err e = {0};
	dl_ltv L = {0};
	dl_writer *w = NULL;
	int code;

	dl_cli_init("linearize");
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	code = o.mathieu ? mathieu(&o, &L, &w, &e) : driveline(&o, &L, &w, &e);
	if (code == DL_OK)
		code = dl_ltv_write(w, &L, "samples", &e);
	code = dl_cli_exit(w, code, &e);
	dl_ltv_free(&L);
	return code;
}
