/* drive_ltv.h: the driveline as a periodic linear system (lib/ltv.h),
 * linearised about the steady spin (the seed's reference, dl_model_ltv) or
 * about the exact periodic orbit (lib/orbit.h).  Used by linearize (one
 * system to a stream) and natfreq (sweeps in one process). */
#ifndef DL_DRIVE_LTV_H
#define DL_DRIVE_LTV_H

#include "ltv.h"
#include "model.h"

typedef struct dl_drive_ltv_info {
	double Tm;                 /* drive torque of the reference */
	int about_orbit;
	int orbit_iterations;      /* orbit only */
	double orbit_residual;     /* scaled shooting residual */
	double max_eq_residual;    /* max |r| of the equations along the orbit [N m] */
} dl_drive_ltv_info;

/* Fill L (initialised here; free with dl_ltv_free) with ns samples over
 * the period pi / Omega of model m at mean input speed Omega.  Steady
 * spin: drive torque Tm, or Dg Omega - T_Lc when Tm is NAN.  Orbit: Tm
 * must be NAN (the orbit finds it).  info may be NULL. */
int dl_drive_ltv(const dl_model *m, double Omega, double Tm, int about_orbit, int ns, dl_ltv *L,
                 dl_drive_ltv_info *info, dl_err *e);

#endif
