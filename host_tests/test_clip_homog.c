/* Homogeneous clipping: triangles (Sutherland-Hodgman against the guard
   band, near, far and w >= FXR_CLIP_W_MIN) and line segments (Liang-Barsky)
   in clip space, against a double reference on the same clip coordinates. */
#include "check.h"
#include "test_clip_ref.h"
#include <string.h>
#include <stdlib.h>

typedef struct { double x, y, z, w; } rv4;

static double rdist(int k, const rv4 *c)
{
    double g = FXR_GUARD_BAND;
    switch (k) {
    case 0: return c->w - FXR_CLIP_W_MIN / 65536.0;
    case 1: return c->z + c->w;
    case 2: return c->w - c->z;
    case 3: return c->x + g * c->w;
    case 4: return g * c->w - c->x;
    case 5: return c->y + g * c->w;
    default: return g * c->w - c->y;
    }
}

/* Reference: the same 7 planes in double; returns the count. */
static int ref_clip_tri(rv4 *out, const rv4 *in)
{
    rv4 buf[2][16];
    int n = 3, cur = 0;
    for (int i = 0; i < 3; i++) buf[0][i] = in[i];
    for (int k = 0; k < 7 && n > 0; k++) {
        rv4 *src = buf[cur], *dst = buf[1 - cur];
        int m = 0;
        rv4 S = src[n - 1];
        double dS = rdist(k, &S);
        for (int i = 0; i < n; i++) {
            rv4 P = src[i];
            double dP = rdist(k, &P);
            if ((dS < 0 && dP > 0) || (dS > 0 && dP < 0)) {
                double t = dS / (dS - dP);
                dst[m].x = S.x + (P.x - S.x) * t; dst[m].y = S.y + (P.y - S.y) * t;
                dst[m].z = S.z + (P.z - S.z) * t; dst[m].w = S.w + (P.w - S.w) * t; m++;
            }
            if (dP >= 0) dst[m++] = P;
            S = P; dS = dP;
        }
        n = m; cur = 1 - cur;
    }
    for (int i = 0; i < n; i++) out[i] = buf[cur][i];
    return n;
}

static double seg4_dist(const rv4 *a, const rv4 *b, const rv4 *p)
{
    double d[4] = { b->x - a->x, b->y - a->y, b->z - a->z, b->w - a->w };
    double q[4] = { p->x - a->x, p->y - a->y, p->z - a->z, p->w - a->w };
    double l2 = 0, dt = 0;
    for (int i = 0; i < 4; i++) { l2 += d[i] * d[i]; dt += d[i] * q[i]; }
    double t = l2 > 0 ? dt / l2 : 0, r = 0;
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    for (int i = 0; i < 4; i++) { double e = q[i] - t * d[i]; r += e * e; }
    return sqrt(r);
}

/* max over the vertices of a of the distance to the boundary of b */
static double hausdorff_dir(const rv4 *a, int na, const rv4 *b, int nb)
{
    double worst = 0;
    for (int i = 0; i < na; i++) {
        double best = INFINITY;
        for (int j = 0; j < nb; j++) best = fmin(best, seg4_dist(&b[j], &b[(j + 1) % nb], &a[i]));
        worst = fmax(worst, best);
    }
    return worst;
}

static double ndc_area_ref(const rv4 *v, int n)
{
    rpt p[16];
    for (int i = 0; i < n; i++) { p[i].x = v[i].x / v[i].w; p[i].y = v[i].y / v[i].w; }
    return n >= 3 ? ref_area(p, n) : 0;
}

static double ndc_area_fxr(const fxr_clip_vert *v, int n)
{
    rpt p[16];
    for (int i = 0; i < n; i++) { p[i].x = D(v[i].pos.x) / D(v[i].pos.w); p[i].y = D(v[i].pos.y) / D(v[i].pos.w); }
    return n >= 3 ? ref_area(p, n) : 0;
}

/* the attributes the tests carry: 4, or fewer where FXR_CLIP_MAX_ATTR is smaller */
#define TA (FXR_CLIP_MAX_ATTR < 4 ? FXR_CLIP_MAX_ATTR : 4)

