/* Sutherland-Hodgman polygon clipping against a convex polygon in 2D, and
 * the convex visible region (round panels) built on it.
 * Formats: points Q16.16; side tests Q32.32 in int64 (exact, see
 * fxr_clip_orient); cut points rounded once from exact fractions.
 */
#include "clip_internal.h"

/* One Sutherland-Hodgman pass: keep the part of src on the closed inner
   side of the directed line e->f (inner = left when wind > 0).  Returns the
   count, or FXR_CLIP_ECAPACITY. */
static int sh_pass(fxr_pt2 *dst, int cap, const fxr_pt2 *src, int n, const fxr_pt2 *e, const fxr_pt2 *f, int wind)
{
    int m = 0;
    const fxr_pt2 *s = &src[n - 1];
    int64_t ds = fxr_clip_orient(e, f, s) * wind;
    for (int i = 0; i < n; i++) {
        const fxr_pt2 *p = &src[i];
        int64_t dp = fxr_clip_orient(e, f, p) * wind;
        /* A cut is emitted only where the edge strictly crosses the line: an
           end lying on it is emitted as itself, never duplicated. */
        if ((ds < 0 && dp > 0) || (ds > 0 && dp < 0)) {
            if (m >= cap) return FXR_CLIP_ECAPACITY;
            int64_t num = ds < 0 ? -ds : ds, den = num + (dp < 0 ? -dp : dp);
            dst[m].x = (fxr_q16)fxr_clip_lerp(s->x, p->x, num, den);
            dst[m].y = (fxr_q16)fxr_clip_lerp(s->y, p->y, num, den);
            m++;
        }
        if (dp >= 0) {
            if (m >= cap) return FXR_CLIP_ECAPACITY;
            dst[m].x = p->x; dst[m].y = p->y;
            m++;
        }
        s = p;
        ds = dp;
    }
    return m;
}

static int sh_run(fxr_pt2 *out, fxr_pt2 *scratch, int cap, const fxr_pt2 *subj, int ns,
                  const fxr_pt2 *clip, int nc, int wind)
{
    const fxr_pt2 *src = subj;
    int n = ns;
    for (int i = 0; i < nc && n > 0; i++) {
        /* Alternate the buffers so the last pass writes into out. */
        fxr_pt2 *dst = ((nc - 1 - i) % 2 == 0) ? out : scratch;
        n = sh_pass(dst, cap, src, n, &clip[i], &clip[(i + 1) % nc], wind);
        if (n < 0) return n;
        src = dst;
    }
    if (n > 0 && src != out)   /* stopped early (empty) or odd path */
        for (int i = 0; i < n; i++) { out[i].x = src[i].x; out[i].y = src[i].y; }
    return n < 3 ? 0 : n;
}

int fxr_clip_sutherland_hodgman(fxr_pt2 *out, fxr_pt2 *scratch, int cap, const fxr_pt2 *subj, int ns,
                                const fxr_pt2 *clip, int nc)
{
    int wind = fxr_convex_winding(clip, nc);
    if (!wind || ns < 0 || cap < 0) return FXR_CLIP_EBADINPUT;
    for (int i = 0; i < ns; i++)
        if (!fxr_clip_pt_ok(&subj[i])) return FXR_CLIP_EBADINPUT;
    if (ns < 3) return 0;
    return sh_run(out, scratch, cap, subj, ns, clip, nc, wind);
}

bool fxr_region_init(fxr_region *r, const fxr_pt2 *poly, int n)
{
    r->n = 0;
    r->xmin = r->ymin = r->xmax = r->ymax = 0;
    if (n < 3 || n > FXR_REGION_MAX_EDGES) return false;
    int wind = fxr_convex_winding(poly, n);
    if (!wind) return false;
    /* Stored counter-clockwise so every test below reads "left is in". */
    for (int i = 0; i < n; i++) {
        const fxr_pt2 *p = &poly[wind > 0 ? i : n - 1 - i];
        r->v[i].x = p->x; r->v[i].y = p->y;
        if (i == 0 || p->x < r->xmin) r->xmin = p->x;
        if (i == 0 || p->x > r->xmax) r->xmax = p->x;
        if (i == 0 || p->y < r->ymin) r->ymin = p->y;
        if (i == 0 || p->y > r->ymax) r->ymax = p->y;
    }
    r->n = n;
    return true;
}

