# procs/tools/: lcm-dump (every log event as one JSON line) and small build tools.
$(BUILD)/bin/xb-cfg2h: $(BUILD)/obj/procs/tools/xb-cfg2h.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-cfg2h

$(BUILD)/lcm-dump.jar: procs/tools/lcm-dump/LcmDump.java procs/tools/lcm-dump/CheckedLog.java $(BUILD)/xbtypes.jar
	@mkdir -p $(BUILD)/lcm-dump-classes
	javac -nowarn -d $(BUILD)/lcm-dump-classes -cp /usr/share/java/lcm.jar:$(BUILD)/xbtypes.jar $(filter %.java,$^)
	jar cf $@ -C $(BUILD)/lcm-dump-classes .
$(BUILD)/bin/lcm-dump: procs/tools/lcm-dump/lcm-dump.sh $(BUILD)/lcm-dump.jar
	@mkdir -p $(@D)
	cp $< $@ && chmod +x $@
BINS += $(BUILD)/bin/lcm-dump

# Publishes encoded messages from files after checking the C bindings reproduce them.
$(BUILD)/bin/xb-lcm-send: $(BUILD)/obj/procs/tools/xb-lcm-send.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $(filter %.o,$^) $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-lcm-send

# One status line per second from PROC_STATUS (used by scripts/launch).
$(BUILD)/bin/xb-monitor: $(BUILD)/obj/procs/tools/xb-monitor.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-monitor

# The recorder of launch and the tests: lcm-logger without its losses.
$(BUILD)/bin/xb-logger: $(BUILD)/obj/procs/tools/xb-logger.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-logger

# The bare LCM hop of the chain benchmark.
$(BUILD)/bin/xb-lcm-hop: $(BUILD)/obj/procs/tools/xb-lcm-hop.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-lcm-hop

# Plays a log onto LCM through the checked reader (scripts/replay, launch's replay profile).
$(BUILD)/bin/xb-logplay: $(BUILD)/obj/procs/tools/xb-logplay.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-logplay

# Reads logs to their end through the checked reader and says what was lost (launch, soak).
$(BUILD)/bin/xb-logcheck: $(BUILD)/obj/procs/tools/xb-logcheck.o $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/xb-logcheck
