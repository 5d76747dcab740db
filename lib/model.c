/* model.c: see model.h and docs/model.md.
 *
 * Kinematics, closed forms (c = cos delta, s = sin delta):
 *   G  = phi + atan2((1-c) sin phi cos phi, c cos^2 phi + sin^2 phi)
 *   Dn = 1 - s^2 cos^2 phi
 *   G_phi = c/Dn                G_delta = s sin phi cos phi / Dn
 *   G_phiphi = -c s^2 sin 2phi / Dn^2
 *   G_phidelta = (-s Dn + 2 s c^2 cos^2 phi) / Dn^2
 *   G_deltadelta = c sin phi cos phi (1 + s^2 cos^2 phi) / Dn^2
 * and with v = u - phaseB, u = G + twist:
 *   F  = v + atan2(-(1-c) sin v cos v, cos^2 v + c sin^2 v)
 *   E  = 1 - s^2 sin^2 v
 *   F_v = c/E                   F_delta = -s sin v cos v / E
 *   F_vv = c s^2 sin 2v / E^2
 *   F_vdelta = (-s E + 2 s c^2 sin^2 v) / E^2
 *   F_deltadelta = -c sin v cos v (1 + s^2 sin^2 v) / E^2
 * thL = phaseB + F(v, delta); chain rule through u_phi = G_phi,
 * u_delta = G_delta, u_twist = 1.  (1 - c) is computed as 2 sin^2(delta/2)
 * so that small misalignments keep their digits.
 *
 * dl_kin_eval3() computes the same quantities, and third derivatives, by
 * forward-mode differentiation with order-3 Taylor jets in three variables:
 * an independent implementation that the tests compare with the closed forms.
 */
#include "model.h"

#include <math.h>
#include <string.h>

/* ---- parameters ---- */

#define INF HUGE_VAL
const dl_param_spec dl_model_param_spec[] = {
	{"L", 3.335, 0, INF, DL_P_GT, "m", "segment length"},
	{"D", 0.1443, 0, INF, DL_P_GT, "m", "shaft diameter (solid)"},
	{"rho", 2800, 0, INF, DL_P_GT, "kg/m^3", "density of shafts and disk"},
	{"G", 27e9, 0, INF, DL_P_GT, "Pa", "shear modulus of the intermediate shaft"},
	{"disk_d", 0.65024, 0, INF, DL_P_GT, "m", "load disk diameter"},
	{"disk_t", 0.0254, 0, INF, DL_P_GT, "m", "load disk thickness"},
	{"Dg", 1.81e-2, 0, INF, 0, "N m s/rad", "viscous load coefficient"},
	{"kL", 1e7, 0, INF, DL_P_GT, "N/m", "lateral bearing stiffness"},
	{"cL", NAN, 0, INF, DL_P_OPTIONAL, "N s/m", "lateral bearing damping (default xi*kL)"},
	{"xi", 2e-4, 0, INF, 0, "s", "stiffness-proportional material damping"},
	{"Js", NAN, 0, INF, DL_P_GT | DL_P_OPTIONAL, "kg m^2", "polar inertia of one shaft segment (default rho pi D^4 L/32)"},
	{"JL", NAN, 0, INF, DL_P_GT | DL_P_OPTIONAL, "kg m^2", "polar inertia of the load disk (default mL (d/2)^2 / 2)"},
	{"Is", NAN, 0, INF, DL_P_OPTIONAL, "kg m^2", "transverse inertia of the intermediate shaft (default m (D/2)^2 / 4, the seed's)"},
	{"m", NAN, 0, INF, DL_P_GT | DL_P_OPTIONAL, "kg", "mass of one shaft segment (default rho pi D^2 L / 4)"},
	{"mL", NAN, 0, INF, DL_P_OPTIONAL, "kg", "mass of the load disk (default rho pi d^2 t / 4)"},
	{"kt", NAN, 0, INF, DL_P_GT | DL_P_OPTIONAL, "N m/rad", "torsional stiffness (default G pi D^4 / (32 L))"},
	{"delta0_deg", 10, 0, 90, DL_P_LT, "deg", "static misalignment delta0"},
	{"delta0_rate_deg", 0, -INF, INF, 0, "deg/s", "slow drift of delta0 (delta0(t) = delta0 + rate t)"},
	{"twist0_deg", 0, -90, 90, DL_P_GT | DL_P_LT, "deg", "static twist phi0; constant load T_Lc = -phi0 kt"},
	{"phaseB_deg", 0, -180, 180, DL_P_GT, "deg", "yoke phasing error of joint B (0: in phase)"},
};
const int dl_model_nparams = sizeof dl_model_param_spec / sizeof dl_model_param_spec[0];

