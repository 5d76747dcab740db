# mk/smc.mk: the sliding-mode / LQR experiments of seed chapters 6.3 and
# 7.5-7.6 (docs/smc.md): Figs. 6.6-6.9, 7.10, 7.11, 7.13-7.15, the
# comparison table and the smallest supply limit Vmax per controller.
# Every run, design and bisection is one make job (make -j2 figures-smc
# tables-smc runs them in parallel).
#
# Choices (docs/smc.md says why): designs at 300 rad/s (supercritical) and
# 200 rad/s (subcritical), bounds and Floquet check over 20..420 and
# 20..260 rad/s; the reference ramp 2 rad/s^2 from 0 to the horizon (215 s
# supercritical, 135 s subcritical: the reference ends 2 % above 1.05
# res_speed); output at 200 Hz, rtol 1e-7 (the SMC runs with BDF: the
# layer's gain k/eps, ~3e4 1/s, is the stiffest mode; Adams takes 4x the
# time for the same numbers); the voltage-limited runs at
# Vmax = SMC_V_case_deg; PID II with Kp2 = SMC_KP2 on e2 = delta0 - delta.
SMC     := $(OUT)/smc
SMC_BIN := $(BUILD)/bin
SMC_PAR_super := $(PAR_super)
SMC_PAR_sub   := $(PAR_sub)
SMC_W_super   := --omega 300
SMC_W_sub     := --omega 200
SMC_RANGE_super := --omega-range 20:420 --omega-points 5
SMC_RANGE_sub   := --omega-range 20:260 --omega-points 5
SMC_T_super := 215
SMC_T_sub   := 135
# the constant voltage follows no ramp: from rest the motor meets the
# resonance within seconds, and once through it only runs away (thousands of
# rad/s, each second costlier than the last)
SMC_T_dc    := 40
# the supply limit of the voltage runs, per case: between the smallest
# Vmax of smc-dc (and of the constant voltage) and that of pid-dc
# ($(TABLES)/smc-vmin.txt), so that the figures show where they differ
SMC_V_super_25 := 100
SMC_V_super_35 := 320
SMC_V_sub_25   := 100
SMC_KP2 := 1e4
SMC_SIM := --rate 200 --rtol 1e-7 --digits 9
SMC_TOOLS := $(SMC_BIN)/linearize $(SMC_BIN)/fourier-approx $(SMC_BIN)/smc-design

# designs: $(SMC)/design-{torque,dc}-{super,sub}-dNN.txt
define smc_design
$(SMC)/design-$1-$2-d$3.txt: $(SMC_TOOLS) $(SMC_PAR_$2)
	@mkdir -p $$(@D)
	$(SMC_BIN)/linearize -p $(SMC_PAR_$2) --set delta0_deg=$3 $(SMC_W_$2) --drive $1 | $(SMC_BIN)/fourier-approx -n 16 \
	  | $(SMC_BIN)/smc-design $(SMC_RANGE_$2) > $$@
endef
$(foreach c,super-15 super-35,$(eval $(call smc_design,torque,$(word 1,$(subst -, ,$c)),$(word 2,$(subst -, ,$c)))))
$(foreach c,super-25 super-35 sub-25,$(eval $(call smc_design,dc,$(word 1,$(subst -, ,$c)),$(word 2,$(subst -, ,$c)))))

# runs: $(SMC)/run-TAG-CASE-dNN.txt; the drive options of each tag
smc_opts_smc    = --drive smc --design $(SMC)/design-torque-$1-d$2.txt --method cvode-bdf
smc_opts_pid    = --drive pid
smc_opts_pid2   = --drive pid --set Kp2=$(SMC_KP2)
smc_opts_smcdc  = --drive smc-dc --design $(SMC)/design-dc-$1-d$2.txt --set Vmax=$(SMC_V_$1_$2) --method cvode-bdf
smc_opts_piddc  = --drive pid-dc --set Vmax=$(SMC_V_$1_$2)
smc_opts_pid2dc = --drive pid-dc --set Vmax=$(SMC_V_$1_$2) --set Kp2=$(SMC_KP2)
smc_opts_dc     = --drive dc --voltage $(SMC_V_$1_$2) --set Vmax=$(SMC_V_$1_$2)
smc_deps_smc    = $(SMC)/design-torque-$1-d$2.txt
smc_deps_smcdc  = $(SMC)/design-dc-$1-d$2.txt
define smc_run
$(SMC)/run-$1-$2-d$3.txt: $(SMC_BIN)/simulate $(SMC_PAR_$2) $(call smc_deps_$1,$2,$3)
	@mkdir -p $$(@D)
	$(SMC_BIN)/simulate -p $(SMC_PAR_$2) --set delta0_deg=$3 $(call smc_opts_$1,$2,$3) --t-end $(if $(filter dc,$1),$(SMC_T_dc),$(SMC_T_$2)) $(SMC_SIM) > $$@
SMC_RUNS += $(SMC)/run-$1-$2-d$3.txt
endef
SMC_RUN_LIST := smc:super:15 smc:super:35 pid:super:15 pid:super:35 pid2:super:35 \
 $(foreach t,dc piddc pid2dc smcdc,$(t):super:25 $(t):super:35 $(t):sub:25)
