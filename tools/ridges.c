/* ridges: spectral peaks per frame of a spectrogram, tracked as ridges, with
 * shaft-order lines k x speed for overlay.
 *
 * Synopsis
 *   ridges [--band LO:HI]... [--ridges N] [--max-jump HZ]
 *          [--speed FILE [--speed-col NAME] [--orders 2,4]]
 *          [--summary median|max [--window FROM:TO | --last S]] [-o FILE] [FILE|-]
 *
 * Input: an stft stream (--mode psd or magnitude, linear or --db), blocks
 * of "t f value" rows, one block per frame.
 *
 * Maths (lib/spectral.h): in each band and frame, the N strongest local
 * maxima (bins whose neighbours are lower; a band edge counts only if it is
 * a true maximum).  Each is refined by the vertex of a parabola through the
 * three bins around it, on log power (linear input) or on the dB values:
 * exact for a Gaussian window, worst 0.016 bin for hann (docs/stft.md).
 * The N peaks of a band are handed to N ridges: the first frame in order
 * of frequency, then each ridge takes the peak nearest to where it was
 * going (straight on from its last two points), at most --max-jump away.
 *
 * Orders: speed from column NAME of a stream with a time column t (rad/s,
 * Hz or rpm by the column's unit), averaged over each frame's segment
 * [t - nperseg/(2 fs), t + nperseg/(2 fs)] (linear interpolation when no
 * sample falls inside), times each order k, in Hz: f_k = k speed.
 *
 * Output columns, one row per frame:
 *   t[s]  then per ridge i (bands in order, N each): f<i>[Hz] p<i>[unit of
 *   the input] found<i> (1 if a peak was taken, 0 if the ridge coasted on
 *   its prediction with height 0), then speed[Hz] and order<k>[Hz] per order.
 *
 * Summary (--summary): instead of one row per frame, one row per ridge over
 * the frames whose centre t lies in the window (--window FROM:TO in s,
 * either side open; --last S: the last S seconds before the last frame's
 * centre; default every frame), counting only frames where the ridge found
 * a peak.  median: f = median of the per-frame interpolated frequency,
 * f_q1, f_q3 its quartiles (linear interpolation between order statistics,
 * numpy's default), p the median height, speed the median frame speed and
 * order<k> = k x that; t_pick the median frame time.  max: the one frame
 * with the highest peak (a peak-hold reading): its t, f, p and speed;
 * f_q1 = f_q3 = f.  Columns:
 *   ridge band_lo[Hz] band_hi[Hz] nframes t_pick[s] f[Hz] f_q1[Hz] f_q3[Hz]
 *   p[unit] then speed[Hz] order<k>[Hz] with --speed.
 *
 * Example
 *   simulate -p case.par | stft -c dthetaL --db | \
 *     ridges --band 5:60 --band 60:200 --speed run.txt --speed-col dthetaL --orders 2,4
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "num.h"
#include "spectral.h"
#include "stream.h"

#define PROG "ridges"
#define MAX_BANDS 16
#define MAX_ORDERS 16
#define MAX_RIDGES 16

typedef struct opts {
	const char *in, *out, *speed, *speed_col;
	double lo[MAX_BANDS], hi[MAX_BANDS], orders[MAX_ORDERS], max_jump;
	double win_lo, win_hi, last; /* summary window; last > 0: relative to the last frame */
	int nband, nridge, norder, digits;
	int summary; /* 0 per-frame rows, SUM_MEDIAN, SUM_MAX */
} opts;
enum { SUM_MEDIAN = 1, SUM_MAX = 2 };

static void usage(FILE *f)
{
	fputs("Usage: ridges [OPTION]... [FILE|-]\n"
	      "Peaks per frame of an stft stream, tracked as ridges; shaft-order lines.\n\n"
	      "      --band LO:HI      frequency band in Hz (repeatable) [whole spectrum]\n"
	      "      --ridges N        ridges per band (the N strongest peaks) [1]\n"
	      "      --max-jump HZ     largest move of a ridge from its prediction [no limit]\n"
	      "      --speed FILE      stream with the shaft speed (time column t)\n"
	      "      --speed-col NAME  its speed column, unit rad/s, Hz or rpm [the only one]\n"
	      "      --orders LIST     orders to draw, e.g. 2,4 [2,4 with --speed]\n"
	      "      --summary median|max  one row per ridge over a window of frames: the\n"
	      "                        median interpolated peak, or the highest frame's\n"
	      "      --window FROM:TO  frames with centre in [FROM, TO] s (either side open)\n"
	      "      --last S          frames in the last S s before the last frame's centre\n"
	      "      --digits N        significant digits [17]\n"
	      "  -o, --output FILE     write FILE (atomically) instead of stdout\n"
	      "  -h, --help            this help\n"
	      "      --version         version\n", f);
}

