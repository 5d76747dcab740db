/* spectral.c: see spectral.h. */
#include "spectral.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>

#include "fft.h"
#include "num.h"

/* ---- name tables ---- */

typedef struct { const char *name; int val; } name_val;

static const name_val win_names[] = {
	{"boxcar", DL_WIN_BOXCAR}, {"hann", DL_WIN_HANN}, {"hamming", DL_WIN_HAMMING},
	{"blackman", DL_WIN_BLACKMAN}, {"kaiser", DL_WIN_KAISER}, {NULL, 0}};
static const name_val detrend_names[] = {
	{"none", DL_DETREND_NONE}, {"constant", DL_DETREND_CONSTANT},
	{"linear", DL_DETREND_LINEAR}, {NULL, 0}};
static const name_val scaling_names[] = {
	{"density", DL_SCALING_DENSITY}, {"spectrum", DL_SCALING_SPECTRUM}, {NULL, 0}};
static const name_val mode_names[] = {
	{"psd", DL_MODE_PSD}, {"magnitude", DL_MODE_MAGNITUDE}, {"angle", DL_MODE_ANGLE},
	{"complex", DL_MODE_COMPLEX}, {NULL, 0}};

static const struct { const char *opt; const name_val *tab; } opt_tables[] = {
	[DL_OPT_DETREND] = {"detrend", detrend_names},
	[DL_OPT_SCALING] = {"scaling", scaling_names},
	[DL_OPT_MODE] = {"mode", mode_names},
};

/* Index of s (its first len bytes) in tab, or -1 and the choices in e. */
static int lookup(const char *opt, const name_val *tab, const char *s, size_t len, int *val, dl_err *e)
{
	char list[200];
	size_t n = 0;
	for (int i = 0; tab[i].name; i++)
		if (strlen(tab[i].name) == len && strncmp(tab[i].name, s, len) == 0) {
			*val = tab[i].val;
			return DL_OK;
		}
	list[0] = '\0';
	for (int i = 0; tab[i].name && n + 20 < sizeof list; i++)
		n += snprintf(list + n, sizeof list - n, "%s%s", i ? "|" : "", tab[i].name);
	return dl_err_set(e, DL_EUSAGE, "--%s: '%s' is not one of %s", opt, s, list);
}

static const char *name_of(const name_val *tab, int val)
{
	for (int i = 0; tab[i].name; i++)
		if (tab[i].val == val)
			return tab[i].name;
	return "?";
}

int dl_spectral_parse(dl_spectral_opt which, const char *s, int *val, dl_err *e)
{
	return lookup(opt_tables[which].opt, opt_tables[which].tab, s, strlen(s), val, e);
}

const char *dl_spectral_name(dl_spectral_opt which, int val)
{
	return name_of(opt_tables[which].tab, val);
}

/* ---- windows ---- */

int dl_window_parse(const char *s, dl_window *w, dl_err *e)
{
	const char *colon = strchr(s, ':');
	int kind;

	if (lookup("window", win_names, s, colon ? (size_t)(colon - s) : strlen(s), &kind, e) != DL_OK)
		return dl_err_set(e, DL_EUSAGE, "--window: '%s' is not one of "
		                  "hann|hamming|blackman|boxcar|kaiser:BETA", s);
	w->kind = kind;
	w->beta = 0;
	if (kind == DL_WIN_KAISER) {
		if (!colon || dl_parse_double(colon + 1, &w->beta) != 0 || w->beta < 0)
			return dl_err_set(e, DL_EUSAGE, "--window: '%s': kaiser needs a shape "
			                  "kaiser:BETA with BETA >= 0 (e.g. kaiser:8.6)", s);
	} else if (colon) {
		return dl_err_set(e, DL_EUSAGE, "--window: '%s': only kaiser takes a parameter", s);
	}
	return DL_OK;
}

