/* Pixel packing shared by the span loops and framebuffer.c (internal). */
#ifndef FXR_FB_PACK_H
#define FXR_FB_PACK_H
#include "fxr/raster.h"

/* round(c * 31 / 255) and round(c * 63 / 255) for c in 0..255, exactly
   (checked exhaustively by host_tests/test_raster.c). */
/* n / 255 == (n * 257 + 257) >> 16 for every n <= 16192 (no divide: the
   M0 has no divider). */
static inline uint32_t fxr_to5(int32_t c) { return (((uint32_t)c * 31u + 127u) * 257u + 257u) >> 16; }
static inline uint32_t fxr_to6(int32_t c) { return (((uint32_t)c * 63u + 127u) * 257u + 257u) >> 16; }

#if FXR_DITHER
/* 4x4 Bayer thresholds in 1/16 of a 565 step, centred (-7.5..7.5 -> 0..15) */
static const uint8_t fxr_bayer4[16] = { 0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5 };
static inline int32_t fxr_dither(int32_t c, int32_t x, int32_t y, int32_t step)
{
    /* add (t - 7.5)/16 of one output step (255/step per 8-bit unit) */
    int32_t t = (int32_t)fxr_bayer4[((y & 3) << 2) | (x & 3)];
    int32_t v = c + ((2 * t - 15) * 255) / (32 * step);
    return v < 0 ? 0 : v > 255 ? 255 : v;
}
#endif

static inline uint32_t fxr_pack565(int32_t r, int32_t g, int32_t b, int32_t x, int32_t y)
{
#if FXR_DITHER
    r = fxr_dither(r, x, y, 31); g = fxr_dither(g, x, y, 63); b = fxr_dither(b, x, y, 31);
#else
    (void)x; (void)y;
#endif
    return (fxr_to5(r) << 11) | (fxr_to6(g) << 5) | fxr_to5(b);
}

/* Stores 8-bit r, g, b at pixel x of the row starting at p (frame row y is
   only used for dithering). */
static inline void fxr_pack_px(int format, uint8_t *p, int32_t x, int32_t y, int32_t r, int32_t g, int32_t b)
{
    uint32_t v;
    switch (format) {
#if FXR_HAS_RGB565
    case FXR_FMT_RGB565:
        ((uint16_t *)(void *)p)[x] = (uint16_t)fxr_pack565(r, g, b, x, y);
        break;
#endif
#if FXR_HAS_RGB565_BE
    case FXR_FMT_RGB565_BE:
        v = fxr_pack565(r, g, b, x, y);
        p[2 * x] = (uint8_t)(v >> 8);
        p[2 * x + 1] = (uint8_t)v;
        break;
#endif
#if FXR_HAS_RGB888
    case FXR_FMT_RGB888:
        p[3 * x] = (uint8_t)r; p[3 * x + 1] = (uint8_t)g; p[3 * x + 2] = (uint8_t)b;
        break;
#endif
#if FXR_HAS_XRGB8888
    case FXR_FMT_XRGB8888:
        ((uint32_t *)(void *)p)[x] = ((uint32_t)r << 16) | ((uint32_t)g << 8) | (uint32_t)b;
        break;
#endif
#if FXR_HAS_L8
    case FXR_FMT_L8:
        /* achromatic intensity: Rec. 601 luma weights in Q8 (77, 150, 29) */
        p[x] = (uint8_t)((r * 77 + g * 150 + b * 29 + 128) >> 8);
        break;
#endif
    default:
        (void)v; (void)p; (void)x; (void)r; (void)g; (void)b;
        break;
    }
}
#endif
