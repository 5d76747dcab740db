# mk/bench.mk: benchmarks (never part of make check).  bench-sim: simulate
# against SciPy's solve_ivp; the others are hooked in by their own mk files.
$(BUILD)/bench/rhs_floor: bench/rhs_floor.c $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@

bench-sim: all $(BUILD)/bench/rhs_floor
	BIN=$(BUILD)/bin FLOOR=$(BUILD)/bench/rhs_floor bench/sim_bench.sh | tee out/bench-sim.txt
bench: bench-sim
.PHONY: bench-sim
