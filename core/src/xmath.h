/* Integer helpers of the hot path (internal to the core).
 *
 * fxr_smul64 / fxr_umul64: exact 32 x 32 -> 64-bit products.  Cores with a
 * 32x32->64 multiply instruction (x86-64, ARMv7-M's SMULL, RV32M's MULH) use
 * it; ARMv6-M (Cortex-M0/M0+) and RV32I have none, and GCC would call
 * libgcc's general 64 x 64 multiply (__aeabi_lmul: ~40 instructions on the
 * M0), so there the product is assembled from four 16 x 16 -> 32 products.
 * Both give the same 64-bit value, so the frame bytes stay identical on
 * every target.
 */
#ifndef FXR_XMATH_H
#define FXR_XMATH_H
#include "fxr/fixed.h"

#ifdef FXR_NO_MUL64
/* given by the includer (host_tests/test_xmath.c builds the split products on the host) */
#elif (defined(__ARM_ARCH_6M__) || (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M' && __ARM_ARCH < 7)) \
    || (defined(__riscv) && !defined(__riscv_mul))
#define FXR_NO_MUL64 1
#else
#define FXR_NO_MUL64 0
#endif

/* FXR_NO_DIV32: a multiply instruction but no 32-bit divide (ARMv6-M; RV32
   with Zmmul), where a divide is a libgcc call: the edge set-up
   (raster_internal.h) then trades one for three multiplies, with the same
   result.  Not on RV32I, whose multiplies are libgcc calls too (there it
   measured +0.8 % of the reference frame). */
#ifndef FXR_NO_DIV32
#if defined(__ARM_ARCH_6M__) || (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M' && __ARM_ARCH < 7) \
    || (defined(__riscv) && defined(__riscv_mul) && !defined(__riscv_div))
#define FXR_NO_DIV32 1
#else
#define FXR_NO_DIV32 0
#endif
#endif

static inline uint64_t fxr_umul64(uint32_t a, uint32_t b)
{
#if FXR_NO_MUL64
    uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
    uint32_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
    /* the carries folded in one at a time (lh, hl <= (2^16 - 1)^2, so
       neither sum wraps): fewer masks than three 16-bit pieces */
    uint32_t t = lh + (ll >> 16);
    uint32_t u = hl + (t & 0xFFFFu);
    uint32_t lo = (ll & 0xFFFFu) | (u << 16);
    uint32_t hi = hh + (t >> 16) + (u >> 16);
    return ((uint64_t)hi << 32) | lo;
#else
    return (uint64_t)a * b;
#endif
}

static inline int64_t fxr_smul64(int32_t a, int32_t b)
{
#if FXR_NO_MUL64
    /* signed product = unsigned product - 2^32 (a < 0 ? b : 0) - 2^32 (b < 0 ? a : 0), mod 2^64 */
    uint64_t p = fxr_umul64((uint32_t)a, (uint32_t)b);
    uint32_t hi = (uint32_t)(p >> 32);
    if (a < 0) hi -= (uint32_t)b;
    if (b < 0) hi -= (uint32_t)a;
    return (int64_t)(((uint64_t)hi << 32) | (uint32_t)p);
#else
    return (int64_t)a * b;
#endif
}

/* a0 b0 + a1 b1 + a2 b2, exact where the sum fits in int64 (always when
   every |a| < 2^30, as the vertex rows are).  Without a 32x32->64 multiply the
   three products share one carry chain: split into 16-bit halves, the
   high x high, cross and low x low terms are summed apart, so three dot
   products cost what one 64-bit product and two 64-bit adds did. */
