/* test_linearize.c: the linearised periodic driveline (model.md section 5)
 * against the nonlinear model, end to end.
 *
 *  1. The linearize tool's stream (run from DL_BIN, read back with
 *     dl_ltv_read) against central finite differences of dl_model_residual
 *     at q0(t_j) = (Omega t_j, delta0, twist0), qd0 = (Omega, 0, 0), qdd0 =
 *     0 for every sampled t_j: M = dr/dqdd, C = dr/dqd, K = dr/dq, f = -r.
 *     Tolerance: step h gives truncation O(h^2) and rounding O(eps |r| / h);
 *     h = 1e-6 (angles), 1e-4 (rates, accelerations) leave about 1e-9 of the
 *     block's largest entry; tested at 1e-7 of it (as tests/unit/test_model).
 *     f is the residual itself: 1e-12 of the largest torque term.
 *
 *  2. Small response.  Two nonlinear runs (dl_sim_run) from the steady spin
 *     (speed Omega, delta0, twist0) under the Dg-balanced torque Tm = Dg
 *     Omega - T_Lc, one with delta (3-DOF) or the twist (2-DOF) perturbed by
 *     eps, against the LTV system M x'' + C x' + K x = f integrated (lib/
 *     integ.h) from x = 0 and from x = eps e_k, its coefficients taken from
 *     the sampled, Fourier-interpolated form floquet uses.
 *       a. forced: x(t) against y_ref(t) - q0(t).  Exact to first order in
 *          the forcing, so the error is O(|x|^2), i.e. O(|x|) relative:
 *          with |x| ~ 0.01 rad at delta0 = 5 deg, ~1e-4 relative (measured
 *          6.5e-5); tested at 1e-3 of max |x| (rates scaled by 1/Omega).
 *       b. perturbation: x_eps - x_0 against y_eps - y_ref.  The LTV is the
 *          linearisation about q0, not about the true reference y_ref, so
 *          the error is eps O(|y_ref - q0|) (plus eps^2): at delta0 = 5 deg
 *          and over 0.05 s (5 periods, 1.7 lateral periods) measured
 *          1.9e-3 (3-DOF) and 3.4e-5 (2-DOF) of max |y_eps - y_ref|,
 *          tested at 1e-2; and it must shrink with delta0 (the reference
 *          approaches q0 as delta0 -> 0: 2.3e-4 and 2.2e-6 at 2.5 deg).
 *     Integrators at rtol 1e-12; eps = 1e-6 rad keeps the cancellation in
 *     y_eps - y_ref (about 1e-12 / 1e-6 = 1e-6 relative) far below the
 *     tolerances.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "eig.h"
#include "integ.h"
#include "ltv.h"
#include "setup.h"
#include "sim.h"
#include "tap.h"
#include "testmodel.h"

static const char *env(const char *k, const char *dflt)
{
	const char *v = getenv(k);
	return v && *v ? v : dflt;
}

/* ---- 1. the tool's stream against finite differences ---- */

