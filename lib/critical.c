/* critical.c: see critical.h. */
#include "critical.h"

#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eig.h"

const char *dl_crit_class_name(int cls)
{
	switch (cls) {
	case DL_CRIT_PASSAGE: return "passage";
	case DL_CRIT_CAPTURE: return "capture";
	default: return "undecided";
	}
}

/* ---- resonance speed ---------------------------------------------------- */

#define RES_NAVG 64      /* samples of one period for the averages (trapezoidal on a periodic function) */
#define RES_MAXIT 100
#define RES_RTOL 1e-12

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
	for (int j = 0; j < RES_NAVG; j++) {
		dl_model_ltv(m, Omega, Tm, T * j / RES_NAVG, Mt, Ct, Kt, f);
		for (int i = 0; i < n * n; i++)
			Ma[i] += Mt[i] / RES_NAVG, Ka[i] += Kt[i] / RES_NAVG;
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
	for (int it = 0; it < RES_MAXIT; it++) {
		double Wn;
		if ((code = torsional_at(m, W, Tm, &w, e)) != DL_OK)
			return code;
		Wn = w / 2;
		if (fabs(Wn - W) <= RES_RTOL * Wn) {
			if (Omega_r)
				*Omega_r = Wn;
			if (omega_t)
				*omega_t = 2 * Wn;
			return DL_OK;
		}
		W = Wn;
	}
	return dl_err_set(e, DL_ENUM, "resonance speed: Omega = omega_t(Omega) / 2 did not converge in %d iterations",
	                  RES_MAXIT);
}

/* ---- classifier --------------------------------------------------------- */

dl_crit_rule dl_crit_rule_default(double Omega_r)
{
	dl_crit_rule r = {Omega_r, 0.05, 1.0, 0.0, 0.0};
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
		long cap = c->cap ? 2 * c->cap : 1024;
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

void dl_crit_classifier_verdict(const dl_crit_classifier *c, double t_end, dl_crit_verdict *v)
{
	v->Omega_r = c->r.Omega_r;
	v->peak = c->peak;
	if (c->cls != DL_CRIT_UNDECIDED) {
		v->cls = c->cls;
		v->t = c->t_dec;
		v->wbar = c->w_dec;
		v->why = c->why;
		return;
	}
	v->cls = DL_CRIT_CAPTURE;
	v->t = t_end;
	v->why = "no passage by the horizon";
	v->wbar = NAN;
	if (c->n > 0 && c->t[c->n - 1] - c->t[0] >= c->r.window) {
		long h = 0;
		double tl = c->t[c->n - 1];
		v->wbar = (c->th[c->n - 1] - angle_at(c->t, c->th, c->n, tl - c->r.window, &h)) / c->r.window;
	}
}

typedef struct {
	dl_crit_classifier *c;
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
	return cls != DL_CRIT_UNDECIDED;
}

int dl_crit_run(const dl_model *m, const dl_sim_opts *o, const dl_crit_rule *r, dl_crit_verdict *v, dl_err *e)
{
	run_ctx rc = {0};
	int code;
	if (!(rc.c = dl_crit_classifier_alloc(r, e)))
		return e ? e->code : DL_EUSAGE;
	code = dl_sim_run(m, o, run_sink, &rc, NULL, NULL, e);
	if (code == DL_OK && rc.failed) {
		if (e)
			*e = rc.err;
		code = rc.err.code;
	}
	if (code == DL_OK)
		dl_crit_classifier_verdict(rc.c, o->t_end, v);
	dl_crit_classifier_free(rc.c);
	return code;
}

/* ---- bisection ---------------------------------------------------------- */

static void verdict_text(char *buf, size_t n, double d, const dl_crit_verdict *v)
{
	snprintf(buf, n, "delta0 = %.6g deg: %s (%s, t = %.6g s, mean speed %.6g rad/s, Omega_r %.6g rad/s)", d,
	         dl_crit_class_name(v->cls), v->why, v->t, v->wbar, v->Omega_r);
}

int dl_crit_bisect(dl_crit_classify_fn classify, void *user, double lo, double hi, double tol,
                   dl_crit_bisect_result *r, dl_err *e)
{
	dl_crit_verdict vl, vh;
	int code;

	if (!(lo < hi) || !isfinite(lo) || !isfinite(hi))
		return dl_err_set(e, DL_EUSAGE, "bisection bracket [%g, %g] deg: need lo < hi", lo, hi);
	if (!(tol > 0))
		return dl_err_set(e, DL_EUSAGE, "bisection tolerance %g deg: must be positive", tol);
	memset(r, 0, sizeof *r);
	if ((code = classify(lo, &vl, user, e)) != DL_OK)
		return code;
	r->runs++;
	if ((code = classify(hi, &vh, user, e)) != DL_OK)
		return code;
	r->runs++;
	if (vl.cls != DL_CRIT_PASSAGE || vh.cls != DL_CRIT_CAPTURE) {
		char a[320], b[320];
		verdict_text(a, sizeof a, lo, &vl);
		verdict_text(b, sizeof b, hi, &vh);
		return dl_err_set(e, DL_ENUM,
		                  "bisection bracket does not straddle the threshold (want passage at lo, capture at hi): "
		                  "%s; %s",
		                  a, b);
	}
	while (hi - lo > tol) {
		double mid = 0.5 * (lo + hi);
		dl_crit_verdict vm;
		if (mid <= lo || mid >= hi)
			break;  /* bracket at the resolution of doubles */
		if ((code = classify(mid, &vm, user, e)) != DL_OK)
			return code;
		r->runs++;
		if (vm.cls == DL_CRIT_PASSAGE)
			lo = mid, vl = vm;
		else
			hi = mid, vh = vm;
	}
	r->lo = lo;
	r->hi = hi;
	r->crit = 0.5 * (lo + hi);
	r->vlo = vl;
	r->vhi = vh;
	return DL_OK;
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
		return 0;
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
