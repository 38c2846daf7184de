# Baked scenes: pruned builds render the same pixels (test), and their sizes (docs/sizes.md).
.PHONY: test-bake sizes
test-bake: $(BUILD)/fxr-bake $(LIBFXR) $(BAKE_OBJ) $(BUILD)/fxr-imgcat
	@BUILD=$(BUILD) JOBS=$(JOBS) scripts/bake-sizes --check
sizes: $(BUILD)/fxr-bake
	@BUILD=$(BUILD) scripts/bake-sizes --doc
TEST_TARGETS += test-bake
