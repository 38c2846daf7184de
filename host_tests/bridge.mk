# The float -> fixed bridge (ports/hosted/core_bridge.c) goes into the
# unit-test binary for host_tests/test_bridge.c (filter-out: another .mk
# may already list it).
BRIDGE_TEST_SRCS := ports/hosted/core_bridge.c
TEST_SRCS += $(filter-out $(TEST_SRCS),$(BRIDGE_TEST_SRCS))
