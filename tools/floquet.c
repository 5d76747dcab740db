/* floquet: Floquet multipliers, exponents and natural frequencies of a
 * periodic linear system, with the consistency checks theory gives.
 *
 * Synopsis
 *   floquet [--scheme gauss|cvode] [--method cvode-adams|cvode-bdf|arkode-erk]
 *           [--rtol R] [--atol A]
 *           [--max-steps N] [--mode-samples N] [--fixed MU]...
 *           [--digits N] [-o FILE] [FILE]
 *
 * The maths (docs/floquet.md, lib/floquet.h)
 *   s = (x, x'), s' = A(t) s, A = [0 I; -M^-1 K  -M^-1 C], period T = 2 pi/w.
 *   Monodromy Phi(T): Phi' = A Phi, Phi(0) = I, all 2n columns together, by
 *   Gauss-Legendre collocation (order 6, steps doubled until the estimated
 *   error is below rtol; Richardson-extrapolated) or by CVODE (--scheme
 *   cvode, the reference), stopped exactly at T.  Multipliers mu = eig Phi(T)
 *   (LAPACK dgeev); exponents lambda = Log(mu)/T + i k w on the branch k
 *   whose Floquet mode's periodic part is dominated by its mean (column
 *   'dominance': that harmonic's energy share, 1 = pure); f_hz = Im lambda /
 *   2 pi.  Stable when every |mu| < 1; stability_margin = 1 - max |mu|.
 *   Checks in the header: Liouville, log|det Phi(T)| = int_0^T tr A dt
 *   (relative residual; a bound when a multiplier is unresolved), and for each multiplier theory fixes (header key
 *   fixed_multipliers of the input, e.g. the driveline's rigid-body 1, or
 *   --fixed MU) the distance of the nearest computed one.
 *
 * Input: either form of docs/ltv-format.md (linearize's samples, used by
 * trigonometric interpolation, or fourier-approx's coefficients).
 *
 * Output: one row per multiplier, sorted by im_lambda then re_lambda:
 *   re_mu im_mu abs_mu re_lambda[1/s] im_lambda[rad/s] f_hz[Hz] branch dominance
 *
 * Example
 *   linearize --model mathieu --set a=1 --set q=0.5 --set c=0.1 \
 *     | fourier-approx --order 4 | floquet
 */
#include "floquet.h"   /* before <complex.h>: integ.h names a parameter I */

#include <complex.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "ltv.h"
#include "num.h"
#include "stream.h"

#define MAX_FIXED 16

typedef struct {
	dl_floquet_opts fo;
	double fixed[MAX_FIXED];
	int nfixed, digits, timings;
	const char *in, *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: floquet [options] [FILE]\n"
	        "Floquet multipliers, exponents and natural frequencies of a periodic linear system.\n\n"
	        "  --scheme NAME           gauss (default: Gauss-Legendre, order 6) or cvode (the reference)\n"
	        "  --method NAME           cvode-adams (default), cvode-bdf, arkode-erk (implies --scheme cvode)\n"
	        "  --rtol R, --atol A      cvode's tolerances (default 1e-13, 1e-15); gauss: R bounds the\n"
	        "                          estimated relative error of Phi(T) (default 1e-12)\n"
	        "  --max-steps N           steps allowed between two mode samples (gauss: per period)\n"
	        "  --mode-samples N        samples of each mode's periodic part (power of 2, default 64)\n"
	        "  --fixed MU              a multiplier theory fixes: report its drift (repeatable;\n"
	        "                          the input's fixed_multipliers header adds to these)\n"
	        "  --digits N              significant digits (default 17: round trip)\n"
	        "  --timings               integration and eigen times on stderr\n"
	        "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	        "  -h, --help              this text\n"
	        "  --version               version\n\n"
	        "Reads FILE or stdin (linearize or fourier-approx streams).\n"
	        "Example: linearize --model mathieu --set a=1 --set q=0.5 | fourier-approx -n 4 | floquet\n");
}

