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
#include "fb_pack.h"

#define S FXR_S
#define HALF FXR_HALF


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
typedef struct {
    const fxr_fast_px *l;       /* fxr_fast_tri's span: [l[n], l[FXR_FAST_MAX_ROWS + n]) per row, clamped */
    int32_t nrows;
    uint32_t c[NPL];            /* plane values at pixel 0 of the first row */
    uint32_t gx[NPL], gy[NPL];  /* per pixel, per row */
    uint64_t c64, gx64, gy64;   /* RGB565 on 64-bit hosts: the three colour planes in one word */
    uint8_t *crow;              /* colour row of the first row */
    uint16_t *drow;             /* depth row of the first row, or NULL: no depth test */
    int32_t stride, width;
    int32_t leq;
} fast_rows;

#if defined(__GNUC__)
#define FXR_NOINLINE __attribute__((noinline))
#define FXR_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define FXR_NOINLINE
#define FXR_ALWAYS_INLINE inline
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
            int32_t cl = R->l[n], cr = R->l[FXR_FAST_MAX_ROWS + n];                     \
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
                } else if (FXR_DEPTH_FUNCS == 2 || (FXR_DEPTH_FUNCS == 3 && R->leq)) {  \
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
#if FXR_HAS_RGB565
/* The RGB565 colour state of a span (C565_*), then one rows body for both.
   64-bit hosts: the packed word is linear in the three planes (B + G 2^17 +
   R 2^33 mod 2^64, each the true signed plane value), so the row's value
   steps by gy64 and a span's first value is c + gx64 cl: at a covered pixel
   every field is inside [0, 2^16) and holds exactly the channel of the
   32-bit targets.  32-bit targets: red | blue packed (Q5.11 each), green
   Q6.10 kept in the top half of its word (the plane times 2^16, mod 2^32:
   the same 16-bit value at a covered pixel), so each channel is two shifts
   and no mask: red (rb >> 27) << 11, green (g >> 26) << 5, blue
   (rb << 16) >> 27. */
#if FXR_FAST_565_64
#define C565_ROWS  uint64_t cc = R->c64; const uint64_t gc = R->gx64, gcy = R->gy64
#define C565_SPAN  uint64_t c = cc + gc * (uint64_t)(uint32_t)cl
#define C565_PX    PX565_64(c)
#define C565_STEP  (c += gc)
#define C565_ROW   (cc += gcy)
#else
#define C565_ROWS                                                                         \
    uint32_t crb = R->c[P1], cg = R->c[P2] << 16;                                         \
    const uint32_t grb = R->gx[P1], gg = R->gx[P2] << 16, grby = R->gy[P1], ggy = R->gy[P2] << 16
#define C565_SPAN  uint32_t rb = crb + grb * (uint32_t)cl, g = cg + gg * (uint32_t)cl
#define C565_PX    (uint16_t)(((rb >> 27) << 11) | ((g >> 26) << 5) | ((rb << 16) >> 27))
#define C565_STEP  (rb += grb, g += gg)
#define C565_ROW   (crb += grby, cg += ggy)
#endif

/* One body per depth mode (dm: none, LESS, LEQUAL), so no row tests it. */
static FXR_ALWAYS_INLINE uint32_t rows_565_dm(const fast_rows *R, const int dm)
{
    uint32_t cz = R->c[PZ];
    const uint32_t gz = R->gx[PZ], gzy = R->gy[PZ];
    C565_ROWS;
    uint16_t *crow = (uint16_t *)(void *)R->crow;
    uint16_t *drow = R->drow;
    const size_t cstride = (size_t)R->stride / 2u, dstride = (size_t)R->width;
    /* both ends of a row from one pointer (fxr_fast_tri's span) */
    const fxr_fast_px *lp = R->l, *end = R->l + R->nrows;
    uint32_t drawn = 0;
    for (; lp < end; lp++) {
        int32_t cl = lp[0], cr = lp[FXR_FAST_MAX_ROWS];
        if (cl < cr) {
            uint32_t z = cz + gz * (uint32_t)cl;
            C565_SPAN;
            if (dm == 0) {
                for (int32_t k = cl; k < cr; k++) { crow[k] = C565_PX; C565_STEP; }
                drawn += (uint32_t)(cr - cl);
            } else {
                for (int32_t k = cl; k < cr; k++) {
                    int32_t dd = (int32_t)z >> 14;
                    if (dm == 2 ? dd <= (int32_t)drow[k] : dd < (int32_t)drow[k]) {
                        drow[k] = (uint16_t)dd;
                        crow[k] = C565_PX;
                        drawn++;
                    }
                    z += gz; C565_STEP;
                }
            }
        }
        cz += gzy; C565_ROW;
        crow += cstride;
        if (dm) drow += dstride;
    }
    return drawn;
}
#undef C565_ROWS
#undef C565_SPAN
#undef C565_PX
#undef C565_STEP
#undef C565_ROW
static FXR_NOINLINE uint32_t rows_565(const fast_rows *R)
{
    if (!R->drow) return rows_565_dm(R, 0);
    if (FXR_DEPTH_FUNCS == 2 || (FXR_DEPTH_FUNCS == 3 && R->leq)) return rows_565_dm(R, 2);
    return rows_565_dm(R, 1);
}
#undef CT
#undef CINIT
#undef CSTEP
#undef PXT
#undef STORE
#endif

#if FXR_HAS_RGB565_BE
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
#if FXR_HAS_L8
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
#if FXR_HAS_RGB888
static FXR_NOINLINE uint32_t rows_888(const fast_rows *R)
#define PXT uint8_t
#define STORE { row[3 * k] = (uint8_t)(c.r >> 16); row[3 * k + 1] = (uint8_t)(c.g >> 16); row[3 * k + 2] = (uint8_t)(c.b >> 16); }
DEF_ROWS_BODY
#undef PXT
#undef STORE
#endif
#if FXR_HAS_XRGB8888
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
#if FXR_HAS_RGB565
    case FXR_FMT_RGB565: return rows_565(R);
#endif
#if FXR_HAS_RGB565_BE
    case FXR_FMT_RGB565_BE: return rows_565be(R);
#endif
#if FXR_HAS_RGB888
    case FXR_FMT_RGB888: return rows_888(R);
#endif
#if FXR_HAS_XRGB8888
    case FXR_FMT_XRGB8888: return rows_x888(R);
#endif
#if FXR_HAS_L8
    case FXR_FMT_L8: return rows_l8(R);
#endif
    default: (void)R; return 0;
    }
}

