# procs/radio/test/: unit tests of the radio (Check), the pty relay and the
# LCM test driver used by the integration tests, the cycle benchmark.
RADIO_TEST_UTIL := $(BUILD)/obj/procs/radio/test/radio_test_util.o
$(BUILD)/obj/procs/radio/test/%.o: CFLAGS += -Iprocs/radio

$(BUILD)/test/test_radio_%: $(BUILD)/obj/procs/radio/test/test_radio_%.o $(RADIO_TEST_UTIL) $(RADIO_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(RADIO_TEST_UTIL) $(RADIO_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(SERIAL_LIBS) $(CHECK_LIBS) -lutil
UNIT_TESTS += $(BUILD)/test/test_radio_map $(BUILD)/test/test_radio_core $(BUILD)/test/test_radio_link \
              $(BUILD)/test/test_radio_frames $(BUILD)/test/test_radio_noise

# Test tools: radio-cmd (an agent publishing COMMANDS_*), pty-relay (a lossy line).
$(BUILD)/bin/radio-cmd: $(BUILD)/obj/procs/radio/test/radio_cmd.o $(BUILD)/obj/procs/radio/test/radio_cmd_parse.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $(filter %.o,$^) $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/radio-cmd
$(BUILD)/bin/pty-relay: $(BUILD)/obj/procs/radio/test/pty_relay.o
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< -lutil
BINS += $(BUILD)/bin/pty-relay

INTEG_TESTS += $(sort $(wildcard procs/radio/test/test_radio_*.sh))

$(BUILD)/bench/bench_radio_cycle: $(BUILD)/obj/procs/radio/test/bench_radio_cycle.o $(RADIO_TEST_UTIL) $(RADIO_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(RADIO_TEST_UTIL) $(RADIO_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(SERIAL_LIBS) $(CHECK_LIBS) -lutil
BENCHES += $(BUILD)/bench/bench_radio_cycle

# libFuzzer target: line bytes into the reply side, cycles in between.
RADIO_FUZZ_SRCS := $(filter-out procs/radio/radio_main.c procs/radio/radio_link.c procs/radio/radio_tty.c,$(wildcard procs/radio/*.c))
$(BUILD)/fuzz/fuzz_radio_rx: procs/radio/test/fuzz_radio_rx.c $(RADIO_FUZZ_SRCS) $(XBCORE_SRCS) procs/radio/*.h $(FUZZ_MSG_LIB) | $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/radio -I$(GEN)/c -o $@ procs/radio/test/fuzz_radio_rx.c \
	    $(RADIO_FUZZ_SRCS) lib/xb_lockstep.c $(XBCORE_SRCS) $(FUZZ_MSG_LIB) $(LCM_LIBS) $(CONFIG_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_radio_rx

# libFuzzer target: any bytes as a COMMANDS message through the checked decoder
# into the radio's command side (ownership, value checks, limits, wire ranges),
# with the shipped radio-test.cfg and robot file.
$(BUILD)/fuzz/fuzz_radio_cmds: procs/radio/test/fuzz_radio_cmds.c test/fuzz/fuzz_records.h $(RADIO_FUZZ_SRCS) $(XBCORE_SRCS) procs/radio/*.h $(FUZZ_MSG_LIB) | $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/radio -Itest/fuzz -I$(GEN)/c -DXB_SOURCE_CONFIG_DIR='"$(CURDIR)/config"' -o $@ \
	    procs/radio/test/fuzz_radio_cmds.c $(RADIO_FUZZ_SRCS) lib/xb_lockstep.c $(XBCORE_SRCS) $(FUZZ_MSG_LIB) $(LCM_LIBS) $(CONFIG_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_radio_cmds
