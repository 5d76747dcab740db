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
 *    Orbit (quasi-static): delta0 passes when the drive torque exceeds the
 *    peak of Tm_req(Omega), the torque that sustains the periodic orbit at
 *    mean speed Omega (lib/orbit.h); bisection as above, no horizon.
 *
 * 4. Bisection from a guess.  Every point the bisection of [lo, hi] to tol
 *    can visit is a node of one binary tree, and its answer is the leaf
 *    [L, H] of that tree holding the threshold.  When capture is monotone in
 *    delta0 (the assumption of the bisection itself), a passage at a and a
 *    capture at b imply the verdict of every node outside (a, b); starting
 *    from two leaf ends a < b around a guess, the bisection runs only the
 *    nodes inside (a, b) and ends in the same leaf, with the same verdicts
 *    at L and H (both are run), in about 2 + log2((b - a) / (H - L)) runs
 *    instead of 2 + log2((hi - lo) / (H - L)).  A guess that does not
 *    straddle is widened, doubling, towards lo or hi: the full bracket is
 *    the fallback.  The guess is given (--guess-deg) or is the orbit
 *    criterion's root delta0* (--bracket-from-orbit: Tm = peak Tm_req),
 *    found by Brent's method (GSL) on ln(peak Tm_req / Tm), which is smooth
 *    and nearly linear in delta0 near the threshold, between the first two
 *    nodes of the tree it classifies differently.  The orbit method starts
 *    at delta0*'s leaf, the simulated bisection also at the leaf below
 *    (DL_CRIT_GUESS_LEAVES_BELOW).
 *
 * 5. One case, one method: dl_crit_find() runs a method of the table
 *    dl_crit_methods (slope, bisect, orbit) on one parameter set with Dg
 *    scaled, and fills one row of the tool's table (dl_crit_result).
 */
#ifndef DL_CRITICAL_H
#define DL_CRITICAL_H

#include "err.h"
#include "model.h"
#include "params.h"
#include "runopt.h"
#include "sim.h"
#include "stream.h"

enum { DL_CRIT_UNDECIDED = 0, DL_CRIT_PASSAGE = 1, DL_CRIT_CAPTURE = 2 };

/* "passage", "capture", "undecided". */
const char *dl_crit_class_name(int cls);

/* The resonance speed's numerics.  Samples of one period for the averages
 * of M(t), K(t): the trapezoidal rule is spectrally accurate on a periodic
 * function, and the coefficients are trigonometric polynomials of low order
 * in the input angle, so 64 points average them to rounding. */
#define DL_CRIT_RES_NAVG 64
/* The fixed point Omega = omega_t(Omega) / 2: K depends on Omega only
 * through the small centrifugal terms, so the iteration contracts fast (a
 * few steps to 1e-12); 100 steps mean it does not converge. */
#define DL_CRIT_RES_MAXIT 100
/* Relative tolerance of the fixed point: near rounding, so that Omega_r is
 * reproducible to the digits the table prints. */
#define DL_CRIT_RES_RTOL 1e-12

/* Resonance speed Omega_r [rad/s] of model m under drive torque Tm, and the
 * torsional frequency omega_t = 2 Omega_r [rad/s] (either pointer may be
 * NULL).  DL_ENUM when no torsional mode is found or the fixed point does
 * not converge in DL_CRIT_RES_MAXIT iterations to DL_CRIT_RES_RTOL. */
int dl_crit_resonance(const dl_model *m, double Tm, double *Omega_r, double *omega_t, dl_err *e);

/* The classification rule; every field is documented in the header comment. */
typedef struct dl_crit_rule {
	double Omega_r;       /* resonance speed [rad/s], > 0 */
	double margin;        /* passage above (1 + margin) Omega_r; >= 0 */
	double window;        /* running-mean window W [s], > 0 */
	double steady;        /* steady-state window S [s]; 0: no steady test */
	double steady_accel;  /* steady when |mean acceleration| over S below this [rad/s^2] */
} dl_crit_rule;

