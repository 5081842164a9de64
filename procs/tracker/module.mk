# procs/tracker/: the tracker process (object management, Kalman filters,
# path buffer), its pure library, tests and benchmark.
TRACKER_LIB_OBJS := $(filter-out $(BUILD)/obj/procs/tracker/main.o,$(call objs,procs/tracker))
$(BUILD)/libtracker.a: $(TRACKER_LIB_OBJS)
	@rm -f $@; ar rcs $@ $^

$(BUILD)/bin/tracker: $(BUILD)/obj/procs/tracker/main.o $(BUILD)/libtracker.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/libtracker.a $(XB_LIBS) $(XB_LDLIBS)
BINS += $(BUILD)/bin/tracker

# Test scenes: ground truth and noisy detections, shared by tests, log generator and bench.
TRACKER_SCENE_OBJ := $(BUILD)/obj/procs/tracker/test/scene.o

$(BUILD)/test/test_tracker: $(BUILD)/obj/procs/tracker/test/test_tracker.o $(TRACKER_SCENE_OBJ) $(BUILD)/libtracker.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_tracker

$(BUILD)/test/test_tracker_cmds: $(BUILD)/obj/procs/tracker/test/test_tracker_cmds.o $(BUILD)/libtracker.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_tracker_cmds

# The tracker in the closed loop with the simulator's world and firmware (libsim), against its truth.
$(BUILD)/obj/procs/tracker/test/test_tracker_sim.o: CXXFLAGS += -Iprocs/tracker -Iprocs/sim -Iprocs/sim/render -Iprocs/sim/test $(ROBOCON_CFLAGS)
$(BUILD)/test/test_tracker_sim: $(BUILD)/obj/procs/tracker/test/test_tracker_sim.o $(BUILD)/libtracker.a $(SIM_DEPS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/libtracker.a $(SIM_LINK) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_tracker_sim

$(BUILD)/bin/tracker-scene-log: $(BUILD)/obj/procs/tracker/test/scene_log.o $(TRACKER_SCENE_OBJ) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LDLIBS)
BINS += $(BUILD)/bin/tracker-scene-log

$(BUILD)/bench/bench_tracker: $(BUILD)/obj/procs/tracker/test/bench_tracker.o $(TRACKER_SCENE_OBJ) $(BUILD)/libtracker.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LDLIBS)
BENCHES += $(BUILD)/bench/bench_tracker

INTEG_TESTS += procs/tracker/test/integ_tracker_replay.sh procs/tracker/test/integ_tracker_sim.sh \
               procs/tracker/test/integ_tracker_loop.sh

# libFuzzer target: decoded DETECTIONS / COMMANDS of any bytes into the tracker
# (clang with ASan + UBSan, built from the sources like test/fuzz).
TRACKER_FUZZ_SRCS := $(filter-out procs/tracker/main.cpp procs/tracker/log_replay.cpp,$(wildcard procs/tracker/*.cpp))
$(BUILD)/fuzz/fuzz_tracker: procs/tracker/test/fuzz_tracker.cpp $(TRACKER_FUZZ_SRCS) $(wildcard procs/tracker/*.h) lib/xb_geom.c $(FUZZ_MSG_LIB)
	@mkdir -p $(@D)
	clang-14 -std=c11 -g -O1 -fsanitize=fuzzer-no-link,address,undefined -Ilib -c lib/xb_geom.c -o $@-geom.o
	clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Ilib -I$(GEN)/cpp -I$(GEN)/c \
	    $(EIGEN_CFLAGS) -o $@ procs/tracker/test/fuzz_tracker.cpp $(TRACKER_FUZZ_SRCS) $@-geom.o $(FUZZ_MSG_LIB) \
	    $(LCM_LIBS) $(CONFIG_LIBS) -lm
	@rm -f $@-geom.o
FUZZERS += $(BUILD)/fuzz/fuzz_tracker