const dl_model_def dl_model_defs[] = {
	{"3dof", 3, {DL_Z_PHI, DL_Z_DELTA, DL_Z_TWIST}, {"phi", "delta", "twist"},
	 "input angle, misalignment, twist"},
	{"2dof", 2, {DL_Z_PHI, DL_Z_TWIST, -1}, {"phi", "twist", NULL},
	 "input angle, twist; misalignment prescribed"},
};
const int dl_model_ndefs = sizeof dl_model_defs / sizeof dl_model_defs[0];

const dl_model_def *dl_model_find(const char *name)
{
	for (int i = 0; i < dl_model_ndefs; i++)
		if (strcmp(dl_model_defs[i].name, name) == 0)
			return &dl_model_defs[i];
	return NULL;
}

static double or_default(double given, double derived) { return isnan(given) ? derived : given; }

int dl_model_init(dl_model *m, const dl_model_def *def, const dl_params *pp, dl_err *e)
{
	dl_phys *p = &m->p;
	const double deg = M_PI / 180;
#define P(k) dl_params_get(pp, k)
	memset(m, 0, sizeof *m);
	m->def = def;
	p->L = P("L");
	p->D = P("D");
	p->rho = P("rho");
	p->G = P("G");
	p->disk_d = P("disk_d");
	p->disk_t = P("disk_t");
	p->Dg = P("Dg");
	p->kL = P("kL");
	p->xi = P("xi");
	p->cL = or_default(P("cL"), p->xi * p->kL);
	p->m = or_default(P("m"), p->rho * M_PI * p->D * p->D / 4 * p->L);
	p->mL = or_default(P("mL"), p->rho * M_PI * p->disk_d * p->disk_d / 4 * p->disk_t);
	p->Js = or_default(P("Js"), p->rho * M_PI * pow(p->D, 4) / 32 * p->L);
	p->JL = or_default(P("JL"), 0.5 * p->mL * (p->disk_d / 2) * (p->disk_d / 2));
	p->Is = or_default(P("Is"), p->m * (p->D / 2) * (p->D / 2) / 4);
	p->kt = or_default(P("kt"), p->G * M_PI * pow(p->D, 4) / 32 / p->L);
	p->delta0 = P("delta0_deg") * deg;
	p->delta0_rate = P("delta0_rate_deg") * deg;
	p->twist0 = P("twist0_deg") * deg;
	p->phaseB = P("phaseB_deg") * deg;
#undef P
	p->J[0] = p->Js;
	p->J[1] = p->Js;
	p->J[2] = p->Js + p->JL;
	p->mdelta = (p->m / 4 + p->m + p->mL) * p->L * p->L + p->Is;
	p->TLc = -p->twist0 * p->kt + 0.0;  /* + 0.0: no "-0" in headers */
	if (!(p->mdelta > 0))
		return dl_err_set(e, DL_EDATA, "lateral inertia m_delta = %g must be positive", p->mdelta);
	return DL_OK;
}

double dl_model_rigid_inertia(const dl_model *m) { return m->p.J[0] + m->p.J[1] + m->p.J[2]; }

/* ---- closed-form kinematics ---- */

