# mk/headline.mk: the embedded default case (README's first command).
# A supercritical 3-DOF spin-up under the seed's drive torque at two static
# misalignments, 5 deg and 15 deg: the first passes the torsional resonance,
# the second is captured below it (Sommerfeld effect).  Beside the
# simulations, the torque-speed characteristic of the periodic orbits at
# 15 deg predicts the captured speed independently, and the critical
# misalignment comes from its peak.  Writes out/headline/summary.txt and
# out/headline/speed.png, and prints the summary.  RUN, GP, PAR_super:
# mk/common.mk; the runs are mk/ch3.mk's.
HL := $(OUT)/headline
HL_RUNS := $(RUN)/super-3dof-d5.txt $(RUN)/super-3dof-d15.txt

$(HL)/runs.txt: $(HL_RUNS) scripts/torque-readings
	@mkdir -p $(@D)
	scripts/torque-readings $(HL_RUNS) > $@
$(HL)/torque-speed.txt: $(BUILD)/bin/sommerfeld $(PAR_super)
	@mkdir -p $(@D)
	$(BUILD)/bin/sommerfeld -p $(PAR_super) --set delta0_deg=15 --from 300 --to 420 --step 2 -o $@
$(HL)/critical.txt: $(BUILD)/bin/critical-angle $(PAR_super)
	@mkdir -p $(@D)
	$(BUILD)/bin/critical-angle --method orbit -p $(PAR_super) --lo-deg 8 --hi-deg 11 --tol-deg 0.1 -o $@
$(HL)/summary.txt: $(HL)/runs.txt $(HL)/torque-speed.txt $(HL)/critical.txt
	{ echo "Supercritical driveline (seed Table 3.1), 3-DOF, drive torque 31.168 N m"; \
	  echo; echo "Spin-ups (simulate, 80 s):"; \
	  awk '!/^#/ { printf "  delta0 %2s deg: final output speed %8.3f rad/s: %s\n", substr($$1, 13), $$5, $$8 }' $(HL)/runs.txt; \
	  awk '/^# capture_Omega = / { c = $$4 } /^# peak_Tm_req = / { p = $$4 } \
	       END { printf "Periodic orbits (sommerfeld), delta0 15 deg: capture predicted at %.3f rad/s;\n", c; \
	             printf "  passing the resonance would need %.1f N m\n", p }' $(HL)/torque-speed.txt; \
	  awk '!/^#/ { printf "Critical misalignment (critical-angle --method orbit): %.2f deg (bracket %.2f..%.2f)\n", $$3, $$6, $$7 }' $(HL)/critical.txt; \
	} > $@
$(HL)/speed.png: $(HL_RUNS) plots/speedcmp.gp
	@mkdir -p $(@D)
	$(GP) -e "pre='$(RUN)/super-3dof-d'; ds='5 15'; out='$@'; ttl='Supercritical spin-up, Tm = 31.168 N m: passage at 5 deg, capture at 15 deg'" plots/speedcmp.gp

headline: all $(HL)/summary.txt $(HL)/speed.png
	@cat $(HL)/summary.txt
	@echo "figure: $(HL)/speed.png"
.PHONY: headline
