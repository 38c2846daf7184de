/* Weiler-Atherton: exact expected pieces for the degenerate contacts, and
   seeded random concave polygons against double references. */
#include "check.h"
#include "test_clip_ref.h"
#include <stdlib.h>
#include <string.h>

static fxr_wa_work wa;   /* ~9 KB: static, as a firmware caller would keep it */

static int mkpoly(fxr_pt2 *p, const double (*v)[2], int n)
{
    for (int i = 0; i < n; i++) { p[i].x = Q(v[i][0]); p[i].y = Q(v[i][1]); }
    return n;
}

/* piece (n vertices at got) equals the expected cycle (any start vertex) */
static bool same_cycle(const fxr_pt2 *got, int n, const double (*want)[2], int m)
{
    if (n != m) return false;
    for (int s = 0; s < n; s++) {
        bool ok = true;
        for (int i = 0; i < n && ok; i++)
            ok = got[(s + i) % n].x == Q(want[i][0]) && got[(s + i) % n].y == Q(want[i][1]);
        if (ok) return true;
    }
    return false;
}

typedef struct { const double (*v)[2]; int n; } want_piece;

static void expect_pieces(const char *name, const double (*a)[2], int na, const double (*b)[2], int nb,
                          const want_piece *want, int nwant)
{
    fxr_pt2 pa[32], pb[32], out[128];
    int len[8];
    mkpoly(pa, a, na); mkpoly(pb, b, nb);
    for (int order = 0; order < 2; order++) {      /* A∩B and B∩A must agree */
        int k = order ? fxr_clip_weiler_atherton(&wa, pb, nb, pa, na, out, 128, len, 8)
                      : fxr_clip_weiler_atherton(&wa, pa, na, pb, nb, out, 128, len, 8);
        char c[96];
        snprintf(c, sizeof c, "%s (%s)", name, order ? "B vs A" : "A vs B");
        FXR_CHECK_EQ_INT(c, k, nwant);
        if (k != nwant) {
            int off = 0;
            for (int i = 0; i < k; i++) {
                printf("    piece %d:", i);
                for (int j = 0; j < len[i]; j++) printf(" (%g,%g)", D(out[off + j].x), D(out[off + j].y));
                printf("\n");
                off += len[i];
            }
            continue;
        }
        /* every expected piece appears once */
        for (int w = 0; w < nwant; w++) {
            int found = 0, off = 0;
            for (int i = 0; i < k; i++) { if (same_cycle(out + off, len[i], want[w].v, want[w].n)) found++; off += len[i]; }
            FXR_CHECK_EQ_INT(c, found, 1);
        }
    }
}

static const double sq04[4][2] = { {0, 0}, {4, 0}, {4, 4}, {0, 4} };

/* The fixed cases below have polygons of up to 8 vertices and need up to
   64 nodes; a smaller workspace (the option matrix's FXR_WA_MAX_VERTS 3,
   FXR_WA_MAX_NODES 16) returns FXR_CLIP_ECAPACITY for them, which
   clip_wa_random checks pair by pair. */
#define WA_FIXED_CASES_FIT (FXR_WA_MAX_VERTS >= 8 && FXR_WA_MAX_NODES >= 64)
#define WA_NEED_ROOM()                                                                                          \
    do {                                                                                                        \
        if (!WA_FIXED_CASES_FIT)                                                                                \
            FXR_SKIP("polygons of up to 8 vertices, 64 nodes: more than FXR_WA_MAX_VERTS / FXR_WA_MAX_NODES"); \
    } while (0)

