/* smc-design: the hybrid sliding-mode / LQR controller of the seed (ch. 5,
 * 7.5) designed on a periodic linear model with an input.
 *
 * Synopsis
 *   smc-design [--q LIST] [--r R | --q-state LIST] [--outputs LIST] [--surface state|output] [--omega-range LO:HI]
 *              [--omega-points N] [--sigma S] [--eps E] [--gamma G]
 *              [--delta-hat0 D] [--times N] [--digits N] [-o FILE] [FILE]
 *
 * The maths (docs/smc.md; lib/smc.h, lib/smc_ltv.h)
 *   x = (q - q0, q' - q0'), x' = A x + B_N u + H(t) x + dB_N(t) u + F_N(t):
 *   A, B_N from the mean coefficients, M(t)^-1 exact.  Regular form by QR
 *   (T B_N = [0; B2]), LQR on the reduced pair (A11, A12) with Q =
 *   diag(--q), R = diag(--r) (defaults I), or from weights on the full
 *   state, Q_x = diag(--q-state) (lib/smc.h dl_smc_design_state), S =
 *   B2^-1 [K I] T (S B_N = I).
 *   Law (the seed's 5.40; simulate --drive smc|smc-dc):
 *     u = -lambda s - k sat(s / eps),  s = S x,  k = (alpha1 + alpha2 dhat) / L + sigma,
 *     dhat' = gamma max(|s| - eps, 0)  (the adaptive bound, a state)
 *   with alpha1 = max |S F_N|, alpha2 = max ||S (A + H) - lambda (1 + S dB_N) S||,
 *   L = min (1 + S dB_N) over the period and the design speeds
 *   (--omega-range: each speed linearised again from the stream header's
 *   model).  Closed loop in the layer with the smallest gain k_min (dhat =
 *   dhat0), u = -(lambda + k_min / eps) s, at each speed: Floquet
 *   multipliers (lib/floquet.h), stable when max |mu| < 1.
 *   Output check for y = C x (--outputs; default the seed's sensors, the
 *   input angle and speed and the lateral angle and rate): rank C B_N,
 *   invariant zeros, S = G C; --surface output designs s = G y on the
 *   outputs instead (lib/smc.h dl_smc_output_design).
 *
 * Output: the design stream (docs/smc.md): header keys design = smc, the
 * matrices (row-major lists) smc.A, smc.B_N, smc.T, smc.K, smc.S, smc.SA,
 * smc.poles, the bounds reach.*, the output check output.*, then one row
 * per design speed:
 *   Omega alpha1 alpha2 L xi_max h_unmatched f_unmatched max_abs_mu max_re_lambda stable
 *
 * Example
 *   linearize -p datasets/params/supercritical.par --omega 300 --drive torque \
 *     | smc-design --omega-range 100:400 > design.txt
 *   simulate -p datasets/params/supercritical.par --drive smc --design design.txt
 */
#include "smc_ltv.h"   /* before <complex.h>: integ.h names a parameter I */

#include <complex.h>
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "ltv.h"
#include "num.h"
#include "stream.h"

#define MAXL 16

typedef struct {
	dl_smc_ltv_opts so;
	double q[MAXL], r[MAXL], qx[MAXL], lo, hi, gamma, omegas[64], C[MAXL * MAXL];
	int nq, nr, nqx, npoints, have_range, digits;
	const char *outputs, *in, *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: smc-design [options] [FILE]\n"
	        "Sliding-mode / LQR design on a periodic linear model with an input (linearize --drive).\n\n"
	        "  --q LIST                diagonal of the reduced LQR's Q, one value or nx - m (default 1)\n"
	        "  --r R                   its R (default 1)\n"
	        "  --q-state LIST          instead, weights on the full state x = (q - q0, q' - q0'), one value or\n"
	        "                          2 ndof (phi, delta, twist, then their rates); the rates the input drives\n"
	        "                          need weights > 0\n"
	        "  --outputs LIST          measured states for the output-feedback check, of phi, dphi, delta,\n"
	        "                          ddelta, twist, dtwist (default phi,dphi,delta,ddelta: the seed's)\n"
	        "  --surface state|output  the LQR's full-state surface (default), or s = G y designed on the\n"
	        "                          outputs (needs rank C B_N = m and stable invariant zeros)\n"
	        "  --omega-range LO:HI     design speeds for the bounds and the Floquet check [rad/s]\n"
	        "                          (default: the stream's own speed)\n"
	        "  --omega-points N        speeds in the range, equispaced (default 5)\n"
	        "  --lambda L              linear gain of the law on s (default 1, the seed's)\n"
	        "  --sigma S               reaching margin in the input's unit (default 1)\n"
	        "  --eps E                 boundary-layer width of sat(s/eps) (default 1, the seed's sat(s))\n"
	        "  --gamma G               adaptation rate of the bound dhat' = G max(|s| - eps, 0) (default 1)\n"
	        "  --delta-hat0 D          initial bound dhat(0) on |x| (default 0)\n"
	        "  --times N               times per period for the bounds (default 64)\n"
	        "  --digits N              significant digits (default 17)\n"
	        "  -o, --output FILE       write FILE instead of stdout\n"
	        "  -h, --help, --version\n"
	        "Example: linearize -p datasets/params/supercritical.par --omega 300 --drive torque | smc-design\n");
}

