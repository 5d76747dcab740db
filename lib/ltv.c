/* ltv.c: see ltv.h. */
#include "ltv.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fft.h"
#include "num.h"
#include "text.h"

static const char *const blk_name[4] = { "M", "C", "K", "f" };

/* Entries of B per record: n m. */
static int nb(const dl_ltv *L) { return L->n * L->m; }

/* (Re)allocate the zeroed B arrays of the samples (fourier = 0) or of the
 * Fourier form (1), when L has inputs and holds that form. */
static int alloc_input(dl_ltv *L, int fourier, dl_err *e)
{
	size_t q = (size_t)nb(L);
	if (!fourier) {
		free(L->bs);
		L->bs = NULL;
		if (q && L->s && !(L->bs = calloc((size_t)L->ns * q, sizeof *L->bs)))
			return dl_err_set(e, DL_ENOMEM, "out of memory for the input matrix");
		return DL_OK;
	}
	free(L->bcc);
	free(L->bcs);
	L->bcc = L->bcs = NULL;
	if (q && L->order >= 0 && (!(L->bcc = calloc((size_t)(L->order + 1) * q, sizeof *L->bcc)) ||
	                           !(L->bcs = calloc((size_t)(L->order + 1) * q, sizeof *L->bcs))))
		return dl_err_set(e, DL_ENOMEM, "out of memory for the input matrix");
	return DL_OK;
}

int dl_ltv_set_inputs(dl_ltv *L, int m, const char *unit, dl_err *e)
{
	if (m < 0 || 1 + 2 * (DL_LTV_NENT(L->n) + L->n * m) > DL_MAX_COLS)
		return dl_err_set(e, DL_EDATA, "%d inputs on %d dofs: want 0..%d (the Fourier form's columns)", m, L->n,
		                  ((DL_MAX_COLS - 1) / 2 - DL_LTV_NENT(L->n)) / L->n);
	L->m = m;
	snprintf(L->unit_b, sizeof L->unit_b, "%s", unit ? unit : "");
	return alloc_input(L, 0, e) == DL_OK ? alloc_input(L, 1, e) : DL_ENOMEM;
}

void dl_ltv_input_const(dl_ltv *L, const double *B0)
{
	int q = nb(L);
	for (int j = 0; L->bs && j < L->ns; j++)
		memcpy(L->bs + (size_t)j * q, B0, q * sizeof *B0);
	if (L->bcc) {
		memset(L->bcc, 0, (size_t)(L->order + 1) * q * sizeof *L->bcc);
		memset(L->bcs, 0, (size_t)(L->order + 1) * q * sizeof *L->bcs);
		memcpy(L->bcc, B0, q * sizeof *B0);
	}
}

int dl_ltv_init(dl_ltv *L, int n, double omega, dl_err *e)
{
	memset(L, 0, sizeof *L);
	L->order = -1;
	if (n < 1 || n > DL_LTV_MAXDOF)
		return dl_err_set(e, DL_EDATA, "ndof = %d: want 1..%d", n, DL_LTV_MAXDOF);
	if (!(omega > 0) || !isfinite(omega))
		return dl_err_set(e, DL_EDATA, "omega = %g: the base frequency must be positive", omega);
	/* the period and every time t_j = j T / ns in it must be finite: below
	 * about 3.5e-308 rad/s, 2 pi / omega overflows */
	if (!isfinite(2 * 3.14159265358979323846 / omega))
		return dl_err_set(e, DL_EDATA, "omega = %g: the period 2 pi / omega overflows", omega);
	L->n = n;
	L->omega = omega;
	return DL_OK;
}

int dl_ltv_alloc_samples(dl_ltv *L, int ns, dl_err *e)
{
	if (ns < 2)
		return dl_err_set(e, DL_EDATA, "%d samples: want at least 2 per period", ns);
	free(L->s);
	L->s = calloc((size_t)ns * DL_LTV_NENT(L->n), sizeof *L->s);
	if (!L->s)
		return dl_err_set(e, DL_ENOMEM, "out of memory for %d samples", ns);
	L->ns = ns;
	return alloc_input(L, 0, e);
}

