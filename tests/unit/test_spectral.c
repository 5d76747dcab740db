/* test_spectral.c: lib/fft and lib/spectral against closed forms and
 * properties.
 *
 *  - FFT (FFTW-style checks, libbench2/verify-lib.c): forward against a
 *    naive O(n^2) DFT for n = 1..17, 32, 60; linearity; impulse; circular
 *    shift theorem; Parseval; inverse round trip.
 *  - windows: scipy values (kaiser), closed-form coherent gain and ENBW of
 *    the cosine windows (exact for periodic windows, cosine orthogonality).
 *  - detrend: removes a line exactly, leaves a residual orthogonal to 1, i.
 *  - STFT: Parseval per frame (density), a sine on a bin gives A^2/2
 *    (spectrum), frame count and times as scipy; the limits: a record
 *    shorter than a segment, frame times, the scale and the bins that
 *    overflow a double are refused; the header lines and column names.
 *  - peaks: log-parabolic interpolation on sinusoids between bins, worst
 *    error per window against the bound stated in docs/stft.md.
 *  - ridges: a linear chirp's instantaneous frequency within a bin; two
 *    ridges keep their identity when their strengths cross.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fft.h"
#include "spectral.h"
#include "tap.h"

#define PI 3.14159265358979323846

static double urand(unsigned *s)
{
	*s = *s * 1103515245u + 12345u;
	return ((*s >> 8) & 0xffffff) / 16777216.0 - 0.5;
}

/* X[k] of x[0..n) by the definition, k = 0..n/2. */
static void naive_dft(const double *x, int n, double *X)
{
	for (int k = 0; k <= n / 2; k++) {
		long double re = 0, im = 0;
		for (int j = 0; j < n; j++) {
			long double a = -2 * PI * (long double)((long)j * k % n) / n;
			re += x[j] * cosl(a);
			im += x[j] * sinl(a);
		}
		X[2 * k] = (double)re;
		X[2 * k + 1] = (double)im;
	}
}

static double max_diff(const double *a, const double *b, int n)
{
	double m = 0;
	for (int i = 0; i < n; i++)
		m = fmax(m, fabs(a[i] - b[i]));
	return m;
}

