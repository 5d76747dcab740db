/* drive.c: see drive.h. */
#include "drive.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define INF INFINITY

const dl_drive_def dl_drive_defs[DL_NDRIVES] = {
	{DL_DRIVE_TORQUE, "torque", "constant torque (--torque, --accel)", 0, 0, "N*m", 0},
	{DL_DRIVE_DC, "dc", "DC motor at a constant supply voltage (--voltage)", 1, 0, "V", 0},
	{DL_DRIVE_PID, "pid", "PID I/II on the speed error, torque out", 0, 1, "N*m", 0},
	{DL_DRIVE_PID_DC, "pid-dc", "PID I/II on the speed error, motor voltage out", 1, 1, "V", 0},
	{DL_DRIVE_SMC, "smc", "sliding mode / LQR of smc-design (--design), torque out", 0, 0, "N*m", 1},
	{DL_DRIVE_SMC_DC, "smc-dc", "sliding mode / LQR of smc-design (--design), motor voltage out", 1, 0, "V", 1},
};

const dl_drive_def *dl_drive_find(const char *name)
{
	for (int i = 0; i < DL_NDRIVES; i++)
		if (strcmp(dl_drive_defs[i].name, name) == 0)
			return &dl_drive_defs[i];
	return NULL;
}

const char *dl_drive_names(void) { return "torque, dc, pid, pid-dc, smc, smc-dc"; }

/* Seed Table 7.1 as docs/model.md reads it.  As printed k_t / k_b = 1000:
 * in SI a motor has k_t = k_b, so this motor delivers 1000 times the
 * electrical power it converts (docs/drives.md; datasets/params/motor-si.par
 * is the consistent alternative). */
static const dl_param_spec motor_spec[] = {
	{"motor_kt", 22.7, 0, INF, DL_P_GT, "N m/A", "motor torque constant (Table 7.1)"},
	{"motor_kb", 0.0227, 0, INF, 0, "V s/rad", "motor back-EMF constant (Table 7.1)"},
	{"motor_Ra", 0.87, 0, INF, DL_P_GT, "ohm", "armature resistance (Table 7.1)"},
	{"motor_La", 0, 0, INF, 0, "H", "armature inductance (0: quasi-static, eq. 7.16; Table 7.1's 27.6 has no clear unit)"},
	{"motor_Ka", 4, 0, INF, DL_P_GT, "V/(rad/s)", "amplifier gain from the PID output to the voltage (Table 7.1)"},
	{"motor_J", 0, 0, INF, 0, "kg m^2", "rotor inertia, added to the input shaft (not in Table 7.1)"},
	{"motor_b", 0, 0, INF, 0, "N m s/rad", "rotor viscous friction (not in Table 7.1)"},
	{"Vmax", 48, 0, INF, DL_P_GT, "V", "supply voltage limit: |V| <= Vmax"},
};

static const dl_param_spec pid_spec[] = {
	{"Kp", NAN, 0, INF, DL_P_OPTIONAL, "N m s/rad", "proportional gain on e1 (default: the rule, drive.h)"},
	{"Ki", NAN, 0, INF, DL_P_OPTIONAL, "N m/rad", "integral gain on e1 (default: the rule)"},
	{"Kd", 0, 0, INF, 0, "N m s^2/rad", "derivative gain on e1 (filtered)"},
	{"Kp2", 0, -INF, INF, 0, "N m/rad", "PID II: proportional gain on e2 = delta0 - delta"},
	{"Ki2", 0, -INF, INF, 0, "N m/(rad s)", "PID II: integral gain on e2"},
	{"Kd2", 0, -INF, INF, 0, "N m s/rad", "PID II: derivative gain on e2 (exact)"},
	{"Tmax", INF, 0, INF, DL_P_GT, "N m", "pid: torque limit |Tm| <= Tmax (inf: none)"},
	{"pid_Tf", 1 / (2 * M_PI * 10), 0, INF, DL_P_GT, "s", "time constant of the derivative filter (10 Hz)"},
	{"pid_fc", 1, 0, INF, DL_P_GT, "Hz", "gain rule: closed-loop bandwidth f_c"},
	{"pid_zeta", 1, 0, INF, DL_P_GT, "", "gain rule: damping ratio"},
};

