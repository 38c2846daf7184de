/* Textured triangles (internal to the core): what fxr_render hands to
 * raster_tex.c.  docs/textures.md describes the design.
 *
 * A textured triangle arrives as three fxr_rvert whose varyings are, in
 * order, the colour source and then the texture coordinates:
 *   colour   flat / Gouraud: v[0..2] in the framebuffer's channel scale
 *            with the rounding half (raster_internal.h: what fxr_render's
 *            clipped triangles carry); per-pixel: v[0..5], the callback's
 *            varyings (eye normal, eye position);
 *   texture  v[n], v[n + 1]: u = s * width, v = t * height of level 0, in
 *            Q16.16 texels (n = 3, or 6 for per-pixel shading).
 * raster_tex.c draws it with the same exact edge walk as every other
 * triangle (so textured and untextured neighbours never crack), through
 * its own small-triangle path (32-bit planes) or its general path (64-bit
 * planes, perspective-correct segments), both ending in the textured span
 * loops.
 */
#ifndef FXR_TEX_INTERNAL_H
#define FXR_TEX_INTERNAL_H
#include "fxr/texture.h"
#include "fxr/raster.h"
#include "xmath.h"

typedef struct {
    const fxr_texture *tex;
    uint8_t env;             /* FXR_TEX_MODULATE / FXR_TEX_REPLACE */
    uint8_t flat;            /* flat shading: the colour is the same at the three vertices */
    uint8_t nvary;           /* varyings before u, v: 3 (colour) or 6 (per-pixel) */
    uint8_t depth_test, depth_func;
    uint8_t offset_on;
    fxr_q16 offset_factor, offset_units;
    fxr_frag_fn frag;        /* per-pixel shading: the lit colour of v[0..5], or NULL */
    const void *frag_user;
} fxr_tex_state;

/* A filtered channel sum F (Q.16 in the channel's own 5-, 6- or 8-bit
   scale) -> its factor in [0, 4096] (4096 = 1.0): F 4096 / (max 2^16),
   rounded (checked exhaustively for whole texels by host_tests). */
static inline uint32_t fxr_tex_mfac5(uint32_t F) { return ((F >> 8) * 270600u + (1u << 18)) >> 19; }
static inline uint32_t fxr_tex_mfac6(uint32_t F) { return ((F >> 8) * 133153u + (1u << 18)) >> 19; }
static inline uint32_t fxr_tex_mfac8(uint32_t F) { return ((F >> 8) * 4112u + (1u << 15)) >> 16; }

/* Draws a textured triangle into the band; returns the fragments written. */
uint32_t fxr_tex_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_tex_state *ts,
                          const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c);

/* A vertex's texture coordinates (s, t: Q16.16, 1.0 = one period) in level-0
   texels of t, Q16.16, saturated to int32 (fxr_render refuses nothing
   here: hosted loaders keep |s * width| below 2^14 texels). */
static inline void fxr_tex_vertex_uv(const fxr_texture *t, const fxr_q16 *st, int32_t *uv)
{
    for (int k = 0; k < 2; k++) {
        int64_t p = fxr_smul64(st[k], k ? t->levels[0].height : t->levels[0].width);
        uv[k] = p > INT32_MAX ? INT32_MAX : p < INT32_MIN ? INT32_MIN : (int32_t)p;
    }
}

#endif
