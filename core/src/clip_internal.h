/* Helpers shared by the clip_*.c files (not part of the public API).
 *
 * Every cut point in fxr is "a + (b - a) * num / den" with 0 <= num <= den:
 * the parameter stays an exact fraction of two 64-bit integers (plane or
 * edge distances) until the one rounding that produces the coordinate.
 */
#ifndef FXR_CLIP_INTERNAL_H
#define FXR_CLIP_INTERNAL_H

#include "fxr/clip.h"

/* Significant bits of v (0 for 0). */
static inline int fxr_clip_bits64(uint64_t v)
{
    int n = 0;
    if (v >> 32) { n = 32; v >>= 32; }
    return v ? n + 32 - fxr_clz32((uint32_t)v) : n;
}

/* Shift num and den right together until den < 2^lim.  Both are truncated,
   so the ratio changes by a relative 2^-(lim-1) at most and num <= den is
   kept (floor is monotone). */
static inline void fxr_clip_reduce(uint64_t *num, uint64_t *den, int lim)
{
    int s = fxr_clip_bits64(*den) - lim;
    if (s > 0) { *num >>= s; *den >>= s; }
}

/* a + (b - a) * num / den rounded to nearest, for 0 <= num <= den, den > 0
   and |b - a| < 2^33.  The ends are returned exactly for num == 0 and
   num == den, and the result always lies between a and b (|(b-a) num'| <=
   |b-a| den').  den is reduced below 2^30 so (b - a) * num fits 63 bits:
   exact rounding (error <= 0.5 LSB) whenever den < 2^30, else an extra
   relative error of 2^-29 of |b - a|. */
static inline int64_t fxr_clip_lerp(int64_t a, int64_t b, int64_t num, int64_t den)
{
    if (num <= 0) return a;
    if (num >= den) return b;
    uint64_t n = (uint64_t)num, d = (uint64_t)den;
    fxr_clip_reduce(&n, &d, 30);
    return a + fxr_div64_round((b - a) * (int64_t)n, (int64_t)d);
}

/* round(num / den * 2^30) for 0 <= num <= den, den > 0: a parameter in
   [0, 1] as Q2.30.  den is reduced below 2^32 so num << 30 fits 62 bits. */
static inline int32_t fxr_clip_t30(int64_t num, int64_t den)
{
    if (num <= 0) return 0;
    if (num >= den) return FXR_T30_ONE;
    uint64_t n = (uint64_t)num, d = (uint64_t)den;
    fxr_clip_reduce(&n, &d, 32);
    return (int32_t)((((n << 30) + d / 2) / d));
}

static inline bool fxr_clip_pt_ok(const fxr_pt2 *p)
{
    return p->x >= -FXR_CLIP2D_LIMIT && p->x <= FXR_CLIP2D_LIMIT &&
           p->y >= -FXR_CLIP2D_LIMIT && p->y <= FXR_CLIP2D_LIMIT;
}

/* 2D cross product (b - a) x (c - a), exact: with coordinates within
   FXR_CLIP2D_LIMIT (2^29 raw) each difference is < 2^30 and the result
   < 2^61. */
static inline int64_t fxr_clip_orient(const fxr_pt2 *a, const fxr_pt2 *b, const fxr_pt2 *c)
{
    return ((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) - ((int64_t)b->y - a->y) * ((int64_t)c->x - a->x);
}

#endif
