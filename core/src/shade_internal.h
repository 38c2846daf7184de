/* The light equation split in two (internal to the core): fxr_shade_prepare
 * does, once per material and lighting, everything that does not depend on
 * the shaded point (clamped colours, light x material products, the
 * directional lights' unit-length corrections); fxr_shade_eval lights one
 * point with it.  fxr_shade() is exactly prepare + eval, so the render path,
 * which prepares once per object, gives the same bits as fxr_shade and
 * inherits its measured error (docs/shading.md).
 */
#ifndef FXR_SHADE_INTERNAL_H
#define FXR_SHADE_INTERNAL_H
#include "fxr/shade.h"

typedef struct {
    uint8_t kind;                 /* SHL_DIR, SHL_POINT, SHL_SPOT */
    const fxr_light *l;           /* point/spot: position, attenuation, cone */
    fxr_vec3q14 s;                /* directional: unit vector toward the light */
    int32_t es;                   /* directional: |s|^2 - 1, Q2.28 */
    uint16_t la[3], lc[3];        /* light ambient, colour: clamped Q1.14 (< 2^15) */
    uint32_t ak[3];               /* la * ka, Q2.28 */
    uint32_t dk[3], sk[3];        /* lc * kd, lc * ks, Q2.28 (unrounded) */
    uint16_t dk14[3], sk14[3];    /* the same rounded to Q1.14 (< 2^15) */
    uint16_t ak14[3];             /* la * ka rounded to Q1.14 (the contribution where n.s <= 0) */
} fxr_shade_light_prep;

enum { SHL_DIR = 0, SHL_POINT = 1, SHL_SPOT = 2 };

typedef struct {
    uint16_t base[3];             /* global ambient x ka, Q1.14, clamped */
    uint16_t ga[3];               /* global ambient, clamped (vertex colours) */
    uint16_t ks[3];               /* material specular, clamped */
    const fxr_pow_table *shin;    /* NULL: no specular term */
    uint8_t model;
    uint8_t need_pos;             /* the point p is used (point/spot light, specular) */
    uint8_t simple;               /* only directional lights, no specular: the short path */
    uint8_t alldir;               /* only directional lights (fxr_shade_eval_dir applies) */
    int nl;
    fxr_shade_light_prep lp[FXR_MAX_LIGHTS];
} fxr_shade_prep;

void fxr_shade_prepare(fxr_shade_prep *P, const fxr_lighting *L, const fxr_material *m);
/* kad: NULL, or per-point ambient = diffuse colour (GL_COLOR_MATERIAL with
   GL_AMBIENT_AND_DIFFUSE, Q1.14) replacing the material's. */
void fxr_shade_eval(const fxr_shade_prep *P, const fxr_vec3 *p, const fxr_vec3q14 *n, const fxr_rgb14 *kad,
                    fxr_rgb14 *out);

/* A vector with |x|, |y|, |z| < 2^15 (any common scale), normalised to
   Q1.14 in 32-bit arithmetic: the rsqrt seed table and one Newton step,
   relative error < 2^-14 (the callers correct lengths as fxr_shade_eval
   does).  Zero gives zero. */
void fxr_unit14_fast(int32_t x, int32_t y, int32_t z, fxr_vec3q14 *o);
/* The light equation for a prep with only directional lights (alldir), the
   unit normal n and the unit view vector v given (per-pixel lighting: the
   caller interpolates and normalises them); Blinn's h is normalised with
   fxr_unit14_fast.  Otherwise the arithmetic of fxr_shade_eval. */
void fxr_shade_eval_dir(const fxr_shade_prep *P, const fxr_vec3q14 *n, const fxr_vec3q14 *v, const fxr_rgb14 *kad,
                        fxr_rgb14 *out);

#endif
