/* ridge.c: see ridge.h. */
#include "ridge.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>

#include "num.h"
#include "spectral.h"

void dl_ridge_opts_default(dl_ridge_opts *o)
{
	memset(o, 0, sizeof *o);
	o->nridge = 1;
	o->win_lo = -INFINITY;
	o->win_hi = INFINITY;
}

int dl_ridge_opts_check(dl_ridge_opts *o, dl_err *e)
{
	if (o->nband == 0)
		o->lo[0] = 0, o->hi[0] = INFINITY, o->nband = 1;
	if (o->speed && o->norder == 0)
		o->orders[0] = 2, o->orders[1] = 4, o->norder = 2;
	if (o->nband * o->nridge > DL_RIDGE_MAX)
		return dl_err_set(e, DL_EUSAGE, "%d bands x %d ridges: at most %d ridges in all", o->nband, o->nridge,
		                  DL_RIDGE_MAX);
	return DL_OK;
}

/* ---- the speed signal ---- */

int dl_ridge_unit_hz(const char *unit, double *hz)
{
	if (strcmp(unit, "rad/s") == 0)
		*hz = 1 / (2 * 3.14159265358979323846);
	else if (strcmp(unit, "Hz") == 0 || strcmp(unit, "1/s") == 0)
		*hz = 1;
	else if (strcmp(unit, "rpm") == 0 || strcmp(unit, "1/min") == 0)
		*hz = 1 / 60.0;
	else
		return -1;
	return 0;
}

int dl_ridge_speed_read(const char *path, const char *col, double half, dl_ridge_speed *sp, dl_err *e)
{
	dl_table tab;
	int it, ic, code;
	double scale;

	memset(sp, 0, sizeof *sp);
	sp->half = half;
	if ((code = dl_table_read(path, &tab, e)) != DL_OK)
		return code;
	if ((it = dl_reader_find_col(tab.r, "t", e)) < 0 ||
	    (ic = dl_reader_pick_col(tab.r, col, it, "the speed column with --speed-col NAME", e)) < 0) {
		code = e ? e->code : DL_EDATA;
		goto fail;
	}
	if (dl_ridge_unit_hz(dl_reader_unit(tab.r, ic), &scale) != 0) {
		code = dl_err_set(e, DL_EDATA, "%s: speed column '%s' has unit '%s': want rad/s, Hz or rpm", path,
		                  dl_reader_col(tab.r, ic), dl_reader_unit(tab.r, ic));
		goto fail;
	}
	if (tab.nrows < 2) {
		code = dl_err_set(e, DL_EDATA, "%s: %ld samples of speed, want at least 2", path, tab.nrows);
		goto fail;
	}
	sp->t = malloc(tab.nrows * sizeof *sp->t);
	sp->v = malloc(tab.nrows * sizeof *sp->v);
	if (!sp->t || !sp->v) {
		code = dl_err_set(e, DL_ENOMEM, "%s: out of memory", path);
		goto fail;
	}
	for (long i = 0; i < tab.nrows; i++) {
		sp->t[i] = dl_table_at(&tab, i, it);
		sp->v[i] = scale * dl_table_at(&tab, i, ic);
		if (i && !(sp->t[i] > sp->t[i - 1])) {
			code = dl_err_set(e, DL_EDATA, "%s: record %ld: time %.17g does not increase", path, i + 1, sp->t[i]);
			goto fail;
		}
	}
	sp->n = tab.nrows;
	dl_table_free(&tab);
	return DL_OK;
fail:
	dl_table_free(&tab);
	dl_ridge_speed_free(sp);
	return code;
}

int dl_ridge_speed_at(dl_ridge_speed *sp, double t, double *hz, dl_err *e)
{
	double s = 0;
	long n = 0, i;
	if (!(t >= sp->t[0] && t <= sp->t[sp->n - 1]))
		return dl_err_set(e, DL_EDATA, "frame at t = %.9g s is outside the speed stream (%.9g to %.9g s)", t,
		                  sp->t[0], sp->t[sp->n - 1]);
	while (sp->lo < sp->n && sp->t[sp->lo] < t - sp->half)
		sp->lo++;
	for (i = sp->lo; i < sp->n && sp->t[i] <= t + sp->half; i++)
		s += sp->v[i], n++;
	if (n) {
		*hz = s / n;
		return DL_OK;
	}
	for (i = sp->lo > 0 ? sp->lo - 1 : 0; i + 1 < sp->n && sp->t[i + 1] < t; i++)
		;
	*hz = sp->v[i] + (sp->v[i + 1] - sp->v[i]) * (t - sp->t[i]) / (sp->t[i + 1] - sp->t[i]);
	return DL_OK;
}

void dl_ridge_speed_free(dl_ridge_speed *sp)
{
	free(sp->t);
	free(sp->v);
	sp->t = sp->v = NULL;
	sp->n = sp->lo = 0;
}

/* ---- ridges over frames ---- */

