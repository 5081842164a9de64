# procs/actions/: the action layer (thesis §4.7.1-4.7.7): per-robot actions,
# the planner and collision checking, the catalogue avoidance, formations.
#   libactions.a   the pure library (tests and the closed-loop harness link it)
#   bin/actions    the process;  bin/actions-cmd  give a robot an action from the shell
#   bin/formation-cmd  group robots as a formation and move it from the shell
ACTIONS_MAINS := $(BUILD)/obj/procs/actions/main.o $(BUILD)/obj/procs/actions/actions_cmd_main.o \
                 $(BUILD)/obj/procs/actions/formation_cmd_main.o
ACTIONS_OBJS := $(filter-out $(ACTIONS_MAINS),$(call objs,procs/actions))
ACTIONS_LIB := $(BUILD)/libactions.a
$(BUILD)/obj/procs/actions/%.o: CFLAGS += -Iprocs/actions -Ifirmware
$(BUILD)/obj/procs/actions/%.o: CXXFLAGS += -Iprocs/actions -Ifirmware
# The catalogue checks the firmware's own track shapes (rc_track_point).
ACTIONS_LINK = $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS) $(XB_LDLIBS)

$(ACTIONS_LIB): $(ACTIONS_OBJS)
	@rm -f $@; ar rcs $@ $^

$(BUILD)/bin/actions: $(BUILD)/obj/procs/actions/main.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK)
$(BUILD)/bin/actions-cmd: $(BUILD)/obj/procs/actions/actions_cmd_main.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK)
$(BUILD)/bin/formation-cmd: $(BUILD)/obj/procs/actions/formation_cmd_main.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK)
BINS += $(BUILD)/bin/actions $(BUILD)/bin/actions-cmd $(BUILD)/bin/formation-cmd

# Unit tests of the library (C, Check).
ACT_UNIT := $(patsubst procs/actions/test/%.c,$(BUILD)/test/%,$(wildcard procs/actions/test/test_act_*.c))
$(ACT_UNIT): $(BUILD)/test/%: $(BUILD)/obj/procs/actions/test/%.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(ACT_UNIT)

# Closed-loop tests (C++): the simulator with the firmware, the tracker, the
# radio logic and the actions library, stepped frame by frame in one process
# (procs/actions/test/loop.h).
ACT_LOOP_OBJ := $(BUILD)/obj/procs/actions/test/loop.o
$(BUILD)/obj/procs/actions/test/%.o: CXXFLAGS += -Iprocs/sim -Iprocs/sim/render -Iprocs/tracker -Iprocs/radio
ACT_LOOP_LINK = $(ACT_LOOP_OBJ) $(ACTIONS_LIB) $(BUILD)/libtracker.a $(BUILD)/libradio.a $(SIM_LINK)
# (this fragment is read before procs/sim's: its libraries are named here, not through SIM_DEPS)
ACT_LOOP_DEPS := $(ACT_LOOP_OBJ) $(ACTIONS_LIB) $(BUILD)/libtracker.a $(BUILD)/libradio.a $(BUILD)/libsim.a \
                 $(BUILD)/libsimrender.a $(BUILD)/librobocon-host.a $(XB_LIBS)
ACT_LOOP_TESTS := $(patsubst procs/actions/test/%.cpp,$(BUILD)/test/%,$(wildcard procs/actions/test/test_act_loop_*.cpp))
$(ACT_LOOP_TESTS): $(BUILD)/test/%: $(BUILD)/obj/procs/actions/test/%.o $(ACT_LOOP_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(ACT_LOOP_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(ACT_LOOP_TESTS)

# Process-level tests (scripts/netns-run, launch, logs checked with lcm-dump).
INTEG_TESTS += $(sort $(wildcard procs/actions/test/test_*.sh))

# Planning time per robot with 21 moving obstacles (goal < 0.2 ms), beside baselines.
$(BUILD)/bench/bench_act_planner: $(BUILD)/obj/procs/actions/test/bench_act_planner.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK)
BENCHES += $(BUILD)/bench/bench_act_planner

# libFuzzer target: any sequence of OBJECTS, ACTIONS, USER and PATHS through the
# checked decoder into the action core (the firmware's track shapes linked as built).
ACTIONS_FUZZ_SRCS := $(filter-out procs/actions/main.c procs/actions/%_main.c,$(wildcard procs/actions/*.c))
$(BUILD)/fuzz/fuzz_actions: procs/actions/test/fuzz_actions.c test/fuzz/fuzz_records.h $(ACTIONS_FUZZ_SRCS) procs/actions/*.h \
                            $(FUZZ_MSG_LIB) $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a | $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -D_DEFAULT_SOURCE -Iprocs/actions -Ifirmware -Itest/fuzz -I$(GEN)/c -I$(GEN) $(PKG_CFLAGS) \
	    -DXB_SOURCE_CONFIG_DIR='"$(CURDIR)/config"' -o $@ $< $(ACTIONS_FUZZ_SRCS) lib/xb_field.c $(FUZZ_MSG_LIB) \
	    $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a $(LCM_LIBS) $(CONFIG_LIBS) -lm
FUZZERS += $(BUILD)/fuzz/fuzz_actions

# Formations (docs/formations.md): unit tests (C) and closed-loop tests (C++).
FM_UNIT := $(patsubst procs/actions/test/%.c,$(BUILD)/test/%,$(wildcard procs/actions/test/test_formation_*.c))
$(FM_UNIT): $(BUILD)/test/%: $(BUILD)/obj/procs/actions/test/%.o $(ACTIONS_LIB) $(BUILD)/librobocon-host.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(FM_UNIT)
FM_LOOP := $(patsubst procs/actions/test/%.cpp,$(BUILD)/test/%,$(wildcard procs/actions/test/test_formation_loop_*.cpp))
$(FM_LOOP): $(BUILD)/test/%: $(BUILD)/obj/procs/actions/test/%.o $(ACT_LOOP_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(ACT_LOOP_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(FM_LOOP)