/* Report one command-line problem through lib/err; counts 1. */
#define bad(...) (dl_err_set(&ue, DL_EUSAGE, __VA_ARGS__), dl_err_print(PROG, &ue), 1)
static dl_err ue;

static int parse(int argc, char **argv, opts *o)
{
	enum { O_BAND = 256, O_RIDGES, O_JUMP, O_SPEED, O_SCOL, O_ORDERS, O_DIGITS, O_VERSION, O_SUMMARY, O_WINDOW,
	       O_LAST };
	static const struct option lo[] = {
		{"band", required_argument, 0, O_BAND}, {"ridges", required_argument, 0, O_RIDGES},
		{"max-jump", required_argument, 0, O_JUMP}, {"speed", required_argument, 0, O_SPEED},
		{"speed-col", required_argument, 0, O_SCOL}, {"orders", required_argument, 0, O_ORDERS},
		{"digits", required_argument, 0, O_DIGITS}, {"output", required_argument, 0, 'o'},
		{"summary", required_argument, 0, O_SUMMARY}, {"window", required_argument, 0, O_WINDOW},
		{"last", required_argument, 0, O_LAST},
		{"help", no_argument, 0, 'h'}, {"version", no_argument, 0, O_VERSION}, {0, 0, 0, 0}};
	int c, nbad = 0, have_orders = 0, have_win = 0;
	long l;
	double b[2];

	memset(o, 0, sizeof *o);
	o->nridge = 1;
	o->digits = 17;
	o->win_lo = -INFINITY, o->win_hi = INFINITY;
	opterr = 0;
	while ((c = getopt_long(argc, argv, ":o:h", lo, NULL)) != -1) {
		switch (c) {
		case O_BAND: {
			char tmp[128], *colon;
			snprintf(tmp, sizeof tmp, "%s", optarg);
			colon = strchr(tmp, ':');
			if (colon)
				*colon = '\0';
			if (o->nband == MAX_BANDS)
				nbad += bad("--band: at most %d bands", MAX_BANDS);
			else if (!colon || dl_parse_double(tmp, &b[0]) || dl_parse_double(colon + 1, &b[1]) ||
			         !(b[0] >= 0 && b[1] > b[0]))
				nbad += bad("--band '%s': want LO:HI in Hz with 0 <= LO < HI", optarg);
			else
				o->lo[o->nband] = b[0], o->hi[o->nband++] = b[1];
			break;
		}
		case O_RIDGES:
			if (dl_parse_long(optarg, &l) || l < 1 || l > MAX_RIDGES)
				nbad += bad("--ridges '%s': want 1 to %d", optarg, MAX_RIDGES);
			else
				o->nridge = (int)l;
			break;
		case O_JUMP:
			if (dl_parse_double(optarg, &o->max_jump) || !(o->max_jump > 0))
				nbad += bad("--max-jump '%s': want a positive number of Hz", optarg);
			break;
		case O_SPEED: o->speed = optarg; break;
		case O_SCOL: o->speed_col = optarg; break;
		case O_ORDERS:
			have_orders = 1;
			if ((o->norder = dl_parse_list(optarg, o->orders, MAX_ORDERS)) < 1)
				nbad += bad("--orders '%s': want a list of numbers like 2,4 (at most %d)", optarg, MAX_ORDERS);
			break;
		case O_DIGITS:
			if (dl_parse_long(optarg, &l) || l < 1 || l > 17)
				nbad += bad("--digits '%s': want 1 to 17", optarg);
			else
				o->digits = (int)l;
			break;
		case O_SUMMARY:
			if (strcmp(optarg, "median") == 0)
				o->summary = SUM_MEDIAN;
			else if (strcmp(optarg, "max") == 0)
				o->summary = SUM_MAX;
			else
				nbad += bad("--summary '%s': want median or max", optarg);
			break;
		case O_WINDOW: {
			char tmp[128], *colon;
			have_win = 1;
			snprintf(tmp, sizeof tmp, "%s", optarg);
			colon = strchr(tmp, ':');
			if (colon)
				*colon = '\0';
			o->win_lo = -INFINITY, o->win_hi = INFINITY;
			if (!colon || (*tmp && dl_parse_double(tmp, &o->win_lo)) ||
			    (colon[1] && dl_parse_double(colon + 1, &o->win_hi)) || !(o->win_hi >= o->win_lo))
				nbad += bad("--window '%s': want FROM:TO in s, FROM <= TO, either may be empty", optarg);
			break;
		}
		case O_LAST:
			if (dl_parse_double(optarg, &o->last) || !(o->last > 0) || !isfinite(o->last))
				nbad += bad("--last '%s': want a positive number of seconds", optarg);
			break;
		case 'o': o->out = optarg; break;
		case 'h': usage(stdout); return -1;
		case O_VERSION: printf("ridges %s\n", DL_VERSION); return -1;
		case ':': nbad += bad("option '%s' needs a value", argv[optind - 1]); break;
		default: nbad += bad("unknown option '%s'", argv[optind - 1]); break;
		}
	}
	if (have_orders && !o->speed)
		nbad += bad("--orders needs --speed FILE");
	if (o->speed_col && !o->speed)
		nbad += bad("--speed-col needs --speed FILE");
	if (o->speed && !have_orders) {
		o->orders[0] = 2, o->orders[1] = 4;
		o->norder = 2;
	}
	if ((have_win || o->last > 0) && !o->summary)
		nbad += bad("--window and --last need --summary median|max");
	if (have_win && o->last > 0)
		nbad += bad("--window and --last: give one of them");
	if (o->nband == 0)
		o->lo[0] = 0, o->hi[0] = INFINITY, o->nband = 1;
	if (o->nband * o->nridge > MAX_RIDGES)
		nbad += bad("%d bands x %d ridges: at most %d ridges in all", o->nband, o->nridge, MAX_RIDGES);
	if (argc - optind > 1)
		nbad += bad("one input file at most, got %d", argc - optind);
	else if (argc - optind == 1)
		o->in = argv[optind];
	if (nbad) {
		fputs("Try 'ridges --help'.\n", stderr);
		return 2;
	}
	return 0;
}

