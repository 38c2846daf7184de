# The reference-scene firmware runs of issue 14 (`make fw-reference`; measured
# by `make firmware-report`, which quotes them in docs/firmware.md and, through
# it, docs/performance.md).  Included by ports/fw/build.mk.
#
#   reference  examples/spheres.scene itself (320 x 240, two 64 x 32 UV
#              spheres, 7,936 triangles) baked by fxr-bake, ONE full-frame band
#              (320 x 240 RGB565 + 16-bit depth), vertex scratch for every
#              vertex (fxr_render_scratch_bytes(scene, band rows), the core's
#              fastest mode, computed by the example at run time), one frame
#              (the unrotated scene that
#              `make bench` counts on x86), on FW_REF_TARGETS;
#   referencec the same scene baked in compact form (fxr-bake --compact:
#              int16 positions with per-axis steps, int16 normals), on
#              FW_REF_COMPACT_TARGETS;
#   spheres    the firmware spheres example (ports/fw/scenes/spheres.scene,
#              160 x 120, 16-row bands, 4 frames) with full vertex scratch on
#              FW_REF_FULL_TARGETS: the same frames the microbit renders with
#              1 KiB of scratch in `make test-firmware` (issue 14: microbit
#              instructions/frame <= 3x the full-scratch figure).
#
# Its own build tree FW_REF_OUT, made by a sub-make with FW_SCENE_SCRATCH=full
# (ports/fw/rules.mk).  The host build of the same images prints the line every
# target must print (scripts/fw-test), and its 1-row-band twin (-b1) the same.
# Too big for the microbit (flash and RAM), so not part of FW_EXAMPLES; not in
# `make test` either (building six cores with 250 KB of baked data each takes
# a minute or more; the runs themselves take seconds).

FW_REF_OUT          ?= $(BUILD)/fw-ref
FW_REF_TARGETS      ?= m4f m0plus m3 m7 rv32imac rv32i
FW_REF_FULL_TARGETS ?= m0plus
FW_REF_COMPACT_TARGETS ?= m4f m0plus
FW_REF_SUB = $(MAKE) --no-print-directory FW_OUT=$(FW_REF_OUT) FW_SCENES="reference referencec spheres" \
             FW_EXAMPLES="reference referencec spheres" FW_SCENE_SCRATCH=full
FW_REF_FILES = $(foreach t,$(FW_REF_TARGETS),$(FW_REF_OUT)/$(t)/reference.elf) \
               $(foreach t,$(FW_REF_FULL_TARGETS),$(FW_REF_OUT)/$(t)/spheres.elf) \
               $(foreach t,$(FW_REF_COMPACT_TARGETS),$(FW_REF_OUT)/$(t)/referencec.elf) \
               $(foreach e,reference referencec spheres,$(FW_REF_OUT)/host/$(e) $(FW_REF_OUT)/host/$(e)-b1)

.PHONY: fw-reference-build fw-reference
fw-reference-build:
	@$(FW_REF_SUB) -j$(JOBS) $(FW_REF_FILES)

fw-reference: fw-reference-build
	@scripts/fw-test $(FW_REF_OUT) "$(FW_REF_TARGETS)" reference
	@scripts/fw-test $(FW_REF_OUT) "$(FW_REF_COMPACT_TARGETS)" referencec
	@scripts/fw-test $(FW_REF_OUT) "$(FW_REF_FULL_TARGETS)" spheres
