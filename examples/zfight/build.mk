# The z-fighting demonstration (examples/zfight/zfight.c): core vs OSMesa
# "wrong quad wins" counts and images in out/zfight/.
ZFIGHT_SRC := examples/zfight/zfight.c ports/host/ref_osmesa.c ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/texture_host.c \
              ports/hosted/core_bridge.c $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c)
ZFIGHT_OBJ := $(ZFIGHT_SRC:%.c=$(BUILD)/hostport/%.o) $(BUILD)/hostport/ports/host/image_oiio.o $(IMAGE_READ_OBJ)

$(BUILD)/zfight: $(ZFIGHT_OBJ) $(LIBFXR)
	$(CXX) -o $@ $(ZFIGHT_OBJ) $(LIBFXR) $(HOST_LIBS)

demo-zfight: $(BUILD)/zfight
	@mkdir -p out/zfight
	@echo "== z-fighting (examples/zfight): decal footprint pixels where the ground wins"
	@$(BUILD)/zfight --ref osmesa --out out/zfight examples/zfight

ALL_TARGETS  += $(BUILD)/zfight
DEMO_TARGETS += demo-zfight
.PHONY: demo-zfight
