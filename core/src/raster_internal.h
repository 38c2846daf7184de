/* Shared by the triangle rasterizers (internal to the core): the exact
 * edge walk, the colour channel scale, and the fast path's entry point.
 *
 * Both paths (raster_fast.c for well-conditioned triangles, raster_tri.c
 * for slivers, perspective-corrected varyings and per-pixel callbacks)
 * decide coverage with the same exact edge walk, so a triangle covers the
 * same pixels whichever path draws it and neighbours never crack.
 */
#ifndef FXR_RASTER_INTERNAL_H
#define FXR_RASTER_INTERNAL_H
#include "fxr/raster.h"
#include "fxr/render.h"  /* fxr_index, the FXR_ENABLE_* options */
#include "shade_internal.h"
#include "xmath.h"

/* Format classes with the formats compiled out folded away (fxr_render
   refuses a band in a format that is not compiled in). */
#define FXR_HAS_565_ANY (FXR_HAS_RGB565 || FXR_HAS_RGB565_BE)
#define FXR_HAS_8BIT_ANY (FXR_HAS_RGB888 || FXR_HAS_XRGB8888 || FXR_HAS_L8)
static inline int fxr_fmt_565(int fmt)
{
    return FXR_HAS_565_ANY && (!FXR_HAS_8BIT_ANY || fmt == FXR_FMT_RGB565 || fmt == FXR_FMT_RGB565_BE);
}
static inline int fxr_fmt_l8(int fmt)
{
    return FXR_HAS_L8 && ((FXR_FORMATS) == (1 << 4) || fmt == FXR_FMT_L8);
}

#define FXR_S FXR_SUBPIXEL_BITS
#define FXR_HALF (1 << (FXR_S - 1))

/* A window vertex the 64-bit general paths can take. */
static inline int fxr_rvert_in_range(const fxr_rvert *v)
{
    return v->x >= -FXR_RASTER_COORD_MAX && v->x <= FXR_RASTER_COORD_MAX &&
           v->y >= -FXR_RASTER_COORD_MAX && v->y <= FXR_RASTER_COORD_MAX;
}

/* The frame of a triangle for the general rasterizers (raster_tri.c,
   raster_tex.c): vertices sorted by y, top first (ties keep input order,
   which does not matter: coverage depends only on the edges); twice the
   signed area in y-down coordinates (> 0: the long edge v0-v2 is on the
   left); the rows with centres in [y0, y2), j in [ceil((y0 - HALF)/2^S),
   ceil((y2 - HALF)/2^S)), cut to the band and the frame: [j0, j1), jmid the
   first row below v1; xmax the columns both hold.  Returns 0 when there is
   nothing to draw (a vertex out of range, zero area, no row in the band). */
typedef struct {
    const fxr_rvert *v0, *v1, *v2;
    int64_t area;
    int32_t jmid, j0, j1, xmax;
} fxr_tri_frame;

static inline int32_t fxr_row_ceil(int32_t y)
{
    return (int32_t)fxr_floordiv64((int64_t)y - FXR_HALF + (1 << FXR_S) - 1, 1 << FXR_S);
}

/* Rows [jtop, jbot) cut to the band and the frame: [*j0, *j1), 0 when empty.
   Give it locals: a store through a plain int32_t pointer may alias fb's
   fields, and the compiler then reloads them after it. */
static inline int fxr_band_rows(const fxr_framebuffer *fb, int32_t frame_h, int32_t jtop, int32_t jbot, int32_t *j0,
                                int32_t *j1)
{
    int32_t band_lo = fb->y0, band_hi = fb->y0 + fb->height;
    if (band_hi > frame_h) band_hi = frame_h;
    if (band_lo < 0) band_lo = 0;
    *j0 = jtop > band_lo ? jtop : band_lo;
    *j1 = jbot < band_hi ? jbot : band_hi;
    return *j0 < *j1;
}

