/* sim.c: see sim.h. */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct {
	const dl_model *m;
	dl_state_map map;
	double Tm;                /* constant-torque drive */
	const dl_drive *drive;    /* NULL: the constant Tm */
	dl_drive_mode mode;       /* the drive's hybrid mode, changed at switches only */
} rhs_ctx;

/* The drive at (t, q, qd, x): its torque, and the drive states' rates into
 * xdot (may be NULL); out may be NULL. */
static double drive_torque(const rhs_ctx *c, double t, const double *q, const double *qd, const double *x,
                           dl_drive_out *out, double *xdot)
{
	double z[3], zd[3];
	dl_drive_out o;
	if (!c->drive)
		return c->Tm;
	if (c->drive->pid2 || c->drive->def->smc) {
		dl_model_full(c->m, t, q, qd, z, zd);
	} else {  /* only the input speed is used: skip the full coordinates */
		z[DL_Z_PHI] = q[0];
		zd[DL_Z_PHI] = qd[0];
		z[DL_Z_DELTA] = zd[DL_Z_DELTA] = z[DL_Z_TWIST] = zd[DL_Z_TWIST] = 0;
	}
	dl_drive_eval(c->drive, &c->mode, t, z, zd, x, out ? out : &o, xdot);
	return (out ? out : &o)->Tm;
}

/* delta within (-90, 90) degrees by this margin [rad]: the mass matrix is
 * singular at 90 degrees, where the Cardan joint locks. */
#define DELTA_MARGIN 1e-6

static int rhs(double t, const double *u, double *udot, void *user)
{
	rhs_ctx *c = user;
	int n = c->map.n;
	double q[DL_MAX_DOF], qd[DL_MAX_DOF];
	dl_state_unpack(&c->map, t, u, q, qd);
	if (c->map.idelta >= 0 && !(fabs(q[c->map.idelta]) < 0.5 * M_PI - DELTA_MARGIN))
		return 1;  /* delta left (-90, 90) degrees: ask for a smaller step */
	/* d(q_h)/dt = u's velocity part; d(delta_h')/dt = delta'' (linear drift of delta0) */
	memcpy(udot, u + n, n * sizeof *u);
	double Tm = drive_torque(c, t, q, qd, u + 2 * n, NULL, udot + 2 * n);
	return dl_model_accel(c->m, t, q, qd, Tm, udot + n, NULL) == 0 ? 0 : 1;
}

static int roots(double t, const double *u, double *g, void *user)
{
	rhs_ctx *c = user;
	double q[DL_MAX_DOF], qd[DL_MAX_DOF], z[3], zd[3];
	dl_state_unpack(&c->map, t, u, q, qd);
	dl_model_full(c->m, t, q, qd, z, zd);
	dl_drive_roots(c->drive, &c->mode, t, z, zd, u + 2 * c->map.n, g);
	return 0;
}

/* The drive's mode after time t (dir: crossing directions at a switch). */
static void set_mode(rhs_ctx *c, double t, const double *u, const int *dir)
{
	double q[DL_MAX_DOF], qd[DL_MAX_DOF], z[3], zd[3];
	dl_state_unpack(&c->map, t, u, q, qd);
	dl_model_full(c->m, t, q, qd, z, zd);
	dl_drive_mode_at(c->drive, t, z, zd, u + 2 * c->map.n, dir, &c->mode);
}

/* A switch this close to the next sample time (relative) is taken as on it. */
#define SWITCH_AT_SAMPLE 1e-13

/* Advance to tout through every switch of the drive on the way: at each,
 * the mode changes and the integrator restarts (its history belongs to the
 * old right-hand side). */
