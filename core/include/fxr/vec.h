/* fxr vectors and matrices (Q16.16 unless the name says q14).
 *
 * Matrices are row-major, m[4*row + col], and act on column vectors
 * (v' = M v), as in the GL specification's notation: clip = P * V * M * p.
 * Products accumulate in 64 bits and round once per element; results that
 * leave the Q16.16 range saturate (they never wrap).
 * No function takes or returns a struct by value, so no compiler-generated
 * memcpy appears on MCU targets; output arguments may alias inputs.
 */
#ifndef FXR_VEC_H
#define FXR_VEC_H

#include "fxr/fixed.h"

typedef struct { fxr_q16 x, y, z; } fxr_vec3;
typedef struct { fxr_q16 x, y, z, w; } fxr_vec4;
typedef struct { fxr_q14 x, y, z; } fxr_vec3q14;   /* unit vectors, Q1.14 */
typedef struct { fxr_q16 m[16]; } fxr_mat4;
typedef struct { fxr_q16 m[9]; } fxr_mat3;

static inline void fxr_vec3_set(fxr_vec3 *v, fxr_q16 x, fxr_q16 y, fxr_q16 z) { v->x = x; v->y = y; v->z = z; }
static inline void fxr_vec3_copy(fxr_vec3 *d, const fxr_vec3 *s) { d->x = s->x; d->y = s->y; d->z = s->z; }
static inline void fxr_vec4_copy(fxr_vec4 *d, const fxr_vec4 *s) { d->x = s->x; d->y = s->y; d->z = s->z; d->w = s->w; }

void fxr_vec3_add(fxr_vec3 *out, const fxr_vec3 *a, const fxr_vec3 *b);  /* saturating */
void fxr_vec3_sub(fxr_vec3 *out, const fxr_vec3 *a, const fxr_vec3 *b);  /* saturating */
void fxr_vec3_scale(fxr_vec3 *out, const fxr_vec3 *a, fxr_q16 s);        /* saturating */
/* Dot product in Q32.32, exact.  Cannot overflow while every component is
   within +-16384.0 (the sum of three products stays below 2^63). */
int64_t fxr_vec3_dot64(const fxr_vec3 *a, const fxr_vec3 *b);
fxr_q16 fxr_vec3_dot(const fxr_vec3 *a, const fxr_vec3 *b);              /* rounded, saturating */
void fxr_vec3_cross(fxr_vec3 *out, const fxr_vec3 *a, const fxr_vec3 *b); /* rounded, saturating */
/* |a| rounded to nearest (exact integer square root of the 64-bit sum). */
fxr_q16 fxr_vec3_length(const fxr_vec3 *a);
/* a / |a|.  Scales the input up or down first so the result keeps full
   precision for any nonzero Q16.16 vector, including lengths of a few LSB.
   Returns false (and writes 0,0,0) for the zero vector. */
bool fxr_vec3_normalize(fxr_vec3 *out, const fxr_vec3 *a);
/* Same, to a Q1.14 unit vector. */
bool fxr_vec3_normalize_q14(fxr_vec3q14 *out, const fxr_vec3 *a);

void fxr_mat4_identity(fxr_mat4 *m);
void fxr_mat4_copy(fxr_mat4 *d, const fxr_mat4 *s);
void fxr_mat4_mul(fxr_mat4 *out, const fxr_mat4 *a, const fxr_mat4 *b);   /* out = a b */
void fxr_mat4_mul_vec4(fxr_vec4 *out, const fxr_mat4 *m, const fxr_vec4 *v);
/* out = M (p, 1): the point form used for every vertex. */
void fxr_mat4_mul_point(fxr_vec4 *out, const fxr_mat4 *m, const fxr_vec3 *p);
/* out = upper 3x3 of M times d (directions: w = 0). */
void fxr_mat4_mul_dir(fxr_vec3 *out, const fxr_mat4 *m, const fxr_vec3 *d);

/* The normal matrix: cofactor matrix of M's upper 3x3 times sign(det), i.e.
   det * inverse-transpose, which has the direction of the inverse-transpose
   with no division (normals are renormalised after use).  All entries are
   scaled by a common power of two so the largest is in [0.5, 1]: only
   directions matter, and 16 significant bits give a direction error of
   about 5 * 2^-16 rad times the condition number (docs/fixed-point.md). */
void fxr_mat3_normal_from_mat4(fxr_mat3 *out, const fxr_mat4 *m);
void fxr_mat3_mul_vec3(fxr_vec3 *out, const fxr_mat3 *m, const fxr_vec3 *v);

#endif /* FXR_VEC_H */
