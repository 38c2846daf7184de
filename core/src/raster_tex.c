/* Textured triangles: a small-triangle path, a general path and the
 * textured span loops (docs/textures.md; tex_internal.h says what arrives).
 *
 * Coverage is the shared exact edge walk (raster_internal.h), so a textured
 * triangle covers exactly the pixels an untextured one would.
 *
 * Small triangles (bounding box below TEX_FAST_EXTENT pixels, affine
 * texture coordinates within the bound): the 32-bit plane design of
 * raster_fast.c (one normalised reciprocal of the area, planes V(i, j) =
 * C + gx i + gy j exact mod 2^32, a span list, then the row loops).
 * Everything else (large triangles, perspective, per-pixel shading,
 * clipped polygons): 64-bit planes, each span cut into segments; a segment
 * starts from values evaluated exactly at its first pixel (affine: the
 * planes; perspective: perspective-correct barycentrics), steps linearly
 * to its end, and is drawn by the same row loops as one row.  Affine
 * segments are whole spans at level 0 (the 32-bit steps are the exact plane
 * values there), else at most TEX_AFFINE_SEG pixels (the steps of a level
 * > 0 then drift by at most 32 units of 2^-16 texel); perspective segments
 * are as long as the FXR_TEX_PERSPECTIVE_MAX_ERROR bound allows.
 *
 * The fragment (the semantics every loop computes exactly):
 *   texel factors  m per channel in [0, 4096] (4096 = 1.0): the texel, or
 *                  the bilinear sum F = sum w_ij t_ij with 8-bit weights in
 *                  the texture's own channel scale (5, 6 or 8 bits), as
 *                  m = F * 4096 / (max 2^16) with the rounding of mfac*();
 *                  m is exact to half a unit and maps back to the texel
 *                  exactly (a REPLACE of an RGB565 texture on an RGB565
 *                  framebuffer copies the texel);
 *   colour         c per channel in the framebuffer's channel scale, Q.8
 *                  without the rounding half (REPLACE: the channel maximum;
 *                  the planes keep 8 fraction bits: 1/256 of an output step
 *                  per pixel, at most 1/16 step of drift over 32 pixels);
 *   output         (c m + 2^19) >> 20 per channel, stored as is
 *                  (L8 framebuffers: the lit luma times the texel's luma
 *                  factor (77 m_r + 150 m_g + 29 m_b + 128) >> 8);
 *   per-pixel      the callback's 8-bit colour c8: ((c8 << 8) m + 2^19) >>
 *                  20, stored through fxr_pack_px.
 */
#include "tex_internal.h"
#include "raster_internal.h"
#include "fb_pack.h"

#if FXR_ENABLE_TEXTURES

#define S FXR_S
#define HALF FXR_HALF
/* affine segments: at most 64 pixels (the 32-bit steps drift by at most
   32 units of 2^-16 texel); perspective (quadratic) ones: at most 32 (the
   rounding of the step's change then adds at most 272 units; 32 only with
   the margin tex_general's segment length leaves for it) */
#define TEX_AFFINE_SEG_LOG 6
#define TEX_MAX_SEG_LOG 5
#define M_ONE 4096u

#if defined(__GNUC__)
#define TEX_NOINLINE __attribute__((noinline))
#else
#define TEX_NOINLINE
#endif

/* planes: depth, colour channels (or the per-pixel varyings), u, v */
enum { QZ = 0, QC = 1 };
#define NQ (1 + 6 + 2)

/* ---- texel factors --------------------------------------------------- */

#define mfac5 fxr_tex_mfac5
#define mfac6 fxr_tex_mfac6
#define mfac8 fxr_tex_mfac8

#if (FXR_FORMATS & (1 << FXR_FMT_RGB565)) && (FXR_TEX_FORMATS & (1 << FXR_TEX_RGB565)) && !FXR_DITHER && \
    FXR_ENABLE_TEX_FAST_LOOPS
/* mfac5 / mfac6 of whole texel values (nearest: the RGB565 loops).  64-bit
   hosts: one array (one base register in the loops: m6tab is m5tab + 32);
   32-bit targets: two (Thumb's register-offset loads take no displacement) */
#define M5_VALUES \
    0, 132, 264, 396, 529, 661, 793, 925, 1057, 1189, 1321, 1453, 1586, 1718, 1850, 1982,\
    2114, 2246, 2378, 2510, 2643, 2775, 2907, 3039, 3171, 3303, 3435, 3567, 3700, 3832, 3964, 4096
#define M6_VALUES \
    0, 65, 130, 195, 260, 325, 390, 455, 520, 585, 650, 715, 780, 845, 910, 975,\
    1040, 1105, 1170, 1235, 1300, 1365, 1430, 1495, 1560, 1625, 1690, 1755, 1820, 1885, 1950, 2015,\
    2081, 2146, 2211, 2276, 2341, 2406, 2471, 2536, 2601, 2666, 2731, 2796, 2861, 2926, 2991, 3056,\
    3121, 3186, 3251, 3316, 3381, 3446, 3511, 3576, 3641, 3706, 3771, 3836, 3901, 3966, 4031, 4096
#if UINTPTR_MAX > 0xFFFFFFFFu
static const uint16_t mtab[32 + 64] = { M5_VALUES, M6_VALUES };
#define m5tab mtab
#define m6tab (mtab + 32)
#else
static const uint16_t m5tab[32] = { M5_VALUES };
static const uint16_t m6tab[64] = { M6_VALUES };
#endif
#endif

/* A level as the loops read it. */
typedef struct {
    const uint8_t *base;
    uint32_t stride;      /* bytes per row */
    int32_t w, h;
    int32_t lw, lh;       /* log2 of w, h when powers of two, else -1 */
    int level;
} tex_lv;

static int32_t log2_pot(int32_t n)
{
    if (n < 1 || (n & (n - 1)))
        return -1;
    return 31 - fxr_clz32((uint32_t)n);
}

static void lv_set(tex_lv *L, const fxr_texture *t, int level)
{
    L->level = level;
    const fxr_tex_level *l = &t->levels[level];
    L->base = (const uint8_t *)l->texels;
    L->stride = l->stride;
    L->w = l->width;
    L->h = l->height;
    L->lw = log2_pot(L->w);
    L->lh = log2_pot(L->h);
}

/* ---- the row loops --------------------------------------------------- */

/* Rows of spans with planes: the value of plane q at pixel k (absolute)
   of row n is c[q] + gx[q] k + gy[q] n, mod 2^32.  The depth plane holds
   z14 + 2^13 - leq 2^14: a fragment passes when (z >> 14) < stored and
   stores (z >> 14) + leq (LEQUAL as LESS on d - 1). */
typedef struct {
    const fxr_fast_px *l, *r;    /* span [l, r) of each row */
    int32_t nrows;
    int32_t nq;                  /* planes: depth, nq - 3 colour/varyings, u, v */
    uint32_t c[NQ], gx[NQ], gy[NQ];
    uint32_t g2u, g2v;           /* one-row calls: the per-pixel change of u's and v's step
                                    (quadratic perspective segments), else 0 */
    uint8_t *crow;
    uint16_t *drow;              /* NULL: no depth test */
    int32_t stride, width;
    int32_t fy;                  /* frame row of the first row */
    int32_t leq;
    int32_t zclamp;              /* depth may leave [0, FXR_Z14_FAR]: clamp each fragment */
    int32_t inside;              /* every u, v of these rows inside [0, size) texels: clamp-to-edge
                                    addressing is the identity (power-of-two: the mask loops) */
    int fmt;
    const fxr_tex_state *ts;
    const fxr_texture *tex;
    tex_lv lv;
} tex_rows;

typedef uint32_t (*tex_loop)(const tex_rows *R);

/* Any framebuffer, texture, filter, wrap, colour source: per fragment
   through factors(). */
static TEX_NOINLINE uint32_t rows_generic(const tex_rows *R)
{
    const fxr_tex_state *ts = R->ts;
    const fxr_texture *t = R->tex;
    int fmt = R->fmt, nq = R->nq, qu = nq - 2, frag = nq == 9;
    uint8_t *crow = R->crow;
    uint16_t *drow = R->drow;
    uint32_t drawn = 0, base[NQ], val[NQ], step[NQ];
    for (int q = 0; q < nq; q++)
        base[q] = R->c[q];
    for (int32_t n = 0; n < R->nrows; n++) {
        int32_t l = R->l[n], r = R->r[n];
        for (int q = 0; q < nq; q++) {
            val[q] = base[q] + R->gx[q] * (uint32_t)l;
            step[q] = R->gx[q];
        }
        for (int32_t k = l; k < r; k++) {
            int pass = 1;
            uint32_t d16 = 0;
            if (drow) {
                if (R->zclamp) {
                    int32_t z = (int32_t)(val[QZ] + (uint32_t)R->leq * (1u << 14) - (1u << 13));
                    z = z < 0 ? 0 : z > FXR_Z14_FAR ? FXR_Z14_FAR : z;
                    d16 = ((uint32_t)z + (1u << 13)) >> 14;
                    pass = R->leq ? d16 <= drow[k] : d16 < drow[k];
                } else {
                    int32_t d = (int32_t)val[QZ] >> 14;
                    pass = d < (int32_t)drow[k];
                    d16 = (uint32_t)(d + R->leq);
                }
            }
            if (pass) {
                if (drow)
                    drow[k] = (uint16_t)d16;
                uint16_t m[3];
                fxr_tex_factors(t, R->lv.level, (int32_t)val[qu], (int32_t)val[qu + 1], m);
                int32_t x = k, y = R->fy + n;
                if (frag) {
                    int32_t vv[6], c8[3];
                    for (int q = 0; q < 6; q++)
                        vv[q] = (int32_t)val[QC + q];
                    ts->frag(ts->frag_user, vv, &c8[0], &c8[1], &c8[2]);
                    for (int q = 0; q < 3; q++) {
                        int32_t cc = c8[q] < 0 ? 0 : c8[q] > 255 ? 255 : c8[q];
                        c8[q] = (int32_t)(((uint32_t)(cc << 8) * m[q] + (1u << 19)) >> 20);
                    }
                    fxr_pack_px(fmt, crow, x, y, c8[0], c8[1], c8[2]);
                } else {
                    /* colour (REPLACE: the constant white planes) in the channel scale */
                    uint32_t o[3];
                    if (fmt == FXR_FMT_L8) {
                        uint32_t ml = (77u * m[0] + 150u * m[1] + 29u * m[2] + 128u) >> 8;
                        o[0] = (val[QC] * ml + (1u << 19)) >> 20;
                        o[1] = o[2] = 0;
                    } else {
                        for (int q = 0; q < 3; q++)
                            o[q] = (val[QC + q] * m[q] + (1u << 19)) >> 20;
                    }
                    switch (fmt) {
#if FXR_FORMATS & ((1 << FXR_FMT_RGB565) | (1 << FXR_FMT_RGB565_BE))
                    case FXR_FMT_RGB565:
                    case FXR_FMT_RGB565_BE: {
#if FXR_DITHER
                        o[0] &= 31u; o[1] &= 63u; o[2] &= 31u;
                        fxr_pack_px(fmt, crow, x, y, (int32_t)((o[0] << 3) | (o[0] >> 2)), (int32_t)((o[1] << 2) | (o[1] >> 4)),
                                    (int32_t)((o[2] << 3) | (o[2] >> 2)));
#else
                        uint32_t p = ((o[0] & 31u) << 11) | ((o[1] & 63u) << 5) | (o[2] & 31u);
                        if (fmt == FXR_FMT_RGB565) {
                            ((uint16_t *)(void *)crow)[x] = (uint16_t)p;
                        } else {
                            crow[2 * x] = (uint8_t)(p >> 8);
                            crow[2 * x + 1] = (uint8_t)p;
                        }
#endif
                        break;
                    }
#endif
#if FXR_FORMATS & (1 << FXR_FMT_RGB888)
                    case FXR_FMT_RGB888:
                        crow[3 * x] = (uint8_t)o[0]; crow[3 * x + 1] = (uint8_t)o[1]; crow[3 * x + 2] = (uint8_t)o[2];
                        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_XRGB8888)
                    case FXR_FMT_XRGB8888:
                        ((uint32_t *)(void *)crow)[x] = ((o[0] & 255u) << 16) | ((o[1] & 255u) << 8) | (o[2] & 255u);
                        break;
#endif
#if FXR_FORMATS & (1 << FXR_FMT_L8)
                    case FXR_FMT_L8:
                        crow[x] = (uint8_t)o[0];
                        break;
#endif
                    default:
                        (void)x; (void)y;
                        break;
                    }
                }
                drawn++;
            }
            for (int q = 0; q < nq; q++)
                val[q] += step[q];
            step[qu] += R->g2u;
            step[qu + 1] += R->g2v;
        }
        for (int q = 0; q < nq; q++)
            base[q] += R->gy[q];
        crow += R->stride;
        if (drow)
            drow += R->width;
    }
    return drawn;
}

