# XBase/LUKAS on LCM — top-level build.  Non-recursive: every module adds its
# targets through a module.mk fragment (lib/, procs/*/, firmware/, test/).
#
#   make            build everything for the host
#   make test       unit tests (Check), integration tests (scripts/netns-run), 30 s fuzz
#   make run        a refereed match of two team controllers in simulation (make demo: control levels)
#   make asan       the tests under AddressSanitizer + UBSan (build/asan)
#   make fuzz       libFuzzer targets, FUZZ_TIME seconds each (default 600)
#   make bench      benchmarks, with their baselines in the same run
#   make firmware   the STM32F405 image;  make qemu-test  runs it in QEMU
#   make spy        lcm-spy with our types decoded

BUILD ?= build
# The shared test data (a real camera frame, ../shared/data): beside this
# checkout, or beside the repository it was cloned from (a clone elsewhere).
XB_DATA_DIR ?= $(firstword $(wildcard $(CURDIR)/../shared/data \
                  $(addsuffix /../shared/data,$(filter /%,$(shell git config --get remote.origin.url 2>/dev/null)))))
ifneq ($(XB_DATA_DIR),)
export XB_DATA_DIR
endif
# V=1 shows every compiler command.
V ?= 0
Q := $(if $(filter 1,$(V)),,@)
SAN ?=
CC := gcc
CXX := g++
ifeq ($(SAN),1)
CC := clang-14
CXX := clang++-14
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# Leaks inside system libraries (test/lsan.supp lists each, with why); ours are never suppressed.
export LSAN_OPTIONS := suppressions=$(CURDIR)/test/lsan.supp:print_suppressions=0
# The sanitized code runs 2-3 times slower: the unit tests' own timeouts (a few s) scaled with it.
export CK_TIMEOUT_MULTIPLIER ?= 4
endif

PKGS := lcm libconfig check libserialport
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
LCM_LIBS = $(shell pkg-config --libs lcm 2>/dev/null)
CONFIG_LIBS = $(shell pkg-config --libs libconfig 2>/dev/null)
CHECK_LIBS = $(shell pkg-config --libs check 2>/dev/null)
SERIAL_LIBS = $(shell pkg-config --libs libserialport 2>/dev/null)
OPENCV_CFLAGS = $(shell pkg-config --cflags opencv4 2>/dev/null)
OPENCV_LIBS = $(shell pkg-config --libs opencv4 2>/dev/null)
EIGEN_CFLAGS = $(shell pkg-config --cflags eigen3 2>/dev/null)

GEN := $(BUILD)/gen
INCLUDES := -Ilib -Itest -I$(GEN) -I$(GEN)/c -I$(GEN)/cpp
WARN := -Wall -Wextra -Werror=implicit-function-declaration
CFLAGS := -std=c11 -O2 -g $(WARN) -D_DEFAULT_SOURCE $(SANFLAGS) $(INCLUDES) $(PKG_CFLAGS) \
          -DXB_SOURCE_CONFIG_DIR='"$(CURDIR)/config"'
CXXFLAGS := -std=c++17 -O2 -g -Wall -Wextra $(SANFLAGS) $(INCLUDES) $(PKG_CFLAGS) $(OPENCV_CFLAGS) $(EIGEN_CFLAGS) \
          -DXB_SOURCE_CONFIG_DIR='"$(CURDIR)/config"'
LDFLAGS := $(SANFLAGS)
DEPFLAGS = -MMD -MP

# Filled by the module fragments.
BINS :=
UNIT_TESTS :=
INTEG_TESTS :=
BENCHES :=
FUZZERS :=
JARS :=

DEPS_STAMP := $(BUILD)/.deps-ok
GEN_STAMP := $(GEN)/.stamp

.PHONY: all test unit integ asan fuzz bench run demo firmware qemu-test spy clean deps
all: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all

# System packages first: pkg-config answers are only right after this.
$(DEPS_STAMP): scripts/deps.sh
	@scripts/deps.sh
	@mkdir -p $(@D) && touch $@

deps:
	@scripts/deps.sh