/* The speed signal, in Hz, and the half length of a segment. */
typedef struct speed {
	double *t, *v, half;
	long n, lo;  /* lo: first sample not before the previous window */
} speed;

static int read_speed(const opts *o, speed *sp, dl_err *e)
{
	dl_table tab;
	int it, ic = -1;
	double scale;
	const char *u;

	if (dl_table_read(o->speed, &tab, e) != DL_OK)
		return e->code;
	if ((it = dl_reader_find_col(tab.r, "t", e)) < 0)
		goto fail;
	if (o->speed_col) {
		if ((ic = dl_reader_find_col(tab.r, o->speed_col, e)) < 0)
			goto fail;
	} else if (tab.ncols == 2) {
		ic = 1 - it;
	} else {
		dl_err_set(e, DL_EUSAGE, "%s: %d columns: choose the speed with --speed-col NAME",
		           o->speed, tab.ncols);
		goto fail;
	}
	u = dl_reader_unit(tab.r, ic);
	if (strcmp(u, "rad/s") == 0)
		scale = 1 / (2 * 3.14159265358979323846);
	else if (strcmp(u, "Hz") == 0 || strcmp(u, "1/s") == 0)
		scale = 1;
	else if (strcmp(u, "rpm") == 0 || strcmp(u, "1/min") == 0)
		scale = 1 / 60.0;
	else {
		dl_err_set(e, DL_EDATA, "%s: speed column '%s' has unit '%s': want rad/s, Hz or rpm",
		           o->speed, dl_reader_col(tab.r, ic), u);
		goto fail;
	}
	if (tab.nrows < 2) {
		dl_err_set(e, DL_EDATA, "%s: %ld samples of speed, want at least 2", o->speed, tab.nrows);
		goto fail;
	}
	sp->t = malloc(tab.nrows * sizeof *sp->t);
	sp->v = malloc(tab.nrows * sizeof *sp->v);
	if (!sp->t || !sp->v) {
		dl_err_set(e, DL_ENOMEM, "%s: out of memory", o->speed);
		goto fail;
	}
	for (long i = 0; i < tab.nrows; i++) {
		sp->t[i] = dl_table_at(&tab, i, it);
		sp->v[i] = scale * dl_table_at(&tab, i, ic);
		if (i && !(sp->t[i] > sp->t[i - 1])) {
			dl_err_set(e, DL_EDATA, "%s: record %ld: time %.17g does not increase", o->speed, i + 1, sp->t[i]);
			goto fail;
		}
	}
	sp->n = tab.nrows;
	dl_table_free(&tab);
	return DL_OK;
fail:
	dl_table_free(&tab);
	return e->code;
}

