/* stream.c: see stream.h. */
#define _GNU_SOURCE
#include "stream.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "num.h"

struct dl_reader {
	FILE *f;
	int own;
	char *name;
	long line, rec_line;
	char *buf;
	size_t cap;
	int ncols;
	char *col[DL_MAX_COLS], *unit[DL_MAX_COLS];
	int nmeta, capmeta;
	char **mkey, **mval;
	int pending;      /* a record line already read by open() */
	int pend_blank;
	int blank;
	int eof;
};


static int add_meta(dl_reader *r, const char *k, const char *v)
{
	int i;
	for (i = 0; i < r->nmeta; i++)
		if (strcmp(r->mkey[i], k) == 0) {  /* a later line wins */
			free(r->mval[i]);
			r->mval[i] = strdup(v);
			return r->mval[i] ? 0 : -1;
		}
	if (r->nmeta == r->capmeta) {
		int nc = r->capmeta ? 2 * r->capmeta : 32;
		char **a = realloc(r->mkey, nc * sizeof *a), **b;
		if (!a)
			return -1;
		r->mkey = a;
		b = realloc(r->mval, nc * sizeof *b);
		if (!b)
			return -1;
		r->mval = b;
		r->capmeta = nc;
	}
	r->mkey[r->nmeta] = strdup(k);
	r->mval[r->nmeta] = strdup(v);
	if (!r->mkey[r->nmeta] || !r->mval[r->nmeta])
		return -1;
	r->nmeta++;
	return 0;
}

static int parse_columns(dl_reader *r, char *s, dl_err *e)
{
	char *tok, *save = NULL;
	int n = 0;
	for (tok = strtok_r(s, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save)) {
		char *br = strchr(tok, '[');
		if (n == DL_MAX_COLS)
			return dl_err_set(e, DL_EDATA, "%s:%ld: more than %d columns", r->name, r->line, DL_MAX_COLS);
		if (br) {
			char *cl = strchr(br, ']');
			if (!cl || cl[1] != '\0')
				return dl_err_set(e, DL_EDATA, "%s:%ld: bad column '%s' (want name[unit])", r->name, r->line, tok);
			*cl = '\0';
			*br = '\0';
			r->unit[n] = strdup(br + 1);
		} else {
			r->unit[n] = strdup("");
		}
		r->col[n] = strdup(tok);
		if (!r->col[n] || !r->unit[n])
			return dl_err_set(e, DL_ENOMEM, "out of memory");
		n++;
	}
	if (n == 0)
		return dl_err_set(e, DL_EDATA, "%s:%ld: empty '# columns:' line", r->name, r->line);
	r->ncols = n;
	return DL_OK;
}

/* Read one line into r->buf; 1 read, 0 EOF, -1 error. */
static int get_line(dl_reader *r, dl_err *e)
{
	ssize_t n = getline(&r->buf, &r->cap, r->f);
	if (n < 0) {
		if (ferror(r->f))
			return dl_err_set(e, DL_EIO, "%s: read error: %s", r->name, strerror(errno)), -1;
		return 0;
	}
	if ((size_t)n != strlen(r->buf))
		return dl_err_set(e, DL_EDATA, "%s:%ld: NUL byte in a text stream", r->name, r->line + 1), -1;
	r->line++;
	return 1;
}

static int is_blank(const char *s)
{
	for (; *s; s++)
		if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
			return 0;
	return 1;
}

