/* fxr link-time configuration check.
 *
 * Some options change the layout of structs that cross translation units:
 * FXR_MAX_LIGHTS (fxr_lighting), FXR_POW_TABLE_SIZE (fxr_pow_table),
 * FXR_INDEX_BITS (meshes), FXR_MAX_VARYINGS (fxr_rvert), FXR_CLIP_MAX_ATTR
 * (fxr_clip_vert), and FXR_SUBPIXEL_BITS the units of window coordinates.
 * A unit built with other values than the core would read those structs
 * wrongly, so every core unit that handles them, and every call of
 * fxr_render, refers to the symbol
 *     fxr_config_L<lights>_P<pow table>_I<index bits>_V<varyings>_A<clip attributes>_S<subpixel bits>
 * and the core defines the one of its own configuration (config_id.c).
 * A program that mixes configurations fails to link with
 *     undefined reference to `fxr_config_L1_P256_I16_V3_A3_S8'
 * naming the configuration of the unit that differs.  The reference is a
 * relocation of type NONE: no bytes, no instructions.  Done by GCC for ELF
 * targets (x86-64, Arm, RISC-V); other compilers (Clang's assembler drops
 * the symbol of such a relocation) build without the check.  The options
 * must then be plain decimal numbers (they are pasted into the name).
 */
#ifndef FXR_CONFIG_ID_H
#define FXR_CONFIG_ID_H

#include "fxr/config.h"
#include "fxr/shade.h"
#include "fxr/raster.h"
#include "fxr/clip.h"

#define FXR_CFG_NAME_(l, p, i, v, a, s) fxr_config_L##l##_P##p##_I##i##_V##v##_A##a##_S##s
#define FXR_CFG_NAME(l, p, i, v, a, s) FXR_CFG_NAME_(l, p, i, v, a, s)
/* The symbol of this unit's configuration. */
#define FXR_CONFIG_SYM FXR_CFG_NAME(FXR_MAX_LIGHTS, FXR_POW_TABLE_SIZE, FXR_INDEX_BITS, FXR_MAX_VARYINGS, \
                                    FXR_CLIP_MAX_ATTR, FXR_SUBPIXEL_BITS)
#define FXR_CFG_STR_(x) #x
#define FXR_CFG_STR(x) FXR_CFG_STR_(x)

#if defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) && !defined(FXR_NO_CONFIG_CHECK)
#define FXR_CONFIG_CHECK 1
/* Inside a function body: a zero-size reference to the configuration's
   symbol, kept wherever the function is kept. */
#define FXR_CONFIG_REF() __asm__(".reloc ., BFD_RELOC_NONE, " FXR_CFG_STR(FXR_CONFIG_SYM))
#else
#define FXR_CONFIG_CHECK 0
#define FXR_CONFIG_REF() ((void)0)
#endif

#endif /* FXR_CONFIG_ID_H */