static void stream_vs_fd(const char *model, double delta0_deg, double twist0_deg, double Omega)
{
	char par[1024], cmd[4096], path[] = "/tmp/test_linearize_XXXXXX", s1[64], s2[64];
	const char *sets[2] = { s1, s2 };
	dl_ltv L;
	dl_err e = {0};
	int fd, n;
	double wM = 0, wC = 0, wK = 0, wf = 0, sM = 0, sC = 0, sK = 0, sf = 0, Tm;

	snprintf(par, sizeof par, "%s/datasets/params/supercritical.par", env("DL_TOP", "."));
	snprintf(s1, sizeof s1, "delta0_deg=%.17g", delta0_deg);
	snprintf(s2, sizeof s2, "twist0_deg=%.17g", twist0_deg);
	dl_model m = test_model(model, "supercritical.par", sets, 2);
	n = m.def->ndof;
	Tm = m.p.Dg * Omega - m.p.TLc;   /* linearize's default torque */
	if ((fd = mkstemp(path)) < 0) {
		ok(0, "%s: temporary file", model);
		return;
	}
	close(fd);
	snprintf(cmd, sizeof cmd, "'%s/linearize' --model %s -p '%s' --set %s --set %s --omega %.17g --samples 16 -o '%s'",
	         env("DL_BIN", "build/bin"), model, par, s1, s2, Omega, path);
	memset(&L, 0, sizeof L);
	if (!ok(system(cmd) == 0, "%s: linearize runs", model) || !ok(dl_ltv_read(path, &L, &e) == DL_OK, "%s: stream reads back (%s)", model, e.msg)) {
		unlink(path);
		dl_ltv_free(&L);
		return;
	}
	unlink(path);
	ok(L.n == n && L.ns == 16 && fabs(L.omega - 2 * Omega) <= 1e-12 * Omega, "%s: ndof %d, 16 samples, omega = 2 Omega", model, L.n);
	for (int j = 0; j < L.ns; j++) {
		const double *v = L.s + (size_t)j * DL_LTV_NENT(n);
		double t = dl_ltv_period(&L) * j / L.ns;
		double q[3] = { Omega * t, m.p.delta0, m.p.twist0 }, qd[3] = { Omega, 0, 0 }, qdd[3] = { 0, 0, 0 }, r[3];
		if (n == 2)
			q[1] = m.p.twist0;
		dl_model_residual(&m, t, q, qd, qdd, Tm, r, NULL, NULL, NULL);
		for (int i = 0; i < n; i++) {
			wf = fmax(wf, fabs(v[DL_LTV_OFF(3, n) + i] + r[i]));
			sf = fmax(sf, fabs(r[i]));
		}
		for (int pass = 0; pass < 3; pass++) {
			double *x = pass == 0 ? q : pass == 1 ? qd : qdd;
			const double *J = v + DL_LTV_OFF(pass == 0 ? 2 : pass == 1 ? 1 : 0, n);
			double *w = pass == 0 ? &wK : pass == 1 ? &wC : &wM, *sc = pass == 0 ? &sK : pass == 1 ? &sC : &sM;
			for (int l = 0; l < n; l++) {
				double h = (pass == 0 ? 1e-6 : 1e-4) * fmax(1, fabs(x[l])), save = x[l], rp[3], rm[3];
				x[l] = save + h;
				dl_model_residual(&m, t, q, qd, qdd, Tm, rp, NULL, NULL, NULL);
				x[l] = save - h;
				dl_model_residual(&m, t, q, qd, qdd, Tm, rm, NULL, NULL, NULL);
				x[l] = save;
				for (int i = 0; i < n; i++) {
					*w = fmax(*w, fabs((rp[i] - rm[i]) / (2 * h) - J[i * n + l]));
					*sc = fmax(*sc, fabs(J[i * n + l]));
				}
			}
		}
	}
	ok(wM <= 1e-7 * sM, "%s d0 = %g: M against finite differences of r in qdd (%.2g of %.3g)", model, delta0_deg, wM, sM);
	ok(wC <= 1e-7 * sC, "%s d0 = %g: C against finite differences of r in qd (%.2g of %.3g)", model, delta0_deg, wC, sC);
	ok(wK <= 1e-7 * sK, "%s d0 = %g: K against finite differences of r in q (%.2g of %.3g)", model, delta0_deg, wK, sK);
	ok(wf <= 1e-12 * fmax(sf, Tm), "%s d0 = %g: f = -r(q0) (%.2g of %.3g N m)", model, delta0_deg, wf, sf);
	dl_ltv_free(&L);
}

/* ---- 2. small response: LTV against two nonlinear runs ---- */

#define NT 101           /* samples over [0, T_END] */
#define T_END 0.05

typedef struct { int n, k; double y[NT][6]; } store;

static int keep(const dl_sim_sample *smp, void *user)
{
	store *s = user;
	if (s->k < NT) {
		memcpy(s->y[s->k], smp->q, s->n * sizeof *smp->q);
		memcpy(s->y[s->k] + s->n, smp->qd, s->n * sizeof *smp->qd);
		s->k++;
	}
	return 0;
}

static int nonlinear(const dl_model *m, double Omega, double eps, store *s)
{
	dl_sim_opts o;
	dl_err e = {0};
	memset(&o, 0, sizeof o);
	memset(s, 0, sizeof *s);
	s->n = m->def->ndof;
	o.Tm = m->p.Dg * Omega - m->p.TLc;    /* Dg-balanced: the mean speed stays at Omega */
	o.t_end = T_END;
	o.rate = (NT - 1) / T_END;
	o.speed_init = Omega;
	o.delta_init = m->p.delta0 + (s->n == 3 ? eps : 0);
	o.twist_init = m->p.twist0 + (s->n == 2 ? eps : 0);
	o.integ.method = DL_CVODE_ADAMS;
	o.integ.rtol = 1e-12;
	o.integ.atol = 1e-14;
	o.integ.erk_table = -1;
	if (dl_sim_run(m, &o, keep, s, NULL, NULL, &e) != DL_OK || s->k != NT) {
		diag("simulation failed: %s", e.msg);
		return -1;
	}
	return 0;
}

typedef struct { const dl_ltv *L; int n; double ent[DL_LTV_NENT(3)]; } ltv_ctx;

/* x' = v, M v' = f - C v - K x (row-major stream entries) */
static int ltv_rhs(double t, const double *y, double *yd, void *user)
{
	ltv_ctx *c = user;
	int n = c->n, ipiv[3];
	double Mc[9], b[3];
	const double *M = c->ent, *C = c->ent + DL_LTV_OFF(1, n), *K = c->ent + DL_LTV_OFF(2, n), *f = c->ent + DL_LTV_OFF(3, n);
	dl_ltv_eval(c->L, t, c->ent);
	for (int i = 0; i < n; i++) {
		b[i] = f[i];
		for (int j = 0; j < n; j++) {
			b[i] -= C[i * n + j] * y[n + j] + K[i * n + j] * y[j];
			Mc[i + j * n] = M[i * n + j];
		}
	}
	if (dl_eig_solve(n, 1, Mc, b, ipiv) != 0)
		return -1;
	memcpy(yd, y + n, n * sizeof *yd);
	memcpy(yd + n, b, n * sizeof *yd);
	return 0;
}

