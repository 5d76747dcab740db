/* harmonic-balance: natural frequencies of a periodic linear system by
 * harmonic balance: the seed's single-harmonic form or Hill's method.
 *
 * Synopsis
 *   harmonic-balance [--harmonics H | --seed-form] [--all] [--compare HMAX]
 *                    [--digits N] [-o FILE] [FILE]
 *
 * The maths (docs/floquet.md, lib/hill.h)
 *   x = e^{lambda t} q(t), q on the basis 1, cos k w t, sin k w t (k <= H;
 *   --seed-form: cos w t, sin w t only, the seed's eqs. 4.20-4.26), Galerkin
 *   projection: (M_L lambda^2 + C_L lambda + K_L) Q = 0, linearised to a
 *   pencil of size 2 n (2H+1) (seed: 4n) and solved by LAPACK dggev
 *   (infinite eigenvalues flagged, never divided by beta ~ 0).  Physical
 *   eigenvalues: eigenvector dominated by harmonic 0 (k_dom = 0), floquet's
 *   branch rule; with --seed-form every finite one is printed and f_phys_hz
 *   = (Im lambda + k_dom w)/2 pi undoes the harmonic shift.  A warning says
 *   when H is too small (physical modes with weight > 1e-6 on |k| = H, or
 *   not 2n of them).  mu = exp(lambda T), as floquet's multipliers.
 *
 * Output: one row per eigenvalue, sorted by im_lambda:
 *   re_mu im_mu abs_mu re_lambda[1/s] im_lambda[rad/s] f_hz[Hz]
 *   k_dom central edge f_phys_hz[Hz]
 * With --compare HMAX: the convergence table against floquet instead,
 *   H pencil nphys max_abs_err[1/s] max_rel_err edge  (timings: --timings, on stderr)
 * (err: each Floquet exponent against the nearest physical Hill one).
 *
 * Example
 *   linearize --model mathieu --set a=4.5 --set q=1 | harmonic-balance --compare 10
 */
#include "floquet.h"   /* before <complex.h>: integ.h names a parameter I */

#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "hill.h"
#include "ltv.h"
#include "stream.h"

typedef struct {
	dl_hill_opts ho;
	int all, digits, haveH, timings;
	long compare;        /* > 0: convergence table up to H = compare - 1 */
	const char *in, *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: harmonic-balance [options] [FILE]\n"
	        "Natural frequencies of a periodic linear system by harmonic balance (Hill's method).\n\n"
	        "  -H, --harmonics H       harmonics 0..H (default 8)\n"
	        "  --seed-form             the seed's form: cos and sin of the base frequency only\n"
	        "  --all                   print every finite eigenvalue, not only the physical ones\n"
	        "  --compare HMAX          table of the error against floquet's exponents, H = 0..HMAX\n"
	        "  --digits N              significant digits (default 17: round trip)\n"
	        "  --timings               build and dggev times on stderr\n"
	        "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	        "  -h, --help              this text\n"
	        "  --version               version\n\n"
	        "Reads FILE or stdin (linearize or fourier-approx streams).\n"
	        "Example: linearize --model mathieu --set a=4.5 --set q=1 | harmonic-balance --compare 10\n");
}

enum { O_SEED = 256, O_ALL, O_COMPARE, O_DIGITS, O_TIMINGS };

/* Highest harmonic accepted, a cap against typos: the pencil has 2 n (2H + 1)
 * rows, 24006 for a 3-DOF system at H = 2000, hours of dggev. */