static void test_fft(void)
{
	static const int sizes[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 32, 60};
	unsigned seed = 7;
	for (size_t si = 0; si < sizeof sizes / sizeof *sizes; si++) {
		const int n = sizes[si], nc = 2 * (n / 2 + 1);
		dl_err e = {0};
		dl_fft *f = dl_fft_alloc(n, DL_FFT_FORWARD, 0, &e), *g = dl_fft_alloc(n, DL_FFT_INVERSE, 0, &e);
		double x[64], y[64], X[66], Y[66], Z[66], ref[66], a = 0.7, b = -1.3, sx = 0, sX = 0;
		double err_dft, err_lin, err_imp = 0, err_shift = 0, err_inv;
		int m = n / 3 + 1;

		for (int j = 0; j < n; j++)
			x[j] = urand(&seed), y[j] = urand(&seed), sx += fabs(x[j]);
		memcpy(dl_fft_real(f), x, n * sizeof *x);
		dl_fft_exec(f);
		memcpy(X, dl_fft_cplx(f), nc * sizeof *X);
		naive_dft(x, n, ref);
		err_dft = max_diff(X, ref, nc);
		ok(err_dft <= 1e-15 * sx * 4, "fft n=%d equals the naive DFT (%.1e)", n, err_dft);

		memcpy(dl_fft_real(f), y, n * sizeof *y);
		dl_fft_exec(f);
		memcpy(Y, dl_fft_cplx(f), nc * sizeof *Y);
		for (int j = 0; j < n; j++)
			dl_fft_real(f)[j] = a * x[j] + b * y[j];
		dl_fft_exec(f);
		for (int k = 0; k < nc; k++)
			Z[k] = a * X[k] + b * Y[k];
		err_lin = max_diff(dl_fft_cplx(f), Z, nc);
		ok(err_lin <= 1e-14 * sx * 4, "fft n=%d linear (%.1e)", n, err_lin);

		/* impulse at 0: all ones */
		memset(dl_fft_real(f), 0, n * sizeof(double));
		dl_fft_real(f)[0] = 1;
		dl_fft_exec(f);
		for (int k = 0; k < nc / 2; k++)
			err_imp = fmax(err_imp, fabs(dl_fft_cplx(f)[2 * k] - 1) + fabs(dl_fft_cplx(f)[2 * k + 1]));
		ok(err_imp <= 1e-15, "fft n=%d impulse gives ones (%.1e)", n, err_imp);

		/* x[j - m] (circular) <-> X[k] exp(-2 pi i k m / n) */
		for (int j = 0; j < n; j++)
			dl_fft_real(f)[j] = x[((j - m) % n + n) % n];
		dl_fft_exec(f);
		for (int k = 0; k < nc / 2; k++) {
			double ph = -2 * PI * (double)((long)k * m % n) / n, c = cos(ph), s = sin(ph);
			double re = X[2 * k] * c - X[2 * k + 1] * s, im = X[2 * k] * s + X[2 * k + 1] * c;
			err_shift = fmax(err_shift, hypot(dl_fft_cplx(f)[2 * k] - re, dl_fft_cplx(f)[2 * k + 1] - im));
		}
		ok(err_shift <= 1e-14 * sx * 4, "fft n=%d shift theorem, shift %d (%.1e)", n, m, err_shift);

		/* Parseval: sum x^2 = (1/n) sum over the full Hermitian spectrum */
		sx = 0;
		for (int j = 0; j < n; j++)
			sx += x[j] * x[j];
		for (int k = 0; k <= n / 2; k++) {
			double p = X[2 * k] * X[2 * k] + X[2 * k + 1] * X[2 * k + 1];
			sX += (k == 0 || 2 * k == n ? 1 : 2) * p;
		}
		ok_rel(sX / n, sx, 1e-14, "fft n=%d Parseval", n);

		memcpy(dl_fft_cplx(g), X, nc * sizeof *X);
		dl_fft_exec(g);
		for (int j = 0; j < n; j++)
			dl_fft_real(g)[j] /= n;
		err_inv = max_diff(dl_fft_real(g), x, n);
		ok(err_inv <= 1e-15 * 8, "fft n=%d inverse of forward is identity / n (%.1e)", n, err_inv);
		dl_fft_free(f);
		dl_fft_free(g);
	}
}

