/* fixed.h / fixed.c against a double-precision reference: 100,000 seeded
 * random inputs per operation over its documented range, plus the extremes
 * (range ends, 0, +-1 LSB, saturation), the rounding mode, and the generated
 * tables against libm (a stale fixed_tables.c fails here).
 *
 * Errors are in LSB of the result (2^-16 for Q16.16) unless a check says
 * otherwise.  A bound of 0.5 LSB means "correctly rounded".
 */
#include "measure.h"
#include "fxr/fixed.h"
#include "../core/src/fixed_tables.h"
#include <math.h>
#include <string.h>

#define ONE_LSB_EPS 1e-9   /* slack for the double reference itself */

FXR_TEST(fixed_arithmetic_shift)
{
    /* fixed.h relies on >> of negative values being arithmetic */
    volatile int32_t m = -5;
    volatile int64_t m64 = -5;
    FXR_CHECK_EQ_INT("-5 >> 1 (int32)", m >> 1, -3);
    FXR_CHECK_EQ_INT("-5 >> 1 (int64)", m64 >> 1, -3);
    FXR_CHECK_EQ_INT("INT32_MIN >> 31", (volatile int32_t)INT32_MIN >> 31, -1);
}

FXR_TEST(fixed_tables_match_libm)
{
    /* Every entry exactly as tools/gen_tables.py defines it. */
    int bad = 0;
    for (int k = 0; k < 256; k++) {
        double want = fmin(65535.0, floor(sin(k * FXR_PI / 512.0) * 65536.0 + 0.5));
        if (fxr_sin_tab[k] != (uint16_t)want) {
            char c[64];
            snprintf(c, sizeof c, "fxr_sin_tab[%d]", k);
            FXR_CHECK_EQ_INT(c, fxr_sin_tab[k], (long long)want);
            bad++;
        }
    }
    for (int i = 32; i < 128; i++) {
        double want = floor(1073741824.0 / sqrt((i + 0.5) / 32.0) + 0.5);
        char c[64];
        snprintf(c, sizeof c, "fxr_rsqrt_seed[%d]", i - 32);
        FXR_CHECK_EQ_INT(c, fxr_rsqrt_seed[i - 32], (long long)want);
    }
    for (int i = 64; i < 128; i++) {
        double want = floor(1073741824.0 / ((i + 0.5) / 64.0) + 0.5);
        char c[64];
        snprintf(c, sizeof c, "fxr_recip_seed[%d]", i - 64);
        FXR_CHECK_EQ_INT(c, fxr_recip_seed[i - 64], (long long)want);
    }
    FXR_CHECK_EQ_INT("stale sin table entries", bad, 0);
}

