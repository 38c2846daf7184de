/* Stability: line clipping on boundaries and corners, degenerate normals
 * and Newell's method, stiff lighting (Phong f = 128 at r.v = 1 - eps,
 * light at the surface point or very far, spot at its cutoff, extreme
 * attenuation), and the iteration bounds of the clip loops. */
#include "stab.h"
#include "test_shade_ref.h"
#include "fxr/clip.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static fxr_q16 Q(double v) { return (fxr_q16)floor(v * 65536.0 + 0.5); }
static fxr_q14 Q14(double v) { return (fxr_q14)floor(v * 16384.0 + 0.5); }

/* ------------------------------------------------------------ lines */

static double pt_err(const fxr_pt2 *p, double x, double y)
{
    return fmax(fabs(p->x - x * 65536.0), fabs(p->y - y * 65536.0));
}

FXR_TEST(stab_lines)
{
    const char *G = "Lines on clip boundaries, through corners, parallel to edges";
    stab_note(G, "Cohen-Sutherland against the closed rectangle [0, 10] x [0, 10] and Cyrus-Beck against\n"
                 "the same square (and a diamond), with end points whose exact clipped positions are\n"
                 "representable: the error is |core - exact| in Q16.16 LSB (bound 0 where the cut is exact,\n"
                 "2 LSB as the clip tests state otherwise).  Steps: Cohen-Sutherland's trace, bound\n"
                 "FXR_CS_MAX_STEPS = 4 (each step retires one edge for good, clip.h).");
    fxr_rect r = {0, 0, Q(10), Q(10)};
    struct { const char *name, *expect; double p[4]; int want; double e[4]; double bound; } cs[] = {
        {"on the left edge x = 0, overhanging", "accepted, cut to (0,0)-(0,10)", {0, -5, 0, 15}, 1, {0, 0, 0, 10}, 0},
        {"on the top edge y = 10, inside its span", "accepted unchanged", {2, 10, 8, 10}, 1, {2, 10, 8, 10}, 0},
        {"through two opposite corners", "accepted, cut to the diagonal", {-5, -5, 15, 15}, 1, {0, 0, 10, 10}, 0},
        {"touching one corner only (outside otherwise)", "accepted as the single point (0,0)", {-5, 5, 5, -5}, 1, {0, 0, 0, 0}, 0},
        {"1 LSB outside the corner", "rejected", {-5, 5 - 1.0 / 65536, 5 - 1.0 / 65536, -5}, 0, {0, 0, 0, 0}, 0},
        {"along the extension of the bottom edge", "rejected (both beyond x = 10)", {11, 0, 20, 0}, 0, {0, 0, 0, 0}, 0},
        {"crossing four edge lines, steep", "accepted, two cuts", {-1, -7, 11, 17}, 1, {2.5, 0, 7.5, 10}, 2},
    };
    int worst_steps = 0;
    for (size_t k = 0; k < sizeof cs / sizeof cs[0]; k++) {
        fxr_pt2 p = {Q(cs[k].p[0]), Q(cs[k].p[1])}, q = {Q(cs[k].p[2]), Q(cs[k].p[3])};
        fxr_cs_trace tr;
        int rc = fxr_clip_cohen_sutherland(&r, &p, &q, &tr);
        double e = rc != cs[k].want ? 1e9 : rc == 1 ? fmax(pt_err(&p, cs[k].e[0], cs[k].e[1]), pt_err(&q, cs[k].e[2], cs[k].e[3])) : 0;
        if (tr.nsteps > worst_steps) worst_steps = tr.nsteps;
        char name[160];
        snprintf(name, sizeof name, "Cohen-Sutherland: %s", cs[k].name);
        stab_row(G, name, cs[k].expect, e + (tr.nsteps > FXR_CS_MAX_STEPS ? 1e9 : 0), cs[k].bound,
                 "rc %d, %d steps, end error %.0f LSB", rc, tr.nsteps, rc == cs[k].want ? e : -1);
    }
    /* Cyrus-Beck: parallel to an edge, on it and 1 LSB either side */
    fxr_pt2 sq[4] = {{0, 0}, {Q(10), 0}, {Q(10), Q(10)}, {0, Q(10)}};
    const double off[3] = {0, -1.0 / 65536, 1.0 / 65536};
    const char *nm[3] = {"on the top edge", "1 LSB inside the top edge", "1 LSB outside the top edge"};
    for (int k = 0; k < 3; k++) {
        fxr_pt2 a = {Q(-2), Q(10 + off[k])}, b = {Q(12), Q(10 + off[k])};
        fxr_cb_step steps[8];
        fxr_cb_trace tr;
        memset(&tr, 0, sizeof tr);
        tr.cap = 8; tr.step = steps;
        int rc = fxr_clip_cyrus_beck(sq, 4, &a, &b, &tr);
        int want = k == 2 ? 0 : 1;
        double e = rc != want ? 1e9 : rc ? fmax(pt_err(&a, 0, 10 + off[k]), pt_err(&b, 10, 10 + off[k])) : 0;
        char name[160];
        snprintf(name, sizeof name, "Cyrus-Beck, parallel to an edge: %s", nm[k]);
        stab_row(G, name, want ? "accepted, cut at x = 0 and x = 10" : "rejected (parallel and outside)", e, 2,
                 "rc %d, %d edges examined, end error %.0f LSB", rc, tr.nsteps, e < 1e9 ? e : -1);
    }
    /* diamond: through a vertex, and along an edge */
    fxr_pt2 dm[4] = {{Q(5), 0}, {Q(10), Q(5)}, {Q(5), Q(10)}, {0, Q(5)}};
    {
        fxr_pt2 a = {Q(5), Q(-3)}, b = {Q(5), Q(13)};
        int rc = fxr_clip_cyrus_beck(dm, 4, &a, &b, NULL);
        double e = rc == 1 ? fmax(pt_err(&a, 5, 0), pt_err(&b, 5, 10)) : 1e9;
        stab_row(G, "Cyrus-Beck, diamond, through two vertices", "accepted, cut at the vertices", e, 2,
                 "rc %d, end error %.0f LSB", rc, e);
        fxr_pt2 c = {Q(-1), Q(4)}, d = {Q(6), Q(11)};
        rc = fxr_clip_cyrus_beck(dm, 4, &c, &d, NULL);
        e = rc == 1 ? fmax(pt_err(&c, 0, 5), pt_err(&d, 5, 10)) : 1e9;
        stab_row(G, "Cyrus-Beck, diamond, along an edge", "accepted, the edge itself", e, 2,
                 "rc %d, end error %.0f LSB", rc, e);
    }
    /* homogeneous line through the eye plane */
    {
        fxr_clip_vert a, b;
        memset(&a, 0, sizeof a); memset(&b, 0, sizeof b);
        a.pos.x = Q(0.5); a.pos.z = Q(0.5); a.pos.w = Q(1);
        b.pos.x = Q(-0.5); b.pos.z = Q(0.5); b.pos.w = Q(-1);
        bool ok = fxr_clip_line_homog(&a, &b, 0);
        int post = ok && a.pos.w >= FXR_CLIP_W_MIN && b.pos.w >= FXR_CLIP_W_MIN && b.pos.z >= -b.pos.w && b.pos.z <= b.pos.w;
        stab_row(G, "homogeneous line from w = 1 to w = -1", "cut before w = 0; both ends satisfy the clip postcondition",
                 post ? 0 : 1, 0, "%s, clipped end w = %d raw, z = %d", ok ? "visible" : "rejected", b.pos.w, b.pos.z);
    }
    /* step bound over random segments, many through corners and on edges */
    {
        uint64_t seed = 99;
        int maxs = 0, iter = 0;
        for (int i = 0; i < 200000; i++) {
            double c[4];
            for (int k = 0; k < 4; k++) {
                double u = fxr_rand_unit(&seed);
                c[k] = u < 0.2 ? 0 : u < 0.4 ? 10 : fxr_rand_range(&seed, -30, 40);
            }
            fxr_pt2 p = {Q(c[0]), Q(c[1])}, q = {Q(c[2]), Q(c[3])};
            fxr_cs_trace tr;
            int rc = fxr_clip_cohen_sutherland(&r, &p, &q, &tr);
            if (rc == FXR_CLIP_EITER) iter++;
            if (tr.nsteps > maxs) maxs = tr.nsteps;
        }
        if (worst_steps > maxs) maxs = worst_steps;
        stab_row(G, "Cohen-Sutherland, 200k random segments (40 % of coordinates on an edge line)",
                 "terminates within FXR_CS_MAX_STEPS, never FXR_CLIP_EITER", maxs + 1e9 * iter, FXR_CS_MAX_STEPS,
                 "max %d steps, %d iteration-bound hits", maxs, iter);
    }
}