/* Passage above (1 + 5 %) Omega_r: a spin-up just above the threshold is
 * held near the resonance, not below it (captured runs at the table's final
 * bracket ends sit at 1.015-1.04 Omega_r at 150 s, docs/critical-angle.md);
 * a passage runs off far beyond 1.05 Omega_r. */
#define DL_CRIT_MARGIN 0.05
/* Running-mean window [s]: 127 (supercritical) and 78 (subcritical)
 * periods of the 2 Omega ripple at the resonance, which a mean over them
 * takes to below 0.01 rad/s for a ripple of a few rad/s, and short against
 * the tens of seconds of a spin-up. */
#define DL_CRIT_WINDOW 1.0

/* The default rule: margin DL_CRIT_MARGIN, W = DL_CRIT_WINDOW, no steady
 * test. */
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
/* The verdict; an undecided run becomes a capture by the horizon t_end.
 * DL_EUSAGE (no verdict) when the samples never spanned one window: no
 * running mean was formed, so "no passage" would rest on nothing. */
int dl_crit_classifier_verdict(const dl_crit_classifier *c, double t_end, dl_crit_verdict *v, dl_err *e);

/* One spin-up of m through dl_sim_run(), classified on the fly and stopped
 * as soon as the rule decides.  o->t_end is the horizon.  Omega_r of r is
 * used as given.  DL_EUSAGE when the last sample before the horizon comes
 * earlier than one window. */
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
/* The same bisection started at a and b, lo <= a < b <= hi (a guess,
 * header section 4; a = lo, b = hi is dl_crit_bisect).  a and b are moved
 * down onto leaf ends of the tree of [lo, hi] (dl_crit_bisect_leaf), so the
 * answer is the leaf dl_crit_bisect would find.  A guess that does not
 * straddle is widened, doubling its width, until it does or reaches lo and
 * hi; DL_ENUM then as above, and also when a is captured and b passes (not
 * monotone).  r->runs counts the classifications made. */
int dl_crit_bisect_from(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol, double a,
                        double b, dl_crit_bisect_result *r, dl_err *e);
/* The leaf [*L, *H] of the bisection tree of [lo, hi] to tol that holds x
 * (the nodes computed as dl_crit_bisect computes them, bit for bit; a node
 * equal to x counts as below it). */
void dl_crit_bisect_leaf(double lo, double hi, double tol, double x, double *L, double *H);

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

/* ---- one case, one method ------------------------------------------------ */

/* Defaults of the methods (the tool's options), each with its reason.
 * Classification horizon [s]: captured runs near the threshold still creep
 * up at 150 s; 150 -> 300 s moves the answer by 0.003-0.04 deg
 * (docs/critical-angle.md), less than the seed's difference, at half the
 * cost of every capture. */
#define DL_CRIT_T_END 150.0
/* Classification samples per second: the running mean is an exact angle
 * increment at any rate, so the rate sets only the time resolution of the
 * decision (0.1 s); the integrator's steps do not depend on it. */
#define DL_CRIT_RATE 10.0
/* Bisection bracket [deg]: 2 deg passes and 15 deg (the sets' delta0_deg)
 * is captured in every case of Table 3.2.  tol 0.05 deg: 9 halvings of
 * 13 deg give leaves of 0.0254 deg, the size of the horizon's own effect
 * (150 -> 300 s: 0.003-0.04 deg); finer would resolve the horizon, not the
 * threshold. */
#define DL_CRIT_LO_DEG 2.0
#define DL_CRIT_HI_DEG 15.0
#define DL_CRIT_TOL_DEG 0.05
/* Slope method.  Drift [deg/s]: the seed's "0.00005 deg" read per 1 ms
 * step (per second it would take 22 hours to reach 11 deg).  Block [s]:
 * the DL_CRIT_WINDOW argument again, 127 ripple periods per block mean.
 * After [s]: the break-away is gradual; s_a peaks 1 s after the passage in
 * the supercritical Dg run, 20 s leaves room for slower drifts and loads. */
#define DL_CRIT_DRIFT_DEG -0.05
#define DL_CRIT_BLOCK 1.0
#define DL_CRIT_AFTER 20.0
/* Blocks skipped at the start of the slope run's knee search: the start
 * from rest is a knee of its own (the speed rises from 0), and s_a needs
 * three block means. */
