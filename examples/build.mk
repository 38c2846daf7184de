# examples/: host programs built on libfxr.  Included by the top Makefile.

EXAMPLE_CFLAGS := -std=c99 -pedantic -Wall -Wextra -Werror -O2 -g -Icore/include $(CORE_DEFS)

$(BUILD)/cube_pipeline: examples/cube_pipeline.c $(LIBFXR) $(CORE_HDR)
	@mkdir -p $(@D)
	$(CC) $(EXAMPLE_CFLAGS) $< $(LIBFXR) -o $@

ALL_TARGETS  += $(BUILD)/cube_pipeline
DEMO_TARGETS += demo-cube

.PHONY: demo-cube
# The notes' cube through model/view/projection/clip/divide/viewport:
# clip coordinates, window coordinates and 16-bit depth per vertex.
demo-cube: $(BUILD)/cube_pipeline
	$(BUILD)/cube_pipeline
