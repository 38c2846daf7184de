/* Sutherland-Hodgman in 2D and the round-panel visible region. */
#include "check.h"
#include "test_clip_ref.h"

static fxr_pt2 P2(double x, double y) { fxr_pt2 p = { Q(x), Q(y) }; return p; }

FXR_TEST(clip_sh_exact_cases)
{
    fxr_pt2 sq[4] = { P2(0, 0), P2(4, 0), P2(4, 4), P2(0, 4) };
    fxr_pt2 tri[3] = { P2(2, -2), P2(6, 2), P2(2, 6) };   /* counter-clockwise */
    fxr_pt2 out[16], scr[16];
    int n = fxr_clip_sutherland_hodgman(out, scr, 16, tri, 3, sq, 4);
    /* triangle ∩ square = the rectangle [2,4] x [0,4]; (4,4) lies on the
       triangle's edge x + y = 8 and is kept once, the cuts are exact */
    const double want[4][2] = { {2, 0}, {4, 0}, {4, 4}, {2, 4} };
    FXR_CHECK_EQ_INT("triangle vs square: count", n, 4);
    for (int w = 0; w < 4 && n == 4; w++) {
        int found = 0;
        for (int i = 0; i < n; i++) found += out[i].x == Q(want[w][0]) && out[i].y == Q(want[w][1]);
        FXR_CHECK_EQ_INT("triangle vs square: exact vertex", found, 1);
    }
    double a = fxr_area(out, n);
    FXR_CHECK_LE("triangle vs square: area (want 8)", fabs(a - 8), 0);
    FXR_CHECK("triangle vs square: keeps winding", a > 0);
    for (int i = 0; i < n; i++)
        FXR_CHECK("vertex in square", out[i].x >= 0 && out[i].x <= Q(4) && out[i].y >= 0 && out[i].y <= Q(4));
    /* clockwise clip polygon: same result */
    fxr_pt2 sqcw[4] = { P2(0, 0), P2(0, 4), P2(4, 4), P2(4, 0) };
    FXR_CHECK_EQ_INT("clockwise clip", fxr_clip_sutherland_hodgman(out, scr, 16, tri, 3, sqcw, 4), 4);
    FXR_CHECK_LE("clockwise clip area", fabs(fxr_area(out, 4) - 8), 0);
    /* fully inside: unchanged; fully outside: 0 */
    fxr_pt2 small[3] = { P2(1, 1), P2(2, 1), P2(1, 2) };
    FXR_CHECK_EQ_INT("inside", fxr_clip_sutherland_hodgman(out, scr, 16, small, 3, sq, 4), 3);
    FXR_CHECK_EQ_INT("inside unchanged", out[1].x, Q(2));
    fxr_pt2 away[3] = { P2(10, 10), P2(12, 10), P2(10, 12) };
    FXR_CHECK_EQ_INT("outside", fxr_clip_sutherland_hodgman(out, scr, 16, away, 3, sq, 4), 0);
    /* touching an edge from outside: a degenerate sliver of < 3 vertices -> 0 */
    fxr_pt2 touch[3] = { P2(4, 2), P2(6, 0), P2(6, 4) };
    FXR_CHECK_EQ_INT("touching", fxr_clip_sutherland_hodgman(out, scr, 16, touch, 3, sq, 4), 0);
    /* errors */
    FXR_CHECK_EQ_INT("capacity", fxr_clip_sutherland_hodgman(out, scr, 3, tri, 3, sq, 4), FXR_CLIP_ECAPACITY);
    fxr_pt2 bow[4] = { P2(0, 0), P2(2, 2), P2(2, 0), P2(0, 2) };
    FXR_CHECK_EQ_INT("non-convex clip", fxr_clip_sutherland_hodgman(out, scr, 16, tri, 3, bow, 4), FXR_CLIP_EBADINPUT);
    /* concave subject: the notes' limitation, one polygon with a
       zero-width bridge along the clip edge (area still right) */
    fxr_pt2 u[8] = { P2(0, 0), P2(6, 0), P2(6, 6), P2(4, 6), P2(4, 2), P2(2, 2), P2(2, 6), P2(0, 6) };
    fxr_pt2 bar[4] = { P2(-1, 3), P2(7, 3), P2(7, 5), P2(-1, 5) };
    n = fxr_clip_sutherland_hodgman(out, scr, 16, u, 8, bar, 4);
    FXR_CHECK_EQ_INT("concave subject: one polygon", n, 8);
    FXR_CHECK_LE("concave subject: area 8", fabs(fxr_area(out, n) - 8), 0);
}

