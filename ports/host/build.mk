# Host port: fxr-render (core frame + OSMesa reference + OpenImageIO images
# and comparison).  docs/host-port.md.

HOST_CFLAGS   := -std=c11 -Wall -Wextra -Werror -O2 -g -Icore/include -Iports/hosted -Iports/host $(CORE_DEFS)
HOST_CXXFLAGS := -std=c++17 -Wall -Wextra -Werror -O2 -g -Iports/host $(shell pkg-config --cflags OpenImageIO 2>/dev/null)
# -lOSMesa alone exports the gl* entry points (no libGL needed); -lGLU is the
# reference's own polygon tessellator (gluTess*, Debian libglu1-mesa-dev).
HOST_LIBS     := $(shell pkg-config --libs OpenImageIO 2>/dev/null || echo -lOpenImageIO -lOpenImageIO_Util) -lOSMesa -lGLU -lm

# The scene parser and the built-in shapes (this port's part of ports/hosted).
HOSTED_SCENE_SRC := ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/texture_host.c
# The other parts of ports/hosted, linked when they exist: the PLY reader
# and the core bridge.  Without them the program links through weak
# references and says what is missing at run time.
HOSTED_OPT_SRC := $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c ports/hosted/core_bridge.c)

FXR_RENDER_SRC := ports/host/fxr_render.c ports/host/ref_osmesa.c $(HOSTED_SCENE_SRC) $(HOSTED_OPT_SRC)
# Texture images through OpenImageIO (ports/hosted/image_read_oiio.cpp).
IMAGE_READ_OBJ := $(BUILD)/hostport/ports/hosted/image_read_oiio.o
FXR_RENDER_OBJ := $(FXR_RENDER_SRC:%.c=$(BUILD)/hostport/%.o) $(BUILD)/hostport/ports/host/image_oiio.o $(IMAGE_READ_OBJ)
HOSTPORT_HDR   := $(wildcard ports/hosted/*.h ports/host/*.h)

$(BUILD)/hostport/%.o: %.c $(CORE_HDR) $(HOSTPORT_HDR)
	@mkdir -p $(@D)
	$(CC) $(HOST_CFLAGS) $(DEPFLAGS) -c $< -o $@

$(BUILD)/hostport/%.o: %.cpp $(HOSTPORT_HDR)
	@mkdir -p $(@D)
	$(CXX) $(HOST_CXXFLAGS) $(DEPFLAGS) -c $< -o $@

$(IMAGE_READ_OBJ): ports/hosted/image_read_oiio.cpp $(HOSTPORT_HDR) $(CORE_HDR)
	@mkdir -p $(@D)
	$(CXX) $(HOST_CXXFLAGS) -Iports/hosted -Icore/include -c $< -o $@

# fxr-imgcat: the image decoder as a program, for the programs that must run
# under valgrind and so cannot link OpenImageIO (texture_host.c runs it).
$(BUILD)/fxr-imgcat: $(BUILD)/hostport/tools/imgcat/fxr_imgcat.o $(IMAGE_READ_OBJ)
	$(CXX) -o $@ $^ $(HOST_LIBS)
ALL_TARGETS += $(BUILD)/fxr-imgcat

$(BUILD)/fxr-render: $(FXR_RENDER_OBJ) $(LIBFXR)
	$(CXX) -o $@ $(FXR_RENDER_OBJ) $(LIBFXR) $(HOST_LIBS)

ALL_TARGETS += $(BUILD)/fxr-render
# Unit tests of the parser and shapes (host_tests/test_scene*.c).
TEST_SRCS   += $(HOSTED_SCENE_SRC)

# The reference's own checks (GLSL vs fixed-function, analytic pixels).
HOSTED_PLY_SRC := $(filter-out %/core_bridge.c,$(HOSTED_OPT_SRC))
FXR_REF_SELFTEST_OBJ := $(addprefix $(BUILD)/hostport/ports/host/,ref_selftest.o ref_osmesa.o image_oiio.o) $(IMAGE_READ_OBJ) \
                        $(patsubst %.c,$(BUILD)/hostport/%.o,$(HOSTED_SCENE_SRC) $(HOSTED_PLY_SRC))

$(BUILD)/fxr-ref-selftest: $(FXR_REF_SELFTEST_OBJ) $(LIBFXR)
	$(CXX) -o $@ $(FXR_REF_SELFTEST_OBJ) $(LIBFXR) $(HOST_LIBS)

test-ref: $(BUILD)/fxr-ref-selftest
	$(BUILD)/fxr-ref-selftest host_tests/data/scenes/all_keywords.scene host_tests/data/scenes/nolight.scene \
	    host_tests/data/scenes/ortho.scene $(wildcard examples/*.scene) \
	    host_tests/golden/colors-modes.scene host_tests/golden/colors-quads.scene host_tests/golden/polygons-line.scene

.PHONY: test-ref
ALL_TARGETS  += $(BUILD)/fxr-ref-selftest
TEST_TARGETS += test-ref
