/* Textures: validation, the reference texel fetch and filter (the span
   loops of raster_tex.c are checked against these), GL's level choice. */
#include "fxr/texture.h"
#include "fxr/render.h"
#include "tex_internal.h"

int fxr_tex_bpp(int format)
{
    switch (format) {
    case FXR_TEX_RGB565: return 2;
    case FXR_TEX_RGB888: return 3;
    case FXR_TEX_XRGB8888: return 4;
    case FXR_TEX_L8: return 1;
    case FXR_TEX_P8: return 1;
    default: return 0;     /* P4: two texels per byte */
    }
}

static uint32_t row_bytes(int format, uint32_t w)
{
    return format == FXR_TEX_P4 ? (w + 1u) / 2u : w * (uint32_t)fxr_tex_bpp(format);
}

int fxr_texture_check(const fxr_texture *t)
{
    if (!t || !t->levels || t->nlevels < 1 || t->nlevels > FXR_TEX_MAX_LEVELS || t->format > FXR_TEX_P8 ||
        t->filter > FXR_TEX_LINEAR || t->wrap_s > FXR_TEX_CLAMP || t->wrap_t > FXR_TEX_CLAMP)
        return FXR_ERR_ARG;
    if ((t->format == FXR_TEX_P4 || t->format == FXR_TEX_P8) && !t->palette)
        return FXR_ERR_ARG;
    /* a valid texture this build cannot sample (compiled out) */
    if (!FXR_ENABLE_TEXTURES || !(FXR_TEX_FORMATS & (1 << t->format)))
        return FXR_ERR_FORMAT;
    if (t->filter == FXR_TEX_LINEAR && !FXR_ENABLE_TEX_LINEAR)
        return FXR_ERR_FORMAT;
    if (t->nlevels > 1 && !FXR_ENABLE_TEX_MIPMAP)
        return FXR_ERR_FORMAT;
    uint32_t w0 = t->levels[0].width, h0 = t->levels[0].height;
    if (w0 < 1 || h0 < 1 || w0 > FXR_TEX_MAX_DIM || h0 > FXR_TEX_MAX_DIM)
        return FXR_ERR_ARG;
    if (t->nlevels > 1) {
        /* the whole chain, power-of-two level 0 */
        if ((w0 & (w0 - 1)) || (h0 & (h0 - 1)))
            return FXR_ERR_ARG;
        uint32_t m = w0 > h0 ? w0 : h0, n = 1;
        while (m > 1) { m >>= 1; n++; }
        if (t->nlevels != n)
            return FXR_ERR_ARG;
    }
    int bpp = fxr_tex_bpp(t->format);
    uintptr_t align = bpp == 2 ? 1u : bpp == 4 ? 3u : 0u;
    for (int k = 0; k < t->nlevels; k++) {
        const fxr_tex_level *l = &t->levels[k];
        uint32_t wk = w0 >> k, hk = h0 >> k;
        if (wk < 1) wk = 1;
        if (hk < 1) hk = 1;
        if (!l->texels || l->width != wk || l->height != hk || l->stride < row_bytes(t->format, wk) ||
            ((uintptr_t)l->texels & align) || (l->stride & (uint32_t)align))
            return FXR_ERR_ARG;
    }
    return FXR_OK;
}

static inline int32_t wrap(int32_t i, int32_t n, int mode)
{
    if (mode == FXR_TEX_CLAMP)
        return i < 0 ? 0 : i >= n ? n - 1 : i;
    if ((n & (n - 1)) == 0)
        return i & (n - 1);
    int32_t r = i % n;
    return r < 0 ? r + n : r;
}

/* Raw channels of texel (i, j) (wrapped) of a level: 5/6/5 bits for
   RGB565, 8 otherwise. */
