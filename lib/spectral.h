/* spectral.h: windows, detrending, the short-time Fourier transform with
 * scipy.signal.spectrogram's conventions, and spectral peak / ridge picking.
 *
 * Windows are the periodic ("DFT-even", scipy sym=False) ones of length N,
 * n = 0..N-1:
 *
 *   boxcar    w = 1
 *   hann      w = 0.5  - 0.5  cos(2 pi n/N)
 *   hamming   w = 0.54 - 0.46 cos(2 pi n/N)
 *   blackman  w = 0.42 - 0.5  cos(2 pi n/N) + 0.08 cos(4 pi n/N)
 *   kaiser:B  w = I0(B sqrt(1 - ((n - N/2)/(N/2))^2)) / I0(B)
 *
 * (kaiser: scipy's symmetric window of N+1 points with the last dropped;
 * I0 from GSL, through the exponentially scaled form so that large B does
 * not overflow.)  Coherent gain CG = sum(w)/N; equivalent noise bandwidth
 * ENBW = N sum(w^2)/sum(w)^2 in bins of fs/N (hann: 0.5, 1.5).
 *
 * STFT: segment j covers samples [j*step, j*step + nperseg), step =
 * nperseg - noverlap; there are floor((n - noverlap)/step) segments and
 * the last incomplete one is dropped (scipy: boundary None, padded False).
 * Each segment is detrended (none, mean, least-squares line), multiplied
 * by w, zero-padded to nfft and transformed (lib/fft.h, one plan reused):
 * X[k], k = 0..nfft/2, f_k = k fs/nfft.  Segment time is its centre as
 * scipy defines it, (nperseg/2 + j*step)/fs after the first sample.
 *
 *   scaling density   S = 1/(fs sum w^2)    PSD in u^2/Hz
 *   scaling spectrum  S = 1/(sum w)^2       power spectrum in u^2
 *
 *   mode psd        P_k = c_k S |X_k|^2, c_k = 2 except at DC and (nfft
 *                   even) Nyquist, where c_k = 1: one-sided, so that
 *                   sum_k P_k fs/nfft is the windowed mean square (density)
 *   mode magnitude  sqrt(S) |X_k|              (no one-sided doubling)
 *   mode angle      arg X_k in (-pi, pi]
 *   mode complex    sqrt(S) X_k, (re, im)
 *
 * --db turns psd into 10 log10 P and magnitude into 20 log10 |.|, both
 * floored at DBL_MIN (about -3076 dB for psd) so that a zero bin gives a
 * finite number.  Peak picking: see dl_peak_find.
 */
#ifndef DL_SPECTRAL_H
#define DL_SPECTRAL_H

#include <stddef.h>

#include "err.h"

/* ---- windows ---- */

typedef enum dl_win_kind {
	DL_WIN_BOXCAR, DL_WIN_HANN, DL_WIN_HAMMING, DL_WIN_BLACKMAN, DL_WIN_KAISER
} dl_win_kind;

typedef struct dl_window {
	dl_win_kind kind;
	double beta;  /* kaiser only, >= 0 */
} dl_window;

/* "hann", "hamming", "blackman", "boxcar", "kaiser:BETA".  DL_EUSAGE on
 * anything else (the message lists the choices). */
int dl_window_parse(const char *s, dl_window *w, dl_err *e);
/* The spelling dl_window_parse reads back ("kaiser:8.6"); returns length. */
int dl_window_format(const dl_window *w, char *buf, size_t size);
/* The periodic window of length n >= 1 into out[0..n).  DL_ENUM if GSL
 * fails on I0 (it cannot for a finite beta >= 0, which parse ensures). */
int dl_window_fill(const dl_window *w, int n, double *out, dl_err *e);
double dl_window_cg(const double *w, int n);
double dl_window_enbw(const double *w, int n);

/* ---- enumerated options: one name table each ---- */

typedef enum { DL_DETREND_NONE, DL_DETREND_CONSTANT, DL_DETREND_LINEAR } dl_detrend_kind;
typedef enum { DL_SCALING_DENSITY, DL_SCALING_SPECTRUM } dl_scaling_kind;
typedef enum { DL_MODE_PSD, DL_MODE_MAGNITUDE, DL_MODE_ANGLE, DL_MODE_COMPLEX } dl_mode_kind;
typedef enum { DL_OPT_DETREND, DL_OPT_SCALING, DL_OPT_MODE } dl_spectral_opt;

/* Value of name s for option `which`, or DL_EUSAGE with the choices in e. */
int dl_spectral_parse(dl_spectral_opt which, const char *s, int *val, dl_err *e);
const char *dl_spectral_name(dl_spectral_opt which, int val);

/* Remove nothing, the mean, or the least-squares line from x[0..n). */
void dl_detrend(double *x, int n, dl_detrend_kind kind);

/* ---- STFT ---- */

/* Largest nperseg and nfft: 2^28 samples is a 2 GiB segment buffer, and
 * keeps every bin and byte count of a frame inside an int. */
#define DL_STFT_MAX (1 << 28)

typedef struct dl_stft_opts {
	dl_window window;
	int nperseg;    /* segment length, 1..DL_STFT_MAX */
	int noverlap;   /* < nperseg; negative: nperseg/8 (scipy's default) */
	int nfft;       /* nperseg..DL_STFT_MAX; 0: nperseg */
	dl_detrend_kind detrend;
	dl_scaling_kind scaling;
	dl_mode_kind mode;
	int db;         /* psd and magnitude only */
	int effort;     /* FFTW planning, as dl_fft_alloc */
	double fs;      /* sample rate, Hz, > 0 with 1/fs finite */
} dl_stft_opts;

