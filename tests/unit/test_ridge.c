/* test_ridge.c: lib/ridge against analytic values.
 *
 *  - units: rad/s, Hz, 1/s, rpm, 1/min to Hz; anything else refused.
 *  - speed: the mean of a linear ramp over a window of samples symmetric
 *    about t is its value at t; between two samples with none in the
 *    window, linear interpolation, exact on a line; outside the signal
 *    refused; a stream in rpm read as Hz; its errors named.
 *  - frames: Gaussian peaks, whose logarithm is a parabola, so that the
 *    three-point vertex is exact: positions and heights to rounding, in two
 *    bands, with the speed and the order lines; a band far off the spectrum
 *    finds nothing.
 *  - summary: the type-7 median and quartiles of known per-frame
 *    frequencies (closed forms), the peak-hold frame, --window and --last,
 *    no peak in the window refused.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ridge.h"
#include "tap.h"

#define NF 10      /* frames, at t = 0 .. 9 s */
#define NBIN 64    /* bins of 0.5 Hz */
#define DF 0.5

/* A file under /tmp holding text; its path in path (at least 32 bytes). */
static void tmpfile_with(char *path, const char *text)
{
	int fd;
	strcpy(path, "/tmp/test_ridge_XXXXXX");
	if ((fd = mkstemp(path)) < 0 || write(fd, text, strlen(text)) != (ssize_t)strlen(text)) {
		diag("cannot write %s", path);
		exit(1);
	}
	close(fd);
}

/* The speed stream: t from -5 to 20 s every 0.01 s, w[rpm] = 60 (1 + t/2):
 * 1 + t/2 Hz. */
static void speed_file(char *path)
{
	static char text[200000];
	size_t n = (size_t)snprintf(text, sizeof text, "# columns: t[s] w[rpm]\n");
	for (int i = -500; i <= 2000; i++)
		n += (size_t)snprintf(text + n, sizeof text - n, "%.17g %.17g\n", i / 100.0, 60 * (1 + 0.5 * (i / 100.0)));
	tmpfile_with(path, text);
}

static void test_units_and_speed(void)
{
	double hz, t[3] = {0, 1, 2}, v[3] = {0, 10, 40};
	dl_ridge_speed sp = {t, v, 0.1, 3, 0};
	dl_err e = {0};
	char path[32];

	ok(dl_ridge_unit_hz("rad/s", &hz) == 0 && hz == 1 / (2 * M_PI), "rad/s: 1/(2 pi) Hz");
	ok(dl_ridge_unit_hz("rpm", &hz) == 0 && hz == 1 / 60.0 && dl_ridge_unit_hz("1/min", &hz) == 0,
	   "rpm, 1/min: 1/60 Hz");
	ok(dl_ridge_unit_hz("Hz", &hz) == 0 && hz == 1 && dl_ridge_unit_hz("1/s", &hz) == 0, "Hz, 1/s: 1");
	ok(dl_ridge_unit_hz("deg/s", &hz) == -1 && dl_ridge_unit_hz("", &hz) == -1, "deg/s and no unit refused");

	/* no sample within 0.1 s: the line through the two around t */
	ok(dl_ridge_speed_at(&sp, 0.5, &hz, &e) == DL_OK && hz == 5, "interpolated between samples: 5 (%g)", hz);
	ok(dl_ridge_speed_at(&sp, 1.25, &hz, &e) == DL_OK && hz == 17.5, "interpolated: 17.5 (%g)", hz);
	ok(dl_ridge_speed_at(&sp, 2, &hz, &e) == DL_OK && hz == 40, "on a sample: its value");
	ok(dl_ridge_speed_at(&sp, 2.5, &hz, &e) == DL_EDATA && strstr(e.msg, "outside the speed stream (0 to 2 s)"),
	   "outside: %s", e.msg);

	speed_file(path);
	if (dl_ridge_speed_read(path, NULL, 1.0, &sp, &e) != DL_OK)
		diag("%s", e.msg);
	{
		double worst = 0;
		for (double tc = 0; tc <= 9; tc += 0.5) {
			dl_ridge_speed_at(&sp, tc, &hz, &e);
			worst = fmax(worst, fabs(hz - (1 + 0.5 * tc)));
		}
		ok(sp.n == 2501 && worst < 1e-13, "rpm stream: mean over [t-1, t+1] s of 1 + t/2 Hz is 1 + t/2 (worst %.1e)",
		   worst);
	}
	dl_ridge_speed_free(&sp);
	remove(path);

	tmpfile_with(path, "# columns: t[s] w[deg/s]\n0 1\n1 2\n");
	ok(dl_ridge_speed_read(path, NULL, 1, &sp, &e) == DL_EDATA && strstr(e.msg, "unit 'deg/s': want rad/s, Hz or rpm"),
	   "unit refused: %s", e.msg);
	remove(path);
	tmpfile_with(path, "# columns: t[s] w[Hz] z[Hz]\n0 1 1\n1 2 2\n");
	ok(dl_ridge_speed_read(path, NULL, 1, &sp, &e) == DL_EUSAGE && strstr(e.msg, "(one of: w z)"),
	   "two speed columns, none named: %s", e.msg);
	ok(dl_ridge_speed_read(path, "z", 1, &sp, &e) == DL_OK && sp.n == 2, "... the one named is read");
	dl_ridge_speed_free(&sp);
	remove(path);
	tmpfile_with(path, "# columns: t[s] w[Hz]\n0 1\n1 2\n1 3\n");
	ok(dl_ridge_speed_read(path, NULL, 1, &sp, &e) == DL_EDATA && strstr(e.msg, "record 3: time 1 does not increase"),
	   "time not increasing: %s", e.msg);
	remove(path);
}

