# fxr firmware: host build of the firmware main, `make test-firmware`,
# `make firmware-report`.  Targets come from ports/cortex-m/build.mk and
# ports/riscv/build.mk (FW_TARGETS); QEMU command lines from scripts/fw-run.
include ports/fw/rules.mk

.PHONY: firmware test-firmware test-firmware-run firmware-report fw-host fw-plugin fw-demo

FW_HOST_BINS = $(foreach e,$(FW_EXAMPLES),$(FW_OUT)/host/$(e) $(FW_OUT)/host/$(e)-b1)
FW_PLUGIN := $(FW_OUT)/fxr-insn-count.so
# The example whose figures the report quotes as the reference.
FW_REFERENCE ?= $(firstword $(FW_SCENES) $(FW_EXAMPLES))
comma := ,
fw_empty :=
fw_space := $(fw_empty) $(fw_empty)

# Host reference: same sources, sanitizers on (an out-of-bounds write in an
# example fails here first).  The -b1 build uses 1-row bands: its line must
# equal the 16-row one, which proves the CRC is independent of band height.
FW_HOST_CFLAGS = -std=c99 -Wall -Wextra -Werror -O1 -g $(SAN) -Icore/include -Iports/fw
$(FW_OUT)/host/common/%.o: %.c $(FW_HDRS)
	@mkdir -p $(@D)
	$(CC) $(FW_HOST_CFLAGS) $(DEPFLAGS) -c $< -o $@

# fw_host_image EXAMPLE, DIR-SUFFIX, EXTRA-DEFS (a per-scene core is shared by
# both variants: band rows do not enter the core)
define fw_host_image
FW_HOST_FLAGS_$(1)$(2) = $$(FW_DEFS) $$(FW_EXAMPLE_CORE_DEFS_$(1)) $$(FW_EXAMPLE_DEFS_$(1)) $(3)
$(FW_OUT)/host/obj-$(1)$(2)/%.o: %.c $(FW_HDRS) $(FW_EXAMPLE_DEPS_$(1))
	@mkdir -p $$(@D)
	$(CC) $$(FW_HOST_CFLAGS) $$(FW_HOST_FLAGS_$(1)$(2)) $$(FW_GEN_WARN) $(DEPFLAGS) -c $$< -o $$@
$(FW_OUT)/host/obj-$(1)$(2)/$(FW_OUT)/scenes/%.o: FW_GEN_WARN = $(FW_BAKED_WARN)
$(FW_OUT)/host/obj-$(1)$(2)/core/%.o: FW_GEN_WARN = $(FW_PRUNED_WARN)
$(FW_OUT)/host/obj-$(1)$(2)/tab.o: $(FW_OUT)/gen/tab-$(1).c $(FW_HDRS) $(FW_EXAMPLE_DEPS_$(1))
	@mkdir -p $$(@D)
	$(CC) $$(FW_HOST_CFLAGS) $$(FW_HOST_FLAGS_$(1)$(2)) $(DEPFLAGS) -c $$< -o $$@
$(FW_OUT)/host/$(1)$(2): $(FW_OUT)/host/obj-$(1)$(2)/tab.o $(patsubst %.c,$(FW_OUT)/host/obj-$(1)$(2)/%.o,$(call fw_image_srcs,$(1))) \
        $(patsubst %.c,$(FW_OUT)/host/common/%.o,$(FW_COMMON_SRCS) ports/fw/host_main.c) \
        $(if $(FW_EXAMPLE_CORE_DEFS_$(1)),$(patsubst %.c,$(FW_OUT)/host/obj-$(1)/%.o,$(CORE_SRC)),$(CORE_SAN_OBJ))
	$(CC) $(SAN) -o $$@ $$^
endef
$(foreach e,$(FW_EXAMPLES),$(eval $(call fw_host_image,$(e),,))$(eval $(call fw_host_image,$(e),-b1,-UFXR_FW_BAND_ROWS -DFXR_FW_BAND_ROWS=1)))

fw-host: $(FW_HOST_BINS)

# The instruction-count plugin (host shared object, QEMU's plugin ABI).
$(FW_PLUGIN): tools/qemu-plugin/insn_count.c tools/qemu-plugin/qemu_plugin_api.h
	@mkdir -p $(@D)
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -shared -fPIC -fvisibility=hidden -o $@ $<
fw-plugin: $(FW_PLUGIN)

