# mk/critv.mk: the critical voltage and the critical torque (issue 8 item 5,
# last bullet; docs/drives.md "Critical voltage and torque"): the smallest
# constant supply voltage of the Table 7.1 motor (drive dc) and the smallest
# constant drive torque T0 (drive torque, Tm = T0 - T_Lc) for which a
# spin-up from rest passes the resonance, for supercritical delta0 = 15, 25,
# 35 deg and subcritical 15, 25 deg, by the orbit method and by bisection on
# simulated spin-ups (horizon CRITV_T_END, started around the orbit answer).
# One make job per case, quantity and method: `make -j2 table-critv`.
CRITV_DIR   := $(OUT)/critv
CRITV_TABLE := $(CRITV_DIR)/table.txt
CRITV_CASES := supercritical:15 supercritical:25 supercritical:35 subcritical:15 subcritical:25
CRITV_FOR   := voltage torque
CRITV_METH  := orbit bisect
# 250 s: the seed's constant-voltage runs (docs/drives.md); a passage near the
# threshold comes within seconds under the motor's stiff line, a capture runs
# the whole horizon.
CRITV_T_END ?= 250
CRITV_ARGS_orbit   :=
CRITV_ARGS_bisect   = --t-end $(CRITV_T_END) --bracket-from-orbit
CRITV_ARGS_voltage := --tol 0.5
CRITV_ARGS_torque  := --tol 1
CRITV_FLAGS ?=

# $1 set, $2 delta0 [deg], $3 quantity, $4 method
define critv_job
$(CRITV_DIR)/$1-d$2-$3-$4.txt: $(BUILD)/bin/critical-angle datasets/params/$1.par
	@mkdir -p $$(@D)
	$(BUILD)/bin/critical-angle --method $4 --for $3 -p datasets/params/$1.par --set delta0_deg=$2 \
	    --case $1-d$2 $(CRITV_ARGS_$3) $(CRITV_ARGS_$4) $(CRITV_FLAGS) --timings -o $$@
CRITV_JOBS += $(CRITV_DIR)/$1-d$2-$3-$4.txt
endef
$(foreach c,$(CRITV_CASES),$(foreach q,$(CRITV_FOR),$(foreach m,$(CRITV_METH),\
  $(eval $(call critv_job,$(word 1,$(subst :, ,$c)),$(word 2,$(subst :, ,$c)),$q,$m)))))

$(CRITV_TABLE): $(CRITV_JOBS) scripts/critv-table
	scripts/critv-table $(CRITV_JOBS) > $@

table-critv: $(CRITV_TABLE)
tables: table-critv
.PHONY: table-critv