int dl_window_format(const dl_window *w, char *buf, size_t size)
{
	char b[32];
	if (w->kind != DL_WIN_KAISER)
		return snprintf(buf, size, "%s", name_of(win_names, w->kind));
	dl_format_double(b, w->beta, 17);
	return snprintf(buf, size, "kaiser:%s", b);
}

int dl_window_fill(const dl_window *w, int n, double *out, dl_err *e)
{
	/* general cosine coefficients a0 - a1 cos + a2 cos2 (scipy's values) */
	static const double cosine[][3] = {
		[DL_WIN_BOXCAR] = {1, 0, 0}, [DL_WIN_HANN] = {0.5, 0.5, 0},
		[DL_WIN_HAMMING] = {0.54, 0.46, 0}, [DL_WIN_BLACKMAN] = {0.42, 0.5, 0.08}};
	const double twopi_n = 2 * 3.14159265358979323846 / n;

	if (n == 1) {  /* scipy: every window of one point is 1 */
		out[0] = 1;
		return DL_OK;
	}
	if (w->kind != DL_WIN_KAISER) {
		const double *a = cosine[w->kind];
		for (int i = 0; i < n; i++)
			out[i] = a[0] - a[1] * cos(twopi_n * i) + a[2] * cos(2 * twopi_n * i);
		return DL_OK;
	}
	/* I0(x)/I0(beta) = exp(x - beta) I0s(x)/I0s(beta), I0s = exp(-x) I0(x) */
	gsl_sf_result ib, ix;
	double half = 0.5 * n;
	if (gsl_sf_bessel_I0_scaled_e(w->beta, &ib) != GSL_SUCCESS)
		return dl_err_set(e, DL_ENUM, "kaiser window: GSL failed on I0(%g)", w->beta);
	for (int i = 0; i < n; i++) {
		double r = (i - half) / half, x = w->beta * sqrt(fmax(0.0, 1 - r * r));
		if (gsl_sf_bessel_I0_scaled_e(x, &ix) != GSL_SUCCESS)
			return dl_err_set(e, DL_ENUM, "kaiser window: GSL failed on I0(%g)", x);
		out[i] = exp(x - w->beta) * ix.val / ib.val;
	}
	return DL_OK;
}

double dl_window_cg(const double *w, int n)
{
	double s = 0;
	for (int i = 0; i < n; i++)
		s += w[i];
	return s / n;
}

double dl_window_enbw(const double *w, int n)
{
	double s = 0, s2 = 0;
	for (int i = 0; i < n; i++)
		s += w[i], s2 += w[i] * w[i];
	return n * s2 / (s * s);
}

/* ---- detrending ---- */

/* sum of x[i] * (i - c)^p, p = 0 or 1, with four partial sums: no long
 * chain of dependent adds (a quarter of the latency, and of the rounding
 * error growth, of one running sum). */
static double moment(const double *x, int n, int p, double c)
{
	double s[4] = {0, 0, 0, 0};
	int i = 0;
	if (p == 0)
		for (; i + 4 <= n; i += 4)
			s[0] += x[i], s[1] += x[i + 1], s[2] += x[i + 2], s[3] += x[i + 3];
	else
		for (; i + 4 <= n; i += 4)
			s[0] += (i - c) * x[i], s[1] += (i + 1 - c) * x[i + 1],
			s[2] += (i + 2 - c) * x[i + 2], s[3] += (i + 3 - c) * x[i + 3];
	for (; i < n; i++)
		s[0] += (p ? i - c : 1) * x[i];
	return (s[0] + s[1]) + (s[2] + s[3]);
}

/* Least-squares line x ~ a + b (i - (n-1)/2); b = 0 for constant. */
static void trend(const double *x, int n, dl_detrend_kind kind, double *a, double *b)
{
	double c = 0.5 * (n - 1);
	*a = *b = 0;
	if (kind == DL_DETREND_NONE)
		return;
	*a = moment(x, n, 0, c) / n;
	if (kind == DL_DETREND_LINEAR && n > 1)
		*b = moment(x, n, 1, c) / (n * ((double)n * n - 1) / 12);  /* sum (i-c)^2 = n(n^2-1)/12 */
}

