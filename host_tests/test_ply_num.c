/* PLY number conversion: exact decimal and IEEE bits -> Q16.16.
 * Expected decimal values were computed with Python's decimal module
 * (exact arithmetic, round half toward +inf); the float/double property
 * tests compare against libm's exact ldexp and glibc's exact %f printing.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "../core/src/ply_internal.h"

#define Q16_RANGE 0x7FFFFFFFFFFFll   /* marker: FXR_PLY_E_Q16_RANGE expected */

static const struct { const char *s; long long want; } dec_cases[] = {
    { "0", 0 },
    { "-0", 0 },
    { "1", 65536 },
    { "-1", -65536 },
    { "0.5", 32768 },
    { "1.0e0", 65536 },
    { "1e3", 65536000 },
    { "12e2", 78643200 },
    { "+3.25", 212992 },
    { ".5", 32768 },
    { "5.", 327680 },
    { "-.25", -16384 },
    { "0.00000762939453125", 1 },              /* exactly 2^-17: tie -> +inf */
    { "-0.00000762939453125", 0 },             /* negative tie -> toward +inf */
    { "0.000007629394531250000000001", 1 },    /* tie broken by a far digit */
    { "-0.000007629394531250000000001", -1 },
    { "0.00000762939453124999999", 0 },
    { "0.0000228881835937500", 2 },            /* 1.5 LSB */
    { "-0.0000228881835937500", -1 },
    { "32767.9999923706054687", 2147483647 },
    { "32767.99999237060546875", Q16_RANGE },  /* rounds to 32768 */
    { "32767.999992370605468751", Q16_RANGE },
    { "-32768", -2147483648ll },
    { "-32768.0000076293945312", -2147483648ll },
    { "-32768.00000762939453125", -2147483648ll },
    { "-32768.000007629394531251", Q16_RANGE },
    { "32768", Q16_RANGE },
    { "1e5", Q16_RANGE },
    { "0e999999", 0 },
    { "1e-999999", 0 },
    { "123456789e-5", 80908641 },
    { "0.000123456789e+3", 8091 },
    { "3.14159265358979323846264338327950288", 205887 },
    { "-2.718281828459045", -178145 },
    { "1E-5", 1 },
    { "1.5258789e-5", 1 },
    { "0.0000152587890625", 1 },
    { "000000000000000000001.5", 98304 },
    { "1.00000000000000000000000000000000000001", 65536 },
    { "0.09468990000000000", 6206 },
    { "-0.0946899", -6206 },
    { "9999.99999999", 655360000 },
    { "00.0", 0 },
};

static const char *bad_numbers[] = {
    "", "-", "+", ".", "-.", "e5", "1e", "1e+", "1.2.3", "1x", "0x10", "nan", "inf", "1,5", "--1", "1e5.0", " 1",
};

FXR_TEST(ply_decimal_exact)
{
    size_t i;
    for (i = 0; i < sizeof dec_cases / sizeof dec_cases[0]; i++) {
        fxr_q16 q = 12345;
        bool neg = false;
        int rc = fxr_ply_dec_q16((const uint8_t *)dec_cases[i].s, strlen(dec_cases[i].s), &q, &neg);
        if (dec_cases[i].want == Q16_RANGE) {
            FXR_CHECK_EQ_INT(dec_cases[i].s, rc, FXR_PLY_E_Q16_RANGE);
        } else {
            FXR_CHECK_EQ_INT(dec_cases[i].s, rc, FXR_PLY_OK);
            FXR_CHECK_EQ_INT(dec_cases[i].s, q, dec_cases[i].want);
        }
    }
    for (i = 0; i < sizeof bad_numbers / sizeof bad_numbers[0]; i++) {
        fxr_q16 q;
        bool neg;
        FXR_CHECK_EQ_INT(bad_numbers[i], fxr_ply_dec_q16((const uint8_t *)bad_numbers[i], strlen(bad_numbers[i]), &q, &neg),
                         FXR_PLY_E_NUMBER);
    }
}

FXR_TEST(ply_decimal_int)
{
    static const struct { const char *s; int rc; long long v; } c[] = {
        { "0", FXR_PLY_OK, 0 }, { "-7", FXR_PLY_OK, -7 }, { "+12", FXR_PLY_OK, 12 },
        { "00000", FXR_PLY_OK, 0 }, { "4294967295", FXR_PLY_OK, 4294967295ll },
        { "99999999999999999999999", FXR_PLY_E_VALUE_RANGE, 0 }, { "1.0", FXR_PLY_E_NUMBER, 0 },
        { "", FXR_PLY_E_NUMBER, 0 }, { "-", FXR_PLY_E_NUMBER, 0 }, { "3a", FXR_PLY_E_NUMBER, 0 },
    };
    size_t i;
    for (i = 0; i < sizeof c / sizeof c[0]; i++) {
        int64_t v = 0;
        int rc = fxr_ply_dec_int((const uint8_t *)c[i].s, strlen(c[i].s), &v);
        FXR_CHECK_EQ_INT(c[i].s, rc, c[i].rc);
        if (rc == FXR_PLY_OK)
            FXR_CHECK_EQ_INT(c[i].s, v, c[i].v);
    }
}