#define DL_CRIT_SLOPE_SKIP_BLOCKS 3
/* Blocks simulated past the end of the knee search: s_a at t_s uses the
 * block means up to t_s + 1.5 blocks, and the refinement its neighbour. */
#define DL_CRIT_SLOPE_TAIL_BLOCKS 3
/* Orbit classifier: the peak of Tm_req(Omega) searched over [0.5, 1.15]
 * Omega_r on a grid of 40 points, then refined (dl_orbit_peak_torque).  The
 * hump of Tm_req peaks at 1.00-1.01 Omega_r in the table's cases and is at
 * least 10 % of Omega_r wide at half its height (the subcritical one, the
 * narrower: 28 rad/s at 244 rad/s), so a step of 1.7 % brackets its top; 0.5 Omega_r is far below it, and 1.15
 * lies beyond the passage speed (1 + DL_CRIT_MARGIN) Omega_r of the
 * simulated classifier: a torque above the peak carries the spin-up past
 * the speed where a simulation calls the passage. */
#define DL_CRIT_ORBIT_W_LO 0.5
#define DL_CRIT_ORBIT_W_HI 1.15
#define DL_CRIT_ORBIT_NGRID 40
/* Samples of one classified run: the classifier keeps every sample (16
 * bytes), so 1e8 is 1.6 GB, surely a typo in --t-end or --rate. */
#define DL_CRIT_MAX_SAMPLES 1e8
/* The simulated bisection's guess (--bracket-from-orbit): the runs start
 * at the ends of the leaf holding the orbit criterion's root delta0* and of
 * the leaf below it.  With a finite horizon the simulated threshold lies at
 * or below the quasi-static one: 0, 1, 2 and 4 leaves below it in Table 3.2
 * (subcritical; supercritical Dg, 2 Dg, 3 Dg), so two leaves hold four of
 * the six cases in 3 runs and the others cost one widening and 2 runs
 * more. */
#define DL_CRIT_GUESS_LEAVES_BELOW 1
/* The guess's peak search: over [0.9, 1.15] Omega_r on 16 points, the
 * classifier's grid step without its points far below the hump (whose peak
 * lies at 1.00-1.01 Omega_r and whose half width at half height is at least
 * 5 % of Omega_r): about 30 orbits instead of 55.  Only a guess: the runs
 * (and for the orbit method the classifier) verify it. */
#define DL_CRIT_GUESS_W_LO 0.9
#define DL_CRIT_GUESS_NGRID 16
/* Brent on the orbit criterion stops when delta0* is known to a quarter of
 * a leaf: the guess only places the first runs, which verify it. */
#define DL_CRIT_GUESS_XTOL 0.25
/* Brent iterations allowed; ln(peak Tm_req / Tm) is smooth and nearly
 * linear in delta0, converging in 2-4. */
#define DL_CRIT_GUESS_MAXIT 50

/* The options of every method; dl_crit_opts_default() fills the defaults
 * above. */
typedef struct dl_crit_opts {
	dl_runopt run;            /* drive, start, horizon run.sim.t_end, rate, integrator; run.sim.progress
	                             is used by the slope method's one long run only */
	double omega_r;           /* resonance speed [rad/s]; 0: computed per run (dl_crit_resonance) */
	dl_crit_rule rule;        /* margin, window, steady test; Omega_r filled per run */
	double lo, hi, tol;       /* bisection bracket and tolerance [deg] (slope: lo ends the drift) */
	int guess;                /* bisect, orbit: start from the orbit criterion's root (section 4) */
	double guess_deg;         /* or from this delta0 [deg], e.g. an orbit row's; NAN: neither */
	double drift;             /* slope: d delta0/dt [deg/s] < 0; 0: the parameter delta0_rate_deg if
	                             non-zero, else DL_CRIT_DRIFT_DEG */
	double block, after;      /* slope: block width [s], knee search past the passage [s] */
	/* One line per classification ("supercritical Dg x 1: delta0 = ..."),
	 * for --progress; NULL: none. */
	void (*report)(const char *line, void *user);
	void *report_user;
} dl_crit_opts;

