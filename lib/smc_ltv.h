/* smc_ltv.h: the sliding-mode design on a periodic system with inputs
 * (lib/ltv.h, M x'' + C x' + K x = f + B u), the periodic part of
 * docs/smc.md: the state-space form, the reaching law's bounds over the
 * period, the closed loop under the law's linear part and its Floquet
 * multipliers, the design stream, and its checks against a model.
 *
 * State-space form (the seed's 5.9-5.15 restated; docs/smc.md):
 * x = (q, q') (nx = 2n states),
 *     x' = A(t) x + B(t) u + F(t),
 *     A(t) = [0 I; -M^-1 K, -M^-1 C],  B(t) = [0; M^-1 B],  F(t) = [0; M^-1 f]
 * with M(t)^-1 exact (LU at each t, not the seed's Neumann approximation
 * 5.2).  The constant part A, B_N is that of the mean coefficients
 * (harmonic 0: M0, C0, K0, B0): A = [0 I; -M0^-1 K0, -M0^-1 C0], B_N =
 * [0; M0^-1 B0], and H(t) = A(t) - A, dB_N(t) = B(t) - B_N, F_N(t) = F(t)
 * (5.9).  The matched split (5.16-5.17): xi_H = B_N^+ H, xi_B = B_N^+ dB_N,
 * xi_F = B_N^+ F_N with B_N^+ = (B_N' B_N)^-1 B_N' the left inverse; the
 * unmatched remainders (I - B_N B_N^+) H etc. are what the seed drops: we
 * report their size.
 *
 * Bounds (the seed's 5.23-5.33, which are consistent once read with S B_N
 * = I_m, lib/smc.h).  The law (5.40) u = -lambda s - k sat(s / eps), s = S
 * x (the seed's lambda = (G C B_N)^-1 = 1), gives exactly
 *     s' = (S A(t) - lambda (I + xi(t)) S) x + S F(t) - (I + xi(t)) k sat(s / eps),
 *     xi(t) = S dB_N(t)  (m x m),  S A(t) = S (A + H(t)),
 * so s's' < 0 outside the layer when k > (alpha1 + alpha2 |x|) / L with
 *     alpha1 = max_t |S F(t)|,  alpha2 = max_t ||S (A + H(t)) - lambda (I + xi(t)) S||_2,
 *     L = min_t sigma_min(I + xi(t))
 * (the seed's 5.31-5.33 with lambda = 1)
 * (Frobenius norms for m > 1, which bound the 2-norms from above; L then
 * from 1 - ||xi||_F, a lower bound).  dl_smc_ltv_bounds evaluates them on
 * nt equispaced times of one period of one system.
 *
 * Layout: every matrix here COLUMN-major (lib/mat.h), unlike the LTV's
 * row-major entry vectors.
 */
#ifndef DL_SMC_LTV_H
#define DL_SMC_LTV_H

#include "err.h"
#include "floquet.h"
#include "smc.h"
#include "ltv.h"
#include "model.h"
#include "params.h"
#include "stream.h"

/* A(t) (nx x nx), B(t) (nx x m), F(t) (nx) of L at t (Fourier form, m >=
 * 1 inputs); any output may be NULL.  DL_ENUM for a singular M(t). */
int dl_smc_ltv_at(const dl_ltv *L, double t, double *A, double *B, double *F, dl_err *e);
/* The constant part A, B_N (and the mean forcing F0, may be NULL) from the
 * mean coefficients. */
int dl_smc_ltv_mean(const dl_ltv *L, double *A, double *B, double *F0, dl_err *e);

typedef struct dl_smc_bounds {
	double alpha1, alpha2, L;   /* as above: max, max, min over the period */
	double xi_max;              /* max ||xi(t)|| */
	double h_max, h_unmatched;  /* max ||H(t)||_F, max ||(I - B_N B_N^+) H(t)||_F / ||H(t)||_F */
	double f_max, f_unmatched;  /* the same for F(t) */
	double b_unmatched;         /* and for dB_N(t), relative to ||B_N||_F */
} dl_smc_bounds;

