# procs/tools/: lcm-dump (every log event as one JSON line) and small build tools.
$(BUILD)/bin/xb-cfg2h: $(BUILD)/obj/procs/tools/xb-cfg2h.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-cfg2h
