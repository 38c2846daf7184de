# `make bench`: fxr against OSMesa (llvmpipe 1 thread, softpipe) on the
# scenes of examples/bench/ -> docs/performance.md (ports/host/bench.c).
# `make bench-quick` (in make test): the same program in --quick mode, a
# smoke run that checks the benchmark works and its output is sane; it
# asserts nothing about time.  Included by the top Makefile after
# ports/host/build.mk (HOST_CFLAGS, the hostport object rule).

BENCH_SRC := ports/host/bench.c ports/fw/crc32.c ports/host/ref_osmesa.c ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/texture_host.c \
             ports/hosted/core_bridge.c $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c)
BENCH_OBJ := $(BENCH_SRC:%.c=$(BUILD)/hostport/%.o)

# no OpenImageIO (callgrind runs it): textures through fxr-imgcat
$(BUILD)/fxr-bench: $(BENCH_OBJ) $(LIBFXR) $(BUILD)/fxr-imgcat
	$(CC) -o $@ $(BENCH_OBJ) $(LIBFXR) -lOSMesa -lGLU -lm

.PHONY: bench bench-quick
bench: $(BUILD)/fxr-bench
	$(BUILD)/fxr-bench -o docs/performance.md

bench-quick: $(BUILD)/fxr-bench
	$(BUILD)/fxr-bench --quick -o $(BUILD)/bench-quick.md

ALL_TARGETS  += $(BUILD)/fxr-bench
TEST_TARGETS += bench-quick