static void set_vert(fxr_clip_vert *v, fxr_q16 x, fxr_q16 y, fxr_q16 z, fxr_q16 w)
{
    v->pos.x = x; v->pos.y = y; v->pos.z = z; v->pos.w = w;
    /* Attributes linear in the clip position, so their value at any cut is
       known: a0 = x, a1 = w, a2 = (y - 2z)/4 + 1.0, a3 = 0x12345 constant.
       Measured against the output position, which snap_inside() may have
       moved by up to (G + 1)/2 LSB after the attributes were interpolated:
       bound G + 2 raw units. */
    v->attr[0] = x;
    if (TA > 1) v->attr[1] = w;
    if (TA > 2) v->attr[2] = (int32_t)(((int64_t)y - 2 * (int64_t)z) / 4 + 65536);
    if (TA > 3) v->attr[3] = 0x12345;
}

static const fxr_viewport vp240 = { 0, 0, 240, 240 };

typedef struct { long tris, out_tris, verts; double max_area_err, max_rel_err, max_attr_err, max_vert_lsb, max_area_ratio; long count_diff, matched, over4; int max_n; } homog_stats;

/* Clip with fxr and the reference, check the postcondition, attributes,
   winding and area. */
static void check_tri(const char *name, homog_stats *s, const fxr_clip_vert *in, unsigned planes)
{
    fxr_clip_vert out[FXR_CLIP_MAX_VERTS];
    int n = fxr_clip_triangle(out, &in[0], &in[1], &in[2], TA, planes);
    s->tris++;
    FXR_CHECK(name, n >= 0 && n <= FXR_CLIP_MAX_VERTS);
    if (n < 0) return;
    rv4 rin[3], rout[16];
    for (int i = 0; i < 3; i++) { rin[i].x = D(in[i].pos.x); rin[i].y = D(in[i].pos.y); rin[i].z = D(in[i].pos.z); rin[i].w = D(in[i].pos.w); }
    int rn = ref_clip_tri(rout, rin);
    static const unsigned bits[7] = { FXR_CLIP_WMIN, FXR_CLIP_NEAR, FXR_CLIP_FAR, FXR_CLIP_LEFT, FXR_CLIP_RIGHT, FXR_CLIP_BOTTOM, FXR_CLIP_TOP };
    for (int i = 0; i < 3; i++) {   /* outcode = the planes the vertex is outside */
        unsigned want = 0;
        for (int k = 0; k < 7; k++) if (rdist(k, &rin[i]) < 0) want |= bits[k];
        FXR_CHECK_EQ_INT(name, fxr_clip_outcode_guard(&in[i].pos), want);
    }
    double ra = ndc_area_ref(rout, rn), fa = ndc_area_fxr(out, n);
    if (n) s->out_tris++;
    if (n > s->max_n) s->max_n = n;
    s->verts += n;
    for (int i = 0; i < n; i++) {
        const fxr_vec4 *c = &out[i].pos;
        fxr_window win;
        FXR_CHECK(name, c->w >= FXR_CLIP_W_MIN);
        FXR_CHECK(name, fxr_project(&win, c, &vp240));
        FXR_CHECK(name, fxr_clip_outcode_guard(c) == 0);
        /* attributes vs the linear function of the position */
        double e0 = fabs((double)out[i].attr[0] - c->x);
        double e1 = TA > 1 ? fabs((double)out[i].attr[1] - c->w) : 0;
        double e2 = TA > 2 ? fabs((double)out[i].attr[2] - (((double)c->y - 2.0 * c->z) / 4 + 65536)) : 0;
        double e = fmax(e0, fmax(e1, e2));
        if (e > s->max_attr_err) s->max_attr_err = e;
        if (TA > 3)
            FXR_CHECK_EQ_INT(name, out[i].attr[3], 0x12345);
    }
    double err = fabs(fa - ra);
    if (err > s->max_area_err) s->max_area_err = err;
    if (fabs(ra) > 1e-3 && err / fabs(ra) > s->max_rel_err) s->max_rel_err = err / fabs(ra);
    if ((n >= 3) != (rn >= 3)) s->count_diff++;
    /* Clip-space error: the symmetric Hausdorff distance between the two
       polygons' boundaries in 4D (x, y, z, w), in LSB.  A vertex-by-vertex
       comparison would be misleading: a later cut interpolates between
       rounded earlier cuts, which slides it along its edge (staying on the
       polygon) by up to LSB / (slope of the plane distance along the edge). */
    if (n >= 3 && rn >= 3) {
        rv4 fo[16];
        for (int i = 0; i < n; i++) { fo[i].x = D(out[i].pos.x); fo[i].y = D(out[i].pos.y); fo[i].z = D(out[i].pos.z); fo[i].w = D(out[i].pos.w); }
        double ve = fmax(hausdorff_dir(fo, n, rout, rn), hausdorff_dir(rout, rn, fo, n)) / LSB;
        s->matched++;
        if (ve > s->max_vert_lsb) s->max_vert_lsb = ve;
        if (ve > 4) s->over4++;
        FXR_CHECK_LE(name, ve, 128);   /* a sanity bound: grows with 1/sin(grazing angle), see docs */
        if (ve > 20 && getenv("CLIPDBG")) {
            printf("%s ve %.1f\n in:", name, ve);
            for (int i = 0; i < 3; i++) printf(" (%d %d %d %d)", in[i].pos.x, in[i].pos.y, in[i].pos.z, in[i].pos.w);
            printf("\n fxr:");
            for (int i = 0; i < n; i++) printf(" (%d %d %d %d)", out[i].pos.x, out[i].pos.y, out[i].pos.z, out[i].pos.w);
            printf("\n ref:");
            for (int i = 0; i < rn; i++) printf(" (%.1f %.1f %.1f %.1f)", rout[i].x*65536, rout[i].y*65536, rout[i].z*65536, rout[i].w*65536);
            printf("\n");
        }
    }
    /* Area bound in NDC: a vertex moved by e LSB in clip space moves by
       about e LSB (1 + |x/w| + |y/w|) / w in NDC, and the area changes by at
       most that times the perimeter.  Bound: e = 1 LSB at every vertex
       (measured: at most a quarter of that). */
    double bound = 0;
    if (rn >= 3) {
        double per = 0, dmax = 0;
        for (int i = 0; i < rn; i++) {
            const rv4 *a = &rout[i], *b = &rout[(i + 1) % rn];
            per += hypot(a->x / a->w - b->x / b->w, a->y / a->w - b->y / b->w);
            dmax = fmax(dmax, LSB * (1 + fabs(a->x / a->w) + fabs(a->y / a->w)) / a->w);
        }
        bound = 1e-9 + dmax * per;
        if (err / bound > s->max_area_ratio) s->max_area_ratio = err / bound;
        FXR_CHECK_LE(name, err, bound);
    }
    if (n >= 3 && fabs(ra) > 1e-6 && fabs(ra) > bound)
        FXR_CHECK(name, (fa > 0) == (ra > 0));   /* winding kept (where the area's sign is resolved) */
}

