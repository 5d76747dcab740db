/* stream.c: see stream.h. */
#define _GNU_SOURCE
#include "stream.h"

#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "num.h"
#include "text.h"

struct dl_reader {
	dl_text t;        /* the input, its name and line count */
	const char *name; /* t.name: the path quoted for messages, or "stdin" */
	char *buf;        /* the current line (inside t's buffer) */
	long rec_line;
	int ncols;
	char *col[DL_MAX_COLS], *unit[DL_MAX_COLS];
	int nmeta, capmeta;
	char **mkey, **mval;
	int pending;      /* a record line already read by open() */
	int pend_blank;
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
	if (!r->mkey[r->nmeta] || !r->mval[r->nmeta]) {
		free(r->mkey[r->nmeta]);
		free(r->mval[r->nmeta]);
		return -1;
	}
	r->nmeta++;
	return 0;
}

static void free_columns(dl_reader *r)
{
	for (int i = 0; i < r->ncols; i++)
		free(r->col[i]), free(r->unit[i]);
	r->ncols = 0;
}

/* The names of a "# columns:" line.  r->ncols counts the names held at
 * every step, so that a failure part-way leaves nothing dl_reader_free
 * does not free. */
static int parse_columns(dl_reader *r, char *s, dl_err *e)
{
	char *tok, *save = NULL, q[80];
	free_columns(r);
	for (tok = strtok_r(s, " \t", &save); tok; tok = strtok_r(NULL, " \t", &save)) {
		char *br = strchr(tok, '['), *nm, *un;
		int n = r->ncols;
		if (n == DL_MAX_COLS)
			return dl_err_set(e, DL_EDATA, "%s:%ld: more than %d columns", r->name, r->t.line, DL_MAX_COLS);
		if (br) {
			char *cl = strchr(br, ']');
			if (!cl || cl[1] != '\0')
				return dl_err_set(e, DL_EDATA, "%s:%ld: bad column '%s' (want name[unit])", r->name, r->t.line,
				                  dl_text_quotes(q, sizeof q, tok));
			*cl = '\0';
			*br = '\0';
		}
		nm = strdup(tok);
		un = strdup(br ? br + 1 : "");
		if (!nm || !un) {
			free(nm);
			free(un);
			return dl_err_set(e, DL_ENOMEM, "out of memory");
		}
		r->col[n] = nm;
		r->unit[n] = un;
		r->ncols = n + 1;
	}
	if (r->ncols == 0)
		return dl_err_set(e, DL_EDATA, "%s:%ld: empty '# columns:' line", r->name, r->t.line);
	return DL_OK;
}

/* Read one line into r->buf; 1 read, 0 EOF, -1 error. */
static int get_line(dl_reader *r, dl_err *e)
{
	size_t n;
	return dl_text_get(&r->t, &r->buf, &n, e);
}

static int is_blank(const char *s)
{
	for (; *s; s++)
		if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
			return 0;
	return 1;
}

/* A "# FAILED: why" line (s: the text after '#', trimmed): the tool that
 * wrote the stream failed (dl_writer_finish), so what came before is cut
 * short.  DL_EDATA naming that failure; 0 for any other comment. */
static int upstream_failed(const dl_reader *r, char *s, dl_err *e)
{
	const char *tool = dl_reader_meta(r, "tool");
	char qt[64], qm[700];
	if (strncmp(s, "FAILED:", 7) != 0)
		return 0;
	return dl_err_set(e, DL_EDATA, "%s:%ld: the input was cut short by a failure upstream (%s): %s", r->name,
	                  r->t.line, tool ? dl_text_quotes(qt, sizeof qt, tool) : "its producer",
	                  dl_text_quotes(qm, sizeof qm, dl_trim(s + 7)));
}

/* A header line "key = value" (s: after '#', trimmed; "key =" has an empty
 * value).  Other comments are ignored.  0, or -1 out of memory. */
static int header_line(dl_reader *r, char *s)
{
	char *eq = strstr(s, " = "), *key;
	size_t n = strlen(s);
	if (!eq && n >= 2 && strcmp(s + n - 2, " =") == 0)
		eq = s + n - 2;
	if (!eq)
		return 0;
	eq[0] = eq[1] = '\0';
	key = dl_trim(s);
	if (*key == '\0' || strpbrk(key, " \t"))
		return 0;
	return add_meta(r, key, eq[2] ? dl_trim(eq + 3) : "");
}