/* x*65536 - q must be in [-0.5, 0.5) (round to nearest, ties toward +inf);
   the difference is exact in double (q is x*65536's nearest integer). */
static void check_rounding(const char *what, double x, fxr_q16 q, int *fails)
{
    double r = ldexp(x, 16) - (double)q;
    if (!(r >= -0.5 && r < 0.5)) {
        if ((*fails)++ < 5)
            FXR_CHECK_LE(what, fabs(r), 0.5);
    }
}

FXR_TEST(ply_float_bits)
{
    uint64_t st = 0x1234;
    int fails = 0, n, in_range = 0;
    char txt[1300];
    for (n = 0; n < 60000; n++) {
        /* random exponent around the Q16.16 range, random mantissa, sign */
        uint32_t e = 127 - 30 + (uint32_t)(fxr_rand_u64(&st) % 48);
        uint32_t bits = (uint32_t)(fxr_rand_u64(&st) & 0x807FFFFFu) | (e << 23);
        float f;
        fxr_q16 q = 0, qd = 0;
        bool neg;
        int rc;
        if (n < 64)
            bits = (uint32_t)n << 18;   /* a few tiny and subnormal patterns */
        memcpy(&f, &bits, 4);
        rc = fxr_ply_f32_q16(bits, &q, &neg);
        /* f * 2^16 + 0.5 is exact in double (24-bit mantissa, |f| < 2^18) */
        double qe = floor(ldexp((double)f, 16) + 0.5);
        if (qe > 2147483647.0 || qe < -2147483648.0) {
            /* the nearest Q16.16 is outside int32: must be a range error */
            if (rc != FXR_PLY_E_Q16_RANGE && fails++ < 5)
                FXR_CHECK_EQ_INT("float out of range", rc, FXR_PLY_E_Q16_RANGE);
            continue;
        }
        in_range++;
        if (rc != FXR_PLY_OK) {
            if (fails++ < 5)
                FXR_CHECK_EQ_INT("float in range", rc, FXR_PLY_OK);
            continue;
        }
        check_rounding("float -> q16", (double)f, q, &fails);
        /* its exact decimal expansion must give the same Q16.16 */
        snprintf(txt, sizeof txt, "%.160f", (double)f);
        rc = fxr_ply_dec_q16((const uint8_t *)txt, strlen(txt), &qd, &neg);
        if ((rc != FXR_PLY_OK || qd != q) && fails++ < 5)
            FXR_CHECK_EQ_INT(txt, qd, q);
    }
    FXR_CHECK_EQ_INT("failures", fails, 0);
    FXR_CHECK_GE("in-range samples", in_range, 30000);
    {
        fxr_q16 q;
        bool neg;
        FXR_CHECK_EQ_INT("+inf", fxr_ply_f32_q16(0x7F800000u, &q, &neg), FXR_PLY_E_NOT_FINITE);
        FXR_CHECK_EQ_INT("nan", fxr_ply_f32_q16(0x7FC00000u, &q, &neg), FXR_PLY_E_NOT_FINITE);
        FXR_CHECK_EQ_INT("-32768", fxr_ply_f32_q16(0xC7000000u, &q, &neg), FXR_PLY_OK);
        FXR_CHECK_EQ_INT("-32768 value", q, INT32_MIN);
        FXR_CHECK_EQ_INT("+32768", fxr_ply_f32_q16(0x47000000u, &q, &neg), FXR_PLY_E_Q16_RANGE);
    }
}

FXR_TEST(ply_double_bits)
{
    uint64_t st = 0x5678;
    int fails = 0, n;
    static char txt[1300];
    for (n = 0; n < 100000; n++) {
        uint64_t e = 1023 - 40 + fxr_rand_u64(&st) % 56;
        uint64_t bits = (fxr_rand_u64(&st) & 0x800FFFFFFFFFFFFFull) | (e << 52);
        double d;
        fxr_q16 q = 0, qd = 0;
        bool neg;
        int rc;
        memcpy(&d, &bits, 8);
        rc = fxr_ply_f64_q16(bits, &q, &neg);
        if (ldexp(d, 16) >= 2147483647.5 || ldexp(d, 16) < -2147483648.5) {
            if (rc != FXR_PLY_E_Q16_RANGE && fails++ < 5)
                FXR_CHECK_EQ_INT("double out of range", rc, FXR_PLY_E_Q16_RANGE);
            continue;
        }
        if (rc != FXR_PLY_OK) {
            if (fails++ < 5)
                FXR_CHECK_EQ_INT("double in range", rc, FXR_PLY_OK);
            continue;
        }
        check_rounding("double -> q16", d, q, &fails);
        if (n % 10 == 0) {
            snprintf(txt, sizeof txt, "%.1100f", d);   /* glibc prints the exact value */
            rc = fxr_ply_dec_q16((const uint8_t *)txt, strlen(txt), &qd, &neg);
            if ((rc != FXR_PLY_OK || qd != q) && fails++ < 5)
                FXR_CHECK_EQ_INT("exact decimal of a double", qd, q);
        }
    }
    FXR_CHECK_EQ_INT("failures", fails, 0);
}
