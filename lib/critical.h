/* critical.h: the critical static misalignment below which a torque-driven
 * spin-up passes the torsional resonance (seed section 3.2.2, Table 3.2).
 *
 * Three pieces, usable apart (docs/critical-angle.md):
 *
 * 1. The resonance speed.  The U-joints excite at twice the shaft speed, so
 *    the spin-up meets the first torsional mode at Omega_r = omega_t / 2
 *    (seed eq. 3.11).  omega_t is the torsional natural frequency of the
 *    time-averaged linearised system at the run's delta0: the coefficients
 *    M(t), K(t) of dl_model_ltv() averaged over one period pi / Omega, the
 *    pencil (K_avg, M_avg) solved by LAPACK, the mode with the largest share
 *    of twist in its eigenvector taken.  K depends on Omega, so Omega_r is
 *    the fixed point Omega = omega_t(Omega) / 2.
 *
 * 2. A passage/capture classifier of one run, fed the output angle thetaL(t)
 *    sample by sample.  The running mean speed over a window W is the angle
 *    increment, wbar(t) = (thetaL(t) - thetaL(t - W)) / W: exact, so the
 *    ripple at 2 Omega does not alias whatever the sample rate.  Rule:
 *      passage  at the first t with wbar(t) > (1 + margin) Omega_r;
 *      capture  at the first t with a steady state below the resonance,
 *               wbar(t) < Omega_r and |wbar(t) - wbar(t - S)| / S below
 *               steady_accel (only when a steady window S > 0 is given);
 *      capture  at the horizon t_end when neither happened before.
 *    A capture is therefore "no passage by t_end" (or "steady below the
 *    resonance for S seconds"): near the threshold a spin-up can linger for
 *    a long time before it escapes, and a classification means nothing
 *    without its horizon.
 *
 * 3. The critical angle, two ways.
 *    Bisection: classify at lo (must pass) and hi (must be captured), halve
 *    the bracket until hi - lo <= tol.  Capture is assumed monotone in
 *    delta0 inside the bracket.
 *    Slope (the seed's, eqs. 3.7-3.10): delta0 drifts down slowly during one
 *    run; the knee where the captured speed breaks away is where the slope
 *    of the acceleration of the speed peaks.  The seed differences the raw
 *    speed twice; on the raw 1 kHz speed the third derivative is dominated
 *    by the 2 Omega ripple.  Here the speed is first averaged over blocks of
 *    width h (block mean = angle increment / h, exact), and eqs. 3.7-3.10
 *    are applied to the block means.  Each difference quotient of a box
 *    average is a box average of the derivative, so for an ideal knee
 *    (constant speed, then a ramp of slope a from t_k) s_a(t_s) =
 *    a B2((t_s - t_k) / h) / h, B2 the quadratic B-spline (support 3h)
 *    centred on the knee.  With the peak sample at offset d (|d| <= 1/2,
 *    in blocks) the parabola through the three samples around it has its
 *    vertex at p = d / (5/2 - 6 d^2); inverting that gives the knee
 *    exactly for an ideal knee and to a fraction of h for a smooth one
 *    (tests/unit/test_critical.c).
 */
#ifndef DL_CRITICAL_H
#define DL_CRITICAL_H

#include "err.h"
#include "model.h"
#include "params.h"
#include "sim.h"

enum { DL_CRIT_UNDECIDED = 0, DL_CRIT_PASSAGE = 1, DL_CRIT_CAPTURE = 2 };

/* "passage", "capture", "undecided". */
const char *dl_crit_class_name(int cls);

/* Resonance speed Omega_r [rad/s] of model m under drive torque Tm, and the
 * torsional frequency omega_t = 2 Omega_r [rad/s] (either pointer may be
 * NULL).  DL_ENUM when no torsional mode is found or the fixed point does
 * not converge in 100 iterations to 1e-12 relative. */
int dl_crit_resonance(const dl_model *m, double Tm, double *Omega_r, double *omega_t, dl_err *e);

/* The classification rule; every field is documented in the header comment. */
typedef struct dl_crit_rule {
	double Omega_r;       /* resonance speed [rad/s], > 0 */
	double margin;        /* passage above (1 + margin) Omega_r; >= 0 */
	double window;        /* running-mean window W [s], > 0 */
	double steady;        /* steady-state window S [s]; 0: no steady test */
	double steady_accel;  /* steady when |mean acceleration| over S below this [rad/s^2] */
} dl_crit_rule;

/* The default rule: margin 0.05, W = 1 s, no steady test. */
dl_crit_rule dl_crit_rule_default(double Omega_r);
/* DL_EUSAGE naming the bad field. */
int dl_crit_rule_check(const dl_crit_rule *r, dl_err *e);