enum { O_Q = 256, O_R, O_QX, O_SURFACE, O_OUTPUTS, O_RANGE, O_POINTS, O_SIGMA, O_EPS, O_GAMMA, O_DHAT, O_TIMES, O_DIGITS, O_LAMBDA };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	switch (c) {
	case O_Q: return dl_cli_list("q", arg, 0, o->q, MAXL, &o->nq, e) == 0 ? 1 : -1;
	case O_R: return dl_cli_list("r", arg, 0, o->r, MAXL, &o->nr, e) == 0 ? 1 : -1;
	case O_QX: return dl_cli_list("q-state", arg, 0, o->qx, MAXL, &o->nqx, e) == 0 ? 1 : -1;
	case O_OUTPUTS: o->outputs = arg; return 1;
	case O_SURFACE: {
		static const char *const surf[] = {"state", "output", NULL};
		return dl_cli_choice("surface", arg, surf, &o->so.output_surface, e) == 0 ? 1 : -1;
	}
	case O_RANGE: return (o->have_range = dl_cli_interval("omega-range", arg, 0, &o->lo, &o->hi, e) == 0) ? 1 : -1;
	case O_POINTS: return dl_cli_int("omega-points", arg, 1, 64, &o->npoints, e) == 0 ? 1 : -1;
	case O_SIGMA: return dl_cli_positive("sigma", arg, &o->so.sigma, 1, e) == 0 ? 1 : -1;
	case O_EPS: return dl_cli_positive("eps", arg, &o->so.eps, 1, e) == 0 ? 1 : -1;
	case O_LAMBDA: return dl_cli_positive("lambda", arg, &o->so.lambda, 0, e) == 0 ? 1 : -1;
	case O_GAMMA: return dl_cli_positive("gamma", arg, &o->gamma, 0, e) == 0 ? 1 : -1;
	case O_DHAT: return dl_cli_positive("delta-hat0", arg, &o->so.delta_hat0, 0, e) == 0 ? 1 : -1;
	case O_TIMES: return dl_cli_int("times", arg, 2, 1 << 16, &o->so.nt, e) == 0 ? 1 : -1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END:
		if (o->nqx && (o->nq || o->nr))
			return dl_err_set(e, DL_EUSAGE, "--q-state weighs the full state: it excludes --q and --r"), -1;
		return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	{"q", 1, 0, O_Q}, {"r", 1, 0, O_R}, {"q-state", 1, 0, O_QX}, {"surface", 1, 0, O_SURFACE}, {"outputs", 1, 0, O_OUTPUTS}, {"omega-range", 1, 0, O_RANGE},
	{"omega-points", 1, 0, O_POINTS}, {"sigma", 1, 0, O_SIGMA}, {"eps", 1, 0, O_EPS}, {"gamma", 1, 0, O_GAMMA}, {"lambda", 1, 0, O_LAMBDA},
	{"delta-hat0", 1, 0, O_DHAT}, {"times", 1, 0, O_TIMES}, {"digits", 1, 0, O_DIGITS}, {"output", 1, 0, 'o'},
	DL_CLI_LONGOPTS, {0, 0, 0, 0}};

