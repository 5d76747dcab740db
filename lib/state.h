/* state.h: the integrator's state vector of a driveline run, written down
 * once (lib/sim, lib/orbit).
 *
 *   u = (q_h, qd, x),  size 2 ndof + nx
 *
 * q_h is the model's q except that the 3-DOF misalignment is carried as
 * delta_h = delta - delta0(t), delta0(t) = delta0 + delta0_rate t: delta_h is
 * a micro-radian signal on a 0.2 rad offset, and the relative tolerance must
 * act on delta_h itself, not on delta.  (With delta as state, rtol 1e-9 left
 * 6e-5 of the range of delta_h as error after 10 s; tests/unit/test_sim.c.)
 * qd is the model's qd unchanged except d(delta_h)/dt = ddelta -
 * delta0_rate.  x are the drive's own states (armature current, a PID's
 * integral; lib/drive.h), nx of them, carried as they are.
 */
#ifndef DL_STATE_H
#define DL_STATE_H

#include "model.h"

#define DL_MAX_DOF 3
#define DL_MAX_DRIVE_STATES 4
#define DL_STATE_MAX (2 * DL_MAX_DOF + DL_MAX_DRIVE_STATES)

typedef struct dl_state_map {
	const dl_model *m;
	int n;       /* ndof */
	int nx;      /* drive states, at u + 2 n */
	int size;    /* 2 n + nx */
	int idelta;  /* index of delta in q, -1 when delta is prescribed (2-DOF) */
} dl_state_map;

/* nx in 0..DL_MAX_DRIVE_STATES. */
void dl_state_map_init(dl_state_map *s, const dl_model *m, int nx);
/* u at time t -> the model's q, qd (each ndof; the drive states stay at
 * u + 2 n). */
void dl_state_unpack(const dl_state_map *s, double t, const double *u, double *q, double *qd);
/* The inverse for the first 2 ndof entries of u. */
void dl_state_pack(const dl_state_map *s, double t, const double *q, const double *qd, double *u);

#endif