static inline int fxr_tri_frame_set(fxr_tri_frame *f, const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                                    const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    const fxr_rvert *v0 = a, *v1 = b, *v2 = c, *t;
    if (!fxr_rvert_in_range(a) || !fxr_rvert_in_range(b) || !fxr_rvert_in_range(c))
        return 0;
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    if (v2->y < v1->y) { t = v1; v1 = v2; v2 = t; }
    if (v1->y < v0->y) { t = v0; v0 = v1; v1 = t; }
    f->area = ((int64_t)v1->x - v0->x) * ((int64_t)v2->y - v0->y) - ((int64_t)v2->x - v0->x) * ((int64_t)v1->y - v0->y);
    if (f->area == 0)
        return 0;
    int32_t j0, j1;
    if (!fxr_band_rows(fb, frame_h, fxr_row_ceil(v0->y), fxr_row_ceil(v2->y), &j0, &j1))
        return 0;
    f->j0 = j0; f->j1 = j1;
    f->jmid = fxr_row_ceil(v1->y);
    f->xmax = frame_w < fb->width ? frame_w : fb->width;
    f->v0 = v0; f->v1 = v1; f->v2 = v2;
    return 1;
}

/* Span ends of one edge, row by row: i = ceil((x_edge(yc) - HALF) / 2^S)
   exactly, as quotient + remainder (Bresenham). */
typedef struct {
    int32_t i;      /* ceil((x_edge - HALF) / 2^S) on the current row */
    int32_t e;      /* remainder, in (0, D] */
    int32_t D;      /* dy * 2^S */
    int32_t sq, sr; /* per-row step: quotient and remainder */
} fxr_edge;

/* Edge from (xt, yt) to (xb, yb), yb > yt, positioned on row j.  64-bit:
   any coordinates within FXR_RASTER_COORD_MAX. */
static inline void fxr_edge_init64(fxr_edge *w, int32_t xt, int32_t yt, int32_t xb, int32_t yb, int32_t j)
{
    int64_t dy = (int64_t)yb - yt, dx = (int64_t)xb - xt;
    int64_t D = dy * (1 << FXR_S);
    int64_t yc = (int64_t)j * (1 << FXR_S) + FXR_HALF;
    int64_t N = ((int64_t)xt - FXR_HALF) * dy + (yc - yt) * dx;
    int64_t i = fxr_floordiv64(N + D - 1, D);          /* ceil(N / D) */
    int64_t sq = fxr_floordiv64(dx, dy);                /* floor(dx 2^S / (dy 2^S)) */
    w->i = (int32_t)i;
    w->e = (int32_t)(N - (i - 1) * D);
    w->D = (int32_t)D;
    w->sq = (int32_t)sq;
    w->sr = (int32_t)((dx - sq * dy) * (1 << FXR_S));
}

/* The same in 32 bits, for coordinates relative to a pixel corner with
   every |coordinate| and extent below 2^14 (so |N| < 2^30). */
static inline void fxr_edge_init32(fxr_edge *w, int32_t xt, int32_t yt, int32_t xb, int32_t yb, int32_t j)
{
    int32_t dy = yb - yt, dx = xb - xt;
    int32_t D = dy * (1 << FXR_S);
    int32_t yc = j * (1 << FXR_S) + FXR_HALF;
    int32_t N = (xt - FXR_HALF) * dy + (yc - yt) * dx;
    int32_t sq = fxr_floordiv32(dx, dy);
    int32_t sr = dx - sq * dy;                         /* [0, dy) */
    int32_t i;
    if (FXR_NO_DIV32 && (uint32_t)(yc - yt) < (1u << FXR_S)) {
        /* no divide instruction, and the edge's first row (every first row
           outside bands): with A = xt - HALF + (yc - yt) sq = a 2^S + b,
           N = D a + rem, rem = b dy + (yc - yt) sr in [0, 2D), so
           ceil(N / D) is a plus 0, 1 or 2: no second divide (a libgcc call
           there; host_tests/test_edge.c checks it against the divide) */
        int32_t A = xt - FXR_HALF + (yc - yt) * sq;
        int32_t rem = (A & ((1 << FXR_S) - 1)) * dy + (yc - yt) * sr;
        i = (A >> FXR_S) + (rem > 0) + (rem > D);
    } else {
        i = fxr_floordiv32(N + D - 1, D);
    }
    w->i = i;
    w->e = N - (i - 1) * D;
    w->D = D;
    w->sq = sq;
    w->sr = sr * (1 << FXR_S);
}

/* One row down; returns 1 when the remainder carried (i moved sq + 1). */
static inline int fxr_edge_step(fxr_edge *w)
{
    w->e += w->sr;
    w->i += w->sq;
    if (w->e > w->D) {
        w->e -= w->D;
        w->i++;
        return 1;
    }
    return 0;
}

