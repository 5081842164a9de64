# procs/regie/: the team level, strategy agent and plays (docs/regie.md).
$(BUILD)/obj/procs/regie/test/%.o: CFLAGS += -Iprocs/regie
REGIE_OBJS := $(filter-out $(BUILD)/obj/procs/regie/main.o,$(call objs,procs/regie))
$(BUILD)/libregie.a: $(REGIE_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/bin/regie: $(BUILD)/obj/procs/regie/main.o $(BUILD)/libregie.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libregie.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/regie

$(BUILD)/test/test_regie: $(BUILD)/obj/procs/regie/test/test_regie.o $(BUILD)/libregie.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libregie.a $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_regie

$(BUILD)/bench/bench_regie: $(BUILD)/obj/procs/regie/test/bench_regie.o $(BUILD)/libregie.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libregie.a $(XB_LIBS) $(XB_LDLIBS)
BENCHES += $(BUILD)/bench/bench_regie
# The regie + actions cycle of a team per frame (regie's decision into the actions core).
$(BUILD)/obj/procs/regie/test/bench_cycle.o: CFLAGS += -Iprocs/actions -Ifirmware
$(BUILD)/bench/bench_cycle: $(BUILD)/obj/procs/regie/test/bench_cycle.o $(BUILD)/libregie.a $(BUILD)/libactions.a \
                            $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libregie.a $(BUILD)/libactions.a $(BUILD)/librobocon-host.a $(XB_LIBS) $(XB_LDLIBS)
BENCHES += $(BUILD)/bench/bench_cycle
BENCHES += procs/regie/test/bench_match_sim.sh

INTEG_TESTS += procs/regie/test/integ_regie_lockstep.sh

# The match tests need the actions process and lockstep (launch --speed): they
# join the integration tests once both are on the branch.
ifneq ($(filter $(BUILD)/bin/actions,$(BINS)),)
ifneq ($(shell grep -l -- '--speed' scripts/launch 2>/dev/null),)
INTEG_TESTS += procs/regie/test/integ_match_pingpong.sh procs/regie/test/integ_match_5v5.sh
BENCHES += procs/regie/test/bench_match_chain.sh
# CPU seconds per simulated second of every process of the chain (load-independent).
BENCHES += procs/regie/test/bench_chain_cpu.sh
endif
endif

# libFuzzer: the expression compiler and evaluator on arbitrary text (play files).
$(BUILD)/fuzz/fuzz_regie_expr: procs/regie/test/fuzz_regie_expr.c procs/regie/expr.c procs/regie/regie_vars.c procs/regie/*.h
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/regie -o $@ procs/regie/test/fuzz_regie_expr.c procs/regie/expr.c procs/regie/regie_vars.c -lm
FUZZERS += $(BUILD)/fuzz/fuzz_regie_expr
