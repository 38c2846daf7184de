/* The 16-bit-split products of core/src/xmath.h (what Cortex-M0/M0+ and
   RV32I run, FXR_NO_MUL64 1), built here on the host and compared with the
   host's native 64-bit products: they must be the same 64-bit values, or the
   frames of those targets would differ from every other target's. */
#define FXR_NO_MUL64 1
#include "../core/src/xmath.h"
#include "check.h"

/* random int32 with every magnitude: a random bit length, then random bits */
static int32_t rnd32(uint64_t *s)
{
    uint64_t r = fxr_rand_u64(s);
    int bits = (int)(r % 33);
    uint32_t v = bits == 32 ? (uint32_t)(r >> 8) : bits ? (uint32_t)(r >> 8) & ((1u << bits) - 1u) : 0u;
    return (r >> 6) & 1 ? (int32_t)(0u - v) : (int32_t)v;
}

FXR_TEST(xmath_split_products_exact)
{
    uint64_t s = 0x5eed0f64u;
    static const int32_t edge[] = { 0, 1, -1, 0xFFFF, 0x10000, -0x10000, 0x7FFF, -0x8000, (1 << 30) - 1, -(1 << 30),
                                    INT32_MAX, INT32_MIN };
    const int ne = (int)(sizeof edge / sizeof *edge);
    long bad_u = 0, bad_s = 0, bad_16 = 0, bad_dot = 0, bad_dot2 = 0, n = 0;
    for (long i = 0; i < 400000; i++) {
        int32_t a = i < ne * ne ? edge[i / ne] : rnd32(&s), b = i < ne * ne ? edge[i % ne] : rnd32(&s);
        n++;
        bad_u += fxr_umul64((uint32_t)a, (uint32_t)b) != (uint64_t)(uint32_t)a * (uint32_t)b;
        bad_s += fxr_smul64(a, b) != (int64_t)a * b;
        bad_16 += fxr_smul32x16(a, (int16_t)b) != (int64_t)a * (int16_t)b;
        /* the dot product's stated domain: |a| < 2^30 (the vertex rows), b any int32 */
        int32_t a0 = a >> 2, a1 = rnd32(&s) >> 2, a2 = rnd32(&s) >> 2, b1 = rnd32(&s), b2 = rnd32(&s);
        int64_t want = (int64_t)a0 * b + (int64_t)a1 * b1 + (int64_t)a2 * b2;
        bad_dot += fxr_sdot3_64(a0, b, a1, b1, a2, b2) != want;
        /* sdot2_64's: |a| <= 2^30 (plane differences, gradients), b any int32 */
        int32_t c0 = a >> 1, c1 = rnd32(&s) >> 1;
        if (i < ne * ne) { c0 = edge[i / ne] == INT32_MIN ? -(1 << 30) : c0; c1 = (1 << 30) * ((i & 1) ? 1 : -1); }
        bad_dot2 += fxr_sdot2_64(c0, b, c1, b1) != (int64_t)c0 * b + (int64_t)c1 * b1;
    }
    printf("xmath split products: %ld pairs (the %d x %d edge values first): umul64 %ld, smul64 %ld, smul32x16 %ld, "
           "sdot3_64 %ld, sdot2_64 %ld differ from the native product\n", n, ne, ne, bad_u, bad_s, bad_16, bad_dot,
           bad_dot2);
    FXR_CHECK_EQ_INT("fxr_umul64 split vs native: pairs differing", bad_u, 0);
    FXR_CHECK_EQ_INT("fxr_smul64 split vs native: pairs differing", bad_s, 0);
    FXR_CHECK_EQ_INT("fxr_smul32x16 split vs native: pairs differing", bad_16, 0);
    FXR_CHECK_EQ_INT("fxr_sdot3_64 split vs native: triples differing", bad_dot, 0);
    FXR_CHECK_EQ_INT("fxr_sdot2_64 split vs native: pairs of products differing", bad_dot2, 0);
}

/* the size build's 64-bit division (FXR_SMALL_DIV64, xmath.c) against C's:
   the general path's set-up and the per-object set-up divide through it on
   32-bit targets built with -Os, so it must give C's quotient and remainder */
FXR_TEST(xmath_small_div64_exact)
{
    uint64_t s = 0xd1f64u;
    long bad_q = 0, bad_r = 0, n = 0;
    static const uint64_t edge[] = { 1, 2, 3, 0xFFFFFFFFu, 0x100000000u, 0x7FFFFFFFFFFFFFFFu, 0x8000000000000000u,
                                     0xFFFFFFFFFFFFFFFFu, (uint64_t)1 << 61, 12345 };
    const int ne = (int)(sizeof edge / sizeof *edge);
    for (long i = 0; i < 200000; i++) {
        uint64_t a, b;
        if (i < ne * ne) {
            a = edge[i / ne];
            b = edge[i % ne];
        } else {
            uint64_t r = fxr_rand_u64(&s);
            a = fxr_rand_u64(&s) >> (r % 64);
            b = fxr_rand_u64(&s) >> ((r >> 8) % 64);
            if (!b) b = 1;
        }
        uint64_t rem, q = fxr_udivmod64_sub(a, b, &rem);
        n++;
        bad_q += q != a / b;
        bad_r += rem != a % b;
    }
    printf("xmath small div64: %ld pairs (the %d x %d edge values first): %ld quotients, %ld remainders differ from C's\n",
           n, ne, ne, bad_q, bad_r);
    FXR_CHECK_EQ_INT("fxr_udivmod64_sub vs C: quotients differing", bad_q, 0);
    FXR_CHECK_EQ_INT("fxr_udivmod64_sub vs C: remainders differing", bad_r, 0);
}
