/* Pixel packing shared by the span loops and framebuffer.c (internal). */
#ifndef FXR_FB_PACK_H
#define FXR_FB_PACK_H
#include "fxr/raster.h"

/* round(c * 31 / 255) and round(c * 63 / 255) for c in 0..255, exactly
   (checked exhaustively by host_tests/test_raster.c). */
/* n / 255 == (n * 257 + 257) >> 16 for every n < 65790 (no divide: the
   M0 has no divider). */
static inline uint32_t fxr_to5(int32_t c) { return (((uint32_t)c * 31u + 127u) * 257u + 257u) >> 16; }
static inline uint32_t fxr_to6(int32_t c) { return (((uint32_t)c * 63u + 127u) * 257u + 257u) >> 16; }

#if FXR_DITHER
/* Ordered dither with the 4x4 Bayer matrix: q = floor(c * step / 255 +
   (t + 0.5) / 16), t the pixel's threshold 0..15, in integers:
   (16 c step + 255 t + 127) / 4080, as (N >> 4) / 255 by the multiply-shift
   above (N >> 4 <= 16312, where it is exact).  A 4x4 tile of one colour then
   averages to c * step / 255 within 1/32 of a step, 0 and 255 stay exact,
   and q never exceeds step.  (Offsets truncated to whole 8-bit levels, as
   before, reached only +-3 of a 565 step's 8.2 levels: tile means up to a
   quarter step off.) */
static const uint8_t fxr_bayer4[16] = { 0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5 };
static inline uint32_t fxr_dither_q(int32_t c, int32_t x, int32_t y, uint32_t step)
{
    uint32_t t = fxr_bayer4[((y & 3) << 2) | (x & 3)];
    uint32_t n = ((uint32_t)c * step * 16u + t * 255u + 127u) >> 4;
    return (n * 257u + 257u) >> 16;
}
#endif

static inline uint32_t fxr_pack565(int32_t r, int32_t g, int32_t b, int32_t x, int32_t y)
{
#if FXR_DITHER
    return (fxr_dither_q(r, x, y, 31) << 11) | (fxr_dither_q(g, x, y, 63) << 5) | fxr_dither_q(b, x, y, 31);
#else
    (void)x; (void)y;
    return (fxr_to5(r) << 11) | (fxr_to6(g) << 5) | fxr_to5(b);
#endif
}

/* Stores 8-bit r, g, b at pixel x of the row starting at p (frame row y is
   only used for dithering). */
static inline void fxr_pack_px(int format, uint8_t *p, int32_t x, int32_t y, int32_t r, int32_t g, int32_t b)
{
    uint32_t v;
    switch (format) {
#if FXR_FORMATS & (1 << FXR_FMT_RGB565)
    case FXR_FMT_RGB565:
        ((uint16_t *)(void *)p)[x] = (uint16_t)fxr_pack565(r, g, b, x, y);
        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_RGB565_BE)
    case FXR_FMT_RGB565_BE:
        v = fxr_pack565(r, g, b, x, y);
        p[2 * x] = (uint8_t)(v >> 8);
        p[2 * x + 1] = (uint8_t)v;
        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_RGB888)
    case FXR_FMT_RGB888:
        p[3 * x] = (uint8_t)r; p[3 * x + 1] = (uint8_t)g; p[3 * x + 2] = (uint8_t)b;
        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_XRGB8888)
    case FXR_FMT_XRGB8888:
        ((uint32_t *)(void *)p)[x] = ((uint32_t)r << 16) | ((uint32_t)g << 8) | (uint32_t)b;
        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_L8)
    case FXR_FMT_L8:
        /* achromatic intensity: Rec. 601 luma weights in Q8 (77, 150, 29) */
        p[x] = (uint8_t)((r * 77 + g * 150 + b * 29 + 128) >> 8);
        break;
#endif
    default:
        /* y is read by the RGB565 cases alone (dithering): a build with
           FXR_FORMATS holding no RGB565 format must not warn about it */
        (void)v; (void)p; (void)x; (void)y; (void)r; (void)g; (void)b;
        break;
    }
}
#endif
