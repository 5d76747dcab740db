/* critical.c: see critical.h. */
#include "critical.h"

#include <complex.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "cli.h"
#include "eig.h"
#include "num.h"
#include "orbit.h"

const char *dl_crit_class_name(int cls)
{
	switch (cls) {
	case DL_CRIT_PASSAGE: return "passage";
	case DL_CRIT_CAPTURE: return "capture";
	default: return "undecided";
	}
}

/* ---- resonance speed ---------------------------------------------------- */

/* Torsional natural frequency [rad/s] of the system averaged over one
 * period at speed Omega. */
static int torsional_at(const dl_model *m, double Omega, double Tm, double *omega, dl_err *e)
{
	const int n = m->def->ndof;
	double Mt[9], Ct[9], Kt[9], f[3], Ma[9] = {0}, Ka[9] = {0}, A[9], B[9];
	double complex lam[3], V[9];
	int finite[3], tw = -1, best = -1, code;
	double share_best = -1, T = M_PI / Omega;

	for (int i = 0; i < n; i++)
		if (m->def->free[i] == DL_Z_TWIST)
			tw = i;
	if (tw < 0)
		return dl_err_set(e, DL_ENUM, "model %s has no twist coordinate", m->def->name);
	for (int j = 0; j < DL_CRIT_RES_NAVG; j++) {
		dl_model_ltv(m, Omega, Tm, T * j / DL_CRIT_RES_NAVG, Mt, Ct, Kt, f);
		for (int i = 0; i < n * n; i++)
			Ma[i] += Mt[i] / DL_CRIT_RES_NAVG, Ka[i] += Kt[i] / DL_CRIT_RES_NAVG;
	}
	for (int i = 0; i < n; i++)  /* row-major to column-major */
		for (int k = 0; k < n; k++)
			A[i + k * n] = Ka[i * n + k], B[i + k * n] = Ma[i * n + k];
	if ((code = dl_eig_pencil(n, A, B, lam, finite, V, NULL, e)) != DL_OK)
		return code;
	for (int j = 0; j < n; j++) {
		double num, den = 0;
		if (!finite[j] || !(creal(lam[j]) > 0))
			continue;  /* the rigid rotation (lambda ~ 0) and infinite ones */
		for (int i = 0; i < n; i++)
			den += cabs(V[i + j * n]) * cabs(V[i + j * n]);
		num = cabs(V[tw + j * n]) * cabs(V[tw + j * n]);
		if (den > 0 && num / den > share_best)
			share_best = num / den, best = j;
	}
	if (best < 0)
		return dl_err_set(e, DL_ENUM, "no torsional mode of the time-averaged system at Omega = %.6g rad/s", Omega);
	*omega = sqrt(creal(lam[best]));
	return DL_OK;
}

int dl_crit_resonance(const dl_model *m, double Tm, double *Omega_r, double *omega_t, dl_err *e)
{
	double W = 1, w = 0;
	int code;
	for (int it = 0; it < DL_CRIT_RES_MAXIT; it++) {
		double Wn;
		if ((code = torsional_at(m, W, Tm, &w, e)) != DL_OK)
			return code;
		Wn = w / 2;
		if (fabs(Wn - W) <= DL_CRIT_RES_RTOL * Wn) {
			if (Omega_r)
				*Omega_r = Wn;
			if (omega_t)
				*omega_t = 2 * Wn;
			return DL_OK;
		}
		W = Wn;
	}
	return dl_err_set(e, DL_ENUM, "resonance speed: Omega = omega_t(Omega) / 2 did not converge in %d iterations",
	                  DL_CRIT_RES_MAXIT);
}

/* ---- classifier --------------------------------------------------------- */

dl_crit_rule dl_crit_rule_default(double Omega_r)
{
	dl_crit_rule r = {Omega_r, DL_CRIT_MARGIN, DL_CRIT_WINDOW, 0.0, 0.0};
	return r;
}

int dl_crit_rule_check(const dl_crit_rule *r, dl_err *e)
{
	if (!(r->Omega_r > 0 && isfinite(r->Omega_r)))
		return dl_err_set(e, DL_EUSAGE, "resonance speed %g rad/s: must be positive", r->Omega_r);
	if (!(r->margin >= 0 && isfinite(r->margin)))
		return dl_err_set(e, DL_EUSAGE, "margin %g: must be >= 0", r->margin);
	if (!(r->window > 0 && isfinite(r->window)))
		return dl_err_set(e, DL_EUSAGE, "running-mean window %g s: must be positive", r->window);
	if (!(r->steady >= 0 && isfinite(r->steady)))
		return dl_err_set(e, DL_EUSAGE, "steady window %g s: must be >= 0", r->steady);
	if (r->steady > 0 && !(r->steady_accel > 0 && isfinite(r->steady_accel)))
		return dl_err_set(e, DL_EUSAGE, "steady acceleration %g rad/s^2: must be positive", r->steady_accel);
	return DL_OK;
}

struct dl_crit_classifier {
	dl_crit_rule r;
	double *t, *th;
	long n, cap;
	long hint[3];      /* search hints for t - W, t - S, t - S - W (move forward only) */
	int cls;
	double t_dec, w_dec, peak;
	const char *why;
};

dl_crit_classifier *dl_crit_classifier_alloc(const dl_crit_rule *r, dl_err *e)
{
	dl_crit_classifier *c;
	if (dl_crit_rule_check(r, e) != DL_OK)
		return NULL;
	if (!(c = calloc(1, sizeof *c))) {
		dl_err_set(e, DL_ENOMEM, "out of memory");
		return NULL;
	}
	c->r = *r;
	dl_crit_classifier_reset(c);
	return c;
}

void dl_crit_classifier_free(dl_crit_classifier *c)
{
	if (!c)
		return;
	free(c->t);
	free(c->th);
	free(c);
}

void dl_crit_classifier_reset(dl_crit_classifier *c)
{
	c->n = 0;
	memset(c->hint, 0, sizeof c->hint);
	c->cls = DL_CRIT_UNDECIDED;
	c->t_dec = c->w_dec = NAN;
	c->peak = -INFINITY;
	c->why = "";
}

/* Angle at time tq (t[0] <= tq <= t[n-1]) by linear interpolation; *hint is
 * an index with t[*hint] <= tq, advanced in place. */
static double angle_at(const double *t, const double *th, long n, double tq, long *hint)
{
	long j = *hint;
	while (j + 1 < n && t[j + 1] <= tq)
		j++;
	*hint = j;
	if (j + 1 >= n)
		return th[n - 1];
	return th[j] + (th[j + 1] - th[j]) * (tq - t[j]) / (t[j + 1] - t[j]);
}

int dl_crit_classifier_push(dl_crit_classifier *c, double t, double thetaL, dl_err *e)
{
	const dl_crit_rule *r = &c->r;
	double t0, wbar;

	if (!isfinite(t) || !isfinite(thetaL)) {
		dl_err_set(e, DL_EDATA, "sample at t = %g: not a finite number", t);
		return -1;
	}
	if (c->n > 0 && !(t > c->t[c->n - 1])) {
		dl_err_set(e, DL_EDATA, "sample at t = %.17g: time not increasing (previous %.17g)", t, c->t[c->n - 1]);
		return -1;
	}
	if (c->n == c->cap) {
		long cap = c->cap ? 2 * c->cap : 1024;  /* doubling: amortised O(1) per sample */
		double *a = realloc(c->t, cap * sizeof *a), *b;
		if (a)
			c->t = a;
		b = a ? realloc(c->th, cap * sizeof *b) : NULL;
		if (!b) {
			dl_err_set(e, DL_ENOMEM, "out of memory");
			return -1;
		}
		c->th = b;
		c->cap = cap;
	}
	c->t[c->n] = t;
	c->th[c->n] = thetaL;
	c->n++;
	if (c->cls != DL_CRIT_UNDECIDED)
		return c->cls;
	t0 = c->t[0];
	if (t - t0 < r->window)
		return c->cls;
	wbar = (thetaL - angle_at(c->t, c->th, c->n, t - r->window, &c->hint[0])) / r->window;
	if (wbar > c->peak)
		c->peak = wbar;
	if (wbar > (1 + r->margin) * r->Omega_r) {
		c->cls = DL_CRIT_PASSAGE;
		c->why = "above (1+margin) Omega_r";
	} else if (r->steady > 0 && t - t0 >= r->steady + r->window && wbar < r->Omega_r) {
		double a = angle_at(c->t, c->th, c->n, t - r->steady, &c->hint[1]);
		double b = angle_at(c->t, c->th, c->n, t - r->steady - r->window, &c->hint[2]);
		double wprev = (a - b) / r->window;
		if (fabs(wbar - wprev) / r->steady < r->steady_accel) {
			c->cls = DL_CRIT_CAPTURE;
			c->why = "steady below Omega_r";
		}
	}
	if (c->cls != DL_CRIT_UNDECIDED)
		c->t_dec = t, c->w_dec = wbar;
	return c->cls;
}

