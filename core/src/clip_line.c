/* 2D line clipping: Cohen-Sutherland (axis-aligned rectangle) and
 * Cyrus-Beck (convex polygon), plus the convexity/winding test both the
 * Cyrus-Beck and Sutherland-Hodgman clippers derive their normals from.
 * Formats: points Q16.16; cross/dot products Q32.32 in int64 (exact);
 * Cyrus-Beck parameters t Q2.30 (1.0 = 2^30).
 */
#include "clip_internal.h"
#include "xmath.h"

unsigned fxr_cs_outcode(const fxr_rect *r, fxr_q16 x, fxr_q16 y)
{
    /* The notes' bits; strict comparisons make the rectangle closed. */
    unsigned code = 0;
    if (x < r->left) code |= FXR_CS_LEFT;
    if (y > r->top) code |= FXR_CS_TOP;
    if (x > r->right) code |= FXR_CS_RIGHT;
    if (y < r->bottom) code |= FXR_CS_BOTTOM;
    return code;
}

static fxr_q16 clamp_between(int64_t v, fxr_q16 a, fxr_q16 b)
{
    fxr_q16 lo = a < b ? a : b, hi = a < b ? b : a;
    return v < lo ? lo : v > hi ? hi : (fxr_q16)v;
}

/* Coordinate of the original line P0-Q0 at the point where its other
   coordinate equals `at`: u0 + (u1 - u0) (at - s0) / (s1 - s0).  The caller
   guarantees `at` lies between s0 and s1 (one end is outside the edge, the
   other inside or on it), so the parameter is in [0, 1]. */
static int64_t cs_cut(fxr_q16 s0, fxr_q16 s1, fxr_q16 u0, fxr_q16 u1, fxr_q16 at)
{
    int64_t num = (int64_t)at - s0, den = (int64_t)s1 - s0;
    if (den == 0) return u0;
    if (den < 0) { num = -num; den = -den; }
    return fxr_clip_lerp(u0, u1, num, den);
}

int fxr_clip_cohen_sutherland(const fxr_rect *r, fxr_pt2 *p, fxr_pt2 *q, fxr_cs_trace *trace)
{
    /* the rectangle's corners obey the same limit as the ends (clip.h):
       beyond it the cut arithmetic below is not proven not to overflow */
    fxr_pt2 lb = {r->left, r->bottom}, rt = {r->right, r->top};
    if (!fxr_clip_pt_ok(p) || !fxr_clip_pt_ok(q) || !fxr_clip_pt_ok(&lb) || !fxr_clip_pt_ok(&rt) ||
        r->left > r->right || r->bottom > r->top)
        return FXR_CLIP_EBADINPUT;
    /* Every cut is computed from the ORIGINAL ends so errors do not
       accumulate over the steps (each coordinate is rounded once). */
    fxr_q16 x0 = p->x, y0 = p->y, x1 = q->x, y1 = q->y;
    fxr_q16 px = p->x, py = p->y, qx = q->x, qy = q->y;
    if (trace) trace->nsteps = 0;
    /* Termination: a step moves an outside end onto edge e and clamps the
       other coordinate between the current ends, so the new segment lies in
       the bounding box of the old one.  After the step both ends are on the
       inner side of e (the other end was not outside e, or the segment would
       have been trivially rejected), and since bounding boxes only shrink
       the segment never leaves that side: e is never chosen again.  Four
       edges: at most FXR_CS_MAX_STEPS steps, asserted below. */
    for (int step = 0;; step++) {
        unsigned cp = fxr_cs_outcode(r, px, py), cq = fxr_cs_outcode(r, qx, qy);
        if (trace) { trace->code_p = cp; trace->code_q = cq; }
        if ((cp | cq) == 0) {           /* trivial accept */
            p->x = px; p->y = py; q->x = qx; q->y = qy;
            return 1;
        }
        if (cp & cq)                    /* both outside one edge: trivial reject */
            return 0;
        if (step == FXR_CS_MAX_STEPS)   /* the proof above says unreachable */
            return FXR_CLIP_EITER;
        int end = cp ? 0 : 1;
        unsigned code = cp ? cp : cq;
        /* The notes' order: left, top, right, bottom (highest bit first). */
        unsigned edge = (code & FXR_CS_LEFT) ? FXR_CS_LEFT : (code & FXR_CS_TOP) ? FXR_CS_TOP
                      : (code & FXR_CS_RIGHT) ? FXR_CS_RIGHT : FXR_CS_BOTTOM;
        fxr_q16 nx, ny;
        if (edge == FXR_CS_LEFT || edge == FXR_CS_RIGHT) {
            nx = edge == FXR_CS_LEFT ? r->left : r->right;
            ny = clamp_between(cs_cut(x0, x1, y0, y1, nx), py, qy);
        } else {
            ny = edge == FXR_CS_TOP ? r->top : r->bottom;
            nx = clamp_between(cs_cut(y0, y1, x0, x1, ny), px, qx);
        }
        if (end == 0) { px = nx; py = ny; } else { qx = nx; qy = ny; }
        if (trace) {
            fxr_cs_step *s = &trace->step[step];
            s->code_p = cp; s->code_q = cq; s->end = end; s->edge = edge;
            s->p.x = px; s->p.y = py; s->q.x = qx; s->q.y = qy;
            trace->nsteps = step + 1;
        }
    }
}

