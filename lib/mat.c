/* mat.c: see mat.h. */
#include "mat.h"

#include <math.h>

void dl_mat_mul(int m, int n, int k, double alpha, const double *A, int tA, const double *B, int tB, double beta,
                double *C)
{
	for (int j = 0; j < n; j++)
		for (int i = 0; i < m; i++) {
			double s = 0;
			for (int l = 0; l < k; l++)
				s += (tA ? A[l + (long)i * k] : A[i + (long)l * m]) * (tB ? B[j + (long)l * n] : B[l + (long)j * k]);
			C[i + (long)j * m] = alpha * s + (beta != 0 ? beta * C[i + (long)j * m] : 0);
		}
}

double dl_mat_fro(int m, int n, const double *A)
{
	double s = 0;
	for (long i = 0; i < (long)m * n; i++)
		s += A[i] * A[i];
	return sqrt(s);
}

double dl_mat_maxabs(int m, int n, const double *A)
{
	double s = 0;
	for (long i = 0; i < (long)m * n; i++)
		s = fmax(s, fabs(A[i]));
	return s;
}

double dl_mat_asym(int n, const double *A)
{
	double d = 0, s = dl_mat_maxabs(n, n, A);
	for (int j = 0; j < n; j++)
		for (int i = 0; i < j; i++)
			d = fmax(d, fabs(A[i + (long)j * n] - A[j + (long)i * n]));
	return s > 0 ? d / s : 0;
}

int dl_mat_check(dl_mat M, int rows, int cols, const char *name, dl_err *e)
{
	if (M.rows < 1 || M.cols < 1 || !M.v)
		return dl_err_set(e, DL_EUSAGE, "%s is %d x %d: empty", name, M.rows, M.cols);
	if (M.rows != rows || M.cols != cols)
		return dl_err_set(e, DL_EUSAGE, "%s is %d x %d, must be %d x %d", name, M.rows, M.cols, rows, cols);
	for (int j = 0; j < cols; j++)
		for (int i = 0; i < rows; i++)
			if (!isfinite(M.v[i + (long)j * rows]))
				return dl_err_set(e, DL_EDATA, "%s(%d,%d) is not finite", name, i + 1, j + 1);
	return DL_OK;
}
