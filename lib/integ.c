/* integ.c: see integ.h.  All SUNDIALS calls of the project are in this file.
 *
 * SUNDIALS convention: a negative return is a failure, a positive one is a
 * success with news (CV_TSTOP_RETURN, CV_ROOT_RETURN): only < 0 is an error.
 */
#include "integ.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

struct dl_integ {
	int n;
	dl_integ_opts o;
	dl_rhs_fn f;
	void *user;
	SUNContext ctx;
	N_Vector y;
	void *mem;
	SUNMatrix A;
	SUNLinearSolver LS;
	SUNNonlinearSolver NLS;
	double t;          /* time of the last return */
	int failed_rhs;    /* sign of the last user RHS failure */
	long nfailed_rhs;  /* right-hand-side calls that reported a failure */
	dl_root_fn g;      /* switching surfaces, NULL: none */
	int nroots;
	char why[400];     /* SUNDIALS' own message of the last failure, "" if none */
};

/* SUNDIALS' messages are ours: instead of its default handler printing
 * "[CVODE ERROR] ..." on stderr, keep the text for the dl_err of the
 * failing call.  Warnings (error_code > 0) are kept too until a failure
 * replaces them. */
static void err_bridge(int code, const char *module, const char *function, char *msg, void *ud)
{
	dl_integ *I = ud;
	snprintf(I->why, sizeof I->why, "%s %s: %s", module, function, msg);
	(void)code;
}

static int root_bridge(realtype t, N_Vector y, realtype *g, void *ud)
{
	dl_integ *I = ud;
	return I->g(t, N_VGetArrayPointer(y), g, I->user);
}

static int rhs_bridge(realtype t, N_Vector y, N_Vector ydot, void *ud)
{
	dl_integ *I = ud;
	int r = I->f(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), I->user);
	if (r) {
		I->failed_rhs = r;
		I->nfailed_rhs++;
	}
	return r;
}

int dl_integ_method_parse(const char *s, dl_integ_method *m)
{
	if (strcmp(s, "cvode-adams") == 0)
		*m = DL_CVODE_ADAMS;
	else if (strcmp(s, "cvode-bdf") == 0)
		*m = DL_CVODE_BDF;
	else if (strcmp(s, "arkode-erk") == 0)
		*m = DL_ARKODE_ERK;
	else
		return -1;
	return 0;
}

const char *dl_integ_method_name(dl_integ_method m)
{
	switch (m) {
	case DL_CVODE_ADAMS: return "cvode-adams";
	case DL_CVODE_BDF: return "cvode-bdf";
	case DL_ARKODE_ERK: return "arkode-erk";
	}
	return "?";
}

static int fail(dl_integ *I, dl_err *e, const char *call, int flag)
{
	return dl_err_set(e, DL_ENUM, "SUNDIALS %s failed (flag %d)%s%s", call, flag, I->why[0] ? ": " : "", I->why);
}