static void test_windows(void)
{
	/* scipy.signal.windows.kaiser(8, 5, sym=False) and (7, 30, sym=False) */
	static const double k8[] = {0.03671089227128668, 0.23054433409868888, 0.5528517696991324, 0.868017159478478,
	                            1., 0.868017159478478, 0.5528517696991324, 0.23054433409868888};
	static const double k7[] = {1.279308481039694e-12, 1.471485915979608e-04, 5.821768168189650e-02,
	                            7.389678139219810e-01, 7.389678139219810e-01, 5.821768168189650e-02,
	                            1.471485915979608e-04};
	static const struct { const char *name; double cg, enbw; } tab[] = {
		{"boxcar", 1, 1}, {"hann", 0.5, 1.5},
		{"hamming", 0.54, (0.54 * 0.54 + 0.46 * 0.46 / 2) / (0.54 * 0.54)},
		{"blackman", 0.42, (0.42 * 0.42 + 0.5 * 0.5 / 2 + 0.08 * 0.08 / 2) / (0.42 * 0.42)}};
	double w[64], hann4[4];
	dl_window win;
	dl_err e = {0};
	char buf[64];

	dl_window_parse("kaiser:5", &win, &e);
	dl_window_fill(&win, 8, w, &e);
	ok(max_diff(w, k8, 8) <= 1e-15, "kaiser:5 N=8 equals scipy (%.1e)", max_diff(w, k8, 8));
	dl_window_parse("kaiser:30", &win, &e);
	dl_window_fill(&win, 7, w, &e);
	for (int i = 0; i < 7; i++)
		w[i] = w[i] / k7[i] - 1;
	ok(max_diff(w, (double[7]){0}, 7) <= 1e-13, "kaiser:30 N=7 equals scipy to 1e-13 relative");
	dl_window_parse("kaiser:800", &win, &e);
	ok(dl_window_fill(&win, 16, w, &e) == DL_OK && isfinite(w[1]) && w[8] == 1,
	   "kaiser:800 does not overflow (scaled I0)");
	dl_window_parse("kaiser:0", &win, &e);
	dl_window_fill(&win, 16, w, &e);
	ok_near(dl_window_cg(w, 16), 1, 1e-15, "kaiser:0 is the boxcar");

	dl_window_parse("hann", &win, &e);
	dl_window_fill(&win, 4, hann4, &e);
	ok(max_diff(hann4, (double[]){0, 0.5, 1, 0.5}, 4) <= 2.3e-16, "hann N=4 is periodic: 0 .5 1 .5");
	for (size_t i = 0; i < sizeof tab / sizeof *tab; i++) {
		dl_window_parse(tab[i].name, &win, &e);
		dl_window_fill(&win, 64, w, &e);
		ok_rel(dl_window_cg(w, 64), tab[i].cg, 1e-14, "%s coherent gain", tab[i].name);
		ok_rel(dl_window_enbw(w, 64), tab[i].enbw, 1e-14, "%s ENBW %.5f bins", tab[i].name, tab[i].enbw);
	}
	ok(dl_window_parse("kaiser", &win, &e) == DL_EUSAGE && strstr(e.msg, "BETA"), "kaiser without beta: %s", e.msg);
	ok(dl_window_parse("kaiser:-1", &win, &e) == DL_EUSAGE, "kaiser:-1 refused");
	ok(dl_window_parse("hann:2", &win, &e) == DL_EUSAGE, "hann:2 refused");
	ok(dl_window_parse("tukey", &win, &e) == DL_EUSAGE && strstr(e.msg, "hamming"), "tukey refused: %s", e.msg);
	dl_window_parse("kaiser:8.6", &win, &e);
	dl_window_format(&win, buf, sizeof buf);
	ok(strcmp(buf, "kaiser:8.5999999999999996") == 0 || strcmp(buf, "kaiser:8.6") == 0,
	   "kaiser formats back (%s)", buf);
}

static void test_detrend(void)
{
	double x[101], s0 = 0, s1 = 0, m = 0;
	int v;
	dl_err e = {0};
	for (int i = 0; i < 101; i++)
		x[i] = 3 - 0.25 * i;
	dl_detrend(x, 101, DL_DETREND_LINEAR);
	for (int i = 0; i < 101; i++)
		m = fmax(m, fabs(x[i]));
	ok(m <= 1e-13, "linear detrend removes a line (%.1e)", m);
	for (int i = 0; i < 101; i++)
		x[i] = sin(0.3 * i) + 0.01 * i * i;
	dl_detrend(x, 101, DL_DETREND_LINEAR);
	for (int i = 0; i < 101; i++)
		s0 += x[i], s1 += i * x[i];
	ok(fabs(s0) <= 1e-11 && fabs(s1) <= 1e-9, "residual orthogonal to 1 and i (%.1e, %.1e)", s0, s1);
	dl_detrend(x, 101, DL_DETREND_CONSTANT);
	ok(dl_spectral_parse(DL_OPT_DETREND, "quadratic", &v, &e) == DL_EUSAGE && strstr(e.msg, "linear"),
	   "unknown detrend refused: %s", e.msg);
	ok(dl_spectral_parse(DL_OPT_MODE, "complex", &v, &e) == DL_OK && v == DL_MODE_COMPLEX, "mode complex parses");
}

static dl_stft *make(const char *win, int nperseg, int nfft, int scaling, int mode, double fs)
{
	dl_stft_opts o;
	dl_err e = {0};
	dl_stft *s;
	dl_stft_opts_default(&o);
	dl_window_parse(win, &o.window, &e);
	o.nperseg = nperseg;
	o.nfft = nfft;
	o.scaling = scaling;
	o.mode = mode;
	o.fs = fs;
	if (dl_stft_opts_check(&o, &e) != DL_OK || !(s = dl_stft_alloc(&o, &e))) {
		diag("%s", e.msg);
		exit(1);
	}
	return s;
}

