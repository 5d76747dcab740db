/* params.c: see params.h. */
#define _GNU_SOURCE
#include "params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"
#include "text.h"

int dl_params_init_tables(dl_params *p, const dl_param_table *t, int nt, dl_err *e)
{
	int n = 0, k = 0;
	dl_param_spec *spec;
	for (int i = 0; i < nt; i++)
		n += t[i].n;
	memset(p, 0, sizeof *p);
	spec = malloc((n ? n : 1) * sizeof *spec);
	p->val = malloc((n ? n : 1) * sizeof *p->val);
	p->from = calloc(n ? n : 1, sizeof *p->from);
	if (!spec || !p->val || !p->from) {
		free(spec);
		dl_params_free(p);
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	}
	for (int i = 0; i < nt; i++)
		for (int j = 0; j < t[i].n; j++) {
			for (int l = 0; l < k; l++)
				if (strcmp(spec[l].key, t[i].spec[j].key) == 0) {
					/* two modules claiming one key is a programming error */
					free(spec);
					dl_params_free(p);
					return dl_err_set(e, DL_EUSAGE, "parameter '%s' is defined twice", t[i].spec[j].key);
				}
			spec[k] = t[i].spec[j];
			p->val[k] = spec[k].def;
			k++;
			p->n = k;  /* dl_params_free frees the from strings made so far */
			if (!(p->from[k - 1] = strdup("default"))) {
				free(spec);
				dl_params_free(p);
				return dl_err_set(e, DL_ENOMEM, "out of memory");
			}
		}
	p->spec = spec;
	p->n = n;
	return DL_OK;
}

int dl_params_init(dl_params *p, const dl_param_spec *spec, int n, dl_err *e)
{
	dl_param_table t = {spec, n};
	return dl_params_init_tables(p, &t, 1, e);
}

void dl_params_free(dl_params *p)
{
	free((void *)p->spec);
	free(p->val);
	for (int i = 0; p->from && i < p->n; i++)
		free(p->from[i]);
	free(p->from);
	p->spec = NULL;
	p->val = NULL;
	p->from = NULL;
	p->n = 0;
}

int dl_params_index(const dl_params *p, const char *key)
{
	for (int i = 0; i < p->n; i++)
		if (strcmp(p->spec[i].key, key) == 0)
			return i;
	return -1;
}

static int in_range(const dl_param_spec *s, double v)
{
	if ((s->flags & DL_P_GT) ? !(v > s->lo) : !(v >= s->lo))
		return 0;
	if ((s->flags & DL_P_LT) ? !(v < s->hi) : !(v <= s->hi))
		return 0;
	return 1;
}

static int range_error(const dl_param_spec *s, double v, const char *where, dl_err *e)
{
	return dl_err_set(e, DL_EDATA, "%s: %s = %g is outside its range %s%g, %g%s%s%s", where, s->key, v,
	                  (s->flags & DL_P_GT) ? "(" : "[", s->lo, s->hi, (s->flags & DL_P_LT) ? ")" : "]",
	                  s->unit[0] ? " " : "", s->unit);
}

static int unknown(const dl_params *p, const char *key, const char *where, int code, dl_err *e)
{
	const char *h = p->hint ? p->hint(key) : NULL;
	char q[80];
	return dl_err_set(e, code, "%s: unknown parameter '%s'%s%s", where, dl_text_quotes(q, sizeof q, key),
	                  h ? ": " : "", h ? h : "");
}

/* Value i and where it came from (kept whole, however long the path). */
static int store(dl_params *p, int i, double v, const char *from, dl_err *e)
{
	char *f = strdup(from);
	if (!f)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	free(p->from[i]);
	p->from[i] = f;
	p->val[i] = v;
	return DL_OK;
}

int dl_params_set(dl_params *p, const char *key, double v, const char *from, dl_err *e)
{
	int i = dl_params_index(p, key);
	if (i < 0)
		return unknown(p, key, from, DL_EUSAGE, e);
	if (!isfinite(v) || !in_range(&p->spec[i], v))
		return range_error(&p->spec[i], v, from, e);
	return store(p, i, v, from, e);
}

/* One "key = value" assignment found at where; code for unknown keys. */
static int assign(dl_params *p, char *key, char *val, const char *where, int unknown_code, dl_err *e)
{
	double v;
	char q[80];
	int i = dl_params_index(p, key);
	if (i < 0)
		return unknown(p, key, where, unknown_code, e);
	if (*val == '\0')
		return dl_err_set(e, DL_EDATA, "%s: %s has no value (want '%s = number')", where, key, key);
	if (dl_parse_double(val, &v) != 0)
		return dl_err_set(e, DL_EDATA, "%s: %s: '%s' is not a finite number", where, key,
		                  dl_text_quotes(q, sizeof q, val));
	if (!in_range(&p->spec[i], v))
		return range_error(&p->spec[i], v, where, e);
	return store(p, i, v, where, e);
}


int dl_params_load(dl_params *p, const char *path, dl_err *e)
{
	dl_text t;
	dl_err le = {0};
	char *buf, *where = NULL, q[80];
	size_t len;
	int code, st = 0;
	long *first;   /* line of each key's assignment in this file, 0: none yet */

	if ((code = dl_text_open(&t, path, "parameter file", e)) != DL_OK)
		return code;
	first = calloc(p->n ? p->n : 1, sizeof *first);
	where = malloc(strlen(t.name) + 24);   /* "name:line", never cut */
	if (!first || !where) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory");
		goto out;
	}
	while (code == DL_OK && (st = dl_text_get(&t, &buf, &len, &le)) == 1) {
		char *s, *hash, *eq, *key;
		int i;
		sprintf(where, "%s:%ld", t.name, t.line);
		if ((hash = strchr(buf, '#')))
			*hash = '\0';
		s = dl_trim(buf);
		if (*s == '\0')
			continue;
		if (!(eq = strchr(s, '='))) {
			code = dl_err_set(e, DL_EDATA, "%s: expected 'key = value', got '%s'", where,
			                  dl_text_quotes(q, sizeof q, s));
			break;
		}
		*eq = '\0';
		key = dl_trim(s);
		i = dl_params_index(p, key);
		if (i >= 0 && first[i]) {
			code = dl_err_set(e, DL_EDATA, "%s: %s given twice in this file (first at line %ld)", where, key,
			                  first[i]);
			break;
		}
		code = assign(p, key, dl_trim(eq + 1), where, DL_EDATA, e);
		if (code == DL_OK)
			first[i] = t.line;
	}
	if (code == DL_OK && st < 0) {
		code = le.code;
		if (e)
			*e = le;
	}
out:
	free(first);
	free(where);
	dl_text_close(&t);
	return code;
}

int dl_params_set_arg(dl_params *p, const char *kv, dl_err *e)
{
	char *s = strdup(kv), *eq;
	int code;
	if (!s)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	if (!(eq = strchr(s, '='))) {
		char q[80];
		free(s);
		return dl_err_set(e, DL_EUSAGE, "--set %s: expected key=value", dl_text_quotes(q, sizeof q, kv));
	}
	*eq = '\0';
	code = assign(p, dl_trim(s), dl_trim(eq + 1), "--set", DL_EUSAGE, e);
	free(s);
	return code;
}

double dl_params_get(const dl_params *p, const char *key)
{
	int i = dl_params_index(p, key);
	return i < 0 ? NAN : p->val[i];
}
