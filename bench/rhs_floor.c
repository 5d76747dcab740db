/* rhs_floor.c: cost of one right-hand-side evaluation of the driveline
 * model (dl_model_accel), the floor under any integrator's wall time.
 * usage: rhs_floor [3dof|2dof] [N]   prints ns per evaluation. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "setup.h"

int main(int argc, char **argv)
{
	dl_setup s = {0};
	dl_params p;
	dl_model m;
	dl_err e = {0};
	long N = argc > 2 ? atol(argv[2]) : 2000000;
	double q[3], qd[3], qdd[3], acc = 0;
	struct timespec a, b;

	s.model = argc > 1 ? argv[1] : "3dof";
	dl_setup_add_set(&s, "delta0_deg=15", &e);
	if (dl_setup_model(&s, &p, &m, &e) != DL_OK) {
		fprintf(stderr, "rhs_floor: %s\n", e.msg);
		return 1;
	}
	clock_gettime(CLOCK_MONOTONIC, &a);
	for (long i = 0; i < N; i++) {
		/* a spinning state that changes every call, like a trajectory */
		double t = i * 1e-4;
		q[0] = 340 * t;
		q[1] = m.def->ndof == 3 ? 0.2618 + 1e-6 * sin(t) : 0.01 * sin(800 * t);
		q[2] = 0.01 * sin(800 * t);
		qd[0] = 340;
		qd[1] = m.def->ndof == 3 ? 1e-4 : 8 * cos(800 * t);
		qd[2] = 8 * cos(800 * t);
		dl_model_accel(&m, t, q, qd, 31.168, qdd, NULL);
		acc += qdd[0];
	}
	clock_gettime(CLOCK_MONOTONIC, &b);
	printf("%.1f\n", ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / N);
	fprintf(stderr, "# checksum %g\n", acc);
	dl_params_free(&p);
	return 0;
}
