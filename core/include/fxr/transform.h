/* fxr transformation pipeline: model, view, projection, clip, perspective
 * divide, viewport, 16-bit pseudodepth.
 *
 * Spaces and formats (GL conventions, right-handed, camera looks down -z):
 *   object/world/eye   fxr_vec3/fxr_vec4, Q16.16
 *   clip               fxr_vec4 Q16.16 (x, y, z, w); inside is -w <= x,y,z <= w
 *   window x, y        int32 in 1/2^FXR_SUBPIXEL_BITS pixel units, origin at the
 *                      TOP-left corner of the framebuffer, y down (memory order);
 *                      pixel (i, j) has its centre at (i + 0.5, j + 0.5).  This is
 *                      GL's window space with y flipped: y_fxr = H - y_gl.
 *   window depth       int32 "z14": depth in 16-bit buffer units with 14 fraction
 *                      bits, 0 = near plane, 65535 << 14 = far plane; GL maps NDC
 *                      z in [-1, 1] to [0, 1] and the 16-bit buffer stores
 *                      round(65535 * z_w), which is what (z14 + 2^13) >> 14 gives.
 */
#ifndef FXR_TRANSFORM_H
#define FXR_TRANSFORM_H

#include "fxr/vec.h"

#define FXR_SUBPIXEL_ONE (1 << FXR_SUBPIXEL_BITS)
#define FXR_Z14_FAR ((int32_t)65535 << 14)

/* Model transforms: each builds the matrix (it does not multiply into one). */
void fxr_mat4_translate(fxr_mat4 *m, fxr_q16 x, fxr_q16 y, fxr_q16 z);
void fxr_mat4_scale(fxr_mat4 *m, fxr_q16 x, fxr_q16 y, fxr_q16 z);
/* Rotation by angle about axis (need not be unit; zero axis gives identity),
   as glRotate. */
void fxr_mat4_rotate(fxr_mat4 *m, fxr_angle angle, const fxr_vec3 *axis);
/* View matrix of gluLookAt(eye, target, up).  Returns false (identity) when
   eye == target or up is parallel to the view direction.  target - eye must
   fit Q16.16 (it saturates otherwise, bending the view direction): keep
   both within +-16384.  The side vector's error grows as 1 / sin(angle
   between up and the view direction) (docs/fixed-point.md). */
bool fxr_mat4_look_at(fxr_mat4 *m, const fxr_vec3 *eye, const fxr_vec3 *target, const fxr_vec3 *up);
/* Projection (glFrustum / glOrtho / gluPerspective).  The x, y and w rows
   live in a Q16.16 matrix; the depth row z_c = za z_e + zb (both GL forms:
   perspective and ortho) is kept apart in Q32.32, because a Q16.16 entry
   such as -2/(f-n) = -0.002 would carry a 0.4% error (250 LSB of depth),
   and because near planes like 0.01 are not Q16.16 numbers: the builders
   below derive za, zb from the Q16.16 n and f with one rounding; a host
   that knows the true near/far (a double scene file) may overwrite za, zb
   with round(A 2^32), round(B 2^32) of GL's
     perspective A = -(f+n)/(f-n), B = -2fn/(f-n);  ortho A = -2/(f-n), B = -(f+n)/(f-n)
   (docs/fixed-point.md). */
typedef struct {
    fxr_mat4 m;        /* full GL matrix (row 2 rounded: informational only) */
    fxr_q16 n, f;      /* near and far distances */
    bool ortho;
    int64_t za, zb;    /* depth row, Q32.32: z_c = za z_e + zb */
} fxr_projection;

/* Return false for degenerate volumes (l == r, b == t, n == f; n <= 0 or
   f <= n for perspective) and leave p untouched.  Perspective volumes also
   need n + f < 32768 (so the exact depth row cannot overflow int64). */
bool fxr_projection_frustum(fxr_projection *p, fxr_q16 l, fxr_q16 r, fxr_q16 b, fxr_q16 t, fxr_q16 n, fxr_q16 f);
bool fxr_projection_ortho(fxr_projection *p, fxr_q16 l, fxr_q16 r, fxr_q16 b, fxr_q16 t, fxr_q16 n, fxr_q16 f);
/* gluPerspective(fovy, aspect, n, f), fovy a binary angle in (0, half turn). */
bool fxr_projection_perspective(fxr_projection *p, fxr_angle fovy, fxr_q16 aspect, fxr_q16 n, fxr_q16 f);
/* clip = P * (eye, 1), saturating; z from the Q32.32 depth row with one
   rounding. */
void fxr_projection_apply(fxr_vec4 *clip, const fxr_projection *p, const fxr_vec3 *eye);

/* Viewport: the framebuffer rectangle the NDC square maps to (pixels). */
typedef struct {
    int32_t x, y;          /* top-left corner, pixels */
    int32_t width, height; /* pixels, >= 1 */
} fxr_viewport;

/* A vertex after the perspective divide and viewport transform. */
typedef struct {
    int32_t x, y;  /* subpixel units, y down */
    int32_t z14;   /* depth, 16-bit units << 14 */
} fxr_window;

/* 6-bit clip-space outcode: bit 0 x<-w, 1 x>w, 2 y<-w, 3 y>w, 4 z<-w (near),
   5 z>w (far).  A vertex with w <= 0 has at least one bit set. */
enum {
    FXR_CLIP_LEFT = 1, FXR_CLIP_RIGHT = 2, FXR_CLIP_BOTTOM = 4, FXR_CLIP_TOP = 8,
    FXR_CLIP_NEAR = 16, FXR_CLIP_FAR = 32
};
unsigned fxr_clip_outcode(const fxr_vec4 *c);

/* Perspective divide + viewport + depth mapping with one rounding per
   output (the ratios are computed exactly in 64 bits).  Requires w > 0 and
   |x|, |y| <= FXR_GUARD_BAND * w (the clipper guarantees both), and a
   viewport of width, height in 1 .. ((2^31 - 1) >> (FXR_SUBPIXEL_BITS - 1)) /
   (FXR_GUARD_BAND + 1) whose window coordinates fit int32 (table in
   docs/fixed-point.md); returns false otherwise and leaves out untouched.  z outside [-w, w] is clamped to the
   depth range. */
bool fxr_project(fxr_window *out, const fxr_vec4 *clip, const fxr_viewport *vp);

/* The stored 16-bit depth of a window depth (round to nearest, clamped). */
static inline uint16_t fxr_depth16(int32_t z14)
{
    if (z14 <= 0) return 0;
    if (z14 >= FXR_Z14_FAR) return 65535;
    return (uint16_t)((z14 + (1 << 13)) >> 14);
}

/* Integer-only 2D transforms of screen points (overlays, HUDs): a 2x3
   affine matrix in Q16.16, applied to integer or subpixel coordinates. */
typedef struct { fxr_q16 a, b, tx, c, d, ty; } fxr_affine2d;
void fxr_affine2d_identity(fxr_affine2d *m);
void fxr_affine2d_translate(fxr_affine2d *m, fxr_q16 tx, fxr_q16 ty);      /* m = T m */
void fxr_affine2d_rotate(fxr_affine2d *m, fxr_angle a);                     /* m = R m, about the origin */
void fxr_affine2d_scale(fxr_affine2d *m, fxr_q16 sx, fxr_q16 sy);           /* m = S m */
/* (x, y) integers -> rounded integers. */
void fxr_affine2d_apply(const fxr_affine2d *m, int32_t x, int32_t y, int32_t *ox, int32_t *oy);

#endif /* FXR_TRANSFORM_H */