static void test_stft(void)
{
	unsigned seed = 3;
	double x[300], out[400], fs = 500;
	dl_stft_opts o;
	dl_err e = {0};

	for (int nfft = 256; nfft <= 257; nfft++) {
		dl_stft *s = make("hann", 200, nfft, DL_SCALING_DENSITY, DL_MODE_PSD, fs);
		const double *w = dl_stft_window(s);
		double lhs = 0, sw2 = 0, sy2 = 0, mean = 0;
		for (int i = 0; i < 200; i++)
			x[i] = urand(&seed) + 2, mean += x[i] / 200;
		dl_stft_frame(s, x, out, NULL);
		for (int k = 0; k < dl_stft_nfreq(s); k++)
			lhs += out[k] * fs / nfft;
		for (int i = 0; i < 200; i++) {
			double yi = (x[i] - mean) * w[i];
			sy2 += yi * yi, sw2 += w[i] * w[i];
		}
		ok_rel(lhs, sy2 / sw2, 1e-12, "density: sum P df = sum (w x)^2 / sum w^2, nfft %d", nfft);
		dl_stft_free(s);
	}
	{
		/* sine of amplitude 3 on bin 20: spectrum psd A^2/2, magnitude A/2 */
		dl_stft *s = make("blackman", 256, 0, DL_SCALING_SPECTRUM, DL_MODE_PSD, fs);
		dl_stft *m = make("blackman", 256, 0, DL_SCALING_SPECTRUM, DL_MODE_MAGNITUDE, fs);
		for (int i = 0; i < 256; i++)
			x[i] = 3 * cos(2 * PI * 20 * i / 256 + 0.4);
		dl_stft_frame(s, x, out, NULL);
		ok_rel(out[20], 4.5, 1e-12, "spectrum scaling: sine on a bin gives A^2/2");
		dl_stft_frame(m, x, out, NULL);
		ok_rel(out[20], 1.5, 1e-12, "spectrum magnitude: sine on a bin gives A/2");
		ok(dl_stft_nframes(s, 255) == 0 && dl_stft_nframes(s, 256) == 1 && dl_stft_nframes(s, 1000) == 4,
		   "frame count floor((n - noverlap)/step)");
		ok_near(dl_stft_time(s, 2), (128 + 2 * 224) / fs, 1e-15, "frame time: nperseg/2 + j step");
		ok_near(dl_stft_freq(s, 3), 3 * fs / 256, 1e-15, "bin frequency k fs/nfft");
		dl_stft_free(s);
		dl_stft_free(m);
	}
	dl_stft_opts_default(&o);
	o.noverlap = 2048;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "noverlap"), "noverlap >= nperseg: %s", e.msg);
	dl_stft_opts_default(&o);
	o.nfft = 1000;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "nfft"), "nfft < nperseg: %s", e.msg);
	dl_stft_opts_default(&o);
	o.mode = DL_MODE_ANGLE;
	o.db = 1;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "db"), "--db with angle: %s", e.msg);
	dl_stft_opts_default(&o);
	ok(dl_stft_opts_check(&o, &e) == DL_OK && o.noverlap == 256 && o.nfft == 2048, "defaults as scipy");
}