void dl_detrend(double *x, int n, dl_detrend_kind kind)
{
	double a, b, c = 0.5 * (n - 1);
	trend(x, n, kind, &a, &b);
	for (int i = 0; i < n; i++)
		x[i] -= a + b * (i - c);
}

/* ---- STFT ---- */

struct dl_stft {
	dl_stft_opts o;
	dl_fft *fft;
	double *win, *freq;
	double scale, cg, enbw;
	int nfreq;
};

void dl_stft_opts_default(dl_stft_opts *o)
{
	memset(o, 0, sizeof *o);
	o->window.kind = DL_WIN_HANN;
	o->nperseg = 2048;
	o->noverlap = -1;
	o->detrend = DL_DETREND_CONSTANT;
	o->scaling = DL_SCALING_DENSITY;
	o->mode = DL_MODE_PSD;
	o->fs = 1;
}

int dl_stft_opts_check(dl_stft_opts *o, dl_err *e)
{
	if (o->nperseg < 1 || o->nperseg > DL_STFT_MAX)
		return dl_err_set(e, DL_EUSAGE, "--nperseg %d: want 1..%d", o->nperseg, DL_STFT_MAX);
	if (o->noverlap < 0)
		o->noverlap = o->nperseg / 8;
	if (o->nfft == 0)
		o->nfft = o->nperseg;
	if (o->noverlap >= o->nperseg)
		return dl_err_set(e, DL_EUSAGE, "--noverlap %d: must be less than nperseg = %d",
		                  o->noverlap, o->nperseg);
	if (o->nfft < o->nperseg)
		return dl_err_set(e, DL_EUSAGE, "--nfft %d: must be at least nperseg = %d", o->nfft, o->nperseg);
	if (o->nfft > DL_STFT_MAX)
		return dl_err_set(e, DL_EUSAGE, "--nfft %d: at most %d", o->nfft, DL_STFT_MAX);
	if (o->db && o->mode != DL_MODE_PSD && o->mode != DL_MODE_MAGNITUDE)
		return dl_err_set(e, DL_EUSAGE, "--db: only with --mode psd or magnitude, not %s",
		                  name_of(mode_names, o->mode));
	if (!(o->fs >= 1 / DBL_MAX && o->fs <= DBL_MAX))  /* 1/fs finite too */
		return dl_err_set(e, DL_EUSAGE, "sample rate %g Hz: want %g to %g Hz", o->fs, 1 / DBL_MAX, DBL_MAX);
	return DL_OK;
}

static long nframes_of(const dl_stft_opts *o, long n)
{
	return n < o->nperseg ? 0 : (n - o->noverlap) / (o->nperseg - o->noverlap);
}

static double time_of(const dl_stft_opts *o, long j)
{
	return (0.5 * o->nperseg + (double)j * (o->nperseg - o->noverlap)) / o->fs;
}

int dl_stft_check_record(const dl_stft_opts *o, long n, double t0, const char *name, dl_err *e)
{
	long nf = nframes_of(o, n);
	if (nf == 0)
		return dl_err_set(e, DL_EDATA, "%s: %ld samples, fewer than one segment (nperseg = %d): "
		                  "give a longer record or a smaller --nperseg", name, n, o->nperseg);
	if (!isfinite(t0 + time_of(o, nf - 1)))
		return dl_err_set(e, DL_ENUM, "%s: the time of frame %ld, t0 + %.3g s, overflows a double "
		                  "(sample rate %g Hz)", name, nf, time_of(o, nf - 1), o->fs);
	return DL_OK;
}

