# procs/vision/: vision-capture, teach-colors, vision (§4.6).
#   libxbvision.a   plain C core: LUT, classification + segmentation, jersey (no LCM, no OpenCV)
#   libxbvisionpp.a C++ around it: teaching, pixel->field, frame pipeline (OpenCV)
XBV_C_OBJS := $(BUILD)/obj/procs/vision/xbv_lut.o $(BUILD)/obj/procs/vision/xbv_segment.o $(BUILD)/obj/procs/vision/xbv_classify.o \
              $(BUILD)/obj/procs/vision/xbv_jersey.o
XBV_PP_OBJS := $(BUILD)/obj/procs/vision/teach.o $(BUILD)/obj/procs/vision/teach_load.o \
               $(BUILD)/obj/procs/vision/colour_model.o $(BUILD)/obj/procs/vision/refine.o \
               $(BUILD)/obj/procs/vision/refine_log.o $(BUILD)/obj/procs/vision/xbv_frame_view.o \
               $(BUILD)/obj/procs/vision/vision_loop.o $(BUILD)/obj/procs/vision/frame_publisher.o \
               $(BUILD)/obj/procs/vision/pixel_to_field.o \
               $(BUILD)/obj/procs/vision/pipeline.o
$(BUILD)/obj/procs/vision/%.o: CFLAGS += -O3
$(BUILD)/obj/procs/vision/%.o: CXXFLAGS += -O3

$(BUILD)/libxbvision.a: $(XBV_C_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/libxbvisionpp.a: $(XBV_PP_OBJS)
	@rm -f $@; ar rcs $@ $^
XBV_CAPTURE_OBJS := $(BUILD)/obj/procs/vision/capture_source.o $(BUILD)/obj/procs/vision/capture_thread.o
XBV_LIBS = $(BUILD)/libxbvisionpp.a $(BUILD)/libxbvision.a $(BUILD)/libxbcamera.a
XBV_TEST_LIBS = $(BUILD)/libxbvisionpp.a $(BUILD)/libxbvision.a $(BUILD)/libsimrender.a

# Unit tests: procs/vision/test/test_*.cpp, each linked with the renderer.
XBV_UNIT_TESTS := $(patsubst procs/vision/test/%.cpp,$(BUILD)/test/%,$(wildcard procs/vision/test/test_*.cpp))
XBV_TEST_OBJS := $(BUILD)/obj/procs/vision/test/scenes.o $(BUILD)/obj/procs/vision/test/scoring.o
$(XBV_UNIT_TESTS): $(BUILD)/test/%: $(BUILD)/obj/procs/vision/test/%.o $(XBV_TEST_OBJS) $(XBV_TEST_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(XBV_TEST_OBJS) $(XBV_TEST_LIBS) $(XB_LIBS) $(XB_LDLIBS) \
	    $(OPENCV_LIBS) $(CHECK_LIBS)
UNIT_TESTS += $(XBV_UNIT_TESTS)

$(BUILD)/bin/teach-colors: $(BUILD)/obj/procs/vision/teach_colors_main.o $(XBV_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(XBV_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS)
BINS += $(BUILD)/bin/teach-colors

$(BUILD)/bench/bench_vision: $(BUILD)/obj/procs/vision/bench/bench_vision.o $(BUILD)/obj/procs/vision/test/scenes.o \
                             $(XBV_TEST_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/obj/procs/vision/test/scenes.o $(XBV_TEST_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS)
BENCHES += $(BUILD)/bench/bench_vision procs/vision/bench/bench_two_cameras.sh

$(BUILD)/bin/vision: $(BUILD)/obj/procs/vision/vision_main.o $(XBV_CAPTURE_OBJS) $(XBV_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(XBV_CAPTURE_OBJS) $(XBV_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS) -pthread
BINS += $(BUILD)/bin/vision

$(BUILD)/bin/vision-capture: $(BUILD)/obj/procs/vision/vision_capture_main.o $(XBV_CAPTURE_OBJS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $^ $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS) -pthread
BINS += $(BUILD)/bin/vision-capture

# Integration test data: rendered frames, truth, labels, a bad FRAME.
$(BUILD)/test/xbv-render-frames: $(BUILD)/obj/procs/vision/test/render_frames_main.o \
                                 $(BUILD)/obj/procs/vision/test/scenes.o $(XBV_TEST_LIBS) $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/obj/procs/vision/test/scenes.o $(XBV_TEST_LIBS) $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS)
BINS += $(BUILD)/test/xbv-render-frames
INTEG_TESTS += procs/vision/test/integ_vision.sh procs/vision/test/integ_capture.sh procs/vision/test/integ_vision_capture.sh

$(BUILD)/fuzz/fuzz_segment: procs/vision/test/fuzz_segment.c procs/vision/xbv_segment.c procs/vision/xbv_classify.c \
                            procs/vision/xbv_lut.c procs/vision/*.h
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -o $@ procs/vision/test/fuzz_segment.c procs/vision/xbv_segment.c \
	    procs/vision/xbv_classify.c procs/vision/xbv_lut.c
FUZZERS += $(BUILD)/fuzz/fuzz_segment

$(BUILD)/fuzz/fuzz_frame_view: procs/vision/test/fuzz_frame_view.c procs/vision/xbv_frame_view.c \
                               procs/vision/xbv_frame_view.h $(GEN_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_FLAGS) -I$(GEN)/c -Iprocs/vision $(PKG_CFLAGS) -o $@ procs/vision/test/fuzz_frame_view.c \
	    procs/vision/xbv_frame_view.c $(GEN)/c/xb_frame_t.c $(LCM_LIBS)
FUZZERS += $(BUILD)/fuzz/fuzz_frame_view