dl_integ *dl_integ_alloc(int n, dl_rhs_fn f, void *user, double t0, const double *y0,
                         const dl_integ_opts *o, dl_err *e)
{
	dl_integ *I = calloc(1, sizeof *I);
	int flag;

	if (!I)
		return dl_err_set(e, DL_ENOMEM, "out of memory"), NULL;
	I->n = n;
	I->o = *o;
	I->f = f;
	I->user = user;
	I->t = t0;
	if (I->o.max_steps <= 0)
		I->o.max_steps = DL_INTEG_MAX_STEPS;
	if ((flag = SUNContext_Create(NULL, &I->ctx)) != 0) {
		fail(I, e, "SUNContext_Create", flag);
		free(I);
		return NULL;
	}
	I->y = N_VNew_Serial(n, I->ctx);
	if (!I->y)
		goto nomem;
	memcpy(N_VGetArrayPointer(I->y), y0, n * sizeof *y0);
	/* Fused vector operations: one call for a linear combination instead of
	 * one per term; with 6 unknowns the call overhead is the cost. */
	N_VEnableFusedOps_Serial(I->y, SUNTRUE);

	if (o->method == DL_ARKODE_ERK) {
		I->mem = ERKStepCreate(rhs_bridge, t0, I->y, I->ctx);
		if (!I->mem)
			goto nomem;
		if ((flag = ERKStepSetErrHandlerFn(I->mem, err_bridge, I)) < 0 ||
		    (flag = ERKStepSetUserData(I->mem, I)) < 0 ||
		    (flag = ERKStepSStolerances(I->mem, o->rtol, o->atol)) < 0 ||
		    (flag = ERKStepSetMaxNumSteps(I->mem, I->o.max_steps)) < 0 ||
		    (flag = ERKStepSetTableNum(I->mem, o->erk_table >= 0 ? (ARKODE_ERKTableID)o->erk_table
		                                                        : ARKODE_FEHLBERG_13_7_8)) < 0) {
			fail(I, e, "ERKStep setup", flag);
			goto out;
		}
		if (o->h_max > 0 && (flag = ERKStepSetMaxStep(I->mem, o->h_max)) < 0) {
			fail(I, e, "ERKStepSetMaxStep", flag);
			goto out;
		}
	} else {
		int adams = o->method == DL_CVODE_ADAMS;
		I->mem = CVodeCreate(adams ? CV_ADAMS : CV_BDF, I->ctx);
		if (!I->mem)
			goto nomem;
		if ((flag = CVodeSetErrHandlerFn(I->mem, err_bridge, I)) < 0 ||
		    (flag = CVodeInit(I->mem, rhs_bridge, t0, I->y)) < 0 ||
		    (flag = CVodeSetUserData(I->mem, I)) < 0 ||
		    (flag = CVodeSStolerances(I->mem, o->rtol, o->atol)) < 0 ||
		    (flag = CVodeSetMaxNumSteps(I->mem, I->o.max_steps)) < 0) {
			fail(I, e, "CVode setup", flag);
			goto out;
		}
		if (o->h_max > 0 && (flag = CVodeSetMaxStep(I->mem, o->h_max)) < 0) {
			fail(I, e, "CVodeSetMaxStep", flag);
			goto out;
		}
		if (o->max_order > 0 && (flag = CVodeSetMaxOrd(I->mem, o->max_order)) < 0) {
			fail(I, e, "CVodeSetMaxOrd", flag);
			goto out;
		}
		if (adams) {
			I->NLS = SUNNonlinSol_FixedPoint(I->y, 0, I->ctx);
			if (!I->NLS)
				goto nomem;
			if ((flag = CVodeSetNonlinearSolver(I->mem, I->NLS)) < 0) {
				fail(I, e, "CVodeSetNonlinearSolver", flag);
				goto out;
			}
		} else {
			I->A = SUNDenseMatrix(n, n, I->ctx);
			I->LS = I->A ? SUNLinSol_Dense(I->y, I->A, I->ctx) : NULL;
			if (!I->LS)
				goto nomem;
			if ((flag = CVodeSetLinearSolver(I->mem, I->LS, I->A)) < 0) {
				fail(I, e, "CVodeSetLinearSolver", flag);
				goto out;
			}
		}
	}
	return I;
nomem:
	dl_err_set(e, DL_ENOMEM, "out of memory creating the integrator");
out:
	dl_integ_free(I);
	return NULL;
}

int dl_integ_reinit(dl_integ *I, double t0, const double *y0, dl_err *e)
{
	int flag;
	memcpy(N_VGetArrayPointer(I->y), y0, I->n * sizeof *y0);
	I->t = t0;
	if (I->o.method == DL_ARKODE_ERK)
		flag = ERKStepReInit(I->mem, rhs_bridge, t0, I->y);
	else
		flag = CVodeReInit(I->mem, t0, I->y);
	return flag < 0 ? fail(I, e, "ReInit", flag) : DL_OK;
}

