# Stability suite: stiff and extreme cases (host_tests/stability/), compiled
# into build/fxr-tests (so `make test` runs them under ASan+UBSan: tests
# named stab_*), and the fuzz regressions replayed from
# host_tests/stability/regress/ and the seed corpora.
#   make docs-stability     regenerate docs/stability.md from the measured rows
TEST_SRCS += $(wildcard host_tests/stability/*.c)

$(BUILD)/san/host_tests/stability/%.o: host_tests/stability/%.c $(CORE_HDR) $(wildcard host_tests/*.h host_tests/stability/*.h fuzz/*.c)
	@mkdir -p $(@D)
	$(CC) $(TEST_CFLAGS) $(DEPFLAGS) -c $< -o $@

.PHONY: docs-stability
docs-stability: $(BUILD)/fxr-tests
	FXR_STABILITY_MD=docs/stability.md $(BUILD)/fxr-tests stab_
	@echo "wrote docs/stability.md"
