/* fxr lighting: table-driven Phong / Blinn-Phong, GL fixed-function semantics.
 *
 * Everything here is in EYE space (GL's convention; LOCAL_VIEWER = TRUE, so
 * the view vector is normalize(-p) from the true eye position at the origin).
 * Formats: positions Q16.16, unit vectors and colours Q1.14, shininess and
 * spot exponent Q16.16, attenuation coefficients Q16.16.
 *
 * Per light l (GL 1.x, section 2.14.1 "Lighting"):
 *   c += att_l * spot_l * ( Ia_l*ka + max(0, n.s) Id_l*kd + [n.s > 0] (x)^f Is_l*ks )
 * with x = r.v (model PHONG, r = 2(n.s)n - s) or x = n.h (model BLINN,
 * h = normalize(s + v)); plus the global ambient Ia*ka.  The result is
 * clamped to [0, 1] per channel.  Powers x^f and (cos beta)^eps come from
 * caller-built tables (fxr_pow_table) indexed by the cosine.
 *
 * Precisely (this is what host_tests/test_shade.c evaluates in double):
 *   s = normalize(P_l - p) (point, spot) or normalize(to_light) (directional);
 *       s = 0 when P_l == p.  v = normalize(-p), v = 0 when p == 0.
 *   h = normalize(s + v), h = 0 when s + v == 0.  spot_dir is normalised too;
 *   n is used as given (not normalised).
 *   x is clamped to [0, 1] before the power, so x^f is in [0, 1] and 0^0 = 1.
 *   att = 1 / (kc + kl d + kq d^2), d = |P_l - p|, for point and spot (1 for
 *   directional); a zero denominator gives the largest attenuation.
 *   spot = 1 when spot_cos_cutoff <= -1 (GL's cutoff 180), else 0 when
 *   -s.spot_dir < spot_cos_cutoff, else (-s.spot_dir)^eps.
 * Ranges for which the error bounds of docs/shading.md hold and nothing
 * overflows: positions within +-16384 (so P_l - p fits Q16.16), colours in
 * [0, 1] for materials and [0, 2) for lights (fxr_*_check), coefficients >= 0.
 * Outside them the result stays finite and in [0, 1] (saturating arithmetic).
 */
#ifndef FXR_SHADE_H
#define FXR_SHADE_H

#include <stddef.h>
#include "fxr/vec.h"

/** Largest number of lights in one shader.  Values 1..16, default 8 (GL's
    minimum). */
#ifndef FXR_MAX_LIGHTS
#define FXR_MAX_LIGHTS 8
#endif
/** Entries of a power table (x^f sampled on [x0, 1], see
    FXR_POW_TABLE_RANGE).  Values 64, 256, 1024; default 256 (532 bytes per
    table). */
#ifndef FXR_POW_TABLE_SIZE
#define FXR_POW_TABLE_SIZE 256
#endif
/** Power-table lookup: 0 nearest entry, 1 linear interpolation (default). */
#ifndef FXR_POW_TABLE_LERP
#define FXR_POW_TABLE_LERP 1
#endif
/** Range the power table samples.  0: x in [0, 1].  1 (default): x in
    [x0, 1], where x0 is the smallest x with x^f >= 2^-15 (half a Q1.14 LSB;
    below it the lookup returns 0).  For f = 128, x0 = 0.922, so the entries
    are 13x denser where the curve is steep: with 256 entries and linear
    interpolation the measured table error drops from 0.025 to 2.4e-4
    (docs/shading.md has the table for every size and mode). */
#ifndef FXR_POW_TABLE_RANGE
#define FXR_POW_TABLE_RANGE 1
#endif
/** Light types compiled in (a per-scene config turns off the unused ones).
    Values 0/1, default 1 each; fxr_shade skips lights of a type compiled
    out and fxr_light_check reports them. */
#ifndef FXR_ENABLE_DIRECTIONAL
#define FXR_ENABLE_DIRECTIONAL 1
#endif
#ifndef FXR_ENABLE_POINT
#define FXR_ENABLE_POINT 1
#endif
#ifndef FXR_ENABLE_SPOT
#define FXR_ENABLE_SPOT 1
#endif
/** Specular term compiled in (1, default) or out (0: no material may have a
    nonzero specular colour; fxr_material_check reports it). */
#ifndef FXR_ENABLE_SPECULAR
#define FXR_ENABLE_SPECULAR 1
#endif

