/* sim.h: a torque-driven spin-up of the driveline model, sampled at a fixed
 * rate.  simulate writes the samples; critical-angle classifies them.
 *
 * State y = (q, qd), 2 ndof.  Drive torque, constant:
 *   Tm = T0 - T_Lc     (seed eq. 3.6 when compensate, T_Lc = -phi0 kt)
 * with T0 given (--torque) or T0 = a J_rigid (--accel a, J_rigid = J1+J2+J3,
 * the inertia of the rigid driveline at the input).
 */
#ifndef DL_SIM_H
#define DL_SIM_H

#include "integ.h"
#include "model.h"

typedef struct dl_sim_opts {
	double Tm;            /* drive torque actually applied [N m] */
	double t_end;         /* [s] */
	double rate;          /* samples per second */
	double delta_init;    /* delta(0) [rad] (3-DOF); NAN: delta0 */
	double twist_init;    /* twist(0) [rad]; NAN: twist0 */
	double speed_init;    /* every shaft at this speed [rad/s], no twist rate */
	dl_integ_opts integ;
	int progress;         /* report on stderr */
	const char *prog;     /* name for progress lines */
} dl_sim_opts;

/* simulate's defaults: 60 s at 1 kHz, rest, CVODE Adams, rtol 1e-9,
 * atol 1e-13 (output error below 1e-6 of each signal's range), no
 * progress; Tm = 0 (the caller sets the drive). */
void dl_sim_opts_default(dl_sim_opts *o);

/* One output sample.  y = (q, qd) of the model; row filled by dl_sim_row(). */
typedef int (*dl_sim_sink)(double t, const double *y, const dl_model_aux *aux, void *user);

/* Drive torque from a target acceleration (rigid driveline) and the
 * seed's compensation of the constant load. */
double dl_sim_torque(const dl_model *m, int have_torque, double torque, double accel, int compensate);

/* Integrate from 0 to t_end, calling sink at t_i = i / rate, i = 0..N
 * (N = the largest with t_N <= t_end).  A sink returning non-zero stops the
 * run early with that value (not an error: *stopped_at tells when).
 * Returns DL_OK, or DL_ENUM with e saying at what time it failed. */
int dl_sim_run(const dl_model *m, const dl_sim_opts *o, dl_sim_sink sink, void *user, double *stopped_at,
               dl_integ_stats *st, dl_err *e);

/* Output columns of simulate (names with units) and a row for a sample. */
extern const char dl_sim_columns[];
int dl_sim_ncols(void);
void dl_sim_row(const dl_model *m, const dl_sim_opts *o, double t, const double *y, const dl_model_aux *aux,
                double *row);

#endif