/* ---- set-up shared by the fast spans (raster_internal.h) ---- */

/* The spans of rows [j, jend) between edges a (left) and b (right),
   clamped to [0, xmax); appends to t->span. */
static inline void walk(fxr_fast_tri *t, fxr_edge *a, fxr_edge *b, int32_t j, int32_t jend, int32_t xmax, int clamp)
{
    int32_t ai = a->i, ae = a->e, aD = a->D, asq = a->sq, asr = a->sr;
    int32_t bi = b->i, be = b->e, bD = b->D, bsq = b->sq, bsr = b->sr;
    int32_t n = t->nrows;
    for (; j < jend; j++, n++) {
        if (clamp) {
            t->span[n] = (fxr_fast_px)(ai < 0 ? 0 : ai > xmax ? xmax : ai);
            t->span[FXR_FAST_MAX_ROWS + n] = (fxr_fast_px)(bi > xmax ? xmax : bi < 0 ? 0 : bi);
        } else {
            t->span[n] = (fxr_fast_px)ai;
            t->span[FXR_FAST_MAX_ROWS + n] = (fxr_fast_px)bi;
        }
        ae += asr; ai += asq;
        if (ae > aD) { ae -= aD; ai++; }
        be += bsr; bi += bsq;
        if (be > bD) { be -= bD; bi++; }
    }
    a->i = ai; a->e = ae; b->i = bi; b->e = be;
    t->nrows = n;
}

static int32_t bitlen32(uint32_t v) { return v ? 32 - fxr_clz32(v) : 0; }
static uint32_t uabs32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

static inline int fast_begin(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_h, const fxr_vrec *a,
                             const fxr_vrec *b, const fxr_vrec *c)
{
    const fxr_vrec *v0 = a, *v1 = b, *v2 = c, *q;
    if (v1->y < v0->y) { q = v0; v0 = v1; v1 = q; }
    if (v2->y < v1->y) { q = v1; v1 = v2; v2 = q; }
    if (v1->y < v0->y) { q = v0; v0 = v1; v1 = q; }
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
    int32_t jbot = (v2->y - HALF + (1 << S) - 1) >> S;
    int32_t j0, j1;                /* locals (fxr_band_rows) */
    if (!fxr_band_rows(fb, frame_h, jtop, jbot, &j0, &j1))
        return 0;
    t->j0 = j0; t->j1 = j1;
    t->jmid = (v1->y - HALF + (1 << S) - 1) >> S;
    t->xl = xl; t->xh = xh;
    /* reference pixel and coordinates relative to its corner (< 2^14) */
    t->io = xl >> S;
    t->jo = v0->y >> S;
    int32_t xo = t->io * (1 << S), yo = t->jo * (1 << S);
    t->v[0] = v0; t->v[1] = v1; t->v[2] = v2;
    t->X[0] = v0->x - xo; t->Y[0] = v0->y - yo;
    t->X[1] = v1->x - xo; t->Y[1] = v1->y - yo;
    t->X[2] = v2->x - xo; t->Y[2] = v2->y - yo;
    int32_t x10 = t->X[1] - t->X[0], y10 = t->Y[1] - t->Y[0], x20 = t->X[2] - t->X[0], y20 = t->Y[2] - t->Y[0];
    /* area in y-down coordinates: > 0 means the long edge v0-v2 is on the left */
    t->area = x10 * y20 - x20 * y10;
    if (t->area == 0)
        return 0;
    return 1;
}

