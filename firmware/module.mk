# firmware/: RoboCon (§3.5).
#   $(BUILD)/librobocon-host.a  the controller + host HAL, float (-DXB_REAL_FLOAT), for
#                               unit tests and the simulator; link it before libxbcore.a:
#                               $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a -lm, compile with $(ROBOCON_CFLAGS)
#   make firmware               build/firmware/robocon-stm32f405.elf/.bin (arm-none-eabi-gcc)
#   make qemu-test              that image in qemu-system-arm -M netduinoplus2, checked over USART1
FW_DOUBLE_PROMOTION := -Wdouble-promotion
FW_CFLAGS = -std=c11 -O2 -g -Wall -Wextra $(FW_DOUBLE_PROMOTION) -Werror=implicit-function-declaration \
             -DXB_REAL_FLOAT -Ilib -Ifirmware -I$(GEN) $(SANFLAGS)
ROBOCON_CFLAGS := -Ifirmware
FW_CORE_SRCS := $(wildcard firmware/*.c)
FW_HOST_SRCS := $(FW_CORE_SRCS) $(wildcard firmware/hal/host/*.c) lib/xb_geom.c lib/xb_kinematics.c
FW_HOST_OBJS := $(FW_HOST_SRCS:%.c=$(BUILD)/obj-fwhost/%.o)
ROBOCON_HOST_LIB := $(BUILD)/librobocon-host.a

$(BUILD)/obj-fwhost/%.o: %.c $(GEN)/xb_robot_defaults.h
	@mkdir -p $(@D)
	$(CC) $(FW_CFLAGS) $(shell pkg-config --cflags check 2>/dev/null) $(DEPFLAGS) -c $< -o $@

# Check's assertion macros pass floats to printf-like code; tests use M_PI.
$(BUILD)/obj-fwhost/firmware/test/%.o: FW_DOUBLE_PROMOTION := -D_DEFAULT_SOURCE

$(ROBOCON_HOST_LIB): $(FW_HOST_OBJS)
	@rm -f $@; ar rcs $@ $^

# Unit tests: firmware/test/test_*.c, each linked with the host library.
FW_TEST_HELPERS := $(patsubst %.c,$(BUILD)/obj-fwhost/%.o,$(filter-out firmware/test/test_%.c,$(wildcard firmware/test/*.c)))
FW_UNIT_TESTS := $(patsubst firmware/test/%.c,$(BUILD)/test/fw_%,$(wildcard firmware/test/test_*.c))
$(FW_UNIT_TESTS): $(BUILD)/test/fw_%: $(BUILD)/obj-fwhost/firmware/test/%.o $(FW_TEST_HELPERS) $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(FW_TEST_HELPERS) $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a $(CHECK_LIBS) -lm
UNIT_TESTS += $(FW_UNIT_TESTS)
BINS += $(ROBOCON_HOST_LIB)

-include $(shell find $(BUILD)/obj-fwhost -name '*.d' 2>/dev/null)