#if FXR_MAX_LIGHTS < 1 || FXR_MAX_LIGHTS > 16
#error "FXR_MAX_LIGHTS must be 1..16"
#endif
#if FXR_POW_TABLE_SIZE != 64 && FXR_POW_TABLE_SIZE != 256 && FXR_POW_TABLE_SIZE != 1024
#error "FXR_POW_TABLE_SIZE must be 64, 256 or 1024"
#endif
#if FXR_POW_TABLE_LERP != 0 && FXR_POW_TABLE_LERP != 1
#error "FXR_POW_TABLE_LERP must be 0 (nearest) or 1 (linear)"
#endif
#if FXR_POW_TABLE_RANGE != 0 && FXR_POW_TABLE_RANGE != 1
#error "FXR_POW_TABLE_RANGE must be 0 ([0, 1]) or 1 ([x0, 1])"
#endif
#if FXR_ENABLE_SPOT && !FXR_ENABLE_POINT
#error "FXR_ENABLE_SPOT needs FXR_ENABLE_POINT (a spot is a point light with a cone)"
#endif

typedef struct { fxr_q14 r, g, b; } fxr_rgb14;

/** Index type of meshes: 16 (default, <= 65535 vertices per mesh) or 32.
    (Declared here rather than in render.h because fxr_normals_vertex takes
    mesh indices.) */
#ifndef FXR_INDEX_BITS
#define FXR_INDEX_BITS 16
#endif
#if FXR_INDEX_BITS == 16
typedef uint16_t fxr_index;
#elif FXR_INDEX_BITS == 32
typedef uint32_t fxr_index;
#else
#error "FXR_INDEX_BITS must be 16 or 32"
#endif

/* x^f for x in [x0, 1] (x0 = 0 when FXR_POW_TABLE_RANGE is 0): with
   N = FXR_POW_TABLE_SIZE, entry i = round(x_i^f * 16384) (Q1.14) at
   x_i = x0 + i (1 - x0) / (N-1); x < x0 gives 0.  The lookup maps x to the
   fractional index (x - x0) * mul >> pshift (Q.16, x in Q2.28) with two
   32-bit multiplies (14-bit halves of x - x0); no division at lookup time. */
typedef struct {
    uint16_t v[FXR_POW_TABLE_SIZE + 1];   /* +1: guard entry for interpolation */
    fxr_q16 exponent;
    int32_t x0;                           /* Q2.28 lower end of the sampled range */
    uint32_t mul;                         /* index scale, in [2^17, 2^18) */
    uint8_t pshift;                       /* >= 14 */
} fxr_pow_table;

/* Builds the table by integer exponentiation in Q2.30, no libm: x^n by
   repeated squaring for the integer part n of the exponent, and for the
   fractional part (16 bits) x^(b1/2 + b2/4 + ...) = product of repeated
   integer square roots sqrt(x), sqrt(sqrt(x)), ... for the set bits.  Cost:
   N * (up to 7 multiplies + one isqrt64 per fractional bit used), plus a
   28-step bisection for x0 and two 64-bit divisions: scene set-up, not per
   pixel.  exponent in [0, 128] (Q16.16); returns false otherwise. */
bool fxr_pow_table_build(fxr_pow_table *t, fxr_q16 exponent);
/* x^f from the table, x in Q1.14 (clamped to [0, 1]). */
fxr_q14 fxr_pow_lookup(const fxr_pow_table *t, fxr_q14 x);
/* Same with x in Q2.28 (clamped to [0, 1]): the shader computes cosines as
   exact Q2.28 dot products of Q1.14 vectors and keeps those bits, because
   d(x^f)/dx = f = 128 turns one Q1.14 step of x into 0.8/255 of output. */
fxr_q14 fxr_pow_lookup28(const fxr_pow_table *t, int32_t x28);

enum { FXR_MODEL_BLINN = 0, FXR_MODEL_PHONG = 1 };

typedef struct {
    fxr_rgb14 ambient, diffuse, specular;  /* Q1.14, each in [0, 1] */
    const fxr_pow_table *shininess;  /* built with the material's exponent; may be NULL when specular is 0 */
    uint8_t model;                   /* FXR_MODEL_BLINN (GL default) or FXR_MODEL_PHONG */
} fxr_material;

/* NULL when m is usable, else a one-line reason (colour outside [0, 1],
   unknown model, specular colour without a shininess table, specular colour
   while FXR_ENABLE_SPECULAR is 0).  fxr_shade does not check: it treats a
   missing table as no specular term. */
const char *fxr_material_check(const fxr_material *m);

