# ports/linux-lcd: fxr-lcd (ST7789/ILI9341 over spidev + libgpiod) and its tests.
#   make build/fxr-lcd     the program (libgpiod 1.x: pinned, see lcd_gpio.h)
#   make test-lcd-protocol the protocol unit tests (host_tests/test_lcd*.c)
#   make test-lcd-errors   fxr-lcd's error messages on this machine (no chip)
#   make test-gpio-vm      Debian's kernel under QEMU/TCG with gpio-sim and a
#                          recording SPI controller (ports/linux-lcd/vm)

LCD_DIR    := ports/linux-lcd
LCD_SRC    := $(LCD_DIR)/panel.c $(LCD_DIR)/panel_model.c $(LCD_DIR)/frames.c \
              $(LCD_DIR)/spidev.c $(LCD_DIR)/lcd_gpio_v1.c $(LCD_DIR)/lcd_async.c $(LCD_DIR)/fxr_lcd.c
# Scene files: the hosted loader and the core bridge (float -> fxr_scene).
LCD_HOSTED_SRC := ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/core_bridge.c ports/hosted/texture_host.c \
              ports/hosted/ply_file.c ports/hosted/mesh_host.c
LCD_HDR    := $(wildcard $(LCD_DIR)/*.h ports/hosted/*.h)
LCD_OBJ    := $(LCD_SRC:%.c=$(BUILD)/lcd/%.o) $(LCD_HOSTED_SRC:%.c=$(BUILD)/lcd/%.o)
LCD_CFLAGS := -std=c99 -pedantic -Wall -Wextra -Werror -O2 -g -Icore/include -I$(LCD_DIR) -Iports/hosted $(CORE_DEFS)
LCD_GPIOD_VERSION := $(shell pkg-config --modversion libgpiod 2>/dev/null)
LCD_VM_DIR := $(BUILD)/lcd-vm

ALL_TARGETS += $(BUILD)/fxr-lcd
# The protocol layer, the controller model and the frame sources are plain
# C: the unit tests link them into build/fxr-tests.
TEST_SRCS += $(LCD_DIR)/panel.c $(LCD_DIR)/panel_model.c $(LCD_DIR)/frames.c $(LCD_DIR)/lcd_async.c
TEST_LIBS += -pthread
# test-gpio-vm is always listed: without QEMU or busybox-static its script
# fails naming what is missing (make test installs them first: scripts/deps).
TEST_TARGETS += test-lcd-errors test-gpio-vm
TEST_PREBUILD += $(BUILD)/fxr-lcd $(LCD_VM_DIR)/fxr-lcd $(LCD_VM_DIR)/lcd-vm-check

.PHONY: lcd-gpiod-check test-lcd-protocol test-lcd-errors test-gpio-vm

lcd-gpiod-check:
	@case "$(LCD_GPIOD_VERSION)" in \
	  1.*) ;; \
	  "") echo "fxr-lcd: libgpiod not found by pkg-config: install libgpiod-dev (scripts/deps lcd)" >&2; exit 1 ;; \
	  *) echo "fxr-lcd: libgpiod $(LCD_GPIOD_VERSION): only the 1.x (v1) API is supported so far (lcd_gpio_v1.c)" >&2; exit 1 ;; \
	esac

$(BUILD)/lcd/%.o: %.c $(LCD_HDR) $(CORE_HDR) | lcd-gpiod-check
	@mkdir -p $(@D)
	$(CC) $(LCD_CFLAGS) $(DEPFLAGS) -c $< -o $@

# ports/hosted is C11 code (as the host port builds it)
$(BUILD)/lcd/ports/hosted/%.o: ports/hosted/%.c $(LCD_HDR) $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) -std=c11 -Wall -Wextra -Werror -O2 -g -Icore/include -Iports/hosted $(CORE_DEFS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/fxr-lcd: $(LCD_OBJ) $(LIBFXR)
	$(CC) -pthread -o $@ $(LCD_OBJ) $(LIBFXR) $(shell pkg-config --libs libgpiod 2>/dev/null || echo -lgpiod) -lm

test-lcd-protocol: $(BUILD)/fxr-tests
	ASAN_OPTIONS=detect_leaks=1 $(BUILD)/fxr-tests test_lcd

test-lcd-errors: $(BUILD)/fxr-lcd
	@$(LCD_DIR)/test-errors.sh $(BUILD)/fxr-lcd

# ---- the VM test -------------------------------------------------------
# Static binaries for the initramfs (no loader or libraries to copy).
$(LCD_VM_DIR)/fxr-lcd: $(LCD_OBJ) $(LIBFXR)
	@mkdir -p $(@D)
	$(CC) -static -pthread -o $@ $(LCD_OBJ) $(LIBFXR) -l:libgpiod.a -lm

$(LCD_VM_DIR)/lcd-vm-check: $(LCD_DIR)/vm/lcd_vm_check.c $(LCD_DIR)/panel.c $(LCD_DIR)/panel_model.c $(LCD_HDR)
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -g -I$(LCD_DIR) -static -o $@ \
	    $(LCD_DIR)/vm/lcd_vm_check.c $(LCD_DIR)/panel.c $(LCD_DIR)/panel_model.c

test-gpio-vm: $(BUILD)/fxr-lcd $(LCD_VM_DIR)/fxr-lcd $(LCD_VM_DIR)/lcd-vm-check
	@$(LCD_DIR)/vm/run-vm-test.sh $(LCD_VM_DIR) $(BUILD)/fxr-lcd
