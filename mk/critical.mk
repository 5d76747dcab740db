# mk/critical.mk: seed Table 3.2 (critical static misalignment for Dg, 2Dg,
# 3Dg; supercritical and subcritical sets; slope, bisection and orbit methods) and
# Fig. 3.31.  Each case is one make job, `scripts/sweep --run-case FILE`
# decoding the job from the file name, so `make -j2 table-3.2` runs them in
# parallel and scripts/sweep runs the very same jobs under GNU parallel.
# Extra critical-angle options for every job: make CRIT_FLAGS="--t-end 200".
# A bisect job starts from a narrow bracket around its orbit job's answer
# (scripts/sweep explains why the result is the full bisection's), so it
# waits for that job.
CRIT_DIR   := $(OUT)/ch3/critical
CRIT_TABLE := $(TABLES)/table-3.2.txt
CRIT_FIG   := $(FIG)/fig-3.31.png
CRIT_SETS  := supercritical subcritical
CRIT_DG    := 1 2 3
CRIT_METH  := slope bisect orbit
CRIT_JOBS  := $(foreach s,$(CRIT_SETS),$(foreach k,$(CRIT_DG),$(foreach m,$(CRIT_METH),$(CRIT_DIR)/$s-dg$k-$m.txt)))
CRIT_FLAGS ?=

$(CRIT_DIR)/%.txt: $(BUILD)/bin/critical-angle scripts/sweep $(PARS)
	@mkdir -p $(@D)
	BIN=$(BUILD)/bin CRIT_FLAGS='$(CRIT_FLAGS)' scripts/sweep --run-case $@
$(foreach j,$(filter %-bisect.txt,$(CRIT_JOBS)),$(eval $j: $(j:-bisect.txt=-orbit.txt)))

$(CRIT_TABLE): $(CRIT_JOBS) scripts/sweep
	@mkdir -p $(@D)
	scripts/sweep --assemble $(CRIT_JOBS) > $@

$(CRIT_FIG): $(CRIT_TABLE) plots/critical.gp
	@mkdir -p $(@D)
	$(GP) -e "in='$<'; out='$@'" plots/critical.gp

table-3.2: $(CRIT_TABLE)
fig-3.31: $(CRIT_FIG)
tables: table-3.2
figures: fig-3.31
.PHONY: table-3.2 fig-3.31
