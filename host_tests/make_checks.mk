# The build system's own checks (host_tests/make_checks.sh): `make` stops at
# once when a package is missing, headers are dependencies, the suite list
# does not depend on what is installed, run-tests counts skips.
.PHONY: test-make
test-make:
	@host_tests/make_checks.sh "$(MAKE)" $(BUILD)/make-checks
TEST_TARGETS += test-make
