/* floquet_time: dl_floquet_compute in the library, both schemes, on one
 * periodic system; the numbers bench/floquet_bench.sh sets against the
 * SciPy peer.
 *
 *   floquet_time FILE REPS [SCHEME]
 *
 * FILE is an LTV stream (linearize or fourier-approx).  Each scheme (gauss,
 * cvode; only SCHEME if given, for a profiler) runs REPS times, one after
 * the other, with the library's defaults; per scheme the median and
 * best wall time of the whole call (monodromy, eig, modes, Liouville), and
 * of the monodromy alone.  Then the largest difference of the natural
 * frequencies f = Im lambda / 2 pi [Hz] and of |mu| between the schemes,
 * row by row (both sorted by f, then Re lambda).  Prints one line per
 * scheme: "scheme steps evals total_med_s total_best_s monodromy_med_s
 * monodromy_best_s" and "max_df_hz max_dmu".
 */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "floquet.h"
#include "ltv.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

int main(int argc, char **argv)
{
	dl_ltv L;
	dl_err e = {0};
	dl_floquet F[2];
	int reps = argc > 2 ? atoi(argv[2]) : 20;
	double *tt, *tm;

	if (argc < 3 || reps < 1) {
		fprintf(stderr, "usage: floquet_time FILE REPS [SCHEME]\n");
		return 2;
	}
	if (dl_ltv_read(argv[1], &L, &e) != DL_OK) {
		fprintf(stderr, "floquet_time: %s\n", e.msg);
		return 1;
	}
	tt = malloc(2 * reps * sizeof *tt);
	tm = tt + reps;
	for (int s = 0; s < 2; s++) {
		dl_floquet_opts o;
		dl_floquet_opts_default(&o);
		o.scheme = s == 0 ? DL_FLOQ_GAUSS : DL_FLOQ_CVODE;
		if (argc > 3 && strcmp(argv[3], dl_floquet_scheme_name(o.scheme)) != 0) {
			memset(&F[s], 0, sizeof F[s]);
			continue;
		}
		for (int r = 0; r < reps; r++) {
			double t0 = now();
			if (dl_floquet_compute(&L, &o, &F[s], &e) != DL_OK) {
				fprintf(stderr, "floquet_time: %s: %s\n", dl_floquet_scheme_name(o.scheme), e.msg);
				return 1;
			}
			tt[r] = now() - t0;
			tm[r] = F[s].secs_integ;
			if (r < reps - 1)
				dl_floquet_free(&F[s]);
		}
		qsort(tt, reps, sizeof *tt, cmp_d);
		qsort(tm, reps, sizeof *tm, cmp_d);
		printf("%s %ld %ld %.4g %.4g %.4g %.4g\n", dl_floquet_scheme_name(o.scheme), F[s].stats.steps,
		       F[s].stats.rhs_evals, tt[reps / 2], tt[0], tm[reps / 2], tm[0]);
	}
	if (argc <= 3) {
		double df = 0, dmu = 0;
		for (int j = 0; j < F[0].n2; j++) {
			df = fmax(df, fabs(cimag(F[0].lambda[j]) - cimag(F[1].lambda[j])) / (2 * M_PI));
			dmu = fmax(dmu, cabs(F[0].mu[j] - F[1].mu[j]));
		}
		printf("%.3g %.3g\n", df, dmu);
	}
	dl_floquet_free(&F[0]);
	dl_floquet_free(&F[1]);
	dl_ltv_free(&L);
	free(tt);
	return 0;
}