/* The bounds of the design (A, B_N, S: nx x nx, nx x m, m x nx, the
 * constant part the surface was designed on; lambda the law's linear
 * gain) on the system L (the same model at one speed), at nt >= 2 times
 * t_j = j T / nt.  DL_ENUM (singular M), DL_EDATA (L is not of the
 * design's size). */
int dl_smc_ltv_bounds(const dl_ltv *L, const double *A, const double *B, const double *S, double lambda, int nt,
                      dl_smc_bounds *b, dl_err *e);

/* The closed loop of L under u = -G x (G m x nx, column-major):
 *     M x'' + (C + B G_v) x' + (K + B G_q) x = f,   G = [G_q G_v],
 * into Lc (initialised here; dl_ltv_free), no inputs, ns samples and the
 * Fourier form of L's order (exact for a constant B; ns >= 2 order + 2). */
int dl_smc_ltv_closed(const dl_ltv *L, const double *G, int ns, dl_ltv *Lc, dl_err *e);

/* The system of the stream whose header is hdr (a linearize stream with
 * inputs, or one downstream of it) at another speed Omega: the model and
 * the drive rebuilt from the header's parameters, linearised about the
 * steady spin at the mean load torque (lib/drive_ltv.h), ns samples, its
 * Fourier form to order.  L initialised here (dl_ltv_free).  DL_EDATA when
 * the header lacks what it needs (model, drive, a parameter) or was
 * linearised about the orbit. */
int dl_smc_ltv_relinearize(const dl_reader *hdr, double Omega, int ns, int order, dl_ltv *L, dl_err *e);

/* The law simulate applies (docs/smc.md): what a design stream holds. */
typedef struct dl_smc_law {
	int n, nx, m;              /* dofs, states 2n, inputs (1) */
	double S[2 * DL_LTV_MAXDOF];  /* m x nx, row-major = column-major for m = 1 */
	double lambda;             /* the linear gain on s */
	double alpha1, alpha2, L;  /* bounds over the period and the speed range */
	double sigma, eps, gamma, delta_hat0;
	double Omega;              /* design speed */
	char model[16], drive[16]; /* what it was designed for */
} dl_smc_law;

/* The law at state x (nx) and adaptive bound dhat: s = S x, eta = (alpha1
 * + alpha2 dhat) / L, k = eta + sigma, u = -lambda s - k sat(s / eps),
 * with sat(s / eps) = s / eps when layer = 0 and the held sign layer = +-1
 * otherwise (the hybrid mode of a simulation, lib/drive.h), and the rate
 * dhat' = gamma (|s| - eps) outside the layer (layer != 0), 0 inside. */
typedef struct dl_smc_law_out {
	double s, eta, k, u, dhat_rate;
} dl_smc_law_out;
void dl_smc_law_eval(const dl_smc_law *law, const double *x, double dhat, int layer, dl_smc_law_out *o);

/* Read the design stream path into law; *hdr receives its reader (header
 * kept for dl_smc_params_match; dl_reader_free).  DL_EDATA naming the key
 * when it is missing, malformed, or of the wrong size. */
int dl_smc_law_read(const char *path, dl_smc_law *law, dl_reader **hdr, dl_err *e);