# Every (target, example) image: fw_image (rules.mk) adds each ELF as a
# prerequisite of fw-elfs, test-firmware-run and firmware-report.
.PHONY: fw-elfs
firmware: fw-host fw-elfs
fw-elfs:

# The cross compilers and QEMU are checked first (one line naming what is
# missing, and the suite fails), before any image is built.
FW_TOOLS := arm-none-eabi-gcc riscv64-unknown-elf-gcc qemu-system-arm qemu-system-riscv32
test-firmware:
	@missing=""; for t in $(FW_TOOLS); do command -v $$t >/dev/null || missing="$$missing $$t"; done; \
	    if [ -n "$$missing" ]; then echo "test-firmware: cannot run:$$missing not installed (scripts/deps firmware)" >&2; exit 1; fi
	@$(MAKE) --no-print-directory test-firmware-run

test-firmware-run: fw-host
	@scripts/fw-test $(FW_OUT) "$(FW_TARGETS)" "$(FW_EXAMPLES)"

firmware-report: fw-host $(FW_PLUGIN) fw-reference-build $(BUILD)/fxr-bench
	@MAKE="$(MAKE)" JOBS=$(JOBS) FW_SCENES="$(FW_SCENES)" FW_SCENE_SCRATCH=$(FW_SCENE_SCRATCH) FW_BAND_ROWS=$(FW_BAND_ROWS) \
	    FW_REF_OUT=$(FW_REF_OUT) FW_REF_TARGETS="$(FW_REF_TARGETS)" FW_REF_COMPACT_TARGETS="$(FW_REF_COMPACT_TARGETS)" FW_REF_FULL_TARGETS="$(FW_REF_FULL_TARGETS)" FXR_BENCH=$(BUILD)/fxr-bench \
	    FW_REFERENCE=$(FW_REFERENCE) FW_EXAMPLE_SRCS="$(foreach e,$(FW_EXAMPLES),$(e)=$(subst $(fw_space),$(comma),$(strip $(call fw_example_srcs,$(e)))))" scripts/fw-report $(FW_OUT) "$(FW_TARGETS)" "$(FW_EXAMPLES)" $(FW_PLUGIN) > docs/firmware.md.tmp \
	    || { rm -f docs/firmware.md.tmp; exit 1; }
	@mv docs/firmware.md.tmp docs/firmware.md
	@echo "firmware-report: wrote docs/firmware.md"

# `make demo` step: the first example on the M0 and the M4F, as QEMU prints it.
.PHONY: fw-demo
fw-demo: fw-elfs
	@set -o pipefail; for t in m0 m4f; do echo "fw-demo: $$t ($(firstword $(FW_EXAMPLES))) under QEMU:"; \
	    scripts/fw-run $$t $(FW_OUT)/$$t/$(firstword $(FW_EXAMPLES)).elf | sed 's/^/  /' || exit 1; done

# Always in the suite list: without the tools the suite fails and says why
# (make test installs them first: scripts/deps).
TEST_TARGETS += test-firmware
TEST_PREBUILD += fw-host fw-elfs
DEMO_TARGETS += fw-demo

# The host simulator as an animation: the firmware examples' main loop
# unchanged, the display replaced by image files (host_main.c), FW_ANIM_FRAMES
# frames per example, then one animated GIF per example through oiiotool.
FW_ANIM_FRAMES ?= 24
.PHONY: fw-anim
fw-anim:
	@$(MAKE) --no-print-directory FW_OUT=$(BUILD)/fw-anim FW_FRAMES=$(FW_ANIM_FRAMES) \
	    $(foreach e,$(FW_SCENES),$(BUILD)/fw-anim/host/$(e))
	@mkdir -p out/anim
	@set -e; for e in $(FW_SCENES); do \
	    FXR_FW_DUMP=out/anim $(BUILD)/fw-anim/host/$$e; \
	    oiiotool $$(ls out/anim/$$e-[0-9][0-9][0-9].ppm) --siappendall --attrib FramesPerSecond 12 -o out/anim/$$e.gif; \
	    echo "fw-anim: out/anim/$$e.gif ($(FW_ANIM_FRAMES) frames)"; done
DEMO_TARGETS += fw-anim

# Issue-14 reference-scene images (320 x 240, full-frame band, full scratch)
# and the 160 x 120 full-scratch twin of the microbit's spheres.
include ports/fw/reference.mk

# The tools/texcost scenes on Cortex-M4F and M0+ (instructions per textured
# fragment, `make tex-cost-fw`).
include ports/fw/texcost.mk
