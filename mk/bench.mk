# mk/bench.mk: benchmarks (never part of make check).  bench-sim: simulate
# against SciPy's solve_ivp; the others are hooked in by their own mk files.
$(BUILD)/bench/rhs_floor: bench/rhs_floor.c $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@

bench-sim: all $(BUILD)/bench/rhs_floor
	@mkdir -p $(OUT)
	BIN=$(BUILD)/bin FLOOR=$(BUILD)/bench/rhs_floor bench/sim_bench.sh > $(OUT)/bench-sim.txt.tmp
	@mv $(OUT)/bench-sim.txt.tmp $(OUT)/bench-sim.txt && cat $(OUT)/bench-sim.txt
# bench's own recipe runs after every bench-* it depends on (the mk files
# add them): the two kernel ratios of issue 11, from their files
bench: bench-sim
	@echo "# make bench: kernel ratios against the SciPy peers (out/bench-sim.txt, out/bench-ltv.txt)"
	@grep -h '^simulate vs DOP853 at equal accuracy' $(OUT)/bench-sim.txt
	@grep -h '^[a-z]* floquet gauss ' $(OUT)/bench-ltv.txt

# the time budget of the experiments (scripts/bench-experiments): every
# group from scratch in $(BUILD)/bench-out, the table in $(OUT).  The
# script runs its own make (BENCH_MAKE: through a variable, so that make -n
# does not take the recipe for a recursive make and run it).
BENCH_MAKE = $(MAKE) BUILD=$(BUILD)
bench-experiments: all
	MAKE='$(BENCH_MAKE)' OUT=$(BUILD)/bench-out scripts/bench-experiments -o $(OUT)/bench-experiments.txt
.PHONY: bench-sim bench-experiments