static void write_design(dl_writer *w, const options *o, const dl_ltv *L, const dl_smc_ltv_design *D)
{
	const dl_smc *d = &D->d;
	double pr[2 * 2 * DL_LTV_MAXDOF];
	int nx = D->nx, m = D->m, r = nx - m;
	dl_writer_meta_from(w, L->hdr, "in.");
	dl_writer_meta(w, "design", "smc");
	dl_writer_meta(w, "ndof", "%d", D->n);
	dl_writer_meta(w, "nstate", "%d", nx);
	dl_writer_meta(w, "ninputs", "%d", m);
	dl_writer_meta_double(w, "Omega", o->so.Omega);
	dl_writer_meta(w, "state", "x = (q - q0(t), q' - q0'(t)), q0 = (phi_ref(t), delta0(t), twist0) (docs/smc.md)");
	dl_writer_meta_matrix(w, "smc.A", nx, nx, D->A);
	dl_writer_meta_matrix(w, "smc.B_N", nx, m, D->B);
	dl_writer_meta_matrix(w, "smc.F0", nx, 1, D->F0);
	dl_writer_meta_matrix(w, "smc.T", nx, nx, d->T);
	dl_writer_meta_matrix(w, "smc.B2", m, m, d->B2);
	dl_writer_meta_matrix(w, "smc.K", m, r, d->K);
	dl_writer_meta_matrix(w, "smc.S", m, nx, d->S);
	dl_writer_meta_matrix(w, "smc.SA", m, nx, D->SA);
	for (int i = 0; i < r; i++) {
		pr[i] = creal(d->poles[i]);  /* column-major r x 2: (re, im) rows */
		pr[i + r] = cimag(d->poles[i]);
	}
	dl_writer_meta_matrix(w, "smc.poles", r, 2, pr);  /* (re, im) per row */
	if (o->nqx)
		dl_writer_meta_matrix(w, "smc.Qx_diag", 1, nx, o->qx);
	else {
		for (int i = 0; i < r; i++)
			pr[i] = o->nq ? o->q[i] : 1;
		dl_writer_meta_matrix(w, "smc.Q_diag", 1, r, pr);
		for (int i = 0; i < m; i++)
			pr[i] = o->nr ? o->r[i] : 1;
		dl_writer_meta_matrix(w, "smc.R_diag", 1, m, pr);
	}
	dl_writer_meta_double(w, "smc.max_re_pole", d->max_re_pole);
	dl_writer_meta_double(w, "smc.tb_err", d->tb_err);
	dl_writer_meta_double(w, "smc.sb_err", d->sb_err);
	dl_writer_meta_double(w, "smc.care_residual", d->care.residual);
	dl_writer_meta_double(w, "reach.alpha1", D->alpha1);
	dl_writer_meta_double(w, "reach.alpha2", D->alpha2);
	dl_writer_meta_double(w, "reach.L", D->L);
	dl_writer_meta_double(w, "reach.sigma", o->so.sigma);
	dl_writer_meta_double(w, "reach.eps", o->so.eps);
	dl_writer_meta_double(w, "reach.gamma", o->gamma);
	dl_writer_meta_double(w, "reach.delta_hat0", o->so.delta_hat0);
	dl_writer_meta_double(w, "reach.lambda", o->so.lambda);
	dl_writer_meta_double(w, "reach.k_min", D->k_min);
	dl_writer_meta(w, "reach.law", "u = -lambda s - k sat(s/eps), k = (alpha1 + alpha2 dhat)/L + sigma, "
	               "dhat' = gamma max(|s| - eps, 0)");
	dl_writer_meta(w, "surface", "%s", o->so.output_surface ? "output: s = G y, designed on the outputs"
	                                                        : "state: s = S x from the reduced LQR");
	dl_writer_meta(w, "output.names", "%s", o->outputs ? o->outputs : dl_smc_ltv_default_outputs(D->n));
	dl_writer_meta(w, "output.status", "%s", D->of.status == DL_SMC_OF_OK ? "ok" : "fails");
	dl_writer_meta(w, "output.check", "%s", D->of.msg);
	if (D->of.G)
		dl_writer_meta_matrix(w, "output.G", m, D->of.p, D->of.G);
	dl_writer_meta(w, "closed_loop", "u = -(lambda + k_min/eps) s on each design speed's system: Floquet");
	dl_writer_meta_double(w, "closed_loop.max_abs_mu", D->max_abs_mu);
	dl_writer_meta(w, "closed_loop.stable", "%s", D->max_abs_mu < 1 ? "yes" : "NO");
	dl_writer_columns(w, "Omega[rad/s] alpha1 alpha2 L xi_max h_unmatched f_unmatched max_abs_mu max_re_lambda[1/s] "
	                  "stable");
	for (int k = 0; k < D->nspeed; k++) {
		const dl_smc_ltv_speed *sp = &D->speed[k];
		double row[10] = {sp->Omega, sp->b.alpha1, sp->b.alpha2, sp->b.L, sp->b.xi_max, sp->b.h_unmatched,
		                  sp->b.f_unmatched, sp->max_abs_mu, sp->max_re_lambda, sp->max_abs_mu < 1};
		dl_writer_row(w, row, 10);
	}
}