int dl_ltv_alloc_fourier(dl_ltv *L, int order, dl_err *e)
{
	size_t sz = (size_t)(order + 1) * DL_LTV_NENT(L->n);
	if (order < 0)
		return dl_err_set(e, DL_EDATA, "Fourier order %d is negative", order);
	free(L->cc);
	free(L->cs);
	L->cc = calloc(sz, sizeof *L->cc);
	L->cs = calloc(sz, sizeof *L->cs);
	if (!L->cc || !L->cs) {
		free(L->cc);
		free(L->cs);
		L->cc = L->cs = NULL;
		return dl_err_set(e, DL_ENOMEM, "out of memory for Fourier order %d", order);
	}
	L->order = order;
	return alloc_input(L, 1, e);
}

void dl_ltv_free(dl_ltv *L)
{
	free(L->s);
	free(L->cc);
	free(L->cs);
	free(L->bs);
	free(L->bcc);
	free(L->bcs);
	dl_reader_free(L->hdr);
	memset(L, 0, sizeof *L);
	L->order = -1;
}

void dl_ltv_set_units(dl_ltv *L, const char *uM, const char *uC, const char *uK, const char *uf)
{
	const char *u[4] = { uM, uC, uK, uf };
	for (int b = 0; b < 4; b++)
		snprintf(L->unit[b], sizeof L->unit[b], "%s", u[b] ? u[b] : "");
}

void dl_ltv_sample_fn(dl_ltv *L, dl_ltv_fn fn, void *user)
{
	int n = L->n, ne = DL_LTV_NENT(n);
	double T = dl_ltv_period(L);
	for (int j = 0; j < L->ns; j++) {
		double *v = L->s + (size_t)j * ne;
		fn(T * j / L->ns, v, v + DL_LTV_OFF(1, n), v + DL_LTV_OFF(2, n), v + DL_LTV_OFF(3, n), user);
	}
}

void dl_ltv_sample_fourier(dl_ltv *L)
{
	int ne = DL_LTV_NENT(L->n);
	double T = dl_ltv_period(L);
	for (int j = 0; j < L->ns; j++) {
		dl_ltv_eval(L, T * j / L->ns, L->s + (size_t)j * ne);
		if (L->bs)
			dl_ltv_eval_input(L, T * j / L->ns, L->bs + (size_t)j * nb(L));
	}
}

/* One real FFT per entry q < ne of the sample rows src (stride ne) into the
 * coefficient rows cc, cs up to order. */
static void transform(dl_fft *f, int ns, int order, const double *src, int ne, double *cc, double *cs)
{
	double *x = dl_fft_real(f), *X = dl_fft_cplx(f);
	for (int q = 0; q < ne; q++) {
		for (int j = 0; j < ns; j++)
			x[j] = src[(size_t)j * ne + q];
		dl_fft_exec(f);
		/* x_j = X_0/ns + sum_{0<k<ns/2} (2/ns) Re(X_k e^{i k w t_j}) [+ X_{ns/2}/ns (-1)^j] */
		cc[q] = X[0] / ns;
		cs[q] = 0;
		for (int k = 1; k <= order; k++) {
			double w = (2 * k == ns) ? 1.0 / ns : 2.0 / ns;
			cc[(size_t)k * ne + q] = w * X[2 * k];
			cs[(size_t)k * ne + q] = (2 * k == ns) ? 0 : -w * X[2 * k + 1];
		}
	}
}

int dl_ltv_fourier(dl_ltv *L, int order, dl_err *e)
{
	int ns = L->ns, ne = DL_LTV_NENT(L->n);
	dl_fft *f;

	if (!L->s)
		return dl_err_set(e, DL_EDATA, "no samples to transform");
	if (order < 0)
		order = ns / 2;
	if (order > ns / 2)
		return dl_err_set(e, DL_EUSAGE, "order %d needs at least %d samples per period, the stream has %d",
		                  order, 2 * order, ns);
	if (dl_ltv_alloc_fourier(L, order, e) != DL_OK)
		return e ? e->code : DL_ENOMEM;
	f = dl_fft_alloc(ns, DL_FFT_FORWARD, 0, e);
	if (!f)
		return e ? e->code : DL_ENOMEM;
	transform(f, ns, order, L->s, ne, L->cc, L->cs);
	if (L->m)
		transform(f, ns, order, L->bs, nb(L), L->bcc, L->bcs);
	dl_fft_free(f);
	return DL_OK;
}

