/* sim.h: a driven spin-up of the driveline model, sampled at a fixed rate.
 * simulate writes the samples; critical-angle classifies them.
 *
 * The integrator state is lib/state.h's u = (q_h, qd, x).  Drive torque,
 * constant unless a drive with its own dynamics is given (lib/drive.h):
 *   Tm = T0 - T_Lc     (seed eq. 3.6 when compensate, T_Lc = -phi0 kt)
 * with T0 given (--torque) or T0 = a J_rigid (--accel a, J_rigid = J1+J2+J3,
 * the inertia of the rigid driveline at the input).
 *
 * The output columns are one table (dl_sim_cols): the "# columns:" line,
 * the count and each row come from it.
 */
#ifndef DL_SIM_H
#define DL_SIM_H

#include "drive.h"
#include "integ.h"
#include "model.h"
#include "state.h"

/* Progress report of a long run: simulated time t of t_end. */
typedef void (*dl_progress_fn)(double t, double t_end, void *user);

typedef struct dl_sim_opts {
	double Tm;            /* constant drive torque actually applied [N m] */
	const dl_drive *drive;  /* NULL or the torque drive: the constant Tm; else this drive */
	double t_end;         /* [s] */
	double rate;          /* samples per second */
	double delta_init;    /* delta(0) [rad] (3-DOF); NAN: delta0 */
	double twist_init;    /* twist(0) [rad]; NAN: twist0 */
	double speed_init;    /* every shaft at this speed [rad/s], no twist rate */
	dl_integ_opts integ;
	dl_progress_fn progress;  /* NULL: none; called every DL_SIM_PROGRESS_EVERY samples */
	void *progress_user;
} dl_sim_opts;

/* Samples between two progress calls: the callback decides whether to
 * print (lib/cli.c: once a second); 256 keeps its cost out of sight. */
#define DL_SIM_PROGRESS_EVERY 256

/* simulate's defaults: 60 s at 1 kHz, rest, CVODE Adams, rtol 1e-9,
 * atol 1e-13 (output error below 1e-6 of each signal's range), no
 * progress; Tm = 0 (the caller sets the drive). */
void dl_sim_opts_default(dl_sim_opts *o);

/* One output sample: the model's coordinates and what one evaluation of
 * the equations of motion gives besides. */
typedef struct dl_sim_sample {
	double t;
	const double *q, *qd;     /* ndof each */
	const double *x;          /* the drive's states */
	double Tm;                /* drive torque [N m] */
	const dl_model_aux *aux;
	const dl_drive_out *drive;  /* NULL for the constant torque */
} dl_sim_sample;

typedef int (*dl_sim_sink)(const dl_sim_sample *s, void *user);

/* Drive torque from a target acceleration (rigid driveline) and the
 * seed's compensation of the constant load. */
double dl_sim_torque(const dl_model *m, int have_torque, double torque, double accel, int compensate);

/* Integrate from 0 to t_end, calling sink at t_i = i / rate, i = 0..N
 * (N = the largest with t_N <= t_end).  A sink returning non-zero stops the
 * run early with that value (not an error: *stopped_at tells when).
 * Returns DL_OK, or DL_ENUM with e saying at what time it failed. */
int dl_sim_run(const dl_model *m, const dl_sim_opts *o, dl_sim_sink sink, void *user, double *stopped_at,
               dl_integ_stats *st, dl_err *e);

/* The output columns: name, unit, one line of meaning. */
typedef struct dl_sim_col {
	const char *name, *unit, *doc;
} dl_sim_col;

enum {
	DL_COL_T, DL_COL_PHI, DL_COL_DPHI, DL_COL_DELTA, DL_COL_DDELTA, DL_COL_TWIST, DL_COL_DTWIST, DL_COL_THL,
	DL_COL_DTHL, DL_COL_TM, DL_COL_TL, DL_COL_DELTAH, DL_COL_DELTA0, DL_COL_KE, DL_COL_PE, DL_COL_PIN,
	DL_COL_PLOAD, DL_COL_PDISS, DL_NCOLS
};
extern const dl_sim_col dl_sim_cols[DL_NCOLS];
/* The drive's columns, after those, for every drive but the constant
 * torque; the last two (s, eta) for the sliding-mode drives only. */
enum { DL_DCOL_REF = DL_NCOLS, DL_DCOL_ERR, DL_DCOL_VA, DL_DCOL_IA, DL_DCOL_U, DL_DCOL_PEL, DL_DCOL_PCU,
       DL_DCOL_PMECH, DL_DCOL_S, DL_DCOL_ETA, DL_NCOLS_ALL };
#define DL_NDCOLS (DL_NCOLS_ALL - DL_NCOLS)
extern const dl_sim_col dl_sim_drive_cols[DL_NDCOLS];
/* Columns of a run with options o: DL_NCOLS, DL_DCOL_S or DL_NCOLS_ALL. */
int dl_sim_ncols(const dl_sim_opts *o);
/* "t[s] phi[rad] ..." of the run's columns into buf (at least
 * DL_SIM_COLSPEC_MAX). */
#define DL_SIM_COLSPEC_MAX 1024
void dl_sim_colspec(const dl_sim_opts *o, char *buf);
/* Index of the column called name, -1 if none. */
int dl_sim_col_index(const char *name);
/* The row of a sample, dl_sim_ncols() values in the table's order. */
void dl_sim_row(const dl_model *m, const dl_sim_sample *s, double *row);

#endif
