# procs/viewer/: the field window `viewer` (§4.4, §4.5): live, on a log, headless.
#   libxbviewer.a    pure logic, no Qt: world model, transform, log index and player, gestures
#   libxbviewerqt.a  drawing (one layer per topic), widgets, headless renderer (Qt 6 widgets)
QT_CFLAGS = $(shell pkg-config --cflags Qt6Widgets 2>/dev/null)
QT_LIBS = $(shell pkg-config --libs Qt6Widgets 2>/dev/null)

VIEWER_CORE := transform world names log_index log_player interaction projector info
VIEWER_CORE_OBJS := $(VIEWER_CORE:%=$(BUILD)/obj/procs/viewer/%.o)
VIEWER_QT_OBJS := $(filter-out $(VIEWER_CORE_OBJS) $(BUILD)/obj/procs/viewer/main.o,$(call objs,procs/viewer))
# Qt is built position-independent with reduced relocations: its users must be -fPIC.
$(BUILD)/obj/procs/viewer/%.o: CXXFLAGS += $(QT_CFLAGS) -fPIC

$(BUILD)/libxbviewer.a: $(VIEWER_CORE_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/libxbviewerqt.a: $(VIEWER_QT_OBJS)
	@rm -f $@; ar rcs $@ $^
VIEWER_LIBS = $(BUILD)/libxbviewerqt.a $(BUILD)/libxbviewer.a $(BUILD)/libxbvision.a $(BUILD)/libsimrender.a
VIEWER_LDLIBS = $(QT_LIBS) $(OPENCV_LIBS) -pthread

$(BUILD)/bin/viewer: $(BUILD)/obj/procs/viewer/main.o $(VIEWER_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(VIEWER_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(VIEWER_LDLIBS)
BINS += $(BUILD)/bin/viewer

# Unit tests: procs/viewer/test/test_viewer_*.cpp (Check).
VIEWER_UNIT_TESTS := $(patsubst procs/viewer/test/%.cpp,$(BUILD)/test/%,$(wildcard procs/viewer/test/test_viewer_*.cpp))
$(VIEWER_UNIT_TESTS): $(BUILD)/test/%: $(BUILD)/obj/procs/viewer/test/%.o $(BUILD)/obj/procs/viewer/test/logs.o \
                      $(VIEWER_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/obj/procs/viewer/test/logs.o $(VIEWER_LIBS) $(XB_LIBS) $(XB_LDLIBS) \
	    $(VIEWER_LDLIBS) $(CHECK_LIBS)
UNIT_TESTS += $(VIEWER_UNIT_TESTS)

# Test and benchmark logs.
$(BUILD)/test/viewer-testlog: $(BUILD)/obj/procs/viewer/test/testlog_main.o $(BUILD)/obj/procs/viewer/test/logs.o \
                              $(BUILD)/libsimrender.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LDLIBS) $(OPENCV_LIBS)
BINS += $(BUILD)/test/viewer-testlog

# Benchmarks: drawing, seeking, rendering (the script makes the logs).
$(BUILD)/bench/bench_viewer: $(BUILD)/obj/procs/viewer/bench/bench_viewer.o $(VIEWER_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(VIEWER_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(VIEWER_LDLIBS)
BINS += $(BUILD)/bench/bench_viewer
BENCHES += procs/viewer/bench/bench_viewer.sh
$(BUILD)/test/viewer-probe: $(BUILD)/obj/procs/viewer/test/probe_main.o
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(OPENCV_LIBS)
BINS += $(BUILD)/test/viewer-probe
INTEG_TESTS += procs/viewer/test/integ_viewer_gui.sh procs/viewer/test/integ_viewer_render.sh

# libFuzzer: log files and single messages through the index, player and world model
# (the checked decoder: the shared fuzz-instrumented $(FUZZ_MSG_LIB)).
VIEWER_FUZZ_SRCS := procs/viewer/test/fuzz_viewer.cpp $(addprefix procs/viewer/,world.cpp names.cpp log_index.cpp log_player.cpp)
$(BUILD)/fuzz/fuzz_viewer: $(VIEWER_FUZZ_SRCS) procs/viewer/*.hpp lib/xb_msg.hpp $(FUZZ_MSG_LIB)
	@mkdir -p $(@D)
	$(Q)clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
	    -Ilib $(INCLUDES) -o $@ $(VIEWER_FUZZ_SRCS) $(FUZZ_MSG_LIB) $(LCM_LIBS)
FUZZERS += $(BUILD)/fuzz/fuzz_viewer
