/* stft: spectrogram of one column of a stream, as scipy.signal.spectrogram.
 *
 * Synopsis
 *   stft [-c NAME] [--time-col t] [--fs HZ] [--window hann|hamming|blackman|
 *        boxcar|kaiser:BETA] [--nperseg 2048] [--noverlap N] [--nfft N]
 *        [--detrend none|constant|linear] [--scaling density|spectrum]
 *        [--mode psd|magnitude|angle|complex] [--db] [--binary] [--digits 17]
 *        [--plan estimate|measure] [--timing] [-o FILE] [FILE|-]
 *
 * Maths (lib/spectral.h): segments of nperseg samples, step nperseg -
 * noverlap, each detrended, windowed (periodic window w), zero-padded to
 * nfft and transformed.  density: P = c |X|^2 / (fs sum w^2) in u^2/Hz;
 * spectrum: P = c |X|^2 / (sum w)^2 in u^2, c = 2 but at DC and Nyquist.
 * The sample rate comes from the time column, which must be a uniform grid
 * to 1e-4 of a step (a phase error of at most pi 1e-4 rad at Nyquist; a
 * dropped or repeated sample is a whole step), or from --fs.
 *
 * Output: a header with every option, fs, the window's coherent gain and
 * ENBW, the convention, the input's header as in.*; one block per segment,
 * a blank line between blocks (gnuplot pm3d scans), of rows
 *   t[s] f[Hz] psd[u^2/Hz]            (spectrum: u^2; --db: psd_db[dB])
 *   t[s] f[Hz] magnitude[u/Hz^0.5]    (spectrum: u; --db: magnitude_db[dB])
 *   t[s] f[Hz] angle[rad]    or    t[s] f[Hz] re[..] im[..]
 * t is the segment's centre (scipy's nperseg/2 after its first sample) plus
 * the stream's first time.  --binary: the header padded to binary_skip
 * bytes, then float64 records (t, f, value...), nfreq per segment.
 *
 * Example
 *   simulate -p case.par | stft -c dthetaL --nperseg 2048 --db > sg.txt
 *   gnuplot -e "set pm3d map; splot 'sg.txt' u 1:2:3 w pm3d"
 */
#include <float.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "num.h"
#include "spectral.h"
#include "stream.h"

#define TIME_TOL 1e-4  /* of a step: see the header comment */

typedef struct {
	const char *col, *tcol, *out, *in;
	dl_stft_opts st;
	int have_fs, binary, digits, timing, bad;
} options;

