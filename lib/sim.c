/* sim.c: see sim.h. */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

typedef struct {
	const dl_model *m;
	double Tm;
	long nrhs;
} rhs_ctx;

/* The integrator's state is u = (q, qd) except that the 3-DOF model's
 * misalignment is carried as delta_h = delta - delta0(t): delta_h is a
 * micro-radian signal on a 0.2 rad offset, and the relative tolerance must
 * act on delta_h itself, not on delta.  (With delta as state, rtol 1e-9
 * left 6e-5 of the range of delta_h as error after 10 s; tests/unit/test_sim.) */
static void u_to_q(const dl_model *m, double t, const double *u, double *y)
{
	int n = m->def->ndof;
	memcpy(y, u, 2 * n * sizeof *u);
	if (n == 3) {
		y[1] = u[1] + dl_model_delta_of_t(m, t);
		y[4] = u[4] + m->p.delta0_rate;
	}
}

static int rhs(double t, const double *u, double *udot, void *user)
{
	rhs_ctx *c = user;
	int n = c->m->def->ndof;
	double y[6];
	c->nrhs++;
	u_to_q(c->m, t, u, y);
	if (n == 3 && !(fabs(y[1]) < 0.5 * M_PI - 1e-6))
		return 1;  /* delta left (-90, 90) degrees: ask for a smaller step */
	memcpy(udot, u + n, n * sizeof *u);
	/* d(delta_h)/dt = u[4]; d(delta_h')/dt = delta'' (linear drift of delta0) */
	return dl_model_accel(c->m, t, y, y + n, c->Tm, udot + n, NULL) == 0 ? 0 : 1;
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

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int dl_sim_run(const dl_model *m, const dl_sim_opts *o, dl_sim_sink sink, void *user, double *stopped_at,
               dl_integ_stats *st, dl_err *e)
{
	const int n = m->def->ndof;
	double y[6] = {0}, ydot[6];
	rhs_ctx c = {m, o->Tm, 0};
	dl_model_aux aux;
	dl_integ *I;
	long N = (long)floor(o->t_end * o->rate * (1 + 1e-12));
	double last_report = now();
	int code = DL_OK;

	if (stopped_at)
		*stopped_at = NAN;
	/* initial state: angles, then every shaft turning at speed_init */
	y[0] = 0;
	if (n == 3) {
		y[1] = isnan(o->delta_init) ? m->p.delta0 : o->delta_init;
		y[2] = isnan(o->twist_init) ? m->p.twist0 : o->twist_init;
	} else {
		y[1] = isnan(o->twist_init) ? m->p.twist0 : o->twist_init;
	}
	{
		/* phi' = W; with zero twist rate the output turns at W times the
		 * instantaneous ratio at t = 0, which is 1 at phi = 0 for in-phase
		 * yokes.  delta' = 0 (3-DOF), twist' = 0. */
		y[n] = o->speed_init;
	}
	if (n == 3)
		y[1] -= m->p.delta0;  /* u(0): delta_h(0) = delta(0) - delta0(0) */
	I = dl_integ_alloc(2 * n, rhs, &c, 0.0, y, &o->integ, e);
	if (!I)
		return e ? e->code : DL_ENUM;
	for (long i = 0; i <= N; i++) {
		double t = (double)i / o->rate, ut[6], yt[6];
		int stop;
		if (i == 0)
			memcpy(ut, y, sizeof ut);
		else if ((code = dl_integ_to(I, t, ut, e)) != DL_OK)
			break;
		u_to_q(m, t, ut, yt);
		if (dl_model_accel(m, t, yt, yt + n, o->Tm, ydot, &aux) != 0) {
			code = dl_err_set(e, DL_ENUM, "mass matrix not positive definite at t = %.9g s", t);
			break;
		}
		if ((stop = sink(t, yt, &aux, user)) != 0) {
			if (stopped_at)
				*stopped_at = t;
			break;
		}
		if (o->progress && (i & 255) == 0) {
			double w = now();
			if (w - last_report > 1.0) {
				fprintf(stderr, "%s: t = %.1f of %.1f s (%.0f%%)\n", o->prog ? o->prog : "sim", t, o->t_end,
				        100 * t / o->t_end);
				last_report = w;
			}
		}
	}
	if (st)
		dl_integ_get_stats(I, st);
	dl_integ_free(I);
	return code;
}

const char dl_sim_columns[] =
	"t[s] phi[rad] dphi[rad/s] delta[rad] ddelta[rad/s] twist[rad] dtwist[rad/s] "
	"thetaL[rad] dthetaL[rad/s] Tm[N*m] TL[N*m] deltah[rad] delta0[rad] "
	"T[J] V[J] Pin[W] Pload[W] Pdiss[W]";

int dl_sim_ncols(void) { return 18; }

void dl_sim_row(const dl_model *m, const dl_sim_opts *o, double t, const double *y, const dl_model_aux *aux,
                double *row)
{
	const int n = m->def->ndof;
	double z[3], zd[3], d0 = dl_model_delta_of_t(m, t);
	dl_model_full(m, t, y, y + n, z, zd);
	row[0] = t;
	row[1] = z[0];
	row[2] = zd[0];
	row[3] = z[1];
	row[4] = zd[1];
	row[5] = z[2];
	row[6] = zd[2];
	row[7] = aux->thL;
	row[8] = aux->dthL;
	row[9] = o->Tm;
	row[10] = aux->TL;
	row[11] = z[1] - d0;
	row[12] = d0;
	row[13] = aux->T;
	row[14] = aux->V;
	row[15] = aux->Pin;
	row[16] = aux->Pload;
	row[17] = 2 * aux->D;
}
