/* The vertex stage of fxr_render (internal to the core): per-object
 * preparation (one matrix from object to window space, the lighting
 * products) and per-vertex processing into compact cached records.
 *
 * Formats:
 *   rows      a 4x4 matrix in "row-mantissa" form: row i has int32 entries
 *             m[i][0..3] and a fraction count f[i] chosen so the row's
 *             largest entry is in [2^29, 2^30): 30 significant bits per row.
 *             Applied to a Q16.16 point p: acc_i = m[i][0..2] . p +
 *             m[i][3] 2^16 (exact int64: |acc| < 3 * 2^61 + 2^46), which is
 *             the row's value times 2^(16 + f[i]).
 *   window    the composed matrix V = viewport * P * view * model, rows
 *             X = Kx (x_c + w_c), Y = Ky (w_c - y_c), Z = Kz (z_c + w_c),
 *             W = w_c with Kx = W 2^(S-1), Ky = H 2^(S-1), Kz = 65535 2^13:
 *             window x = X / W (subpixels), y = Y / W, depth z14 = Z / W.
 *             One reciprocal of W per vertex (table + Newton, no divide).
 */
#ifndef FXR_VERTEX_H
#define FXR_VERTEX_H
#include "fxr/render.h"
#include "shade_internal.h"
#include "raster_internal.h"

/* vrec flags: the top bits of zf.  A projectable vertex keeps its whole
   depth (z14, 30 bits) below them; a vertex that is not (VF_NOPROJ) keeps
   its exact outcode against the view volume in x instead (its window
   position is never used: the clipper recomputes it). */
#define VF_NOPROJ 0x40000000u   /* outside the guard band, behind the eye or beyond near/far: clip */
#define VF_LIT 0x80000000u      /* colour (or per-pixel varyings) computed */

/* One processed vertex (raster_internal.h): window x, y, depth + flags,
   clip w, and the Gouraud colour in the framebuffer's span format (for
   per-pixel shading: the vertex colour, Q1.14). */
typedef fxr_vrec vrec;

typedef fxr_vrec_pp vrec_pp;

/* A textured object's records carry the vertex's texture coordinates
   after the shading record (vrec or vrec_pp): u, v in level-0 texels,
   Q16.16 (tex_internal.h), at byte offset uv_off. */
typedef struct { vrec v; int32_t uv[2]; } vrec_tex;
typedef struct { vrec_pp p; int32_t uv[2]; } vrec_pptex;

/* The largest record of any object (fxr_render's own small cache). */
#if FXR_ENABLE_TEXTURES
typedef vrec_pptex vrec_max;
#else
typedef vrec_pp vrec_max;
#endif

static inline int32_t vrec_z14(const vrec *r) { return fxr_vrec_z14(r); }
static inline uint32_t vrec_flags(const vrec *r) { return r->zf & (VF_NOPROJ | VF_LIT); }

typedef struct {
    int32_t m[4][4];
    int32_t f[4];
} vtx_rows;

typedef struct {
    const fxr_object *o;
    vtx_rows win;                     /* X, Y, Z, W (see above) */
    int32_t cx, cy, cz;               /* pre-shifts of X, Y, Z relative to W's exponent */
    int32_t shx, shy, shz;            /* final shifts after the reciprocal */
    int32_t gxlo, gxhi, gylo, gyhi;   /* window range inside the guard band, subpixels */
    int32_t wsub, hsub;               /* framebuffer size, subpixels */
#if FXR_ENABLE_CLIP
    vtx_rows clip;                    /* P * view * model (clip path), rows x, y, z, w */
#endif
    vtx_rows eye;                     /* view * model, rows 0..2 (eye positions) */
    int32_t nm[3][3];                 /* normal matrix, Q1.16 (unit rows when !renorm) */
    uint8_t renorm;                   /* transformed normals need renormalising */
    uint8_t need_eye;                 /* lighting needs the eye position */
    uint8_t vcol;                     /* vertex colours */
    uint8_t shading;                  /* FXR_SHADING_* */
    uint8_t fmt;                      /* framebuffer format (the span format of colours) */
    uint8_t compact;                  /* the mesh's positions are int16 (fxr_mesh.positions16) */
    uint32_t rec_bytes;               /* bytes of one cached vertex of this object */
    uint32_t uv_off;                  /* textured: byte offset of uv[] in a record (0: untextured) */
    fxr_shade_prep sp;
} vtx_prep;

void fxr_vtx_prepare(vtx_prep *P, const fxr_scene *s, const fxr_object *o, int fmt);
/* Bytes of one cached vertex of object o (vtx_prep.rec_bytes). */
static inline uint32_t fxr_vtx_rec_bytes(const fxr_object *o)
{
    int pp = o->shading == FXR_SHADING_PHONG;
#if FXR_ENABLE_TEXTURES
    if (o->texture)
        return pp ? (uint32_t)sizeof(vrec_pptex) : (uint32_t)sizeof(vrec_tex);
#endif
    return pp ? (uint32_t)sizeof(vrec_pp) : (uint32_t)sizeof(vrec);
}
/* Transform + project vertex i of the object into r (x, y, zf, w; colour
   not lit). */
void fxr_vtx_position(const vtx_prep *P, uint32_t i, vrec *r);
/* Light vertex i of the object into r (Gouraud colour or per-pixel varyings) and set VF_LIT. */
void fxr_vtx_light(const vtx_prep *P, uint32_t i, vrec *r);
/* Whether a build can need eye positions: point and spot lights, specular
   (sp.need_pos, need_eye are then 0), per-pixel shading, flat normals by
   cross product */
#define FXR_VTX_EYE_USED (FXR_ENABLE_POINT || FXR_ENABLE_SPECULAR || FXR_ENABLE_PERPIXEL || FXR_ENABLE_FACE_CROSS)
/* Eye position (Q16.16, saturated) and clip coordinates (Q16.16) of vertex i. */
void fxr_vtx_eye(const vtx_prep *P, uint32_t i, fxr_vec3 *eye);
void fxr_vtx_clip(const vtx_prep *P, uint32_t i, fxr_vec4 *clip);
/* Object-space normal -> unit eye-space normal, Q1.14. */
void fxr_vtx_normal(const vtx_prep *P, const fxr_vec3q14 *n, fxr_vec3q14 *out);
/* A mesh's vertex normal i and face normal t in either form. */
static inline void fxr_mesh_normal(const fxr_mesh *m, uint32_t i, fxr_vec3q14 *n)
{
    if (FXR_MESH_FORMS == 1 || (FXR_MESH_FORMS == 3 && m->normals)) {
        n->x = m->normals[i].x; n->y = m->normals[i].y; n->z = m->normals[i].z;
    } else {
        const int16_t *q = &m->normals16[3 * (size_t)i];
        n->x = q[0]; n->y = q[1]; n->z = q[2];
    }
}
static inline void fxr_mesh_face_normal(const fxr_mesh *m, uint32_t t, fxr_vec3q14 *n)
{
    if (FXR_MESH_FORMS == 1 || (FXR_MESH_FORMS == 3 && m->face_normals)) {
        n->x = m->face_normals[t].x; n->y = m->face_normals[t].y; n->z = m->face_normals[t].z;
    } else {
        const int16_t *q = &m->face_normals16[3 * (size_t)t];
        n->x = q[0]; n->y = q[1]; n->z = q[2];
    }
}

#endif
