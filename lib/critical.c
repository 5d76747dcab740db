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

/* ---- bisection ---------------------------------------------------------- */

static void verdict_text(char *buf, size_t n, double d, const dl_crit_verdict *v)
{
	snprintf(buf, n, "delta0 = %.6g deg: %s (%s, t = %.6g s, mean speed %.6g rad/s, Omega_r %.6g rad/s)", d,
	         dl_crit_class_name(v->cls), v->why, v->t, v->wbar, v->Omega_r);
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
 * monotonicity every delta0 at or below a passage passes and every one at
 * or above a capture is captured.  Runs past KNOWN_MAX are not remembered
 * (a bisection of doubles makes at most about 64 + 2 x 64). */
#define KNOWN_MAX 256

typedef struct {
	dl_crit_classify_fn classify;
	void *user;
	double x[KNOWN_MAX];
	dl_crit_verdict v[KNOWN_MAX];
	int n, runs;
	double pass_max, capt_min;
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
	if (implied && (d <= k->pass_max || d >= k->capt_min)) {
		memset(v, 0, sizeof *v);
		v->cls = d <= k->pass_max ? DL_CRIT_PASSAGE : DL_CRIT_CAPTURE;
		return DL_OK;
	}
	if ((code = k->classify(d, v, k->user, e)) != DL_OK)
		return code;
	k->runs++;
	if (k->n < KNOWN_MAX)
		k->x[k->n] = d, k->v[k->n++] = *v;
	if (v->cls == DL_CRIT_PASSAGE && d > k->pass_max)
		k->pass_max = d;
	if (v->cls != DL_CRIT_PASSAGE && d < k->capt_min)
		k->capt_min = d;
	return DL_OK;
}

static int not_straddling(dl_err *e, double a, const dl_crit_verdict *va, double b, const dl_crit_verdict *vb)
{
	char ta[320], tb[320];
	verdict_text(ta, sizeof ta, a, va);
	verdict_text(tb, sizeof tb, b, vb);
	return dl_err_set(e, DL_ENUM,
	                  "bisection bracket does not straddle the threshold (want passage at lo, capture at hi): %s; %s",
	                  ta, tb);
}

int dl_crit_bisect_from(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol, double a,
                        double b, dl_crit_bisect_result *r, dl_err *e)
{
	known k = {classify, user, {0}, {{0}}, 0, 0, -INFINITY, INFINITY};
	dl_crit_verdict va, vb;
	double L, H, w;
	int code;

	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi))
		return dl_err_set(e, DL_EUSAGE, "bisection bracket [%g, %g] deg: need lo < hi", lo, hi);
	if (!(tol > 0))
		return dl_err_set(e, DL_EUSAGE, "bisection tolerance %g deg: must be positive", tol);
	if (!(lo <= a && a < b && b <= hi))
		return dl_err_set(e, DL_EUSAGE, "bisection start [%g, %g] deg: need %g <= a < b <= %g", a, b, lo, hi);
	memset(r, 0, sizeof *r);
	/* a down, b up onto leaf ends; w the width of a leaf */
	dl_crit_bisect_leaf(lo, hi, tol, b, &L, &H);
	b = L == b ? b : H;
	dl_crit_bisect_leaf(lo, hi, tol, a, &L, &H);
	a = L;
	w = H - L;
	if ((code = verdict_at(&k, a, 0, &va, e)) != DL_OK || (code = verdict_at(&k, b, 0, &vb, e)) != DL_OK)
		return code;
	/* widen, doubling, until a passes and b is captured */
	while (!(va.cls == DL_CRIT_PASSAGE && vb.cls == DL_CRIT_CAPTURE)) {
		double d = b - a, x;
		if ((va.cls != DL_CRIT_PASSAGE && vb.cls == DL_CRIT_PASSAGE) || (va.cls != DL_CRIT_PASSAGE && a <= lo) ||
		    (vb.cls == DL_CRIT_PASSAGE && b >= hi))
			return not_straddling(e, a, &va, b, &vb);
		if (va.cls != DL_CRIT_PASSAGE) {  /* both captured: the threshold lies below a */
			b = a, vb = va;
			x = a - 2 * d + 0.5 * w;
			if (x <= lo)
				a = lo;
			else
				dl_crit_bisect_leaf(lo, hi, tol, x, &a, &H);
			code = verdict_at(&k, a, 0, &va, e);
		} else {  /* both pass: above b */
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
		if (vm.cls == DL_CRIT_PASSAGE)
			L = mid;
		else
			H = mid;
	}
	/* the final ends' own verdicts (run unless known: header section 4) */
	if ((code = verdict_at(&k, L, 0, &r->vlo, e)) != DL_OK || (code = verdict_at(&k, H, 0, &r->vhi, e)) != DL_OK)
		return code;
	if (r->vlo.cls != DL_CRIT_PASSAGE || r->vhi.cls != DL_CRIT_CAPTURE)
		return dl_err_set(e, DL_ENUM, "capture is not monotone in delta0 near %.9g deg: the final bracket's ends "
		                  "are %s and %s", 0.5 * (L + H), dl_crit_class_name(r->vlo.cls),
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
	o->lo = DL_CRIT_LO_DEG;
	o->hi = DL_CRIT_HI_DEG;
	o->tol = DL_CRIT_TOL_DEG;
	o->guess_deg = NAN;
	o->block = DL_CRIT_BLOCK;
	o->after = DL_CRIT_AFTER;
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

/* The simulated classifier: one spin-up at delta0 = d. */
static int classify_sim(double d, dl_crit_verdict *v, void *user, dl_err *e)
{
	method_ctx *mc = user;
	dl_model m;
	dl_sim_opts so = mc->o->run.sim;
	dl_crit_rule r;
	int code;

	if ((code = case_model(mc->c, d, &m, e)) != DL_OK)
		return code;
	so.Tm = dl_runopt_torque(&mc->o->run, &m);
	so.progress = NULL;  /* one line per run instead */
	if ((code = case_rule(mc->o, &m, so.Tm, &r, e)) != DL_OK)
		return code;
	if ((code = dl_crit_run(&m, &so, &r, v, e)) != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, delta0 = %g deg", mc->c->name, mc->c->dg_multiple, d);
	report(mc, "delta0 = %.6g deg: %s at t = %.4g s (%s)", d, dl_crit_class_name(v->cls), v->t, v->why);
	return DL_OK;
}

/* The orbit criterion at delta0 = d over the classifier's range, or
 * (guess) the guess's (kept, or one peak search). */
static int orbit_peak(method_ctx *mc, double d, int guess, orbit_pt *pt, dl_err *e)
{
	dl_model m;
	dl_crit_rule r;
	int code;
	for (int i = 0; i < mc->nmemo && i < ORBIT_MEMO; i++)
		if (mc->memo[i].d == d && mc->memo[i].guess == guess) {
			*pt = mc->memo[i];
			return DL_OK;
		}
	if ((code = case_model(mc->c, d, &m, e)) != DL_OK)
		return code;
	pt->d = d;
	pt->guess = guess;
	pt->Tm = dl_runopt_torque(&mc->o->run, &m);
	if ((code = case_rule(mc->o, &m, pt->Tm, &r, e)) != DL_OK)
		return code;
	pt->Omega_r = r.Omega_r;
	code = dl_orbit_peak_torque(&m, (guess ? DL_CRIT_GUESS_W_LO : DL_CRIT_ORBIT_W_LO) * r.Omega_r,
	                            DL_CRIT_ORBIT_W_HI * r.Omega_r, guess ? DL_CRIT_GUESS_NGRID : DL_CRIT_ORBIT_NGRID,
	                            &pt->Tpk, &pt->Wpk, e);
	if (code == DL_OK && !(isfinite(pt->Tpk) && isfinite(pt->Wpk)))
		code = dl_err_set(e, DL_ENUM, "peak of Tm_req is not finite (%g N m at %g rad/s)", pt->Tpk, pt->Wpk);
	if (code != DL_OK)
		return dl_err_prefix(e, "%s, Dg x %g, delta0 = %g deg", mc->c->name, mc->c->dg_multiple, d);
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

/* The bisections: simulated runs or the orbit criterion, from the full
 * bracket or from the orbit criterion's root (header section 4). */
static int run_bisection(const dl_crit_method *me, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
                         dl_err *e)
{
	method_ctx mc = {.c = c, .o = o};
	dl_crit_bisect_result br;
	double a = o->lo, b = o->hi, g = NAN;
	int code, sim = me->classify == classify_sim;

	if ((code = dl_params_set(c->par, "delta0_rate_deg", 0, "critical-angle", e)) != DL_OK)
		return code;
	if (o->guess || !isnan(o->guess_deg)) {
		double H, x;
		g = o->guess_deg;
		if (o->guess && (code = orbit_root(&mc, &g, &r->guess_evals, e)) != DL_OK)
			return code;
		dl_crit_bisect_leaf(o->lo, o->hi, o->tol, g, &a, &b);
		/* bisect: a down to the lowest leaf wanted, through its middle x
		 * (a node computed as a - k w could be off by rounding) */
		x = a - (DL_CRIT_GUESS_LEAVES_BELOW - 0.5) * (b - a);
		if (sim)
			dl_crit_bisect_leaf(o->lo, o->hi, o->tol, fmax(x, o->lo), &a, &H);
	}
	if ((code = dl_crit_bisect_from(me->classify, &mc, o->lo, o->hi, o->tol, a, b, &br, e)) != DL_OK) {
		if (code == DL_ENUM && sim)
			dl_err_prefix(e, "%s, Dg x %g, horizon %g s", c->name, c->dg_multiple, o->run.sim.t_end);
		return code;
	}
	r->crit = br.crit;
	r->lo = br.lo;
	r->hi = br.hi;
	r->t_horizon = sim ? o->run.sim.t_end : 0;
	r->runs = sim ? br.runs : mc.searches;  /* orbit: the searches, the start's included */
	r->Omega_r = br.vhi.Omega_r;
	if (sim)
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: bisect: lo %.9g deg passes at t = %.6g s; hi %.9g deg: capture (%s, t = %.6g s, "
		         "mean speed %.6g rad/s)",
		         c->name, c->dg_multiple, br.lo, br.vlo.t, br.hi, br.vhi.why, br.vhi.t, br.vhi.wbar);
	else
		snprintf(r->note, sizeof r->note,
		         "%s Dg x %g: orbit: lo %.9g deg: peak Tm_req %.9g N m at %.9g rad/s; hi %.9g deg: peak %.9g N m "
		         "at %.9g rad/s",
		         c->name, c->dg_multiple, br.lo, br.vlo.peak, br.vlo.wbar, br.hi, br.vhi.peak, br.vhi.wbar);
	if (o->guess || !isnan(o->guess_deg)) {
		size_t n = strlen(r->note);
		snprintf(r->note + n, sizeof r->note - n, "; started at [%.9g, %.9g] deg around %s %.9g deg", a, b,
		         o->guess ? "the orbit criterion's root" : "--guess-deg", g);
		if (o->guess) {
			n = strlen(r->note);
			snprintf(r->note + n, sizeof r->note - n, " (%d peak searches)", r->guess_evals);
		}
	}
	return DL_OK;
}

/* Slope method: one run with delta0 drifting down, classified on the fly
 * (the classifier keeps every sample), stopped --after seconds and
 * DL_CRIT_SLOPE_TAIL_BLOCKS blocks past the passage. */
static int run_slope(const dl_crit_method *me, dl_crit_case *c, const dl_crit_opts *o, dl_crit_result *r,
                     dl_err *e)
{
	dl_model m;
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
	    (code = case_model(c, d_start, &m, e)) != DL_OK)
		return code;
	so.t_end = slope_t_end(o, c);
	so.Tm = dl_runopt_torque(&o->run, &m);
	/* the stop rule's resonance speed: at the start of the drift */
	if ((code = case_rule(o, &m, so.Tm, &rule, e)) != DL_OK)
		return code;
	code = classified_run(&m, &so, &rule, o->after + DL_CRIT_SLOPE_TAIL_BLOCKS * h, &cl, &v, e);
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

static void header_bracket(dl_writer *w, const dl_crit_opts *o, double t_horizon)
{
	dl_writer_meta_double(w, "t_horizon", t_horizon);
	dl_writer_meta_double(w, "lo_deg", o->lo);
	dl_writer_meta_double(w, "hi_deg", o->hi);
	dl_writer_meta_double(w, "tol_deg", o->tol);
	if (o->guess)
		dl_writer_meta(w, "start", "%s", "leaves around the orbit criterion's root, widened until they straddle "
		               "(lib/critical.h section 4)");
	else if (!isnan(o->guess_deg))
		dl_writer_meta(w, "start", "leaves around --guess-deg %.17g, widened until they straddle (lib/critical.h "
		               "section 4)", o->guess_deg);
}

static void header_bisect(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c)
{
	(void)c;
	header_bracket(w, o, o->run.sim.t_end);
	dl_writer_comment(w, "rule: passage when the mean output speed over %g s exceeds (1 + %g) Omega_r before "
	                  "t_horizon = %g s; capture otherwise%s",
	                  o->rule.window, o->rule.margin, o->run.sim.t_end,
	                  o->rule.steady > 0 ? ", or earlier when steady below Omega_r" : "");
	dl_writer_comment(w, "bracket_deg = hi_deg - lo_deg: lo_deg passes, hi_deg is captured within t_horizon");
}

static void header_orbit(dl_writer *w, const dl_crit_opts *o, const dl_crit_case *c)
{
	(void)c;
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
	{"orbit", classify_orbit, run_bisection, header_orbit},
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
	m->header(w, o, c);
}

/* ---- checks and the one call --------------------------------------------- */

int dl_crit_opts_check(const dl_crit_method *m, const dl_crit_opts *o, dl_err *e)
{
	double nb = o->block * o->run.sim.rate;
	if (m->run != run_slope && !(o->run.sim.t_end * o->run.sim.rate <= DL_CRIT_MAX_SAMPLES))
		return dl_err_set(e, DL_EUSAGE, "--t-end times --rate is over %g samples", DL_CRIT_MAX_SAMPLES);
	if (!(o->lo < o->hi && o->lo >= 0 && o->hi < 90))
		return dl_err_set(e, DL_EUSAGE, "--lo-deg %g, --hi-deg %g: want 0 <= lo < hi < 90", o->lo, o->hi);
	if (o->rule.steady > 0 && !(o->rule.steady_accel > 0))
		return dl_err_set(e, DL_EUSAGE, "--steady-window needs --steady-accel");
	if (m->run == run_slope && fabs(nb - floor(nb + 0.5)) > 1e-9)  /* 1e-9: decimal products, as 0.1 x 10 */
		return dl_err_set(e, DL_EUSAGE, "--block times --rate must be a whole number of samples");
	if (m->run == run_slope && (o->guess || !isnan(o->guess_deg)))
		return dl_err_set(e, DL_EUSAGE, "--%s: for --method bisect or orbit, not slope",
		                  o->guess ? "bracket-from-orbit" : "guess-deg");
	if (o->guess && !isnan(o->guess_deg))
		return dl_err_set(e, DL_EUSAGE, "--bracket-from-orbit and --guess-deg exclude each other");
	if (!isnan(o->guess_deg) && !(o->guess_deg >= o->lo && o->guess_deg <= o->hi))
		return dl_err_set(e, DL_EUSAGE, "--guess-deg %g: outside the bracket [%g, %g]", o->guess_deg, o->lo, o->hi);
	if (m->classify == classify_sim && !(o->run.sim.t_end >= o->rule.window))
		return dl_err_set(e, DL_EUSAGE,
		                  "--window %g s is longer than the horizon --t-end %g s: no running mean, no verdict",
		                  o->rule.window, o->run.sim.t_end);
	return DL_OK;
}

int dl_crit_prepare(const dl_crit_method *m, dl_crit_opts *o, const dl_crit_case *c, dl_err *e)
{
	double t_end;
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

void dl_crit_write_row(dl_writer *w, int digits, const dl_crit_method *m, const dl_crit_case *c,
                       const dl_crit_result *r)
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
	fprintf(f, " %d\n", r->runs);
	fflush(f);
}
