# procs/control/: manual control of any robot at any control level.
$(BUILD)/obj/procs/control/test/%.o: CFLAGS += -Iprocs/control
CONTROL_OBJS := $(filter-out $(BUILD)/obj/procs/control/main.o,$(call objs,procs/control))
$(BUILD)/libcontrol.a: $(CONTROL_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/bin/control: $(BUILD)/obj/procs/control/main.o $(BUILD)/libcontrol.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libcontrol.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/control

$(BUILD)/test/test_control: $(BUILD)/obj/procs/control/test/test_control.o $(BUILD)/libcontrol.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libcontrol.a $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_control
