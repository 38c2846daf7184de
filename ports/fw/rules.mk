# fxr firmware build rules, shared by ports/cortex-m/build.mk,
# ports/riscv/build.mk and ports/fw/build.mk (whichever is included first
# defines them).  One ELF per (target, example): build/fw/TARGET/EXAMPLE.elf,
# with the core compiled for that target; the host build of the same main
# and examples is build/fw/host/EXAMPLE.
ifndef FW_RULES_INCLUDED
FW_RULES_INCLUDED := 1

FW_OUT       ?= $(BUILD)/fw
# Frames per example, band rows of the band buffer, optimisation level.
FW_FRAMES    ?= 4
FW_BAND_ROWS ?= 16
FW_OPT       ?= -O2
# Examples: each NAME has ports/fw/examples/NAME.c defining
# `const fxr_example fxr_example_NAME` (ports/fw/README.md).  Per example:
#   FW_EXAMPLE_SRCS_NAME       its sources (default ports/fw/examples/NAME.c)
#   FW_EXAMPLE_DEFS_NAME       -D options for main.c and its sources, e.g.
#                              -DFXR_FW_MAX_WIDTH=160 -DFXR_FW_SCRATCH_BYTES=4096
#   FW_EXAMPLE_CORE_DEFS_NAME  a core configuration (e.g. a pruned per-scene
#                              config): the core is then compiled for this
#                              example alone, and its sources see the same options.
#   FW_EXAMPLE_DEPS_NAME       generated files its objects need first (headers).
FW_EXAMPLES  ?= points hud $(FW_SCENES)
FW_EXAMPLE_DEFS_hud ?= -DFXR_FW_MAX_WIDTH=160 -DFXR_FW_MAX_BPP=1 -DFXR_FW_DEPTH=0

# Baked scenes: ports/fw/scenes/NAME.scene (or FW_SCENE_SRC_NAME) -> fxr-bake
# -> NAME_scene.c + NAME_config.h (the pruned core configuration), rendered by
# fxr_render() through ports/fw/examples/scene.c (--spin 32: the config is
# proven for every frame of that example's spin, 1/32 turn a frame, not only
# the scene as baked).  Vertex scratch:
# FW_SCENE_SCRATCH bytes on every target (fxr_render works with any size;
# less means more repeated vertex work), so the targets' instruction counts
# compare like with like.  FW_SCENE_SCRATCH=full: the core's fastest mode
# (every vertex processed once per frame), fxr_render_scratch_bytes(scene,
# band rows) computed by the example at run time (never a byte count fixed
# here), taken from a static arena of FW_SCENE_ARENA bytes (the example fails
# with FXR_ERR_SCRATCH if that is too small); for the large-RAM boards.
# Per scene: FW_SCENE_SRC_NAME its scene file, FW_SCENE_ROWS_NAME band rows
# (default FW_BAND_ROWS; `full`: one band as tall as the frame),
# FW_SCENE_FRAMES_NAME frames (default FW_FRAMES), FW_SCENE_BAKE_NAME extra
# fxr-bake options.  spheresc: the spheres example baked in compact form
# (fxr-bake --compact: int16 positions and normals), so every target checks
# the compact vertex path against the host's CRC too.
FW_SCENES        ?= cube spheres spheresc texcube texground
FW_SCENE_SRC_spheresc  ?= ports/fw/scenes/spheres.scene
FW_SCENE_BAKE_spheresc ?= --compact
FW_SCENE_SCRATCH ?= 1024
FW_SCENE_ARENA   ?= 1048576
FW_SCENE_DIR      = $(FW_OUT)/scenes
# The issue-14 reference scene, examples/spheres.scene itself (320 x 240, two
# 64 x 32 UV spheres), one full-frame band, one frame (the unrotated scene
# that `make bench` counts on x86).  Too big for the microbit: built for the
# large-RAM targets by ports/fw/reference.mk (FW_SCENES=reference there).
FW_SCENE_SRC_reference    ?= examples/spheres.scene
FW_SCENE_ROWS_reference   ?= full
FW_SCENE_FRAMES_reference ?= 1
FW_SCENE_SRC_referencec    ?= examples/spheres.scene
FW_SCENE_ROWS_referencec   ?= full
FW_SCENE_FRAMES_referencec ?= 1
FW_SCENE_BAKE_referencec   ?= --compact
fw_scene_src = $(or $(FW_SCENE_SRC_$(1)),ports/fw/scenes/$(1).scene)
fw_scene_size = $(shell awk '$$1=="size"{print $$2, $$3; exit}' $(call fw_scene_src,$(1)))
# Objects of a scene (one `object` line each): scene.c's RAM copies of the
# object records are sized for exactly these (88 bytes each on 32-bit targets).
fw_scene_objects = $(shell awk '$$1=="object"{n++} END{print n+0}' $(call fw_scene_src,$(1)))
fw_scene_scratch_defs = $(if $(filter full,$(FW_SCENE_SCRATCH)),-DFW_SCENE_FULL_SCRATCH=1 -DFXR_FW_SCRATCH_BYTES=$(FW_SCENE_ARENA),-DFXR_FW_SCRATCH_BYTES=$(FW_SCENE_SCRATCH))
fw_scene_rows = $(if $(filter full,$(1)),$(2),$(1))
define fw_scene
FW_EXAMPLE_SRCS_$(1) := ports/fw/examples/scene.c $$(FW_SCENE_DIR)/$(1)_scene.c
FW_EXAMPLE_DEFS_$(1) := -DFW_SCENE=$(1) -DFW_SCENE_W=$(word 1,$(call fw_scene_size,$(1))) \
    -DFW_SCENE_H=$(word 2,$(call fw_scene_size,$(1))) -DFXR_FW_MAX_WIDTH=$(word 1,$(call fw_scene_size,$(1))) \
    $$(call fw_scene_scratch_defs) -DFW_SCENE_MAX_OBJECTS=$(call fw_scene_objects,$(1)) \
    $(if $(FW_SCENE_ROWS_$(1)),-UFXR_FW_BAND_ROWS -DFXR_FW_BAND_ROWS=$(call fw_scene_rows,$(FW_SCENE_ROWS_$(1)),$(word 2,$(call fw_scene_size,$(1))))) \
    $(if $(FW_SCENE_FRAMES_$(1)),-UFXR_FW_FRAMES -DFXR_FW_FRAMES=$(FW_SCENE_FRAMES_$(1)))
