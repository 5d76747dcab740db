/* test_ltv.c: the periodic-system reader (lib/ltv.c) on bad input, and
 * harmonic balance (lib/hill.c) on singular pencils.
 *
 * Faults of issue 10:
 *   B  an omega so small that the period 2 pi / omega overflows to inf
 *      (4.9e-324) was accepted: refused, naming the period;
 *   L  a huge "# ndof" (1e300) was converted to long before its range was
 *      checked (undefined behaviour: UBSan's float-cast-overflow in the
 *      sanitized pass): refused as out of range;
 *   F  an LTV stream cut short by its producer ("# FAILED:"), in the
 *      header or among the records: refused, naming the upstream failure;
 *   H  a singular pencil (all-zero M, C, K; rank-deficient M and K with a
 *      common null vector and C = 0): DL_ENUM, where dggev returned
 *      alpha = beta = 0 pairs and harmonic-balance printed them as
 *      eigenvalues.  Controls: a singular M alone (a regular pencil with
 *      infinite eigenvalues) and the Mathieu dataset still succeed.
 * Oracles: det(lambda^2 M + lambda C + K) = 0 identically is checked by
 * hand for each singular case (the comments give the null vector).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hill.h"
#include "ltv.h"
#include "scratch.h"
#include "tap.h"

#define HEAD1 "# ltv = fourier\n# ndof = 1\n"
#define COLS1 "# columns: k Mc_1_1 Cc_1_1 Kc_1_1 Ms_1_1 Cs_1_1 Ks_1_1\n"
#define ROWS1 "0 1 0.1 1 0 0 0\n1 0 0 -1 0 0 0\n"

static void expect(const char *name, const char *text, int want, const char *sub1, const char *sub2)
{
	dl_ltv L;
	dl_err e = {0};
	int code = dl_ltv_read(t_text(name, text), &L, &e);
	int good = code == want && (!sub1 || strstr(e.msg, sub1)) && (!sub2 || strstr(e.msg, sub2));
	if (!ok(good, "%s: code %d (want %d)", name, code, want))
		diag("message: %s", e.msg);
	dl_ltv_free(&L);
}

static void reader(void)
{
	expect("good.ltv", HEAD1 "# omega = 2\n" COLS1 ROWS1, DL_OK, NULL, NULL);
	/* B */
	expect("omega-tiny.ltv", HEAD1 "# omega = 4.9e-324\n" COLS1 ROWS1, DL_EDATA,
	       "omega = 4.94066e-324: the period 2 pi / omega overflows", NULL);
	expect("omega-small.ltv", HEAD1 "# omega = 1e-308\n" COLS1 ROWS1, DL_EDATA, "period 2 pi / omega overflows", NULL);
	expect("omega-ok.ltv", HEAD1 "# omega = 1e-300\n" COLS1 ROWS1, DL_OK, NULL, NULL);
	expect("omega-zero.ltv", HEAD1 "# omega = 0\n" COLS1 ROWS1, DL_EDATA, "must be positive", NULL);
	/* samples at a huge period: t_j = j T / ns compared without overflow
	 * (3 T overflows) */
	expect("samples-bigT.ltv", "# ltv = samples\n# ndof = 1\n# omega = 1e-307\n# columns: t[s] M_1_1 C_1_1 K_1_1\n"
	       "0 1 0 1\n1.5707963267948967e+307 1 0 1\n3.1415926535897933e+307 1 0 1\n4.71238898038469e+307 1 0 1\n",
	       DL_OK, NULL, NULL);
	/* L */
	expect("ndof-huge.ltv", "# ltv = fourier\n# ndof = 1e300\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "ndof = 1e+300: want an integer 1..6", NULL);
	expect("ndof-neghuge.ltv", "# ltv = fourier\n# ndof = -1e300\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "want an integer 1..6", NULL);
	expect("ndof-frac.ltv", "# ltv = fourier\n# ndof = 1.5\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "ndof = 1.5: want an integer", NULL);
	expect("ndof-empty.ltv", "# ltv = fourier\n# ndof =\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "header value ndof is empty", NULL);
	expect("ndof-hex.ltv", "# ltv = fourier\n# ndof = 0x1\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "ndof = '0x1' is not a finite number", NULL);
	/* F */
	expect("failed-rows.ltv", "# tool = fourier-approx\n" HEAD1 "# omega = 2\n" COLS1 "0 1 0.1 1 0 0 0\n"
	       "# FAILED: out of memory\n", DL_EDATA,
	       "failed-rows.ltv:7: the input was cut short by a failure upstream (fourier-approx): out of memory", NULL);
	expect("failed-head.ltv", "# tool = linearize\n# FAILED: --omega 0: must be positive\n", DL_EDATA,
	       "failure upstream (linearize): --omega 0: must be positive", NULL);
	/* messages escape the bytes they echo */
	expect("form.ltv", "# ltv = \x1b]0;x\x07\n# ndof = 1\n# omega = 2\n" COLS1 ROWS1, DL_EDATA,
	       "'# ltv = \\x1B]0;x\\x07': want samples or fourier", NULL);
}

/* A constant 2-dof system (Fourier order 0) with entries M, C, K row-major. */
static void constant2(dl_ltv *L, const double M[4], const double C[4], const double K[4])
{
	dl_err e = {0};
	dl_ltv_init(L, 2, 2.0, &e);
	dl_ltv_alloc_fourier(L, 0, &e);
	for (int i = 0; i < 4; i++) {
		L->cc[i] = M[i];
		L->cc[4 + i] = C[i];
		L->cc[8 + i] = K[i];
	}
}

/* Harmonic balance at H: code want, and for a failure the words sub. */
static void hill_sub(const char *name, const dl_ltv *L, int H, int want, const char *sub)
{
	dl_hill R;
	dl_hill_opts o = { H, 0 };
	dl_err e = {0};
	int code = dl_hill_compute(L, &o, &R, &e);
	int good = code == want && (want == DL_OK || strstr(e.msg, sub));
	if (!ok(good, "%s, H = %d: code %d (want %d)", name, H, code, want))
		diag("message: %s", e.msg);
	else if (want != DL_OK)
		diag("%s", e.msg);
	dl_hill_free(&R);
}

static void hill_case(const char *name, const dl_ltv *L, int H, int want)
{
	hill_sub(name, L, H, want, "the pencil is singular");
}

static void singular_pencils(void)
{
	const double Z[4] = { 0, 0, 0, 0 }, I2[4] = { 1, 0, 0, 1 };
	const double R1[4] = { 1, 1, 1, 1 }, R2[4] = { 2, 2, 2, 2 }, D1[4] = { 1, 0, 0, 0 };
	dl_ltv L;
	dl_err e = {0};
	for (int H = 0; H <= 2; H += 2) {
		/* all zero: every lambda */
		constant2(&L, Z, Z, Z);
		hill_case("M = C = K = 0", &L, H, DL_ENUM);
		dl_ltv_free(&L);
		/* M, K rank one with the common null vector (1, -1), C = 0 */
		constant2(&L, R1, Z, R2);
		hill_case("M = [1 1; 1 1], K = 2 M, C = 0", &L, H, DL_ENUM);
		dl_ltv_free(&L);
		/* the second dof has no mass, damping or stiffness: null vector e2 */
		constant2(&L, D1, Z, D1);
		hill_case("M = K = diag(1, 0), C = 0", &L, H, DL_ENUM);
		dl_ltv_free(&L);
		/* rank one in rounding: null vector (3, -1) of the exact
		 * matrices, not of their doubles (0.1 * 3 != 0.3): singular to
		 * working precision, and C shares it */
		{
			const double Mr[4] = { 0.1, 0.3, 0.3, 0.9 };
			double Cr[4], Kr[4];
			for (int i = 0; i < 4; i++)
				Cr[i] = 0.3 * Mr[i], Kr[i] = 7 * Mr[i];
			constant2(&L, Mr, Cr, Kr);
			hill_case("M = [0.1 0.3; 0.3 0.9], C = 0.3 M, K = 7 M", &L, H, DL_ENUM);
			dl_ltv_free(&L);
		}
		/* control: a singular M alone keeps the pencil regular,
		 * det = (lambda^2 + lambda + 1)(lambda + 1): infinite eigenvalues only */
		constant2(&L, D1, I2, I2);
		hill_case("M = diag(1, 0), C = K = I (regular)", &L, H, DL_OK);
		dl_ltv_free(&L);
	}
	/* time-varying: M = 0, C = 0, K(t) = cos(omega t) (a zero mean): no
	 * lambda makes the quadratic regular (every block zero but K's, whose
	 * Galerkin matrix at H = 0 is 0) */
	dl_ltv_init(&L, 1, 2.0, &e);
	dl_ltv_alloc_fourier(&L, 1, &e);
	L.cc[3 + 2] = 1;
	hill_case("M = C = 0, K = cos 2t", &L, 0, DL_ENUM);
	dl_ltv_free(&L);
	/* control: the hand-written Mathieu dataset */
	{
		char path[4096];
		const char *top = getenv("DL_TOP");
		snprintf(path, sizeof path, "%s/datasets/mathieu/damped-tongue.ltv", top ? top : ".");
		if (dl_ltv_read(path, &L, &e) == DL_OK) {
			hill_case("damped Mathieu (regular)", &L, 4, DL_OK);
			dl_ltv_free(&L);
		} else {
			ok(0, "read %s: %s", path, e.msg);
		}
	}
	/* an omega so large that (H omega)^2 overflows: refused, not solved */
	constant2(&L, I2, Z, I2);
	L.omega = 1e300;
	hill_sub("omega = 1e300: the pencil overflows", &L, 2, DL_ENUM, "infinite or NaN entry");
	dl_ltv_free(&L);
}

int main(void)
{
	reader();
	singular_pencils();
	return done_testing();
}
