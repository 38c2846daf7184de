/* Built-in shapes in doubles: the notes' cube, the UV sphere, the quad and
 * the grid.  The topology (vertex order, face order, winding, which sphere
 * triangles are dropped at the poles) is a contract shared with the core's
 * fixed-point generator, so both renderers see the same triangles in the
 * same order (docs/scene-format.md, "Built-in shapes").
 *
 * Memory: every array of the mesh is one malloc() of its own (pos, normal,
 * color, face_start, face_idx, uv, corner_uv), NULL when absent, so
 * fxr_host_mesh_free() releases it with free() per array.
 *
 * Texture coordinates (docs/textures.md): sphere s = j / SLICES, t = 1 -
 * i / STACKS (the image's top at the north pole, its seam at the duplicated
 * column j = SLICES); quad and grid s = (x + 1) / 2, t = (y + 1) / 2; the
 * cube maps the whole image onto every face (per face corner: (0, 0),
 * (1, 0), (1, 1), (0, 1) in the face's own CCW order), so a textured cube
 * has 24 vertices.
 */
#include "scene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Upper limits of the generated shapes: they keep vertex counts well inside
   uint32 and the allocations bounded (the scene parser checks the same). */
#define HS_MAX_SPHERE_DIV 1024
#define HS_MAX_GRID_DIV 1024

static void shape_release(fxr_host_mesh *m)
{
    free(m->pos);
    free(m->normal);
    free(m->color);
    free(m->face_start);
    free(m->face_idx);
    free(m->uv);
    free(m->corner_uv);
    memset(m, 0, sizeof *m);
}

/* Allocates nverts positions (and normals when want_normals), nfaces
   face_start entries + 1 and nidx indices.  Returns 0 or -1. */
static int shape_alloc(fxr_host_mesh *m, uint32_t nverts, int want_normals, uint32_t nfaces, uint32_t nidx)
{
    memset(m, 0, sizeof *m);
    m->pos = malloc((size_t)nverts * sizeof *m->pos);
    m->normal = want_normals ? malloc((size_t)nverts * sizeof *m->normal) : NULL;
    m->face_start = malloc(((size_t)nfaces + 1) * sizeof *m->face_start);
    m->face_idx = malloc((size_t)nidx * sizeof *m->face_idx);
    m->uv = malloc((size_t)nverts * sizeof *m->uv);
    if (!m->pos || (want_normals && !m->normal) || !m->face_start || !m->face_idx || !m->uv) {
        shape_release(m);
        return -1;
    }
    m->nverts = nverts;
    m->nfaces = 0;
    m->face_start[0] = 0;
    return 0;
}

/* Appends one face of n indices; the caller sized the arrays. */
static void add_face(fxr_host_mesh *m, const uint32_t *idx, int n)
{
    uint32_t at = m->face_start[m->nfaces];
    for (int k = 0; k < n; k++)
        m->face_idx[at + (uint32_t)k] = idx[k];
    m->nfaces++;
    m->face_start[m->nfaces] = at + (uint32_t)n;
}

static int make_cube(fxr_host_mesh *m)
{
    /* The notes' cube: side 2, vertices 0-3 on z = +1 (CCW seen from +z),
       4-7 on z = -1; faces CCW seen from outside. */
    static const double v[8][3] = {
        {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1},
        {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    };
    static const uint32_t f[6][4] = {
        {0, 1, 2, 3}, {1, 5, 6, 2}, {5, 4, 7, 6}, {4, 0, 3, 7}, {3, 2, 6, 7}, {4, 5, 1, 0},
    };
    if (shape_alloc(m, 8, 0, 6, 24))
        return -1;
    m->corner_uv = malloc(24 * sizeof *m->corner_uv);
    if (!m->corner_uv) {
        shape_release(m);
        return -1;
    }
    static const double cuv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 8; i++) {
        for (int c = 0; c < 3; c++)
            m->pos[i][c] = v[i][c];
        /* per-vertex coordinates are meaningless on the shared cube: 0 */
        m->uv[i][0] = m->uv[i][1] = 0.0;
    }
    for (int i = 0; i < 6; i++) {
        add_face(m, f[i], 4);
        for (int k = 0; k < 4; k++) {
            m->corner_uv[4 * i + k][0] = cuv[k][0];
            m->corner_uv[4 * i + k][1] = cuv[k][1];
        }
    }
    return 0;
}