const dl_param_table dl_drive_motor_params = {motor_spec, sizeof motor_spec / sizeof motor_spec[0]};
const dl_param_table dl_drive_pid_params = {pid_spec, sizeof pid_spec / sizeof pid_spec[0]};

int dl_drive_param_tables(const dl_drive_def *d, dl_param_table *t)
{
	int n = 0;
	if (d->motor)
		t[n++] = dl_drive_motor_params;
	if (d->pid)
		t[n++] = dl_drive_pid_params;
	return n;
}

static int in_table(const dl_param_table *t, const char *key)
{
	for (int i = 0; i < t->n; i++)
		if (strcmp(t->spec[i].key, key) == 0)
			return 1;
	return 0;
}

const dl_drive_def *dl_drive_owner(const char *key)
{
	for (int i = 0; i < DL_NDRIVES; i++) {
		const dl_drive_def *d = &dl_drive_defs[i];
		if ((d->motor && in_table(&dl_drive_motor_params, key)) || (d->pid && in_table(&dl_drive_pid_params, key)))
			return d;
	}
	return NULL;
}

/* Where each key's value goes in dl_drive. */
typedef struct {
	const char *key;
	size_t off;
} field;

static const field motor_fields[] = {
	{"motor_kt", offsetof(dl_drive, kt)}, {"motor_kb", offsetof(dl_drive, kb)}, {"motor_Ra", offsetof(dl_drive, Ra)},
	{"motor_La", offsetof(dl_drive, La)}, {"motor_Ka", offsetof(dl_drive, Ka)}, {"motor_J", offsetof(dl_drive, Jm)},
	{"motor_b", offsetof(dl_drive, bm)},  {"Vmax", offsetof(dl_drive, Vmax)},
};
static const field pid_fields[] = {
	{"Kp", offsetof(dl_drive, Kp)},         {"Ki", offsetof(dl_drive, Ki)},       {"Kd", offsetof(dl_drive, Kd)},
	{"Kp2", offsetof(dl_drive, Kp2)},       {"Ki2", offsetof(dl_drive, Ki2)},     {"Kd2", offsetof(dl_drive, Kd2)},
	{"Tmax", offsetof(dl_drive, Tmax)},     {"pid_Tf", offsetof(dl_drive, Tf)},   {"pid_fc", offsetof(dl_drive, fc)},
	{"pid_zeta", offsetof(dl_drive, zeta)},
};

static void get(dl_drive *d, const dl_params *p, const field *f, int n)
{
	for (int i = 0; i < n; i++)
		*(double *)((char *)d + f[i].off) = dl_params_get(p, f[i].key);
}

