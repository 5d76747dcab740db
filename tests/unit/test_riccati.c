/* test_riccati.c: lib/riccati against closed forms, refusals, and
 * scipy.linalg.solve_continuous_are on random stabilisable pairs
 * (tests/scipy/care_cases.py, run here through /usr/bin/python3).
 *
 * Tolerances, and why:
 *   closed forms: 1e-13 absolute on entries of size 1..3 (SB02OD's answer
 *     is a few ulps off; the equations are well conditioned: rcond ~ 0.2);
 *   scipy: ||P - P_scipy||_F / ||P_scipy||_F <= 1e-8 and our relative
 *     residual <= 1e-10.  Both solvers are backward stable (deflating
 *     subspaces of the same extended pencil, different scaling and
 *     ordering), so they differ by about cond * eps; the cases are kept to
 *     ||P|| < 1e6 (care_cases.py), where that is below 1e-10.  1e-8 leaves
 *     two orders for the worst draw and still catches any wrong solution
 *     (a non-stabilising one differs at O(1)).
 */
#include "riccati.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tap.h"

/* is z among w[0..n) within tol? */
static int has(const double complex *w, int n, double complex z, double tol)
{
	for (int i = 0; i < n; i++)
		if (cabs(w[i] - z) <= tol)
			return 1;
	return 0;
}

static double maxdiff(int k, const double *a, const double *b)
{
	double d = 0;
	for (int i = 0; i < k; i++)
		d = fmax(d, fabs(a[i] - b[i]));
	return d;
}

/* call expected to fail with code and a message containing sub */
static void refused(int got, int want, const dl_err *e, const char *sub, const char *name)
{
	ok(got == want && strstr(e->msg, sub) != NULL, "%s: refused (%d): %s", name, got, e->msg);
}