void dl_crit_classifier_samples(const dl_crit_classifier *c, const double **t, const double **th, long *n)
{
	*t = c->t;
	*th = c->th;
	*n = c->n;
}

int dl_crit_classifier_verdict(const dl_crit_classifier *c, double t_end, dl_crit_verdict *v, dl_err *e)
{
	if (c->cls == DL_CRIT_UNDECIDED && !(c->n > 0 && c->t[c->n - 1] - c->t[0] >= c->r.window))
		return dl_err_set(e, DL_EUSAGE,
		                  "the samples span %.6g s, less than the running-mean window %.6g s: no mean speed, no "
		                  "verdict (shorten --window or lengthen --t-end)",
		                  c->n > 0 ? c->t[c->n - 1] - c->t[0] : 0.0, c->r.window);
	v->Omega_r = c->r.Omega_r;
	v->peak = c->peak;
	if (c->cls != DL_CRIT_UNDECIDED) {
		v->cls = c->cls;
		v->t = c->t_dec;
		v->wbar = c->w_dec;
		v->why = c->why;
		return DL_OK;
	}
	v->cls = DL_CRIT_CAPTURE;
	v->t = t_end;
	v->why = "no passage by the horizon";
	{
		long h = 0;
		double tl = c->t[c->n - 1];
		v->wbar = (c->th[c->n - 1] - angle_at(c->t, c->th, c->n, tl - c->r.window, &h)) / c->r.window;
	}
	return DL_OK;
}

typedef struct {
	dl_crit_classifier *c;
	double after;      /* < 0: stop at the decision; else run this long past a passage */
	double t_stop;     /* NAN until then */
	dl_err err;
	int failed;
} run_ctx;

static int run_sink(const dl_sim_sample *s, void *user)
{
	run_ctx *rc = user;
	int cls = dl_crit_classifier_push(rc->c, s->t, s->aux->thL, &rc->err);
	if (cls < 0) {
		rc->failed = 1;
		return 1;
	}
	if (rc->after < 0)
		return cls != DL_CRIT_UNDECIDED;
	if (cls == DL_CRIT_PASSAGE && isnan(rc->t_stop))
		rc->t_stop = s->t + rc->after;
	return !isnan(rc->t_stop) && s->t >= rc->t_stop;
}

/* One classified spin-up (dl_crit_run), kept on for after seconds past a
 * passage when after >= 0; the classifier with every sample is handed to
 * *keep (free it with dl_crit_classifier_free) when keep is not NULL. */
static int classified_run(const dl_model *m, const dl_sim_opts *o, const dl_crit_rule *r, double after,
                          dl_crit_classifier **keep, dl_crit_verdict *v, dl_err *e)
{
	run_ctx rc = {NULL, after, NAN, {0}, 0};
	int code;
	if (!(o->t_end >= r->window))
		return dl_err_set(e, DL_EUSAGE,
		                  "horizon %g s is shorter than the running-mean window %g s: no mean speed, no verdict",
		                  o->t_end, r->window);
	if (!(rc.c = dl_crit_classifier_alloc(r, e)))
		return e ? e->code : DL_EUSAGE;
	code = dl_sim_run(m, o, run_sink, &rc, NULL, NULL, e);
	if (code == DL_OK && rc.failed) {
		if (e)
			*e = rc.err;
		code = rc.err.code;
	}
	if (code == DL_OK)
		code = dl_crit_classifier_verdict(rc.c, o->t_end, v, e);
	if (keep && code == DL_OK)
		*keep = rc.c;
	else
		dl_crit_classifier_free(rc.c);
	return code;
}

int dl_crit_run(const dl_model *m, const dl_sim_opts *o, const dl_crit_rule *r, dl_crit_verdict *v, dl_err *e)
{
	return classified_run(m, o, r, -1, NULL, v, e);
}

/* ---- the quantity sought ------------------------------------------------ */

const dl_crit_quantity dl_crit_quantities[DL_CRIT_NFOR] = {
	{DL_CRIT_FOR_DELTA0, "delta0", "delta0", "deg", DL_CRIT_COLUMNS, DL_CRIT_PASSAGE, DL_CRIT_LO_DEG, DL_CRIT_HI_DEG,
	 DL_CRIT_TOL_DEG},
	{DL_CRIT_FOR_VOLTAGE, "voltage", "V", "V", DL_CRIT_COLUMNS_V, DL_CRIT_CAPTURE, DL_CRIT_LO_V, DL_CRIT_HI_V,
	 DL_CRIT_TOL_V},
	{DL_CRIT_FOR_TORQUE, "torque", "T0", "N m", DL_CRIT_COLUMNS_T, DL_CRIT_CAPTURE, DL_CRIT_LO_NM, DL_CRIT_HI_NM,
	 DL_CRIT_TOL_NM},
};

const dl_crit_quantity *dl_crit_quantity_find(const char *name)
{
	for (int i = 0; i < DL_CRIT_NFOR; i++)
		if (!strcmp(dl_crit_quantities[i].name, name))
			return &dl_crit_quantities[i];
	return NULL;
}

const char *dl_crit_quantity_names(void) { return "delta0, voltage or torque"; }

/* ---- bisection ---------------------------------------------------------- */

static void verdict_text(char *buf, size_t n, const dl_crit_quantity *q, double d, const dl_crit_verdict *v)
{
	snprintf(buf, n, "%s = %.6g %s: %s (%s, t = %.6g s, mean speed %.6g rad/s, Omega_r %.6g rad/s)", q->symbol, d,
	         q->unit, dl_crit_class_name(v->cls), v->why, v->t, v->wbar, v->Omega_r);
}

/* Whether verdict class cls is the one wanted at the low end of the
 * bracket (an undecided run counts as captured, as its verdict says). */
static int is_lo(const dl_crit_quantity *q, int cls)
{
	return (cls == DL_CRIT_PASSAGE) == (q->lo_cls == DL_CRIT_PASSAGE);
}

void dl_crit_bisect_leaf(double lo, double hi, double tol, double x, double *L, double *H)
{
	while (hi - lo > tol) {
		double mid = 0.5 * (lo + hi);
		if (mid <= lo || mid >= hi)
			break;  /* bracket at the resolution of doubles */
		if (mid <= x)
			lo = mid;
		else
			hi = mid;
	}
	*L = lo;
	*H = hi;
}

/* The verdicts known during one bisection: those of the runs made, and by
 * monotonicity every value at or below one of the low end's class has that
 * class (for delta0: passes) and every one at or above one of the other
 * class has the other.  Runs past KNOWN_MAX are not remembered
 * (a bisection of doubles makes at most about 64 + 2 x 64). */
#define KNOWN_MAX 256

typedef struct {
	const dl_crit_quantity *q;
	dl_crit_classify_fn classify;
	void *user;
	double x[KNOWN_MAX];
	dl_crit_verdict v[KNOWN_MAX];
	int n, runs;
	double lo_max, hi_min;  /* largest value of the low end's class, smallest of the other */
} known;

/* Verdict at d: a run's, or (implied != 0) one implied by monotonicity
 * (only its class is set), or a new run. */
static int verdict_at(known *k, double d, int implied, dl_crit_verdict *v, dl_err *e)
{
	int code;
	for (int i = 0; i < k->n; i++)
		if (k->x[i] == d) {
			*v = k->v[i];
			return DL_OK;
		}
	if (implied && (d <= k->lo_max || d >= k->hi_min)) {
		int lo_cls = k->q->lo_cls, hi_cls = lo_cls == DL_CRIT_PASSAGE ? DL_CRIT_CAPTURE : DL_CRIT_PASSAGE;
		memset(v, 0, sizeof *v);
		v->cls = d <= k->lo_max ? lo_cls : hi_cls;
		return DL_OK;
	}
	if ((code = k->classify(d, v, k->user, e)) != DL_OK)
		return code;
	k->runs++;
	if (k->n < KNOWN_MAX)
		k->x[k->n] = d, k->v[k->n++] = *v;
	if (is_lo(k->q, v->cls) && d > k->lo_max)
		k->lo_max = d;
	if (!is_lo(k->q, v->cls) && d < k->hi_min)
		k->hi_min = d;
	return DL_OK;
}