int fxr_convex_winding(const fxr_pt2 *v, int n)
{
    if (n < 3) return 0;
    for (int i = 0; i < n; i++)
        if (!fxr_clip_pt_ok(&v[i])) return 0;
    /* Convex iff every turn has the same sign and the edge directions go
       round once: then dx changes sign at most twice around the loop, and
       so does dy (a pentagram turns one way but winds twice). */
    int sign = 0, xflips = 0, yflips = 0, lastsx = 0, lastsy = 0, firstsx = 0, firstsy = 0;
    for (int i = 0; i < n; i++) {
        const fxr_pt2 *a = &v[i], *b = &v[(i + 1) % n], *c = &v[(i + 2) % n];
        int64_t cr = fxr_clip_orient(a, b, c);
        int s = cr > 0 ? 1 : cr < 0 ? -1 : 0;
        if (s) {
            if (!sign) sign = s;
            else if (s != sign) return 0;
        }
        int sx = b->x > a->x ? 1 : b->x < a->x ? -1 : 0;
        int sy = b->y > a->y ? 1 : b->y < a->y ? -1 : 0;
        if (sx) { if (lastsx && sx != lastsx) xflips++; if (!firstsx) firstsx = sx; lastsx = sx; }
        if (sy) { if (lastsy && sy != lastsy) yflips++; if (!firstsy) firstsy = sy; lastsy = sy; }
    }
    if (firstsx && firstsx != lastsx) xflips++;   /* the wrap-around change */
    if (firstsy && firstsy != lastsy) yflips++;
    if (xflips > 2 || yflips > 2) return 0;
    return sign;
}

int64_t fxr_poly_area2_q16(const fxr_pt2 *v, int n)
{
    /* Relative to v[0]: differences < 2^30, each cross < 2^61; >> 16 per
       term keeps the sum far from overflow for any count. */
    int64_t acc = 0;
    for (int i = 1; i + 1 < n; i++)
        acc += fxr_clip_orient(&v[0], &v[i], &v[i + 1]) >> 16;
    return acc;
}

/* num/den as Q16.16, saturated, for the trace only (any 64-bit inputs). */
static fxr_q16 ratio_q16(int64_t num, int64_t den)
{
    if (den < 0) { num = -num; den = -den; }
    uint64_t un = num < 0 ? (uint64_t)0 - (uint64_t)num : (uint64_t)num, ud = (uint64_t)den;
    int s = fxr_clip_bits64(ud) - 31, s2 = fxr_clip_bits64(un) - 46;
    if (s2 > s) s = s2;
    if (s > 0) { un >>= s; ud >>= s; }
    if (ud == 0) return num < 0 ? FXR_Q16_MIN : FXR_Q16_MAX;
    int64_t q = (int64_t)fxr_udiv64((un << 16) + ud / 2, ud);
    return fxr_sat64(num < 0 ? -q : q);
}

