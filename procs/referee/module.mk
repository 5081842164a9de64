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