static void usage(FILE *f)
{
	fputs("usage: stft [options] [FILE|-]\n"
	      "Spectrogram of one column of a stream, with scipy.signal.spectrogram's options.\n\n"
	      "  -c, --column NAME       column to transform (default: the only one besides time)\n"
	      "  --time-col NAME         time column [t]; gives t0 and the sample rate\n"
	      "  --fs HZ                 sample rate (the time column then only gives t0)\n"
	      "  --window W              hann|hamming|blackman|boxcar|kaiser:BETA [hann]\n"
	      "  --nperseg N             samples per segment, 1..268435456 [2048]\n"
	      "  --noverlap N            samples shared by neighbouring segments [nperseg/8]\n"
	      "  --nfft N                FFT length, nperseg..268435456 (zero padding) [nperseg]\n"
	      "  --detrend D             none|constant|linear, per segment [constant]\n"
	      "  --scaling S             density (u^2/Hz) | spectrum (u^2) [density]\n"
	      "  --mode M                psd|magnitude|angle|complex [psd]\n"
	      "  --db                    10 log10 psd, 20 log10 magnitude\n"
	      "  --binary                float64 records after a padded text header\n"
	      "  --digits N              significant digits of text output, 1..17 [17]\n"
	      "  --plan P                FFTW planning: estimate|measure [estimate]\n"
	      "  --timing                time spent reading, transforming, writing, on stderr\n"
	      "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	      "  -h, --help, --version\n", f);
}

enum { O_TCOL = 256, O_FS, O_WIN, O_NPERSEG, O_NOVERLAP, O_NFFT, O_DETREND, O_SCALING, O_MODE, O_DB, O_BINARY,
       O_DIGITS, O_PLAN, O_TIMING };

static int size_opt(const char *name, const char *arg, long lo, int *v, dl_err *e)
{
	long l;
	if (dl_cli_long(name, arg, lo, DL_STFT_MAX, &l, e) != 0)
		return -1;
	*v = (int)l;
	return 1;
}

static int take(options *o, int c, const char *arg, dl_err *e)
{
	switch (c) {
	case 'c': o->col = arg; return 1;
	case 'o': o->out = arg; return 1;
	case O_TCOL: o->tcol = arg; return 1;
	case O_FS: o->have_fs = 1; return dl_cli_range("fs", arg, 1 / DBL_MAX, DBL_MAX, &o->st.fs, e) == 0 ? 1 : -1;
	case O_WIN: return dl_window_parse(arg, &o->st.window, e) == DL_OK ? 1 : -1;
	case O_NPERSEG: return size_opt("nperseg", arg, 1, &o->st.nperseg, e);
	case O_NOVERLAP: return size_opt("noverlap", arg, 0, &o->st.noverlap, e);
	case O_NFFT: return size_opt("nfft", arg, 1, &o->st.nfft, e);
	case O_DETREND: return dl_spectral_parse(DL_OPT_DETREND, arg, (int *)&o->st.detrend, e) == DL_OK ? 1 : -1;
	case O_SCALING: return dl_spectral_parse(DL_OPT_SCALING, arg, (int *)&o->st.scaling, e) == DL_OK ? 1 : -1;
	case O_MODE: return dl_spectral_parse(DL_OPT_MODE, arg, (int *)&o->st.mode, e) == DL_OK ? 1 : -1;
	case O_DB: o->st.db = 1; return 1;
	case O_BINARY: o->binary = 1; return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_TIMING: o->timing = 1; return 1;
	case O_PLAN:
		if (strcmp(arg, "estimate") != 0 && strcmp(arg, "measure") != 0)
			return dl_err_set(e, DL_EUSAGE, "--plan '%s': want estimate or measure", arg), -1;
		o->st.effort = arg[0] == 'm';
		return 1;
	case DL_OPT_END:  /* the options together, once each is good */
		return o->bad || dl_stft_opts_check(&o->st, e) == DL_OK ? 1 : -1;
	}
	return 0;
}

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	int r = take(o, c, arg, e);
	o->bad |= r < 0;
	return r;
}

static const struct option longopts[] = {
	{"column", 1, 0, 'c'}, {"time-col", 1, 0, O_TCOL}, {"fs", 1, 0, O_FS}, {"window", 1, 0, O_WIN},
	{"nperseg", 1, 0, O_NPERSEG}, {"noverlap", 1, 0, O_NOVERLAP}, {"nfft", 1, 0, O_NFFT},
	{"detrend", 1, 0, O_DETREND}, {"scaling", 1, 0, O_SCALING}, {"mode", 1, 0, O_MODE}, {"db", 0, 0, O_DB},
	{"binary", 0, 0, O_BINARY}, {"digits", 1, 0, O_DIGITS}, {"plan", 1, 0, O_PLAN}, {"timing", 0, 0, O_TIMING},
	{"output", 1, 0, 'o'}, DL_CLI_LONGOPTS, {0, 0, 0, 0}};

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The header, its size counted for --binary's padding: every line goes
 * through meta(), "# key = value\n". */
typedef struct {
	dl_writer *w;
	long bytes;
} hdr;

