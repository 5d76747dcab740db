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
 * Maths (lib/ridge.h, lib/spectral.h): in each band and frame, the N
 * strongest local maxima (a band edge counts only if it is a true maximum),
 * each refined by the vertex of a parabola through the three bins around
 * it, on log power (linear input) or on the dB values: exact for a Gaussian
 * window, worst 0.016 bin for hann (docs/stft.md).  The N peaks of a band
 * go to N ridges: the first frame in order of frequency, then each ridge
 * takes the peak nearest to where it was going, at most --max-jump away.
 * Orders: the speed column (rad/s, Hz or rpm by its unit) averaged over
 * each frame's segment, times each order k, in Hz.
 *
 * Output columns, one row per frame:
 *   t[s]  then per ridge i (bands in order, N each): f<i>[Hz] p<i>[unit of
 *   the input] found<i> (1 if a peak was taken, 0 if the ridge coasted on
 *   its prediction with height 0), then speed[Hz] and order<k>[Hz] per order.
 * With --summary, one row per ridge over the frames whose centre lies in
 * the window (--window FROM:TO, either side open; --last S; default all),
 * where the ridge found a peak: median (median and quartiles of the
 * interpolated frequency) or max (the frame with the highest peak):
 *   ridge band_lo[Hz] band_hi[Hz] nframes t_pick[s] f[Hz] f_q1[Hz] f_q3[Hz]
 *   p[unit] then speed[Hz] order<k>[Hz] with --speed.
 *
 * Example
 *   simulate -p case.par | stft -c dthetaL --db | \
 *     ridges --band 5:60 --band 60:200 --speed run.txt --speed-col dthetaL --orders 2,4
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "num.h"
#include "ridge.h"
#include "stream.h"

typedef struct {
	dl_ridge_opts ro;
	const char *in, *out;
	int digits, have_win;
} options;

static void usage(FILE *f)
{
	fputs("usage: ridges [options] [FILE|-]\n"
	      "Peaks per frame of an stft stream, tracked as ridges; shaft-order lines.\n\n"
	      "  --band LO:HI            frequency band in Hz (repeatable, at most 16) [whole spectrum]\n"
	      "  --ridges N              ridges per band, 1..16 (the N strongest peaks) [1]\n"
	      "  --max-jump HZ           largest move of a ridge from its prediction [no limit]\n"
	      "  --speed FILE            stream with the shaft speed (time column t)\n"
	      "  --speed-col NAME        its speed column, unit rad/s, Hz or rpm [the only one]\n"
	      "  --orders LIST           orders to draw, at most 16, e.g. 2,4 [2,4 with --speed]\n"
	      "  --summary median|max    one row per ridge over a window of frames: the\n"
	      "                          median interpolated peak, or the highest frame's\n"
	      "  --window FROM:TO        frames with centre in [FROM, TO] s (either side open)\n"
	      "  --last S                frames in the last S s before the last frame's centre\n"
	      "  --digits N              significant digits, 1..17 [17]\n"
	      "  -o, --output FILE       write FILE (atomically) instead of stdout\n"
	      "  -h, --help, --version\n", f);
}

/* "LO:HI" into lo, hi; an empty side keeps its value when open.  0 or -1. */
static int pair(const char *arg, double *lo, double *hi, int open)
{
	char tmp[128], *colon;
	snprintf(tmp, sizeof tmp, "%s", arg);
	if (!(colon = strchr(tmp, ':')))
		return -1;
	*colon = '\0';
	if ((!open || *tmp) && dl_parse_double(tmp, lo) != 0)
		return -1;
	return (!open || colon[1]) && dl_parse_double(colon + 1, hi) != 0 ? -1 : 0;
}

enum { O_BAND = 256, O_RIDGES, O_JUMP, O_SPEED, O_SCOL, O_ORDERS, O_DIGITS, O_SUMMARY, O_WINDOW, O_LAST };

