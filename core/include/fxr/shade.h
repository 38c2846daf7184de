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
 */
#ifndef FXR_SHADE_H
#define FXR_SHADE_H

#include "fxr/vec.h"

/** Largest number of lights in one shader.  Values 1..16, default 8 (GL's
    minimum). */
#ifndef FXR_MAX_LIGHTS
#define FXR_MAX_LIGHTS 8
#endif
/** Entries of a power table (x^f sampled on x in [0, 1]).  Values 64, 256,
    1024; default 256. */
#ifndef FXR_POW_TABLE_SIZE
#define FXR_POW_TABLE_SIZE 256
#endif
/** Power-table lookup: 0 nearest entry, 1 linear interpolation (default). */
#ifndef FXR_POW_TABLE_LERP
#define FXR_POW_TABLE_LERP 1
#endif
/** Light types compiled in (a per-scene config turns off the unused ones). */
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
#if FXR_ENABLE_SPOT && !FXR_ENABLE_POINT
#error "FXR_ENABLE_SPOT needs FXR_ENABLE_POINT (a spot is a point light with a cone)"
#endif

typedef struct { fxr_q14 r, g, b; } fxr_rgb14;

/* x^f for x in [0, 1]: entry i = round((i / (N-1))^f * 16384), Q1.14. */
typedef struct {
    uint16_t v[FXR_POW_TABLE_SIZE + 1];   /* +1: guard entry for interpolation */
    fxr_q16 exponent;
} fxr_pow_table;

/* Builds the table by integer exponentiation (repeated squaring in Q2.30,
   fractional exponents by ... see shade_tables.c); no libm.  exponent in
   [0, 128] (Q16.16); returns false otherwise. */
bool fxr_pow_table_build(fxr_pow_table *t, fxr_q16 exponent);
/* x^f from the table, x in Q1.14 (clamped to [0, 1]). */
fxr_q14 fxr_pow_lookup(const fxr_pow_table *t, fxr_q14 x);

enum { FXR_MODEL_BLINN = 0, FXR_MODEL_PHONG = 1 };

typedef struct {
    fxr_rgb14 ambient, diffuse, specular;
    const fxr_pow_table *shininess;  /* built with the material's exponent; may be NULL when specular is 0 */
    uint8_t model;                   /* FXR_MODEL_BLINN (GL default) or FXR_MODEL_PHONG */
} fxr_material;

enum { FXR_LIGHT_DIRECTIONAL = 0, FXR_LIGHT_POINT = 1, FXR_LIGHT_SPOT = 2 };

typedef struct {
    uint8_t type;
    fxr_vec3 position;            /* point/spot: eye-space position, Q16.16 */
    fxr_vec3q14 to_light;         /* directional: unit vector TOWARD the light (= -dir), eye space */
    fxr_vec3q14 spot_dir;         /* spot: unit direction the spot points, eye space */
    fxr_q14 spot_cos_cutoff;      /* cos(cutoff) */
    const fxr_pow_table *spot_exp;/* (cos beta)^eps table; NULL means eps = 0 */
    fxr_rgb14 color, ambient;     /* diffuse = specular = color (scene format) */
    fxr_q16 kc, kl, kq;           /* attenuation 1/(kc + kl d + kq d^2) */
} fxr_light;

typedef struct {
    fxr_light light[FXR_MAX_LIGHTS];
    int nlights;
    fxr_rgb14 global_ambient;
} fxr_lighting;

/* World-space description -> eye-space fxr_light (the caller fills `world`
   with world-space position/direction fields, this transforms them by view
   (and renormalises).  Moving lights: pass view * model as `view`. */
void fxr_light_to_eye(fxr_light *eye, const fxr_light *world, const fxr_mat4 *view);

/* Lights one point: p eye-space position, n unit normal (Q1.14, need not be
   exactly unit: it is used as given - callers renormalise).  Result clamped
   to [0, 1] per channel. */
void fxr_shade(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n, fxr_rgb14 *out);

/* Face normal by cross product of (p1 - p0) x (p2 - p0) (CCW convex), and by
   Newell's method for any polygon (also non-planar or with collinear or
   duplicate vertices).  Both unnormalised; false when degenerate (zero). */
bool fxr_normal_cross(fxr_vec3 *n, const fxr_vec3 *p0, const fxr_vec3 *p1, const fxr_vec3 *p2);
bool fxr_normal_newell(fxr_vec3 *n, const fxr_vec3 *pts, const uint32_t *idx, int count);

#endif /* FXR_SHADE_H */
