/* Triangle rasterization: exact scanline edge walking with the top-left
 * rule, plane-equation interpolation of depth and varyings, 16-bit depth
 * test, polygon offset.
 *
 * Coverage.  Row j is sampled at yc = (j + 1/2) * 2^S (S subpixel bits).  A
 * row belongs to the triangle when y_top <= yc < y_bottom; on that row the
 * span is the pixels i with x_left <= xc < x_right, xc = (i + 1/2) * 2^S.
 * Both span ends come from the same formula, i_end = ceil((x_edge(yc) -
 * 2^(S-1)) / 2^S), computed EXACTLY in integers (Bresenham-style quotient +
 * remainder stepping), with every edge walked top to bottom.  So an edge
 * shared by two triangles gives the same i_end to both, one uses it as its
 * first pixel and the other as its end: no pixel is drawn twice or missed.
 * Left and top edges are inside, right and bottom edges outside (the
 * top-left rule).
 *
 * Interpolation.  Every attribute a has a plane a(x, y) = a0 + Gx (x - x0) +
 * Gy (y - y0) with gradients per pixel in the attribute's own fixed-point
 * format.  Each span starts from the plane evaluated directly at its first
 * pixel centre (64-bit), so the values do not depend on where a band starts:
 * band rendering is byte-identical to full-frame rendering.
 */
#include "fxr/raster.h"
#include "raster_internal.h"
#include "fb_pack.h"

#define S FXR_SUBPIXEL_BITS
#define HALF (1 << (S - 1))

