/* Float scene -> fixed-point core scene (host side of the data flow).
 *
 * fxr_bridge_build converts a parsed fxr_host_scene into a self-contained
 * fxr_scene: meshes triangulated by the core's own fxr_mesh_triangulate
 * (with GL edge flags: an edge is on the outline iff it is a polygon edge),
 * Q16.16 positions in the mesh's own frame (relative to its bounding-box
 * centre, divided by a power of two to lie in [-1, 1]), Q1.14 normals,
 * per-vertex colours for `colors vertex`, model matrices composed in double
 * (M = T * Rn ... R1 * S, times the mesh frame) and rounded once,
 * materials, power tables and eye-space lights.
 * fxr-render renders it; fxr-bake writes the same data out as C for
 * firmware, so a baked scene renders the same pixels as a loaded one.
 */
#ifndef FXR_BRIDGE_BUILD_H
#define FXR_BRIDGE_BUILD_H

#include "scene.h"
#include "fxr/render.h"

typedef struct {
    fxr_scene scene;
    fxr_lighting lighting;
    fxr_object *objects;             /* nobjects */
    fxr_mesh *meshes;                /* one per object */
    fxr_material *materials;         /* one per object (copy of its material) */
    fxr_pow_table *shininess;        /* one per object */
    fxr_pow_table spot_tables[FXR_MAX_LIGHTS];
    /* arrays owned per mesh */
    fxr_vec3 **pos;
    fxr_vec3q14 **nrm, **fnrm;
    fxr_index **idx;
    uint8_t **edges;
    uint8_t **col;                   /* 3 bytes per vertex, or NULL (colors material) */
    fxr_q16 **tc;                    /* 2 per vertex (s, t), or NULL (untextured) */
    /* textures, one per host texture (objects point at them) */
    int ntextures;
    fxr_texture *textures;
    fxr_tex_level (*tex_levels)[FXR_TEX_MAX_LEVELS];
    uint8_t **tex_data;              /* every level's texels, one allocation per texture */
    uint8_t (*tex_palette)[768];
    int16_t **c16;                   /* compact form (s->compact): positions, normals, face normals */
    uint32_t max_verts, sum_verts;
} fxr_bridge_scene;

/* Returns 0, or 2 with "FILE:LINE: why" in err (LINE that of the directive
   responsible: size, camera, light, material or object) when the scene
   cannot be represented: coordinates outside Q16.16, a vertex or point
   light beyond FXR_EYE_COORD_MAX in eye space, too many vertices for
   FXR_INDEX_BITS, too many lights... */
int fxr_bridge_build(fxr_bridge_scene *b, const fxr_host_scene *s, const char *scene_path, char *err, size_t errlen);
/* Puts mesh m (Q16.16 positions, Q1.14 normals) in the core's compact form,
   writing c16 (3 nverts positions, then 3 nverts normals if m has them,
   then 3 ntris face normals if it has them): offset the bounding box's
   centre, per axis the step 2^pos_exp the smallest power of two that fits
   every coordinate in int16.  Normals are exact; a position moves by at
   most half a step.  Returns the largest step in Q16.16 units (1 when
   lossless). */
uint32_t fxr_bridge_compact_mesh(fxr_mesh *m, int16_t *c16);
/* int16 count fxr_bridge_compact_mesh writes for m */
size_t fxr_bridge_compact_size(const fxr_mesh *m);
void fxr_bridge_free(fxr_bridge_scene *b);

#endif
