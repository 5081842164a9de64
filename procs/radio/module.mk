# procs/radio/: the radio process (commands -> packets, serial modem or simulator link).
RADIO_OBJS := $(filter-out $(BUILD)/obj/procs/radio/radio_main.o,$(call objs,procs/radio))
$(BUILD)/libradio.a: $(RADIO_OBJS)
	@rm -f $@; ar rcs $@ $^
RADIO_LIBS := $(BUILD)/libradio.a

$(BUILD)/bin/radio: $(BUILD)/obj/procs/radio/radio_main.o $(RADIO_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(RADIO_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(SERIAL_LIBS)
BINS += $(BUILD)/bin/radio