dl_stft *dl_stft_alloc(const dl_stft_opts *o, dl_err *e)
{
	dl_stft *s = calloc(1, sizeof *s);
	double sw = 0, sw2 = 0;

	if (!s)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	s->o = *o;
	s->nfreq = o->nfft / 2 + 1;
	s->win = malloc((size_t)o->nperseg * sizeof *s->win);
	s->freq = malloc((size_t)s->nfreq * sizeof *s->freq);
	if (!s->win || !s->freq) {
		dl_stft_free(s);
		return dl_err_set(e, DL_ENOMEM, "out of memory for a window of %d", o->nperseg), NULL;
	}
	if (dl_window_fill(&o->window, o->nperseg, s->win, e) != DL_OK ||
	    !(s->fft = dl_fft_alloc(o->nfft, DL_FFT_FORWARD, o->effort, e))) {
		dl_stft_free(s);
		return NULL;
	}
	for (int i = 0; i < o->nperseg; i++)
		sw += s->win[i], sw2 += s->win[i] * s->win[i];
	s->scale = o->scaling == DL_SCALING_DENSITY ? 1 / (o->fs * sw2) : 1 / (sw * sw);
	if (!(s->scale > 0 && s->scale <= DBL_MAX)) {
		dl_err_set(e, DL_ENUM, "sample rate %g Hz: the scale 1/(fs sum w^2) = %g is not a finite "
		           "positive double", o->fs, s->scale);
		dl_stft_free(s);
		return NULL;
	}
	for (int k = 0; k < s->nfreq; k++)
		s->freq[k] = dl_stft_freq(s, k);
	s->cg = dl_window_cg(s->win, o->nperseg);
	s->enbw = dl_window_enbw(s->win, o->nperseg);
	memset(dl_fft_real(s->fft), 0, (size_t)o->nfft * sizeof(double));
	return s;
}

void dl_stft_free(dl_stft *s)
{
	if (!s)
		return;
	dl_fft_free(s->fft);
	free(s->win);
	free(s->freq);
	free(s);
}

const dl_stft_opts *dl_stft_opts_of(const dl_stft *s) { return &s->o; }
int dl_stft_nfreq(const dl_stft *s) { return s->nfreq; }
int dl_stft_width(const dl_stft *s) { return s->o.mode == DL_MODE_COMPLEX ? 2 : 1; }
const double *dl_stft_window(const dl_stft *s) { return s->win; }
double dl_stft_cg(const dl_stft *s) { return s->cg; }
double dl_stft_enbw(const dl_stft *s) { return s->enbw; }
long dl_stft_nframes(const dl_stft *s, long n) { return nframes_of(&s->o, n); }
double dl_stft_time(const dl_stft *s, long j) { return time_of(&s->o, j); }

double dl_stft_freq(const dl_stft *s, int k)
{
	return k * s->o.fs / s->o.nfft;
}

const double *dl_stft_freqs(const dl_stft *s) { return s->freq; }

/* DL_ENUM naming the first bin of v (width values a bin) not finite. */
static int overflow(const dl_stft *s, const double *v, int width, dl_err *e)
{
	int k = 0;
	while (k < s->nfreq * width - 1 && isfinite(v[k]))
		k++;
	return dl_err_set(e, DL_ENUM, "bin %d (%g Hz) overflows a double: scale the input down", k / width,
	                  dl_stft_freq(s, k / width));
}

