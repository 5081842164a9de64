# test/robustness/: the probe suite (docs/robustness.md).  xb-probe sends
# every malformed variant of a valid message on every channel a process
# subscribes to; test_probes.sh runs it against each process.
PROBE_OBJS := $(patsubst %.c,$(BUILD)/obj/%.o,$(wildcard test/robustness/*.c))
PROBE_LIB_OBJS := $(filter-out $(BUILD)/obj/test/robustness/xb_probe.o,$(PROBE_OBJS))
$(BUILD)/test/xb-probe: $(PROBE_OBJS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $(PROBE_OBJS) $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/test/xb-probe

$(BUILD)/obj/test/robustness/unit/%.o: CFLAGS += -Itest/robustness
$(BUILD)/test/test_probe_gen: $(BUILD)/obj/test/robustness/unit/test_probe_gen.o $(PROBE_LIB_OBJS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(PROBE_LIB_OBJS) $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_probe_gen
INTEG_TESTS += test/robustness/test_probes.sh test/robustness/test_supervision.sh test/robustness/test_logs.sh \
               test/robustness/test_namespaces.sh

# make soak: a lockstep match with a fault every 20-60 s (test/robustness/soak.sh);
# SOAK_MINUTES (default 30), SOAK_SPEED (1), SOAK_SEED.  Not part of make test.
.PHONY: soak
soak: $(DEPS_STAMP)
	@$(MAKE) --no-print-directory -j$(JOBS) build-all
	@scripts/netns-run test/robustness/soak.sh
