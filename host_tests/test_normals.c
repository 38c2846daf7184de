/* Face normals (cross product, Newell) and vertex normals (core/src/normals.c). */
#include "check.h"
#include "fxr/shade.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

static double d3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void unit_of(double *u, const fxr_vec3 *n)
{
    double v[3] = { n->x, n->y, n->z }, l = sqrt(d3(v, v));
    for (int k = 0; k < 3; k++) u[k] = l > 0 ? v[k] / l : 0;
}

static fxr_q16 q16(double v) { return (fxr_q16)lrint(v * 65536); }

/* Largest |component| of a returned normal must be in [0.5, 1]. */
static int scaled_ok(const fxr_vec3 *n)
{
    int32_t m = abs(n->x);
    if (abs(n->y) > m) m = abs(n->y);
    if (abs(n->z) > m) m = abs(n->z);
    return m >= 32768 && m <= 65536;
}

/* A random plane basis (e1, e2, normal). */
static void rand_frame(uint64_t *st, double e1[3], double e2[3], double nrm[3])
{
    double a[3];
    do {
        for (int k = 0; k < 3; k++) a[k] = fxr_rand_range(st, -1, 1);
    } while (d3(a, a) < 0.01 || d3(a, a) > 1);
    double l = sqrt(d3(a, a));
    for (int k = 0; k < 3; k++) nrm[k] = a[k] / l;
    double t[3] = { 1, 0, 0 };
    if (fabs(nrm[0]) > 0.9) { t[0] = 0; t[1] = 1; }
    /* e1 = normalize(t x n), e2 = n x e1: (e1, e2, n) right-handed */
    e1[0] = t[1] * nrm[2] - t[2] * nrm[1]; e1[1] = t[2] * nrm[0] - t[0] * nrm[2]; e1[2] = t[0] * nrm[1] - t[1] * nrm[0];
    l = sqrt(d3(e1, e1));
    for (int k = 0; k < 3; k++) e1[k] /= l;
    e2[0] = nrm[1] * e1[2] - nrm[2] * e1[1]; e2[1] = nrm[2] * e1[0] - nrm[0] * e1[2]; e2[2] = nrm[0] * e1[1] - nrm[1] * e1[0];
}

FXR_TEST(normals_newell_vs_cross_convex)
{
    /* Convex planar polygons (CCW regular-ish n-gons, 3..12 sides) in random
       planes, sizes from 1e-3 to 3000, centred up to 10000 from the origin:
       Newell and the cross product of the first corner give the same
       direction, and both match the plane normal. */
    uint64_t st = 42;
    double worst_nc = 0, worst_plane = 0;
    int fails = 0;
    for (int it = 0; it < 4000; it++) {
        double e1[3], e2[3], nrm[3], c[3];
        rand_frame(&st, e1, e2, nrm);
        double size = exp(fxr_rand_range(&st, log(1e-3), log(3000)));
        for (int k = 0; k < 3; k++) c[k] = fxr_rand_range(&st, -10000, 10000);
        int count = 3 + (int)(fxr_rand_u64(&st) % 10);
        fxr_vec3 pts[12];
        for (int i = 0; i < count; i++) {
            double a = 2 * PI * (i + fxr_rand_range(&st, -0.3, 0.3)) / count;
            for (int k = 0; k < 3; k++)
                ((fxr_q16 *)&pts[i])[k] = q16(c[k] + size * (cos(a) * e1[k] + sin(a) * e2[k]));
        }
        fxr_vec3 nn, nc;
        bool okn = fxr_normal_newell(&nn, pts, NULL, count);
        bool okc = fxr_normal_cross(&nc, &pts[0], &pts[1], &pts[2]);
        if (!okn || !okc || !scaled_ok(&nn) || !scaled_ok(&nc)) { fails++; continue; }
        double un[3], uc[3];
        unit_of(un, &nn);
        unit_of(uc, &nc);
        /* the input itself is quantised to 2^-16: its plane is only known to
           about 2^-16 / size radians */
        double tol = 1e-4 + 4.0 / 65536 / size;
        double a1 = 1 - d3(un, uc), a2 = 1 - d3(un, nrm);
        if (a1 / tol > worst_nc) worst_nc = a1 / tol;
        if (a2 / tol > worst_plane) worst_plane = a2 / tol;
    }
    FXR_CHECK_EQ_INT("convex: degenerate or badly scaled results", fails, 0);
    FXR_CHECK_LE("Newell vs cross: 1 - cos(angle) / tolerance", worst_nc, 1);
    FXR_CHECK_LE("Newell vs plane normal: 1 - cos / tolerance", worst_plane, 1);
}

