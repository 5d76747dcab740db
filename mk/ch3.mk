# mk/ch3.mk: seed chapter 3 time responses (Figs. 3.2-3.26, 3.47-3.60) and
# the speed comparisons (Figs. 3.11, 3.21).  Each simulation is one make job
# (scripts/run-case decodes the file name), so `make -j2 figures-ch3` runs
# them in parallel; each figure depends only on its run.  RUN, FIG, GP,
# field, twodof: mk/common.mk.

# figure number : run name : title
CH3_FIGS := \
 3.02:super-3dof-d10 3.03:super-3dof-d11 3.04:super-3dof-d13 3.05:super-3dof-d15 \
 3.06:super-3dof-d20 3.07:super-3dof-d25 3.08:super-3dof-d30 3.09:super-3dof-d35 \
 3.10:super-3dof-d40 \
 3.12:sub-3dof-d10 3.13:sub-3dof-d12 3.14:sub-3dof-d13 3.15:sub-3dof-d15 \
 3.16:sub-3dof-d20 3.17:sub-3dof-d25 3.18:sub-3dof-d30 3.19:sub-3dof-d35 \
 3.20:sub-3dof-d40 \
 3.22:super-3dof-d10-p5 3.23:super-3dof-d10-p10 3.24:super-3dof-d10-p10-i12 \
 3.25:super-3dof-d10-p12 \
 3.47:super-2dof-d10 3.48:super-2dof-d15 3.49:super-2dof-d20 3.50:super-2dof-d25 \
 3.51:super-2dof-d30 3.52:super-2dof-d35 3.53:super-2dof-d40 \
 3.54:sub-2dof-d10 3.55:sub-2dof-d15 3.56:sub-2dof-d20 3.57:sub-2dof-d25 \
 3.58:sub-2dof-d30 3.59:sub-2dof-d35 3.60:sub-2dof-d40

fig_num = $(call field,$1,1)
fig_run = $(call field,$1,2)

$(RUN)/%.txt: $(BUILD)/bin/simulate scripts/run-case $(PARS)
	BIN=$(BUILD)/bin scripts/run-case $@

define ch3_fig
$(FIG)/fig-$(call fig_num,$1).png: $(RUN)/$(call fig_run,$1).txt plots/timeresp.gp
	@mkdir -p $(FIG)
	$(GP) -e "in='$$<'; out='$$@'; twodof=$(call twodof,$(call fig_run,$1)); ttl='Fig. $(call fig_num,$1): $(call fig_run,$1)'" plots/timeresp.gp
CH3_PNG += $(FIG)/fig-$(call fig_num,$1).png
endef
$(foreach f,$(CH3_FIGS),$(eval $(call ch3_fig,$f)))

# speed comparisons over delta0 = 10..40
CMP_D := 10 15 20 25 30 35 40
$(FIG)/fig-3.11.png: $(foreach d,$(CMP_D),$(RUN)/super-3dof-d$d.txt) plots/speedcmp.gp
	@mkdir -p $(FIG)
	$(GP) -e "pre='$(RUN)/super-3dof-d'; ds='$(CMP_D)'; out='$@'; ttl='Fig. 3.11: supercritical, 3-DOF'" plots/speedcmp.gp
$(FIG)/fig-3.21.png: $(foreach d,$(CMP_D),$(RUN)/sub-3dof-d$d.txt) plots/speedcmp.gp
	@mkdir -p $(FIG)
	$(GP) -e "pre='$(RUN)/sub-3dof-d'; ds='$(CMP_D)'; out='$@'; ttl='Fig. 3.21: subcritical, 3-DOF'" plots/speedcmp.gp
$(FIG)/fig-3.26.png: $(RUN)/super-3dof-d10-p10.txt $(RUN)/super-3dof-d10-p12.txt plots/speedcmp.gp
	@mkdir -p $(FIG)
	$(GP) -e "pre='$(RUN)/super-3dof-d10-p'; ds='10 12'; out='$@'; ttl='Fig. 3.26: delta0 = 10 deg, phi0 = 10 and 12 deg'" plots/speedcmp.gp
CH3_PNG += $(FIG)/fig-3.11.png $(FIG)/fig-3.21.png $(FIG)/fig-3.26.png

figures-ch3: $(CH3_PNG)
figures: figures-ch3

# The two readings of the seed's drive torque (docs/model.md section 4):
# the seed's number 31.168 N m, and a torque computed from the target
# acceleration a = 2 rad/s^2 on the rigid driveline (4.88 N m).
READ_RUNS := $(foreach c,super sub,$(foreach d,10 15,$(RUN)/$c-3dof-d$d.txt $(RUN)/$c-3dof-d$d-a2.txt))
$(TABLES)/torque-readings.txt: $(READ_RUNS) scripts/torque-readings
	@mkdir -p $(@D)
	scripts/torque-readings $(READ_RUNS) > $@
tables: $(TABLES)/torque-readings.txt
.PHONY: figures-ch3

# passage or capture, final and largest output speed, for every chapter 3 run
# the constant-load runs of Figs. 3.22-3.25 repeated on the subcritical set
CH3_EXTRA := sub-3dof-d10-p5 sub-3dof-d10-p10 sub-3dof-d10-p12
$(TABLES)/ch3-runs.txt: $(foreach f,$(CH3_FIGS),$(RUN)/$(call fig_run,$f).txt) $(CH3_EXTRA:%=$(RUN)/%.txt) scripts/torque-readings
	@mkdir -p $(@D)
	scripts/torque-readings $(filter %.txt,$^) > $@
tables: $(TABLES)/ch3-runs.txt
tables-ch3: $(TABLES)/torque-readings.txt $(TABLES)/ch3-runs.txt
.PHONY: tables-ch3