/* Frame j: Gaussians of width 1 Hz at 5 + 0.1 j Hz (height 1 + j) and at
 * 20 + 0.05 j Hz (height 2). */
static void frame(int j, double *f, double *v)
{
	for (int k = 0; k < NBIN; k++) {
		double a = k * DF - (5 + 0.1 * j), b = k * DF - (20 + 0.05 * j);
		f[k] = k * DF;
		v[k] = (1 + j) * exp(-0.5 * a * a) + 2 * exp(-0.5 * b * b);
	}
}

/* A ridge analysis of the NF frames with options o; rows[j] the per-frame
 * rows (summary off). */
static dl_ridge *run(dl_ridge_opts *o, const char *spec, double rows[][DL_RIDGE_ROW_MAX], dl_err *e)
{
	double f[NBIN], v[NBIN], row[DL_RIDGE_ROW_MAX];
	char path[32];
	dl_reader *r;
	dl_ridge *rg;

	tmpfile_with(path, spec);
	r = dl_reader_open(path, e);
	remove(path);
	if (!r || dl_ridge_opts_check(o, e) != DL_OK || !(rg = dl_ridge_alloc(o, r, e))) {
		dl_reader_free(r);
		return NULL;
	}
	dl_reader_free(r);
	if (dl_ridge_read_speed(rg, e) != DL_OK) {
		dl_ridge_free(rg);
		return NULL;
	}
	for (int j = 0; j < NF; j++) {
		int n;
		frame(j, f, v);
		if ((n = dl_ridge_frame(rg, j, f, v, NBIN, row, e)) < 0) {
			dl_ridge_free(rg);
			return NULL;
		}
		if (rows)
			memcpy(rows[j], row, sizeof row);
	}
	return rg;
}

static const char *spec_psd = "# mode = psd\n# nperseg = 8\n# fs = 4\n# columns: t[s] f[Hz] psd[u^2/Hz]\n";

