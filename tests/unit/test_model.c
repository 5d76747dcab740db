/* test_model.c: kinematics and equations of motion against closed forms,
 * an independent differentiation, finite differences and conservation laws.
 *
 * Tolerances: identities of exact formulas hold to a few ulps of the
 * largest term (1e-12 here); central finite differences with step h have
 * truncation error O(h^2) and rounding O(eps/h): h = 1e-5 gives about 1e-9
 * relative, tested at 1e-7. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "setup.h"
#include "tap.h"
#include "testmodel.h"

static dl_model make(const char *name, const char *const *sets, int nset)
{
	return test_model(name, NULL, sets, nset);
}

static void test_cardan(void)
{
	const char *sets[] = {"delta0_deg=25"};
	dl_model m = make("3dof", sets, 1);
	double worst_cv = 0, worst_ratio = 0, lo = 1e9, hi = 0;
	for (int id = 0; id <= 8; id++) {
		double delta = id * 10 * M_PI / 180;
		for (int ip = -40; ip <= 40; ip++) {
			double phi = ip * 0.37, z[3] = {phi, delta, 0};
			dl_kin k;
			dl_kin_eval(&m.p, z, &k);
			double want = cos(delta) / (1 - pow(sin(delta) * cos(phi), 2));
			worst_ratio = fmax(worst_ratio, fabs(k.g[1][0] - want));
			worst_cv = fmax(worst_cv, fabs(k.th[2] - phi));
			if (id == 4) {
				lo = fmin(lo, k.g[1][0]);
				hi = fmax(hi, k.g[1][0]);
			}
		}
	}
	ok_near(worst_ratio, 0, 1e-13, "dG/dphi = cos d / (1 - sin^2 d cos^2 phi), delta 0..80 deg");
	ok_near(worst_cv, 0, 1e-12, "in-phase yokes, no twist: thetaL == phi (constant velocity)");
	ok(lo >= cos(40 * M_PI / 180) - 1e-15 && hi <= 1 / cos(40 * M_PI / 180) + 1e-12,
	   "speed ratio within [cos d, 1/cos d] at 40 deg (%.6f..%.6f)", lo, hi);
	/* mean ratio over a turn: G(phi + 2 pi) - G(phi) = 2 pi (unwrapped) */
	{
		double z0[3] = {0.3, 1.2, 0}, z1[3] = {0.3 + 2 * M_PI, 1.2, 0};
		dl_kin a, b;
		dl_kin_eval(&m.p, z0, &a);
		dl_kin_eval(&m.p, z1, &b);
		ok_near(b.th[1] - a.th[1], 2 * M_PI, 1e-12, "G unwrapped: one turn in, one turn out (mean ratio 1)");
		double zz[3] = {1000.3, 1.2, 0}, zw[3] = {1000.3 + M_PI, 1.2, 0};
		dl_kin_eval(&m.p, zz, &a);
		dl_kin_eval(&m.p, zw, &b);
		ok_near(b.th[1] - a.th[1] - M_PI, 0, 1e-11, "G - phi has period pi");
	}
	/* phasing error: the output fluctuates at 2x even without twist */
	{
		const char *s2[] = {"phaseB_deg=90"};
		dl_model mp = make("3dof", s2, 1);
		double d = 20 * M_PI / 180, worst = 0;
		for (int ip = 0; ip < 100; ip++) {
			double z[3] = {ip * 0.0314, d, 0};
			dl_kin k;
			dl_kin_eval(&mp.p, z, &k);
			worst = fmax(worst, fabs(k.g[2][0] - 1));
		}
		ok(worst > 0.1, "90 deg phasing error: output speed ratio deviates (max |ratio - 1| = %.3f)", worst);
	}
}

