/* fxr rasterizer: triangles, lines and points into a framebuffer band with a
 * 16-bit depth buffer.
 *
 * Conventions (also in fxr/fxr.h):
 *   - window coordinates as in fxr/transform.h: subpixel units, y down,
 *     pixel centres at (i + 0.5, j + 0.5);
 *   - a pixel is covered when its centre is inside the triangle; centres
 *     exactly on an edge follow the top-left rule (left and top edges are
 *     inside, right and bottom edges outside), so triangles sharing an edge
 *     cover every pixel along it exactly once;
 *   - depth: 0 = near, 65535 = far; LESS and LEQUAL tests; polygon offset as
 *     GL: o = m*factor + r*units, m = max(|dz/dx|, |dz/dy|), r = 1 LSB, added
 *     before the test and clamped to 0..65535;
 *   - never writes outside the band buffers, whatever the coordinates.
 */
#ifndef FXR_RASTER_H
#define FXR_RASTER_H

#include "fxr/transform.h"

/** Framebuffer formats compiled in: a bit mask of 1 << FXR_FMT_*.  Default
    all.  A per-scene config keeps only the one it uses. */
#ifndef FXR_FORMATS
#define FXR_FORMATS 0x1F
#endif
/** Depth buffer compiled in (1, default) or out (0: scenes draw in painter's
    order and fxr_scene.depth_test must be 0). */
#ifndef FXR_ENABLE_DEPTH
#define FXR_ENABLE_DEPTH 1
#endif
/** Perspective-correct interpolation of triangle varyings (colours,
    normals, eye positions; depth is always window-linear, as in GL).
    Values: 0 affine (window-space linear, the notes' bilinear scheme);
    16 or 8: exact at the start of every 16 (8) pixel segment of a span and
    at its last pixel, linear between; 1: exact at every pixel.  Default 16.
    Lines and points interpolate affinely in every mode. */
#ifndef FXR_PERSPECTIVE
#define FXR_PERSPECTIVE 16
#endif
/** Ordered 4x4 dithering when converting to RGB565: 0 off (default), 1 on. */
#ifndef FXR_DITHER
#define FXR_DITHER 0
#endif
/** Line and point primitives and polygon modes line/point: 1 (default) or 0. */
#ifndef FXR_ENABLE_LINES
#define FXR_ENABLE_LINES 1
#endif

/** Perspective correction only where it changes a pixel: a triangle whose
    colours, interpolated window-linearly, would be off by at most
    FXR_PERSPECTIVE_MAX_ERROR / 64 of one framebuffer channel step anywhere
    (bound: colour range x (w_max / w_min - 1) / 4) is drawn affinely; the
    others get perspective-correct colours (FXR_PERSPECTIVE).  Per-pixel
    lighting varyings (normals, positions) are corrected when w varies by
    more than w_min / 64.  Values 0 (correct every triangle whose w varies)
    .. 64 (one whole step); default 8 (1/8 step: the rounded pixel moves for
    at most the pixels within 1/8 step of a rounding boundary).  The error
    it leaves and the instructions it saves are measured in
    docs/error-vs-runtime.md. */
#ifndef FXR_PERSPECTIVE_MAX_ERROR
#define FXR_PERSPECTIVE_MAX_ERROR 2
#endif
#if FXR_PERSPECTIVE_MAX_ERROR < 0 || FXR_PERSPECTIVE_MAX_ERROR > 64
#error "FXR_PERSPECTIVE_MAX_ERROR must be 0..64"
#endif
#ifdef FXR_PERSPECTIVE_AFFINE_SHIFT
#error "FXR_PERSPECTIVE_AFFINE_SHIFT was replaced by FXR_PERSPECTIVE_MAX_ERROR (an error bound in 1/64 channel steps)"
#endif

#if FXR_PERSPECTIVE != 0 && FXR_PERSPECTIVE != 1 && FXR_PERSPECTIVE != 8 && FXR_PERSPECTIVE != 16
#error "FXR_PERSPECTIVE must be 0 (affine), 1 (per pixel), 8 or 16 (per span segment)"
#endif

/* Framebuffer formats.  Macros, not an enum: the FXR_FORMATS guards
   (#if FXR_FORMATS & (1 << FXR_FMT_RGB888)) need values the preprocessor
   sees - an enum constant is 0 there, so every guard tested bit 0 and a
   one-format build kept all five formats, or none. */
#define FXR_FMT_RGB565 0         /* uint16 native-endian 5:6:5 */
#define FXR_FMT_RGB565_BE 1      /* byte-swapped: big-endian bytes as SPI panels take them */
#define FXR_FMT_RGB888 2         /* 3 bytes R, G, B */
#define FXR_FMT_XRGB8888 3       /* uint32 0x00RRGGBB native-endian */
#define FXR_FMT_L8 4             /* one byte of intensity (achromatic: the notes' I) */
#if (FXR_FORMATS) < 1 || (FXR_FORMATS) > 0x1F
#error "FXR_FORMATS must be a non-empty mask of (1 << FXR_FMT_*): 0x01..0x1F"
#endif