/* ---------------------------------------------------------- normals */

static double angle_err(double x, double y, double z, double ux, double uy, double uz)
{
    double l = sqrt(x * x + y * y + z * z), m = sqrt(ux * ux + uy * uy + uz * uz);
    double c = (x * ux + y * uy + z * uz) / (l * m);
    return acos(c > 1 ? 1 : c < -1 ? -1 : c);
}

FXR_TEST(stab_normals)
{
    const char *G = "Zero-length and tiny normals, Newell's method";
    stab_note(G, "fxr_vec3_normalize_q14 scales the input to full precision first, so a vector of a few\n"
                 "LSB keeps its direction: the bound is the Q1.14 rounding of a unit vector, sqrt(3)/2 LSB\n"
                 "of 2^-14 = 5.3e-5 rad.  fxr_normal_newell is exact in 64 bits (shade.h): its direction\n"
                 "error is the final rounding to 16 bits, bound 2^-15 rad x 2.  Degenerate input must\n"
                 "return false, never a garbage direction.");
    const int tiny[5][3] = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {3, -2, 1}, {-1, 0, 2}};
    for (int k = 0; k < 5; k++) {
        fxr_vec3 v = {tiny[k][0], tiny[k][1], tiny[k][2]};
        fxr_vec3q14 u;
        bool ok = fxr_vec3_normalize_q14(&u, &v);
        double e = ok ? angle_err(v.x, v.y, v.z, u.x, u.y, u.z) : 1e9;
        double len = sqrt((double)u.x * u.x + (double)u.y * u.y + (double)u.z * u.z) / 16384.0;
        char name[96];
        snprintf(name, sizeof name, "normalize (%d, %d, %d) raw LSB", tiny[k][0], tiny[k][1], tiny[k][2]);
        stab_row(G, name, "unit vector in the same direction", e, 5.3e-5 * 1.01,
                 "direction error %.2e rad, |u| = %.5f", e, len);
    }
    {
        fxr_vec3 z = {0, 0, 0};
        fxr_vec3q14 u = {1, 2, 3};
        bool ok = fxr_vec3_normalize_q14(&u, &z);
        stab_row(G, "normalize the zero vector", "false and (0, 0, 0)", (ok ? 1 : 0) + abs(u.x) + abs(u.y) + abs(u.z), 0,
                 "%s, (%d, %d, %d)", ok ? "true" : "false", u.x, u.y, u.z);
    }
    /* shading with a zero normal: ambient only */
    {
        fxr_lighting L;
        memset(&L, 0, sizeof L);
        L.nlights = 1;
        L.light[0].type = FXR_LIGHT_POINT;
        L.light[0].position.z = Q(2);
        L.light[0].color.r = L.light[0].color.g = L.light[0].color.b = Q14(1);
        L.light[0].ambient.r = Q14(0.1);
        L.light[0].kc = FXR_Q16_ONE;
        L.global_ambient.r = L.global_ambient.g = L.global_ambient.b = Q14(0.2);
        static fxr_pow_table pt;
        FXR_CHECK("pow", fxr_pow_table_build(&pt, Q(32)));
        fxr_material m;
        memset(&m, 0, sizeof m);
        m.ambient.r = m.ambient.g = m.ambient.b = Q14(0.5);
        m.diffuse.r = m.diffuse.g = m.diffuse.b = Q14(0.8);
        m.specular.r = m.specular.g = m.specular.b = Q14(0.5);
        m.shininess = &pt;
        fxr_vec3 p = {0, 0, Q(-1)};
        fxr_vec3q14 n0 = {0, 0, 0}, n1 = {0, 0, 1};
        int bd;
        double e0 = shade_err(&L, &m, &p, &n0, 1e-3, &bd, NULL);
        double e1 = shade_err(&L, &m, &p, &n1, 1e-3, &bd, NULL);
        stab_row(G, "shading with normal (0, 0, 0)", "ambient terms only (n.s = 0: no diffuse, no specular)", e0,
                 1.0 / 255, "error vs double %.2e (full scale 1)", e0);
        stab_row(G, "shading with normal (0, 0, 1 LSB) (not renormalised)", "as given: diffuse ~0", e1, 1.0 / 255,
                 "error vs double %.2e", e1);
    }
    /* Newell */
    struct { const char *name, *expect; double p[5][3]; int n; int want; } nw[] = {
        {"non-planar quad (saddle, heights +-0.5)", "the average plane's normal (0, 0, 1)",
         {{0, 0, 0.5}, {1, 0, -0.5}, {1, 1, 0.5}, {0, 1, -0.5}}, 4, 1},
        {"all vertices collinear", "false (no plane)", {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, 4, 0},
        {"collinear run plus one vertex off the line", "the triangle's normal", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 2, 0}}, 5, 1},
        {"duplicate vertices in a triangle", "the triangle's normal", {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 1}}, 5, 1},
        {"all vertices equal", "false", {{7, 7, 7}, {7, 7, 7}, {7, 7, 7}}, 3, 0},
        {"tiny triangle, 1 LSB legs", "exact direction (0, 0, 1)", {{100, 100, 3}, {100 + 1.0 / 65536, 100, 3}, {100, 100 + 1.0 / 65536, 3}}, 3, 1},
    };
    for (size_t k = 0; k < sizeof nw / sizeof nw[0]; k++) {
        fxr_vec3 pts[5], n;
        double rx = 0, ry = 0, rz = 0;
        for (int i = 0; i < nw[k].n; i++) {
            pts[i].x = Q(nw[k].p[i][0]); pts[i].y = Q(nw[k].p[i][1]); pts[i].z = Q(nw[k].p[i][2]);
        }
        for (int i = 0; i < nw[k].n; i++) {
            const fxr_vec3 *a = &pts[i], *b = &pts[(i + 1) % nw[k].n];
            double ay = a->y / 65536.0, az = a->z / 65536.0, ax = a->x / 65536.0;
            double by = b->y / 65536.0, bz = b->z / 65536.0, bx = b->x / 65536.0;
            rx += (ay - by) * (az + bz); ry += (az - bz) * (ax + bx); rz += (ax - bx) * (ay + by);
        }
        bool ok = fxr_normal_newell(&n, pts, NULL, nw[k].n);
        double e;
        if (!nw[k].want)
            e = ok ? 1 : 0;
        else
            e = ok ? angle_err(rx, ry, rz, n.x, n.y, n.z) : 1e9;
        char name[128];
        snprintf(name, sizeof name, "Newell: %s", nw[k].name);
        stab_row(G, name, nw[k].expect, e, nw[k].want ? 2 * pow(2, -15) : 0,
                 "%s: normal (%.4f, %.4f, %.4f), direction error %.2e rad", ok ? "true" : "false",
                 ok ? n.x / 65536.0 : 0.0, ok ? n.y / 65536.0 : 0.0, ok ? n.z / 65536.0 : 0.0, ok && nw[k].want ? e : 0.0);
    }
}