static int option(int c, const char *arg, void *ctx, dl_err *e)
{
	options *o = ctx;
	dl_ridge_opts *ro = &o->ro;
	long l;
	int n;

	switch (c) {
	case O_BAND:
		if (ro->nband == DL_RIDGE_MAX_BANDS)
			return dl_err_set(e, DL_EUSAGE, "--band: at most %d bands", DL_RIDGE_MAX_BANDS), -1;
		if (pair(arg, &ro->lo[ro->nband], &ro->hi[ro->nband], 0) != 0 ||
		    !(ro->lo[ro->nband] >= 0 && ro->hi[ro->nband] > ro->lo[ro->nband]))
			return dl_err_set(e, DL_EUSAGE, "--band '%s': want LO:HI in Hz with 0 <= LO < HI", arg), -1;
		ro->nband++;
		return 1;
	case O_RIDGES:
		if (dl_cli_long("ridges", arg, 1, DL_RIDGE_MAX, &l, e) != 0)
			return -1;
		ro->nridge = (int)l;
		return 1;
	case O_JUMP: return dl_cli_positive("max-jump", arg, &ro->max_jump, 1, e) == 0 ? 1 : -1;
	case O_SPEED: ro->speed = arg; return 1;
	case O_SCOL: ro->speed_col = arg; return 1;
	case O_ORDERS:
		if ((n = dl_parse_list(arg, ro->orders, DL_RIDGE_MAX_ORDERS)) < 1)
			return dl_err_set(e, DL_EUSAGE, "--orders '%s': want a list of numbers like 2,4 (at most %d)", arg,
			                  DL_RIDGE_MAX_ORDERS), -1;
		ro->norder = n;
		return 1;
	case O_DIGITS: return dl_cli_digits(arg, &o->digits, e) == 0 ? 1 : -1;
	case O_SUMMARY:
		ro->summary = strcmp(arg, "median") == 0 ? DL_SUMMARY_MEDIAN : strcmp(arg, "max") == 0 ? DL_SUMMARY_MAX : 0;
		if (!ro->summary)
			return dl_err_set(e, DL_EUSAGE, "--summary '%s': want median or max", arg), -1;
		return 1;
	case O_WINDOW:
		o->have_win = 1;
		ro->win_lo = -INFINITY, ro->win_hi = INFINITY;
		if (pair(arg, &ro->win_lo, &ro->win_hi, 1) != 0 || !(ro->win_hi >= ro->win_lo))
			return dl_err_set(e, DL_EUSAGE, "--window '%s': want FROM:TO in s, FROM <= TO, either may be empty",
			                  arg), -1;
		return 1;
	case O_LAST: return dl_cli_positive("last", arg, &ro->last, 1, e) == 0 ? 1 : -1;
	case 'o': o->out = arg; return 1;
	case DL_OPT_END:
		if (ro->norder && !ro->speed)
			dl_cli_usage("--orders needs --speed FILE");
		if (ro->speed_col && !ro->speed)
			dl_cli_usage("--speed-col needs --speed FILE");
		if ((o->have_win || ro->last > 0) && !ro->summary)
			dl_cli_usage("--window and --last need --summary median|max");
		if (o->have_win && ro->last > 0)
			dl_cli_usage("--window and --last: give one of them");
		return dl_ridge_opts_check(ro, e) == DL_OK ? 1 : -1;
	}
	return 0;
}

static const struct option longopts[] = {
	{"band", 1, 0, O_BAND}, {"ridges", 1, 0, O_RIDGES}, {"max-jump", 1, 0, O_JUMP}, {"speed", 1, 0, O_SPEED},
	{"speed-col", 1, 0, O_SCOL}, {"orders", 1, 0, O_ORDERS}, {"digits", 1, 0, O_DIGITS},
	{"summary", 1, 0, O_SUMMARY}, {"window", 1, 0, O_WINDOW}, {"last", 1, 0, O_LAST}, {"output", 1, 0, 'o'},
	DL_CLI_LONGOPTS, {0, 0, 0, 0}};