typedef struct { const dl_model *m; double Omega, Tm; } drive;
static void drive_fn(double t, double *M, double *C, double *K, double *f, void *user)
{
	const drive *d = user;
	dl_model_ltv(d->m, d->Omega, d->Tm, t, M, C, K, f);
}

/* x(t_i) of the LTV from x(0) = x0 (velocity 0). */
static int linear(const dl_ltv *L, double x0k, int k, double x[NT][6])
{
	ltv_ctx c = { L, L->n, {0} };
	dl_integ_opts io = { DL_CVODE_ADAMS, 1e-12, 1e-16, 0, 0, -1, 0 };
	dl_err e = {0};
	double y0[6] = {0};
	dl_integ *it;
	y0[k] = x0k;
	if (!(it = dl_integ_alloc(2 * L->n, ltv_rhs, &c, 0, y0, &io, &e))) {
		diag("%s", e.msg);
		return -1;
	}
	memcpy(x[0], y0, sizeof y0);
	for (int i = 1; i < NT; i++)
		if (dl_integ_to(it, T_END * i / (NT - 1), x[i], &e) != DL_OK) {
			diag("%s", e.msg);
			dl_integ_free(it);
			return -1;
		}
	dl_integ_free(it);
	return 0;
}

/* Relative errors (a) forced and (b) perturbation, for one delta0. */
static int small_response(const char *model, double delta0_deg, double Omega, double eps, double *ea, double *eb,
                          double *xa_max, double *db_max)
{
	char s1[64];
	const char *sets[1] = { s1 };
	static store ref, pert;
	static double x0[NT][6], x1[NT][6];
	dl_ltv L;
	dl_err e = {0};
	snprintf(s1, sizeof s1, "delta0_deg=%.17g", delta0_deg);
	dl_model m = test_model(model, "supercritical.par", sets, 1);
	int n = m.def->ndof, k = 1;   /* perturbed coordinate: delta (3-DOF), twist (2-DOF) */
	drive d = { &m, Omega, m.p.Dg * Omega - m.p.TLc };
	double wa = 0, wb = 0, sa = 0, sb = 0;

	memset(&L, 0, sizeof L);
	if (dl_ltv_init(&L, n, 2 * Omega, &e) != DL_OK || dl_ltv_alloc_samples(&L, 64, &e) != DL_OK) {
		dl_ltv_free(&L);
		return -1;
	}
	dl_ltv_sample_fn(&L, drive_fn, &d);
	if (dl_ltv_fourier(&L, -1, &e) != DL_OK || nonlinear(&m, Omega, 0, &ref) || nonlinear(&m, Omega, eps, &pert) ||
	    linear(&L, 0, k, x0) || linear(&L, eps, k, x1)) {
		dl_ltv_free(&L);
		return -1;
	}
	for (int i = 0; i < NT; i++) {
		double t = T_END * i / (NT - 1), q0[6] = { Omega * t, m.p.delta0, m.p.twist0, Omega, 0, 0 };
		if (n == 2)
			q0[1] = m.p.twist0, q0[2] = Omega, q0[3] = 0;
		for (int j = 0; j < 2 * n; j++) {
			double da = ref.y[i][j] - q0[j], db = pert.y[i][j] - ref.y[i][j];
			wa = fmax(wa, fabs(x0[i][j] - da) / (j < n ? 1 : Omega));
			sa = fmax(sa, fabs(da) / (j < n ? 1 : Omega));
			wb = fmax(wb, fabs(x1[i][j] - x0[i][j] - db) / (j < n ? 1 : Omega));
			sb = fmax(sb, fabs(db) / (j < n ? 1 : Omega));
		}
	}
	*ea = sa > 0 ? wa / sa : wa;
	*eb = sb > 0 ? wb / sb : wb;
	*xa_max = sa;
	*db_max = sb;
	dl_ltv_free(&L);
	return 0;
}

static void response(const char *model)
{
	double ea5, eb5, xa5, db5, ea2, eb2, xa2, db2;
	if (small_response(model, 5, 300, 1e-6, &ea5, &eb5, &xa5, &db5) || small_response(model, 2.5, 300, 1e-6, &ea2, &eb2, &xa2, &db2)) {
		ok(0, "%s: small-response runs", model);
		return;
	}
	ok(ea5 <= 1e-3, "%s d0 = 5: forced LTV response matches y_ref - q0 (rel %.2g of %.2g)", model, ea5, xa5);
	ok(eb5 <= 1e-2, "%s d0 = 5: perturbation response matches y_eps - y_ref (rel %.2g of %.2g)", model, eb5, db5);
	ok(eb2 < eb5, "%s: the perturbation error shrinks with delta0 (%.2g at 2.5 deg, %.2g at 5)", model, eb2, eb5);
}

int main(void)
{
	dl_init();
	stream_vs_fd("3dof", 25, 2, 300);
	stream_vs_fd("2dof", 25, 2, 300);
	stream_vs_fd("3dof", 40, 0, 50);
	response("3dof");
	response("2dof");
	return done_testing();
}