dl_reader *dl_reader_open(const char *path, dl_err *e)
{
	dl_reader *r = calloc(1, sizeof *r);
	int st, blank = 0;

	if (!r)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	if (dl_text_open(&r->t, path, "", e) != DL_OK) {
		free(r);
		return NULL;
	}
	r->name = r->t.name;
	while ((st = get_line(r, e)) == 1) {
		char *s = dl_trim(r->buf);
		if (*s == '\0') {
			blank++;
			continue;
		}
		if (*s != '#') {
			r->pending = 1;
			r->pend_blank = blank;
			r->rec_line = r->t.line;
			break;
		}
		s = dl_trim(s + 1);
		if (upstream_failed(r, s, e))
			goto fail;
		if (strncmp(s, "columns:", 8) == 0) {
			if (parse_columns(r, dl_trim(s + 8), e) != DL_OK)
				goto fail;
			continue;
		}
		if (header_line(r, s) != 0) {
			dl_err_set(e, DL_ENOMEM, "out of memory");
			goto fail;
		}
	}
	if (st < 0)
		goto fail;
	if (!r->pending)
		r->eof = 1;
	if (r->pending && r->ncols == 0) {
		/* No "# columns:" line: count the fields of the first record. */
		int n = 0;
		for (const char *p = r->buf; *p;) {
			p += strspn(p, " \t\r");
			if (*p) {
				n++;
				p += strcspn(p, " \t\r");
			}
		}
		if (n > DL_MAX_COLS) {
			dl_err_set(e, DL_EDATA, "%s:%ld: more than %d columns", r->name, r->t.line, DL_MAX_COLS);
			goto fail;
		}
		for (int i = 0; i < n; i++) {
			char nm[16];
			snprintf(nm, sizeof nm, "%d", i + 1);
			if (!(r->col[i] = strdup(nm)) || !(r->unit[i] = strdup(""))) {
				free(r->col[i]);
				dl_err_set(e, DL_ENOMEM, "out of memory");
				goto fail;
			}
			r->ncols = i + 1;
		}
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
	free_columns(r);
	for (int i = 0; i < r->nmeta; i++)
		free(r->mkey[i]), free(r->mval[i]);
	free(r->mkey);
	free(r->mval);
	dl_text_close(&r->t);
	free(r);
}

static int is_sep(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\0'; }

/* The fields of r->buf into row (the number syntax of lib/num.h). */
static int parse_record(dl_reader *r, double *row, dl_err *e)
{
	char *p = r->buf, q[160];
	int n = 0;

	for (;;) {
		size_t len;
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p == '\0' || *p == '\r')
			break;
		if (n == r->ncols) {
			int extra = n;
			while (*p) {  /* count the rest for the message */
				p += strcspn(p, " \t\r");
				extra++;
				p += strspn(p, " \t\r");
			}
			return dl_err_set(e, DL_EDATA, "%s:%ld: %d fields, the header has %d columns",
			                  r->name, r->t.line, extra, r->ncols);
		}
		len = dl_num_scan(p, 0);
		if (len == 0 || !is_sep(p[len]))
			return dl_err_set(e, DL_EDATA, "%s:%ld: field %d (%s): '%s' is not a number",
			                  r->name, r->t.line, n + 1, dl_text_quotes(q + 80, 80, r->col[n]),
			                  dl_text_quote(q, 80, p, strcspn(p, " \t\r")));
		errno = 0;
		row[n] = strtod(p, NULL);  /* the policy's syntax is strtod's: it reads exactly len bytes */
		if (!isfinite(row[n]) || (errno == ERANGE && fabs(row[n]) > 1.0))
			return dl_err_set(e, DL_EDATA, "%s:%ld: field %d (%s): '%s' is not finite",
			                  r->name, r->t.line, n + 1, dl_text_quotes(q + 80, 80, r->col[n]),
			                  dl_text_quote(q, 80, p, len));
		n++;
		p += len;
	}
	if (n != r->ncols)
		return dl_err_set(e, DL_EDATA, "%s:%ld: %d fields, the header has %d columns",
		                  r->name, r->t.line, n, r->ncols);
	return DL_OK;
}

int dl_reader_next(dl_reader *r, double *row, int *blank, dl_err *e)
{
	int nb = 0, st;

	if (r->pending) {
		r->pending = 0;
		if (blank)
			*blank = r->pend_blank;
		r->rec_line = r->t.line;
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
		if (*s == '#') {
			if (upstream_failed(r, dl_trim(s + 1), e))
				return -1;
			continue;
		}
		if (blank)
			*blank = nb;
		r->rec_line = r->t.line;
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
	char list[600], q[80];
	size_t len = 0;

	for (int i = 0; i < r->ncols; i++)
		if (strcmp(r->col[i], name) == 0)
			return i;
	list[0] = '\0';
	for (int i = 0; i < r->ncols && len + 40 < sizeof list; i++)
		len += snprintf(list + len, sizeof list - len, "%s%s", i ? " " : "", dl_text_quotes(q, 36, r->col[i]));
	dl_err_set(e, DL_EDATA, "%s: no column '%s' (columns: %s)", r->name, dl_text_quotes(q, sizeof q, name),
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
	char q[80];
	if (!s)
		return dl_err_set(e, DL_EDATA, "%s: header has no '# %s = ...' line", r->name, key);
	if (*s == '\0')
		return dl_err_set(e, DL_EDATA, "%s: header value %s is empty ('# %s =' with nothing after it)", r->name,
		                  key, key);
	if (dl_parse_double(s, v) != 0)
		return dl_err_set(e, DL_EDATA, "%s: header value %s = '%s' is not a finite number", r->name, key,
		                  dl_text_quotes(q, sizeof q, s));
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
	char *path;        /* as given (messages) */
	char *tmp;         /* != NULL: writing to tmp, renamed onto target */
	char *target;      /* path with its symbolic links followed */
	int digits;
};

/* ---- -o temporaries and the signals that would leave them behind ----
 * While a temporary exists its name is in live_tmp; SIGINT, SIGTERM and
 * SIGHUP (when not ignored or handled by the program) unlink every live
 * temporary and then die of the same signal with its default action, so
 * the shell sees the conventional status 128 + signal.  The handler calls
 * only unlink() and raise(), both async-signal-safe; the table changes
 * with those signals blocked, so the handler never sees a half-made entry
 * or a freed name. */
#define LIVE_TMP_MAX 16
static char *volatile live_tmp[LIVE_TMP_MAX];
static const int tmp_signals[] = { SIGINT, SIGTERM, SIGHUP };
static int tmp_handlers;

static void tmp_on_signal(int sig)
{
	int saved = errno;
	for (int i = 0; i < LIVE_TMP_MAX; i++)
		if (live_tmp[i])
			unlink(live_tmp[i]);
	/* SA_RESETHAND restored the default action; the signal is blocked
	 * until we return, and then kills the process */
	raise(sig);
	errno = saved;
}

static void tmp_block(sigset_t *old)
{
	sigset_t set;
	sigemptyset(&set);
	for (size_t i = 0; i < sizeof tmp_signals / sizeof *tmp_signals; i++)
		sigaddset(&set, tmp_signals[i]);
	sigprocmask(SIG_BLOCK, &set, old);
}

/* Add (name != NULL) or remove a live temporary; signals blocked. */
static void tmp_track(char *name, const char *gone)
{
	for (int i = 0; i < LIVE_TMP_MAX; i++)
		if (name ? live_tmp[i] == NULL : live_tmp[i] == gone) {
			live_tmp[i] = name;
			break;
		}
	if (name && !tmp_handlers) {
		struct sigaction sa, old;
		memset(&sa, 0, sizeof sa);
		sa.sa_handler = tmp_on_signal;
		sa.sa_flags = SA_RESETHAND;
		sigemptyset(&sa.sa_mask);
		for (size_t i = 0; i < sizeof tmp_signals / sizeof *tmp_signals; i++)
			sigaddset(&sa.sa_mask, tmp_signals[i]);
		for (size_t i = 0; i < sizeof tmp_signals / sizeof *tmp_signals; i++)
			if (sigaction(tmp_signals[i], NULL, &old) == 0 && old.sa_handler == SIG_DFL &&
			    !(old.sa_flags & SA_SIGINFO))
				sigaction(tmp_signals[i], &sa, NULL);
		tmp_handlers = 1;
	}
}

/* path with its symbolic links followed (a dangling link gives the file it
 * names, to be created); NULL with errno on failure (ELOOP, ENOMEM). */
static char *follow_links(const char *path)
{
	char *p = strdup(path), link[4096];
	for (int hops = 0; p; hops++) {
		struct stat st;
		ssize_t n;
		char *q, *slash;
		if (lstat(p, &st) != 0 || !S_ISLNK(st.st_mode))
			return p;
		if (hops == 40 || (n = readlink(p, link, sizeof link - 1)) < 0) {
			if (hops == 40)
				errno = ELOOP;
			free(p);
			return NULL;
		}
		link[n] = '\0';
		slash = strrchr(p, '/');
		if (link[0] == '/' || !slash)
			q = strdup(link);
		else if (asprintf(&q, "%.*s%s", (int)(slash + 1 - p), p, link) < 0)
			q = NULL;
		free(p);
		p = q;
	}
	return NULL;
}

/* Rename the temporary onto the target (keep, and code DL_OK so far) or
 * remove it; then free w.  Returns code, or the rename's failure. */
static int writer_free(dl_writer *w, int keep, int code, dl_err *e)
{
	if (w->tmp) {
		sigset_t old;
		tmp_block(&old);
		if (keep && code == DL_OK && rename(w->tmp, w->target) != 0)
			code = dl_err_set(e, DL_EIO, "%s: cannot rename into place: %s", w->path, strerror(errno));
		if (!keep || code != DL_OK)
			unlink(w->tmp);
		tmp_track(NULL, w->tmp);
		sigprocmask(SIG_SETMASK, &old, NULL);
	}
	free(w->tmp);
	free(w->target);
	free(w->path);
	free(w);
	return code;
}

static dl_writer *open_fail(dl_writer *w, int fd, int code, dl_err *e, const char *fmt, const char *why)
{
	dl_err_set(e, code, fmt, w->path, why);
	if (fd >= 0)
		close(fd);
	writer_free(w, 0, code, e);
	return NULL;
}

dl_writer *dl_writer_open(const char *path, int digits, dl_err *e)
{
	dl_writer *w = calloc(1, sizeof *w);
	struct stat st;
	sigset_t old;
	int fd, exists;
	if (!w)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	w->digits = digits > 0 ? digits : 17;
	if (!path || strcmp(path, "-") == 0) {
		w->f = stdout;
		return w;
	}
	if (!(w->path = strdup(path))) {
		free(w);
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	}
	if (path[0] == '\0' || path[strlen(path) - 1] == '/' || (stat(path, &st) == 0 && S_ISDIR(st.st_mode)))
		return open_fail(w, -1, DL_EIO, e, "%s: %s",
		                 path[0] ? "names a directory: give -o a file name" : "empty file name");
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
		/* a device, FIFO or socket: written in place, as sort -o does;
		 * replacing it by rename would turn /dev/null into a plain file */
		if ((fd = open(path, O_WRONLY | O_NOCTTY)) < 0 || !(w->f = fdopen(fd, "w")))
			return open_fail(w, fd, DL_EIO, e, "%s: cannot open for writing: %s", strerror(errno));
		return w;
	}
	/* a regular file or none: a temporary beside the file the path names
	 * (through its symbolic links, which stay), renamed onto it at the end */
	if (!(w->target = follow_links(path)))
		return open_fail(w, -1, DL_EIO, e, "%s: cannot follow the symbolic link: %s", strerror(errno));
	exists = stat(w->target, &st) == 0;
	if (asprintf(&w->tmp, "%s.tmpXXXXXX", w->target) < 0) {
		w->tmp = NULL;
		return open_fail(w, -1, DL_ENOMEM, e, "%s: %s", "out of memory");
	}
	tmp_block(&old);
	if ((fd = mkstemp(w->tmp)) >= 0)
		tmp_track(w->tmp, NULL);
	sigprocmask(SIG_SETMASK, &old, NULL);
	if (fd < 0) {
		int err = errno;
		free(w->tmp);
		w->tmp = NULL;
		return open_fail(w, -1, DL_EIO, e, "%s: cannot create: %s", strerror(err));
	}
	if (exists) {
		/* keep the file's owner (best effort: only root may give it away)
		 * and mode; fchown first, as it may clear set-id bits */
		if (fchown(fd, st.st_uid, st.st_gid) != 0) {
			/* not ours to change: the new file is the caller's */
		}
		if (fchmod(fd, st.st_mode & 07777) != 0)
			return open_fail(w, fd, DL_EIO, e, "%s: cannot set the mode: %s", strerror(errno));
	} else {
		/* mkstemp makes the file 0600: give it the mode a plain fopen would */
		mode_t mask = umask(0);
		umask(mask);
		if (fchmod(fd, 0666 & ~mask) != 0)
			return open_fail(w, fd, DL_EIO, e, "%s: cannot set the mode: %s", strerror(errno));
	}
	if (!(w->f = fdopen(fd, "w")))
		return open_fail(w, fd, DL_EIO, e, "%s: cannot create: %s", strerror(errno));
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

void dl_writer_meta_matrix(dl_writer *w, const char *key, int rows, int cols, const double *X)
{
	char b[32];
	fprintf(w->f, "# %s =", key);
	for (int i = 0; i < rows; i++)
		for (int j = 0; j < cols; j++) {
			dl_format_double(b, X[i + (size_t)j * rows], 17);
			fprintf(w->f, " %s", b);
		}
	fputc('\n', w->f);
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
	return writer_free(w, ok, code, e);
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