/* Mean speed over [t - half, t + half], frames in increasing t. */
static int speed_at(speed *sp, double t, double *v, dl_err *e)
{
	double s = 0;
	long n = 0, i;
	if (t < sp->t[0] || t > sp->t[sp->n - 1])
		return dl_err_set(e, DL_EDATA, "frame at t = %.9g s is outside the speed stream (%.9g to %.9g s)",
		                  t, sp->t[0], sp->t[sp->n - 1]);
	while (sp->lo < sp->n && sp->t[sp->lo] < t - sp->half)
		sp->lo++;
	for (i = sp->lo; i < sp->n && sp->t[i] <= t + sp->half; i++)
		s += sp->v[i], n++;
	if (n) {
		*v = s / n;
		return DL_OK;
	}
	for (i = sp->lo > 0 ? sp->lo - 1 : 0; i + 1 < sp->n && sp->t[i + 1] < t; i++)
		;
	*v = sp->v[i] + (sp->v[i + 1] - sp->v[i]) * (t - sp->t[i]) / (sp->t[i + 1] - sp->t[i]);
	return DL_OK;
}

/* One frame of the spectrogram. */
typedef struct frame {
	double t, *f, *v;
	int n, cap;
} frame;

static int frame_push(frame *fr, double f, double v)
{
	if (fr->n == fr->cap) {
		int nc = fr->cap ? 2 * fr->cap : 1024;
		double *a = realloc(fr->f, nc * sizeof *a), *b;
		if (!a)
			return -1;
		fr->f = a;
		if (!(b = realloc(fr->v, nc * sizeof *b)))
			return -1;
		fr->v = b;
		fr->cap = nc;
	}
	fr->f[fr->n] = f;
	fr->v[fr->n++] = v;
	return 0;
}

typedef struct tracker {
	const opts *o;
	dl_ridges *r[MAX_BANDS];
	speed sp;
	int logscale;
	dl_writer *w;
	double *rows; /* --summary: the per-frame rows, rowlen each */
	long nrows, caprows;
	int rowlen;
} tracker;

