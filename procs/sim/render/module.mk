# procs/sim/render/: the camera renderer (render.h), linked by sim and by the vision tests.
#   libxbcamera.a   the OpenCV camera model alone (YAML, projection) for the vision
#   libsimrender.a  camera model + renderer
SIMRENDER_OBJS := $(call objs,procs/sim/render)
$(BUILD)/libxbcamera.a: $(BUILD)/obj/procs/sim/render/camera.o
	@rm -f $@; ar rcs $@ $^
$(BUILD)/libsimrender.a: $(SIMRENDER_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/obj/procs/sim/render/%.o $(BUILD)/obj/procs/sim/render/test/%.o: CXXFLAGS += -O3

$(BUILD)/test/test_render: $(BUILD)/obj/procs/sim/render/test/test_render.o $(BUILD)/libsimrender.a $(XB_LIBS)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) -o $@ $< $(BUILD)/libsimrender.a $(XB_LIBS) $(XB_LDLIBS) $(OPENCV_LIBS) $(CHECK_LIBS)
UNIT_TESTS += $(BUILD)/test/test_render
