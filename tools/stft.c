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
 * noverlap, each detrended, windowed with the periodic window w, zero-padded
 * to nfft and transformed (FFTW r2c, one plan).  density: P = c |X|^2 /
 * (fs sum w^2) in u^2/Hz; spectrum: P = c |X|^2 / (sum w)^2 in u^2, c = 2
 * for the bins that stand for a negative frequency too.  magnitude and
 * complex use the square root of the same scale, without the factor 2.
 *
 * Sample rate: from the time column, which must be increasing and uniform:
 * each time within 1e-4 of a step of the grid through the first sample with
 * the mean step so far (a jitter that small moves a phase by at most
 * pi 1e-4 rad at Nyquist; a dropped or repeated sample is a whole step).
 * --fs gives the rate instead and then the time column only gives t0 (0 if
 * there is none).
 *
 * Output: header with every option, fs, the window's coherent gain and
 * ENBW, the scaling convention, the input's header as in.*; then one block
 * per segment, blank line between blocks (gnuplot pm3d scans):
 *   t[s] f[Hz] psd[u^2/Hz]            (density; spectrum: u^2)
 *   t[s] f[Hz] magnitude[u/Hz^0.5]    (spectrum: u)
 *   t[s] f[Hz] angle[rad]
 *   t[s] f[Hz] re[..] im[..]          (complex)
 * t is the centre of the segment (scipy's nperseg/2 after its first sample)
 * plus the stream's first time.  --db: 10 log10 psd, 20 log10 magnitude.
 * --binary: the same header padded to binary_skip bytes, then float64
 * records (t, f, value...) in machine byte order, nfreq per segment.
 *
 * Example
 *   simulate -p case.par | stft -c dthetaL --nperseg 2048 --db > sg.txt
 *   gnuplot -e "set pm3d map; splot 'sg.txt' u 1:2:3 w pm3d"
 */
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "err.h"
#include "num.h"
#include "spectral.h"
#include "stream.h"

#define PROG "stft"
#define TIME_TOL 1e-4  /* of a step: see the header comment */

typedef struct opts {
	const char *col, *tcol, *out, *in;
	dl_stft_opts st;
	int have_fs, binary, digits, timing;
} opts;

static void usage(FILE *f)
{
	fputs("Usage: stft [OPTION]... [FILE|-]\n"
	      "Spectrogram of one column of a stream, with scipy.signal.spectrogram's options.\n\n"
	      "  -c, --column NAME     column to transform (default: the only one besides time)\n"
	      "      --time-col NAME   time column [t]; gives t0 and the sample rate\n"
	      "      --fs HZ           sample rate (the time column then only gives t0)\n"
	      "      --window W        hann|hamming|blackman|boxcar|kaiser:BETA [hann]\n"
	      "      --nperseg N       samples per segment [2048]\n"
	      "      --noverlap N      samples shared by neighbouring segments [nperseg/8]\n"
	      "      --nfft N          FFT length, >= nperseg (zero padding) [nperseg]\n"
	      "      --detrend D       none|constant|linear, per segment [constant]\n"
	      "      --scaling S       density (u^2/Hz) | spectrum (u^2) [density]\n"
	      "      --mode M          psd|magnitude|angle|complex [psd]\n"
	      "      --db              10 log10 psd, 20 log10 magnitude\n"
	      "      --binary          float64 records after a padded text header\n"
	      "      --digits N        significant digits of text output [17]\n"
	      "      --plan P          FFTW planning: estimate|measure [estimate]\n"
	      "      --timing          time spent reading, transforming, writing, on stderr\n"
	      "  -o, --output FILE     write FILE (atomically) instead of stdout\n"
	      "  -h, --help            this help\n"
	      "      --version         version\n", f);
}

/* Report one command-line problem through lib/err; counts 1. */
#define bad(...) (dl_err_set(&ue, DL_EUSAGE, __VA_ARGS__), dl_err_print(PROG, &ue), 1)
static dl_err ue;

/* Parse a positive int option into *v; counts a problem in *nbad. */
static void int_opt(const char *name, const char *s, int min, int *v, int *nbad)
{
	long l;
	if (dl_parse_long(s, &l) != 0 || l < min || l > 1 << 28)
		*nbad += bad("--%s '%s': want an integer >= %d", name, s, min);
	else
		*v = (int)l;
}

static void enum_opt(dl_spectral_opt which, const char *s, int *v, int *nbad)
{
	dl_err e = {0};
	if (dl_spectral_parse(which, s, v, &e) != DL_OK)
		*nbad += bad("%s", e.msg);
}

/* 0: go on; -1: done (help, version); 2: usage error (reported). */
static int parse(int argc, char **argv, opts *o)
{
	enum { O_TCOL = 256, O_FS, O_WIN, O_NPERSEG, O_NOVERLAP, O_NFFT, O_DETREND, O_SCALING,
	       O_MODE, O_DB, O_BINARY, O_DIGITS, O_PLAN, O_TIMING, O_VERSION };
	static const struct option lo[] = {
		{"column", required_argument, 0, 'c'}, {"time-col", required_argument, 0, O_TCOL},
		{"fs", required_argument, 0, O_FS}, {"window", required_argument, 0, O_WIN},
		{"nperseg", required_argument, 0, O_NPERSEG}, {"noverlap", required_argument, 0, O_NOVERLAP},
		{"nfft", required_argument, 0, O_NFFT}, {"detrend", required_argument, 0, O_DETREND},
		{"scaling", required_argument, 0, O_SCALING}, {"mode", required_argument, 0, O_MODE},
		{"db", no_argument, 0, O_DB}, {"binary", no_argument, 0, O_BINARY},
		{"digits", required_argument, 0, O_DIGITS}, {"plan", required_argument, 0, O_PLAN},
		{"timing", no_argument, 0, O_TIMING}, {"output", required_argument, 0, 'o'},
		{"help", no_argument, 0, 'h'}, {"version", no_argument, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, nbad = 0;
	dl_err e = {0};

	memset(o, 0, sizeof *o);
	o->tcol = "t";
	o->digits = 17;
	dl_stft_opts_default(&o->st);
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":c:o:h", lo, NULL)) != -1) {
		switch (c) {
		case 'c': o->col = optarg; break;
		case 'o': o->out = optarg; break;
		case O_TCOL: o->tcol = optarg; break;
		case O_FS:
			if (dl_parse_double(optarg, &o->st.fs) != 0 || !(o->st.fs > 0))
				nbad += bad("--fs '%s': want a positive number of Hz", optarg);
			o->have_fs = 1;
			break;
		case O_WIN:
			if (dl_window_parse(optarg, &o->st.window, &e) != DL_OK)
				nbad += bad("%s", e.msg);
			break;
		case O_NPERSEG: int_opt("nperseg", optarg, 1, &o->st.nperseg, &nbad); break;
		case O_NOVERLAP: int_opt("noverlap", optarg, 0, &o->st.noverlap, &nbad); break;
		case O_NFFT: int_opt("nfft", optarg, 1, &o->st.nfft, &nbad); break;
		case O_DIGITS: int_opt("digits", optarg, 1, &o->digits, &nbad); break;
		case O_DETREND: enum_opt(DL_OPT_DETREND, optarg, (int *)&o->st.detrend, &nbad); break;
		case O_SCALING: enum_opt(DL_OPT_SCALING, optarg, (int *)&o->st.scaling, &nbad); break;
		case O_MODE: enum_opt(DL_OPT_MODE, optarg, (int *)&o->st.mode, &nbad); break;
		case O_DB: o->st.db = 1; break;
		case O_BINARY: o->binary = 1; break;
		case O_TIMING: o->timing = 1; break;
		case O_PLAN:
			if (strcmp(optarg, "estimate") == 0 || strcmp(optarg, "measure") == 0)
				o->st.effort = optarg[0] == 'm';
			else
				nbad += bad("--plan '%s': want estimate or measure", optarg);
			break;
		case 'h': usage(stdout); return -1;
		case O_VERSION: printf("stft %s\n", DL_VERSION); return -1;
		case ':': nbad += bad("option '%s' needs a value", argv[optind - 1]); break;
		default: nbad += bad("unknown option '%s'", argv[optind - 1]); break;
		}
	}
	if (o->digits > 17)
		nbad += bad("--digits %d: at most 17", o->digits);
	if (argc - optind > 1)
		nbad += bad("one input file at most, got %d", argc - optind);
	else if (argc - optind == 1)
		o->in = argv[optind];
	if (!nbad && dl_stft_opts_check(&o->st, &e) != DL_OK)
		nbad += bad("%s", e.msg);
	if (nbad) {
		fputs("Try 'stft --help'.\n", stderr);
		return 2;
	}
	return 0;
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The input column in memory. */
typedef struct signal {
	double *x, t0, fs;
	long n, cap;
	int unit_col;
} signal;

/* Column to transform: -c, or the only one that is not the time column. */
static int pick_column(const dl_reader *r, const opts *o, int it, dl_err *e)
{
	int n = dl_reader_ncols(r), ic = -1;
	char list[600];
	size_t len = 0;

	if (o->col)
		return dl_reader_find_col(r, o->col, e);
	list[0] = '\0';
	for (int i = 0; i < n; i++)
		if (i != it) {
			if (len + 40 < sizeof list)
				len += snprintf(list + len, sizeof list - len, "%s%s", len ? " " : "", dl_reader_col(r, i));
			ic = ic < 0 ? i : -2;
		}
	if (ic == -1)
		dl_err_set(e, DL_EDATA, "%s: no column besides the time column '%s'", dl_reader_name(r), o->tcol);
	else if (ic == -2)
		dl_err_set(e, DL_EUSAGE, "%s: choose the column to transform with -c NAME (one of: %s)",
		           dl_reader_name(r), list);
	return ic < 0 ? -1 : ic;
}

/* Read the column, check the time grid, set fs.  DL_OK or a code with e. */
static int read_signal(dl_reader *r, const opts *o, signal *s, dl_err *e)
{
	double row[DL_MAX_COLS], dt = 0;
	int it = -1, ic, st;
	const char *name = dl_reader_name(r);

	for (int i = 0; i < dl_reader_ncols(r); i++)
		if (strcmp(dl_reader_col(r, i), o->tcol) == 0)
			it = i;
	if (it < 0 && !o->have_fs)
		return dl_err_set(e, DL_EDATA, "%s: no time column '%s' to take the sample rate from: "
		                  "give --fs HZ or --time-col NAME", name, o->tcol);
	if ((ic = pick_column(r, o, it, e)) < 0)
		return e->code;
	s->unit_col = ic;
	while ((st = dl_reader_next(r, row, NULL, e)) == 1) {
		if (s->n == s->cap) {
			long nc = s->cap ? 2 * s->cap : 65536;
			double *x = realloc(s->x, (size_t)nc * sizeof *x);
			if (!x)
				return dl_err_set(e, DL_ENOMEM, "%s: out of memory at %ld samples", name, s->n);
			s->x = x;
			s->cap = nc;
		}
		s->x[s->n] = row[ic];
		if (it >= 0) {
			double t = row[it];
			if (s->n == 0)
				s->t0 = t;
			else if (!o->have_fs) {
				/* grid through t0 with the mean step of the samples so far */
				if (s->n == 1 && !(t > s->t0))
					return dl_err_set(e, DL_EDATA, "%s:%ld: time %.17g does not increase "
					                  "(previous %.17g)", name, dl_reader_line(r), t, s->t0);
				if (s->n > 1 && fabs(t - (s->t0 + s->n * dt)) > TIME_TOL * dt)
					return dl_err_set(e, DL_EDATA, "%s:%ld: time %.17g is off the uniform grid "
					                  "(expected %.17g, step %.6g s, tolerance %g of a step): "
					                  "resample, or give --fs to ignore the times",
					                  name, dl_reader_line(r), t, s->t0 + s->n * dt, dt, TIME_TOL);
				dt = (t - s->t0) / s->n;
			}
		}
		s->n++;
	}
	if (st < 0)
		return e->code;
	s->fs = o->have_fs ? o->st.fs : s->n > 1 ? 1 / dt : 0;
	if (s->n < o->st.nperseg)
		return dl_err_set(e, DL_EDATA, "%s: %ld samples, fewer than one segment (nperseg = %d): "
		                  "give a longer record or a smaller --nperseg", name, s->n, o->st.nperseg);
	return DL_OK;
}

/* Header: every "# key = value" line goes through meta() so that its size
 * is known (binary_skip). */
typedef struct hdr {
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
	dl_writer_meta(h->w, key, "%s", v);
	h->bytes += (long)strlen(key) + (long)strlen(v) + 6;  /* "# " key " = " v "\n" */
}

static void meta_num(hdr *h, const char *key, double x)
{
	char b[32];
	dl_format_double(b, x, 17);
	meta(h, key, "%s", b);
}

/* "u" as a factor: "(rad/s)" when it has an operator, "1" when empty. */
static void unit_factor(const char *u, char *buf, size_t n)
{
	if (!*u)
		snprintf(buf, n, "1");
	else if (strpbrk(u, "/*^ "))
		snprintf(buf, n, "(%s)", u);
	else
		snprintf(buf, n, "%s", u);
}

static void header(hdr *h, const opts *o, const dl_stft *s, const dl_reader *r, const signal *sig,
                   long nframes)
{
	const dl_stft_opts *st = dl_stft_opts_of(s);
	const char *col = dl_reader_col(r, sig->unit_col), *per = st->scaling == DL_SCALING_DENSITY ? "/Hz" : "";
	char win[64], u[160], cols[400], val[200];
	int dens = st->scaling == DL_SCALING_DENSITY;

	unit_factor(dl_reader_unit(r, sig->unit_col), u, sizeof u);
	dl_window_format(&st->window, win, sizeof win);
	meta(h, "tool", "stft");
	meta(h, "version", "%s", DL_VERSION);
	meta(h, "input", "%s", dl_reader_name(r));
	meta(h, "column", "%s", col);
	meta_num(h, "fs", st->fs);
	meta(h, "fs_from", "%s", o->have_fs ? "--fs" : "time column");
	meta_num(h, "t0", sig->t0);
	meta(h, "nsamples", "%ld", sig->n);
	meta(h, "window", "%s (periodic, scipy sym=False)", win);
	meta(h, "nperseg", "%d", st->nperseg);
	meta(h, "noverlap", "%d", st->noverlap);
	meta(h, "nfft", "%d", st->nfft);
	meta(h, "detrend", "%s", dl_spectral_name(DL_OPT_DETREND, st->detrend));
	meta(h, "scaling", "%s", dl_spectral_name(DL_OPT_SCALING, st->scaling));
	meta(h, "mode", "%s", dl_spectral_name(DL_OPT_MODE, st->mode));
	meta(h, "db", "%d", st->db);
	meta_num(h, "coherent_gain", dl_stft_cg(s));
	meta_num(h, "enbw_bins", dl_stft_enbw(s));
	meta_num(h, "enbw_hz", dl_stft_enbw(s) * st->fs / st->nperseg);
	meta_num(h, "df", st->fs / st->nfft);
	meta(h, "nfreq", "%d", dl_stft_nfreq(s));
	meta(h, "nframes", "%ld", nframes);
	meta(h, "frame_time", "t0 + (nperseg/2 + j*(nperseg-noverlap))/fs, as scipy");
	meta(h, "convention", "%s",
	     st->mode == DL_MODE_PSD ? (dens ? "P = c|X|^2/(fs*sum(w^2)), c = 2 but 1 at DC and Nyquist; sum(P)*df = windowed mean square"
	                                     : "P = c|X|^2/sum(w)^2, c = 2 but 1 at DC and Nyquist; a sine of amplitude A on a bin gives A^2/2")
	   : st->mode == DL_MODE_ANGLE ? "arg X in (-pi, pi], X = sum_j x_j w_j exp(-2 pi i j k/nfft)"
	   : dens ? "sqrt(1/(fs*sum(w^2))) X, no one-sided doubling" : "X/sum(w), no one-sided doubling");
	for (int i = 0; i < dl_reader_nmeta(r); i++) {
		const char *k, *v;
		char key[300];
		dl_reader_meta_at(r, i, &k, &v);
		snprintf(key, sizeof key, "in.%s", k);
		meta(h, key, "%s", v);
	}
	switch (st->mode) {
	case DL_MODE_PSD:
		snprintf(val, sizeof val, st->db ? "psd_db[dB]" : "psd[%s^2%s]", u, per);
		if (st->db)
			meta(h, "db_reference", "1 %s^2%s", u, per);
		break;
	case DL_MODE_MAGNITUDE:
		snprintf(val, sizeof val, st->db ? "magnitude_db[dB]" : "magnitude[%s%s]", u, dens ? "/Hz^0.5" : "");
		if (st->db)
			meta(h, "db_reference", "1 %s%s", u, dens ? "/Hz^0.5" : "");
		break;
	case DL_MODE_ANGLE: snprintf(val, sizeof val, "angle[rad]"); break;
	case DL_MODE_COMPLEX:
		snprintf(val, sizeof val, "re[%s%s] im[%s%s]", u, dens ? "/Hz^0.5" : "", u, dens ? "/Hz^0.5" : "");
		break;
	}
	snprintf(cols, sizeof cols, "t[s] f[Hz] %s", val);
	dl_writer_columns(h->w, cols);
	h->bytes += (long)strlen(cols) + 12;  /* "# columns: " cols "\n" */
}

/* Binary form: describe the records and pad the header to a multiple of 512
 * bytes so that gnuplot's skip= is a round number. */
static void binary_header(hdr *h, int width, int nfreq, long nframes)
{
	char g[300];
	long skip = (h->bytes + 600 + 511) / 512 * 512;
	meta(h, "binary", "float64 in machine byte order, %d per record: t f %s", 2 + width,
	     width == 2 ? "re im" : "value");
	meta(h, "binary_skip", "%ld", skip);
	snprintf(g, sizeof g, "splot 'FILE' binary skip=%ld format=\"%%%dfloat64\" record=%dx%ld "
	         "using 1:2:3 with pm3d", skip, 2 + width, nfreq, nframes);
	meta(h, "gnuplot", "%s", g);
	dl_writer_comment(h->w, "%*s", (int)(skip - h->bytes - 3), "");  /* "# " pad "\n" */
}

/* One frame as text rows "t f value..." (what dl_writer_row writes, with
 * t and f formatted once: formatting is most of stft's time). */
static void text_frame(FILE *f, double t, char (*fstr)[32], const double *out, int nf, int wd, int digits)
{
	char ts[32], line[4 * 32 + 2];
	size_t lt = (size_t)dl_format_double(ts, t, digits);
	for (int k = 0; k < nf; k++) {
		size_t n = lt, lf = strlen(fstr[k]);
		memcpy(line, ts, lt);
		line[n++] = ' ';
		memcpy(line + n, fstr[k], lf);
		n += lf;
		for (int i = 0; i < wd; i++) {
			line[n++] = ' ';
			n += (size_t)dl_format_double(line + n, out[(size_t)k * wd + i], digits);
		}
		line[n++] = '\n';
		fwrite(line, 1, n, f);
	}
}

int main(int argc, char **argv)
{
	opts o;
	dl_err e = {0};
	dl_reader *r = NULL;
	dl_writer *w = NULL;
	dl_stft *s = NULL;
	signal sig = {0};
	char (*fstr)[32] = NULL;  /* the frequencies, formatted once */
	double *out = NULL, *rec = NULL, t_start = now(), t_read = 0, t_fft = 0, t_write = 0, t1;
	int code, st;

	if ((st = parse(argc, argv, &o)) != 0)
		return st < 0 ? 0 : st;
	if (!(r = dl_reader_open(o.in, &e)) || (code = read_signal(r, &o, &sig, &e)) != DL_OK) {
		code = e.code;
		goto done;
	}
	o.st.fs = sig.fs;
	t_read = now() - t_start;
	if (!(s = dl_stft_alloc(&o.st, &e)) || !(w = dl_writer_open(o.out, o.digits, &e))) {
		code = e.code;
		goto done;
	}
	{
		const int nf = dl_stft_nfreq(s), wd = dl_stft_width(s), step = o.st.nperseg - o.st.noverlap;
		const long nframes = dl_stft_nframes(s, sig.n);
		hdr h = {w, 0};
		FILE *f = dl_writer_file(w);

		out = malloc((size_t)nf * wd * sizeof *out);
		rec = malloc((size_t)nf * (2 + wd) * sizeof *rec);
		fstr = malloc((size_t)nf * sizeof *fstr);
		if (!out || !rec || !fstr) {
			code = dl_err_set(&e, DL_ENOMEM, "out of memory for %d bins", nf);
			goto done;
		}
		header(&h, &o, s, r, &sig, nframes);
		if (o.binary)
			binary_header(&h, wd, nf, nframes);
		for (int k = 0; k < nf; k++)
			dl_format_double(fstr[k], dl_stft_freq(s, k), o.digits);
		for (long j = 0; j < nframes; j++) {
			const double t = sig.t0 + dl_stft_time(s, j);
			t1 = o.timing ? now() : 0;
			dl_stft_frame(s, sig.x + j * step, out);
			if (o.timing)
				t_fft += now() - t1, t1 = now();
			if (o.binary) {
				for (int k = 0; k < nf; k++) {
					double *p = rec + (size_t)k * (2 + wd);
					p[0] = t;
					p[1] = dl_stft_freq(s, k);
					memcpy(p + 2, out + (size_t)k * wd, wd * sizeof *p);
				}
				fwrite(rec, sizeof *rec, (size_t)nf * (2 + wd), f);
			} else {
				if (j)
					dl_writer_blank(w, 1);
				text_frame(f, t, fstr, out, nf, wd, o.digits);
			}
			if (o.timing)
				t_write += now() - t1;
		}
		code = DL_OK;
	}
done:
	if (w) {
		t1 = now();
		int cc = dl_writer_close(w, code == DL_OK, code == DL_OK ? &e : NULL);
		t_write += now() - t1;
		if (code == DL_OK)
			code = cc;
	}
	if (code != DL_OK)
		dl_err_print(PROG, &e);
	else if (o.timing)
		fprintf(stderr, PROG ": timing: read %.4f s, transform %.4f s, write %.4f s, total %.4f s\n",
		        t_read, t_fft, t_write, now() - t_start);
	free(out);
	free(rec);
	free(fstr);
	free(sig.x);
	dl_stft_free(s);
	dl_reader_free(r);
	return code;
}