/* hann, 2048, nperseg/8, nfft = nperseg, constant, density, psd, fs 1. */
void dl_stft_opts_default(dl_stft_opts *o);
/* Resolve the defaults (noverlap < 0, nfft 0) in place and check every
 * field; DL_EUSAGE naming the first bad one. */
int dl_stft_opts_check(dl_stft_opts *o, dl_err *e);

typedef struct dl_stft dl_stft;

/* A record of n samples from time t0 for options o (checked), from input
 * name (for messages): DL_EDATA when it is shorter than one segment,
 * DL_ENUM when the time of its last frame overflows a double. */
int dl_stft_check_record(const dl_stft_opts *o, long n, double t0, const char *name, dl_err *e);

/* Checked options in, plan made once.  NULL and e filled on failure
 * (DL_ENUM when the scale S is not a finite positive double: a sample rate
 * near the ends of the double range). */
dl_stft *dl_stft_alloc(const dl_stft_opts *o, dl_err *e);
void dl_stft_free(dl_stft *s);
const dl_stft_opts *dl_stft_opts_of(const dl_stft *s);
int dl_stft_nfreq(const dl_stft *s);          /* nfft/2 + 1 */
int dl_stft_width(const dl_stft *s);          /* doubles per bin: 2 for complex, else 1 */
long dl_stft_nframes(const dl_stft *s, long n); /* segments in n samples (0 if n < nperseg) */
double dl_stft_time(const dl_stft *s, long j);  /* centre of segment j after sample 0, s */
double dl_stft_freq(const dl_stft *s, int k);   /* k fs / nfft, Hz */
const double *dl_stft_freqs(const dl_stft *s);  /* the nfreq of them */
const double *dl_stft_window(const dl_stft *s); /* nperseg values */
double dl_stft_cg(const dl_stft *s);
double dl_stft_enbw(const dl_stft *s);          /* bins of fs/nperseg */
/* The columns of the output for values in unit u (a column's unit, "" for
 * none): "t[s] f[Hz] psd[u^2/Hz]" and the like (see the mode table above),
 * and with --db the reference of 0 dB ("1 u^2/Hz") in dbref, "" without. */
void dl_stft_columns(const dl_stft *s, const char *u, char *cols, size_t ncols, char *dbref, size_t nref);
/* The header lines that describe s on a record of n samples, in order:
 * window nperseg noverlap nfft detrend scaling mode db coherent_gain
 * enbw_bins enbw_hz df nfreq nframes frame_time convention (the scaling
 * convention in words).  Returns the key of line i < DL_STFT_NMETA and
 * writes its value into val[0..size). */
#define DL_STFT_NMETA 16
const char *dl_stft_meta(const dl_stft *s, long n, int i, char *val, size_t size);

/* One segment: seg[0..nperseg) (not modified) to out[0..nfreq*width),
 * bin-major, (re, im) pairs for complex.  DL_OK, or DL_ENUM when a value
 * overflows a double (an input near the top of the double range; the angle
 * of an overflowed transform counts too). */
int dl_stft_frame(dl_stft *s, const double *seg, double *out, dl_err *e);

/* ---- peaks and ridges ---- */

typedef struct dl_peak {
	int k;         /* bin of the local maximum */
	double bin;    /* interpolated position, fractional bin index */
	double value;  /* interpolated height, in the units of the input */
} dl_peak;

/* Vertex of the parabola through (-1, a), (0, b), (1, c) with b the
 * largest: returns the offset d in [-0.5, 0.5] and stores the height in
 * *height.  Flat data (a = b = c) gives d = 0. */
double dl_peak_parabola(double a, double b, double c, double *height);

/* Local maxima of v[0..n) whose bin lies in [k0, k1] (neighbours outside
 * the band count, so a band edge is a peak only if it is a true local
 * maximum), strongest first, at most max of them into out; returns how
 * many.  Position and height are the vertex of a parabola through the
 * three bins around the maximum, fitted to log v when logscale (v is a
 * power or a magnitude, > 0; a non-positive neighbour gives no
 * interpolation) or to v itself (v already in dB).  On log power the
 * parabola is exact for a Gaussian window; the worst errors for a pure
 * sinusoid between bins are in docs/stft.md (hann: 0.06 bin without
 * zero padding). */
int dl_peak_find(const double *v, int n, int k0, int k1, int logscale, int max, dl_peak *out);

/* Ridge tracker: nridge ridges followed from frame to frame.  The first
 * frame with peaks gives them in order of frequency; later frames give
 * each ridge the unused peak nearest to its prediction (straight on from
 * its last two points, so that crossing ridges keep their identity),
 * pairs taken greedily in order of distance, ignoring peaks farther than
 * max_jump Hz from the prediction (0: no limit).  A ridge with no peak
 * reports its prediction (0 before its first peak), height 0, found 0. */
typedef struct dl_ridges dl_ridges;
dl_ridges *dl_ridges_alloc(int nridge, int maxpeak, double max_jump, dl_err *e);
void dl_ridges_free(dl_ridges *r);
/* Peaks of one frame: frequencies pf[0..np), heights pv[0..np), np at
 * most the maxpeak given to dl_ridges_alloc (extra ones are ignored).  Writes
 * each ridge's frequency f[i], height v[i] (0 when not found) and found[i]. */
void dl_ridges_update(dl_ridges *r, const double *pf, const double *pv, int np,
                      double *f, double *v, int *found);

#endif
