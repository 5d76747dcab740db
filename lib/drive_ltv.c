/* drive_ltv.c: see drive_ltv.h. */
#include "drive_ltv.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hill.h"
#include "num.h"
#include "orbit.h"

const char *const dl_drive_about_names[] = {"steady", "orbit", NULL};
const char *const dl_drive_solver_names[] = {"floquet", "hill", NULL};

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
		info->orbit_iterations = orbit.iterations;
		info->orbit_residual = orbit.residual;
		info->max_eq_residual = d.worst_resid;
	}
out:
	dl_orbit_free(&orbit);
	return code;
}

double dl_drive_input_damping(const dl_drive *d)
{
	return d->def->motor ? d->kt * d->kb / d->Ra + d->bm : 0;
}

double dl_drive_input_ref(const dl_drive *d, double Tm, double Omega)
{
	return d->def->motor ? d->Ra * (Tm + dl_drive_input_damping(d) * Omega) / d->kt : Tm;
}

int dl_drive_ltv_input(const dl_drive *d, dl_ltv *L, dl_err *e)
{
	int n = L->n, code, motor = d->def->id == DL_DRIVE_DC;
	double B0[DL_LTV_MAXDOF] = {0}, cm = dl_drive_input_damping(d);
	if (d->def->id != DL_DRIVE_TORQUE && !motor)
		return dl_err_set(e, DL_EUSAGE, "drive %s: the periodic model takes the input of drive torque or dc",
		                  d->def->name);
	if (motor && d->La > 0)
		return dl_err_set(e, DL_EUSAGE, "motor_La = %g: the periodic model takes the quasi-static motor (eq. 7.16, "
		                  "motor_La = 0); the armature current would be a state of its own", d->La);
	if ((code = dl_ltv_set_inputs(L, 1, motor ? "N.m/V" : "1", e)) != DL_OK)
		return code;
	B0[0] = motor ? d->kt / d->Ra : 1;  /* the input acts on phi, the first coordinate of every model */
	dl_ltv_input_const(L, B0);
	if (motor) {
		/* C_11 += c_m in every sample and in the mean of the Fourier form */
		for (int j = 0; L->s && j < L->ns; j++)
			L->s[(size_t)j * DL_LTV_NENT(n) + DL_LTV_OFF(DL_LTV_C, n)] += cm;
		if (L->order >= 0)
			L->cc[DL_LTV_OFF(DL_LTV_C, n)] += cm;
	}
	return DL_OK;
}

void dl_drive_modes_opts_default(dl_drive_modes_opts *o)
{
	memset(o, 0, sizeof *o);
	o->samples = 64;
	o->order = 16;
	o->H = 8;
	dl_floquet_opts_default(&o->fo);
}

void dl_drive_modes_header(dl_writer *w, const dl_drive_modes_opts *o)
{
	dl_writer_meta(w, "about", "%s", dl_drive_about_names[o->about_orbit]);
	dl_writer_meta(w, "solver", "%s", dl_drive_solver_names[o->hill]);
	if (o->hill)
		dl_writer_meta(w, "harmonics", "%d", o->H);
	else {
		dl_writer_meta(w, "scheme", "%s", dl_floquet_scheme_name(o->fo.scheme));
		dl_writer_meta_double(w, "rtol", o->fo.scheme == DL_FLOQ_CVODE ? o->fo.rtol : o->fo.tol);
	}
	dl_writer_meta(w, "samples", "%d", o->samples);
	dl_writer_meta(w, "order", "%d", o->order < 0 ? o->samples / 2 : o->order);
}

static int modes_alloc(dl_drive_modes *r, int count, dl_err *e)
{
	if (!(r->mode = malloc((count > 0 ? count : 1) * sizeof *r->mode)))
		return dl_err_set(e, DL_ENOMEM, "out of memory for %d modes", count);
	r->count = count;
	return DL_OK;
}

static int floquet_modes(const dl_ltv *L, const dl_floquet_opts *fo, dl_drive_modes *r, dl_err *e)
{
	dl_floquet F;
	dl_floquet_opts o = *fo;
	int code;
	if (o.nsamp == 0)
		o.nsamp = dl_floquet_mode_samples(L->omega, DL_FLOQUET_F_MAX_HZ);
	code = dl_floquet_compute(L, &o, &F, e);
	r->secs_integ = F.secs_integ;
	r->secs_eig = F.secs_eig;
	if (code == DL_OK && (code = modes_alloc(r, F.n2, e)) == DL_OK)
		for (int k = 0; k < F.n2; k++)
			r->mode[k] = (dl_natmode){F.lambda[k], cabs(F.mu[k]), F.dominance[k]};
	dl_floquet_free(&F);
	return code;
}

static int hill_modes(const dl_ltv *L, int H, dl_drive_modes *r, dl_err *e)
{
	dl_hill R;
	dl_hill_opts ho = {H, 0};
	double T = dl_ltv_period(L), t0 = dl_now();
	int code = dl_hill_compute(L, &ho, &R, e);
	r->secs_eig = dl_now() - t0;
	if (code == DL_OK && (code = modes_alloc(r, R.nphys, e)) == DL_OK)
		for (int k = 0; k < R.nphys; k++) {
			double complex lam = R.lambda[R.phys[k]];
			r->mode[k] = (dl_natmode){lam, exp(creal(lam) * T), R.central[R.phys[k]]};
		}
	dl_hill_free(&R);
	return code;
}

int dl_drive_modes_at(const dl_model *m, double Omega, const dl_drive_modes_opts *o, dl_drive_modes *r, dl_err *e)
{
	dl_ltv L;
	double t0 = dl_now();
	int code;

	memset(r, 0, sizeof *r);
	if ((code = dl_drive_ltv(m, Omega, NAN, o->about_orbit, o->samples, &L, NULL, e)) == DL_OK &&
	    (code = dl_ltv_fourier(&L, o->order, e)) == DL_OK) {
		r->secs_build = dl_now() - t0;
		code = o->hill ? hill_modes(&L, o->H, r, e) : floquet_modes(&L, &o->fo, r, e);
	}
	dl_ltv_free(&L);
	return code;
}

void dl_drive_modes_free(dl_drive_modes *r)
{
	free(r->mode);
	r->mode = NULL;
	r->count = 0;
}
