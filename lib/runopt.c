/* runopt.c: see runopt.h. */
#include "runopt.h"

#include <math.h>
#include <stdio.h>
#include <limits.h>
#include <string.h>

#include "cli.h"

void dl_runopt_default(dl_runopt *r)
{
	memset(r, 0, sizeof *r);
	dl_sim_opts_default(&r->sim);
	r->torque = 31.168;
	r->compensate = 1;
	r->drive_def = &dl_drive_defs[DL_DRIVE_TORQUE];
	r->ref_accel = 2;
	r->ref_max = INFINITY;
}

int dl_runopt_option(dl_runopt *r, int c, const char *arg, dl_err *e)
{
	double v;
	long l;

	switch (c) {
	case DL_OPT_TORQUE:
		if (dl_cli_double("torque", arg, &r->torque, e) != 0)
			return -1;
		r->have_torque = 1;
		return 1;
	case DL_OPT_ACCEL:
		if (dl_cli_double("accel", arg, &r->accel, e) != 0)
			return -1;
		r->have_accel = 1;
		return 1;
	case DL_OPT_NOCOMP: r->compensate = 0; return 1;
	case DL_OPT_DELTA_INIT:
		if (dl_cli_double("delta-init-deg", arg, &v, e) != 0)
			return -1;
		if (!(fabs(v) < 90))
			return dl_err_set(e, DL_EUSAGE, "--delta-init-deg %s: must be within (-90, 90)", arg), -1;
		r->sim.delta_init = v * M_PI / 180;
		return 1;
	case DL_OPT_TWIST_INIT:
		if (dl_cli_double("twist-init-deg", arg, &v, e) != 0)
			return -1;
		r->sim.twist_init = v * M_PI / 180;
		return 1;
	case DL_OPT_SPEED_INIT:
		r->have_speed_init = 1;
		return dl_cli_double("speed-init", arg, &r->sim.speed_init, e) == 0 ? 1 : -1;
	case DL_OPT_REF_START:
		r->have_ref = 1;
		return dl_cli_positive("ref-start", arg, &r->ref_start, 0, e) == 0 ? 1 : -1;
	case DL_OPT_TEND:
		r->have_tend = 1;
		return dl_cli_positive("t-end", arg, &r->sim.t_end, 1, e) == 0 ? 1 : -1;
	case DL_OPT_RATE: return dl_cli_positive("rate", arg, &r->sim.rate, 1, e) == 0 ? 1 : -1;
	case DL_OPT_RTOL:
		if (dl_cli_double("rtol", arg, &r->sim.integ.rtol, e) != 0)
			return -1;
		if (!(r->sim.integ.rtol >= DL_RTOL_MIN && r->sim.integ.rtol < 1))
			return dl_err_set(e, DL_EUSAGE, "--rtol %s: must be in [%g, 1)", arg, DL_RTOL_MIN), -1;
		return 1;
	case DL_OPT_ATOL: return dl_cli_positive("atol", arg, &r->sim.integ.atol, 1, e) == 0 ? 1 : -1;
	case DL_OPT_MAXSTEPS:
		if (dl_cli_long("max-steps", arg, 1, LONG_MAX, &l, e) != 0)
			return -1;
		r->sim.integ.max_steps = l;
		return 1;
	case DL_OPT_MAXORDER: return dl_cli_int("max-order", arg, 1, 12, &r->sim.integ.max_order, e) == 0 ? 1 : -1;
	case DL_OPT_METHOD:
	case DL_OPT_INTEGRATOR:
		if (dl_integ_method_parse(arg, &r->sim.integ.method) != 0)
			return dl_err_set(e, DL_EUSAGE, "--%s %s: use cvode-adams, cvode-bdf or arkode-erk",
			                  c == DL_OPT_METHOD ? "method" : "integrator", arg), -1;
		return 1;
	case DL_OPT_DRIVE:
		if (!(r->drive_def = dl_drive_find(arg)))
			return dl_err_set(e, DL_EUSAGE, "--drive %s: unknown drive (%s)", arg, dl_drive_names()), -1;
		return 1;
	case DL_OPT_VOLTAGE:
		r->have_voltage = 1;
		return dl_cli_double("voltage", arg, &r->voltage, e) == 0 ? 1 : -1;
	case DL_OPT_REF_ACCEL:
		r->have_ref = 1;
		return dl_cli_positive("ref-accel", arg, &r->ref_accel, 0, e) == 0 ? 1 : -1;
	case DL_OPT_REF_MAX:
		r->have_ref = 1;
		return dl_cli_positive("ref-max", arg, &r->ref_max, 0, e) == 0 ? 1 : -1;
	case DL_OPT_DESIGN: r->design = arg; return 1;
	case DL_OPT_END: {
		int id;
		if (!r->drive_def)
			return 1;  /* --drive was refused (and reported): nothing to check across */
		id = r->drive_def->id;
		if (id != DL_DRIVE_TORQUE && (r->have_torque || r->have_accel || !r->compensate))
			return dl_err_set(e, DL_EUSAGE, "--torque, --accel and --no-compensation go with --drive torque, not "
			                  "--drive %s", r->drive_def->name), -1;
		if (r->have_voltage && id != DL_DRIVE_DC)
			return dl_err_set(e, DL_EUSAGE, "--voltage goes with --drive dc, not --drive %s", r->drive_def->name), -1;
		if (id == DL_DRIVE_DC && !r->have_voltage)
			return dl_err_set(e, DL_EUSAGE, "--drive dc needs --voltage V"), -1;
		if (r->have_ref && r->drive_def && !r->drive_def->pid && !r->drive_def->smc)
			return dl_err_set(e, DL_EUSAGE, "--ref-accel and --ref-max go with a controller (--drive pid, pid-dc, "
			                  "smc, smc-dc), not --drive %s", r->drive_def->name), -1;
		if (r->design && r->drive_def && !r->drive_def->smc)
			return dl_err_set(e, DL_EUSAGE, "--design goes with --drive smc or smc-dc, not --drive %s",
			                  r->drive_def->name), -1;
		if (!r->have_speed_init)
			r->sim.speed_init = r->ref_start;  /* start on the reference */
		if (!r->design && r->drive_def && r->drive_def->smc)
			return dl_err_set(e, DL_EUSAGE, "--drive %s needs --design FILE (from smc-design)", r->drive_def->name), -1;
	}
		if (r->sim.integ.max_order > (r->sim.integ.method == DL_CVODE_BDF ? 5 : 12) ||
		    (r->sim.integ.max_order && r->sim.integ.method == DL_ARKODE_ERK))
			return dl_err_set(e, DL_EUSAGE, "--max-order %d: %s", r->sim.integ.max_order,
			                  r->sim.integ.method == DL_ARKODE_ERK ? "arkode-erk's order is its table's, not capped"
			                                                       : "cvode-bdf's orders are 1..5"), -1;
		if (r->have_torque && r->have_accel)
			return dl_err_set(e, DL_EUSAGE, "--torque and --accel exclude each other"), -1;
		if (!r->have_accel)
			r->have_torque = 1;
		if (r->sim.t_end * r->sim.rate > DL_RUNOPT_MAX_SAMPLES)
			return dl_err_set(e, DL_EUSAGE, "--t-end times --rate is over %g samples", DL_RUNOPT_MAX_SAMPLES), -1;
		return 1;
	default: return 0;
	}
}

