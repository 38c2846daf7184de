/* Fixed-point scalar functions that are too big to inline (see fxr/fixed.h). */
#include "fxr/fixed.h"
#include "fixed_tables.h"
#include "xmath.h"

int64_t fxr_div64_round(int64_t n, int64_t d)
{
    /* Work on magnitudes so rounding is symmetric; |n| < 2^63 by contract. */
    uint64_t un = n < 0 ? (uint64_t)0 - (uint64_t)n : (uint64_t)n;
    uint64_t ud = d < 0 ? (uint64_t)0 - (uint64_t)d : (uint64_t)d;
    uint64_t q = fxr_udiv64(un + ud / 2, ud);
    return ((n < 0) != (d < 0)) ? -(int64_t)q : (int64_t)q;
}

fxr_q16 fxr_div(fxr_q16 a, fxr_q16 b)
{
    if (b == 0)
        return a > 0 ? FXR_Q16_MAX : a < 0 ? FXR_Q16_MIN : 0;
    /* |a << 16| <= 2^47: the 64-bit quotient cannot overflow before the
       saturation below. */
    return fxr_sat64(fxr_div64_round((int64_t)a * 65536, b));
}

/* z ~ 1/sqrt(M) in Q2.30 for m = M * 2^62, M in [1,4). */
static uint32_t rsqrt_norm(uint64_t m)
{
    uint32_t mq = (uint32_t)(m >> 32);            /* M in Q2.30 */
    uint32_t z = fxr_rsqrt_seed[(uint32_t)(m >> 57) - 32u];
    for (int i = 0; i < FXR_RSQRT_NEWTON; i++) {
        /* z' = z (3 - M z^2) / 2.  M z = sqrt(M)*(1+e) < 2.1: fits Q2.30. */
        uint32_t t = (uint32_t)(((uint64_t)mq * z) >> 30);
        uint32_t u = (uint32_t)(((uint64_t)t * z) >> 30);   /* ~1.0 */
        z = (uint32_t)(((uint64_t)z * (3u * (1u << 30) - u)) >> 31);
    }
    return z;
}

fxr_q16 fxr_rsqrt64(uint64_t x)
{
    if (x == 0)
        return FXR_Q16_MAX;
    int s = (x >> 32) ? fxr_clz32((uint32_t)(x >> 32)) : 32 + fxr_clz32((uint32_t)x);
    s &= ~1;                                       /* even shift keeps sqrt exact */
    uint32_t z = rsqrt_norm(x << s);
    /* result = 2^32 / sqrt(x) = 2^(1 + s/2) / sqrt(M) = z * 2^(s/2 - 29) */
    int sh = 29 - s / 2;
    if (sh > 0)
        return (fxr_q16)((z + (1u << (sh - 1))) >> sh);
    if (sh == 0)
        return z > (uint32_t)INT32_MAX ? FXR_Q16_MAX : (fxr_q16)z;
    if (-sh >= 32 || (z >> (31 + sh)) != 0)
        return FXR_Q16_MAX;
    return (fxr_q16)(z << -sh);
}

fxr_q16 fxr_rsqrt(fxr_q16 x)
{
    if (x <= 0)
        return FXR_Q16_MAX;
    return fxr_rsqrt64((uint64_t)(uint32_t)x << 16);
}

fxr_q16 fxr_recip(fxr_q16 x)
{
    if (x <= 0)
        return FXR_Q16_MAX;
    int s = fxr_clz32((uint32_t)x);
    uint32_t m = (uint32_t)x << s;                 /* M = m / 2^31 in [1,2) */
    uint32_t mq = m >> 1;                          /* M in Q2.30 */
    uint32_t z = fxr_recip_seed[(m >> 25) - 64u];  /* ~1/M, Q2.30 */
    for (int i = 0; i < FXR_RSQRT_NEWTON; i++) {
        /* z' = z (2 - M z); M z ~ 1 in Q2.30. */
        uint32_t t = (uint32_t)(((uint64_t)mq * z) >> 30);
        z = (uint32_t)(((uint64_t)z * ((2u << 30) - t)) >> 30);
    }
    /* 1/X = 2^32/x = 2^(1+s)/M  ->  z * 2^(1 + s - 30) in Q16.16 units */
    int sh = 29 - s;
    if (sh > 0)
        return (fxr_q16)((z + (1u << (sh - 1))) >> sh);
    if (sh == 0)
        return z > (uint32_t)INT32_MAX ? FXR_Q16_MAX : (fxr_q16)z;
    if ((z >> (31 + sh)) != 0)
        return FXR_Q16_MAX;
    return (fxr_q16)(z << -sh);
}

uint32_t fxr_isqrt64(uint64_t v)
{
    /* Bit-by-bit: 32 iterations, no divide, exact floor. */
    uint64_t res = 0, bit = (uint64_t)1 << 62;
    while (bit > v)
        bit >>= 2;
    while (bit) {
        if (v >= res + bit) {
            v -= res + bit;
            res = (res >> 1) + bit;
        } else {
            res >>= 1;
        }
        bit >>= 2;
    }
    return (uint32_t)res;
}

fxr_q16 fxr_sqrt(fxr_q16 x)
{
    if (x <= 0)
        return 0;
    uint64_t v = (uint64_t)(uint32_t)x << 16;
    uint64_t r = fxr_isqrt64(v);
    if (r * r + r < v)                             /* (r + 1/2)^2 <= v */
        r++;
    return (fxr_q16)r;
}

fxr_q16 fxr_sin(fxr_angle a)
{
    uint32_t t = a & 0xFFFFu;
    uint32_t quad = t >> 14;
    uint32_t i = t & 0x3FFFu;                      /* 14-bit position in the quarter */
    if (quad & 1u)
        i = 0x4000u - i;                           /* mirror: 0x4000 is sin = 1 */
    uint32_t k = i >> 6, f = i & 63u;
    int32_t y0 = k >= 256 ? 65536 : fxr_sin_tab[k];
    int32_t y1 = k + 1 >= 256 ? 65536 : fxr_sin_tab[k + 1];
    int32_t y = y0 + (((y1 - y0) * (int32_t)f + 32) >> 6);
    return (quad & 2u) ? -y : y;
}

fxr_q16 fxr_cos(fxr_angle a)
{
    return fxr_sin(a + 0x4000u);
}