static int not_straddling(dl_err *e, const dl_crit_quantity *q, double a, const dl_crit_verdict *va, double b,
                          const dl_crit_verdict *vb)
{
	char ta[320], tb[320];
	int lo_pass = q->lo_cls == DL_CRIT_PASSAGE;
	verdict_text(ta, sizeof ta, q, a, va);
	verdict_text(tb, sizeof tb, q, b, vb);
	return dl_err_set(e, DL_ENUM, "bisection bracket does not straddle the threshold (want %s at lo, %s at hi): %s; %s",
	                  lo_pass ? "passage" : "capture", lo_pass ? "capture" : "passage", ta, tb);
}

int dl_crit_bisect_from(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol, double a,
                        double b, dl_crit_bisect_result *r, dl_err *e)
{
	return dl_crit_bisect_q(NULL, classify, user, lo, hi, tol, a, b, r, e);
}

int dl_crit_bisect_q(const dl_crit_quantity *q, dl_crit_classify_fn classify, void *user, double lo, double hi,
                     double tol, double a, double b, dl_crit_bisect_result *r, dl_err *e)
{
	known k = {q ? q : &dl_crit_quantities[DL_CRIT_FOR_DELTA0], classify, user, {0}, {{0}}, 0, 0, -INFINITY,
	           INFINITY};
	dl_crit_verdict va, vb;
	double L, H, w;
	int code;

	q = k.q;
	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi))
		return dl_err_set(e, DL_EUSAGE, "bisection bracket [%g, %g] %s: need lo < hi", lo, hi, q->unit);
	if (!(tol > 0))
		return dl_err_set(e, DL_EUSAGE, "bisection tolerance %g %s: must be positive", tol, q->unit);
	if (!(lo <= a && a < b && b <= hi))
		return dl_err_set(e, DL_EUSAGE, "bisection start [%g, %g] %s: need %g <= a < b <= %g", a, b, q->unit, lo,
		                  hi);
	memset(r, 0, sizeof *r);
	/* a down, b up onto leaf ends; w the width of a leaf */
	dl_crit_bisect_leaf(lo, hi, tol, b, &L, &H);
	b = L == b ? b : H;
	dl_crit_bisect_leaf(lo, hi, tol, a, &L, &H);
	a = L;
	w = H - L;
	if ((code = verdict_at(&k, a, 0, &va, e)) != DL_OK || (code = verdict_at(&k, b, 0, &vb, e)) != DL_OK)
		return code;
	/* widen, doubling, until a has the low end's class (delta0: passes)
	 * and b the other */
	while (!(is_lo(q, va.cls) && !is_lo(q, vb.cls))) {
		double d = b - a, x;
		if ((!is_lo(q, va.cls) && is_lo(q, vb.cls)) || (!is_lo(q, va.cls) && a <= lo) ||
		    (is_lo(q, vb.cls) && b >= hi))
			return not_straddling(e, q, a, &va, b, &vb);
		if (!is_lo(q, va.cls)) {  /* both of the high end's class: the threshold lies below a */
			b = a, vb = va;
			x = a - 2 * d + 0.5 * w;
			if (x <= lo)
				a = lo;
			else
				dl_crit_bisect_leaf(lo, hi, tol, x, &a, &H);
			code = verdict_at(&k, a, 0, &va, e);
		} else {  /* both of the low end's class: above b */
			a = b, va = vb;
			x = b + 2 * d - 0.5 * w;
			if (x >= hi)
				b = hi;
			else
				dl_crit_bisect_leaf(lo, hi, tol, x, &L, &b);
			code = verdict_at(&k, b, 0, &vb, e);
		}
		if (code != DL_OK)
			return code;
	}
	/* the bisection of [lo, hi], running only the nodes not implied */
	L = lo, H = hi;
	while (H - L > tol) {
		double mid = 0.5 * (L + H);
		dl_crit_verdict vm;
		if (mid <= L || mid >= H)
			break;  /* bracket at the resolution of doubles */
		if ((code = verdict_at(&k, mid, 1, &vm, e)) != DL_OK)
			return code;
		if (is_lo(q, vm.cls))
			L = mid;
		else
			H = mid;
	}
	/* the final ends' own verdicts (run unless known: header section 4) */
	if ((code = verdict_at(&k, L, 0, &r->vlo, e)) != DL_OK || (code = verdict_at(&k, H, 0, &r->vhi, e)) != DL_OK)
		return code;
	if (!is_lo(q, r->vlo.cls) || is_lo(q, r->vhi.cls))
		return dl_err_set(e, DL_ENUM, "capture is not monotone in %s near %.9g %s: the final bracket's ends "
		                  "are %s and %s", q->symbol, 0.5 * (L + H), q->unit, dl_crit_class_name(r->vlo.cls),
		                  dl_crit_class_name(r->vhi.cls));
	r->lo = L;
	r->hi = H;
	r->crit = 0.5 * (L + H);
	r->runs = k.runs;
	return DL_OK;
}

int dl_crit_bisect(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol,
                   dl_crit_bisect_result *r, dl_err *e)
{
	return dl_crit_bisect_from(classify, user, lo, hi, tol, lo, hi, r, e);
}

/* ---- slope method ------------------------------------------------------- */

void dl_crit_slope_free(dl_crit_slope *r)
{
	if (!r)
		return;
	free(r->tb);
	r->tb = r->wb = r->tc = r->ac = r->ts = r->sa = NULL;
}

/* Knee offset d (blocks) from the parabola vertex p through the three
 * samples around the peak: p = d / (5/2 - 6 d^2) inverted (critical.h). */
static double knee_offset(double sm, double s0, double sp)
{
	double den = sm - 2 * s0 + sp, p;
	if (!(den < 0))
		return 0;  /* not a strict maximum: no refinement */
	p = 0.5 * (sm - sp) / den;
	if (p > 0.5)
		p = 0.5;
	if (p < -0.5)
		p = -0.5;
	if (fabs(p) < 1e-300)
		return 0;  /* p = 0: the peak sample is the knee (the formula below is 0/0) */
	return (-1 + sqrt(1 + 60 * p * p)) / (12 * p);
}

int dl_crit_slope_find(const double *t, const double *x, long n, int kind, double h, double t_from, double t_to,
                       dl_crit_slope *r, dl_err *e)
{
	double *ang = NULL, *buf;
	const double *a;
	long nb, hint = 0, best = -1;

	memset(r, 0, sizeof *r);
	r->h = h;
	if (!(h > 0))
		return dl_err_set(e, DL_EUSAGE, "slope method: block width %g s must be positive", h);
	if (n < 2)
		return dl_err_set(e, DL_EDATA, "slope method: %ld samples, too few", n);
	for (long i = 0; i < n; i++) {
		if (!isfinite(t[i]) || !isfinite(x[i]))
			return dl_err_set(e, DL_EDATA, "slope method: sample %ld is not finite", i);
		if (i > 0 && !(t[i] > t[i - 1]))
			return dl_err_set(e, DL_EDATA, "slope method: time not increasing at sample %ld (t = %.17g)", i, t[i]);
	}
	/* (1 + 1e-12): a span of k blocks that rounds a little short still makes k */
	nb = (long)floor((t[n - 1] - t[0]) / h * (1 + 1e-12));
	if (nb < 4)
		return dl_err_set(e, DL_EDATA,
		                  "slope method: %.6g s of data make %ld blocks of %.6g s, need at least 4", t[n - 1] - t[0],
		                  nb, h);
	if (kind == DL_CRIT_SPEED) {
		if (!(ang = malloc(n * sizeof *ang)))
			return dl_err_set(e, DL_ENOMEM, "out of memory");
		ang[0] = 0;
		for (long i = 1; i < n; i++)
			ang[i] = ang[i - 1] + 0.5 * (x[i] + x[i - 1]) * (t[i] - t[i - 1]);
		a = ang;
	} else {
		a = x;
	}
	/* one allocation: tb wb (nb) tc ac (nb-1) ts sa (nb-2) */
	if (!(buf = malloc((6 * nb) * sizeof *buf))) {
		free(ang);
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	}
	r->tb = buf;
	r->wb = buf + nb;
	r->tc = buf + 2 * nb;
	r->ac = buf + 3 * nb;
	r->ts = buf + 4 * nb;
	r->sa = buf + 5 * nb;
	r->nb = nb;
	{
		double prev = angle_at(t, a, n, t[0], &hint);
		for (long j = 0; j < nb; j++) {
			double te = t[0] + (j + 1) * h;  /* t0 + k h, never accumulated */
			double cur = angle_at(t, a, n, te > t[n - 1] ? t[n - 1] : te, &hint);
			r->tb[j] = t[0] + (j + 0.5) * h;
			r->wb[j] = (cur - prev) / h;
			prev = cur;
		}
	}
	free(ang);
	for (long i = 0; i + 1 < nb; i++) {  /* eqs. 3.7, 3.8 */
		double dt = r->tb[i + 1] - r->tb[i];
		r->ac[i] = (r->wb[i + 1] - r->wb[i]) / dt;
		r->tc[i] = r->tb[i] + dt / 2;
	}
	for (long i = 0; i + 2 < nb; i++) {  /* eqs. 3.9, 3.10 */
		double dt = r->tc[i + 1] - r->tc[i];
		r->sa[i] = (r->ac[i + 1] - r->ac[i]) / dt;
		r->ts[i] = r->tc[i] + dt / 2;
		if (r->ts[i] >= t_from && r->ts[i] <= t_to && (best < 0 || r->sa[i] > r->sa[best]))
			best = i;
	}
	if (best < 0) {
		dl_crit_slope_free(r);
		return dl_err_set(e, DL_EDATA, "slope method: no slope sample in [%.6g, %.6g] s", t_from, t_to);
	}
	r->k = best;
	r->t_peak = r->ts[best];
	r->s_max = r->sa[best];
	r->t_knee = r->t_peak;
	if (best > 0 && best + 3 < nb)
		r->t_knee += h * knee_offset(r->sa[best - 1], r->sa[best], r->sa[best + 1]);
	return DL_OK;
}

