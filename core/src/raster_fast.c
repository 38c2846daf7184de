/* The fast triangle path, for the small triangles that make up a mesh
 * (bounding box within FXR_FAST_MAX_EXTENT pixels): exact coverage (the
 * shared edge walk, in 32 bits), planes set up once per triangle from one
 * normalised reciprocal of the area, and every per-row and per-pixel value
 * stepped in 32-bit integers.  Larger triangles, slivers, colours that need
 * perspective correction and polygon offsets that can leave the depth range
 * go to the general path (raster_tri.c), which decides coverage with the
 * same edge walk.
 *
 * Planes.  Each attribute a (depth z14, colour channels) is the integer
 * plane V(i, j) = C + gx i + gy j over pixel indices relative to the
 * triangle's reference pixel (io, jo), with gx, gy the per-pixel gradients
 * rounded to integers and C = a0 + floor((gx ox + gy oy) / 2^S) (ox, oy:
 * from vertex 0 to the reference pixel centre, subpixels): the value at
 * pixel (i, j) is a0 + floor((gx (xc - x0) + gy (yc - y0)) / 2^S), the
 * plane through vertex 0 with the rounded gradients, sampled at the pixel
 * centre.  V is evaluated and stepped mod 2^32: the steps (along a row,
 * and from row to row along the left edge, with the edge walk's carry) are
 * exact, so a value never depends on where a row or a band starts.
 *
 * Span format.  Colour planes are kept at the precision the span stores:
 * RGB565 red and blue in Q5.11 packed in one word (red << 16 | blue), green
 * in Q6.10; RGB888 / XRGB8888 red and blue in Q8.8 packed, green in Q8.8;
 * L8 luma in Q8.16.  Every channel value includes the rounding half, so a
 * store is shifts and masks.  A packed add steps both channels exactly as
 * two adds would, because neither field leaves [0, 2^16) at a covered pixel
 * (values are within 1.5 + 0.5 per pixel of distance of the exact plane, at
 * most 34 units of a field whose covered values are at least 1/2 channel
 * step = 128 or 1024 units inside its ends).
 *
 * Gradients.  With A = 2 * area (subpixel^2) and r ~ 2^61 / |A|'s mantissa
 * (fxr_recip31, relative error < 2^-28), the barycentric gradients
 * b = (y20, -y10, -x20, x10) * 2^S / A are formed once (31-bit mantissas,
 * one shift), and every plane's gx = d1 b1x + d2 b2x (d = attribute
 * differences) is two 32x32->64 products and a shift: no divide.
 */
#include "raster_internal.h"

#define S FXR_S
#define HALF FXR_HALF

/* Largest bounding box (pixels, both ways) the fast path takes. */
#define FXR_FAST_MAX_EXTENT 32

/* plane slots: depth, then the colour planes of the format:
     RGB565(_BE)   packed red|blue (Q5.11 each), green (Q6.10)
     RGB888/XRGB   red, green, blue (Q8.16: the 8-bit output needs the finer
                   steps for the same error as 565's 5 and 6 bits)
     L8            luma (Q8.16) */
enum { PZ = 0, P1 = 1, P2 = 2, P3 = 3, NPL = 4 };

/* Rows of a small triangle: the exact span of every row is found first
   (edges only, into a short list), then the planes are evaluated at each
   span's first pixel, V = C_row + gx i with C_row stepped by gy (exact mod
   2^32, and clamping a span to the framebuffer costs nothing).  Two short
   loops with few live values each, instead of one long one. */
#define FAST_MAX_ROWS (FXR_FAST_MAX_EXTENT + 1)

typedef struct {
    int32_t l[FAST_MAX_ROWS], r[FAST_MAX_ROWS];   /* span [l, r) per row, clamped */
    int32_t nrows;
    uint32_t c[NPL];            /* plane values at pixel 0 of the first row */
    uint32_t gx[NPL], gy[NPL];  /* per pixel, per row */
    uint64_t gx64;              /* RGB565 on 64-bit hosts: the three colour steps in one word */
    uint8_t *crow;              /* colour row of the first row */
    uint16_t *drow;             /* depth row of the first row, or NULL: no depth test */
    int32_t stride, width;
    int32_t leq;
} fast_rows;