static int store_row(tracker *tr, const double *row, int nc)
{
	if (tr->nrows == tr->caprows) {
		long nc2 = tr->caprows ? 2 * tr->caprows : 256;
		double *a = realloc(tr->rows, (size_t)nc2 * nc * sizeof *a);
		if (!a)
			return -1;
		tr->rows = a;
		tr->caprows = nc2;
	}
	memcpy(tr->rows + tr->nrows * nc, row, nc * sizeof *row);
	tr->rowlen = nc;
	tr->nrows++;
	return 0;
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* Quantile q of n sorted values, linear between order statistics (numpy's
 * default, Hyndman-Fan type 7). */
static double quantile(const double *v, long n, double q)
{
	double h = q * (n - 1);
	long i = (long)floor(h);
	if (i >= n - 1)
		return v[n - 1];
	return v[i] + (h - i) * (v[i + 1] - v[i]);
}

/* One row per ridge over the frames in the window (see the top comment). */
static int summarize(tracker *tr, const char *name, dl_err *e)
{
	const opts *o = tr->o;
	int nr = o->nband * o->nridge, nc = tr->rowlen;
	double lo = o->win_lo, hi = o->win_hi;
	double *f = NULL, *p = NULL, *t = NULL, *s = NULL;
	int code = DL_OK;

	if (tr->nrows == 0)
		return dl_err_set(e, DL_EDATA, "%s: no frames", name);
	if (o->last > 0)
		hi = tr->rows[(tr->nrows - 1) * nc], lo = hi - o->last;
	f = malloc(tr->nrows * sizeof *f), p = malloc(tr->nrows * sizeof *p);
	t = malloc(tr->nrows * sizeof *t), s = malloc(tr->nrows * sizeof *s);
	if (!f || !p || !t || !s) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory");
		goto done;
	}
	for (int i = 0; i < nr; i++) {
		double out[9 + 1 + MAX_ORDERS];
		long n = 0, best = -1;
		int k = 0, b = i / o->nridge;
		for (long j = 0; j < tr->nrows; j++) {
			const double *row = tr->rows + j * nc;
			if (row[0] < lo || row[0] > hi || row[3 + 3 * i] == 0)
				continue;
			if (best < 0 || row[2 + 3 * i] > tr->rows[best * nc + 2 + 3 * i])
				best = j;
			t[n] = row[0], f[n] = row[1 + 3 * i], p[n] = row[2 + 3 * i];
			s[n] = o->speed ? row[1 + 3 * nr] : 0;
			n++;
		}
		if (n == 0) {
			code = dl_err_set(e, DL_EDATA, "%s: ridge %d (band %.9g:%.9g Hz) found no peak in any frame of the window %.9g to %.9g s",
			                  name, i + 1, o->lo[b], o->hi[b], lo, hi);
			goto done;
		}
		out[k++] = i + 1;
		out[k++] = o->lo[b];
		out[k++] = o->hi[b];
		out[k++] = (double)n;
		if (o->summary == SUM_MAX) {
			const double *row = tr->rows + best * nc;
			out[k++] = row[0];
			out[k++] = row[1 + 3 * i];
			out[k++] = row[1 + 3 * i];
			out[k++] = row[1 + 3 * i];
			out[k++] = row[2 + 3 * i];
			if (o->speed)
				for (int q = 0; q <= o->norder; q++)
					out[k++] = row[1 + 3 * nr + q];
		} else {
			qsort(t, n, sizeof *t, cmp_double);
			qsort(f, n, sizeof *f, cmp_double);
			qsort(p, n, sizeof *p, cmp_double);
			qsort(s, n, sizeof *s, cmp_double);
			out[k++] = quantile(t, n, 0.5);
			out[k++] = quantile(f, n, 0.5);
			out[k++] = quantile(f, n, 0.25);
			out[k++] = quantile(f, n, 0.75);
			out[k++] = quantile(p, n, 0.5);
			if (o->speed) {
				double sm = quantile(s, n, 0.5);
				out[k++] = sm;
				for (int q = 0; q < o->norder; q++)
					out[k++] = o->orders[q] * sm;
			}
		}
		dl_writer_row(tr->w, out, k);
	}
done:
	free(f), free(p), free(t), free(s);
	return code;
}

static int emit(tracker *tr, const frame *fr, const char *name, dl_err *e)
{
	const opts *o = tr->o;
	double row[1 + 3 * MAX_RIDGES + 1 + MAX_ORDERS], df;
	int nc = 0;

	if (fr->n < 3)
		return dl_err_set(e, DL_EDATA, "%s: frame at t = %.9g has %d bins, want at least 3", name, fr->t, fr->n);
	df = fr->f[1] - fr->f[0];
	row[nc++] = fr->t;
	for (int b = 0; b < o->nband; b++) {
		dl_peak pk[MAX_RIDGES];
		double pf[MAX_RIDGES], pv[MAX_RIDGES], f[MAX_RIDGES], v[MAX_RIDGES];
		int found[MAX_RIDGES], np;
		int k0 = (int)fmax(0, ceil((o->lo[b] - fr->f[0]) / df - 1e-9));
		int k1 = (int)fmin(fr->n - 1, floor((fmin(o->hi[b], fr->f[fr->n - 1]) - fr->f[0]) / df + 1e-9));
		np = dl_peak_find(fr->v, fr->n, k0, k1, tr->logscale, o->nridge, pk);
		for (int i = 0; i < np; i++)
			pf[i] = fr->f[0] + pk[i].bin * df, pv[i] = pk[i].value;
		dl_ridges_update(tr->r[b], pf, pv, np, f, v, found);
		for (int i = 0; i < o->nridge; i++) {
			row[nc++] = f[i];
			row[nc++] = v[i];
			row[nc++] = found[i];
		}
	}
	if (o->speed) {
		double s = 0;
		if (speed_at(&tr->sp, fr->t, &s, e) != DL_OK)
			return e->code;
		row[nc++] = s;
		for (int k = 0; k < o->norder; k++)
			row[nc++] = o->orders[k] * s;
	}
	if (o->summary) {
		if (store_row(tr, row, nc) != 0)
			return dl_err_set(e, DL_ENOMEM, "out of memory");
	} else {
		dl_writer_row(tr->w, row, nc);
	}
	return DL_OK;
}

