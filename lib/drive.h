/* drive.h: what turns the input shaft.  Drives are values in a table, as
 * models are (docs/drives.md):
 *
 *   torque   Tm = T0 - T_Lc (seed eq. 3.6), T0 given or a J_rigid    no states
 *   dc       DC motor at a constant supply voltage V (seed ch. 7.2)     i_a when L_a > 0
 *   pid      PID I / II on the speed error, torque out (eqs. 6.1, 6.2)  integrals, D filter
 *   pid-dc   the same PID acting on the motor voltage (eqs. 7.7-7.15)  the above, i_a
 *   smc      sliding mode / LQR of smc-design, torque out (ch. 5, 6.3)  the adaptive bound
 *   smc-dc   the same on the motor voltage, |V| <= Vmax (ch. 7.5)       the adaptive bound, i_a
 *
 * The motor (Table 7.1, model.md section 4):
 *   L_a di/dt = V - R_a i - k_b dphi,   Tm = k_t i - b_m dphi     (eq. 7.1, 7.5)
 * and with L_a = 0 (the default, as the seed simulated) i is algebraic:
 *   Tm = (k_t V - k_t k_b dphi) / R_a - b_m dphi                  (eq. 7.16)
 * A rotor inertia J_m adds to the input shaft's J1.
 *
 * The controllers.  Reference Omega_ref(t) = min(W0 + a t, W_max) (the
 * seed's ramp, a = 2 rad/s^2, W0 = 0 unless --ref-start), errors
 *   e1 = Omega_ref - dphi      (the seed's eq. 7.7 writes dphi - Omega_ref: a sign slip)
 *   e2 = delta0(t) - delta     (PID II, 3-DOF only)
 *   u  = Kp e1 + Ki I1 + Kd D1  +  Kp2 e2 + Ki2 I2 + Kd2 de2/dt
 * I1, I2 the integrals (states, zero at t = 0).  D1 is the derivative of e1
 * through a first-order filter of time constant T_f (a state), because
 * de1/dt = dOmega_ref/dt - phi'' needs the acceleration, which depends on
 * the torque itself; a real controller differentiates a measured speed
 * through a filter too.  de2/dt = delta0_rate - ddelta is exact (a state).
 * pid: Tm = sat(u, Tmax).  pid-dc: V = sat(Ka u, Vmax), through the motor;
 * the range is [-Vmax, Vmax] (a four-quadrant drive: the controller may
 * brake the overshoot after a passage).  Anti-windup by clamping: while the
 * output is saturated and the error pushes further into saturation, the
 * integrals stop.  Saturation and the clamp are switching surfaces located
 * by the integrator's root finding; between two switches the right-hand side
 * is smooth (the mode is held fixed, lib/sim.c re-initialises at a switch).
 *
 * The sliding-mode drives (docs/smc.md) apply the design file of
 * smc-design (lib/smc_ltv.h dl_smc_law, --design FILE) to the deviation
 * from the reference motion q0(t) = (phi_ref(t), delta0(t), twist0),
 * phi_ref = int Omega_ref dt, q0' = (Omega_ref, delta0_rate, 0):
 *   x = (q - q0, q' - q0'),  s = S x,  k = (alpha1 + alpha2 dhat) / L + sigma,
 *   u = -lambda s - k sat(s / eps),  dhat' = gamma max(|s| - eps, 0)
 * (the seed's 5.40 with S B_N = 1: its linear part -(G C B_N)^-1 G y is
 * -lambda s, lambda = 1)
 * (the adaptive bound dhat is a state, frozen while the voltage is
 * saturated: anti-windup).  The input is the reference's own plus u:
 *   smc     Tm = u0 + u,  u0 = Dg Omega_ref - T_Lc + J_rigid Omega_ref'
 *           (the torque that carries the rigid line along the reference);
 *   smc-dc  V = sat(V0 + u, Vmax),  V0 = R_a (u0 + c_m Omega_ref) / k_t,
 *           c_m = k_t k_b / R_a + b_m, then the motor as dc.
 * The layer's edges s = +-eps and the limits V0 + u = +-Vmax are switching
 * surfaces (root finding, as the PID's saturation).
 *
 * Default gains (the seed gives none), from the rigid driveline at delta0 =
 * 0: J w' = g u - c w with g = 1, c = Dg (pid) or g = Ka k_t/R_a, c = Dg +
 * k_t k_b / R_a + b_m (pid-dc), J = J_rigid (+ J_m).  A PI placing both
 * closed-loop poles at -omega_c (critically damped, omega_c = 2 pi f_c,
 * f_c = 1 Hz, far below the 34 Hz lateral and 127 Hz torsional modes):
 *   Kp = (2 zeta omega_c J - c) / g,  Ki = omega_c^2 J / g,  zeta = 1.
 * Kd = 0 by default: a derivative of the speed error amplifies the 2 Omega
 * speed ripple of the Cardan joints.  PID II gains default to 0.
 */
#ifndef DL_DRIVE_H
#define DL_DRIVE_H

#include "err.h"
#include "model.h"
#include "params.h"
#include "smc_ltv.h"
#include "stream.h"

enum { DL_DRIVE_TORQUE, DL_DRIVE_DC, DL_DRIVE_PID, DL_DRIVE_PID_DC, DL_DRIVE_SMC, DL_DRIVE_SMC_DC, DL_NDRIVES };

typedef struct dl_drive_def {
	int id;               /* DL_DRIVE_* */
	const char *name;
	const char *doc;
	int motor, pid;       /* which parameter tables it takes */
	const char *u_unit;   /* unit of its output u */
	int smc;              /* a sliding-mode drive: needs a design (--design) */
} dl_drive_def;