int dl_runopt_setup(dl_runopt *r, dl_setup *s, dl_params *p, dl_model *m, dl_err *e)
{
	int code;
	s->drive = r->drive_def;
	if ((code = dl_setup_model(s, p, m, e)) != DL_OK)
		return code;
	r->sim.Tm = dl_runopt_torque(r, m);
	if ((code = dl_drive_init(&r->drive, r->drive_def, p, m, r->sim.Tm, r->voltage, r->ref_accel, r->ref_max, e)) !=
	    DL_OK)
		return code;
	r->sim.drive = &r->drive;
	r->drive.ref_start = r->ref_start;
	if (r->design) {
		/* the design holds for the model and the drive it was made on: the
		 * supply limit Vmax is the run's, not the linear model's */
		static const char *const skip[] = {"Vmax", NULL};
		dl_smc_law law;
		dl_reader *h;
		if ((code = dl_smc_law_read(r->design, &law, &h, e)) != DL_OK)
			return code;
		if ((code = dl_drive_set_law(&r->drive, &law, r->design, e)) == DL_OK && strcmp(law.model, m->def->name) != 0)
			code = dl_err_set(e, DL_EDATA, "%s: a design for the %s model, this run's is %s", r->design, law.model,
			                  m->def->name);
		if (code == DL_OK)
			code = dl_smc_params_match(h, p, skip, e);
		dl_reader_free(h);
		if (code != DL_OK)
			return code;
	}
	return DL_OK;
}

double dl_runopt_torque(const dl_runopt *r, const dl_model *m)
{
	return dl_sim_torque(m, r->have_torque, r->torque, r->accel, r->compensate);
}

void dl_runopt_header(dl_writer *w, const dl_runopt *r, const dl_model *m)
{
	if (r->drive_def->id != DL_DRIVE_TORQUE) {
		dl_drive_header(w, &r->drive);
		goto integ;
	}
	if (r->have_accel)
		dl_writer_meta_double(w, "accel", r->accel);
	else if (isnan(r->torque))
		dl_writer_meta(w, "torque", "%s", "not fixed: the quantity sought T0 (critical-angle --for torque)");
	else
		dl_writer_meta_double(w, "torque", r->torque);
	dl_writer_meta(w, "compensation", "%s", r->compensate ? "seed eq. 3.6: Tm = T0 - T_Lc" : "none");
	if (!isnan(r->torque) || r->have_accel)
		dl_writer_meta_double(w, "Tm", dl_runopt_torque(r, m));
integ:
	dl_writer_meta(w, "integrator", "%s", dl_integ_method_name(r->sim.integ.method));
	dl_writer_meta_double(w, "rtol", r->sim.integ.rtol);
	dl_writer_meta_double(w, "atol", r->sim.integ.atol);
	if (r->sim.integ.max_order)
		dl_writer_meta(w, "max_order", "%d", r->sim.integ.max_order);
	dl_writer_meta_double(w, "max_steps", (double)(r->sim.integ.max_steps > 0 ? r->sim.integ.max_steps
	                                                                         : DL_INTEG_MAX_STEPS));
	dl_writer_meta_double(w, "t_end", r->sim.t_end);
	dl_writer_meta_double(w, "rate", r->sim.rate);
	dl_writer_meta_double(w, "delta_init", isnan(r->sim.delta_init) ? m->p.delta0 : r->sim.delta_init);
	dl_writer_meta_double(w, "twist_init", isnan(r->sim.twist_init) ? m->p.twist0 : r->sim.twist_init);
	dl_writer_meta_double(w, "speed_init", r->sim.speed_init);
}
