/* Framebuffer formats: packing 8-bit RGB into each supported pixel format. */
#include "fxr/raster.h"
#include "fb_pack.h"

int fxr_format_bpp(int format)
{
    switch (format) {
#if FXR_HAS_RGB565
    case FXR_FMT_RGB565: return 2;
#endif
#if FXR_HAS_RGB565_BE
    case FXR_FMT_RGB565_BE: return 2;
#endif
#if FXR_HAS_RGB888
    case FXR_FMT_RGB888: return 3;
#endif
#if FXR_HAS_XRGB8888
    case FXR_FMT_XRGB8888: return 4;
#endif
#if FXR_HAS_L8
    case FXR_FMT_L8: return 1;
#endif
    default: return 0;
    }
}

void fxr_fb_put(const fxr_framebuffer *fb, int32_t x, int32_t row, int32_t r, int32_t g, int32_t b)
{
    if (x < 0 || x >= fb->width || row < 0 || row >= fb->height)
        return;
    uint8_t *p = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    fxr_pack_px(fb->format, p, x, row + fb->y0, r, g, b);
}

void fxr_fb_get(const fxr_framebuffer *fb, int32_t x, int32_t row, uint8_t rgb[3])
{
    const uint8_t *p = (const uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    uint32_t v;
    rgb[0] = rgb[1] = rgb[2] = 0;
    if (x < 0 || x >= fb->width || row < 0 || row >= fb->height)
        return;
    switch (fb->format) {
    case FXR_FMT_RGB565:
    case FXR_FMT_RGB565_BE:
        v = fb->format == FXR_FMT_RGB565 ? ((const uint16_t *)(const void *)p)[x]
                                         : (uint32_t)(p[2 * x] << 8 | p[2 * x + 1]);
        /* bit replication: the exact inverse of round(c * 31 / 255) on 0..31 */
        rgb[0] = (uint8_t)(((v >> 11) << 3) | ((v >> 11) >> 2));
        rgb[1] = (uint8_t)((((v >> 5) & 63u) << 2) | (((v >> 5) & 63u) >> 4));
        rgb[2] = (uint8_t)(((v & 31u) << 3) | ((v & 31u) >> 2));
        break;
    case FXR_FMT_RGB888:
        rgb[0] = p[3 * x]; rgb[1] = p[3 * x + 1]; rgb[2] = p[3 * x + 2];
        break;
    case FXR_FMT_XRGB8888:
        v = ((const uint32_t *)(const void *)p)[x];
        rgb[0] = (uint8_t)(v >> 16); rgb[1] = (uint8_t)(v >> 8); rgb[2] = (uint8_t)v;
        break;
    case FXR_FMT_L8:
        rgb[0] = rgb[1] = rgb[2] = p[x];
        break;
    default:
        break;
    }
}

/* Wide stores for the clear: the buffers are uint16 (or byte) arrays, so
   the wider types must be allowed to alias them (GCC/Clang may_alias; a
   plain compiler gets the element loop). */
#if defined(__GNUC__)
typedef uint32_t __attribute__((may_alias)) fxr_u32a;
typedef uint64_t __attribute__((may_alias)) fxr_u64a;
#define FXR_WIDE_FILL 1
#else
#define FXR_WIDE_FILL 0
#endif

/* n uint16 values v from p (2-aligned) */
static void fill16(uint16_t *p, size_t n, uint16_t v)
{
#if FXR_WIDE_FILL
    if (n && ((uintptr_t)p & 2u)) { *p++ = v; n--; }
    uint32_t v2 = (uint32_t)v * 0x10001u;
#if UINTPTR_MAX > 0xFFFFFFFFu
    if (n >= 2 && ((uintptr_t)p & 4u)) { *(fxr_u32a *)(void *)p = v2; p += 2; n -= 2; }
    uint64_t v4 = (uint64_t)v2 * 0x100000001u;
    fxr_u64a *q = (fxr_u64a *)(void *)p;
    size_t n4 = n / 4;
    for (size_t k = 0; k < n4; k++)
        q[k] = v4;
    p += 4 * n4; n -= 4 * n4;
#endif
    fxr_u32a *w = (fxr_u32a *)(void *)p;
    size_t n2 = n / 2;
    for (size_t k = 0; k < n2; k++)
        w[k] = v2;
    p += 2 * n2; n -= 2 * n2;
#endif
    while (n--)
        *p++ = v;
}

/* n uint32 values from p (4-aligned) */
static void fill32(uint32_t *p, size_t n, uint32_t v)
{
    for (size_t k = 0; k < n; k++)
        p[k] = v;
}

void fxr_fb_clear(const fxr_framebuffer *fb, const uint8_t rgb[3], uint16_t depth)
{
    int bpp = fxr_format_bpp(fb->format);
    if (bpp == 0 || fb->width <= 0 || fb->height <= 0)
        return;
    /* the packed clear pixel, as bytes in memory order (dithered 565 differs
       per pixel and takes the packing path) */
    union { uint8_t b[4]; uint16_t h; uint32_t w; } px;   /* union: defined type punning */
    px.w = 0;
    fxr_pack_px(fb->format, px.b, 0, fb->y0, rgb[0], rgb[1], rgb[2]);
    int dither = FXR_DITHER && (fb->format == FXR_FMT_RGB565 || fb->format == FXR_FMT_RGB565_BE);
    /* a band whose rows are contiguous is one run */
    int whole = fb->stride == fb->width * bpp && !dither;
    int32_t rows = whole ? 1 : fb->height;
    size_t run = whole ? (size_t)fb->width * (size_t)fb->height : (size_t)fb->width;
    for (int32_t row = 0; row < rows; row++) {
        uint8_t *p = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
        if (dither) {
            for (int32_t x = 0; x < fb->width; x++)
                fxr_pack_px(fb->format, p, x, row + fb->y0, rgb[0], rgb[1], rgb[2]);
        } else if (bpp == 2) {
            fill16((uint16_t *)(void *)p, run, px.h);   /* the span stores' pixel type */
        } else if (bpp == 4) {
            fill32((uint32_t *)(void *)p, run, px.w);
        } else if (bpp == 1) {
            for (size_t x = 0; x < run; x++)
                p[x] = px.b[0];
        } else {
            for (size_t x = 0; x < run; x++) {
                p[3 * x] = px.b[0]; p[3 * x + 1] = px.b[1]; p[3 * x + 2] = px.b[2];
            }
        }
    }
    if (fb->depth)
        fill16(fb->depth, (size_t)fb->width * (size_t)fb->height, depth);
}
