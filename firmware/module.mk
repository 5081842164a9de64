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
FW_TEST_HELPERS := $(patsubst %.c,$(BUILD)/obj-fwhost/%.o,$(filter-out firmware/test/test_%.c firmware/test/qemu_check.c,$(wildcard firmware/test/*.c)))
FW_UNIT_TESTS := $(patsubst firmware/test/%.c,$(BUILD)/test/fw_%,$(wildcard firmware/test/test_*.c))
$(FW_UNIT_TESTS): $(BUILD)/test/fw_%: $(BUILD)/obj-fwhost/firmware/test/%.o $(FW_TEST_HELPERS) $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(FW_TEST_HELPERS) $(ROBOCON_HOST_LIB) $(BUILD)/libxbcore.a $(CHECK_LIBS) -lm
UNIT_TESTS += $(FW_UNIT_TESTS)
BINS += $(ROBOCON_HOST_LIB)

-include $(shell find $(BUILD)/obj-fwhost -name '*.d' 2>/dev/null)

# ---- STM32F405 image (arm-none-eabi-gcc, newlib-nano, own startup and linker script) ----
ARM_CC := arm-none-eabi-gcc
ARM_SIZE := arm-none-eabi-size
ARM_OBJCOPY := arm-none-eabi-objcopy
RC_TEAM ?= 0
RC_ID ?= 0
ARM_ARCH := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
ARM_CFLAGS := $(ARM_ARCH) -std=c11 -O2 -g -Wall -Wextra -Wdouble-promotion -ffunction-sections -fdata-sections \
              -DXB_REAL_FLOAT -DRC_TEAM=$(RC_TEAM) -DRC_ID=$(RC_ID) -Ilib -Ifirmware -I$(GEN)
ARM_LDFLAGS := $(ARM_ARCH) --specs=nano.specs -nostartfiles -Wl,--gc-sections -Wl,-Map=$(BUILD)/firmware/robocon-stm32f405.map \
               -T firmware/hal/stm32f405/stm32f405.ld
FW_ARM_SRCS := $(FW_CORE_SRCS) $(wildcard firmware/hal/stm32f405/*.c) lib/xb_geom.c lib/xb_kinematics.c \
               lib/xb_crc16.c lib/xb_packet.c lib/xb_protocol.c
FW_ARM_OBJS := $(FW_ARM_SRCS:%.c=$(BUILD)/obj-arm/%.o)
FW_ELF := $(BUILD)/firmware/robocon-stm32f405.elf
FW_BIN := $(BUILD)/firmware/robocon-stm32f405.bin

$(BUILD)/obj-arm/%.o: %.c $(GEN)/xb_robot_defaults.h
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(FW_ELF): $(FW_ARM_OBJS) firmware/hal/stm32f405/stm32f405.ld
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_LDFLAGS) -o $@ $(FW_ARM_OBJS) -lm
	@$(ARM_SIZE) $@ | awk 'NR==2 { printf "robocon-stm32f405: flash %d bytes (text %d + data %d) of 1048576, RAM %d bytes (data %d + bss %d) of 131072\n", $$1+$$2, $$1, $$2, $$2+$$3, $$2, $$3 }'

$(FW_BIN): $(FW_ELF)
	$(ARM_OBJCOPY) -O binary $< $@

firmware: $(FW_BIN)
	@$(ARM_SIZE) $(FW_ELF)

-include $(shell find $(BUILD)/obj-arm -name '*.d' 2>/dev/null)

# ---- QEMU test: the image in qemu-system-arm, checked over USART1 (Unix socket, no network) ----
QEMU_CHECK := $(BUILD)/test/qemu_check
$(QEMU_CHECK): $(BUILD)/obj/firmware/test/qemu_check.o $(BUILD)/libxbcore.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(BUILD)/libxbcore.a -lm

qemu-test: $(FW_ELF) $(QEMU_CHECK)
	XB_BUILD=$(abspath $(BUILD)) firmware/test/qemu-test.sh

BINS += $(FW_BIN) $(QEMU_CHECK)
INTEG_TESTS += firmware/test/qemu-test.sh