/* The series of ne entries with coefficient rows cc, cs at time t. */
static void series(const dl_ltv *L, const double *cc, const double *cs, int ne, double t, double *out)
{
	double c1 = cos(L->omega * t), s1 = sin(L->omega * t), ck = 1, sk = 0;

	memcpy(out, cc, ne * sizeof *out);
	for (int k = 1; k <= L->order; k++) {
		double cn = ck * c1 - sk * s1;  /* cos((k-1+1) w t) by angle addition */
		sk = sk * c1 + ck * s1;
		ck = cn;
		const double *a = cc + (size_t)k * ne, *b = cs + (size_t)k * ne;
		for (int q = 0; q < ne; q++)
			out[q] += a[q] * ck + b[q] * sk;
	}
}

void dl_ltv_eval(const dl_ltv *L, double t, double *out)
{
	series(L, L->cc, L->cs, DL_LTV_NENT(L->n), t, out);
}

void dl_ltv_eval_input(const dl_ltv *L, double t, double *B)
{
	if (L->m)
		series(L, L->bcc, L->bcs, nb(L), t, B);
}

void dl_ltv_recon_error_input(const dl_ltv *L, double *err, double *scale)
{
	int q = nb(L);
	double T = dl_ltv_period(L), *v = q ? malloc(q * sizeof *v) : NULL;
	*err = *scale = 0;
	if (!v || !L->bs || !L->bcc) {
		free(v);
		return;
	}
	for (int j = 0; j < L->ns; j++) {
		const double *sj = L->bs + (size_t)j * q;
		dl_ltv_eval_input(L, T * j / L->ns, v);
		for (int i = 0; i < q; i++) {
			*err = fmax(*err, fabs(v[i] - sj[i]));
			*scale = fmax(*scale, fabs(sj[i]));
		}
	}
	free(v);
}

void dl_ltv_recon_error(const dl_ltv *L, double err[4], double scale[4])
{
	int n = L->n, ne = DL_LTV_NENT(n);
	double T = dl_ltv_period(L), *v = malloc(ne * sizeof *v);

	for (int b = 0; b < 4; b++)
		err[b] = scale[b] = 0;
	if (!v || !L->s || L->order < 0) {
		free(v);
		return;
	}
	for (int j = 0; j < L->ns; j++) {
		const double *sj = L->s + (size_t)j * ne;
		dl_ltv_eval(L, T * j / L->ns, v);
		for (int q = 0; q < ne; q++) {
			int b = q < 3 * n * n ? q / (n * n) : 3;
			double d = fabs(v[q] - sj[q]);
			if (d > err[b])
				err[b] = d;
			if (fabs(sj[q]) > scale[b])
				scale[b] = fabs(sj[q]);
		}
	}
	free(v);
}

const dl_param_spec dl_ltv_mathieu_spec[] = {
	{"a", 1, -INFINITY, INFINITY, 0, "1", "Mathieu a: y'' + c y' + (a - 2 q cos 2t) y = 0"},
	{"q", 0, -INFINITY, INFINITY, 0, "1", "Mathieu q (modulation depth)"},
	{"c", 0, -INFINITY, INFINITY, 0, "1", "damping c (negative: negative damping)"},
};
const int dl_ltv_mathieu_nparams = sizeof dl_ltv_mathieu_spec / sizeof dl_ltv_mathieu_spec[0];

int dl_ltv_mathieu(dl_ltv *L, double a, double q, double c, dl_err *e)
{
	int st = dl_ltv_init(L, 1, 2.0, e);
	if (st != DL_OK || (st = dl_ltv_alloc_fourier(L, 1, e)) != DL_OK)
		return st;
	/* entries [M C K f] */
	L->cc[0] = 1;
	L->cc[1] = c;
	L->cc[2] = a;
	L->cc[4 + 2] = -2 * q;
	dl_ltv_set_units(L, "1", "1", "1", "1");
	return DL_OK;
}