enum { O_METHOD = 256, O_RTOL, O_ATOL, O_MAXSTEPS, O_MODES, O_FIXED, O_DIGITS, O_SCHEME, O_TIMINGS };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	long l;
	double d;
	int i;
	switch (c) {
	case O_SCHEME:
		if (dl_cli_choice("scheme", arg, dl_floquet_scheme_names, &i, e) != 0)
			return -1;
		o->fo.scheme = (dl_floquet_scheme)i;
		return 1;
	case O_METHOD:
		if (dl_integ_method_parse(arg, &o->fo.method) != 0)
			return dl_err_set(e, DL_EUSAGE, "--method %s: want cvode-adams, cvode-bdf or arkode-erk", arg), -1;
		o->fo.scheme = DL_FLOQ_CVODE;
		return 1;
	case O_RTOL:
	case O_ATOL:
		if (dl_parse_double(arg, &d) != 0 || !(d > 0) || d >= 1)
			return dl_err_set(e, DL_EUSAGE, "--%s %s: want a tolerance in (0, 1)", c == O_RTOL ? "rtol" : "atol",
			                  arg), -1;
		if (c == O_RTOL)
			o->fo.rtol = o->fo.tol = d;   /* each scheme reads its own */
		else
			o->fo.atol = d;
		return 1;
	case O_MAXSTEPS: return dl_cli_long("max-steps", arg, 1, LONG_MAX, &o->fo.max_steps, e) == 0 ? 1 : -1;
	case O_MODES:
		if (dl_parse_long(arg, &l) != 0 || l < 8 || l > 1 << 16 || (l & (l - 1)))
			return dl_err_set(e, DL_EUSAGE, "--mode-samples %s: want a power of 2 in 8..65536", arg), -1;
		o->fo.nsamp = (int)l;
		return 1;
	case O_FIXED:
		if (o->nfixed == MAX_FIXED)
			return dl_err_set(e, DL_EUSAGE, "--fixed: at most %d", MAX_FIXED), -1;
		if (dl_cli_double("fixed", arg, &d, e) != 0)
			return -1;
		o->fixed[o->nfixed++] = d;
		return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_TIMINGS: o->timings = 1; return 1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END: return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	{"scheme", 1, 0, O_SCHEME}, {"method", 1, 0, O_METHOD}, {"rtol", 1, 0, O_RTOL}, {"atol", 1, 0, O_ATOL}, {"max-steps", 1, 0, O_MAXSTEPS},
	{"mode-samples", 1, 0, O_MODES}, {"fixed", 1, 0, O_FIXED}, {"digits", 1, 0, O_DIGITS}, {"timings", 0, 0, O_TIMINGS}, {"output", 1, 0, 'o'},
	DL_CLI_LONGOPTS, {0, 0, 0, 0}};