typedef struct dl_crit_verdict {
	int cls;        /* DL_CRIT_* */
	double t;       /* time of the decision [s] (the horizon for a capture by horizon) */
	double wbar;    /* running mean speed at the decision [rad/s] */
	double peak;    /* largest running mean seen [rad/s] */
	double Omega_r; /* resonance speed of the rule [rad/s] */
	const char *why;/* "above (1+margin) Omega_r", "steady below Omega_r", "no passage by the horizon" */
} dl_crit_verdict;

typedef struct dl_crit_classifier dl_crit_classifier;

dl_crit_classifier *dl_crit_classifier_alloc(const dl_crit_rule *r, dl_err *e);
void dl_crit_classifier_free(dl_crit_classifier *c);
/* Forget every sample (same rule). */
void dl_crit_classifier_reset(dl_crit_classifier *c);
/* Next sample: time t [s] (strictly increasing) and output angle thetaL
 * [rad].  Returns the class decided so far (DL_CRIT_UNDECIDED until a rule
 * fires; once decided it stays), or -1 with e filled (time not increasing,
 * a value not finite, out of memory). */
int dl_crit_classifier_push(dl_crit_classifier *c, double t, double thetaL, dl_err *e);
/* Every sample pushed so far (owned by c, valid until the next push or
 * reset): times *t and angles *th, *n of them. */
void dl_crit_classifier_samples(const dl_crit_classifier *c, const double **t, const double **th, long *n);
/* The verdict; an undecided run becomes a capture by the horizon t_end. */
void dl_crit_classifier_verdict(const dl_crit_classifier *c, double t_end, dl_crit_verdict *v);

/* One spin-up of m through dl_sim_run(), classified on the fly and stopped
 * as soon as the rule decides.  o->t_end is the horizon.  Omega_r of r is
 * used as given. */
int dl_crit_run(const dl_model *m, const dl_sim_opts *o, const dl_crit_rule *r, dl_crit_verdict *v, dl_err *e);

/* Bisection on delta0 [deg].  classify() runs one case at delta0_deg and
 * fills v (returns DL_OK or an error code with e filled). */
typedef int (*dl_crit_classify_fn)(double delta0_deg, dl_crit_verdict *v, void *user, dl_err *e);

typedef struct dl_crit_bisect_result {
	double lo, hi;            /* final bracket [deg]: lo passes, hi is captured */
	double crit;              /* (lo + hi) / 2 */
	int runs;                 /* classifications made */
	dl_crit_verdict vlo, vhi; /* verdicts at the final lo and hi */
} dl_crit_bisect_result;

/* Classify at lo and hi (lo < hi), then bisect until hi - lo <= tol (> 0).
 * DL_ENUM when lo does not pass or hi is not captured (the message gives
 * both classifications, with time and mean speed), DL_EUSAGE on bad
 * arguments, or classify()'s error. */
int dl_crit_bisect(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol,
                   dl_crit_bisect_result *r, dl_err *e);

/* The slope method on a sampled series, x = angle [rad] (kind
 * DL_CRIT_ANGLE) or speed [rad/s] (DL_CRIT_SPEED, integrated to the angle
 * by the trapezoidal rule), at times t[0..n) (increasing, not necessarily
 * uniform).  Blocks of width h from t[0]; the knee is searched among the
 * t_s in [t_from, t_to].  Fills r (arrays owned by r: free with
 * dl_crit_slope_free).  DL_EDATA when the series is too short (fewer than
 * 4 blocks in the range) or not increasing in time. */
enum { DL_CRIT_ANGLE = 0, DL_CRIT_SPEED = 1 };

typedef struct dl_crit_slope {
	double h;          /* block width [s] */
	long nb;           /* block means */
	double *tb, *wb;   /* block centres [s], block mean speeds [rad/s] (eq. input Omega(i), t(i)) */
	double *tc, *ac;   /* eqs. 3.7, 3.8: nb - 1 values */
	double *ts, *sa;   /* eqs. 3.9, 3.10: nb - 2 values */
	long k;            /* index of the peak in ts/sa */
	double t_peak;     /* ts[k] */
	double t_knee;     /* refined: ts[k] + d h, d from the parabola through sa[k-1..k+1] */
	double s_max;      /* sa[k] [rad/s^3] */
} dl_crit_slope;

int dl_crit_slope_find(const double *t, const double *x, long n, int kind, double h, double t_from, double t_to,
                       dl_crit_slope *r, dl_err *e);
void dl_crit_slope_free(dl_crit_slope *r);

#endif
