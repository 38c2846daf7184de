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
#include "fb_pack.h"

#define S FXR_SUBPIXEL_BITS
#define HALF (1 << (S - 1))

int64_t fxr_tri_area2(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    /* y points down in window space: negate so CCW (GL front) is positive */
    return -(((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) - ((int64_t)c->x - a->x) * ((int64_t)b->y - a->y));
}

/* floor(n / d) for d > 0 */
static int64_t floordiv(int64_t n, int64_t d)
{
    int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

typedef struct {
    int32_t i;      /* ceil((x_edge - HALF) / 2^S) on the current row */
    int32_t e;      /* remainder, in (0, D] */
    int32_t D;      /* dy * 2^S */
    int32_t sq, sr; /* per-row step: quotient and remainder */
} edge_walk;

/* Edge from (xt, yt) to (xb, yb), yb > yt, positioned on row j. */
static void edge_init(edge_walk *w, int32_t xt, int32_t yt, int32_t xb, int32_t yb, int32_t j)
{
    int64_t dy = (int64_t)yb - yt, dx = (int64_t)xb - xt;
    int64_t D = dy * (1 << S);
    int64_t yc = (int64_t)j * (1 << S) + HALF;
    int64_t N = ((int64_t)xt - HALF) * dy + (yc - yt) * dx;
    int64_t i = floordiv(N + D - 1, D);          /* ceil(N / D) */
    int64_t step = dx * (1 << S);
    int64_t sq = floordiv(step, D);
    w->i = (int32_t)i;
    w->e = (int32_t)(N - (i - 1) * D);
    w->D = (int32_t)D;
    w->sq = (int32_t)sq;
    w->sr = (int32_t)(step - sq * D);
}

static inline void edge_step(edge_walk *w)
{
    w->e += w->sr;
    w->i += w->sq;
    if (w->e > w->D) {
        w->e -= w->D;
        w->i++;
    }
}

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
    return ((int64_t)1 << 61) / (ext + 2 * (1 << S));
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

/* Value of the plane at the centre of pixel (i, j). */
static inline int64_t plane_at(const plane *p, const fxr_rvert *v0, int32_t i, int32_t j)
{
    int64_t dx = (int64_t)i * (1 << S) + HALF - v0->x;
    int64_t dy = (int64_t)j * (1 << S) + HALF - v0->y;
    /* floor division by 2^S of the gradient terms (arithmetic shift) */
    return p->base + ((dx * p->gx + dy * p->gy) >> S);
}

int64_t fxr_polygon_offset_z14(const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c,
                               fxr_q16 factor, fxr_q16 units)
{
    int64_t area = -fxr_tri_area2(a, b, c);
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

static int in_range(const fxr_rvert *v)
{
    return v->x >= -FXR_RASTER_COORD_MAX && v->x <= FXR_RASTER_COORD_MAX &&
           v->y >= -FXR_RASTER_COORD_MAX && v->y <= FXR_RASTER_COORD_MAX;
}

static inline int depth_pass(int func, uint32_t z, uint32_t d)
{
    return func == FXR_DEPTH_LEQUAL ? z <= d : z < d;
}

/* One span: n pixels from pixel i of band row `row`, Gouraud colour. */
static uint32_t span(const fxr_framebuffer *fb, const fxr_raster_state *st, int32_t row, int32_t fy,
                     int32_t i, int32_t n, int64_t z, int64_t gz, const int32_t *v, const int32_t *gv)
{
    uint8_t *cp = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride;
    uint16_t *dp = fb->depth ? fb->depth + (size_t)row * (size_t)fb->width : NULL;
    int64_t zlast = z + gz * (n - 1);
    /* the fast path steps depth in 32 bits: only when every value of the
       span is inside the depth range (then no clamp is needed either) */
    int clampz = z < 0 || z > FXR_Z14_FAR || zlast < 0 || zlast > FXR_Z14_FAR;
    /* steps wrap harmlessly in unsigned arithmetic after the last pixel */
    uint32_t gz32 = clampz ? 0u : (uint32_t)(int32_t)gz;
    uint32_t zz = (uint32_t)(int32_t)z;
    uint32_t drawn = 0;
    int fmt = fb->format;
    int test = FXR_ENABLE_DEPTH && st->depth_test && dp, write = st->depth_write, func = st->depth_func;
    /* varyings step in unsigned arithmetic: inside the triangle they are in
       range; the step after the last pixel may wrap, harmlessly */
    uint32_t r = (uint32_t)v[0], g = (uint32_t)v[1], b = (uint32_t)v[2];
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
            if (st->frag) {
                int32_t fr, fg, fbb;
                for (int k = 0; k < st->nvary; k++)
                    fv[k] = (int32_t)vv[k];
                st->frag(st->frag_user, fv, &fr, &fg, &fbb);
                fxr_pack_px(fmt, cp, x, fy, fr, fg, fbb);
            } else {
                fxr_pack_px(fmt, cp, x, fy, (int32_t)((r + 32768u) >> 16), (int32_t)((g + 32768u) >> 16),
                            (int32_t)((b + 32768u) >> 16));
            }
            drawn++;
        }
        if (st->frag) {
            for (int k = 0; k < st->nvary; k++)
                vv[k] += (uint32_t)gv[k];
        } else {
            r += (uint32_t)gv[0]; g += (uint32_t)gv[1]; b += (uint32_t)gv[2];
        }
    }
    return drawn;
}

uint32_t fxr_raster_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                             const fxr_raster_state *st,
                             const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    /* sort by y (top first); ties keep input order, which does not matter:
       coverage depends only on the edges */
    const fxr_rvert *v0 = a, *v1 = b, *v2 = c, *t;
    if (!in_range(a) || !in_range(b) || !in_range(c))
        return 0;
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    if (v2->y < v1->y) { t = v1; v1 = v2; v2 = t; }
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    /* area in y-down coordinates: > 0 means the long edge v0-v2 is on the left */
    int64_t area = ((int64_t)v1->x - v0->x) * ((int64_t)v2->y - v0->y) - ((int64_t)v2->x - v0->x) * ((int64_t)v1->y - v0->y);
    if (area == 0)
        return 0;

    /* rows with centres in [y0, y2): j in [ceil((y0 - HALF)/2^S), ceil((y2 - HALF)/2^S)) */
    int32_t jtop = (int32_t)floordiv((int64_t)v0->y - HALF + (1 << S) - 1, 1 << S);
    int32_t jmid = (int32_t)floordiv((int64_t)v1->y - HALF + (1 << S) - 1, 1 << S);
    int32_t jbot = (int32_t)floordiv((int64_t)v2->y - HALF + (1 << S) - 1, 1 << S);
    int32_t band_lo = fb->y0, band_hi = fb->y0 + fb->height;
    if (band_hi > frame_h) band_hi = frame_h;
    if (band_lo < 0) band_lo = 0;
    int32_t j0 = jtop > band_lo ? jtop : band_lo;
    int32_t j1 = jbot < band_hi ? jbot : band_hi;
    if (j0 >= j1)
        return 0;
    int32_t xmax = frame_w < fb->width ? frame_w : fb->width;

    plane pz, pv[FXR_MAX_VARYINGS];
    int nv = st->nvary;
    int64_t lim = grad_limit(v0, v1, v2);
    plane_setup(&pz, v0->z14, v1->z14, v2->z14, v0, v1, v2, area, lim);
    for (int k = 0; k < nv; k++)
        plane_setup(&pv[k], v0->v[k], v1->v[k], v2->v[k], v0, v1, v2, area, lim);
    int64_t zoff = 0;
    if (st->offset_on)
        zoff = fxr_polygon_offset_z14(v0, v1, v2, st->offset_factor, st->offset_units);
    int32_t gv[FXR_MAX_VARYINGS], vv[FXR_MAX_VARYINGS];
    for (int k = 0; k < nv; k++)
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
        if (il < ir) {
            int64_t z = plane_at(&pz, v0, il, j) + zoff;
            for (int k = 0; k < nv; k++)
                vv[k] = fxr_sat64(plane_at(&pv[k], v0, il, j));
            drawn += span(fb, st, j - fb->y0, j, il, ir - il, z, pz.gx, vv, gv);
        }
        edge_step(&longe);
        edge_step(&shorte);
    }
    return drawn;
}
