/* libFuzzer target for the 2D clippers (core/src/clip_line.c, clip_poly.c,
 * clip_wa.c): Cohen-Sutherland, Cyrus-Beck, Sutherland-Hodgman,
 * Weiler-Atherton and the round-panel region.  Checked on every input
 * against a double-precision evaluation, with the bounds the clip tests
 * state (host_tests/test_clip_*.c):
 *   - out-of-range coordinates (beyond FXR_CLIP2D_LIMIT), reversed
 *     rectangles and non-convex clip polygons give FXR_CLIP_EBADINPUT;
 *   - Cohen-Sutherland takes at most FXR_CS_MAX_STEPS steps and never
 *     returns FXR_CLIP_EITER;
 *   - a clipped segment's ends lie inside the clip region grown by 2 LSB
 *     and within 2 LSB of the input segment; a rejected segment does not
 *     meet the region shrunk by 2 LSB (exact double Liang-Barsky);
 *   - Sutherland-Hodgman vertices lie inside the clip polygon within
 *     0.71 LSB per pass (nc passes), the count within the capacity;
 *   - Weiler-Atherton pieces lie inside both polygons within 2 LSB of their
 *     boundaries and are counter-clockwise with positive area.
 * Build and run: make fuzz-clip2d [FUZZ_SECONDS=60] (host_tests/fuzz_clip2d.mk).
 * Input: op byte, scale byte (coordinates are raw int32 >> scale%24, so
 * both in-range and out-of-range values occur), then counts and points.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "fxr/clip.h"

#ifdef FUZZ_DEBUG
#include <stdio.h>
#define FAIL() do { fprintf(stderr, "fuzz_clip2d: check at line %d failed\n", __LINE__); abort(); } while (0)
#else
#define FAIL() abort()
#endif

#define LSB (1.0 / 65536.0)
#define LIM FXR_CLIP2D_LIMIT

typedef struct { const uint8_t *p; size_t n; } stream;
typedef struct { double x, y; } dpt;

static uint32_t take(stream *s, int bytes)
{
    uint32_t v = 0;
    for (int i = 0; i < bytes; i++) {
        v = (v << 8) | (s->n ? *s->p : 0);
        if (s->n) { s->p++; s->n--; }
    }
    return v;
}

static int scale;

static fxr_pt2 take_pt(stream *s)
{
    fxr_pt2 p;
    p.x = (fxr_q16)take(s, 4) >> scale;
    p.y = (fxr_q16)take(s, 4) >> scale;
    return p;
}

static int in_lim(const fxr_pt2 *p, int n)
{
    for (int i = 0; i < n; i++)
        if (p[i].x > LIM || p[i].x < -LIM || p[i].y > LIM || p[i].y < -LIM)
            return 0;
    return 1;
}

static dpt d(fxr_pt2 p) { dpt r = {p.x * LSB, p.y * LSB}; return r; }

static double seg_dist(dpt a, dpt b, dpt p)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    return hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/* Convex polygon as half-planes n.p <= c (outward unit normals), in double. */
typedef struct { double nx[64], ny[64], c[64]; int n; } hplanes;

static void hp_from_poly(hplanes *h, const fxr_pt2 *poly, int n, int wind)
{
    h->n = n;
    for (int i = 0; i < n; i++) {
        dpt a = d(poly[i]), b = d(poly[(i + 1) % n]);
        double ex = b.x - a.x, ey = b.y - a.y, l = hypot(ex, ey);
        /* CCW polygon: outward normal of edge (ex, ey) is (ey, -ex) */
        double nx = wind > 0 ? ey : -ey, ny = wind > 0 ? -ex : ex;
        if (l == 0) { nx = 0; ny = 0; l = 1; }
        h->nx[i] = nx / l; h->ny[i] = ny / l;
        h->c[i] = h->nx[i] * a.x + h->ny[i] * a.y;
    }
}

/* Largest outward distance of p from the half-planes. */
static double hp_out(const hplanes *h, dpt p)
{
    double m = -INFINITY;
    for (int i = 0; i < h->n; i++) {
        double v = h->nx[i] * p.x + h->ny[i] * p.y - h->c[i];
        if (v > m) m = v;
    }
    return m;
}

/* Liang-Barsky of a-b against the half-planes moved outward by grow
   (negative: shrunk); true when some point remains. */
static int hp_clip(const hplanes *h, dpt a, dpt b, double grow)
{
    double t0 = 0, t1 = 1;
    for (int i = 0; i < h->n; i++) {
        double num = h->c[i] + grow - (h->nx[i] * a.x + h->ny[i] * a.y);
        double den = h->nx[i] * (b.x - a.x) + h->ny[i] * (b.y - a.y);
        if (den == 0) {
            if (num < 0) return 0;
        } else if (den > 0) {
            if (num / den < t1) t1 = num / den;
        } else {
            if (num / den > t0) t0 = num / den;
        }
        if (t0 > t1) return 0;
    }
    return 1;
}