int64_t fxr_tri_area2(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    /* y points down in window space: negate so CCW (GL front) is positive */
    return -(((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) - ((int64_t)c->x - a->x) * ((int64_t)b->y - a->y));
}


typedef fxr_edge edge_walk;
#define edge_init fxr_edge_init64
#define edge_step(w) ((void)fxr_edge_step(w))

/* Plane gradient of attribute values (a0, a1, a2), per pixel, rounded.
   64-bit: a sliver thinner than a subpixel can have a depth slope beyond
   2^31 z14 units per pixel (its spans are then one or two pixels long). */
static int64_t grad(int64_t d1, int64_t d2, int64_t m1, int64_t m2, int64_t area, int64_t lim)
{
    /* (d1 m2 - d2 m1) * 2^S / area: |d| < 2^32, |m| < 2^19 -> < 2^60 */
    int64_t num = (d1 * m2 - d2 * m1) * (1 << S);
    int64_t g = fxr_div64_round(num, area);
    /* |g| <= lim = 2^61 / (triangle extent) keeps plane_at()'s products
       below 2^61 for every pixel of the triangle.  Only a plane rising by
       more than 2^61 / extent^2 units per pixel can hit it (far beyond any
       attribute range for a sliver of any length); it is flattened. */
    if (g > lim) g = lim;
    if (g < -lim) g = -lim;
    return g;
}

typedef struct {
    int64_t base;   /* value at (x0, y0) */
    int64_t gx, gy; /* per pixel */
} plane;

/* Gradient bound for a triangle: 2^61 / (its bounding-box extent + 2
   pixels), the extent in subpixels (plane_at's |dx|, |dy| stay below it). */
static int64_t grad_limit(const fxr_rvert *v0, const fxr_rvert *v1, const fxr_rvert *v2)
{
    int32_t xl = v0->x, xh = v0->x, yl = v0->y, yh = v0->y;
    const fxr_rvert *vs[2] = { v1, v2 };
    for (int k = 0; k < 2; k++) {
        if (vs[k]->x < xl) xl = vs[k]->x;
        if (vs[k]->x > xh) xh = vs[k]->x;
        if (vs[k]->y < yl) yl = vs[k]->y;
        if (vs[k]->y > yh) yh = vs[k]->y;
    }
    int64_t ext = (int64_t)xh - xl > (int64_t)yh - yl ? (int64_t)xh - xl : (int64_t)yh - yl;
    return (int64_t)fxr_udiv64((uint64_t)1 << 61, (uint64_t)(ext + 2 * (1 << S)));
}

static void plane_setup(plane *p, int64_t a0, int64_t a1, int64_t a2,
                        const fxr_rvert *v0, const fxr_rvert *v1, const fxr_rvert *v2, int64_t area, int64_t lim)
{
    int64_t x10 = (int64_t)v1->x - v0->x, y10 = (int64_t)v1->y - v0->y;
    int64_t x20 = (int64_t)v2->x - v0->x, y20 = (int64_t)v2->y - v0->y;
    p->base = a0;
    p->gx = grad(a1 - a0, a2 - a0, y10, y20, area, lim);
    p->gy = grad(a2 - a0, a1 - a0, x20, x10, area, lim);
}

/* Value of the plane at the centre of pixel (i, j).  Out of line in a
   build for size (-Os): once per span start, and six call sites. */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static int64_t plane_at(const plane *p, const fxr_rvert *v0, int32_t i, int32_t j)
{
    int64_t dx = (int64_t)i * (1 << S) + HALF - v0->x;
    int64_t dy = (int64_t)j * (1 << S) + HALF - v0->y;
    /* floor division by 2^S of the gradient terms (arithmetic shift) */
    return p->base + ((dx * p->gx + dy * p->gy) >> S);
}

int64_t fxr_polygon_offset_z14(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c,
                               fxr_q16 factor, fxr_q16 units)
{
    /* the slope of a triangle the rasterizer rejects (a vertex beyond
       FXR_RASTER_COORD_MAX) is not needed: 0, and no product can overflow */
    int ok = fxr_rvert_in_range(a) && fxr_rvert_in_range(b) && fxr_rvert_in_range(c);
    int64_t area = ok ? -fxr_tri_area2(a, b, c) : 0;
    int64_t m = 0;
    if (area != 0) {
        plane p;
        plane_setup(&p, a->z14, b->z14, c->z14, a, b, c, area, grad_limit(a, b, c));
        int64_t gx = p.gx < 0 ? -p.gx : p.gx, gy = p.gy < 0 ? -p.gy : p.gy;
        m = gx > gy ? gx : gy;                 /* GL's allowed max(|dz/dx|, |dz/dy|) */
        if (m > FXR_Z14_FAR)
            m = FXR_Z14_FAR;                   /* beyond the range: saturates anyway */
    }
    /* o = m factor + r units, r = one 16-bit LSB = 2^14 in z14; factor and
       units are Q16.16.  m < 2^31, |factor| < 2^31: product < 2^62. */
    int64_t o = (m * factor + (int64_t)units * 16384 + 32768) >> 16;
    /* anything beyond the whole depth range saturates the same way */
    if (o > FXR_Z14_FAR) o = FXR_Z14_FAR;
    if (o < -FXR_Z14_FAR) o = -FXR_Z14_FAR;
    return o;
}

static inline int depth_pass(int func, uint32_t z, uint32_t d)
{
    return FXR_DEPTH_FUNC_LEQ(func) ? z <= d : z < d;
}

/* Colour channel scale: raster_internal.h (fxr_to_channels). */
static void chan_to_rgb8(int fmt, uint32_t r, uint32_t g, uint32_t b, int32_t *o)
{
    r >>= 16; g >>= 16; b >>= 16;
    if (fxr_fmt_565(fmt)) {
        r = r > 31 ? 31 : r; g = g > 63 ? 63 : g; b = b > 31 ? 31 : b;
        o[0] = (int32_t)((r << 3) | (r >> 2)); o[1] = (int32_t)((g << 2) | (g >> 4)); o[2] = (int32_t)((b << 3) | (b >> 2));
    } else if (fxr_fmt_l8(fmt)) {
        r = r > 255 ? 255 : r;
        o[0] = o[1] = o[2] = (int32_t)r;
    } else {
        o[0] = (int32_t)(r > 255 ? 255 : r); o[1] = (int32_t)(g > 255 ? 255 : g); o[2] = (int32_t)(b > 255 ? 255 : b);
    }
}

/* The general span: depth that needs clamping, per-pixel shading, dither. */
static uint32_t span_general(const fxr_framebuffer *fb, const fxr_raster_state *st, int32_t row, int32_t fy,
                             int32_t i, int32_t n, int64_t z, int64_t gz, int clampz,
                             const int32_t *v, const int32_t *gv)
{
    uint8_t *cp = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    uint16_t *dp = fb->depth ? fb->depth + (size_t)row * (size_t)fb->width : NULL;
    /* steps wrap harmlessly in unsigned arithmetic after the last pixel */
    uint32_t gz32 = clampz ? 0u : (uint32_t)(int32_t)gz;
    uint32_t zz = (uint32_t)(int32_t)z;
    uint32_t drawn = 0;
    int fmt = fb->format;
    int test = FXR_ENABLE_DEPTH && st->depth_test && dp, write = st->depth_write, func = st->depth_func;
    /* varyings step in unsigned arithmetic: inside the triangle they are in
       range; the step after the last pixel may wrap, harmlessly */
    uint32_t vv[FXR_MAX_VARYINGS];
    int32_t fv[FXR_MAX_VARYINGS];
    for (int k = 0; k < st->nvary; k++)
        vv[k] = (uint32_t)v[k];
    for (int32_t x = i; x < i + n; x++) {
        uint32_t d16;
        if (clampz) {
            int64_t zc = z + gz * (x - i);
            d16 = fxr_depth16(zc < 0 ? 0 : zc > FXR_Z14_FAR ? FXR_Z14_FAR : (int32_t)zc);
        } else {
            d16 = (zz + (1u << 13)) >> 14;
            zz += gz32;
        }
        if (!test || depth_pass(func, d16, dp[x])) {
            if (test && write)
                dp[x] = (uint16_t)d16;
            int32_t c[3];
            if (st->frag) {
                for (int k = 0; k < st->nvary; k++)
                    fv[k] = (int32_t)vv[k];
                st->frag(st->frag_user, fv, &c[0], &c[1], &c[2]);
            } else {
                chan_to_rgb8(fmt, vv[0], vv[1], vv[2], c);
            }
            fxr_pack_px(fmt, cp, x, fy, c[0], c[1], c[2]);
            drawn++;
        }
        for (int k = 0; k < st->nvary; k++)
            vv[k] += (uint32_t)gv[k];
    }
    return drawn;
}

/* The fast Gouraud span: depth in range, colours in channel scale.  Per
   pixel: depth load, compare, store, three colour steps, pack, store. */
#define FXR_SPAN_LOOP(PTR_T, PTR_INIT, STORE)                                        \
    do {                                                                             \
        PTR_T px = PTR_INIT;                                                         \
        if (test) {                                                                  \
            const uint16_t *dend = dp + n;                                           \
            for (; dp < dend; dp++, px += PX_STEP) {                                 \
                int32_t d = (int32_t)zz >> 14;                                       \
                if (d < (int32_t)*dp) {                                              \
                    *dp = (uint16_t)(d + leq);                                       \
                    STORE;                                                           \
                    drawn++;                                                         \
                }                                                                    \
                zz += gz; r += gr; g += gg; b += gb;                                 \
            }                                                                        \
        } else {                                                                     \
            for (int32_t k = 0; k < n; k++, px += PX_STEP) {                         \
                STORE;                                                               \
                r += gr; g += gg; b += gb;                                           \
            }                                                                        \
            drawn += (uint32_t)n;                                                    \
        }                                                                            \
    } while (0)

/* Kept out of line: its loop then has the registers to itself. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static uint32_t span_fast(const fxr_framebuffer *fb, const fxr_raster_state *st, int32_t row,
                          int32_t i, int32_t n, int64_t z, int64_t gz64, const int32_t *v, const int32_t *gv)
{
    uint8_t *cp = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    uint16_t *dp = fb->depth ? fb->depth + (size_t)row * (size_t)fb->width + i : NULL;
    int test = FXR_ENABLE_DEPTH && st->depth_test && dp;
    /* LEQUAL is LESS on d - 1: pre-subtract one depth unit, compare
       signed (d - 1 = -1 at the near plane passes), add it back on store;
       rounding half pre-added */
    int32_t leq = FXR_DEPTH_FUNC_LEQ(st->depth_func);
    uint32_t zz = (uint32_t)(int32_t)z + (1u << 13) - (uint32_t)leq * (1u << 14);
    uint32_t gz = (uint32_t)(int32_t)gz64;
    uint32_t r = (uint32_t)v[0], g = (uint32_t)v[1], b = (uint32_t)v[2];
    uint32_t gr = (uint32_t)gv[0], gg = (uint32_t)gv[1], gb = (uint32_t)gv[2];
    uint32_t drawn = 0;
    switch (fb->format) {
#if FXR_HAS_RGB565
    case FXR_FMT_RGB565:
#define PX_STEP 1
        FXR_SPAN_LOOP(uint16_t *, (uint16_t *)(void *)cp + i,
                      *px = (uint16_t)(((r >> 5) & 0xF800u) | ((g >> 11) & 0x07E0u) | (b >> 16)));
#undef PX_STEP
        break;
#endif
#if FXR_HAS_RGB565_BE
    case FXR_FMT_RGB565_BE:
#define PX_STEP 2
        FXR_SPAN_LOOP(uint8_t *, cp + 2 * i,
                      { uint32_t p565 = ((r >> 5) & 0xF800u) | ((g >> 11) & 0x07E0u) | (b >> 16);
                        px[0] = (uint8_t)(p565 >> 8); px[1] = (uint8_t)p565; });
#undef PX_STEP
        break;
#endif
#if FXR_HAS_RGB888
    case FXR_FMT_RGB888:
#define PX_STEP 3
        FXR_SPAN_LOOP(uint8_t *, cp + 3 * i,
                      { px[0] = (uint8_t)(r >> 16); px[1] = (uint8_t)(g >> 16); px[2] = (uint8_t)(b >> 16); });
#undef PX_STEP
        break;
#endif
#if FXR_HAS_XRGB8888
    case FXR_FMT_XRGB8888:
#define PX_STEP 1
        FXR_SPAN_LOOP(uint32_t *, (uint32_t *)(void *)cp + i,
                      *px = ((r >> 16) << 16) | ((g >> 16) << 8) | (b >> 16));
#undef PX_STEP
        break;
#endif
#if FXR_HAS_L8
    case FXR_FMT_L8:
#define PX_STEP 1
        FXR_SPAN_LOOP(uint8_t *, cp + i, *px = (uint8_t)(r >> 16));
#undef PX_STEP
        break;
#endif
    default:
        break;
    }
    return drawn;
}