/* RGB565 framebuffer, RGB565 texture, Gouraud or flat colour (planes 1..3:
   red Q5.16, green Q6.16, blue Q5.16), or REPLACE.  ADDR: the texel
   coordinates of a coordinate pair, wrapped (MASK: repeat with power-of-two
   sizes; CLAMP: clamp to edge, any size).  QUAD: u and v step
   quadratically (one-row calls of perspective segments).
   u and v travel biased by 2^31 (UB, VB: the signed value + 2^31, an
   unsigned field): the mask addressing does not see the bias (2^15 is a
   multiple of every power-of-two size up to 2^12), the clamp addressing
   removes it.  On 64-bit hosts UB and VB share one word (UB in the high
   half): one add steps both, exactly as two 32-bit adds would, because
   each field stays inside [0, 2^32) (|u|, |v| < 2^30 at every covered
   pixel: the set-up checks the vertex values).  Each row starts from the
   planes (C + gx l + gy n), so only the pixel loop's values are live
   across it. */
#if UINTPTR_MAX > 0xFFFFFFFFu
/* 64-bit hosts: the per-pixel values travel two to a word, so the loop's
   values fit the registers (16 live 32-bit values spilled on x86-64).  A
   word's high half is a 32-bit value stepped mod 2^32 (what carries out of
   it falls off bit 63); its low half a value biased by 2^31 and stepped by
   the sign-extended step, so it never carries into the high half while its
   signed value stays within (-2^31, 2^31) along the span (u, v: |u|, |v| <
   2^30 at covered pixels, as above; colour: every stepped value is a
   covered pixel's, within the vertex colours (Q.8, below 2^17) up to the
   planes' rounding: the small-triangle planes' 64 units, the general
   path's segments start from exact values and step by a chord between
   covered pixels, or by the plane's gradient, below 2^18 when a span has
   two pixels).
   Each half is exactly the 32-bit targets' value:
     zc_  depth (high: the depth test's (int32) z >> 14 is zc_ >> 46,
          arithmetic) and green (low);
     crb_ red (high) and blue (low);
     P_   v (high) and u (low); the nearest mask loops keep v scaled by w
          (v 2^lw mod 2^32: its texel row, times w, is (P_ >> 48) & mv,
          with lw + lh <= 16, pick_loop's condition) so one constant shift
          and one mask address the texel. */
#define TEX_PACK64 1
#define UV_DECL(U0, V0, VSH)                                                               \
    uint64_t P_ = ((uint64_t)((uint32_t)(V0) << (VSH)) << 32) | (uint32_t)((U0) + 0x80000000u); \
    uint64_t S_ = ((uint64_t)(R->gx[5] << (VSH)) << 32) + (uint64_t)(int64_t)(int32_t)R->gx[4]; \
    const uint64_t S2_ = ((uint64_t)(R->g2v << (VSH)) << 32) + (uint64_t)(int64_t)(int32_t)R->g2u; \
    (void)S2_;
#define UB ((uint32_t)P_)
#define VB ((uint32_t)(P_ >> 32) + 0x80000000u)
#define UV_STEP(QUAD) do { P_ += S_; if (QUAD) S_ += S2_; } while (0)
#define COL_DECL(Z0, C1, C2, C3, GZ, G1, G2, G3)                                           \
    uint64_t zc_ = ((uint64_t)(Z0) << 32) | (uint32_t)((C2) + 0x80000000u);                 \
    const uint64_t gzc_ = ((uint64_t)(GZ) << 32) + (uint64_t)(int64_t)(int32_t)(G2);        \
    uint64_t crb_ = ((uint64_t)(C1) << 32) | (uint32_t)((C3) + 0x80000000u);                 \
    const uint64_t grb_ = ((uint64_t)(G1) << 32) + (uint64_t)(int64_t)(int32_t)(G3);        \
    (void)crb_;   /* (REPLACE loops step it without reading it) */
#define ZD ((int32_t)((int64_t)zc_ >> 46))
#define CR1 ((uint32_t)(crb_ >> 32))
#define CR2 ((uint32_t)zc_ ^ 0x80000000u)
#define CR3 ((uint32_t)crb_ ^ 0x80000000u)
#define COL_STEP do { zc_ += gzc_; crb_ += grb_; } while (0)
#else
#define UV_DECL(U0, V0, VSH)                                                               \
    uint32_t ub_ = (U0) + 0x80000000u, vb_ = (V0) + 0x80000000u;                           \
    uint32_t su_ = R->gx[4], sv_ = R->gx[5];                                               \
    const uint32_t s2u_ = R->g2u, s2v_ = R->g2v;                                           \
    (void)s2u_; (void)s2v_;
#define UB ub_
#define VB vb_
#define UV_STEP(QUAD) do { ub_ += su_; vb_ += sv_; if (QUAD) { su_ += s2u_; sv_ += s2v_; } } while (0)
#endif

#if defined(__clang__) && defined(__has_builtin)
#if __has_builtin(__builtin_elementwise_max) && __has_builtin(__builtin_shufflevector)
#define TEX_X8_CC 1
#endif
#elif defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12   /* __builtin_shufflevector */
#define TEX_X8_CC 1
#endif
#if FXR_ENABLE_TEX_SIMD && defined(TEX_PACK64) && defined(TEX_X8_CC) && defined(__SSE2__) && defined(__x86_64__)
/* 64-bit x86 hosts (SSE2; GCC 12 or clang; FXR_ENABLE_TEX_SIMD): the repeat and
   clamp-to-edge loops (not the quadratic-step ones) draw eight fragments a
   step, then the scalar loop the rest of the span (below 8 pixels).  Every lane computes what the scalar loop computes for
   its pixel:
     depth    the 32-bit plane in four-lane words (x8_row: as e - 2^15, in
              16-bit lanes for the test and the store);
     u, v     the 32-bit planes in four-lane words; the texel index ((u >>
              16) & mw) | ((v >> sv) & mv) is the scalar loops' (their 2^31
              bias of UB, VB falls outside both masks); clamp-to-edge: the
              clamped column and row in 16-bit lanes (x8_clamp16), the
              index column + row stride by pmaddwd (x8_index2); bilinear:
              the lanes hold u, v less half a texel, the scalar loops' us_,
              vs_;
     colour   16-bit lanes of the planes mod 2^16: the covered pixels'
              values lie within [-2^8, 2^14 + 2^8] (Q.8 of 31 or 63 with
              the rounding half, TEX565_BODY's note), so the lane is the
              value; a negative one gives 0, as MODCH's wrap does;
     texel    the factor of a texel channel t, m5(t) = (pmulhuw(t << 11,
              8456) + 1) >> 1, m6(t) = pmulhuw(t << 7, 33296): the tables'
              values for every t; bilinear: F >> 8 in 16-bit lanes (top =
              256 t00 + (t10 - t00) a, bot likewise, F >> 8 = top + ((bot -
              top) b) >> 8), then mfac5 = (4x + pmulhuw(x, 8456) + 4) >> 3,
              mfac6 = (2x + pmulhuw(x, 2081) + 4) >> 3 of x = F >> 8, which
              is (x 270600 + 2^18) >> 19 and (x 133153 + 2^18) >> 19 split
              at bit 16 (the low half cannot carry into the result);
     modulate (c m + 2^19) >> 20 = (pmulhuw(c, m) + 8) >> 4 (c m < 2^28:
              the same split).
   Pixels and depth values the test rejects are written back unchanged.
   host_tests/test_texture.c (tex_fast_loops_random_triangles: random
   texels, colours, coordinates and stored depths) compares them with the
   generic loop; FXR_ENABLE_TEX_SIMD 0 (the option matrix) keeps the scalar
   loops tested on the host. */
typedef short tv8s __attribute__((vector_size(16)));
typedef unsigned short tv8u __attribute__((vector_size(16)));
typedef int tv4s __attribute__((vector_size(16)));
typedef unsigned tv4u __attribute__((vector_size(16)));
typedef char tv16c __attribute__((vector_size(16)));
#define X8_MULHU(a, b) ((tv8u)__builtin_ia32_pmulhuw128((tv8s)(a), (tv8s)(b)))
#define X8_MULHS(a, b) ((tv8s)__builtin_ia32_pmulhw128((tv8s)(a), (tv8s)(b)))
#define X8_PACK(a, b) ((tv8s)__builtin_ia32_packssdw128((tv4s)(a), (tv4s)(b)))
#if defined(__clang__)
#define X8_MAX(a, b) __builtin_elementwise_max(a, b)
#define X8_MIN(a, b) __builtin_elementwise_min(a, b)
#else
#define X8_MAX(a, b) __builtin_ia32_pmaxsw128(a, b)
#define X8_MIN(a, b) __builtin_ia32_pminsw128(a, b)
#endif
/* lanes 0-3 (4-7) of a and b interleaved: punpcklwd (punpckhwd) */
#define X8_UNPACKLO(a, b) __builtin_shufflevector(a, b, 0, 8, 1, 9, 2, 10, 3, 11)
#define X8_UNPACKHI(a, b) __builtin_shufflevector(a, b, 4, 12, 5, 13, 6, 14, 7, 15)
#define X8_SPLAT8(x) ((tv8u){ (x), (x), (x), (x), (x), (x), (x), (x) })
#define X8_SPLAT4(x) ((tv4u){ (x), (x), (x), (x) })
/* a plane's values at pixels k .. k + 3 (+ 4 .. 7: add 4 g) */
static inline tv4u x8_plane4(uint32_t v, uint32_t g)
{
    return (tv4u){ v, v + g, v + 2u * g, v + 3u * g };
}
static inline tv8u x8_plane8(uint32_t v, uint32_t g)
{
    return (tv8u){ (uint16_t)v, (uint16_t)(v + g), (uint16_t)(v + 2u * g), (uint16_t)(v + 3u * g),
                   (uint16_t)(v + 4u * g), (uint16_t)(v + 5u * g), (uint16_t)(v + 6u * g), (uint16_t)(v + 7u * g) };
}
static inline tv8u x8_load(const uint16_t *p)
{
    tv8u v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}
static inline void x8_store(uint16_t *p, tv8u v) { __builtin_memcpy(p, &v, sizeof v); }
/* (c m + 2^19) >> 20 for the colour lanes c (negative: 0) */
static inline tv8u x8_mod(tv8s c, tv8u m)
{
    const tv8u cc = (tv8u)X8_MAX(c, ((tv8s){ 0, 0, 0, 0, 0, 0, 0, 0 }));
    return (X8_MULHU(cc, m) + 8) >> 4;
}
/* eight texels of the 16-bit texture t at the indices i0 (lanes 0-3), i1:
   two indices a 64-bit move, each texel loaded into its lane (pinsrw) */
typedef unsigned long long tv2q __attribute__((vector_size(16)));
static inline tv8u x8_gather(const uint16_t *t, tv4u i0, tv4u i1)
{
    const tv2q q0 = (tv2q)i0, q1 = (tv2q)i1;
    const uint64_t a = q0[0], b = q0[1], c = q1[0], d = q1[1];
    tv8s r = { 0, 0, 0, 0, 0, 0, 0, 0 };
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[(uint32_t)a], 0);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[a >> 32], 1);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[(uint32_t)b], 2);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[b >> 32], 3);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[(uint32_t)c], 4);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[c >> 32], 5);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[(uint32_t)d], 6);
    r = __builtin_ia32_vec_set_v8hi(r, (short)t[d >> 32], 7);
    return (tv8u)r;
}
/* the texel indices of column lanes i (16-bit) and row lanes j: i + j
   stride, as two four-lane words (pmaddwd of the pairs (i, j) and (1, st)) */
static inline void x8_index2(tv8s i, tv8s j, tv8s w1st, tv4u *lo, tv4u *hi)
{
    *lo = (tv4u)__builtin_ia32_pmaddwd128(X8_UNPACKLO(i, j), w1st);
    *hi = (tv4u)__builtin_ia32_pmaddwd128(X8_UNPACKHI(i, j), w1st);
}
/* clamp-to-edge: texel (int32) c >> 16 of the lanes c0, c1 (|c| < 2^30, so
   it fits 16 bits) plus d, clamped to [0, max] */
static inline tv8s x8_clamp16(tv8s c, short d, short max)
{
    const tv8s x = c + (tv8s){ d, d, d, d, d, d, d, d };
    return X8_MIN(X8_MAX(x, ((tv8s){ 0, 0, 0, 0, 0, 0, 0, 0 })), ((tv8s){ max, max, max, max, max, max, max, max }));
}
/* x8_row's kind: which loop it stands in for */
enum { X8_ON = 1, X8_LIN = 2, X8_CLAMP = 4, X8_REP = 8 };

