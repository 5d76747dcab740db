/* model.h: the misaligned Cardan driveline (docs/model.md, restating
 * ../shared/docs/model.md).
 *
 * Full coordinates z = (phi, delta, twist): input shaft angle, misalignment
 * angle delta = delta0 + delta_h, intermediate shaft twist.  Kinematic angles
 *   th1 = phi,  th2 = G(phi, delta),  th3 = thL = phaseB + F(u - phaseB, delta),
 *   u = G + twist,
 * with tan G = tan phi / cos delta and tan F = cos delta tan u (unwrapped).
 * The 3-DOF model has q = z; the 2-DOF model has q = (phi, twist) and
 * delta(t) = delta0 + delta0_rate t prescribed.
 *
 * Equations of motion (Lagrange, in full coordinates, restricted to the free
 * ones):  sum_k J_k thdd_k g_k + m_delta deltadd e_delta + grad V + grad_zd D
 *         = Tm e_phi + T_L g_L,
 *   thdd_k = g_k . zdd + zd' H_k zd,  T_L = -Dg thd_L + T_Lc.
 * With zdd of the free coordinates unknown this is M qdd = rhs.
 */
#ifndef DL_MODEL_H
#define DL_MODEL_H

#include "err.h"
#include "params.h"

enum { DL_Z_PHI = 0, DL_Z_DELTA = 1, DL_Z_TWIST = 2 };

/* Physical parameters, SI, angles in radians. */
typedef struct dl_phys {
	double L, D, rho, G, disk_d, disk_t;   /* geometry and material */
	double Dg, kL, cL, xi;                  /* load, bearing, material damping */
	double Js, JL, Is, m, mL, kt;           /* derived unless given */
	double delta0, delta0_rate;             /* static misalignment, its slow drift [rad/s] */
	double twist0;                          /* static twist phi0: T_Lc = -twist0 kt */
	double phaseB;                          /* yoke phasing error at joint B */
	/* derived */
	double J[3];                            /* J1 = Js, J2 = Js, J3 = Js + JL */
	double mdelta;                          /* (m/4 + m + mL) L^2 + Is */
	double TLc;                             /* constant load torque */
} dl_phys;

/* A model is a value in a table: name, size, the free coordinates. */
typedef struct dl_model_def {
	const char *name;
	int ndof;
	int free[3];                 /* full-coordinate index of each dof */
	const char *coord[3];        /* "phi", "delta", "twist" */
	const char *doc;
} dl_model_def;

typedef struct dl_model {
	const dl_model_def *def;
	dl_phys p;
} dl_model;

extern const dl_model_def dl_model_defs[];
extern const int dl_model_ndefs;
const dl_model_def *dl_model_find(const char *name);

/* The parameter table (keys of datasets/params/ *.par). */
extern const dl_param_spec dl_model_param_spec[];
extern const int dl_model_nparams;
/* Fill m from p (derived quantities computed unless given).  Fails when a
 * combination is unphysical. */
int dl_model_init(dl_model *m, const dl_model_def *def, const dl_params *p, dl_err *e);

/* Kinematics: th[k], gradient g[k][i] = d th_k / d z_i, Hessian H[k][i][j]. */
typedef struct dl_kin {
	double th[3];
	double g[3][3];
	double H[3][3][3];
} dl_kin;
/* Closed forms (fast path of the simulator). */
void dl_kin_eval(const dl_phys *p, const double z[3], dl_kin *k);
/* Forward-mode (order-3 jets): the same plus third derivatives
 * T[k][i][j][l].  Independent of dl_kin_eval, used by linearisation. */
typedef struct dl_kin3 {
	dl_kin k;
	double T[3][3][3][3];
} dl_kin3;
void dl_kin_eval3(const dl_phys *p, const double z[3], dl_kin3 *k);

/* delta and its rate at time t for the 2-DOF model (prescribed). */
double dl_model_delta_of_t(const dl_model *m, double t);

/* Full coordinates (z, zd) from the model's (q, qd) at time t. */
void dl_model_full(const dl_model *m, double t, const double *q, const double *qd, double z[3], double zd[3]);

/* Extra outputs of one evaluation. */
typedef struct dl_model_aux {
	double thL, dthL;   /* output angle and speed */
	double TL;          /* load torque */
	double T, V, D;     /* kinetic, potential energy, Rayleigh function */
	double Pin, Pload;  /* Tm * dphi, TL * dthL */
} dl_model_aux;

/* Accelerations qdd for drive torque Tm.  aux may be NULL.  Returns 0, or
 * -1 when the mass matrix is not positive definite (state left the model's
 * domain, delta near 90 degrees). */
int dl_model_accel(const dl_model *m, double t, const double *q, const double *qd, double Tm,
                   double *qdd, dl_model_aux *aux);

/* Residual r = M qdd + bias + grad V + grad D - Q (model's ndof rows) and
 * its exact Jacobians (ndof x ndof, row-major; NULL to skip). */
void dl_model_residual(const dl_model *m, double t, const double *q, const double *qd, const double *qdd,
                       double Tm, double *r, double *Jq, double *Jqd, double *Jqdd);

/* Periodic linear time-varying model about the steady spin
 * q0(t) = (Omega t, delta0, twist0): M(t) x'' + C(t) x' + K(t) x = f(t),
 * x = q - q0(t), period pi / Omega, drive torque Tm held constant.
 * Matrices ndof x ndof row-major, f ndof. */
void dl_model_ltv(const dl_model *m, double Omega, double Tm, double t, double *M, double *C, double *K, double *f);

/* Inertia of the rigid driveline seen at the input (J1 + J2 + J3). */
double dl_model_rigid_inertia(const dl_model *m);

#endif