dl_reader *dl_reader_open(const char *path, dl_err *e)
{
	dl_reader *r = calloc(1, sizeof *r);
	int st, blank = 0;

	if (!r)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	if (!path || strcmp(path, "-") == 0) {
		r->f = stdin;
		r->name = strdup("stdin");
	} else {
		r->f = fopen(path, "r");
		r->own = 1;
		r->name = strdup(path);
		if (!r->f) {
			dl_err_set(e, DL_EDATA, "%s: cannot open: %s", path, strerror(errno));
			r->own = 0;
			dl_reader_free(r);
			return NULL;
		}
	}
	while ((st = get_line(r, e)) == 1) {
		char *s = dl_trim(r->buf);
		if (*s == '\0') {
			blank++;
			continue;
		}
		if (*s != '#') {
			r->pending = 1;
			r->pend_blank = blank;
			r->rec_line = r->line;
			break;
		}
		s = dl_trim(s + 1);
		if (strncmp(s, "columns:", 8) == 0) {
			if (r->ncols)
				for (int i = 0; i < r->ncols; i++)
					free(r->col[i]), free(r->unit[i]);
			r->ncols = 0;
			if (parse_columns(r, dl_trim(s + 8), e) != DL_OK)
				goto fail;
			continue;
		}
		char *eq = strstr(s, " = ");
		if (eq) {
			*eq = '\0';
			if (strchr(dl_trim(s), ' ') == NULL && add_meta(r, dl_trim(s), dl_trim(eq + 3)) != 0) {
				dl_err_set(e, DL_ENOMEM, "out of memory");
				goto fail;
			}
		}
	}
	if (st < 0)
		goto fail;
	if (!r->pending)
		r->eof = 1;
	if (r->pending && r->ncols == 0) {
		/* No "# columns:" line: count the fields of the first record. */
		char *save = NULL, *tmp = strdup(r->buf), *tok;
		int n = 0;
		if (!tmp) {
			dl_err_set(e, DL_ENOMEM, "out of memory");
			goto fail;
		}
		for (tok = strtok_r(tmp, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save))
			n++;
		free(tmp);
		if (n > DL_MAX_COLS) {
			dl_err_set(e, DL_EDATA, "%s:%ld: more than %d columns", r->name, r->line, DL_MAX_COLS);
			goto fail;
		}
		for (int i = 0; i < n; i++) {
			char nm[16];
			snprintf(nm, sizeof nm, "%d", i + 1);
			r->col[i] = strdup(nm);
			r->unit[i] = strdup("");
		}
		r->ncols = n;
	}
	return r;
fail:
	dl_reader_free(r);
	return NULL;
}

void dl_reader_free(dl_reader *r)
{
	if (!r)
		return;
	if (r->own && r->f)
		fclose(r->f);
	for (int i = 0; i < r->ncols; i++)
		free(r->col[i]), free(r->unit[i]);
	for (int i = 0; i < r->nmeta; i++)
		free(r->mkey[i]), free(r->mval[i]);
	free(r->mkey);
	free(r->mval);
	free(r->buf);
	free(r->name);
	free(r);
}

static int parse_record(dl_reader *r, double *row, dl_err *e)
{
	char *p = r->buf;
	int n = 0;

	for (;;) {
		char *end;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || *p == '\n' || *p == '\r')
			break;
		if (n == r->ncols) {
			int extra = n;
			while (*p && *p != '\n') {  /* count the rest for the message */
				while (*p && *p != ' ' && *p != '\t' && *p != '\n')
					p++;
				extra++;
				while (*p == ' ' || *p == '\t' || *p == '\r')
					p++;
			}
			return dl_err_set(e, DL_EDATA, "%s:%ld: %d fields, the header has %d columns",
			                  r->name, r->line, extra, r->ncols);
		}
		errno = 0;
		row[n] = strtod(p, &end);
		if (end == p || (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')) {
			char tok[40];
			size_t len = strcspn(p, " \t\r\n");
			snprintf(tok, sizeof tok, "%.*s", (int)(len < 32 ? len : 32), p);
			return dl_err_set(e, DL_EDATA, "%s:%ld: field %d (%s): '%s' is not a number",
			                  r->name, r->line, n + 1, r->col[n], tok);
		}
		if (!isfinite(row[n]) || (errno == ERANGE && fabs(row[n]) > 1.0))
			return dl_err_set(e, DL_EDATA, "%s:%ld: field %d (%s): '%.*s' is not finite",
			                  r->name, r->line, n + 1, r->col[n], (int)(end - p < 32 ? end - p : 32), p);
		n++;
		p = end;
	}
	if (n != r->ncols)
		return dl_err_set(e, DL_EDATA, "%s:%ld: %d fields, the header has %d columns",
		                  r->name, r->line, n, r->ncols);
	return DL_OK;
}

int dl_reader_next(dl_reader *r, double *row, int *blank, dl_err *e)
{
	int nb = 0, st;

	if (r->pending) {
		r->pending = 0;
		if (blank)
			*blank = r->pend_blank;
		r->rec_line = r->line;
		return parse_record(r, row, e) == DL_OK ? 1 : -1;
	}
	if (r->eof)
		return 0;
	while ((st = get_line(r, e)) == 1) {
		char *s = r->buf;
		while (*s == ' ' || *s == '\t')
			s++;
		if (is_blank(s)) {
			nb++;
			continue;
		}
		if (*s == '#')
			continue;
		if (blank)
			*blank = nb;
		r->rec_line = r->line;
		return parse_record(r, row, e) == DL_OK ? 1 : -1;
	}
	if (st < 0)
		return -1;
	r->eof = 1;
	return 0;
}