static const char *explain(dl_integ_method m, int flag)
{
	if (m == DL_ARKODE_ERK) {
		switch (flag) {
		case ARK_TOO_MUCH_WORK: return "too many steps before the next output (raise --max-steps or loosen --rtol)";
		case ARK_TOO_MUCH_ACC: return "the tolerances asked for are below machine precision";
		case ARK_ERR_FAILURE: return "repeated error-test failures (step size went to the minimum)";
		case ARK_RHSFUNC_FAIL: return "the right-hand side failed (state left the model's domain)";
		case ARK_UNREC_RHSFUNC_ERR: return "the right-hand side failed repeatedly";
		default: return "integrator failure";
		}
	}
	switch (flag) {
	case CV_TOO_MUCH_WORK: return "too many steps before the next output (raise --max-steps or loosen --rtol)";
	case CV_TOO_MUCH_ACC: return "the tolerances asked for are below machine precision";
	case CV_ERR_FAILURE: return "repeated error-test failures (step size went to the minimum)";
	case CV_CONV_FAILURE: return "repeated corrector convergence failures (try --method cvode-bdf)";
	case CV_RHSFUNC_FAIL: return "the right-hand side failed (state left the model's domain)";
	case CV_REPTD_RHSFUNC_ERR: return "the right-hand side failed repeatedly";
	case CV_UNREC_RHSFUNC_ERR: return "the right-hand side failed unrecoverably";
	default: return "integrator failure";
	}
}

/* Advance towards tout (exactly to it when exact).  *troot receives the
 * time reached: tout, or the zero of a switching function where the
 * integrator stopped (then *hit = 1 and y is the state there). */
static int advance(dl_integ *I, double tout, double *y, int exact, double *treached, int *hit, dl_err *e)
{
	realtype tret = I->t;
	int flag;

	I->why[0] = '\0';
	if (hit)
		*hit = 0;
	if (I->o.method == DL_ARKODE_ERK) {
		if (exact && (flag = ERKStepSetStopTime(I->mem, tout)) < 0)
			return fail(I, e, "ERKStepSetStopTime", flag);
		flag = ERKStepEvolve(I->mem, tout, I->y, &tret, ARK_NORMAL);
	} else {
		if (exact && (flag = CVodeSetStopTime(I->mem, tout)) < 0)
			return fail(I, e, "CVodeSetStopTime", flag);
		flag = CVode(I->mem, tout, I->y, &tret, CV_NORMAL);
	}
	if (flag < 0) {
		double tnow = dl_integ_time(I);
		return dl_err_set(e, DL_ENUM, "integrator (%s) failed at t = %.9g s on the way to %.9g s: %s (flag %d; "
		                  "%ld right-hand-side calls refused their state)%s%s",
		                  dl_integ_method_name(I->o.method), tnow, tout, explain(I->o.method, flag), flag,
		                  I->nfailed_rhs, I->why[0] ? "; " : "", I->why);
	}
	if (hit && (flag == CV_ROOT_RETURN || flag == ARK_ROOT_RETURN))
		*hit = 1;
	I->t = tret;
	if (treached)
		*treached = tret;
	memcpy(y, N_VGetArrayPointer(I->y), I->n * sizeof *y);
	return DL_OK;
}

int dl_integ_to(dl_integ *I, double tout, double *y, dl_err *e) { return advance(I, tout, y, 0, NULL, NULL, e); }
int dl_integ_to_exact(dl_integ *I, double tout, double *y, dl_err *e)
{
	return advance(I, tout, y, 1, NULL, NULL, e);
}