struct dl_ridge {
	dl_ridge_opts o;
	char *name;  /* the spectrogram's input, for messages */
	dl_ridges *tr[DL_RIDGE_MAX_BANDS];
	dl_ridge_speed sp;
	double half;
	int logscale;
	double *rows;  /* summary: the per-frame rows, rowlen each */
	long nrows, caprows;
	int rowlen;
};

dl_ridge *dl_ridge_alloc(const dl_ridge_opts *o, const dl_reader *spec, dl_err *e)
{
	const char *mode = dl_reader_meta(spec, "mode"), *db = dl_reader_meta(spec, "db"), *name = dl_reader_name(spec);
	double nperseg, fs;
	dl_ridge *r;

	if (mode && strcmp(mode, "psd") != 0 && strcmp(mode, "magnitude") != 0)
		return dl_err_set(e, DL_EDATA, "%s: stft mode '%s': peaks need --mode psd or magnitude", name, mode), NULL;
	if (dl_reader_ncols(spec) != 3)
		return dl_err_set(e, DL_EDATA, "%s: %d columns, want t f value (an stft stream, --mode psd or magnitude)",
		                  name, dl_reader_ncols(spec)), NULL;
	if (!(r = calloc(1, sizeof *r)) || !(r->name = strdup(name))) {
		free(r);
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	}
	r->o = *o;
	r->logscale = !(db && strcmp(db, "1") == 0);
	r->rowlen = 1 + 3 * o->nband * o->nridge + (o->speed ? 1 + o->norder : 0);
	for (int b = 0; b < o->nband; b++)
		if (!(r->tr[b] = dl_ridges_alloc(o->nridge, o->nridge, o->max_jump, e)))
			goto fail;
	if (o->speed) {
		if (dl_reader_meta_double(spec, "nperseg", &nperseg, e) != DL_OK ||
		    dl_reader_meta_double(spec, "fs", &fs, e) != DL_OK) {
			dl_err_prefix(e, "--speed needs the segment length");
			goto fail;
		}
		if (!(fs > 0 && nperseg >= 1)) {
			dl_err_set(e, DL_EDATA, "%s: stft header nperseg = %g, fs = %g: want nperseg >= 1, fs > 0", name,
			           nperseg, fs);
			goto fail;
		}
		r->half = 0.5 * nperseg / fs;
	}
	return r;
fail:
	dl_ridge_free(r);
	return NULL;
}

void dl_ridge_free(dl_ridge *r)
{
	if (!r)
		return;
	for (int b = 0; b < DL_RIDGE_MAX_BANDS; b++)
		dl_ridges_free(r->tr[b]);
	dl_ridge_speed_free(&r->sp);
	free(r->rows);
	free(r->name);
	free(r);
}

int dl_ridge_read_speed(dl_ridge *r, dl_err *e)
{
	return r->o.speed ? dl_ridge_speed_read(r->o.speed, r->o.speed_col, r->half, &r->sp, e) : DL_OK;
}

int dl_ridge_logscale(const dl_ridge *r) { return r->logscale; }
double dl_ridge_speed_window(const dl_ridge *r) { return 2 * r->half; }
int dl_ridge_count(const dl_ridge *r) { return r->o.nband * r->o.nridge; }

void dl_ridge_columns(const dl_ridge *r, const char *unit, char *cols, size_t size)
{
	const dl_ridge_opts *o = &r->o;
	size_t n = 0;
	char b[32];

	if (o->summary)
		n += snprintf(cols, size, "ridge band_lo[Hz] band_hi[Hz] nframes t_pick[s] f[Hz] f_q1[Hz] f_q3[Hz] p[%s]",
		              unit);
	else
		n += snprintf(cols, size, "t[s]");
	for (int i = 1; !o->summary && i <= dl_ridge_count(r) && n < size; i++)
		n += snprintf(cols + n, size - n, " f%d[Hz] p%d[%s] found%d", i, i, unit, i);
	if (o->speed && n < size)
		n += snprintf(cols + n, size - n, " speed[Hz]");
	for (int k = 0; o->speed && k < o->norder && n < size; k++)
		n += snprintf(cols + n, size - n, " order%s[Hz]", (dl_format_double(b, o->orders[k], 6), b));
}

static int keep_row(dl_ridge *r, const double *row)
{
	if (r->nrows == r->caprows) {
		long nc = r->caprows ? 2 * r->caprows : 256;
		double *a = realloc(r->rows, (size_t)nc * r->rowlen * sizeof *a);
		if (!a)
			return -1;
		r->rows = a;
		r->caprows = nc;
	}
	memcpy(r->rows + r->nrows * r->rowlen, row, r->rowlen * sizeof *row);
	r->nrows++;
	return 0;
}