static void header(dl_writer *w, const dl_ridge_opts *o, const dl_ridge *rg, const dl_reader *r)
{
	char cols[4096], b[32], b2[32];

	dl_writer_meta(w, "input", "%s", dl_reader_name(r));
	for (int i = 0; i < o->nband; i++) {
		snprintf(cols, sizeof cols, "band%d_hz", i + 1);
		dl_writer_meta(w, cols, "%.17g:%.17g", o->lo[i], o->hi[i]);
	}
	dl_writer_meta(w, "ridges_per_band", "%d", o->nridge);
	dl_writer_meta(w, "max_jump_hz", "%s", o->max_jump > 0 ? (dl_format_double(b, o->max_jump, 17), b) : "none");
	dl_writer_meta(w, "interpolation", "parabola through 3 bins on %s",
	               dl_ridge_logscale(rg) ? "log value" : "dB value");
	if (o->speed) {
		dl_writer_meta(w, "speed", "%s", o->speed);
		dl_writer_meta(w, "speed_col", "%s", o->speed_col ? o->speed_col : "(the only one)");
		dl_writer_meta_double(w, "speed_window_s", dl_ridge_speed_window(rg));
	}
	if (o->summary) {
		dl_writer_meta(w, "summary", "%s", o->summary == DL_SUMMARY_MAX ?
		               "max: the frame with the highest peak of each ridge (peak hold)" :
		               "median: median and quartiles of the per-frame interpolated peak of each ridge");
		if (o->last > 0)
			dl_writer_meta(w, "window", "last %s s before the last frame's centre",
			               (dl_format_double(b, o->last, 17), b));
		else
			dl_writer_meta(w, "window", "frame centres in [%s, %s] s",
			               isfinite(o->win_lo) ? (dl_format_double(b, o->win_lo, 17), b) : "start",
			               isfinite(o->win_hi) ? (dl_format_double(b2, o->win_hi, 17), b2) : "end");
		dl_writer_meta(w, "frames_counted", "those where the ridge found a peak (found = 1)");
	}
	dl_writer_meta_from(w, r, "stft.");
	dl_ridge_columns(rg, dl_reader_unit(r, 2), cols, sizeof cols);
	dl_writer_columns(w, cols);
}

int main(int argc, char **argv)
{
	options o = {.digits = 17};
	const dl_cli_def cli = {"o:", longopts, usage, 0, 1, &o.in, NULL};
	dl_err e = {0};
	dl_reader *r = NULL;
	dl_writer *w = NULL;
	dl_ridge *rg = NULL;
	dl_block fr = {0};
	double row[DL_RIDGE_ROW_MAX];
	long nframes = 0;
	int code, st, n = 0;

	dl_cli_init("ridges");
	dl_ridge_opts_default(&o.ro);
	if ((code = dl_cli_parse(&cli, argc, argv, option, &o)) != DL_OK)
		return code == DL_CLI_DONE ? 0 : code;
	/* the header checks, then -o, then the long reads */
	if (!(r = dl_reader_open(o.in, &e)) || !(rg = dl_ridge_alloc(&o.ro, r, &e)) ||
	    !(w = dl_writer_open_tool(o.out, o.digits, "ridges", DL_VERSION, &e)) || dl_ridge_read_speed(rg, &e) != DL_OK)
		goto fail;
	header(w, &o.ro, rg, r);
	while ((st = dl_reader_block(r, &fr, &e)) == 1 && (n = dl_ridge_frame(rg, fr.t, fr.y, fr.v, fr.n, row, &e)) >= 0) {
		nframes++;
		if (n > 0)
			dl_writer_row(w, row, n);
	}
	if (st < 0 || n < 0)
		goto fail;
	if (nframes == 0)
		code = dl_err_set(&e, DL_EDATA, "%s: no frames", dl_reader_name(r));
	for (int i = 0; code == DL_OK && o.ro.summary && i < dl_ridge_count(rg); i++) {
		if ((n = dl_ridge_summary(rg, i, row, &e)) < 0)
			goto fail;
		dl_writer_row(w, row, n);
	}
	goto out;
fail:
	code = e.code;
out:
	code = dl_cli_exit(w, code, &e);
	dl_block_free(&fr);
	dl_ridge_free(rg);
	dl_reader_free(r);
	return code;
}
