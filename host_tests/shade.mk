# Shading: the error table of the power-table options (docs/shading.md).
#   make shade-error-table   builds host_tests/test_shade_errtab.c with the
#                            core once per FXR_POW_TABLE_SIZE x LERP x RANGE
#                            and prints the measured errors as Markdown.
SHADE_ERR_DIR := $(BUILD)/shade-err
SHADE_ERR_SRC := host_tests/test_shade_errtab.c host_tests/test_shade_ref.c host_tests/runner.c
SHADE_ERR_CFG := $(foreach n,64 256 1024,$(foreach l,0 1,$(foreach r,0 1,$(n)-$(l)-$(r))))
SHADE_ERR_BIN := $(SHADE_ERR_CFG:%=$(SHADE_ERR_DIR)/%/fxr-shade-err)

.PHONY: shade-error-table

# runner.c provides the seeded PRNG; its main is renamed out of the way.
$(SHADE_ERR_DIR)/%/fxr-shade-err: $(SHADE_ERR_SRC) $(CORE_SRC) $(CORE_HDR) host_tests/test_shade_ref.h host_tests/check.h
	@mkdir -p $(@D)
	@echo "  CC  $@"
	@$(CC) -std=c11 -Wall -Wextra -Werror -O2 -fsanitize=undefined -fno-sanitize-recover=all \
	  -Icore/include -Ihost_tests $(CORE_DEFS) -DFXR_SHADE_ERRTAB_MAIN -Dmain=fxr_shade_err_main_unused \
	  -DFXR_POW_TABLE_SIZE=$(word 1,$(subst -, ,$*)) -DFXR_POW_TABLE_LERP=$(word 2,$(subst -, ,$*)) \
	  -DFXR_POW_TABLE_RANGE=$(word 3,$(subst -, ,$*)) \
	  -c host_tests/runner.c -o $(@D)/runner.o
	@$(CC) -std=c11 -Wall -Wextra -Werror -O2 -fsanitize=undefined -fno-sanitize-recover=all \
	  -Icore/include -Ihost_tests $(CORE_DEFS) -DFXR_SHADE_ERRTAB_MAIN \
	  -DFXR_POW_TABLE_SIZE=$(word 1,$(subst -, ,$*)) -DFXR_POW_TABLE_LERP=$(word 2,$(subst -, ,$*)) \
	  -DFXR_POW_TABLE_RANGE=$(word 3,$(subst -, ,$*)) \
	  host_tests/test_shade_errtab.c host_tests/test_shade_ref.c $(CORE_SRC) $(@D)/runner.o -lm -o $@

shade-error-table: $(SHADE_ERR_BIN)
	@echo "Power table and light equation error vs double (100000 seeded samples; full scale = 1):"
	@echo "| size | lookup  | range   | table max | table mean | light eq. max (gain <= 1, |s+v| >= 0.1) | light eq. mean | max err/gain (gain > 1) | max, |s+v| < 0.1 |"
	@echo "|-----:|---------|---------|----------:|-----------:|------------------------------:|---------------:|----------------:|-----------------:|"
	@set -e; for b in $(SHADE_ERR_BIN); do $$b; done
