/* params.h: parameter files and --set overrides.
 *
 * A parameter file holds "key = value" lines, '#' starting a comment, SI
 * units, angles in degrees only where the key says so (*_deg).  Several files
 * may stack (-p A -p B: B wins) and --set key=value overrides one value.
 * Errors name the file (or "--set"), the line and the key: an unknown key, a
 * key given twice in one file, an empty value, a value that is not a finite
 * number (lib/num.h: decimal only), a value outside its physical range.
 * Files are read as text lines by lib/text.h (NUL bytes, byte-order marks,
 * UTF-16, over-long lines and directories refused by name; echoed bytes
 * escaped); paths of any length are named whole in messages up to 512
 * bytes, and kept whole in from[].
 *
 * A module that owns parameters describes them in a dl_param_spec table; the
 * values live in a plain double array indexed like the table.
 */
#ifndef DL_PARAMS_H
#define DL_PARAMS_H

#include "err.h"

enum {
	DL_P_GT = 1,      /* lo is exclusive */
	DL_P_LT = 2,      /* hi is exclusive */
	DL_P_OPTIONAL = 4 /* default NAN: "derived unless given" */
};

typedef struct dl_param_spec {
	const char *key;
	double def;         /* default (NAN with DL_P_OPTIONAL) */
	double lo, hi;      /* admissible range, inclusive unless flags say */
	int flags;
	const char *unit;   /* for documentation and --help */
	const char *doc;    /* one line */
} dl_param_spec;

/* One module's table (the model's, a drive's). */
typedef struct dl_param_table {
	const dl_param_spec *spec;
	int n;
} dl_param_table;

typedef struct dl_params {
	const dl_param_spec *spec;  /* every table's entries, in order (owned) */
	int n;
	double *val;        /* n values, defaults first */
	char **from;        /* where each value came from: "default", "file:line", "--set" (owned) */
	/* For an unknown key: a hint to add to the message ("a key of drive
	 * pid"), or NULL.  Set by the caller after init; may be NULL. */
	const char *(*hint)(const char *key);
} dl_params;

/* The keys of several modules' tables in one set (a .par file may hold the
 * model's and a drive's keys; a key no table has stays an error).  A key
 * in two tables is refused. */
int dl_params_init_tables(dl_params *p, const dl_param_table *t, int nt, dl_err *e);
/* One table. */
int dl_params_init(dl_params *p, const dl_param_spec *spec, int n, dl_err *e);
void dl_params_free(dl_params *p);
int dl_params_index(const dl_params *p, const char *key);
int dl_params_load(dl_params *p, const char *path, dl_err *e);
/* "key=value" from the command line. */
int dl_params_set_arg(dl_params *p, const char *kv, dl_err *e);
/* Set by key from code (for a tool's own option); checks the range. */
int dl_params_set(dl_params *p, const char *key, double v, const char *from, dl_err *e);
double dl_params_get(const dl_params *p, const char *key);

#endif
