/* fft.c: see fft.h. */
#include "fft.h"

#include <stdlib.h>

#include <fftw3.h>

struct dl_fft {
	double *re;
	fftw_complex *c;
	fftw_plan p;
};

dl_fft *dl_fft_alloc(int n, int direction, int effort, dl_err *e)
{
	dl_fft *f;
	unsigned flags = effort ? FFTW_MEASURE : FFTW_ESTIMATE;

	if (n < 1)
		return dl_err_set(e, DL_EUSAGE, "FFT size %d must be positive", n), NULL;
	f = calloc(1, sizeof *f);
	if (!f)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	f->re = fftw_alloc_real(n);
	f->c = fftw_alloc_complex(n / 2 + 1);
	if (!f->re || !f->c)
		goto nomem;
	/* FFTW_MEASURE overwrites the arrays while planning: plan first, then
	 * the caller fills them. */
	f->p = direction == DL_FFT_FORWARD ? fftw_plan_dft_r2c_1d(n, f->re, f->c, flags)
	                                   : fftw_plan_dft_c2r_1d(n, f->c, f->re, flags | FFTW_DESTROY_INPUT);
	if (!f->p) {
		dl_fft_free(f);
		return dl_err_set(e, DL_ENUM, "FFTW could not plan a size-%d transform", n), NULL;
	}
	return f;
nomem:
	dl_fft_free(f);
	return dl_err_set(e, DL_ENOMEM, "out of memory for a size-%d FFT", n), NULL;
}

double *dl_fft_real(dl_fft *f) { return f->re; }
double *dl_fft_cplx(dl_fft *f) { return (double *)f->c; }
void dl_fft_exec(dl_fft *f) { fftw_execute(f->p); }

void dl_fft_free(dl_fft *f)
{
	if (!f)
		return;
	if (f->p)
		fftw_destroy_plan(f->p);
	fftw_free(f->re);
	fftw_free(f->c);
	free(f);
}