/* ---- one case, one method ------------------------------------------------ */

void dl_crit_opts_default(dl_crit_opts *o)
{
	memset(o, 0, sizeof *o);
	dl_runopt_default(&o->run);
	o->run.sim.t_end = DL_CRIT_T_END;
	o->run.sim.rate = DL_CRIT_RATE;
	o->rule = dl_crit_rule_default(1);
	dl_crit_opts_for(o, &dl_crit_quantities[DL_CRIT_FOR_DELTA0]);
	o->guess_deg = NAN;
	o->block = DL_CRIT_BLOCK;
	o->after = DL_CRIT_AFTER;
}

void dl_crit_opts_for(dl_crit_opts *o, const dl_crit_quantity *q)
{
	o->q = q;
	o->lo = q->lo;
	o->hi = q->hi;
	o->tol = q->tol;
	o->rule.margin = q->id == DL_CRIT_FOR_DELTA0 ? DL_CRIT_MARGIN : DL_CRIT_MARGIN_DRIVE;
}

const dl_drive_def *dl_crit_drive(const dl_crit_opts *o)
{
	switch (o->q->id) {
	case DL_CRIT_FOR_VOLTAGE: return &dl_drive_defs[DL_DRIVE_DC];
	case DL_CRIT_FOR_TORQUE: return &dl_drive_defs[DL_DRIVE_TORQUE];
	default: return o->run.drive_def;
	}
}

void dl_crit_case_init(dl_crit_case *c, dl_params *par, const dl_model *m, const char *name)
{
	c->par = par;
	c->def = m->def;
	c->name = name;
	c->dg0 = dl_params_get(par, "Dg");
	c->delta0_deg = dl_params_get(par, "delta0_deg");
	c->drift0_deg = m->p.delta0_rate * 180 / M_PI;
	c->dg_multiple = 1;
}

/* The slope run's drift [deg/s]: --drift, else the parameters', else the
 * default. */
static double slope_drift(const dl_crit_opts *o, const dl_crit_case *c)
{
	return o->drift != 0 ? o->drift : c->drift0_deg != 0 ? c->drift0_deg : DL_CRIT_DRIFT_DEG;
}

/* The slope run's horizon [s]: --t-end, else the time delta0 takes to
 * drift down to lo. */
static double slope_t_end(const dl_crit_opts *o, const dl_crit_case *c)
{
	return o->run.have_tend ? o->run.sim.t_end : (c->delta0_deg - o->lo) / -slope_drift(o, c);
}

/* The orbit criterion at one delta0 [deg]: drive torque Tm and the peak
 * Tpk of Tm_req(Omega) at Wpk [N m, rad/s], resonance speed Omega_r. */
typedef struct {
	double d, Tm, Tpk, Wpk, Omega_r;
	int guess;         /* over the guess's range (DL_CRIT_GUESS_W_LO) */
} orbit_pt;

/* Everything a classification needs; the orbit criterion's last values
 * are kept (GSL's root finder evaluates its bracket's ends again). */
#define ORBIT_MEMO 8
typedef struct {
	dl_crit_case *c;
	const dl_crit_opts *o;
	orbit_pt memo[ORBIT_MEMO];
	int nmemo, searches;
} method_ctx;

/* Model with delta0 = d [deg] (NAN: as the parameters say) and Dg scaled. */
static int case_model(const dl_crit_case *c, double d, dl_model *m, dl_err *e)
{
	int code;
	if (!isnan(d) && (code = dl_params_set(c->par, "delta0_deg", d, "critical-angle", e)) != DL_OK)
		return code;
	if ((code = dl_params_set(c->par, "Dg", c->dg_multiple * c->dg0, "--dg-multiples", e)) != DL_OK)
		return code;
	return dl_model_init(m, c->def, c->par, e);
}

/* One trial of the quantity at x: the model, its drive and the orbit's
 * view of that drive (a constant torque Tm and the damping c_in on the
 * input, lib/orbit.h). */
typedef struct {
	dl_model m;
	dl_drive d;
	double Tm;    /* torque: T0 (- T_Lc); dc: k_t V / R_a */
	double c_in;  /* dc: k_t k_b / R_a + b_m; torque: 0 */
} trial;

static int case_trial(const dl_crit_case *c, const dl_crit_opts *o, double x, trial *t, dl_err *e)
{
	const int q = o->q->id;
	const dl_drive_def *def = dl_crit_drive(o);
	double V = q == DL_CRIT_FOR_VOLTAGE ? x : o->run.voltage;
	int code;

	if ((code = case_model(c, q == DL_CRIT_FOR_DELTA0 ? x : NAN, &t->m, e)) != DL_OK)
		return code;
	t->Tm = q == DL_CRIT_FOR_TORQUE ? dl_sim_torque(&t->m, 1, x, 0, o->run.compensate)
	                                : dl_runopt_torque(&o->run, &t->m);
	t->c_in = 0;
	/* a trial voltage is not held to Vmax (header section 6): 0 to the check */
	if ((code = dl_drive_init(&t->d, def, c->par, &t->m, t->Tm, q == DL_CRIT_FOR_VOLTAGE ? 0 : V,
	                          o->run.ref_accel, o->run.ref_max, e)) != DL_OK)
		return code;
	if (def->id == DL_DRIVE_DC) {
		t->d.V = V;
		t->Tm = t->d.kt * V / t->d.Ra;
		t->c_in = t->d.kt * t->d.kb / t->d.Ra + t->d.bm;
	}
	return DL_OK;
}

static int case_rule(const dl_crit_opts *o, const dl_model *m, double Tm, dl_crit_rule *r, dl_err *e)
{
	*r = o->rule;
	if (o->omega_r > 0) {
		r->Omega_r = o->omega_r;
		return DL_OK;
	}
	return dl_crit_resonance(m, Tm, &r->Omega_r, NULL, e);
}