# ---- generated LCM bindings (never committed) ----
LCMTYPES := $(wildcard lcmtypes/*.lcm)
$(GEN_STAMP): $(LCMTYPES) scripts/lcm-schema | $(DEPS_STAMP)
	@# only what lcm-gen writes: other generators (protobuf, robot defaults) keep their files in $(GEN) too
	@rm -rf $(GEN)/c $(GEN)/cpp $(GEN)/py $(GEN)/java && mkdir -p $(GEN)/c $(GEN)/cpp $(GEN)/py $(GEN)/java
	lcm-gen -c --c-cpath $(GEN)/c --c-hpath $(GEN)/c $(LCMTYPES)
	lcm-gen -x --cpp-hpath $(GEN)/cpp $(LCMTYPES)
	lcm-gen -p --ppath $(GEN)/py $(LCMTYPES)
	lcm-gen -j --jpath $(GEN)/java $(LCMTYPES)
	scripts/lcm-schema lcmtypes $(GEN)/c
	@touch $@

GEN_C_SRCS = $(patsubst lcmtypes/%.lcm,$(GEN)/c/%.c,$(LCMTYPES)) $(GEN)/c/xb_msg_schema.c
GEN_C_OBJS = $(patsubst $(GEN)/c/%.c,$(BUILD)/obj/gen/%.o,$(GEN_C_SRCS))
# Every generated file comes from the stamp's rule: a header listed in a .d file is then
# regenerated before make compares its time with the object's.
$(GEN)/c/%.c $(GEN)/c/%.h $(GEN)/cpp/xb/%.hpp: $(GEN_STAMP) ;
# LCM's coretypes memcpy zero-length byte arrays from a NULL pointer (lcm_malloc(0)):
# harmless, but UBSan's nonnull check would end every process on an empty array.
$(BUILD)/obj/gen/%.o: $(GEN)/c/%.c $(GEN_STAMP)
	@mkdir -p $(@D)
	$(Q)$(CC) $(CFLAGS) $(if $(SANFLAGS),-fno-sanitize=nonnull-attribute) -w -c $< -o $@

# ---- generic compile rules ----
$(BUILD)/obj/%.o: %.c | $(GEN_STAMP)
	@mkdir -p $(@D)
	@echo "  CC   $<"
	$(Q)$(CC) $(CFLAGS) $(DEPFLAGS) -c $< -o $@
$(BUILD)/obj/%.o: %.cpp | $(GEN_STAMP)
	@mkdir -p $(@D)
	@echo "  CXX  $<"
	$(Q)$(CXX) $(CXXFLAGS) $(DEPFLAGS) -c $< -o $@

# objs(dir): objects of every .c/.cpp directly in dir
objs = $(patsubst %.c,$(BUILD)/obj/%.o,$(wildcard $(1)/*.c)) $(patsubst %.cpp,$(BUILD)/obj/%.o,$(wildcard $(1)/*.cpp))

include lib/module.mk
include $(sort $(wildcard firmware/module.mk procs/*/module.mk procs/*/*/module.mk))
include test/module.mk

build-all: $(GEN_STAMP) $(BINS) $(UNIT_TESTS) $(BENCHES) $(JARS)
# The fuzz targets compile their sources directly: with -j they must still wait
# for the packages (clang's runtime libraries) to be installed.
$(FUZZERS): | $(DEPS_STAMP)

# The build steps of test, run, bench … use every core (JOBS=1 for a serial build).
JOBS ?= $(shell nproc 2>/dev/null || echo 1)

# ---- tests ----
export XB_BUILD := $(abspath $(BUILD))
TEST_FUZZ_TIME ?= 5
test: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all $(if $(filter-out 0,$(TEST_FUZZ_TIME)),fuzzers)
	@scripts/run-tests --fuzz-seconds $(TEST_FUZZ_TIME) $(UNIT_TESTS) -- $(INTEG_TESTS)

unit: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@scripts/run-tests --fuzz-seconds 0 $(UNIT_TESTS) --

integ: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@scripts/run-tests --fuzz-seconds 0 -- $(INTEG_TESTS)

asan: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory SAN=1 BUILD=build/asan TEST_FUZZ_TIME=0 test

FUZZ_TIME ?= 600
fuzz: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) fuzzers
	@scripts/run-fuzz $(FUZZ_TIME) $(FUZZERS)

bench: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@scripts/run-bench $(BENCHES)

# A refereed match of two team controllers in simulation (scripts/match,
# docs/regie.md), recorded to logs/, with a status line a second and a summary
# at the end: HALF simulated seconds a half (default 90), PRESET 5v5 | 6v6 |
# 11v11, YELLOW_TEAM / BLUE_TEAM (config/teams), SPEED=max in lockstep,
# DURATION caps the wall time, ISOLATE=0 joins the machine's LCM network.
# make demo: the control-level demonstration of the demo profile (DURATION s, default 60;
# SPEED=N|max in lockstep, DURATION then simulated seconds; FRAMES=1 records the frames).
HALF ?= 90
SPEED ?=
DURATION ?=
ISOLATE ?= 1
FRAMES ?= 0
run: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@HALF=$(HALF) $(if $(filter 0,$(ISOLATE)),,scripts/netns-run) scripts/match \
	    $(if $(SPEED),--speed $(SPEED)) $(if $(DURATION),--duration $(DURATION))

demo: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@$(if $(filter 0,$(ISOLATE)),,scripts/netns-run) scripts/launch demo --duration $(or $(DURATION),60) \
	    $(if $(filter 1,$(FRAMES)),,--no-frames) $(if $(SPEED),--speed $(SPEED))
	@log=$$(ls -t logs/*.lcm 2>/dev/null | head -1); [ -z "$$log" ] || \
	    echo "watch it: $(BUILD)/bin/viewer --log $$log   (a video: --render $$log --out run.mp4)"

spy: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	CLASSPATH=$(BUILD)/xbtypes.jar:/usr/share/java/lcm.jar lcm-spy

clean:
	rm -rf build

.SECONDARY:

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
