# Drop-in checks (docs/integration.md): fxr taken in by other builds.
#   make test-cmake     CMake consumers (add_subdirectory, find_package) for
#                       the host and Cortex-M0+ (QEMU), CRC = make's host build
# The amalgamation (make amalgamate / test-amalgamate) and the port template
# have their own fragments: tools/amalgamate.mk, ports/template/build.mk.
.PHONY: test-cmake
test-cmake: $(BUILD)/fxr-bake $(FW_OUT)/host/cube
	@host_tests/dropin/cmake-test $(BUILD) $(BUILD)/fxr-bake $(FW_OUT)/host/cube cube $(FW_FRAMES)
TEST_TARGETS += test-cmake

# The single-file core: build/fxr_single.h from core/ (scripts/amalgamate).
.PHONY: amalgamate test-amalgamate
AMALG_IN := $(CORE_SRC) $(CORE_HDR) $(wildcard core/src/*.h) scripts/amalgamate
$(BUILD)/fxr_single.h: $(AMALG_IN)
	@scripts/amalgamate $@
amalgamate: $(BUILD)/fxr_single.h
test-amalgamate: $(BUILD)/fxr_single.h $(BUILD)/fxr-bake $(LIBFXR)
	@host_tests/dropin/amalgamate-test $(BUILD) $(BUILD)/fxr_single.h $(BUILD)/fxr-bake $(LIBFXR)
TEST_TARGETS += test-amalgamate
