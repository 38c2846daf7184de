/* Cohen-Sutherland and Cyrus-Beck: the notes' exercises step by step, the
   corner-touch case, and 100,000 seeded random lines each against a double
   reference. */
#include "check.h"
#include "test_clip_ref.h"
#include <stdlib.h>

static fxr_pt2 P2(double x, double y) { fxr_pt2 p = { Q(x), Q(y) }; return p; }

FXR_TEST(clip_cs_notes_exercise_1)
{
    /* Rectangle [-1,1]^2, P(-1.5, 2) - Q(0, 0). */
    fxr_rect r = { Q(-1), Q(-1), Q(1), Q(1) };
    fxr_pt2 p = P2(-1.5, 2), q = P2(0, 0);
    FXR_CHECK_EQ_INT("outcode P (left|top)", fxr_cs_outcode(&r, p.x, p.y), 8 | 4);
    FXR_CHECK_EQ_INT("outcode Q", fxr_cs_outcode(&r, q.x, q.y), 0);
    fxr_cs_trace tr;
    FXR_CHECK_EQ_INT("result", fxr_clip_cohen_sutherland(&r, &p, &q, &tr), 1);
    FXR_CHECK_EQ_INT("steps", tr.nsteps, 2);
    /* Step 1: P clipped against the left edge x = -1, y by similar
       triangles: 2 + (0 - 2)(-1 + 1.5)/(0 + 1.5) = 4/3. */
    FXR_CHECK_EQ_INT("step1 moves P", tr.step[0].end, 0);
    FXR_CHECK_EQ_INT("step1 edge left", tr.step[0].edge, FXR_CS_LEFT);
    FXR_CHECK_EQ_INT("step1 code P before", tr.step[0].code_p, 12);
    FXR_CHECK_EQ_INT("step1 P.x", tr.step[0].p.x, Q(-1));
    FXR_CHECK_EQ_INT("step1 P.y = round(4/3 * 2^16)", tr.step[0].p.y, 87381);
    /* Step 2: P (code top = 4) clipped against y = 1: x = -0.75 exactly. */
    FXR_CHECK_EQ_INT("step2 code P before (top)", tr.step[1].code_p, 4);
    FXR_CHECK_EQ_INT("step2 edge top", tr.step[1].edge, FXR_CS_TOP);
    FXR_CHECK_EQ_INT("step2 P.x", tr.step[1].p.x, Q(-0.75));
    FXR_CHECK_EQ_INT("step2 P.y", tr.step[1].p.y, Q(1));
    FXR_CHECK_EQ_INT("final code P", tr.code_p, 0);
    FXR_CHECK_EQ_INT("final P.x", p.x, Q(-0.75));
    FXR_CHECK_EQ_INT("final P.y", p.y, Q(1));
    FXR_CHECK_EQ_INT("final Q.x", q.x, 0);
    FXR_CHECK_EQ_INT("final Q.y", q.y, 0);
}

/* Rectangle (1,1)-(4,5) listed in the notes' edge order left, top, right,
   bottom: (1,1) (1,5) (4,5) (4,1), which is clockwise - the clipper must
   derive that. */
static const double notes_rect[4][2] = { {1, 1}, {1, 5}, {4, 5}, {4, 1} };

