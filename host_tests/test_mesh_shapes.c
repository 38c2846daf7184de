/* Built-in shapes: counts, exact topology, and winding (every triangle
 * counter-clockwise seen from outside: its normal points away from the
 * centre for the closed shapes, +z for the flat ones; the signed volume of
 * the closed shapes is positive and close to the true volume).
 */
#define _GNU_SOURCE
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "fxr/mesh.h"

typedef struct {
    fxr_vec3 *pos;
    fxr_vec3q14 *nrm;
    fxr_index *idx;
    uint32_t nv, nt;
    bool has_n;
} shape;

static int build(shape *s, int kind, uint32_t a, uint32_t b)
{
    int rc = fxr_shape_size(kind, a, b, &s->nv, &s->nt);
    if (rc != FXR_OK)
        return rc;
    s->pos = malloc(sizeof *s->pos * s->nv);
    s->nrm = malloc(sizeof *s->nrm * s->nv);
    s->idx = malloc(sizeof *s->idx * 3u * s->nt);
    return fxr_shape_build(kind, a, b, s->pos, s->nrm, s->nv, s->idx, s->nt, &s->has_n);
}

static void drop(shape *s)
{
    free(s->pos);
    free(s->nrm);
    free(s->idx);
}

static void tri_normal(const shape *s, uint32_t t, double n[3], double c[3])
{
    const fxr_vec3 *a = &s->pos[s->idx[3 * t]], *b = &s->pos[s->idx[3 * t + 1]], *d = &s->pos[s->idx[3 * t + 2]];
    double u[3] = { (double)b->x - a->x, (double)b->y - a->y, (double)b->z - a->z };
    double v[3] = { (double)d->x - a->x, (double)d->y - a->y, (double)d->z - a->z };
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    c[0] = ((double)a->x + b->x + d->x) / 3 / 65536;
    c[1] = ((double)a->y + b->y + d->y) / 3 / 65536;
    c[2] = ((double)a->z + b->z + d->z) / 3 / 65536;
}

/* Signed volume (divergence theorem) in object units^3. */
static double volume(const shape *s)
{
    double v = 0;
    uint32_t t;
    for (t = 0; t < s->nt; t++) {
        const fxr_vec3 *a = &s->pos[s->idx[3 * t]], *b = &s->pos[s->idx[3 * t + 1]], *c = &s->pos[s->idx[3 * t + 2]];
        double ax = a->x / 65536.0, ay = a->y / 65536.0, az = a->z / 65536.0;
        double bx = b->x / 65536.0, by = b->y / 65536.0, bz = b->z / 65536.0;
        double cx = c->x / 65536.0, cy = c->y / 65536.0, cz = c->z / 65536.0;
        v += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    }
    return v / 6;
}

static uint32_t count_inward(const shape *s)
{
    uint32_t t, bad = 0;
    for (t = 0; t < s->nt; t++) {
        double n[3], c[3];
        tri_normal(s, t, n, c);
        bad += n[0] * c[0] + n[1] * c[1] + n[2] * c[2] <= 0;
    }
    return bad;
}

