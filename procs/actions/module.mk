# procs/actions/: the action layer (thesis §4.7.1-4.7.7): per-robot actions,
# the planner and collision checking, the catalogue avoidance, formations.
#   libactions.a   the pure library (tests and the closed-loop harness link it)
#   bin/actions    the process;  bin/actions-cmd  give a robot an action from the shell
ACTIONS_MAINS := $(BUILD)/obj/procs/actions/main.o $(BUILD)/obj/procs/actions/actions_cmd_main.o
ACTIONS_OBJS := $(filter-out $(ACTIONS_MAINS),$(call objs,procs/actions))
ACTIONS_LIB := $(BUILD)/libactions.a
$(BUILD)/obj/procs/actions/%.o: CFLAGS += -Iprocs/actions
$(BUILD)/obj/procs/actions/%.o: CXXFLAGS += -Iprocs/actions

$(ACTIONS_LIB): $(ACTIONS_OBJS)
	@rm -f $@; ar rcs $@ $^

$(BUILD)/bin/actions: $(BUILD)/obj/procs/actions/main.o $(ACTIONS_LIB) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LIB) $(XB_LIBS) $(XB_LDLIBS)
$(BUILD)/bin/actions-cmd: $(BUILD)/obj/procs/actions/actions_cmd_main.o $(ACTIONS_LIB) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LIB) $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/actions $(BUILD)/bin/actions-cmd

# Unit tests of the library (C, Check).
ACT_UNIT := $(patsubst procs/actions/test/%.c,$(BUILD)/test/%,$(wildcard procs/actions/test/test_act_*.c))
$(ACT_UNIT): $(BUILD)/test/%: $(BUILD)/obj/procs/actions/test/%.o $(ACTIONS_LIB) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(ACTIONS_LIB) $(XB_LIBS) $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(ACT_UNIT)
