/* fft.h: real discrete Fourier transforms of fixed size.  The only module
 * that includes FFTW3.  Plan once, execute many times on the same buffers
 * (FFTW's planning-apart-from-execution rule).
 *
 * Forward (r2c): X[k] = sum_{j<n} x[j] exp(-2 pi i j k / n), k = 0..n/2,
 * unnormalised, as FFTW and numpy.fft.rfft.  Complex values are stored
 * interleaved (re, im) in dl_fft_cplx(), n/2+1 of them.
 * Inverse (c2r): x[j] = sum_k X[k] exp(+2 pi i j k / n) over the full
 * Hermitian spectrum, unnormalised (divide by n for the inverse of forward).
 */
#ifndef DL_FFT_H
#define DL_FFT_H

#include "err.h"

typedef struct dl_fft dl_fft;

enum { DL_FFT_FORWARD = 0, DL_FFT_INVERSE = 1 };
/* effort: 0 = FFTW_ESTIMATE (no timing, deterministic), 1 = FFTW_MEASURE */
dl_fft *dl_fft_alloc(int n, int direction, int effort, dl_err *e);
double *dl_fft_real(dl_fft *f);     /* n reals: input of forward, output of inverse */
double *dl_fft_cplx(dl_fft *f);     /* 2*(n/2+1) doubles: output of forward, input of inverse */
void dl_fft_exec(dl_fft *f);
void dl_fft_free(dl_fft *f);

#endif