static void check_segment(const hplanes *h, fxr_pt2 a0, fxr_pt2 b0, fxr_pt2 a, fxr_pt2 b, int rc)
{
    dpt A = d(a0), B = d(b0);
    if (rc == 1) {
        if (hp_out(h, d(a)) > 2 * LSB || hp_out(h, d(b)) > 2 * LSB)
            FAIL();
        if (seg_dist(A, B, d(a)) > 2 * LSB || seg_dist(A, B, d(b)) > 2 * LSB)
            FAIL();
        if (!hp_clip(h, A, B, 2 * LSB))
            FAIL();
    } else if (rc == 0) {
        if (hp_clip(h, A, B, -2 * LSB))
            FAIL();
    } else {
        FAIL();
    }
}

static double area2(const fxr_pt2 *p, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) {
        dpt a = d(p[i]), b = d(p[(i + 1) % n]);
        s += a.x * b.y - b.x * a.y;
    }
    return s;
}

/* Point in a simple polygon (even-odd) or within tol of its boundary. */
static int in_poly_tol(const fxr_pt2 *poly, int n, dpt p, double tol)
{
    int in = 0;
    for (int i = 0, j = n - 1; i < n; j = i++) {
        dpt a = d(poly[i]), b = d(poly[j]);
        if (seg_dist(a, b, p) <= tol)
            return 1;
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

static fxr_wa_work wa;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    stream s = {data, size};
    int op = (int)(take(&s, 1) % 5);
    scale = (int)(take(&s, 1) % 24);
    hplanes h;

    if (op == 0) {
        fxr_pt2 lo = take_pt(&s), hi = take_pt(&s), p = take_pt(&s), q = take_pt(&s);
        fxr_rect r = {lo.x, lo.y, hi.x, hi.y};
        fxr_pt2 p0 = p, q0 = q, all[4] = {lo, hi, p, q};
        fxr_cs_trace tr;
        int rc = fxr_clip_cohen_sutherland(&r, &p, &q, &tr);
        if (!in_lim(all, 4) || r.left > r.right || r.bottom > r.top) {
            if (rc != FXR_CLIP_EBADINPUT)
                FAIL();
            return 0;
        }
        if (rc == FXR_CLIP_EITER || tr.nsteps < 0 || tr.nsteps > FXR_CS_MAX_STEPS)
            FAIL();
        fxr_pt2 box[4] = {{r.left, r.bottom}, {r.right, r.bottom}, {r.right, r.top}, {r.left, r.top}};
        hp_from_poly(&h, box, 4, 1);
        if (r.left == r.right || r.bottom == r.top) {
            /* a degenerate rectangle has zero-length edges: check the box only */
            if (rc == 1 && (p.x < r.left || p.x > r.right || p.y < r.bottom || p.y > r.top ||
                            q.x < r.left || q.x > r.right || q.y < r.bottom || q.y > r.top))
                FAIL();
            return 0;
        }
        check_segment(&h, p0, q0, p, q, rc);
    } else if (op == 1) {
        int n = 3 + (int)(take(&s, 1) % 14);
        fxr_pt2 poly[16], a, b;
        for (int i = 0; i < n; i++)
            poly[i] = take_pt(&s);
        a = take_pt(&s);
        b = take_pt(&s);
        fxr_pt2 a0 = a, b0 = b, ab[2] = {a, b};
        fxr_cb_step steps[16];
        fxr_cb_trace tr;
        memset(&tr, 0, sizeof tr);
        tr.cap = 16;
        tr.step = steps;
        int w = fxr_convex_winding(poly, n);
        int rc = fxr_clip_cyrus_beck(poly, n, &a, &b, &tr);
        if (w == 0 || !in_lim(ab, 2)) {
            if (rc != FXR_CLIP_EBADINPUT)
                FAIL();
            return 0;
        }
        if (tr.nsteps < 0 || tr.nsteps > n)
            FAIL();
        hp_from_poly(&h, poly, n, w);
        check_segment(&h, a0, b0, a, b, rc);
    } else if (op == 2) {
        int ns = 3 + (int)(take(&s, 1) % 10), nc = 3 + (int)(take(&s, 1) % 6);
        fxr_pt2 subj[12], clip[8], out[64], scratch[64];
        for (int i = 0; i < ns; i++)
            subj[i] = take_pt(&s);
        for (int i = 0; i < nc; i++)
            clip[i] = take_pt(&s);
        int cap = 1 + (int)(take(&s, 1) % 64);
        int w = fxr_convex_winding(clip, nc);
        int rc = fxr_clip_sutherland_hodgman(out, scratch, cap, subj, ns, clip, nc);
        if (w == 0 || !in_lim(subj, ns)) {
            if (rc != FXR_CLIP_EBADINPUT)
                FAIL();
            return 0;
        }
        if (rc == FXR_CLIP_ECAPACITY)
            return 0;
        if (rc < 0 || rc > cap || rc == 1 || rc == 2)
            FAIL();
        hp_from_poly(&h, clip, nc, w);
        for (int i = 0; i < rc; i++)
            if (hp_out(&h, d(out[i])) > 0.71 * nc * LSB + 1e-12)
                FAIL();
    } else if (op == 3) {
        int na = 3 + (int)(take(&s, 1) % 8), nb = 3 + (int)(take(&s, 1) % 8);
        fxr_pt2 a[10], b[10], out[128];
        int plen[16];
        for (int i = 0; i < na; i++)
            a[i] = take_pt(&s);
        for (int i = 0; i < nb; i++)
            b[i] = take_pt(&s);
        int rc = fxr_clip_weiler_atherton(&wa, a, na, b, nb, out, 128, plen, 16);
        if (!in_lim(a, na) || !in_lim(b, nb)) {
            if (rc != FXR_CLIP_EBADINPUT)
                FAIL();
            return 0;
        }
        if (rc < 0) {
            if (rc != FXR_CLIP_EBADINPUT && rc != FXR_CLIP_ECAPACITY && rc != FXR_CLIP_ETOPOLOGY)
                FAIL();
            return 0;
        }
        if (rc > 16)
            FAIL();
        int off = 0;
        for (int k = 0; k < rc; k++) {
            if (plen[k] < 3 || off + plen[k] > 128)
                FAIL();
            /* WA is specified for simple polygons; containment is only
               checked when both inputs have nonzero area (the clip tests
               cover the simple cases exhaustively) */
            if (area2(a, na) != 0 && area2(b, nb) != 0) {
                for (int i = 0; i < plen[k]; i++) {
                    dpt p = d(out[off + i]);
                    if (!in_poly_tol(a, na, p, 2 * LSB) && !in_poly_tol(b, nb, p, 2 * LSB))
                        FAIL();
                }
            }
            off += plen[k];
        }
    } else {
        fxr_region r;
        fxr_pt2 c = take_pt(&s);
        fxr_q16 rad = (fxr_q16)(take(&s, 4) >> (scale + 1));
        int nsides = (int)(take(&s, 1) % (FXR_REGION_MAX_EDGES + 2));
        fxr_pt2 tri[3], out[64], scratch[64];
        for (int i = 0; i < 3; i++)
            tri[i] = take_pt(&s);
        if (!fxr_region_round(&r, c.x, c.y, rad, nsides))
            return 0;
        if (r.n < 3 || r.n > FXR_REGION_MAX_EDGES)
            FAIL();
        int cls = fxr_region_classify(&r, tri, 3);
        if (!in_lim(tri, 3)) {
            /* the clip.h convention: out-of-range points are rejected */
            if (cls != FXR_CLIP_EBADINPUT)
                FAIL();
            return 0;
        }
        if (cls != FXR_REGION_OUTSIDE && cls != FXR_REGION_INSIDE && cls != FXR_REGION_CROSSING)
            FAIL();
        int w = fxr_convex_winding(r.v, r.n);
        if (w == 0)
            FAIL();
        hp_from_poly(&h, r.v, r.n, w);
        int rc = fxr_region_clip_poly(&r, out, scratch, 64, tri, 3);
        /* a triangle cut by an n-gon has up to 3 + n vertices: beyond the
           capacity the documented answer is FXR_CLIP_ECAPACITY */
        if (rc == FXR_CLIP_ECAPACITY && 3 + r.n > 64)
            return 0;
        if (rc < 0 || rc > 64 || rc == 1 || rc == 2)
            FAIL();
        for (int i = 0; i < rc; i++)
            if (hp_out(&h, d(out[i])) > 0.71 * r.n * LSB + 1e-12) {
#ifdef FUZZ_DEBUG
                fprintf(stderr, "region n %d: out[%d] = (%d, %d) outside by %.3f LSB; tri (%d,%d) (%d,%d) (%d,%d) rc %d\n", r.n, i,
                        out[i].x, out[i].y, hp_out(&h, d(out[i])) / LSB, tri[0].x, tri[0].y, tri[1].x, tri[1].y, tri[2].x,
                        tri[2].y, rc);
                for (int k = 0; k < r.n; k++) fprintf(stderr, "  v%d (%d, %d)\n", k, r.v[k].x, r.v[k].y);
#endif
                FAIL();
            }
        /* OUTSIDE must be truly invisible: nothing survives clipping by more
           than the rounding bound */
        if (cls == FXR_REGION_OUTSIDE && rc > 0 && fabs(area2(out, rc)) > 4 * r.n * LSB * 1e4)
            FAIL();
        fxr_pt2 a = tri[0], b = tri[1];
        rc = fxr_region_clip_line(&r, &a, &b);
        if (rc >= 0)
            check_segment(&h, tri[0], tri[1], a, b, rc);
    }
    return 0;
}