FW_EXAMPLE_CORE_DEFS_$(1) := -I$$(FW_SCENE_DIR) -DFXR_CONFIG_FILE='"$(1)_config.h"'
FW_EXAMPLE_DEPS_$(1) := $$(FW_SCENE_DIR)/$(1)_config.h
$$(FW_SCENE_DIR)/$(1)_scene.c $$(FW_SCENE_DIR)/$(1)_config.h &: $(call fw_scene_src,$(1)) $$(BUILD)/fxr-bake
	@mkdir -p $$(@D)
	$$(BUILD)/fxr-bake $$< $(1) $$(@D) --spin 32 $(FW_SCENE_BAKE_$(1))
endef
$(foreach s,$(FW_SCENES),$(eval $(call fw_scene,$(s))))

# fxr-bake (main, d28a3c0) leaves fxr_pow_table's x0/mul/tshift/pshift out of
# its initializers; they are zero, which is harmless only for scenes without
# specular light (the pow table is then unused).  Until the baker writes
# them, its C compiles with this warning off.
FW_BAKED_WARN := -Wno-missing-field-initializers
# A pruned core (FXR_ENABLE_LINES 0, no point lights, ...) leaves static
# helpers (raster_line.c's plot()) and parameters (fxr_shade's p) unused,
# which -Wall -Wextra -Werror rejects; the core compiled for one scene's
# configuration takes the -Wunused family off, nothing else.
FW_PRUNED_WARN := -Wno-unused

FW_TARGETS   :=
FW_ELFS      :=

fw_example_srcs = $(or $(FW_EXAMPLE_SRCS_$(1)),ports/fw/examples/$(1).c)
# Objects of one image that depend on the example's options.
fw_image_srcs = ports/fw/main.c $(call fw_example_srcs,$(1))

FW_COMMON_SRCS := ports/fw/crc32.c ports/fw/stack.c
FW_HDRS := $(wildcard ports/fw/*.h) $(CORE_HDR)
FW_DEFS  = -DFXR_FW_FRAMES=$(FW_FRAMES) -DFXR_FW_BAND_ROWS=$(FW_BAND_ROWS) $(CORE_DEFS)
# Freestanding: no libc headers beyond the compiler's own, no builtin
# memcpy/memset, and no loop turned into a memset call either.
FW_CFLAGS = -std=c99 -pedantic -Wall -Wextra -Werror -ffreestanding \
            -fno-tree-loop-distribute-patterns -ffunction-sections -fdata-sections \
            $(FW_OPT) -g -fcallgraph-info=su -Icore/include -Iports/fw

# The example table of one image: ports/fw/example.h's fxr_fw_examples[].
.PRECIOUS: $(FW_OUT)/gen/tab-%.c
$(FW_OUT)/gen/tab-%.c:
	@mkdir -p $(@D)
	@{ echo '/* generated by ports/fw/rules.mk */'; echo '#include "example.h"'; \
	   for e in $(subst +, ,$*); do n=$$(echo $$e | tr - _); echo "extern const fxr_example fxr_example_$$n;"; done; \
	   printf 'const fxr_example *const fxr_fw_examples[] = {'; \
	   for e in $(subst +, ,$*); do n=$$(echo $$e | tr - _); printf ' &fxr_example_%s,' $$n; done; \
	   echo ' 0 };'; } > $@