int dl_reader_ncols(const dl_reader *r) { return r->ncols; }
const char *dl_reader_name(const dl_reader *r) { return r->name; }
long dl_reader_line(const dl_reader *r) { return r->rec_line; }
const char *dl_reader_col(const dl_reader *r, int i) { return r->col[i]; }
const char *dl_reader_unit(const dl_reader *r, int i) { return r->unit[i]; }
int dl_reader_nmeta(const dl_reader *r) { return r->nmeta; }

void dl_reader_meta_at(const dl_reader *r, int i, const char **key, const char **val)
{
	*key = r->mkey[i];
	*val = r->mval[i];
}

int dl_reader_find_col(const dl_reader *r, const char *name, dl_err *e)
{
	char list[600];
	size_t len = 0;

	for (int i = 0; i < r->ncols; i++)
		if (strcmp(r->col[i], name) == 0)
			return i;
	list[0] = '\0';
	for (int i = 0; i < r->ncols && len + 40 < sizeof list; i++)
		len += snprintf(list + len, sizeof list - len, "%s%s", i ? " " : "", r->col[i]);
	dl_err_set(e, DL_EDATA, "%s: no column '%s' (columns: %s)", r->name, name,
	           r->ncols ? list : "none");
	return -1;
}

const char *dl_reader_meta(const dl_reader *r, const char *key)
{
	for (int i = 0; i < r->nmeta; i++)
		if (strcmp(r->mkey[i], key) == 0)
			return r->mval[i];
	return NULL;
}

int dl_reader_meta_double(const dl_reader *r, const char *key, double *v, dl_err *e)
{
	const char *s = dl_reader_meta(r, key);
	if (!s)
		return dl_err_set(e, DL_EDATA, "%s: header has no '# %s = ...' line", r->name, key);
	if (dl_parse_double(s, v) != 0)
		return dl_err_set(e, DL_EDATA, "%s: header value %s = '%s' is not a finite number", r->name, key, s);
	return DL_OK;
}

int dl_table_read(const char *path, dl_table *t, dl_err *e)
{
	double row[DL_MAX_COLS];
	int st, blank;

	memset(t, 0, sizeof *t);
	t->r = dl_reader_open(path, e);
	if (!t->r)
		return e ? e->code : DL_EDATA;
	t->ncols = t->r->ncols;
	while ((st = dl_reader_next(t->r, row, &blank, e)) == 1) {
		if (t->nrows == t->cap) {
			long nc = t->cap ? 2 * t->cap : 1024;
			double *v = realloc(t->v, (size_t)nc * t->ncols * sizeof *v);
			int *b;
			if (!v)
				goto nomem;
			t->v = v;
			b = realloc(t->blank, (size_t)nc * sizeof *b);
			if (!b)
				goto nomem;
			t->blank = b;
			t->cap = nc;
		}
		memcpy(t->v + t->nrows * t->ncols, row, t->ncols * sizeof *row);
		t->blank[t->nrows++] = blank;
	}
	if (st < 0) {
		int code = e ? e->code : DL_EDATA;
		dl_table_free(t);
		return code;
	}
	return DL_OK;
nomem:
	dl_table_free(t);
	return dl_err_set(e, DL_ENOMEM, "%s: out of memory", path ? path : "stdin");
}

void dl_table_free(dl_table *t)
{
	free(t->v);
	free(t->blank);
	dl_reader_free(t->r);
	memset(t, 0, sizeof *t);
}

/* ---- writer ---- */

struct dl_writer {
	FILE *f;
	char *path, *tmp;  /* tmp != NULL: writing to tmp, rename to path */
	int digits;
};