FXR_TEST(clip_cb_notes_exercise_2)
{
    fxr_pt2 poly[4];
    for (int i = 0; i < 4; i++) poly[i] = P2(notes_rect[i][0], notes_rect[i][1]);
    FXR_CHECK_EQ_INT("derived winding (clockwise)", fxr_convex_winding(poly, 4), -1);
    fxr_pt2 a = P2(0, 2), b = P2(4, 0);
    fxr_cb_step st[4];
    fxr_cb_trace tr = { 0, 4, st, 0, 0 };
    FXR_CHECK_EQ_INT("result", fxr_clip_cyrus_beck(poly, 4, &a, &b, &tr), 1);
    FXR_CHECK_EQ_INT("edges examined", tr.nsteps, 4);
    /* The notes: left n=(-1,0) n.c=-4 entering t=0.25; top n=(0,1) n.c=-2
       entering t=-1.5; right n=(1,0) n.c=4 exiting t=1; bottom n=(0,-1)
       n.c=2 exiting t=0.5 (the notes write the bottom line as y=0 and t=1
       but then use 0.5: the edge is y = 1, 2 - 2t = 1). */
    const int kind[4] = { FXR_CB_ENTERING, FXR_CB_ENTERING, FXR_CB_EXITING, FXR_CB_EXITING };
    const double thit[4] = { 0.25, -1.5, 1, 0.5 }, tin[4] = { 0.25, 0.25, 0.25, 0.25 }, tout[4] = { 1, 1, 1, 0.5 };
    const int nsx[4] = { -1, 0, 1, 0 }, nsy[4] = { 0, 1, 0, -1 }, ncsign[4] = { -1, -1, 1, 1 };
    for (int i = 0; i < 4; i++) {
        char c[64];
        snprintf(c, sizeof c, "edge %d", i);
        FXR_CHECK_EQ_INT(c, st[i].kind, kind[i]);
        FXR_CHECK_EQ_INT(c, (st[i].normal.x > 0) - (st[i].normal.x < 0), nsx[i]);
        FXR_CHECK_EQ_INT(c, (st[i].normal.y > 0) - (st[i].normal.y < 0), nsy[i]);
        FXR_CHECK_EQ_INT(c, (st[i].n_dot_c > 0) - (st[i].n_dot_c < 0), ncsign[i]);
        FXR_CHECK_EQ_INT(c, st[i].t_hit, Q(thit[i]));
        FXR_CHECK_EQ_INT(c, st[i].t_in, (int32_t)(tin[i] * FXR_T30_ONE));
        FXR_CHECK_EQ_INT(c, st[i].t_out, (int32_t)(tout[i] * FXR_T30_ONE));
    }
    /* n.c scaled by the edge length (normals are edge vectors turned):
       left edge length 4: -4 * 4 = -16 in Q32.32. */
    FXR_CHECK_EQ_INT("left n.c (Q32.32)", st[0].n_dot_c, -16 * ((int64_t)1 << 32));
    FXR_CHECK_EQ_INT("A'.x", a.x, Q(1));
    FXR_CHECK_EQ_INT("A'.y", a.y, Q(1.5));
    FXR_CHECK_EQ_INT("B'.x", b.x, Q(2));
    FXR_CHECK_EQ_INT("B'.y", b.y, Q(1));
}

FXR_TEST(clip_corner_touch_both_algorithms)
{
    /* A(3,0)-B(5,2) meets the rectangle (1,1)-(4,5) only at its corner
       (4,1).  The rectangle is closed in both algorithms, so both return
       "visible" with a zero-length segment at the corner: the rasterizer's
       rule decides whether a point segment lights a pixel. */
    fxr_rect r = { Q(1), Q(1), Q(4), Q(5) };
    fxr_pt2 p = P2(3, 0), q = P2(5, 2);
    fxr_cs_trace tr;
    FXR_CHECK_EQ_INT("CS code A (bottom)", fxr_cs_outcode(&r, p.x, p.y), FXR_CS_BOTTOM);
    FXR_CHECK_EQ_INT("CS code B (right)", fxr_cs_outcode(&r, q.x, q.y), FXR_CS_RIGHT);
    FXR_CHECK_EQ_INT("CS result", fxr_clip_cohen_sutherland(&r, &p, &q, &tr), 1);
    FXR_CHECK_EQ_INT("CS steps", tr.nsteps, 2);
    FXR_CHECK_EQ_INT("CS step1 edge", tr.step[0].edge, FXR_CS_BOTTOM);
    FXR_CHECK_EQ_INT("CS step2 edge", tr.step[1].edge, FXR_CS_RIGHT);
    FXR_CHECK_EQ_INT("CS A'.x", p.x, Q(4)); FXR_CHECK_EQ_INT("CS A'.y", p.y, Q(1));
    FXR_CHECK_EQ_INT("CS B'.x", q.x, Q(4)); FXR_CHECK_EQ_INT("CS B'.y", q.y, Q(1));

    fxr_pt2 poly[4];
    for (int i = 0; i < 4; i++) poly[i] = P2(notes_rect[i][0], notes_rect[i][1]);
    fxr_pt2 a = P2(3, 0), b = P2(5, 2);
    fxr_cb_step st[4];
    fxr_cb_trace ct = { 0, 4, st, 0, 0 };
    FXR_CHECK_EQ_INT("CB result", fxr_clip_cyrus_beck(poly, 4, &a, &b, &ct), 1);
    FXR_CHECK_EQ_INT("CB left entering", st[0].kind, FXR_CB_ENTERING);
    FXR_CHECK_EQ_INT("CB left t", st[0].t_hit, Q(-1));
    FXR_CHECK_EQ_INT("CB top exiting", st[1].kind, FXR_CB_EXITING);
    FXR_CHECK_EQ_INT("CB top t", st[1].t_hit, Q(2.5));
    FXR_CHECK_EQ_INT("CB right exiting", st[2].kind, FXR_CB_EXITING);
    FXR_CHECK_EQ_INT("CB right t", st[2].t_hit, Q(0.5));
    FXR_CHECK_EQ_INT("CB bottom entering", st[3].kind, FXR_CB_ENTERING);
    FXR_CHECK_EQ_INT("CB bottom t", st[3].t_hit, Q(0.5));
    FXR_CHECK_EQ_INT("CB t_in == t_out == 0.5", ct.t_in, FXR_T30_ONE / 2);
    FXR_CHECK_EQ_INT("CB t_out", ct.t_out, FXR_T30_ONE / 2);
    FXR_CHECK_EQ_INT("CB A'.x", a.x, Q(4)); FXR_CHECK_EQ_INT("CB A'.y", a.y, Q(1));
    FXR_CHECK_EQ_INT("CB B'.x", b.x, Q(4)); FXR_CHECK_EQ_INT("CB B'.y", b.y, Q(1));
    /* Moving the segment 1 LSB down-right makes it miss: both reject. */
    fxr_pt2 p2 = { Q(3) + 1, 0 }, q2 = { Q(5) + 1, Q(2) };
    FXR_CHECK_EQ_INT("CS miss by 1 LSB", fxr_clip_cohen_sutherland(&r, &p2, &q2, NULL), 0);
    fxr_pt2 a2 = { Q(3) + 1, 0 }, b2 = { Q(5) + 1, Q(2) };
    FXR_CHECK_EQ_INT("CB miss by 1 LSB", fxr_clip_cyrus_beck(poly, 4, &a2, &b2, NULL), 0);
}

