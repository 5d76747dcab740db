# mk/scaling.mk: the scaling sweeps (issue 11): a 200 x 200 (Omega, delta0)
# stability map and a 1000-point Campbell diagram, supercritical 3-DOF,
# Floquet, as independent jobs (scripts/ch4-sweep, one natfreq process
# each): one job per map row (one Omega, 200 delta0), the Campbell diagram in
# SC_PARTS interleaved parts.  Not part of figures (minutes of CPU).
#   make -j2 scaling                 both, with their figures
#   make -s scaling-jobs             the job list, one file per line, for
#                                    GNU parallel or a Slurm array
#                                    (scripts/scaling-run, scripts/slurm-array)
#   make bench-scaling               wall and CPU time on 1 and 2 cores
SC       := $(OUT)/scaling
SC_N     := 200
SC_CN    := 1000
SC_PARTS := 40
SC_ROWS  := $(foreach i,$(shell seq 0 $$(($(SC_N) - 1))),$(SC)/map/super-n$(SC_N)-r$i.txt)
SC_CPTS  := $(foreach i,$(shell seq 0 $$(($(SC_PARTS) - 1))),$(SC)/campbell/super-floquet-n$(SC_CN)-p$iof$(SC_PARTS).txt)

$(SC)/map/%.txt: $(CH4_DEP)
	BIN=$(BUILD)/bin scripts/ch4-sweep $@
$(SC)/campbell/%.txt: $(CH4_DEP)
	BIN=$(BUILD)/bin scripts/ch4-sweep $@

# pm3d blocks, one per Omega (each row file's header has its Omega)
$(SC)/stability-super.txt: $(SC_ROWS)
	for f in $^; do awk '/^# Omega = / { w = $$4 } !/^#/ && NF { print w, $$0 }' $$f; echo; done > $@.tmp && mv $@.tmp $@
# the interleaved parts, in Omega order
$(SC)/campbell-super.txt: $(SC_CPTS)
	{ grep -h '^#' $< | grep -v '^# Omega'; grep -hv '^#' $^ | sort -g; } > $@.tmp && mv $@.tmp $@
$(FIG)/scaling-stability-super.png: $(SC)/stability-super.txt plots/stability.gp
	@mkdir -p $(@D)
	$(GP) -e "in='$<'; out='$@'; ttl='Stability map, 3-DOF supercritical (Floquet), $(SC_N) x $(SC_N) points'" plots/stability.gp
$(FIG)/scaling-campbell-super.png: $(SC)/campbell-super.txt plots/campbell.gp
	@mkdir -p $(@D)
	$(GP) -e "fl='$<'; out='$@'; ttl='Campbell diagram, 3-DOF supercritical, delta0 = 15 deg, $(SC_CN) points (Floquet)'" plots/campbell.gp

.SECONDARY: $(SC_ROWS) $(SC_CPTS)
scaling-map: $(FIG)/scaling-stability-super.png
scaling-campbell: $(FIG)/scaling-campbell-super.png
scaling: scaling-map scaling-campbell
scaling-jobs:
	@printf '%s\n' $(SC_ROWS) $(SC_CPTS)
bench-scaling: all
	@mkdir -p $(OUT)
	MAKE='$(BENCH_MAKE)' OUT=$(BUILD)/bench-out scripts/bench-scaling > $(OUT)/bench-scaling.txt.tmp
	@mv $(OUT)/bench-scaling.txt.tmp $(OUT)/bench-scaling.txt && cat $(OUT)/bench-scaling.txt
.PHONY: scaling scaling-map scaling-campbell scaling-jobs bench-scaling