FXR_TEST(clip_sh_random_100k)
{
    uint64_t st = 0x5a5eed;
    double max_err = 0, max_ratio = 0, max_out = 0;
    long vis = 0, diff = 0;
    for (long i = 0; i < 100000; i++) {
        /* subject: star-shaped (concave) polygon, 3..16 vertices */
        int ns = 3 + (int)(fxr_rand_u64(&st) % 14), nc = 3 + (int)(fxr_rand_u64(&st) % 10);
        rpt rs[32], rc[32];
        fxr_pt2 fs[32], fc[32];
        double cx = fxr_rand_range(&st, -30, 30), cy = fxr_rand_range(&st, -30, 30), a0 = fxr_rand_range(&st, 0, 7);
        for (int j = 0; j < ns; j++) {
            double ang = a0 + 2 * M_PI * (j + 0.8 * fxr_rand_unit(&st)) / ns, r = fxr_rand_range(&st, 2, 50);
            fs[j] = P2(cx + r * cos(ang), cy + r * sin(ang));
            rs[j].x = D(fs[j].x); rs[j].y = D(fs[j].y);
        }
        double dx = fxr_rand_range(&st, -20, 20), dy = fxr_rand_range(&st, -20, 20), rad = fxr_rand_range(&st, 3, 40), b0 = fxr_rand_unit(&st);
        for (int j = 0; j < nc; j++) {
            int jj = (i & 1) ? nc - 1 - j : j;
            fc[jj] = P2(dx + rad * cos(b0 + 2 * M_PI * j / nc), dy + rad * sin(b0 + 2 * M_PI * j / nc));
        }
        for (int j = 0; j < nc; j++) { rc[j].x = D(fc[j].x); rc[j].y = D(fc[j].y); }
        fxr_pt2 out[64], scr[64];
        int n = fxr_clip_sutherland_hodgman(out, scr, 64, fs, ns, fc, nc);
        char c[64];
        snprintf(c, sizeof c, "random polygon %ld", i);
        FXR_CHECK(c, n >= 0);
        if (n < 0) continue;
        rpt ro[512];
        int rn = ref_sh(ro, rs, ns, rc, nc);
        double ra = rn >= 3 ? ref_area(ro, rn) : 0, fa = n >= 3 ? fxr_area(out, n) : 0;
        if ((n >= 3) != (rn >= 3)) diff++;
        if (n >= 3) vis++;
        double per = 0;
        for (int j = 0; j < rn; j++) per += hypot(ro[j].x - ro[(j + 1) % rn].x, ro[j].y - ro[(j + 1) % rn].y);
        double e = fabs(fa - ra), bound = per * LSB + 1e-9;   /* every boundary point moved <= 1 LSB */
        if (e > max_err) max_err = e;
        if (e / bound > max_ratio) max_ratio = e / bound;
        FXR_CHECK_LE(c, e, bound);
        for (int j = 0; j < n; j++) {   /* every output vertex inside the closed clip polygon */
            int inside = 1;
            for (int k = 0; k < nc; k++) {
                int64_t o = ((int64_t)fc[(k + 1) % nc].x - fc[k].x) * ((int64_t)out[j].y - fc[k].y) -
                            ((int64_t)fc[(k + 1) % nc].y - fc[k].y) * ((int64_t)out[j].x - fc[k].x);
                /* Each pass rounds its cuts (<= sqrt(2)/2 LSB from the exact
                   point) and later cuts are convex combinations of rounded
                   points, so a vertex can drift outside an earlier edge by
                   at most sqrt(2)/2 LSB per pass: bound nc * 0.71 LSB. */
                double len = hypot(D(fc[(k + 1) % nc].x - fc[k].x), D(fc[(k + 1) % nc].y - fc[k].y));
                double dist = ((i & 1) ? -o : o) / 4294967296.0 / len;
                if (-dist / LSB > max_out) max_out = -dist / LSB;
                if (dist < -0.71 * nc * LSB) inside = 0;
            }
            FXR_CHECK(c, inside);
        }
    }
    FXR_CHECK_LE("visibility differs from reference", diff, 0);
    printf("  clip_sh_random: 100000 polygons, %ld visible, visibility differs %ld, area error max %.3g "
           "(worst / (perimeter x 1 LSB) = %.3f), vertex outside the clip polygon by at most %.3f LSB\n", vis, diff, max_err, max_ratio, max_out);
}