static inline void fast_bary(fxr_fast_tri *t)
{
    int32_t x10 = t->X[1] - t->X[0], y10 = t->Y[1] - t->Y[0], x20 = t->X[2] - t->X[0], y20 = t->Y[2] - t->Y[0];
    uint32_t aa = uabs32(t->area);
    int32_t ea = 1 - fxr_clz32(aa);                  /* aa 2^-ea in [2^30, 2^31) */
    uint32_t am = ea >= 0 ? aa >> ea : aa << -ea;
    int32_t r = (int32_t)fxr_recip31(am);            /* <= 2^31 - 1 */
    if (t->area < 0) r = -r;
    int32_t sb = bitlen32(uabs32(x10) | uabs32(y10) | uabs32(x20) | uabs32(y20));
    /* |x10| ... |y20| < 2^14: 32 x 16 products (two 16 x 16 on the M0) */
    t->b1x = (int32_t)(fxr_smul32x16(r, (int16_t)y20) >> sb);
    t->b2x = (int32_t)(fxr_smul32x16(r, (int16_t)-y10) >> sb);
    t->b1y = (int32_t)(fxr_smul32x16(r, (int16_t)-x20) >> sb);
    t->b2y = (int32_t)(fxr_smul32x16(r, (int16_t)x10) >> sb);
    t->T = 61 + ea - sb - S;
    t->half = (int64_t)1 << (t->T - 1);
    /* from vertex 0 to the centre of pixel 0 of row j0, subpixels */
    t->ox = HALF - t->v[0]->x;
    t->oy = t->j0 * (1 << S) + HALF - t->v[0]->y;
}

static inline int fast_plane(const fxr_fast_tri *t, int lg, int32_t a0, int32_t a1, int32_t a2, uint32_t *c,
                             uint32_t *gx, uint32_t *gy)
{
    int32_t d1 = a1 - a0, d2 = a2 - a0;
    int64_t x = (fxr_sdot2_64(d1, t->b1x, d2, t->b2x) + t->half) >> t->T;
    int64_t y = (fxr_sdot2_64(d1, t->b1y, d2, t->b2y) + t->half) >> t->T;
    if ((uint64_t)(x + ((int64_t)1 << lg)) >= ((uint64_t)2 << lg) || (uint64_t)(y + ((int64_t)1 << lg)) >= ((uint64_t)2 << lg))
        return 0;
    /* V(i, j) = a0 + floor((gx (xc - x0) + gy (yc - y0)) / 2^S) at pixel 0 of
       row j0: |gx|, |gy| < 2^30 and the offsets < 2^21, so the sum fits */
    *c = (uint32_t)(int32_t)((int64_t)a0 + (fxr_sdot2_64((int32_t)x, t->ox, (int32_t)y, t->oy) >> S));
    *gx = (uint32_t)(int32_t)x;
    *gy = (uint32_t)(int32_t)y;
    return 1;
}

/* RGB565 colour planes (values and differences < 2^16: Q5.11 red / blue,
   Q6.10 green) in 32-bit arithmetic, for the parts without a 32x32->64
   multiply (the M0+: six fewer 64-bit products per plane) and the same on
   every target:
     gx = (d1 B1x + d2 B2x + half) >> Tb,  B = b >> u to 14 bits, d halved,
     c  = a0 + gx (ox >> S) + gy (oy >> S) + ((gx (ox & M) + gy (oy & M)) >> S)
   (the last the exact floor split of (gx ox + gy oy) / 2^S).  |d| < 2^16
   and |B| < 2^14 keep every product and sum inside 31 bits, and |gx|,
   |gy| < 2^22 (else: the 64-bit plane) keep gx (ox & M) < 2^30.  A value
   is off the exact-gradient plane by at most the triangle's colour range
   times 2^-13 plus half a unit per pixel stepped (< 24 units of the 2^11
   a level has): the packed fields keep their 1024-unit margins. */
static inline int fast_bary16(fxr_fast_tri *t)
{
    uint32_t m = uabs32(t->b1x) | uabs32(t->b2x) | uabs32(t->b1y) | uabs32(t->b2y);
    int32_t u = bitlen32(m) - 14;
    if (u < 0) u = 0;
    t->B1x = t->b1x >> u; t->B2x = t->b2x >> u; t->B1y = t->b1y >> u; t->B2y = t->b2y >> u;
    t->Tb = t->T - u - 1;
    return t->Tb >= 1 && t->Tb <= 31;
}

static inline int fast_plane16(const fxr_fast_tri *t, int32_t a0, int32_t a1, int32_t a2, uint32_t *c, uint32_t *gx,
                               uint32_t *gy)
{
    int32_t d1 = (a1 - a0) >> 1, d2 = (a2 - a0) >> 1;
    int32_t h = (int32_t)1 << (t->Tb - 1);
    int32_t x = (d1 * t->B1x + d2 * t->B2x + h) >> t->Tb;
    int32_t y = (d1 * t->B1y + d2 * t->B2y + h) >> t->Tb;
    const int32_t lim = (int32_t)1 << 22;
    if (x <= -lim || x >= lim || y <= -lim || y >= lim)
        return 0;
    const int32_t M = (1 << S) - 1;
    *c = (uint32_t)(a0 + x * (t->ox >> S) + y * (t->oy >> S) + ((x * (t->ox & M) + y * (t->oy & M)) >> S));
    *gx = (uint32_t)x;
    *gy = (uint32_t)y;
    return 1;
}

/* the rows [j0, j1): the upper part between the long and the first short
   edge (when j0 is above the middle vertex), then the lower part with the
   second short edge in shorte */
static inline void walk_rows(fxr_fast_tri *t, fxr_edge *le, fxr_edge *re, fxr_edge *shorte, const int32_t *X,
                              const int32_t *Y, int32_t io, int32_t xmax, int upper, const int clamp)
{
    if (upper) {
        int32_t jm = t->jmid < t->j1 ? t->jmid : t->j1;
        walk(t, le, re, t->j0, jm, xmax, clamp);
        if (t->jmid < t->j1) {
            fxr_edge_init32(shorte, X[1], Y[1], X[2], Y[2], t->jmid - t->jo);
            shorte->i += io;
            walk(t, le, re, t->jmid, t->j1, xmax, clamp);
        }
    } else {
        walk(t, le, re, t->j0, t->j1, xmax, clamp);
    }
}

