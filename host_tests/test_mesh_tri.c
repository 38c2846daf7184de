/* Triangulation: fan for strictly convex polygons (exact index order), ear
 * clipping for concave ones and ones with a collinear corner (n - 2
 * triangles, winding kept, and the triangles tile the polygon: every sample
 * point inside the polygon is in exactly one triangle, every point outside
 * in none).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "fxr/mesh.h"

#define MAXN 256

static int32_t g_scratch[4 * MAXN];

static int tri_poly(const fxr_vec3 *p, uint32_t n, fxr_index *out, uint32_t *nt)
{
    uint32_t fs[2] = { 0, n }, idx[MAXN], k;
    for (k = 0; k < n; k++)
        idx[k] = k;
    return fxr_mesh_triangulate(p, n, fs, idx, 1, out, MAXN, nt, g_scratch, 4 * MAXN);
}

/* The cases below triangulate polygons of up to MAXN vertices; a build
   whose FXR_MESH_MAX_POLY is smaller refuses them (mesh_tri_max_poly checks
   the limit itself), so a case that does not fit is skipped, and says so. */
#define NEED_POLY(n)                                                                                 \
    do {                                                                                             \
        if ((n) > FXR_MESH_MAX_POLY)                                                                 \
            FXR_SKIP("polygons of " #n " vertices: more than FXR_MESH_MAX_POLY (mesh_tri_max_poly)"); \
    } while (0)

/* 2D (x, y) tests in double on Q16.16 values (exact: < 2^53). */
static double cross2(const fxr_vec3 *a, const fxr_vec3 *b, const fxr_vec3 *c)
{
    return ((double)b->x - a->x) * ((double)c->y - a->y) - ((double)b->y - a->y) * ((double)c->x - a->x);
}

static int point_in_poly(const fxr_vec3 *p, uint32_t n, double x, double y)
{
    uint32_t i, j;
    int in = 0;
    for (i = 0, j = n - 1; i < n; j = i++) {
        if ((p[i].y > y) != (p[j].y > y)) {
            double xi = p[j].x + (y - p[j].y) * ((double)p[i].x - p[j].x) / ((double)p[i].y - p[j].y);
            if (x < xi)
                in = !in;
        }
    }
    return in;
}

static int point_in_tri(const fxr_vec3 *a, const fxr_vec3 *b, const fxr_vec3 *c, double x, double y)
{
    double s0, s1, s2;
    s0 = ((double)b->x - a->x) * (y - a->y) - ((double)b->y - a->y) * (x - a->x);
    s1 = ((double)c->x - b->x) * (y - b->y) - ((double)c->y - b->y) * (x - b->x);
    s2 = ((double)a->x - c->x) * (y - c->y) - ((double)a->y - c->y) * (x - c->x);
    return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0);
}

/* Checks a triangulation of a simple polygon in the z = 0 plane. */
static void check_tiling(const char *name, const fxr_vec3 *p, uint32_t n, const fxr_index *t, uint32_t nt, int sgn)
{
    uint32_t k, s, bad_orient = 0, bad_cover = 0;
    double lox = 1e300, hix = -1e300, loy = 1e300, hiy = -1e300, area_poly = 0, area_tris = 0;
    uint64_t st = 42;
    FXR_CHECK_EQ_INT(name, nt, n - 2);
    for (k = 0; k < n; k++) {
        lox = fmin(lox, p[k].x); hix = fmax(hix, p[k].x);
        loy = fmin(loy, p[k].y); hiy = fmax(hiy, p[k].y);
        area_poly += (double)p[k].x * p[(k + 1) % n].y - (double)p[(k + 1) % n].x * p[k].y;
    }
    for (k = 0; k < nt; k++) {
        double c = cross2(&p[t[3 * k]], &p[t[3 * k + 1]], &p[t[3 * k + 2]]);
        bad_orient += c * sgn <= 0;
        area_tris += c;
    }
    FXR_CHECK_EQ_INT(name, bad_orient, 0);
    /* exact for small coordinates (integer areas < 2^53), relative 1e-12 for huge ones */
    FXR_CHECK_LE(name, fabs(area_tris - area_poly), 1e-12 * fabs(area_poly));
    for (s = 0; s < 4000; s++) {
        double x = fxr_rand_range(&st, lox, hix), y = fxr_rand_range(&st, loy, hiy);
        uint32_t cover = 0;
        for (k = 0; k < nt; k++)
            cover += point_in_tri(&p[t[3 * k]], &p[t[3 * k + 1]], &p[t[3 * k + 2]], x, y);
        bad_cover += cover != (uint32_t)point_in_poly(p, n, x, y);
    }
    FXR_CHECK_EQ_INT(name, bad_cover, 0);
}