/* Where the doubles end: nothing inf or nan comes out, each limit says so. */
static void test_stft_limits(void)
{
	dl_stft_opts o;
	dl_err e = {0};
	double x[4] = {1.5e308, -1.5e308, 1.5e308, -1.5e308}, out[6];
	dl_stft *s;

	dl_stft_opts_default(&o);
	o.nperseg = DL_STFT_MAX + 1;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "1..268435456"), "nperseg cap stated: %s", e.msg);
	dl_stft_opts_default(&o);
	o.nperseg = 8, o.nfft = DL_STFT_MAX + 1;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "at most 268435456"), "nfft cap stated: %s", e.msg);
	dl_stft_opts_default(&o);
	o.fs = 5e-324;
	ok(dl_stft_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "want"), "fs whose 1/fs overflows: %s", e.msg);
	o.fs = 1 / DBL_MAX;
	ok(dl_stft_opts_check(&o, &e) == DL_OK, "fs = 1/DBL_MAX is the smallest rate taken");

	dl_stft_opts_default(&o);
	o.nperseg = 4, o.noverlap = 0, o.fs = 1;
	dl_stft_opts_check(&o, &e);
	ok(dl_stft_check_record(&o, 3, 0, "in", &e) == DL_EDATA && strstr(e.msg, "in: 3 samples, fewer than one segment"),
	   "a record shorter than a segment: %s", e.msg);
	ok(dl_stft_check_record(&o, 8, 0, "in", &e) == DL_OK, "two segments of a record of 8");
	o.fs = 1e-300;  /* DBL_MAX + 6e300 */
	ok(dl_stft_check_record(&o, 8, DBL_MAX, "in", &e) == DL_ENUM && strstr(e.msg, "overflows"),
	   "t0 = DBL_MAX, frame times 2e300, 6e300 s: the sum overflows: %s", e.msg);
	o.fs = 1e-308;  /* (2 + 4)/fs = 6e308 */
	ok(dl_stft_check_record(&o, 8, 0, "in", &e) == DL_ENUM, "fs 1e-308: the second frame's time overflows");

	/* kaiser:100 on 3 points: sum w^2 = 2.3e-5, the density scale 1/(fs sum w^2) overflows at fs = 1e-305 */
	dl_stft_opts_default(&o);
	dl_window_parse("kaiser:100", &o.window, &e);
	o.nperseg = 3, o.fs = 1e-305;
	dl_stft_opts_check(&o, &e);
	ok(!dl_stft_alloc(&o, &e) && e.code == DL_ENUM && strstr(e.msg, "1/(fs sum w^2)"), "scale overflow: %s", e.msg);

	for (int mode = DL_MODE_PSD; mode <= DL_MODE_COMPLEX; mode++) {
		s = make("hann", 4, 0, DL_SCALING_DENSITY, mode, 1);
		dl_err_clear(&e);
		/* hann 0 .5 1 .5 against alternating signs: X[2] = 2 x 1.5e308 (psd: already |X[1]|^2) */
		ok(dl_stft_frame(s, x, out, &e) == DL_ENUM &&
		   strstr(e.msg, mode == DL_MODE_PSD ? "bin 1 (0.25 Hz) overflows" : "bin 2 (0.5 Hz) overflows"),
		   "%s: an overflowed transform is refused: %s", dl_spectral_name(DL_OPT_MODE, mode), e.msg);
		dl_stft_free(s);
	}
	for (int i = 0; i < 4; i++)
		x[i] = x[i] < 0 ? -1e300 : 1e300;  /* X finite, |X|^2 not */
	s = make("hann", 4, 0, DL_SCALING_DENSITY, DL_MODE_PSD, 1);
	ok(dl_stft_frame(s, x, out, &e) == DL_ENUM, "psd: |X|^2 overflowing is refused");
	dl_stft_free(s);
	s = make("hann", 4, 0, DL_SCALING_DENSITY, DL_MODE_MAGNITUDE, 1);
	ok(dl_stft_frame(s, x, out, &e) == DL_OK && fabs(out[2] / (sqrt(1 / 1.5) * 2e300) - 1) < 1e-15,
	   "magnitude of the same: sqrt(S) |X| = 2e300/sqrt(1.5), finite (%.17g)", out[2]);
	dl_stft_free(s);
}

