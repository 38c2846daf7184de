# 2D clipper fuzzing (fuzz/fuzz_clip2d.c) checks every result against a
# double evaluation: EBADINPUT for out-of-range input, the Cohen-Sutherland
# step bound, clipped ends inside the region and on the segment within 2 LSB,
# Sutherland-Hodgman vertices inside within 0.71 LSB per pass,
# Weiler-Atherton pieces inside.
#   make fuzz-clip2d [FUZZ_SECONDS=60], fuzz-clip2d-short (20 s, in `make test`)
# Seeds: fuzz/corpus/clip2d (binary, written by fuzz/corpus/make_seeds.py).
# Each finding becomes a case in host_tests/stability/regress/.  Rules and
# paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
$(eval $(call fuzz_target,clip2d,fuzz/fuzz_clip2d.c $(CORE_SRC),-std=c99 -Icore/include,256,$(wildcard fuzz/corpus/clip2d/*),))