/* ---- streams ---- */

/* Header value of key, looked up also under the upstream prefixes "in." that
 * each tool of a pipeline adds (dl_writer_meta_from): up to META_UP - 1 of
 * them (linearize | fourier-approx | floquet needs 1; 3 leave room). */
#define META_UP 4
static const char *meta_up(const dl_reader *r, const char *key)
{
	char k[128];
	for (int depth = 0; depth < META_UP; depth++) {
		const char *v;
		k[0] = '\0';
		for (int i = 0; i < depth; i++)
			strcat(k, "in.");
		strcat(k, key);
		if ((v = dl_reader_meta(r, k)))
			return v;
	}
	return NULL;
}

int dl_ltv_fixed_multipliers(const dl_ltv *L, double *mu, int max, dl_err *e)
{
	const char *s = L->hdr ? meta_up(L->hdr, "fixed_multipliers") : NULL;
	char buf[256], *tok, *save = NULL;
	int n = 0;
	if (!s)
		return 0;
	snprintf(buf, sizeof buf, "%s", s);
	for (tok = strtok_r(buf, " ,", &save); tok && n < max; tok = strtok_r(NULL, " ,", &save))
		if (dl_parse_double(tok, &mu[n++]) != 0)
			return dl_err_set(e, DL_EDATA, "%s: header fixed_multipliers = '%s': not a list of numbers",
			                  dl_reader_name(L->hdr), s), -1;
	return n;
}

/* Column name of entry q: "M_1_2" (1-based), or with a prefix "Mc_1_2". */
static void entry_name(char *buf, size_t len, int n, int q, const char *suffix)
{
	if (q < 3 * n * n) {
		int b = q / (n * n), r = q % (n * n);
		snprintf(buf, len, "%s%s_%d_%d", blk_name[b], suffix, r / n + 1, r % n + 1);
	} else {
		snprintf(buf, len, "%s%s_%d", blk_name[3], suffix, q - 3 * n * n + 1);
	}
}

static int entry_block(int n, int q) { return q < 3 * n * n ? q / (n * n) : 3; }

/* Column name of input entry q = i m + j: "B_1_2", "Bc_1_2", "Bs_1_2". */
static void input_name(char *buf, size_t len, int m, int q, const char *suffix)
{
	snprintf(buf, len, "B%s_%d_%d", suffix, q / m + 1, q % m + 1);
}

static int write_columns(dl_writer *w, const dl_ltv *L, int fourier, dl_err *e)
{
	int n = L->n, ne = DL_LTV_NENT(n);
	size_t cap = 64 + (size_t)(ne + nb(L)) * 2 * 48, len = 0;
	char *spec = malloc(cap), nm[32];

	if (!spec)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	len += snprintf(spec + len, cap - len, "%s", fourier ? "k" : "t[s]");
	for (int part = 0; part < (fourier ? 2 : 1); part++)
		for (int q = 0; q < ne; q++) {
			const char *u = L->unit[entry_block(n, q)];
			entry_name(nm, sizeof nm, n, q, fourier ? (part ? "s" : "c") : "");
			len += snprintf(spec + len, cap - len, " %s%s%s%s", nm, u[0] ? "[" : "", u, u[0] ? "]" : "");
		}
	for (int part = 0; part < (fourier ? 2 : 1); part++)
		for (int q = 0; q < nb(L); q++) {
			const char *u = L->unit_b;
			input_name(nm, sizeof nm, L->m, q, fourier ? (part ? "s" : "c") : "");
			len += snprintf(spec + len, cap - len, " %s%s%s%s", nm, u[0] ? "[" : "", u, u[0] ? "]" : "");
		}
	dl_writer_columns(w, spec);
	free(spec);
	return DL_OK;
}