/* The header lines and the column names, against what they describe. */
static void test_stft_header(void)
{
	dl_stft *s = make("hann", 64, 128, DL_SCALING_DENSITY, DL_MODE_PSD, 500);
	char v[200], cols[200], ref[100];
	const char *want[DL_STFT_NMETA][2] = {
		{"window", "hann (periodic, scipy sym=False)"}, {"nperseg", "64"}, {"noverlap", "8"}, {"nfft", "128"},
		{"detrend", "constant"}, {"scaling", "density"}, {"mode", "psd"}, {"db", "0"},
		{"coherent_gain", "0.5"}, {"enbw_bins", "1.5"}, {"enbw_hz", "11.71875"}, {"df", "3.90625"},
		{"nfreq", "65"}, {"nframes", "17"}, {"frame_time", NULL}, {"convention", NULL}};
	int bad = 0;

	for (int i = 0; i < DL_STFT_NMETA; i++) {
		const char *k = dl_stft_meta(s, 1000, i, v, sizeof v);
		if (strcmp(k, want[i][0]) != 0 || (want[i][1] && strcmp(v, want[i][1]) != 0))
			bad++, diag("%s = %s, want %s = %s", k, v, want[i][0], want[i][1] ? want[i][1] : "...");
	}
	ok(bad == 0, "header lines: hann CG 1/2, ENBW 3/2 bins = 1.5 fs/nperseg Hz, df = fs/nfft, (1000-8)/56 frames");
	ok(dl_stft_freqs(s)[64] == 250 && dl_stft_freqs(s)[1] == 3.90625, "bin frequencies k fs/nfft up to fs/2");
	dl_stft_columns(s, "rad/s", cols, sizeof cols, ref, sizeof ref);
	ok(strcmp(cols, "t[s] f[Hz] psd[(rad/s)^2/Hz]") == 0 && !*ref, "psd columns: %s", cols);
	dl_stft_free(s);
	s = make("hann", 64, 0, DL_SCALING_SPECTRUM, DL_MODE_COMPLEX, 500);
	dl_stft_columns(s, "", cols, sizeof cols, ref, sizeof ref);
	ok(strcmp(cols, "t[s] f[Hz] re[1] im[1]") == 0, "complex spectrum columns, no unit: %s", cols);
	dl_stft_free(s);
}

/* Worst |interpolated bin - true bin| over offsets 0..1 from bin 100. */
static double worst_peak_error(const char *win, int n, int nfft, double *worst_amp)
{
	dl_stft *s = make(win, n, nfft, DL_SCALING_SPECTRUM, DL_MODE_PSD, 1);
	double *x = malloc(n * sizeof *x), *p = malloc((nfft / 2 + 1) * sizeof *p), worst = 0;
	*worst_amp = 0;
	for (int i = 0; i <= 40; i++) {
		double f0 = (100 + i / 40.0) / n;  /* cycles per sample */
		dl_peak pk;
		for (int j = 0; j < n; j++)
			x[j] = 2 * cos(2 * PI * f0 * j + 1);
		dl_stft_frame(s, x, p, NULL);
		if (dl_peak_find(p, nfft / 2 + 1, 0, nfft / 2, 1, 1, &pk) != 1)
			return INFINITY;
		worst = fmax(worst, fabs(pk.bin * n / nfft - f0 * n));
		*worst_amp = fmax(*worst_amp, fabs(10 * log10(pk.value / 2)));  /* A^2/2 = 2 */
	}
	free(x);
	free(p);
	dl_stft_free(s);
	return worst;
}

static void test_peaks(void)
{
	/* bounds in bins of fs/nperseg, and dB on the height; docs/stft.md */
	static const struct { const char *win; int pad; double bin, db; } tab[] = {
		{"hann", 1, 0.02, 0.35}, {"hann", 4, 0.0005, 0.005}, {"hamming", 1, 0.02, 0.45},
		{"blackman", 1, 0.008, 0.1}, {"kaiser:8.6", 1, 0.008, 0.1}, {"boxcar", 1, 0.2, 3.0}};
	double v[] = {1, 3, 7, 6, 2, 9, 9.5, 1}, h;
	dl_peak pk[4];
	int np;

	ok_near(dl_peak_parabola(1, 2, 1, &h), 0, 0, "symmetric parabola: vertex at 0");
	ok_near(dl_peak_parabola(0, 3, 2, &h), 0.5 * (0 - 2) / (0 - 6 + 2), 1e-15, "parabola vertex");
	np = dl_peak_find(v, 8, 0, 7, 0, 4, pk);
	ok(np == 2 && pk[0].k == 6 && pk[1].k == 2, "two local maxima, strongest first (%d: %d %d)", np, pk[0].k, pk[1].k);
	np = dl_peak_find(v, 8, 3, 5, 0, 4, pk);
	ok(np == 0, "band edge that rises outside the band is no peak");
	np = dl_peak_find(v, 8, 0, 7, 0, 1, pk);
	ok(np == 1 && pk[0].k == 6, "max 1: the strongest only");
	for (size_t i = 0; i < sizeof tab / sizeof *tab; i++) {
		double amp, err = worst_peak_error(tab[i].win, 512, 512 * tab[i].pad, &amp);
		ok(err <= tab[i].bin, "%s nfft=%dx: worst peak error %.4f bin <= %.3f", tab[i].win, tab[i].pad, err, tab[i].bin);
		ok(amp <= tab[i].db, "%s nfft=%dx: worst height error %.3f dB <= %.2f", tab[i].win, tab[i].pad, amp, tab[i].db);
	}
}