/* One span of n pixels from pixel i of band row `row` (frame row fy). */
static uint32_t span(const fxr_framebuffer *fb, const fxr_raster_state *st, int32_t row, int32_t fy,
                     int32_t i, int32_t n, int64_t z, int64_t gz, const int32_t *v, const int32_t *gv)
{
    int64_t zlast = z + gz * (n - 1);
    /* the fast path steps depth in 32 bits: only when every value of the
       span is inside the depth range (then no clamp is needed either) */
    int clampz = z < 0 || z > FXR_Z14_FAR || zlast < 0 || zlast > FXR_Z14_FAR;
    if (!clampz && !st->frag && !FXR_DITHER && (st->depth_write || !st->depth_test))
        return span_fast(fb, st, row, i, n, z, gz, v, gv);
    return span_general(fb, st, row, fy, i, n, z, gz, clampz, v, gv);
}

#if FXR_PERSPECTIVE
/* Perspective-correct varyings through perspective barycentrics: with
   q_i = w_min / w_i (Q0.30), the window-linear planes U = l1 q1, V = l2 q2
   and Q = sum l_i q_i give b1 = U / Q, b2 = V / Q, and every varying is
   a0 + b1 (a1 - a0) + b2 (a2 - a0): three planes whatever the number of
   varyings, one reciprocal (table + Newton, no divide) per evaluation. */
