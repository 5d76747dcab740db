/* fftw_loop: the limit for stft's transform work, and our engine beside it.
 *
 *   fftw_loop N NPERSEG NOVERLAP REPS [estimate|measure]
 *
 * Signal x_j = sin(2 pi (40.3 t + 30 t^2)) + 0.3 cos(2 pi 123.4 t) + 0.7,
 * t = j/1000 (the same as bench/stft_peer.py).  Two timings of the same
 * one-sided PSD frames (hann, detrend constant, density), best of REPS:
 *
 *   bare    a plain FFTW r2c plan loop: window multiply, fftw_execute,
 *           |X|^2 times the scale; no detrend, no doubling, no checks:
 *           the least work that gives these numbers' magnitudes
 *   engine  dl_stft_frame (lib/spectral.c) on the same frames
 *
 * This is the one file besides lib/fft.c that calls FFTW: it is the peer
 * that lib/fft.h is measured against.  Prints "bare_s engine_s frames".
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <fftw3.h>

#include "spectral.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
	long n, nframes;
	int nperseg, noverlap, reps, step, nf, measure;
	double *x, *out, *in, *w, best_bare = INFINITY, best_eng = INFINITY, sum = 0, S, sw2 = 0;
	fftw_complex *X;
	fftw_plan p;
	dl_stft_opts o;
	dl_stft *s;
	dl_err e = {0};

	if (argc < 5) {
		fputs("usage: fftw_loop N NPERSEG NOVERLAP REPS [estimate|measure]\n", stderr);
		return 2;
	}
	n = atol(argv[1]);
	nperseg = atoi(argv[2]);
	noverlap = atoi(argv[3]);
	reps = atoi(argv[4]);
	measure = argc > 5 && strcmp(argv[5], "measure") == 0;
	step = nperseg - noverlap;
	nf = nperseg / 2 + 1;
	x = malloc(n * sizeof *x);
	out = malloc(nf * sizeof *out);
	for (long j = 0; j < n; j++) {
		double t = j / 1000.0;
		x[j] = sin(2 * M_PI * (40.3 * t + 30 * t * t)) + 0.3 * cos(2 * M_PI * 123.4 * t) + 0.7;
	}

	dl_stft_opts_default(&o);
	o.nperseg = nperseg;
	o.noverlap = noverlap;
	o.fs = 1000;
	o.effort = measure;
	if (dl_stft_opts_check(&o, &e) != DL_OK || !(s = dl_stft_alloc(&o, &e))) {
		fprintf(stderr, "fftw_loop: %s\n", e.msg);
		return 1;
	}
	nframes = dl_stft_nframes(s, n);
	w = malloc(nperseg * sizeof *w);
	memcpy(w, dl_stft_window(s), nperseg * sizeof *w);
	for (int i = 0; i < nperseg; i++)
		sw2 += w[i] * w[i];
	S = 2 / (o.fs * sw2);

	in = fftw_alloc_real(nperseg);
	X = fftw_alloc_complex(nf);
	p = fftw_plan_dft_r2c_1d(nperseg, in, X, measure ? FFTW_MEASURE : FFTW_ESTIMATE);
	for (int r = 0; r < reps; r++) {
		double t0 = now();
		for (long j = 0; j < nframes; j++) {
			const double *seg = x + j * step;
			for (int i = 0; i < nperseg; i++)
				in[i] = seg[i] * w[i];
			fftw_execute(p);
			for (int k = 0; k < nf; k++)
				out[k] = S * (X[k][0] * X[k][0] + X[k][1] * X[k][1]);
			sum += out[1];
		}
		best_bare = fmin(best_bare, now() - t0);
		t0 = now();
		for (long j = 0; j < nframes; j++) {
			dl_stft_frame(s, x + j * step, out, NULL);
			sum += out[1];
		}
		best_eng = fmin(best_eng, now() - t0);
	}
	printf("%.6f %.6f %ld\n", best_bare, best_eng, nframes);
	fprintf(stderr, "# checksum %g\n", sum);
	fftw_destroy_plan(p);
	fftw_free(in);
	fftw_free(X);
	dl_stft_free(s);
	free(w);
	free(x);
	free(out);
	return 0;
}