#if defined(__GNUC__)
#define FXR_NOINLINE __attribute__((noinline))
#else
#define FXR_NOINLINE
#endif

/* RGB565 on a 64-bit host: the three channels in one word, blue Q5.11 at
   bit 0, green Q6.10 at bit 17, red Q5.11 at bit 33, so one add steps all
   three and ((c & MASK) * 0x400801) >> 33 gathers the three integer parts
   into the pixel (MASK keeps them; the multiply moves them next to each
   other; checked for every channel value by host_tests/test_raster.c).
   The fields never carry into each other (each stays inside its 16 bits at
   covered pixels, as the 32-bit packing), so the pixels are exactly those
   of the 32-bit targets. */
#if UINTPTR_MAX > 0xFFFFFFFFu
#define FXR_FAST_565_64 1
#define PX565_MASK ((uint64_t)0x1F001F800F800u)
#define PX565_64(c) ((uint16_t)((((c) & PX565_MASK) * 0x400801u) >> 33))
#else
#define FXR_FAST_565_64 0
#endif

/* The span loops: per pixel, depth load, compare (LESS, or LEQUAL), store,
   colour step, pack, store.  CT/CINIT/CSTEP/STORE: the colour state of a
   format (from the packed rb and g planes at the span's first pixel). */
#define SPAN_LOOP(CMP)                                                                    \
    for (int32_t k = cl; k < cr; k++) {                                                 \
        int32_t dd = (int32_t)z >> 14;                                                  \
        if (dd CMP (int32_t)drow[k]) {                                                  \
            drow[k] = (uint16_t)dd;                                                     \
            STORE;                                                                      \
            drawn++;                                                                    \
        }                                                                               \
        z += gz; CSTEP;                                                                 \
    }

#define DEF_ROWS_BODY                                                                   \
    {                                                                                   \
        uint32_t cz = R->c[PZ], c1 = R->c[P1], c2 = R->c[P2], c3 = R->c[P3];            \
        const uint32_t gz = R->gx[PZ], g1 = R->gx[P1], g2 = R->gx[P2], g3 = R->gx[P3];  \
        uint8_t *crow = R->crow;                                                        \
        uint16_t *drow = R->drow;                                                       \
        uint32_t drawn = 0;                                                             \
        (void)g1; (void)g2; (void)g3; (void)c3;                                         \
        for (int32_t n = 0; n < R->nrows; n++) {                                        \
            int32_t cl = R->l[n], cr = R->r[n];                                         \
            if (cl < cr) {                                                              \
                uint32_t z = cz + gz * (uint32_t)cl;                                    \
                uint32_t v1 = c1 + g1 * (uint32_t)cl, v2 = c2 + g2 * (uint32_t)cl;      \
                uint32_t v3 = NC3 ? c3 + g3 * (uint32_t)cl : 0;                         \
                CT c = CINIT;                                                           \
                PXT *row = (PXT *)(void *)crow;                                         \
                (void)v1; (void)v2; (void)v3;                                           \
                if (!drow) {                                                            \
                    for (int32_t k = cl; k < cr; k++) { STORE; CSTEP; }                 \
                    drawn += (uint32_t)(cr - cl);                                       \
                } else if (R->leq) {                                                    \
                    SPAN_LOOP(<=)                                                       \
                } else {                                                                \
                    SPAN_LOOP(<)                                                        \
                }                                                                       \
            }                                                                           \
            cz += R->gy[PZ]; c1 += R->gy[P1]; c2 += R->gy[P2];                          \
            if (NC3) c3 += R->gy[P3];                                                   \
            crow += R->stride;                                                          \
            if (drow) drow += R->width;                                                 \
        }                                                                               \
        return drawn;                                                                   \
    }

#define PX565(rb, g) ((((rb) >> 16) & 0xF800u) | (((g) >> 5) & 0x07E0u) | (((rb) >> 11) & 0x001Fu))

/* colour states: two packed words (565), three channels (888) */
typedef struct { uint32_t rb, g; } rbg;
typedef struct { uint32_t r, g, b; } rgb3;