FXR_TEST(clip_cb_parallel_and_bad_input)
{
    fxr_pt2 poly[4];
    for (int i = 0; i < 4; i++) poly[i] = P2(notes_rect[i][0], notes_rect[i][1]);
    /* On the left edge itself (parallel, n.c = 0, inside since closed). */
    fxr_pt2 a = P2(1, 0), b = P2(1, 6);
    FXR_CHECK_EQ_INT("along left edge", fxr_clip_cyrus_beck(poly, 4, &a, &b, NULL), 1);
    FXR_CHECK_EQ_INT("along left edge y0", a.y, Q(1));
    FXR_CHECK_EQ_INT("along left edge y1", b.y, Q(5));
    fxr_pt2 c = { Q(1) - 1, 0 }, d = { Q(1) - 1, Q(6) };
    FXR_CHECK_EQ_INT("parallel 1 LSB outside", fxr_clip_cyrus_beck(poly, 4, &c, &d, NULL), 0);
    fxr_pt2 e = P2(2, 2), f = P2(2, 2);   /* a point inside: c = 0 on every edge */
    FXR_CHECK_EQ_INT("zero-length inside", fxr_clip_cyrus_beck(poly, 4, &e, &f, NULL), 1);
    fxr_pt2 bow[4] = { P2(0, 0), P2(2, 2), P2(2, 0), P2(0, 2) };   /* self-intersecting */
    FXR_CHECK_EQ_INT("bow-tie rejected as input", fxr_clip_cyrus_beck(bow, 4, &e, &f, NULL), FXR_CLIP_EBADINPUT);
    fxr_pt2 star[5];
    for (int i = 0; i < 5; i++) {   /* pentagram: every turn the same sign, winds twice */
        double ang = 2 * M_PI * (2 * i) / 5;
        star[i] = P2(10 * cos(ang), 10 * sin(ang));
    }
    FXR_CHECK_EQ_INT("pentagram is not convex", fxr_convex_winding(star, 5), 0);
    fxr_pt2 far1 = { FXR_CLIP2D_LIMIT + 1, 0 };
    FXR_CHECK_EQ_INT("out of range", fxr_clip_cyrus_beck(poly, 4, &far1, &f, NULL), FXR_CLIP_EBADINPUT);
    fxr_rect r = { Q(1), Q(1), Q(4), Q(5) }, bad = { Q(4), Q(1), Q(1), Q(5) };
    FXR_CHECK_EQ_INT("CS out of range", fxr_clip_cohen_sutherland(&r, &far1, &f, NULL), FXR_CLIP_EBADINPUT);
    FXR_CHECK_EQ_INT("CS reversed rect", fxr_clip_cohen_sutherland(&bad, &e, &f, NULL), FXR_CLIP_EBADINPUT);
}

