# ports/template: the bare-metal SPI display sink (README.md).
#   make test-template   freestanding M0+/M4 build and link without libc,
#                        and a host run against the controller model
.PHONY: test-template
test-template: $(BUILD)/fxr-bake $(LIBFXR)
	@ports/template/test-template $(BUILD) $(BUILD)/fxr-bake $(LIBFXR)
TEST_TARGETS += test-template