static void eye_to_clip(fxr_clip_vert *v, const fxr_projection *p, double x, double y, double z)
{
    fxr_vec3 e = { Q(x), Q(y), Q(z) };
    fxr_vec4 c;
    fxr_projection_apply(&c, p, &e);
    set_vert(v, c.x, c.y, c.z, c.w);
}

static void persp(fxr_projection *p)
{
    FXR_CHECK("projection", fxr_projection_perspective(p, fxr_angle_from_deg(Q(60)), Q(1), Q(0.5), Q(100)));
}

FXR_TEST(clip_homog_behind_eye_cases)
{
    fxr_projection p;
    persp(&p);
    homog_stats s = { 0 };
    fxr_clip_vert t[3], out[FXR_CLIP_MAX_VERTS];
    /* one vertex behind the eye (z_eye > 0): a quadrilateral remains (the
       cuts stay inside |x|,|y| <= w, so the counts hold for any guard band) */
    eye_to_clip(&t[0], &p, -0.2, -0.5, -3); eye_to_clip(&t[1], &p, 0.2, -0.5, -3); eye_to_clip(&t[2], &p, 0, 0.5, 2);
    check_tri("one behind", &s, t, 0);
    FXR_CHECK_EQ_INT("one behind: count", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0), 4);
    for (int i = 0; i < 4; i++) FXR_CHECK("one behind: w >= near", out[i].pos.w >= Q(0.5) - 2);
    /* two behind: a triangle remains */
    eye_to_clip(&t[0], &p, -0.2, -0.5, 3); eye_to_clip(&t[1], &p, 0.2, -0.5, 3); eye_to_clip(&t[2], &p, 0, 0.5, -2);
    check_tri("two behind", &s, t, 0);
    FXR_CHECK_EQ_INT("two behind: count", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0), 3);
    /* three behind: nothing */
    eye_to_clip(&t[0], &p, -1, -0.5, 3); eye_to_clip(&t[1], &p, 1, -0.5, 3); eye_to_clip(&t[2], &p, 0, 0.5, 2);
    FXR_CHECK_EQ_INT("three behind: count", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, FXR_CLIP_ALL_PLANES), 0);
    /* exactly on the near plane (z = -w): closed volume, kept unchanged */
    set_vert(&t[0], Q(-0.2), Q(-0.2), Q(-0.5), Q(0.5)); set_vert(&t[1], Q(0.2), Q(-0.2), Q(-0.5), Q(0.5));
    set_vert(&t[2], 0, Q(0.2), Q(-0.5), Q(0.5));
    FXR_CHECK_EQ_INT("on near plane: count", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0), 3);
    for (int i = 0; i < 3; i++) {
        FXR_CHECK_EQ_INT("on near plane: z unchanged", out[i].pos.z, t[i].pos.z);
        FXR_CHECK_EQ_INT("on near plane: x unchanged", out[i].pos.x, t[i].pos.x);
    }
    /* 1 LSB in front of the near plane on one vertex: the other two are cut */
    set_vert(&t[0], Q(-0.2), Q(-0.2), Q(-0.5) - 1, Q(0.5));
    check_tri("1 LSB behind near plane", &s, t, 0);
    /* w = 0 vertices.  A real one is a point in the eye's own plane
       (z_eye = 0): clip z = -2fn/(f-n) < 0 = -w, so the near plane cuts it. */
    eye_to_clip(&t[0], &p, 1, 0.5, 0); eye_to_clip(&t[1], &p, -1, 0, -5); eye_to_clip(&t[2], &p, 1, -1, -5);
    FXR_CHECK_EQ_INT("eye-plane vertex has w = 0", t[0].pos.w, 0);
    check_tri("w=0 one vertex", &s, t, 0);
    eye_to_clip(&t[1], &p, -1, 0, 0);
    check_tri("w=0 two vertices", &s, t, 0);
    eye_to_clip(&t[2], &p, 0, 1, 0);
    FXR_CHECK_EQ_INT("w=0 three vertices", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0), 0);
    /* (0,0,0,0) is the one w = 0 "point" inside all six planes -w <= x,y,z
       <= w (it is no homogeneous point at all); the w >= W_MIN plane keeps it
       from the divide.  Its NDC image is undefined, so only the
       postcondition is checked. */
    set_vert(&t[0], 0, 0, 0, 0); set_vert(&t[1], Q(0.5), 0, 0, Q(1)); set_vert(&t[2], 0, Q(0.5), 0, Q(1));
    FXR_CHECK_EQ_INT("(0,0,0,0) outcode is WMIN only", fxr_clip_outcode_guard(&t[0].pos), FXR_CLIP_WMIN);
    int n = fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0);
    FXR_CHECK_EQ_INT("(0,0,0,0): count", n, 4);
    for (int i = 0; i < n; i++) {
        fxr_window win;
        FXR_CHECK("(0,0,0,0): w >= W_MIN", out[i].pos.w >= FXR_CLIP_W_MIN);
        FXR_CHECK("(0,0,0,0): projects", fxr_project(&win, &out[i].pos, &vp240));
    }
    set_vert(&t[0], Q(1), Q(2), Q(-1), Q(-1)); set_vert(&t[1], Q(-1), Q(2), Q(3), Q(-2)); set_vert(&t[2], Q(1), Q(-2), Q(0), Q(-0.5));
    FXR_CHECK_EQ_INT("all w < 0", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, FXR_CLIP_ALL_PLANES), 0);
    /* A triangle cut by six planes into a 9-gon (found by a random search
       of 2e7 triangles with the default guard band 4; 9 was the largest
       count seen, FXR_CLIP_MAX_VERTS allows 10 for the w plane). */
    set_vert(&t[0], -6455296, 1769472, -1417216, 846848); set_vert(&t[1], -1794048, -6094848, -638976, 926720);
    set_vert(&t[2], 7782400, 4866048, 2031616, 399360);