int main(int argc, char **argv)
{
	options o = {.digits = 17};
	const dl_cli_def cli = {"o:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_ltv L = {0};
	dl_floquet F = {0};
	dl_writer *w = NULL;
	double fixed[MAX_FIXED], tolmu;
	int code, nfixed, nhdr;

	dl_cli_init("floquet");
	dl_floquet_opts_default(&o.fo);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_ltv_read(o.in, &L, &e)) != DL_OK)
		goto out;
	/* theory's multipliers: --fixed, then the input's */
	memcpy(fixed, o.fixed, o.nfixed * sizeof *fixed);
	if ((nhdr = dl_ltv_fixed_multipliers(&L, fixed + o.nfixed, MAX_FIXED - o.nfixed, &e)) < 0) {
		code = e.code;
		goto out;
	}
	nfixed = o.nfixed + nhdr;
	if ((code = dl_floquet_compute(&L, &o.fo, &F, &e)) != DL_OK) {
		dl_err_prefix(&e, "%s: monodromy over T = %.9g s", dl_reader_name(L.hdr), F.T);
		if (code == DL_ENUM && strstr(e.msg, "integrator ("))  /* not for a singular M(t) */
			snprintf(e.msg + strlen(e.msg), sizeof e.msg - strlen(e.msg), " (try --method cvode-bdf, --scheme gauss or a looser --rtol)");
		goto out;
	}
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_writer_meta_from(w, L.hdr, "in.");
	dl_writer_meta(w, "in.file", "%s", dl_reader_name(L.hdr));
	dl_writer_meta(w, "scheme", "%s", dl_floquet_scheme_name(o.fo.scheme));
	if (o.fo.scheme == DL_FLOQ_CVODE) {
		dl_writer_meta(w, "method", "%s", dl_integ_method_name(o.fo.method));
		dl_writer_meta_double(w, "rtol", o.fo.rtol);
		dl_writer_meta_double(w, "atol", o.fo.atol);
	} else
		dl_writer_meta_double(w, "rtol", o.fo.tol);
	dl_writer_meta(w, "mode_samples", "%d", o.fo.nsamp);
	dl_writer_meta(w, "ndof", "%d", F.n);
	dl_writer_meta_double(w, "omega", F.omega);
	dl_writer_meta_double(w, "period", F.T);
	dl_writer_meta(w, "integrator_steps", "%ld", F.stats.steps);
	dl_writer_meta(w, "integrator_rhs_evals", "%ld", F.stats.rhs_evals);
	dl_writer_comment(w, "Liouville: log|det Phi(T)| against int_0^T tr A dt (lib/floquet.h)");
	dl_writer_meta_double(w, "liouville_det", F.det);
	dl_writer_meta_double(w, "liouville_exp_int_trA", exp(F.trA_int));
	dl_writer_meta_double(w, "liouville_log_abs_det", F.log_det);
	dl_writer_meta_double(w, "liouville_int_trA", F.trA_int);
	dl_writer_meta(w, "liouville_unresolved", "%d", F.liouville_unresolved);
	dl_writer_meta_double(w, "liouville_rel_residual", F.liouville_rel);
	for (int i = 0; i < nfixed; i++) {
		int j = dl_floquet_nearest(&F, fixed[i]);
		char k[48];
		snprintf(k, sizeof k, "fixed_mu_%d", i + 1);
		dl_writer_meta_double(w, k, fixed[i]);
		snprintf(k, sizeof k, "fixed_mu_%d_drift", i + 1);
		dl_writer_meta_double(w, k, cabs(F.mu[j] - fixed[i]));
	}
	tolmu = F.mu_tol;   /* |mu| = 1 within what the Liouville residual says we can resolve */
	dl_writer_meta_double(w, "max_abs_mu", F.max_abs_mu);
	dl_writer_meta_double(w, "stability_margin", 1 - F.max_abs_mu);
	dl_writer_meta_double(w, "marginal_tolerance", tolmu);
	dl_writer_meta(w, "stable", "%s", F.max_abs_mu > 1 + tolmu ? "no" : F.max_abs_mu >= 1 - tolmu ? "marginal" : "yes");
	if (o.timings)  /* on stderr: identical runs give identical bytes */
		fprintf(stderr, "floquet: time: integration %.3g s, eigen and modes %.3g s\n", F.secs_integ, F.secs_eig);
	dl_writer_comment(w, "branch rule: lambda = Log(mu)/T + i branch omega, the branch whose mode's periodic part "
	                  "is dominated by its mean (dominance = energy share of that harmonic)");
	dl_writer_columns(w, "re_mu im_mu abs_mu re_lambda[1/s] im_lambda[rad/s] f_hz[Hz] branch dominance");
	for (int j = 0; j < F.n2; j++) {
		double row[8] = { creal(F.mu[j]), cimag(F.mu[j]), cabs(F.mu[j]), creal(F.lambda[j]), cimag(F.lambda[j]),
		                  cimag(F.lambda[j]) / (2 * M_PI), F.branch[j], F.dominance[j] };
		dl_writer_row(w, row, 8);
	}
out:
	code = dl_cli_exit(w, code, &e);
	dl_floquet_free(&F);
	dl_ltv_free(&L);
	return code;
}
