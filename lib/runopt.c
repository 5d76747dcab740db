/* runopt.c: see runopt.h. */
#include "runopt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "num.h"

void dl_runopt_default(dl_runopt *r)
{
	memset(r, 0, sizeof *r);
	dl_sim_opts_default(&r->sim);
	r->torque = 31.168;
	r->compensate = 1;
}

int dl_runopt_option(dl_runopt *r, int c, const char *arg, const char *prog, int *bad)
{
	double v;
	long l;

	switch (c) {
	case DL_OPT_TORQUE:
		if (dl_cli_double(prog, "torque", arg, &r->torque, bad) == 0)
			r->have_torque = 1;
		return 1;
	case DL_OPT_ACCEL:
		if (dl_cli_double(prog, "accel", arg, &r->accel, bad) == 0)
			r->have_accel = 1;
		return 1;
	case DL_OPT_NOCOMP: r->compensate = 0; return 1;
	case DL_OPT_TWIST_INIT:
		if (dl_cli_double(prog, "twist-init-deg", arg, &v, bad) == 0)
			r->sim.twist_init = v * M_PI / 180;
		return 1;
	case DL_OPT_SPEED_INIT: dl_cli_double(prog, "speed-init", arg, &r->sim.speed_init, bad); return 1;
	case DL_OPT_TEND:
		dl_cli_positive(prog, "t-end", arg, &r->sim.t_end, 1, bad);
		r->have_tend = 1;
		return 1;
	case DL_OPT_RATE: dl_cli_positive(prog, "rate", arg, &r->sim.rate, 1, bad); return 1;
	case DL_OPT_RTOL:
		if (dl_cli_double(prog, "rtol", arg, &r->sim.integ.rtol, bad) == 0 &&
		    !(r->sim.integ.rtol >= 1e-15 && r->sim.integ.rtol < 1))
			fprintf(stderr, "%s: --rtol %s: must be in [1e-15, 1)\n", prog, arg), (*bad)++;
		return 1;
	case DL_OPT_ATOL: dl_cli_positive(prog, "atol", arg, &r->sim.integ.atol, 1, bad); return 1;
	case DL_OPT_MAXSTEPS:
		if (dl_parse_long(arg, &l) != 0 || l < 1)
			fprintf(stderr, "%s: --max-steps %s: must be a positive integer\n", prog, arg), (*bad)++;
		else
			r->sim.integ.max_steps = l;
		return 1;
	case DL_OPT_METHOD:
	case DL_OPT_INTEGRATOR:
		if (dl_integ_method_parse(arg, &r->sim.integ.method) != 0)
			fprintf(stderr, "%s: --%s %s: use cvode-adams, cvode-bdf or arkode-erk\n", prog,
			        c == DL_OPT_METHOD ? "method" : "integrator", arg),
				(*bad)++;
		return 1;
	default: return 0;
	}
}

void dl_runopt_finish(dl_runopt *r, const char *prog, int *bad)
{
	if (r->have_torque && r->have_accel)
		fprintf(stderr, "%s: --torque and --accel exclude each other\n", prog), (*bad)++;
	if (!r->have_accel)
		r->have_torque = 1;
}

double dl_runopt_torque(const dl_runopt *r, const dl_model *m)
{
	return dl_sim_torque(m, r->have_torque, r->torque, r->accel, r->compensate);
}

void dl_runopt_header(dl_writer *w, const dl_runopt *r, const dl_model *m)
{
	if (r->have_accel)
		dl_writer_meta_double(w, "accel", r->accel);
	else
		dl_writer_meta_double(w, "torque", r->torque);
	dl_writer_meta(w, "compensation", "%s", r->compensate ? "seed eq. 3.6: Tm = T0 - T_Lc" : "none");
	dl_writer_meta_double(w, "Tm", dl_runopt_torque(r, m));
	dl_writer_meta(w, "integrator", "%s", dl_integ_method_name(r->sim.integ.method));
	dl_writer_meta_double(w, "rtol", r->sim.integ.rtol);
	dl_writer_meta_double(w, "atol", r->sim.integ.atol);
}
