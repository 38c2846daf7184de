# Golden tests (core vs OSMesa on every example scene and on the defect
# scenes of host_tests/golden/, bounds in host_tests/golden_bounds.txt), the
# fxr-render command-line contract, the scene limits, and the demo's render
# table.  docs/host-port.md explains the metrics and bounds;
# host_tests/golden/README.md what each extra scene checks.

GOLDEN_SCENES := $(sort $(wildcard examples/*.scene))
# scenes checked in place (their meshes are committed next to them)
GOLDEN_EXTRA  := $(sort $(wildcard host_tests/golden/*.scene))
# textured scenes (issue 18; their textures are examples/textures/)
GOLDEN_EXTRA  += $(sort $(wildcard host_tests/golden/textures/*.scene))
# scenes whose meshes are generated (large files): copied with them to $(GOLDEN_GEN)
GOLDEN_GEN_SRC := $(sort $(wildcard host_tests/golden/generated/*.scene))
GOLDEN_GEN    := $(BUILD)/golden-gen
GOLDEN_GEN_SCENES := $(addprefix $(GOLDEN_GEN)/,$(notdir $(GOLDEN_GEN_SRC)))

$(GOLDEN_GEN)/.stamp: host_tests/golden/generated/make-meshes.sh $(GOLDEN_GEN_SRC) examples/data/bun_zipper.ply
	@host_tests/golden/generated/make-meshes.sh $(GOLDEN_GEN)
	@touch $@

test-golden: $(BUILD)/fxr-render $(GOLDEN_GEN)/.stamp
	@host_tests/golden_check.sh test $(BUILD)/fxr-render host_tests/golden_bounds.txt $(BUILD)/golden \
	    $(GOLDEN_SCENES) $(GOLDEN_EXTRA) $(GOLDEN_GEN_SCENES)

# The same scenes and bounds with every mesh in the core's compact form
# (int16 positions and normals, fxr-render --compact): its error against
# OSMesa stays within what the full form is held to.
test-golden-compact: $(BUILD)/fxr-render $(GOLDEN_GEN)/.stamp
	@GOLDEN_FLAGS=--compact host_tests/golden_check.sh test $(BUILD)/fxr-render host_tests/golden_bounds.txt \
	    $(BUILD)/golden-compact $(GOLDEN_SCENES) $(GOLDEN_EXTRA) $(GOLDEN_GEN_SCENES)

demo-render: $(BUILD)/fxr-render
	@host_tests/golden_check.sh demo $(BUILD)/fxr-render out $(GOLDEN_SCENES)

test-fxr-render-cli: $(BUILD)/fxr-render
	@host_tests/fxr_render_cli.sh $(BUILD)/fxr-render $(BUILD)/cli-test

test-scene-limits: $(BUILD)/fxr-render
	@host_tests/scene_limits.sh $(BUILD)/fxr-render $(BUILD)/scene-limits

.PHONY: test-golden test-golden-compact demo-render test-fxr-render-cli test-scene-limits
TEST_TARGETS += test-fxr-render-cli test-golden test-golden-compact test-scene-limits
DEMO_TARGETS += demo-render
