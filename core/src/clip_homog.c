/* Clipping in homogeneous clip space, before the perspective divide:
 * Sutherland-Hodgman for triangles and Liang-Barsky for line segments.
 *
 * Formats: clip coordinates Q16.16 (x, y, z, w); plane distances int64 in
 * the same units (|d| <= 17 * 2^31 with the guard band 16 at most); cut
 * parameters are exact fractions d_S / (d_S - d_P) until one rounding per
 * coordinate (fxr_clip_lerp); line parameters Q2.30.
 *
 * Planes, in the order they are clipped (inside is d >= 0):
 *   W      w - FXR_CLIP_W_MIN   first, so nothing with w <= 0 survives
 *   NEAR   z + w      FAR    w - z
 *   LEFT   x + G w    RIGHT  G w - x
 *   BOTTOM y + G w    TOP    G w - y      (G = FXR_GUARD_BAND)
 */
#include "clip_internal.h"
#include "fxr/config_id.h"

#define NPLANES 7
static const unsigned plane_bit[NPLANES] = {
    FXR_CLIP_WMIN, FXR_CLIP_NEAR, FXR_CLIP_FAR, FXR_CLIP_LEFT, FXR_CLIP_RIGHT, FXR_CLIP_BOTTOM, FXR_CLIP_TOP
};

static int64_t plane_dist(int k, const fxr_vec4 *c)
{
    int64_t gw = (int64_t)FXR_GUARD_BAND * c->w;
    switch (k) {
    case 0: return (int64_t)c->w - FXR_CLIP_W_MIN;
    case 1: return (int64_t)c->z + c->w;
    case 2: return (int64_t)c->w - c->z;
    case 3: return (int64_t)c->x + gw;
    case 4: return gw - c->x;
    case 5: return (int64_t)c->y + gw;
    default: return gw - c->y;
    }
}

unsigned fxr_clip_outcode_guard(const fxr_vec4 *c)
{
    /* Called per vertex by the pipeline: one G*w, then plain compares (the
       same inequalities as plane_dist(k) < 0). */
    int64_t w = c->w, gw = (int64_t)FXR_GUARD_BAND * w;
    unsigned code = 0;
    if (w < FXR_CLIP_W_MIN) code |= FXR_CLIP_WMIN;
    if (c->z < -w) code |= FXR_CLIP_NEAR;
    if (c->z > w) code |= FXR_CLIP_FAR;
    if (c->x < -gw) code |= FXR_CLIP_LEFT;
    if (c->x > gw) code |= FXR_CLIP_RIGHT;
    if (c->y < -gw) code |= FXR_CLIP_BOTTOM;
    if (c->y > gw) code |= FXR_CLIP_TOP;
    return code;
}

static fxr_q16 clamp32(int64_t v, int64_t lo, int64_t hi)
{
    if (v < lo) v = lo;
    if (v > hi) v = hi;
    if (v < INT32_MIN) v = INT32_MIN;
    if (v > INT32_MAX) v = INT32_MAX;
    return (fxr_q16)v;
}

/* Put a vertex exactly inside every plane.  The cut points are rounded per
   coordinate, so a cut made for one plane can sit a few LSB outside a plane
   handled earlier; w is never lowered (w >= W_MIN already holds: every w is
   an interpolation between two values >= W_MIN), and raising nothing else,
   clamping x, y against +-G w and z against +-w moves a vertex by at most
   that rounding error (measured in host_tests/test_clip_homog.c). */
static void snap_inside(fxr_vec4 *c)
{
    if (c->w < FXR_CLIP_W_MIN) c->w = FXR_CLIP_W_MIN;
    int64_t gw = (int64_t)FXR_GUARD_BAND * c->w;
    c->x = clamp32(c->x, -gw, gw);
    c->y = clamp32(c->y, -gw, gw);
    c->z = clamp32(c->z, -(int64_t)c->w, c->w);
}

static void copy_vert(fxr_clip_vert *d, const fxr_clip_vert *s, int nattr)
{
    d->pos.x = s->pos.x; d->pos.y = s->pos.y; d->pos.z = s->pos.z; d->pos.w = s->pos.w;
    for (int i = 0; i < nattr; i++) d->attr[i] = s->attr[i];
}

/* d = s + (p - s) * num / den for every coordinate and attribute, then the
   coordinate of plane k (k >= 0) set exactly onto the plane. */
static void cut_vert(fxr_clip_vert *d, const fxr_clip_vert *s, const fxr_clip_vert *p,
                     int64_t num, int64_t den, int nattr, int k)
{
    d->pos.x = (fxr_q16)fxr_clip_lerp(s->pos.x, p->pos.x, num, den);
    d->pos.y = (fxr_q16)fxr_clip_lerp(s->pos.y, p->pos.y, num, den);
    d->pos.z = (fxr_q16)fxr_clip_lerp(s->pos.z, p->pos.z, num, den);
    d->pos.w = (fxr_q16)fxr_clip_lerp(s->pos.w, p->pos.w, num, den);
    for (int i = 0; i < nattr; i++)
        d->attr[i] = (int32_t)fxr_clip_lerp(s->attr[i], p->attr[i], num, den);
    if (k < 0) return;   /* line clipping: snap_inside() follows */
    int64_t gw = (int64_t)FXR_GUARD_BAND * d->pos.w;
    switch (k) {
    case 0: d->pos.w = FXR_CLIP_W_MIN; break;
    case 1: d->pos.z = -d->pos.w; break;
    case 2: d->pos.z = d->pos.w; break;
    case 3: d->pos.x = clamp32(-gw, -gw, gw); break;
    case 4: d->pos.x = clamp32(gw, -gw, gw); break;
    case 5: d->pos.y = clamp32(-gw, -gw, gw); break;
    default: d->pos.y = clamp32(gw, -gw, gw); break;
    }
}