typedef struct {
    plane pu, pv, pq;
    int64_t a0[FXR_MAX_VARYINGS], d1[FXR_MAX_VARYINGS], d2[FXR_MAX_VARYINGS];
    int nv;
} persp;

/* round(65536 / k), k = 1..16: per-pixel steps of a segment of k pixels */
static const uint16_t persp_rstep[17] = {
    0, 65535, 32768, 21845, 16384, 13107, 10923, 9362, 8192, 7282, 6554, 5958, 5461, 5041, 4681, 4369, 4096
};

static void persp_eval(const persp *P, const fxr_rvert *v0, int32_t i, int32_t j, int32_t *out)
{
    int64_t U = plane_at(&P->pu, v0, i, j), V = plane_at(&P->pv, v0, i, j), Q = plane_at(&P->pq, v0, i, j);
    if (Q < 1) Q = 1;                      /* a centre on an edge: rounding */
    if (U < 0) U = 0;
    if (V < 0) V = 0;
    if (U > Q) U = Q;
    if (V > Q - U) V = Q - U;
    /* Q = m 2^e with m in [2^16, 2^17): R = 2^32 / m; b = U 2^30 / Q = (U R) >> (2 + e) */
    /* Q < 2^31 here (q_i <= 2^30, sum of l_i q_i within rounding) */
    if (Q > INT32_MAX) Q = INT32_MAX;
    int e = 15 - fxr_clz32((uint32_t)Q);    /* bit length - 17 */
    int32_t m = (int32_t)(e >= 0 ? Q >> e : Q << -e);
    int64_t R = fxr_recip(m);
    int sh = 2 + e;
    int64_t b1 = sh >= 0 ? (U * R) >> sh : (U * R) << -sh;
    int64_t b2 = sh >= 0 ? (V * R) >> sh : (V * R) << -sh;
    for (int k = 0; k < P->nv; k++)
        out[k] = fxr_sat64(P->a0[k] + ((b1 * P->d1[k] + b2 * P->d2[k]) >> 30));
}