int dl_ridge_frame(dl_ridge *r, double t, const double *f, const double *v, int n, double *row, dl_err *e)
{
	const dl_ridge_opts *o = &r->o;
	double df;
	int nc = 0;

	if (n < 3)
		return dl_err_set(e, DL_EDATA, "%s: frame at t = %.9g has %d bins, want at least 3", r->name, t, n), -1;
	df = f[1] - f[0];
	row[nc++] = t;
	for (int b = 0; b < o->nband; b++) {
		dl_peak pk[DL_RIDGE_MAX];
		double pf[DL_RIDGE_MAX], pv[DL_RIDGE_MAX], rf[DL_RIDGE_MAX], rv[DL_RIDGE_MAX];
		int found[DL_RIDGE_MAX], np;
		/* clamped as doubles before the conversion: a band far off the
		 * spectrum gives an empty bin range, not an overflowed int */
		int k0 = (int)fmin(n, fmax(0, ceil((o->lo[b] - f[0]) / df - 1e-9)));
		int k1 = (int)fmax(-1, fmin(n - 1, floor((fmin(o->hi[b], f[n - 1]) - f[0]) / df + 1e-9)));
		np = dl_peak_find(v, n, k0, k1, r->logscale, o->nridge, pk);
		for (int i = 0; i < np; i++)
			pf[i] = f[0] + pk[i].bin * df, pv[i] = pk[i].value;
		dl_ridges_update(r->tr[b], pf, pv, np, rf, rv, found);
		for (int i = 0; i < o->nridge; i++) {
			row[nc++] = rf[i];
			row[nc++] = rv[i];
			row[nc++] = found[i];
		}
	}
	if (o->speed) {
		double s = 0;
		if (dl_ridge_speed_at(&r->sp, t, &s, e) != DL_OK)
			return -1;
		row[nc++] = s;
		for (int k = 0; k < o->norder; k++)
			row[nc++] = o->orders[k] * s;
	}
	if (!o->summary)
		return nc;
	if (keep_row(r, row) != 0)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), -1;
	return 0;
}

int dl_ridge_summary(const dl_ridge *r, int i, double *out, dl_err *e)
{
	const dl_ridge_opts *o = &r->o;
	const int nr = dl_ridge_count(r), nc = r->rowlen, b = i / o->nridge, fi = 1 + 3 * i, pi = 2 + 3 * i;
	double lo = o->win_lo, hi = o->win_hi, *f = NULL, *p = NULL, *t = NULL, *s = NULL;
	long n = 0, best = -1;
	int k = 0;

	if (r->nrows == 0)
		return dl_err_set(e, DL_EDATA, "%s: no frames", r->name), -1;
	if (o->last > 0)
		hi = r->rows[(r->nrows - 1) * nc], lo = hi - o->last;
	f = malloc(r->nrows * sizeof *f), p = malloc(r->nrows * sizeof *p);
	t = malloc(r->nrows * sizeof *t), s = malloc(r->nrows * sizeof *s);
	if (!f || !p || !t || !s) {
		dl_err_set(e, DL_ENOMEM, "out of memory");
		k = -1;
		goto done;
	}
	for (long j = 0; j < r->nrows; j++) {
		const double *row = r->rows + j * nc;
		if (row[0] < lo || row[0] > hi || row[3 + 3 * i] == 0)
			continue;
		if (best < 0 || row[pi] > r->rows[best * nc + pi])
			best = j;
		t[n] = row[0], f[n] = row[fi], p[n] = row[pi];
		s[n] = o->speed ? row[1 + 3 * nr] : 0;
		n++;
	}
	if (n == 0) {
		dl_err_set(e, DL_EDATA, "%s: ridge %d (band %.9g:%.9g Hz) found no peak in any frame of the window "
		           "%.9g to %.9g s", r->name, i + 1, o->lo[b], o->hi[b], lo, hi);
		k = -1;
		goto done;
	}
	out[k++] = i + 1;
	out[k++] = o->lo[b];
	out[k++] = o->hi[b];
	out[k++] = (double)n;
	if (o->summary == DL_SUMMARY_MAX) {
		const double *row = r->rows + best * nc;
		out[k++] = row[0];
		out[k++] = row[fi];
		out[k++] = row[fi];
		out[k++] = row[fi];
		out[k++] = row[pi];
		for (int q = 0; o->speed && q <= o->norder; q++)
			out[k++] = row[1 + 3 * nr + q];
	} else {
		gsl_sort(t, 1, n);
		gsl_sort(f, 1, n);
		gsl_sort(p, 1, n);
		gsl_sort(s, 1, n);
		out[k++] = gsl_stats_median_from_sorted_data(t, 1, n);
		out[k++] = gsl_stats_median_from_sorted_data(f, 1, n);
		out[k++] = gsl_stats_quantile_from_sorted_data(f, 1, n, 0.25);
		out[k++] = gsl_stats_quantile_from_sorted_data(f, 1, n, 0.75);
		out[k++] = gsl_stats_median_from_sorted_data(p, 1, n);
		if (o->speed) {
			double sm = gsl_stats_median_from_sorted_data(s, 1, n);
			out[k++] = sm;
			for (int q = 0; q < o->norder; q++)
				out[k++] = o->orders[q] * sm;
		}
	}
done:
	free(f), free(p), free(t), free(s);
	return k;
}