FXR_TEST(mesh_shape_sizes)
{
    uint32_t nv, nt;
    FXR_CHECK_EQ_INT("cube", fxr_shape_size(FXR_SHAPE_CUBE, 0, 0, &nv, &nt), FXR_OK);
    FXR_CHECK("cube 8/12", nv == 8 && nt == 12);
    FXR_CHECK_EQ_INT("quad", fxr_shape_size(FXR_SHAPE_QUAD, 0, 0, &nv, &nt), FXR_OK);
    FXR_CHECK("quad 4/2", nv == 4 && nt == 2);
    FXR_CHECK_EQ_INT("sphere 64 32", fxr_shape_size(FXR_SHAPE_SPHERE, 64, 32, &nv, &nt), FXR_OK);
    FXR_CHECK_EQ_INT("sphere 64x32 verts", nv, 33 * 65);
    FXR_CHECK_EQ_INT("sphere 64x32 tris", nt, 3968);
    FXR_CHECK_EQ_INT("grid 4 3", fxr_shape_size(FXR_SHAPE_GRID, 4, 3, &nv, &nt), FXR_OK);
    FXR_CHECK("grid 4x3 20/24", nv == 20 && nt == 24);
    FXR_CHECK_EQ_INT("sphere 2 slices", fxr_shape_size(FXR_SHAPE_SPHERE, 2, 8, &nv, &nt), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("sphere 1 stack", fxr_shape_size(FXR_SHAPE_SPHERE, 8, 1, &nv, &nt), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("grid 0", fxr_shape_size(FXR_SHAPE_GRID, 0, 3, &nv, &nt), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("unknown", fxr_shape_size(9, 1, 1, &nv, &nt), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("counts 0 on error", nv + nt, 0);
#if FXR_INDEX_BITS == 16
    FXR_CHECK_EQ_INT("grid beyond 16-bit indices", fxr_shape_size(FXR_SHAPE_GRID, 256, 256, &nv, &nt), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("grid 255x255 fits", fxr_shape_size(FXR_SHAPE_GRID, 255, 255, &nv, &nt), FXR_OK);
#endif
}

FXR_TEST(mesh_shape_cube)
{
    static const fxr_index want[36] = {
        0, 1, 2, 2, 3, 0, 1, 5, 6, 6, 2, 1, 5, 4, 7, 7, 6, 5,
        4, 0, 3, 3, 7, 4, 3, 2, 6, 6, 7, 3, 4, 5, 1, 1, 0, 4
    };
    static const int v[8][3] = { { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
                                 { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 } };
    shape s;
    uint32_t k, bad = 0;
    FXR_CHECK_EQ_INT("cube build", build(&s, FXR_SHAPE_CUBE, 0, 0), FXR_OK);
    FXR_CHECK("cube indices = the notes' table", memcmp(s.idx, want, sizeof want) == 0);
    for (k = 0; k < 8; k++)
        bad += s.pos[k].x != v[k][0] * 65536 || s.pos[k].y != v[k][1] * 65536 || s.pos[k].z != v[k][2] * 65536;
    FXR_CHECK_EQ_INT("cube vertices", bad, 0);
    FXR_CHECK("cube has no vertex normals", !s.has_n);
    FXR_CHECK_EQ_INT("cube inward triangles", count_inward(&s), 0);
    FXR_CHECK_LE("cube volume - 8", fabs(volume(&s) - 8), 0);
    drop(&s);
}

FXR_TEST(mesh_shape_sphere)
{
    static const uint32_t sizes[][2] = { { 64, 32 }, { 3, 2 }, { 16, 8 }, { 7, 5 }, { 100, 50 } };
    size_t i;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        shape s;
        uint32_t sl = sizes[i][0], st = sizes[i][1], k, j;
        double worst_r = 0, worst_n = 0, v, vexact;
        char name[64];
        snprintf(name, sizeof name, "sphere %ux%u", (unsigned)sl, (unsigned)st);
        FXR_CHECK_EQ_INT(name, build(&s, FXR_SHAPE_SPHERE, sl, st), FXR_OK);
        FXR_CHECK_EQ_INT(name, s.nt, sl * (2 * st - 2));
        FXR_CHECK(name, s.has_n);
        FXR_CHECK_EQ_INT(name, count_inward(&s), 0);
        /* volume of the inscribed polyhedron: below 4/3 pi, and within the
           discretisation error (computed in double from the same grid) */
        v = volume(&s);
        {
            double ve = 0;
            uint32_t a, b;
            for (a = 0; a < st; a++)
                for (b = 0; b < sl; b++) {
                    double p0 = M_PI * a / st, p1 = M_PI * (a + 1) / st, t0 = 2 * M_PI * b / sl, t1 = 2 * M_PI * (b + 1) / sl;
                    double A[3] = { sin(p0) * sin(t0), cos(p0), sin(p0) * cos(t0) };
                    double B[3] = { sin(p1) * sin(t0), cos(p1), sin(p1) * cos(t0) };
                    double C[3] = { sin(p1) * sin(t1), cos(p1), sin(p1) * cos(t1) };
                    double D[3] = { sin(p0) * sin(t1), cos(p0), sin(p0) * cos(t1) };
                    if (a != st - 1)
                        ve += A[0] * (B[1] * C[2] - B[2] * C[1]) - A[1] * (B[0] * C[2] - B[2] * C[0]) + A[2] * (B[0] * C[1] - B[1] * C[0]);
                    if (a != 0)
                        ve += A[0] * (C[1] * D[2] - C[2] * D[1]) - A[1] * (C[0] * D[2] - C[2] * D[0]) + A[2] * (C[0] * D[1] - C[1] * D[0]);
                }
            vexact = ve / 6;
        }
        FXR_CHECK_LE(name, fabs(v - vexact), 2e-4);   /* sin/cos table error 2.5e-5 per coordinate */
        FXR_CHECK_LE(name, v, 4.0 / 3.0 * M_PI);
        for (k = 0; k < s.nv; k++) {
            double x = s.pos[k].x / 65536.0, y = s.pos[k].y / 65536.0, z = s.pos[k].z / 65536.0;
            worst_r = fmax(worst_r, fabs(sqrt(x * x + y * y + z * z) - 1));
            worst_n = fmax(worst_n, fabs(s.nrm[k].x / 16384.0 - x) + fabs(s.nrm[k].y / 16384.0 - y) + fabs(s.nrm[k].z / 16384.0 - z));
        }
        FXR_CHECK_LE(name, worst_r, 1e-4);
        FXR_CHECK_LE(name, worst_n, 3.0 / 16384);
        /* poles exact, seam column equals column 0 */
        for (j = 0; j <= sl; j++) {
            FXR_CHECK(name, s.pos[j].x == 0 && s.pos[j].y == 65536 && s.pos[j].z == 0);
            FXR_CHECK(name, s.pos[st * (sl + 1) + j].y == -65536 && s.pos[st * (sl + 1) + j].x == 0);
        }
        for (k = 0; k <= st; k++)
            FXR_CHECK(name, memcmp(&s.pos[k * (sl + 1)], &s.pos[k * (sl + 1) + sl], sizeof(fxr_vec3)) == 0);
        /* the first triangle is (a, b, c) = (0, SLICES+1, SLICES+2) */
        FXR_CHECK(name, s.idx[0] == 0 && s.idx[1] == sl + 1 && s.idx[2] == sl + 2);
        drop(&s);
    }
}

FXR_TEST(mesh_shape_flat)
{
    shape s;
    uint32_t t, bad = 0, k;
    double area = 0;
    static const fxr_index quad_idx[6] = { 0, 1, 2, 2, 3, 0 };
    FXR_CHECK_EQ_INT("quad", build(&s, FXR_SHAPE_QUAD, 0, 0), FXR_OK);
    FXR_CHECK("quad indices", memcmp(s.idx, quad_idx, sizeof quad_idx) == 0);
    FXR_CHECK("quad v2", s.pos[2].x == 65536 && s.pos[2].y == 65536 && s.pos[2].z == 0);
    FXR_CHECK("quad normal", s.has_n && s.nrm[3].z == 16384 && s.nrm[3].x == 0);
    drop(&s);

    FXR_CHECK_EQ_INT("grid 5x3", build(&s, FXR_SHAPE_GRID, 5, 3), FXR_OK);
    for (t = 0; t < s.nt; t++) {
        double n[3], c[3];
        tri_normal(&s, t, n, c);
        bad += !(n[2] > 0 && n[0] == 0 && n[1] == 0);
        area += n[2] / 2 / 65536.0 / 65536.0;
    }
    FXR_CHECK_EQ_INT("grid triangles facing +z", bad, 0);
    FXR_CHECK_LE("grid area - 4", fabs(area - 4), 1e-3);
    /* corners and one inner vertex: (i, j) = (1, 2) at (-1 + 4/5, -1 + 2/3) */
    FXR_CHECK("grid v0", s.pos[0].x == -65536 && s.pos[0].y == -65536);
    FXR_CHECK("grid last", s.pos[s.nv - 1].x == 65536 && s.pos[s.nv - 1].y == 65536);
    FXR_CHECK_EQ_INT("grid (1,2) x", s.pos[1 * 6 + 2].x, -65536 + 52429);   /* round(131072 * 2/5) */
    FXR_CHECK_EQ_INT("grid (1,2) y", s.pos[1 * 6 + 2].y, -65536 + 43691);   /* round(131072 / 3) */
    /* first cell: a=(0,0) b=(0,1) c=(1,1) d=(1,0) -> (0,1,7), (7,6,0) */
    FXR_CHECK("grid first cell", s.idx[0] == 0 && s.idx[1] == 1 && s.idx[2] == 7 && s.idx[3] == 7 && s.idx[4] == 6 && s.idx[5] == 0);
    for (k = 0; k < s.nv; k++)
        bad += s.nrm[k].z != 16384;
    FXR_CHECK_EQ_INT("grid normals +z", bad, 0);
    /* arrays too small */
    FXR_CHECK_EQ_INT("grid small", fxr_shape_build(FXR_SHAPE_GRID, 5, 3, s.pos, NULL, s.nv - 1, s.idx, s.nt, NULL), FXR_ERR_SCRATCH);
    FXR_CHECK_EQ_INT("grid tris small", fxr_shape_build(FXR_SHAPE_GRID, 5, 3, s.pos, NULL, s.nv, s.idx, s.nt - 1, NULL), FXR_ERR_SCRATCH);
    drop(&s);
}
