/* fxr textures: const texel data (it may live in flash), sampled per
 * fragment with GL's rules (docs/textures.md).
 *
 * Conventions:
 *   - texture coordinates (s, t) are GL's: 1.0 is one period of the image;
 *     meshes carry them per vertex in Q16.16 (fxr_mesh.texcoords);
 *   - texel (i, j) of a level covers [i, i + 1) x [j, j + 1) in texel
 *     units u = s * width, v = t * height; row j = 0 is the first row in
 *     memory and the BOTTOM of the image file (GL's t = 0: hosted loaders
 *     flip the file's rows);
 *   - nearest: texel (floor(u), floor(v)); linear: the 2x2 texels around
 *     (u - 1/2, v - 1/2), weighted by the fractions (8 bits each);
 *   - wrap repeat: i mod width; clamp (GL_CLAMP_TO_EDGE): i clamped to
 *     [0, width - 1]; the same for j with the height;
 *   - mipmaps: level k is max(1, width >> k) x max(1, height >> k), down to
 *     1 x 1 (power-of-two sizes only); the level is GL's nearest level to
 *     lambda = log2(rho) (GL_*_MIPMAP_NEAREST), rho = max(sqrt(ux^2 + vx^2),
 *     sqrt(uy^2 + vy^2)) (GL's scale factor, texels per pixel), chosen per
 *     triangle (affine ones) or, as GL does, per 2x2 pixel quad;
 *   - environment: GL_MODULATE (lit colour times texel, each channel) or
 *     GL_REPLACE (the texel; lighting ignored);
 *   - everything in integers: the same bytes on every target.
 */
#ifndef FXR_TEXTURE_H
#define FXR_TEXTURE_H

#include <stdint.h>
#include "fxr/config.h"

/** Texture mapping compiled in: 1 (default) or 0 (an object with a
    texture makes fxr_render return FXR_ERR_FORMAT; fxr-bake writes 0 for
    scenes without textures, which takes the texture code out). */
#ifndef FXR_ENABLE_TEXTURES
#define FXR_ENABLE_TEXTURES 1
#endif
/** Texture formats compiled in: a bit mask of 1 << FXR_TEX_*.  Default all
    (0x3F).  A texture of a format compiled out is FXR_ERR_FORMAT. */
#ifndef FXR_TEX_FORMATS
#define FXR_TEX_FORMATS 0x3F
#endif
/** Bilinear filtering compiled in: 1 (default) or 0 (a linear texture is
    FXR_ERR_FORMAT). */
#ifndef FXR_ENABLE_TEX_LINEAR
#define FXR_ENABLE_TEX_LINEAR 1
#endif
/** The specialised RGB565 span loops (RGB565 texture on an RGB565
    framebuffer: nearest / bilinear, repeat / clamp, modulate / replace)
    compiled in: 1 (default) or 0 (every textured fragment goes through the
    generic loop: the same pixels, more instructions per fragment and less
    flash; docs/textures.md "Cost" measures both). */
#ifndef FXR_ENABLE_TEX_FAST_LOOPS
#define FXR_ENABLE_TEX_FAST_LOOPS 1
#endif
#if FXR_ENABLE_TEX_FAST_LOOPS != 0 && FXR_ENABLE_TEX_FAST_LOOPS != 1
#error "FXR_ENABLE_TEX_FAST_LOOPS must be 0 or 1"
#endif
/** On x86-64 hosts built with GCC 12+ or clang (SSE2 is part of x86-64),
    the RGB565 repeat and clamp-to-edge span loops draw eight fragments a
    step in SSE2 lanes: 1 (default) or 0 (the scalar loops).  The same
    pixels either way (host_tests/test_texture.c); other targets and
    compilers ignore it. */
#ifndef FXR_ENABLE_TEX_SIMD
#define FXR_ENABLE_TEX_SIMD 1
#endif
#if FXR_ENABLE_TEX_SIMD != 0 && FXR_ENABLE_TEX_SIMD != 1
#error "FXR_ENABLE_TEX_SIMD must be 0 or 1"
#endif
/** Mipmapped textures compiled in: 1 (default) or 0 (a texture with more
    than one level is FXR_ERR_FORMAT). */
#ifndef FXR_ENABLE_TEX_MIPMAP
#define FXR_ENABLE_TEX_MIPMAP 1
#endif
/** Perspective correction of texture coordinates where it changes a texel:
    a triangle (or span segment) whose texture coordinates, interpolated
    window-linearly, would be off by more than FXR_TEX_PERSPECTIVE_MAX_ERROR
    / 256 texel anywhere (bound: texel range x (w_max / w_min - 1) / 4) is
    drawn in perspective-correct segments, each short enough that its own
    linear error is within the same bound.  Values 1..256; default 2
    (1/128 texel: a nearest texel choice moves only for fragments that
    close to a texel edge).  Measured in docs/textures.md and by make report. */
