/* fourier-approx: Fourier coefficients of every entry of a sampled periodic
 * linear system, truncated at order N, and the reconstruction error implied.
 *
 * Synopsis
 *   fourier-approx [--order N] [--verbose] [--digits N] [-o FILE] [FILE]
 *
 * The maths (the seed's eqs. 4.8-4.13, docs/ltv-format.md)
 *   X(t) = Xc_0 + sum_{k=1..N} (Xc_k cos k w t + Xs_k sin k w t)
 * for every entry X of M, C, K, f (and of the input matrix B when the
 * stream has one: columns B_i_j, carried through as Bc_i_j, Bs_i_j), from the ns samples by one FFTW real
 * transform per entry: Xc_0 = X^_0/ns, Xc_k = 2 Re X^_k/ns,
 * Xs_k = -2 Im X^_k/ns (X^_{ns/2}/ns, cosine only, at k = ns/2).  Exact for
 * trigonometric polynomials of degree <= N < ns/2.  The reconstruction
 * error is max_j |series(t_j) - sample_j| per matrix, absolute and relative
 * to the matrix's largest sample: written to the header (recon_abs_M, ...,
 * recon_rel_max) and, with --verbose, to stderr.
 *
 * Output: the "fourier" form, one record per harmonic k = 0..N:
 *   k  Mc_i_j Cc_i_j Kc_i_j fc_i  Ms_i_j Cs_i_j Ks_i_j fs_i  [Bc_i_j Bs_i_j]
 * (entries row-major, units those of the input's columns).
 *
 * Example
 *   linearize --model 3dof -p datasets/params/supercritical.par --omega 200 \
 *     | fourier-approx --order 6 | floquet
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "ltv.h"
#include "num.h"
#include "stream.h"

typedef struct {
	long order;    /* -1: ns/2 */
	int verbose, digits;
	const char *in, *out;
} options;

static void usage(FILE *f)
{
	fprintf(f,
	        "usage: fourier-approx [options] [FILE]\n"
	        "Fourier coefficients (order N) of a sampled periodic linear system (linearize's stream).\n\n"
	        "  -n, --order N           truncation order (default 8; 'full': nsamples/2)\n"
	        "  -v, --verbose           print the reconstruction error on stderr too\n"
	        "  --digits N              significant digits (default 17: round trip)\n"
	        "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	        "  -h, --help              this text\n"
	        "  --version               version\n\n"
	        "Reads FILE or stdin.  Example: linearize --model mathieu --set q=1 | fourier-approx -n 4 | floquet\n");
}

enum { O_DIGITS = 256 };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	long l;
	switch (c) {
	case 'n':
		if (strcmp(arg, "full") == 0)
			o->order = -1;
		else if (dl_parse_long(arg, &l) != 0 || l < 0 || l > 1 << 20)
			return dl_err_set(e, DL_EUSAGE, "--order %s: want an integer in 0..%d or 'full'", arg, 1 << 20), -1;
		else
			o->order = l;
		return 1;
	case 'v': o->verbose = 1; return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END: return 1;
	}
	return 0;
}

static const struct option longopts[] = {
	{"order", 1, 0, 'n'}, {"verbose", 0, 0, 'v'}, {"digits", 1, 0, O_DIGITS}, {"output", 1, 0, 'o'},
	DL_CLI_LONGOPTS, {0, 0, 0, 0}};

int main(int argc, char **argv)
{
	static const char *const blk[4] = { "M", "C", "K", "f" };
	options o = {.order = 8, .digits = 17};
	const dl_cli_def cli = {"n:vo:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_ltv L = {0};
	dl_writer *w = NULL;
	double err[4], scale[4], relmax = 0;
	int code;

	dl_cli_init("fourier-approx");
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	if ((code = dl_ltv_read(o.in, &L, &e)) != DL_OK)
		goto out;
	if (!L.s) {
		code = dl_err_set(&e, DL_EDATA, "%s: already a Fourier stream (fourier-approx reads linearize's samples)",
		                  dl_reader_name(L.hdr));
		goto out;
	}
	if (o.order > L.ns / 2) {
		code = dl_err_set(&e, DL_EUSAGE, "--order %ld: the stream has %d samples per period, so at most order %d "
		                  "(sample more finely: linearize --samples)", o.order, L.ns, L.ns / 2);
		goto out;
	}
	if ((code = dl_ltv_fourier(&L, (int)o.order, &e)) != DL_OK)
		goto out;
	dl_ltv_recon_error(&L, err, scale);
	if (!(w = dl_writer_open_tool(o.out, o.digits, dl_prog(), DL_VERSION, &e))) {
		code = e.code;
		goto out;
	}
	dl_writer_meta_from(w, L.hdr, "in.");
	dl_writer_meta(w, "in.file", "%s", dl_reader_name(L.hdr));
	dl_writer_meta(w, "method", "FFTW r2c of each entry's %d samples, truncated at order %d", L.ns, L.order);
	for (int b = 0; b < 4; b++) {
		char k[32];
		double rel = scale[b] > 0 ? err[b] / scale[b] : 0;
		snprintf(k, sizeof k, "recon_abs_%s", blk[b]);
		dl_writer_meta_double(w, k, err[b]);
		snprintf(k, sizeof k, "recon_rel_%s", blk[b]);
		dl_writer_meta_double(w, k, rel);
		if (rel > relmax)
			relmax = rel;
		if (o.verbose)
			fprintf(stderr, "%s: order %d: %s: max |error| %.3e (%.3e of max |%s| = %.6g)\n", dl_prog(), L.order, blk[b],
			        err[b], rel, blk[b], scale[b]);
	}
	if (L.m) {
		/* the input matrix B (docs/ltv-format.md): carried through, its error too */
		double eb, sb, rel;
		dl_ltv_recon_error_input(&L, &eb, &sb);
		rel = sb > 0 ? eb / sb : 0;
		dl_writer_meta_double(w, "recon_abs_B", eb);
		dl_writer_meta_double(w, "recon_rel_B", rel);
		if (rel > relmax)
			relmax = rel;
		if (o.verbose)
			fprintf(stderr, "%s: order %d: B: max |error| %.3e (%.3e of max |B| = %.6g)\n", dl_prog(), L.order, eb, rel, sb);
	}
	dl_writer_meta_double(w, "recon_rel_max", relmax);
	code = dl_ltv_write(w, &L, "fourier", &e);
out:
	code = dl_cli_exit(w, code, &e);
	dl_ltv_free(&L);
	return code;
}
