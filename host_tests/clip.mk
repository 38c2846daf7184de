# Clipping: redraw docs/img/clip-*.svg from the clippers' own output.
.PHONY: clip-svg
clip-svg: $(BUILD)/fxr-tests
	@mkdir -p docs/img
	FXR_CLIP_SVG_DIR=docs/img $(BUILD)/fxr-tests clip_svg