FXR_TEST(clip_wa_overlap_identical_disjoint_inside)
{
    WA_NEED_ROOM();
    static const double b[4][2] = { {2, 2}, {6, 2}, {6, 6}, {2, 6} };
    static const double r1[4][2] = { {2, 2}, {4, 2}, {4, 4}, {2, 4} };
    want_piece w1 = { r1, 4 };
    expect_pieces("overlapping squares", sq04, 4, b, 4, &w1, 1);
    want_piece w2 = { sq04, 4 };
    expect_pieces("identical", sq04, 4, sq04, 4, &w2, 1);
    static const double sq04cw[4][2] = { {0, 0}, {0, 4}, {4, 4}, {4, 0} };
    expect_pieces("identical, opposite windings", sq04, 4, sq04cw, 4, &w2, 1);
    static const double far[4][2] = { {10, 10}, {12, 10}, {12, 12}, {10, 12} };
    expect_pieces("disjoint", sq04, 4, far, 4, NULL, 0);
    static const double in[3][2] = { {1, 1}, {3, 1}, {2, 3} };
    want_piece w3 = { in, 3 };
    expect_pieces("one inside the other", sq04, 4, in, 3, &w3, 1);
}

FXR_TEST(clip_wa_notch_two_pieces)
{
    WA_NEED_ROOM();
    /* U shape (concave) against a bar across both arms. */
    static const double u[8][2] = { {0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6} };
    static const double bar[4][2] = { {-1, 3}, {7, 3}, {7, 5}, {-1, 5} };
    static const double p1[4][2] = { {0, 3}, {2, 3}, {2, 5}, {0, 5} }, p2[4][2] = { {4, 3}, {6, 3}, {6, 5}, {4, 5} };
    want_piece w[2] = { { p1, 4 }, { p2, 4 } };
    expect_pieces("notch", u, 8, bar, 4, w, 2);
}

FXR_TEST(clip_wa_concave_vs_concave)
{
    WA_NEED_ROOM();
    /* U opening up against an arch (U opening down): two L-shaped pieces. */
    static const double u[8][2] = { {0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6} };
    static const double arch[8][2] = { {-1, 1}, {1, 1}, {1, 4}, {5, 4}, {5, 1}, {7, 1}, {7, 7}, {-1, 7} };
    static const double p1[6][2] = { {0, 1}, {1, 1}, {1, 4}, {2, 4}, {2, 6}, {0, 6} };
    static const double p2[6][2] = { {5, 1}, {6, 1}, {6, 6}, {4, 6}, {4, 4}, {5, 4} };
    want_piece w[2] = { { p1, 6 }, { p2, 6 } };
    expect_pieces("concave vs concave", u, 8, arch, 8, w, 2);
}

