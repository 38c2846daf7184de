/* Built-in shapes in fixed point: cube, UV sphere, quad, grid.  Topology
 * in fxr/mesh.h (the hosted double generator produces the same indices).
 * Positions Q16.16, normals Q1.14, angles binary (65536 = one turn).
 */
#include "fxr/mesh.h"

#define FXR_INDEX_MAX ((uint32_t)(fxr_index)~(fxr_index)0)

/* The notes' cube: vertices and quads. */
static const int8_t cube_v[8][3] = {
    { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
    { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 }
};
static const uint8_t cube_f[6][4] = {
    { 0, 1, 2, 3 }, { 1, 5, 6, 2 }, { 5, 4, 7, 6 }, { 4, 0, 3, 7 }, { 3, 2, 6, 7 }, { 4, 5, 1, 0 }
};

int fxr_shape_size(int shape, uint32_t a, uint32_t b, uint32_t *nverts, uint32_t *ntris)
{
    uint64_t nv, nt;
    if (nverts == NULL || ntris == NULL)
        return FXR_ERR_ARG;
    *nverts = 0;
    *ntris = 0;
    switch (shape) {
    case FXR_SHAPE_CUBE: nv = 8; nt = 12; break;
    case FXR_SHAPE_QUAD: nv = 4; nt = 2; break;
    case FXR_SHAPE_SPHERE:
        if (a < 3 || b < 2 || a > 65536u || b > 32768u)
            return FXR_ERR_ARG;
        nv = ((uint64_t)b + 1u) * ((uint64_t)a + 1u);
        nt = (uint64_t)a * (2u * (uint64_t)b - 2u);
        break;
    case FXR_SHAPE_GRID:
        if (a < 1 || b < 1 || a > 65535u || b > 65535u)
            return FXR_ERR_ARG;
        nv = ((uint64_t)b + 1u) * ((uint64_t)a + 1u);
        nt = 2u * (uint64_t)a * b;
        break;
    default:
        return FXR_ERR_ARG;
    }
    /* every vertex must be addressable by fxr_index; 3 * ntris in 32 bits */
    if (nv - 1u > FXR_INDEX_MAX || nt > UINT32_MAX / 3u)
        return FXR_ERR_ARG;
    *nverts = (uint32_t)nv;
    *ntris = (uint32_t)nt;
    return FXR_OK;
}

static void tri(fxr_index *idx, uint32_t *t, uint32_t a, uint32_t b, uint32_t c)
{
    idx[3u * *t] = (fxr_index)a;
    idx[3u * *t + 1u] = (fxr_index)b;
    idx[3u * *t + 2u] = (fxr_index)c;
    (*t)++;
}

/* round(num / den) for num >= 0, den > 0 */
static int64_t div_round(int64_t num, int64_t den)
{
    return (2 * num + den) / (2 * den);
}

int fxr_shape_build(int shape, uint32_t a, uint32_t b,
                    fxr_vec3 *pos, fxr_vec3q14 *normals, uint32_t max_verts,
                    fxr_index *idx, uint32_t max_tris, bool *has_normals)
{
    uint32_t nv, nt, t = 0, i, j;
    int rc = fxr_shape_size(shape, a, b, &nv, &nt);
    if (has_normals)
        *has_normals = false;
    if (rc != FXR_OK)
        return rc;
    if (pos == NULL || idx == NULL)
        return FXR_ERR_ARG;
    if (nv > max_verts || nt > max_tris)
        return FXR_ERR_SCRATCH;

    switch (shape) {
    case FXR_SHAPE_CUBE:
        for (i = 0; i < 8; i++)
            fxr_vec3_set(&pos[i], cube_v[i][0] * FXR_Q16_ONE, cube_v[i][1] * FXR_Q16_ONE, cube_v[i][2] * FXR_Q16_ONE);
        for (i = 0; i < 6; i++) {
            /* the notes' triangle table: (a,b,c), (c,d,a) */
            tri(idx, &t, cube_f[i][0], cube_f[i][1], cube_f[i][2]);
            tri(idx, &t, cube_f[i][2], cube_f[i][3], cube_f[i][0]);
        }
        return FXR_OK;   /* no vertex normals: flat shading uses face normals */

    case FXR_SHAPE_QUAD:
        fxr_vec3_set(&pos[0], -FXR_Q16_ONE, -FXR_Q16_ONE, 0);
        fxr_vec3_set(&pos[1], FXR_Q16_ONE, -FXR_Q16_ONE, 0);
        fxr_vec3_set(&pos[2], FXR_Q16_ONE, FXR_Q16_ONE, 0);
        fxr_vec3_set(&pos[3], -FXR_Q16_ONE, FXR_Q16_ONE, 0);
        tri(idx, &t, 0, 1, 2);
        tri(idx, &t, 2, 3, 0);
        break;

    case FXR_SHAPE_GRID: /* a = NX columns, b = NY rows */
        for (i = 0; i <= b; i++)
            for (j = 0; j <= a; j++)
                /* -1 + 2j/NX in Q16.16: 2.0 = 131072 */
                fxr_vec3_set(&pos[i * (a + 1u) + j],
                             (fxr_q16)(div_round(131072 * (int64_t)j, a) - 65536),
                             (fxr_q16)(div_round(131072 * (int64_t)i, b) - 65536), 0);
        for (i = 0; i < b; i++)
            for (j = 0; j < a; j++) {
                uint32_t va = i * (a + 1u) + j, vb = va + 1u, vd = va + a + 1u, vc = vd + 1u;
                tri(idx, &t, va, vb, vc);
                tri(idx, &t, vc, vd, va);
            }
        break;

    case FXR_SHAPE_SPHERE: /* a = SLICES, b = STACKS */
        for (i = 0; i <= b; i++) {
            /* phi = pi i / STACKS: half a turn is 32768 binary units */
            fxr_angle phi = (fxr_angle)div_round(32768 * (int64_t)i, b);
            fxr_q16 sp = fxr_sin(phi), cp = fxr_cos(phi);   /* Q16.16 in [-1, 1] */
            for (j = 0; j <= a; j++) {
                fxr_angle th = (fxr_angle)div_round(65536 * (int64_t)j, a);
                fxr_vec3 *p = &pos[i * (a + 1u) + j];
                fxr_vec3_set(p, fxr_mul(sp, fxr_sin(th)), cp, fxr_mul(sp, fxr_cos(th)));
                if (normals) {
                    fxr_vec3q14 *n = &normals[i * (a + 1u) + j];
                    n->x = fxr_q14_from_q16(p->x);
                    n->y = fxr_q14_from_q16(p->y);
                    n->z = fxr_q14_from_q16(p->z);
                }
            }
        }
        for (i = 0; i < b; i++)
            for (j = 0; j < a; j++) {
                uint32_t va = i * (a + 1u) + j, vb = va + a + 1u, vc = vb + 1u, vd = va + 1u;
                if (i != b - 1u)
                    tri(idx, &t, va, vb, vc);
                if (i != 0)
                    tri(idx, &t, va, vc, vd);
            }
        if (has_normals)
            *has_normals = normals != NULL;
        return FXR_OK;
    default:
        return FXR_ERR_ARG;
    }
    /* flat shapes: normal +z */
    if (normals) {
        for (i = 0; i < nv; i++) {
            normals[i].x = 0;
            normals[i].y = 0;
            normals[i].z = FXR_Q14_ONE;
        }
    }
    if (has_normals)
        *has_normals = normals != NULL;
    return FXR_OK;
}
