# Triangle-path fuzzing: homogeneous clip + project + raster (fuzz/fuzz_raster.c)
# checks no write outside the band (canaries + ASan), the clipper's
# postcondition, exact coverage against an integer reference, varyings
# inside the vertex range.
#   make fuzz-raster [FUZZ_SECONDS=60], fuzz-raster-short (20 s, in `make test`)
# Seeds: fuzz/corpus/raster (binary, written by fuzz/corpus/make_seeds.py).
# Each finding becomes a case in host_tests/stability/regress/.  Rules and
# paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
$(eval $(call fuzz_target,raster,fuzz/fuzz_raster.c $(CORE_SRC),-std=c99 -Icore/include,512,$(wildcard fuzz/corpus/raster/*),))