FXR_TEST(normals_cross_basics)
{
    fxr_vec3 p0 = { 0, 0, 0 }, p1 = { FXR_Q16_ONE, 0, 0 }, p2 = { 0, FXR_Q16_ONE, 0 }, n;
    FXR_CHECK("CCW in xy", fxr_normal_cross(&n, &p0, &p1, &p2));
    FXR_CHECK_EQ_INT("CCW in xy gives +z (x)", n.x, 0);
    FXR_CHECK_EQ_INT("CCW in xy gives +z (y)", n.y, 0);
    FXR_CHECK_EQ_INT("CCW in xy gives +z: scaled to 0.5", n.z, 32768);
    FXR_CHECK("CW gives -z", fxr_normal_cross(&n, &p0, &p2, &p1) && n.z < 0);
    FXR_CHECK("repeated vertex: degenerate", !fxr_normal_cross(&n, &p0, &p0, &p2));
    FXR_CHECK("degenerate writes zero", n.x == 0 && n.y == 0 && n.z == 0);
    fxr_vec3 q2 = { 2 * FXR_Q16_ONE, 0, 0 };
    FXR_CHECK("collinear: degenerate", !fxr_normal_cross(&n, &p0, &p1, &q2));
    /* extreme coordinates: full Q16.16 range, differences of 2^32 raw */
    fxr_vec3 a = { INT32_MIN, INT32_MIN, 0 }, b = { INT32_MAX, INT32_MIN, 0 }, c = { INT32_MIN, INT32_MAX, 0 };
    FXR_CHECK("full-range triangle", fxr_normal_cross(&n, &a, &b, &c) && n.x == 0 && n.y == 0 && n.z > 0 && scaled_ok(&n));
    /* tiny: 1 LSB edges */
    fxr_vec3 t0 = { 1000, 1000, 1000 }, t1 = { 1001, 1000, 1000 }, t2 = { 1000, 1000, 1001 };
    FXR_CHECK("1 LSB triangle", fxr_normal_cross(&n, &t0, &t1, &t2) && n.y < 0 && n.x == 0 && n.z == 0 && scaled_ok(&n));
}

