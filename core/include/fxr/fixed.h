/* fxr fixed-point scalars.
 *
 * Formats (the only two the core's public API uses for real numbers):
 *   fxr_q16  Q16.16 in int32_t: range [-32768, 32768), step 2^-16 = 1.53e-5.
 *            Positions, matrix entries, distances, anything unbounded.
 *   fxr_q14  Q1.14 in int32_t (fits int16_t storage): 1.0 = 16384, range
 *            [-2, 2).  Unit vectors (normals, light directions), cosines,
 *            colours and reflectances.  The product of two Q1.14 values fits
 *            int32 (Q2.28), so the shading path needs no 64-bit multiply.
 *   fxr_angle binary angle: 65536 units = one full turn (wraps freely).
 *
 * Rounding: every narrowing operation rounds to nearest, ties toward +inf
 * ((x + half) >> n with an arithmetic shift), except the divisions
 * (fxr_div, fxr_div64_round, fxr_angle_from_deg), which round ties away
 * from zero.  "Saturating" functions clamp
 * to [FXR_Q16_MIN, FXR_Q16_MAX] instead of wrapping; the others document the
 * range of inputs for which they cannot overflow.
 *
 * Arithmetic right shift of negative values is implementation-defined in C99;
 * every compiler fxr supports (GCC, Clang, for x86-64, ARM, RISC-V) shifts
 * arithmetically, and host_tests/test_fixed.c checks it.
 */
#ifndef FXR_FIXED_H
#define FXR_FIXED_H

#include <stdint.h>
#include <stdbool.h>
#include <stddef.h>
#include "fxr/config.h"

typedef int32_t fxr_q16;
typedef int32_t fxr_q14;
typedef uint32_t fxr_angle;

#define FXR_Q16_ONE   ((fxr_q16)65536)
#define FXR_Q16_HALF  ((fxr_q16)32768)
#define FXR_Q16_MAX   ((fxr_q16)INT32_MAX)
#define FXR_Q16_MIN   ((fxr_q16)INT32_MIN)
#define FXR_Q14_ONE   ((fxr_q14)16384)
#define FXR_ANGLE_TURN 65536u

/* Integer constant to Q16.16 (compile-time constants only). */
#define FXR_Q16_INT(i) ((fxr_q16)((int32_t)(i) * 65536))

static inline fxr_q16 fxr_q16_from_int(int32_t i) { return (fxr_q16)((uint32_t)i << 16); }

/* Round to nearest integer (ties toward +inf).  Exact for all inputs. */
static inline int32_t fxr_q16_round(fxr_q16 a) { return (int32_t)(((int64_t)a + 32768) >> 16); }
static inline int32_t fxr_q16_floor(fxr_q16 a) { return a >> 16; }

static inline fxr_q16 fxr_sat64(int64_t v)
{
    return v > INT32_MAX ? FXR_Q16_MAX : v < INT32_MIN ? FXR_Q16_MIN : (fxr_q16)v;
}

static inline fxr_q16 fxr_add_sat(fxr_q16 a, fxr_q16 b) { return fxr_sat64((int64_t)a + b); }
static inline fxr_q16 fxr_sub_sat(fxr_q16 a, fxr_q16 b) { return fxr_sat64((int64_t)a - b); }

/* a*b, rounded to nearest.  Error <= 2^-17 (half an LSB).  Overflows (wraps)
   when |a*b| >= 32768: use fxr_mul_sat where that can happen. */
static inline fxr_q16 fxr_mul(fxr_q16 a, fxr_q16 b)
{
    return (fxr_q16)(((int64_t)a * b + 32768) >> 16);
}

/* a*b rounded to nearest and clamped to the Q16.16 range.  Error <= 2^-17
   inside the range. */
static inline fxr_q16 fxr_mul_sat(fxr_q16 a, fxr_q16 b)
{
    return fxr_sat64(((int64_t)a * b + 32768) >> 16);
}

/* Q16.16 times Q1.14 -> Q16.16, rounded.  Cannot overflow for |b| <= 1.0. */
static inline fxr_q16 fxr_mul_q14(fxr_q16 a, fxr_q14 b)
{
    return (fxr_q16)(((int64_t)a * b + 8192) >> 14);
}