FXR_TEST(fixed_round_floor_convert)
{
    FXR_CHECK_EQ_INT("round(0.5)", fxr_q16_round(FXR_Q16_HALF), 1);
    FXR_CHECK_EQ_INT("round(-0.5) ties to +inf", fxr_q16_round(-FXR_Q16_HALF), 0);
    FXR_CHECK_EQ_INT("round(-0.5 - 1 LSB)", fxr_q16_round(-FXR_Q16_HALF - 1), -1);
    FXR_CHECK_EQ_INT("round(MAX)", fxr_q16_round(FXR_Q16_MAX), 32768);
    FXR_CHECK_EQ_INT("round(MIN)", fxr_q16_round(FXR_Q16_MIN), -32768);
    FXR_CHECK_EQ_INT("floor(-1 LSB)", fxr_q16_floor(-1), -1);
    FXR_CHECK_EQ_INT("from_int(-32768)", fxr_q16_from_int(-32768), INT32_MIN);
    FXR_CHECK_EQ_INT("from_int(32767)", fxr_q16_from_int(32767), 32767 * 65536);
    FXR_CHECK_EQ_INT("q14_from_q16(1.0)", fxr_q14_from_q16(FXR_Q16_ONE), FXR_Q14_ONE);
    FXR_CHECK_EQ_INT("q14_from_q16(2 LSB) ties up", fxr_q14_from_q16(2), 1);
    FXR_CHECK_EQ_INT("q14_from_q16(-2 LSB) ties up", fxr_q14_from_q16(-2), 0);
    FXR_CHECK_EQ_INT("q16_from_q14(-1.0)", fxr_q16_from_q14(-FXR_Q14_ONE), -FXR_Q16_ONE);
    uint64_t st = FXR_SEED;
    double worst = 0, worst14 = 0, worstq = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        int32_t a = (int32_t)fxr_rand_u64(&st);
        double e = fabs(fxr_q16_round(a) - fxr_q16_to_d(a));
        if (e > worst) worst = e;
        int32_t q = fxr_rand_i32(&st, -2 * 65536, 2 * 65536 - 3);
        double e14 = fabs(fxr_q14_from_q16(q) / 16384.0 - fxr_q16_to_d(q)) * 16384.0;
        if (e14 > worst14) worst14 = e14;
        /* Q16.16 x Q1.14 and Q1.14 x Q1.14 */
        int32_t b14 = fxr_rand_i32(&st, -16384, 16384);
        int32_t a16 = fxr_rand_i32(&st, INT32_MIN / 2, INT32_MAX / 2);
        double em = fabs(fxr_mul_q14(a16, b14) - (double)a16 * b14 / 16384.0);
        int32_t c14 = fxr_rand_i32(&st, -32767, 32767), d14 = fxr_rand_i32(&st, -32767, 32767);
        double eq = fabs(fxr_q14_mul(c14, d14) - (double)c14 * d14 / 16384.0);
        if (em > worstq) worstq = em;
        if (eq > worstq) worstq = eq;
    }
    FXR_MEASURE_LE("scalar", "fxr_q16_round", "Q16.16 -> int", "full int32", worst, 0.5, "integer units");
    FXR_MEASURE_LE("scalar", "fxr_q14_from_q16", "Q16.16 -> Q1.14", "[-2, 2)", worst14, 0.5, "Q1.14 LSB");
    FXR_MEASURE_LE("scalar", "fxr_mul_q14 / fxr_q14_mul", "Q16.16 x Q1.14, Q1.14 x Q1.14", "|b| <= 1, |a| < 2", worstq, 0.5, "LSB");
}