static int advance(dl_integ *I, rhs_ctx *c, int nroots, double tout, double *u, long *nswitch, dl_err *e)
{
	int code, dir[DL_INTEG_MAX_ROOTS];
	double tr;
	if (!nroots)
		return dl_integ_to(I, tout, u, e);
	while ((code = dl_integ_to_event(I, tout, &tr, u, dir, e)) == DL_INTEG_ROOT) {
		set_mode(c, tr, u, dir);
		(*nswitch)++;
		if ((code = dl_integ_reinit(I, tr, u, e)) != DL_OK)
			return code;
		/* a switch on the sample time itself: the state there is the sample
		 * (the integrator cannot start a step of a few ulp) */
		if (tout - tr <= SWITCH_AT_SAMPLE * fmax(1, fabs(tout)))
			return DL_OK;
	}
	return code;
}

void dl_sim_opts_default(dl_sim_opts *o)
{
	memset(o, 0, sizeof *o);
	o->t_end = 60;
	o->rate = 1000;
	o->delta_init = o->twist_init = NAN;
	o->integ.method = DL_CVODE_ADAMS;
	o->integ.rtol = 1e-9;
	o->integ.atol = 1e-13;
	o->integ.erk_table = -1;
}

double dl_sim_torque(const dl_model *m, int have_torque, double torque, double accel, int compensate)
{
	double T0 = have_torque ? torque : accel * dl_model_rigid_inertia(m);
	return compensate ? T0 - m->p.TLc : T0;
}

/* The model's domain along the whole run, before any work: a drifting
 * delta0(t) = delta0 + rate t must stay within [0, 90) degrees. */
static int drift_check(const dl_model *m, double t_end, dl_err *e)
{
	double d0 = m->p.delta0, r = m->p.delta0_rate, t_out;
	if (r == 0)
		return DL_OK;
	t_out = r < 0 ? -d0 / r : (0.5 * M_PI - d0) / r;
	if (t_out < t_end)
		return dl_err_set(e, DL_EDATA, "delta0(t) = delta0 + delta0_rate t leaves [0, 90) deg at t = %.9g s "
		                  "(delta0_deg = %g, delta0_rate_deg = %g, --t-end %g): shorten the run or the drift",
		                  t_out, d0 * 180 / M_PI, r * 180 / M_PI, t_end);
	return DL_OK;
}

int dl_sim_run(const dl_model *m, const dl_sim_opts *o, dl_sim_sink sink, void *user, double *stopped_at,
               dl_integ_stats *st, dl_err *e)
{
	const dl_drive *d = o->drive && o->drive->def->id != DL_DRIVE_TORQUE ? o->drive : NULL;
	rhs_ctx c = {m, {0}, o->Tm, d, {0, 0, 0}};
	double q[DL_MAX_DOF] = {0}, qd[DL_MAX_DOF] = {0}, u[DL_STATE_MAX] = {0}, qdd[DL_MAX_DOF];
	dl_model_aux aux;
	dl_drive_out dout = {0};
	dl_integ *I;
	long N = (long)floor(o->t_end * o->rate * (1 + 1e-12)), nswitch = 0;
	int code = DL_OK, nroots = d ? dl_drive_nroots(d) : 0;

	dl_state_map_init(&c.map, m, d ? d->x.nx : 0);
	if (stopped_at)
		*stopped_at = NAN;
	if ((code = drift_check(m, o->t_end, e)) != DL_OK)
		return code;
	/* initial state: angles, then every shaft turning at speed_init.
	 * phi' = W; with zero twist rate the output turns at W times the
	 * instantaneous ratio at t = 0, which is 1 at phi = 0 for in-phase
	 * yokes.  delta' = 0 (3-DOF), twist' = 0. */
	for (int i = 0; i < c.map.n; i++) {
		int z = m->def->free[i];
		if (z == DL_Z_DELTA)
			q[i] = isnan(o->delta_init) ? m->p.delta0 : o->delta_init;
		else if (z == DL_Z_TWIST)
			q[i] = isnan(o->twist_init) ? m->p.twist0 : o->twist_init;
	}
	qd[0] = o->speed_init;
	if (c.map.idelta >= 0)
		qd[c.map.idelta] = m->p.delta0_rate;  /* delta_h'(0) = 0: delta starts moving with delta0(t) */
	dl_state_pack(&c.map, 0, q, qd, u);
	if (d) {
		dl_drive_x0(d, m, qd, u + 2 * c.map.n);
		if (nroots)
			set_mode(&c, 0, u, NULL);
	}
	I = dl_integ_alloc(c.map.size, rhs, &c, 0.0, u, &o->integ, e);
	if (!I)
		return e ? e->code : DL_ENUM;
	if (nroots && (code = dl_integ_set_roots(I, nroots, roots, e)) != DL_OK)
		goto out;
	for (long i = 0; i <= N; i++) {
		double t = (double)i / o->rate;
		dl_sim_sample smp = {t, q, qd, u + 2 * c.map.n, o->Tm, &aux, d ? &dout : NULL};
		if (i > 0 && (code = advance(I, &c, nroots, t, u, &nswitch, e)) != DL_OK)
			break;
		dl_state_unpack(&c.map, t, u, q, qd);
		smp.Tm = drive_torque(&c, t, q, qd, u + 2 * c.map.n, &dout, NULL);
		if (dl_model_accel(m, t, q, qd, smp.Tm, qdd, &aux) != 0) {
			code = dl_err_set(e, DL_ENUM, "mass matrix not positive definite at t = %.9g s", t);
			break;
		}
		if (sink(&smp, user) != 0) {
			if (stopped_at)
				*stopped_at = t;
			break;
		}
		if (o->progress && i % DL_SIM_PROGRESS_EVERY == 0)
			o->progress(t, o->t_end, o->progress_user);
	}
out:
	if (st) {
		dl_integ_get_stats(I, st);
		st->switches = nswitch;
	}
	dl_integ_free(I);
	return code;
}

