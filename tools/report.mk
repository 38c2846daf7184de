# Error against run time: `make report` sweeps the core's precision/speed
# options (tools/report/sweep.py), building the core, fxr-render (error vs
# OSMesa) and fxr-report-probe (timing, callgrind) once per configuration
# into $(BUILD)/report/CONFIG/, and writes docs/error-vs-runtime.md and
# docs/img/error-vs-runtime.png.  Not a test: it times things.
#   make report [REPORT_FRAMES=31]

REPORT_FRAMES ?= 31
PROBE_SRC := tools/report/probe.c ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/core_bridge.c ports/hosted/texture_host.c \
             $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c)
PROBE_OBJ := $(PROBE_SRC:%.c=$(BUILD)/hostport/%.o)

# no OpenImageIO in this program (valgrind runs it): texture images come
# from the fxr-imgcat child process
$(BUILD)/fxr-report-probe: $(PROBE_OBJ) $(LIBFXR) $(BUILD)/fxr-imgcat
	$(CC) -o $@ $(PROBE_OBJ) $(LIBFXR) -lm

.PHONY: report
report:
	python3 tools/report/sweep.py --build $(BUILD)/report --frames $(REPORT_FRAMES) \
	    --md docs/error-vs-runtime.md --png docs/img/error-vs-runtime.png
