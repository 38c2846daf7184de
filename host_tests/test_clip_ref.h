/* Double-precision references for the clipping tests (host only). */
#ifndef TEST_CLIP_REF_H
#define TEST_CLIP_REF_H

#include <math.h>
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdbool.h>
#include "fxr/clip.h"

#define Q(v) ((fxr_q16)llround((v) * 65536.0))
#define D(q) ((double)(q) / 65536.0)
#define LSB (1.0 / 65536.0)

typedef struct { double x, y; } rpt;

static inline double ref_area(const rpt *p, int n)
{
    double a = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        a += p[i].x * p[j].y - p[j].x * p[i].y;
    }
    return 0.5 * a;
}

static inline double fxr_area(const fxr_pt2 *p, int n)
{
    double a = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        a += D(p[i].x) * D(p[j].y) - D(p[j].x) * D(p[i].y);
    }
    return 0.5 * a;
}

/* Cyrus-Beck in double against a convex polygon whose edges are moved
   outward by off (negative: inward).  Returns the visible t interval.
   Unnormalised normals: with Q16.16 inputs below 2^10 every product has
   at most 52 significant bits, so n.c and n.(E-A) are exact in double and
   the entering/exiting/parallel decisions are the exact ones. */
static inline bool ref_cb(const rpt *poly, int n, rpt a, rpt b, double off, double *t0, double *t1)
{
    double s = ref_area(poly, n) > 0 ? 1 : -1;
    double cx = b.x - a.x, cy = b.y - a.y, ti = 0, to = 1;
    for (int i = 0; i < n; i++) {
        rpt e = poly[i], f = poly[(i + 1) % n];
        double ex = f.x - e.x, ey = f.y - e.y, len = hypot(ex, ey);
        if (len == 0) continue;
        double nx = s * ey, ny = -s * ex;     /* outward, length len */
        double ndc = nx * cx + ny * cy;
        double num = nx * (e.x - a.x) + ny * (e.y - a.y) + off * len;
        if (ndc == 0) { if (num < 0) return false; continue; }
        double t = num / ndc;
        if (ndc < 0) { if (t > ti) ti = t; } else { if (t < to) to = t; }
        if (ti > to) return false;
    }
    *t0 = ti; *t1 = to;
    return true;
}

/* Sutherland-Hodgman in double (subject any, clip convex); returns count. */
static inline int ref_sh(rpt *out, const rpt *subj, int ns, const rpt *clip, int nc)
{
    rpt buf[2][512];
    double s = ref_area(clip, nc) > 0 ? 1 : -1;
    int n = ns;
    for (int i = 0; i < ns; i++) buf[0][i] = subj[i];
    int cur = 0;
    for (int e = 0; e < nc && n > 0; e++) {
        rpt A = clip[e], B = clip[(e + 1) % nc];
        int m = 0;
        rpt *src = buf[cur], *dst = buf[1 - cur];
        rpt S = src[n - 1];
        double dS = s * ((B.x - A.x) * (S.y - A.y) - (B.y - A.y) * (S.x - A.x));
        for (int i = 0; i < n; i++) {
            rpt P = src[i];
            double dP = s * ((B.x - A.x) * (P.y - A.y) - (B.y - A.y) * (P.x - A.x));
            if ((dS < 0 && dP > 0) || (dS > 0 && dP < 0)) {
                double t = dS / (dS - dP);
                dst[m].x = S.x + (P.x - S.x) * t; dst[m].y = S.y + (P.y - S.y) * t; m++;
            }
            if (dP >= 0) dst[m++] = P;
            S = P; dS = dP;
        }
        n = m; cur = 1 - cur;
    }
    for (int i = 0; i < n; i++) out[i] = buf[cur][i];
    return n;
}

static inline double seg_pt_dist(rpt a, rpt b, rpt p)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
    if (t < 0) t = 0;
    if (t > 1) t = 1;
    return hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

#endif
