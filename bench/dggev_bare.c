/* dggev_bare: our overhead around LAPACK dggev, on the pencils harmonic-
 * balance solves.
 *
 *   dggev_bare FILE H REPS
 *
 * FILE is an LTV stream (linearize or fourier-approx).  The Hill pencil of
 * harmonics 0..H (dl_hill_pencil, size np = 2 n (2H+1)) is built once, then
 * three timings, best of REPS each:
 *
 *   bare    LAPACK dggev (right vectors) on copies of A and B, workspace
 *           queried and allocated once outside the loop: the least work
 *           that gives these eigenvalues and vectors
 *   pencil  dl_eig_pencil (lib/eig.c): copies, norms, workspace query and
 *           allocation per call, the infinite-eigenvalue test, complex
 *           eigenvectors unpacked
 *   hill    dl_hill_compute (lib/hill.c): build + dl_eig_pencil + the
 *           harmonic weights and the selection of the physical eigenvalues
 *
 * Prints "np bare_s pencil_s hill_s pencil/bare hill/bare".  Besides
 * lib/eig.c this is the only file that calls LAPACK: it is the peer that
 * lib/eig.h is measured against.
 */
#include <lapack.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eig.h"
#include "hill.h"
#include "ltv.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv)
{
	dl_ltv L;
	dl_err e = {0};
	dl_hill_opts ho = {0};
	double *A = NULL, *B = NULL;
	int np = 0, reps;

	if (argc != 4) {
		fprintf(stderr, "usage: dggev_bare FILE H REPS\n");
		return 2;
	}
	ho.H = atoi(argv[2]);
	reps = atoi(argv[3]);
	memset(&L, 0, sizeof L);
	if (dl_ltv_read(argv[1], &L, &e) != DL_OK || dl_hill_pencil(&L, &ho, &A, &B, &np, &e) != DL_OK) {
		fprintf(stderr, "dggev_bare: %s\n", e.msg);
		return 1;
	}
	size_t nn = (size_t)np * np;
	double *a = malloc(2 * nn * sizeof *a), *b = a + nn, *ar = malloc(3 * (size_t)np * sizeof *ar), *vr = malloc(nn * sizeof *vr);
	double q, *work;
	double complex *lam = malloc(np * sizeof *lam), *V = malloc(nn * sizeof *V);
	int *fin = malloc(np * sizeof *fin);
	lapack_int N = np, ld = np, one = 1, lwork = -1, info = 0;
	char jl = 'N', jr = 'V';
	double tb = INFINITY, tp = INFINITY, th = INFINITY;

	LAPACK_dggev(&jl, &jr, &N, a, &ld, b, &ld, ar, ar + np, ar + 2 * np, NULL, &one, vr, &ld, &q, &lwork, &info);
	lwork = (lapack_int)q;
	work = malloc((size_t)lwork * sizeof *work);
	for (int r = 0; r < reps; r++) {
		double t0 = now();
		memcpy(a, A, nn * sizeof *a);
		memcpy(b, B, nn * sizeof *b);
		LAPACK_dggev(&jl, &jr, &N, a, &ld, b, &ld, ar, ar + np, ar + 2 * np, NULL, &one, vr, &ld, work, &lwork, &info);
		tb = fmin(tb, now() - t0);
		if (info != 0) {
			fprintf(stderr, "dggev_bare: dggev INFO = %d\n", (int)info);
			return 1;
		}
		t0 = now();
		if (dl_eig_pencil(np, A, B, lam, fin, V, NULL, &e) != DL_OK) {
			fprintf(stderr, "dggev_bare: %s\n", e.msg);
			return 1;
		}
		tp = fmin(tp, now() - t0);
		dl_hill R;
		t0 = now();
		if (dl_hill_compute(&L, &ho, &R, &e) != DL_OK) {
			fprintf(stderr, "dggev_bare: %s\n", e.msg);
			return 1;
		}
		th = fmin(th, now() - t0);
		dl_hill_free(&R);
	}
	printf("%d %.4g %.4g %.4g %.3f %.3f\n", np, tb, tp, th, tp / tb, th / tb);
	free(a);
	free(ar);
	free(vr);
	free(work);
	free(lam);
	free(V);
	free(fin);
	free(A);
	free(B);
	dl_ltv_free(&L);
	return 0;
}