FXR_TEST(clip_wa_degenerate_contacts)
{
    WA_NEED_ROOM();
    /* Shared corner only / shared edge only: zero area, no piece. */
    static const double c1[4][2] = { {4, 4}, {8, 4}, {8, 8}, {4, 8} };
    expect_pieces("shared corner only", sq04, 4, c1, 4, NULL, 0);
    static const double e1[4][2] = { {4, 0}, {8, 0}, {8, 4}, {4, 4} };
    expect_pieces("shared edge only (opposite directions)", sq04, 4, e1, 4, NULL, 0);
    /* Shared vertices and a collinear edge running the same way. */
    static const double t1[3][2] = { {0, 0}, {4, 0}, {0, 4} }, t2[3][2] = { {0, 0}, {4, 4}, {0, 4} };
    static const double r1[3][2] = { {0, 0}, {2, 2}, {0, 4} };
    want_piece w1 = { r1, 3 };
    expect_pieces("shared vertices + collinear edge", t1, 3, t2, 3, &w1, 1);
    /* Vertices of B lying on A's edges. */
    static const double t3[3][2] = { {2, 0}, {6, 2}, {2, 4} };
    static const double r3[4][2] = { {2, 0}, {4, 1}, {4, 3}, {2, 4} };
    want_piece w3 = { r3, 4 };
    expect_pieces("vertex on edge", sq04, 4, t3, 3, &w3, 1);
    /* A vertex touching an edge from outside: no piece. */
    static const double t4[3][2] = { {4, 2}, {6, 0}, {6, 4} };
    expect_pieces("vertex touching from outside", sq04, 4, t4, 3, NULL, 0);
    /* Collinear overlapping edges, partial, same direction. */
    static const double s5[4][2] = { {2, 0}, {6, 0}, {6, 3}, {2, 3} };
    static const double r5[4][2] = { {2, 0}, {4, 0}, {4, 3}, {2, 3} };
    want_piece w5 = { r5, 4 };
    expect_pieces("collinear overlap, same direction", sq04, 4, s5, 4, &w5, 1);
    /* Collinear overlap with the other polygon on the far side. */
    static const double s6[4][2] = { {1, -3}, {3, -3}, {3, 0}, {1, 0} };
    expect_pieces("collinear overlap, opposite sides", sq04, 4, s6, 4, NULL, 0);
    /* A square inside touching the boundary along a whole edge and corners. */
    static const double s7[4][2] = { {0, 0}, {2, 0}, {2, 2}, {0, 2} };
    want_piece w7 = { s7, 4 };
    expect_pieces("inside, sharing two edges", sq04, 4, s7, 4, &w7, 1);
    /* Diamond with its vertices on the square's edge midpoints. */
    static const double dm[4][2] = { {2, 0}, {4, 2}, {2, 4}, {0, 2} };
    want_piece w8 = { dm, 4 };
    expect_pieces("inscribed diamond", sq04, 4, dm, 4, &w8, 1);
    /* Non-integer cut: the result is rounded once (1/3 is not a Q16.16). */
    static const double tri[3][2] = { {0, 0}, {3, 0}, {0, 3} }, sq1[4][2] = { {1, -1}, {2, -1}, {2, 5}, {1, 5} };
    fxr_pt2 pa[3], pb[4], out[16];
    int len[4];
    mkpoly(pa, tri, 3); mkpoly(pb, sq1, 4);
    FXR_CHECK_EQ_INT("strip", fxr_clip_weiler_atherton(&wa, pa, 3, pb, 4, out, 16, len, 4), 1);
    FXR_CHECK_EQ_INT("strip vertices", len[0], 4);
    /* errors */
    FXR_CHECK_EQ_INT("capacity (pieces)", fxr_clip_weiler_atherton(&wa, pa, 3, pb, 4, out, 16, len, 0), FXR_CLIP_ECAPACITY);
    FXR_CHECK_EQ_INT("capacity (vertices)", fxr_clip_weiler_atherton(&wa, pa, 3, pb, 4, out, 2, len, 4), FXR_CLIP_ECAPACITY);
    fxr_pt2 line[3] = { { 0, 0 }, { Q(1), Q(1) }, { Q(2), Q(2) } };
    FXR_CHECK_EQ_INT("zero-area input", fxr_clip_weiler_atherton(&wa, line, 3, pb, 4, out, 16, len, 4), FXR_CLIP_EBADINPUT);
}

/* point in polygon (double, even-odd) and distance to its boundary */
static bool rin(const rpt *p, int n, rpt q)
{
    bool in = false;
    for (int i = 0, j = n - 1; i < n; j = i++)
        if ((p[i].y > q.y) != (p[j].y > q.y) && q.x < (p[j].x - p[i].x) * (q.y - p[i].y) / (p[j].y - p[i].y) + p[i].x)
            in = !in;
    return in;
}
static double rbd(const rpt *p, int n, rpt q)
{
    double d = INFINITY;
    for (int i = 0; i < n; i++) d = fmin(d, seg_pt_dist(p[i], p[(i + 1) % n], q));
    return d;
}

/* star-shaped (so simple) random polygon; grid > 0 snaps to multiples */
static int star(uint64_t *st, rpt *r, fxr_pt2 *f, int n, double cx, double cy, double rmin, double rmax, double grid)
{
    double a = fxr_rand_range(st, 0, 2 * M_PI);
    for (int i = 0; i < n; i++) {
        double ang = a + 2 * M_PI * (i + 0.8 * fxr_rand_unit(st)) / n, rad = fxr_rand_range(st, rmin, rmax);
        double x = cx + rad * cos(ang), y = cy + rad * sin(ang);
        if (grid > 0) { x = round(x / grid) * grid; y = round(y / grid) * grid; }
        f[i].x = Q(x); f[i].y = Q(y);
        r[i].x = D(f[i].x); r[i].y = D(f[i].y);
    }
    return n;
}

