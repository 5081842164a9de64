# procs/referee/: the automatic referee (docs/referee.md).
$(BUILD)/obj/procs/referee/test/%.o: CFLAGS += -Iprocs/referee
REFEREE_OBJS := $(filter-out $(addprefix $(BUILD)/obj/procs/referee/,main.o referee_cmd.o match_monitor.o),$(call objs,procs/referee))
$(BUILD)/libreferee.a: $(REFEREE_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/bin/referee: $(BUILD)/obj/procs/referee/main.o $(BUILD)/libreferee.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libreferee.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/referee

$(BUILD)/test/test_referee: $(BUILD)/obj/procs/referee/test/test_referee.o $(BUILD)/libreferee.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libreferee.a $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_referee

$(BUILD)/bin/referee-cmd: $(BUILD)/obj/procs/referee/referee_cmd.o $(BUILD)/libreferee.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libreferee.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/referee-cmd

$(BUILD)/bin/match-monitor: $(BUILD)/obj/procs/referee/match_monitor.o $(BUILD)/libreferee.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libreferee.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/match-monitor
INTEG_TESTS += procs/referee/test/integ_referee_regie.sh

# libFuzzer: a person's commands (text from USER_REFEREE) into the referee.
REFEREE_SRCS := $(filter-out procs/referee/main.c procs/referee/referee_cmd.c procs/referee/match_monitor.c,$(wildcard procs/referee/*.c))
$(BUILD)/fuzz/fuzz_referee_manual: procs/referee/test/fuzz_referee_manual.c $(REFEREE_SRCS) lib/xb_field.c lib/xb_params.c lib/xb_cfg.c lib/xb_sane.c procs/referee/*.h | $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/referee -I$(GEN)/c -I$(GEN) $(PKG_CFLAGS) -o $@ $< $(REFEREE_SRCS) \
	    lib/xb_field.c lib/xb_params.c lib/xb_cfg.c lib/xb_sane.c $(CONFIG_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_referee_manual