static void report(method_ctx *mc, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void report(method_ctx *mc, const char *fmt, ...)
{
	char line[512];
	int n;
	va_list ap;
	if (!mc->o->report)
		return;
	n = snprintf(line, sizeof line, "%s Dg x %g: ", mc->c->name, mc->c->dg_multiple);
	va_start(ap, fmt);
	vsnprintf(line + n, sizeof line - n, fmt, ap);
	va_end(ap);
	mc->o->report(line, mc->o->report_user);
}

/* The simulated classifier: one spin-up at the quantity's value x. */
static int classify_sim(double x, dl_crit_verdict *v, void *user, dl_err *e)
{
	method_ctx *mc = user;
	const dl_crit_quantity *q = mc->o->q;
	trial t;
	dl_sim_opts so = mc->o->run.sim;
	dl_crit_rule r;
	int code;

	if ((code = case_trial(mc->c, mc->o, x, &t, e)) != DL_OK)
		return code;
	so.Tm = t.Tm;
	so.drive = &t.d;
	so.progress = NULL;  /* one line per run instead */
	if ((code = case_rule(mc->o, &t.m, so.Tm, &r, e)) != DL_OK)
		return code;
	if ((code = dl_crit_run(&t.m, &so, &r, v, e)) != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, %s = %g %s", mc->c->name, mc->c->dg_multiple, q->symbol, x, q->unit);
	report(mc, "%s = %.6g %s: %s at t = %.4g s (%s)", q->symbol, x, q->unit, dl_crit_class_name(v->cls), v->t,
	       v->why);
	return DL_OK;
}

/* The peak of Tm_req(Omega) + slope Omega of the orbits with the drive's
 * damping c_in over the classifier's range around Omega_r, or (guess) the
 * guess's. */
static int peak_search(const dl_model *m, double Omega_r, int guess, double c_in, double slope, double *Tpk,
                       double *Wpk, dl_err *e)
{
	dl_orbit_opts oo;
	int code;
	dl_orbit_opts_default(&oo);
	oo.c_in = c_in;
	oo.peak_slope = slope;
	code = dl_orbit_peak_torque_opts(m, &oo, (guess ? DL_CRIT_GUESS_W_LO : DL_CRIT_ORBIT_W_LO) * Omega_r,
	                                 DL_CRIT_ORBIT_W_HI * Omega_r, guess ? DL_CRIT_GUESS_NGRID : DL_CRIT_ORBIT_NGRID,
	                                 Tpk, Wpk, e);
	if (code == DL_OK && !(isfinite(*Tpk) && isfinite(*Wpk)))
		code = dl_err_set(e, DL_ENUM, "peak of Tm_req is not finite (%g N m at %g rad/s)", *Tpk, *Wpk);
	return code;
}

/* The orbit criterion at the quantity's value d over the classifier's
 * range, or (guess) the guess's (kept, or one peak search).  pt->Tpk is the
 * peak of the constant part of the drive's torque (dc: k_t V / R_a). */
static int orbit_peak(method_ctx *mc, double d, int guess, orbit_pt *pt, dl_err *e)
{
	const dl_crit_quantity *q = mc->o->q;
	trial t;
	dl_crit_rule r;
	int code;
	for (int i = 0; i < mc->nmemo && i < ORBIT_MEMO; i++)
		if (mc->memo[i].d == d && mc->memo[i].guess == guess) {
			*pt = mc->memo[i];
			return DL_OK;
		}
	if ((code = case_trial(mc->c, mc->o, d, &t, e)) != DL_OK)
		return code;
	pt->d = d;
	pt->guess = guess;
	pt->Tm = t.Tm;
	if ((code = case_rule(mc->o, &t.m, pt->Tm, &r, e)) != DL_OK)
		return code;
	pt->Omega_r = r.Omega_r;
	code = peak_search(&t.m, r.Omega_r, guess, t.c_in, 0, &pt->Tpk, &pt->Wpk, e);
	if (code != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, %s = %g %s", mc->c->name, mc->c->dg_multiple, q->symbol, d, q->unit);
	mc->searches++;
	mc->memo[mc->nmemo++ % ORBIT_MEMO] = *pt;
	return DL_OK;
}

/* The orbit classifier (quasi-static): passage when Tm exceeds the peak. */
static int classify_orbit(double d, dl_crit_verdict *v, void *user, dl_err *e)
{
	method_ctx *mc = user;
	orbit_pt pt;
	int code;

	if ((code = orbit_peak(mc, d, 0, &pt, e)) != DL_OK)
		return code;
	memset(v, 0, sizeof *v);
	v->cls = pt.Tm > pt.Tpk ? DL_CRIT_PASSAGE : DL_CRIT_CAPTURE;
	v->t = 0;
	v->wbar = pt.Wpk;
	v->peak = pt.Tpk;
	v->Omega_r = pt.Omega_r;
	v->why = v->cls == DL_CRIT_PASSAGE ? "drive torque above the peak of Tm_req" : "drive torque below the peak of Tm_req";
	report(mc, "delta0 = %.6g deg: peak Tm_req %.6g N m at %.6g rad/s: %s", d, pt.Tpk, pt.Wpk,
	       dl_crit_class_name(v->cls));
	return DL_OK;
}

/* ln(peak Tm_req / Tm) at delta0 = d for GSL's root finder.  GSL is given
 * a finite value on failure; the flag ends the search. */
typedef struct {
	method_ctx *mc;
	int failed;
	dl_err err;
} root_ctx;

static double orbit_excess(double d, void *user)
{
	root_ctx *rc = user;
	int before = rc->mc->searches;
	orbit_pt pt;
	if (rc->failed)
		return 0;
	if (orbit_peak(rc->mc, d, 1, &pt, &rc->err) != DL_OK) {
		rc->failed = 1;
		return 0;
	}
	if (rc->mc->searches > before)
		report(rc->mc, "guess: delta0 = %.9g deg: peak Tm_req %.6g N m, Tm %.6g N m", d, pt.Tpk, pt.Tm);
	return pt.Tm > 0 ? log(pt.Tpk / pt.Tm) : 1;  /* no drive torque: every delta0 is captured */
}

/* The root *g [deg] of the orbit criterion in [lo, hi]: the nodes of the
 * bisection tree until one passes and one is captured, then Brent's
 * method (GSL) between them until delta0* is known to DL_CRIT_GUESS_XTOL of
 * a leaf: by the bracket's width, or by the residual over the slope of the
 * first bracket (the criterion is nearly linear).  Without a sign change,
 * *g is the middle of the leaf where the nodes end. */
static int orbit_root(method_ctx *mc, double *g, int *evals, dl_err *e)
{
	const dl_crit_opts *o = mc->o;
	root_ctx rc = {mc, 0, {0}};
	double L = o->lo, H = o->hi, xp = NAN, xc = NAN, fp = 0, fc = 0, L0, H0, xtol, slope;
	gsl_function F = {orbit_excess, &rc};
	gsl_root_fsolver *s;
	int status = GSL_CONTINUE, it = 0;

	dl_crit_bisect_leaf(o->lo, o->hi, o->tol, o->lo, &L0, &H0);
	xtol = DL_CRIT_GUESS_XTOL * (H0 - L0);
	while (H - L > o->tol && (isnan(xp) || isnan(xc))) {
		double mid = 0.5 * (L + H), f;
		if (mid <= L || mid >= H)
			break;
		f = orbit_excess(mid, &rc);
		if (rc.failed)
			goto fail;
		if (f < 0)
			xp = L = mid, fp = f;
		else
			xc = H = mid, fc = f;
	}
	*g = 0.5 * (L + H);
	if (isnan(xp) || isnan(xc))
		goto out;
	slope = fabs(fc - fp) / fabs(xc - xp);
	if (!(s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent)))
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	if (gsl_root_fsolver_set(s, &F, fmin(xp, xc), fmax(xp, xc)) != GSL_SUCCESS)
		status = GSL_FAILURE;
	while (status == GSL_CONTINUE && it++ < DL_CRIT_GUESS_MAXIT) {
		if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS || rc.failed)
			break;
		*g = gsl_root_fsolver_root(s);
		status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), xtol, 0);
		if (fabs(orbit_excess(*g, &rc)) < slope * xtol)  /* a value kept: no new search */
			status = GSL_SUCCESS;
	}
	gsl_root_fsolver_free(s);
	if (rc.failed)
		goto fail;
out:
	*evals = mc->searches;
	return DL_OK;
fail:
	if (e)
		*e = rc.err;
	return rc.err.code;
}

/* The orbit method's answer for voltage and torque (header section 6):
 * the constant part of the drive torque at the peak of Tm_req, as a
 * voltage or as T0.  *pt is the peak (over the guess's range with guess). */
static int orbit_answer(method_ctx *mc, int guess, orbit_pt *pt, double *x, dl_err *e)
{
	trial t;
	int code;
	/* the value 0 only builds the model and the drive: the orbits do not
	 * depend on it */
	if ((code = orbit_peak(mc, 0, guess, pt, e)) != DL_OK || (code = case_trial(mc->c, mc->o, 0, &t, e)) != DL_OK)
		return code;
	if (mc->o->q->id == DL_CRIT_FOR_VOLTAGE)
		*x = t.d.Ra / t.d.kt * pt->Tpk;
	else
		*x = pt->Tpk - t.Tm;  /* Tm = T0 - T_Lc: T0 = peak + T_Lc (t.Tm = -T_Lc at T0 = 0) */
	return DL_OK;
}

/* The bisections: simulated runs or the orbit criterion, from the full
 * bracket or from the orbit criterion's root (header section 4). */