#define NC3 0
#if FXR_FORMATS & (1 << FXR_FMT_RGB565)
static FXR_NOINLINE uint32_t rows_565(const fast_rows *R)
#if FXR_FAST_565_64
#define CT uint64_t
#define CINIT (((uint64_t)(v1 >> 16) << 33) | ((uint64_t)v2 << 17) | (v1 & 0xFFFFu))
#define CSTEP c += R->gx64
#define PXT uint16_t
#define STORE row[k] = PX565_64(c)
DEF_ROWS_BODY
#else
#define CT rbg
#define CINIT { v1, v2 }
#define CSTEP (c.rb += g1, c.g += g2)
#define PXT uint16_t
#define STORE row[k] = (uint16_t)PX565(c.rb, c.g)
DEF_ROWS_BODY
#endif
#undef CT
#undef CINIT
#undef CSTEP
#undef PXT
#undef STORE
#endif

#if FXR_FORMATS & (1 << FXR_FMT_RGB565_BE)
static FXR_NOINLINE uint32_t rows_565be(const fast_rows *R)
#define CT rbg
#define CINIT { v1, v2 }
#define CSTEP (c.rb += g1, c.g += g2)
#define PXT uint8_t
#define STORE { uint32_t p_ = PX565(c.rb, c.g); row[2 * k] = (uint8_t)(p_ >> 8); row[2 * k + 1] = (uint8_t)p_; }
DEF_ROWS_BODY
#undef CT
#undef CINIT
#undef CSTEP
#undef PXT
#undef STORE
#endif
#if FXR_FORMATS & (1 << FXR_FMT_L8)
static FXR_NOINLINE uint32_t rows_l8(const fast_rows *R)
#define CT uint32_t
#define CINIT v1
#define CSTEP c += g1
#define PXT uint8_t
#define STORE row[k] = (uint8_t)(c >> 16)
DEF_ROWS_BODY
#undef CT
#undef CINIT
#undef CSTEP
#undef PXT
#undef STORE
#endif
#undef NC3

#define NC3 1
#define CT rgb3
#define CINIT { v1, v2, v3 }
#define CSTEP (c.r += g1, c.g += g2, c.b += g3)
#if FXR_FORMATS & (1 << FXR_FMT_RGB888)
static FXR_NOINLINE uint32_t rows_888(const fast_rows *R)
#define PXT uint8_t
#define STORE { row[3 * k] = (uint8_t)(c.r >> 16); row[3 * k + 1] = (uint8_t)(c.g >> 16); row[3 * k + 2] = (uint8_t)(c.b >> 16); }
DEF_ROWS_BODY
#undef PXT
#undef STORE
#endif
#if FXR_FORMATS & (1 << FXR_FMT_XRGB8888)
static FXR_NOINLINE uint32_t rows_x888(const fast_rows *R)
#define PXT uint32_t
#define STORE row[k] = (c.r & 0xFF0000u) | ((c.g >> 8) & 0xFF00u) | (c.b >> 16)
DEF_ROWS_BODY
#undef PXT
#undef STORE
#endif
#undef CT
#undef CINIT
#undef CSTEP
#undef NC3

static uint32_t rows(const fast_rows *R, int fmt)
{
    switch (fmt) {
#if FXR_FORMATS & (1 << FXR_FMT_RGB565)
    case FXR_FMT_RGB565: return rows_565(R);
#endif
#if FXR_FORMATS & (1 << FXR_FMT_RGB565_BE)
    case FXR_FMT_RGB565_BE: return rows_565be(R);
#endif
#if FXR_FORMATS & (1 << FXR_FMT_RGB888)
    case FXR_FMT_RGB888: return rows_888(R);
#endif
#if FXR_FORMATS & (1 << FXR_FMT_XRGB8888)
    case FXR_FMT_XRGB8888: return rows_x888(R);
#endif
#if FXR_FORMATS & (1 << FXR_FMT_L8)
    case FXR_FMT_L8: return rows_l8(R);
#endif
    default: (void)R; return 0;
    }
}

/* The spans of rows [j, jend) between edges a (left) and b (right),
   clamped to [0, xmax); appends to R->l, R->r. */