dl_writer *dl_writer_open(const char *path, int digits, dl_err *e)
{
	dl_writer *w = calloc(1, sizeof *w);
	if (!w)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	w->digits = digits > 0 ? digits : 17;
	if (!path || strcmp(path, "-") == 0) {
		w->f = stdout;
		return w;
	}
	w->path = strdup(path);
	if (asprintf(&w->tmp, "%s.tmpXXXXXX", path) < 0 || !w->path) {
		free(w->path);
		free(w);
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	}
	int fd = mkstemp(w->tmp);
	mode_t mask = umask(0);
	umask(mask);
	/* mkstemp makes the file 0600: give it the mode a plain fopen would */
	if (fd < 0 || fchmod(fd, 0666 & ~mask) != 0 || !(w->f = fdopen(fd, "w"))) {
		dl_err_set(e, DL_EIO, "%s: cannot create: %s", path, strerror(errno));
		if (fd >= 0) {
			close(fd);
			unlink(w->tmp);
		}
		free(w->tmp);
		free(w->path);
		free(w);
		return NULL;
	}
	return w;
}

dl_writer *dl_writer_open_tool(const char *path, int digits, const char *prog, const char *version, dl_err *e)
{
	dl_writer *w = dl_writer_open(path, digits, e);
	if (w) {
		dl_writer_meta(w, "tool", "%s", prog);
		dl_writer_meta(w, "version", "%s", version);
	}
	return w;
}

void dl_writer_meta(dl_writer *w, const char *key, const char *fmt, ...)
{
	va_list ap;
	fprintf(w->f, "# %s = ", key);
	va_start(ap, fmt);
	vfprintf(w->f, fmt, ap);
	va_end(ap);
	fputc('\n', w->f);
}

void dl_writer_meta_double(dl_writer *w, const char *key, double v)
{
	char b[32];
	dl_format_double(b, v, 17);
	fprintf(w->f, "# %s = %s\n", key, b);
}

void dl_writer_meta_from(dl_writer *w, const dl_reader *r, const char *prefix)
{
	for (int i = 0; i < r->nmeta; i++)
		fprintf(w->f, "# %s%s = %s\n", prefix ? prefix : "", r->mkey[i], r->mval[i]);
}

void dl_writer_columns(dl_writer *w, const char *spec)
{
	fprintf(w->f, "# columns: %s\n", spec);
}

void dl_writer_comment(dl_writer *w, const char *fmt, ...)
{
	va_list ap;
	fputs("# ", w->f);
	va_start(ap, fmt);
	vfprintf(w->f, fmt, ap);
	va_end(ap);
	fputc('\n', w->f);
}

void dl_writer_row(dl_writer *w, const double *v, int n)
{
	char line[DL_MAX_COLS * 26 + 2];
	size_t len = 0;
	for (int i = 0; i < n && i < DL_MAX_COLS; i++) {
		if (i)
			line[len++] = ' ';
		len += dl_format_double(line + len, v[i], w->digits);
	}
	line[len++] = '\n';
	fwrite(line, 1, len, w->f);
}

void dl_writer_blank(dl_writer *w, int nlines)
{
	while (nlines-- > 0)
		fputc('\n', w->f);
}

FILE *dl_writer_file(dl_writer *w) { return w->f; }

int dl_writer_close(dl_writer *w, int ok, dl_err *e)
{
	int code = DL_OK;
	const char *name = w->path ? w->path : "stdout";

	if (ok && (fflush(w->f) != 0 || ferror(w->f)))
		code = dl_err_set(e, DL_EIO, "%s: write error: %s", name, strerror(errno));
	if (fclose(w->f) != 0 && ok && code == DL_OK)
		code = dl_err_set(e, DL_EIO, "%s: write error: %s", name, strerror(errno));
	if (w->tmp) {
		if (ok && code == DL_OK) {
			if (rename(w->tmp, w->path) != 0)
				code = dl_err_set(e, DL_EIO, "%s: cannot rename into place: %s", name, strerror(errno));
		}
		if (!ok || code != DL_OK)
			unlink(w->tmp);
	}
	free(w->tmp);
	free(w->path);
	free(w);
	return code;
}

int dl_writer_finish(dl_writer *w, int code, dl_err *e)
{
	dl_err ce = {0};
	int cc;
	if (!w)
		return code;
	/* a stream on stdout cut short says so in-band, for its readers */
	if (code != DL_OK && !w->tmp)
		fprintf(w->f, "# FAILED: %s\n", e && e->msg[0] ? e->msg : "unknown error");
	cc = dl_writer_close(w, code == DL_OK, &ce);
	if (code == DL_OK && cc != DL_OK) {
		if (e)
			*e = ce;
		return cc;
	}
	return code;
}

/* ---- spectrogram helpers: a column on a uniform grid, a column to pick,
 * blocks of rows ---- */

