/* Hosted meshes: freeing what fxr_host_ply_load / fxr_host_shape allocate. */
#include <stdlib.h>
#include "scene.h"

void fxr_host_mesh_free(fxr_host_mesh *m)
{
    if (m == NULL)
        return;
    free(m->pos);
    free(m->normal);
    free(m->color);
    free(m->face_start);
    free(m->face_idx);
    free(m->uv);
    free(m->corner_uv);
    m->uv = NULL;
    m->corner_uv = NULL;
    m->pos = NULL;
    m->normal = NULL;
    m->color = NULL;
    m->face_start = NULL;
    m->face_idx = NULL;
    m->nverts = 0;
    m->nfaces = 0;
}
