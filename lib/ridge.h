/* ridge.h: the analysis of tools/ridges.  Spectral peaks of each frame of a
 * spectrogram (an stft stream) in frequency bands, followed as ridges,
 * shaft-order lines from a speed signal, and one summary row per ridge over
 * a window of frames.
 *
 * Peaks and the frame-to-frame tracker are spectral.h's (dl_peak_find,
 * dl_ridges_*): this module runs them band by band on frames of uniform
 * bins.  A band [lo, hi] covers the bins k with lo <= f_k <= hi (1e-9 of a
 * bin of slack against rounding); N peaks per band go to N ridges.
 *
 * Speed: column NAME of a stream with a time column t, converted to Hz by
 * its unit (rad/s: 1/(2 pi); Hz, 1/s: 1; rpm, 1/min: 1/60), averaged over
 * each frame's segment [t - h, t + h], h = nperseg/(2 fs) from the stft
 * header (linear interpolation between the two samples around t when none
 * falls inside); order line k: k x speed, Hz.
 *
 * Summary over the frames whose centre t lies in [win_lo, win_hi] (or the
 * last `last` s before the last frame's centre), counting the frames where
 * the ridge found a peak.  median: f the median of the per-frame
 * interpolated frequencies, f_q1 and f_q3 their quartiles, p the median
 * height, speed the median frame speed, order<k> = k x that, t_pick the
 * median frame time; quantiles by gsl_stats_quantile_from_sorted_data
 * (linear between order statistics, Hyndman-Fan type 7, numpy's default).
 * max: the one frame with the highest peak (peak hold): its t, f, p and
 * speed, f_q1 = f_q3 = f.
 */
#ifndef DL_RIDGE_H
#define DL_RIDGE_H

#include <stddef.h>

#include "err.h"
#include "stream.h"

#define DL_RIDGE_MAX_BANDS 16
#define DL_RIDGE_MAX_ORDERS 16
#define DL_RIDGE_MAX 16  /* ridges in all: bands x ridges per band */
/* values in a per-frame row (t, f p found per ridge, speed, orders) and
 * in a summary row (ridge band_lo band_hi nframes t f q1 q3 p, speed, orders) */
#define DL_RIDGE_ROW_MAX (1 + 3 * DL_RIDGE_MAX + 1 + DL_RIDGE_MAX_ORDERS)

typedef enum { DL_SUMMARY_NONE, DL_SUMMARY_MEDIAN, DL_SUMMARY_MAX } dl_summary_kind;

typedef struct dl_ridge_opts {
	double lo[DL_RIDGE_MAX_BANDS], hi[DL_RIDGE_MAX_BANDS];  /* bands, Hz */
	int nband;            /* 0: one band, the whole spectrum */
	int nridge;           /* ridges per band, >= 1 */
	double max_jump;      /* Hz; 0: no limit */
	const char *speed;    /* speed stream, NULL: none */
	const char *speed_col;  /* NULL: its only column besides t */
	double orders[DL_RIDGE_MAX_ORDERS];
	int norder;           /* 0 with a speed: 2 and 4 */
	dl_summary_kind summary;
	double win_lo, win_hi;  /* summary window of frame centres, s (may be infinite) */
	double last;          /* > 0: the last `last` s before the last frame instead */
} dl_ridge_opts;

/* One band of the whole spectrum, one ridge, no speed, no summary, the
 * window open. */
void dl_ridge_opts_default(dl_ridge_opts *o);
/* Resolve the defaults (nband, norder) in place; DL_EUSAGE when there are
 * more than DL_RIDGE_MAX ridges in all. */
int dl_ridge_opts_check(dl_ridge_opts *o, dl_err *e);

/* Hz per unit of a speed column: rad/s, Hz, 1/s, rpm, 1/min.  0, or -1
 * for any other unit. */
int dl_ridge_unit_hz(const char *unit, double *hz);

/* A speed signal in Hz, times increasing, and the half length h of the
 * window it is averaged over. */
typedef struct dl_ridge_speed {
	double *t, *v, half;
	long n, lo;  /* lo: first sample not before the previous window */
} dl_ridge_speed;

/* Read column col (NULL: the only one besides t) of the stream at path.
 * DL_EDATA (DL_EUSAGE when the column is ambiguous) naming the file. */
int dl_ridge_speed_read(const char *path, const char *col, double half, dl_ridge_speed *sp, dl_err *e);
/* Mean speed over [t - half, t + half] (see the top): frames in increasing
 * t.  DL_EDATA when t lies outside the signal. */
int dl_ridge_speed_at(dl_ridge_speed *sp, double t, double *hz, dl_err *e);
void dl_ridge_speed_free(dl_ridge_speed *sp);

typedef struct dl_ridge dl_ridge;

/* Checked options o (copied) and the header of the spectrogram spec (read,
 * not kept): DL_EDATA unless it has three columns t f value and a mode of
 * psd or magnitude (a missing mode passes); a "# db = 1" header means the
 * peaks are fitted to dB values, otherwise to log values; with a speed, h
 * comes from its nperseg and fs.  Messages name spec's input. */
dl_ridge *dl_ridge_alloc(const dl_ridge_opts *o, const dl_reader *spec, dl_err *e);
void dl_ridge_free(dl_ridge *r);
/* Read the speed stream of the options (nothing without one). */
int dl_ridge_read_speed(dl_ridge *r, dl_err *e);
int dl_ridge_logscale(const dl_ridge *r);
double dl_ridge_speed_window(const dl_ridge *r);  /* 2 h, s */
/* The "# columns:" of the output, per frame or summary; unit: the input's
 * value unit. */
void dl_ridge_columns(const dl_ridge *r, const char *unit, char *buf, size_t size);

/* One frame at centre time t: bins f[0..n) (uniform, increasing, n >= 3)
 * with values v.  Writes the frame's row into row[0..DL_RIDGE_ROW_MAX)
 * and returns its length; with a summary the row is kept for
 * dl_ridge_summary instead and 0 is returned.  -1 and e on failure. */
int dl_ridge_frame(dl_ridge *r, double t, const double *f, const double *v, int n, double *row, dl_err *e);
/* Ridges in all (the summary rows). */
int dl_ridge_count(const dl_ridge *r);
/* The summary row of ridge i < dl_ridge_count over the kept frames into
 * out[0..DL_RIDGE_ROW_MAX); returns its length, or -1 and e (no frames, or
 * no peak of ridge i in the window). */
int dl_ridge_summary(const dl_ridge *r, int i, double *out, dl_err *e);

#endif