int dl_integ_set_roots(dl_integ *I, int nroots, dl_root_fn g, dl_err *e)
{
	int flag;
	if (nroots < 0 || nroots > DL_INTEG_MAX_ROOTS)
		return dl_err_set(e, DL_EUSAGE, "%d switching functions: at most %d", nroots, DL_INTEG_MAX_ROOTS);
	I->g = g;
	I->nroots = g ? nroots : 0;
	if (I->o.method == DL_ARKODE_ERK)
		flag = ERKStepRootInit(I->mem, I->nroots, I->nroots ? root_bridge : NULL);
	else
		flag = CVodeRootInit(I->mem, I->nroots, I->nroots ? root_bridge : NULL);
	if (flag < 0)
		return fail(I, e, "RootInit", flag);
	/* a surface the state starts on (a limit active at t = 0) is not news */
	if (I->nroots)
		flag = I->o.method == DL_ARKODE_ERK ? ERKStepSetNoInactiveRootWarn(I->mem) : CVodeSetNoInactiveRootWarn(I->mem);
	return flag < 0 ? fail(I, e, "SetNoInactiveRootWarn", flag) : DL_OK;
}

int dl_integ_to_event(dl_integ *I, double tout, double *t, double *y, int *dir, dl_err *e)
{
	int hit, code, found[DL_INTEG_MAX_ROOTS] = {0};
	if ((code = advance(I, tout, y, 0, t, &hit, e)) != DL_OK)
		return code;
	if (!hit) {
		/* reached tout: the state there, not the integrator's step end */
		*t = tout;
		if (dir)
			memset(dir, 0, I->nroots * sizeof *dir);
		return DL_OK;
	}
	if (I->o.method == DL_ARKODE_ERK)
		ERKStepGetRootInfo(I->mem, found);
	else
		CVodeGetRootInfo(I->mem, found);
	if (dir)
		memcpy(dir, found, I->nroots * sizeof *dir);
	return DL_INTEG_ROOT;
}

int dl_integ_set_stop(dl_integ *I, double tstop, dl_err *e)
{
	int flag = I->o.method == DL_ARKODE_ERK ? ERKStepSetStopTime(I->mem, tstop) : CVodeSetStopTime(I->mem, tstop);
	return flag < 0 ? fail(I, e, "SetStopTime", flag) : DL_OK;
}

double dl_integ_time(const dl_integ *I)
{
	realtype t = I->t;
	if (I->o.method == DL_ARKODE_ERK)
		ERKStepGetCurrentTime(I->mem, &t);
	else
		CVodeGetCurrentTime(I->mem, &t);
	return t;
}

void dl_integ_get_stats(const dl_integ *I, dl_integ_stats *s)
{
	long v = 0;
	realtype h = 0;
	memset(s, 0, sizeof *s);
	if (I->o.method == DL_ARKODE_ERK) {
		ERKStepGetNumSteps(I->mem, &s->steps);
		ERKStepGetNumRhsEvals(I->mem, &s->rhs_evals);
		ERKStepGetNumErrTestFails(I->mem, &s->err_fails);
		ERKStepGetLastStep(I->mem, &h);
	} else {
		CVodeGetNumSteps(I->mem, &s->steps);
		CVodeGetNumRhsEvals(I->mem, &s->rhs_evals);
		CVodeGetNumErrTestFails(I->mem, &s->err_fails);
		CVodeGetNumNonlinSolvConvFails(I->mem, &s->nonlin_fails);
		if (I->o.method == DL_CVODE_BDF) {
			CVodeGetNumJacEvals(I->mem, &s->jac_evals);
			CVodeGetNumLinRhsEvals(I->mem, &v);  /* difference-quotient Jacobian columns */
			s->rhs_evals += v;
		}
		CVodeGetLastStep(I->mem, &h);
	}
	s->h_last = h;
}

void dl_integ_free(dl_integ *I)
{
	if (!I)
		return;
	if (I->mem) {
		if (I->o.method == DL_ARKODE_ERK)
			ERKStepFree(&I->mem);
		else
			CVodeFree(&I->mem);
	}
	if (I->NLS)
		SUNNonlinSolFree(I->NLS);
	if (I->LS)
		SUNLinSolFree(I->LS);
	if (I->A)
		SUNMatDestroy(I->A);
	if (I->y)
		N_VDestroy(I->y);
	if (I->ctx)
		SUNContext_Free(&I->ctx);
	free(I);
}