static void test_frames(void)
{
	double rows[NF][DL_RIDGE_ROW_MAX], wf = 0, wp = 0, ws = 0;
	dl_ridge_opts o;
	dl_err e = {0};
	dl_ridge *rg;
	char path[32], cols[400];

	speed_file(path);
	dl_ridge_opts_default(&o);
	o.lo[0] = 0, o.hi[0] = 12, o.lo[1] = 12, o.hi[1] = 32, o.nband = 2;
	o.speed = path;
	if (!(rg = run(&o, spec_psd, rows, &e)))
		diag("%s", e.msg);
	for (int j = 0; rg && j < NF; j++) {
		wf = fmax(wf, fmax(fabs(rows[j][1] - (5 + 0.1 * j)), fabs(rows[j][4] - (20 + 0.05 * j))));
		wp = fmax(wp, fmax(fabs(rows[j][2] / (1 + j) - 1), fabs(rows[j][5] / 2 - 1)));
		ws = fmax(ws, fabs(rows[j][7] - (1 + 0.5 * j)));
		ws = fmax(ws, fabs(rows[j][8] - 2 * rows[j][7]) + fabs(rows[j][9] - 4 * rows[j][7]));
		if (rows[j][0] != j || rows[j][3] != 1 || rows[j][6] != 1)
			wf = INFINITY;
	}
	ok(rg && wf < 1e-12, "Gaussian peaks in two bands: vertex at the true frequency (worst %.1e Hz)", wf);
	ok(rg && wp < 1e-12, "... and at the true height (worst %.1e relative)", wp);
	ok(rg && ws < 1e-13, "speed 1 + t/2 Hz over each segment (h = 8/(2*4) s), orders 2 and 4 (worst %.1e)", ws);
	ok(rg && dl_ridge_speed_window(rg) == 2, "speed window 2h = nperseg/fs = 2 s");
	if (rg)
		dl_ridge_columns(rg, "u^2/Hz", cols, sizeof cols);
	ok(rg && strcmp(cols, "t[s] f1[Hz] p1[u^2/Hz] found1 f2[Hz] p2[u^2/Hz] found2 speed[Hz] "
	                      "order2[Hz] order4[Hz]") == 0, "columns: %s", cols);
	dl_ridge_free(rg);
	remove(path);

	dl_ridge_opts_default(&o);
	o.lo[0] = 1e300, o.hi[0] = 2e300, o.nband = 1;
	rg = run(&o, spec_psd, rows, &e);
	ok(rg && rows[0][1] == 0 && rows[0][2] == 0 && rows[0][3] == 0, "a band far above the spectrum: no peak found");
	dl_ridge_free(rg);
	dl_ridge_opts_default(&o);
	o.lo[0] = 6, o.hi[0] = 12, o.nband = 1;  /* the left Gaussian's flank only: no maximum */
	rg = run(&o, spec_psd, rows, &e);
	ok(rg && rows[0][3] == 0, "a band cut through a flank gives no edge peak");
	dl_ridge_free(rg);

	dl_ridge_opts_default(&o);
	ok(!run(&o, "# mode = angle\n# columns: t[s] f[Hz] angle[rad]\n", NULL, &e) && e.code == DL_EDATA &&
	   strstr(e.msg, "peaks need --mode psd or magnitude"), "angle stream refused: %s", e.msg);
	ok(!run(&o, "# columns: t[s] f[Hz] re im\n", NULL, &e) && strstr(e.msg, "4 columns, want t f value"),
	   "complex stream refused: %s", e.msg);
	o.speed = "/nonexistent";
	ok(!run(&o, "# columns: t[s] f[Hz] p\n", NULL, &e) && strstr(e.msg, "--speed needs the segment length"),
	   "speed without the stft header's nperseg: %s", e.msg);
	dl_ridge_opts_default(&o);
	o.nband = 4, o.nridge = 5;
	ok(dl_ridge_opts_check(&o, &e) == DL_EUSAGE && strstr(e.msg, "4 bands x 5 ridges: at most 16"), "%s", e.msg);
	dl_ridge_opts_default(&o);
	o.speed = "x";
	ok(dl_ridge_opts_check(&o, &e) == DL_OK && o.nband == 1 && isinf(o.hi[0]) && o.norder == 2 && o.orders[1] == 4,
	   "defaults: the whole spectrum; orders 2, 4 with a speed");
}