static inline void fast_spans(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_w)
{
    int32_t jr0 = t->j0 - t->jo, io = t->io;
    int32_t xmax = frame_w < fb->width ? frame_w : fb->width;
    const int32_t *X = t->X, *Y = t->Y;
    fxr_edge longe, shorte;
    int long_left = t->area > 0;
    int upper = t->j0 < t->jmid;
    fxr_edge_init32(&longe, X[0], Y[0], X[2], Y[2], jr0);
    longe.i += io;
    if (upper) fxr_edge_init32(&shorte, X[0], Y[0], X[1], Y[1], jr0);
    else fxr_edge_init32(&shorte, X[1], Y[1], X[2], Y[2], jr0);
    shorte.i += io;
    t->nrows = 0;
    fxr_edge *le = long_left ? &longe : &shorte, *re = long_left ? &shorte : &longe;
    /* every edge point of a covered row lies in [xl, xh], so with the
       vertices inside [0, xmax] (subpixels) every span is already inside
       the framebuffer: no clamping */
    if (t->xl >= 0 && t->xh <= xmax * FXR_SUBPIXEL_ONE)
        walk_rows(t, le, re, &shorte, X, Y, io, xmax, upper, 0);
    else
        walk_rows(t, le, re, &shorte, X, Y, io, xmax, upper, 1);
}

/* the same for the other fast spans (raster_phong.c, textures) */
int fxr_fast_begin(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_h, const fxr_vrec *a,
                   const fxr_vrec *b, const fxr_vrec *c)
{
    return fast_begin(t, fb, frame_h, a, b, c);
}
void fxr_fast_bary(fxr_fast_tri *t) { fast_bary(t); }
int fxr_fast_plane(const fxr_fast_tri *t, int lg, int32_t a0, int32_t a1, int32_t a2, uint32_t *c, uint32_t *gx,
                   uint32_t *gy)
{
    return fast_plane(t, lg, a0, a1, a2, c, gx, gy);
}
void fxr_fast_spans(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_w) { fast_spans(t, fb, frame_w); }

/* ---- perspective-correct barycentrics (Gouraud and per-pixel) ---- */

/* U = b1 q1, V = b2 q2, W = sum b_i q_i (q_i = w_min / w_i, Q0.30) are
   planes; at pixel i of a row whose plane values at pixel 0 are rowc,
   the perspective-correct barycentrics are b = U / W, V / W (Q0.30). */
static void persp_b(const uint32_t *rowc, const uint32_t *pgx, int32_t i, int32_t *b1, int32_t *b2)
{
    int64_t U = (int32_t)(rowc[0] + pgx[0] * (uint32_t)i), V = (int32_t)(rowc[1] + pgx[1] * (uint32_t)i);
    int64_t W = (int32_t)(rowc[2] + pgx[2] * (uint32_t)i);
    if (W < 1) W = 1;                      /* a centre on an edge: rounding */
    if (U < 0) U = 0;
    if (V < 0) V = 0;
    if (U > W) U = W;
    if (V > W - U) V = W - U;
    /* W = m 2^e, m in [2^30, 2^31): b = U 2^30 / W = (U r) >> (31 + e), r ~ 2^61 / m */
    int32_t e = 1 - fxr_clz32((uint32_t)W);
    uint32_t m = e >= 0 ? (uint32_t)W >> e : (uint32_t)W << -e;
    int32_t r = (int32_t)fxr_recip31(m);
    *b1 = (int32_t)(fxr_smul64((int32_t)U, r) >> (31 + e));
    *b2 = (int32_t)(fxr_smul64((int32_t)V, r) >> (31 + e));
}

/* The U, V, W planes of a triangle (fast_bary done); 0 when one does not
   fit (general path). */
static int persp_planes(const fxr_fast_tri *T, int32_t w0, int32_t w1, int32_t w2, uint32_t *pc, uint32_t *pgx,
                        uint32_t *pgy)
{
    int32_t wlo = w0;
    if (w1 < wlo) wlo = w1;
    if (w2 < wlo) wlo = w2;
    if (wlo < 1 || w1 < 1 || w2 < 1)
        return 0;
    int32_t q0 = (int32_t)fxr_udiv64((uint64_t)wlo << 30, (uint32_t)w0);
    int32_t q1 = (int32_t)fxr_udiv64((uint64_t)wlo << 30, (uint32_t)w1);
    int32_t q2 = (int32_t)fxr_udiv64((uint64_t)wlo << 30, (uint32_t)w2);   /* Q0.30, <= 2^30 */
    return fast_plane(T, 30, 0, q1, 0, &pc[0], &pgx[0], &pgy[0]) && fast_plane(T, 30, 0, 0, q2, &pc[1], &pgx[1], &pgy[1]) &&
           fast_plane(T, 30, q0, q1, q2, &pc[2], &pgx[2], &pgy[2]);
}

