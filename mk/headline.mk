# mk/headline.mk: the embedded default case (README's first command).
# A supercritical 3-DOF spin-up under the seed's drive torque at two static
# misalignments, 5 deg and 15 deg: the first passes the torsional resonance,
# the second is captured below it (Sommerfeld effect).  Writes
# out/headline/speed.png and out/headline/summary.txt, and prints the summary.
HL := out/headline
HL_RUNS := $(RUN)/super-3dof-d5.txt $(RUN)/super-3dof-d15.txt

$(HL)/summary.txt: $(HL_RUNS) scripts/torque-readings
	@mkdir -p $(@D)
	scripts/torque-readings $(HL_RUNS) > $@
$(HL)/speed.png: $(HL_RUNS) plots/speedcmp.gp
	@mkdir -p $(@D)
	$(GP) -e "pre='$(RUN)/super-3dof-d'; ds='5 15'; out='$@'; ttl='Supercritical spin-up, Tm = 31.168 N m: passage at 5 deg, capture at 15 deg'" plots/speedcmp.gp

headline: all $(HL)/summary.txt $(HL)/speed.png
	@cat $(HL)/summary.txt
	@echo "figure: $(HL)/speed.png"
.PHONY: headline
