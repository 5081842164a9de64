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

# libFuzzer target: any bytes as OBJECTS into control's pose step (checked decoder, value sanity).
CONTROL_FUZZ_SRCS := $(filter-out procs/control/main.c,$(wildcard procs/control/*.c))
$(BUILD)/fuzz/fuzz_control_objects: procs/control/test/fuzz_control_objects.c test/fuzz/fuzz_records.h $(CONTROL_FUZZ_SRCS) procs/control/*.h \
                                    lib/xb_geom.c $(FUZZ_MSG_LIB) | $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/control -Itest/fuzz -I$(GEN)/c -o $@ procs/control/test/fuzz_control_objects.c \
	    $(CONTROL_FUZZ_SRCS) lib/xb_geom.c $(FUZZ_MSG_LIB) $(LCM_LIBS) $(CONFIG_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_control_objects