/* Shared checker: fxr's result vs the double reference on the same
   (quantized) inputs.  Bound: 2 LSB.  A decision may differ from the exact
   one only when the polygon grown by 2 LSB accepts and shrunk by 2 LSB
   rejects; a clipped end must lie within 2 LSB of the segment clipped to
   the grown polygon, and the fxr segment must cover the segment clipped to
   the shrunk polygon to within 2 LSB. */
typedef struct { long n, accepted, decision_diff, over2; double max_err, sum_err; long nerr; } line_stats;

static void check_line(const char *alg, line_stats *s, const rpt *poly, int n, rpt A, rpt B, int res,
                       const fxr_pt2 *pa, const fxr_pt2 *pb, long idx)
{
    char c[96];
    snprintf(c, sizeof c, "%s line %ld", alg, idx);
    double t0, t1, g0, g1, h0, h1;
    bool r0 = ref_cb(poly, n, A, B, 0, &t0, &t1);
    bool rg = ref_cb(poly, n, A, B, 2 * LSB, &g0, &g1);
    bool rs = ref_cb(poly, n, A, B, -2 * LSB, &h0, &h1);
    s->n++;
    FXR_CHECK(c, res == 0 || res == 1);
    if (res == 1) s->accepted++;
    if ((res == 1) != r0) s->decision_diff++;
    if (res == 1) FXR_CHECK(c, rg);
    if (res == 0) FXR_CHECK(c, !rs);
    if (res != 1) return;
    rpt fa = { D(pa->x), D(pa->y) }, fb = { D(pb->x), D(pb->y) };
    if (r0) {
        rpt ea = { A.x + (B.x - A.x) * t0, A.y + (B.y - A.y) * t0 }, eb = { A.x + (B.x - A.x) * t1, A.y + (B.y - A.y) * t1 };
        double e = fmax(hypot(fa.x - ea.x, fa.y - ea.y), hypot(fb.x - eb.x, fb.y - eb.y)) / LSB;
        if (e > s->max_err) s->max_err = e;
        s->sum_err += e; s->nerr++;
        if (e > 2) { s->over2++; if (getenv("CLIPDBG")) printf("%s %ld err %.1f\n", alg, idx, e); }
    }
    if (rg) {
        rpt ga = { A.x + (B.x - A.x) * g0, A.y + (B.y - A.y) * g0 }, gb = { A.x + (B.x - A.x) * g1, A.y + (B.y - A.y) * g1 };
        FXR_CHECK_LE(c, seg_pt_dist(ga, gb, fa) / LSB, 2.0);
        FXR_CHECK_LE(c, seg_pt_dist(ga, gb, fb) / LSB, 2.0);
    }
    if (rs) {
        rpt sa = { A.x + (B.x - A.x) * h0, A.y + (B.y - A.y) * h0 }, sb = { A.x + (B.x - A.x) * h1, A.y + (B.y - A.y) * h1 };
        FXR_CHECK_LE(c, seg_pt_dist(fa, fb, sa) / LSB, 2.0);
        FXR_CHECK_LE(c, seg_pt_dist(fa, fb, sb) / LSB, 2.0);
    }
}

static double rcoord(uint64_t *st, double lo, double hi, int grid)
{
    double v = fxr_rand_range(st, lo, hi);
    return grid ? floor(v) : D(Q(v));
}