#define HMAX 2000

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	long l;
	switch (c) {
	case 'H': o->haveH = 1; return dl_cli_int("harmonics", arg, 0, HMAX, &o->ho.H, e) == 0 ? 1 : -1;
	case O_SEED: o->ho.seed_form = 1; return 1;
	case O_ALL: o->all = 1; return 1;
	case O_COMPARE:
		if (dl_cli_long("compare", arg, 0, HMAX, &l, e) != 0)
			return -1;
		o->compare = l + 1;   /* + 1: 0 means off */
		return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_TIMINGS: o->timings = 1; return 1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END:
		if (o->ho.seed_form && (o->haveH || o->compare))
			return dl_err_set(e, DL_EUSAGE, "--seed-form has no H: drop --harmonics and --compare"), -1;
		return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	{"harmonics", 1, 0, 'H'}, {"seed-form", 0, 0, O_SEED}, {"all", 0, 0, O_ALL}, {"compare", 1, 0, O_COMPARE},
	{"digits", 1, 0, O_DIGITS}, {"timings", 0, 0, O_TIMINGS}, {"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};

static void header(dl_writer *w, const dl_ltv *L)
{
	dl_writer_meta_from(w, L->hdr, "in.");
	dl_writer_meta(w, "in.file", "%s", dl_reader_name(L->hdr));
	dl_writer_meta(w, "ndof", "%d", L->n);
	dl_writer_meta_double(w, "omega", L->omega);
	dl_writer_meta_double(w, "period", dl_ltv_period(L));
}

static int eigenvalues(const options *o, const dl_ltv *L, dl_writer *w, dl_err *e)
{
	dl_hill R;
	double T = dl_ltv_period(L);
	int code = dl_hill_compute(L, &o->ho, &R, e);

	if (code != DL_OK) {
		dl_hill_free(&R);
		return code;
	}
	dl_writer_meta(w, "form", "%s", o->ho.seed_form ? "seed (cos, sin of omega t only)" : "hill");
	if (!o->ho.seed_form)
		dl_writer_meta(w, "harmonics", "%d", R.H);
	dl_writer_meta(w, "pencil_size", "%d", R.np);
	dl_writer_meta(w, "infinite_eigenvalues", "%d", R.ninf);
	dl_writer_meta(w, "physical", "%d", R.nphys);
	dl_writer_meta_double(w, "max_edge_weight", R.max_edge);
	dl_writer_meta(w, "h_too_small", "%s", R.too_small ? "yes" : "no");
	if (o->timings)  /* on stderr: identical runs give identical bytes */
		fprintf(stderr, "%s: time: build %.3g s, dggev %.3g s\n", dl_prog(), R.secs_build, R.secs_eig);
	dl_writer_columns(w, "re_mu im_mu abs_mu re_lambda[1/s] im_lambda[rad/s] f_hz[Hz] k_dom central edge f_phys_hz[Hz]");
	if (R.too_small)
		fprintf(stderr, "%s: warning: H = %d is too small: %d physical eigenvalues (want %d), edge weight %.2g "
		        "(want <= %.0e); raise --harmonics\n", dl_prog(), R.H, R.nphys, 2 * R.n, R.max_edge, DL_HILL_EDGE_TOL);
	{
		int cnt = o->all ? R.np : R.nphys;
		for (int i = 0; i < cnt; i++) {
			int j = o->all ? i : R.phys[i];
			double complex l = R.lambda[j], mu;
			if (!R.finite[j])
				continue;
			mu = cexp(l * T);
			double row[10] = { creal(mu), cimag(mu), cabs(mu), creal(l), cimag(l), cimag(l) / (2 * M_PI), R.kdom[j],
			                   R.central[j], R.edge[j], (cimag(l) + R.kdom[j] * L->omega) / (2 * M_PI) };
			dl_writer_row(w, row, 10);
		}
	}
	dl_hill_free(&R);
	return DL_OK;
}

static int compare(const options *o, const dl_ltv *L, dl_writer *w, dl_err *e)
{
	dl_floquet_opts fo;
	dl_floquet F;
	int code;

	dl_floquet_opts_default(&fo);
	if ((code = dl_floquet_compute(L, &fo, &F, e)) != DL_OK) {
		dl_err_prefix(e, "floquet reference");
		dl_floquet_free(&F);
		return code;
	}
	dl_writer_comment(w, "convergence of Hill's physical exponents to floquet's (default tolerances)");
	for (int j = 0; j < F.n2; j++) {
		char k[32];
		snprintf(k, sizeof k, "floquet_lambda_%d", j + 1);
		dl_writer_meta(w, k, "%.17g %.17g", creal(F.lambda[j]), cimag(F.lambda[j]));
	}
	dl_writer_meta_double(w, "floquet_liouville_rel_residual", F.liouville_rel);
	dl_writer_columns(w, "H pencil nphys max_abs_err[1/s] max_rel_err edge");
	for (int H = 0; H < o->compare; H++) {
		dl_hill R;
		dl_hill_opts ho = { H, 0 };
		double err = 0, rel = 0;
		if ((code = dl_hill_compute(L, &ho, &R, e)) != DL_OK) {
			dl_err_prefix(e, "H = %d", H);
			dl_hill_free(&R);
			break;
		}
		for (int j = 0; j < F.n2; j++) {
			double d = cabs(F.lambda[j] - dl_hill_nearest(&R, F.lambda[j]));
			err = fmax(err, d);
			rel = fmax(rel, d / fmax(cabs(F.lambda[j]), DBL_MIN));
		}
		double row[6] = { H, R.np, R.nphys, err, rel, R.max_edge };
		dl_writer_row(w, row, 6);
		if (o->timings)
			fprintf(stderr, "%s: H = %d: dggev %.3g s\n", dl_prog(), H, R.secs_eig);
		dl_hill_free(&R);
	}
	dl_floquet_free(&F);
	return code;
}

/* The cost of the largest pencil asked for, refused before any work when
 * it is beyond DL_HB_MAX_SECONDS: dggev's QZ costs about c N^3 for the
 * N = 2 n (2H + 1) pencil, c = 4.4e-10 s measured on this 2-core machine
 * (H = 500, n = 3: N = 6006, 95 s, 227 MB); memory about 8 N^2 bytes for
 * each of the 4 matrices dggev holds. */
#define DL_HB_SEC_PER_N3 4.4e-10
#define DL_HB_MAX_SECONDS 600
static int cost_check(const options *o, const dl_ltv *L, dl_err *e)
{
	int H = o->compare ? (int)o->compare - 1 : o->ho.seed_form ? 1 : o->ho.H;
	double N = 2.0 * L->n * (2 * H + 1), t = DL_HB_SEC_PER_N3 * N * N * N;
	if (t > DL_HB_MAX_SECONDS)
		return dl_err_set(e, DL_EUSAGE, "--harmonics %d: a pencil of %.0f rows would take about %.0f s and %.1f GB "
		                  "(more than %d s): lower H (Hill's exponents converge fast: docs/floquet.md)", H, N, t,
		                  4 * 8 * N * N / 1e9, DL_HB_MAX_SECONDS);
	return DL_OK;
}

int main(int argc, char **argv)
{
	options o = {.ho.H = 8, .digits = 17};
	const dl_cli_def cli = {"H:o:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_ltv L = {0};
	dl_writer *w = NULL;
	int code;

	dl_cli_init("harmonic-balance");
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_ltv_read(o.in, &L, &e)) != DL_OK)
		goto out;
	if ((code = cost_check(&o, &L, &e)) != DL_OK)
		goto out;
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	header(w, &L);
	code = o.compare ? compare(&o, &L, w, &e) : eigenvalues(&o, &L, w, &e);
	if (code != DL_OK)
		dl_err_prefix(&e, "%s", dl_reader_name(L.hdr));
out:
	code = dl_cli_exit(w, code, &e);
	dl_ltv_free(&L);
	return code;
}