FXR_TEST(normals_newell_nonplanar_collinear)
{
    fxr_vec3 n, ref;
    double u[3], v[3];
    /* A bent quad: Newell equals the sum of the two fan triangles' area
       vectors (exact identity), which lies between the two normals. */
    fxr_vec3 q[4] = { { 0, 0, 0 }, { q16(2), 0, q16(0.5) }, { q16(2), q16(2), 0 }, { 0, q16(2), q16(0.5) } };
    FXR_CHECK("bent quad", fxr_normal_newell(&n, q, NULL, 4) && scaled_ok(&n));
    unit_of(u, &n);
    {
        double a[3][3];
        double P[4][3];
        for (int i = 0; i < 4; i++) { P[i][0] = q[i].x / 65536.0; P[i][1] = q[i].y / 65536.0; P[i][2] = q[i].z / 65536.0; }
        double s[3] = { 0, 0, 0 };
        for (int t = 1; t <= 2; t++) {
            double e1[3], e2[3];
            for (int k = 0; k < 3; k++) { e1[k] = P[t][k] - P[0][k]; e2[k] = P[t + 1][k] - P[0][k]; }
            a[t][0] = e1[1] * e2[2] - e1[2] * e2[1]; a[t][1] = e1[2] * e2[0] - e1[0] * e2[2]; a[t][2] = e1[0] * e2[1] - e1[1] * e2[0];
            for (int k = 0; k < 3; k++) s[k] += a[t][k];
        }
        double l = sqrt(d3(s, s));
        for (int k = 0; k < 3; k++) s[k] /= l;
        FXR_CHECK_LE("bent quad: Newell vs summed fan area vectors", 1 - d3(u, s), 1e-8);
        for (int t = 1; t <= 2; t++) {
            double l2 = sqrt(d3(a[t], a[t]));
            FXR_CHECK_GE("bent quad: within 90 degrees of each triangle", d3(u, a[t]) / l2, 0.9);
        }
    }
    /* Square with a collinear midpoint on every edge and duplicated corners:
       same direction as the plain square. */
    fxr_vec3 sq[4] = { { 0, 0, 0 }, { q16(1), 0, 0 }, { q16(1), q16(1), 0 }, { 0, q16(1), 0 } };
    FXR_CHECK("square", fxr_normal_newell(&ref, sq, NULL, 4));
    fxr_vec3 sq2[10] = { { 0, 0, 0 }, { 0, 0, 0 }, { q16(0.5), 0, 0 }, { q16(1), 0, 0 }, { q16(1), q16(0.5), 0 },
                         { q16(1), q16(1), 0 }, { q16(1), q16(1), 0 }, { q16(0.5), q16(1), 0 }, { 0, q16(1), 0 }, { 0, q16(0.5), 0 } };
    FXR_CHECK("square with collinear and duplicate vertices", fxr_normal_newell(&n, sq2, NULL, 10));
    FXR_CHECK("same as the square", n.x == ref.x && n.y == ref.y && n.z == ref.z && n.z > 0);
    /* the first three vertices collinear: the cross product of them fails,
       Newell does not */
    fxr_vec3 cr;
    FXR_CHECK("cross of (0,0),(0.5,0),(1,0) is degenerate", !fxr_normal_cross(&cr, &sq2[0], &sq2[2], &sq2[3]));
    uint32_t idx[5] = { 0, 2, 3, 5, 8 };
    FXR_CHECK("Newell through indices, collinear start", fxr_normal_newell(&n, sq2, idx, 5) && n.z > 0 && n.x == 0 && n.y == 0);
    /* All vertices on one line: no direction, false, zeros. */
    fxr_vec3 line[5] = { { 0, 0, 0 }, { q16(1), q16(2), q16(3) }, { q16(2), q16(4), q16(6) }, { q16(-1), q16(-2), q16(-3) }, { 0, 0, 0 } };
    FXR_CHECK("collinear polygon: false", !fxr_normal_newell(&n, line, NULL, 5));
    FXR_CHECK("collinear polygon: zeros", n.x == 0 && n.y == 0 && n.z == 0);
    FXR_CHECK("two vertices: false", !fxr_normal_newell(&n, sq, NULL, 2));
    FXR_CHECK("NULL points: false", !fxr_normal_newell(&n, NULL, NULL, 4));
    /* Concave (L shape, CCW): still +z. */
    fxr_vec3 L6[6] = { { 0, 0, 0 }, { q16(2), 0, 0 }, { q16(2), q16(1), 0 }, { q16(1), q16(1), 0 }, { q16(1), q16(2), 0 }, { 0, q16(2), 0 } };
    FXR_CHECK("concave L", fxr_normal_newell(&n, L6, NULL, 6) && n.z > 0 && n.x == 0 && n.y == 0);
    /* Huge: a 30000-unit polygon far from the origin and many vertices:
       no overflow, right direction. */
    static fxr_vec3 big[4096];
    for (int i = 0; i < 4096; i++) {
        double a = 2 * PI * i / 4096;
        big[i].x = q16(1000 + 15000 * cos(a)); big[i].y = q16(-1000 + 15000 * sin(a)); big[i].z = q16(16000);
    }
    FXR_CHECK("4096-gon of radius 15000", fxr_normal_newell(&n, big, NULL, 4096) && n.z >= 32768 && n.x == 0 && n.y == 0);
    /* A random non-planar polygon: finite, nonzero, and it agrees with the
       double-precision Newell sum. */
    uint64_t st = 9;
    double worst = 0;
    for (int it = 0; it < 2000; it++) {
        fxr_vec3 pts[9];
        int count = 3 + (int)(fxr_rand_u64(&st) % 7);
        double s[3] = { 0, 0, 0 }, P[9][3];
        for (int i = 0; i < count; i++) {
            double a = 2 * PI * i / count;
            P[i][0] = 100 * cos(a); P[i][1] = 100 * sin(a); P[i][2] = fxr_rand_range(&st, -60, 60);
            pts[i].x = q16(P[i][0]); pts[i].y = q16(P[i][1]); pts[i].z = q16(P[i][2]);
            P[i][0] = pts[i].x / 65536.0; P[i][1] = pts[i].y / 65536.0; P[i][2] = pts[i].z / 65536.0;
        }
        for (int i = 0; i < count; i++) {
            const double *a = P[i], *b = P[(i + 1) % count];
            s[0] += (a[1] - b[1]) * (a[2] + b[2]); s[1] += (a[2] - b[2]) * (a[0] + b[0]); s[2] += (a[0] - b[0]) * (a[1] + b[1]);
        }
        double l = sqrt(d3(s, s));
        for (int k = 0; k < 3; k++) s[k] /= l;
        if (!fxr_normal_newell(&n, pts, NULL, count)) { worst = 1; break; }
        unit_of(v, &n);
        if (1 - d3(v, s) > worst) worst = 1 - d3(v, s);
    }
    FXR_CHECK_LE("random non-planar: vs double Newell, 1 - cos", worst, 1e-8);
}