void dl_kin_eval(const dl_phys *p, const double z[3], dl_kin *k)
{
	const double phi = z[0], delta = z[1], twist = z[2];
	double s = sin(delta), c = cos(delta), sh = sin(0.5 * delta), om = 2 * sh * sh;
	double sp = sin(phi), cp = cos(phi), s2 = s * s;
	double Dn = 1 - s2 * cp * cp, Dn2 = Dn * Dn;
	double G, Gp, Gd, Gpp, Gpd, Gdd;
	double v, sv, cv, E, E2, F, Fv, Fd, Fvv, Fvd, Fdd, u[3];

	memset(k, 0, sizeof *k);
	G = phi + atan2(om * sp * cp, c * cp * cp + sp * sp);
	Gp = c / Dn;
	Gd = s * sp * cp / Dn;
	Gpp = -c * s2 * 2 * sp * cp / Dn2;
	Gpd = (-s * Dn + 2 * s * c * c * cp * cp) / Dn2;
	Gdd = c * sp * cp * (1 + s2 * cp * cp) / Dn2;

	v = G + twist - p->phaseB;
	sv = sin(v);
	cv = cos(v);
	E = 1 - s2 * sv * sv;
	E2 = E * E;
	F = v + atan2(-om * sv * cv, cv * cv + c * sv * sv);
	Fv = c / E;
	Fd = -s * sv * cv / E;
	Fvv = c * s2 * 2 * sv * cv / E2;
	Fvd = (-s * E + 2 * s * c * c * sv * sv) / E2;
	Fdd = -c * sv * cv * (1 + s2 * sv * sv) / E2;

	/* th1 = phi */
	k->th[0] = phi;
	k->g[0][0] = 1;
	/* th2 = G(phi, delta) */
	k->th[1] = G;
	k->g[1][0] = Gp;
	k->g[1][1] = Gd;
	k->H[1][0][0] = Gpp;
	k->H[1][0][1] = k->H[1][1][0] = Gpd;
	k->H[1][1][1] = Gdd;
	/* th3 = thL = phaseB + F(G + twist - phaseB, delta) */
	k->th[2] = p->phaseB + F;
	u[0] = Gp;
	u[1] = Gd;
	u[2] = 1;
	for (int i = 0; i < 3; i++) {
		k->g[2][i] = Fv * u[i] + (i == 1 ? Fd : 0);
		for (int j = 0; j < 3; j++) {
			double h = Fvv * u[i] * u[j] + Fvd * (u[i] * (j == 1) + (i == 1) * u[j]) +
			           (i == 1 && j == 1 ? Fdd : 0);
			if (i < 2 && j < 2)
				h += Fv * k->H[1][i][j];
			k->H[2][i][j] = h;
		}
	}
}

/* ---- order-3 Taylor jets in three variables ----
 * A jet holds the Taylor coefficients c_alpha of f(z0 + h) = sum c_alpha h^alpha
 * for |alpha| <= 3: 1 + 3 + 6 + 10 = 20 of them.  The derivative is
 * d^alpha f = alpha! c_alpha. */
enum { NJ = 20 };
typedef struct { double c[NJ]; } jet;

static int jet_alpha[NJ][3];
static struct { unsigned char a, b, c; } jet_mul_tab[128];
static int jet_nmul, jet_ready;

static int jet_index(int a0, int a1, int a2)
{
	for (int i = 0; i < NJ; i++)
		if (jet_alpha[i][0] == a0 && jet_alpha[i][1] == a1 && jet_alpha[i][2] == a2)
			return i;
	return -1;
}

