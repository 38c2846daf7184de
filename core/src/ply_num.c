/* PLY number conversion: IEEE-754 bits and ASCII decimals to Q16.16 with
 * integer arithmetic only (no float in the core), rounded to nearest with
 * ties toward +inf (fxr's rule, see fixed.h).
 */
#include "ply_internal.h"

/* Magnitude m * 2^sh to Q16.16 with the sign applied.  m < 2^53. */
static int shift_to_q16(uint64_t m, int32_t sh, bool neg, fxr_q16 *out)
{
    uint64_t mag;
    if (m == 0) {
        mag = 0;
    } else if (sh >= 0) {
        /* Q16.16 magnitudes go up to 2^31 (negative side): anything that
           needs more than 31 bits of left shift, or would pass 2^31, is
           out of range. */
        if (sh > 31 || m > (0x80000000ull >> sh))
            return FXR_PLY_E_Q16_RANGE;
        mag = m << sh;
    } else {
        uint32_t s = (uint32_t)-sh;
        if (s > 63) {
            mag = 0;   /* m < 2^53 < half of 2^s: rounds to 0 */
        } else {
            uint64_t rem = m & ((1ull << s) - 1u);
            uint64_t half = 1ull << (s - 1u);
            mag = m >> s;
            /* ties toward +inf: a tie rounds the magnitude up only when
               the value is positive */
            if (rem > half || (rem == half && !neg))
                mag++;
        }
    }
    if (neg ? mag > 0x80000000ull : mag > 0x7FFFFFFFull)
        return FXR_PLY_E_Q16_RANGE;
    *out = neg ? (fxr_q16)(-(int64_t)mag) : (fxr_q16)mag;
    return FXR_PLY_OK;
}

int fxr_ply_f32_q16(uint32_t bits, fxr_q16 *out, bool *neg)
{
    uint32_t e = (bits >> 23) & 0xFFu;
    uint64_t m = bits & 0x7FFFFFu;
    *neg = (bits >> 31) != 0;
    if (e == 0xFFu)
        return FXR_PLY_E_NOT_FINITE;
    if (e != 0)
        m |= 0x800000u;
    else
        e = 1;          /* subnormal: same scale as the smallest normal */
    /* value = m * 2^(e - 127 - 23); Q16.16 = value * 2^16 */
    return shift_to_q16(m, (int32_t)e - 134, *neg, out);
}

int fxr_ply_f64_q16(uint64_t bits, fxr_q16 *out, bool *neg)
{
    uint32_t e = (uint32_t)(bits >> 52) & 0x7FFu;
    uint64_t m = bits & 0xFFFFFFFFFFFFFull;
    *neg = (bits >> 63) != 0;
    if (e == 0x7FFu)
        return FXR_PLY_E_NOT_FINITE;
    if (e != 0)
        m |= 1ull << 52;
    else
        e = 1;
    /* value = m * 2^(e - 1023 - 52); Q16.16 = value * 2^16 */
    return shift_to_q16(m, (int32_t)e - 1059, *neg, out);
}

/* 10^k for k = 0..16: weights of the first 17 fraction digits. */
static const uint64_t pow10_tab[17] = {
    1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
    10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
    100000000000ull, 1000000000000ull, 10000000000000ull,
    100000000000000ull, 1000000000000000ull, 10000000000000000ull
};

/* Exact decimal to Q16.16.
 *
 * Why 17 fraction digits are enough: every rounding boundary of Q16.16 is
 * an odd multiple of 2^-17 = 5^17 / 10^17, which has exactly 17 decimal
 * places.  With F17 = the first 17 fraction digits as an integer and
 * "sticky" = any later digit nonzero, the fraction is F17 / 10^17 + s,
 * 0 <= s < 10^-17, and
 *     frac * 2^16 = F17 / (2 * 5^17) + s * 2^16.
 * Write F17 = q * D + r with D = 2 * 5^17.  1/D equals 2^16 * 10^-17, so
 * s * 2^16 < 1/D: the tail can never move r/D across 1/2 (r/D <= 1/2 - 1/D
 * when below it, D even), it only breaks an exact tie upward.  F17 < 10^17
 * and D < 2^41, so everything fits 64 bits.
 */