static void set2(fxr_vec3 *v, double x, double y) { fxr_vec3_set(v, (fxr_q16)lrint(x * 65536), (fxr_q16)lrint(y * 65536), 0); }

FXR_TEST(mesh_tri_convex_fan)
{
    NEED_POLY(5);
    fxr_vec3 p[5];
    fxr_index t[3 * MAXN];
    uint32_t nt;
    static const fxr_index quad[6] = { 0, 1, 2, 2, 3, 0 }, pent[9] = { 0, 1, 2, 2, 3, 0, 3, 4, 0 };
    set2(&p[0], -1, -1); set2(&p[1], 1, -1); set2(&p[2], 1, 1); set2(&p[3], -1, 1);
    FXR_CHECK_EQ_INT("quad rc", tri_poly(p, 4, t, &nt), FXR_OK);
    FXR_CHECK_EQ_INT("quad tris", nt, 2);
    FXR_CHECK("quad = (a,b,c),(c,d,a)", memcmp(t, quad, sizeof quad) == 0);
    set2(&p[0], 1, 0); set2(&p[1], 0.309, 0.951); set2(&p[2], -0.809, 0.588); set2(&p[3], -0.809, -0.588); set2(&p[4], 0.309, -0.951);
    FXR_CHECK_EQ_INT("pentagon rc", tri_poly(p, 5, t, &nt), FXR_OK);
    FXR_CHECK("pentagon fan", nt == 3 && memcmp(t, pent, sizeof pent) == 0);
    check_tiling("pentagon", p, 5, t, nt, 1);
    /* a collinear corner: not the fan, whose first triangle (0,1,2) would
       have zero area (vertex 1 in no real triangle), but ear clipping:
       every triangle strictly counter-clockwise, tiling the square */
    set2(&p[0], 0, 0); set2(&p[1], 1, 0); set2(&p[2], 2, 0); set2(&p[3], 2, 2); set2(&p[4], 0, 2);
    FXR_CHECK_EQ_INT("collinear rc", tri_poly(p, 5, t, &nt), FXR_OK);
    check_tiling("collinear corner", p, 5, t, nt, 1);
    /* the square with its four edge midpoints: 6 triangles, none flat */
    {
        fxr_vec3 q[8];
        set2(&q[0], -1, -1); set2(&q[1], 0, -1); set2(&q[2], 1, -1); set2(&q[3], 1, 0);
        set2(&q[4], 1, 1); set2(&q[5], 0, 1); set2(&q[6], -1, 1); set2(&q[7], -1, 0);
        FXR_CHECK_EQ_INT("midpoints rc", tri_poly(q, 8, t, &nt), FXR_OK);
        check_tiling("square with edge midpoints", q, 8, t, nt, 1);
    }
}