static void persp_setup(persp *P, const fxr_rvert *v0, const fxr_rvert *v1, const fxr_rvert *v2,
                        int64_t area, int64_t lim, const int64_t *a0, const int64_t *a1, const int64_t *a2, int nv)
{
    int64_t wmin = v0->w;
    if (v1->w < wmin) wmin = v1->w;
    if (v2->w < wmin) wmin = v2->w;
    if (wmin < 1) wmin = 1;
    int64_t q0 = fxr_div64_round(wmin << 30, v0->w > 0 ? v0->w : 1);
    int64_t q1 = fxr_div64_round(wmin << 30, v1->w > 0 ? v1->w : 1);
    int64_t q2 = fxr_div64_round(wmin << 30, v2->w > 0 ? v2->w : 1);
    plane_setup(&P->pu, 0, q1, 0, v0, v1, v2, area, lim);
    plane_setup(&P->pv, 0, 0, q2, v0, v1, v2, area, lim);
    plane_setup(&P->pq, q0, q1, q2, v0, v1, v2, area, lim);
    P->nv = nv;
    for (int k = 0; k < nv; k++) {
        P->a0[k] = a0[k];
        P->d1[k] = a1[k] - a0[k];
        P->d2[k] = a2[k] - a0[k];
    }
}
#endif

/* The general path: 64-bit plane equations evaluated at every span start,
   perspective-correct varyings, per-pixel callbacks, depth clamping. */