/* ---------------------------------------------------------- lighting */

/* Bound of the power table in Q1.14 LSB: 4 (2.4e-4) for the default 256
   entries with interpolation (docs/shading.md measures 2e-4); the coarse
   tables are only held to their worst case (0.032 of full scale). */
#if FXR_POW_TABLE_SIZE >= 256 && FXR_POW_TABLE_LERP
#define TABLE_LSB 4
#else
#define TABLE_LSB 524
#endif

typedef struct {
    fxr_lighting L;
    fxr_material m;
    fxr_pow_table shin, spot;
} light_case;

static void lc_init(light_case *c, int type, double f)
{
    memset(c, 0, sizeof *c);
    FXR_CHECK("pow", fxr_pow_table_build(&c->shin, Q(f)));
    /* small enough that ambient + diffuse + specular < 1: no clamping hides an error */
    c->m.ambient.r = c->m.ambient.g = c->m.ambient.b = Q14(0.1);
    c->m.diffuse.r = c->m.diffuse.g = c->m.diffuse.b = Q14(0.3);
    c->m.specular.r = c->m.specular.g = c->m.specular.b = Q14(0.4);
    c->m.shininess = &c->shin;
    c->m.model = FXR_MODEL_PHONG;
    c->L.nlights = 1;
    fxr_light *l = &c->L.light[0];
    l->type = (uint8_t)type;
    l->color.r = l->color.g = l->color.b = Q14(1);
    l->kc = FXR_Q16_ONE;
    l->spot_cos_cutoff = -FXR_Q14_ONE;
}

