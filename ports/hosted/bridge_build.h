/* Float scene -> fixed-point core scene (host side of the data flow).
 *
 * fxr_bridge_build converts a parsed fxr_host_scene into a self-contained
 * fxr_scene: triangulated meshes with Q16.16 positions and Q1.14 normals,
 * model matrices composed in fixed point by the core's own functions
 * (M = T * Rn ... R1 * S), materials, power tables and eye-space lights.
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
    uint32_t max_verts, sum_verts;
} fxr_bridge_scene;

/* Returns 0, or 2 with "FILE:LINE: why" in err when the scene cannot be
   represented (coordinates outside Q16.16, too many vertices for
   FXR_INDEX_BITS, too many lights...). */
int fxr_bridge_build(fxr_bridge_scene *b, const fxr_host_scene *s, const char *scene_path, char *err, size_t errlen);
void fxr_bridge_free(fxr_bridge_scene *b);

#endif