/* Q1.14 times Q1.14 -> Q1.14 in 32 bits, rounded.  Exact range: |a|,|b| < 2. */
static inline fxr_q14 fxr_q14_mul(fxr_q14 a, fxr_q14 b)
{
    return (a * b + 8192) >> 14;
}

/* Q16.16 -> Q1.14, rounded.  For |a| < 2 (the Q1.14 range); a > INT32_MAX - 2
   would overflow the + 2. */
static inline fxr_q14 fxr_q14_from_q16(fxr_q16 a) { return (fxr_q14)((a + 2) >> 2); }
static inline fxr_q16 fxr_q16_from_q14(fxr_q14 a) { return (fxr_q16)((uint32_t)a << 2); }

/* a/b rounded to nearest (ties away from zero), saturated to the Q16.16 range; b == 0 gives
   FXR_Q16_MAX or FXR_Q16_MIN by the sign of a (0/0 gives 0).  Error <= 2^-17
   when the true quotient is in range.  Costs a 64-bit divide: per vertex or
   per triangle, never per pixel. */
fxr_q16 fxr_div(fxr_q16 a, fxr_q16 b);

/* Signed 64/64 division rounded to nearest (ties away from zero).  d != 0. */
int64_t fxr_div64_round(int64_t n, int64_t d);

/* 1/x, x > 0 in Q16.16, by table seed + FXR_RSQRT_NEWTON Newton steps, with
   no divide instruction.  Saturates to FXR_Q16_MAX for x = 2^-16 (1/x =
   65536 does not fit); x = 2^-15 (1/x = 32768) gives FXR_Q16_MAX or a value
   just below it within the relative bound; returns FXR_Q16_MAX for x <= 0.  Relative error bound in docs/fixed-point.md. */
fxr_q16 fxr_recip(fxr_q16 x);

/* 1/sqrt(x), x > 0 in Q16.16, by table seed + FXR_RSQRT_NEWTON Newton steps.
   Result in Q16.16, saturating (x <= 0 gives FXR_Q16_MAX). */
fxr_q16 fxr_rsqrt(fxr_q16 x);

/* Same on a 64-bit Q32.32 argument (e.g. a squared length computed in 64
   bits), result in Q16.16, saturating (x < 4 * 2^-32, whose result would be
   >= 32768, gives FXR_Q16_MAX or just below it). */
fxr_q16 fxr_rsqrt64(uint64_t x_q32);

/* sqrt(x) for x >= 0 in Q16.16, exact rounding to nearest (integer
   square root of x << 16).  x < 0 gives 0. */
fxr_q16 fxr_sqrt(fxr_q16 x);

/* Integer square root of a 64-bit value: floor(sqrt(v)). */
uint32_t fxr_isqrt64(uint64_t v);

/* sin/cos of a binary angle, Q16.16 result in [-1, 1].  Quarter-wave table
   of 256 entries with linear interpolation: error <= 2.5e-5 (measured value
   in docs/fixed-point.md). */
fxr_q16 fxr_sin(fxr_angle a);
fxr_q16 fxr_cos(fxr_angle a);

/* Degrees (Q16.16) to a binary angle, rounded. */
static inline fxr_angle fxr_angle_from_deg(fxr_q16 deg)
{
    /* 65536/360 turns per degree: angle = deg * 65536 / 360 / 65536. */
    int64_t v = (int64_t)deg * 65536;
    int64_t q = v >= 0 ? (v + 180 * 65536) / (360 * 65536) : -((-v + 180 * 65536) / (360 * 65536));
    return (fxr_angle)(uint32_t)(int32_t)q & 0xFFFFu;
}

/* Count leading zeros of a nonzero 32-bit value, portable. */
static inline int fxr_clz32(uint32_t v)
{
#if defined(__GNUC__)
    return __builtin_clz(v);
#else
    int n = 0;
    while (!(v & 0x80000000u)) { v <<= 1; n++; }
    return n;
#endif
}

#endif /* FXR_FIXED_H */