/* round(65536 / k), k = 1..32: the per-pixel step of a span of k + 1 pixels */
static const uint16_t fast_rstep[FXR_FAST_MAX_ROWS] = {
    0, 65535, 32768, 21845, 16384, 13107, 10923, 9362, 8192, 7282, 6554, 5958, 5461, 5041, 4681, 4369, 4096,
    3855, 3641, 3449, 3277, 3121, 2979, 2849, 2731, 2621, 2521, 2427, 2341, 2260, 2185, 2114, 2048
};

/* Gouraud colours that need perspective correction (fxr_persp_colour):
   exact at both ends of every span, linear between (the colour planes of
   the vertices a0 + b1 d1 + b2 d2 in the span format, RGB888 / L8 in
   Q8.16), stored per format; depth is the affine plane R->c/gx/gy[PZ]. */
typedef struct {
    uint32_t pc[3], pgx[3], pgy[3];
    int32_t a0[3], d1[3], d2[3];
} persp_gouraud;

static FXR_NOINLINE uint32_t rows_persp(const fast_rows *R, const persp_gouraud *G, int fmt)
{
    uint32_t cz = R->c[PZ], pc[3] = { G->pc[0], G->pc[1], G->pc[2] };
    const uint32_t gz = R->gx[PZ];
    uint8_t *crow = R->crow;
    uint16_t *drow = R->drow;
    uint32_t drawn = 0;
    for (int32_t n = 0; n < R->nrows; n++) {
        int32_t cl = R->l[n], cr = R->l[FXR_FAST_MAX_ROWS + n];
        if (cl < cr) {
            int32_t v[3], g[3] = { 0, 0, 0 }, b1, b2;
            persp_b(pc, G->pgx, cl, &b1, &b2);
            for (int k = 0; k < 3; k++)
                v[k] = G->a0[k] + (int32_t)((fxr_smul64(b1, G->d1[k]) + fxr_smul64(b2, G->d2[k])) >> 30);
            int32_t steps = cr - 1 - cl;
            if (steps > 0) {
                persp_b(pc, G->pgx, cr - 1, &b1, &b2);
                for (int k = 0; k < 3; k++) {
                    int32_t ve = G->a0[k] + (int32_t)((fxr_smul64(b1, G->d1[k]) + fxr_smul64(b2, G->d2[k])) >> 30);
                    g[k] = (int32_t)((fxr_smul64(ve - v[k], fast_rstep[steps]) + 32768) >> 16);
                }
            }
            uint32_t z = cz + gz * (uint32_t)cl;
            for (int32_t k = cl; k < cr; k++) {
                int32_t dd = (int32_t)z >> 14;
                if (!drow || (R->leq ? dd <= (int32_t)drow[k] : dd < (int32_t)drow[k])) {
                    uint32_t px;
                    if (drow)
                        drow[k] = (uint16_t)dd;
                    switch (fmt) {
                    case FXR_FMT_RGB565:
                    case FXR_FMT_RGB565_BE:
                        px = (((uint32_t)v[0] >> 11) << 11) | ((((uint32_t)v[1] >> 10) & 63u) << 5) | ((uint32_t)v[2] >> 11);
                        if (fmt == FXR_FMT_RGB565) {
                            ((uint16_t *)(void *)crow)[k] = (uint16_t)px;
                        } else {
                            crow[2 * k] = (uint8_t)(px >> 8); crow[2 * k + 1] = (uint8_t)px;
                        }
                        break;
                    case FXR_FMT_RGB888:
                        crow[3 * k] = (uint8_t)(v[0] >> 16); crow[3 * k + 1] = (uint8_t)(v[1] >> 16);
                        crow[3 * k + 2] = (uint8_t)(v[2] >> 16);
                        break;
                    case FXR_FMT_XRGB8888:
                        ((uint32_t *)(void *)crow)[k] = ((uint32_t)v[0] & 0xFF0000u) | (((uint32_t)v[1] >> 8) & 0xFF00u) |
                                                        ((uint32_t)v[2] >> 16);
                        break;
                    default: /* L8: luma in channel 0 */
                        crow[k] = (uint8_t)(v[0] >> 16);
                        break;
                    }
                    drawn++;
                }
                z += gz;
                v[0] += g[0]; v[1] += g[1]; v[2] += g[2];
            }
        }
        cz += R->gy[PZ];
        for (int q = 0; q < 3; q++)
            pc[q] += G->pgy[q];
        crow += R->stride;
        if (drow)
            drow += R->width;
    }
    return drawn;
}

/* ---- the Gouraud / flat fast path ---- */

#if FXR_FAST_565_64
/* the packed RGB565 word of three signed plane values (red, green, blue) */
static inline uint64_t pack64(uint32_t r, uint32_t g, uint32_t b)
{
    return ((uint64_t)(int64_t)(int32_t)r << 33) + ((uint64_t)(int64_t)(int32_t)g << 17) + (uint64_t)(int64_t)(int32_t)b;
}
#endif