static void jet_init(void)
{
	int n = 0;
	if (jet_ready)  /* tools are single-threaded; this runs once */
		return;
	for (int d = 0; d <= 3; d++)
		for (int a0 = d; a0 >= 0; a0--)
			for (int a1 = d - a0; a1 >= 0; a1--) {
				jet_alpha[n][0] = a0;
				jet_alpha[n][1] = a1;
				jet_alpha[n][2] = d - a0 - a1;
				n++;
			}
	for (int i = 0; i < NJ; i++)
		for (int j = 0; j < NJ; j++) {
			int s0 = jet_alpha[i][0] + jet_alpha[j][0], s1 = jet_alpha[i][1] + jet_alpha[j][1],
			    s2 = jet_alpha[i][2] + jet_alpha[j][2];
			if (s0 + s1 + s2 <= 3) {
				jet_mul_tab[jet_nmul].a = i;
				jet_mul_tab[jet_nmul].b = j;
				jet_mul_tab[jet_nmul].c = jet_index(s0, s1, s2);
				jet_nmul++;
			}
		}
	jet_ready = 1;
}

static jet jet_const(double x)
{
	jet r = {{0}};
	r.c[0] = x;
	return r;
}

static jet jet_var(double x, int i)
{
	jet r = jet_const(x);
	r.c[1 + i] = 1;
	return r;
}

static jet jet_add(jet a, jet b)
{
	for (int i = 0; i < NJ; i++)
		a.c[i] += b.c[i];
	return a;
}

static jet jet_scale(jet a, double s)
{
	for (int i = 0; i < NJ; i++)
		a.c[i] *= s;
	return a;
}

static jet jet_mul(jet a, jet b)
{
	jet r = {{0}};
	for (int n = 0; n < jet_nmul; n++)
		r.c[jet_mul_tab[n].c] += a.c[jet_mul_tab[n].a] * b.c[jet_mul_tab[n].b];
	return r;
}

/* f(a) from f and its first three derivatives at a0 = a.c[0]. */
static jet jet_compose(jet a, double f0, double f1, double f2, double f3)
{
	jet t = a, t2, t3, r;
	t.c[0] = 0;
	t2 = jet_mul(t, t);
	t3 = jet_mul(t2, t);
	r = jet_add(jet_add(jet_scale(t, f1), jet_scale(t2, f2 / 2)), jet_scale(t3, f3 / 6));
	r.c[0] += f0;
	return r;
}

static jet jet_sin(jet a)
{
	double s = sin(a.c[0]), c = cos(a.c[0]);
	return jet_compose(a, s, c, -s, -c);
}

static jet jet_cos(jet a)
{
	double s = sin(a.c[0]), c = cos(a.c[0]);
	return jet_compose(a, c, -s, -c, s);
}

static jet jet_div(jet a, jet b)
{
	double x = b.c[0];
	return jet_mul(a, jet_compose(b, 1 / x, -1 / (x * x), 2 / (x * x * x), -6 / (x * x * x * x)));
}

static jet jet_atan(jet a)
{
	double x = a.c[0], w = 1 / (1 + x * x);
	return jet_compose(a, atan(x), w, -2 * x * w * w, (6 * x * x - 2) * w * w * w);
}

static void jet_derivs(const jet *f, double *th, double g[3], double H[3][3], double T[3][3][3])
{
	*th = f->c[0];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int a[3] = {0, 0, 0};
			a[i]++;
			a[j]++;
			int ix = jet_index(a[0], a[1], a[2]);
			H[i][j] = f->c[ix] * (i == j ? 2 : 1);
			for (int l = 0; l < 3; l++) {
				int b[3] = {a[0], a[1], a[2]};
				b[l]++;
				double fact = 1;
				for (int q = 0; q < 3; q++)
					fact *= b[q] == 3 ? 6 : b[q] == 2 ? 2 : 1;
				T[i][j][l] = f->c[jet_index(b[0], b[1], b[2])] * fact;
			}
		}
	for (int i = 0; i < 3; i++)
		g[i] = f->c[1 + i];
}

