# Scene parser fuzzing: ports/hosted/scene.c + shapes (host_tests/fuzz/fuzz_scene.c).
#   make fuzz-scene [FUZZ_SECONDS=60], fuzz-scene-short (20 s, in `make test`)
# Seeds: host_tests/fuzz/corpus/scene/ and examples/*.scene.  Rules and
# paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
$(eval $(call fuzz_target,scene,host_tests/fuzz/fuzz_scene.c ports/hosted/scene.c ports/hosted/shapes_host.c,-std=c11 -Iports/hosted -Icore/include,4096,$(wildcard host_tests/fuzz/corpus/scene/* examples/*.scene),host_tests/fuzz/scene.dict,2048))