uint32_t fxr_general_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                              const fxr_raster_state *st, const fxr_rvert *a, const fxr_rvert *b,
                              const fxr_rvert *c, int channels)
{
    FXR_CONFIG_REF();
    fxr_tri_frame F;
    if (!fxr_tri_frame_set(&F, fb, frame_w, frame_h, a, b, c))
        return 0;
    const fxr_rvert *v0 = F.v0, *v1 = F.v1, *v2 = F.v2;
    const int64_t area = F.area;
    const int32_t jmid = F.jmid, j0 = F.j0, j1 = F.j1, xmax = F.xmax;

    plane pz, pv[FXR_MAX_VARYINGS];
    int nv = st->nvary;
    int64_t lim = grad_limit(v0, v1, v2);
    plane_setup(&pz, v0->z14, v1->z14, v2->z14, v0, v1, v2, area, lim);
    /* varying values at the three vertices: as given for per-pixel shading,
       in the framebuffer's channel scale (rounding half pre-added: the fast
       span truncates) for Gouraud colours: fxr_render gives them so, and
       fxr_raster_triangle converts its Q8.16 colours before it calls */
    int64_t a0[FXR_MAX_VARYINGS], a1[FXR_MAX_VARYINGS], a2[FXR_MAX_VARYINGS];
    (void)channels;                  /* always 1 without a callback (fxr_raster_triangle converts) */
    if (!st->frag)
        nv = 3;
    for (int k = 0; k < nv; k++) {
        a0[k] = v0->v[k]; a1[k] = v1->v[k]; a2[k] = v2->v[k];
    }
#if FXR_PERSPECTIVE
    /* perspective correction where it changes a pixel (raster_internal.h):
       colours by their error bound, other varyings when w varies by 1/64 */
    int use_persp;
    if (st->frag) {
        int varying = 0;
        for (int k = 0; k < nv; k++)
            varying |= a0[k] != a1[k] || a0[k] != a2[k];
        use_persp = varying && fxr_persp_vary(v0->w, v1->w, v2->w);
    } else {
        int64_t range = 0;
        for (int k = 0; k < nv; k++) {
            int64_t rg = fxr_range3(a0[k], a1[k], a2[k]);
            if (rg > range) range = rg;
        }
        use_persp = fxr_persp_colour(v0->w, v1->w, v2->w, range);
    }
    persp P;
    if (use_persp)
        persp_setup(&P, v0, v1, v2, area, lim, a0, a1, a2, nv);
#else
    const int use_persp = 0;
#endif
    if (!use_persp)
        for (int k = 0; k < nv; k++)
            plane_setup(&pv[k], a0[k], a1[k], a2[k], v0, v1, v2, area, lim);
    int64_t zoff = 0;
    if (FXR_ENABLE_OFFSET && st->offset_on)
        zoff = fxr_polygon_offset_z14(v0, v1, v2, st->offset_factor, st->offset_units);
    int32_t gv[FXR_MAX_VARYINGS], vv[FXR_MAX_VARYINGS];
    for (int k = 0; k < nv && !use_persp; k++)
        gv[k] = fxr_sat64(pv[k].gx);   /* varyings: bounded formats, see raster.h */

    edge_walk longe, shorte;
    int long_left = area > 0;
    edge_init(&longe, v0->x, v0->y, v2->x, v2->y, j0);
    int upper = j0 < jmid;
    if (upper)
        edge_init(&shorte, v0->x, v0->y, v1->x, v1->y, j0);
    else
        edge_init(&shorte, v1->x, v1->y, v2->x, v2->y, j0);
    uint32_t drawn = 0;
    for (int32_t j = j0; j < j1; j++) {
        if (upper && j == jmid) {
            edge_init(&shorte, v1->x, v1->y, v2->x, v2->y, j);
            upper = 0;
        }
        int32_t il = long_left ? longe.i : shorte.i;
        int32_t ir = long_left ? shorte.i : longe.i;
        if (il < 0) il = 0;
        if (ir > xmax) ir = xmax;
        if (il < ir && !use_persp) {
            int64_t z = plane_at(&pz, v0, il, j) + zoff;
            for (int k = 0; k < nv; k++)
                vv[k] = fxr_sat64(plane_at(&pv[k], v0, il, j));
            drawn += span(fb, st, j - fb->y0, j, il, ir - il, z, pz.gx, vv, gv);
        }
#if FXR_PERSPECTIVE
        /* segments of FXR_PERSPECTIVE pixels: exact at each start and at the
           span's last pixel, linear between */
        for (int32_t x = il; use_persp && x < ir;) {
            int32_t L = ir - x < FXR_PERSPECTIVE ? ir - x : FXR_PERSPECTIVE;
            int32_t xt = x + L < ir ? x + L : ir - 1;
            int32_t steps = xt - x, vt[FXR_MAX_VARYINGS];
            persp_eval(&P, v0, x, j, vv);
            if (steps > 0) {
                persp_eval(&P, v0, xt, j, vt);
                for (int k = 0; k < nv; k++)
                    gv[k] = fxr_sat64((((int64_t)vt[k] - vv[k]) * persp_rstep[steps]) >> 16);
            } else {
                for (int k = 0; k < nv; k++)
                    gv[k] = 0;
            }
            int64_t z = plane_at(&pz, v0, x, j) + zoff;
            drawn += span(fb, st, j - fb->y0, j, x, L, z, pz.gx, vv, gv);
            x += L;
        }
#endif
        edge_step(&longe);
        edge_step(&shorte);
    }
    return drawn;
}

/* rvert -> fast-path vertex: colours in the channel scale with the half,
   into the span format; false when a value is out of the fast path's range */