void dl_kin_eval3(const dl_phys *p, const double z[3], dl_kin3 *k)
{
	jet phi, delta, twist, sp, cp, c, sh, om, N, Dn, G, v, sv, cv, Nf, Df, thL;

	jet_init();
	memset(k, 0, sizeof *k);
	phi = jet_var(z[0], 0);
	delta = jet_var(z[1], 1);
	twist = jet_var(z[2], 2);
	sp = jet_sin(phi);
	cp = jet_cos(phi);
	c = jet_cos(delta);
	sh = jet_sin(jet_scale(delta, 0.5));
	om = jet_scale(jet_mul(sh, sh), 2);                       /* 1 - cos delta */
	N = jet_mul(om, jet_mul(sp, cp));
	Dn = jet_add(jet_mul(c, jet_mul(cp, cp)), jet_mul(sp, sp)); /* > 0 */
	G = jet_add(phi, jet_atan(jet_div(N, Dn)));
	v = jet_add(jet_add(G, twist), jet_const(-p->phaseB));
	sv = jet_sin(v);
	cv = jet_cos(v);
	Nf = jet_scale(jet_mul(om, jet_mul(sv, cv)), -1);
	Df = jet_add(jet_mul(cv, cv), jet_mul(c, jet_mul(sv, sv)));
	thL = jet_add(jet_add(v, jet_atan(jet_div(Nf, Df))), jet_const(p->phaseB));

	jet_derivs(&phi, &k->k.th[0], k->k.g[0], k->k.H[0], k->T[0]);
	jet_derivs(&G, &k->k.th[1], k->k.g[1], k->k.H[1], k->T[1]);
	jet_derivs(&thL, &k->k.th[2], k->k.g[2], k->k.H[2], k->T[2]);
	/* Both ratios have positive denominators (Dn, Df > 0), where
	 * atan(N/D) = atan2(N, D): the jets' values are the unwrapped angles
	 * of the closed form, computed independently. */
}

/* ---- equations of motion ---- */

double dl_model_delta_of_t(const dl_model *m, double t) { return m->p.delta0 + m->p.delta0_rate * t; }

void dl_model_full(const dl_model *m, double t, const double *q, const double *qd, double z[3], double zd[3])
{
	if (m->def->ndof == 3) {
		for (int i = 0; i < 3; i++) {
			z[i] = q[i];
			zd[i] = qd[i];
		}
	} else {
		z[0] = q[0];
		zd[0] = qd[0];
		z[1] = dl_model_delta_of_t(m, t);
		zd[1] = m->p.delta0_rate;
		z[2] = q[1];
		zd[2] = qd[1];
	}
}

/* Generalised forces other than inertia, in full coordinates:
 * gradV + gradD - Q (without the inertia terms), and the load torque. */
static void force_terms(const dl_model *m, double t, const double z[3], const double zd[3], const dl_kin *k,
                        double Tm, double out[3], double *TL, double *thdL)
{
	const dl_phys *p = &m->p;
	double d0 = dl_model_delta_of_t(m, t), L2 = p->L * p->L;
	double sd = sin(z[1]), cd = cos(z[1]);
	double thd = k->g[2][0] * zd[0] + k->g[2][1] * zd[1] + k->g[2][2] * zd[2];
	double tl = -p->Dg * thd + p->TLc;

	out[0] = -Tm;
	out[1] = p->kL * L2 * (sd - sin(d0)) * cd + p->cL * L2 * cd * cd * zd[1];
	out[2] = p->kt * z[2] + p->xi * p->kt * zd[2];
	for (int i = 0; i < 3; i++)
		out[i] -= tl * k->g[2][i];
	*TL = tl;
	*thdL = thd;
}

/* Solve the SPD system A x = b, n <= 3, by Cholesky.  Written out: a LAPACK
 * call costs more than the whole 3x3 factorisation, and this runs in every
 * right-hand-side evaluation.  Returns -1 when A is not positive definite. */
