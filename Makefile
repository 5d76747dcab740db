# Makefile: the driveline toolkit.  One non-recursive file; config.mk has
# the knobs.  Targets:
#   make            library, tools (build/bin)
#   make check      the whole test suite, plain and under ASan+UBSan (TAP)
#   make headline   the embedded default case (README)
#   make figures    every figure of docs/ (long: minutes to hours)
#   make tables     every table of docs/
#   make bench      benchmarks against the SciPy peers
#   make bench-experiments  wall and CPU time of every experiment from scratch
#   make scaling    200 x 200 stability map, 1000-point Campbell diagram
#   make install    PREFIX=/usr/local DESTDIR=
# The experiments write to $(OUT) (default out; mk/common.mk).
include config.mk

.DELETE_ON_ERROR:
.SUFFIXES:

BUILD ?= build
LIB_SRC   := $(wildcard lib/*.c)
TOOL_SRC  := $(wildcard tools/*.c)
TEST_SRC  := $(wildcard tests/unit/*.c)
LIB_OBJ   := $(LIB_SRC:%.c=$(BUILD)/%.o)
TOOLS     := $(TOOL_SRC:tools/%.c=$(BUILD)/bin/%)
TESTS     := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
LIBDL     := $(BUILD)/libdl.a
DEPS      := $(LIB_OBJ:.o=.d) $(TOOL_SRC:tools/%.c=$(BUILD)/tools/%.d) $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/unit/%.d)

# keep the objects of the tool and test pattern chains: deleting them as
# intermediates would relink every tool on the next make and so put every
# experiment that depends on a tool out of date
.SECONDARY: $(TOOL_SRC:tools/%.c=$(BUILD)/tools/%.o) $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/unit/%.o)

all: $(TOOLS)
tests: $(TESTS)

$(BUILD)/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) $(CFLAGS_ALL) -MMD -MP -c $< -o $@

$(LIBDL): $(LIB_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(BUILD)/bin/%: $(BUILD)/tools/%.o $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) $< $(LIBDL) $(LDLIBS_ALL) -o $@

TEST_HELPERS := $(BUILD)/tests/unit/tap.o $(BUILD)/tests/unit/testmodel.o $(BUILD)/tests/unit/scratch.o
$(BUILD)/tests/%: $(BUILD)/tests/unit/%.o $(TEST_HELPERS) $(LIBDL)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) $< $(TEST_HELPERS) $(LIBDL) $(LDLIBS_ALL) -o $@

$(BUILD)/tests/unit/tap.o: tests/tap.c tests/tap.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) -Itests $(CFLAGS_ALL) -c $< -o $@
$(BUILD)/tests/unit/testmodel.o: tests/testmodel.c tests/testmodel.h lib/setup.h lib/model.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) -Itests $(CFLAGS_ALL) -c $< -o $@
$(BUILD)/tests/unit/scratch.o: tests/scratch.c tests/scratch.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) -Itests $(CFLAGS_ALL) -c $< -o $@
$(BUILD)/tests/unit/%.o: tests/unit/%.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS_ALL) -Itests $(CFLAGS_ALL) -MMD -MP -c $< -o $@

# The whole suite: plain build, then the same under AddressSanitizer and
# UndefinedBehaviorSanitizer.  TAP through prove.
check: all tests
	$(MAKE) BUILD=$(BUILD)/san SAN=1 all tests
	tests/run $(BUILD) $(BUILD)/san

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1
	install -m 755 $(TOOLS) $(DESTDIR)$(PREFIX)/bin
	for m in docs/man/*.1; do [ -f "$$m" ] && install -m 644 "$$m" $(DESTDIR)$(PREFIX)/share/man/man1; done; true

clean:
	rm -rf $(BUILD)

.PHONY: all tests check install clean figures tables bench
-include $(DEPS)
# the experiments and benchmarks, in this order: common.mk first (the
# shared names), ch3.mk before the files that read its runs
MK := mk/common.mk mk/ch3.mk mk/ch3-freq.mk mk/ch4.mk mk/critical.mk mk/sommerfeld.mk \
      mk/drives.mk mk/critv.mk mk/smc.mk mk/headline.mk mk/scaling.mk mk/bench.mk mk/ltv.mk mk/stft.mk \
      mk/harden.mk
$(foreach f,$(filter-out $(MK),$(wildcard mk/*.mk)),$(error $f is not in the Makefile's list MK))
include $(MK)