int32_t fxr_fast_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_fast_state *st,
                          const fxr_vrec *a, const fxr_vrec *b, const fxr_vrec *c)
{
    FXR_CONFIG_REF();
    fxr_fast_tri T;
    int go = fast_begin(&T, fb, frame_h, a, b, c);
    if (go <= 0)
        return go < 0 ? -2 : 0;
    if (fxr_fast_beside(T.xl, T.xh, fb, frame_w))
        return 0;
    /* a triangle narrower than two pixels often covers no pixel centre:
       its spans first (they need no plane), and no set-up when all are
       empty (44% of the bunny's small triangles, few of the spheres') */
    int walked = T.xh - T.xl < 2 * FXR_SUBPIXEL_ONE;
    if (walked) {
        fast_spans(&T, fb, frame_w);
        int32_t n = 0;
        while (n < T.nrows && T.span[n] >= T.span[FXR_FAST_MAX_ROWS + n])
            n++;
        if (n == T.nrows)
            return 0;
    }
    const fxr_vrec *v0 = T.v[0], *v1 = T.v[1], *v2 = T.v[2];

    int gouraud = st->colour == FXR_FAST_GOURAUD;
    int fmt = fb->format, persp = 0;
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
            /* the largest channel range in the Q.16 scale (fxr_span_shift:
               5, 6, 5 for RGB565, else 8) */
            int32_t sh0 = fxr_span_shift(fmt, 0), sh1 = fxr_span_shift(fmt, 1);
            int32_t rg[3];
            for (int k = 0; k < 3; k++) {
                int32_t lo = v0->c[k], hi = v0->c[k];
                if (v1->c[k] < lo) lo = v1->c[k];
                if (v1->c[k] > hi) hi = v1->c[k];
                if (v2->c[k] < lo) lo = v2->c[k];
                if (v2->c[k] > hi) hi = v2->c[k];
                rg[k] = hi - lo;
            }
            int32_t rb = rg[0] > rg[2] ? rg[0] : rg[2];
            int32_t range = (rb << sh0) > (rg[1] << sh1) ? rb << sh0 : rg[1] << sh1;
            persp = fxr_persp_colour(wlo, whi, whi, range);
        }
    }
#endif
    if (FXR_ENABLE_OFFSET && st->zoff) {
        /* the offset moves the whole plane: stay here only when every
           vertex stays inside the depth range with margin */
        int32_t z0 = fxr_vrec_z14(v0), z1 = fxr_vrec_z14(v1), z2 = fxr_vrec_z14(v2);
        int32_t zl = z0 < z1 ? z0 : z1, zh = z0 < z1 ? z1 : z0;
        if (z2 < zl) zl = z2;
        if (z2 > zh) zh = z2;
        if ((int64_t)zl + st->zoff < (1 << 13) || (int64_t)zh + st->zoff > FXR_Z14_FAR - (1 << 13))
            return -1;
    }
    fast_bary(&T);

    fast_rows R;
    uint32_t *pc = R.c, *pgx = R.gx, *pgy = R.gy;
    int leq = FXR_DEPTH_FUNC_LEQ(st->depth_func);
    if (!fast_plane(&T, 30, fxr_vrec_z14(v0), fxr_vrec_z14(v1), fxr_vrec_z14(v2), &pc[PZ], &pgx[PZ], &pgy[PZ]))
        return -1;
    /* depth: the offset and the rounding half folded in */
    pc[PZ] += (FXR_ENABLE_OFFSET ? (uint32_t)st->zoff : 0u) + (1u << 13);
    int is565 = fxr_fmt_565(fmt);
    pc[P3] = pgx[P3] = pgy[P3] = 0;
#if FXR_FAST_565_64
    R.c64 = R.gx64 = R.gy64 = 0;
#endif
    persp_gouraud G;
    if (persp) {
        if (!persp_planes(&T, v0->w, v1->w, v2->w, G.pc, G.pgx, G.pgy))
            return -1;
        int sh = is565 ? 0 : 8;                /* RGB888 / L8: Q8.8 -> Q8.16 */
        for (int k = 0; k < 3; k++) {
            G.a0[k] = (int32_t)v0->c[k] << sh;
            G.d1[k] = ((int32_t)v1->c[k] << sh) - G.a0[k];
            G.d2[k] = ((int32_t)v2->c[k] << sh) - G.a0[k];
        }
    } else if (gouraud && is565) {
        /* red and blue packed in one word (their fields never carry) */
        uint32_t cr, gxr, gyr, cb, gxb, gyb;
        if (!fast_bary16(&T) || !fast_plane16(&T, v0->c[0], v1->c[0], v2->c[0], &cr, &gxr, &gyr) ||
            !fast_plane16(&T, v0->c[1], v1->c[1], v2->c[1], &pc[P2], &pgx[P2], &pgy[P2]) ||
            !fast_plane16(&T, v0->c[2], v1->c[2], v2->c[2], &cb, &gxb, &gyb))
            return -1;
#if FXR_FAST_565_64
        if (fmt == FXR_FMT_RGB565) {
            /* rows_565 reads only the 64-bit word */
            R.c64 = pack64(cr, pc[P2], cb);
            R.gx64 = pack64(gxr, pgx[P2], gxb);
            R.gy64 = pack64(gyr, pgy[P2], gyb);
        } else
#endif
        {
            pc[P1] = (cr << 16) + cb; pgx[P1] = (gxr << 16) + gxb; pgy[P1] = (gyr << 16) + gyb;
        }
    } else if (gouraud) {
        /* Q8.8 vertex colours, Q8.16 planes */
        if (!fast_plane(&T, 28, (int32_t)v0->c[0] << 8, (int32_t)v1->c[0] << 8, (int32_t)v2->c[0] << 8, &pc[P1],
                            &pgx[P1], &pgy[P1]))
            return -1;
        if (fxr_fmt_l8(fmt)) {
            pc[P2] = pgx[P2] = pgy[P2] = 0;
        } else if (!fast_plane(&T, 28, (int32_t)v0->c[1] << 8, (int32_t)v1->c[1] << 8, (int32_t)v2->c[1] << 8,
                                   &pc[P2], &pgx[P2], &pgy[P2]) ||
                   !fast_plane(&T, 28, (int32_t)v0->c[2] << 8, (int32_t)v1->c[2] << 8, (int32_t)v2->c[2] << 8,
                                   &pc[P3], &pgx[P3], &pgy[P3])) {
            return -1;
        }
    } else {
        /* flat: the same planes with zero gradients (the span packs the
           constant colour as it would a Gouraud one) */
        if (is565) {
            pc[P1] = ((uint32_t)st->flat[0] << 16) + st->flat[2];
            pc[P2] = st->flat[1];
#if FXR_FAST_565_64
            R.c64 = pack64(st->flat[0], st->flat[1], st->flat[2]);
#endif
        } else {
            pc[P1] = (uint32_t)st->flat[0] << 8;
            pc[P2] = (uint32_t)st->flat[1] << 8;
            pc[P3] = (uint32_t)st->flat[2] << 8;
        }
        pgx[P1] = pgy[P1] = pgx[P2] = pgy[P2] = 0;
    }

    if (!walked)
        fast_spans(&T, fb, frame_w);
    R.l = T.span;
    R.nrows = T.nrows;
    R.stride = fb->stride;
    R.width = fb->width;
    R.leq = leq;
    R.crow = (uint8_t *)fb->color + (size_t)(T.j0 - fb->y0) * (size_t)fb->stride;
    R.drow = FXR_ENABLE_DEPTH && st->depth_test && fb->depth ? fb->depth + (size_t)(T.j0 - fb->y0) * (size_t)fb->width : NULL;
    if (persp)
        return (int32_t)rows_persp(&R, &G, fmt);
    return (int32_t)rows(&R, fmt);
}