/* Draws pixels cl .. of the row while eight remain; returns the first
   pixel it left for the scalar loop and adds what it wrote to *drawn.
   depth: a depth buffer (le: LEQUAL).  The depth lanes hold z + leq 2^14 -
   2^29, so (int32) >> 14 is e - 2^15 with e = (z >> 14) + leq, the value
   a passing fragment stores: e is in [0, 2^16) at every pixel these loops
   see (the small path keeps the vertex depths 2^13 inside [0,
   FXR_Z14_FAR] and the planes within 64 units of them; the general path
   sends a segment here only with both ends inside), so the lanes pack to
   16 bits exactly and compare as signed values against stored ^ 2^15:
   LESS passes e < stored, LEQUAL (stored d - 1 < z >> 14) e <= stored. */
static inline __attribute__((always_inline)) int32_t x8_row(int kind, int depth, int le, const tex_rows *R,
                                                           uint8_t *crow, uint16_t *drow, int32_t cl, int32_t cr,
                                                           const uint32_t *b, uint32_t *drawn)
{
    const uint16_t *t16 = (const uint16_t *)(const void *)R->lv.base;
    /* repeat: the masks of a power-of-two level (clamp: any size, lw = -1) */
    const uint32_t mw = (uint32_t)R->lv.w - 1u, lw = kind & X8_CLAMP ? 0u : (uint32_t)R->lv.lw;
    const uint32_t sv = 16u - lw, mv = ((uint32_t)R->lv.h - 1u) << lw;
    const uint32_t k0 = (uint32_t)cl;
    const uint32_t *gx = R->gx;
    tv4u z0 = x8_plane4(b[QZ] + gx[QZ] * k0 + (uint32_t)le * (1u << 14) - (1u << 29), gx[QZ]), z1 = z0 + 4u * gx[QZ];
    const uint32_t half = kind & X8_LIN ? 32768u : 0u;   /* bilinear: the texel centres */
    const short st = (short)(R->lv.stride / 2u), wmax = (short)(R->lv.w - 1), hmax = (short)(R->lv.h - 1);
    const tv8s w1st = { 1, st, 1, st, 1, st, 1, st };
    tv4u u0 = x8_plane4(b[4] + gx[4] * k0 - half, gx[4]), u1 = u0 + 4u * gx[4];
    tv4u v0 = x8_plane4(b[5] + gx[5] * k0 - half, gx[5]), v1 = v0 + 4u * gx[5];
    tv8u c1 = x8_plane8(b[1] + gx[1] * k0, gx[1]), c2 = x8_plane8(b[2] + gx[2] * k0, gx[2]);
    tv8u c3 = x8_plane8(b[3] + gx[3] * k0, gx[3]);
    const tv4u sz = X8_SPLAT4(8u * gx[QZ]), su = X8_SPLAT4(8u * gx[4]), svv = X8_SPLAT4(8u * gx[5]);
    const tv8u s1 = X8_SPLAT8((uint16_t)(8u * gx[1])), s2 = X8_SPLAT8((uint16_t)(8u * gx[2]));
    const tv8u s3 = X8_SPLAT8((uint16_t)(8u * gx[3]));
    const tv8u sign = X8_SPLAT8(0x8000u);
    tv8s count = { 0, 0, 0, 0, 0, 0, 0, 0 };
    uint16_t *row = (uint16_t *)(void *)crow;
    const int32_t last = cr - 8;
    int32_t k = cl;
    for (; k <= last; k += 8) {
        tv8u pass = X8_SPLAT8(0xFFFFu);
        if (depth) {
            const tv8u dold = x8_load(drow + k);
            const tv8s e = X8_PACK((tv4s)z0 >> 14, (tv4s)z1 >> 14), so = (tv8s)(dold ^ sign);
            pass = le ? ~(tv8u)(e > so) : (tv8u)(so > e);
            x8_store(drow + k, (((tv8u)e ^ sign) & pass) | (dold & ~pass));
            count -= (tv8s)pass;
            if (!__builtin_ia32_pmovmskb128((tv16c)pass))
                goto next;
        }
        {
            tv8u px;
            if (!(kind & X8_LIN)) {
                tv4u i0, i1;
                if (kind & X8_CLAMP) {
                    x8_index2(x8_clamp16(X8_PACK((tv4s)u0 >> 16, (tv4s)u1 >> 16), 0, wmax),
                              x8_clamp16(X8_PACK((tv4s)v0 >> 16, (tv4s)v1 >> 16), 0, hmax), w1st, &i0, &i1);
                } else {
                    i0 = ((u0 >> 16) & mw) | ((v0 >> sv) & mv);
                    i1 = ((u1 >> 16) & mw) | ((v1 >> sv) & mv);
                }
                const tv8u p = x8_gather(t16, i0, i1);
                if (kind & X8_REP) {
                    px = p;
                } else {
                    const tv8u mr = (X8_MULHU(p & 0xF800u, X8_SPLAT8(8456)) + 1) >> 1;
                    const tv8u mg = X8_MULHU((p & 0x07E0u) << 2, X8_SPLAT8(33296));
                    const tv8u mb = (X8_MULHU(p << 11, X8_SPLAT8(8456)) + 1) >> 1;
                    px = (x8_mod((tv8s)c1, mr) << 11) | (x8_mod((tv8s)c2, mg) << 5) | x8_mod((tv8s)c3, mb);
                }
            } else {
                /* u, v lanes: here already less half a texel (x8_row's set-up) */
                const tv8u a = (tv8u)X8_PACK((u0 >> 8) & 255u, (u1 >> 8) & 255u);
                const tv8u bw = (tv8u)X8_PACK((v0 >> 8) & 255u, (v1 >> 8) & 255u) << 7;
                tv8u p00, p10, p01, p11;
                if (kind & X8_CLAMP) {
                    const tv8s cu = X8_PACK((tv4s)u0 >> 16, (tv4s)u1 >> 16), cv = X8_PACK((tv4s)v0 >> 16, (tv4s)v1 >> 16);
                    const tv8s ia = x8_clamp16(cu, 0, wmax), ib = x8_clamp16(cu, 1, wmax);
                    const tv8s ra = x8_clamp16(cv, 0, hmax), rb = x8_clamp16(cv, 1, hmax);
                    tv4u i0, i1;
                    x8_index2(ia, ra, w1st, &i0, &i1);
                    p00 = x8_gather(t16, i0, i1);
                    x8_index2(ib, ra, w1st, &i0, &i1);
                    p10 = x8_gather(t16, i0, i1);
                    x8_index2(ia, rb, w1st, &i0, &i1);
                    p01 = x8_gather(t16, i0, i1);
                    x8_index2(ib, rb, w1st, &i0, &i1);
                    p11 = x8_gather(t16, i0, i1);
                } else {
                    const tv4u ia0 = (u0 >> 16) & mw, ia1 = (u1 >> 16) & mw;
                    const tv4u ib0 = (ia0 + 1u) & mw, ib1 = (ia1 + 1u) & mw;
                    const tv4u ra0 = (v0 >> sv) & mv, ra1 = (v1 >> sv) & mv;
                    const tv4u rb0 = (ra0 + (mw + 1u)) & mv, rb1 = (ra1 + (mw + 1u)) & mv;
                    p00 = x8_gather(t16, ra0 | ia0, ra1 | ia1);
                    p10 = x8_gather(t16, ra0 | ib0, ra1 | ib1);
                    p01 = x8_gather(t16, rb0 | ia0, rb1 | ia1);
                    p11 = x8_gather(t16, rb0 | ib0, rb1 | ib1);
                }
#define X8_BILIN(SH, MASK, X)                                                                 \
    tv8u X;                                                                                   \
    {                                                                                         \
        const tv8s t00 = (tv8s)((p00 >> SH) & MASK), t10 = (tv8s)((p10 >> SH) & MASK);       \
        const tv8s t01 = (tv8s)((p01 >> SH) & MASK), t11 = (tv8s)((p11 >> SH) & MASK);       \
        const tv8s top = (t00 << 8) + (t10 - t00) * (tv8s)a;                                  \
        const tv8s bot = (t01 << 8) + (t11 - t01) * (tv8s)a;                                  \
        X = (tv8u)(top + X8_MULHS((bot - top) * 2, bw));                                      \
    }
                X8_BILIN(11, 0xFFFFu, xr)
                X8_BILIN(5, 63u, xg)
                X8_BILIN(0, 31u, xb)
#undef X8_BILIN
                const tv8u mr = ((xr << 2) + X8_MULHU(xr, X8_SPLAT8(8456)) + 4) >> 3;
                const tv8u mg = ((xg << 1) + X8_MULHU(xg, X8_SPLAT8(2081)) + 4) >> 3;
                const tv8u mb = ((xb << 2) + X8_MULHU(xb, X8_SPLAT8(8456)) + 4) >> 3;
                if (kind & X8_REP)
                    px = (x8_mod((tv8s)X8_SPLAT8(31u << 8), mr) << 11) | (x8_mod((tv8s)X8_SPLAT8(63u << 8), mg) << 5) |
                         x8_mod((tv8s)X8_SPLAT8(31u << 8), mb);
                else
                    px = (x8_mod((tv8s)c1, mr) << 11) | (x8_mod((tv8s)c2, mg) << 5) | x8_mod((tv8s)c3, mb);
            }
            if (depth)
                px = (px & pass) | (x8_load(row + k) & ~pass);
            x8_store(row + k, px);
        }
    next:
        z0 += sz; z1 += sz; u0 += su; u1 += su; v0 += svv; v1 += svv;
        c1 += s1; c2 += s2; c3 += s3;
    }
    if (depth) {
        int32_t sum = 0;
        for (int j = 0; j < 8; j++)
            sum += count[j];
        *drawn += (uint32_t)sum;
    } else {
        *drawn += (uint32_t)(k - cl);
    }
    return k;
}
#define X8_ROW(KIND)                                                                       \
    if ((KIND) && cr - cl >= 8 && ((KIND) & X8_CLAMP ? R->lv.stride <= 65534u : 1)) {     \
        const uint32_t bq_[6] = { b0, b1, b2, b3, b4, b5 };                                \
        cl = !drow ? x8_row(KIND, 0, 0, R, crow, drow, cl, cr, bq_, &drawn)                \
             : leq ? x8_row(KIND, 1, 1, R, crow, drow, cl, cr, bq_, &drawn)                \
                   : x8_row(KIND, 1, 0, R, crow, drow, cl, cr, bq_, &drawn);               \
    }
#else
#define X8_ROW(KIND)
#endif

#if defined(TEX_PACK64)
/* k runs from cl - cr up to 0 against row and depth pointers at the span's
   end (one counter, no end value); the fragments drawn are the span's
   length less the depth test's misses (counted on the rarer side). */
#define TEX565_BODY(NAME, ADDR_DECL, VSH, FETCH, SHADE, QUAD, VEC)                           \
    static TEX_NOINLINE uint32_t NAME(const tex_rows *R)                                   \
    {                                                                                      \
        uint8_t *crow = R->crow;                                                           \
        uint16_t *drow = R->drow;                                                          \
        uint32_t drawn = 0;                                                                \
        const uint8_t *tb = R->lv.base;                                                    \
        const uint32_t ts_ = R->lv.stride;                                                 \
        const uint32_t gz = R->gx[QZ], g1 = R->gx[1], g2 = R->gx[2], g3 = R->gx[3];        \
        const int32_t leq = R->leq;                                                        \
        ADDR_DECL                                                                          \
        LOOP_DECL                                                                          \
        (void)ts_; (void)tb;                                                               \
        uint32_t b0 = R->c[QZ], b1 = R->c[1], b2 = R->c[2], b3 = R->c[3], b4 = R->c[4], b5 = R->c[5]; \
        for (int32_t n = 0; n < R->nrows; n++) {                                           \
            int32_t cl = R->l[n], cr = R->r[n];                                            \
            if (n) {   /* the planes at the row's pixel 0 (row 0: c) */                    \
                b0 += R->gy[QZ]; b1 += R->gy[1]; b2 += R->gy[2];                           \
                b3 += R->gy[3]; b4 += R->gy[4]; b5 += R->gy[5];                            \
            }                                                                              \
            X8_ROW(VEC)                                                                    \
            if (cl < cr) {                                                                 \
                const uint32_t kk = (uint32_t)cl;                                          \
                COL_DECL(b0 + gz * kk, b1 + g1 * kk, b2 + g2 * kk, b3 + g3 * kk, gz, g1, g2, g3) \
                UV_DECL(b4 + R->gx[4] * kk, b5 + R->gx[5] * kk, VSH)                       \
                uint16_t *row = (uint16_t *)(void *)crow + cr;                             \
                intptr_t k = (intptr_t)cl - (intptr_t)cr;                                  \
                if (!drow) {                                                               \
                    do {                                                                   \
                        FETCH;                                                             \
                        row[k] = (uint16_t)(SHADE);                                        \
                        UV_STEP(QUAD);                                                     \
                        COL_STEP;                                                          \
                    } while (++k);                                                         \
                    drawn += (uint32_t)(cr - cl);                                          \
                } else {                                                                   \
                    uint16_t *dr = drow + cr;                                              \
                    uint32_t miss = 0;                                                     \
                    do {                                                                   \
                        int32_t dd = ZD;                                                   \
                        if (dd < (int32_t)dr[k]) {                                         \
                            dr[k] = (uint16_t)(dd + leq);                                  \
                            FETCH;                                                         \
                            row[k] = (uint16_t)(SHADE);                                    \
                        } else {                                                           \
                            miss++;                                                        \
                        }                                                                  \
                        COL_STEP;                                                          \
                        UV_STEP(QUAD);                                                     \
                    } while (++k);                                                         \
                    drawn += (uint32_t)(cr - cl) - miss;                                   \
                }                                                                          \
            }                                                                              \
            crow += R->stride;                                                             \
            if (drow) drow += R->width;                                                    \
        }                                                                                  \
        return drawn;                                                                      \
    }