static inline void walk(fast_rows *R, fxr_edge *a, fxr_edge *b, int32_t j, int32_t jend, int32_t xmax)
{
    int32_t ai = a->i, ae = a->e, aD = a->D, asq = a->sq, asr = a->sr;
    int32_t bi = b->i, be = b->e, bD = b->D, bsq = b->sq, bsr = b->sr;
    int32_t n = R->nrows;
    for (; j < jend; j++, n++) {
        R->l[n] = ai < 0 ? 0 : ai;
        R->r[n] = bi > xmax ? xmax : bi;
        ae += asr; ai += asq;
        if (ae > aD) { ae -= aD; ai++; }
        be += bsr; bi += bsq;
        if (be > bD) { be -= bD; bi++; }
    }
    a->i = ai; a->e = ae; b->i = bi; b->e = be;
    R->nrows = n;
}

static int32_t bitlen32(uint32_t v) { return v ? 32 - fxr_clz32(v) : 0; }
static uint32_t uabs32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

/* One plane: gradients rounded to integers, and the value at the reference
   pixel's centre.  False when a gradient reaches 2^lg per pixel (a sliver):
   depth may rise by up to 2^30 z14 units per pixel (an edge-on face; its
   covered values stay in [0, 2^30] up to the gradient error |g| 2^-27 per
   pixel, < 2^8 units over 32 pixels), colours by 2^24 (so a packed field
   stays inside its 16 bits: error < 1.5 + (0.5 + 2^-3) 33 units). */
#define PLANE(A0, A1, A2, LG, C, GX, GY)                                                  \
    do {                                                                                \
        int32_t d1_ = (A1) - (A0), d2_ = (A2) - (A0);                                   \
        int64_t x_ = (fxr_smul64(d1_, b1x) + fxr_smul64(d2_, b2x) + half) >> T;         \
        int64_t y_ = (fxr_smul64(d1_, b1y) + fxr_smul64(d2_, b2y) + half) >> T;         \
        if ((uint64_t)(x_ + ((int64_t)1 << (LG))) >= ((uint64_t)2 << (LG)) ||           \
            (uint64_t)(y_ + ((int64_t)1 << (LG))) >= ((uint64_t)2 << (LG)))             \
            return -1;                                                                  \
        C = (uint32_t)(int32_t)((int64_t)(A0) +                                         \
                                ((fxr_smul64((int32_t)x_, ox) + fxr_smul64((int32_t)y_, oy)) >> S)); \
        GX = (uint32_t)(int32_t)x_;                                                     \
        GY = (uint32_t)(int32_t)y_;                                                     \
    } while (0)