FXR_TEST(clip_cs_random_100k)
{
    uint64_t st = 0x5eed0c5;
    line_stats s = { 0 };
    long iter_hit = 0;
    for (long i = 0; i < 100000; i++) {
        int grid = (i % 10) == 0;   /* every 10th on the integer grid: ends on edges and corners */
        double l = rcoord(&st, -60, 40, grid), b = rcoord(&st, -60, 40, grid);
        double r = l + (grid ? floor(fxr_rand_range(&st, 0, 60)) : D(Q(fxr_rand_range(&st, 0.001, 60))));
        double t = b + (grid ? floor(fxr_rand_range(&st, 0, 60)) : D(Q(fxr_rand_range(&st, 0.001, 60))));
        rpt A = { rcoord(&st, -100, 100, grid), rcoord(&st, -100, 100, grid) };
        rpt B = { rcoord(&st, -100, 100, grid), rcoord(&st, -100, 100, grid) };
        if (i % 20 == 1) B.x = A.x;     /* vertical */
        if (i % 20 == 2) B.y = A.y;     /* horizontal */
        if (i % 50 == 3) { B.x = A.x + 1e-4; B.y = A.y + 3 * LSB; }   /* very short */
        fxr_rect rc = { Q(l), Q(b), Q(r), Q(t) };
        fxr_pt2 p = { Q(A.x), Q(A.y) }, q = { Q(B.x), Q(B.y) };
        int res = fxr_clip_cohen_sutherland(&rc, &p, &q, NULL);
        if (res == FXR_CLIP_EITER) iter_hit++;
        rpt poly[4] = { { l, b }, { r, b }, { r, t }, { l, t } };
        if (r == l || t == b) {         /* degenerate rectangle: check only containment */
            if (res == 1) {
                FXR_CHECK("degenerate rect: P inside", p.x >= rc.left && p.x <= rc.right && p.y >= rc.bottom && p.y <= rc.top);
                FXR_CHECK("degenerate rect: Q inside", q.x >= rc.left && q.x <= rc.right && q.y >= rc.bottom && q.y <= rc.top);
            }
            continue;
        }
        check_line("CS", &s, poly, 4, A, B, res, &p, &q, i);
        if (res == 1) {   /* the ends are inside the closed rectangle, exactly */
            FXR_CHECK("CS P inside", fxr_cs_outcode(&rc, p.x, p.y) == 0);
            FXR_CHECK("CS Q inside", fxr_cs_outcode(&rc, q.x, q.y) == 0);
        }
    }
    FXR_CHECK_EQ_INT("CS iteration bound hit", iter_hit, 0);
    printf("  clip_cs_random: %ld lines, %ld visible, decision differs from exact %ld, "
           "end error max %.3f LSB mean %.4f LSB, ends > 2 LSB from exact %ld\n",
           s.n, s.accepted, s.decision_diff, s.max_err, s.nerr ? s.sum_err / s.nerr : 0, s.over2);
}

FXR_TEST(clip_cb_random_100k)
{
    uint64_t st = 0xcb5eed;
    line_stats s = { 0 };
    for (long i = 0; i < 100000; i++) {
        int k = 3 + (int)(fxr_rand_u64(&st) % 10);
        double cx = fxr_rand_range(&st, -50, 50), cy = fxr_rand_range(&st, -50, 50), rad = fxr_rand_range(&st, 1, 80);
        /* k angles with gaps >= 0.05 rad: the rounded polygon stays convex */
        double ang[16], tot = 0, g[16];
        for (int j = 0; j < k; j++) { g[j] = 0.05 + fxr_rand_unit(&st); tot += g[j]; }
        double a0 = fxr_rand_range(&st, 0, 2 * M_PI), acc = a0;
        for (int j = 0; j < k; j++) { ang[j] = acc; acc += g[j] / tot * (2 * M_PI - 0.05 * k) + 0.05; }
        rpt poly[16];
        fxr_pt2 fp[16];
        bool rev = (i & 1);
        for (int j = 0; j < k; j++) {
            int jj = rev ? k - 1 - j : j;
            fp[jj].x = Q(cx + rad * cos(ang[j])); fp[jj].y = Q(cy + rad * sin(ang[j]));
        }
        for (int j = 0; j < k; j++) { poly[j].x = D(fp[j].x); poly[j].y = D(fp[j].y); }
        int w = fxr_convex_winding(fp, k);
        FXR_CHECK("random convex polygon recognised", w == (rev ? -1 : 1));
        if (w == 0) continue;
        rpt A = { D(Q(fxr_rand_range(&st, -150, 150))), D(Q(fxr_rand_range(&st, -150, 150))) };
        rpt B = { D(Q(fxr_rand_range(&st, -150, 150))), D(Q(fxr_rand_range(&st, -150, 150))) };
        if (i % 25 == 5) { B = poly[0]; A = poly[1 % k]; A.x = 2 * A.x - B.x; A.y = 2 * A.y - B.y; }  /* along an edge line */
        if (i % 25 == 6) { A = poly[0]; B = poly[2 % k]; }   /* a diagonal between vertices */
        fxr_pt2 a = { Q(A.x), Q(A.y) }, b = { Q(B.x), Q(B.y) };
        int res = fxr_clip_cyrus_beck(fp, k, &a, &b, NULL);
        check_line("CB", &s, poly, k, A, B, res, &a, &b, i);
    }
    printf("  clip_cb_random: %ld lines, %ld visible, decision differs from exact %ld, "
           "end error max %.3f LSB mean %.4f LSB, ends > 2 LSB from exact %ld\n",
           s.n, s.accepted, s.decision_diff, s.max_err, s.nerr ? s.sum_err / s.nerr : 0, s.over2);
}