enum { FXR_LIGHT_DIRECTIONAL = 0, FXR_LIGHT_POINT = 1, FXR_LIGHT_SPOT = 2 };

typedef struct {
    uint8_t type;
    fxr_vec3 position;            /* point/spot: eye-space position, Q16.16 */
    fxr_vec3q14 to_light;         /* directional: unit vector TOWARD the light (= -dir), eye space */
    fxr_vec3q14 spot_dir;         /* spot: unit direction the spot points, eye space */
    fxr_q14 spot_cos_cutoff;      /* cos(cutoff) */
    const fxr_pow_table *spot_exp;/* (cos beta)^eps table; NULL means eps = 0 */
    fxr_rgb14 color, ambient;     /* diffuse = specular = color (scene format), Q1.14 in [0, 2) */
    fxr_q16 kc, kl, kq;           /* attenuation 1/(kc + kl d + kq d^2), each >= 0 */
} fxr_light;

/* NULL when l is usable, else a one-line reason: type unknown or compiled
   out (FXR_ENABLE_*), colour outside [0, 2), negative attenuation
   coefficient, spot cutoff cosine outside [0, 1] (GL: cutoff 0..90 degrees)
   other than -1 (cutoff 180 = no cone), zero direction.  fxr_shade skips a
   light of a compiled-out type and treats negative coefficients as 0. */
const char *fxr_light_check(const fxr_light *l);

typedef struct {
    fxr_light light[FXR_MAX_LIGHTS];
    int nlights;
    fxr_rgb14 global_ambient;
} fxr_lighting;

/* World-space description -> eye-space fxr_light (the caller fills `world`
   with world-space position/direction fields, this transforms them by view
   (and renormalises).  Moving lights: pass view * model as `view`.
   Positions as points (the matrix must be affine: last row 0 0 0 1),
   to_light and spot_dir by the upper 3x3, renormalised to Q1.14 (a zero
   direction stays zero).  Every other field is copied; eye may equal world. */
void fxr_light_to_eye(fxr_light *eye, const fxr_light *world, const fxr_mat4 *view);

/* Lights one point: p eye-space position, n unit normal (Q1.14, need not be
   exactly unit: it is used as given - callers renormalise).  Result clamped
   to [0, 1] per channel.  Cost per light: 32-bit multiplies for the dot
   products and colours; the normalisations (s for point/spot lights, v once
   per call when the material has a specular term, h for Blinn) use
   fxr_rsqrt64 and a few 32x32->64 multiplies; attenuation needs no division
   (fxr_recip on a normalised mantissa).  Cortex-M0 instruction counts per
   case are in docs/shading.md. */
void fxr_shade(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n, fxr_rgb14 *out);

/* Face normal by cross product of (p1 - p0) x (p2 - p0) (CCW convex), and by
   Newell's method for any polygon (also non-planar or with collinear or
   duplicate vertices).  Both unnormalised; false when degenerate (zero).
   Both are computed exactly in 64 bits (coordinates relative to the first
   vertex, pre-shifted only when the extent needs it) and returned scaled by
   a power of two so the largest component is in [0.5, 1] (raw 2^15..2^16):
   the direction keeps 16 bits for tiny and huge polygons alike, the
   magnitude is NOT the area (as fxr_mat3_normal_from_mat4, only the
   direction matters; normalise with fxr_vec3_normalize_q14).  Newell's
   vertices are pts[idx[i]], i < count, or pts[i] when idx is NULL (the
   caller guarantees the indices are valid); count < 3 gives false. */
bool fxr_normal_cross(fxr_vec3 *n, const fxr_vec3 *p0, const fxr_vec3 *p1, const fxr_vec3 *p2);
bool fxr_normal_newell(fxr_vec3 *n, const fxr_vec3 *pts, const uint32_t *idx, int count);

/* Vertex normals of an indexed triangle mesh: each vertex gets the
   normalised sum of the UNIT face normals of its non-degenerate triangles
   (not area-weighted: a fixed-point area weighting needs one scale for the
   whole mesh, which zeroes the normals of small triangles next to big ones;
   unit weights are scale-free).  out[nverts] is caller-provided and also
   the accumulator (no scratch).  Returns the number of vertices left with a
   zero normal (no usable triangle, or the face normals cancel), or -1 when
   an index is >= nverts or a pointer is NULL with a nonzero count (then out
   is all zeros). */
int fxr_normals_vertex(fxr_vec3q14 *out, const fxr_vec3 *pos, uint32_t nverts,
                       const fxr_index *tri, uint32_t ntris);

#endif /* FXR_SHADE_H */
