/* drive_ltv.c: see drive_ltv.h. */
#include "drive_ltv.h"

#include <math.h>
#include <string.h>

#include "orbit.h"

typedef struct {
	const dl_model *m;
	double Omega, Tm;
	const dl_orbit *orbit;   /* NULL: about the steady spin */
	double worst_resid;
} drive;

static void drive_fn(double t, double *M, double *C, double *K, double *f, void *user)
{
	drive *d = user;
	if (d->orbit) {
		/* dl_ltv_sample_fn calls at t_j = j T / ns, the orbit's own samples */
		int j = (int)lround(t / d->orbit->T * d->orbit->ns) % d->orbit->ns;
		double r;
		dl_orbit_ltv(d->m, d->orbit, j, M, C, K, &r);
		d->worst_resid = fmax(d->worst_resid, r);
		for (int i = 0; i < d->orbit->n; i++)
			f[i] = 0;  /* the orbit is a solution: no forcing */
		return;
	}
	dl_model_ltv(d->m, d->Omega, d->Tm, t, M, C, K, f);
}

int dl_drive_ltv(const dl_model *m, double Omega, double Tm, int about_orbit, int ns, dl_ltv *L,
                 dl_drive_ltv_info *info, dl_err *e)
{
	drive d = {m, Omega, isnan(Tm) ? m->p.Dg * Omega - m->p.TLc : Tm, NULL, 0};
	dl_orbit orbit = {0};
	int code;

	memset(L, 0, sizeof *L);
	if (about_orbit) {
		if (!isnan(Tm))
			return dl_err_set(e, DL_EUSAGE, "about the orbit the torque is found, not given (drop --torque)");
		if ((code = dl_orbit_find(m, Omega, ns, &orbit, e)) != DL_OK)
			return code;
		d.orbit = &orbit;
		d.Tm = orbit.Tm;
	}
	if ((code = dl_ltv_init(L, m->def->ndof, 2 * Omega, e)) != DL_OK ||
	    (code = dl_ltv_alloc_samples(L, ns, e)) != DL_OK)
		goto out;
	dl_ltv_set_units(L, "kg.m^2", "N.m.s/rad", "N.m/rad", "N.m");
	dl_ltv_sample_fn(L, drive_fn, &d);
	if (info) {
		info->Tm = d.Tm;
		info->about_orbit = about_orbit;
		info->orbit_iterations = orbit.iterations;
		info->orbit_residual = orbit.residual;
		info->max_eq_residual = d.worst_resid;
	}
out:
	dl_orbit_free(&orbit);
	return code;
}