extern const dl_drive_def dl_drive_defs[DL_NDRIVES];
const dl_drive_def *dl_drive_find(const char *name);
/* "torque, dc, pid, pid-dc, smc, smc-dc" */
const char *dl_drive_names(void);

/* Parameter tables: the motor's and the controller's keys. */
extern const dl_param_table dl_drive_motor_params, dl_drive_pid_params;
/* The tables drive d takes (0, 1 or 2 of them) into t; returns the count. */
int dl_drive_param_tables(const dl_drive_def *d, dl_param_table *t);
/* The drive whose tables hold key, other than d; NULL if none. */
const dl_drive_def *dl_drive_owner(const char *key);

/* Indices of the drive's states in x (-1: absent). */
typedef struct dl_drive_layout {
	int nx, i1, i2, d1, ia, dh;  /* dh: the sliding-mode drives' adaptive bound */
} dl_drive_layout;

typedef struct dl_drive {
	const dl_drive_def *def;
	double T0;                 /* torque: the constant torque Tm [N m] */
	double V;                  /* dc: the supply voltage [V] */
	double ref_accel, ref_max; /* reference ramp [rad/s^2], hold [rad/s] (inf: none) */
	double ref_start;          /* Omega_ref(0) [rad/s] (0; runopt's --ref-start, set after init) */
	/* motor */
	double kt, kb, Ra, La, Ka, Jm, bm, Vmax;
	/* controller; the rule's numbers beside */
	double Kp, Ki, Kd, Tf, Kp2, Ki2, Kd2, Tmax;
	double fc, zeta, J, g, c;  /* the gain rule's inputs */
	int rule_p, rule_i;        /* Kp, Ki came from the rule */
	int pid2;                  /* PID II: some gain on e2 */
	double delta0, delta0_rate;  /* for e2 [rad], [rad/s] */
	/* sliding mode: the law, and the reference motion's pieces */
	dl_smc_law law;
	int have_law;
	int ndof, free[3];         /* the model's coordinates (lib/model.h) */
	double twist0, Dg, TLc, cm;  /* reference twist, load, motor damping c_m */
	dl_drive_layout x;
} dl_drive;

/* Fill d for drive def from the parameters p (which must hold the drive's
 * tables) and the run options.  For the motor drives m's J1 receives J_m
 * (m is modified).  Refuses a PID II on the 2-DOF model, a supply voltage
 * above Vmax, and the like, with DL_EUSAGE. */
int dl_drive_init(dl_drive *d, const dl_drive_def *def, const dl_params *p, dl_model *m, double T0, double V,
                  double ref_accel, double ref_max, dl_err *e);

/* Attach the design law to a sliding-mode drive d (after dl_drive_init):
 * DL_EDATA when it is of another size or for the other input (a torque
 * design on smc-dc, a voltage design on smc). */
int dl_drive_set_law(dl_drive *d, const dl_smc_law *law, const char *name, dl_err *e);

/* Initial drive states (zero integrals; i_a at its quasi-static value for
 * the initial speed). */
void dl_drive_x0(const dl_drive *d, const dl_model *m, const double *qd, double *x);

/* The hybrid mode, changed only at switches: output saturation sat (+1,
 * -1, 0) and whether the integrals are clamped. */
typedef struct dl_drive_mode {
	int sat, clamp;
	int layer;          /* sliding mode: 0 inside |s| <= eps, else sign(s) */
} dl_drive_mode;

/* What the drive does at one instant. */
typedef struct dl_drive_out {
	double Tm;          /* torque on the input shaft [N m] */
	double Omega_ref;   /* reference speed [rad/s] (0: none) */
	double err;         /* e1 = Omega_ref - dphi [rad/s] */
	double Va, ia;      /* motor voltage [V] and current [A] (0: no motor) */
	double u;           /* controller output before saturation (torque: Tm; dc: V) */
	double Pel, Pcu, Pmech;  /* V i, R i^2, Tm dphi [W] (0: no motor) */
	double s, eta;      /* sliding mode: s = S x, the adaptive bound (alpha1 + alpha2 dhat) / L */
} dl_drive_out;

/* Evaluate at (t, z, zd) in full coordinates and drive states x; xdot may be
 * NULL.  Smooth for a fixed mode. */
void dl_drive_eval(const dl_drive *d, const dl_drive_mode *mode, double t, const double *z, const double *zd,
                   const double *x, dl_drive_out *out, double *xdot);

/* Switching functions (at most 4).  PID: u - umax, u + umax (umax = Tmax
 * or Vmax / Ka), and Ki e1 + Ki2 e2 (whose sign decides the clamp; a
 * constant 1 while the output is not saturated).  Sliding mode: s - eps,
 * s + eps, and for smc-dc V0 + u - Vmax, V0 + u + Vmax.
 * Returns their count (0 when the output is never limited). */
int dl_drive_nroots(const dl_drive *d);
void dl_drive_roots(const dl_drive *d, const dl_drive_mode *mode, double t, const double *z, const double *zd,
                    const double *x, double *g);
/* The mode that holds at (t, z, zd, x) just after time t (from the signs of
 * the switching functions, and their crossing directions dir at a switch,
 * NULL away from one). */
void dl_drive_mode_at(const dl_drive *d, double t, const double *z, const double *zd, const double *x,
                      const int *dir, dl_drive_mode *mode);

/* Header lines: the drive, every gain and limit, the rule's numbers. */
void dl_drive_header(dl_writer *w, const dl_drive *d);

#endif
