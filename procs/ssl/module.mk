# procs/ssl/: RoboCup SSL protocols <-> LCM (docs/ssl.md).
#   libsslmap.a   our .proto files compiled by protoc, the pure mappings, SSL log files, UDP sockets
#   ssl-bridge    live directions (vision, tracked, referee, simulation protocol)
#   lcm-to-ssllog, ssllog-to-lcm   log converters
#   ssl-log-recorder, ssl-log-player, ssl-vision-tracker-client   the league's Go tools (peers/)
PROTO_LIBS = $(shell pkg-config --libs protobuf 2>/dev/null)
SSL_PROTOS := $(wildcard procs/ssl/proto/*.proto)
SSL_PB_DIR := $(GEN)/ssl
SSL_PB_SRCS := $(patsubst procs/ssl/proto/%.proto,$(SSL_PB_DIR)/%.pb.cc,$(SSL_PROTOS))
SSL_PB_OBJS := $(patsubst $(SSL_PB_DIR)/%.pb.cc,$(BUILD)/obj/gen/ssl/%.pb.o,$(SSL_PB_SRCS))
SSL_PB_STAMP := $(SSL_PB_DIR)/.stamp

$(SSL_PB_STAMP): $(SSL_PROTOS) | $(DEPS_STAMP)
	@rm -rf $(SSL_PB_DIR) && mkdir -p $(SSL_PB_DIR)
	protoc -Iprocs/ssl/proto --cpp_out=$(SSL_PB_DIR) $(SSL_PROTOS)
	@touch $@
$(SSL_PB_DIR)/%.pb.cc $(SSL_PB_DIR)/%.pb.h: $(SSL_PB_STAMP) ;
$(BUILD)/obj/gen/ssl/%.pb.o: $(SSL_PB_DIR)/%.pb.cc $(SSL_PB_STAMP)
	@mkdir -p $(@D)
	$(Q)$(CXX) $(CXXFLAGS) -I$(SSL_PB_DIR) -w -c $< -o $@

SSL_DIR_OBJS := $(call objs,procs/ssl)
SSL_MAIN_OBJS := $(filter %_main.o,$(SSL_DIR_OBJS))
SSL_LIB_OBJS := $(filter-out $(SSL_MAIN_OBJS),$(SSL_DIR_OBJS))
# Every object here (and its tests) sees the generated protobuf headers.
$(SSL_DIR_OBJS) $(BUILD)/obj/procs/ssl/test/%.o: CXXFLAGS += -I$(SSL_PB_DIR) -Iprocs/ssl -Iprocs/sim/render
$(SSL_DIR_OBJS) $(BUILD)/obj/procs/ssl/test/%.o: CFLAGS += -Iprocs/ssl
$(SSL_DIR_OBJS) $(patsubst %.cpp,$(BUILD)/obj/%.o,$(wildcard procs/ssl/test/*.cpp)): | $(SSL_PB_STAMP)

$(BUILD)/libsslmap.a: $(SSL_LIB_OBJS) $(SSL_PB_OBJS)
	@rm -f $@; ar rcs $@ $^
SSL_LINK = $(BUILD)/libsslmap.a $(BUILD)/libxbcamera.a $(XB_LIBS) $(XB_LDLIBS) $(PROTO_LIBS) $(OPENCV_LIBS) -lz

define ssl_bin
$(BUILD)/bin/$(1): $(BUILD)/obj/procs/ssl/$(2)_main.o $(BUILD)/libsslmap.a $(BUILD)/libxbcamera.a $(XB_LIBS)
	@mkdir -p $$(@D)
	$$(CXX) $$(LDFLAGS) -o $$@ $$< $$(SSL_LINK)
BINS += $(BUILD)/bin/$(1)
endef
$(eval $(call ssl_bin,ssl-bridge,bridge))
$(eval $(call ssl_bin,lcm-to-ssllog,lcm_to_ssllog))
$(eval $(call ssl_bin,ssllog-to-lcm,ssllog_to_lcm))

SSL_UNIT := $(patsubst procs/ssl/test/%.cpp,%,$(wildcard procs/ssl/test/test_*.cpp))
$(foreach t,$(SSL_UNIT),$(eval $(BUILD)/test/$(t): $(BUILD)/obj/procs/ssl/test/$(t).o $(BUILD)/libsslmap.a $(BUILD)/libxbcamera.a $(XB_LIBS) ; \
    @mkdir -p $$(@D) && $$(CXX) $$(LDFLAGS) -o $$@ $$< $$(SSL_LINK) $$(CHECK_LIBS)))
UNIT_TESTS += $(patsubst %,$(BUILD)/test/%,$(SSL_UNIT))

# The league's Go tools (procs/ssl/peers/go.mod pins ssl-go-tools v1.12.0,
# go.sum is committed): built with the machine's Go, module and build caches
# inside build/, so a fresh clone needs only Go and the module proxy.  No Go:
# nothing is built here and the peer tests fail saying so.
GO := $(or $(shell command -v go 2>/dev/null),$(wildcard /usr/local/go/bin/go))
SSL_PEERS := ssl-log-recorder ssl-log-player ssl-vision-tracker-client
SSL_GOENV = GOPATH=$(abspath $(BUILD))/go GOMODCACHE=$(abspath $(BUILD))/go/mod GOCACHE=$(abspath $(BUILD))/go/cache \
            GOTOOLCHAIN=local GOFLAGS="-buildvcs=false -modcacherw -mod=readonly"
ifneq ($(GO),)
$(addprefix $(BUILD)/bin/,$(SSL_PEERS)): $(BUILD)/bin/%: procs/ssl/peers/go.mod procs/ssl/peers/go.sum
	@mkdir -p $(@D)
	@echo "  GO   $(@F) (ssl-go-tools, procs/ssl/peers)"
	$(Q)cd procs/ssl/peers && $(SSL_GOENV) nice -n 5 $(GO) build -o $(abspath $@) github.com/RoboCup-SSL/ssl-go-tools/cmd/$*
BINS += $(addprefix $(BUILD)/bin/,$(SSL_PEERS))
endif
INTEG_TESTS += procs/ssl/test/integ_ssl_peers.sh

# libFuzzer targets (clang, ASan + UBSan) built from the sources: SSL datagrams
# of every kind we receive, and SSL log files through ssllog-to-lcm.
SSL_FUZZ_SRCS := $(filter-out %_main.cpp procs/ssl/bridge.cpp procs/ssl/bridge_config.cpp procs/ssl/geometry_options.cpp \
                   procs/ssl/ssl_udp.c,$(wildcard procs/ssl/*.cpp procs/ssl/*.c))
define ssl_fuzzer
$(BUILD)/fuzz/$(1): procs/ssl/test/$(1).cpp $(SSL_FUZZ_SRCS) $(wildcard procs/ssl/*.h) $(SSL_PB_STAMP) $(FUZZ_MSG_LIB)
	@mkdir -p $$(@D) $$@-obj
	cd $$@-obj && for f in $(abspath $(filter %.c,$(SSL_FUZZ_SRCS)) lib/xb_params.c); do \
	    clang-14 -std=c11 -g -O1 -fsanitize=fuzzer-no-link,address,undefined -I$(abspath procs/ssl) -I$(abspath lib) -c $$$$f || exit 1; done
	clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -w \
	    -Ilib -Iprocs/ssl -Iprocs/sim/render -I$(SSL_PB_DIR) -I$(GEN)/cpp -I$(GEN)/c $(OPENCV_CFLAGS) -o $$@ $$< \
	    $(filter %.cpp,$(SSL_FUZZ_SRCS)) $(SSL_PB_SRCS) $$@-obj/*.o $(FUZZ_MSG_LIB) $(PROTO_LIBS) $(CONFIG_LIBS) $(LCM_LIBS) -lz -lm
	@rm -rf $$@-obj
FUZZERS += $(BUILD)/fuzz/$(1)
endef
$(eval $(call ssl_fuzzer,fuzz_ssl_packets))
$(eval $(call ssl_fuzzer,fuzz_ssl_log))
INTEG_TESTS += procs/ssl/test/integ_ssl_udp.sh
# A whole match as an SSL log needs the match's actions process.
ifneq ($(filter $(BUILD)/bin/actions,$(BINS)),)
INTEG_TESTS += procs/ssl/test/integ_ssl_match.sh
endif