static int run_bisection(const dl_crit_method *me, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
                         dl_err *e)
{
	const dl_crit_quantity *q = o->q;
	method_ctx mc = {.c = c, .o = o};
	dl_crit_bisect_result br;
	double a = o->lo, b = o->hi, g = NAN;
	int code, sim = me->classify == classify_sim, lo_pass = q->lo_cls == DL_CRIT_PASSAGE;

	if ((code = dl_params_set(c->par, "delta0_rate_deg", 0, "critical-angle", e)) != DL_OK)
		return code;
	r->line = NAN;
	if (o->guess || !isnan(o->guess_deg)) {
		double L, H, x;
		orbit_pt pt;
		g = o->guess_deg;
		if (o->guess && q->id == DL_CRIT_FOR_DELTA0 && (code = orbit_root(&mc, &g, &r->guess_evals, e)) != DL_OK)
			return code;
		if (o->guess && q->id != DL_CRIT_FOR_DELTA0) {
			if ((code = orbit_answer(&mc, 1, &pt, &g, e)) != DL_OK)
				return code;
			r->guess_evals = mc.searches;
			g = fmin(fmax(g, o->lo), o->hi);
		}
		dl_crit_bisect_leaf(o->lo, o->hi, o->tol, g, &a, &b);
		/* bisect: one end moved to the last leaf wanted on the passage side
		 * (delta0: down, voltage and torque: up), through its middle x (a
		 * node computed as a - k w could be off by rounding) */
		if (sim && lo_pass) {
			x = a - (DL_CRIT_GUESS_LEAVES_BELOW - 0.5) * (b - a);
			dl_crit_bisect_leaf(o->lo, o->hi, o->tol, fmax(x, o->lo), &a, &H);
		} else if (sim) {
			x = b + (DL_CRIT_GUESS_LEAVES_BELOW - 0.5) * (b - a);
			dl_crit_bisect_leaf(o->lo, o->hi, o->tol, fmin(x, o->hi), &L, &b);
		}
	}
	if ((code = dl_crit_bisect_q(q, me->classify, &mc, o->lo, o->hi, o->tol, a, b, &br, e)) != DL_OK) {
		if (code == DL_ENUM && sim)
			dl_err_prefix(e, "%s, Dg x %g, horizon %g s", c->name, c->dg_multiple, o->run.sim.t_end);
		return code;
	}
	r->crit = br.crit;
	r->lo = br.lo;
	r->hi = br.hi;
	r->t_horizon = sim ? o->run.sim.t_end : 0;
	r->runs = sim ? br.runs : mc.searches;  /* orbit: the searches, the start's included */
	r->Omega_r = lo_pass ? br.vhi.Omega_r : br.vlo.Omega_r;  /* at the captured end */
	if (sim && lo_pass)
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: bisect: lo %.9g deg passes at t = %.6g s; hi %.9g deg: capture (%s, t = %.6g s, "
		         "mean speed %.6g rad/s)",
		         c->name, c->dg_multiple, br.lo, br.vlo.t, br.hi, br.vhi.why, br.vhi.t, br.vhi.wbar);
	else if (sim)
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: bisect: lo %.9g %s: capture (%s, t = %.6g s, mean speed %.6g rad/s); hi %.9g %s passes "
		         "at t = %.6g s",
		         c->name, c->dg_multiple, br.lo, q->unit, br.vlo.why, br.vlo.t, br.vlo.wbar, br.hi, q->unit, br.vhi.t);
	else
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: orbit: lo %.9g deg: peak Tm_req %.9g N m at %.9g rad/s; hi %.9g deg: peak %.9g N m "
		         "at %.9g rad/s",
		         c->name, c->dg_multiple, br.lo, br.vlo.peak, br.vlo.wbar, br.hi, br.vhi.peak, br.vhi.wbar);
	if (o->guess || !isnan(o->guess_deg)) {
		size_t n = strlen(r->note);
		snprintf(r->note + n, sizeof r->note - n, "; started at [%.9g, %.9g] %s around %s %.9g %s", a, b, q->unit,
		         !o->guess ? (lo_pass ? "--guess-deg" : "--guess")
		                   : lo_pass ? "the orbit criterion's root" : "the orbit method's answer",
		         g, q->unit);
		if (o->guess) {
			n = strlen(r->note);
			snprintf(r->note + n, sizeof r->note - n, " (%d peak searches)", r->guess_evals);
		}
	}
	return DL_OK;
}

/* The orbit method for voltage and torque: the peak itself (header section
 * 6); for voltage also the quasi-static estimate V_line. */
static int run_orbit_answer(dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r, dl_err *e)
{
	method_ctx mc = {.c = c, .o = o};
	orbit_pt pt;
	trial t;
	double Tl, Wl;
	int code;

	if ((code = dl_params_set(c->par, "delta0_rate_deg", 0, "critical-angle", e)) != DL_OK ||
	    (code = orbit_answer(&mc, 0, &pt, &r->crit, e)) != DL_OK)
		return code;
	r->lo = r->hi = r->crit;
	r->t_horizon = 0;
	r->Omega_r = pt.Omega_r;
	r->line = NAN;
	if (o->q->id == DL_CRIT_FOR_TORQUE) {
		r->runs = mc.searches;
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: orbit: peak Tm_req %.9g N m at %.9g rad/s; T_crit = peak + T_Lc = %.9g N m "
		         "(compensation %s)",
		         c->name, c->dg_multiple, pt.Tpk, pt.Wpk, r->crit, o->run.compensate ? "on" : "off: T_Lc not added");
		return DL_OK;
	}
	if ((code = case_trial(c, o, 0, &t, e)) != DL_OK ||
	    (code = peak_search(&t.m, pt.Omega_r, 0, 0, t.c_in, &Tl, &Wl, e)) != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, the torque drive under the motor line", c->name, c->dg_multiple);
	r->runs = mc.searches + 1;
	r->line = t.d.Ra / t.d.kt * Tl;
	snprintf(r->note, sizeof r->note,
	         "%s Dg x %g: orbit: under the motor (c_in %.9g N m s/rad) peak Tm_req %.9g N m at %.9g rad/s: V_crit "
	         "= R_a/k_t x peak = %.9g V; the torque drive's Tm_req + c_in Omega peaks at %.9g N m at %.9g rad/s: "
	         "V_line %.9g V, V_line - V_crit = %.6g V",
	         c->name, c->dg_multiple, t.c_in, pt.Tpk, pt.Wpk, r->crit, Tl, Wl, r->line, r->line - r->crit);
	return DL_OK;
}

static int run_orbit(const dl_crit_method *me, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
                     dl_err *e)
{
	if (o->q->id == DL_CRIT_FOR_DELTA0)
		return run_bisection(me, c, o, r, e);
	return run_orbit_answer(c, o, r, e);
}

/* Slope method: one run with delta0 drifting down, classified on the fly
 * (the classifier keeps every sample), stopped --after seconds and
 * DL_CRIT_SLOPE_TAIL_BLOCKS blocks past the passage. */
static int run_slope(const dl_crit_method *me, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
                     dl_err *e)
{
	trial t;
	dl_sim_opts so = o->run.sim;
	dl_crit_rule rule;
	dl_crit_classifier *cl = NULL;
	dl_crit_verdict v;
	dl_crit_slope sl;
	const double d_start = c->delta0_deg, rate = slope_drift(o, c), h = o->block;
	const double *ts, *ths;
	double t_pass;
	long ns;
	int code;

	(void)me;
	if ((code = dl_params_set(c->par, "delta0_rate_deg", rate, "--drift", e)) != DL_OK ||
	    (code = case_trial(c, o, d_start, &t, e)) != DL_OK)
		return code;
	so.t_end = slope_t_end(o, c);
	so.Tm = t.Tm;
	so.drive = &t.d;
	/* the stop rule's resonance speed: at the start of the drift */
	if ((code = case_rule(o, &t.m, so.Tm, &rule, e)) != DL_OK)
		return code;
	code = classified_run(&t.m, &so, &rule, o->after + DL_CRIT_SLOPE_TAIL_BLOCKS * h, &cl, &v, e);
	if (code != DL_OK) {
		dl_err_prefix(e, "%s, Dg x %g, slope run", c->name, c->dg_multiple);
		goto out;
	}
	if (v.cls != DL_CRIT_PASSAGE) {
		code = dl_err_set(e, DL_ENUM,
		                  "%s, Dg x %g: slope: no passage by t = %g s (delta0 down to %.6g deg; largest mean speed "
		                  "%.6g rad/s, Omega_r %.6g rad/s): lower --lo-deg or lengthen --t-end",
		                  c->name, c->dg_multiple, so.t_end, d_start + rate * so.t_end, v.peak, v.Omega_r);
		goto out;
	}
	t_pass = v.t;
	dl_crit_classifier_samples(cl, &ts, &ths, &ns);
	/* The escape is gradual: the jerk s_a peaks after the mean speed has
	 * crossed (1 + margin) Omega_r (docs/critical-angle.md), so the knee is
	 * searched past the start from rest to --after seconds past the passage. */
	code = dl_crit_slope_find(ts, ths, ns, DL_CRIT_ANGLE, h, ts[0] + DL_CRIT_SLOPE_SKIP_BLOCKS * h, t_pass + o->after,
	                          &sl, e);
	if (code != DL_OK) {
		dl_err_prefix(e, "%s, Dg x %g", c->name, c->dg_multiple);
		goto out;
	}
	if (sl.t_peak > t_pass + o->after - h) {
		code = dl_err_set(e, DL_ENUM, "%s, Dg x %g: slope: s_a still rising %g s after the passage (t = %.6g s): "
		                  "lengthen --after",
		                  c->name, c->dg_multiple, o->after, sl.t_peak);
		dl_crit_slope_free(&sl);
		goto out;
	}
	r->line = NAN;
	r->crit = d_start + rate * sl.t_knee;
	r->hi = d_start + rate * (sl.t_knee - 0.5 * h);
	r->lo = d_start + rate * (sl.t_knee + 0.5 * h);
	r->t_horizon = so.t_end;
	r->runs = 1;
	snprintf(r->note, sizeof r->note,
	         "%s Dg x %g: slope: knee t_k = %.6g s (s_a peak %.6g rad/s^3 at t_s = %.6g s), passage detected at t = "
	         "%.6g s, drift %g deg/s from %g deg",
	         c->name, c->dg_multiple, sl.t_knee, sl.s_max, sl.t_peak, t_pass, rate, d_start);
	dl_crit_slope_free(&sl);
	/* Omega_r recomputed at the critical angle found (that of the drift's
	 * start if it cannot be) */
	{
		dl_model mc;
		dl_crit_rule rc;
		dl_err e2 = {0};
		r->Omega_r = rule.Omega_r;
		if (dl_params_set(c->par, "delta0_rate_deg", 0, "critical-angle", &e2) == DL_OK &&
		    case_model(c, r->crit, &mc, &e2) == DL_OK && case_rule(o, &mc, so.Tm, &rc, &e2) == DL_OK)
			r->Omega_r = rc.Omega_r;
	}
out:
	dl_crit_classifier_free(cl);
	return code;
}