int dl_drive_init(dl_drive *d, const dl_drive_def *def, const dl_params *p, dl_model *m, double T0, double V,
                  double ref_accel, double ref_max, dl_err *e)
{
	memset(d, 0, sizeof *d);
	d->def = def;
	d->T0 = T0;
	d->V = V;
	d->ref_accel = ref_accel;
	d->ref_max = ref_max;
	d->x = (dl_drive_layout){0, -1, -1, -1, -1, -1};
	if (def->motor) {
		get(d, p, motor_fields, sizeof motor_fields / sizeof motor_fields[0]);
		m->p.J[0] += d->Jm;
		if (def->id == DL_DRIVE_DC && !(fabs(V) <= d->Vmax))
			return dl_err_set(e, DL_EUSAGE, "--voltage %g: above the supply limit Vmax = %g V", V, d->Vmax);
		if (d->La > 0)
			d->x.ia = d->x.nx++;
	}
	if (def->pid) {
		get(d, p, pid_fields, sizeof pid_fields / sizeof pid_fields[0]);
		d->delta0 = m->p.delta0;
		d->delta0_rate = m->p.delta0_rate;
		if ((d->Kp2 != 0 || d->Ki2 != 0 || d->Kd2 != 0) && m->def->ndof != 3)
			return dl_err_set(e, DL_EUSAGE, "PID II (Kp2, Ki2, Kd2) needs the 3-DOF model: the %s model has no "
			                  "lateral motion", m->def->name);
		if (def->id == DL_DRIVE_PID_DC && isfinite(d->Tmax))
			return dl_err_set(e, DL_EUSAGE, "Tmax: drive pid-dc is limited by Vmax, not by a torque limit");
		/* the gain rule on the rigid driveline (drive.h) */
		d->J = dl_model_rigid_inertia(m);
		d->g = def->motor ? d->Ka * d->kt / d->Ra : 1;
		d->c = m->p.Dg + (def->motor ? d->kt * d->kb / d->Ra + d->bm : 0);
		double wc = 2 * M_PI * d->fc;
		if ((d->rule_p = isnan(d->Kp)))
			d->Kp = (2 * d->zeta * wc * d->J - d->c) / d->g;
		if ((d->rule_i = isnan(d->Ki)))
			d->Ki = wc * wc * d->J / d->g;
		if (!(d->Kp >= 0))
			return dl_err_set(e, DL_EUSAGE, "the gain rule gives Kp = %g < 0 (f_c = %g Hz is below what the "
			                  "plant's own damping gives): raise pid_fc or set Kp", d->Kp, d->fc);
		d->x.i1 = d->x.nx++;
		if (d->Kd != 0)  /* the filter is a state only when its output is used */
			d->x.d1 = d->x.nx++;
		d->pid2 = d->Kp2 != 0 || d->Ki2 != 0 || d->Kd2 != 0;
		if (d->Ki2 != 0)
			d->x.i2 = d->x.nx++;
	}
	if (def->smc) {
		d->ndof = m->def->ndof;
		memcpy(d->free, m->def->free, sizeof d->free);
		d->delta0 = m->p.delta0;
		d->delta0_rate = m->p.delta0_rate;
		d->twist0 = m->p.twist0;
		d->Dg = m->p.Dg;
		d->TLc = m->p.TLc;
		d->J = dl_model_rigid_inertia(m);  /* with J_m */
		d->cm = def->motor ? d->kt * d->kb / d->Ra + d->bm : 0;
		d->x.dh = d->x.nx++;
	}
	if (def->id != DL_DRIVE_TORQUE && !(ref_accel >= 0))
		return dl_err_set(e, DL_EUSAGE, "--ref-accel %g: must be >= 0", ref_accel);
	return DL_OK;
}

static double omega_ref(const dl_drive *d, double t) { return fmin(d->ref_start + d->ref_accel * t, d->ref_max); }

/* phi_ref = int_0^t Omega_ref and Omega_ref' */
static double phi_ref(const dl_drive *d, double t)
{
	double a = d->ref_accel, W0 = d->ref_start, th = a > 0 ? (d->ref_max - W0) / a : INF;  /* the ramp ends at th */
	return t <= th ? W0 * t + 0.5 * a * t * t : W0 * th + 0.5 * a * th * th + d->ref_max * (t - th);
}
static double accel_ref(const dl_drive *d, double t) { return omega_ref(d, t) < d->ref_max ? d->ref_accel : 0; }

int dl_drive_set_law(dl_drive *d, const dl_smc_law *law, const char *name, dl_err *e)
{
	const char *want = d->def->motor ? "dc" : "torque";
	if (!d->def->smc)
		return dl_err_set(e, DL_EUSAGE, "--design goes with --drive smc or smc-dc, not --drive %s", d->def->name);
	if (law->n != d->ndof)
		return dl_err_set(e, DL_EDATA, "%s: a design for %d dofs (model %s), this run's model has %d", name, law->n,
		                  law->model, d->ndof);
	if (strcmp(law->drive, want) != 0)
		return dl_err_set(e, DL_EDATA, "%s: designed for the input of drive '%s', --drive %s needs a design made "
		                  "with linearize --drive %s", name, law->drive, d->def->name, want);
	d->law = *law;
	d->have_law = 1;
	return DL_OK;
}

void dl_drive_x0(const dl_drive *d, const dl_model *m, const double *qd, double *x)
{
	(void)m;
	if (d->x.i1 >= 0)
		x[d->x.i1] = 0;
	if (d->x.i2 >= 0)
		x[d->x.i2] = 0;
	if (d->x.d1 >= 0)
		x[d->x.d1] = omega_ref(d, 0) - qd[0];  /* filter at rest on e1(0): no derivative kick */
	if (d->x.dh >= 0)
		x[d->x.dh] = d->law.delta_hat0;
	if (d->x.ia >= 0) {
		/* quasi-static current at the start: for constant V, (V - kb dphi)/Ra */
		double V = d->def->id == DL_DRIVE_DC ? d->V : 0;
		x[d->x.ia] = (V - d->kb * qd[0]) / d->Ra;
	}
}

