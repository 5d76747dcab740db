# mk/stft.mk: the stft benchmark (bench/stft_bench.sh), never part of check.
#   make bench-stft [BENCH_N=524288]
$(BUILD)/bench/fftw_loop: bench/fftw_loop.c $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@

bench-stft: $(BUILD)/bin/stft $(BUILD)/bench/fftw_loop
	BIN=$(BUILD)/bin BENCH=$(BUILD)/bench N=$(or $(BENCH_N),524288) bench/stft_bench.sh

bench: bench-stft
.PHONY: bench-stft
