# Committed frame CRCs (tgx's checked-in hashes): host_tests/frame_crcs.txt
# holds the CRC of every examples/*.scene frame (default core, RGB888 and
# RGB565, colour and depth) and of every firmware example's host build
# (textured scenes decode their images through build/fxr-imgcat).
#   make test-frame-crcs     compares them with what the build renders now
#   make frame-crcs-update   rewrites the file, for a commit that changes
#                            pixels on purpose (say why in its message)
SCENE_CRC_SRC := tools/scene_crc.c ports/fw/crc32.c ports/hosted/scene.c ports/hosted/shapes_host.c \
                 ports/hosted/core_bridge.c ports/hosted/ply_file.c ports/hosted/mesh_host.c ports/hosted/texture_host.c
SCENE_CRC_OBJ := $(SCENE_CRC_SRC:%.c=$(BUILD)/hostport/%.o)
FRAME_CRC_SCENES := $(sort $(wildcard examples/*.scene))

$(BUILD)/fxr-scene-crc: $(SCENE_CRC_OBJ) $(LIBFXR)
	$(CC) -o $@ $(SCENE_CRC_OBJ) $(LIBFXR) -lm

.PHONY: test-frame-crcs frame-crcs-update
test-frame-crcs: $(BUILD)/fxr-scene-crc $(BUILD)/fxr-imgcat fw-host
	@scripts/frame-crcs check host_tests/frame_crcs.txt $(BUILD)/fxr-scene-crc $(FW_OUT)/host "$(FW_EXAMPLES)" $(FRAME_CRC_SCENES)
frame-crcs-update: $(BUILD)/fxr-scene-crc $(BUILD)/fxr-imgcat fw-host
	@scripts/frame-crcs update host_tests/frame_crcs.txt $(BUILD)/fxr-scene-crc $(FW_OUT)/host "$(FW_EXAMPLES)" $(FRAME_CRC_SCENES)

ALL_TARGETS  += $(BUILD)/fxr-scene-crc
TEST_TARGETS += test-frame-crcs