FXR_TEST(normals_vertex_sphere_cube)
{
    /* UV sphere, radius 3: vertex normals are radial.  Poles are shared by
       a fan of triangles; the seam duplicates no vertex. */
    enum { NU = 24, NV = 12 };
    static fxr_vec3 pos[NU * (NV - 1) + 2];
    static fxr_index tri[3 * 2 * NU * NV];
    static fxr_vec3q14 out[NU * (NV - 1) + 2];
    uint32_t nv = 0, nt = 0;
    for (int j = 1; j < NV; j++)
        for (int i = 0; i < NU; i++) {
            double th = PI * j / NV, ph = 2 * PI * i / NU;
            pos[nv].x = q16(3 * sin(th) * cos(ph)); pos[nv].y = q16(3 * sin(th) * sin(ph)); pos[nv].z = q16(3 * cos(th));
            nv++;
        }
    uint32_t top = nv++, bot = nv++;
    pos[top].x = 0; pos[top].y = 0; pos[top].z = q16(3);
    pos[bot].x = 0; pos[bot].y = 0; pos[bot].z = q16(-3);
#define VID(j, i) ((fxr_index)(((j) - 1) * NU + ((i) % NU)))
    for (int i = 0; i < NU; i++) {
        tri[3 * nt] = (fxr_index)top; tri[3 * nt + 1] = VID(1, i); tri[3 * nt + 2] = VID(1, i + 1); nt++;
        tri[3 * nt] = (fxr_index)bot; tri[3 * nt + 1] = VID(NV - 1, i + 1); tri[3 * nt + 2] = VID(NV - 1, i); nt++;
    }
    for (int j = 1; j < NV - 1; j++)
        for (int i = 0; i < NU; i++) {
            tri[3 * nt] = VID(j, i); tri[3 * nt + 1] = VID(j + 1, i); tri[3 * nt + 2] = VID(j + 1, i + 1); nt++;
            tri[3 * nt] = VID(j, i); tri[3 * nt + 1] = VID(j + 1, i + 1); tri[3 * nt + 2] = VID(j, i + 1); nt++;
        }
    FXR_CHECK_EQ_INT("sphere: no vertex without a normal", fxr_normals_vertex(out, pos, nv, tri, nt), 0);
    double worst = 1;
    for (uint32_t i = 0; i < nv; i++) {
        double r[3] = { pos[i].x, pos[i].y, pos[i].z }, u[3] = { out[i].x / 16384.0, out[i].y / 16384.0, out[i].z / 16384.0 };
        double l = sqrt(d3(r, r));
        double c = d3(r, u) / l;
        if (c < worst) worst = c;
        FXR_CHECK_LE("sphere: unit length", fabs(sqrt(d3(u, u)) - 1), 2e-4);
    }
    printf("normals_vertex_sphere: min cos(normal, radial) = %.6f\n", worst);
    FXR_CHECK_GE("sphere: normal vs radial direction, cos", worst, 0.995);
    /* pole: exactly +z */
    FXR_CHECK_EQ_INT("north pole x", out[top].x, 0);
    FXR_CHECK_EQ_INT("north pole z", out[top].z, 16384);

    /* Cube from the lecture notes' triangle list: corners get the
       unweighted average of their triangles' normals, so each corner normal
       points into its own octant (not exactly along the diagonal: a corner
       touches one or two triangles of each face). */
    fxr_vec3 cp[8];
    const int cv[8][3] = { {-1,-1,1}, {1,-1,1}, {1,1,1}, {-1,1,1}, {-1,-1,-1}, {1,-1,-1}, {1,1,-1}, {-1,1,-1} };
    for (int i = 0; i < 8; i++) { cp[i].x = FXR_Q16_INT(cv[i][0]); cp[i].y = FXR_Q16_INT(cv[i][1]); cp[i].z = FXR_Q16_INT(cv[i][2]); }
    const fxr_index ct[36] = { 0,1,2, 2,3,0, 1,5,6, 6,2,1, 5,4,7, 7,6,5, 4,0,3, 3,7,4, 3,2,6, 6,7,3, 4,5,1, 1,0,4 };
    fxr_vec3q14 cn[8];
    FXR_CHECK_EQ_INT("cube", fxr_normals_vertex(cn, cp, 8, ct, 12), 0);
    for (int i = 0; i < 8; i++) {
        FXR_CHECK("cube corner normal in its octant",
                  cn[i].x * cv[i][0] > 0 && cn[i].y * cv[i][1] > 0 && cn[i].z * cv[i][2] > 0);
    }
}