static int spd_solve(int n, double A[3][3], double b[3], double x[3])
{
	double Lm[3][3] = {{0}}, y[3];
	for (int j = 0; j < n; j++) {
		double d = A[j][j];
		for (int k = 0; k < j; k++)
			d -= Lm[j][k] * Lm[j][k];
		if (!(d > 0))
			return -1;
		Lm[j][j] = sqrt(d);
		for (int i = j + 1; i < n; i++) {
			double s = A[i][j];
			for (int k = 0; k < j; k++)
				s -= Lm[i][k] * Lm[j][k];
			Lm[i][j] = s / Lm[j][j];
		}
	}
	for (int i = 0; i < n; i++) {
		double s = b[i];
		for (int k = 0; k < i; k++)
			s -= Lm[i][k] * y[k];
		y[i] = s / Lm[i][i];
	}
	for (int i = n - 1; i >= 0; i--) {
		double s = y[i];
		for (int k = i + 1; k < n; k++)
			s -= Lm[k][i] * x[k];
		x[i] = s / Lm[i][i];
	}
	return 0;
}

int dl_model_accel(const dl_model *m, double t, const double *q, const double *qd, double Tm,
                   double *qdd, dl_model_aux *aux)
{
	const dl_phys *p = &m->p;
	const int n = m->def->ndof, *fr = m->def->free;
	double z[3], zd[3], thd[3], b[3], f[3], A[3][3], rhs[3], TL, thdL;
	dl_kin k;

	dl_model_full(m, t, q, qd, z, zd);
	dl_kin_eval(p, z, &k);
	for (int j = 0; j < 3; j++) {
		thd[j] = k.g[j][0] * zd[0] + k.g[j][1] * zd[1] + k.g[j][2] * zd[2];
		b[j] = 0;  /* zd' H_j zd */
		for (int a = 0; a < 3; a++)
			for (int c = 0; c < 3; c++)
				b[j] += zd[a] * k.H[j][a][c] * zd[c];
	}
	force_terms(m, t, z, zd, &k, Tm, f, &TL, &thdL);
	for (int i = 0; i < n; i++) {
		int zi = fr[i];
		rhs[i] = -f[zi];
		for (int j = 0; j < 3; j++)
			rhs[i] -= p->J[j] * b[j] * k.g[j][zi];
		for (int l = 0; l < n; l++) {
			int zl = fr[l];
			double s = 0;
			for (int j = 0; j < 3; j++)
				s += p->J[j] * k.g[j][zi] * k.g[j][zl];
			A[i][l] = s + (zi == DL_Z_DELTA && zl == DL_Z_DELTA ? p->mdelta : 0);
		}
	}
	if (spd_solve(n, A, rhs, qdd) != 0)
		return -1;
	if (aux) {
		double L2 = p->L * p->L, d0 = dl_model_delta_of_t(m, t), y = sin(z[1]) - sin(d0), cd = cos(z[1]);
		aux->thL = k.th[2];
		aux->dthL = thdL;
		aux->TL = TL;
		aux->T = 0.5 * (p->J[0] * thd[0] * thd[0] + p->J[1] * thd[1] * thd[1] + p->J[2] * thd[2] * thd[2] +
		                p->mdelta * zd[1] * zd[1]);
		aux->V = 0.5 * p->kL * L2 * y * y + 0.5 * p->kt * z[2] * z[2];
		aux->D = 0.5 * p->cL * L2 * cd * cd * zd[1] * zd[1] + 0.5 * p->xi * p->kt * zd[2] * zd[2];
		aux->Pin = Tm * zd[0];
		aux->Pload = TL * thdL;
	}
	return 0;
}