FXR_TEST(stab_lighting)
{
    const char *G = "Stiff lighting";
    stab_note(G, "fxr_shade against the double evaluation of the same equation (test_shade_ref.c: exact\n"
                 "values of the fixed-point inputs, gates within 1e-3 of a threshold may fall either way).\n"
                 "Error in full-scale units; bound 1/255 (one 8-bit level), the bound of test_shade.c.\n"
                 "The table lookup alone (x^128 near x = 1) is checked against pow() in Q1.14 LSB.");
    static light_case c;
    int bd;
    /* Phong f = 128 with r.v = 1 - eps: straight through the table in Q2.28 */
    lc_init(&c, FXR_LIGHT_DIRECTIONAL, 128);
    const int eps_sh[5] = {28, 24, 20, 14, 10};
    for (int k = 0; k < 5; k++) {
        double eps = pow(2, -eps_sh[k]);
        int32_t x28 = (int32_t)((1 << 28) - ((int64_t)1 << (28 - eps_sh[k])));
        double got = fxr_pow_lookup28(&c.shin, x28) / 16384.0, want = pow(1 - eps, 128);
        double e = fabs(got - want) * 16384;
        char name[96];
        snprintf(name, sizeof name, "x^128 at x = 1 - 2^-%d (table, Q2.28 input)", eps_sh[k]);
        stab_row(G, name, "(1 - eps)^128 = 1 - 128 eps to the table's accuracy", e, TABLE_LSB,
                 "%.6f vs %.6f: %.2f LSB of Q1.14", got, want, e);
    }
    /* through fxr_shade: n = z, viewer on the axis, light tilted by theta */
    const double th[3] = {1e-4, 1e-3, 0.02};
    for (int k = 0; k < 3; k++) {
        fxr_vec3 p = {0, 0, Q(-2)};
        fxr_vec3q14 n = {0, 0, FXR_Q14_ONE};
        c.L.light[0].to_light.x = Q14(sin(th[k]));
        c.L.light[0].to_light.z = Q14(cos(th[k]));
        double e = shade_err(&c.L, &c.m, &p, &n, 1e-3, &bd, NULL);
        char name[128];
        snprintf(name, sizeof name, "Phong f = 128, r.v = cos(%g) = 1 - %.1e", 2 * th[k], 2 * th[k] * th[k]);
        stab_row(G, name, "specular peak within a level", e, 1.0 / 255, "error %.2e (%.2f levels)", e, e * 255);
    }
    /* light exactly at the surface point, and very close */
    lc_init(&c, FXR_LIGHT_POINT, 32);
    {
        fxr_vec3 p = {Q(0.5), Q(0.25), Q(-3)};
        fxr_vec3q14 n = {0, 0, FXR_Q14_ONE};
        c.L.light[0].position.x = p.x; c.L.light[0].position.y = p.y; c.L.light[0].position.z = p.z;
        double e = shade_err(&c.L, &c.m, &p, &n, 1e-3, &bd, NULL);
        stab_row(G, "point light exactly at the surface point", "s = 0: ambient + attenuated ambient only, finite",
                 e, 1.0 / 255, "error %.2e", e);
        c.L.light[0].position.z = p.z + 1;   /* 1 LSB above */
        e = shade_err(&c.L, &c.m, &p, &n, 1e-3, &bd, NULL);
        stab_row(G, "point light 1 LSB above the surface", "full diffuse, s = n", e, 1.0 / 255, "error %.2e", e);
    }
    /* light at huge distance */
    {
        fxr_vec3 p = {Q(-1), Q(0.5), Q(-2)};
        fxr_vec3q14 n = {Q14(0.6), 0, Q14(0.8)};
        c.L.light[0].position.x = Q(16000); c.L.light[0].position.y = Q(9000); c.L.light[0].position.z = Q(16000);
        double e = shade_err(&c.L, &c.m, &p, &n, 1e-3, &bd, NULL);
        stab_row(G, "point light at (16000, 9000, 16000), |P - p| = 24000", "direction exact to Q1.14, no overflow", e,
                 1.0 / 255, "error %.2e", e);
        c.L.light[0].position.x = FXR_Q16_MAX; c.L.light[0].position.y = FXR_Q16_MIN; c.L.light[0].position.z = FXR_Q16_MAX;
        fxr_rgb14 o;
        fxr_shade(&c.L, &c.m, &p, &n, &o);
        int inrange = o.r >= 0 && o.r <= FXR_Q14_ONE && o.g >= 0 && o.g <= FXR_Q14_ONE;
        stab_row(G, "point light at the Q16.16 range ends (outside the documented +-16384)",
                 "finite and in [0, 1] (saturating; no bound on the error is claimed)", inrange ? 0 : 1, 0,
                 "(%.4f, %.4f, %.4f)", o.r / 16384.0, o.g / 16384.0, o.b / 16384.0);
    }
    /* attenuation: tiny and huge denominators */
    {
        fxr_vec3 p = {0, 0, Q(-2)};
        fxr_vec3q14 n = {0, 0, FXR_Q14_ONE};
        c.L.light[0].position.x = 0; c.L.light[0].position.y = 0; c.L.light[0].position.z = Q(-1);
        const double kc[4] = {0, 1.0 / 65536, 1, 30000};
        const double kq[4] = {0, 0, 30000, 30000};
        const char *nm[4] = {"kc = kl = kq = 0 (zero denominator)", "kc = 1 LSB (att = 65536)",
                             "kq = 30000 at d = 1 (att = 3.3e-5)", "kc = kq = 30000 (att = 1.7e-5)"};
        for (int k = 0; k < 4; k++) {
            c.L.light[0].kc = Q(kc[k]); c.L.light[0].kl = 0; c.L.light[0].kq = Q(kq[k]);
            shade_info info;
            double e = shade_err(&c.L, &c.m, &p, &n, 1e-3, &bd, &info);
            char name[128];
            snprintf(name, sizeof name, "attenuation: %s", nm[k]);
            stab_row(G, name, k < 2 ? "largest attenuation, result clamped to 1" : "light contributes ~0", e,
                     1.0 / 255, "error %.2e (gain %.3g)", e, info.gain);
        }
    }
    /* spot exactly at its cutoff */
    lc_init(&c, FXR_LIGHT_SPOT, 16);
    {
        fxr_light *l = &c.L.light[0];
        l->position.x = 0; l->position.y = 0; l->position.z = 0;
        l->spot_dir.x = 0; l->spot_dir.y = 0; l->spot_dir.z = -FXR_Q14_ONE;
        /* cutoff 30 degrees: points at exactly 30 degrees off the axis */
        l->spot_cos_cutoff = Q14(cos(3.14159265358979323846 / 6));
        const double ang[3] = {0, 5e-3, -5e-3};
        const char *nm[3] = {"exactly at the cutoff angle", "5e-3 rad inside the cone", "5e-3 rad outside the cone"};
        for (int k = 0; k < 3; k++) {
            double a = acos(l->spot_cos_cutoff / 16384.0) - ang[k];
            fxr_vec3 p = {Q(2 * sin(a)), 0, Q(-2 * cos(a))};
            fxr_vec3q14 n = {0, 0, FXR_Q14_ONE};
            /* tol 2e-4 in cosine units: the +-5e-3 rad points (2.5e-3 in
               cosine) are decided, the exact one may go either way */
            double e = shade_err(&c.L, &c.m, &p, &n, 2e-4, &bd, NULL);
            char name[96];
            snprintf(name, sizeof name, "spotlight: %s", nm[k]);
            stab_row(G, name, k == 0 ? "either side of the gate (GL: inside when -s.d >= cos cutoff)" :
                                   k == 1 ? "lit" : "unlit", e, 1.0 / 255, "error %.2e%s", e, bd ? " (gate within tol)" : "");
        }
    }
}