FXR_TEST(normals_vertex_bad_input)
{
    fxr_vec3 p[4] = { { 0, 0, 0 }, { FXR_Q16_ONE, 0, 0 }, { 0, FXR_Q16_ONE, 0 }, { 5, 5, 5 } };
    fxr_vec3q14 out[4];
    const fxr_index bad[3] = { 0, 1, 4 };
    memset(out, 0x55, sizeof out);
    FXR_CHECK_EQ_INT("index >= nverts", fxr_normals_vertex(out, p, 4, bad, 1), -1);
    FXR_CHECK("bad index: outputs zeroed", out[0].x == 0 && out[3].z == 0);
    FXR_CHECK_EQ_INT("NULL triangles with a count", fxr_normals_vertex(out, p, 4, NULL, 1), -1);
    FXR_CHECK_EQ_INT("NULL out with vertices", fxr_normals_vertex(NULL, p, 4, bad, 0), -1);
    /* one good triangle, one degenerate (repeated index), one isolated vertex */
    const fxr_index t[6] = { 0, 1, 2, 1, 1, 3 };
    FXR_CHECK_EQ_INT("degenerate triangle skipped, isolated vertex counted", fxr_normals_vertex(out, p, 4, t, 2), 1);
    FXR_CHECK("good triangle's vertices get +z", out[0].z == 16384 && out[1].z == 16384 && out[2].z == 16384);
    FXR_CHECK("isolated vertex gets zero", out[3].x == 0 && out[3].y == 0 && out[3].z == 0);
    FXR_CHECK_EQ_INT("empty mesh", fxr_normals_vertex(out, p, 0, NULL, 0), 0);
}