bool fxr_region_round(fxr_region *r, fxr_q16 cx, fxr_q16 cy, fxr_q16 rad, int nsides)
{
    r->n = 0;
    if (nsides < 3 || nsides > FXR_REGION_MAX_EDGES || rad <= 0) return false;
    /* Circumscribed polygon: vertex radius rad / cos(pi/n).  Inflated by
       rad/4096 + 2 LSB so that the sine table error (<= 2.5e-5) and the
       rounding of the vertices cannot bring an edge inside the circle. */
    fxr_angle step = FXR_ANGLE_TURN / (fxr_angle)nsides;
    fxr_q16 c = fxr_cos(step / 2);
    if (c <= 0) return false;
    int64_t rv = fxr_div64_round((int64_t)rad * 65536, c) + (rad >> 12) + 2;
    if (rv > FXR_CLIP2D_LIMIT) return false;
    fxr_pt2 v[FXR_REGION_MAX_EDGES];
    for (int i = 0; i < nsides; i++) {
        /* Vertex i at angle (i + 1/2) step: for n divisible by 4 the edges
           are tangent at the top, bottom, left and right of the glass. */
        fxr_angle a = (fxr_angle)(((uint32_t)i * FXR_ANGLE_TURN + FXR_ANGLE_TURN / 2) / (uint32_t)nsides);
        int64_t x = cx + ((rv * fxr_cos(a) + 32768) >> 16);
        int64_t y = cy + ((rv * fxr_sin(a) + 32768) >> 16);
        if (x < -FXR_CLIP2D_LIMIT || x > FXR_CLIP2D_LIMIT || y < -FXR_CLIP2D_LIMIT || y > FXR_CLIP2D_LIMIT)
            return false;
        v[i].x = (fxr_q16)x; v[i].y = (fxr_q16)y;
    }
    return fxr_region_init(r, v, nsides);
}

int fxr_region_classify(const fxr_region *r, const fxr_pt2 *pts, int n)
{
    if (r->n < 3 || n < 1) return FXR_CLIP_EBADINPUT;
    for (int i = 0; i < n; i++)
        if (!fxr_clip_pt_ok(&pts[i])) return FXR_CLIP_EBADINPUT;
    /* Bounding box first: most geometry of a round panel's corners fails it
       at the cost of four compares per vertex. */
    int lft = 1, rgt = 1, bot = 1, top = 1;
    for (int i = 0; i < n; i++) {
        lft &= pts[i].x < r->xmin; rgt &= pts[i].x > r->xmax;
        bot &= pts[i].y < r->ymin; top &= pts[i].y > r->ymax;
    }
    if (lft | rgt | bot | top) return FXR_REGION_OUTSIDE;
    int all_in = 1;
    for (int e = 0; e < r->n; e++) {
        const fxr_pt2 *a = &r->v[e], *b = &r->v[(e + 1) % r->n];
        int nout = 0;
        for (int i = 0; i < n; i++)
            if (fxr_clip_orient(a, b, &pts[i]) < 0) nout++;
        if (nout == n) return FXR_REGION_OUTSIDE;  /* separated by this edge's line */
        if (nout) all_in = 0;
    }
    return all_in ? FXR_REGION_INSIDE : FXR_REGION_CROSSING;
}

int fxr_region_classify_window(const fxr_region *r, const fxr_window *v, int n)
{
    if (r->n < 3 || n < 1 || n > FXR_CLIP_MAX_VERTS) return FXR_CLIP_EBADINPUT;
    fxr_pt2 p[FXR_CLIP_MAX_VERTS];
    int lft = 1, rgt = 1, bot = 1, top = 1, in_range = 1;
    for (int i = 0; i < n; i++) {
        /* subpixels -> Q16.16 pixels, in 64 bits (a guard-band vertex may
           not fit Q16.16) */
        int64_t x = (int64_t)v[i].x * (1 << (16 - FXR_SUBPIXEL_BITS));
        int64_t y = (int64_t)v[i].y * (1 << (16 - FXR_SUBPIXEL_BITS));
        lft &= x < r->xmin; rgt &= x > r->xmax; bot &= y < r->ymin; top &= y > r->ymax;
        if (x < -FXR_CLIP2D_LIMIT || x > FXR_CLIP2D_LIMIT || y < -FXR_CLIP2D_LIMIT || y > FXR_CLIP2D_LIMIT) in_range = 0;
        else { p[i].x = (fxr_q16)x; p[i].y = (fxr_q16)y; }
    }
    if (lft | rgt | bot | top) return FXR_REGION_OUTSIDE;
    if (!in_range) return FXR_REGION_CROSSING;
    return fxr_region_classify(r, p, n);
}

int fxr_region_clip_poly(const fxr_region *r, fxr_pt2 *out, fxr_pt2 *scratch, int cap, const fxr_pt2 *subj, int n)
{
    if (r->n < 3) return FXR_CLIP_EBADINPUT;
    return fxr_clip_sutherland_hodgman(out, scratch, cap, subj, n, r->v, r->n);
}

int fxr_region_clip_line(const fxr_region *r, fxr_pt2 *a, fxr_pt2 *b)
{
    if (r->n < 3) return FXR_CLIP_EBADINPUT;
    return fxr_clip_cyrus_beck(r->v, r->n, a, b, NULL);
}