#else
/* 32-bit targets: one register per value (the code the M0+ / M4 figures measure) */
#define CR1 r1
#define CR2 r2
#define CR3 r3
#define TEX565_BODY(NAME, ADDR_DECL, VSH, FETCH, SHADE, QUAD, VEC)                            \
    static TEX_NOINLINE uint32_t NAME(const tex_rows *R)                                   \
    {                                                                                      \
        uint8_t *crow = R->crow;                                                           \
        uint16_t *drow = R->drow;                                                          \
        uint32_t drawn = 0;                                                                \
        for (int32_t n = 0; n < R->nrows; n++) {                                           \
            int32_t cl = R->l[n], cr = R->r[n];                                            \
            if (cl < cr) {                                                                 \
                const uint8_t *tb = R->lv.base;                                            \
                const uint32_t ts_ = R->lv.stride;                                         \
                ADDR_DECL                                                                  \
                const uint32_t kk = (uint32_t)cl, nn = (uint32_t)n;                        \
                const uint32_t gz = R->gx[QZ], g1 = R->gx[1], g2 = R->gx[2], g3 = R->gx[3]; \
                uint32_t z = R->c[QZ] + gz * kk + R->gy[QZ] * nn;                          \
                uint32_t r1 = R->c[1] + g1 * kk + R->gy[1] * nn;                           \
                uint32_t r2 = R->c[2] + g2 * kk + R->gy[2] * nn;                           \
                uint32_t r3 = R->c[3] + g3 * kk + R->gy[3] * nn;                           \
                UV_DECL(R->c[4] + R->gx[4] * kk + R->gy[4] * nn, R->c[5] + R->gx[5] * kk + R->gy[5] * nn, VSH) \
                uint16_t *row = (uint16_t *)(void *)crow;                                  \
                (void)ts_; (void)tb; (void)r1; (void)r2; (void)r3;                         \
                if (!drow) {                                                               \
                    for (int32_t k = cl; k < cr; k++) {                                    \
                        FETCH;                                                             \
                        row[k] = (uint16_t)(SHADE);                                        \
                        UV_STEP(QUAD);                                                     \
                        r1 += g1; r2 += g2; r3 += g3;                                      \
                    }                                                                      \
                    drawn += (uint32_t)(cr - cl);                                          \
                } else {                                                                   \
                    const int32_t leq = R->leq;                                            \
                    uint16_t *dr = drow;                                                   \
                    uint32_t dn = 0;                                                       \
                    for (int32_t k = cl; k < cr; k++) {                                    \
                        int32_t dd = (int32_t)z >> 14;                                     \
                        if (dd < (int32_t)dr[k]) {                                         \
                            dr[k] = (uint16_t)(dd + leq);                                  \
                            FETCH;                                                         \
                            row[k] = (uint16_t)(SHADE);                                    \
                            dn++;                                                          \
                        }                                                                  \
                        z += gz; r1 += g1; r2 += g2; r3 += g3;                             \
                        UV_STEP(QUAD);                                                     \
                    }                                                                      \
                    drawn += dn;                                                           \
                }                                                                          \
            }                                                                              \
            crow += R->stride;                                                             \
            if (drow) drow += R->width;                                                    \
        }                                                                                  \
        return drawn;                                                                      \
    }
#endif

/* repeat, power-of-two: u's texel (u >> 16) & (w - 1); v's row offset
   ((v >> (16 - lw)) & ((h - 1) << lw)) texels, rows packed (stride = 2 w) */
#define ADDR_MASK                                                                          \
    const uint32_t mw = (uint32_t)R->lv.w - 1u, sv = 16u - (uint32_t)R->lv.lw;             \
    const uint32_t mv = ((uint32_t)R->lv.h - 1u) << R->lv.lw;                              \
    const uint32_t mh1 = (uint32_t)R->lv.h - 1u, lw_ = (uint32_t)R->lv.lw;                 \
    (void)mh1; (void)lw_; (void)sv; (void)mv;                                              \
    ADDR_MASK64
#define ADDR_CLAMP                                                                         \
    const int32_t wmax = R->lv.w - 1, hmax = R->lv.h - 1;

static inline int32_t clampi(int32_t i, int32_t hi)
{
    i = i > hi ? hi : i;
    return i < 0 ? 0 : i;
}
/* the signed value of a biased field, >> 16 */
#define UNBIAS16(b) ((int32_t)((b) ^ 0x80000000u) >> 16)

/* nearest texel p */
#if defined(TEX_PACK64)
/* u's texel and v's row (v scaled by w: VSH_NM) in one masked word */
#define ADDR_MASK64 const uint64_t mm_ = mw | ((uint64_t)mv << 32); (void)mm_;
#define VSH_NM lw_
#define FETCH_N_MASK                                                                       \
    uint64_t x_ = (P_ >> 16) & mm_;                                                        \
    uint32_t p = ((const uint16_t *)(const void *)tb)[(uint32_t)x_ | (uint32_t)(x_ >> 32)]
/* the signed v >> 16 */
#define VS16 ((int32_t)((int64_t)P_ >> 48))
#else
#define ADDR_MASK64
#define VSH_NM 0
#define FETCH_N_MASK uint32_t p = ((const uint16_t *)(const void *)tb)[((UB >> 16) & mw) | ((VB >> sv) & mv)]
#define VS16 UNBIAS16(VB)
#endif
#define FETCH_N_CLAMP                                                                      \
    uint32_t p = ((const uint16_t *)(const void *)(tb + (uint32_t)clampi(VS16, hmax) * ts_)) \
                     [clampi(UNBIAS16(UB), wmax)]

/* bilinear: the three channel sums F (Q5.16, Q6.16, Q5.16) */
#if UINTPTR_MAX > 0xFFFFFFFFu
/* 64-bit hosts: the 5:6:5 channels spread to fields at bits 0, 21 and 43
   (blue, green, red) by one multiply, so each weight multiplies all three;
   the fields never carry (the sums stay below 2^21, 2^22, 2^21), so F is
   exactly the per-channel sum of the 32-bit targets. */
/* The multiplier read once per call from a volatile object: the compiler
   then multiplies (one instruction) instead of expanding the constant
   into shifts and adds (four): spread_mul, next to the loops. */
#define SPREAD(t) (((uint64_t)(t) * spread_k_) & 0x0000F80007E0001Fu)
#define SPREAD_DECL const uint64_t spread_k_ = spread_mul;
#define BILIN(P00, P10, P01, P11)                                                          \
    uint64_t top_ = SPREAD(P00) * (256u - a_) + SPREAD(P10) * a_;                          \
    uint64_t bot_ = SPREAD(P01) * (256u - a_) + SPREAD(P11) * a_;                          \
    uint64_t f_ = top_ * (256u - b_) + bot_ * b_;                                          \
    uint32_t Fr = (uint32_t)(f_ >> 43), Fg = (uint32_t)(f_ >> 21) & 0x3FFFFFu, Fb = (uint32_t)f_ & 0x1FFFFFu
#else
#define SPREAD_DECL
#define CH565(P, SH, M) (((P) >> (SH)) & (M))
#define BILIN(P00, P10, P01, P11)                                                          \
    uint32_t Fr = (CH565(P00, 11, 31u) * (256u - a_) + CH565(P10, 11, 31u) * a_) * (256u - b_) + \
                  (CH565(P01, 11, 31u) * (256u - a_) + CH565(P11, 11, 31u) * a_) * b_;      \
    uint32_t Fg = (CH565(P00, 5, 63u) * (256u - a_) + CH565(P10, 5, 63u) * a_) * (256u - b_) + \
                  (CH565(P01, 5, 63u) * (256u - a_) + CH565(P11, 5, 63u) * a_) * b_;        \
    uint32_t Fb = (CH565(P00, 0, 31u) * (256u - a_) + CH565(P10, 0, 31u) * a_) * (256u - b_) + \
                  (CH565(P01, 0, 31u) * (256u - a_) + CH565(P11, 0, 31u) * a_) * b_
#endif

/* the texel rows: (64-bit hosts) times the stride, which leaves the shift
   count's register free; (32-bit targets) shifted by lw, no multiply */
#if defined(TEX_PACK64)
#define LROW(r) (tb + ((r) & mh1) * ts_)
#else
#define LROW(r) (tb + 2u * (((r) & mh1) << lw_))
#endif
#define FETCH_L_MASK                                                                       \
    uint32_t us_ = UB - 32768u, vs_ = VB - 32768u;                                         \
    uint32_t a_ = (us_ >> 8) & 255u, b_ = (vs_ >> 8) & 255u;                               \
    uint32_t i0_ = (us_ >> 16) & mw, i1_ = ((us_ >> 16) + 1u) & mw;                        \
    const uint16_t *ra_ = (const uint16_t *)(const void *)LROW(vs_ >> 16);                 \
    const uint16_t *rb_ = (const uint16_t *)(const void *)LROW((vs_ >> 16) + 1u);          \
    BILIN(ra_[i0_], ra_[i1_], rb_[i0_], rb_[i1_])
#define FETCH_L_CLAMP                                                                      \
    uint32_t us_ = UB - 32768u, vs_ = VB - 32768u;                                         \
    uint32_t a_ = (us_ >> 8) & 255u, b_ = (vs_ >> 8) & 255u;                               \
    int32_t i0_ = clampi(UNBIAS16(us_), wmax), i1_ = clampi(UNBIAS16(us_) + 1, wmax);      \
    const uint16_t *ra_ = (const uint16_t *)(const void *)(tb + (uint32_t)clampi(UNBIAS16(vs_), hmax) * ts_); \
    const uint16_t *rb_ = (const uint16_t *)(const void *)(tb + (uint32_t)clampi(UNBIAS16(vs_) + 1, hmax) * ts_); \
    BILIN(ra_[i0_], ra_[i1_], rb_[i0_], rb_[i1_])

/* output pixel */
/* a slightly negative colour (a plane's rounding at an edge) wraps to
   2^32 - k m with k m < 2^19: the sum then wraps below 2^20 and gives 0 */
#define MODCH(C, M) (((C) * (M) + (1u << 19)) >> 20)
#define SHADE_N_MOD ((MODCH(CR1, m5tab[p >> 11]) << 11) | (MODCH(CR2, m6tab[(p >> 5) & 63u]) << 5) | MODCH(CR3, m5tab[p & 31u]))
#define SHADE_N_REP p
#define SHADE_L_MOD ((MODCH(CR1, mfac5(Fr)) << 11) | (MODCH(CR2, mfac6(Fg)) << 5) | MODCH(CR3, mfac5(Fb)))
#define SHADE_L_REP ((MODCH(31u << 8, mfac5(Fr)) << 11) | (MODCH(63u << 8, mfac6(Fg)) << 5) | MODCH(31u << 8, mfac5(Fb)))