FXR_TEST(mesh_tri_concave)
{
    NEED_POLY(MAXN);
    fxr_vec3 p[MAXN];
    fxr_index t[3 * MAXN];
    uint32_t nt, k;
    uint64_t st = 7;
    int trial;
    /* L shape, CCW; the reflex corner is vertex 3 */
    static const double L[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
    /* a fan from vertex 0 would be wrong for this arrow (reflex vertex 2
       seen from 0 across the notch) */
    static const double arrow[5][2] = { { 0, 0 }, { 4, 2 }, { 1, 2 }, { 0, 4 }, { -0.5, 2 } };
    for (k = 0; k < 6; k++)
        set2(&p[k], L[k][0], L[k][1]);
    FXR_CHECK_EQ_INT("L rc", tri_poly(p, 6, t, &nt), FXR_OK);
    check_tiling("L", p, 6, t, nt, 1);
    for (k = 0; k < 5; k++)
        set2(&p[k], arrow[k][0], arrow[k][1]);
    FXR_CHECK_EQ_INT("arrow rc", tri_poly(p, 5, t, &nt), FXR_OK);
    check_tiling("arrow", p, 5, t, nt, 1);
    /* clockwise L: winding kept (all triangles clockwise) */
    for (k = 0; k < 6; k++)
        set2(&p[k], L[5 - k][0], L[5 - k][1]);
    FXR_CHECK_EQ_INT("L cw rc", tri_poly(p, 6, t, &nt), FXR_OK);
    check_tiling("L clockwise", p, 6, t, nt, -1);
    /* comb: 8 teeth, 34 vertices, many reflex corners */
    {
        uint32_t n = 0;
        int i;
        set2(&p[n++], 0, 0);
        set2(&p[n++], 16, 0);
        for (i = 7; i >= 0; i--) {
            set2(&p[n++], 2 * i + 2, 5);
            set2(&p[n++], 2 * i + 1, 5);
            set2(&p[n++], 2 * i + 1, 1);
            set2(&p[n++], 2 * i, 1);
        }
        FXR_CHECK_EQ_INT("comb rc", tri_poly(p, n, t, &nt), FXR_OK);
        check_tiling("comb", p, n, t, nt, 1);
    }
    /* random star-shaped polygons (sorted angles, random radii): simple,
       mostly concave */
    for (trial = 0; trial < 200; trial++) {
        uint32_t n = 4 + (uint32_t)(fxr_rand_u64(&st) % 60);
        char name[64];
        for (k = 0; k < n; k++) {
            double a = 6.283185307179586 * (k + 0.8 * fxr_rand_unit(&st)) / n, r = fxr_rand_range(&st, 0.2, 3.0);
            set2(&p[k], r * cos(a), r * sin(a));
        }
        snprintf(name, sizeof name, "star %d (n = %u)", trial, (unsigned)n);
        FXR_CHECK_EQ_INT(name, tri_poly(p, n, t, &nt), FXR_OK);
        check_tiling(name, p, n, t, nt, 1);
    }
    /* huge coordinates (extent 2^31 units, the shift path) */
    for (k = 0; k < 6; k++)
        set2(&p[k], L[k][0] * 16000 - 16000, L[k][1] * 16000 - 16000);
    FXR_CHECK_EQ_INT("huge L rc", tri_poly(p, 6, t, &nt), FXR_OK);
    check_tiling("huge L", p, 6, t, nt, 1);
}

/* A concave polygon in the plane x = 3 (normal -x): triangles keep the
   polygon's 3D orientation. */
FXR_TEST(mesh_tri_other_planes)
{
    NEED_POLY(6);
    static const double L[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
    fxr_vec3 p[6];
    fxr_index t[3 * MAXN];
    uint32_t nt, k, bad = 0;
    for (k = 0; k < 6; k++)   /* (y, z) = (L.x, L.y) seen from +x is CCW; normal +x */
        fxr_vec3_set(&p[k], 3 * 65536, (fxr_q16)(L[k][0] * 65536), (fxr_q16)(L[k][1] * 65536));
    FXR_CHECK_EQ_INT("yz rc", tri_poly(p, 6, t, &nt), FXR_OK);
    FXR_CHECK_EQ_INT("yz tris", nt, 4);
    for (k = 0; k < nt; k++) {
        const fxr_vec3 *a = &p[t[3 * k]], *b = &p[t[3 * k + 1]], *c = &p[t[3 * k + 2]];
        double nx = ((double)b->y - a->y) * ((double)c->z - a->z) - ((double)b->z - a->z) * ((double)c->y - a->y);
        bad += nx <= 0;
    }
    FXR_CHECK_EQ_INT("yz triangles facing +x", bad, 0);
    /* the reflex vertex 3 must not be the apex of a fan from 0 covering
       the notch: no triangle (0, 2, 4)-like one containing point (1.5, 1.5) */
    for (k = 0; k < nt; k++) {
        double cy = (p[t[3 * k]].y + p[t[3 * k + 1]].y + p[t[3 * k + 2]].y) / 3.0 / 65536;
        double cz = (p[t[3 * k]].z + p[t[3 * k + 1]].z + p[t[3 * k + 2]].z) / 3.0 / 65536;
        bad += cy > 1 && cz > 1;
    }
    FXR_CHECK_EQ_INT("no triangle in the notch", bad, 0);
}

FXR_TEST(mesh_tri_errors)
{
    NEED_POLY(4);
    fxr_vec3 p[4];
    fxr_index t[12];
    uint32_t nt = 99, fs[3] = { 0, 4, 6 }, idx[6] = { 0, 1, 2, 3, 0, 1 };
    set2(&p[0], 0, 0); set2(&p[1], 1, 0); set2(&p[2], 1, 1); set2(&p[3], 0, 1);
    FXR_CHECK_EQ_INT("2-gon", fxr_mesh_triangulate(p, 4, fs, idx, 2, t, 4, &nt, g_scratch, 64), FXR_ERR_ARG);
    FXR_CHECK_EQ_INT("ntris 0 after error", nt, 0);
    FXR_CHECK_EQ_INT("count 2-gon", fxr_mesh_count_triangles(fs, 2), UINT32_MAX);
    FXR_CHECK_EQ_INT("count quad", fxr_mesh_count_triangles(fs, 1), 2);
    idx[3] = 4;
    FXR_CHECK_EQ_INT("index >= nverts", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 4, &nt, g_scratch, 64), FXR_ERR_ARG);
    idx[3] = 3;
    FXR_CHECK_EQ_INT("max_tris 1", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 1, &nt, g_scratch, 64), FXR_ERR_SCRATCH);
    FXR_CHECK_EQ_INT("scratch 15", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 2, &nt, g_scratch, 15), FXR_ERR_SCRATCH);
    FXR_CHECK_EQ_INT("scratch 16", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 2, &nt, g_scratch, 16), FXR_OK);
    FXR_CHECK_EQ_INT("NULL", fxr_mesh_triangulate(NULL, 4, fs, idx, 1, t, 2, &nt, g_scratch, 16), FXR_ERR_ARG);
    /* all points equal: degenerate, still n - 2 triangles */
    set2(&p[1], 0, 0); set2(&p[2], 0, 0); set2(&p[3], 0, 0);
    FXR_CHECK_EQ_INT("degenerate", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 2, &nt, g_scratch, 16), FXR_OK);
    FXR_CHECK_EQ_INT("degenerate tris", nt, 2);
    /* self-intersecting bow tie: terminates with n - 2 triangles */
    set2(&p[0], 0, 0); set2(&p[1], 1, 1); set2(&p[2], 1, 0); set2(&p[3], 0, 1);
    FXR_CHECK_EQ_INT("bow tie", fxr_mesh_triangulate(p, 4, fs, idx, 1, t, 2, &nt, g_scratch, 16), FXR_OK);
    FXR_CHECK_EQ_INT("bow tie tris", nt, 2);
}