#ifndef FXR_TEX_PERSPECTIVE_MAX_ERROR
#define FXR_TEX_PERSPECTIVE_MAX_ERROR 2
#endif

#if FXR_TEX_PERSPECTIVE_MAX_ERROR < 1 || FXR_TEX_PERSPECTIVE_MAX_ERROR > 256
#error "FXR_TEX_PERSPECTIVE_MAX_ERROR must be 1..256 (1/256 texel units)"
#endif
#if FXR_ENABLE_TEXTURES && (FXR_TEX_FORMATS & 0x3F) == 0
#error "FXR_TEX_FORMATS compiles in no texture format: set FXR_ENABLE_TEXTURES 0 instead"
#endif
#if FXR_ENABLE_TEXTURES != 0 && FXR_ENABLE_TEXTURES != 1
#error "FXR_ENABLE_TEXTURES must be 0 or 1"
#endif

enum {
    FXR_TEX_RGB565 = 0,     /* uint16 native-endian 5:6:5 */
    FXR_TEX_RGB888 = 1,     /* 3 bytes R, G, B */
    FXR_TEX_XRGB8888 = 2,   /* uint32 0x00RRGGBB native-endian */
    FXR_TEX_L8 = 3,         /* one byte of luminance (grey) */
    FXR_TEX_P4 = 4,         /* 4-bit palette indices, two texels per byte, the even x in the high nibble */
    FXR_TEX_P8 = 5          /* 8-bit palette indices */
};
enum { FXR_TEX_NEAREST = 0, FXR_TEX_LINEAR = 1 };
enum { FXR_TEX_REPEAT = 0, FXR_TEX_CLAMP = 1 };
/* fxr_object.tex_env */
enum { FXR_TEX_MODULATE = 0, FXR_TEX_REPLACE = 1 };

/* Largest width / height of level 0 (texel units stay within Q16.16 after
   the per-triangle period reduction) and its number of mipmap levels. */
#define FXR_TEX_MAX_DIM 4096
#define FXR_TEX_MAX_LEVELS 13

/* One image level: width x height texels, rows `stride` bytes apart, row
   0 first (the bottom of the image). */
typedef struct {
    const void *texels;
    uint16_t width, height;
    uint32_t stride;
} fxr_tex_level;

typedef struct fxr_texture {
    const fxr_tex_level *levels;  /* levels[0] is the image; more: its mipmaps (see above) */
    const uint8_t *palette;       /* P4 / P8: R, G, B bytes of 16 / 256 entries; NULL otherwise */
    uint8_t format;               /* FXR_TEX_* */
    uint8_t nlevels;              /* 1, or the full chain 1 + log2(max(width, height)) */
    uint8_t filter;               /* FXR_TEX_NEAREST / FXR_TEX_LINEAR (minification and magnification) */
    uint8_t wrap_s, wrap_t;       /* FXR_TEX_REPEAT / FXR_TEX_CLAMP */
} fxr_texture;

/* Bytes per texel (P4: 0, two per byte; 0 for an unknown format). */
int fxr_tex_bpp(int format);

/* FXR_OK when t is a texture fxr_render can sample (sizes 1..FXR_TEX_MAX_DIM,
   strides holding a row, alignment of 16/32-bit texels, a mipmap chain of
   the right sizes and power-of-two level 0, a palette for P4/P8);
   FXR_ERR_FORMAT when it needs something compiled out (a format outside
   FXR_TEX_FORMATS, linear filtering, mipmaps); FXR_ERR_ARG otherwise. */
int fxr_texture_check(const fxr_texture *t);

/* Texel (i, j) of level `level` as 8-bit R, G, B (5/6-bit channels by
   GL's unorm conversion round(x 255 / max)), after wrapping i and j with
   the texture's modes (any integers). */
void fxr_tex_texel(const fxr_texture *t, int level, int32_t i, int32_t j, uint8_t rgb[3]);

/* The texel factors a fragment at level-`level` coordinates (u, v), Q16.16,
   gets: per channel m in [0, 4096] (4096 = 1.0), the texture's filter and
   wrap modes applied (docs/textures.md gives the exact arithmetic).  Every
   span loop computes exactly these (host_tests/test_texture.c checks). */
void fxr_tex_factors(const fxr_texture *t, int level, int32_t u, int32_t v, uint16_t m[3]);

/* GL's mipmap level for rho^2, the square of the scale factor (level-0
   texels per pixel) in Q32.32 (an unsigned 64-bit value): 0 when lambda =
   log2(rho) <= 1/2, else d with lambda in (d - 1/2, d + 1/2], clamped to
   nlevels - 1. */
int fxr_tex_level_of_rho2(uint64_t rho2_q32, int nlevels);

#endif /* FXR_TEXTURE_H */