static bool simple_poly(const rpt *p, int n)
{
    /* no two non-adjacent edges touch, adjacent edges not folded back */
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            rpt a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
            bool adj = j == i + 1 || (i == 0 && j == n - 1);
            double d1 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            double d2 = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
            double d3 = (d.x - c.x) * (a.y - c.y) - (d.y - c.y) * (a.x - c.x);
            double d4 = (d.x - c.x) * (b.y - c.y) - (d.y - c.y) * (b.x - c.x);
            if (adj) {
                rpt s = j == i + 1 ? a : c, m = j == i + 1 ? b : d, e = j == i + 1 ? d : b;  /* s-m-e around shared vertex m */
                if (j != i + 1) { s = c; m = a; e = b; }
                double cr = (m.x - s.x) * (e.y - s.y) - (m.y - s.y) * (e.x - s.x);
                double dt = (m.x - s.x) * (e.x - m.x) + (m.y - s.y) * (e.y - m.y);
                if (cr == 0 && dt < 0) return false;
                if ((a.x == b.x && a.y == b.y) || (c.x == d.x && c.y == d.y)) return false;
                continue;
            }
            if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return false;
            if (d1 == 0 && seg_pt_dist(a, b, c) == 0) return false;
            if (d2 == 0 && seg_pt_dist(a, b, d) == 0) return false;
            if (d3 == 0 && seg_pt_dist(c, d, a) == 0) return false;
            if (d4 == 0 && seg_pt_dist(c, d, b) == 0) return false;
        }
    return true;
}

typedef struct { long pairs, pieces, topo, samples, wrong, multi, capacity; double max_area_err, max_rel; } wa_stats;

static void wa_random_pair(wa_stats *s, const rpt *ra, const fxr_pt2 *fa, int na, const rpt *rb, const fxr_pt2 *fb, int nb,
                           bool b_convex, uint64_t *st, long idx, double range)
{
    static fxr_pt2 out[1024];
    int len[64];
    char c[64];
    snprintf(c, sizeof c, "random pair %ld", idx);
    int k = fxr_clip_weiler_atherton(&wa, fa, na, fb, nb, out, 1024, len, 64);
    s->pairs++;
    /* a pair that cannot fit the workspace is refused: a polygon of more
       vertices than FXR_WA_MAX_VERTS as bad input (clip_wa.c), possibly
       more nodes (na + nb vertices, at most na * nb crossings) than
       FXR_WA_MAX_NODES for capacity; with the default workspace every pair
       here fits */
    if ((na > FXR_WA_MAX_VERTS || nb > FXR_WA_MAX_VERTS) && k == FXR_CLIP_EBADINPUT) {
        s->capacity++;
        return;
    }
    if (k == FXR_CLIP_ECAPACITY && na + nb + na * nb > FXR_WA_MAX_NODES) {
        s->capacity++;
        return;
    }
    if (k == FXR_CLIP_ETOPOLOGY) s->topo++;
    FXR_CHECK(c, k >= 0);
    if (k < 0) return;
    s->pieces += k;
    if (k > 1) s->multi++;
    /* area: sum of pieces (all counter-clockwise) */
    double area = 0;
    int off = 0;
    for (int i = 0; i < k; i++) {
        double ai = fxr_area(out + off, len[i]);
        FXR_CHECK(c, ai > 0);
        area += ai;
        off += len[i];
    }
    if (b_convex) {
        rpt tmp[512];
        int rn = ref_sh(tmp, ra, na, rb, nb);
        double ref = rn >= 3 ? fabs(ref_area(tmp, rn)) : 0;
        double e = fabs(area - ref);
        if (e > s->max_area_err) s->max_area_err = e;
        if (ref > 1 && e / ref > s->max_rel) s->max_rel = e / ref;
        /* each of the <= na*nb rounded cut points moves <= 1 LSB: area error
           <= perimeter x 1 LSB, stated here as 200 units x 1 LSB */
        FXR_CHECK_LE(c, e, 200 * LSB);
    }
    /* containment: random samples away from both boundaries */
    for (int t = 0; t < 64; t++) {
        rpt q = { fxr_rand_range(st, -range, range), fxr_rand_range(st, -range, range) };
        if (rbd(ra, na, q) < 1e-3 || rbd(rb, nb, q) < 1e-3) continue;
        bool want = rin(ra, na, q) && rin(rb, nb, q), got = false;
        off = 0;
        for (int i = 0; i < k; i++) {
            rpt pc[512];
            for (int j = 0; j < len[i]; j++) { pc[j].x = D(out[off + j].x); pc[j].y = D(out[off + j].y); }
            if (rbd(pc, len[i], q) < 1e-3) { got = want; break; }
            if (rin(pc, len[i], q)) got = !got;
            off += len[i];
        }
        s->samples++;
        if (got != want) s->wrong++;
    }
}

