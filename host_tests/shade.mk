# Shading: the error table of the power-table options (docs/shading.md).
#   make shade-error-table   builds host_tests/test_shade_errtab.c with the
#                            core once per FXR_POW_TABLE_SIZE x LERP x RANGE
#                            and prints the measured errors as Markdown.
SHADE_ERR_DIR := $(BUILD)/shade-err
SHADE_ERR_SRC := host_tests/test_shade_errtab.c host_tests/test_shade_ref.c host_tests/runner.c
# the core sources the shading path needs (not the whole core: faster, and
# independent of unrelated modules)
SHADE_ERR_CORE := core/src/fixed.c core/src/fixed_tables.c core/src/vec.c core/src/shade_light.c \
                  core/src/shade_tables.c core/src/normals.c
SHADE_ERR_CFG := $(foreach n,64 256 1024,$(foreach l,0 1,$(foreach r,0 1,$(n)-$(l)-$(r))))
SHADE_ERR_BIN := $(SHADE_ERR_CFG:%=$(SHADE_ERR_DIR)/%/fxr-shade-err)

.PHONY: shade-error-table

# runner.c provides the seeded PRNG; its main is renamed out of the way.
$(SHADE_ERR_DIR)/%/fxr-shade-err: $(SHADE_ERR_SRC) $(SHADE_ERR_CORE) $(CORE_HDR) host_tests/test_shade_ref.h host_tests/check.h
	@mkdir -p $(@D)
	@echo "  CC  $@"
	@$(CC) -std=c11 -Wall -Wextra -Werror -O2 -fsanitize=undefined -fno-sanitize-recover=all \
	  -Icore/include -Ihost_tests $(CORE_DEFS) -DSHADE_ERRTAB_MAIN -Dmain=fxr_shade_err_main_unused \
	  -DFXR_POW_TABLE_SIZE=$(word 1,$(subst -, ,$*)) -DFXR_POW_TABLE_LERP=$(word 2,$(subst -, ,$*)) \
	  -DFXR_POW_TABLE_RANGE=$(word 3,$(subst -, ,$*)) \
	  -c host_tests/runner.c -o $(@D)/runner.o
	@$(CC) -std=c11 -Wall -Wextra -Werror -O2 -fsanitize=undefined -fno-sanitize-recover=all \
	  -Icore/include -Ihost_tests $(CORE_DEFS) -DSHADE_ERRTAB_MAIN \
	  -DFXR_POW_TABLE_SIZE=$(word 1,$(subst -, ,$*)) -DFXR_POW_TABLE_LERP=$(word 2,$(subst -, ,$*)) \
	  -DFXR_POW_TABLE_RANGE=$(word 3,$(subst -, ,$*)) \
	  host_tests/test_shade_errtab.c host_tests/test_shade_ref.c $(SHADE_ERR_CORE) $(@D)/runner.o -lm -o $@

shade-error-table: $(SHADE_ERR_BIN)
	@echo "Power-table and light-equation error vs double, full scale = 1 (100000 seeded samples; columns in docs/shading.md):"
	@echo "| size | lookup  | range  | table max | table mean | eq. max (A) | eq. mean (A) | eq. max, s+v >= 0.5 | max err/att (B) | eq. max (C) |"
	@echo "|-----:|---------|--------|----------:|-----------:|------------:|-------------:|--------------------:|----------------:|------------:|"
	@set -e; for b in $(SHADE_ERR_BIN); do $$b; done

# `make shade-m0-count`: instructions per fxr_shade call on a Cortex-M0
# (QEMU microbit), counted with the firmware port's plugin.  Needs the
# firmware port (ports/cortex-m, ports/fw, tools/qemu-plugin, scripts/fw-run),
# taken from SHADE_FW_ROOT (default: this tree).
SHADE_FW_ROOT ?= .
SHADE_M0_DIR := $(BUILD)/shade-m0
SHADE_M0_CASES := 0 1 2 3 4 5 6 7 8
SHADE_M0_CORE := $(SHADE_ERR_CORE)
SHADE_M0_FW := $(SHADE_FW_ROOT)/ports/cortex-m/startup.c $(SHADE_FW_ROOT)/ports/cortex-m/semihost.c $(SHADE_FW_ROOT)/ports/fw/stack.c
.PHONY: shade-m0-count

$(SHADE_M0_DIR)/insn.so: $(SHADE_FW_ROOT)/tools/qemu-plugin/insn_count.c
	@mkdir -p $(@D)
	@$(CC) -std=c99 -Wall -Wextra -Werror -O2 -shared -fPIC -fvisibility=hidden -o $@ $<

$(SHADE_M0_DIR)/case%.elf: host_tests/test_shade_m0count.c $(SHADE_M0_CORE) $(CORE_HDR) $(SHADE_M0_FW)
	@mkdir -p $(@D)
	@arm-none-eabi-gcc -std=c99 -Wall -Wextra -Werror -Os -mcpu=cortex-m0 -mthumb -mfloat-abi=soft -ffreestanding -nostdlib \
	  -Icore/include -I$(SHADE_FW_ROOT)/ports/fw $(CORE_DEFS) -DSHADE_M0_COUNT -DSHADE_M0_CASE=$* \
	  -L$(SHADE_FW_ROOT)/ports/cortex-m -T $(SHADE_FW_ROOT)/ports/cortex-m/microbit.ld \
	  host_tests/test_shade_m0count.c $(SHADE_M0_FW) $(SHADE_M0_CORE) -lgcc -o $@

shade-m0-count: $(SHADE_M0_DIR)/insn.so $(SHADE_M0_CASES:%=$(SHADE_M0_DIR)/case%.elf)
	@set -e; for c in $(SHADE_M0_CASES); do \
	  FW_TIMEOUT=120 $(SHADE_FW_ROOT)/scripts/fw-run m0 $(SHADE_M0_DIR)/case$$c.elf $(SHADE_M0_DIR)/insn.so $(SHADE_M0_DIR)/case$$c.txt >/dev/null; \
	  n=$$(sed -n 's/^insns-region=\([0-9]*\) regions=\([0-9]*\).*/\1 \2/p' $(SHADE_M0_DIR)/case$$c.txt); \
	  set -- $$n; echo "case $$c: $$1 instructions in $$2 regions, $$(( $$1 / $$2 )) per region"; done