static void header(tracker *tr, const dl_reader *r)
{
	const opts *o = tr->o;
	char cols[4096], b[64];
	const char *u = dl_reader_unit(r, 2);
	size_t n = 0;
	int id = 1;

	dl_writer_meta(tr->w, "tool", "ridges");
	dl_writer_meta(tr->w, "version", "%s", DL_VERSION);
	dl_writer_meta(tr->w, "input", "%s", dl_reader_name(r));
	for (int i = 0; i < o->nband; i++) {
		char key[32];
		snprintf(key, sizeof key, "band%d_hz", i + 1);
		dl_writer_meta(tr->w, key, "%.17g:%.17g", o->lo[i], o->hi[i]);
	}
	dl_writer_meta(tr->w, "ridges_per_band", "%d", o->nridge);
	dl_writer_meta(tr->w, "max_jump_hz", "%s", o->max_jump > 0 ? (dl_format_double(b, o->max_jump, 17), b) : "none");
	dl_writer_meta(tr->w, "interpolation", "parabola through 3 bins on %s", tr->logscale ? "log value" : "dB value");
	if (o->speed) {
		dl_writer_meta(tr->w, "speed", "%s", o->speed);
		dl_writer_meta(tr->w, "speed_col", "%s", o->speed_col ? o->speed_col : "(the only one)");
		dl_writer_meta_double(tr->w, "speed_window_s", 2 * tr->sp.half);
	}
	if (o->summary) {
		dl_writer_meta(tr->w, "summary", "%s", o->summary == SUM_MAX ?
		               "max: the frame with the highest peak of each ridge (peak hold)" :
		               "median: median and quartiles of the per-frame interpolated peak of each ridge");
		if (o->last > 0)
			dl_writer_meta(tr->w, "window", "last %s s before the last frame's centre",
			               (dl_format_double(b, o->last, 17), b));
		else {
			char b2[64];
			dl_format_double(b, o->win_lo, 17), dl_format_double(b2, o->win_hi, 17);
			dl_writer_meta(tr->w, "window", "frame centres in [%s, %s] s", isfinite(o->win_lo) ? b : "start",
			               isfinite(o->win_hi) ? b2 : "end");
		}
		dl_writer_meta(tr->w, "frames_counted", "those where the ridge found a peak (found = 1)");
	}
	dl_writer_meta_from(tr->w, r, "stft.");
	if (o->summary) {
		n += snprintf(cols + n, sizeof cols - n, "ridge band_lo[Hz] band_hi[Hz] nframes t_pick[s] f[Hz] f_q1[Hz] f_q3[Hz] p[%s]", u);
		if (o->speed) {
			n += snprintf(cols + n, sizeof cols - n, " speed[Hz]");
			for (int k = 0; k < o->norder; k++)
				n += snprintf(cols + n, sizeof cols - n, " order%s[Hz]", (dl_format_double(b, o->orders[k], 6), b));
		}
		dl_writer_columns(tr->w, cols);
		return;
	}
	n += snprintf(cols + n, sizeof cols - n, "t[s]");
	for (int bnd = 0; bnd < o->nband; bnd++)
		for (int i = 0; i < o->nridge; i++, id++)
			n += snprintf(cols + n, sizeof cols - n, " f%d[Hz] p%d[%s] found%d", id, id, u, id);
	if (o->speed) {
		n += snprintf(cols + n, sizeof cols - n, " speed[Hz]");
		for (int k = 0; k < o->norder; k++)
			n += snprintf(cols + n, sizeof cols - n, " order%s[Hz]", (dl_format_double(b, o->orders[k], 6), b));
	}
	dl_writer_columns(tr->w, cols);
}

