# Regenerate / verify the measured tables of docs/fixed-point.md from the
# accuracy tests (see scripts/gen-fixed-point-doc).
.PHONY: docs-fixed-point docs-fixed-point-check
docs-fixed-point:
	@scripts/gen-fixed-point-doc
docs-fixed-point-check:
	@scripts/gen-fixed-point-doc --check
