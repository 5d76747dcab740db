/* runopt.h: the spin-up options that simulate and critical-angle share:
 * the drive (--drive, --torque, --accel, --no-compensation, --voltage,
 * --ref-accel, --ref-max), the start
 * (--delta-init-deg, --twist-init-deg, --speed-init), the horizon and sampling (--t-end,
 * --rate) and the integrator (--rtol, --atol, --max-steps, and the method
 * under the tool's own name: simulate's --method, critical-angle's
 * --integrator).  One parser and one header writer for all of them. */
#ifndef DL_RUNOPT_H
#define DL_RUNOPT_H

#include "model.h"
#include "setup.h"
#include "sim.h"
#include "stream.h"

typedef struct dl_runopt {
	dl_sim_opts sim;          /* dl_sim_opts_default(), then the options */
	const dl_drive_def *drive_def;  /* --drive (default torque) */
	dl_drive drive;           /* built by dl_runopt_setup */
	double voltage;           /* --voltage [V] (drive dc) */
	double ref_accel, ref_max;  /* --ref-accel [rad/s^2], --ref-max [rad/s] */
	int have_voltage, have_ref;
	double torque, accel;     /* T0 [N m], or the target acceleration [rad/s^2] */
	int have_torque, have_accel, have_tend;
	int compensate;           /* seed eq. 3.6: Tm = T0 - T_Lc (default 1) */
	const char *design;       /* --design FILE (drives smc, smc-dc) */
	double ref_start;         /* --ref-start [rad/s]: Omega_ref(0), and the initial speed unless --speed-init */
	int have_speed_init;
} dl_runopt;

/* Option codes (tools number their own from 256). */
enum {
	DL_OPT_TORQUE = 0x5200, DL_OPT_ACCEL, DL_OPT_NOCOMP, DL_OPT_DELTA_INIT, DL_OPT_TWIST_INIT, DL_OPT_SPEED_INIT,
	DL_OPT_TEND, DL_OPT_RATE, DL_OPT_RTOL, DL_OPT_ATOL, DL_OPT_MAXSTEPS, DL_OPT_METHOD, DL_OPT_INTEGRATOR,
	DL_OPT_DRIVE, DL_OPT_VOLTAGE, DL_OPT_REF_ACCEL, DL_OPT_REF_MAX, DL_OPT_DESIGN, DL_OPT_REF_START,
	DL_OPT_MAXORDER
};
/* getopt_long entries of all but the method's name, which each tool adds:
 * {"method", 1, 0, DL_OPT_METHOD} or {"integrator", 1, 0, DL_OPT_INTEGRATOR}. */
#define DL_RUNOPT_LONGOPTS                                                                                          \
	{"torque", 1, 0, DL_OPT_TORQUE}, {"accel", 1, 0, DL_OPT_ACCEL}, {"no-compensation", 0, 0, DL_OPT_NOCOMP},     \
	{"delta-init-deg", 1, 0, DL_OPT_DELTA_INIT}, {"twist-init-deg", 1, 0, DL_OPT_TWIST_INIT},                   \
	{"speed-init", 1, 0, DL_OPT_SPEED_INIT},                                                                   \
	{"t-end", 1, 0, DL_OPT_TEND}, {"rate", 1, 0, DL_OPT_RATE}, {"rtol", 1, 0, DL_OPT_RTOL},                    \
	{"atol", 1, 0, DL_OPT_ATOL}, {"max-steps", 1, 0, DL_OPT_MAXSTEPS}, {"drive", 1, 0, DL_OPT_DRIVE},            \
	{"voltage", 1, 0, DL_OPT_VOLTAGE}, {"ref-accel", 1, 0, DL_OPT_REF_ACCEL}, {"ref-max", 1, 0, DL_OPT_REF_MAX},    \
	{"design", 1, 0, DL_OPT_DESIGN}, {"ref-start", 1, 0, DL_OPT_REF_START}, {"max-order", 1, 0, DL_OPT_MAXORDER}

/* Defaults: simulate's (dl_sim_opts_default), T0 = 31.168 N m (the
 * seed's), compensation on. */
void dl_runopt_default(dl_runopt *r);
/* A dl_cli_option_fn for the codes above: 1 when c was one of them and was
 * taken, -1 with e filled when refused, 0 when c is not one of them.  With
 * c = DL_OPT_END, the checks across options: --torque and --accel exclude
 * each other (neither: --torque at its default), and at most
 * DL_RUNOPT_MAX_SAMPLES samples. */
int dl_runopt_option(dl_runopt *r, int c, const char *arg, dl_err *e);
/* Output samples a run may ask for: 1e9 rows of text is 180 GB, surely a
 * typo in --t-end or --rate. */
#define DL_RUNOPT_MAX_SAMPLES 1e9
/* The smallest --rtol: below about 100 ulp of 1 the error test cannot be
 * met in double precision. */
#define DL_RTOL_MIN 1e-15
/* After parsing: the parameters (the model's keys and the drive's), the
 * model, the drive, and the run options that follow from them (sim.Tm,
 * sim.drive).  p is initialised here (free with dl_params_free). */
int dl_runopt_setup(dl_runopt *r, dl_setup *s, dl_params *p, dl_model *m, dl_err *e);
/* The drive torque Tm actually applied to model m (constant-torque drive). */
double dl_runopt_torque(const dl_runopt *r, const dl_model *m);
/* Header lines of every run option: torque or accel, compensation, Tm,
 * integrator, tolerances, max_steps, t_end, rate, the initial state. */
void dl_runopt_header(dl_writer *w, const dl_runopt *r, const dl_model *m);

#endif
