/* Shared helpers of the accuracy tests (test_fixed.c, test_vec.c,
 * test_transform.c): a machine-readable record of every measured worst case,
 * and random inputs.
 *
 * FXR_MEASURE_LE(table, quantity, format, range, measured, bound, unit)
 * checks measured <= bound like FXR_CHECK_LE and, when the environment
 * variable FXR_MEASURE is set, prints one line
 *
 *   FXR-MEASURE<TAB>table<TAB>quantity<TAB>format<TAB>range<TAB>bound<TAB>measured<TAB>unit
 *
 * fxr_measure_print(..., NAN, ...) records a value without asserting a bound
 * (printed as "-").  scripts/gen-fixed-point-doc collects these lines into the tables of
 * docs/fixed-point.md, so the page shows what the tests measured.
 */
#ifndef FXR_MEASURE_H
#define FXR_MEASURE_H

#include "check.h"
#include "fxr/config.h"
#include <math.h>
#include <stdlib.h>

static inline void fxr_measure_print(const char *table, const char *quantity, const char *format,
                                     const char *range, double measured, double bound, const char *unit)
{
    if (!getenv("FXR_MEASURE"))
        return;
    char b[32];
    if (isnan(bound))                     /* informational: no bound asserted */
        snprintf(b, sizeof b, "-");
    else
        snprintf(b, sizeof b, "%.4g", bound);
    printf("FXR-MEASURE\t%s\t%s\t%s\t%s\t%s\t%.4g\t%s\n", table, quantity, format, range, b, measured, unit);
}

#define FXR_MEASURE_LE(table, quantity, format, range, measured, bound, unit)        \
    do { double fxr_mm_ = (measured), fxr_mb_ = (bound);                              \
         FXR_CHECK_LE(quantity, fxr_mm_, fxr_mb_);                                    \
         fxr_measure_print(table, quantity, format, range, fxr_mm_, fxr_mb_, unit); } while (0)

#define FXR_PI 3.14159265358979323846
#define FXR_SEED 0x5EEDF1A5C0FFEEull
#define FXR_NRAND 100000

static inline double fxr_q16_to_d(int32_t v) { return (double)v / 65536.0; }

/* Nearest Q16.16 to a double, clamped to the int32 range (test-side only). */
static inline int32_t fxr_d_to_q16(double v)
{
    double r = floor(v * 65536.0 + 0.5);
    if (r > 2147483647.0) return INT32_MAX;
    if (r < -2147483648.0) return INT32_MIN;
    return (int32_t)r;
}

/* Uniform raw int32 in [lo, hi]. */
static inline int32_t fxr_rand_i32(uint64_t *s, int32_t lo, int32_t hi)
{
    uint64_t span = (uint64_t)((int64_t)hi - lo) + 1;
    return (int32_t)((int64_t)lo + (int64_t)(fxr_rand_u64(s) % span));
}

/* Raw magnitude log-uniform in [1, 2^bits), random sign when sign != 0:
   reaches tiny values (a few LSB) as often as large ones. */
static inline int64_t fxr_rand_logmag(uint64_t *s, int bits, int sign)
{
    int b = 1 + (int)(fxr_rand_u64(s) % (uint64_t)bits);   /* 1..bits */
    uint64_t v = fxr_rand_u64(s) >> (64 - b);
    v |= (uint64_t)1 << (b - 1);
    int64_t r = (int64_t)v;
    if (sign && (fxr_rand_u64(s) & 1))
        r = -r;
    return r;
}

/* Relative error of the table seed + FXR_RSQRT_NEWTON Newton steps, from
   the seed intervals of tools/gen_tables.py: recip 1/64 wide on [1,2)
   (e0 <= 1/128 + rounding), rsqrt 1/32 wide on [1,4) (e0 <= 0.0078);
   recip squares the error each step, rsqrt multiplies e^2 by 1.5.  Plus the
   truncations of the Q2.30 steps (a few 2^-30). */
static inline double fxr_newton_rel_bound(int rsqrt)
{
    double e = 0.0079;
    for (int i = 0; i < FXR_RSQRT_NEWTON; i++)
        e = rsqrt ? 1.5 * e * e : e * e;
    return e + 8.0 / 1073741824.0;
}

/* Error bound of fxr_vec3_normalize in LSB of the output format (one =
   2^-frac): the rsqrt64 seed (Q16.16, FXR_RSQRT_NEWTON steps) refined by one
   Q2.30 Newton step, then one rounding. */
static inline double fxr_normalize_bound(int frac)
{
    double e0 = fxr_newton_rel_bound(1) + 1.0 / (131072.0 * 0.288);
    double e1 = 1.5 * e0 * e0 + 8.0 / 1073741824.0;
    return 0.5 + e1 * ldexp(1.0, frac) + 1e-6;
}

#endif
