# procs/sim/: the physical simulator (C++17, Eigen) with the firmware in the loop.
#   libsim.a   physics world, detection model, scenario loading (tests link it directly)
#   bin/sim    the process: LCM wiring around libsim
SIM_LIB_OBJS := $(filter-out $(BUILD)/obj/procs/sim/main.o,$(call objs,procs/sim))
SIM_LIB := $(BUILD)/libsim.a
$(BUILD)/obj/procs/sim/%.o: CXXFLAGS += -Iprocs/sim -Iprocs/sim/render $(ROBOCON_CFLAGS)
$(BUILD)/obj/procs/sim/%.o: CXXFLAGS += -O3
SIM_DEPS = $(SIM_LIB) $(BUILD)/libsimrender.a $(ROBOCON_HOST_LIB) $(XB_LIBS)
SIM_LINK = $(SIM_LIB) $(BUILD)/libsimrender.a $(ROBOCON_HOST_LIB) $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS)

$(SIM_LIB): $(SIM_LIB_OBJS)
	@rm -f $@; ar rcs $@ $^

$(BUILD)/bin/sim: $(BUILD)/obj/procs/sim/main.o $(SIM_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(SIM_LINK)
BINS += $(BUILD)/bin/sim

SIM_TESTS := $(patsubst procs/sim/test/%.cpp,$(BUILD)/test/%,$(wildcard procs/sim/test/test_*.cpp))
$(SIM_TESTS): $(BUILD)/test/%: $(BUILD)/obj/procs/sim/test/%.o $(SIM_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(SIM_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(SIM_TESTS)

$(BUILD)/bench/bench_sim: $(BUILD)/obj/procs/sim/test/bench_sim.o $(SIM_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(SIM_LINK)
BENCHES += $(BUILD)/bench/bench_sim

INTEG_TESTS += $(sort $(wildcard procs/sim/test/test_*.sh))