#if FXR_GUARD_BAND == 4
    FXR_CHECK_EQ_INT("nine-gon", fxr_clip_triangle(out, &t[0], &t[1], &t[2], TA, 0), 9);
#endif
    check_tri("nine-gon", &s, t, 0);
    FXR_CHECK_EQ_INT("bad nattr", fxr_clip_triangle(out, &t[0], &t[1], &t[2], FXR_CLIP_MAX_ATTR + 1, 0), FXR_CLIP_EBADINPUT);
    FXR_CHECK_LE("attribute error (raw units)", s.max_attr_err, FXR_GUARD_BAND + 2);
    printf("  clip_homog cases: clip-space boundary distance max %.2f LSB, area error max %.3g (NDC units^2), attribute error max %.1f raw\n", s.max_vert_lsb, s.max_area_err, s.max_attr_err);
}

FXR_TEST(clip_homog_grazing_ground_plane)
{
    /* A 400 x 400 ground grid (y = 0) around the camera, seen from eye
       heights 0 (the camera inside the plane), 1 LSB, 0.01 and 0.5, looking
       along the horizon and 2 degrees down: triangles run from behind the
       eye to the far plane at grazing angles. */
    fxr_projection p;
    persp(&p);
    homog_stats s = { 0 };
    const double heights[4] = { 0, LSB, 0.01, 0.5 };
    const double pitch[2] = { 0, 2 * M_PI / 180 };
    long zero_area_edge_on = 0;
    for (int h = 0; h < 4; h++)
        for (int pi = 0; pi < 2; pi++) {
            double cp = cos(pitch[pi]), sp = sin(pitch[pi]);
            for (int gx = -10; gx < 10; gx++)
                for (int gz = -10; gz < 10; gz++) {
                    double x0 = gx * 20.0, z0 = gz * 20.0, x1 = x0 + 20, z1 = z0 + 20;
                    double wx[4] = { x0, x1, x1, x0 }, wz[4] = { z0, z0, z1, z1 };
                    fxr_clip_vert v[4];
                    for (int k = 0; k < 4; k++) {
                        /* eye space: ground at y = -height, pitched down */
                        double ey = -heights[h], ez = wz[k];
                        double ry = ey * cp + ez * sp, rz = -ey * sp + ez * cp;
                        eye_to_clip(&v[k], &p, wx[k], ry, rz);
                    }
                    fxr_clip_vert t1[3], t2[3];
                    memcpy(&t1[0], &v[0], sizeof v[0]); memcpy(&t1[1], &v[2], sizeof v[0]); memcpy(&t1[2], &v[1], sizeof v[0]);
                    memcpy(&t2[0], &v[0], sizeof v[0]); memcpy(&t2[1], &v[3], sizeof v[0]); memcpy(&t2[2], &v[2], sizeof v[0]);
                    check_tri("ground", &s, t1, 0);
                    check_tri("ground", &s, t2, 0);
                    if (h == 0 && pi == 0) {
                        fxr_clip_vert o[FXR_CLIP_MAX_VERTS];
                        int n = fxr_clip_triangle(o, &t1[0], &t1[1], &t1[2], TA, 0);
                        if (n >= 3 && ndc_area_fxr(o, n) == 0) zero_area_edge_on++;
                    }
                }
        }
    FXR_CHECK_LE("attribute error (raw units)", s.max_attr_err, FXR_GUARD_BAND + 2);
    printf("  clip_homog ground: %ld triangles, %ld visible (%ld vertices), edge-on zero-area kept %ld, "
           "clip-space boundary distance max %.2f LSB, area error max %.3g, relative %.3g, attribute error max %.1f raw\n",
           s.tris, s.out_tris, s.verts, zero_area_edge_on, s.max_vert_lsb, s.max_area_err, s.max_rel_err, s.max_attr_err);
}