int dl_stft_frame(dl_stft *s, const double *seg, double *out, dl_err *e)
{
	const int n = s->o.nperseg, nf = s->nfreq, mode = s->o.mode;
	const double *w = s->win, c = 0.5 * (n - 1);
	double *in = dl_fft_real(s->fft), *X = dl_fft_cplx(s->fft), a, b;
	int fin = 1;  /* every value finite: one compare a value in the loop that makes it (NaN fails it too) */

	trend(seg, n, s->o.detrend, &a, &b);
	if (b == 0)
		for (int i = 0; i < n; i++)
			in[i] = (seg[i] - a) * w[i];
	else
		for (int i = 0; i < n; i++)
			in[i] = (seg[i] - (a + b * (i - c))) * w[i];
	/* in[n..nfft) stays zero: set at alloc, r2c preserves its input */
	dl_fft_exec(s->fft);

	switch (mode) {
	case DL_MODE_PSD: {
		/* one-sided: double all but DC and, for even nfft, Nyquist */
		const double S2 = 2 * s->scale;
		for (int k = 0; k < nf; k++) {
			out[k] = S2 * (X[2 * k] * X[2 * k] + X[2 * k + 1] * X[2 * k + 1]);
			fin &= out[k] <= DBL_MAX;
		}
		out[0] *= 0.5;
		if (s->o.nfft % 2 == 0 && nf > 1)
			out[nf - 1] *= 0.5;
		break;
	}
	case DL_MODE_MAGNITUDE: {
		const double r = sqrt(s->scale);
		for (int k = 0; k < nf; k++) {
			out[k] = r * hypot(X[2 * k], X[2 * k + 1]);
			fin &= out[k] <= DBL_MAX;
		}
		break;
	}
	case DL_MODE_ANGLE:
		for (int k = 0; k < nf; k++) {
			fin &= (fabs(X[2 * k]) <= DBL_MAX) & (fabs(X[2 * k + 1]) <= DBL_MAX);
			out[k] = atan2(X[2 * k + 1], X[2 * k]);
		}
		break;
	case DL_MODE_COMPLEX: {
		const double r = sqrt(s->scale);
		for (int k = 0; k < 2 * nf; k++) {
			out[k] = r * X[k];
			fin &= fabs(out[k]) <= DBL_MAX;
		}
		break;
	}
	}
	if (!fin)  /* before --db's floor could hide a NaN */
		return overflow(s, mode == DL_MODE_ANGLE ? X : out, mode == DL_MODE_ANGLE || mode == DL_MODE_COMPLEX ? 2 : 1,
		                e);
	if (s->o.db)
		for (int k = 0; k < nf; k++)
			out[k] = (mode == DL_MODE_PSD ? 10 : 20) * log10(fmax(out[k], DBL_MIN));
	return DL_OK;
}

/* u as a factor: "(rad/s)" when it has an operator, "1" when empty. */
static void unit_factor(const char *u, char *buf, size_t n)
{
	snprintf(buf, n, !*u ? "1" : strpbrk(u, "/*^ ") ? "(%s)" : "%s", u);
}

void dl_stft_columns(const dl_stft *s, const char *unit, char *cols, size_t ncols, char *dbref, size_t nref)
{
	const int dens = s->o.scaling == DL_SCALING_DENSITY, db = s->o.db;
	const char *per = dens ? "/Hz" : "", *rt = dens ? "/Hz^0.5" : "";
	char u[160];

	unit_factor(unit, u, sizeof u);
	dbref[0] = '\0';
	switch (s->o.mode) {
	case DL_MODE_PSD:
		snprintf(cols, ncols, db ? "t[s] f[Hz] psd_db[dB]" : "t[s] f[Hz] psd[%s^2%s]", u, per);
		if (db)
			snprintf(dbref, nref, "1 %s^2%s", u, per);
		break;
	case DL_MODE_MAGNITUDE:
		snprintf(cols, ncols, db ? "t[s] f[Hz] magnitude_db[dB]" : "t[s] f[Hz] magnitude[%s%s]", u, rt);
		if (db)
			snprintf(dbref, nref, "1 %s%s", u, rt);
		break;
	case DL_MODE_ANGLE: snprintf(cols, ncols, "t[s] f[Hz] angle[rad]"); break;
	case DL_MODE_COMPLEX: snprintf(cols, ncols, "t[s] f[Hz] re[%s%s] im[%s%s]", u, rt, u, rt); break;
	}
}

/* the scaling convention in words */
static const char *convention(const dl_stft *s)
{
	const int dens = s->o.scaling == DL_SCALING_DENSITY;
	switch (s->o.mode) {
	case DL_MODE_PSD:
		return dens ? "P = c|X|^2/(fs*sum(w^2)), c = 2 but 1 at DC and Nyquist; sum(P)*df = windowed mean square"
		            : "P = c|X|^2/sum(w)^2, c = 2 but 1 at DC and Nyquist; a sine of amplitude A on a bin gives A^2/2";
	case DL_MODE_ANGLE: return "arg X in (-pi, pi], X = sum_j x_j w_j exp(-2 pi i j k/nfft)";
	default: return dens ? "sqrt(1/(fs*sum(w^2))) X, no one-sided doubling" : "X/sum(w), no one-sided doubling";
	}
}

