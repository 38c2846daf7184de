# fxr-bake: scene file -> C source + pruned config for firmware (tools/fxr-bake.c).
# Built from the hosted scene loader and the core bridge (ports/hosted).
BAKE_SRC := tools/fxr-bake.c ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/core_bridge.c ports/hosted/texture_host.c \
            $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c)
BAKE_OBJ := $(BAKE_SRC:%.c=$(BUILD)/hostport/%.o)

# textures are decoded with OpenImageIO (IMAGE_READ_OBJ, ports/host/build.mk)
$(BUILD)/fxr-bake: $(BAKE_OBJ) $(IMAGE_READ_OBJ) $(LIBFXR)
	$(CXX) -o $@ $(BAKE_OBJ) $(IMAGE_READ_OBJ) $(LIBFXR) $(HOST_LIBS)

ALL_TARGETS += $(BUILD)/fxr-bake