/* (with FXR_DITHER the generic loop dithers; these loops are left out) */
/* (FXR_ENABLE_TEX_FAST_LOOPS 0: left out as well, for flash) */
#if (FXR_FORMATS & (1 << FXR_FMT_RGB565)) && !FXR_DITHER && FXR_ENABLE_TEX_FAST_LOOPS
#if FXR_TEX_FORMATS & (1 << FXR_TEX_RGB565)
/* name: filter (n, l), wrap (mask, clamp), env (mod, rep), q: quadratic u, v */
#define LOOP_DECL
TEX565_BODY(rows565_n_mask_mod, ADDR_MASK, VSH_NM, FETCH_N_MASK, SHADE_N_MOD, 0, X8_ON)
TEX565_BODY(rows565_n_mask_rep, ADDR_MASK, VSH_NM, FETCH_N_MASK, SHADE_N_REP, 0, X8_ON | X8_REP)
TEX565_BODY(rows565_n_clamp_mod, ADDR_CLAMP, 0, FETCH_N_CLAMP, SHADE_N_MOD, 0, X8_ON | X8_CLAMP)
TEX565_BODY(rows565_n_clamp_rep, ADDR_CLAMP, 0, FETCH_N_CLAMP, SHADE_N_REP, 0, X8_ON | X8_CLAMP | X8_REP)
TEX565_BODY(rows565_n_mask_mod_q, ADDR_MASK, VSH_NM, FETCH_N_MASK, SHADE_N_MOD, 1, 0)
TEX565_BODY(rows565_n_mask_rep_q, ADDR_MASK, VSH_NM, FETCH_N_MASK, SHADE_N_REP, 1, 0)
TEX565_BODY(rows565_n_clamp_mod_q, ADDR_CLAMP, 0, FETCH_N_CLAMP, SHADE_N_MOD, 1, 0)
TEX565_BODY(rows565_n_clamp_rep_q, ADDR_CLAMP, 0, FETCH_N_CLAMP, SHADE_N_REP, 1, 0)
#if FXR_ENABLE_TEX_LINEAR
#undef LOOP_DECL
#define LOOP_DECL SPREAD_DECL
#if defined(TEX_PACK64)
static const volatile uint64_t spread_mul = 0x100010001u;
#endif
TEX565_BODY(rows565_l_mask_mod, ADDR_MASK, 0, FETCH_L_MASK, SHADE_L_MOD, 0, X8_ON | X8_LIN)
TEX565_BODY(rows565_l_mask_rep, ADDR_MASK, 0, FETCH_L_MASK, SHADE_L_REP, 0, X8_ON | X8_LIN | X8_REP)
TEX565_BODY(rows565_l_clamp_mod, ADDR_CLAMP, 0, FETCH_L_CLAMP, SHADE_L_MOD, 0, X8_ON | X8_LIN | X8_CLAMP)
TEX565_BODY(rows565_l_clamp_rep, ADDR_CLAMP, 0, FETCH_L_CLAMP, SHADE_L_REP, 0, X8_ON | X8_LIN | X8_CLAMP | X8_REP)
TEX565_BODY(rows565_l_mask_mod_q, ADDR_MASK, 0, FETCH_L_MASK, SHADE_L_MOD, 1, 0)
TEX565_BODY(rows565_l_mask_rep_q, ADDR_MASK, 0, FETCH_L_MASK, SHADE_L_REP, 1, 0)
TEX565_BODY(rows565_l_clamp_mod_q, ADDR_CLAMP, 0, FETCH_L_CLAMP, SHADE_L_MOD, 1, 0)
TEX565_BODY(rows565_l_clamp_rep_q, ADDR_CLAMP, 0, FETCH_L_CLAMP, SHADE_L_REP, 1, 0)
#endif
#define TEX_HAVE_565 1
#endif
#endif

/* The loop for a span set-up.  The specialised loops compute exactly what
   rows_generic does (host_tests/test_texture.c compares them). */
static tex_loop pick_loop(const tex_rows *R)
{
#if defined(TEX_HAVE_565) && !FXR_DITHER
    const fxr_texture *t = R->tex;
    if (R->fmt == FXR_FMT_RGB565 && t->format == FXR_TEX_RGB565 && !R->zclamp && R->nq == 6) {
        /* [filter][quadratic][env] */
        static const tex_loop mask[2][2][2] = {
            { { rows565_n_mask_mod, rows565_n_mask_rep }, { rows565_n_mask_mod_q, rows565_n_mask_rep_q } },
#if FXR_ENABLE_TEX_LINEAR
            { { rows565_l_mask_mod, rows565_l_mask_rep }, { rows565_l_mask_mod_q, rows565_l_mask_rep_q } },
#else
            { { 0, 0 }, { 0, 0 } },
#endif
        };
        static const tex_loop clamp[2][2][2] = {
            { { rows565_n_clamp_mod, rows565_n_clamp_rep }, { rows565_n_clamp_mod_q, rows565_n_clamp_rep_q } },
#if FXR_ENABLE_TEX_LINEAR
            { { rows565_l_clamp_mod, rows565_l_clamp_rep }, { rows565_l_clamp_mod_q, rows565_l_clamp_rep_q } },
#else
            { { 0, 0 }, { 0, 0 } },
#endif
        };
        int rep = R->ts->env == FXR_TEX_REPLACE;
        int lin = t->filter == FXR_TEX_LINEAR;
        int quad = (R->g2u | R->g2v) != 0;
        int pot = R->lv.lw >= 0 && R->lv.lh >= 0 && R->lv.stride == 2u * (uint32_t)R->lv.w;
#if defined(TEX_PACK64)
        /* v scaled by w keeps its texel row only with lw + lh <= 16
           (TEX565_BODY's packed words) */
        if (!lin && R->lv.lw + R->lv.lh > 16)
            pot = 0;
#endif
        if (pot && ((t->wrap_s == FXR_TEX_REPEAT && t->wrap_t == FXR_TEX_REPEAT) || R->inside))
            return mask[lin][quad][rep];
        if (t->wrap_s == FXR_TEX_CLAMP && t->wrap_t == FXR_TEX_CLAMP)
            return clamp[lin][quad][rep];
    }
#else
    (void)R;
#endif
    return rows_generic;
}

/* ---- shared set-up ----------------------------------------------------- */