enum { FXR_DEPTH_LESS = 0, FXR_DEPTH_LEQUAL = 1 };

/* A band of the frame: rows [y0, y0 + height) of a width x frame_height frame. */
typedef struct {
    void *color;           /* height rows of `stride` bytes */
    uint16_t *depth;       /* height * width values, or NULL for no depth buffer */
    int32_t width, height; /* band size in pixels */
    int32_t stride;        /* bytes per colour row; a multiple of 2 (RGB565) or 4 (XRGB8888): rows are stored through aligned pointers */
    int32_t y0;            /* first frame row of the band */
    uint8_t format;        /* FXR_FMT_* */
} fxr_framebuffer;

/* Bytes per pixel of a format (0 for a format not compiled in). */
int fxr_format_bpp(int format);
/* Stores one colour (8-bit channels) at pixel (x, row) of the band. */
void fxr_fb_put(const fxr_framebuffer *fb, int32_t x, int32_t row, int32_t r, int32_t g, int32_t b);
/* Reads a pixel back as 8-bit RGB (expanding 565 exactly as panels do). */
void fxr_fb_get(const fxr_framebuffer *fb, int32_t x, int32_t row, uint8_t rgb[3]);
void fxr_fb_clear(const fxr_framebuffer *fb, const uint8_t rgb[3], uint16_t depth);

/* Largest |window coordinate| (subpixel units) the rasterizer accepts: it
   keeps every 64-bit product of the set-up below 2^62 and the per-row edge
   steps in 32 bits (raster_tri.c).  Triangles with a vertex beyond it are
   rejected (drawn as nothing); fxr_project() never produces one for a
   framebuffer within FXR_MAX_FB_DIM. */
#define FXR_RASTER_COORD_MAX ((int32_t)1 << (28 - FXR_SUBPIXEL_BITS))
/* Largest framebuffer width/height: the guard band (FXR_GUARD_BAND) puts
   window x in [-(G-1)/2 W, (G+1)/2 W]. */
#define FXR_MAX_FB_DIM ((int32_t)((2 * (int64_t)FXR_RASTER_COORD_MAX) / ((FXR_GUARD_BAND + 1) * (int64_t)FXR_SUBPIXEL_ONE)))

/** Varyings a triangle vertex carries (fxr_rvert.v): 3 for colours, 6 for
    per-pixel lighting (normal, position), 9 with vertex colours too.
    Values 3..9; default 9 (every feature); a per-scene config lowers it
    (fxr_render checks it against the shading modes compiled in). */
#ifndef FXR_MAX_VARYINGS
#define FXR_MAX_VARYINGS 9
#endif
#if FXR_MAX_VARYINGS < 3 || FXR_MAX_VARYINGS > 9
#error "FXR_MAX_VARYINGS must be 3..9"
#endif

/* A triangle vertex as the rasterizer takes it. */
typedef struct {
    int32_t x, y;                    /* window, subpixel units */
    int32_t z14;                     /* depth << 14 */
    int32_t w;                       /* clip w, Q16.16, > 0 (perspective correction) */
    int32_t v[FXR_MAX_VARYINGS];     /* varyings (formats set by the caller) */
} fxr_rvert;

/* Per-pixel shading callback for varyings the span cannot pack itself
   (per-pixel lighting): gets the interpolated varyings, returns 8-bit RGB. */
typedef void (*fxr_frag_fn)(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b);

typedef struct {
    uint8_t depth_test, depth_write, depth_func;
    fxr_q16 offset_factor, offset_units;   /* applied when offset_on */
    uint8_t offset_on;
    /* Colour source: nvary == 3 with frag == NULL: v[0..2] are R, G, B in
       Q8.16 (0..255 << 16), Gouraud.  frag != NULL: nvary varyings handed
       to frag per pixel. */
    int nvary;
    fxr_frag_fn frag;
    const void *frag_user;
} fxr_raster_state;

/* Twice the signed area in subpixel^2 units; > 0 for counter-clockwise in
   GL's y-up window space (our y points down, so the sign is flipped here). */
int64_t fxr_tri_area2(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c);

/* Draws a filled triangle into the band; returns the pixels written. */
uint32_t fxr_raster_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                             const fxr_raster_state *st,
                             const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c);
/* Depth slope m = max(|dz/dx|, |dz/dy|) of the triangle's plane, in z14
   units per pixel, and GL's offset o = m*factor + r*units in z14 units. */
int64_t fxr_polygon_offset_z14(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c,
                               fxr_q16 factor, fxr_q16 units);
/* A line segment (x-major or y-major DDA, one pixel per step at pixel
   centres, half-open at the end point) and a point (the pixel containing
   it).  `offset14` is added to the depth before the test. */
uint32_t fxr_raster_line(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                         const fxr_raster_state *st, const fxr_rvert *a, const fxr_rvert *b, int64_t offset14);
uint32_t fxr_raster_point(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                          const fxr_raster_state *st, const fxr_rvert *a, int64_t offset14);

#endif /* FXR_RASTER_H */
