# procs/referee/: the automatic referee (docs/referee.md).
$(BUILD)/obj/procs/referee/test/%.o: CFLAGS += -Iprocs/referee
REFEREE_OBJS := $(filter-out $(BUILD)/obj/procs/referee/main.o,$(call objs,procs/referee))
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