static void texel_raw(const fxr_texture *t, const fxr_tex_level *l, int32_t i, int32_t j, uint32_t *ch)
{
    const uint8_t *row = (const uint8_t *)l->texels + (uint32_t)j * l->stride;
    uint32_t p, idx;
    switch (t->format) {
    case FXR_TEX_RGB565:
        p = ((const uint16_t *)(const void *)row)[i];
        ch[0] = p >> 11; ch[1] = (p >> 5) & 63u; ch[2] = p & 31u;
        return;
    case FXR_TEX_RGB888:
        ch[0] = row[3 * i]; ch[1] = row[3 * i + 1]; ch[2] = row[3 * i + 2];
        return;
    case FXR_TEX_XRGB8888:
        p = ((const uint32_t *)(const void *)row)[i];
        ch[0] = (p >> 16) & 255u; ch[1] = (p >> 8) & 255u; ch[2] = p & 255u;
        return;
    case FXR_TEX_L8:
        ch[0] = ch[1] = ch[2] = row[i];
        return;
    case FXR_TEX_P4:
        idx = (row[i >> 1] >> ((i & 1) ? 0 : 4)) & 15u;
        break;
    default:
        idx = row[i];
        break;
    }
    ch[0] = t->palette[3 * idx]; ch[1] = t->palette[3 * idx + 1]; ch[2] = t->palette[3 * idx + 2];
}

void fxr_tex_texel(const fxr_texture *t, int level, int32_t i, int32_t j, uint8_t rgb[3])
{
    const fxr_tex_level *l = &t->levels[level];
    uint32_t ch[3];
    texel_raw(t, l, wrap(i, l->width, t->wrap_s), wrap(j, l->height, t->wrap_t), ch);
    if (t->format == FXR_TEX_RGB565) {
        rgb[0] = (uint8_t)((ch[0] * 255u + 15u) / 31u);
        rgb[1] = (uint8_t)((ch[1] * 255u + 31u) / 63u);
        rgb[2] = (uint8_t)((ch[2] * 255u + 15u) / 31u);
    } else {
        rgb[0] = (uint8_t)ch[0]; rgb[1] = (uint8_t)ch[1]; rgb[2] = (uint8_t)ch[2];
    }
}

void fxr_tex_factors(const fxr_texture *t, int level, int32_t u, int32_t v, uint16_t m[3])
{
    const fxr_tex_level *l = &t->levels[level];
    uint32_t F[3];
    if (t->filter == FXR_TEX_NEAREST) {
        uint32_t ch[3];
        texel_raw(t, l, wrap(u >> 16, l->width, t->wrap_s), wrap(v >> 16, l->height, t->wrap_t), ch);
        for (int k = 0; k < 3; k++)
            F[k] = ch[k] << 16;
    } else {
        /* the 2x2 texels around (u - 1/2, v - 1/2), 8-bit weights, the sum
           exact: F = sum w_ij t_ij in the channel's own scale, Q.16 */
        int32_t us = (int32_t)((uint32_t)u - 32768u), vs = (int32_t)((uint32_t)v - 32768u);
        int32_t i0 = us >> 16, j0 = vs >> 16;
        uint32_t a = ((uint32_t)us >> 8) & 255u, b = ((uint32_t)vs >> 8) & 255u;
        int32_t ia = wrap(i0, l->width, t->wrap_s), ib = wrap(i0 + 1, l->width, t->wrap_s);
        int32_t ja = wrap(j0, l->height, t->wrap_t), jb = wrap(j0 + 1, l->height, t->wrap_t);
        uint32_t c00[3], c10[3], c01[3], c11[3];
        texel_raw(t, l, ia, ja, c00);
        texel_raw(t, l, ib, ja, c10);
        texel_raw(t, l, ia, jb, c01);
        texel_raw(t, l, ib, jb, c11);
        for (int k = 0; k < 3; k++) {
            uint32_t top = c00[k] * (256u - a) + c10[k] * a, bot = c01[k] * (256u - a) + c11[k] * a;
            F[k] = top * (256u - b) + bot * b;
        }
    }
    if (t->format == FXR_TEX_RGB565) {
        m[0] = (uint16_t)fxr_tex_mfac5(F[0]); m[1] = (uint16_t)fxr_tex_mfac6(F[1]); m[2] = (uint16_t)fxr_tex_mfac5(F[2]);
    } else {
        m[0] = (uint16_t)fxr_tex_mfac8(F[0]); m[1] = (uint16_t)fxr_tex_mfac8(F[1]); m[2] = (uint16_t)fxr_tex_mfac8(F[2]);
    }
}

int fxr_tex_level_of_rho2(uint64_t rho2, int nlevels)
{
    /* lambda > d - 1/2  <=>  rho^2 > 2^(2d - 1), rho^2 in Q32.32 */
    int d = 0;
    while (d + 1 < nlevels && rho2 > ((uint64_t)1 << (2 * (d + 1) - 1 + 32)))
        d++;
    return d;
}