/* The whole design on one stream (smc-design's work, docs/smc.md). */
typedef struct dl_smc_ltv_opts {
	const double *q;       /* diagonal of Q (r = nx - m values); NULL: I */
	const double *r;       /* diagonal of R (m values); NULL: I */
	const double *qx;      /* diagonal of Q_x on the full state x (nx values), instead of q and r:
	                          dl_smc_design_state; NULL: q, r */
	const double *C;       /* outputs y = C x, p x nx column-major; NULL: no output check */
	int p;
	int output_surface;    /* 1: the surface designed on the outputs, s = G y (dl_smc_output_design) */
	const double *omegas;  /* design speeds for the bounds and the Floquet check [rad/s] */
	int nomega;            /* 0: the stream's own speed only */
	double Omega;          /* the stream's speed (its header's Omega) */
	int nt;                /* times per period for the bounds */
	double lambda;         /* the law's linear gain on s (>= 0; the seed's 1) */
	double sigma, eps;     /* reaching margin, boundary-layer width (> 0) */
	double delta_hat0;     /* the adaptive bound's start (>= 0): the closed loop's gain k_min */
	dl_floquet_opts fo;
} dl_smc_ltv_opts;

typedef struct dl_smc_ltv_speed {
	double Omega;
	dl_smc_bounds b;
	double max_abs_mu, max_re_lambda;  /* closed loop u = -(lambda + k_min / eps) S x */
	double liouville_rel;
} dl_smc_ltv_speed;

typedef struct dl_smc_ltv_design {
	int n, nx, m;
	double *A, *B, *F0;      /* the constant part (nx x nx, nx x m, nx), column-major */
	dl_smc d;                /* regular form, K, S (lib/smc.h) */
	double *SA;              /* m x nx: S A, the equivalent control's gain (informative) */
	double *G;               /* m x nx: the closed loop's gain (lambda + k_min / eps) S */
	double k_min;            /* (alpha1 + alpha2 delta_hat0) / L + sigma: the smallest switching gain */
	dl_smc_of of;            /* the output check (of.p = 0 when not asked) */
	int nspeed;
	dl_smc_ltv_speed *speed;
	double alpha1, alpha2, L;  /* over the period and every speed */
	double max_abs_mu;       /* worst closed-loop multiplier over the speeds */
} dl_smc_ltv_design;

/* Design on L (its header, if read from a stream, gives the model for the
 * other speeds: dl_smc_ltv_relinearize with L's sample count and order).
 * res filled (free with dl_smc_ltv_design_free, also after a failure).
 * Errors of the parts: dl_smc_design, dl_smc_output, the bounds, the
 * relinearisation, dl_floquet_compute. */
int dl_smc_ltv_design_run(const dl_ltv *L, const dl_smc_ltv_opts *o, dl_smc_ltv_design *res, dl_err *e);
void dl_smc_ltv_design_free(dl_smc_ltv_design *res);

/* The measured states of the output check: list (comma-separated names
 * of the stream's coordinates and their rates "d<name>", e.g.
 * "phi,dphi,delta,ddelta"; NULL: dl_smc_ltv_default_outputs) into the p x
 * nx selection C (column-major, at most maxp rows).  DL_EUSAGE naming the
 * name that is not a state, DL_EDATA when the header does not name L's
 * coordinates. */
int dl_smc_ltv_outputs(const dl_ltv *L, const char *list, double *C, int maxp, int *p, dl_err *e);
/* The seed's sensors: input angle and speed, and for the 3-DOF model the
 * lateral angle and rate. */
const char *dl_smc_ltv_default_outputs(int ndof);

/* Header value of key in r or one stream upstream ("in." prefixes, up to
 * 3); NULL if none. */
const char *dl_smc_meta(const dl_reader *r, const char *key);

/* Fill p's values from the header of r (every key of p must be there, its
 * value a number or "derived"), searching upstream prefixes as
 * dl_smc_meta.  DL_EDATA naming the key otherwise. */
int dl_smc_params_from(const dl_reader *r, dl_params *p, dl_err *e);

/* Compare p's values with those of the header of r: DL_EDATA naming the
 * first key whose value differs (relative 1e-12) or is missing; keys in
 * skip (NULL-terminated, may be NULL) are not compared. */
int dl_smc_params_match(const dl_reader *r, const dl_params *p, const char *const *skip, dl_err *e);

#endif
