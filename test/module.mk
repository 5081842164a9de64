# test/: Check unit tests of lib/, integration tests of process sets, fuzz targets.
LIB_UNIT_TESTS := $(patsubst test/unit/%.c,$(BUILD)/test/%,$(wildcard test/unit/test_*.c))
$(BUILD)/test/%: $(BUILD)/obj/test/unit/%.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(LIB_UNIT_TESTS)
INTEG_TESTS += $(sort $(wildcard test/integ/test_*.sh))

# libFuzzer targets: always clang with ASan + UBSan, built from the sources.
FUZZ_CC := clang-14
FUZZ_FLAGS := -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Ilib
$(BUILD)/fuzz/fuzz_deframer: test/fuzz/fuzz_deframer.c $(XBCORE_SRCS) lib/*.h
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -o $@ test/fuzz/fuzz_deframer.c $(XBCORE_SRCS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_deframer
$(BUILD)/fuzz/fuzz_msg: test/fuzz/fuzz_msg.c $(FUZZ_MSG_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -I$(GEN)/c -o $@ test/fuzz/fuzz_msg.c $(FUZZ_MSG_LIB) $(LCM_LIBS)
FUZZERS += $(BUILD)/fuzz/fuzz_msg
.PHONY: fuzzers
fuzzers: $(FUZZERS)

# Whole-chain benchmarks (scripts, run inside scripts/netns-run by run-bench).
BENCHES += test/bench/bench_chain_latency.sh test/bench/bench_lockstep_speed.sh test/bench/bench_match_chain_speed.sh
include test/robustness/module.mk

# The harness's receive path on every process's channels, keys on (fuzz_proc.c).
FUZZ_PROC_SRCS := lib/xb_proc.c lib/xb_proc_clock.c lib/xb_proc_lockstep.c lib/xb_proc_inputs.c lib/xb_lockstep.c lib/xb_auth.c
$(BUILD)/fuzz/fuzz_proc: test/fuzz/fuzz_proc.c $(FUZZ_PROC_SRCS) lib/*.h $(FUZZ_MSG_LIB)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -I$(GEN)/c -o $@ test/fuzz/fuzz_proc.c \
	    $(FUZZ_PROC_SRCS) $(FUZZ_MSG_LIB) $(LCM_LIBS) $(CRYPTO_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_proc