static inline int64_t fxr_sdot3_64(int32_t a0, int32_t b0, int32_t a1, int32_t b1, int32_t a2, int32_t b2)
{
#if FXR_NO_MUL64
    int32_t ah0 = a0 >> 16, bh0 = b0 >> 16, ah1 = a1 >> 16, bh1 = b1 >> 16, ah2 = a2 >> 16, bh2 = b2 >> 16;
    uint32_t al0 = (uint32_t)a0 & 0xFFFFu, bl0 = (uint32_t)b0 & 0xFFFFu, al1 = (uint32_t)a1 & 0xFFFFu;
    uint32_t bl1 = (uint32_t)b1 & 0xFFFFu, al2 = (uint32_t)a2 & 0xFFFFu, bl2 = (uint32_t)b2 & 0xFFFFu;
    /* |ah bh| <= 2^30; |ah bl|, |al bh| < 2^31; al bl < 2^32 */
    /* only hh mod 2^32 reaches the result (it is shifted by 32, mod 2^64) */
    uint32_t hh = (uint32_t)(ah0 * bh0) + (uint32_t)(ah1 * bh1) + (uint32_t)(ah2 * bh2);
    int64_t mid = (int64_t)(ah0 * (int32_t)bl0) + (int64_t)((int32_t)al0 * bh0) + (int64_t)(ah1 * (int32_t)bl1) + (int64_t)((int32_t)al1 * bh1)
                + (int64_t)(ah2 * (int32_t)bl2) + (int64_t)((int32_t)al2 * bh2);
    uint64_t ll = (uint64_t)(al0 * bl0) + (al1 * bl1) + (uint64_t)(al2 * bl2);
    return (int64_t)(((uint64_t)hh << 32) + ((uint64_t)mid << 16) + ll);
#else
    return (int64_t)a0 * b0 + (int64_t)a1 * b1 + (int64_t)a2 * b2;
#endif
}

/* a0 b0 + a1 b1, exact where the sum fits in int64 (every |a| < 2^31 and
   |b| < 2^31 with one of them below 2^30): one carry chain, as above */
static inline int64_t fxr_sdot2_64(int32_t a0, int32_t b0, int32_t a1, int32_t b1)
{
#if FXR_NO_MUL64
    int32_t ah0 = a0 >> 16, bh0 = b0 >> 16, ah1 = a1 >> 16, bh1 = b1 >> 16;
    uint32_t al0 = (uint32_t)a0 & 0xFFFFu, bl0 = (uint32_t)b0 & 0xFFFFu, al1 = (uint32_t)a1 & 0xFFFFu;
    uint32_t bl1 = (uint32_t)b1 & 0xFFFFu;
    int64_t hh = (int64_t)(ah0 * bh0) + (ah1 * bh1);
    int64_t mid = (int64_t)(ah0 * (int32_t)bl0) + (int64_t)((int32_t)al0 * bh0) + (int64_t)(ah1 * (int32_t)bl1) +
                  (int64_t)((int32_t)al1 * bh1);
    uint64_t ll = (uint64_t)(al0 * bl0) + (al1 * bl1);
    return (int64_t)(((uint64_t)hh << 32) + ((uint64_t)mid << 16) + ll);
#else
    return (int64_t)a0 * b0 + (int64_t)a1 * b1;
#endif
}

/* a (32-bit) times b (16-bit), exact: two 16 x 16 products where there is
   no 32x32->64 multiply */
static inline int64_t fxr_smul32x16(int32_t a, int16_t b)
{
#if FXR_NO_MUL64
    int32_t ah = a >> 16;                       /* floor */
    uint32_t al = (uint32_t)a & 0xFFFFu;
    int32_t lo = (int32_t)al * b;               /* |.| < 2^31 */
    return (int64_t)((uint64_t)(int64_t)(ah * b) << 16) + lo;
#else
    return (int64_t)a * b;
#endif
}

static inline int fxr_clz64(uint64_t v)
{
    return (v >> 32) ? fxr_clz32((uint32_t)(v >> 32)) : 32 + fxr_clz32((uint32_t)v);
}

/* x * 2^-s for s > 0 (rounded to nearest, ties up), x * 2^-s = x << -s
   for s <= 0 (the caller guarantees the left shift cannot overflow). */
static inline int64_t fxr_shr_round64(int64_t x, int s)
{
    if (s <= 0)
        return (int64_t)((uint64_t)x << -s);
    return (x + ((int64_t)1 << (s - 1))) >> s;
}

