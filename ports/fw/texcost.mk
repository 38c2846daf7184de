# The texcost scenes as firmware (issue 18: instructions per textured
# fragment on Cortex-M4F and M0+; `make tex-cost-fw`, and `make tex-cost`
# prints it after the x86 table).  Included by ports/fw/build.mk.
#
# The four scenes of tools/texcost/ (nearest and bilinear RGB565 bricks,
# facing quad and grazing ground; 320 x 240 RGB565 + 16-bit depth, Gouraud
# modulate) baked by fxr-bake, each rendered as ONE full-frame band, one
# frame (frame 0: the scene as written, the frame fxr-report-probe renders
# on x86), vertex scratch for every vertex (FW_SCENE_SCRATCH=full), on
# FW_TC_TARGETS.  Its own build tree FW_TC_OUT, made by a sub-make (like
# ports/fw/reference.mk); the scene names are tc + the scene file's name
# without the dash (tcnearestpersp = tools/texcost/nearest-persp.scene).
# tools/texcost/measure-fw.sh counts them under QEMU with the
# instruction-count plugin and checks every image's CRC and fragment count
# against the host build of the same image and against fxr-report-probe
# (the x86 run the x86 table counts).

FW_TC_OUT     ?= $(BUILD)/fw-texcost
FW_TC_TARGETS ?= m4f m0plus
FW_TC_NAMES   := nearest linear nearest-persp linear-persp
fw_tc_scene    = tc$(subst -,,$(1))
FW_TC_SCENES  := $(foreach n,$(FW_TC_NAMES),$(call fw_tc_scene,$(n)))
FW_TC_SUB = $(MAKE) --no-print-directory FW_OUT=$(FW_TC_OUT) FW_SCENES="$(FW_TC_SCENES)" \
            FW_EXAMPLES="$(FW_TC_SCENES)" FW_SCENE_SCRATCH=full \
            $(foreach n,$(FW_TC_NAMES),FW_SCENE_SRC_$(call fw_tc_scene,$(n))=tools/texcost/$(n).scene \
              FW_SCENE_ROWS_$(call fw_tc_scene,$(n))=full FW_SCENE_FRAMES_$(call fw_tc_scene,$(n))=1)
FW_TC_FILES = $(foreach t,$(FW_TC_TARGETS),$(foreach s,$(FW_TC_SCENES),$(FW_TC_OUT)/$(t)/$(s).elf)) \
              $(foreach s,$(FW_TC_SCENES),$(FW_TC_OUT)/host/$(s))

.PHONY: fw-texcost-build tex-cost-fw
fw-texcost-build:
	@$(FW_TC_SUB) -j$(JOBS) $(FW_TC_FILES)

# The M4F and M0+ tables; TEXCOST_FW_RESULTS=FILE also writes them (with the
# git revision and core/ tree) to FILE, which `make bench` copies into
# docs/performance.md (tools/texcost/results.md, committed).
tex-cost-fw: fw-texcost-build $(FW_PLUGIN) $(BUILD)/fxr-report-probe
	@tools/texcost/measure-fw.sh $(FW_TC_OUT) "$(FW_TC_TARGETS)" $(FW_PLUGIN) $(BUILD)/fxr-report-probe "$(FW_TC_NAMES)"

# The same images, checked only (no counting): each prints the CRC and
# fragment count of its host build and of fxr-report-probe.  Not in `make
# test`: building the eight images (a per-scene core each) takes minutes on
# two cores; `make test-firmware` already runs textured scenes (texcube,
# texground) on every target.
.PHONY: test-texcost-fw
test-texcost-fw: fw-texcost-build $(BUILD)/fxr-report-probe
	@TEXCOST_CHECK=1 tools/texcost/measure-fw.sh $(FW_TC_OUT) "$(FW_TC_TARGETS)" - $(BUILD)/fxr-report-probe "$(FW_TC_NAMES)"