/* The PID's signals at one instant. */
typedef struct {
	double e1, D1, e2, de2;
	double u;       /* output before saturation: N m (pid) or V / Ka (pid-dc) */
	double gI;      /* Ki e1 + Ki2 e2: the integrals' push */
} pid_sig;

static void pid_eval(const dl_drive *d, double t, const double *z, const double *zd, const double *x, pid_sig *s)
{
	s->e1 = omega_ref(d, t) - zd[DL_Z_PHI];
	s->D1 = d->x.d1 >= 0 ? (s->e1 - x[d->x.d1]) / d->Tf : 0;
	s->e2 = s->de2 = 0;
	if (d->pid2) {
		s->e2 = d->delta0 + d->delta0_rate * t - z[DL_Z_DELTA];
		s->de2 = d->delta0_rate - zd[DL_Z_DELTA];
	}
	s->u = d->Kp * s->e1 + d->Ki * x[d->x.i1] + d->Kd * s->D1 + d->Kp2 * s->e2 + d->Kd2 * s->de2;
	if (d->x.i2 >= 0)
		s->u += d->Ki2 * x[d->x.i2];
	s->gI = d->Ki * s->e1 + d->Ki2 * s->e2;
}

/* The sliding-mode law's signals at one instant. */
typedef struct {
	double s, eta;      /* s = S x, the adaptive bound */
	double u;           /* -lambda s - k sat(s/eps), sat taken as s/eps (the layer's formula) or held by mode */
	double dhat_rate;   /* the bound's rate outside the layer */
	double u0;          /* the reference's input: torque [N m] or V0 [V] */
} smc_sig;

static void smc_eval(const dl_drive *d, const dl_drive_mode *mode, double t, const double *z, const double *zd,
                     const double *x, smc_sig *g)
{
	double X[2 * DL_LTV_MAXDOF], W = omega_ref(d, t);
	dl_smc_law_out lo;
	int n = d->ndof;
	for (int i = 0; i < n; i++) {
		int c = d->free[i];
		double q0 = c == DL_Z_PHI ? phi_ref(d, t) : c == DL_Z_DELTA ? d->delta0 + d->delta0_rate * t : d->twist0;
		double v0 = c == DL_Z_PHI ? W : c == DL_Z_DELTA ? d->delta0_rate : 0;
		X[i] = z[c] - q0;
		X[n + i] = zd[c] - v0;
	}
	dl_smc_law_eval(&d->law, X, x[d->x.dh], mode->layer, &lo);
	g->s = lo.s;
	g->eta = lo.eta;
	g->u = lo.u;
	g->dhat_rate = lo.dhat_rate;
	g->u0 = d->Dg * W - d->TLc + d->J * accel_ref(d, t);
	if (d->def->motor)
		g->u0 = d->Ra * (g->u0 + d->cm * W) / d->kt;
}

/* The output limit in the units of u: Tmax (pid), Vmax / Ka (pid-dc). */
static double u_limit(const dl_drive *d)
{
	return d->def->id == DL_DRIVE_PID_DC ? d->Vmax / d->Ka : d->Tmax;
}

void dl_drive_eval(const dl_drive *d, const dl_drive_mode *mode, double t, const double *z, const double *zd,
                   const double *x, dl_drive_out *o, double *xdot)
{
	const int id = d->def->id;
	double dphi = zd[DL_Z_PHI];
	memset(o, 0, sizeof *o);
	if (id == DL_DRIVE_TORQUE) {
		o->Tm = o->u = d->T0;
		return;
	}
	o->Omega_ref = omega_ref(d, t);
	o->err = o->Omega_ref - dphi;
	if (d->def->smc) {
		smc_sig g;
		smc_eval(d, mode, t, z, zd, x, &g);
		o->s = g.s;
		o->eta = g.eta;
		o->u = g.u0 + g.u;
		if (xdot)  /* the bound grows outside the layer, frozen while the voltage is held at a limit */
			xdot[d->x.dh] = mode->sat ? 0 : g.dhat_rate;
		if (!d->def->motor) {
			o->Tm = o->u;
			return;
		}
		o->Va = mode->sat ? mode->sat * d->Vmax : o->u;
	} else if (d->def->pid) {
		pid_sig s;
		double out;
		pid_eval(d, t, z, zd, x, &s);
		out = mode->sat ? mode->sat * u_limit(d) : s.u;
		if (xdot) {
			xdot[d->x.i1] = mode->clamp ? 0 : s.e1;
			if (d->x.d1 >= 0)
				xdot[d->x.d1] = s.D1;
			if (d->x.i2 >= 0)
				xdot[d->x.i2] = mode->clamp ? 0 : s.e2;
		}
		if (id == DL_DRIVE_PID) {
			o->Tm = out;
			o->u = s.u;
			return;
		}
		o->u = d->Ka * s.u;
		o->Va = d->Ka * out;
	} else {
		o->Va = o->u = d->V;
	}
	/* the motor */
	if (d->x.ia >= 0) {
		o->ia = x[d->x.ia];
		if (xdot)
			xdot[d->x.ia] = (o->Va - d->Ra * o->ia - d->kb * dphi) / d->La;
	} else {
		o->ia = (o->Va - d->kb * dphi) / d->Ra;
	}
	o->Tm = d->kt * o->ia - d->bm * dphi;
	o->Pel = o->Va * o->ia;
	o->Pcu = d->Ra * o->ia * o->ia;
	o->Pmech = o->Tm * dphi;
}

