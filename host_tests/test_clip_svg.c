/* Draws docs/img/clip-*.svg from the clippers' actual output.  Runs as a
   test; writes files only when FXR_CLIP_SVG_DIR is set:
     FXR_CLIP_SVG_DIR=docs/img build/fxr-tests clip_svg */
#include "check.h"
#include "test_clip_ref.h"
#include <stdlib.h>
#include <string.h>

typedef struct { FILE *f; double x0, y0, s, h; } svg;

static bool svg_open(svg *g, const char *name, double x0, double y0, double x1, double y1, double px)
{
    const char *dir = getenv("FXR_CLIP_SVG_DIR");
    g->f = NULL;
    if (!dir) return true;
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    g->f = fopen(path, "w");
    if (!g->f) { fprintf(stderr, "clip_svg: cannot write %s\n", path); return false; }
    g->x0 = x0; g->y0 = y1; g->s = px / (x1 - x0); g->h = (y1 - y0) * g->s;
    fprintf(g->f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\">\n"
                  "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", px, g->h);
    return true;
}
static double SX(const svg *g, double x) { return (x - g->x0) * g->s; }
static double SY(const svg *g, double y) { return (g->y0 - y) * g->s; }   /* y up */
static void svg_line(svg *g, double ax, double ay, double bx, double by, const char *style)
{
    if (g->f) fprintf(g->f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" style=\"%s\"/>\n", SX(g, ax), SY(g, ay), SX(g, bx), SY(g, by), style);
}
static void svg_poly(svg *g, const fxr_pt2 *p, int n, const char *style)
{
    if (!g->f) return;
    fprintf(g->f, "<polygon points=\"");
    for (int i = 0; i < n; i++) fprintf(g->f, "%.2f,%.2f ", SX(g, D(p[i].x)), SY(g, D(p[i].y)));
    fprintf(g->f, "\" style=\"%s\"/>\n", style);
}
static void svg_dot(svg *g, double x, double y, const char *fill)
{
    if (g->f) fprintf(g->f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"4\" fill=\"%s\"/>\n", SX(g, x), SY(g, y), fill);
}
static void svg_text(svg *g, double x, double y, const char *t)
{
    if (g->f) fprintf(g->f, "<text x=\"%.2f\" y=\"%.2f\">%s</text>\n", SX(g, x) + 6, SY(g, y) - 6, t);
}
static void svg_caption(svg *g, const char *t)
{
    if (g->f) fprintf(g->f, "<text x=\"8\" y=\"%.0f\" font-size=\"13\">%s</text>\n", g->h - 8, t);
}
static bool svg_close(svg *g)
{
    if (!g->f) return true;
    fprintf(g->f, "</svg>\n");
    return fclose(g->f) == 0;
}

static fxr_pt2 P2(double x, double y) { fxr_pt2 p = { Q(x), Q(y) }; return p; }

#define GREY "stroke:#999;stroke-width:1.5;stroke-dasharray:5,4;fill:none"
#define RED "stroke:#d00;stroke-width:3;fill:none"
#define BOX "stroke:#000;stroke-width:1.5;fill:#eef"

