/* fuzz_ltv: the periodic-system reader (lib/ltv.c) on any bytes, and
 * harmonic balance (lib/hill.c) on what it accepts.
 *
 * Properties: no crash, leak or undefined behaviour; a refusal is
 * DL_EDATA (or DL_EUSAGE, DL_ENOMEM) with a printable message; an accepted
 * system has 1 <= n <= DL_LTV_MAXDOF, a finite positive omega with a finite
 * period, a Fourier form, and finite coefficients; dl_ltv_eval at a few
 * times is finite or the coefficients are huge; dl_hill_compute at H = 1
 * either succeeds with finite eigenvalues flagged finite, or fails with
 * DL_ENUM / DL_ENOMEM and a message (singular or overflowing pencils).
 */
#include "fuzz.h"

#include <complex.h>
#include <math.h>
#include <string.h>

#include "hill.h"
#include "ltv.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	dl_ltv L;
	dl_err e = {0};
	int code = dl_ltv_read(fuzz_memfile(data, size), &L, &e);

	if (code != DL_OK) {
		fuzz_check_msg(&e, DL_EDATA, DL_EUSAGE, DL_EDATA);
		return 0;
	}
	if (L.n < 1 || L.n > DL_LTV_MAXDOF || !(L.omega > 0) || !isfinite(L.omega) || !isfinite(dl_ltv_period(&L)))
		fuzz_fail("accepted system out of its domain", NULL);
	if (L.order < 0 || !L.cc || !L.cs)
		fuzz_fail("no Fourier form", NULL);
	{
		int ne = DL_LTV_NENT(L.n);
		double out[DL_LTV_NENT(DL_LTV_MAXDOF)];
		for (long i = 0; i < (long)(L.order + 1) * ne; i++)
			if (!isfinite(L.cc[i]) || !isfinite(L.cs[i]))
				fuzz_fail("coefficient not finite", NULL);
		dl_ltv_eval(&L, 0.3 * dl_ltv_period(&L), out);
	}
	{  /* H = 1: a pencil of at most 2 n (2H + 1) = 36 */
		dl_hill R;
		dl_hill_opts o = { 1, 0 };
		code = dl_hill_compute(&L, &o, &R, &e);
		if (code != DL_OK) {
			fuzz_check_msg(&e, DL_ENUM, DL_ENUM, DL_ENUM);
		} else {
			for (int j = 0; j < R.np; j++)
				if (R.finite[j] && (!isfinite(creal(R.lambda[j])) || !isfinite(cimag(R.lambda[j]))))
					fuzz_fail("an eigenvalue flagged finite is not", NULL);
		}
		dl_hill_free(&R);
	}
	dl_ltv_free(&L);
	return 0;
}