int dl_drive_nroots(const dl_drive *d)
{
	if (d->def->smc)
		return d->def->motor ? 4 : 2;
	return d->def->pid && isfinite(u_limit(d)) ? 3 : 0;
}

void dl_drive_roots(const dl_drive *d, const dl_drive_mode *mode, double t, const double *z, const double *zd,
                    const double *x, double *g)
{
	pid_sig s;
	double lim = u_limit(d);
	if (d->def->smc) {
		/* the layer's edges and the voltage limits, from the law's in-layer formula:
		 * held modes would make them constants */
		const dl_drive_mode in = {0, 0, 0};
		smc_sig q;
		smc_eval(d, &in, t, z, zd, x, &q);
		g[0] = q.s - d->law.eps;
		g[1] = q.s + d->law.eps;
		if (d->def->motor) {
			smc_eval(d, mode ? mode : &in, t, z, zd, x, &q);
			g[2] = q.u0 + q.u - d->Vmax;
			g[3] = q.u0 + q.u + d->Vmax;
		}
		return;
	}
	pid_eval(d, t, z, zd, x, &s);
	g[0] = s.u - lim;
	g[1] = s.u + lim;
	/* the clamp's switch matters only while saturated: elsewhere a constant,
	 * or every zero crossing of a settled error would restart the run */
	g[2] = mode && mode->sat ? s.gI : 1;
}

/* Which side of the band gneg <= 0 <= ... : +1 above (g_hi = value - hi >
 * 0), -1 below (g_lo = value + lo < 0), 0 within.  At a switch g is zero
 * to rounding: the crossing direction decides. */
static int band(double g_hi, double g_lo, int dir_hi, int dir_lo)
{
	if (dir_hi)
		return dir_hi > 0 ? 1 : 0;
	if (dir_lo)
		return dir_lo < 0 ? -1 : 0;
	return g_hi > 0 ? 1 : g_lo < 0 ? -1 : 0;
}

void dl_drive_mode_at(const dl_drive *d, double t, const double *z, const double *zd, const double *x,
                      const int *dir, dl_drive_mode *mode)
{
	double g[3];
	int sgnI;
	const dl_drive_mode saturated = {1, 0, 0};  /* so that g[2] is the integrals' push */
	mode->sat = mode->clamp = mode->layer = 0;
	if (dl_drive_nroots(d) == 0)
		return;
	if (d->def->smc) {
		double h[4];
		dl_drive_roots(d, NULL, t, z, zd, x, h);
		mode->layer = band(h[0], h[1], dir ? dir[0] : 0, dir ? dir[1] : 0);
		if (d->def->motor) {
			const dl_drive_mode lay = {0, 0, mode->layer};
			dl_drive_roots(d, &lay, t, z, zd, x, h);
			mode->sat = band(h[2], h[3], dir ? dir[2] : 0, dir ? dir[3] : 0);
		}
		return;
	}
	dl_drive_roots(d, &saturated, t, z, zd, x, g);
	mode->sat = band(g[0], g[1], dir ? dir[0] : 0, dir ? dir[1] : 0);
	sgnI = dir && dir[2] ? dir[2] : (g[2] > 0) - (g[2] < 0);
	mode->clamp = mode->sat != 0 && mode->sat * sgnI > 0;
}