/* Check the stft header, set up the trackers and the speed window. */
static int setup(tracker *tr, const dl_reader *r, dl_err *e)
{
	const char *mode = dl_reader_meta(r, "mode"), *db = dl_reader_meta(r, "db");
	double nperseg, fs;

	if (mode && strcmp(mode, "psd") != 0 && strcmp(mode, "magnitude") != 0)
		return dl_err_set(e, DL_EDATA, "%s: stft mode '%s': peaks need --mode psd or magnitude",
		                  dl_reader_name(r), mode);
	if (dl_reader_ncols(r) != 3)
		return dl_err_set(e, DL_EDATA, "%s: %d columns, want t f value (an stft stream, --mode psd or magnitude)",
		                  dl_reader_name(r), dl_reader_ncols(r));
	tr->logscale = !(db && strcmp(db, "1") == 0);
	for (int b = 0; b < tr->o->nband; b++)
		if (!(tr->r[b] = dl_ridges_alloc(tr->o->nridge, tr->o->nridge, tr->o->max_jump, e)))
			return e->code;
	if (tr->o->speed) {
		if (dl_reader_meta_double(r, "nperseg", &nperseg, e) != DL_OK ||
		    dl_reader_meta_double(r, "fs", &fs, e) != DL_OK)
			return dl_err_prefix(e, "--speed needs the segment length");
		tr->sp.half = 0.5 * nperseg / fs;
		if (read_speed(tr->o, &tr->sp, e) != DL_OK)
			return e->code;
	}
	return DL_OK;
}

int main(int argc, char **argv)
{
	opts o;
	dl_err e = {0};
	dl_reader *r = NULL;
	tracker tr = {0};
	frame fr = {0};
	double row[DL_MAX_COLS];
	int code, st, blank;

	if ((st = parse(argc, argv, &o)) != 0)
		return st < 0 ? 0 : st;
	tr.o = &o;
	if (!(r = dl_reader_open(o.in, &e)) || (code = setup(&tr, r, &e)) != DL_OK ||
	    !(tr.w = dl_writer_open(o.out, o.digits, &e))) {
		code = e.code;
		goto done;
	}
	header(&tr, r);
	code = DL_OK;
	while ((st = dl_reader_next(r, row, &blank, &e)) == 1) {
		if (fr.n && (blank || row[0] != fr.t)) {
			if ((code = emit(&tr, &fr, dl_reader_name(r), &e)) != DL_OK)
				goto done;
			fr.n = 0;
		}
		if (fr.n && !(row[1] > fr.f[fr.n - 1])) {
			code = dl_err_set(&e, DL_EDATA, "%s:%ld: frequency %.17g does not increase within the frame",
			                  dl_reader_name(r), dl_reader_line(r), row[1]);
			goto done;
		}
		fr.t = row[0];
		if (frame_push(&fr, row[1], row[2]) != 0) {
			code = dl_err_set(&e, DL_ENOMEM, "out of memory");
			goto done;
		}
	}
	if (st < 0)
		code = e.code;
	else if (fr.n)
		code = emit(&tr, &fr, dl_reader_name(r), &e);
	else
		code = dl_err_set(&e, DL_EDATA, "%s: no frames", dl_reader_name(r));
	if (code == DL_OK && o.summary)
		code = summarize(&tr, dl_reader_name(r), &e);
done:
	if (tr.w) {
		int cc = dl_writer_close(tr.w, code == DL_OK, code == DL_OK ? &e : NULL);
		if (code == DL_OK)
			code = cc;
	}
	if (code != DL_OK)
		dl_err_print(PROG, &e);
	for (int b = 0; b < MAX_BANDS; b++)
		dl_ridges_free(tr.r[b]);
	free(tr.sp.t);
	free(tr.sp.v);
	free(fr.f);
	free(fr.v);
	free(tr.rows);
	dl_reader_free(r);
	return code;
}