/* ---- header lines -------------------------------------------------------- */

/* The header keys of the bracket: lo_deg (delta0), lo_V, lo_Nm. */
static const char *bracket_key(const dl_crit_quantity *q, const char *end)
{
	static const char *keys[DL_CRIT_NFOR][3] = {
		{"lo_deg", "hi_deg", "tol_deg"}, {"lo_V", "hi_V", "tol_V"}, {"lo_Nm", "hi_Nm", "tol_Nm"}};
	return keys[q->id][end[0] == 'l' ? 0 : end[0] == 'h' ? 1 : 2];
}

static void header_bracket(dl_writer *w, const dl_crit_opts *o, double t_horizon)
{
	const dl_crit_quantity *q = o->q;
	const int lo_pass = q->lo_cls == DL_CRIT_PASSAGE;
	dl_writer_meta_double(w, "t_horizon", t_horizon);
	if (q->id != DL_CRIT_FOR_DELTA0)
		dl_writer_meta(w, "for", "%s (%s [%s]; capture at lo, passage at hi)", q->name, q->symbol, q->unit);
	dl_writer_meta_double(w, bracket_key(q, "lo"), o->lo);
	dl_writer_meta_double(w, bracket_key(q, "hi"), o->hi);
	dl_writer_meta_double(w, bracket_key(q, "tol"), o->tol);
	if (o->guess)
		dl_writer_meta(w, "start", "leaves around the orbit %s, widened until they straddle (lib/critical.h "
		               "section 4)", lo_pass ? "criterion's root" : "method's answer");
	else if (!isnan(o->guess_deg))
		dl_writer_meta(w, "start", "leaves around --guess%s %.17g, widened until they straddle (lib/critical.h "
		               "section 4)", lo_pass ? "-deg" : "", o->guess_deg);
}

static void header_bisect(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c)
{
	(void)c;
	header_bracket(w, o, o->run.sim.t_end);
	dl_writer_comment(w, "rule: passage when the mean output speed over %g s exceeds (1 + %g) Omega_r before "
	                  "t_horizon = %g s; capture otherwise%s",
	                  o->rule.window, o->rule.margin, o->run.sim.t_end,
	                  o->rule.steady > 0 ? ", or earlier when steady below Omega_r" : "");
	if (o->q->id == DL_CRIT_FOR_DELTA0)
		dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg: lo_deg passes, hi_deg is captured within t_horizon");
	else
		dl_writer_comment(w, "bracket = hi - lo [%s]: lo is captured, hi passes within t_horizon", o->q->unit);
}

static void header_orbit(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c)
{
	(void)c;
	if (o->q->id == DL_CRIT_FOR_VOLTAGE) {
		dl_writer_meta_double(w, "t_horizon", 0);
		dl_writer_comment(w, "rule: V_crit = R_a/k_t x the peak of Tm_req(Omega) of the orbits under the motor "
		                  "(input torque k_t V/R_a - c_in dphi) over [%g, %g] Omega_r; lo = hi = V_crit (a peak, "
		                  "no bisection)", DL_CRIT_ORBIT_W_LO, DL_CRIT_ORBIT_W_HI);
		dl_writer_comment(w, "V_line = R_a/k_t x the peak of the torque drive's Tm_req(Omega) + c_in Omega (the "
		                  "quasi-static estimate); dV = V_line - V_crit");
		return;
	}
	if (o->q->id == DL_CRIT_FOR_TORQUE) {
		dl_writer_meta_double(w, "t_horizon", 0);
		dl_writer_comment(w, "rule: T_crit = the peak of Tm_req(Omega) over [%g, %g] Omega_r%s; lo = hi = T_crit "
		                  "(a peak, no bisection)", DL_CRIT_ORBIT_W_LO, DL_CRIT_ORBIT_W_HI,
		                  o->run.compensate ? " + T_Lc (Tm = T0 - T_Lc)" : "");
		return;
	}
	header_bracket(w, o, 0);
	dl_writer_comment(w, "rule: passage when Tm exceeds the peak of Tm_req(Omega) over [%g, %g] Omega_r "
	                  "(periodic orbits, quasi-static: no horizon)",
	                  DL_CRIT_ORBIT_W_LO, DL_CRIT_ORBIT_W_HI);
	dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg: lo_deg passes, hi_deg is captured");
}

static void header_slope(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c)
{
	if (o->run.have_tend)
		dl_writer_meta_double(w, "t_horizon", o->run.sim.t_end);
	else
		dl_writer_meta(w, "t_horizon", "%s", "time for delta0 to drift down to lo_deg (per row)");
	dl_writer_meta_double(w, "lo_deg", o->lo);
	dl_writer_meta_double(w, "block", o->block);
	dl_writer_meta_double(w, "drift_deg_per_s", slope_drift(o, c));
	dl_writer_comment(w, "rule: the knee where s_a (seed eqs. 3.7-3.10 on %g s block means) peaks, up to %g s "
	                  "after the passage (mean speed over (1 + %g) Omega_r)",
	                  o->block, o->after, o->rule.margin);
	dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg = |drift| x block: delta0 over the block of the knee");
}

const dl_crit_method dl_crit_methods[] = {
	{"slope", NULL, run_slope, header_slope},
	{"bisect", classify_sim, run_bisection, header_bisect},
	{"orbit", classify_orbit, run_orbit, header_orbit},
};
const int dl_crit_nmethods = sizeof dl_crit_methods / sizeof dl_crit_methods[0];

const dl_crit_method *dl_crit_method_find(const char *name)
{
	for (int i = 0; i < dl_crit_nmethods; i++)
		if (!strcmp(dl_crit_methods[i].name, name))
			return &dl_crit_methods[i];
	return NULL;
}

const char *dl_crit_method_names(void) { return "slope, bisect or orbit"; }

void dl_crit_header(dl_writer *w, const dl_crit_method *m, const dl_crit_opts *o, const dl_crit_case *c)
{
	dl_writer_meta(w, "method", "%s", m->name);
	if (o->omega_r > 0)
		dl_writer_meta_double(w, "omega_r", o->omega_r);
	else
		dl_writer_meta(w, "omega_r", "%s", "omega_t/2 of the time-averaged linearised model at the run's delta0");
	dl_writer_meta_double(w, "margin", o->rule.margin);
	dl_writer_meta_double(w, "window", o->rule.window);
	dl_writer_meta_double(w, "steady_window", o->rule.steady);
	if (o->rule.steady > 0)
		dl_writer_meta_double(w, "steady_accel", o->rule.steady_accel);
	if (o->q->id == DL_CRIT_FOR_VOLTAGE)
		dl_writer_comment(w, "trial voltages are not held to Vmax: V_crit above Vmax means that the motor at its "
		                  "limit is captured");
	m->header(w, o, c);
}

/* ---- checks and the one call --------------------------------------------- */