/* ------------------------------------------------- iteration bounds */

FXR_TEST(stab_iteration_bounds)
{
    const char *G = "Iteration bounds of the loops";
    stab_note(G, "Every loop of the core whose trip count depends on data, with its bound (from the code)\n"
                 "and, where a result exposes it, the largest count measured here or by the fuzz targets:\n\n"
                 "- Cohen-Sutherland clip steps: <= FXR_CS_MAX_STEPS = 4, else FXR_CLIP_EITER (rows in 'Lines').\n"
                 "- Cyrus-Beck: one pass over the n polygon edges (stops early on rejection).\n"
                 "- Sutherland-Hodgman: nc passes, each output <= the caller's capacity (FXR_CLIP_ECAPACITY).\n"
                 "- Homogeneous clipping: 7 planes, <= FXR_CLIP_MAX_VERTS = 10 vertices.\n"
                 "- Weiler-Atherton: ring building adds one node per iteration, <= FXR_WA_MAX_NODES\n"
                 "  (FXR_CLIP_ECAPACITY); boundary tracing takes <= nsel steps per loop, else FXR_CLIP_ETOPOLOGY.\n"
                 "- Ear clipping (mesh_tri.c): n - 3 cuts, each tries <= m candidate ears.\n"
                 "- Rasterizer: rows <= band height, span pixels <= frame width (fuzz_raster checks the count\n"
                 "  equals the exact coverage); lines <= max(|dx|, |dy|) / subpixel + 1 pixels.\n"
                 "- fxr_isqrt64: 32 bit pairs; fxr_rsqrt/fxr_recip: FXR_RSQRT_NEWTON steps; power table\n"
                 "  build: N entries, 28 bisection steps for x0, <= 16 square roots per entry.");
    uint64_t seed = 7;
    int worst_excess = -1000, max_steps = 0;
    for (int i = 0; i < 50000; i++) {
        int n = 3 + (int)(fxr_rand_u64(&seed) % 14);
        fxr_pt2 poly[16];
        /* a convex polygon: points on a circle in angle order */
        double a0 = fxr_rand_range(&seed, 0, 6.28318530718);
        for (int k = 0; k < n; k++) {
            double a = a0 + 6.28318530718 * k / n;
            poly[k].x = Q(100 + 50 * cos(a)); poly[k].y = Q(100 + 50 * sin(a));
        }
        fxr_pt2 p = {Q(fxr_rand_range(&seed, 0, 200)), Q(fxr_rand_range(&seed, 0, 200))};
        fxr_pt2 q = {Q(fxr_rand_range(&seed, 0, 200)), Q(fxr_rand_range(&seed, 0, 200))};
        fxr_cb_step steps[16];
        fxr_cb_trace tr;
        memset(&tr, 0, sizeof tr);
        tr.cap = 16; tr.step = steps;
        if (fxr_clip_cyrus_beck(poly, n, &p, &q, &tr) < 0)
            continue;
        if (tr.nsteps - n > worst_excess) worst_excess = tr.nsteps - n;
        if (tr.nsteps > max_steps) max_steps = tr.nsteps;
    }
    stab_row(G, "Cyrus-Beck, 50k random segments vs 3..16-gons", "edges examined <= n", worst_excess, 0,
             "max (examined - n) = %d, most edges examined %d", worst_excess, max_steps);
    {
        fxr_pt2 subj[12], clip[8], out[64], scratch[64];
        long over = 0, cap_err = 0;
        for (int i = 0; i < 20000; i++) {
            int ns = 3 + (int)(fxr_rand_u64(&seed) % 10), nc = 3 + (int)(fxr_rand_u64(&seed) % 6);
            for (int k = 0; k < ns; k++) { subj[k].x = Q(fxr_rand_range(&seed, -50, 50)); subj[k].y = Q(fxr_rand_range(&seed, -50, 50)); }
            for (int k = 0; k < nc; k++) {
                double a = 6.28318530718 * k / nc;
                clip[k].x = Q(30 * cos(a)); clip[k].y = Q(30 * sin(a));
            }
            int cap = 4 + (int)(fxr_rand_u64(&seed) % 60);
            int rc = fxr_clip_sutherland_hodgman(out, scratch, cap, subj, ns, clip, nc);
            if (rc == FXR_CLIP_ECAPACITY) cap_err++;
            else if (rc > cap) over++;
        }
        stab_row(G, "Sutherland-Hodgman, 20k random subjects, capacity 4..63", "output <= capacity or FXR_CLIP_ECAPACITY",
                 (double)over, 0, "%ld over capacity, %ld FXR_CLIP_ECAPACITY returns", over, cap_err);
    }
}