FXR_TEST(clip_homog_random_100k)
{
    fxr_projection p;
    persp(&p);
    homog_stats s = { 0 };
    uint64_t st = 0x40a0;
    for (long i = 0; i < 100000; i++) {
        fxr_clip_vert t[3];
        for (int k = 0; k < 3; k++) {
            if (i % 4 == 0) {
                /* raw clip coordinates, w of either sign and 0 */
                double w = (i % 16 == 0 && k == 0) ? 0 : fxr_rand_range(&st, -4, 20);
                set_vert(&t[k], Q(fxr_rand_range(&st, -30, 30)), Q(fxr_rand_range(&st, -30, 30)),
                         Q(fxr_rand_range(&st, -30, 30)), Q(w));
            } else {
                eye_to_clip(&t[k], &p, fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -110, 20));
            }
        }
        char c[64];
        snprintf(c, sizeof c, "random triangle %ld", i);
        check_tri(c, &s, t, (unsigned)(fxr_rand_u64(&st) & FXR_CLIP_ALL_PLANES));
    }
    FXR_CHECK_LE("attribute error (raw units)", s.max_attr_err, FXR_GUARD_BAND + 2);
    printf("  clip_homog random: %ld triangles, %ld visible (%ld vertices), visibility differs from ref %ld, "
           "clip-space boundary distance max %.2f LSB (%ld compared, %ld over 4 LSB), NDC area error max %.3g, relative (area > 1e-3) %.3g, "
           "worst area error / bound %.3f, attribute error max %.1f raw, largest polygon %d vertices\n",
           s.tris, s.out_tris, s.verts, s.count_diff, s.max_vert_lsb, s.matched, s.over4, s.max_area_err, s.max_rel_err,
           s.max_area_ratio, s.max_attr_err, s.max_n);
}