/* 64-bit division.  On 32-bit targets C's int64 `/` and `%` call libgcc's
   __udivmoddi4 (about 900 bytes of M4 code with its wrappers); a build for
   size (-Os) on a 32-bit target takes the core's own shift-and-subtract
   division instead (xmath.c, 126 bytes of M4 code, one quotient bit per
   step: slower, and only in set-up code: per object, per general-path or
   perspective-corrected triangle, per line or clipped edge; never per
   pixel).  Both give C's exact quotient and remainder, so the frame bytes
   do not depend on the choice (host_tests/test_xmath.c compares them).
   FXR_SMALL_DIV64 (0 or 1) overrides the choice. */
#ifndef FXR_SMALL_DIV64
#if defined(__OPTIMIZE_SIZE__) && UINTPTR_MAX <= 0xFFFFFFFFu
#define FXR_SMALL_DIV64 1
#else
#define FXR_SMALL_DIV64 0
#endif
#endif
/* n / d (d != 0), the remainder in *rem (may be NULL) */
uint64_t fxr_udivmod64_sub(uint64_t n, uint64_t d, uint64_t *rem);
static inline uint64_t fxr_udiv64(uint64_t n, uint64_t d)
{
#if FXR_SMALL_DIV64
    return fxr_udivmod64_sub(n, d, NULL);
#else
    return n / d;
#endif
}
/* C's truncating n / d and n % d for d != 0 (n / d representable) */
static inline int64_t fxr_sdivmod64(int64_t n, int64_t d, int64_t *rem)
{
#if FXR_SMALL_DIV64
    uint64_t un = n < 0 ? 0u - (uint64_t)n : (uint64_t)n, ud = d < 0 ? 0u - (uint64_t)d : (uint64_t)d, ur;
    uint64_t q = fxr_udivmod64_sub(un, ud, &ur);
    *rem = n < 0 ? (int64_t)(0u - ur) : (int64_t)ur;
    return (n < 0) != (d < 0) ? (int64_t)(0u - q) : (int64_t)q;
#else
    *rem = n % d;
    return n / d;
#endif
}

static inline int64_t fxr_sdiv64(int64_t n, int64_t d)
{
    int64_t r;
    return fxr_sdivmod64(n, d, &r);
}

/* floor(n / d) for d > 0 */
static inline int32_t fxr_floordiv32(int32_t n, int32_t d)
{
    int32_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}
static inline int64_t fxr_floordiv64(int64_t n, int64_t d)
{
    int64_t r, q = fxr_sdivmod64(n, d, &r);
    return (r != 0 && n < 0) ? q - 1 : q;
}

/* ~2^61 / m for m in [2^30, 2^31), in (2^30, 2^31]: a 64-entry seed and
   two Newton steps on 32-bit halves, relative error < 2^-28 (as fxr_recip,
   docs/fixed-point.md), no divide instruction. */
uint32_t fxr_recip31(uint32_t m);

/* ------------------------------------------------------------------ */
/* A tiny software float for per-object set-up (matrix products, depth
   coefficients): value = m * 2^e with |m| in [2^61, 2^62) (or m = 0).
   Each operation keeps 31 bits of the product mantissas: deterministic
   integer arithmetic, used a few hundred times per object, never per
   vertex. */
typedef struct { int64_t m; int32_t e; } fxr_xf;

/* Results go through pointers (o may alias an input): no struct is
   returned or assigned, which GCC would turn into memcpy calls on MCUs. */
void fxr_xf_set(fxr_xf *o, int64_t v, int32_t e);            /* v * 2^e */
void fxr_xf_mul(fxr_xf *o, const fxr_xf *a, const fxr_xf *b);
void fxr_xf_add(fxr_xf *o, const fxr_xf *a, const fxr_xf *b);
void fxr_xf_div(fxr_xf *o, const fxr_xf *a, const fxr_xf *b); /* b != 0 */
/* o += a * b */
void fxr_xf_madd(fxr_xf *o, const fxr_xf *a, const fxr_xf *b);
static inline void fxr_xf_neg(fxr_xf *o) { o->m = -o->m; }
/* round(a * 2^f) saturated to int64 */
int64_t fxr_xf_to_fixed(const fxr_xf *a, int32_t f);
/* floor(log2 |a|) for a != 0 (a huge negative number for 0) */
static inline int32_t fxr_xf_log2(const fxr_xf *a) { return a->m == 0 ? -100000 : a->e + 61; }

#endif /* FXR_XMATH_H */