/* closed forms against jets, jets against finite differences */
static void test_derivatives(void)
{
	const char *sets[] = {"phaseB_deg=7"};
	dl_model m = make("3dof", sets, 1);
	double wg = 0, wh = 0, wt = 0, wv = 0, fd_g = 0, fd_h = 0;
	const double h = 1e-5;
	for (int trial = 0; trial < 40; trial++) {
		double z[3] = {-7 + 0.731 * trial, (trial % 17) * 0.08 + 0.01, -0.3 + 0.017 * trial};
		dl_kin k;
		dl_kin3 k3;
		dl_kin_eval(&m.p, z, &k);
		dl_kin_eval3(&m.p, z, &k3);
		for (int b = 0; b < 3; b++) {
			wv = fmax(wv, fabs(k.th[b] - k3.k.th[b]));
			for (int i = 0; i < 3; i++) {
				wg = fmax(wg, fabs(k.g[b][i] - k3.k.g[b][i]));
				for (int j = 0; j < 3; j++)
					wh = fmax(wh, fabs(k.H[b][i][j] - k3.k.H[b][i][j]));
			}
		}
		for (int l = 0; l < 3; l++) {
			double zp[3] = {z[0], z[1], z[2]}, zm[3] = {z[0], z[1], z[2]};
			dl_kin kp, km;
			zp[l] += h;
			zm[l] -= h;
			dl_kin_eval(&m.p, zp, &kp);
			dl_kin_eval(&m.p, zm, &km);
			for (int b = 0; b < 3; b++)
				for (int i = 0; i < 3; i++) {
					double s = fmax(1, fabs(k.g[b][i]));
					fd_g = fmax(fd_g, fabs((kp.th[b] - km.th[b]) / (2 * h) - k.g[b][l]) / s);
					fd_h = fmax(fd_h, fabs((kp.g[b][i] - km.g[b][i]) / (2 * h) - k.H[b][i][l]) / s);
					for (int j = 0; j < 3; j++)
						wt = fmax(wt, fabs((kp.H[b][i][j] - km.H[b][i][j]) / (2 * h) - k3.T[b][i][j][l]) /
						                  fmax(1, fabs(k3.T[b][i][j][l])));
				}
		}
	}
	ok_near(wv, 0, 1e-12, "angles: closed form == jets (max diff %.2g)", wv);
	ok_near(wg, 0, 1e-12, "gradients: closed form == jets (max diff %.2g)", wg);
	ok_near(wh, 0, 1e-11, "Hessians: closed form == jets (max diff %.2g)", wh);
	ok_near(fd_g, 0, 1e-7, "gradients against central differences (%.2g)", fd_g);
	ok_near(fd_h, 0, 1e-7, "Hessians against central differences of gradients (%.2g)", fd_h);
	ok_near(wt, 0, 1e-6, "third derivatives (jets) against differences of Hessians (%.2g)", wt);
}

/* The residual vanishes at the accelerations accel() returns, and its
 * Jacobians match finite differences, for both models. */
static void test_residual(const char *name)
{
	const char *sets[] = {"delta0_deg=17", "twist0_deg=3", "delta0_rate_deg=0.5", "phaseB_deg=4"};
	dl_model m = make(name, sets, 4);
	int n = m.def->ndof;
	double q[3] = {2.1, 0.33, 0.01}, qd[3] = {150, 0.7, 2.5}, qdd[3], r[3];
	double Jq[9], Jqd[9], Jqdd[9], t = 1.3, Tm = 31.168, wr = 0, wq = 0, wqd = 0, wqdd = 0;
	if (n == 2) {
		q[1] = 0.01;
		qd[1] = 2.5;
	}
	dl_model_accel(&m, t, q, qd, Tm, qdd, NULL);
	dl_model_residual(&m, t, q, qd, qdd, Tm, r, Jq, Jqd, Jqdd);
	for (int i = 0; i < n; i++)
		wr = fmax(wr, fabs(r[i]));
	ok_near(wr, 0, 1e-8, "%s: residual at accel()'s qdd vanishes (%.2g N m)", name, wr);
	for (int l = 0; l < n; l++) {
		double h = 1e-6 * fmax(1, fabs(q[l])), rp[3], rm[3];
		double a[3], b[3];
		for (int pass = 0; pass < 3; pass++) {
			double *x = pass == 0 ? q : pass == 1 ? qd : qdd, *J = pass == 0 ? Jq : pass == 1 ? Jqd : Jqdd;
			double hh = pass == 0 ? h : 1e-4 * fmax(1, fabs(x[l]));
			memcpy(a, x, sizeof a);
			memcpy(b, x, sizeof b);
			double save = x[l];
			x[l] = save + hh;
			dl_model_residual(&m, t, q, qd, qdd, Tm, rp, NULL, NULL, NULL);
			x[l] = save - hh;
			dl_model_residual(&m, t, q, qd, qdd, Tm, rm, NULL, NULL, NULL);
			x[l] = save;
			for (int i = 0; i < n; i++) {
				double fd = (rp[i] - rm[i]) / (2 * hh), s = fmax(1, fabs(J[i * n + l]));
				double d = fabs(fd - J[i * n + l]) / s;
				if (pass == 0)
					wq = fmax(wq, d);
				else if (pass == 1)
					wqd = fmax(wqd, d);
				else
					wqdd = fmax(wqdd, d);
			}
		}
	}
	ok_near(wq, 0, 2e-6, "%s: dr/dq against finite differences (%.2g)", name, wq);
	ok_near(wqd, 0, 2e-6, "%s: dr/dqd against finite differences (%.2g)", name, wqd);
	ok_near(wqdd, 0, 2e-6, "%s: dr/dqdd = M against finite differences (%.2g)", name, wqdd);
}

