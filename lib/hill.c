/* hill.c: see hill.h. */
#include "hill.h"

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eig.h"
#include "num.h"

/* Two harmonics' weights closer than this (relative) count as a tie; ties go
 * to the smallest |Im|, then Im >= 0 (the same rule as floquet.c). */
#define TIE 1e-6

typedef struct basis {
	int nb, *k, *sn;   /* harmonic and kind (0 cos, 1 sin) of each function */
} basis;

static int basis_make(basis *B, const dl_hill_opts *o)
{
	int H = o->seed_form ? 1 : o->H;
	B->nb = o->seed_form ? 2 : 2 * H + 1;
	B->k = malloc(2 * B->nb * sizeof *B->k);
	if (!B->k)
		return -1;
	B->sn = B->k + B->nb;
	for (int b = 0, i = 0; b < B->nb; b++) {
		if (!o->seed_form && b == 0) {
			B->k[0] = 0;
			B->sn[0] = 0;
			continue;
		}
		B->k[b] = o->seed_form ? 1 + i / 2 : 1 + (b - 1) / 2;
		B->sn[b] = o->seed_form ? i % 2 : (b - 1) % 2;
		i++;
	}
	return 0;
}

/* Complex Fourier coefficient X^_j of entry q: X(t) = sum_j X^_j e^{i j w t}. */
static double complex xhat(const dl_ltv *L, int q, int j)
{
	int ne = DL_LTV_NENT(L->n), a = j < 0 ? -j : j;
	if (a > L->order)
		return 0;
	if (a == 0)
		return L->cc[q];
	return 0.5 * (L->cc[(size_t)a * ne + q] + (j > 0 ? -I : I) * L->cs[(size_t)a * ne + q]);
}

/* Weights of a real basis function in complex exponentials: (k, c): e^{+-ik}/2
 * (1 at k = 0); (k, s): -i/2 e^{ik} + i/2 e^{-ik}.  Projection of y onto a
 * real basis function: (k, c): y^_k + y^_-k (y^_0 at k = 0); (k, s):
 * i (y^_k - y^_-k). */
static int in_w(int k, int s, int *idx, double complex *w)
{
	if (k == 0) {
		idx[0] = 0;
		w[0] = 1;
		return 1;
	}
	idx[0] = k;
	idx[1] = -k;
	w[0] = s ? -0.5 * I : 0.5;
	w[1] = s ? 0.5 * I : 0.5;
	return 2;
}

static int out_w(int k, int s, int *idx, double complex *w)
{
	if (k == 0) {
		idx[0] = 0;
		w[0] = 1;
		return 1;
	}
	idx[0] = k;
	idx[1] = -k;
	w[0] = s ? I : 1;
	w[1] = s ? -I : 1;
	return 2;
}

/* P[X] for block blk (M, C or K): size x size, row-major, index b*n + i. */
static void galerkin(const dl_ltv *L, const basis *B, int blk, double *P)
{
	int n = L->n, size = n * B->nb;
	for (int a = 0; a < B->nb; a++)
		for (int b = 0; b < B->nb; b++) {
			int io[2], ii[2], no, ni;
			double complex wo[2], wi[2];
			no = out_w(B->k[a], B->sn[a], io, wo);
			ni = in_w(B->k[b], B->sn[b], ii, wi);
			for (int i = 0; i < n; i++)
				for (int j = 0; j < n; j++) {
					double complex s = 0;
					int q = DL_LTV_OFF(blk, n) + i * n + j;
					for (int u = 0; u < no; u++)
						for (int v = 0; v < ni; v++)
							s += wo[u] * wi[v] * xhat(L, q, io[u] - ii[v]);
					P[(size_t)(a * n + i) * size + b * n + j] = creal(s);  /* imaginary part is 0 */
				}
		}
}

/* Y = X D (D: derivative on coefficients, times I_n): column (k,s) gets
 * k w X(:, (k,c)), column (k,c) gets -k w X(:, (k,s)).  Cos and sin of one
 * k are adjacent in both forms (cos first). */
