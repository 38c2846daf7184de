# Golden tests (core vs OSMesa on every example scene, bounds in
# host_tests/golden_bounds.txt), the fxr-render command-line contract, and
# the demo's render table.  docs/host-port.md explains the metrics and bounds.

GOLDEN_SCENES := $(sort $(wildcard examples/*.scene))

test-golden: $(BUILD)/fxr-render
	@host_tests/golden_check.sh test $(BUILD)/fxr-render host_tests/golden_bounds.txt $(BUILD)/golden $(GOLDEN_SCENES)

demo-render: $(BUILD)/fxr-render
	@host_tests/golden_check.sh demo $(BUILD)/fxr-render out $(GOLDEN_SCENES)

test-fxr-render-cli: $(BUILD)/fxr-render
	@host_tests/fxr_render_cli.sh $(BUILD)/fxr-render $(BUILD)/cli-test

.PHONY: test-golden demo-render test-fxr-render-cli
TEST_TARGETS += test-fxr-render-cli test-golden
DEMO_TARGETS += demo-render
