# Error against run time: `make report` sweeps the core's precision/speed
# options (the SWEEP table of tools/report/sweep.py: add a row there for a new
# option), building the core, fxr-render (error vs OSMesa), fxr-report-probe
# (timing, callgrind) and the firmware reference image for Cortex-M4F and M0+
# (ports/fw/reference.mk, counted under QEMU) once per configuration into
# $(BUILD)/report/CONFIG/, and writes docs/error-vs-runtime.md and
# docs/img/error-vs-runtime.png (one Pareto front per cost: x86, M4F, M0+).
# Not a test: it times things.
#   make report [REPORT_FRAMES=31] [REPORT_ONLY=name,name]   (REPORT_ONLY: a
#   partial run with the default, for trying a new row; the page is kept)

REPORT_FRAMES ?= 31
REPORT_ONLY ?=
PROBE_SRC := tools/report/probe.c ports/fw/crc32.c ports/hosted/scene.c ports/hosted/shapes_host.c ports/hosted/core_bridge.c ports/hosted/texture_host.c \
             $(wildcard ports/hosted/ply_file.c ports/hosted/mesh_host.c)
PROBE_OBJ := $(PROBE_SRC:%.c=$(BUILD)/hostport/%.o)

# no OpenImageIO in this program (valgrind runs it): texture images come
# from the fxr-imgcat child process
$(BUILD)/fxr-report-probe: $(PROBE_OBJ) $(LIBFXR) $(BUILD)/fxr-imgcat
	$(CC) -o $@ $(PROBE_OBJ) $(LIBFXR) -lm

.PHONY: report
report:
	python3 tools/report/sweep.py --build $(BUILD)/report --frames $(REPORT_FRAMES) \
	    --md docs/error-vs-runtime.md --png docs/img/error-vs-runtime.png $(if $(REPORT_ONLY),--only $(REPORT_ONLY))

# Instructions per textured fragment (docs/textures.md, docs/performance.md):
# callgrind on fxr-report-probe for the scenes of tools/texcost/ (x86), and
# the same scenes as firmware under QEMU on Cortex-M4F and M0+
# (ports/fw/texcost.mk, tools/texcost/measure-fw.sh).  Prints the three
# tables and writes them to tools/texcost/results.md (committed), which
# `make bench` copies into docs/performance.md.  Not a test.
.PHONY: tex-cost
tex-cost: $(BUILD)/fxr-report-probe fw-texcost-build $(FW_PLUGIN)
	@tools/texcost/report.sh $(BUILD)/fxr-report-probe $(FW_TC_OUT) "$(FW_TC_TARGETS)" $(FW_PLUGIN) "$(FW_TC_NAMES)" tools/texcost/results.md
