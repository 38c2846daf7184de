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
/** Perspective-correct attribute interpolation: 0 affine (window-space
    linear, like the notes' bilinear scheme), N = 8 or 16: exact at every
    N-th pixel of a span and linear between, 1 = per pixel.  Default 0... */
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

#if FXR_PERSPECTIVE != 0 && FXR_PERSPECTIVE != 1 && FXR_PERSPECTIVE != 8 && FXR_PERSPECTIVE != 16
#error "FXR_PERSPECTIVE must be 0 (affine), 1 (per pixel), 8 or 16 (per span segment)"
#endif

enum {
    FXR_FMT_RGB565 = 0,      /* uint16 native-endian 5:6:5 */
    FXR_FMT_RGB565_BE = 1,   /* byte-swapped: big-endian bytes as SPI panels take them */
    FXR_FMT_RGB888 = 2,      /* 3 bytes R, G, B */
    FXR_FMT_XRGB8888 = 3,    /* uint32 0x00RRGGBB native-endian */
    FXR_FMT_L8 = 4           /* one byte of intensity (achromatic: the notes' I) */
};

enum { FXR_DEPTH_LESS = 0, FXR_DEPTH_LEQUAL = 1 };

/* A band of the frame: rows [y0, y0 + height) of a width x frame_height frame. */
typedef struct {
    void *color;           /* height rows of `stride` bytes */
    uint16_t *depth;       /* height * width values, or NULL for no depth buffer */
    int32_t width, height; /* band size in pixels */
    int32_t stride;        /* bytes per colour row */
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

#endif /* FXR_RASTER_H */