int dl_ltv_write(dl_writer *w, const dl_ltv *L, const char *form, dl_err *e)
{
	int n = L->n, ne = DL_LTV_NENT(n), fourier = strcmp(form, "fourier") == 0;
	double *row, T = dl_ltv_period(L);

	if (fourier ? L->order < 0 : !L->s)
		return dl_err_set(e, DL_EDATA, "no %s form to write", form);
	row = malloc((1 + 2 * (size_t)(ne + nb(L))) * sizeof *row);
	if (!row)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	dl_writer_meta(w, "ltv", "%s", fourier ? "fourier" : "samples");
	dl_writer_meta(w, "ndof", "%d", n);
	dl_writer_meta_double(w, "omega", L->omega);
	dl_writer_meta_double(w, "period", T);
	if (fourier)
		dl_writer_meta(w, "order", "%d", L->order);
	else
		dl_writer_meta(w, "nsamples", "%d", L->ns);
	if (L->m)
		dl_writer_meta(w, "ninputs", "%d", L->m);
	dl_writer_meta(w, "layout", "%s%s", fourier
	               ? "k, then cosine then sine coefficients of M, C, K (row-major) and f"
	               : "t, then M, C, K (row-major) and f", L->m ? (fourier ? ", then those of B (n x m, row-major)"
	                                                                    : ", then B (n x m, row-major)") : "");
	write_columns(w, L, fourier, e);
	if (fourier) {
		for (int k = 0; k <= L->order; k++) {
			row[0] = k;
			memcpy(row + 1, L->cc + (size_t)k * ne, ne * sizeof *row);
			memcpy(row + 1 + ne, L->cs + (size_t)k * ne, ne * sizeof *row);
			if (L->m) {
				memcpy(row + 1 + 2 * ne, L->bcc + (size_t)k * nb(L), nb(L) * sizeof *row);
				memcpy(row + 1 + 2 * ne + nb(L), L->bcs + (size_t)k * nb(L), nb(L) * sizeof *row);
			}
			dl_writer_row(w, row, 1 + 2 * (ne + nb(L)));
		}
	} else {
		for (int j = 0; j < L->ns; j++) {
			row[0] = T * j / L->ns;
			memcpy(row + 1, L->s + (size_t)j * ne, ne * sizeof *row);
			if (L->m)
				memcpy(row + 1 + ne, L->bs + (size_t)j * nb(L), nb(L) * sizeof *row);
			dl_writer_row(w, row, 1 + ne + nb(L));
		}
	}
	free(row);
	return DL_OK;
}

/* Map each entry of the form to a column index (-1: absent, taken as 0).
 * M, C, K entries (the cosine ones for the Fourier form) are required. */
static int map_columns(dl_reader *r, int n, int fourier, int *col, dl_err *e)
{
	int ne = DL_LTV_NENT(n);
	char nm[32];
	for (int part = 0; part < (fourier ? 2 : 1); part++)
		for (int q = 0; q < ne; q++) {
			int c;
			entry_name(nm, sizeof nm, n, q, fourier ? (part ? "s" : "c") : "");
			c = dl_reader_find_col(r, nm, NULL);
			if (c < 0 && part == 0 && q < 3 * n * n)
				return dl_err_set(e, DL_EDATA, "%s: no column '%s' (a %d-dof %s stream needs every %s entry)",
				                  dl_reader_name(r), nm, n, fourier ? "fourier" : "samples",
				                  fourier ? "cosine M, C, K" : "M, C, K");
			col[part * ne + q] = c;
		}
	return DL_OK;
}

/* The inputs of a stream: m = the count of columns B_1_1, B_1_2, ...
 * (Bc_1_j in the Fourier form), then every B_i_j (Bc_i_j) is required and
 * Bs_i_j optional (zero).  bcol[part * n m + q]; m = 0 when there is none. */
static int map_inputs(dl_reader *r, int n, int fourier, int *m, int **bcol, dl_err *e)
{
	char nm[32];
	int mm = 0;
	*bcol = NULL;
	for (;; mm++) {
		snprintf(nm, sizeof nm, "B%s_1_%d", fourier ? "c" : "", mm + 1);
		if (dl_reader_find_col(r, nm, NULL) < 0)
			break;
	}
	*m = mm;
	if (!mm)
		return DL_OK;
	if (!(*bcol = malloc(2 * (size_t)n * mm * sizeof **bcol)))
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	for (int part = 0; part < (fourier ? 2 : 1); part++)
		for (int q = 0; q < n * mm; q++) {
			int c;
			input_name(nm, sizeof nm, mm, q, fourier ? (part ? "s" : "c") : "");
			c = dl_reader_find_col(r, nm, NULL);
			if (c < 0 && part == 0)
				return dl_err_set(e, DL_EDATA, "%s: no column '%s' (a stream with B_1_1..B_1_%d has %d inputs: every "
				                  "B_i_j of the %d x %d matrix is needed)", dl_reader_name(r), nm, mm, mm, n, mm);
			(*bcol)[part * n * mm + q] = c;
		}
	return DL_OK;
}