static void closed_forms(void)
{
	dl_err e = { 0 };
	dl_care_info in;
	double P[9], K[3];
	double complex cl[3];
	double r3 = sqrt(3.0);

	/* double integrator, Q = I, R = 1: P = [sqrt3 1; 1 sqrt3], K = [1 sqrt3] */
	{
		double A[4] = { 0, 0, 1, 0 }, B[2] = { 0, 1 }, Q[4] = { 1, 0, 0, 1 }, R = 1;
		double want[4] = { r3, 1, 1, r3 };
		int c = dl_lqr(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(2, 2, Q), DL_MAT(1, 1, &R), K, cl, P, &in, &e);
		ok(c == DL_OK, "double integrator solves (%s)", e.msg);
		ok(maxdiff(4, P, want) < 1e-13, "P = [sqrt3 1; 1 sqrt3] (max diff %.2e)", maxdiff(4, P, want));
		ok(fabs(K[0] - 1) < 1e-13 && fabs(K[1] - r3) < 1e-13, "K = [1 sqrt3]: %.17g %.17g", K[0], K[1]);
		ok(has(cl, 2, (-r3 + I) / 2, 1e-13) && has(cl, 2, (-r3 - I) / 2, 1e-13),
		   "closed loop (-sqrt3 +- i)/2: %.15g%+.15gi", creal(cl[0]), cimag(cl[0]));
		ok(in.residual < 1e-14 && in.residual_scaled < 1e-15, "residual %.2e, scaled %.2e", in.residual,
		   in.residual_scaled);
		ok(in.rcond_u11 > 0.1 && in.rcond > 0.05 && in.ferr < 1e-13 && in.sep > 0,
		   "condition: rcond(U11) %.3f, rcond(CARE) %.3f, sep %.3f, ferr %.2e", in.rcond_u11, in.rcond, in.sep, in.ferr);
		ok(fabs(in.p_min - (r3 - 1)) < 1e-13 && fabs(in.p_max - (r3 + 1)) < 1e-13, "eig P = sqrt3 -+ 1");
		ok(in.cl_max_re < 0 && fabs(in.cl_max_re + r3 / 2) < 1e-13, "max Re closed loop -sqrt3/2");
	}
	/* scalar a = b = q = r = 1: P = 1 + sqrt2, closed loop -sqrt2 */
	{
		double one = 1, p, k;
		double complex l;
		int c = dl_lqr(DL_MAT(1, 1, &one), DL_MAT(1, 1, &one), DL_MAT(1, 1, &one), DL_MAT(1, 1, &one), &k, &l, &p,
		               &in, &e);
		ok(c == DL_OK && fabs(p - (1 + sqrt(2.0))) < 1e-13, "scalar: P = 1 + sqrt2 (%.17g)", p);
		ok(fabs(k - p) < 1e-13 && cabs(l + sqrt(2.0)) < 1e-13, "K = P, closed loop -sqrt2");
	}
	/* scalar in general: P = r (a + sqrt(a^2 + b^2 q / r)) / b^2; a stable a */
	{
		double a = -2, b = 3, q = 5, r = 0.5, p, want = r * (a + sqrt(a * a + b * b * q / r)) / (b * b);
		int c = dl_care(DL_MAT(1, 1, &a), DL_MAT(1, 1, &b), DL_MAT(1, 1, &q), DL_MAT(1, 1, &r), &p, &in, &e);
		ok(c == DL_OK && fabs(p - want) < 1e-14, "scalar a=-2 b=3 q=5 r=0.5: P = %.17g (want %.17g)", p, want);
	}
	/* stabilisable, not controllable: A = diag(-1, 1), B = e2: P = diag(1/2, 1 + sqrt2) */
	{
		double A[4] = { -1, 0, 0, 1 }, B[2] = { 0, 1 }, Q[4] = { 1, 0, 0, 1 }, R = 1;
		double want[4] = { 0.5, 0, 0, 1 + sqrt(2.0) };
		int c = dl_care(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(2, 2, Q), DL_MAT(1, 1, &R), P, &in, &e);
		ok(c == DL_OK && maxdiff(4, P, want) < 1e-13, "uncontrollable stable mode: P = diag(1/2, 1+sqrt2) (%s)", e.msg);
		ok(in.pbh_min > 0.1, "PBH margin of the unstable mode %.3f", in.pbh_min);
	}
	/* Q = 0 on an unstable mode: P = 2a/b^2 r (the mirror), closed loop -a */
	{
		double a = 1, b = 1, z = 0, r = 1, p;
		int c = dl_care(DL_MAT(1, 1, &a), DL_MAT(1, 1, &b), DL_MAT(1, 1, &z), DL_MAT(1, 1, &r), &p, &in, &e);
		ok(c == DL_OK && fabs(p - 2) < 1e-13 && fabs(in.cl_max_re + 1) < 1e-13, "Q = 0, a = 1: P = 2, closed loop -1");
	}
	/* a complex unstable pair, controllable: rotation 0.5 +- 2i and a stable mode */
	{
		double A[9] = { 0.5, -2, 0, 2, 0.5, 0, 0, 0, -1 }, B[3] = { 1, 0, 1 }, Q[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, R = 2;
		int c = dl_lqr(DL_MAT(3, 3, A), DL_MAT(3, 1, B), DL_MAT(3, 3, Q), DL_MAT(1, 1, &R), K, cl, P, &in, &e);
		ok(c == DL_OK && in.residual < 1e-14 && in.cl_max_re < 0, "complex unstable pair controlled: residual %.2e, "
		   "max Re %.3f (%s)", in.residual, in.cl_max_re, e.msg);
	}
}

static void refusals(void)
{
	dl_err e = { 0 };
	double P[9], one = 1, zero = 0;
	double I2[4] = { 1, 0, 0, 1 };
	int c;

	/* unstable mode 1 out of reach of B = e2 */
	{
		double A[4] = { 1, 0, 0, -1 }, B[2] = { 0, 1 };
		c = dl_care(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(2, 2, I2), DL_MAT(1, 1, &one), P, NULL, &e);
		refused(c, DL_EDATA, &e, "not stabilisable: the mode lambda = 1+0i of A (unstable)", "unstabilisable pair");
	}
	/* an uncontrollable complex pair 0.5 +- 2i */
	{
		double A[9] = { 0.5, -2, 0, 2, 0.5, 0, 0, 0, -1 }, B[3] = { 0, 0, 1 }, Q[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
		c = dl_care(DL_MAT(3, 3, A), DL_MAT(3, 1, B), DL_MAT(3, 3, Q), DL_MAT(1, 1, &one), P, NULL, &e);
		refused(c, DL_EDATA, &e, "lambda = 0.5+2i", "uncontrollable complex pair");
	}
	/* a Jordan block at 0 driven on its top state only: the axis mode is out of reach */
	{
		double A[4] = { 0, 0, 1, 0 }, B[2] = { 1, 0 };
		c = dl_care(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(2, 2, I2), DL_MAT(1, 1, &one), P, NULL, &e);
		refused(c, DL_EDATA, &e, "on the imaginary axis", "uncontrollable mode at 0");
	}
	{
		double B0[2] = { 0, 0 }, A[4] = { -1, 0, 0, -2 };
		dl_err_clear(&e);
		c = dl_care(DL_MAT(2, 2, A), DL_MAT(2, 1, B0), DL_MAT(2, 2, I2), DL_MAT(1, 1, &one), P, NULL, &e);
		ok(c == DL_OK, "B = 0 with a Hurwitz A is stabilisable (P = the Lyapunov solution) (%s)", e.msg);
		ok(fabs(P[0] - 0.5) < 1e-14 && fabs(P[3] - 0.25) < 1e-14, "P = diag(1/2, 1/4)");
	}
	/* Q = 0 on an integrator: the only P >= 0 is 0, which does not stabilise */
	c = dl_care(DL_MAT(1, 1, &zero), DL_MAT(1, 1, &one), DL_MAT(1, 1, &zero), DL_MAT(1, 1, &one), P, NULL, &e);
	refused(c, DL_ENUM, &e, "no stabilising solution", "Q = 0 on an integrator");

	/* shapes and values: one row per refusal */
	{
		static const double A[6] = { 0, 0, 1, 0, 0, 0 }, B[3] = { 0, 1, 1 }, B2[4] = { 0, 1, 1, 0 };
		static const double Qa[4] = { 1, 0.5, 0.4, 1 }, Ra[4] = { 1, 0.3, 0.2, 1 }, Rn[4] = { 1, 2, 2, 1 };
		static const double Qn[4] = { 1, 0, 0, -1e-3 }, nanA[4] = { 0, 0, NAN, 0 }, Id[4] = { 1, 0, 0, 1 };
		static const double r1 = 1, r0 = 0, rneg = -1;
		static const struct {
			dl_mat A, B, Q, R;
			int code;
			const char *msg, *name;
		} bad[] = {
			{ { 2, 3, A }, { 2, 1, B }, { 2, 2, Id }, { 1, 1, &r1 }, DL_EUSAGE, "A is 2 x 3, must be 2 x 2", "non-square A" },
			{ { 2, 2, Id }, { 3, 1, B }, { 2, 2, Id }, { 1, 1, &r1 }, DL_EUSAGE, "B is 3 x 1, must be 2 x 1", "B rows" },
			{ { 2, 2, Id }, { 2, 1, B }, { 2, 1, Id }, { 1, 1, &r1 }, DL_EUSAGE, "Q is 2 x 1, must be 2 x 2", "non-square Q" },
			{ { 2, 2, Id }, { 2, 1, B }, { 2, 2, Id }, { 2, 2, Id }, DL_EUSAGE, "R is 2 x 2, must be 1 x 1", "R size" },
			{ { 0, 0, NULL }, { 0, 1, B }, { 2, 2, Id }, { 1, 1, &r1 }, DL_EUSAGE, "A is 0 x 0: empty", "empty A" },
			{ { 2, 2, A }, { 2, 1, B }, { 2, 2, Qa }, { 1, 1, &r1 }, DL_EDATA, "Q is not symmetric", "asymmetric Q" },
			{ { 2, 2, A }, { 2, 2, B2 }, { 2, 2, Id }, { 2, 2, Ra }, DL_EDATA, "R is not symmetric", "asymmetric R" },
			{ { 2, 2, A }, { 2, 2, B2 }, { 2, 2, Id }, { 2, 2, Rn }, DL_EDATA, "R is not positive definite", "indefinite R" },
			{ { 2, 2, A }, { 2, 1, B }, { 2, 2, Id }, { 1, 1, &r0 }, DL_EDATA, "R is not positive definite", "R = 0" },
			{ { 2, 2, A }, { 2, 1, B }, { 2, 2, Id }, { 1, 1, &rneg }, DL_EDATA, "R is not positive definite", "R = -1" },
			{ { 2, 2, A }, { 2, 1, B }, { 2, 2, Qn }, { 1, 1, &r1 }, DL_EDATA, "Q is not positive semidefinite",
			  "indefinite Q" },
			{ { 2, 2, nanA }, { 2, 1, B }, { 2, 2, Id }, { 1, 1, &r1 }, DL_EDATA, "A(1,2) is not finite", "NaN in A" },
		};
		for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
			c = dl_care(bad[k].A, bad[k].B, bad[k].Q, bad[k].R, P, NULL, &e);
			refused(c, bad[k].code, &e, bad[k].msg, bad[k].name);
		}
	}
	{
		double A[4] = { 0, 0, 1, 0 }, B[2] = { 0, 1 }, Qt[4] = { 1, 0.5 + 1e-16, 0.5, 1 };
		dl_err_clear(&e);
		c = dl_care(DL_MAT(2, 2, A), DL_MAT(2, 1, B), DL_MAT(2, 2, Qt), DL_MAT(1, 1, &one), P, NULL, &e);
		ok(c == DL_OK, "an asymmetry of one ulp is accepted (its symmetric part used) (%s)", e.msg);
	}
}

/* one line "TAG v v v ..." with exactly k numbers into x */
static int read_row(FILE *f, const char *tag, int k, double *x)
{
	char *line = NULL, *p, *end;
	size_t cap = 0;
	int got = 0, okay = 0;
	if (getline(&line, &cap, f) > 0 && strncmp(line, tag, strlen(tag)) == 0) {
		p = line + strlen(tag);
		for (; got < k; got++) {
			x[got] = strtod(p, &end);
			if (end == p)
				break;
			p = end;
		}
		okay = got == k;
	}
	free(line);
	return okay;
}

static void against_scipy(void)
{
	const char *top = getenv("DL_TOP");
	char cmd[4096];
	FILE *f;
	int ncase = 0, nstab = 0, nfail = 0, nmax = 0, st;
	double worst_diff = 0, worst_res = 0, worst_sres = 0, worst_ferr = 0, min_rcond = 1, worst_cl = -INFINITY;

	snprintf(cmd, sizeof cmd, "%s/tests/scipy/care_cases.py", top ? top : ".");
	if (!(f = fopen(cmd, "r"))) {
		ok(0, "%s not found: run through tests/run, or set DL_TOP to the repository top", cmd);
		return;
	}
	fclose(f);
	snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s/tests/scipy/care_cases.py' 60 2>&1", top ? top : ".");
	if (!(f = popen(cmd, "r"))) {
		skip("cannot run /usr/bin/python3");
		return;
	}
	for (;;) {
		char *line = NULL, kind[16] = "";
		size_t cap = 0;
		int id, n, m, c;
		if (getline(&line, &cap, f) <= 0) {
			free(line);
			break;
		}
		if (sscanf(line, "case %d %d %d %15s", &id, &n, &m, kind) != 4 || n < 1 || n > 8 || m < 1 || m > n) {
			diag("python: %s", line);
			free(line);
			continue;
		}
		free(line);
		double A[64], B[64], Q[64], R[64], Ps[64], P[64], K[64];
		double complex cl[8];
		dl_care_info in;
		dl_err e = { 0 };
		if (!read_row(f, "A", n * n, A) || !read_row(f, "B", n * m, B) || !read_row(f, "Q", n * n, Q) ||
		    !read_row(f, "R", m * m, R) || !read_row(f, "P", n * n, Ps)) {
			ok(0, "case %d: malformed rows from care_cases.py", id);
			break;
		}
		ncase++;
		nstab += strcmp(kind, "stab") == 0;
		nmax += n == 8;
		c = dl_lqr(DL_MAT(n, n, A), DL_MAT(n, m, B), DL_MAT(n, n, Q), DL_MAT(m, m, R), K, cl, P, &in, &e);
		double d = 0, s = 0;
		for (int i = 0; i < n * n; i++) {
			d += (P[i] - Ps[i]) * (P[i] - Ps[i]);
			s += Ps[i] * Ps[i];
		}
		d = sqrt(d / s);
		if (c != DL_OK || !(d <= 1e-8) || !(in.residual <= 1e-10) || !(in.cl_max_re < 0)) {
			nfail++;
			diag("case %d (n %d m %d %s): code %d %s; rel diff %.3g residual %.3g", id, n, m, kind, c, e.msg, d,
			     in.residual);
			continue;
		}
		worst_diff = fmax(worst_diff, d);
		worst_res = fmax(worst_res, in.residual);
		worst_sres = fmax(worst_sres, in.residual_scaled);
		worst_ferr = fmax(worst_ferr, in.ferr);
		min_rcond = fmin(min_rcond, in.rcond);
		worst_cl = fmax(worst_cl, in.cl_max_re);
	}
	st = pclose(f);
	if (st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 77) {
		skip("scipy absent (care_cases.py exit 77)");
		return;
	}
	ok(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0, "care_cases.py ran (status %d)", st);
	ok(ncase >= 50 && nstab >= 5 && nmax >= 1, "%d random cases from scipy, %d stabilisable but not controllable, %d "
	   "with n = 8", ncase, nstab, nmax);
	ok(ncase > 0 && nfail == 0, "all agree with scipy.linalg.solve_continuous_are: %d failures; worst ||P - P_scipy||_F / ||P||_F "
	   "%.2e (<= 1e-8), worst residual %.2e (<= 1e-10)", nfail, worst_diff, worst_res);
	diag("scipy cases: worst scaled residual %.2e, worst SB02QD forward error bound %.2e, smallest rcond(CARE) %.2e, "
	     "closed loops max Re %.3g", worst_sres, worst_ferr, min_rcond, worst_cl);
}

int main(void)
{
	closed_forms();
	refusals();
	against_scipy();
	return done_testing();
}