const char *dl_stft_meta(const dl_stft *s, long n, int i, char *val, size_t size)
{
	static const char *key[DL_STFT_NMETA] = {
		"window", "nperseg", "noverlap", "nfft", "detrend", "scaling", "mode", "db", "coherent_gain",
		"enbw_bins", "enbw_hz", "df", "nfreq", "nframes", "frame_time", "convention"};
	const dl_stft_opts *o = &s->o;
	char w[64];
	double x = 0;

	switch (i) {
	case 0:
		dl_window_format(&o->window, w, sizeof w);
		snprintf(val, size, "%s (periodic, scipy sym=False)", w);
		break;
	case 1: snprintf(val, size, "%d", o->nperseg); break;
	case 2: snprintf(val, size, "%d", o->noverlap); break;
	case 3: snprintf(val, size, "%d", o->nfft); break;
	case 4: snprintf(val, size, "%s", name_of(detrend_names, o->detrend)); break;
	case 5: snprintf(val, size, "%s", name_of(scaling_names, o->scaling)); break;
	case 6: snprintf(val, size, "%s", name_of(mode_names, o->mode)); break;
	case 7: snprintf(val, size, "%d", o->db); break;
	case 8: x = s->cg; break;
	case 9: x = s->enbw; break;
	case 10: x = s->enbw * o->fs / o->nperseg; break;
	case 11: x = o->fs / o->nfft; break;
	case 12: snprintf(val, size, "%d", s->nfreq); break;
	case 13: snprintf(val, size, "%ld", nframes_of(o, n)); break;
	case 14: snprintf(val, size, "t0 + (nperseg/2 + j*(nperseg-noverlap))/fs, as scipy"); break;
	case 15: snprintf(val, size, "%s", convention(s)); break;
	}
	if (i >= 8 && i <= 11) {
		dl_format_double(w, x, 17);
		snprintf(val, size, "%s", w);
	}
	return key[i];
}


/* ---- peaks ---- */

double dl_peak_parabola(double a, double b, double c, double *height)
{
	double den = a - 2 * b + c, d = 0;
	if (den < 0) {
		d = 0.5 * (a - c) / den;
		d = d < -0.5 ? -0.5 : d > 0.5 ? 0.5 : d;
	}
	*height = b - 0.25 * (a - c) * d;
	return d;
}

static void interpolate(const double *v, int n, int k, int logscale, dl_peak *p)
{
	double a, b = v[k], c, h;
	p->k = k;
	p->bin = k;
	p->value = b;
	if (k == 0 || k == n - 1)
		return;
	a = v[k - 1];
	c = v[k + 1];
	if (logscale) {
		if (!(a > 0 && b > 0 && c > 0))
			return;
		a = log(a), b = log(b), c = log(c);
	}
	p->bin = k + dl_peak_parabola(a, b, c, &h);
	p->value = logscale ? exp(h) : h;
}

int dl_peak_find(const double *v, int n, int k0, int k1, int logscale, int max, dl_peak *out)
{
	int np = 0;
	if (k0 < 0)
		k0 = 0;
	if (k1 > n - 1)
		k1 = n - 1;
	for (int k = k0; k <= k1 && max > 0; k++) {
		int j;
		if ((k > 0 && !(v[k] > v[k - 1])) || (k < n - 1 && !(v[k] >= v[k + 1])))
			continue;
		if (np == max && !(v[k] > out[np - 1].value))
			continue;
		/* insertion into out[], sorted by raw height (strongest first) */
		j = np < max ? np++ : np - 1;
		while (j > 0 && v[out[j - 1].k] < v[k]) {
			out[j] = out[j - 1];
			j--;
		}
		out[j].k = k;
		out[j].value = v[k];
	}
	for (int i = 0; i < np; i++)
		interpolate(v, n, out[i].k, logscale, &out[i]);
	return np;
}