const dl_sim_col dl_sim_cols[DL_NCOLS] = {
	[DL_COL_T] = {"t", "s", "time"},
	[DL_COL_PHI] = {"phi", "rad", "input shaft angle"},
	[DL_COL_DPHI] = {"dphi", "rad/s", "input speed"},
	[DL_COL_DELTA] = {"delta", "rad", "misalignment angle, delta0(t) + deltah"},
	[DL_COL_DDELTA] = {"ddelta", "rad/s", "its rate"},
	[DL_COL_TWIST] = {"twist", "rad", "intermediate shaft twist"},
	[DL_COL_DTWIST] = {"dtwist", "rad/s", "its rate"},
	[DL_COL_THL] = {"thetaL", "rad", "output angle"},
	[DL_COL_DTHL] = {"dthetaL", "rad/s", "output speed"},
	[DL_COL_TM] = {"Tm", "N*m", "drive torque on the input shaft"},
	[DL_COL_TL] = {"TL", "N*m", "load torque on the output"},
	[DL_COL_DELTAH] = {"deltah", "rad", "dynamic misalignment delta - delta0(t)"},
	[DL_COL_DELTA0] = {"delta0", "rad", "static misalignment delta0(t)"},
	[DL_COL_KE] = {"T", "J", "kinetic energy"},
	[DL_COL_PE] = {"V", "J", "potential energy"},
	[DL_COL_PIN] = {"Pin", "W", "drive power Tm dphi"},
	[DL_COL_PLOAD] = {"Pload", "W", "load power TL dthetaL"},
	[DL_COL_PDISS] = {"Pdiss", "W", "dissipated power 2 D"},
};

/* After the drive columns, for every drive but the constant torque (whose
 * output keeps the 18 columns it always had).  The voltage is "Va", not
 * "V": V is the potential energy. */