FXR_TEST(clip_homog_lines)
{
    fxr_projection p;
    persp(&p);
    fxr_clip_vert a, b;
    /* from behind the eye to the middle of the view */
    eye_to_clip(&a, &p, 0.3, 0.2, 2); eye_to_clip(&b, &p, -0.3, -0.2, -10);
    FXR_CHECK("crosses near plane", fxr_clip_line_homog(&a, &b, TA));
    FXR_CHECK_LE("a on near plane: |z + w|", fabs((double)a.pos.z + a.pos.w), 2);
    FXR_CHECK_LE("a at w = near", fabs(D(a.pos.w) - 0.5), 4 * LSB);
    FXR_CHECK_EQ_INT("b unchanged", b.pos.w, Q(10));
    FXR_CHECK_LE("attr x at cut", fabs((double)a.attr[0] - a.pos.x), 3);
    eye_to_clip(&a, &p, 0.3, 0.2, 2); eye_to_clip(&b, &p, -0.3, -0.2, 1);
    FXR_CHECK("both behind rejected", !fxr_clip_line_homog(&a, &b, TA));
    set_vert(&a, 0, 0, 0, 0); set_vert(&b, Q(0.5), Q(0.5), 0, Q(1));
    FXR_CHECK("w = 0 end", fxr_clip_line_homog(&a, &b, TA));
    FXR_CHECK("w = 0 end raised", a.pos.w >= FXR_CLIP_W_MIN);
    /* random: against the double Liang-Barsky on the same planes */
    uint64_t st = 0x11e;
    double max_err = 0;
    long vis = 0, diff = 0;
    for (long i = 0; i < 100000; i++) {
        fxr_clip_vert u, v;
        eye_to_clip(&u, &p, fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -110, 20));
        eye_to_clip(&v, &p, fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -60, 60), fxr_rand_range(&st, -110, 20));
        rv4 ru = { D(u.pos.x), D(u.pos.y), D(u.pos.z), D(u.pos.w) }, rw = { D(v.pos.x), D(v.pos.y), D(v.pos.z), D(v.pos.w) };
        double t0 = 0, t1 = 1;
        bool ref = true;
        for (int k = 0; k < 7 && ref; k++) {
            double d0 = rdist(k, &ru), d1 = rdist(k, &rw);
            if (d0 < 0 && d1 < 0) ref = false;
            else if (d0 < 0) t0 = fmax(t0, d0 / (d0 - d1));
            else if (d1 < 0) t1 = fmin(t1, d0 / (d0 - d1));
            if (t0 > t1) ref = false;
        }
        bool got = fxr_clip_line_homog(&u, &v, TA);
        if (got != ref) { diff++; continue; }
        if (!got) continue;
        vis++;
        fxr_window wa, wb;
        FXR_CHECK("line end a projects", fxr_project(&wa, &u.pos, &vp240));
        FXR_CHECK("line end b projects", fxr_project(&wb, &v.pos, &vp240));
        /* compare in NDC */
        double ax = ru.x + (rw.x - ru.x) * t0, aw = ru.w + (rw.w - ru.w) * t0;
        double bx = ru.x + (rw.x - ru.x) * t1, bw = ru.w + (rw.w - ru.w) * t1;
        double e = fmax(fabs(D(u.pos.x) / D(u.pos.w) - ax / aw), fabs(D(v.pos.x) / D(v.pos.w) - bx / bw));
        if (e > max_err) max_err = e;
    }
    FXR_CHECK_LE("visibility differs from reference", diff, 10);
    FXR_CHECK_LE("NDC end error", max_err, 1e-3);
    printf("  clip_homog lines: 100000 random, %ld visible, decision differs %ld, NDC x end error max %.3g\n", vis, diff, max_err);
}