int main(int argc, char **argv)
{
	options o = {.npoints = 5, .gamma = 1, .digits = 17};
	const dl_cli_def cli = {"o:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_ltv L = {0};
	dl_writer *w = NULL;
	dl_smc_ltv_design D = {0};
	int code, r;

	dl_cli_init("smc-design");
	o.so.sigma = 1;
	o.so.eps = 1;
	o.so.lambda = 1;
	o.so.nt = 64;
	dl_floquet_opts_default(&o.so.fo);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_ltv_read(o.in, &L, &e)) != DL_OK)
		goto out;
	r = 2 * L.n - L.m;
	if (L.m < 1) {
		code = dl_err_set(&e, DL_EDATA, "%s: the system has no input (no columns B_i_j): make it with linearize "
		                  "--drive torque|dc", dl_reader_name(L.hdr));
		goto out;
	}
	if ((o.nq != 0 && o.nq != 1 && o.nq != r) || (o.nr > 1 && o.nr != L.m) || r > MAXL) {
		code = dl_err_set(&e, DL_EUSAGE, "--q has %d values, --r %d: want 1 or %d, 1 or %d", o.nq, o.nr, r, L.m);
		goto out;
	}
	for (int i = o.nq; o.nq == 1 && i < r; i++)
		o.q[i] = o.q[0];
	if (o.nqx != 0 && o.nqx != 1 && o.nqx != 2 * L.n) {
		code = dl_err_set(&e, DL_EUSAGE, "--q-state has %d values: want 1 or %d (the states of this %d-dof model)", o.nqx,
		                  2 * L.n, L.n);
		goto out;
	}
	for (int i = o.nqx; o.nqx == 1 && i < 2 * L.n; i++)
		o.qx[i] = o.qx[0];
	o.so.qx = o.nqx ? o.qx : NULL;
	o.so.q = o.nq ? o.q : NULL;
	o.so.r = o.nr ? o.r : NULL;
	{
		const char *om = dl_smc_meta(L.hdr, "Omega");
		if (!om || dl_parse_double(om, &o.so.Omega) != 0 || !(o.so.Omega > 0)) {
			code = dl_err_set(&e, DL_EDATA, "%s: header has no speed Omega > 0 (a stream of linearize)",
			                  dl_reader_name(L.hdr));
			goto out;
		}
	}
	if (o.have_range)
		for (int k = 0; k < o.npoints; k++)
			o.omegas[k] = o.npoints == 1 ? o.lo : o.lo + (o.hi - o.lo) * k / (o.npoints - 1);
	o.so.omegas = o.omegas;
	o.so.nomega = o.have_range ? o.npoints : 0;
	o.so.C = o.C;
	if ((code = dl_smc_ltv_outputs(&L, o.outputs, o.C, MAXL, &o.so.p, &e)) != DL_OK ||
	    (code = dl_smc_ltv_design_run(&L, &o.so, &D, &e)) != DL_OK)
		goto out;
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	write_design(w, &o, &L, &D);
	if (D.of.status != DL_SMC_OF_OK)
		fprintf(stderr, "smc-design: output feedback: %s\n", D.of.msg);
	if (!(D.max_abs_mu < 1))
		fprintf(stderr, "smc-design: the closed loop is NOT stable at every design speed: max |mu| = %.6g\n",
		        D.max_abs_mu);
out:
	code = dl_cli_exit(w, code, &e);
	dl_smc_ltv_design_free(&D);
	dl_ltv_free(&L);
	return code;
}
