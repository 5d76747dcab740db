/* params.c: see params.h. */
#define _GNU_SOURCE
#include "params.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num.h"

int dl_params_init_tables(dl_params *p, const dl_param_table *t, int nt, dl_err *e)
{
	int n = 0, k = 0;
	dl_param_spec *spec;
	for (int i = 0; i < nt; i++)
		n += t[i].n;
	memset(p, 0, sizeof *p);
	spec = malloc((n ? n : 1) * sizeof *spec);
	p->val = malloc((n ? n : 1) * sizeof *p->val);
	p->from = malloc((n ? n : 1) * sizeof *p->from);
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
			strcpy(p->from[k], "default");
			k++;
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
	return dl_err_set(e, code, "%s: unknown parameter '%s'%s%s", where, key, h ? ": " : "", h ? h : "");
}

int dl_params_set(dl_params *p, const char *key, double v, const char *from, dl_err *e)
{
	int i = dl_params_index(p, key);
	if (i < 0)
		return unknown(p, key, from, DL_EUSAGE, e);
	if (!isfinite(v) || !in_range(&p->spec[i], v))
		return range_error(&p->spec[i], v, from, e);
	p->val[i] = v;
	snprintf(p->from[i], sizeof p->from[i], "%s", from);
	return DL_OK;
}

/* One "key = value" assignment found at where; code for unknown keys. */
static int assign(dl_params *p, char *key, char *val, const char *where, int unknown_code, dl_err *e)
{
	double v;
	int i = dl_params_index(p, key);
	if (i < 0)
		return unknown(p, key, where, unknown_code, e);
	if (dl_parse_double(val, &v) != 0)
		return dl_err_set(e, DL_EDATA, "%s: %s: '%s' is not a finite number", where, key, val);
	if (!in_range(&p->spec[i], v))
		return range_error(&p->spec[i], v, where, e);
	p->val[i] = v;
	snprintf(p->from[i], sizeof p->from[i], "%s", where);
	return DL_OK;
}


int dl_params_load(dl_params *p, const char *path, dl_err *e)
{
	FILE *f = fopen(path, "r");
	char *buf = NULL, where[96];
	size_t cap = 0;
	long line = 0;
	int code = DL_OK;
	unsigned char *seen;

	if (!f)
		return dl_err_set(e, DL_EDATA, "%s: cannot open parameter file: %s", path, strerror(errno));
	seen = calloc(p->n, 1);
	if (!seen) {
		fclose(f);
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	}
	while (code == DL_OK && getline(&buf, &cap, f) >= 0) {
		char *s, *hash, *eq, *key;
		line++;
		snprintf(where, sizeof where, "%s:%ld", path, line);
		if ((hash = strchr(buf, '#')))
			*hash = '\0';
		s = dl_trim(buf);
		if (*s == '\0')
			continue;
		if (!(eq = strchr(s, '='))) {
			code = dl_err_set(e, DL_EDATA, "%s: expected 'key = value', got '%s'", where, s);
			break;
		}
		*eq = '\0';
		key = dl_trim(s);
		int i = dl_params_index(p, key);
		if (i >= 0 && seen[i]) {
			code = dl_err_set(e, DL_EDATA, "%s: %s given twice in this file (first at line %s)", where, key,
			                  strrchr(p->from[i], ':') + 1);
			break;
		}
		code = assign(p, key, dl_trim(eq + 1), where, DL_EDATA, e);
		if (code == DL_OK)
			seen[i] = 1;
	}
	if (code == DL_OK && ferror(f))
		code = dl_err_set(e, DL_EIO, "%s: read error", path);
	free(seen);
	free(buf);
	fclose(f);
	return code;
}

int dl_params_set_arg(dl_params *p, const char *kv, dl_err *e)
{
	char *s = strdup(kv), *eq;
	int code;
	if (!s)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	if (!(eq = strchr(s, '='))) {
		free(s);
		return dl_err_set(e, DL_EUSAGE, "--set %s: expected key=value", kv);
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
