# lib/: code shared by several processes.
#   libxbcore.a  no LCM, no heap: codec, CRC, geometry, kinematics (also linked by the firmware)
#   libxb.a      host only: config loading, process harness, checked decoding, generated LCM types
XBCORE_SRCS := lib/xb_crc16.c lib/xb_packet.c lib/xb_protocol.c lib/xb_geom.c lib/xb_kinematics.c
XBCORE_OBJS := $(XBCORE_SRCS:%.c=$(BUILD)/obj/%.o)
XBHOST_OBJS := $(BUILD)/obj/lib/xb_params.o $(BUILD)/obj/lib/xb_proc.o $(BUILD)/obj/lib/xb_proc_clock.o \
               $(BUILD)/obj/lib/xb_proc_lockstep.o $(BUILD)/obj/lib/xb_proc_inputs.o $(BUILD)/obj/lib/xb_lockstep.o \
               $(BUILD)/obj/lib/xb_msg.o $(BUILD)/obj/lib/xb_field.o $(BUILD)/obj/lib/xb_opt.o $(BUILD)/obj/lib/xb_cfg.o \
               $(BUILD)/obj/lib/xb_logread.o $(BUILD)/obj/lib/xb_auth.o $(BUILD)/obj/lib/xb_sane.o

$(BUILD)/libxbcore.a: $(XBCORE_OBJS)
	@rm -f $@; ar rcs $@ $^
$(BUILD)/libxb.a: $(XBHOST_OBJS) $(GEN_C_OBJS)
	@rm -f $@; ar rcs $@ $^

# The checked decoder and the generated C types built for libFuzzer targets
# (clang, ASan + UBSan, coverage): every fuzz target that decodes LCM links it;
# with them the value checks, strict configs and numbers that the processes'
# input paths use (link $(CONFIG_LIBS) where a target loads a config).
FUZZ_LIB_SRCS := lib/xb_msg.c lib/xb_sane.c lib/xb_cfg.c lib/xb_params.c lib/xb_opt.c
FUZZ_MSG_LIB := $(BUILD)/fuzz/libxbmsg.a
$(FUZZ_MSG_LIB): $(FUZZ_LIB_SRCS) lib/xb_msg.h lib/xb_sane.h lib/xb_cfg.h lib/xb_params.h lib/xb_opt.h $(GEN_STAMP)
	@mkdir -p $(@D)/xbmsg-obj && rm -f $(@D)/xbmsg-obj/*.o
	cd $(@D)/xbmsg-obj && for f in $(abspath $(FUZZ_LIB_SRCS) $(GEN_C_SRCS)); do \
	    clang-14 -std=c11 -g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=nonnull-attribute \
	        -w -D_DEFAULT_SOURCE -I$(abspath lib) -I$(abspath $(GEN)/c) $(PKG_CFLAGS) \
	        -DXB_SOURCE_CONFIG_DIR='"$(CURDIR)/config"' -c $$f || exit 1; done
	@rm -f $@ && ar rcs $@ $(@D)/xbmsg-obj/*.o

# Link order: callers put their own objects first, then $(XB_LIBS) $(XB_LDLIBS).
XB_LIBS := $(BUILD)/libxb.a $(BUILD)/libxbcore.a
# libcrypto: HMAC-SHA-256 of signed commands (xb_auth.c).
CRYPTO_LIBS = $(shell pkg-config --libs libcrypto 2>/dev/null)
XB_LDLIBS = $(LCM_LIBS) $(CONFIG_LIBS) $(CRYPTO_LIBS) -lm

# Java bindings for lcm-spy and lcm-dump.
$(BUILD)/xbtypes.jar: $(GEN_STAMP)
	@mkdir -p $(BUILD)/java-classes
	javac -nowarn -d $(BUILD)/java-classes -cp /usr/share/java/lcm.jar $$(find $(GEN)/java -name '*.java')
	jar cf $@ -C $(BUILD)/java-classes .
JARS += $(BUILD)/xbtypes.jar

# The robot parameters compiled into the firmware: generated from the same config file.
$(GEN)/xb_robot_defaults.h: config/robot-lukas.cfg $(BUILD)/bin/xb-cfg2h
	$(BUILD)/bin/xb-cfg2h $< > $@.tmp && mv $@.tmp $@