static void test_summary(void)
{
	double out[DL_RIDGE_ROW_MAX];
	dl_ridge_opts o;
	dl_err e = {0};
	dl_ridge *rg;
	char path[32], cols[400];
	int n;

	speed_file(path);
	dl_ridge_opts_default(&o);
	o.lo[0] = 0, o.hi[0] = 12, o.nband = 1;
	o.speed = path;
	o.summary = DL_SUMMARY_MEDIAN;
	rg = run(&o, spec_psd, NULL, &e);
	/* f_j = 5 + 0.1 j, j = 0..9: type 7, h = q (n - 1): median (f_4 + f_5)/2, q1 at h = 2.25, q3 at 6.75 */
	n = rg ? dl_ridge_summary(rg, 0, out, &e) : -1;
	ok(n == 12 && out[0] == 1 && out[1] == 0 && out[2] == 12 && out[3] == NF,
	   "median row: ridge 1, band 0:12, 10 frames");
	ok(n == 12 && out[4] == 4.5 && fabs(out[5] - 5.45) < 1e-12 && fabs(out[6] - 5.225) < 1e-12 &&
	   fabs(out[7] - 5.675) < 1e-12, "t 4.5, f 5.45, quartiles 5.225 and 5.675 Hz (%.15g %.15g %.15g)", out[5], out[6],
	   out[7]);
	ok(n == 12 && fabs(out[8] - 5.5) < 1e-12 && fabs(out[9] - 3.25) < 1e-12 && fabs(out[10] - 6.5) < 1e-12,
	   "median height 5.5, speed 1 + 4.5/2 = 3.25 Hz, order 2 6.5 Hz");
	if (rg)
		dl_ridge_columns(rg, "u", cols, sizeof cols);
	ok(rg && strcmp(cols, "ridge band_lo[Hz] band_hi[Hz] nframes t_pick[s] f[Hz] f_q1[Hz] f_q3[Hz] p[u] speed[Hz] "
	                      "order2[Hz] order4[Hz]") == 0, "summary columns");
	dl_ridge_free(rg);

	o.summary = DL_SUMMARY_MAX;
	rg = run(&o, spec_psd, NULL, &e);
	n = rg ? dl_ridge_summary(rg, 0, out, &e) : -1;
	ok(n == 12 && out[4] == 9 && fabs(out[5] - 5.9) < 1e-12 && out[6] == out[5] && out[7] == out[5] &&
	   fabs(out[8] - 10) < 1e-11 && fabs(out[9] - 5.5) < 1e-12 && fabs(out[11] - 22) < 1e-11,
	   "max: the highest frame (t 9, f 5.9 Hz, p 10), its speed 5.5 Hz and order 4 22 Hz");
	dl_ridge_free(rg);

	o.summary = DL_SUMMARY_MEDIAN;
	o.win_lo = 2, o.win_hi = 5;
	rg = run(&o, spec_psd, NULL, &e);
	n = rg ? dl_ridge_summary(rg, 0, out, &e) : -1;
	ok(n == 12 && out[3] == 4 && out[4] == 3.5 && fabs(out[5] - 5.35) < 1e-12, "--window 2:5: frames 2..5, f 5.35 Hz");
	dl_ridge_free(rg);
	o.win_lo = -INFINITY, o.win_hi = INFINITY, o.last = 3;
	rg = run(&o, spec_psd, NULL, &e);
	n = rg ? dl_ridge_summary(rg, 0, out, &e) : -1;
	ok(n == 12 && out[3] == 4 && out[4] == 7.5 && fabs(out[5] - 5.75) < 1e-12, "--last 3: frames 6..9, f 5.75 Hz");
	dl_ridge_free(rg);
	o.last = 0, o.win_lo = 100;
	rg = run(&o, spec_psd, NULL, &e);
	ok(rg && dl_ridge_summary(rg, 0, out, &e) == -1 && e.code == DL_EDATA &&
	   strstr(e.msg, "ridge 1 (band 0:12 Hz) found no peak in any frame of the window 100 to inf s"), "%s", e.msg);
	dl_ridge_free(rg);
	remove(path);
}

int main(void)
{
	test_units_and_speed();
	test_frames();
	test_summary();
	return done_testing();
}