/* Gouraud colours travel in the framebuffer's own channel scale, Q.16 with
   the rounding half pre-added, so spans store pixels with shifts and masks:
     RGB565(_BE)  r, b in 0..31, g in 0..63  (one rounding: round(c 31/255))
     L8           luma (Rec. 601 weights 77/150/29 of 256) in channel 0
     RGB888/XRGB  8-bit channels
   v / 255 truncated: for 0 <= v < 2^32 by the exact multiply-shift
   (v * 0x80808081) >> 39 (checked for every uint32); out-of-range varyings
   take the plain division. */
static inline int64_t fxr_div255(int64_t v)
{
    if (v >= 0 && v <= (int64_t)UINT32_MAX)
        return (int64_t)(((uint64_t)v * 0x80808081u) >> 39);
    return v / 255;
}

/* Q8.16 colour (0..255 << 16) -> channel scale (without the half). */
static inline void fxr_to_channels(int fmt, const int32_t *v, int64_t *c)
{
    int64_t r = v[0], g = v[1], b = v[2];
    if (fxr_fmt_565(fmt)) {
        c[0] = fxr_div255(r * 31); c[1] = fxr_div255(g * 63); c[2] = fxr_div255(b * 31);
    } else if (fxr_fmt_l8(fmt)) {
        c[0] = (r * 77 + g * 150 + b * 29) / 256; c[1] = c[2] = 0;
    } else {
        c[0] = r; c[1] = g; c[2] = b;
    }
}

/* Perspective policy (FXR_PERSPECTIVE_MAX_ERROR, raster.h).  Window-linear
   interpolation differs from perspective-correct interpolation by
   Cov_b(a, q / q_min - 1) / (1 + ...) <= range(a) (w_max / w_min - 1) / 4
   (q = 1 / w).  Colours (Q.16 channel scale, a step = 2^16): correct when
   that bound exceeds MAX_ERROR / 64 steps. */
static inline int fxr_persp_colour(int32_t w0, int32_t w1, int32_t w2, int64_t range)
{
#if FXR_PERSPECTIVE
    int32_t wlo = w0, whi = w0;
    if (w1 < wlo) wlo = w1;
    if (w1 > whi) whi = w1;
    if (w2 < wlo) wlo = w2;
    if (w2 > whi) whi = w2;
    if (wlo < 1) wlo = 1;
    if (range <= 0 || whi == wlo)
        return 0;
    /* (whi - wlo) range / 4 > MAX_ERROR 2^10 wlo, as 32x32->64 products
       (range < 2^31, whi - wlo < 2^32; no 64-bit multiply on the M0) */
    uint64_t lhs = fxr_umul64((uint32_t)whi - (uint32_t)wlo, (uint32_t)(range > INT32_MAX ? INT32_MAX : range));
    return lhs > fxr_umul64((uint32_t)FXR_PERSPECTIVE_MAX_ERROR << 12, (uint32_t)wlo);
#else
    (void)w0; (void)w1; (void)w2; (void)range;
    return 0;
#endif
}
/* Other varyings: correct when w varies by w_min / 64 or more. */
static inline int fxr_persp_vary(int32_t w0, int32_t w1, int32_t w2)
{
    int32_t wlo = w0, whi = w0;
    if (w1 < wlo) wlo = w1;
    if (w1 > whi) whi = w1;
    if (w2 < wlo) wlo = w2;
    if (w2 > whi) whi = w2;
    return FXR_PERSPECTIVE && ((int64_t)whi - wlo) * 64 >= (int64_t)wlo;
}
static inline int64_t fxr_range3(int64_t a, int64_t b, int64_t c)
{
    int64_t lo = a, hi = a;
    if (b < lo) lo = b;
    if (b > hi) hi = b;
    if (c < lo) lo = c;
    if (c > hi) hi = c;
    return hi - lo;
}

/* ---- the fast path ---------------------------------------------------- */

/* Colours in the span format: the precision the fast span steps and stores,
   16 bits per channel, rounding half included:
     RGB565(_BE)   red, blue Q5.11; green Q6.10
     RGB888/XRGB   Q8.8 each
     L8            luma Q8.8 in channel 0
   fxr_span_shift: the shift from the Q.16 channel scale to the span format. */
static inline int fxr_span_shift(int fmt, int ch)
{
    if (fxr_fmt_565(fmt))
        return ch == 1 ? 6 : 5;
    return 8;
}

/* Q1.14 colour (0..16384) -> span format (exactly fxr_to_channels of the
   Q8.16 colour c * 1020, plus the half, shifted). */