#if FXR_ENABLE_FAST_PATH
static int vrec_from(fxr_vrec *f, const fxr_rvert *v, int fmt)
{
    int64_t ch[3];
    if (v->z14 < 0 || v->z14 > FXR_Z14_FAR)
        return 0;
    ch[0] = v->v[0]; ch[1] = v->v[1]; ch[2] = v->v[2];
    f->x = v->x; f->y = v->y; f->w = v->w;
    f->zf = (uint32_t)v->z14;
    for (int k = 0; k < 3; k++) {
        int64_t q = ch[k] >> fxr_span_shift(fmt, k);
        if (q < 0 || q > 0xFFFF)
            return 0;
        f->c[k] = (uint16_t)q;
    }
    return 1;
}
#endif

uint32_t fxr_tri_draw(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_raster_state *st,
                      const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, int channels, unsigned *paths)
{
    (void)channels;                          /* read only by the general path */
    if (!FXR_ENABLE_OFFSET && st->offset_on) {
        *paths |= FXR_PATH_GENERAL;          /* compiled out: nothing drawn (fxr_render refuses such objects) */
        return 0;
    }
    /* Gouraud colours (no per-pixel callback) with a written or absent
       depth buffer take the fast path when the triangle allows it */
    if (!st->frag && st->nvary == 3 && !FXR_DITHER && (st->depth_write || !st->depth_test)) {
#if FXR_ENABLE_FAST_PATH
        /* FXR_PATH_SMALL unless the fast path declined it for its size (or
           more often: a vertex out of its value range) */
        fxr_vrec fa, fbv, fc;
        unsigned small = FXR_PATH_SMALL;
        if (vrec_from(&fa, a, fb->format) && vrec_from(&fbv, b, fb->format) && vrec_from(&fc, c, fb->format)) {
            fxr_fast_state fs;
            fs.depth_test = st->depth_test;
            fs.depth_func = st->depth_func;
            fs.colour = FXR_FAST_GOURAUD;
            fs.flat[0] = fs.flat[1] = fs.flat[2] = 0;
            int64_t zo = FXR_ENABLE_OFFSET && st->offset_on ? fxr_polygon_offset_z14(a, b, c, st->offset_factor, st->offset_units) : 0;
            fs.zoff = (int32_t)zo;
            int32_t n = fxr_fast_triangle(fb, frame_w, frame_h, &fs, &fa, &fbv, &fc);
            if (n >= 0) {
                *paths |= small;
                return (uint32_t)n;
            }
            if (n == -2)
                small = 0;
        }
        *paths |= small;
#else
        if (fxr_fast_small(a->x, a->y, b->x, b->y, c->x, c->y))
            *paths |= FXR_PATH_SMALL;
#endif
    }
    *paths |= FXR_PATH_GENERAL;
#if FXR_ENABLE_GENERAL_PATH
    return fxr_general_triangle(fb, frame_w, frame_h, st, a, b, c, channels);
#else
    return 0;
#endif
}

uint32_t fxr_raster_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                             const fxr_raster_state *st,
                             const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    unsigned paths = 0;
    if (st->frag)
        return fxr_tri_draw(fb, frame_w, frame_h, st, a, b, c, 1, &paths);   /* varyings as given */
    /* Q8.16 colours into the channel scale with the half, as fxr_render
       gives them: then both take the same code (and a build that only
       renders scenes carries no conversion); saturated, so colours beyond
       the Q8.16 range stay defined */
    fxr_rvert v[3];
    const fxr_rvert *in[3] = { a, b, c };
    for (int k = 0; k < 3; k++) {
        int64_t ch[3];
        /* field by field: a struct copy is a memcpy call on some targets */
        v[k].x = in[k]->x; v[k].y = in[k]->y; v[k].z14 = in[k]->z14; v[k].w = in[k]->w;
        for (int q = 3; q < FXR_MAX_VARYINGS; q++)
            v[k].v[q] = in[k]->v[q];
        fxr_to_channels(fb->format, in[k]->v, ch);
        for (int q = 0; q < 3; q++)
            v[k].v[q] = fxr_sat64(ch[q] + 32768);
    }
    return fxr_tri_draw(fb, frame_w, frame_h, st, &v[0], &v[1], &v[2], 1, &paths);
}