static uint64_t uabs64(int64_t v) { return v < 0 ? 0u - (uint64_t)v : (uint64_t)v; }
static int64_t min3_64(int64_t a, int64_t b, int64_t c) { return a < b ? (a < c ? a : c) : (b < c ? b : c); }
static int64_t max3_64(int64_t a, int64_t b, int64_t c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

/* The vertex depths plus the offset 2^13 inside [0, FXR_Z14_FAR]: planes
   within 2^12 units of them never need the depth clamp (the small path,
   the general path's multi-row calls). */
static int depth_inside(const fxr_rvert *v0, const fxr_rvert *v1, const fxr_rvert *v2, int64_t zoff)
{
    return min3_64(v0->z14, v1->z14, v2->z14) + zoff >= (1 << 13) &&
           max3_64(v0->z14, v1->z14, v2->z14) + zoff <= FXR_Z14_FAR - (1 << 13);
}

/* The colour channel maxima of the framebuffer (REPLACE's white), Q.8. */
static void white_of(int fmt, int32_t *w)
{
    int is565 = fmt == FXR_FMT_RGB565 || fmt == FXR_FMT_RGB565_BE;
    w[0] = (is565 ? 31 : 255) << 8;
    w[1] = (is565 ? 63 : 255) << 8;
    w[2] = (is565 ? 31 : 255) << 8;
}

/* GL's level for the texel-per-pixel derivatives (level-0 Q16.16): rho =
   max(sqrt(ux^2 + vx^2), sqrt(uy^2 + vy^2)), GL's scale factor itself
   (3.8.8; llvmpipe computes the same), compared as rho^2 in Q32.32. */
static int level_of(const fxr_texture *t, int64_t ux, int64_t vx, int64_t uy, int64_t vy)
{
    if (t->nlevels <= 1)
        return 0;
    /* saturated at 2^31 (a derivative that large is far past the last
       level anyway): each square below 2^62, each sum below 2^63 */
    uint64_t a = uabs64(ux), b = uabs64(vx), c = uabs64(uy), d = uabs64(vy);
    const uint64_t cap = (uint64_t)1 << 31;
    if (a > cap) a = cap;
    if (b > cap) b = cap;
    if (c > cap) c = cap;
    if (d > cap) d = cap;
    uint64_t rx = fxr_umul64((uint32_t)a, (uint32_t)a) + fxr_umul64((uint32_t)b, (uint32_t)b);
    uint64_t ry = fxr_umul64((uint32_t)c, (uint32_t)c) + fxr_umul64((uint32_t)d, (uint32_t)d);
    return fxr_tex_level_of_rho2(rx > ry ? rx : ry, t->nlevels);
}

/* Whether level coordinates within [ulo, uhi] x [vlo, vhi] (Q16.16) stay
   inside the level with `margin` to spare, the filter's footprint
   included (bilinear: from - 1/2 to + 1/2 texel): clamp-to-edge does
   nothing there.  (Repeat needs no test: the mask loops take any values.) */
static int tex_inside(const fxr_texture *t, const tex_lv *L, int64_t ulo, int64_t uhi, int64_t vlo, int64_t vhi, int64_t margin)
{
    if (t->wrap_s != FXR_TEX_CLAMP || t->wrap_t != FXR_TEX_CLAMP)
        return 0;
    int64_t f = t->filter == FXR_TEX_LINEAR ? 32768 + margin : margin;
    return ulo - f >= 0 && vlo - f >= 0 && uhi + f < ((int64_t)L->w << 16) - (t->filter == FXR_TEX_LINEAR ? 0 : 0) &&
           vhi + f < ((int64_t)L->h << 16);
}

/* Whether texture coordinates with a range of `range` (Q16.16 texels of
   the level) need perspective correction: range (w_max / w_min - 1) / 4 >
   MAX_ERROR / 256 texel, as 32 x 32 -> 64-bit products. */
static int tex_persp(int32_t wlo, int32_t whi, uint32_t range)
{
    if (wlo < 1) wlo = 1;
    if (whi <= wlo || range == 0)
        return 0;
    return fxr_umul64((uint32_t)whi - (uint32_t)wlo, range) >
           fxr_umul64((uint32_t)FXR_TEX_PERSPECTIVE_MAX_ERROR << 10, (uint32_t)wlo);
}

/* ---- small triangles ---------------------------------------------------- */

/* The set-up of raster_fast.c (fxr_fast_begin / bary / plane / spans: the
   same coverage and 32-bit planes as the untextured fast path).  -1: not
   for this path (the general one draws it). */
static int32_t tex_small(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_tex_state *ts,
                         const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, int32_t zoff)
{
    const fxr_rvert *rv[3] = { a, b, c };
    fxr_vrec vr[3];
    for (int k = 0; k < 3; k++) {
        if (rv[k]->z14 < 0 || rv[k]->z14 > FXR_Z14_FAR)
            return -1;
        vr[k].x = rv[k]->x; vr[k].y = rv[k]->y; vr[k].w = rv[k]->w;
        vr[k].zf = (uint32_t)rv[k]->z14;
        vr[k].c[0] = vr[k].c[1] = vr[k].c[2] = 0;
        vr[k].tag = 0;
    }
    fxr_fast_tri T;
    int go = fxr_fast_begin(&T, fb, frame_h, &vr[0], &vr[1], &vr[2]);
    if (go <= 0)
        return go;
    if (fxr_fast_beside(T.xl, T.xh, fb, frame_w))
        return 0;
    const fxr_rvert *v0 = rv[T.v[0] - vr], *v1 = rv[T.v[1] - vr], *v2 = rv[T.v[2] - vr];
    /* depth with the offset well inside the range (else the general path clamps) */
    if (!depth_inside(v0, v1, v2, zoff))
        return -1;
    const fxr_texture *tex = ts->tex;
    int fmt = fb->format;
    int replace = ts->env == FXR_TEX_REPLACE;
    int32_t wlo = v0->w, whi = v0->w;
    if (v1->w < wlo) wlo = v1->w;
    if (v1->w > whi) whi = v1->w;
    if (v2->w < wlo) wlo = v2->w;
    if (v2->w > whi) whi = v2->w;
    /* Gouraud colours: the untextured policy (raster_internal.h) */
    if (!replace && !ts->flat && whi != wlo) {
        int64_t range = 0;
        for (int k = 0; k < 3; k++) {
            int64_t rg = fxr_range3(v0->v[k], v1->v[k], v2->v[k]);
            if (rg > range) range = rg;
        }
        if (fxr_persp_colour(wlo, whi, whi, range))
            return -1;
    }
    int uvi = ts->nvary;
    int32_t u0 = v0->v[uvi], u1 = v1->v[uvi], u2 = v2->v[uvi], w0 = v0->v[uvi + 1], w1 = v1->v[uvi + 1], w2 = v2->v[uvi + 1];
    if (fxr_range3(u0, u1, u2) >= ((int64_t)1 << 30) || fxr_range3(w0, w1, w2) >= ((int64_t)1 << 30))
        return -1;
    fxr_fast_bary(&T);

    tex_rows R;
    uint32_t *pc = R.c, *pgx = R.gx, *pgy = R.gy;
    R.nq = 6;
    if (!fxr_fast_plane(&T, 30, v0->z14, v1->z14, v2->z14, &pc[QZ], &pgx[QZ], &pgy[QZ]))
        return -1;
    R.leq = ts->depth_func == FXR_DEPTH_LEQUAL;
    pc[QZ] += (uint32_t)zoff + (1u << 13) - (uint32_t)R.leq * (1u << 14);
    if (replace) {
        int32_t w[3];
        white_of(fmt, w);
        for (int k = 0; k < 3; k++) {
            pc[QC + k] = (uint32_t)w[k];
            pgx[QC + k] = pgy[QC + k] = 0;
        }
    } else {
        for (int k = 0; k < 3; k++)
            if (!fxr_fast_plane(&T, 24, (v0->v[k] - 32768) >> 8, (v1->v[k] - 32768) >> 8, (v2->v[k] - 32768) >> 8, &pc[QC + k], &pgx[QC + k],
                                &pgy[QC + k]))
                return -1;
    }
    /* texture coordinates: level-0 gradients choose the level; its planes
       come from the vertex values at that level */
    int level = 0;
    if (tex->nlevels > 1) {
        if (!fxr_fast_plane(&T, 30, u0, u1, u2, &pc[4], &pgx[4], &pgy[4]) ||
            !fxr_fast_plane(&T, 30, w0, w1, w2, &pc[5], &pgx[5], &pgy[5]))
            return -1;
        level = level_of(tex, (int32_t)pgx[4], (int32_t)pgx[5], (int32_t)pgy[4], (int32_t)pgy[5]);
        u0 >>= level; u1 >>= level; u2 >>= level;
        w0 >>= level; w1 >>= level; w2 >>= level;
    }
    if (FXR_PERSPECTIVE && whi != wlo && (tex_persp(wlo, whi, (uint32_t)fxr_range3(u0, u1, u2)) ||
                                          tex_persp(wlo, whi, (uint32_t)fxr_range3(w0, w1, w2))))
        return -1;
    if (!fxr_fast_plane(&T, 30, u0, u1, u2, &pc[4], &pgx[4], &pgy[4]) ||
        !fxr_fast_plane(&T, 30, w0, w1, w2, &pc[5], &pgx[5], &pgy[5]))
        return -1;

    fxr_fast_spans(&T, fb, frame_w);
    R.l = T.span;
    R.r = T.span + FXR_FAST_MAX_ROWS;
    R.nrows = T.nrows;
    R.g2u = R.g2v = 0;
    R.stride = fb->stride;
    R.width = fb->width;
    R.fy = T.j0;
    {
        /* the planes' values at covered pixels are within the vertices'
           range up to 1.5 + (1/2 + 2^-3) 33 units (raster_fast.c): 64 */
        int32_t ul = u0 < u1 ? u0 : u1, uh = u0 < u1 ? u1 : u0, vl = w0 < w1 ? w0 : w1, vh = w0 < w1 ? w1 : w0;
        if (u2 < ul) ul = u2;
        if (u2 > uh) uh = u2;
        if (w2 < vl) vl = w2;
        if (w2 > vh) vh = w2;
        tex_lv L0;
        lv_set(&L0, tex, level);
        R.inside = tex_inside(tex, &L0, ul, uh, vl, vh, 64);
    }
    R.zclamp = 0;
    R.fmt = fmt;
    R.ts = ts;
    R.tex = tex;
    lv_set(&R.lv, tex, level);
    R.crow = (uint8_t *)fb->color + (size_t)(T.j0 - fb->y0) * (size_t)fb->stride;
    R.drow = FXR_ENABLE_DEPTH && ts->depth_test && fb->depth ? fb->depth + (size_t)(T.j0 - fb->y0) * (size_t)fb->width : NULL;
    return (int32_t)pick_loop(&R)(&R);
}

/* ---- the general path --------------------------------------------------- */

typedef struct {
    int64_t base, gx, gy;   /* value at vertex 0; per pixel */
} plane64;

static int64_t grad64(int64_t d1, int64_t d2, int64_t m1, int64_t m2, int64_t area, int64_t lim)
{
    int64_t g = fxr_div64_round((d1 * m2 - d2 * m1) * (1 << S), area);
    return g > lim ? lim : g < -lim ? -lim : g;
}

static void plane64_setup(plane64 *p, int64_t a0, int64_t a1, int64_t a2, const fxr_rvert *v0, const fxr_rvert *v1,
                          const fxr_rvert *v2, int64_t area, int64_t lim)
{
    int64_t x10 = (int64_t)v1->x - v0->x, y10 = (int64_t)v1->y - v0->y;
    int64_t x20 = (int64_t)v2->x - v0->x, y20 = (int64_t)v2->y - v0->y;
    p->base = a0;
    p->gx = grad64(a1 - a0, a2 - a0, y10, y20, area, lim);
    p->gy = grad64(a2 - a0, a1 - a0, x20, x10, area, lim);
}

static inline int64_t plane64_at(const plane64 *p, const fxr_rvert *v0, int32_t i, int32_t j)
{
    int64_t dx = (int64_t)i * (1 << S) + HALF - v0->x;
    int64_t dy = (int64_t)j * (1 << S) + HALF - v0->y;
    return p->base + ((dx * p->gx + dy * p->gy) >> S);
}

/* round(x / d) for d = 1..128 (|x| < 2^38): a shift for a power of two (the
   segments inside a span), else one 2^24 reciprocal (a span's last one). */
static inline int64_t div_small(int64_t x, int32_t d)
{
    if ((d & (d - 1)) == 0) {
        int sh = 31 - fxr_clz32((uint32_t)d);
        return sh ? (x + ((int64_t)1 << (sh - 1))) >> sh : x;
    }
    int64_t r = (int64_t)(((1u << 24) + (uint32_t)d / 2u) / (uint32_t)d);
    return (x * r + ((int64_t)1 << 23)) >> 24;
}

/* Perspective-correct barycentrics (raster_tri.c's scheme, with a 31-bit
   reciprocal): q_i = w_min / w_i (Q0.30); the window-linear planes
   U = l1 q1, V = l2 q2, Q = sum l_i q_i give b1 = U / Q, b2 = V / Q
   (Q0.30), and every attribute is a0 + b1 d1 + b2 d2. */
typedef struct {
    plane64 pu, pv, pq;
    int64_t a0[NQ], d1[NQ], d2[NQ];
    int na;
} persp64;

/* At pixel centres of the triangle the barycentrics are clamped to it (a
   centre on an edge: rounding); outside_ok (the helper pixels of a 2x2
   quad) extrapolates them, as GL's derivatives do. */
static void persp_eval_x(const persp64 *P, const fxr_rvert *v0, int32_t i, int32_t j, int64_t *out, int outside_ok)
{
    int64_t U = plane64_at(&P->pu, v0, i, j), V = plane64_at(&P->pv, v0, i, j), Q = plane64_at(&P->pq, v0, i, j);
    if (Q < 1) Q = 1;
    if (!outside_ok) {
        if (U < 0) U = 0;
        if (V < 0) V = 0;
        if (U > Q) U = Q;
        if (V > Q - U) V = Q - U;
    } else {
        /* extrapolated barycentrics within +-2 (the quad is next to the triangle) */
        int64_t lim = 2 * Q;
        U = U < -lim ? -lim : U > lim ? lim : U;
        V = V < -lim ? -lim : V > lim ? lim : V;
    }
    if (Q > INT32_MAX) { U >>= 1; V >>= 1; Q >>= 1; }
    /* Q = m 2^-s with m in [2^30, 2^31): b = U 2^30 / Q = U R 2^(s - 31), R ~ 2^61 / m */
    int32_t s = fxr_clz32((uint32_t)Q) - 1;
    uint32_t R = fxr_recip31((uint32_t)Q << s);
    uint64_t au = (uint64_t)(U < 0 ? -U : U), av = (uint64_t)(V < 0 ? -V : V);
    int64_t b1 = (int64_t)((fxr_umul64((uint32_t)(au >> 1), R) >> (30 - s)));
    int64_t b2 = (int64_t)((fxr_umul64((uint32_t)(av >> 1), R) >> (30 - s)));
    if (!outside_ok) {
        b1 = (int64_t)((fxr_umul64((uint32_t)U, R) >> (31 - s)));
        b2 = (int64_t)((fxr_umul64((uint32_t)V, R) >> (31 - s)));
    } else {
        if (U < 0) b1 = -b1;
        if (V < 0) b2 = -b2;
    }
    for (int k = 0; k < P->na; k++)
        out[k] = P->a0[k] + ((b1 * P->d1[k] + b2 * P->d2[k]) >> 30);
}

static void persp_eval(const persp64 *P, const fxr_rvert *v0, int32_t i, int32_t j, int64_t *out)
{
    persp_eval_x(P, v0, i, j, out, 0);
}

/* floor((n0 d0 + n1 d1) / 2^30) exactly (n Q0.30 below 2^63, |d| < 2^33:
   differences of 32-bit values), saturated at +-2^40 (level_of saturates
   at 2^31 anyway): n = h 2^30 + l with 0 <= l < 2^30, each l d split
   again into its floor and remainder. */
/* the number of significant bits of v (0 for 0) */
static int bits64(uint64_t v) { return v ? 64 - fxr_clz64(v) : 0; }

static int64_t q30_dot_sat(int64_t n0, int64_t d0, int64_t n1, int64_t d1)
{
    const int64_t sat = (int64_t)1 << 40, mask = ((int64_t)1 << 30) - 1;
    int64_t h0 = n0 >> 30, h1 = n1 >> 30, l0 = n0 & mask, l1 = n1 & mask;
    uint64_t a0 = uabs64(h0), a1 = uabs64(h1), b0 = uabs64(d0), b1 = uabs64(d1);
    if (bits64(a0) + bits64(b0) > 61 || bits64(a1) + bits64(b1) > 61)
        return sat;
    int64_t p0 = l0 * d0, p1 = l1 * d1;
    int64_t t0 = p0 >> 30, t1 = p1 >> 30;
    int64_t r = h0 * d0 + h1 * d1 + t0 + t1 + (((p0 - t0 * ((int64_t)1 << 30)) + (p1 - t1 * ((int64_t)1 << 30))) >> 30);
    return r > sat ? sat : r < -sat ? -sat : r;
}

/* The level GL uses for pixel (x, y) of a mipmapped perspective triangle:
   the scale factor of the 2x2 pixel quad holding it, from the differences
   of u, v across the quad (its even corner to its right and lower
   neighbours), as GL's implementations take their derivatives.  U, V and
   Q are planes, so each difference is exact from one evaluation:
   b1(x + 1) - b1(x) = (Ux Q - U Qx) / (Q (Q + Qx)), and u = a0 + b1 d1 +
   b2 d2 (the barycentrics extrapolated beyond the triangle's edges, as
   GL's helper pixels are). */
static int quad_level(const persp64 *P, const fxr_texture *t, const fxr_rvert *v0, int iu, int32_t x, int32_t y)
{
    int32_t qx = x & ~1, qy = y & ~1;
    int64_t U = plane64_at(&P->pu, v0, qx, qy), V = plane64_at(&P->pv, v0, qx, qy), Q = plane64_at(&P->pq, v0, qx, qy);
    int64_t d[2][2];   /* [x / y][u / v] in level-0 Q16.16 texels */
    for (int a = 0; a < 2; a++) {
        int64_t gu = a ? P->pu.gy : P->pu.gx, gv = a ? P->pv.gy : P->pv.gx, gq = a ? P->pq.gy : P->pq.gx;
        int64_t q1 = Q + gq;
        /* at or past the eye: the last level */
        if (Q < 1 || q1 < 1 || Q > (int64_t)UINT32_MAX || q1 > (int64_t)UINT32_MAX) {
            d[a][0] = d[a][1] = (int64_t)1 << 40;
            continue;
        }
        /* gu Q - U gq with each product below 2^62: gu, gv, U, V shifted
           right by sc when they are larger (steep barycentrics of a sliver;
           the lost bits are below the result's Q0.30 precision) */
        int32_t sc = 0, bq = bits64((uint64_t)Q), bg = bits64(uabs64(gq)), need;
        need = bits64(uabs64(gu)) + bq - 62; if (need > sc) sc = need;
        need = bits64(uabs64(gv)) + bq - 62; if (need > sc) sc = need;
        need = bits64(uabs64(U)) + bg - 62; if (need > sc) sc = need;
        need = bits64(uabs64(V)) + bg - 62; if (need > sc) sc = need;
        if (sc > 24) {
            d[a][0] = d[a][1] = (int64_t)1 << 40;
            continue;
        }
        gu >>= sc; gv >>= sc;
        int64_t Us = U >> sc, Vs = V >> sc;
        /* den = Q q1 = m 2^(32 - s), m in [2^30, 2^31): n / den in Q0.30 is
           n R 2^(s - 63) with R ~ 2^61 / m (s = -1 when den >= 2^63) */
        uint64_t den = (uint64_t)Q * (uint64_t)q1;
        int32_t sd = fxr_clz64(den) - 1;
        uint32_t R = fxr_recip31(sd < 0 ? (uint32_t)(den >> 33) : (uint32_t)((den << sd) >> 32));
        int64_t n[2] = { gu * Q - Us * gq, gv * Q - Vs * gq };
        for (int k = 0; k < 2; k++) {
            uint64_t an = uabs64(n[k]);
            int32_t e = an >> 32 ? 32 - fxr_clz32((uint32_t)(an >> 32)) : 0;
            int32_t sh = 63 - sd - e - sc;
            uint64_t r = fxr_umul64((uint32_t)(an >> e), R);
            r = sh >= 64 ? 0 : sh >= 0 ? r >> sh : (r >> (63 + sh)) ? (uint64_t)1 << 62 : r << -sh;
            n[k] = n[k] < 0 ? -(int64_t)r : (int64_t)r;
        }
        d[a][0] = q30_dot_sat(n[0], P->d1[iu], n[1], P->d2[iu]);
        d[a][1] = q30_dot_sat(n[0], P->d1[iu + 1], n[1], P->d2[iu + 1]);
    }
    return level_of(t, d[0][0], d[0][1], d[1][0], d[1][1]);
}

static uint32_t tex_general(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_tex_state *ts,
                            const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, int64_t zoff)
{
    fxr_tri_frame F;
    if (!fxr_tri_frame_set(&F, fb, frame_w, frame_h, a, b, c))
        return 0;
    const fxr_rvert *v0 = F.v0, *v1 = F.v1, *v2 = F.v2;
    const int64_t area = F.area;
    const int32_t jmid = F.jmid, j0 = F.j0, j1 = F.j1, xmax = F.xmax;
    const fxr_texture *tex = ts->tex;
    int fmt = fb->format;
    int replace = ts->env == FXR_TEX_REPLACE;
    int frag = ts->frag && !replace;
    int nv = frag ? 6 : 3;          /* colour / varyings before u, v */
    int uvi = ts->nvary;            /* where u, v are in the vertices */
    int nq = 1 + nv + 2, na = nq - 1;

    /* attribute values at the vertices: colour (no half) or varyings, u, v */
    int64_t A[3][NQ];
    const fxr_rvert *vs[3] = { v0, v1, v2 };
    int32_t white[3];
    white_of(fmt, white);
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < nv; k++)
            A[i][k] = replace ? white[k] : frag ? vs[i]->v[k] : ((int64_t)vs[i]->v[k] - 32768) >> 8;
        A[i][nv] = vs[i]->v[uvi];
        A[i][nv + 1] = vs[i]->v[uvi + 1];
    }
    int64_t lim, e;   /* e: the larger side of the bounding box, subpixels */
    {
        int32_t xl = v0->x, xh = v0->x, yl = v0->y, yh = v2->y;
        if (v1->x < xl) xl = v1->x;
        if (v1->x > xh) xh = v1->x;
        if (v2->x < xl) xl = v2->x;
        if (v2->x > xh) xh = v2->x;
        e = (int64_t)xh - xl > (int64_t)yh - yl ? (int64_t)xh - xl : (int64_t)yh - yl;
        lim = (int64_t)fxr_udiv64((uint64_t)1 << 61, (uint64_t)(e + 2 * (1 << S)));
    }
    plane64 pz, pl[NQ];
    plane64_setup(&pz, v0->z14, v1->z14, v2->z14, v0, v1, v2, area, lim);
    int32_t wlo = v0->w, whi = v0->w;
    if (v1->w < wlo) wlo = v1->w;
    if (v1->w > whi) whi = v1->w;
    if (v2->w < wlo) wlo = v2->w;
    if (v2->w > whi) whi = v2->w;

    /* level (affine: from the planes) and the perspective decision */
    plane64_setup(&pl[nv], A[0][nv], A[1][nv], A[2][nv], v0, v1, v2, area, lim);
    plane64_setup(&pl[nv + 1], A[0][nv + 1], A[1][nv + 1], A[2][nv + 1], v0, v1, v2, area, lim);
    int level = level_of(tex, pl[nv].gx, pl[nv + 1].gx, pl[nv].gy, pl[nv + 1].gy);
    int64_t ru = fxr_range3(A[0][nv], A[1][nv], A[2][nv]) >> level;
    int64_t rv = fxr_range3(A[0][nv + 1], A[1][nv + 1], A[2][nv + 1]) >> level;
    int use_persp = 0;
    if (FXR_PERSPECTIVE && whi != wlo) {
        uint32_t rmax = (uint32_t)(ru > rv ? (ru > INT32_MAX ? INT32_MAX : ru) : (rv > INT32_MAX ? INT32_MAX : rv));
        use_persp = tex_persp(wlo, whi, rmax);
        if (!use_persp && !replace && !ts->flat && !frag) {
            int64_t range = 0;
            for (int k = 0; k < 3; k++) {
                int64_t rg = fxr_range3(A[0][k], A[1][k], A[2][k]) << 8;   /* Q.8 -> the policy's Q.16 */
                if (rg > range) range = rg;
            }
            use_persp = fxr_persp_colour(wlo, whi, whi, range);
        }
        if (!use_persp && frag)
            use_persp = fxr_persp_vary(wlo, whi, whi);
    }
    persp64 P;
    int32_t seg_log;
    if (use_persp) {
        int64_t wmin = wlo < 1 ? 1 : wlo;
        int64_t q[3];
        for (int i = 0; i < 3; i++)
            q[i] = fxr_div64_round(wmin << 30, vs[i]->w > 0 ? vs[i]->w : 1);
        plane64_setup(&P.pu, 0, q[1], 0, v0, v1, v2, area, lim);
        plane64_setup(&P.pv, 0, 0, q[2], v0, v1, v2, area, lim);
        plane64_setup(&P.pq, q[0], q[1], q[2], v0, v1, v2, area, lim);
        P.na = na;
        for (int k = 0; k < na; k++) {
            P.a0[k] = A[0][k];
            P.d1[k] = A[1][k] - A[0][k];
            P.d2[k] = A[2][k] - A[0][k];
        }
        /* segment length: the quadratic through exact values at the ends and
           the middle is off by at most |f'''| (L/2)^3 / (9 sqrt 3) <= D eps^2
           L^3 / 20.8 texels, with eps = |Qx| / Q_min the relative change of q
           per pixel and D = max |du/dx| <= (|d1| (|Ux| + |Qx|) + |d2| (|Vx| +
           |Qx|)) / Q_min (f = (a + b t) / (1 + eps t): |f'''| <= 6 D eps^2);
           the largest power of two within the bound, up to 2^TEX_MAX_SEG_LOG
           (exponents by bit length: conservative).  The loops step the
           quadratic with its second difference rounded to a unit: that moves
           a segment's last pixel by up to L^2/4 + L/2 units (72 at L = 16,
           272 at 32, 2^-16 texel each); a 32-pixel segment is taken only
           where L^3 is within half the bound (one more bit) and MAX_ERROR >=
           2, so the sum stays within MAX_ERROR / 256 + 2^-10 texel, the
           bound host_tests checks; and only for one-level textures. */
        int64_t qmin = q[0] < q[1] ? q[0] : q[1];
        if (q[2] < qmin) qmin = q[2];
        if (qmin < 1) qmin = 1;
        uint64_t qx = uabs64(P.pq.gx), ux = uabs64(P.pu.gx) + qx, vx = uabs64(P.pv.gx) + qx;
        if (qx == 0) {
            seg_log = TEX_MAX_SEG_LOG;
        } else {
            /* L^3 <= 16 E' Q_min^3 / (D Q_min Qx^2), E' = MAX_ERROR 2^8
               (Q16.16 texels), in the software float (xmath.h) */
            fxr_xf nd, t1, t2, den, num, r;
            fxr_xf_set(&nd, 0, 0);
            for (int k = nv; k < nv + 2; k++) {
                fxr_xf a1, a2, b1, b2;
                fxr_xf_set(&a1, (int64_t)(uabs64(P.d1[k]) >> level), 0);
                fxr_xf_set(&b1, (int64_t)ux, 0);
                fxr_xf_set(&a2, (int64_t)(uabs64(P.d2[k]) >> level), 0);
                fxr_xf_set(&b2, (int64_t)vx, 0);
                fxr_xf_mul(&t1, &a1, &b1);
                fxr_xf_madd(&t1, &a2, &b2);
                if (fxr_xf_log2(&t1) > fxr_xf_log2(&nd) || (fxr_xf_log2(&t1) == fxr_xf_log2(&nd) && t1.m > nd.m)) {
                    nd.m = t1.m;
                    nd.e = t1.e;
                }
            }
            fxr_xf_set(&t1, (int64_t)qx, 0);
            fxr_xf_mul(&den, &nd, &t1);
            fxr_xf_mul(&den, &den, &t1);
            fxr_xf_set(&t2, qmin, 0);
            fxr_xf_set(&num, (int64_t)FXR_TEX_PERSPECTIVE_MAX_ERROR << 12, 0);   /* 16 E' */
            fxr_xf_mul(&num, &num, &t2);
            fxr_xf_mul(&num, &num, &t2);
            fxr_xf_mul(&num, &num, &t2);
            if (den.m == 0) {
                seg_log = TEX_MAX_SEG_LOG;
            } else {
                fxr_xf_div(&r, &num, &den);
                int32_t lr = r.m == 0 ? -1 : fxr_xf_log2(&r);      /* R >= 2^lr */
                seg_log = lr < 0 ? 0 : lr / 3;
                if (seg_log >= 5 && (lr < 16 || FXR_TEX_PERSPECTIVE_MAX_ERROR < 2))
                    seg_log = 4;
            }
        }
        if (seg_log > TEX_MAX_SEG_LOG) seg_log = TEX_MAX_SEG_LOG;
        /* mipmapped: at most 16 (a segment takes one level where its first
           and last quads agree, which longer segments assume more often
           than GL's per-quad lambda allows: host_tests' level test with
           MAX_ERROR 256 found a quad 0.045 past a level boundary at 32) */
        if (tex->nlevels > 1 && seg_log > 4) seg_log = 4;
    } else {
        for (int k = 0; k < nv; k++)
            plane64_setup(&pl[k], A[0][k], A[1][k], A[2][k], v0, v1, v2, area, lim);
        seg_log = TEX_AFFINE_SEG_LOG;
        /* Level 0 with 32-bit gradients: the 32-bit steps do not drift at
           all (plane64_at(x + L) = plane64_at(x) + L gx exactly, and the
           loops step mod 2^32), so a whole span is one segment: the same
           values at every pixel, one loop call instead of one per 64
           pixels.  (A level > 0 steps gx >> level: there the segments
           bound the drift.) */
        int exact = level == 0 && pz.gx >= INT32_MIN && pz.gx <= INT32_MAX;
        for (int k = 0; k < na; k++)
            exact = exact && pl[k].gx >= INT32_MIN && pl[k].gx <= INT32_MAX;
        if (exact)
            seg_log = 30;
    }
    int32_t seg = 1 << seg_log;

    tex_rows R;
    fxr_fast_px sl[1], sr[1];
    R.l = sl;
    R.r = sr;
    R.nq = nq;
    R.nrows = 1;
    R.stride = fb->stride;
    R.width = fb->width;
    R.leq = ts->depth_func == FXR_DEPTH_LEQUAL;
    R.fmt = fmt;
    R.ts = ts;
    R.tex = tex;
    for (int q = 0; q < nq; q++)
        R.gy[q] = 0;
    int cur_level = -1, cur_quad = -1;
    R.inside = 0;
    tex_loop loop = 0;
    int depth = FXR_ENABLE_DEPTH && ts->depth_test && fb->depth;
    uint32_t zbias = (1u << 13) - (uint32_t)R.leq * (1u << 14);

    fxr_edge longe, shorte;
    int long_left = area > 0;
    fxr_edge_init64(&longe, v0->x, v0->y, v2->x, v2->y, j0);
    int upper = j0 < jmid;
    if (upper)
        fxr_edge_init64(&shorte, v0->x, v0->y, v1->x, v1->y, j0);
    else
        fxr_edge_init64(&shorte, v1->x, v1->y, v2->x, v2->y, j0);
    uint32_t drawn = 0;

    /* Affine at level 0 (whole-span segments) with the depth 2^13 inside
       [0, FXR_Z14_FAR] at the vertices: the values every row's call would
       start from are plane64_at(x, j) = C + gx x + gy j exactly (the
       offset from vertex 0 is a whole number of pixels), so mod 2^32 they
       are the 32-bit planes c + gx x + gy j of a multi-row call.  A plane
       is off the exact interpolation by its gradients' rounding, at most
       half a unit per pixel from vertex 0 in x and y plus one: below 2^12
       units for a bounding box below 4000 pixels, so no pixel needs the
       depth clamp.  Up to
       TEX_ROWS rows then go to the loop in one call instead of one call
       (and six plane evaluations) per row: the same values at every pixel
       (host_tests/test_texture.c draws the same triangles in one-row
       bands). */
    const int64_t ext_px = (e >> S) + 1;
    const int rows_mode = seg_log == 30 && ext_px < 4000 && depth_inside(v0, v1, v2, zoff);
    if (rows_mode) {
        enum { TEX_ROWS = 32 };
        fxr_fast_px ml[TEX_ROWS], mr[TEX_ROWS];
        R.l = ml;
        R.r = mr;
        R.zclamp = 0;
        R.gx[QZ] = (uint32_t)pz.gx;
        R.gy[QZ] = (uint32_t)pz.gy;
        for (int k = 0; k < na; k++) {
            R.gx[1 + k] = (uint32_t)pl[k].gx;
            R.gy[1 + k] = (uint32_t)pl[k].gy;
        }
        lv_set(&R.lv, tex, 0);
        R.g2u = R.g2v = 0;
        /* clamp-to-edge inside the texture everywhere (margin: the planes'
           64-bit rounding, half a unit per pixel from vertex 0) */
        R.inside = tex_inside(tex, &R.lv, min3_64(A[0][nv], A[1][nv], A[2][nv]), max3_64(A[0][nv], A[1][nv], A[2][nv]),
                              min3_64(A[0][nv + 1], A[1][nv + 1], A[2][nv + 1]), max3_64(A[0][nv + 1], A[1][nv + 1], A[2][nv + 1]),
                              64 + 2 * ext_px + 2);
        loop = pick_loop(&R);
        for (int32_t j = j0; j < j1;) {
            int32_t n = 0, jf = j;
            for (; j < j1 && n < TEX_ROWS; j++, n++) {
                if (upper && j == jmid) {
                    fxr_edge_init64(&shorte, v1->x, v1->y, v2->x, v2->y, j);
                    upper = 0;
                }
                int32_t il = long_left ? longe.i : shorte.i;
                int32_t ir = long_left ? shorte.i : longe.i;
                ml[n] = (fxr_fast_px)(il < 0 ? 0 : il);
                mr[n] = (fxr_fast_px)(ir > xmax ? xmax : ir);
                fxr_edge_step(&longe);
                fxr_edge_step(&shorte);
            }
            R.nrows = n;
            R.fy = jf;
            R.crow = (uint8_t *)fb->color + (size_t)(jf - fb->y0) * (size_t)fb->stride;
            R.drow = depth ? fb->depth + (size_t)(jf - fb->y0) * (size_t)fb->width : NULL;
            R.c[QZ] = (uint32_t)(plane64_at(&pz, v0, 0, jf) + zoff) + zbias;
            for (int k = 0; k < na; k++)
                R.c[1 + k] = (uint32_t)plane64_at(&pl[k], v0, 0, jf);
            drawn += loop(&R);
        }
        return drawn;
    }

    int64_t va[NQ], vb[NQ], vm[NQ], sv[NQ], sg[NQ], q2[NQ];
    for (int32_t j = j0; j < j1; j++) {
        if (upper && j == jmid) {
            fxr_edge_init64(&shorte, v1->x, v1->y, v2->x, v2->y, j);
            upper = 0;
        }
        int32_t il = long_left ? longe.i : shorte.i;
        int32_t ir = long_left ? shorte.i : longe.i;
        if (il < 0) il = 0;
        if (ir > xmax) ir = xmax;
        R.crow = (uint8_t *)fb->color + (size_t)(j - fb->y0) * (size_t)fb->stride;
        R.drow = depth ? fb->depth + (size_t)(j - fb->y0) * (size_t)fb->width : NULL;
        R.fy = j;
        int have_a = 0;
        for (int32_t x = il; x < ir;) {
            int32_t L = ir - x < seg ? ir - x : seg;
            /* a span's last segment at most 16 pixels (its nodes 0, m, 2m
               with m <= 7: div_small's divisors up to 98) */
            if (use_persp && L < seg && L > 16)
                L = 16;
            int64_t zs = plane64_at(&pz, v0, x, j) + zoff;
            int64_t ze = zs + pz.gx * (L - 1);
            int zclamp = zs < 0 || zs > FXR_Z14_FAR || ze < 0 || ze > FXR_Z14_FAR;
            int lvl = level;
            if (use_persp) {
                /* exact values at the nodes 0, m, 2m (2m: the next segment's
                   first pixel, or the span's last or last but one); u and v
                   the quadratic through them (forward differences: step
                   alpha + beta, its change 2 beta), the others the chord */
                int32_t n = x + L < ir ? L : L - 1;
                if (!have_a)
                    persp_eval(&P, v0, x, j, va);
                if (n == 0) {
                    for (int k = 0; k < na; k++)
                        sg[k] = q2[k] = 0;
                } else if (n == 1) {
                    persp_eval(&P, v0, x + 1, j, vb);
                    for (int k = 0; k < na; k++) {
                        sg[k] = vb[k] - va[k];
                        q2[k] = 0;
                    }
                } else {
                    int32_t m = n >> 1;
                    persp_eval(&P, v0, x + m, j, vm);
                    persp_eval(&P, v0, x + 2 * m, j, vb);
                    for (int k = 0; k < na; k++) {
                        if (k >= nv) {
                            int64_t d2 = vb[k] - 2 * vm[k] + va[k];
                            int64_t t2 = (4 * vm[k] - 3 * va[k] - vb[k]) * m + d2;   /* (alpha + beta) 2 m^2 */
                            sg[k] = div_small(t2, 2 * m * m);
                            q2[k] = div_small(d2, m * m);
                        } else {
                            sg[k] = div_small(vb[k] - va[k], 2 * m);
                            q2[k] = 0;
                        }
                    }
                }
                for (int k = 0; k < na; k++)
                    sv[k] = va[k];
                if (n == L && 2 * (n >> 1) == n && n >= 2) {
                    for (int k = 0; k < na; k++)
                        va[k] = vb[k];
                    have_a = 1;
                } else {
                    have_a = 0;
                }
            } else {
                for (int k = 0; k < na; k++) {
                    int64_t g = pl[k].gx;
                    sv[k] = plane64_at(&pl[k], v0, x, j);
                    sg[k] = g > INT32_MAX ? INT32_MAX : g < INT32_MIN ? INT32_MIN : g;
                    q2[k] = 0;
                }
            }
            int64_t gz = pz.gx > INT32_MAX ? INT32_MAX : pz.gx < INT32_MIN ? INT32_MIN : pz.gx;
            /* depth outside [0, FXR_Z14_FAR] (offsets, faces clipped at the
               near/far planes): clamped fragment by fragment; stepped in 32
               bits while the segment's values stay within +-2^30 */
            int huge = zs < -((int64_t)1 << 30) || zs > ((int64_t)1 << 30) || ze < -((int64_t)1 << 30) ||
                       ze > ((int64_t)1 << 30);
            R.gx[QZ] = (uint32_t)(int32_t)gz;
            R.c[QZ] = (uint32_t)zs + zbias - R.gx[QZ] * (uint32_t)x;
            R.zclamp = zclamp;
            /* sub-ranges of one level: the whole segment, or (perspective,
               mipmapped) the runs of quads GL gives the same level; the
               level at both ends equal means one run (along a row the
               scale factor of a plane is monotonic but where a derivative
               changes sign) */
            int32_t xa = x, xend = x + L;
            while (xa < xend) {
                int32_t xb = xend;
                if (use_persp && tex->nlevels > 1) {
                    int32_t qa = xa >> 1, qe = (xend - 1) >> 1;
                    lvl = quad_level(&P, tex, v0, nv, 2 * qa, j);
                    if (qe > qa && quad_level(&P, tex, v0, nv, 2 * qe, j) != lvl) {
                        /* level(lo) == lvl != level(hi): the first quad of another level */
                        int32_t lo = qa, hi = qe;
                        while (hi - lo > 1) {
                            int32_t mid = lo + ((hi - lo) >> 1);
                            if (quad_level(&P, tex, v0, nv, 2 * mid, j) == lvl) lo = mid;
                            else hi = mid;
                        }
                        xb = 2 * hi;
                    }
                }
                /* the values and steps at xa (t pixels into the segment) */
                int64_t t = xa - x, tt = (t * (t - 1)) >> 1;
                for (int k = 0; k < na; k++) {
                    int64_t v = sv[k], g = sg[k], g2 = q2[k];
                    if (t) {   /* (t = 0, the usual case: the segment's own values) */
                        v += sg[k] * t + q2[k] * tt;
                        g += q2[k] * t;
                    }
                    if (k >= nv) { v >>= lvl; g >>= lvl; g2 >>= lvl; }
                    g = g > INT32_MAX ? INT32_MAX : g < INT32_MIN ? INT32_MIN : g;
                    R.gx[1 + k] = (uint32_t)(int32_t)g;
                    R.c[1 + k] = (uint32_t)v - (uint32_t)(int32_t)g * (uint32_t)xa;
                    if (k == nv) R.g2u = (uint32_t)(int32_t)g2;
                    if (k == nv + 1) R.g2v = (uint32_t)(int32_t)g2;
                }
                int quad = (R.g2u | R.g2v) != 0;
                int inside = 0;
                if (lvl != cur_level) {
                    lv_set(&R.lv, tex, lvl);
                    cur_level = lvl;
                    loop = 0;
                }
                if (tex->wrap_s == FXR_TEX_CLAMP && tex->wrap_t == FXR_TEX_CLAMP) {
                    /* the values at both ends of the sub-range, and the
                       quadratic's bulge (at most |g2| n^2 / 8), with the
                       interpolation error bound as margin */
                    int64_t n1 = xb - xa - 1;
                    int64_t ua = (int32_t)R.c[nq - 2] + (int64_t)(int32_t)R.gx[nq - 2] * xa;
                    int64_t va_ = (int32_t)R.c[nq - 1] + (int64_t)(int32_t)R.gx[nq - 1] * xa;
                    int64_t ue = ua + (int64_t)(int32_t)R.gx[nq - 2] * n1 + (int64_t)(int32_t)R.g2u * ((n1 * (n1 - 1)) >> 1);
                    int64_t ve = va_ + (int64_t)(int32_t)R.gx[nq - 1] * n1 + (int64_t)(int32_t)R.g2v * ((n1 * (n1 - 1)) >> 1);
                    int64_t bu = uabs64((int32_t)R.g2u) * (uint64_t)(n1 * n1) / 8 + 1, bv = uabs64((int32_t)R.g2v) * (uint64_t)(n1 * n1) / 8 + 1;
                    int64_t margin = ((int64_t)FXR_TEX_PERSPECTIVE_MAX_ERROR << 8) + 256;
                    inside = tex_inside(tex, &R.lv, (ua < ue ? ua : ue) - bu, (ua < ue ? ue : ua) + bu, (va_ < ve ? va_ : ve) - bv,
                                        (va_ < ve ? ve : va_) + bv, margin);
                }
                if (!loop || zclamp || quad != cur_quad || inside != R.inside) {
                    R.inside = inside;
                    cur_quad = quad;
                    loop = pick_loop(&R);
                }
                if (zclamp && huge) {
                    /* one fragment at a time: the steps of u, v after each */
                    for (int32_t k = xa; k < xb; k++) {
                        int64_t zk = zs + pz.gx * (k - x);
                        zk = zk < -((int64_t)1 << 30) ? -((int64_t)1 << 30) : zk > ((int64_t)1 << 30) ? ((int64_t)1 << 30) : zk;
                        R.gx[QZ] = 0;
                        R.c[QZ] = (uint32_t)zk + zbias;
                        sl[0] = (fxr_fast_px)k;
                        sr[0] = (fxr_fast_px)(k + 1);
                        drawn += loop(&R);
                        /* value(k + 1) = c + g (k + 1) still; the step moves on by g2 */
                        R.c[nq - 2] -= R.g2u * (uint32_t)(k + 1);
                        R.gx[nq - 2] += R.g2u;
                        R.c[nq - 1] -= R.g2v * (uint32_t)(k + 1);
                        R.gx[nq - 1] += R.g2v;
                    }
                } else {
                    sl[0] = (fxr_fast_px)xa;
                    sr[0] = (fxr_fast_px)xb;
                    drawn += loop(&R);
                }
                xa = xb;
            }
            if (zclamp)
                loop = 0;
            x += L;
        }
        fxr_edge_step(&longe);
        fxr_edge_step(&shorte);
    }
    return drawn;
}

uint32_t fxr_tex_triangle(const fxr_framebuffer *fb, int32_t frame_w, int32_t frame_h, const fxr_tex_state *ts,
                          const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    int64_t zoff = 0;
    if (ts->offset_on)
        zoff = fxr_polygon_offset_z14(a, b, c, ts->offset_factor, ts->offset_units);
    if (!ts->frag || ts->env == FXR_TEX_REPLACE) {
        int32_t n = tex_small(fb, frame_w, frame_h, ts, a, b, c, (int32_t)zoff);
        if (n >= 0)
            return (uint32_t)n;
    }
    return tex_general(fb, frame_w, frame_h, ts, a, b, c, zoff);
}

#else
typedef int fxr_raster_tex_unused;
#endif
