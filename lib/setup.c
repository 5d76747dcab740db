/* setup.c: see setup.h. */
#include "setup.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int dl_setup_add_pfile(dl_setup *s, const char *path, dl_err *e)
{
	if (s->npfile == DL_SETUP_MAX)
		return dl_err_set(e, DL_EUSAGE, "-p: at most %d parameter files", DL_SETUP_MAX);
	s->pfile[s->npfile++] = path;
	return DL_OK;
}

int dl_setup_add_set(dl_setup *s, const char *kv, dl_err *e)
{
	if (s->nset == DL_SETUP_MAX)
		return dl_err_set(e, DL_EUSAGE, "--set: at most %d overrides", DL_SETUP_MAX);
	if (!strchr(kv, '='))
		return dl_err_set(e, DL_EUSAGE, "--set %s: expected key=value", kv);
	s->set[s->nset++] = kv;
	return DL_OK;
}

int dl_setup_option(dl_setup *s, int c, const char *arg, dl_err *e)
{
	switch (c) {
	case DL_OPT_MODEL: s->model = arg; return 1;
	case 'p': return dl_setup_add_pfile(s, arg, e) == DL_OK ? 1 : -1;
	case 's': return dl_setup_add_set(s, arg, e) == DL_OK ? 1 : -1;
	default: return 0;
	}
}

/* The hint for a key another drive takes (one run, one drive: a static is
 * enough). */
static const dl_drive_def *current_drive;
static const char *drive_hint(const char *key)
{
	static char b[200];
	size_t len = 0;
	if (!dl_drive_owner(key))
		return NULL;
	len = snprintf(b, sizeof b, "a key of --drive");
	for (int i = 0; i < DL_NDRIVES; i++) {
		dl_param_table t[2];
		int nt = dl_drive_param_tables(&dl_drive_defs[i], t), has = 0;
		for (int k = 0; k < nt; k++)
			for (int j = 0; j < t[k].n; j++)
				has |= strcmp(t[k].spec[j].key, key) == 0;
		if (has)
			len += snprintf(b + len, sizeof b - len, " %s", dl_drive_defs[i].name);
	}
	snprintf(b + len, sizeof b - len, "; this run's drive is %s", current_drive ? current_drive->name : "torque");
	return b;
}

int dl_setup_model(const dl_setup *s, dl_params *p, dl_model *m, dl_err *e)
{
	const char *name = s->model ? s->model : "3dof";
	const dl_model_def *def = dl_model_find(name);
	int code;

	if (!def)
		return dl_err_set(e, DL_EUSAGE, "--model %s: unknown model (2dof, 3dof)", name);
	dl_param_table t[3] = {{dl_model_param_spec, dl_model_nparams}};
	int nt = 1 + (s->drive ? dl_drive_param_tables(s->drive, t + 1) : 0);
	if ((code = dl_params_init_tables(p, t, nt, e)) != DL_OK)
		return code;
	current_drive = s->drive;
	p->hint = drive_hint;
	for (int i = 0; i < s->npfile; i++)
		if ((code = dl_params_load(p, s->pfile[i], e)) != DL_OK)
			goto fail;
	for (int i = 0; i < s->nset; i++)
		if ((code = dl_params_set_arg(p, s->set[i], e)) != DL_OK)
			goto fail;
	if ((code = dl_model_init(m, def, p, e)) != DL_OK)
		goto fail;
	return DL_OK;
fail:
	dl_params_free(p);
	return code;
}

void dl_setup_write_header(dl_writer *w, const dl_params *p, const dl_model *m)
{
	char b[64];
	dl_writer_meta(w, "model", "%s", m->def->name);
	for (int i = 0; i < p->n; i++) {
		if (dl_drive_owner(p->spec[i].key))
			continue;  /* the drive's header writes its keys, resolved (lib/drive.c) */
		if (isnan(p->val[i]))
			snprintf(b, sizeof b, "derived");
		else
			snprintf(b, sizeof b, "%.17g", p->val[i]);
		dl_writer_meta(w, p->spec[i].key, "%s", b);
	}
	dl_writer_comment(w, "derived: m = %.10g kg, mL = %.10g kg, Js = %.10g kg m^2, JL = %.10g kg m^2, Is = %.10g kg m^2",
	                  m->p.m, m->p.mL, m->p.Js, m->p.JL, m->p.Is);
	dl_writer_comment(w, "derived: kt = %.10g N m/rad, cL = %.10g N s/m, m_delta = %.10g kg m^2, T_Lc = %.10g N m",
	                  m->p.kt, m->p.cL, m->p.mdelta, m->p.TLc);
	dl_writer_meta_double(w, "derived.kt", m->p.kt);
	dl_writer_meta_double(w, "derived.m_delta", m->p.mdelta);
	dl_writer_meta_double(w, "derived.J_rigid", dl_model_rigid_inertia(m));
}
