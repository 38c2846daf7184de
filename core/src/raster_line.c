/* Lines and points with depth test and polygon offset.
 *
 * Rule (documented simplification of GL's diamond-exit rule): a line is
 * walked along its major axis; it covers one pixel per major-axis pixel
 * centre c in [start, end) - half-open, so connected segments do not draw
 * their shared vertex twice - and on the minor axis the pixel that
 * contains the line's exact position at c.  Depth and varyings are linear
 * along the line.  A point covers the pixel that contains it.
 */
#include "fxr/raster.h"
#include "xmath.h"
#include "fxr/config_id.h"
#include "fb_pack.h"

#define S FXR_SUBPIXEL_BITS
#define HALF (1 << (S - 1))

#if FXR_ENABLE_LINES
static uint32_t plot(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_raster_state *st,
                     int32_t px, int32_t py, int64_t z14, const int32_t *v)
{
    if (px < 0 || px >= frame_w || px >= fb->width || py < fb->y0 || py >= fb->y0 + fb->height || py >= frame_h)
        return 0;
    int32_t row = py - fb->y0;
    if (z14 < 0) z14 = 0;
    if (z14 > FXR_Z14_FAR) z14 = FXR_Z14_FAR;
    uint32_t d16 = fxr_depth16((int32_t)z14);
    if (FXR_ENABLE_DEPTH && st->depth_test && fb->depth) {
        uint16_t *dp = fb->depth + (size_t)row * (size_t)fb->width + px;
        if (!(FXR_DEPTH_FUNC_LEQ(st->depth_func) ? d16 <= *dp : d16 < *dp))
            return 0;
        if (st->depth_write)
            *dp = (uint16_t)d16;
    }
    uint8_t *cp = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    int32_t r, g, b;
    if (st->frag) {
        st->frag(st->frag_user, v, &r, &g, &b);
    } else {
        r = (v[0] + 32768) >> 16; g = (v[1] + 32768) >> 16; b = (v[2] + 32768) >> 16;
    }
    fxr_pack_px(fb->format, cp, px, py, r, g, b);
    return 1;
}
#endif

uint32_t fxr_raster_line(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                         const fxr_raster_state *st, const fxr_rvert *a, const fxr_rvert *b, int64_t offset14)
{
    FXR_CONFIG_REF();
#if FXR_ENABLE_LINES
    if (a->x < -FXR_RASTER_COORD_MAX || a->x > FXR_RASTER_COORD_MAX || a->y < -FXR_RASTER_COORD_MAX ||
        a->y > FXR_RASTER_COORD_MAX || b->x < -FXR_RASTER_COORD_MAX || b->x > FXR_RASTER_COORD_MAX ||
        b->y < -FXR_RASTER_COORD_MAX || b->y > FXR_RASTER_COORD_MAX)
        return 0;
    int64_t dx = (int64_t)b->x - a->x, dy = (int64_t)b->y - a->y;
    int xmajor = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    int64_t M0 = xmajor ? a->x : a->y, M1 = xmajor ? b->x : b->y;
    int64_t m0 = xmajor ? a->y : a->x, m1 = xmajor ? b->y : b->x;
    int64_t len = M1 - M0;
    if (len == 0)
        return 0;
    int dir = len > 0 ? 1 : -1;
    /* pixel centres c = (k + 1/2) 2^S with c in [M0, M1) walking up, or in
       (M1, M0] walking down */
    int64_t kstart, kend;
    if (dir > 0) {
        kstart = fxr_floordiv64(M0 - HALF + (1 << S) - 1, 1 << S);
        kend = fxr_floordiv64(M1 - HALF + (1 << S) - 1, 1 << S);       /* exclusive */
    } else {
        kstart = fxr_floordiv64(M0 - HALF, 1 << S);
        kend = fxr_floordiv64(M1 - HALF, 1 << S);                       /* exclusive (downward) */
    }
    /* cull the walk to the frame along the major axis */
    int64_t lo = 0, hi = xmajor ? frame_w : frame_h;
    if (!xmajor) { lo = fb->y0 > 0 ? fb->y0 : 0; if (fb->y0 + fb->height < hi) hi = fb->y0 + fb->height; }
    uint32_t drawn = 0;
    int32_t v[FXR_MAX_VARYINGS];
    for (int64_t k = kstart; k != kend; k += dir) {
        if (k < lo || k >= hi)
            continue;
        int64_t c = k * (1 << S) + HALF;
        int64_t t = c - M0;                       /* in [0, len) along the line */
        int64_t minor = m0 + fxr_div64_round(t * (m1 - m0), len);
        int32_t mp = (int32_t)fxr_floordiv64(minor, 1 << S);
        int64_t z = a->z14 + fxr_div64_round(t * ((int64_t)b->z14 - a->z14), len) + offset14;
        for (int q = 0; q < st->nvary; q++)
            v[q] = (int32_t)(a->v[q] + fxr_div64_round(t * ((int64_t)b->v[q] - a->v[q]), len));
        drawn += xmajor ? plot(fb, frame_w, frame_h, st, (int32_t)k, mp, z, v)
                        : plot(fb, frame_w, frame_h, st, mp, (int32_t)k, z, v);
    }
    return drawn;
#else
    (void)fb; (void)frame_w; (void)frame_h; (void)st; (void)a; (void)b; (void)offset14;
    return 0;
#endif
}

uint32_t fxr_raster_point(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                          const fxr_raster_state *st, const fxr_rvert *a, int64_t offset14)
{
#if FXR_ENABLE_LINES
    return plot(fb, frame_w, frame_h, st, (int32_t)fxr_floordiv64(a->x, 1 << S), (int32_t)fxr_floordiv64(a->y, 1 << S),
                (int64_t)a->z14 + offset14, a->v);
#else
    (void)fb; (void)frame_w; (void)frame_h; (void)st; (void)a; (void)offset14;
    return 0;
#endif
}