/* ---- the round 240x240 panel ------------------------------------------ */

FXR_TEST(clip_region_round_panel)
{
    fxr_region r;
    const int nsides = 32;
    if (nsides > FXR_REGION_MAX_EDGES) {
        FXR_CHECK("a region with more edges than FXR_REGION_MAX_EDGES is refused",
                  !fxr_region_round(&r, Q(120), Q(120), Q(120), nsides) && r.n == 0);
        FXR_SKIP("the 32-gon panel needs FXR_REGION_MAX_EDGES >= 32 (refused above, as it must be)");
    }
    FXR_CHECK("round region", fxr_region_round(&r, Q(120), Q(120), Q(120), nsides));
    FXR_CHECK_EQ_INT("edges", r.n, nsides);
    /* every pixel centre on the glass is inside the polygon; count the
       extra pixels the polygon admits */
    long glass = 0, extra = 0, missing = 0;
    for (int j = 0; j < 240; j++)
        for (int i = 0; i < 240; i++) {
            fxr_pt2 c = { Q(i + 0.5), Q(j + 0.5) };
            double dx = i + 0.5 - 120, dy = j + 0.5 - 120;
            bool on_glass = dx * dx + dy * dy <= 120.0 * 120.0;
            int k = fxr_region_classify(&r, &c, 1);
            if (on_glass) { glass++; if (k != FXR_REGION_INSIDE) missing++; }
            else if (k == FXR_REGION_INSIDE) extra++;
        }
    FXR_CHECK_EQ_INT("glass pixels outside the polygon", missing, 0);
    /* the circumscribed 32-gon exceeds the circle's area by
       n tan(pi/n) / pi - 1 = 0.32% (plus the rad/4096 inflation) */
    FXR_CHECK_LE("extra pixels admitted", extra, 0.005 * glass);
    printf("  clip_region: 240x240 round panel, %d-gon: %ld glass pixels, %ld extra pixels inside the polygon (%.2f%%), "
           "%ld of 57,600 framebuffer pixels outside\n", nsides, glass, extra, 100.0 * extra / glass, 57600 - glass - extra);

    /* classification of screen triangles */
    fxr_pt2 corner[3] = { P2(0, 0), P2(20, 0), P2(0, 20) };
    FXR_CHECK_EQ_INT("corner triangle: outside", fxr_region_classify(&r, corner, 3), FXR_REGION_OUTSIDE);
    fxr_pt2 mid[3] = { P2(100, 100), P2(140, 100), P2(120, 140) };
    FXR_CHECK_EQ_INT("centre triangle: inside", fxr_region_classify(&r, mid, 3), FXR_REGION_INSIDE);
    fxr_pt2 big[3] = { P2(-50, -50), P2(300, 0), P2(120, 300) }, huge[3] = { P2(-1000, -1000), P2(2000, -1000), P2(120, 2000) };
    FXR_CHECK_EQ_INT("big triangle: crossing", fxr_region_classify(&r, big, 3), FXR_REGION_CROSSING);
    fxr_pt2 out[64], scr[64];
    int n = fxr_region_clip_poly(&r, out, scr, 64, huge, 3);
    FXR_CHECK("huge triangle clipped", n >= 3);
    /* the huge triangle covers the whole panel: the clipped polygon is the
       region polygon itself, whose area is n tan(pi/n) r^2 inflated by
       (1 + 1/4096)^2 */
    double poly_area = fabs(fxr_area(r.v, r.n));
    FXR_CHECK_LE("region area vs n tan(pi/n) r^2 (rel)", fabs(poly_area / (nsides * tan(M_PI / nsides) * 120.0 * 120.0) - 1), 6e-4);
    FXR_CHECK_LE("clipped area vs region area (rel)", fabs(fabs(fxr_area(out, n)) - poly_area) / poly_area, 1e-7);
    FXR_CHECK_EQ_INT("clipped = region polygon", n, nsides);
    /* a line across the panel ends on the polygon */
    fxr_pt2 a = P2(-10, 120), b = P2(250, 120);
    FXR_CHECK_EQ_INT("line", fxr_region_clip_line(&r, &a, &b), 1);
    FXR_CHECK_LE("line starts at the left tangent (x ~ 0)", fabs(D(a.x) - 0.0), 0.05);
    FXR_CHECK_LE("line ends at the right tangent (x ~ 240)", fabs(D(b.x) - 240.0), 0.05);
    fxr_pt2 c0 = P2(0, 10), c1 = P2(10, 0);   /* across the corner: outside the glass */
    FXR_CHECK_EQ_INT("corner line rejected", fxr_region_clip_line(&r, &c0, &c1), 0);

    /* random screen triangles: OUTSIDE must never hide a glass pixel */
    uint64_t st = 0x240;
    long rejected = 0, inside = 0, crossing = 0, wrong = 0;
    for (int t = 0; t < 20000; t++) {
        fxr_pt2 tri[3];
        double cx = fxr_rand_range(&st, -20, 260), cy = fxr_rand_range(&st, -20, 260), s = fxr_rand_range(&st, 1, 40);
        for (int k = 0; k < 3; k++) tri[k] = P2(cx + fxr_rand_range(&st, -s, s), cy + fxr_rand_range(&st, -s, s));
        int k = fxr_region_classify(&r, tri, 3);
        if (k == FXR_REGION_OUTSIDE) {
            rejected++;
            /* sample the triangle densely: no sample on the glass */
            for (int u = 0; u <= 20; u++)
                for (int v = 0; u + v <= 20; v++) {
                    double l0 = u / 20.0, l1 = v / 20.0, l2 = 1 - l0 - l1;
                    double x = l0 * D(tri[0].x) + l1 * D(tri[1].x) + l2 * D(tri[2].x) - 120;
                    double y = l0 * D(tri[0].y) + l1 * D(tri[1].y) + l2 * D(tri[2].y) - 120;
                    if (x * x + y * y < 120.0 * 120.0) wrong++;
                }
        } else if (k == FXR_REGION_INSIDE) inside++;
        else crossing++;
    }
    FXR_CHECK_EQ_INT("OUTSIDE triangles touching the glass", wrong, 0);
    printf("  clip_region: 20000 random screen triangles: %ld rejected outright, %ld inside, %ld crossing\n", rejected, inside, crossing);
    /* the pipeline's form: projected window vertices in subpixels */
    fxr_window wv[3];
    for (int k = 0; k < 3; k++) { wv[k].x = (int32_t)(corner[k].x >> (16 - FXR_SUBPIXEL_BITS)); wv[k].y = (int32_t)(corner[k].y >> (16 - FXR_SUBPIXEL_BITS)); wv[k].z14 = 0; }
    FXR_CHECK_EQ_INT("window corner triangle", fxr_region_classify_window(&r, wv, 3), FXR_REGION_OUTSIDE);
    for (int k = 0; k < 3; k++) { wv[k].x = (int32_t)(mid[k].x >> (16 - FXR_SUBPIXEL_BITS)); wv[k].y = (int32_t)(mid[k].y >> (16 - FXR_SUBPIXEL_BITS)); }
    FXR_CHECK_EQ_INT("window centre triangle", fxr_region_classify_window(&r, wv, 3), FXR_REGION_INSIDE);
    wv[0].x = 20000 * FXR_SUBPIXEL_ONE;   /* beyond FXR_CLIP2D_LIMIT: conservative */
    FXR_CHECK_EQ_INT("window far vertex", fxr_region_classify_window(&r, wv, 3), FXR_REGION_CROSSING);
    wv[1].x = wv[2].x = 30000 * FXR_SUBPIXEL_ONE;   /* all far right: the box rejects */
    FXR_CHECK_EQ_INT("window all far right", fxr_region_classify_window(&r, wv, 3), FXR_REGION_OUTSIDE);
    fxr_pt2 bad[3] = { P2(0, 0), P2(2, 2), P2(4, 4) };
    FXR_CHECK("collinear region rejected", !fxr_region_init(&r, bad, 3));
    FXR_CHECK_EQ_INT("empty region", fxr_region_classify(&r, mid, 3), FXR_CLIP_EBADINPUT);
}
