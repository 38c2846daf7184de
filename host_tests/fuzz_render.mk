# End to end: scene text + PLY bytes -> the hosted loader (scene.c,
# ply_file.c, mesh_host.c) -> the bridge (core_bridge.c) -> fxr_render into
# RGB888 and RGB565, full frames and 5-row bands (host_tests/fuzz/fuzz_render.c
# says what it checks).
#   make fuzz-render [FUZZ_SECONDS=60], fuzz-render-short (20 s, in `make test`)
# Seeds: host_tests/fuzz/corpus/render/ (host_tests/fuzz/make_render_seeds.sh
# writes them); the dictionary is the scene and PLY keywords together.
# Rules and paths: host_tests/fuzz_rules.mk.
include host_tests/fuzz_rules.mk
FUZZ_RENDER_SRC := host_tests/fuzz/fuzz_render.c ports/hosted/scene.c ports/hosted/shapes_host.c \
                   ports/hosted/ply_file.c ports/hosted/mesh_host.c ports/hosted/core_bridge.c $(CORE_SRC)
FUZZ_RENDER_DICT := $(BUILD)/fuzz/render.dict
$(FUZZ_RENDER_DICT): host_tests/fuzz/scene.dict fuzz/ply.dict
	@mkdir -p $(@D)
	cat $^ > $@
fuzz-render: $(FUZZ_RENDER_DICT)
$(eval $(call fuzz_target,render,$(FUZZ_RENDER_SRC),-std=c11 -Iports/hosted -Icore/include,8192,$(wildcard host_tests/fuzz/corpus/render/*),$(FUZZ_RENDER_DICT),2048))