int dl_reader_series(dl_reader *r, int ix, int it, double tol, const char *fix, dl_series *s, dl_err *e)
{
	double row[DL_MAX_COLS], dt = 0;
	const char *sep = fix ? ": " : "", *how = fix ? fix : "";
	const int grid = it >= 0 && tol > 0;
	long cap = 0;
	int st, code;

	memset(s, 0, sizeof *s);
	while ((st = dl_reader_next(r, row, NULL, e)) == 1) {
		if (s->n == cap) {
			long nc = cap ? 2 * cap : 65536;
			double *x = realloc(s->x, (size_t)nc * sizeof *x);
			if (!x) {
				code = dl_err_set(e, DL_ENOMEM, "%s: out of memory at %ld samples", r->name, s->n);
				goto fail;
			}
			s->x = x;
			cap = nc;
		}
		s->x[s->n] = row[ix];
		if (it >= 0 && s->n == 0)
			s->t0 = row[it];
		else if (grid) {
			/* the grid through t0 with the mean step of the records so far */
			const double t = row[it];
			if (s->n == 1 && !(t > s->t0)) {
				code = dl_err_set(e, DL_EDATA, "%s:%ld: time %.17g does not increase (previous %.17g)%s%s",
				                  r->name, r->rec_line, t, s->t0, sep, how);
				goto fail;
			}
			if (s->n > 1 && fabs(t - (s->t0 + s->n * dt)) > tol * dt) {
				code = dl_err_set(e, DL_EDATA, "%s:%ld: time %.17g is off the uniform grid (expected %.17g, "
				                  "step %.6g s, tolerance %g of a step)%s%s", r->name, r->rec_line, t,
				                  s->t0 + s->n * dt, dt, tol, sep, how);
				goto fail;
			}
			dt = (t - s->t0) / s->n;
			if (!(dt >= DBL_MIN)) {
				code = dl_err_set(e, DL_EDATA, "%s:%ld: time step %.3g s is below the smallest normal "
				                  "double (%.3g): no usable grid%s%s", r->name, r->rec_line, dt, DBL_MIN, sep, how);
				goto fail;
			}
		}
		s->n++;
	}
	if (st < 0) {
		code = e ? e->code : DL_EDATA;
		goto fail;
	}
	if (grid && s->n < 2) {
		code = dl_err_set(e, DL_EDATA, "%s: %ld record%s: a time grid needs two%s%s", r->name, s->n,
		                  s->n == 1 ? "" : "s", sep, how);
		goto fail;
	}
	s->dt = grid ? dt : 0;
	return DL_OK;
fail:
	dl_series_free(s);
	return code;
}

void dl_series_free(dl_series *s)
{
	free(s->x);
	memset(s, 0, sizeof *s);
}

int dl_reader_pick_col(const dl_reader *r, const char *name, int skip, const char *what, dl_err *e)
{
	char list[600];
	size_t len = 0;
	int ic = -1, n = 0;

	if (name)
		return dl_reader_find_col(r, name, e);
	list[0] = '\0';
	for (int i = 0; i < r->ncols; i++)
		if (i != skip) {
			if (len + 40 < sizeof list)
				len += snprintf(list + len, sizeof list - len, "%s%s", len ? " " : "", r->col[i]);
			ic = i;
			n++;
		}
	if (n == 1)
		return ic;
	if (n == 0)
		dl_err_set(e, DL_EDATA, "%s: no column besides '%s'", r->name, skip >= 0 ? r->col[skip] : "");
	else
		dl_err_set(e, DL_EUSAGE, "%s: choose %s (one of: %s)", r->name, what, list);
	return -1;
}

struct dl_blocks {
	dl_writer *w;
	int ny, width, binary;
	long nput;
	double *y, *rec;   /* rec: one block of binary records */
	char (*ystr)[32];  /* y formatted */
	char *line;        /* one text row */
};

dl_blocks *dl_blocks_alloc(dl_writer *w, const double *y, int ny, int width, int binary, dl_err *e)
{
	dl_blocks *b = calloc(1, sizeof *b);

	if (!b || !(b->y = malloc((size_t)ny * sizeof *b->y)) || !(b->ystr = malloc((size_t)ny * sizeof *b->ystr)) ||
	    !(binary ? (void *)(b->rec = malloc((size_t)ny * (2 + width) * sizeof *b->rec))
	             : (void *)(b->line = malloc((size_t)(2 + width) * 32 + 2)))) {
		dl_blocks_free(b);
		return dl_err_set(e, DL_ENOMEM, "out of memory for blocks of %d rows", ny), NULL;
	}
	b->w = w;
	b->ny = ny;
	b->width = width;
	b->binary = binary;
	memcpy(b->y, y, (size_t)ny * sizeof *y);
	for (int k = 0; k < ny; k++)
		dl_format_double(b->ystr[k], y[k], w->digits);
	return b;
}