FXR_TEST(clip_svg)
{
    svg g;
    char t[160];
    /* 1: Cohen-Sutherland, notes exercise 1 */
    FXR_CHECK("open", svg_open(&g, "clip-cs-exercise.svg", -2, -1.5, 1.5, 2.5, 420));
    fxr_rect r = { Q(-1), Q(-1), Q(1), Q(1) };
    fxr_pt2 sq[4] = { P2(-1, -1), P2(1, -1), P2(1, 1), P2(-1, 1) };
    svg_poly(&g, sq, 4, BOX);
    fxr_pt2 p = P2(-1.5, 2), q = P2(0, 0);
    svg_line(&g, -1.5, 2, 0, 0, GREY);
    svg_dot(&g, -1.5, 2, "#999"); svg_text(&g, -1.5, 2, "P(-1.5, 2) code 1100");
    svg_dot(&g, 0, 0, "#999"); svg_text(&g, 0, 0, "Q(0, 0) code 0000");
    fxr_cs_trace tr;
    FXR_CHECK_EQ_INT("cs", fxr_clip_cohen_sutherland(&r, &p, &q, &tr), 1);
    for (int i = 0; i < tr.nsteps; i++) {
        fxr_pt2 *s = tr.step[i].end ? &tr.step[i].q : &tr.step[i].p;
        snprintf(t, sizeof t, "step %d: %s edge -> (%.4f, %.4f)", i + 1, tr.step[i].edge == FXR_CS_LEFT ? "left" : tr.step[i].edge == FXR_CS_TOP ? "top" : tr.step[i].edge == FXR_CS_RIGHT ? "right" : "bottom", D(s->x), D(s->y));
        svg_dot(&g, D(s->x), D(s->y), "#06c");
        char num[16];
        snprintf(num, sizeof num, "%d", i + 1);
        svg_text(&g, D(s->x), D(s->y), num);
        if (g.f) fprintf(g.f, "<text x=\"%.0f\" y=\"%.0f\">%s</text>\n", 190.0, 40.0 + 16 * i, t);
    }
    svg_line(&g, D(p.x), D(p.y), D(q.x), D(q.y), RED);
    svg_caption(&g, "Cohen-Sutherland, [-1,1]^2: P-Q clipped to (-0.75, 1)-(0, 0) in 2 steps");
    FXR_CHECK("write", svg_close(&g));

    /* 2: Cyrus-Beck, notes exercise 2, and the corner touch */
    FXR_CHECK("open", svg_open(&g, "clip-cb-exercise.svg", -0.5, -0.8, 8, 5.8, 520));
    fxr_pt2 rect[4] = { P2(1, 1), P2(1, 5), P2(4, 5), P2(4, 1) };
    svg_poly(&g, rect, 4, BOX);
    fxr_pt2 a = P2(0, 2), b = P2(4, 0);
    svg_line(&g, 0, 2, 4, 0, GREY);
    svg_text(&g, 0, 2, "A(0,2)"); svg_text(&g, 4, 0, "B(4,0)");
    fxr_cb_step st[4];
    fxr_cb_trace ct = { 0, 4, st, 0, 0 };
    FXR_CHECK_EQ_INT("cb", fxr_clip_cyrus_beck(rect, 4, &a, &b, &ct), 1);
    const char *names[4] = { "left", "top", "right", "bottom" };
    for (int i = 0; i < 4; i++) {
        double th = D(st[i].t_hit);
        snprintf(t, sizeof t, "%s: t=%.2f %s", names[i], th, st[i].kind == FXR_CB_ENTERING ? "entering" : "exiting");
        if (g.f) fprintf(g.f, "<text x=\"%.0f\" y=\"%.0f\">%s</text>\n", 300.0, 40.0 + 16 * i, t);
    }
    svg_line(&g, D(a.x), D(a.y), D(b.x), D(b.y), RED);
    svg_dot(&g, D(a.x), D(a.y), "#06c"); svg_text(&g, D(a.x) - 0.1, D(a.y) + 0.15, "t_in=0.25 (1, 1.5)");
    svg_dot(&g, D(b.x), D(b.y), "#06c"); svg_text(&g, D(b.x), D(b.y) + 0.1, "t_out=0.5 (2, 1)");
    fxr_pt2 c = P2(3, 0), d = P2(5, 2);
    svg_line(&g, 3, 0, 5, 2, GREY);
    FXR_CHECK_EQ_INT("cb corner", fxr_clip_cyrus_beck(rect, 4, &c, &d, NULL), 1);
    svg_dot(&g, D(c.x), D(c.y), "#d00"); svg_text(&g, D(c.x) + 0.05, D(c.y) - 0.45, "A(3,0)-B(5,2): point (4,1)");
    svg_caption(&g, "Cyrus-Beck vs (1,1)-(4,5): t in [0.25, 0.5]; the corner touch gives a point");
    FXR_CHECK("write", svg_close(&g));

    /* 3: Weiler-Atherton, notch and concave vs concave */
    static fxr_wa_work wa;
    FXR_CHECK("open", svg_open(&g, "clip-wa.svg", -1.5, -0.5, 16.5, 7.5, 640));
    fxr_pt2 u[8] = { P2(0, 0), P2(6, 0), P2(6, 6), P2(4, 6), P2(4, 2), P2(2, 2), P2(2, 6), P2(0, 6) };
    fxr_pt2 bar[4] = { P2(-1, 3), P2(7, 3), P2(7, 5), P2(-1, 5) };
    fxr_pt2 out[64];
    int len[8];
    int k = fxr_clip_weiler_atherton(&wa, u, 8, bar, 4, out, 64, len, 8);
    FXR_CHECK_EQ_INT("wa notch", k, 2);
    svg_poly(&g, u, 8, "stroke:#06c;stroke-width:1.5;fill:none");
    svg_poly(&g, bar, 4, "stroke:#080;stroke-width:1.5;fill:none");
    for (int i = 0, off = 0; i < k; off += len[i], i++) svg_poly(&g, out + off, len[i], "stroke:#d00;stroke-width:2;fill:#f88;fill-opacity:0.6");
    fxr_pt2 u2[8], arch[8];
    const double ar[8][2] = { {-1, 1}, {1, 1}, {1, 4}, {5, 4}, {5, 1}, {7, 1}, {7, 7}, {-1, 7} };
    for (int i = 0; i < 8; i++) { u2[i].x = u[i].x + Q(9); u2[i].y = u[i].y; arch[i] = P2(ar[i][0] + 9, ar[i][1]); }
    k = fxr_clip_weiler_atherton(&wa, u2, 8, arch, 8, out, 64, len, 8);
    FXR_CHECK_EQ_INT("wa concave", k, 2);
    svg_poly(&g, u2, 8, "stroke:#06c;stroke-width:1.5;fill:none");
    svg_poly(&g, arch, 8, "stroke:#080;stroke-width:1.5;fill:none");
    for (int i = 0, off = 0; i < k; off += len[i], i++) svg_poly(&g, out + off, len[i], "stroke:#d00;stroke-width:2;fill:#f88;fill-opacity:0.6");
    svg_caption(&g, "Weiler-Atherton: U (blue) vs bar and vs arch (green); output pieces red (2 + 2)");
    FXR_CHECK("write", svg_close(&g));

    /* 4: the round panel: region polygon and classified triangles */
    fxr_region rg;
    FXR_CHECK("region", fxr_region_round(&rg, Q(120), Q(120), Q(120), 32));
    FXR_CHECK("open", svg_open(&g, "clip-region.svg", -20, -20, 260, 260, 420));
    if (g.f) fprintf(g.f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" style=\"fill:none;stroke:#000\"/>\n"
                          "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" style=\"fill:#eef;stroke:#888\"/>\n",
                     SX(&g, 0), SY(&g, 240), 240 * g.s, 240 * g.s, SX(&g, 120), SY(&g, 120), 120 * g.s);
    svg_poly(&g, rg.v, rg.n, "stroke:#06c;stroke-width:1;fill:none");
    uint64_t seed = 0x240;
    for (int i = 0; i < 60; i++) {
        fxr_pt2 tri[3], co[64], scr[64];
        double cx = fxr_rand_range(&seed, -10, 250), cy = fxr_rand_range(&seed, -10, 250), s = fxr_rand_range(&seed, 5, 30);
        for (int j = 0; j < 3; j++) tri[j] = P2(cx + fxr_rand_range(&seed, -s, s), cy + fxr_rand_range(&seed, -s, s));
        int cl = fxr_region_classify(&rg, tri, 3);
        if (cl == FXR_REGION_OUTSIDE) svg_poly(&g, tri, 3, "stroke:#aaa;fill:none;stroke-dasharray:3,3");
        else if (cl == FXR_REGION_INSIDE) svg_poly(&g, tri, 3, "stroke:#080;fill:#8c8;fill-opacity:0.5");
        else {
            svg_poly(&g, tri, 3, "stroke:#d80;fill:none;stroke-dasharray:3,3");
            int n = fxr_region_clip_poly(&rg, co, scr, 64, tri, 3);
            if (n >= 3) svg_poly(&g, co, n, "stroke:#d00;fill:#f88;fill-opacity:0.6");
        }
    }
    svg_caption(&g, "240x240 round panel as a 32-gon: rejected (grey), inside (green), clipped (red)");
    FXR_CHECK("write", svg_close(&g));

    /* 5: a ground grid running from behind the eye to the horizon, clipped
       in clip space and projected into a 240x240 viewport (window y down) */
    fxr_projection pr;
    FXR_CHECK("projection", fxr_projection_perspective(&pr, fxr_angle_from_deg(Q(60)), Q(1), Q(0.5), Q(100)));
    const fxr_viewport vp = { 0, 0, 240, 240 };
    /* the guard band spans 120 +- 120 G pixels */
    double gb = 120.0 * FXR_GUARD_BAND;
    FXR_CHECK("open", svg_open(&g, "clip-homog.svg", 120 - gb - 20, 120 - gb - 20, 120 + gb + 20, 120 + gb + 40, 520));
    if (g.f) fprintf(g.f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" style=\"fill:none;stroke:#888;stroke-dasharray:6,4\"/>\n"
                          "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" style=\"fill:#eef;stroke:#000\"/>\n",
                     SX(&g, 120 - gb), SY(&g, 120 + gb), 2 * gb * g.s, 2 * gb * g.s, SX(&g, 0), SY(&g, 240), 240 * g.s, 240 * g.s);
    int drawn = 0;
    for (int gx = -10; gx < 10; gx++)
        for (int gz = -10; gz < 10; gz++) {
            double wx[4] = { gx * 4.0, gx * 4.0 + 4, gx * 4.0 + 4, gx * 4.0 }, wz[4] = { gz * 4.0, gz * 4.0, gz * 4.0 + 4, gz * 4.0 + 4 };
            fxr_clip_vert v[4], co[FXR_CLIP_MAX_VERTS];
            for (int k = 0; k < 4; k++) {
                fxr_vec3 e = { Q(wx[k]), Q(-0.5), Q(wz[k]) };
                fxr_projection_apply(&v[k].pos, &pr, &e);
            }
            const int tri[2][3] = { { 0, 2, 1 }, { 0, 3, 2 } };
            for (int h = 0; h < 2; h++) {
                int n = fxr_clip_triangle(co, &v[tri[h][0]], &v[tri[h][1]], &v[tri[h][2]], 0, 0);
                fxr_pt2 wp[FXR_CLIP_MAX_VERTS];
                for (int k = 0; k < n; k++) {
                    fxr_window w;
                    FXR_CHECK("projects", fxr_project(&w, &co[k].pos, &vp));
                    /* window y is down; the picture's y is up */
                    wp[k].x = w.x * (1 << (16 - FXR_SUBPIXEL_BITS)); wp[k].y = (240 * FXR_SUBPIXEL_ONE - w.y) * (1 << (16 - FXR_SUBPIXEL_BITS));
                }
                if (n >= 3) { svg_poly(&g, wp, n, "stroke:#d00;stroke-width:0.7;fill:#f88;fill-opacity:0.25"); drawn++; }
            }
        }
    FXR_CHECK("ground drawn", drawn > 0);
    svg_caption(&g, "80x80 ground grid around the eye (height 0.5), clipped and projected; solid: 240x240 viewport, dashed: guard band");
    FXR_CHECK("write", svg_close(&g));
}
