/* Internal to the PLY reader (ply.c, ply_num.c): number conversion. */
#ifndef FXR_PLY_INTERNAL_H
#define FXR_PLY_INTERNAL_H

#include "fxr/ply.h"

/* IEEE-754 binary32 / binary64 bits -> Q16.16 (rounded, ties toward +inf).
   *neg = sign bit.  Returns FXR_PLY_OK, FXR_PLY_E_Q16_RANGE (out holds
   nothing) or FXR_PLY_E_NOT_FINITE. */
int fxr_ply_f32_q16(uint32_t bits, fxr_q16 *out, bool *neg);
int fxr_ply_f64_q16(uint64_t bits, fxr_q16 *out, bool *neg);
/* ASCII decimal [+-]digits[.digits][(e|E)[+-]digits] (at least one mantissa
   digit) -> Q16.16, exactly rounded.  Returns FXR_PLY_OK, FXR_PLY_E_NUMBER
   (not that syntax) or FXR_PLY_E_Q16_RANGE (*neg says which side). */
int fxr_ply_dec_q16(const uint8_t *s, size_t n, fxr_q16 *out, bool *neg);
/* ASCII integer [+-]digits -> int64.  FXR_PLY_E_NUMBER for other syntax,
   FXR_PLY_E_VALUE_RANGE when |v| >= 2^40 (larger than any PLY type). */
int fxr_ply_dec_int(const uint8_t *s, size_t n, int64_t *out);

#endif