void dl_drive_header(dl_writer *w, const dl_drive *d)
{
	dl_writer_meta(w, "drive", "%s", d->def->name);
	if (d->def->id == DL_DRIVE_TORQUE)
		return;
	if (d->def->id == DL_DRIVE_DC && isnan(d->V))
		dl_writer_meta(w, "voltage", "%s", "not fixed: the quantity sought (critical-angle --for voltage)");
	else if (d->def->id == DL_DRIVE_DC)
		dl_writer_meta_double(w, "voltage", d->V);
	if (d->def->motor) {
		dl_writer_meta_double(w, "motor_kt", d->kt);
		dl_writer_meta_double(w, "motor_kb", d->kb);
		dl_writer_meta_double(w, "motor_Ra", d->Ra);
		dl_writer_meta_double(w, "motor_La", d->La);
		dl_writer_meta_double(w, "motor_Ka", d->Ka);
		dl_writer_meta_double(w, "motor_J", d->Jm);
		dl_writer_meta_double(w, "motor_b", d->bm);
		dl_writer_meta_double(w, "Vmax", d->Vmax);
		dl_writer_meta(w, "motor_model", "%s", d->La > 0 ? "armature equation (eq. 7.1)" : "quasi-static (eq. 7.16)");
		dl_writer_comment(w, "motor power: kt/kb = %.6g (1 for an SI-consistent motor)", d->kb > 0 ? d->kt / d->kb : INF);
	}
	dl_writer_meta_double(w, "ref_accel", d->ref_accel);
	if (d->ref_start != 0)
		dl_writer_meta_double(w, "ref_start", d->ref_start);
	dl_writer_meta_double(w, "ref_max", d->ref_max);
	if (d->def->smc) {
		const dl_smc_law *L = &d->law;
		dl_writer_meta_double(w, "smc.design_Omega", L->Omega);
		dl_writer_meta_double(w, "smc.alpha1", L->alpha1);
		dl_writer_meta_double(w, "smc.alpha2", L->alpha2);
		dl_writer_meta_double(w, "smc.L", L->L);
		dl_writer_meta_double(w, "smc.sigma", L->sigma);
		dl_writer_meta_double(w, "smc.eps", L->eps);
		dl_writer_meta_double(w, "smc.gamma", L->gamma);
		dl_writer_meta_double(w, "smc.delta_hat0", L->delta_hat0);
		dl_writer_meta(w, "smc.law", "%s", d->def->motor
		               ? "V = sat(V0 + u, Vmax), V0 = Ra (u0 + c_m Omega_ref)/kt, u = -lambda s - k sat(s/eps)"
		               : "Tm = u0 + u, u0 = Dg Omega_ref - T_Lc + J_rigid Omega_ref', u = -lambda s - k sat(s/eps)");
		dl_writer_meta_double(w, "smc.lambda", L->lambda);
		return;
	}
	if (!d->def->pid)
		return;
	dl_writer_meta_double(w, "Kp", d->Kp);
	dl_writer_meta_double(w, "Ki", d->Ki);
	dl_writer_meta_double(w, "Kd", d->Kd);
	dl_writer_meta_double(w, "pid_Tf", d->Tf);
	dl_writer_meta_double(w, "pid_fc", d->fc);
	dl_writer_meta_double(w, "pid_zeta", d->zeta);
	dl_writer_meta_double(w, "Kp2", d->Kp2);
	dl_writer_meta_double(w, "Ki2", d->Ki2);
	dl_writer_meta_double(w, "Kd2", d->Kd2);
	if (d->def->id == DL_DRIVE_PID)
		dl_writer_meta_double(w, "Tmax", d->Tmax);
	dl_writer_meta(w, "pid_structure", "%s", d->pid2 ? "II (speed and misalignment errors, eq. 6.2)" : "I (speed error, eq. 6.1)");
	dl_writer_comment(w, "gain rule (rigid line J w' = g u - c w, both poles at -2 pi f_c, zeta): J = %.10g kg m^2, "
	                  "g = %.10g, c = %.10g N m s/rad, f_c = %g Hz, zeta = %g: Kp %s, Ki %s",
	                  d->J, d->g, d->c, d->fc, d->zeta, d->rule_p ? "from the rule" : "given",
	                  d->rule_i ? "from the rule" : "given");
	dl_writer_meta(w, "anti_windup", "%s", "clamping: integrals held while saturated and pushed further");
}