int fxr_ply_dec_q16(const uint8_t *s, size_t n, fxr_q16 *out, bool *neg_out)
{
    const uint64_t D = 1525878906250ull;   /* 2 * 5^17 */
    size_t i = 0;
    bool neg = false, dot = false, big = false, sticky = false;
    uint32_t ndig = 0, nint = 0;
    size_t m0, m1;
    int32_t e = 0;
    int64_t pt;
    uint64_t ip = 0, f17 = 0, q, r, mag;
    uint32_t k;

    if (i < n && (s[i] == '+' || s[i] == '-')) {
        neg = s[i] == '-';
        i++;
    }
    m0 = i;
    for (; i < n; i++) {
        if (s[i] >= '0' && s[i] <= '9') {
            ndig++;
            if (!dot)
                nint++;
        } else if (s[i] == '.' && !dot) {
            dot = true;
        } else {
            break;
        }
    }
    m1 = i;
    if (ndig == 0)
        return FXR_PLY_E_NUMBER;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        bool eneg = false;
        size_t e0;
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-')) {
            eneg = s[i] == '-';
            i++;
        }
        e0 = i;
        for (; i < n && s[i] >= '0' && s[i] <= '9'; i++) {
            /* Saturate: beyond 10^6 every digit is either out of range or
               far below 2^-17 anyway. */
            if (e < 1000000)
                e = e * 10 + (int32_t)(s[i] - '0');
        }
        if (i == e0)
            return FXR_PLY_E_NUMBER;
        if (eneg)
            e = -e;
    }
    if (i != n)
        return FXR_PLY_E_NUMBER;
    *neg_out = neg;

    /* Digit k (0-based, '.' skipped) has weight 10^(pt - 1 - k): the first
       pt digits are the integer part, the rest fraction position k - pt. */
    pt = (int64_t)nint + e;
    k = 0;
    for (i = m0; i < m1; i++) {
        uint32_t d;
        if (s[i] == '.')
            continue;
        d = (uint32_t)(s[i] - '0');
        if ((int64_t)k < pt) {
            if (!big) {
                ip = ip * 10u + d;
                if (ip > 32768u)
                    big = true;
            }
        } else {
            int64_t fpos = (int64_t)k - pt;
            if (fpos < 17)
                f17 += d * pow10_tab[16 - fpos];
            else if (d != 0)
                sticky = true;
        }
        k++;
    }
    /* Integer part longer than the digits written (1e3, 12e2): scale by
       the missing zeros; stops within 5 steps once ip > 0. */
    if (!big && ip != 0) {
        int64_t z;
        for (z = (int64_t)ndig; z < pt; z++) {
            ip *= 10u;
            if (ip > 32768u) {
                big = true;
                break;
            }
        }
    }
    if (big)
        return FXR_PLY_E_Q16_RANGE;
    q = f17 / D;
    r = f17 % D;
    if (2u * r > D || (2u * r == D && (sticky || !neg)))
        q++;
    mag = ip * 65536u + q;
    if (neg ? mag > 0x80000000ull : mag > 0x7FFFFFFFull)
        return FXR_PLY_E_Q16_RANGE;
    *out = neg ? (fxr_q16)(-(int64_t)mag) : (fxr_q16)mag;
    return FXR_PLY_OK;
}

int fxr_ply_dec_int(const uint8_t *s, size_t n, int64_t *out)
{
    size_t i = 0;
    bool neg = false;
    uint64_t v = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) {
        neg = s[i] == '-';
        i++;
    }
    if (i == n)
        return FXR_PLY_E_NUMBER;
    for (; i < n; i++) {
        if (s[i] < '0' || s[i] > '9')
            return FXR_PLY_E_NUMBER;
        /* every PLY integer type fits in 33 bits: stop well before uint64
           wraps, the range check below rejects it */
        if (v < (1ull << 40))
            v = v * 10u + (uint64_t)(s[i] - '0');
    }
    if (v >= (1ull << 40))
        return FXR_PLY_E_VALUE_RANGE;
    *out = neg ? -(int64_t)v : (int64_t)v;
    return FXR_PLY_OK;
}
