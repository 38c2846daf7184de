# PLY fuzzing: the freestanding reader + triangulator (fuzz/fuzz_ply.c).
#   make fuzz-ply [FUZZ_SECONDS=60], fuzz-ply-short (20 s, in `make test`)
# Seeds: the PLY test set (host_tests/data/ply) and hand-made edge cases
# (fuzz/corpus/ply).  Rules and paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
$(eval $(call fuzz_target,ply,fuzz/fuzz_ply.c $(CORE_SRC),-std=c99 -Icore/include,16384,$(wildcard fuzz/corpus/ply/* host_tests/data/ply/*.ply),fuzz/ply.dict))