static void times_D(const basis *B, int n, double w, const double *X, double *Y)
{
	int size = n * B->nb;
	memset(Y, 0, (size_t)size * size * sizeof *Y);
	for (int b = 0; b < B->nb; b++) {
		if (B->k[b] == 0 || B->sn[b])
			continue;
		double kw = B->k[b] * w;
		for (int r = 0; r < size; r++)
			for (int j = 0; j < n; j++) {
				Y[(size_t)r * size + (b + 1) * n + j] = kw * X[(size_t)r * size + b * n + j];
				Y[(size_t)r * size + b * n + j] = -kw * X[(size_t)r * size + (b + 1) * n + j];
			}
	}
}

int dl_hill_pencil(const dl_ltv *L, const dl_hill_opts *o, double **Ap, double **Bp, int *npp, dl_err *e)
{
	basis B = { 0 };
	int n = L->n, size, np, code = DL_OK;
	double *PM = NULL, *PC, *PK, *T1, *T2, *A = NULL, *Bm = NULL;

	*Ap = *Bp = NULL;
	if (L->order < 0)
		return dl_err_set(e, DL_EDATA, "the system has no Fourier form");
	if (!o->seed_form && o->H < 0)
		return dl_err_set(e, DL_EUSAGE, "harmonics H = %d must be >= 0", o->H);
	if (basis_make(&B, o) != 0)
		return dl_err_set(e, DL_ENOMEM, "out of memory");
	size = n * B.nb;
	np = 2 * size;
	PM = malloc(5 * (size_t)size * size * sizeof *PM);
	A = calloc((size_t)np * np, sizeof *A);
	Bm = calloc((size_t)np * np, sizeof *Bm);
	if (!PM || !A || !Bm) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a pencil of size %d", np);
		free(A);
		free(Bm);
		goto out;
	}
	PC = PM + (size_t)size * size;
	PK = PC + (size_t)size * size;
	T1 = PK + (size_t)size * size;
	T2 = T1 + (size_t)size * size;
	galerkin(L, &B, DL_LTV_M, PM);
	galerkin(L, &B, DL_LTV_C, PC);
	galerkin(L, &B, DL_LTV_K, PK);
	/* C_L = 2 PM D + PC (into PC); K_L = (PM D) D + PC D + PK, PC D from the old PC */
	times_D(&B, n, L->omega, PM, T1);            /* T1 = PM D */
	times_D(&B, n, L->omega, T1, T2);            /* T2 = PM D^2 */
	for (size_t i = 0; i < (size_t)size * size; i++)
		PK[i] += T2[i];
	times_D(&B, n, L->omega, PC, T2);            /* T2 = PC D */
	for (size_t i = 0; i < (size_t)size * size; i++) {
		PK[i] += T2[i];
		PC[i] += 2 * T1[i];
	}
	/* A = [0 I; -K_L -C_L], B = [I 0; 0 M_L], column-major */
	for (int r = 0; r < size; r++) {
		A[r + (size_t)(size + r) * np] = 1;
		Bm[r + (size_t)r * np] = 1;
		for (int c = 0; c < size; c++) {
			A[(size + r) + (size_t)c * np] = -PK[(size_t)r * size + c];
			A[(size + r) + (size_t)(size + c) * np] = -PC[(size_t)r * size + c];
			Bm[(size + r) + (size_t)(size + c) * np] = PM[(size_t)r * size + c];
		}
	}
	*Ap = A;
	*Bp = Bm;
	*npp = np;
out:
	free(PM);
	free(B.k);
	return code;
}

void dl_hill_free(dl_hill *R)
{
	free(R->lambda);
	free(R->finite);
	free(R->kdom);
	free(R->central);
	free(R->edge);
	free(R->phys);
	memset(R, 0, sizeof *R);
}

static const dl_hill *sort_R;
static int cmp_phys(const void *a, const void *b)
{
	double complex x = sort_R->lambda[*(const int *)a], y = sort_R->lambda[*(const int *)b];
	if (cimag(x) != cimag(y))
		return cimag(x) < cimag(y) ? -1 : 1;
	return creal(x) < creal(y) ? -1 : creal(x) > creal(y);
}