/* One Sutherland-Hodgman pass against plane k; returns the new count
   (<= n + 1 for a convex input, the bound FXR_CLIP_MAX_VERTS rests on). */
static int homog_pass(fxr_clip_vert *dst, const fxr_clip_vert *src, int n, int k, int nattr)
{
    int m = 0;
    const fxr_clip_vert *s = &src[n - 1];
    int64_t ds = plane_dist(k, &s->pos);
    for (int i = 0; i < n; i++) {
        const fxr_clip_vert *p = &src[i];
        int64_t dp = plane_dist(k, &p->pos);
        if (((ds < 0 && dp > 0) || (ds > 0 && dp < 0)) && m < FXR_CLIP_MAX_VERTS) {
            int64_t num = ds < 0 ? -ds : ds, den = num + (dp < 0 ? -dp : dp);
            cut_vert(&dst[m++], s, p, num, den, nattr, k);
        }
        if (dp >= 0 && m < FXR_CLIP_MAX_VERTS)
            copy_vert(&dst[m++], p, nattr);
        s = p;
        ds = dp;
    }
    return m;
}

int fxr_clip_triangle(fxr_clip_vert *out, const fxr_clip_vert *v0, const fxr_clip_vert *v1,
                      const fxr_clip_vert *v2, int nattr, unsigned planes)
{
    FXR_CONFIG_REF();
    if (nattr < 0 || nattr > FXR_CLIP_MAX_ATTR) return FXR_CLIP_EBADINPUT;
    unsigned c0 = fxr_clip_outcode_guard(&v0->pos), c1 = fxr_clip_outcode_guard(&v1->pos),
             c2 = fxr_clip_outcode_guard(&v2->pos);
    if (c0 & c1 & c2) return 0;                 /* all outside one plane */
    unsigned mask = (planes | c0 | c1 | c2) & FXR_CLIP_ALL_PLANES;
    copy_vert(&out[0], v0, nattr);
    copy_vert(&out[1], v1, nattr);
    copy_vert(&out[2], v2, nattr);
    if (!(c0 | c1 | c2)) return 3;              /* all inside: trivial accept */
    /* Ping-pong between out and tmp (10 vertices: 640 bytes of stack with
       the default 12 attributes). */
    fxr_clip_vert tmp[FXR_CLIP_MAX_VERTS];
    fxr_clip_vert *src = out, *dst = tmp;
    int n = 3;
    for (int k = 0; k < NPLANES && n > 0; k++) {
        if (!(mask & plane_bit[k])) continue;
        int any_out = 0;
        for (int i = 0; i < n; i++)
            if (plane_dist(k, &src[i].pos) < 0) { any_out = 1; break; }
        if (!any_out) continue;                 /* this plane does not cut */
        n = homog_pass(dst, src, n, k, nattr);
        fxr_clip_vert *t = src; src = dst; dst = t;
    }
    if (n < 3) return 0;
    if (src != out)
        for (int i = 0; i < n; i++) copy_vert(&out[i], &src[i], nattr);
    for (int i = 0; i < n; i++) snap_inside(&out[i].pos);
    return n;
}

bool fxr_clip_line_homog(fxr_clip_vert *a, fxr_clip_vert *b, int nattr)
{
    if (nattr < 0 || nattr > FXR_CLIP_MAX_ATTR) return false;
    int32_t t_in = 0, t_out = FXR_T30_ONE;      /* Q2.30 */
    for (int k = 0; k < NPLANES; k++) {
        int64_t d0 = plane_dist(k, &a->pos), d1 = plane_dist(k, &b->pos);
        if (d0 < 0 && d1 < 0) return false;
        if (d0 < 0) {            /* entering at d0 / (d0 - d1) */
            int32_t t = fxr_clip_t30(-d0, d1 - d0);
            if (t > t_in) t_in = t;
        } else if (d1 < 0) {     /* leaving */
            int32_t t = fxr_clip_t30(d0, d0 - d1);
            if (t < t_out) t_out = t;
        }
        if (t_in > t_out) return false;
    }
    if (t_in > 0 || t_out < FXR_T30_ONE) {
        fxr_clip_vert a0;
        copy_vert(&a0, a, nattr);
        if (t_in > 0) cut_vert(a, &a0, b, t_in, FXR_T30_ONE, nattr, -1);
        if (t_out < FXR_T30_ONE) cut_vert(b, &a0, b, t_out, FXR_T30_ONE, nattr, -1);
    }
    snap_inside(&a->pos);
    snap_inside(&b->pos);
    return true;
}