void dl_crit_opts_default(dl_crit_opts *o);

/* One case: a parameter set with Dg scaled by dg_multiple.  The methods set
 * delta0_deg, Dg and delta0_rate_deg in *par as they go. */
typedef struct dl_crit_case {
	dl_params *par;
	const dl_model_def *def;
	const char *name;         /* case name of the messages and rows */
	double dg0;               /* Dg of the parameters */
	double delta0_deg;        /* delta0_deg of the parameters: the slope run's start */
	double drift0_deg;        /* delta0_rate_deg of the parameters [deg/s] */
	double dg_multiple;       /* this row's multiple */
} dl_crit_case;

/* The case of the parameters par (as loaded) and model m built from them. */
void dl_crit_case_init(dl_crit_case *c, dl_params *par, const dl_model *m, const char *name);

/* One row of the table. */
typedef struct dl_crit_result {
	double crit;              /* delta0_crit [deg] */
	double lo, hi;            /* bracket [deg]: lo passes, hi is captured (slope: the knee's block) */
	double t_horizon;         /* [s]; 0: no horizon (orbit) */
	double Omega_r;           /* resonance speed at hi (bisections) or at delta0_crit (slope) [rad/s] */
	int runs;                 /* simulated runs (bisect, slope) or orbit peak searches (orbit, the
	                             start's included) */
	int guess_evals;          /* orbit peak searches spent on the start (--bracket-from-orbit) */
	char note[640];           /* one comment line on how the row was found */
} dl_crit_result;

typedef struct dl_crit_method {
	const char *name;
	/* the classifier of the bisections (NULL: slope) */
	dl_crit_classify_fn classify;
	int (*run)(const struct dl_crit_method *m, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
	           dl_err *e);
	/* the method's header lines: horizon, bracket, rule, meaning of bracket_deg */
	void (*header)(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c);
} dl_crit_method;

extern const dl_crit_method dl_crit_methods[];
extern const int dl_crit_nmethods;
/* NULL when there is none of that name. */
const dl_crit_method *dl_crit_method_find(const char *name);
/* "slope, bisect or orbit", for messages. */
const char *dl_crit_method_names(void);

/* Checks across options that need no parameters (DL_EUSAGE naming the
 * options): the bracket, the steady test, --window against the horizon,
 * --block against --rate, the guess (--bracket-from-orbit, --guess-deg). */
int dl_crit_opts_check(const dl_crit_method *m, const dl_crit_opts *o, dl_err *e);
/* Checks of a case before any run (DL_EUSAGE): the slope run starts above
 * lo, drifts down, and its horizon holds one window; the slope's horizon
 * (--t-end, else the time delta0 takes to drift down to lo) is then set in
 * o->run.sim.t_end, so that the run options' header tells it. */
int dl_crit_prepare(const dl_crit_method *m, dl_crit_opts *o, const dl_crit_case *c, dl_err *e);
/* Header lines of the method and rule (method, omega_r, margin, window,
 * steady test, then the method's own; the run options' lines, rate
 * included, are dl_runopt_header's). */
void dl_crit_header(dl_writer *w, const dl_crit_method *m, const dl_crit_opts *o, const dl_crit_case *c);
/* The column line of the table. */
#define DL_CRIT_COLUMNS                                                                                            \
	"case Dg_multiple delta0_crit_deg method bracket_deg lo_deg hi_deg t_horizon[s] omega_r[rad/s] runs"

/* The critical angle of case c by method m: one row. */
int dl_crit_find(const dl_crit_method *m, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r, dl_err *e);
/* The row r of case c: its note as a comment, then the DL_CRIT_COLUMNS
 * (numbers to digits significant digits), flushed. */
void dl_crit_write_row(dl_writer *w, int digits, const dl_crit_method *m, const dl_crit_case *c,
                       const dl_crit_result *r);
/* The rows' case name into buf: name (--case) if not NULL, else the base
 * name of pfile (the last -p file) without ".par", else "default"; "case"
 * if that is empty or holds a blank. */
void dl_crit_case_name(char *buf, size_t n, const char *name, const char *pfile);

#endif
