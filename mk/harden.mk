# mk/harden.mk: bad input and process safety (issue 10).
#   tests/dlcat.c        a test driver: one library reader behind a tool's
#                        command line (tests/cli/badinput.sh, make valgrind)
#   make fuzz            every libFuzzer harness of tests/fuzz for FUZZ_TIME
#                        seconds each (default 60; clang)
#   make fuzz-brief      the same for FUZZ_BRIEF seconds each (5: about 20 s),
#                        run by tests/cli/fuzz.sh in make check
#   make valgrind        memcheck over simulate and the readers on small
#                        inputs: zero errors, no definite leaks
$(BUILD)/tests/dlcat: $(BUILD)/tests/dlcat.o $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@
-include $(BUILD)/tests/dlcat.d
tests: $(BUILD)/tests/dlcat

# ---- fuzzing (tests/fuzz) ----
# The harnesses build in their own tree, BUILD/fuzz, with clang and SAN=fuzz
# (config.mk: -fsanitize=fuzzer-no-link,address,undefined for the library,
# -fsanitize=fuzzer for the harness).  make fuzz runs each for FUZZ_TIME
# seconds; make check runs each for FUZZ_BRIEF seconds (tests/cli/fuzz.sh).
FUZZERS    := stream ltv params num
FUZZ_CC    ?= clang
FUZZ_TIME  ?= 60
FUZZ_BRIEF ?= 5
$(BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz.h $(LIBDL)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) -fsanitize=fuzzer $< $(LIBDL) $(LDLIBS_ALL) -o $@
fuzzers: $(FUZZERS:%=$(BUILD)/fuzz_%)
fuzz-bin:
	$(MAKE) BUILD=$(BUILD)/fuzz SAN=fuzz CC=$(FUZZ_CC) fuzzers
fuzz: fuzz-bin
	tests/fuzz/run $(BUILD)/fuzz $(FUZZ_TIME)
fuzz-brief: fuzz-bin
	tests/fuzz/run $(BUILD)/fuzz $(FUZZ_BRIEF)
check: fuzz-bin
.PHONY: fuzzers fuzz-bin fuzz fuzz-brief

# ---- valgrind ----
valgrind: $(BUILD)/bin/simulate $(BUILD)/tests/dlcat
	tests/valgrind.sh $(BUILD)
.PHONY: valgrind