void dl_model_residual(const dl_model *m, double t, const double *q, const double *qd, const double *qdd,
                       double Tm, double *r, double *Jq, double *Jqd, double *Jqdd)
{
	const dl_phys *p = &m->p;
	const int n = m->def->ndof, *fr = m->def->free;
	double z[3], zd[3], zdd[3] = {0, 0, 0}, f[3], TL, thdL, thdd[3], Hzd[3][3], Hzdd[3][3], T3[3][3];
	double R[3], JZ[3][3], JZD[3][3], JZDD[3][3];
	double L2 = p->L * p->L;
	dl_kin3 k3;
	const dl_kin *k = &k3.k;

	dl_model_full(m, t, q, qd, z, zd);
	for (int i = 0; i < n; i++)
		zdd[fr[i]] = qdd[i];  /* a prescribed delta has zdd = 0 (linear drift) */
	dl_kin_eval3(p, z, &k3);
	force_terms(m, t, z, zd, k, Tm, f, &TL, &thdL);
	for (int j = 0; j < 3; j++) {
		thdd[j] = 0;
		for (int a = 0; a < 3; a++) {
			Hzd[j][a] = Hzdd[j][a] = T3[j][a] = 0;
			for (int c = 0; c < 3; c++) {
				Hzd[j][a] += k->H[j][a][c] * zd[c];
				Hzdd[j][a] += k->H[j][a][c] * zdd[c];
				for (int d = 0; d < 3; d++)
					T3[j][a] += k3.T[j][a][c][d] * zd[c] * zd[d];
			}
			thdd[j] += k->g[j][a] * zdd[a] + zd[a] * Hzd[j][a];
		}
	}
	for (int i = 0; i < 3; i++) {
		R[i] = f[i] + (i == DL_Z_DELTA ? p->mdelta * zdd[1] : 0);
		for (int j = 0; j < 3; j++)
			R[i] += p->J[j] * thdd[j] * k->g[j][i];
		for (int l = 0; l < 3; l++) {
			double jz = 0, jzd = 0, jzdd = 0;
			for (int j = 0; j < 3; j++) {
				jzdd += p->J[j] * k->g[j][i] * k->g[j][l];
				jzd += p->J[j] * k->g[j][i] * 2 * Hzd[j][l];
				jz += p->J[j] * (k->g[j][i] * (Hzdd[j][l] + T3[j][l]) + thdd[j] * k->H[j][i][l]);
			}
			jzdd += (i == 1 && l == 1) ? p->mdelta : 0;
			/* load torque T_L g_L: -d/dz(T_L g_L) and -d/dzd(T_L g_L) */
			jz += -TL * k->H[2][i][l] + p->Dg * k->g[2][i] * Hzd[2][l];
			jzd += p->Dg * k->g[2][i] * k->g[2][l];
			JZ[i][l] = jz;
			JZD[i][l] = jzd;
			JZDD[i][l] = jzdd;
		}
	}
	{	/* potential and dissipation */
		double sd = sin(z[1]), cd = cos(z[1]), d0 = dl_model_delta_of_t(m, t);
		JZ[1][1] += p->kL * L2 * (cd * cd - (sd - sin(d0)) * sd) - 2 * p->cL * L2 * cd * sd * zd[1];
		JZ[2][2] += p->kt;
		JZD[1][1] += p->cL * L2 * cd * cd;
		JZD[2][2] += p->xi * p->kt;
	}
	for (int i = 0; i < n; i++) {
		if (r)
			r[i] = R[fr[i]];
		for (int l = 0; l < n; l++) {
			if (Jq)
				Jq[i * n + l] = JZ[fr[i]][fr[l]];
			if (Jqd)
				Jqd[i * n + l] = JZD[fr[i]][fr[l]];
			if (Jqdd)
				Jqdd[i * n + l] = JZDD[fr[i]][fr[l]];
		}
	}
}

void dl_model_ltv(const dl_model *m, double Omega, double Tm, double t, double *M, double *C, double *K, double *f)
{
	dl_model ms = *m;
	double q[3], qd[3] = {0, 0, 0}, qdd[3] = {0, 0, 0};
	int n = m->def->ndof;

	ms.p.delta0_rate = 0;  /* linearise about a fixed delta0 */
	q[0] = Omega * t;
	qd[0] = Omega;
	if (n == 3) {
		q[1] = m->p.delta0;
		q[2] = m->p.twist0;
	} else {
		q[1] = m->p.twist0;
	}
	dl_model_residual(&ms, t, q, qd, qdd, Tm, f, K, C, M);
	for (int i = 0; i < n; i++)
		f[i] = -f[i];
}