/* ---- per-pixel lighting (fxr_fast_phong) ---- */

#if FXR_ENABLE_PERPIXEL
/* varyings: normal x, y, z (Q1.14 << 8), eye position x, y, z (shifted so
   |p| < 2^15, << 7), vertex colour r, g, b (Q1.14 << 8) */
enum { QN = 0, QP = 3, QC = 6, NQ = 9 };


typedef struct {
    uint32_t cz, gz, gzy;                       /* depth plane */
    uint32_t c[NQ], gx[NQ], gy[NQ];             /* affine varyings (w constant enough) */
    /* perspective: U = b1 q1, V = b2 q2, Q = sum b_i q_i (q_i = w_min / w_i,
       Q0.30) as planes; a varying is a0 + (b1 d1 + b2 d2) with b = U / Q */
    int persp;
    uint32_t pc[3], pgx[3], pgy[3];
    int32_t a0[NQ], d1[NQ], d2[NQ];
} phong_planes;

/* the varyings at pixel (i, row n) exactly (perspective) */
static void phong_eval(const phong_planes *Q, const uint32_t *rowc, int32_t i, int32_t *out)
{
    int32_t b1, b2;
    persp_b(rowc, Q->pgx, i, &b1, &b2);
    for (int q = 0; q < NQ; q++)
        out[q] = Q->a0[q] + (int32_t)((fxr_smul64(b1, Q->d1[q]) + fxr_smul64(b2, Q->d2[q])) >> 30);
}