/* ---- ridges ---- */

struct dl_ridges {
	int nr, maxpeak;
	double max_jump;
	double *last, *slope;  /* last frequency found, Hz per frame */
	int *have, *age, *used, *got;  /* have: 0 none, 1 one point, 2 a slope; age: frames since found */
};

dl_ridges *dl_ridges_alloc(int nridge, int maxpeak, double max_jump, dl_err *e)
{
	dl_ridges *r;
	if (nridge < 1 || maxpeak < 1)
		return dl_err_set(e, DL_EUSAGE, "ridges: need at least one ridge and one peak"), NULL;
	r = calloc(1, sizeof *r);
	if (!r)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	r->nr = nridge;
	r->maxpeak = maxpeak;
	r->max_jump = max_jump;
	r->last = calloc(nridge, sizeof *r->last);
	r->slope = calloc(nridge, sizeof *r->slope);
	r->have = calloc(nridge, sizeof *r->have);
	r->age = calloc(nridge, sizeof *r->age);
	r->got = calloc(nridge, sizeof *r->got);
	r->used = calloc(maxpeak, sizeof *r->used);
	if (!r->last || !r->slope || !r->have || !r->age || !r->got || !r->used) {
		dl_ridges_free(r);
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	}
	return r;
}

void dl_ridges_free(dl_ridges *r)
{
	if (!r)
		return;
	free(r->last);
	free(r->slope);
	free(r->have);
	free(r->age);
	free(r->got);
	free(r->used);
	free(r);
}

/* Where ridge i is expected in this frame: straight on from its last two
 * points, so that crossing ridges keep their identity. */
static double predict(const dl_ridges *r, int i)
{
	return r->last[i] + (r->have[i] > 1 ? r->slope[i] * r->age[i] : 0);
}

void dl_ridges_update(dl_ridges *r, const double *pf, const double *pv, int np,
                      double *f, double *v, int *found)
{
	if (np > r->maxpeak)
		np = r->maxpeak;
	memset(r->used, 0, (size_t)np * sizeof *r->used);
	for (int i = 0; i < r->nr; i++) {
		r->got[i] = -1;
		r->age[i]++;
	}
	/* ridges with a history: closest (prediction, peak) pair first */
	for (;;) {
		int bi = -1, bj = -1;
		double bd = INFINITY;
		for (int i = 0; i < r->nr; i++) {
			if (!r->have[i] || r->got[i] >= 0)
				continue;
			for (int j = 0; j < np; j++) {
				double d = fabs(pf[j] - predict(r, i));
				if (!r->used[j] && d < bd && (r->max_jump <= 0 || d <= r->max_jump))
					bd = d, bi = i, bj = j;
			}
		}
		if (bi < 0)
			break;
		r->got[bi] = bj;
		r->used[bj] = 1;
	}
	/* ridges without one: the remaining peaks in order of frequency */
	for (int i = 0; i < r->nr; i++) {
		int bj = -1;
		if (r->have[i])
			continue;
		for (int j = 0; j < np; j++)
			if (!r->used[j] && (bj < 0 || pf[j] < pf[bj]))
				bj = j;
		if (bj < 0)
			break;
		r->got[i] = bj;
		r->used[bj] = 1;
	}
	for (int i = 0; i < r->nr; i++) {
		int j = r->got[i];
		found[i] = j >= 0;
		if (j >= 0) {
			if (r->have[i])
				r->slope[i] = (pf[j] - r->last[i]) / r->age[i];
			r->have[i] = r->have[i] ? 2 : 1;
			r->last[i] = pf[j];
			r->age[i] = 0;
		}
		f[i] = j >= 0 ? pf[j] : r->have[i] ? predict(r, i) : 0;
		v[i] = j >= 0 ? pv[j] : 0;
	}
}
