# The option matrix: every core option at its extreme values, each with the
# unit tests that apply, under ASan + UBSan (host_tests/option_matrix.txt
# lists the configurations; host_tests/option_matrix.sh builds and runs
# them, sharing every object an option does not change).
#   make test-options                   every configuration (in `make test`)
#   make test-options MATRIX="a b"      only those
MATRIX ?=
MX_SUPPORT_SRC := host_tests/runner.c host_tests/test_shade_ref.c ports/fw/crc32.c \
    ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/ply_file.c ports/hosted/mesh_host.c \
    ports/hosted/core_bridge.c ports/hosted/texture_host.c ports/linux-lcd/panel.c ports/linux-lcd/panel_model.c ports/linux-lcd/frames.c \
    ports/linux-lcd/lcd_async.c \
    host_tests/stability/stab_table.c host_tests/stability/stab_fuzz_raster.c host_tests/stability/stab_fuzz_clip2d.c

.PHONY: test-options
test-options:
	@MX_CC="$(CC)" MX_CORE_FLAGS="$(WARN) -O1 -g $(SAN) -Icore/include" \
	 MX_TEST_FLAGS="$(filter-out $(CORE_DEFS),$(TEST_CFLAGS))" MX_LDFLAGS="$(SAN)" MX_LIBS="$(TEST_LIBS)" \
	 MX_CORE_SRC="$(CORE_SRC)" MX_SUPPORT_SRC="$(MX_SUPPORT_SRC)" \
	 host_tests/option_matrix.sh host_tests/option_matrix.txt $(BUILD)/option-matrix $(JOBS) $(MATRIX)
TEST_TARGETS += test-options