static uint32_t phong_rows(const fxr_fast_tri *T, const phong_planes *Q, const fxr_framebuffer *fb,
                           const fxr_phong_state *st)
{
    uint32_t cz = Q->cz, c[NQ], pc[3];
    for (int q = 0; q < NQ; q++)
        c[q] = Q->c[q];
    for (int q = 0; q < 3; q++)
        pc[q] = Q->pc[q];
    uint8_t *crow = (uint8_t *)fb->color + (size_t)(T->j0 - fb->y0) * (size_t)fb->stride;
    uint16_t *drow = FXR_ENABLE_DEPTH && st->depth_test && fb->depth
                   ? fb->depth + (size_t)(T->j0 - fb->y0) * (size_t)fb->width : NULL;
    int leq = FXR_DEPTH_FUNC_LEQ(st->depth_func), fmt = fb->format;
    const int spec = st->sp->shin != NULL, vcol = st->vcol;
    uint32_t drawn = 0;
    for (int32_t n = 0; n < T->nrows; n++) {
        int32_t cl = T->span[n], cr = T->span[FXR_FAST_MAX_ROWS + n];
        if (cl < cr) {
            int32_t v[NQ], g[NQ];
            if (Q->persp) {
                /* exact at the span's two ends, linear between */
                int32_t ve[NQ];
                phong_eval(Q, pc, cl, v);
                int32_t steps = cr - 1 - cl;
                if (steps > 0) {
                    phong_eval(Q, pc, cr - 1, ve);
                    for (int q = 0; q < NQ; q++)
                        g[q] = (int32_t)((fxr_smul64(ve[q] - v[q], fast_rstep[steps]) + 32768) >> 16);
                } else {
                    for (int q = 0; q < NQ; q++)
                        g[q] = 0;
                }
            } else {
                for (int q = 0; q < NQ; q++) {
                    v[q] = (int32_t)(c[q] + Q->gx[q] * (uint32_t)cl);
                    g[q] = (int32_t)Q->gx[q];
                }
            }
            uint32_t z = cz + Q->gz * (uint32_t)cl;
            for (int32_t k = cl; k < cr; k++) {
                int32_t dd = (int32_t)z >> 14;
                if (!drow || (leq ? dd <= (int32_t)drow[k] : dd < (int32_t)drow[k])) {
                    fxr_vec3q14 nu, vu;
                    fxr_rgb14 col, kad;
                    fxr_unit14_fast(v[QN] >> 8, v[QN + 1] >> 8, v[QN + 2] >> 8, &nu);
                    if (spec)
                        fxr_unit14_fast(-(v[QP] >> 7), -(v[QP + 1] >> 7), -(v[QP + 2] >> 7), &vu);
                    else
                        vu.x = vu.y = vu.z = 0;
                    kad.r = v[QC] >> 8; kad.g = v[QC + 1] >> 8; kad.b = v[QC + 2] >> 8;
                    fxr_shade_eval_dir(st->sp, &nu, &vu, vcol ? &kad : NULL, &col);
                    if (drow)
                        drow[k] = (uint16_t)dd;
                    int32_t r8 = (col.r * 255 + 8192) >> 14, g8 = (col.g * 255 + 8192) >> 14, b8 = (col.b * 255 + 8192) >> 14;
                    fxr_pack_px(fmt, crow, k, 0, r8, g8, b8);
                    drawn++;
                }
                z += Q->gz;
                for (int q = 0; q < NQ; q++)
                    v[q] += g[q];
            }
        }
        cz += Q->gzy;
        for (int q = 0; q < NQ; q++)
            c[q] += Q->gy[q];
        for (int q = 0; q < 3; q++)
            pc[q] += Q->pgy[q];
        crow += fb->stride;
        if (drow)
            drow += fb->width;
    }
    return drawn;
}

int32_t fxr_fast_phong(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_phong_state *st,
                       const fxr_vrec_pp *a, const fxr_vrec_pp *b, const fxr_vrec_pp *c)
{
    if (!st->sp->alldir || FXR_DITHER)
        return -1;
    fxr_fast_tri T;
    int go = fast_begin(&T, fb, frame_h, &a->v, &b->v, &c->v);
    if (go <= 0)
        return go < 0 ? -2 : 0;
    /* the records behind the sorted vertices */
    const fxr_vrec_pp *p[3];
    for (int k = 0; k < 3; k++)
        p[k] = T.v[k] == &a->v ? a : T.v[k] == &b->v ? b : c;
    /* the eye position at a common scale with |p| < 2^15 (the normalisation
       of the view vector needs only its direction) */
    uint32_t pm = 0;
    for (int k = 0; k < 3; k++)
        for (int q = 0; q < 3; q++)
            pm |= uabs32(p[k]->p[q]);
    int32_t ps = bitlen32(pm) - 15;
    if (ps < 0) ps = 0;
    int32_t a3[3][NQ];
    for (int k = 0; k < 3; k++)
        for (int q = 0; q < 3; q++) {
            a3[k][QN + q] = p[k]->n[q] * 256;
            a3[k][QP + q] = (p[k]->p[q] >> ps) * 128;
            a3[k][QC + q] = st->vcol ? p[k]->v.c[q] * 256 : 0;
        }
    fast_bary(&T);
    phong_planes Q;
    uint32_t zy;
    if (!fast_plane(&T, 30, fxr_vrec_z14(&p[0]->v), fxr_vrec_z14(&p[1]->v), fxr_vrec_z14(&p[2]->v), &Q.cz, &Q.gz, &zy))
        return -1;
    Q.cz += 1u << 13;
    Q.gzy = zy;
    int32_t wlo = p[0]->v.w, whi = wlo;
    for (int k = 1; k < 3; k++) {
        if (p[k]->v.w < wlo) wlo = p[k]->v.w;
        if (p[k]->v.w > whi) whi = p[k]->v.w;
    }
    /* window-linear where w is (nearly) constant: error below 2^-8 of a
       varying's change; else perspective-correct at every span's ends */
    Q.persp = FXR_PERSPECTIVE && ((int64_t)whi - wlo) * 1024 >= (int64_t)wlo;
    if (Q.persp) {
        if (!persp_planes(&T, p[0]->v.w, p[1]->v.w, p[2]->v.w, Q.pc, Q.pgx, Q.pgy))
            return -1;
        for (int q = 0; q < NQ; q++) {
            Q.a0[q] = a3[0][q];
            Q.d1[q] = a3[1][q] - a3[0][q];
            Q.d2[q] = a3[2][q] - a3[0][q];
            Q.c[q] = Q.gx[q] = Q.gy[q] = 0;
        }
    } else {
        for (int q = 0; q < NQ; q++)
            if (!fast_plane(&T, 28, a3[0][q], a3[1][q], a3[2][q], &Q.c[q], &Q.gx[q], &Q.gy[q]))
                return -1;
        for (int q = 0; q < 3; q++)
            Q.pc[q] = Q.pgx[q] = Q.pgy[q] = 0;
    }
    fast_spans(&T, fb, frame_w);
    return (int32_t)phong_rows(&T, &Q, fb, st);
}
#endif