void dl_blocks_put(dl_blocks *b, double t, const double *v)
{
	const int wd = b->width;
	if (b->binary) {
		for (int k = 0; k < b->ny; k++) {
			double *p = b->rec + (size_t)k * (2 + wd);
			p[0] = t;
			p[1] = b->y[k];
			memcpy(p + 2, v + (size_t)k * wd, wd * sizeof *p);
		}
		fwrite(b->rec, sizeof *b->rec, (size_t)b->ny * (2 + wd), b->w->f);
		return;
	}
	char ts[32], *line = b->line;
	size_t lt = (size_t)dl_format_double(ts, t, b->w->digits);
	if (b->nput++)
		fputc('\n', b->w->f);
	for (int k = 0; k < b->ny; k++) {
		size_t n = lt, ly = strlen(b->ystr[k]);
		memcpy(line, ts, lt);
		line[n++] = ' ';
		memcpy(line + n, b->ystr[k], ly);
		n += ly;
		for (int i = 0; i < wd; i++) {
			line[n++] = ' ';
			n += (size_t)dl_format_double(line + n, v[(size_t)k * wd + i], b->w->digits);
		}
		line[n++] = '\n';
		fwrite(line, 1, n, b->w->f);
	}
}

void dl_blocks_binary_header(dl_blocks *b, long bytes, long nblocks, const char *names)
{
	const long skip = (bytes + 600 + 511) / 512 * 512, nrec = 2 + b->width;
	bytes += fprintf(b->w->f, "# binary = float64 in machine byte order, %ld per record: %s\n", nrec, names);
	bytes += fprintf(b->w->f, "# binary_skip = %ld\n", skip);
	bytes += fprintf(b->w->f, "# gnuplot = splot 'FILE' binary skip=%ld format=\"%%%ldfloat64\" record=%dx%ld "
	                 "using 1:2:3 with pm3d\n", skip, nrec, b->ny, nblocks);
	fprintf(b->w->f, "# %*s\n", (int)(skip - bytes - 3), "");
}

void dl_blocks_free(dl_blocks *b)
{
	if (!b)
		return;
	free(b->y);
	free(b->rec);
	free(b->ystr);
	free(b->line);
	free(b);
}

static int block_push(dl_block *b, const double *row)
{
	if (b->n == b->cap) {
		int nc = b->cap ? 2 * b->cap : 1024;
		double *y = realloc(b->y, (size_t)nc * sizeof *y), *v;
		if (!y)
			return -1;
		b->y = y;
		if (!(v = realloc(b->v, (size_t)nc * sizeof *v)))
			return -1;
		b->v = v;
		b->cap = nc;
	}
	b->t = row[0];
	b->y[b->n] = row[1];
	b->v[b->n++] = row[2];
	return 0;
}

int dl_reader_block(dl_reader *r, dl_block *b, dl_err *e)
{
	double row[DL_MAX_COLS];
	int st, blank;

	b->n = 0;
	if (b->pending) {
		b->pending = 0;
		if (block_push(b, b->next) != 0)
			return dl_err_set(e, DL_ENOMEM, "%s: out of memory", r->name), -1;
	}
	while ((st = dl_reader_next(r, row, &blank, e)) == 1) {
		if (b->n && (blank || row[0] != b->t)) {
			memcpy(b->next, row, sizeof b->next);
			b->pending = 1;
			return 1;
		}
		if (b->n && !(row[1] > b->y[b->n - 1]))
			return dl_err_set(e, DL_EDATA, "%s:%ld: %s %.17g does not increase within the block",
			                  r->name, r->rec_line, r->col[1], row[1]), -1;
		if (block_push(b, row) != 0)
			return dl_err_set(e, DL_ENOMEM, "%s: out of memory", r->name), -1;
	}
	return st < 0 ? -1 : b->n > 0;
}

void dl_block_free(dl_block *b)
{
	free(b->y);
	free(b->v);
	memset(b, 0, sizeof *b);
}
