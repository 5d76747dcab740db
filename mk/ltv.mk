# mk/ltv.mk: the periodic linear model, Floquet and harmonic balance
# (issue 4).  make bench-ltv runs bench/floquet_bench.sh (not a test) with
# bench/dggev_bare, the bare-LAPACK peer of lib/eig.c, and
# bench/floquet_time, dl_floquet_compute timed in the library.
bench: bench-ltv
$(BUILD)/bench/dggev_bare $(BUILD)/bench/floquet_time: $(BUILD)/bench/%: bench/%.c $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@
bench-ltv: all $(BUILD)/bench/dggev_bare $(BUILD)/bench/floquet_time
	@mkdir -p $(OUT)
	DGGEV=$(BUILD)/bench/dggev_bare FT=$(BUILD)/bench/floquet_time bench/floquet_bench.sh $(BUILD)/bin > $(OUT)/bench-ltv.txt.tmp
	@mv $(OUT)/bench-ltv.txt.tmp $(OUT)/bench-ltv.txt && cat $(OUT)/bench-ltv.txt
.PHONY: bench-ltv