static void meta(hdr *h, const char *key, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void meta(hdr *h, const char *key, const char *fmt, ...)
{
	char v[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(v, sizeof v, fmt, ap);
	va_end(ap);
	if (h->w)
		dl_writer_meta(h->w, key, "%s", v);
	h->bytes += (long)strlen(key) + (long)strlen(v) + 6;
}

static void header(hdr *h, dl_blocks *blk, const options *o, const dl_stft *s, const dl_reader *r, int ix,
                   const dl_series *sig)
{
	const long nframes = dl_stft_nframes(s, sig->n), wd = dl_stft_width(s);
	char b[400], cols[400], ref[200];
	hdr open = {NULL, 0};

	meta(&open, "tool", "stft");  /* the two lines dl_writer_open_tool wrote */
	meta(&open, "version", "%s", DL_VERSION);
	h->bytes = open.bytes;
	meta(h, "input", "%s", dl_reader_name(r));
	meta(h, "column", "%s", dl_reader_col(r, ix));
	meta(h, "fs", "%s", (dl_format_double(b, dl_stft_opts_of(s)->fs, 17), b));
	meta(h, "fs_from", "%s", o->have_fs ? "--fs" : "time column");
	meta(h, "t0", "%s", (dl_format_double(b, sig->t0, 17), b));
	meta(h, "nsamples", "%ld", sig->n);
	for (int i = 0; i < DL_STFT_NMETA; i++) {
		const char *k = dl_stft_meta(s, sig->n, i, b, sizeof b);
		meta(h, k, "%s", b);
	}
	/* upstream provenance whole, however long a value: "# in.key = value\n" */
	for (int i = 0; i < dl_reader_nmeta(r); i++) {
		const char *k, *v;
		dl_reader_meta_at(r, i, &k, &v);
		h->bytes += (long)strlen(k) + (long)strlen(v) + 9;
	}
	dl_writer_meta_from(h->w, r, "in.");
	dl_stft_columns(s, dl_reader_unit(r, ix), cols, sizeof cols, ref, sizeof ref);
	if (*ref)
		meta(h, "db_reference", "%s", ref);
	dl_writer_columns(h->w, cols);
	h->bytes += (long)strlen(cols) + 12;  /* "# columns: " cols "\n" */
	if (o->binary)
		dl_blocks_binary_header(blk, h->bytes, nframes, wd == 2 ? "t f re im" : "t f value");
}

int main(int argc, char **argv)
{
	options o = {.tcol = "t", .digits = 17};
	const dl_cli_def cli = {"c:o:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_reader *r = NULL;
	dl_writer *w = NULL;
	dl_stft *s = NULL;
	dl_series sig = {0};
	dl_blocks *b = NULL;
	double *out = NULL, t_start, t_read = 0, t_fft = 0, t_write = 0, t1;
	int code, it, ix;

	dl_cli_init("stft");
	dl_stft_opts_default(&o.st);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	t_start = now();
	if (!(r = dl_reader_open(o.in, &e)))
		goto fail;
	if ((it = dl_reader_find_col(r, o.tcol, NULL)) < 0 && !o.have_fs) {
		code = dl_err_set(&e, DL_EDATA, "%s: no time column '%s' to take the sample rate from: give --fs HZ or "
		                  "--time-col NAME", dl_reader_name(r), o.tcol);
		goto out;
	}
	/* the header's checks, then -o, then the long read */
	if ((ix = dl_reader_pick_col(r, o.col, it, "the column to transform with -c NAME", &e)) < 0 ||
	    !(w = dl_writer_open_tool(o.out, o.digits, "stft", DL_VERSION, &e)) ||
	    dl_reader_series(r, ix, it, o.have_fs ? 0 : TIME_TOL, "resample, or give --fs to ignore the times", &sig,
	                     &e) != DL_OK)
		goto fail;
	if (!o.have_fs)
		o.st.fs = 1 / sig.dt;
	t_read = now() - t_start;
	if (dl_stft_check_record(&o.st, sig.n, sig.t0, dl_reader_name(r), &e) != DL_OK || !(s = dl_stft_alloc(&o.st, &e)) ||
	    !(b = dl_blocks_alloc(w, dl_stft_freqs(s), dl_stft_nfreq(s), dl_stft_width(s), o.binary, &e)))
		goto fail;
	if (!(out = malloc((size_t)dl_stft_nfreq(s) * 2 * sizeof *out))) {
		code = dl_err_set(&e, DL_ENOMEM, "out of memory for %d bins", dl_stft_nfreq(s));
		goto out;
	}
	header(&(hdr){w, 0}, b, &o, s, r, ix, &sig);
	for (long j = 0, step = o.st.nperseg - o.st.noverlap; j < dl_stft_nframes(s, sig.n); j++) {
		const double t = sig.t0 + dl_stft_time(s, j);
		t1 = now();
		if (dl_stft_frame(s, sig.x + j * step, out, &e) != DL_OK) {
			code = dl_err_prefix(&e, "%s: frame at t = %.9g s", dl_reader_name(r), t);
			goto out;
		}
		t_fft += now() - t1;
		t1 = now();
		dl_blocks_put(b, t, out);
		t_write += now() - t1;
	}
	code = DL_OK;
	goto out;
fail:
	code = e.code;
out:
	t1 = now();
	code = dl_cli_exit(w, code, &e);
	if (code == DL_OK && o.timing)
		fprintf(stderr, "stft: timing: read %.4f s, transform %.4f s, write %.4f s, total %.4f s\n", t_read, t_fft,
		        t_write + now() - t1, now() - t_start);
	free(out);
	dl_blocks_free(b);
	dl_series_free(&sig);
	dl_stft_free(s);
	dl_reader_free(r);
	return code;
}