static void test_ridges(void)
{
	const double fs = 1000, f0 = 40, k = 20;  /* f(t) = f0 + k t, 40..440 Hz */
	const int n = 20000, nperseg = 512;
	dl_stft *s = make("hann", nperseg, 0, DL_SCALING_DENSITY, DL_MODE_PSD, fs);
	double *x = malloc(n * sizeof *x), p[257], worst = 0, worst2 = 0;
	dl_err e = {0};
	dl_ridges *r = dl_ridges_alloc(2, 8, 0, &e);
	long nf = dl_stft_nframes(s, n);
	int lost = 0, swapped = 0;

	for (int j = 0; j < n; j++) {
		double t = j / fs;
		/* chirp 40..440 Hz; a 300 Hz tone fading from 2 to 0.2 while the
		 * chirp (amplitude 1) crosses it */
		x[j] = sin(2 * PI * (f0 * t + 0.5 * k * t * t)) + (2 - 1.8 * t / 20) * sin(2 * PI * 300 * t);
	}
	for (long j = 0; j < nf; j++) {
		dl_peak pk[8];
		double pf[8], pv[8], f[2], v[2], t = dl_stft_time(s, j), fi = f0 + k * t;
		int found[2], np;
		dl_stft_frame(s, x + j * (nperseg - nperseg / 8), p, NULL);
		np = dl_peak_find(p, 257, 1, 255, 1, 8, pk);
		for (int i = 0; i < np; i++)
			pf[i] = pk[i].bin * fs / nperseg, pv[i] = pk[i].value;
		dl_ridges_update(r, pf, pv, np > 2 ? 2 : np, f, v, found);
		if (fabs(fi - 300) > 10) {
			/* the chirp stays ridge 0 through the crossing (prediction);
			 * near it the two merge into one peak */
			lost += !found[0] || !found[1];
			worst = fmax(worst, fabs(f[0] - fi));
			worst2 = fmax(worst2, fabs(f[1] - 300));
			swapped += fabs(f[1] - 300) > 5;
		}
	}
	diag("chirp: worst %.3f Hz, bin %.3f Hz", worst, fs / nperseg);
	ok(worst <= fs / nperseg, "chirp instantaneous frequency within one bin (worst %.3f Hz of %.3f)",
	   worst, fs / nperseg);
	ok(worst2 <= 0.1 && swapped == 0, "tone ridge stays on 300 Hz (worst %.4f Hz, %d frames off)", worst2, swapped);
	ok(lost == 0, "both ridges found in every frame away from the crossing");
	dl_ridges_free(r);
	{
		double pf[2] = {100, 900}, pv[2] = {1, 1}, f[1], v[1];
		int found[1];
		r = dl_ridges_alloc(1, 2, 50, &e);
		dl_ridges_update(r, pf, pv, 1, f, v, found);
		dl_ridges_update(r, pf + 1, pv, 1, f, v, found);
		ok(!found[0] && f[0] == 100 && v[0] == 0, "a jump beyond max_jump is not taken");
		dl_ridges_free(r);
	}
	free(x);
	dl_stft_free(s);
}

int main(void)
{
	test_fft();
	test_windows();
	test_detrend();
	test_stft();
	test_stft_limits();
	test_stft_header();
	test_peaks();
	test_ridges();
	return done_testing();
}
