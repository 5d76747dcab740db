/* setup.h: what every driveline tool does with -p FILE, --set key=value and
 * --model NAME: stack the parameter files, apply the overrides, build the
 * model, and write the resulting values into a stream header. */
#ifndef DL_SETUP_H
#define DL_SETUP_H

#include "drive.h"
#include "model.h"
#include "stream.h"

#define DL_SETUP_MAX 64

typedef struct dl_setup {
	const char *model;                 /* "3dof" unless set */
	const char *pfile[DL_SETUP_MAX];   /* -p, in order */
	int npfile;
	const char *set[DL_SETUP_MAX];     /* --set, in order */
	int nset;
	const dl_drive_def *drive;         /* its parameter keys join the model's; NULL: none */
} dl_setup;

/* Collect one option; DL_EUSAGE when there are too many. */
int dl_setup_add_pfile(dl_setup *s, const char *path, dl_err *e);
int dl_setup_add_set(dl_setup *s, const char *kv, dl_err *e);

/* getopt_long entries for --model, -p/--params, -s/--set, with the
 * option code DL_OPT_MODEL for --model (tools number their own from 256). */
#define DL_OPT_MODEL 0x4d4f
#define DL_SETUP_LONGOPTS {"model", 1, 0, DL_OPT_MODEL}, {"params", 1, 0, 'p'}, {"set", 1, 0, 's'}
/* A dl_cli_option_fn for those three: 1 when c was one of them and was
 * recorded in s, -1 with e filled when refused, 0 when c is not one of
 * them. */
int dl_setup_option(dl_setup *s, int c, const char *arg, dl_err *e);

/* Load files, then overrides, into p (initialised here with the model's
 * keys and those of s->drive; free with dl_params_free) and build m.
 * Errors name file:line:key or --set; a key of another drive says so. */
int dl_setup_model(const dl_setup *s, dl_params *p, dl_model *m, dl_err *e);

/* "# model = 3dof", every model parameter, and the derived quantities
 * (a drive's keys are written by dl_drive_header, resolved). */
void dl_setup_write_header(dl_writer *w, const dl_params *p, const dl_model *m);

#endif