const dl_sim_col dl_sim_drive_cols[DL_NDCOLS] = {
	[DL_DCOL_REF - DL_NCOLS] = {"Omega_ref", "rad/s", "reference speed"},
	[DL_DCOL_ERR - DL_NCOLS] = {"err", "rad/s", "speed error Omega_ref - dphi"},
	[DL_DCOL_VA - DL_NCOLS] = {"Va", "V", "motor voltage (0: no motor)"},
	[DL_DCOL_IA - DL_NCOLS] = {"ia", "A", "armature current (0: no motor)"},
	[DL_DCOL_U - DL_NCOLS] = {"u", "", "controller output before the limit (N*m for pid, V otherwise)"},
	[DL_DCOL_PEL - DL_NCOLS] = {"Pel", "W", "electrical input Va ia"},
	[DL_DCOL_PCU - DL_NCOLS] = {"Pcu", "W", "copper loss Ra ia^2"},
	[DL_DCOL_PMECH - DL_NCOLS] = {"Pmech", "W", "motor's mechanical output Tm dphi"},
	[DL_DCOL_S - DL_NCOLS] = {"s", "", "sliding variable s = S x (smc drives; unit: the input's times s)"},
	[DL_DCOL_ETA - DL_NCOLS] = {"eta", "", "adaptive bound (alpha1 + alpha2 dhat) / L (smc drives; the input's unit)"},
};

static const dl_sim_col *col(int i) { return i < DL_NCOLS ? &dl_sim_cols[i] : &dl_sim_drive_cols[i - DL_NCOLS]; }

int dl_sim_ncols(const dl_sim_opts *o)
{
	if (!o->drive || o->drive->def->id == DL_DRIVE_TORQUE)
		return DL_NCOLS;
	return o->drive->def->smc ? DL_NCOLS_ALL : DL_DCOL_S;
}

void dl_sim_colspec(const dl_sim_opts *o, char *buf)
{
	size_t len = 0;
	buf[0] = '\0';
	for (int i = 0; i < dl_sim_ncols(o); i++) {
		const char *unit = i == DL_DCOL_U || i == DL_DCOL_ETA ? o->drive->def->u_unit
		                 : i == DL_DCOL_S ? (o->drive->def->motor ? "V*s" : "N*m*s") : col(i)->unit;
		len += snprintf(buf + len, DL_SIM_COLSPEC_MAX - len, "%s%s[%s]", i ? " " : "", col(i)->name, unit);
	}
}

int dl_sim_col_index(const char *name)
{
	for (int i = 0; i < DL_NCOLS + DL_NDCOLS; i++)
		if (strcmp(col(i)->name, name) == 0)
			return i;
	return -1;
}

void dl_sim_row(const dl_model *m, const dl_sim_sample *s, double *row)
{
	const dl_model_aux *aux = s->aux;
	double z[3], zd[3], d0 = dl_model_delta_of_t(m, s->t);
	dl_model_full(m, s->t, s->q, s->qd, z, zd);
	row[DL_COL_T] = s->t;
	row[DL_COL_PHI] = z[DL_Z_PHI];
	row[DL_COL_DPHI] = zd[DL_Z_PHI];
	row[DL_COL_DELTA] = z[DL_Z_DELTA];
	row[DL_COL_DDELTA] = zd[DL_Z_DELTA];
	row[DL_COL_TWIST] = z[DL_Z_TWIST];
	row[DL_COL_DTWIST] = zd[DL_Z_TWIST];
	row[DL_COL_THL] = aux->thL;
	row[DL_COL_DTHL] = aux->dthL;
	row[DL_COL_TM] = s->Tm;
	row[DL_COL_TL] = aux->TL;
	row[DL_COL_DELTAH] = z[DL_Z_DELTA] - d0;
	row[DL_COL_DELTA0] = d0;
	row[DL_COL_KE] = aux->T;
	row[DL_COL_PE] = aux->V;
	row[DL_COL_PIN] = aux->Pin;
	row[DL_COL_PLOAD] = aux->Pload;
	row[DL_COL_PDISS] = 2 * aux->D;
	if (s->drive) {
		const dl_drive_out *d = s->drive;
		row[DL_DCOL_REF] = d->Omega_ref;
		row[DL_DCOL_ERR] = d->err;
		row[DL_DCOL_VA] = d->Va;
		row[DL_DCOL_IA] = d->ia;
		row[DL_DCOL_U] = d->u;
		row[DL_DCOL_PEL] = d->Pel;
		row[DL_DCOL_PCU] = d->Pcu;
		row[DL_DCOL_PMECH] = d->Pmech;
		row[DL_DCOL_S] = d->s;
		row[DL_DCOL_ETA] = d->eta;
	}
}