int dl_hill_compute(const dl_ltv *L, const dl_hill_opts *o, dl_hill *R, dl_err *e)
{
	basis B = { 0 };
	double *A = NULL, *Bm = NULL, *W = NULL, t0;
	double complex *V = NULL;
	int n = L->n, np = 0, size, code, H, nw;

	memset(R, 0, sizeof *R);
	t0 = dl_now();
	if ((code = dl_hill_pencil(L, o, &A, &Bm, &np, e)) != DL_OK)
		return code;
	R->secs_build = dl_now() - t0;
	if (basis_make(&B, o) != 0) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory");
		goto out;
	}
	H = o->seed_form ? 1 : o->H;
	size = np / 2;
	nw = 2 * H + 1;
	R->n = n;
	R->nb = B.nb;
	R->size = size;
	R->np = np;
	R->H = H;
	R->omega = L->omega;
	R->lambda = malloc(np * sizeof *R->lambda);
	R->finite = malloc(np * sizeof *R->finite);
	R->kdom = malloc(np * sizeof *R->kdom);
	R->central = malloc(np * sizeof *R->central);
	R->edge = malloc(np * sizeof *R->edge);
	R->phys = malloc(np * sizeof *R->phys);
	V = malloc((size_t)np * np * sizeof *V);
	W = malloc(nw * sizeof *W);
	if (!R->lambda || !R->finite || !R->kdom || !R->central || !R->edge || !R->phys || !V || !W) {
		code = dl_err_set(e, DL_ENOMEM, "out of memory for a pencil of size %d", np);
		goto out;
	}
	t0 = dl_now();
	if ((code = dl_eig_pencil(np, A, Bm, R->lambda, R->finite, V, &R->ninf, e)) != DL_OK) {
		dl_err_prefix(e, "harmonic balance pencil of size %d (H = %d)", np, o->seed_form ? 1 : o->H);
		goto out;
	}
	R->secs_eig = dl_now() - t0;
	for (int j = 0; j < np; j++) {
		const double complex *z = V + (size_t)j * np;   /* Q = z[0..size) */
		double tot = 0, wmax = 0, best = INFINITY;
		for (int k = 0; k < nw; k++)
			W[k] = 0;
		for (int b = 0; b < B.nb; b++) {
			int k = B.k[b];
			if (B.sn[b])
				continue;
			for (int i = 0; i < n; i++) {
				double complex c = z[b * n + i], s = k ? z[(b + 1) * n + i] : 0;
				if (k == 0) {
					W[H] += creal(c * conj(c));
				} else {
					double complex qp = 0.5 * (c - I * s), qm = 0.5 * (c + I * s);
					W[H + k] += creal(qp * conj(qp));
					W[H - k] += creal(qm * conj(qm));
				}
			}
		}
		for (int k = 0; k < nw; k++) {
			tot += W[k];
			if (W[k] > wmax)
				wmax = W[k];
		}
		R->kdom[j] = 0;
		for (int k = 0; k < nw; k++) {
			double im;
			if (W[k] < wmax * (1 - TIE) || W[k] == 0)
				continue;
			im = cimag(R->lambda[j]) + (k - H) * L->omega;
			if (!R->finite[j]) {
				R->kdom[j] = k - H;
				break;
			}
			if (fabs(im) < fabs(best) * (1 - 1e-12) || (fabs(fabs(im) - fabs(best)) <= 1e-12 * fabs(im) && im > best)) {
				best = im;
				R->kdom[j] = k - H;
			}
		}
		R->central[j] = tot > 0 ? W[H + R->kdom[j]] / tot : 0;
		R->edge[j] = tot > 0 ? (H > 0 ? W[0] + W[2 * H] : W[0]) / tot : 0;
		if (R->finite[j] && (o->seed_form || R->kdom[j] == 0))
			R->phys[R->nphys++] = j;
	}
	sort_R = R;
	qsort(R->phys, R->nphys, sizeof *R->phys, cmp_phys);
	for (int i = 0; i < R->nphys; i++)
		if (R->edge[R->phys[i]] > R->max_edge)
			R->max_edge = R->edge[R->phys[i]];
	if (!o->seed_form && H > 0 && (R->nphys != 2 * n || R->max_edge > DL_HILL_EDGE_TOL))
		R->too_small = 1;
out:
	free(A);
	free(Bm);
	free(V);
	free(W);
	free(B.k);
	return code;
}

double complex dl_hill_nearest(const dl_hill *R, double complex z)
{
	double complex b = INFINITY;
	double d = INFINITY;
	for (int i = 0; i < R->nphys; i++)
		if (cabs(z - R->lambda[R->phys[i]]) < d) {
			b = R->lambda[R->phys[i]];
			d = cabs(z - b);
		}
	return b;
}
