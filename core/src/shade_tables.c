/* Power tables x^f for the specular and spot terms (see fxr/shade.h).
 *
 * Built once per material / spot light by integer arithmetic in Q2.30 (no
 * libm, no float); looked up per light per shaded point with one 32-bit
 * multiply and, with FXR_POW_TABLE_LERP, one more for the interpolation.
 */
#include "fxr/shade.h"
#include "fxr/config_id.h"

#define Q30_ONE (1u << 30)
#define Q28_ONE ((int32_t)1 << 28)

/* Q2.30 product, rounded.  a, b <= 1.0 (2^30): the product fits 61 bits. */
static uint32_t mul30(uint32_t a, uint32_t b)
{
    return (uint32_t)(((uint64_t)a * b + (1u << 29)) >> 30);
}

/* sqrt of a Q2.30 value in [0, 1], Q2.30, rounded to nearest:
   sqrt(a / 2^30) * 2^30 = sqrt(a * 2^30). */
static uint32_t sqrt30(uint32_t a)
{
    uint64_t v = (uint64_t)a << 30;
    uint64_t r = fxr_isqrt64(v);
    if (r * r + r < v)                 /* (r + 1/2)^2 <= v: round up */
        r++;
    return (uint32_t)r;
}

/* x^f, x in Q2.30 [0, 1], f Q16.16 >= 0; result Q2.30.  0^0 = 1 (GL). */
static uint32_t pow30(uint32_t x, fxr_q16 f)
{
    uint32_t n = (uint32_t)f >> 16, fr = (uint32_t)f & 0xFFFFu;
    uint32_t result = Q30_ONE, base = x;
    /* Integer part by square-and-multiply: at most 7 squarings for 128.
       Each rounding adds <= 2^-31, so the absolute error stays below
       16 * 2^-31, far under the 2^-15 of a Q1.14 entry. */
    while (n) {
        if (n & 1u)
            result = mul30(result, base);
        n >>= 1;
        if (n)
            base = mul30(base, base);
    }
    /* Fractional part: bit k (weight 2^-k, k = 1..16) multiplies by
       x^(2^-k), the k-th repeated square root.  Stops after the lowest
       set bit, so f = 0.5 costs one isqrt64 and integer f costs none. */
    uint32_t root = x;
    for (int k = 1; fr != 0 && k <= 16; k++) {
        root = sqrt30(root);
        uint32_t bit = 1u << (16 - k);
        if (fr & bit) {
            result = mul30(result, root);
            fr &= ~bit;
        }
    }
    return result;
}

bool fxr_pow_table_build(fxr_pow_table *t, fxr_q16 exponent)
{
    FXR_CONFIG_REF();
    if (exponent < 0 || exponent > FXR_Q16_INT(128))
        return false;
    const uint32_t n1 = FXR_POW_TABLE_SIZE - 1;
    t->exponent = exponent;

    /* x0: the smallest x (Q2.28) with x^f >= 2^-15, i.e. whose Q1.14 value
       rounds to at least 1 LSB; everything below returns 0 with an error
       under half an LSB.  pow30 is monotone in x for f > 0, so bisection
       finds it in 28 steps. */
    int32_t x0 = 0;
#if FXR_POW_TABLE_RANGE
    const uint32_t thresh = 1u << 15;             /* 2^-15 in Q2.30 */
    if (pow30(0, exponent) < thresh) {
        int32_t lo = 0, hi = Q28_ONE;             /* pow(lo) < thresh <= pow(hi) */
        while (hi - lo > 1) {
            int32_t mid = lo + ((hi - lo) >> 1);
            if (pow30((uint32_t)mid << 2, exponent) >= thresh)
                hi = mid;
            else
                lo = mid;
        }
        x0 = hi;
    }
#endif
    t->x0 = x0;

    /* Index mapping: pos (Q.16 index) = (x - x0) * mul >> pshift, with
       mul = (N-1) 2^(16+pshift) / w, w = 1 - x0 (Q2.28).  pshift is chosen
       so mul is in [2^17, 2^18): 17 significant bits (index error
       <= (N-1) 2^-17 < 0.01), and the lookup can form the product from
       14-bit halves of x - x0 with two 32-bit multiplies (each < 2^32).
       Rounded up, so x = 1 reaches index N-1 exactly (the guard entry is
       then read with a zero weight). */
    uint32_t w = (uint32_t)(Q28_ONE - x0);        /* >= 2^24 for f <= 128 (x0(128) = 0.922) */
    int psh = 14;
    while ((((uint64_t)n1 << (16 + psh)) + w - 1) / w < (1u << 17))
        psh++;
    t->pshift = (uint8_t)psh;
    t->mul = (uint32_t)((((uint64_t)n1 << (16 + psh)) + w - 1) / w);

    /* Entries at the x where the mapping puts index i: x_i = x0 + i w / (N-1),
       rounded to Q2.28 and widened to Q2.30 for pow30. */
    for (uint32_t i = 0; i <= n1; i++) {
        uint32_t xi = (uint32_t)x0 + (uint32_t)(((uint64_t)i * w + n1 / 2) / n1);
        uint32_t p = pow30(xi << 2, exponent);
        t->v[i] = (uint16_t)((p + (1u << 15)) >> 16);   /* Q2.30 -> Q1.14 */
    }
    t->v[n1 + 1] = t->v[n1];                       /* guard: x = 1 exactly */
    return true;
}

fxr_q14 fxr_pow_lookup28(const fxr_pow_table *t, int32_t x28)
{
    if (x28 > Q28_ONE)
        x28 = Q28_ONE;
    if (x28 < 0)
        x28 = 0;                                  /* clamp first: 0^0 = 1 */
    if (x28 < t->x0)
        return 0;
    /* (x - x0) * mul >> pshift from 14-bit halves: hi, lo < 2^14 and
       mul < 2^18, so both products fit 32 bits; pshift >= 14.  The two
       truncations cost < 2 units of the Q.16 index. */
    uint32_t tx = (uint32_t)(x28 - t->x0);
    uint32_t pos = (((tx >> 14) * t->mul) >> (t->pshift - 14)) + (((tx & 0x3FFFu) * t->mul) >> t->pshift);
#if FXR_POW_TABLE_LERP
    uint32_t i = pos >> 16, fr = pos & 0xFFFFu;
    int32_t a = t->v[i], b = t->v[i + 1];         /* i <= N-1: guard entry */
    /* |b - a| <= 2^14, fr < 2^16: the product fits int32. */
    return a + (((b - a) * (int32_t)fr + (1 << 15)) >> 16);
#else
    return t->v[(pos + (1u << 15)) >> 16];        /* pos <= (N-1) 2^16 + 2^-1 index: <= N-1 */
#endif
}

fxr_q14 fxr_pow_lookup(const fxr_pow_table *t, fxr_q14 x)
{
    if (x < 0)
        x = 0;
    if (x > FXR_Q14_ONE)
        x = FXR_Q14_ONE;
    return fxr_pow_lookup28(t, x << 14);          /* x <= 2^14: no overflow */
}