static int make_sphere(fxr_host_mesh *m, int slices, int stacks)
{
    if (slices < 3 || stacks < 2 || slices > HS_MAX_SPHERE_DIV || stacks > HS_MAX_SPHERE_DIV)
        return -1;
    uint32_t row = (uint32_t)slices + 1;
    uint32_t nverts = ((uint32_t)stacks + 1) * row;
    /* Each quad cell gives 2 triangles except the first and last stack (1). */
    uint32_t ntri = (uint32_t)slices * (2u * (uint32_t)stacks - 2u);
    if (shape_alloc(m, nverts, 1, ntri, 3 * ntri))
        return -1;
    for (int i = 0; i <= stacks; i++) {
        double phi = M_PI * i / stacks;
        for (int j = 0; j <= slices; j++) {
            double theta = 2.0 * M_PI * j / slices;
            uint32_t k = (uint32_t)i * row + (uint32_t)j;
            m->pos[k][0] = sin(phi) * sin(theta);
            m->pos[k][1] = cos(phi);
            m->pos[k][2] = sin(phi) * cos(theta);
            for (int c = 0; c < 3; c++)
                m->normal[k][c] = m->pos[k][c];
            m->uv[k][0] = (double)j / slices;
            m->uv[k][1] = 1.0 - (double)i / stacks;
        }
    }
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            uint32_t a = (uint32_t)i * row + (uint32_t)j;
            uint32_t b = (uint32_t)(i + 1) * row + (uint32_t)j;
            uint32_t c = b + 1, d = a + 1;
            /* The pole rows are degenerate on one side: drop that triangle. */
            if (i != stacks - 1) {
                uint32_t t[3] = {a, b, c};
                add_face(m, t, 3);
            }
            if (i != 0) {
                uint32_t t[3] = {a, c, d};
                add_face(m, t, 3);
            }
        }
    return 0;
}

static int make_quad(fxr_host_mesh *m)
{
    /* Side 2 in z = 0, CCW seen from +z (normal +z).  Not the 1x1 grid: the
       grid orders its vertices row by row, the quad goes around. */
    static const double v[4][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    static const uint32_t f[4] = {0, 1, 2, 3};
    if (shape_alloc(m, 4, 0, 1, 4))
        return -1;
    for (int i = 0; i < 4; i++) {
        for (int c = 0; c < 3; c++)
            m->pos[i][c] = v[i][c];
        m->uv[i][0] = (v[i][0] + 1.0) / 2.0;
        m->uv[i][1] = (v[i][1] + 1.0) / 2.0;
    }
    add_face(m, f, 4);
    return 0;
}

static int make_grid(fxr_host_mesh *m, int nx, int ny)
{
    if (nx < 1 || ny < 1 || nx > HS_MAX_GRID_DIV || ny > HS_MAX_GRID_DIV)
        return -1;
    uint32_t row = (uint32_t)nx + 1;
    uint32_t nverts = ((uint32_t)ny + 1) * row;
    uint32_t nfaces = (uint32_t)nx * (uint32_t)ny;
    if (shape_alloc(m, nverts, 0, nfaces, 4 * nfaces))
        return -1;
    for (int i = 0; i <= ny; i++)
        for (int j = 0; j <= nx; j++) {
            uint32_t k = (uint32_t)i * row + (uint32_t)j;
            m->pos[k][0] = -1.0 + 2.0 * j / nx;
            m->pos[k][1] = -1.0 + 2.0 * i / ny;
            m->pos[k][2] = 0.0;
            m->uv[k][0] = (double)j / nx;
            m->uv[k][1] = (double)i / ny;
        }
    for (int i = 0; i < ny; i++)
        for (int j = 0; j < nx; j++) {
            uint32_t a = (uint32_t)i * row + (uint32_t)j;
            uint32_t f[4] = {a, a + 1, a + row + 1, a + row};   /* CCW seen from +z */
            add_face(m, f, 4);
        }
    return 0;
}

/* shape: HS_SHAPE_CUBE | HS_SHAPE_SPHERE (a = slices, b = stacks) |
   HS_SHAPE_QUAD | HS_SHAPE_GRID (a = nx, b = ny).  Returns 0, or -1 for an
   unknown shape, out-of-range divisions or out of memory (mesh left empty). */
int fxr_host_shape(fxr_host_mesh *m, int shape, int a, int b)
{
    memset(m, 0, sizeof *m);
    switch (shape) {
    case HS_SHAPE_CUBE: return make_cube(m);
    case HS_SHAPE_SPHERE: return make_sphere(m, a, b);
    case HS_SHAPE_QUAD: return make_quad(m);
    case HS_SHAPE_GRID: return make_grid(m, a, b);
    default: return -1;
    }
}