FXR_TEST(clip_wa_random)
{
    wa_stats s = { 0 };
    uint64_t st = 0x3a5eed;
    long skipped = 0;
    for (long i = 0; i < 40000; i++) {
        rpt ra[32], rb[32];
        fxr_pt2 fa[32], fb[32];
        int mode = (int)(i % 4);
        int na = 3 + (int)(fxr_rand_u64(&st) % 14), nb = 3 + (int)(fxr_rand_u64(&st) % 14);
        double grid = mode == 2 ? 1.0 : 0;   /* mode 2: integer grid, many coincidences */
        if (mode == 3) {
            /* small polygons on the integer grid about one centre: shared
               vertices, vertices on edges and collinear overlaps are common */
            na = 3 + na % 6; nb = 3 + nb % 6;
            star(&st, ra, fa, na, 0, 0, 1, 4, 1.0);
            star(&st, rb, fb, nb, 0, 0, 1, 4, 1.0);
        } else
            star(&st, ra, fa, na, fxr_rand_range(&st, -10, 10), fxr_rand_range(&st, -10, 10), 5, 40, grid);
        bool convex = mode == 0;
        if (convex) {   /* regular-ish convex polygon: all radii equal */
            double cx = fxr_rand_range(&st, -15, 15), cy = fxr_rand_range(&st, -15, 15), rad = fxr_rand_range(&st, 5, 35), a0 = fxr_rand_unit(&st);
            for (int j = 0; j < nb; j++) {
                fb[j].x = Q(cx + rad * cos(a0 + 2 * M_PI * j / nb)); fb[j].y = Q(cy + rad * sin(a0 + 2 * M_PI * j / nb));
                rb[j].x = D(fb[j].x); rb[j].y = D(fb[j].y);
            }
            if (fxr_convex_winding(fb, nb) == 0) { skipped++; continue; }
        } else if (mode != 3) {
            star(&st, rb, fb, nb, fxr_rand_range(&st, -10, 10), fxr_rand_range(&st, -10, 10), 5, 40, grid);
        }
        if (!simple_poly(ra, na) || !simple_poly(rb, nb) || ref_area(ra, na) == 0 || ref_area(rb, nb) == 0) { skipped++; continue; }
        wa_random_pair(&s, ra, fa, na, rb, fb, nb, convex, &st, i, mode == 3 ? 4.5 : 60);
    }
    FXR_CHECK_EQ_INT("topology failures", s.topo, 0);
    FXR_CHECK_LE("misclassified samples", s.wrong, 0);
    /* triangle pairs alone (about 1 in 100 here) fit the smallest workspace */
    FXR_CHECK_GE("pairs clipped (not refused for capacity)", s.pairs - s.capacity, 100);
    printf("  clip_wa_random: %ld pairs (%ld skipped as non-simple, %ld beyond the workspace), %ld pieces, %ld pairs with several pieces, "
           "%ld samples, %ld wrong, area error vs SH max %.3g (%.2f LSB-units), relative %.3g\n",
           s.pairs, skipped, s.capacity, s.pieces, s.multi, s.samples, s.wrong, s.max_area_err, s.max_area_err / LSB, s.max_rel);
}