/* Power balance d(T+V)/dt = Pin + Pload - 2D at arbitrary states,
 * d/dt by central differences along (qd, qdd). */
static void test_power(const char *name)
{
	const char *sets[] = {"delta0_deg=23", "twist0_deg=2"};
	dl_model m = make(name, sets, 2);
	int n = m.def->ndof;
	double worst = 0;
	for (int trial = 0; trial < 10; trial++) {
		double q[3] = {0.4 * trial, 23 * M_PI / 180 + 0.01 * sin(trial), 0.003 * cos(trial)};
		double qd[3] = {100 + 30 * trial, 0.2 * cos(trial), 1.5 * sin(trial)}, qdd[3];
		double t = 0.1 * trial, h = 1e-6, Ep, Em, qa[3], qda[3], qdda[3];
		dl_model_aux aux, ap, am;
		if (n == 2) {
			q[1] = q[2];
			qd[1] = qd[2];
		}
		dl_model_accel(&m, t, q, qd, 20.0, qdd, &aux);
		for (int s = -1; s <= 1; s += 2) {
			for (int i = 0; i < n; i++) {
				/* second-order Taylor step along the trajectory */
				qa[i] = q[i] + s * h * qd[i] + 0.5 * h * h * qdd[i];
				qda[i] = qd[i] + s * h * qdd[i];
			}
			dl_model_accel(&m, t + s * h, qa, qda, 20.0, qdda, s < 0 ? &am : &ap);
		}
		Ep = ap.T + ap.V;
		Em = am.T + am.V;
		double dEdt = (Ep - Em) / (2 * h), P = aux.Pin + aux.Pload - 2 * aux.D;
		worst = fmax(worst, fabs(dEdt - P) / fmax(fabs(aux.Pin) + fabs(aux.Pload), 1));
	}
	ok_near(worst, 0, 1e-5, "%s: power balance d(T+V)/dt = Tm dphi + TL dthetaL - 2D (rel %.2g)", name, worst);
}

/* Small oscillations about rest at delta0 = 0: eigenvalues of the
 * linearised (M, K) against the analytic frequencies from T and V:
 *   lateral   w^2 = kL L^2 / m_delta
 *   torsional w^2 = kt (1/(J1+J2) + 1/J3)   (J2 lumped at the A end) */
static void test_small_oscillations(void)
{
	const char *sets[] = {"delta0_deg=0"};
	dl_model m = make("3dof", sets, 1);
	double q[3] = {0, 0, 0}, qd[3] = {0}, qdd[3] = {0}, K[9], C[9], M[9];
	dl_model_residual(&m, 0, q, qd, qdd, 0, NULL, K, C, M);
	const dl_phys *p = &m.p;
	double wl2 = p->kL * p->L * p->L / p->mdelta;
	double wt2 = p->kt * (1 / (p->J[0] + p->J[1]) + 1 / p->J[2]);
	/* delta decouples: M[1][1], K[1][1] */
	ok_rel(K[4] / M[4], wl2, 1e-13, "lateral: K/M = kL L^2 / m_delta (%.6g rad/s)", sqrt(wl2));
	ok(fabs(M[1]) + fabs(M[3]) + fabs(M[5]) + fabs(M[7]) < 1e-14, "at delta0 = 0 the lateral mode decouples");
	/* (phi, twist) 2x2 pencil: det(K - w^2 M) = 0 with K = diag(0, kt) */
	double a = M[0], b = M[2], d = M[8];
	double w2 = K[8] * a / (a * d - b * b);
	ok_rel(w2, wt2, 1e-13, "torsional: w^2 = kt (1/(J1+J2) + 1/J3) (%.6g rad/s = %.6g Hz)", sqrt(wt2),
	       sqrt(wt2) / (2 * M_PI));
}

int main(void)
{
	test_cardan();
	test_derivatives();
	test_residual("3dof");
	test_residual("2dof");
	test_power("3dof");
	test_power("2dof");
	test_small_oscillations();
	return done_testing();
}
