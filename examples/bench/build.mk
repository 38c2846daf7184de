# `make bench`: fxr against OSMesa (llvmpipe 1 thread, softpipe) on the
# scenes of examples/bench/ -> docs/performance.md (ports/host/bench.c).
# `make bench-quick` (in make test): the same program in --quick mode, a
# smoke run that checks the benchmark works and its output is sane (it
# asserts nothing about time), then the instruction budget: it fails when
# callgrind's count of the reference scene (BENCH_BUDGET: scene, size, band
# rows, instructions/frame) is more than its tolerance (2 %) above the
# committed figure.  `make bench-budget` rewrites BENCH_BUDGET from a
# measurement; `make count` prints where the instructions go (x86, callgrind,
# per category: ports/host/bench-categories.txt).  Included by the top Makefile after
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

BENCH_BUDGET ?= ports/host/bench-budget.txt
# Both steps run; either failing fails the target.
bench-quick: $(BUILD)/fxr-bench
	@rc=0; $(BUILD)/fxr-bench --quick -o $(BUILD)/bench-quick.md || rc=1; \
	 $(BUILD)/fxr-bench --check-budget $(BENCH_BUDGET) --core-defs "$(CORE_DEFS)" || rc=1; exit $$rc

.PHONY: bench-budget count
bench-budget: $(BUILD)/fxr-bench
	$(BUILD)/fxr-bench --write-budget $(BENCH_BUDGET) --core-defs "$(CORE_DEFS)" --cc "$(CC)"

# make count [COUNT_ARGS='--only spheres --rows 8 --top 10 --size 640x480']
COUNT_ARGS ?=
count: $(BUILD)/fxr-bench
	@$(BUILD)/fxr-bench --count $(COUNT_ARGS)

ALL_TARGETS  += $(BUILD)/fxr-bench
TEST_TARGETS += bench-quick