int dl_crit_opts_check(const dl_crit_method *m, const dl_crit_opts *o, dl_err *e)
{
	double nb = o->block * o->run.sim.rate;
	const char *gsuf = o->q->id == DL_CRIT_FOR_DELTA0 ? "-deg" : "";
	if (m->run != run_slope && !(o->run.sim.t_end * o->run.sim.rate <= DL_CRIT_MAX_SAMPLES))
		return dl_err_set(e, DL_EUSAGE, "--t-end times --rate is over %g samples", DL_CRIT_MAX_SAMPLES);
	if (o->q->id != DL_CRIT_FOR_DELTA0 && m->run == run_slope)
		return dl_err_set(e, DL_EUSAGE, "--for %s: the slope method finds delta0 only (its run drifts delta0); use "
		                  "--method bisect or orbit", o->q->name);
	if (o->q->id == DL_CRIT_FOR_DELTA0 && !(o->lo < o->hi && o->lo >= 0 && o->hi < 90))
		return dl_err_set(e, DL_EUSAGE, "--lo-deg %g, --hi-deg %g: want 0 <= lo < hi < 90", o->lo, o->hi);
	if (o->q->id != DL_CRIT_FOR_DELTA0 && !(o->lo < o->hi && o->lo >= 0 && isfinite(o->hi)))
		return dl_err_set(e, DL_EUSAGE, "--lo %g, --hi %g [%s]: want 0 <= lo < hi", o->lo, o->hi, o->q->unit);
	if (o->rule.steady > 0 && !(o->rule.steady_accel > 0))
		return dl_err_set(e, DL_EUSAGE, "--steady-window needs --steady-accel");
	if (m->run == run_slope && fabs(nb - floor(nb + 0.5)) > 1e-9)  /* 1e-9: decimal products, as 0.1 x 10 */
		return dl_err_set(e, DL_EUSAGE, "--block times --rate must be a whole number of samples");
	if (m->run == run_slope && (o->guess || !isnan(o->guess_deg)))
		return dl_err_set(e, DL_EUSAGE, "--%s: for --method bisect or orbit, not slope",
		                  o->guess ? "bracket-from-orbit" : "guess-deg");
	if (o->guess && !isnan(o->guess_deg))
		return dl_err_set(e, DL_EUSAGE, "--bracket-from-orbit and --guess%s exclude each other", gsuf);
	if (!isnan(o->guess_deg) && !(o->guess_deg >= o->lo && o->guess_deg <= o->hi))
		return dl_err_set(e, DL_EUSAGE, "--guess%s %g: outside the bracket [%g, %g]", gsuf, o->guess_deg, o->lo,
		                  o->hi);
	if (o->q->id != DL_CRIT_FOR_DELTA0 && m->run == run_orbit && (o->guess || !isnan(o->guess_deg)))
		return dl_err_set(e, DL_EUSAGE, "--%s: --method orbit finds V_crit or T_crit without a bisection",
		                  o->guess ? "bracket-from-orbit" : "guess");
	if (m->classify == classify_sim && !(o->run.sim.t_end >= o->rule.window))
		return dl_err_set(e, DL_EUSAGE,
		                  "--window %g s is longer than the horizon --t-end %g s: no running mean, no verdict",
		                  o->rule.window, o->run.sim.t_end);
	return DL_OK;
}

int dl_crit_opts_end(const dl_crit_method *m, dl_crit_opts *o, dl_err *e)
{
	const dl_crit_quantity *q = o->q;
	dl_runopt *r = &o->run;
	const int id = r->drive_def->id;
	if (q->id == DL_CRIT_FOR_VOLTAGE && r->have_voltage)
		return dl_err_set(e, DL_EUSAGE, "--voltage: --for voltage finds the voltage; drop --voltage");
	if (q->id == DL_CRIT_FOR_VOLTAGE && id != DL_DRIVE_DC && id != DL_DRIVE_TORQUE)
		return dl_err_set(e, DL_EUSAGE, "--drive %s: --for voltage drives the DC motor at a constant voltage "
		                  "(--drive dc, the default here)", r->drive_def->name);
	if (q->id == DL_CRIT_FOR_TORQUE && (r->have_torque || r->have_accel))
		return dl_err_set(e, DL_EUSAGE, "--%s: --for torque finds the drive torque; drop it",
		                  r->have_torque ? "torque" : "accel");
	if (q->id == DL_CRIT_FOR_TORQUE && id != DL_DRIVE_TORQUE)
		return dl_err_set(e, DL_EUSAGE, "--drive %s: --for torque is the constant-torque drive", r->drive_def->name);
	if (q->id == DL_CRIT_FOR_DELTA0 && id != DL_DRIVE_DC && id != DL_DRIVE_TORQUE)
		return dl_err_set(e, DL_EUSAGE, "--drive %s: critical-angle takes a constant torque or voltage (torque, dc)",
		                  r->drive_def->name);
	if (q->id == DL_CRIT_FOR_VOLTAGE) {  /* the dc drive, its voltage sought */
		r->drive_def = &dl_drive_defs[DL_DRIVE_DC];
		r->have_voltage = 1;
		r->voltage = NAN;
	}
	if (dl_runopt_option(r, DL_OPT_END, NULL, e) < 0)
		return e ? e->code : DL_EUSAGE;
	return dl_crit_opts_check(m, o, e);
}

int dl_crit_prepare(const dl_crit_method *m, dl_crit_opts *o, const dl_crit_case *c, dl_err *e)
{
	double t_end;
	int code;
	if (o->q->id == DL_CRIT_FOR_TORQUE)
		o->run.torque = NAN;  /* the header: the quantity sought */
	if (o->run.drive_def->id == DL_DRIVE_DC) {  /* the drive of the header (a copy of the model gets J_m) */
		dl_model mc;
		if ((code = dl_model_init(&mc, c->def, c->par, e)) != DL_OK ||
		    (code = dl_drive_init(&o->run.drive, o->run.drive_def, c->par, &mc, 0,
		                          isnan(o->run.voltage) ? 0 : o->run.voltage, o->run.ref_accel, o->run.ref_max, e)) !=
		        DL_OK)
			return code;
		o->run.drive.V = o->run.voltage;
		o->run.sim.drive = &o->run.drive;
	}
	if (m->run != run_slope)
		return DL_OK;
	if (!(slope_drift(o, c) < 0))
		return dl_err_set(e, DL_EUSAGE, "slope: delta0_rate_deg = %g: the drift must be negative",
		                  slope_drift(o, c));
	if (!(c->delta0_deg > o->lo))
		return dl_err_set(e, DL_EUSAGE, "slope: delta0_deg = %g must start above --lo-deg %g", c->delta0_deg,
		                  o->lo);
	t_end = slope_t_end(o, c);
	if (!(t_end >= o->rule.window))
		return dl_err_set(e, DL_EUSAGE,
		                  "slope: --window %g s is longer than the run's horizon %g s: no running mean, no verdict",
		                  o->rule.window, t_end);
	if (!(t_end * o->run.sim.rate <= DL_CRIT_MAX_SAMPLES))
		return dl_err_set(e, DL_EUSAGE, "slope: the run's horizon %g s at --rate %g is over %g samples", t_end,
		                  o->run.sim.rate, DL_CRIT_MAX_SAMPLES);
	o->run.sim.t_end = t_end;
	return DL_OK;
}

int dl_crit_find(const dl_crit_method *m, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r, dl_err *e)
{
	memset(r, 0, sizeof *r);
	return m->run(m, c, o, r, e);
}

void dl_crit_case_name(char *buf, size_t n, const char *name, const char *pfile)
{
	const char *p = name, *b;
	size_t len;
	if (!p && pfile) {
		b = strrchr(pfile, '/');
		p = b ? b + 1 : pfile;
	}
	if (!p)
		p = "default";
	len = strlen(p);
	if (!name && len > 4 && !strcmp(p + len - 4, ".par"))
		len -= 4;
	snprintf(buf, n, "%.*s", (int)len, p);
	if (!*buf || strpbrk(buf, " \t"))
		snprintf(buf, n, "case");
}

static void put_num(FILE *f, double x, int digits)
{
	char b[40];
	dl_format_double(b, x, digits);
	fprintf(f, " %s", b);
}

void dl_crit_write_row(dl_writer *w, int digits, const dl_crit_opts *o, const dl_crit_method *m,
                       const dl_crit_case *c, const dl_crit_result *r)
{
	FILE *f = dl_writer_file(w);
	dl_writer_comment(w, "%s", r->note);
	fprintf(f, "%s", c->name);
	put_num(f, c->dg_multiple, digits);
	put_num(f, r->crit, digits);
	fprintf(f, " %s", m->name);
	put_num(f, r->hi - r->lo, digits);
	put_num(f, r->lo, digits);
	put_num(f, r->hi, digits);
	put_num(f, r->t_horizon, digits);
	put_num(f, r->Omega_r, digits);
	fprintf(f, " %d", r->runs);
	if (o->q->id == DL_CRIT_FOR_VOLTAGE) {
		put_num(f, r->line, digits);
		put_num(f, r->line - r->crit, digits);
	}
	fprintf(f, "\n");
	fflush(f);
}
