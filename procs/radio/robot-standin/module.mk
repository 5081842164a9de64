# procs/radio/robot-standin/: robocon-tty, the RoboCon firmware host build of
# N robots on the far end of a tty (radio tests).  Needs the firmware branch's
# $(ROBOCON_HOST_LIB); compiled with its include path.
STANDIN_OBJS := $(call objs,procs/radio/robot-standin)
$(STANDIN_OBJS): CFLAGS += $(ROBOCON_CFLAGS) -Iprocs/radio
$(STANDIN_OBJS): $(GEN)/xb_robot_defaults.h

$(BUILD)/bin/robocon-tty: $(STANDIN_OBJS) $(BUILD)/obj/procs/radio/radio_tty.o $(ROBOCON_HOST_LIB) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $(STANDIN_OBJS) $(BUILD)/obj/procs/radio/radio_tty.o $(ROBOCON_HOST_LIB) $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/robocon-tty