$(foreach r,$(SMC_RUN_LIST),$(eval $(call smc_run,$(word 1,$(subst :, ,$r)),$(word 2,$(subst :, ,$r)),$(word 3,$(subst :, ,$r)))))

# figures
SMC_FIG := $(FIG)
$(SMC_FIG)/fig-6.06.png: $(SMC)/run-smc-super-d15.txt plots/timeresp.gp
$(SMC_FIG)/fig-6.07.png: $(SMC)/run-smc-super-d35.txt plots/timeresp.gp
$(SMC_FIG)/fig-7.10.png: $(SMC)/run-smcdc-super-d35.txt plots/timeresp.gp
$(SMC_FIG)/fig-7.13.png: $(SMC)/run-smcdc-super-d25.txt plots/timeresp.gp
$(SMC_FIG)/fig-6.06.png $(SMC_FIG)/fig-6.07.png $(SMC_FIG)/fig-7.10.png $(SMC_FIG)/fig-7.13.png:
	@mkdir -p $(@D)
	$(GP) -e "in='$<'; out='$@'; ttl='$(notdir $@): $(notdir $<)'" plots/timeresp.gp
# comparisons: first run (PID), second (SMC), second panel's column
define smc_cmp
$(SMC_FIG)/fig-$1.png: $(SMC)/run-$2.txt $(SMC)/run-$3.txt plots/smccmp.gp
	@mkdir -p $$(@D)
	$(GP) -e "a='$(SMC)/run-$2.txt'; b='$(SMC)/run-$3.txt'; na='$4'; nb='$5'; p2=$6; out='$$@'; ttl='Fig. $1: $2 vs $3'" plots/smccmp.gp
SMC_PNG += $(SMC_FIG)/fig-$1.png
endef
$(eval $(call smc_cmp,6.08,pid-super-d15,smc-super-d15,PID I,SMC/LQR,16))
$(eval $(call smc_cmp,6.09,pid-super-d35,smc-super-d35,PID I,SMC/LQR,16))
$(eval $(call smc_cmp,7.11,piddc-super-d35,smcdc-super-d35,PID I (V),SMC/LQR (V),21))
$(eval $(call smc_cmp,7.14,piddc-super-d25,smcdc-super-d25,PID I (V),SMC/LQR (V),21))
$(eval $(call smc_cmp,7.15,piddc-sub-d25,smcdc-sub-d25,PID I (V),SMC/LQR (V),21))
SMC_PNG += $(SMC_FIG)/fig-6.06.png $(SMC_FIG)/fig-6.07.png $(SMC_FIG)/fig-7.10.png $(SMC_FIG)/fig-7.13.png

# the comparison table: every run's verdict and numbers (scripts/smc-stats)
$(TABLES)/smc-compare.txt: $(SMC_RUNS) scripts/smc-stats
	@mkdir -p $(@D)
	{ echo "# tool = scripts/smc-stats"; echo "# passage: mean output speed over the last 5 s > 1.05 res_speed"; \
	  scripts/smc-stats -h; scripts/smc-stats $(SMC_RUNS); } > $@

# the smallest Vmax per controller at supercritical 25 and 35 deg (scripts/smc-vmin):
# bracket [SMC_VLO, SMC_VHI] V, bisected in log scale to a ratio SMC_VTOL
# (+-0.5 %: 9 trials a case)
SMC_VLO := 24
SMC_VHI := 960
SMC_VTOL := 1.01
define smc_vmin
$(SMC)/vmin-$1-d$2.txt: $(SMC_BIN)/simulate scripts/smc-vmin $(SMC_PAR_super) $(if $(filter smc-dc,$1),$(SMC)/design-dc-super-d$2.txt)
	@mkdir -p $$(@D)
	BIN=$(SMC_BIN) scripts/smc-vmin $1 $2 $(SMC_PAR_super) $(if $(filter smc-dc,$1),$(SMC)/design-dc-super-d$2.txt,-) \
	  $(SMC_VLO) $(SMC_VHI) $(SMC_VTOL) > $$@
SMC_VMIN += $(SMC)/vmin-$1-d$2.txt
endef
$(foreach d,dc pid-dc smc-dc,$(foreach a,25 35,$(eval $(call smc_vmin,$d,$a))))
$(TABLES)/smc-vmin.txt: $(SMC_VMIN)
	@mkdir -p $(@D)
	{ echo "# smallest supply limit Vmax: the answer lies in (vmin_lo, vmin_hi] (scripts/smc-vmin)"; \
	  echo "# columns: drive delta0[deg] vmin_lo[V] vmin_hi[V] trials"; \
	  for f in $(SMC_VMIN); do grep -v '^#' $$f; done; } > $@

figures-smc: $(SMC_PNG)
tables-smc: $(TABLES)/smc-compare.txt $(TABLES)/smc-vmin.txt
figures: figures-smc
tables: tables-smc
.PHONY: figures-smc tables-smc