# fw_target NAME, CC, CPU-FLAGS, LDSCRIPT-DIR, LDSCRIPT, PORT-SRCS
define fw_target
FW_TARGETS += $(1)
FW_CC_$(1) := $(2)
FW_AR_$(1) := $(patsubst %gcc,%ar,$(2))
FW_CPU_$(1) := $(3)
FW_LDDIR_$(1) := $(4)
FW_LDS_$(1) := $(5)
FW_PORT_OBJ_$(1) := $(patsubst %.c,$(FW_OUT)/$(1)/%.o,$(patsubst %.S,$(FW_OUT)/$(1)/%.o,$(6) ports/fw/fw_report.c))
FW_COMMON_OBJ_$(1) := $(FW_COMMON_SRCS:%.c=$(FW_OUT)/$(1)/%.o)

$(FW_OUT)/$(1)/%.o: %.c $(FW_HDRS)
	@mkdir -p $$(@D)
	$(2) $(3) $$(FW_CFLAGS) $$(FW_DEFS) -DFXR_FW_TARGET='"$(1)"' $(DEPFLAGS) -c $$< -o $$@

$(FW_OUT)/$(1)/%.o: %.S
	@mkdir -p $$(@D)
	$(2) $(3) $(DEPFLAGS) -c $$< -o $$@

$(FW_OUT)/$(1)/core.a: $(CORE_SRC:%.c=$(FW_OUT)/$(1)/%.o)
	rm -f $$@ && $$(FW_AR_$(1)) rcs $$@ $$^

# One eval per image: a plain $$(foreach) would join the images' rules on one line.
$$(foreach e,$$(FW_EXAMPLES),$$(eval $$(call fw_image,$(1),$$(e))))
endef

# fw_image TARGET, EXAMPLE: the ELF with its map file (libgcc members) and
# call graphs; objects that see the example's options live in TARGET/EXAMPLE/.
define fw_image
FW_ELFS += $(FW_OUT)/$(1)/$(2).elf
fw-elfs test-firmware-run firmware-report: $(FW_OUT)/$(1)/$(2).elf
FW_IMG_FLAGS_$(1)_$(2) = $$(FW_DEFS) $$(FW_EXAMPLE_CORE_DEFS_$(2)) $$(FW_EXAMPLE_DEFS_$(2))
FW_IMG_CORE_$(1)_$(2) := $(if $(FW_EXAMPLE_CORE_DEFS_$(2)),$(FW_OUT)/$(1)/$(2)/core.a,$(FW_OUT)/$(1)/core.a)

$(FW_OUT)/$(1)/$(2)/%.o: %.c $(FW_HDRS) $(FW_EXAMPLE_DEPS_$(2))
	@mkdir -p $$(@D)
	$$(FW_CC_$(1)) $$(FW_CPU_$(1)) $$(FW_CFLAGS) $$(FW_IMG_FLAGS_$(1)_$(2)) $$(FW_GEN_WARN) -DFXR_FW_TARGET='"$(1)"' $(DEPFLAGS) -c $$< -o $$@
$(FW_OUT)/$(1)/$(2)/$(FW_OUT)/scenes/%.o: FW_GEN_WARN = $(FW_BAKED_WARN)
$(FW_OUT)/$(1)/$(2)/core/%.o: FW_GEN_WARN = $(FW_PRUNED_WARN)
$(FW_OUT)/$(1)/$(2)/tab.o: $(FW_OUT)/gen/tab-$(2).c $(FW_HDRS) $(FW_EXAMPLE_DEPS_$(2))
	@mkdir -p $$(@D)
	$$(FW_CC_$(1)) $$(FW_CPU_$(1)) $$(FW_CFLAGS) $$(FW_IMG_FLAGS_$(1)_$(2)) $(DEPFLAGS) -c $$< -o $$@
$(FW_OUT)/$(1)/$(2)/core.a: $(CORE_SRC:%.c=$(FW_OUT)/$(1)/$(2)/%.o)
	rm -f $$@ && $$(FW_AR_$(1)) rcs $$@ $$^

$(FW_OUT)/$(1)/$(2).elf: $(FW_OUT)/$(1)/$(2)/tab.o $(patsubst %.c,$(FW_OUT)/$(1)/$(2)/%.o,$(call fw_image_srcs,$(2))) \
        $$(FW_COMMON_OBJ_$(1)) $$(FW_PORT_OBJ_$(1)) $$(FW_IMG_CORE_$(1)_$(2)) $$(wildcard $$(FW_LDDIR_$(1))/*.ld)
	$$(FW_CC_$(1)) $$(FW_CPU_$(1)) -nostdlib -Wl,--gc-sections -Wl,--no-warn-rwx-segments -Wl,-Map=$$(@:.elf=.map) \
	    -L$$(FW_LDDIR_$(1)) -T$$(FW_LDS_$(1)) -o $$@ $$(filter %.o %.a,$$^) -lgcc
endef

endif
