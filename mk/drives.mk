# mk/drives.mk: the drive experiments (seed ch. 6.2 and 7.3-7.4;
# docs/drives.md): PID I / II spin-ups (Figs. 6.3-6.5), constant-voltage
# spin-ups with the Table 7.1 motor (Figs. 7.2-7.6), the PID on the motor
# voltage with |V| <= Vmax (Figs. 7.9, 7.12), the run table, and the drives'
# benchmark.  Each run is one make job (scripts/drive-case decodes the file
# name), so `make -j2 figures-drives table-drives` runs them in parallel.
# FIG, GP, PARS, field: mk/common.mk.
DRV_RUN := $(OUT)/drives/run
DRV_TAB := $(OUT)/drives/table.txt

# constant-voltage sets: figure : run prefix : voltages (seed's ranges)
DRV_V72 := 5 6 7 8 9 10
DRV_V73 := 2 3 4 5 6
DRV_V74 := 2 5 10 15 20 25
DRV_V75 := 5 10 15 20 25 30 35
DRV_V76 := 5 10 15 20 25 30
DRV_DC := $(DRV_V72:%=dc-sub-d12-v%) $(DRV_V73:%=dc-sub-d15-v%) $(DRV_V74:%=dc-sub-d25-v%) \
          $(DRV_V75:%=dc-super-d25-v%)
DRV_CTRL := pid1-super-d15 pid1-super-d35 pid2-super-d35 piddc-super-d35 piddc-super-d25
DRV_RUNS := $(DRV_CTRL:%=$(DRV_RUN)/%.txt) $(DRV_DC:%=$(DRV_RUN)/%.txt)

$(DRV_RUN)/%.txt: $(BUILD)/bin/simulate scripts/drive-case $(PARS)
	BIN=$(BUILD)/bin scripts/drive-case $@

# figure titles (the seed's captions)
d0 = {/Symbol d}_0 = $1 deg
DRV_TTL_6.3  := PID I, supercritical, $(call d0,15)
DRV_TTL_6.4  := PID I, supercritical, $(call d0,35)
DRV_TTL_6.5  := PID II, supercritical, $(call d0,35)
DRV_TTL_7.9  := PID on the voltage, |V_a| <= Vmax, supercritical, $(call d0,35)
DRV_TTL_7.12 := PID on the voltage, |V_a| <= Vmax, supercritical, $(call d0,25)
DRV_TTL_7.2  := constant voltage 5-10 V, subcritical, $(call d0,12)
DRV_TTL_7.3  := constant voltage 2-6 V, subcritical, $(call d0,15)
DRV_TTL_7.4  := constant voltage 2-25 V, subcritical, $(call d0,25)
DRV_TTL_7.5  := constant voltage 5-35 V, supercritical, $(call d0,25)
DRV_TTL_7.6  := constant voltage 5-30 V, supercritical, $(call d0,25): near the resonance

# controlled spin-ups: figure : run : motor panels
DRV_TIME := 6.3:pid1-super-d15:0 6.4:pid1-super-d35:0 6.5:pid2-super-d35:0 \
            7.9:piddc-super-d35:1 7.12:piddc-super-d25:1
define drv_time
$(FIG)/fig-$(call field,$1,1).png: $(DRV_RUN)/$(call field,$1,2).txt plots/drivetime.gp scripts/drive-table
	@mkdir -p $(FIG)
	$(GP) -e "in='$$<'; out='$$@'; motor=$(call field,$1,3); res=$$$$(scripts/drive-table -r $$<); ttl='Fig. $(call field,$1,1): $(DRV_TTL_$(call field,$1,1)) ($(call field,$1,2))'" plots/drivetime.gp
DRV_PNG += $(FIG)/fig-$(call field,$1,1).png
endef
$(foreach f,$(DRV_TIME),$(eval $(call drv_time,$f)))

# constant-voltage comparisons: figure : run prefix : voltage list : zoom
DRV_CMP := 7.2:dc-sub-d12-v:DRV_V72:0 7.3:dc-sub-d15-v:DRV_V73:0 7.4:dc-sub-d25-v:DRV_V74:0 \
           7.5:dc-super-d25-v:DRV_V75:0 7.6:dc-super-d25-v:DRV_V76:1
define drv_cmp
$(FIG)/fig-$(call field,$1,1).png: $(foreach v,$($(call field,$1,3)),$(DRV_RUN)/$(call field,$1,2)$v.txt) $(DRV_TAB) plots/voltcmp.gp scripts/drive-table
	@mkdir -p $(FIG)
	$(GP) -e "pre='$(DRV_RUN)/$(call field,$1,2)'; vs='$($(call field,$1,3))'; out='$$@'; zoom=$(call field,$1,4); tab='$(DRV_TAB)'; res=$$$$(scripts/drive-table -r $$<); ttl='Fig. $(call field,$1,1): $(DRV_TTL_$(call field,$1,1))'" plots/voltcmp.gp
DRV_PNG += $(FIG)/fig-$(call field,$1,1).png
endef
$(foreach f,$(DRV_CMP),$(eval $(call drv_cmp,$f)))

$(DRV_TAB): $(DRV_RUNS) scripts/drive-table
	@mkdir -p $(@D)
	scripts/drive-table $(DRV_RUNS) > $@

figures-drives: $(DRV_PNG)

# the figures docs/drives.md shows, copied from out/figures
DRV_DOCS := docs/figures/fig-6.4.png docs/figures/fig-7.4.png docs/figures/fig-7.5.png docs/figures/fig-7.9.png
$(DRV_DOCS): docs/figures/%: $(FIG)/%
	cp $< $@
docs-drives: $(DRV_DOCS)
table-drives: $(DRV_TAB)
figures: figures-drives
tables: table-drives

# item 7: a drive with states against the constant torque, cost per step
bench-drive: $(BUILD)/bin/simulate
	@mkdir -p $(OUT)
	BIN=$(BUILD)/bin bench/drive_bench.sh > $(OUT)/bench-drive.txt.tmp
	@mv $(OUT)/bench-drive.txt.tmp $(OUT)/bench-drive.txt && cat $(OUT)/bench-drive.txt
bench: bench-drive
.PHONY: figures-drives table-drives docs-drives bench-drive
