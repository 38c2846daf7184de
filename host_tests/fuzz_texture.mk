# Texture fuzzing: the hosted texture loader on random images, then the
# textured triangle path (fuzz/fuzz_texture.c lists the checks).
#   make fuzz-texture [FUZZ_SECONDS=60], fuzz-texture-short (20 s, in `make test`)
# Seeds: fuzz/corpus/texture (binary, written by
# fuzz/corpus/make_texture_seeds.py).  Rules and paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
$(eval $(call fuzz_target,texture,fuzz/fuzz_texture.c ports/hosted/texture_host.c $(CORE_SRC),-std=c11 -Icore/include -Iports/hosted,1024,$(wildcard fuzz/corpus/texture/*),))
