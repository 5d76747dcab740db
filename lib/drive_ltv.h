/* drive_ltv.h: the driveline as a periodic linear system (lib/ltv.h),
 * linearised about the steady spin (the seed's reference, dl_model_ltv) or
 * about the exact periodic orbit (lib/orbit.h).  Used by linearize (one
 * system to a stream) and natfreq (sweeps in one process). */
#ifndef DL_DRIVE_LTV_H
#define DL_DRIVE_LTV_H

#include "drive.h"
#include "floquet.h"
#include "ltv.h"
#include "model.h"

typedef struct dl_drive_ltv_info {
	double Tm;                 /* drive torque of the reference */
	int orbit_iterations;      /* orbit only */
	double orbit_residual;     /* scaled shooting residual */
	double max_eq_residual;    /* max |r| of the equations along the orbit [N m] */
} dl_drive_ltv_info;

/* The references by name, index = about_orbit: "steady", "orbit", NULL. */
extern const char *const dl_drive_about_names[];

/* Fill L (initialised here; free with dl_ltv_free) with ns samples over
 * the period pi / Omega of model m at mean input speed Omega.  Steady
 * spin: drive torque Tm, or Dg Omega - T_Lc when Tm is NAN.  Orbit: Tm
 * must be NAN (the orbit finds it).  info may be NULL. */
int dl_drive_ltv(const dl_model *m, double Omega, double Tm, int about_orbit, int ns, dl_ltv *L,
                 dl_drive_ltv_info *info, dl_err *e);

/* The input of the periodic model (docs/ltv-format.md, docs/smc.md):
 *     M x'' + C x' + K x = f + B u
 * for drive d (dl_drive_init'ed on m, so a rotor inertia is in J1):
 *   torque  u = the torque's deviation from the reference's [N m]:
 *           B = e_phi (unit 1);
 *   dc      u = the voltage's deviation from V0 [V], the quasi-static motor
 *           Tm = (k_t V - k_t k_b dphi) / R_a - b_m dphi (eq. 7.16): its
 *           back-EMF and friction damping c_m = k_t k_b / R_a + b_m join
 *           C_11 (eq. 7.19) and B = (k_t / R_a) e_phi (eq. 7.17).
 * L must be the steady-spin system of dl_drive_ltv (its samples, and its
 * Fourier form if held).  Other drives, and a motor with L_a > 0 (its
 * current would be a state): DL_EUSAGE. */
int dl_drive_ltv_input(const dl_drive *d, dl_ltv *L, dl_err *e);
/* c_m of the drive (0 but for dc and the motor drives) [N m s/rad]. */
double dl_drive_input_damping(const dl_drive *d);
/* The reference input u0 that holds the steady spin at Omega with the
 * torque Tm on the input: Tm itself (torque), or V0 = R_a (Tm + c_m Omega)
 * / k_t [V] (a motor). */
double dl_drive_input_ref(const dl_drive *d, double Tm, double Omega);

/* Natural frequencies at one operating point (natfreq's sweeps): the system
 * above with `samples` samples, kept to Fourier order `order` (-1: all the
 * samples allow, samples / 2), then Floquet's exponents (lib/floquet.h:
 * monodromy, multipliers, branch rule) or, with hill, the physical
 * eigenvalues of Hill's method with harmonics 0..H (lib/hill.h).  The same
 * numbers as `linearize | fourier-approx | floquet` or `| harmonic-balance
 * -H`, without a process and a text round trip per point. */
typedef struct dl_drive_modes_opts {
	int about_orbit;         /* reference: 0 the steady spin, 1 the periodic orbit */
	int samples;             /* of the system per period, >= 2 */
	int order;               /* Fourier order kept, <= samples / 2; -1: samples / 2 */
	int hill, H;             /* Hill's method with harmonics 0..H instead of Floquet's */
	dl_floquet_opts fo;      /* Floquet's; fo.nsamp 0: dl_floquet_mode_samples at the point's speed */
} dl_drive_modes_opts;

typedef struct dl_natmode {
	double _Complex lambda;  /* exponent [1/s]: Floquet's branch, or Hill's physical one */
	double abs_mu;           /* |multiplier| over the period; Hill: exp(Re lambda T) */
	double weight;           /* Floquet's dominance of the mode's harmonic, Hill's central share */
} dl_natmode;

typedef struct dl_drive_modes {
	int count;
	dl_natmode *mode;     /* count of them, in the solver's order (by Im, then Re lambda) */
	double secs_build, secs_integ, secs_eig;  /* wall time: system and Fourier form, integration, eigen */
} dl_drive_modes;

/* natfreq's defaults: the steady spin; 64 samples per period (linearize's
 * default, so a sweep point equals the pipeline's); Fourier order 16 (the
 * truncation leaves 1e-10 of the coefficients' size at delta0 = 45 deg, the
 * widest angle of the figures, and 2e-15 at 15 deg: fourier-approx -v on the
 * supercritical case at 300 rad/s); Floquet's defaults
 * (dl_floquet_opts_default); Hill's H = 8 when hill is set (the best single
 * H over delta0 = 0..45 deg, docs/ch4.md). */
void dl_drive_modes_opts_default(dl_drive_modes_opts *o);

/* The solvers by name, index = hill: "floquet", "hill", NULL. */
extern const char *const dl_drive_solver_names[];
/* Header lines of o: about, solver, harmonics (Hill) or scheme and rtol
 * (Floquet: the scheme's own tolerance), samples, order (the one used when
 * o->order is -1). */
void dl_drive_modes_header(dl_writer *w, const dl_drive_modes_opts *o);

/* The modes of m at mean input speed Omega (drive torque Dg Omega - T_Lc
 * on the steady spin, or the orbit's).  r is filled (free with
 * dl_drive_modes_free, also after a failure).  Errors of dl_drive_ltv,
 * dl_ltv_fourier, dl_floquet_compute or dl_hill_compute. */
int dl_drive_modes_at(const dl_model *m, double Omega, const dl_drive_modes_opts *o, dl_drive_modes *r, dl_err *e);
void dl_drive_modes_free(dl_drive_modes *r);

#endif