int32_t fxr_fast_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_fast_state *st,
                          const fxr_vrec *a, const fxr_vrec *b, const fxr_vrec *c)
{
    const fxr_vrec *v0 = a, *v1 = b, *v2 = c, *t;
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    if (v2->y < v1->y) { t = v1; v1 = v2; v2 = t; }
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    const int32_t ext = FXR_FAST_MAX_EXTENT * FXR_SUBPIXEL_ONE;
    int32_t xl = v0->x < v1->x ? v0->x : v1->x, xh = v0->x < v1->x ? v1->x : v0->x;
    if (v2->x < xl) xl = v2->x;
    if (v2->x > xh) xh = v2->x;
    /* the rasterizer's coordinate range first (the differences below fit) */
    if (xl < -FXR_RASTER_COORD_MAX || xh > FXR_RASTER_COORD_MAX || v0->y < -FXR_RASTER_COORD_MAX ||
        v2->y > FXR_RASTER_COORD_MAX)
        return 0;
    if (v2->y - v0->y >= ext || xh - xl >= ext)
        return -1;

    /* rows with centres in [y0, y2): j in [ceil((y0 - HALF)/2^S), ceil((y2 - HALF)/2^S)) */
    int32_t jtop = (v0->y - HALF + (1 << S) - 1) >> S;
    int32_t jmid = (v1->y - HALF + (1 << S) - 1) >> S;
    int32_t jbot = (v2->y - HALF + (1 << S) - 1) >> S;
    int32_t band_lo = fb->y0, band_hi = fb->y0 + fb->height;
    if (band_hi > frame_h) band_hi = frame_h;
    if (band_lo < 0) band_lo = 0;
    int32_t j0 = jtop > band_lo ? jtop : band_lo;
    int32_t j1 = jbot < band_hi ? jbot : band_hi;
    if (j0 >= j1)
        return 0;

    /* reference pixel and coordinates relative to its corner (< 2^14) */
    int32_t io = xl >> S, jo = v0->y >> S;
    int32_t xo = io * (1 << S), yo = jo * (1 << S);
    int32_t X0 = v0->x - xo, Y0 = v0->y - yo, X1 = v1->x - xo, Y1 = v1->y - yo, X2 = v2->x - xo, Y2 = v2->y - yo;
    int32_t x10 = X1 - X0, y10 = Y1 - Y0, x20 = X2 - X0, y20 = Y2 - Y0;
    /* area in y-down coordinates: > 0 means the long edge v0-v2 is on the left */
    int32_t area = x10 * y20 - x20 * y10;
    if (area == 0)
        return 0;

    int gouraud = st->colour == FXR_FAST_GOURAUD;
    int fmt = fb->format;
#if FXR_PERSPECTIVE
    if (gouraud) {
        /* perspective correction where it changes a pixel (raster_internal.h):
           the colour range back in the Q.16 channel scale */
        int32_t wlo = v0->w, whi = v0->w;
        if (v1->w < wlo) wlo = v1->w;
        if (v1->w > whi) whi = v1->w;
        if (v2->w < wlo) wlo = v2->w;
        if (v2->w > whi) whi = v2->w;
        if (whi != wlo) {
            int32_t range = 0;
            for (int k = 0; k < 3; k++) {
                int32_t lo = v0->c[k], hi = v0->c[k];
                if (v1->c[k] < lo) lo = v1->c[k];
                if (v1->c[k] > hi) hi = v1->c[k];
                if (v2->c[k] < lo) lo = v2->c[k];
                if (v2->c[k] > hi) hi = v2->c[k];
                int32_t rg = (hi - lo) << fxr_span_shift(fmt, k);
                if (rg > range) range = rg;
            }
            if (fxr_persp_colour(wlo, whi, whi, range))
                return -1;
        }
    }
#endif
    if (st->zoff) {
        /* the offset moves the whole plane: stay here only when every
           vertex stays inside the depth range with margin */
        int32_t z0 = fxr_vrec_z14(v0), z1 = fxr_vrec_z14(v1), z2 = fxr_vrec_z14(v2);
        int32_t zl = z0 < z1 ? z0 : z1, zh = z0 < z1 ? z1 : z0;
        if (z2 < zl) zl = z2;
        if (z2 > zh) zh = z2;
        if ((int64_t)zl + st->zoff < (1 << 13) || (int64_t)zh + st->zoff > FXR_Z14_FAR - (1 << 13))
            return -1;
    }

    /* barycentric gradients from one reciprocal of |A| */
    uint32_t aa = uabs32(area);
    int32_t ea = 1 - fxr_clz32(aa);                  /* aa 2^-ea in [2^30, 2^31) */
    uint32_t am = ea >= 0 ? aa >> ea : aa << -ea;
    int32_t r = (int32_t)fxr_recip31(am);            /* <= 2^31 - 1 */
    if (area < 0) r = -r;
    int32_t sb = bitlen32(uabs32(x10) | uabs32(y10) | uabs32(x20) | uabs32(y20));
    int32_t b1x = (int32_t)(fxr_smul64(y20, r) >> sb);
    int32_t b2x = (int32_t)(fxr_smul64(-y10, r) >> sb);
    int32_t b1y = (int32_t)(fxr_smul64(-x20, r) >> sb);
    int32_t b2y = (int32_t)(fxr_smul64(x10, r) >> sb);
    int32_t T = 61 + ea - sb - S;
    int64_t half = (int64_t)1 << (T - 1);
    int32_t ox = HALF - X0, oy = HALF - Y0;

    fast_rows R;
    uint32_t pc[NPL], pgx[NPL], pgy[NPL];
    int leq = st->depth_func == FXR_DEPTH_LEQUAL;
    PLANE(fxr_vrec_z14(v0), fxr_vrec_z14(v1), fxr_vrec_z14(v2), 30, pc[PZ], pgx[PZ], pgy[PZ]);
    /* depth: the offset and the rounding half folded in */
    pc[PZ] += (uint32_t)st->zoff + (1u << 13);
    int is565 = fmt == FXR_FMT_RGB565 || fmt == FXR_FMT_RGB565_BE;
    pc[P3] = pgx[P3] = pgy[P3] = 0;
    R.gx64 = 0;
    if (gouraud && is565) {
        uint32_t cr, gxr, gyr, cb, gxb, gyb;
        PLANE(v0->c[0], v1->c[0], v2->c[0], 24, cr, gxr, gyr);
        PLANE(v0->c[1], v1->c[1], v2->c[1], 24, pc[P2], pgx[P2], pgy[P2]);
        PLANE(v0->c[2], v1->c[2], v2->c[2], 24, cb, gxb, gyb);
        pc[P1] = (cr << 16) + cb; pgx[P1] = (gxr << 16) + gxb; pgy[P1] = (gyr << 16) + gyb;
#if FXR_FAST_565_64
        R.gx64 = ((uint64_t)(int64_t)(int32_t)gxr << 33) + ((uint64_t)(int64_t)(int32_t)pgx[P2] << 17) +
                 (uint64_t)(int64_t)(int32_t)gxb;
#endif
    } else if (gouraud) {
        /* Q8.8 vertex colours, Q8.16 planes */
        PLANE((int32_t)v0->c[0] << 8, (int32_t)v1->c[0] << 8, (int32_t)v2->c[0] << 8, 28, pc[P1], pgx[P1], pgy[P1]);
        if (fmt == FXR_FMT_L8) {
            pc[P2] = pgx[P2] = pgy[P2] = 0;
        } else {
            PLANE((int32_t)v0->c[1] << 8, (int32_t)v1->c[1] << 8, (int32_t)v2->c[1] << 8, 28, pc[P2], pgx[P2], pgy[P2]);
            PLANE((int32_t)v0->c[2] << 8, (int32_t)v1->c[2] << 8, (int32_t)v2->c[2] << 8, 28, pc[P3], pgx[P3], pgy[P3]);
        }
    } else {
        /* flat: the same planes with zero gradients (the span packs the
           constant colour as it would a Gouraud one) */
        if (is565) {
            pc[P1] = ((uint32_t)st->flat[0] << 16) + st->flat[2];
            pc[P2] = st->flat[1];
        } else {
            pc[P1] = (uint32_t)st->flat[0] << 8;
            pc[P2] = (uint32_t)st->flat[1] << 8;
            pc[P3] = (uint32_t)st->flat[2] << 8;
        }
        pgx[P1] = pgy[P1] = pgx[P2] = pgy[P2] = 0;
    }
    /* planes at pixel 0 (absolute index) of row j0: C - gx io + gy (j0 - jo) */
    for (int q = 0; q < NPL; q++) {
        R.c[q] = pc[q] - pgx[q] * (uint32_t)io + pgy[q] * (uint32_t)(j0 - jo);
        R.gx[q] = pgx[q];
        R.gy[q] = pgy[q];
    }

    /* edges, in absolute pixel indices, walked into the span list */
    int32_t jr0 = j0 - jo;
    int32_t xmax = frame_w < fb->width ? frame_w : fb->width;
    fxr_edge longe, shorte;
    int long_left = area > 0;
    int upper = j0 < jmid;
    fxr_edge_init32(&longe, X0, Y0, X2, Y2, jr0);
    longe.i += io;
    if (upper) fxr_edge_init32(&shorte, X0, Y0, X1, Y1, jr0);
    else fxr_edge_init32(&shorte, X1, Y1, X2, Y2, jr0);
    shorte.i += io;
    R.nrows = 0;
    fxr_edge *le = long_left ? &longe : &shorte, *re = long_left ? &shorte : &longe;
    if (upper) {
        int32_t jm = jmid < j1 ? jmid : j1;
        walk(&R, le, re, j0, jm, xmax);
        if (jmid < j1) {
            fxr_edge_init32(&shorte, X1, Y1, X2, Y2, jmid - jo);
            shorte.i += io;
            walk(&R, le, re, jmid, j1, xmax);
        }
    } else {
        walk(&R, le, re, j0, j1, xmax);
    }

    R.stride = fb->stride;
    R.width = fb->width;
    R.leq = leq;
    R.crow = (uint8_t *)fb->color + (size_t)(j0 - fb->y0) * (size_t)fb->stride;
    R.drow = FXR_ENABLE_DEPTH && st->depth_test && fb->depth ? fb->depth + (size_t)(j0 - fb->y0) * (size_t)fb->width : NULL;
    return (int32_t)rows(&R, fmt);
}