static inline void fxr_span_from_c14(int fmt, int32_t r, int32_t g, int32_t b, uint16_t *o)
{
    if (fxr_fmt_565(fmt)) {
        o[0] = (uint16_t)(((uint32_t)r * 124u + 32768u) >> 5);
        o[1] = (uint16_t)(((uint32_t)g * 252u + 32768u) >> 6);
        o[2] = (uint16_t)(((uint32_t)b * 124u + 32768u) >> 5);
    } else if (fxr_fmt_l8(fmt)) {
        /* (1020 (77 r + 150 g + 29 b)) / 256 = (255 (...)) / 64 */
        o[0] = (uint16_t)((((255u * (77u * (uint32_t)r + 150u * (uint32_t)g + 29u * (uint32_t)b)) >> 6) + 32768u) >> 8);
        o[1] = o[2] = 128;
    } else {
        o[0] = (uint16_t)(((uint32_t)r * 1020u + 32768u) >> 8);
        o[1] = (uint16_t)(((uint32_t)g * 1020u + 32768u) >> 8);
        o[2] = (uint16_t)(((uint32_t)b * 1020u + 32768u) >> 8);
    }
}

/* A vertex as the fast path takes it (and as fxr_render caches it: 24
   bytes with 16-bit indices). */
typedef struct {
    int32_t x, y;           /* window, subpixels */
    uint32_t zf;            /* bits 29..0: z14 (depth, 14 fraction bits); bits 31, 30: fxr_render's flags */
    int32_t w;              /* clip w, Q16.16, > 0 */
    uint16_t c[3];          /* colour in the span format (Gouraud) */
    fxr_index tag;          /* fxr_render's direct-mapped cache: the vertex index held */
} fxr_vrec;

static inline int32_t fxr_vrec_z14(const fxr_vrec *r) { return (int32_t)(r->zf & 0x3FFFFFFFu); }

/* Per-pixel lighting adds the eye-space normal and position (c holds the
   vertex colour, Q1.14, when the object has vertex colours). */
typedef struct {
    fxr_vrec v;
    int16_t n[3];           /* unit eye normal, Q1.14 */
    int16_t pad;
    int32_t p[3];           /* eye position, Q16.16 */
} fxr_vrec_pp;

enum { FXR_FAST_GOURAUD = 0, FXR_FAST_FLAT = 1 };

typedef struct {
    uint8_t depth_test;     /* with depth write (other combinations: general path) */
    uint8_t depth_func;
    uint8_t colour;         /* FXR_FAST_* */
    uint16_t flat[3];       /* FXR_FAST_FLAT: the colour in the span format */
    int32_t zoff;           /* polygon offset, z14 (0: none) */
} fxr_fast_state;

/* Largest bounding box (pixels, both ways) the fast path takes. */
#define FXR_FAST_MAX_EXTENT 32
/* The fast path's size test (fxr_fast_begin): true when the bounding box of
   the three window positions (subpixels) is within FXR_FAST_MAX_EXTENT. */
static inline int fxr_fast_small(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t x2, int32_t y2)
{
    const int32_t ext = FXR_FAST_MAX_EXTENT * FXR_SUBPIXEL_ONE;
    int32_t xl = x0 < x1 ? x0 : x1, xh = x0 < x1 ? x1 : x0, yl = y0 < y1 ? y0 : y1, yh = y0 < y1 ? y1 : y0;
    if (x2 < xl) xl = x2;
    if (x2 > xh) xh = x2;
    if (y2 < yl) yl = y2;
    if (y2 > yh) yh = y2;
    return (int64_t)yh - yl < ext && (int64_t)xh - xl < ext;
}
#define FXR_FAST_MAX_ROWS (FXR_FAST_MAX_EXTENT + 1)
/* a pixel index inside the framebuffer (16 bits unless a frame can be wider) */
#if (1L << (29 - 2 * FXR_SUBPIXEL_BITS)) < 32768L * (FXR_GUARD_BAND + 1)   /* FXR_MAX_FB_DIM < 2^15 */
typedef int16_t fxr_fast_px;
#else
typedef int32_t fxr_fast_px;
#endif

/* A small triangle being set up (raster_fast.c), shared by the fast spans
   (Gouraud/flat here, per-pixel lighting in raster_phong.c):
   fxr_fast_begin sorts, rejects and finds the rows; fxr_fast_bary forms the
   barycentric gradients from one reciprocal of the area; fxr_fast_plane
   makes the plane of one attribute (its value at pixel 0 of row j0, exact
   mod 2^32, and its gradients); fxr_fast_spans walks the edges into the
   span list [l, r) of each row j0 .. j1 - 1 (span). */