/* Every record of r: rows (nrows x ncols) and the line of each. */
static int read_all(dl_reader *r, double **v, long **line, long *nrows, dl_err *e)
{
	int nc = dl_reader_ncols(r), st;
	long cap = 0, k = 0;
	double row[DL_MAX_COLS];

	*v = NULL;
	*line = NULL;
	while ((st = dl_reader_next(r, row, NULL, e)) == 1) {
		if (k == cap) {
			long c2 = cap ? 2 * cap : 128;
			double *a = realloc(*v, (size_t)c2 * nc * sizeof *a);
			long *b;
			if (!a)
				return dl_err_set(e, DL_ENOMEM, "out of memory");
			*v = a;
			b = realloc(*line, (size_t)c2 * sizeof *b);
			if (!b)
				return dl_err_set(e, DL_ENOMEM, "out of memory");
			*line = b;
			cap = c2;
		}
		memcpy(*v + (size_t)k * nc, row, nc * sizeof *row);
		(*line)[k++] = dl_reader_line(r);
	}
	*nrows = k;
	return st < 0 ? (e ? e->code : DL_EDATA) : DL_OK;
}

static void units_from(dl_ltv *L, dl_reader *r, const int *col)
{
	int n = L->n;
	for (int b = 0; b < 4; b++) {
		int c = col[DL_LTV_OFF(b, n)];
		snprintf(L->unit[b], sizeof L->unit[b], "%s", c >= 0 ? dl_reader_unit(r, c) : "");
	}
}