int fxr_clip_cyrus_beck(const fxr_pt2 *poly, int n, fxr_pt2 *a, fxr_pt2 *b, fxr_cb_trace *trace)
{
    int wind = fxr_convex_winding(poly, n);
    if (!wind || !fxr_clip_pt_ok(a) || !fxr_clip_pt_ok(b))
        return FXR_CLIP_EBADINPUT;
    int64_t cx = (int64_t)b->x - a->x, cy = (int64_t)b->y - a->y;   /* c = B - A, Q16.16 */
    int32_t t_in = 0, t_out = FXR_T30_ONE;                           /* Q2.30 */
    int visible = 1;
    if (trace) trace->nsteps = 0;
    for (int i = 0; i < n && visible; i++) {
        const fxr_pt2 *e = &poly[i], *f = &poly[(i + 1) % n];
        int64_t ex = (int64_t)f->x - e->x, ey = (int64_t)f->y - e->y;
        if (ex == 0 && ey == 0) continue;   /* repeated vertex: no edge */
        /* Outward normal: the edge turned clockwise for a counter-clockwise
           polygon (interior on the left), anticlockwise otherwise. */
        int64_t nx = wind > 0 ? ey : -ey, ny = wind > 0 ? -ex : ex;
        int64_t ndc = nx * cx + ny * cy;                                   /* n.c, Q32.32 */
        int64_t num = nx * ((int64_t)e->x - a->x) + ny * ((int64_t)e->y - a->y);  /* n.(E-A) */
        int kind;
        if (ndc == 0) {
            /* Parallel: never divided; inside iff n.(A - E) <= 0. */
            kind = num >= 0 ? FXR_CB_PARALLEL_INSIDE : FXR_CB_PARALLEL_OUTSIDE;
            if (num < 0) visible = 0;
        } else if (ndc < 0) {
            /* Entering: t_hit = num/ndc raises t_in.  t_hit <= 0 when num >= 0. */
            kind = FXR_CB_ENTERING;
            if (num < 0) {
                if (-num > -ndc) visible = 0;                  /* enters after B */
                else { int32_t t = fxr_clip_t30(-num, -ndc); if (t > t_in) t_in = t; }
            }
        } else {
            /* Exiting: t_hit lowers t_out; t_hit < 0 means it left before A. */
            kind = FXR_CB_EXITING;
            if (num < 0) visible = 0;
            else if (num < ndc) { int32_t t = fxr_clip_t30(num, ndc); if (t < t_out) t_out = t; }
        }
        if (t_in > t_out) visible = 0;
        if (trace) {
            if (trace->nsteps < trace->cap && trace->step) {
                fxr_cb_step *s = &trace->step[trace->nsteps];
                s->normal.x = (fxr_q16)nx; s->normal.y = (fxr_q16)ny;
                s->n_dot_c = ndc; s->kind = kind;
                s->t_hit = ndc ? ratio_q16(num, ndc) : 0;
                s->t_in = t_in; s->t_out = t_out;
            }
            trace->nsteps++;
        }
    }
    if (trace) { trace->t_in = t_in; trace->t_out = t_out; }
    if (!visible) return 0;
    fxr_q16 ax = a->x, ay = a->y, bx = b->x, by = b->y;
    a->x = (fxr_q16)fxr_clip_lerp(ax, bx, t_in, FXR_T30_ONE);
    a->y = (fxr_q16)fxr_clip_lerp(ay, by, t_in, FXR_T30_ONE);
    b->x = (fxr_q16)fxr_clip_lerp(ax, bx, t_out, FXR_T30_ONE);
    b->y = (fxr_q16)fxr_clip_lerp(ay, by, t_out, FXR_T30_ONE);
    return 1;
}