/* FXR_MESH_MAX_POLY itself: a convex polygon of exactly that many vertices
   (3 .. 4096) gives n - 2 triangles, one vertex more is refused. */
FXR_TEST(mesh_tri_max_poly)
{
    uint32_t n = FXR_MESH_MAX_POLY + 1, nt = 99, k;
    fxr_vec3 *p = malloc(sizeof *p * n);
    uint32_t *idx = malloc(sizeof *idx * n);
    fxr_index *t = malloc(sizeof *t * 3 * n);
    int32_t *scratch = malloc(sizeof *scratch * 4 * (n + 1));
    FXR_CHECK("allocations", p && idx && t && scratch);
    if (!p || !idx || !t || !scratch) { free(p); free(idx); free(t); free(scratch); return; }
    for (uint32_t m = n - 1; m <= n; m++) {
        for (k = 0; k < m; k++) {
            double a = 2 * 3.14159265358979323846 * k / m;
            set2(&p[k], 1000 * cos(a), 1000 * sin(a));
            idx[k] = k;
        }
        uint32_t fs[2] = { 0, m };
        int rc = fxr_mesh_triangulate(p, m, fs, idx, 1, t, n, &nt, scratch, 4 * (n + 1));
        char c[80];
        snprintf(c, sizeof c, "convex %u-gon (FXR_MESH_MAX_POLY %d)", (unsigned)m, FXR_MESH_MAX_POLY);
        if (m <= FXR_MESH_MAX_POLY) {
            FXR_CHECK_EQ_INT(c, rc, FXR_OK);
            FXR_CHECK_EQ_INT(c, nt, m - 2);
        } else {
            FXR_CHECK_EQ_INT(c, rc, FXR_ERR_ARG);
            FXR_CHECK_EQ_INT(c, nt, 0);
        }
    }
    free(p); free(idx); free(t); free(scratch);
}