FXR_TEST(fixed_add_sub_sat)
{
    FXR_CHECK_EQ_INT("MAX + 1 LSB", fxr_add_sat(FXR_Q16_MAX, 1), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("MIN + -1 LSB", fxr_add_sat(FXR_Q16_MIN, -1), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("MIN - 1 LSB", fxr_sub_sat(FXR_Q16_MIN, 1), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("0 - MIN", fxr_sub_sat(0, FXR_Q16_MIN), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("MAX + MIN", fxr_add_sat(FXR_Q16_MAX, FXR_Q16_MIN), -1);
    uint64_t st = FXR_SEED ^ 1;
    double worst = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        int32_t a = (int32_t)fxr_rand_u64(&st), b = (int32_t)fxr_rand_u64(&st);
        double ra = fmin(fmax(fxr_q16_to_d(a) + fxr_q16_to_d(b), -32768.0), 32767.0 + 65535.0 / 65536);
        double rs = fmin(fmax(fxr_q16_to_d(a) - fxr_q16_to_d(b), -32768.0), 32767.0 + 65535.0 / 65536);
        double e = fmax(fabs(fxr_q16_to_d(fxr_add_sat(a, b)) - ra), fabs(fxr_q16_to_d(fxr_sub_sat(a, b)) - rs)) * 65536;
        if (e > worst) worst = e;
    }
    FXR_MEASURE_LE("scalar", "fxr_add_sat / fxr_sub_sat", "Q16.16", "full range, saturating", worst, 0.0, "LSB");
}

FXR_TEST(fixed_mul)
{
    /* rounding: to nearest, ties toward +inf */
    FXR_CHECK_EQ_INT("1 LSB * 0.5 (tie)", fxr_mul(1, FXR_Q16_HALF), 1);
    FXR_CHECK_EQ_INT("-1 LSB * 0.5 (tie)", fxr_mul(-1, FXR_Q16_HALF), 0);
    FXR_CHECK_EQ_INT("3 LSB * 0.5 (tie)", fxr_mul(3, FXR_Q16_HALF), 2);
    FXR_CHECK_EQ_INT("1 LSB * 1 LSB", fxr_mul(1, 1), 0);
    FXR_CHECK_EQ_INT("MAX * 1.0", fxr_mul(FXR_Q16_MAX, FXR_Q16_ONE), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("MIN * 1.0", fxr_mul(FXR_Q16_MIN, FXR_Q16_ONE), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("0 * MIN", fxr_mul(0, FXR_Q16_MIN), 0);
    FXR_CHECK_EQ_INT("sat: MAX * MAX", fxr_mul_sat(FXR_Q16_MAX, FXR_Q16_MAX), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("sat: MIN * MIN", fxr_mul_sat(FXR_Q16_MIN, FXR_Q16_MIN), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("sat: MIN * MAX", fxr_mul_sat(FXR_Q16_MIN, FXR_Q16_MAX), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("sat: 256 * 128 = 32768", fxr_mul_sat(FXR_Q16_INT(256), FXR_Q16_INT(128)), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("sat: -256 * 128 = -32768 (fits)", fxr_mul_sat(FXR_Q16_INT(-256), FXR_Q16_INT(128)), FXR_Q16_MIN);
    uint64_t st = FXR_SEED ^ 2;
    double worst = 0, worst_sat = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        /* product inside the range: |b| <= 32767/|a| */
        int32_t a = (int32_t)fxr_rand_logmag(&st, 31, 1);
        double amax = 32767.0 / fabs(fxr_q16_to_d(a));
        int64_t bmax = amax * 65536 > 2147483647.0 ? INT32_MAX : (int64_t)(amax * 65536);
        int32_t b = (int32_t)((int64_t)(fxr_rand_u64(&st) % (uint64_t)(2 * bmax + 1)) - bmax);
        double ref = fxr_q16_to_d(a) * fxr_q16_to_d(b);
        double e = fabs(fxr_q16_to_d(fxr_mul(a, b)) - ref) * 65536;
        if (e > worst) worst = e;
        /* saturating: anything */
        int32_t c = (int32_t)fxr_rand_logmag(&st, 31, 1), d = (int32_t)fxr_rand_logmag(&st, 31, 1);
        double rs = fmin(fmax(fxr_q16_to_d(c) * fxr_q16_to_d(d), -32768.0), 32767.0 + 65535.0 / 65536);
        double es = fabs(fxr_q16_to_d(fxr_mul_sat(c, d)) - rs) * 65536;
        if (es > worst_sat) worst_sat = es;
    }
    FXR_MEASURE_LE("scalar", "fxr_mul", "Q16.16", "|a b| < 32768", worst, 0.5 + ONE_LSB_EPS, "LSB");
    FXR_MEASURE_LE("scalar", "fxr_mul_sat", "Q16.16", "full range, saturating", worst_sat, 0.5 + ONE_LSB_EPS, "LSB");
}

FXR_TEST(fixed_div)
{
    FXR_CHECK_EQ_INT("1/0", fxr_div(FXR_Q16_ONE, 0), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("-1/0", fxr_div(-FXR_Q16_ONE, 0), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("0/0", fxr_div(0, 0), 0);
    FXR_CHECK_EQ_INT("1 LSB / 2.0 (tie, away from 0)", fxr_div(1, 2 * FXR_Q16_ONE), 1);
    FXR_CHECK_EQ_INT("-1 LSB / 2.0 (tie, away from 0)", fxr_div(-1, 2 * FXR_Q16_ONE), -1);
    FXR_CHECK_EQ_INT("MAX / 1 LSB saturates", fxr_div(FXR_Q16_MAX, 1), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("MIN / 1 LSB saturates", fxr_div(FXR_Q16_MIN, 1), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("MIN / -1 LSB saturates", fxr_div(FXR_Q16_MIN, -1), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("MIN / MIN", fxr_div(FXR_Q16_MIN, FXR_Q16_MIN), FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("MIN / -1.0 = 32768 saturates", fxr_div(FXR_Q16_MIN, -FXR_Q16_ONE), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("div64_round(7, -2)", fxr_div64_round(7, -2), -4);
    FXR_CHECK_EQ_INT("div64_round(-7, -2)", fxr_div64_round(-7, -2), 4);
    FXR_CHECK_EQ_INT("div64_round(-5, 3)", fxr_div64_round(-5, 3), -2);
    uint64_t st = FXR_SEED ^ 3;
    double worst = 0, worst64 = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        int32_t a = (int32_t)fxr_rand_logmag(&st, 31, 1);
        int32_t b = (int32_t)fxr_rand_logmag(&st, 31, 1);
        double q = fxr_q16_to_d(a) / fxr_q16_to_d(b);
        double ref = fmin(fmax(q, -32768.0), 32767.0 + 65535.0 / 65536);
        double e = fabs(fxr_q16_to_d(fxr_div(a, b)) - ref) * 65536;
        if (e > worst) worst = e;
        int64_t n = fxr_rand_logmag(&st, 52, 1), d = fxr_rand_logmag(&st, 40, 1);
        double e64 = fabs((double)fxr_div64_round(n, d) - (double)n / (double)d);
        if (e64 > worst64) worst64 = e64;
    }
    FXR_MEASURE_LE("scalar", "fxr_div", "Q16.16", "b != 0, saturating", worst, 0.5 + ONE_LSB_EPS, "LSB");
    FXR_MEASURE_LE("scalar", "fxr_div64_round", "int64", "|n| < 2^52, |d| < 2^40", worst64, 0.5 + ONE_LSB_EPS, "units");
}

FXR_TEST(fixed_recip)
{
    FXR_CHECK_EQ_INT("recip(0)", fxr_recip(0), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("recip(-1.0)", fxr_recip(-FXR_Q16_ONE), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("recip(1 LSB) saturates", fxr_recip(1), FXR_Q16_MAX);
    double rel = fxr_newton_rel_bound(0);
    /* 1/2^-15 = 32768 does not fit: clamped, or just below by the iteration error */
    FXR_CHECK_GE("recip(2 LSB) near the top of the range", fxr_recip(2), 2147483648.0 * (1 - rel) - 1);
    uint64_t st = FXR_SEED ^ 4;
    double worst = 0, worst_rel = 0;
    for (int i = 0; i < FXR_NRAND + 2; i++) {
        int32_t x = i == 0 ? 3 : i == 1 ? FXR_Q16_MAX : (int32_t)fxr_rand_logmag(&st, 31, 0);
        if (x < 3)
            x = 3;
        double ref = 1.0 / fxr_q16_to_d(x);
        double got = fxr_q16_to_d(fxr_recip(x));
        double e = fabs(got - ref) * 65536;
        /* allowed: rounding (0.5 LSB) + the relative error of the iteration */
        double allowed = 0.5 + rel * ref * 65536 + ONE_LSB_EPS;
        if (e > allowed) {
            char c[64];
            snprintf(c, sizeof c, "recip(%d raw)", x);
            FXR_CHECK_LE(c, e, allowed);
        }
        if (e > worst) worst = e;
        double r = (e - 0.5 > 0 ? e - 0.5 : 0) / (ref * 65536);
        if (r > worst_rel) worst_rel = r;
    }
    char range[64];
    snprintf(range, sizeof range, "x in [3 LSB, 32768), N=%d", FXR_RSQRT_NEWTON);
    FXR_MEASURE_LE("scalar", "fxr_recip (relative, beyond 0.5 LSB)", "Q16.16", range, worst_rel, rel, "relative");
    fxr_measure_print("scalar", "fxr_recip (absolute)", "Q16.16", range, worst, NAN, "LSB");
}

FXR_TEST(fixed_rsqrt)
{
    FXR_CHECK_EQ_INT("rsqrt(0)", fxr_rsqrt(0), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("rsqrt(-1 LSB)", fxr_rsqrt(-1), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("rsqrt64(0)", fxr_rsqrt64(0), FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("rsqrt64(2^-32) = 65536 saturates", fxr_rsqrt64(1), FXR_Q16_MAX);
    FXR_CHECK_GE("rsqrt64(4 * 2^-32) = 32768: near the top of the range", fxr_rsqrt64(4),
                 2147483648.0 * (1 - fxr_newton_rel_bound(1)) - 1);
#if FXR_RSQRT_NEWTON >= 2
    /* exact powers of two come out exact once the iteration error is below 2^-17 */
    FXR_CHECK_EQ_INT("rsqrt(1 LSB) = 256", fxr_rsqrt(1), 256 * 65536);
    FXR_CHECK_EQ_INT("rsqrt(1.0)", fxr_rsqrt(FXR_Q16_ONE), FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("rsqrt(4.0)", fxr_rsqrt(4 * FXR_Q16_ONE), FXR_Q16_HALF);
#endif
    double rel = fxr_newton_rel_bound(1);
    uint64_t st = FXR_SEED ^ 5;
    double worst = 0, worst_rel = 0, worst64 = 0, worst_rel64 = 0;
    for (int i = 0; i < FXR_NRAND + 2; i++) {
        int32_t x = i == 0 ? 1 : i == 1 ? FXR_Q16_MAX : (int32_t)fxr_rand_logmag(&st, 31, 0);
        double ref = 1.0 / sqrt(fxr_q16_to_d(x));
        double e = fabs(fxr_q16_to_d(fxr_rsqrt(x)) - ref) * 65536;
        double allowed = 0.5 + rel * ref * 65536 + ONE_LSB_EPS;
        if (e > allowed) {
            char c[64];
            snprintf(c, sizeof c, "rsqrt(%d raw)", x);
            FXR_CHECK_LE(c, e, allowed);
        }
        if (e > worst) worst = e;
        double r = (e - 0.5 > 0 ? e - 0.5 : 0) / (ref * 65536);
        if (r > worst_rel) worst_rel = r;
        /* 64-bit Q32.32 argument over [5 * 2^-32, 2^32) */
        uint64_t y = i == 0 ? 5 : i == 1 ? UINT64_MAX : (uint64_t)fxr_rand_logmag(&st, 63, 0) << (fxr_rand_u64(&st) & 1);
        if (y < 5)
            y = 5;
        double ref64 = 1.0 / sqrt((double)y / 4294967296.0);
        double e64 = fabs(fxr_q16_to_d(fxr_rsqrt64(y)) - ref64) * 65536;
        double allowed64 = 0.5 + rel * ref64 * 65536 + ONE_LSB_EPS;
        if (e64 > allowed64) {
            char c[64];
            snprintf(c, sizeof c, "rsqrt64(%llu)", (unsigned long long)y);
            FXR_CHECK_LE(c, e64, allowed64);
        }
        if (e64 > worst64) worst64 = e64;
        double r64 = (e64 - 0.5 > 0 ? e64 - 0.5 : 0) / (ref64 * 65536);
        if (r64 > worst_rel64) worst_rel64 = r64;
    }
    char range[64];
    snprintf(range, sizeof range, "x in [1 LSB, 32768), N=%d", FXR_RSQRT_NEWTON);
    FXR_MEASURE_LE("scalar", "fxr_rsqrt (relative, beyond 0.5 LSB)", "Q16.16", range, worst_rel, rel, "relative");
    fxr_measure_print("scalar", "fxr_rsqrt (absolute)", "Q16.16", range, worst, NAN, "LSB");
    snprintf(range, sizeof range, "x in [5, 2^64) / 2^32, N=%d", FXR_RSQRT_NEWTON);
    FXR_MEASURE_LE("scalar", "fxr_rsqrt64 (relative, beyond 0.5 LSB)", "Q32.32 -> Q16.16", range, worst_rel64, rel, "relative");
    fxr_measure_print("scalar", "fxr_rsqrt64 (absolute)", "Q32.32 -> Q16.16", range, worst64, NAN, "LSB");
}

FXR_TEST(fixed_sqrt_isqrt)
{
    FXR_CHECK_EQ_INT("sqrt(0)", fxr_sqrt(0), 0);
    FXR_CHECK_EQ_INT("sqrt(-1.0)", fxr_sqrt(-FXR_Q16_ONE), 0);
    FXR_CHECK_EQ_INT("sqrt(1 LSB) = 2^-8", fxr_sqrt(1), 256);
    FXR_CHECK_EQ_INT("sqrt(4.0)", fxr_sqrt(4 * FXR_Q16_ONE), 2 * FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("sqrt(MAX)", fxr_sqrt(FXR_Q16_MAX), (int32_t)floor(sqrt(2147483647.0 * 65536) + 0.5));
    FXR_CHECK_EQ_INT("isqrt64(0)", fxr_isqrt64(0), 0);
    FXR_CHECK_EQ_INT("isqrt64(1)", fxr_isqrt64(1), 1);
    FXR_CHECK_EQ_INT("isqrt64(2^64-1)", fxr_isqrt64(UINT64_MAX), 4294967295u);
    FXR_CHECK_EQ_INT("isqrt64(2^62)", fxr_isqrt64((uint64_t)1 << 62), 1u << 31);
    FXR_CHECK_EQ_INT("isqrt64(2^62 - 1)", fxr_isqrt64(((uint64_t)1 << 62) - 1), (1u << 31) - 1);
    uint64_t st = FXR_SEED ^ 6;
    double worst = 0;
    int isqrt_bad = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        int32_t x = (int32_t)fxr_rand_logmag(&st, 31, 0);
        double e = fabs(fxr_q16_to_d(fxr_sqrt(x)) - sqrt(fxr_q16_to_d(x))) * 65536;
        if (e > worst) worst = e;
        uint64_t v = i % 3 == 0 ? fxr_rand_u64(&st) : (uint64_t)fxr_rand_logmag(&st, 63, 0);
        if (i % 7 == 0) {                /* perfect squares and their neighbours */
            uint64_t r = fxr_rand_u64(&st) >> 32;
            v = r * r + (uint64_t)(i % 3) - 1 + (r == 0);
        }
        unsigned __int128 r = fxr_isqrt64(v);
        if (!(r * r <= v && (r + 1) * (r + 1) > v)) {
            isqrt_bad++;
            char c[64];
            snprintf(c, sizeof c, "isqrt64(%llu) is not the floor", (unsigned long long)v);
            FXR_CHECK_EQ_INT(c, (long long)r, (long long)floor(sqrt((double)v)));
        }
    }
    FXR_MEASURE_LE("scalar", "fxr_sqrt", "Q16.16", "[0, 32768)", worst, 0.5 + ONE_LSB_EPS, "LSB");
    FXR_MEASURE_LE("scalar", "fxr_isqrt64 (inputs not floor)", "uint64 -> uint32", "[0, 2^64)", isqrt_bad, 0, "count");
}

FXR_TEST(fixed_sin_cos)
{
    FXR_CHECK_EQ_INT("sin(0)", fxr_sin(0), 0);
    FXR_CHECK_EQ_INT("sin(quarter)", fxr_sin(16384), FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("sin(half)", fxr_sin(32768), 0);
    FXR_CHECK_EQ_INT("sin(3 quarters)", fxr_sin(49152), -FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("cos(0)", fxr_cos(0), FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("cos(half)", fxr_cos(32768), -FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("sin wraps: sin(turn + 1) == sin(1)", fxr_sin(65536u + 1u), fxr_sin(1));
    FXR_CHECK_EQ_INT("sin(UINT32_MAX) == sin(-1)", fxr_sin(UINT32_MAX), -fxr_sin(1));
    double worst = 0;
    uint32_t worst_a = 0;
    /* every angle of a turn (65536 < 100,000) plus random 32-bit angles */
    uint64_t st = FXR_SEED ^ 7;
    for (uint32_t i = 0; i < 65536u + FXR_NRAND; i++) {
        uint32_t a = i < 65536u ? i : (uint32_t)fxr_rand_u64(&st);
        double th = (a & 0xFFFFu) * (2.0 * FXR_PI / 65536.0);
        double es = fabs(fxr_q16_to_d(fxr_sin(a)) - sin(th));
        double ec = fabs(fxr_q16_to_d(fxr_cos(a)) - cos(th));
        if (es > worst) { worst = es; worst_a = a; }
        if (ec > worst) { worst = ec; worst_a = a; }
        if (fxr_sin(a) > FXR_Q16_ONE || fxr_sin(a) < -FXR_Q16_ONE)
            FXR_CHECK("sin in [-1, 1]", 0);
    }
    (void)worst_a;
    FXR_MEASURE_LE("scalar", "fxr_sin / fxr_cos", "angle -> Q16.16", "all 65536 angles + 100,000 random", worst, 2.5e-5, "absolute");
    fxr_measure_print("scalar", "fxr_sin / fxr_cos (in LSB)", "angle -> Q16.16", "same", worst * 65536, NAN, "LSB");
}

FXR_TEST(fixed_angle_from_deg)
{
    FXR_CHECK_EQ_INT("0 deg", fxr_angle_from_deg(0), 0);
    FXR_CHECK_EQ_INT("90 deg", fxr_angle_from_deg(FXR_Q16_INT(90)), 16384);
    FXR_CHECK_EQ_INT("-90 deg", fxr_angle_from_deg(FXR_Q16_INT(-90)), 49152);
    FXR_CHECK_EQ_INT("360 deg wraps", fxr_angle_from_deg(FXR_Q16_INT(360)), 0);
    FXR_CHECK_EQ_INT("MAX deg", fxr_angle_from_deg(FXR_Q16_MAX),
                     (uint32_t)(int64_t)floor(2147483647.0 / 360.0 + 0.5) & 0xFFFFu);
    FXR_CHECK_EQ_INT("MIN deg", fxr_angle_from_deg(FXR_Q16_MIN),
                     (uint32_t)(int64_t)-floor(2147483648.0 / 360.0 + 0.5) & 0xFFFFu);
    uint64_t st = FXR_SEED ^ 8;
    double worst = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        int32_t d = (int32_t)fxr_rand_u64(&st);
        double exact = fxr_q16_to_d(d) * 65536.0 / 360.0;     /* binary units */
        double got = fxr_angle_from_deg(d);
        double diff = fmod(got - exact, 65536.0);            /* compare modulo a turn */
        if (diff > 32768) diff -= 65536;
        if (diff < -32768) diff += 65536;
        if (fabs(diff) > worst) worst = fabs(diff);
        if (fxr_angle_from_deg(d) > 0xFFFFu)
            FXR_CHECK("angle in [0, 65536)", 0);
    }
    FXR_MEASURE_LE("scalar", "fxr_angle_from_deg", "Q16.16 deg -> angle", "full range", worst, 0.5 + ONE_LSB_EPS, "angle units");
}