typedef struct {
    const fxr_vrec *v[3];               /* the vertices sorted top to bottom */
    int32_t X[3], Y[3];                 /* relative to the reference pixel's corner, < 2^14 */
    int32_t io, jo, j0, j1, jmid;       /* reference pixel; rows [j0, j1) in the band; middle row */
    int32_t xl, xh;                     /* the vertices' x range, subpixels */
    int32_t area;                       /* y-down, > 0: the long edge v0-v2 is on the left */
    int32_t b1x, b2x, b1y, b2y, T, ox, oy;
    int32_t B1x, B2x, B1y, B2y, Tb;     /* the same to 14 bits (RGB565 colour planes) */
    int64_t half;
    int32_t nrows;
    /* the span [l, r) of row j0 + n: l = span[n], r = span[FXR_FAST_MAX_ROWS + n]
       (one array, so a loop reaches both ends from one pointer) */
    fxr_fast_px span[2 * FXR_FAST_MAX_ROWS];
} fxr_fast_tri;

/* 1: go on; 0: nothing to draw (outside the band, zero area, beyond
   FXR_RASTER_COORD_MAX); -1: too large for the fast path */
int fxr_fast_begin(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_h, const fxr_vrec *a,
                   const fxr_vrec *b, const fxr_vrec *c);
void fxr_fast_bary(fxr_fast_tri *t);
/* false when a gradient reaches 2^lg per pixel (a sliver: general path) */
int fxr_fast_plane(const fxr_fast_tri *t, int lg, int32_t a0, int32_t a1, int32_t a2, uint32_t *c, uint32_t *gx,
                   uint32_t *gy);
void fxr_fast_spans(fxr_fast_tri *t, const fxr_framebuffer *fb, int32_t frame_w);
/* after fxr_fast_begin: the vertices' x range (its xl .. xh) lies entirely
   beside the framebuffer's columns, so there is nothing to draw */
static inline int fxr_fast_beside(int32_t xl, int32_t xh, const fxr_framebuffer *fb, int32_t frame_w)
{
    return xh < 0 || xl >= (frame_w < fb->width ? frame_w : fb->width) * FXR_SUBPIXEL_ONE;
}

/* Draws the triangle and returns the pixels written, or -2 when it is
   larger than FXR_FAST_MAX_EXTENT pixels, -1 when it is not for the fast
   path for another reason (a sliver whose planes would need more than 32
   bits, colours that need perspective correction, an offset that can leave
   the depth range): the caller then uses the general path. */
int32_t fxr_fast_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_fast_state *st,
                          const fxr_vrec *a, const fxr_vrec *b, const fxr_vrec *c);

/* Per-pixel lighting in the fast path: directional lights only (the prep's
   alldir), the normal and the eye position interpolated and normalised at
   every pixel (fxr_unit14_fast), the light equation of
   fxr_shade_eval_dir.  Returns -1 where the general path is needed (as
   fxr_fast_triangle: -2 too large, -1 other reasons, among them lights
   that are not all directional and varyings that need perspective
   correction). */
typedef struct {
    uint8_t depth_test, depth_func;
    uint8_t vcol;                  /* vertex colours: c is the ambient = diffuse colour */
    const fxr_shade_prep *sp;
} fxr_phong_state;
int32_t fxr_fast_phong(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_phong_state *st,
                       const fxr_vrec_pp *a, const fxr_vrec_pp *b, const fxr_vrec_pp *c);

/* The general path: the callback's varyings, or Gouraud colours already
   in the channel scale with the half (the span format shifted back;
   fxr_raster_triangle converts its Q8.16 colours first).  channels: 1
   (kept for the callers; raster_tri.c no longer converts). */
uint32_t fxr_general_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h,
                              const fxr_raster_state *st, const fxr_rvert *a, const fxr_rvert *b,
                              const fxr_rvert *c, int channels);
/* fxr_raster_triangle with the same choice of varyings: the fast path
   where it can, else the general one.  *paths gets FXR_PATH_SMALL when the
   fast path was tried on a triangle within its size limit, FXR_PATH_GENERAL
   when the general path was needed (with FXR_ENABLE_GENERAL_PATH 0 the
   triangle is then not drawn; with FXR_ENABLE_FAST_PATH 0 a small one is
   drawn by the general path: the caller decides what that means). */
uint32_t fxr_tri_draw(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_raster_state *st,
                      const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, int channels, unsigned *paths);

#endif
