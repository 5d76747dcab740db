/* ltv.h: periodic linear time-varying systems
 *
 *     M(t) x'' + C(t) x' + K(t) x = f(t),   M, C, K n x n,  f n-vector,
 *
 * all entries periodic with base angular frequency omega [rad/s] (period
 * T = 2 pi / omega; for the driveline omega = 2 Omega, for the Mathieu
 * equation omega = 2, T = pi).  Two forms (docs/ltv-format.md):
 *
 *   samples  ns records at t_j = j T / ns, j = 0..ns-1 (t = T excluded: it
 *            repeats t = 0), every entry of M, C, K, f per record;
 *   fourier  harmonics k = 0..N of every entry X in the real form
 *              X(t) = Xc_0 + sum_{k=1..N} (Xc_k cos k omega t + Xs_k sin k omega t)
 *            (the seed's eqs. 4.8-4.13), one record per k.
 *
 * Entry vector: the nent = 3 n^2 + n values of one time or one harmonic are
 * stored as [M row-major | C row-major | K row-major | f]; DL_LTV_OFF(b, n)
 * is the offset of block b.  Row-major: M(i, j) = v[i*n + j].
 *
 * Samples become Fourier coefficients by one real FFT per entry (lib/fft.h):
 * order N <= ns/2; at N = ns/2 (ns even) the Nyquist term is a cosine with
 * weight X_{ns/2}/ns, so the full-order series interpolates every sample
 * exactly (trigonometric interpolation).  Evaluation at any t uses the
 * Fourier form (dl_ltv_eval).
 */
#ifndef DL_LTV_H
#define DL_LTV_H

#include "err.h"
#include "params.h"
#include "stream.h"

enum { DL_LTV_M = 0, DL_LTV_C = 1, DL_LTV_K = 2, DL_LTV_F = 3 };
#define DL_LTV_NENT(n) (3 * (n) * (n) + (n))
#define DL_LTV_OFF(b, n) ((b) * (n) * (n))
#define DL_LTV_MAXDOF 6          /* 1 + 2 nent columns of the Fourier form fit DL_MAX_COLS */

typedef struct dl_ltv {
	int n;               /* degrees of freedom */
	double omega;        /* base angular frequency of the coefficients [rad/s] */
	int ns;              /* samples held (0: none) */
	double *s;           /* ns x nent, row j at t_j = j T / ns */
	int order;           /* Fourier order N (-1: no Fourier form held) */
	double *cc, *cs;     /* (N+1) x nent cosine and sine coefficients; cs row 0 is 0 */
	char unit[4][24];    /* units of the M, C, K, f entries (may be "") */
	/* The input matrix B(t), n x m (docs/ltv-format.md, columns B_i_j):
	 *     M x'' + C x' + K x = f + B u.
	 * m = 0: none (the stream had no B columns).  Held apart from the
	 * entry vector (whose layout hill.c and floquet.c index), with the same
	 * forms: bs ns x nb samples, bcc / bcs (N+1) x nb coefficients, nb = n m,
	 * each row B row-major, B(i, j) = v[i*m + j]. */
	int m;
	double *bs, *bcc, *bcs;
	char unit_b[24];
	dl_reader *hdr;      /* the stream it was read from (header, names); NULL if built */
} dl_ltv;

static inline double dl_ltv_period(const dl_ltv *L) { return 2 * 3.14159265358979323846 / L->omega; }

/* Empty system of n dofs at base frequency omega (> 0).  Then
 * dl_ltv_alloc_samples / dl_ltv_alloc_fourier give zeroed arrays. */
int dl_ltv_init(dl_ltv *L, int n, double omega, dl_err *e);
int dl_ltv_alloc_samples(dl_ltv *L, int ns, dl_err *e);
int dl_ltv_alloc_fourier(dl_ltv *L, int order, dl_err *e);
void dl_ltv_free(dl_ltv *L);
void dl_ltv_set_units(dl_ltv *L, const char *uM, const char *uC, const char *uK, const char *uf);

/* Declare m >= 0 inputs (before or after the allocations above: the B
 * arrays of every form already held are (re)allocated, zeroed). */
int dl_ltv_set_inputs(dl_ltv *L, int m, const char *unit, dl_err *e);
/* B(t) = B0 constant (n x m row-major) in every form held. */
void dl_ltv_input_const(dl_ltv *L, const double *B0);
/* B(t) (n x m row-major, caller's array) from the Fourier form. */
void dl_ltv_eval_input(const dl_ltv *L, double t, double *B);
/* Reconstruction error of B's truncation, as dl_ltv_recon_error (0 when
 * m = 0). */
void dl_ltv_recon_error_input(const dl_ltv *L, double *err, double *scale);

/* Fill the samples (already allocated) from fn(t, M, C, K, f, user), each
 * matrix row-major.  Times t_j = j T / ns computed, never accumulated. */
typedef void (*dl_ltv_fn)(double t, double *M, double *C, double *K, double *f, void *user);
void dl_ltv_sample_fn(dl_ltv *L, dl_ltv_fn fn, void *user);
/* Fill the samples from the Fourier form of L. */
void dl_ltv_sample_fourier(dl_ltv *L);

/* Fourier coefficients up to order N (0 <= N <= ns/2; N < 0: ns/2) from the
 * samples, by FFTW real transforms planned once for all entries. */
int dl_ltv_fourier(dl_ltv *L, int order, dl_err *e);

/* Reconstruction error the truncation implies: per block b, err[b] = max
 * over samples and entries of |series(t_j) - sample_j| and scale[b] = max
 * |sample_j| (both 0 for an all-zero block).  Needs both forms. */
void dl_ltv_recon_error(const dl_ltv *L, double err[4], double scale[4]);

/* Entries at time t from the Fourier form: out[nent].  The cos/sin of the
 * harmonics come from one cos/sin pair and the angle-addition recurrence
 * (error ~ k eps, far below the integrator's tolerance for k <= 10^3). */
void dl_ltv_eval(const dl_ltv *L, double t, double *out);

/* Parameters of the Mathieu model (keys a, q, c; lib/params.h table). */
extern const dl_param_spec dl_ltv_mathieu_spec[];
extern const int dl_ltv_mathieu_nparams;

/* The damped Mathieu equation y'' + c y' + (a - 2 q cos 2t) y = 0 as a
 * Fourier form of order 1, omega = 2 (exact: no truncation). */
int dl_ltv_mathieu(dl_ltv *L, double a, double q, double c, dl_err *e);

/* Read a stream of either form (header "# ltv = samples|fourier").  Data
 * errors name file and line.  A sampled stream also gets its full-order
 * Fourier form (interpolation), so dl_ltv_eval works on both. */
int dl_ltv_read(const char *path, dl_ltv *L, dl_err *e);

/* The multipliers theory fixes, from the header key fixed_multipliers
 * ("1" or "1 -1", docs/ltv-format.md) of the stream L was read from or of
 * one upstream of it (keys "in.fixed_multipliers", "in.in...."): up to max
 * of them into mu.  Returns their count (0 without the key or a stream), or
 * -1 with e filled (DL_EDATA) when the value is not a list of numbers. */
int dl_ltv_fixed_multipliers(const dl_ltv *L, double *mu, int max, dl_err *e);

/* Write the header keys of the form (ltv, ndof, omega, period, nsamples or
 * order), the columns line and the records.  form: "samples" or "fourier".
 * The caller writes its provenance before. */
int dl_ltv_write(dl_writer *w, const dl_ltv *L, const char *form, dl_err *e);

#endif