int dl_ltv_read(const char *path, dl_ltv *L, dl_err *e)
{
	dl_reader *r;
	const char *form, *name;
	double nd, omega, *v = NULL;
	long nrows = 0, *line = NULL;
	int st, n, ne, nc, fourier, m = 0, *col = NULL, *bcol = NULL;

	memset(L, 0, sizeof *L);
	L->order = -1;
	if (!(r = dl_reader_open(path, e)))
		return e ? e->code : DL_EDATA;
	name = dl_reader_name(r);
	nc = dl_reader_ncols(r);
	form = dl_reader_meta(r, "ltv");
	if (!form) {
		st = dl_err_set(e, DL_EDATA, "%s: not a periodic-system stream: header has no '# ltv = samples|fourier' line "
		                "(make one with linearize or fourier-approx; docs/ltv-format.md)", name);
		goto fail;
	}
	if (strcmp(form, "samples") != 0 && strcmp(form, "fourier") != 0) {
		char q[80];
		st = dl_err_set(e, DL_EDATA, "%s: '# ltv = %s': want samples or fourier", name,
		                dl_text_quotes(q, sizeof q, form));
		goto fail;
	}
	fourier = form[0] == 'f';
	if ((st = dl_reader_meta_double(r, "ndof", &nd, e)) != DL_OK ||
	    (st = dl_reader_meta_double(r, "omega", &omega, e)) != DL_OK)
		goto fail;
	/* range first: converting a double outside long's range is undefined */
	if (!(nd >= 1 && nd <= DL_LTV_MAXDOF) || nd != floor(nd)) {
		st = dl_err_set(e, DL_EDATA, "%s: ndof = %g: want an integer 1..%d", name, nd, DL_LTV_MAXDOF);
		goto fail;
	}
	n = (int)nd;
	ne = DL_LTV_NENT(n);
	if ((st = dl_ltv_init(L, n, omega, e)) != DL_OK) {
		dl_err_prefix(e, "%s", name);
		goto fail;
	}
	col = malloc(2 * (size_t)ne * sizeof *col);
	if (!col) {
		st = dl_err_set(e, DL_ENOMEM, "out of memory");
		goto fail;
	}
	if ((st = map_columns(r, n, fourier, col, e)) != DL_OK || (st = map_inputs(r, n, fourier, &m, &bcol, e)) != DL_OK)
		goto fail;
	units_from(L, r, col);
	if (m && (st = dl_ltv_set_inputs(L, m, dl_reader_unit(r, bcol[0]), e)) != DL_OK) {
		dl_err_prefix(e, "%s", name);
		goto fail;
	}
	if ((st = read_all(r, &v, &line, &nrows, e)) != DL_OK)
		goto fail;
	if (nrows < (fourier ? 1 : 2)) {
		st = dl_err_set(e, DL_EDATA, "%s: %ld records: a %s stream needs at least %d", name, nrows, form,
		                fourier ? 1 : 2);
		goto fail;
	}
	if (fourier) {
		int kc = dl_reader_find_col(r, "k", e);
		if (kc < 0) {
			st = DL_EDATA;
			goto fail;
		}
		if ((st = dl_ltv_alloc_fourier(L, (int)nrows - 1, e)) != DL_OK)
			goto fail;
		for (long k = 0; k < nrows; k++) {
			const double *row = v + (size_t)k * nc;
			if (row[kc] != (double)k) {
				st = dl_err_set(e, DL_EDATA, "%s:%ld: k = %.17g, want %ld (harmonics 0, 1, 2, ... in order)",
				                name, line[k], row[kc], k);
				goto fail;
			}
			for (int q = 0; q < ne; q++) {
				L->cc[k * ne + q] = col[q] >= 0 ? row[col[q]] : 0;
				L->cs[k * ne + q] = col[ne + q] >= 0 ? row[col[ne + q]] : 0;
				if (k == 0 && L->cs[q] != 0) {
					st = dl_err_set(e, DL_EDATA, "%s:%ld: sine coefficient %s of harmonic 0 is %.17g, must be 0",
					                name, line[k], dl_reader_col(r, col[ne + q]), L->cs[q]);
					goto fail;
				}
			}
			for (int q = 0; q < n * m; q++) {
				L->bcc[k * n * m + q] = row[bcol[q]];
				L->bcs[k * n * m + q] = bcol[n * m + q] >= 0 ? row[bcol[n * m + q]] : 0;
				if (k == 0 && L->bcs[q] != 0) {
					st = dl_err_set(e, DL_EDATA, "%s:%ld: sine coefficient %s of harmonic 0 is %.17g, must be 0",
					                name, line[k], dl_reader_col(r, bcol[n * m + q]), L->bcs[q]);
					goto fail;
				}
			}
		}
	} else {
		int tc = dl_reader_find_col(r, "t", e);
		double T = dl_ltv_period(L);
		if (tc < 0) {
			st = DL_EDATA;
			goto fail;
		}
		if ((st = dl_ltv_alloc_samples(L, (int)nrows, e)) != DL_OK)
			goto fail;
		for (long j = 0; j < nrows; j++) {
			const double *row = v + (size_t)j * nc;
			double tj = T * ((double)j / nrows);  /* j/ns first: T * j may overflow for a huge T */
			if (fabs(row[tc] - tj) > 1e-9 * T) {
				st = dl_err_set(e, DL_EDATA, "%s:%ld: t = %.17g, want %.17g (%ld equispaced samples "
				                "t_j = j T / ns over one period T = %.17g, endpoint excluded)",
				                name, line[j], row[tc], tj, nrows, T);
				goto fail;
			}
			for (int q = 0; q < ne; q++)
				L->s[j * ne + q] = col[q] >= 0 ? row[col[q]] : 0;
			for (int q = 0; q < n * m; q++)
				L->bs[j * n * m + q] = row[bcol[q]];
		}
		if ((st = dl_ltv_fourier(L, -1, e)) != DL_OK)
			goto fail;
	}
	free(col);
	free(bcol);
	free(v);
	free(line);
	L->hdr = r;   /* keep the header and column names */
	return DL_OK;
fail:
	free(col);
	free(bcol);
	free(v);
	free(line);
	dl_reader_free(r);
	dl_ltv_free(L);
	return st;
}
