/* Weiler-Atherton polygon clipping: the intersection of two simple
 * polygons (either may be concave) as one or more polygons.
 *
 * The method (docs/clipping.md has the pictures):
 *  1. Both polygons are made counter-clockwise.  Every vertex and every
 *     intersection point becomes a node; nodes with equal coordinates are one
 *     node, so a shared vertex, a vertex lying on the other polygon's edge and
 *     the ends of a collinear overlap are all the same node in both rings.
 *  2. Each ring gets the nodes that lie on its edges inserted in order, so
 *     every sub-edge between consecutive nodes is wholly inside, wholly
 *     outside, or lying on the other polygon's boundary.
 *  3. Each sub-edge is classified by its midpoint (exact, in doubled
 *     coordinates).  The intersection's boundary is: A's sub-edges inside
 *     B, B's sub-edges inside A, and A's sub-edges on B's boundary running
 *     the same way as B's edge there (both interiors on the same side).
 *     This is Weiler-Atherton's "follow the subject while inside, switch to
 *     the clip polygon where it leaves" with the entering/leaving decision
 *     made per sub-edge instead of per intersection point, which is what
 *     makes the degenerate contacts above well defined.
 *  4. The chosen directed edges are linked into loops; where several leave
 *     one node (pieces touching at a point) the most counter-clockwise turn is
 *     taken, which keeps each piece on its own.  Straight-through nodes are
 *     dropped and zero-area loops discarded.
 * Formats: points Q16.16 within FXR_CLIP2D_LIMIT (2^29 raw); doubled
 * coordinates < 2^30; all predicates are exact int64 products < 2^62.
 * Intersection points are rounded to Q16.16 once: 0.5 LSB per axis plus
 * 2^-29 of the edge length (fxr_clip_lerp), under 0.01 LSB for edges
 * shorter than 64 units.
 */
#include "clip_internal.h"

static int add_node(fxr_wa_work *w, fxr_q16 x, fxr_q16 y)
{
    for (int i = 0; i < w->nnodes; i++)
        if (w->node[i].x == x && w->node[i].y == y) return i;
    if (w->nnodes >= FXR_WA_MAX_NODES) return FXR_CLIP_ECAPACITY;
    w->node[w->nnodes].x = x;
    w->node[w->nnodes].y = y;
    return w->nnodes++;
}

/* Record node nd as lying inside edge e of polygon p (not at its ends). */
static int add_split(fxr_wa_work *w, int p, int e, int nd)
{
    int n = w->npoly[p];
    if (nd == w->vnode[p][e] || nd == w->vnode[p][(e + 1) % n]) return 0;
    int code = p * FXR_WA_MAX_VERTS + e;
    for (int i = 0; i < w->nsplit; i++)
        if (w->split_edge[i] == code && w->split_node[i] == nd) return 0;
    if (w->nsplit >= FXR_WA_MAX_NODES) return FXR_CLIP_ECAPACITY;
    const fxr_pt2 *a = &w->poly[p][e], *b = &w->poly[p][(e + 1) % n];
    /* Position along the edge: (node - a) . (b - a), exact. */
    w->split_key[w->nsplit] = ((int64_t)w->node[nd].x - a->x) * ((int64_t)b->x - a->x) +
                              ((int64_t)w->node[nd].y - a->y) * ((int64_t)b->y - a->y);
    w->split_edge[w->nsplit] = (int16_t)code;
    w->split_node[w->nsplit] = (int16_t)nd;
    w->nsplit++;
    return 0;
}

/* 0 < (q - a).(b - a) < |b - a|^2 for q on the line a-b: strictly inside. */
static bool strictly_within(const fxr_pt2 *a, const fxr_pt2 *b, const fxr_pt2 *q)
{
    int64_t dx = (int64_t)b->x - a->x, dy = (int64_t)b->y - a->y;
    int64_t t = ((int64_t)q->x - a->x) * dx + ((int64_t)q->y - a->y) * dy;
    return t > 0 && t < dx * dx + dy * dy;
}

static int intersect_edges(fxr_wa_work *w, int i, int j)
{
    int na = w->npoly[0], nb = w->npoly[1];
    const fxr_pt2 *p = &w->poly[0][i], *p2 = &w->poly[0][(i + 1) % na];
    const fxr_pt2 *q = &w->poly[1][j], *q2 = &w->poly[1][(j + 1) % nb];
    int64_t rx = (int64_t)p2->x - p->x, ry = (int64_t)p2->y - p->y;
    int64_t sx = (int64_t)q2->x - q->x, sy = (int64_t)q2->y - q->y;
    int64_t qpx = (int64_t)q->x - p->x, qpy = (int64_t)q->y - p->y;
    int64_t d = rx * sy - ry * sx;
    int rc;
    if (d != 0) {
        /* p + t r = q + u s with t = (qp x s)/d, u = (qp x r)/d. */
        int64_t tn = qpx * sy - qpy * sx, un = qpx * ry - qpy * rx;
        if (d < 0) { d = -d; tn = -tn; un = -un; }
        if (tn < 0 || tn > d || un < 0 || un > d) return 0;
        int nd;
        /* Ends are taken exactly: a vertex on an edge stays that vertex. */
        if (tn == 0) nd = w->vnode[0][i];
        else if (tn == d) nd = w->vnode[0][(i + 1) % na];
        else if (un == 0) nd = w->vnode[1][j];
        else if (un == d) nd = w->vnode[1][(j + 1) % nb];
        else {
            nd = add_node(w, (fxr_q16)fxr_clip_lerp(p->x, p2->x, tn, d), (fxr_q16)fxr_clip_lerp(p->y, p2->y, tn, d));
            if (nd < 0) return nd;
        }
        if ((rc = add_split(w, 0, i, nd)) < 0) return rc;
        return add_split(w, 1, j, nd);
    }
    if (qpx * ry - qpy * rx != 0) return 0;   /* parallel, not collinear */
    /* Collinear: each polygon's edge gets the other's ends lying inside it. */
    if (strictly_within(p, p2, q) && (rc = add_split(w, 0, i, w->vnode[1][j])) < 0) return rc;
    if (strictly_within(p, p2, q2) && (rc = add_split(w, 0, i, w->vnode[1][(j + 1) % nb])) < 0) return rc;
    if (strictly_within(q, q2, p) && (rc = add_split(w, 1, j, w->vnode[0][i])) < 0) return rc;
    if (strictly_within(q, q2, p2) && (rc = add_split(w, 1, j, w->vnode[0][(i + 1) % na])) < 0) return rc;
    return 0;
}

static int build_ring(fxr_wa_work *w, int p)
{
    int n = w->npoly[p], m = 0;
    for (int e = 0; e < n; e++) {
        if (m >= FXR_WA_MAX_NODES) return FXR_CLIP_ECAPACITY;
        w->ring[p][m++] = w->vnode[p][e];
        int code = p * FXR_WA_MAX_VERTS + e;
        int64_t last = 0;
        int last_node = -1;
        /* Insert this edge's splits in order of key (selection: few per edge). */
        for (;;) {
            int best = -1;
            for (int i = 0; i < w->nsplit; i++) {
                if (w->split_edge[i] != code) continue;
                int64_t k = w->split_key[i];
                if (last_node >= 0 && (k < last || (k == last && w->split_node[i] <= last_node))) continue;
                if (best < 0 || k < w->split_key[best] || (k == w->split_key[best] && w->split_node[i] < w->split_node[best]))
                    best = i;
            }
            if (best < 0) break;
            last = w->split_key[best];
            last_node = w->split_node[best];
            if (m >= FXR_WA_MAX_NODES) return FXR_CLIP_ECAPACITY;
            w->ring[p][m++] = (int16_t)last_node;
        }
    }
    w->nring[p] = m;
    return 0;
}

enum { OUTSIDE = 0, INSIDE = 1, ON_SAME = 2, ON_OPPOSITE = 3 };

/* Where the midpoint of sub-edge u->v lies relative to polygon p, exactly:
   everything in doubled coordinates (2 x, no rounding). */
static int classify(const fxr_wa_work *w, int p, const fxr_pt2 *u, const fxr_pt2 *v)
{
    int64_t mx = (int64_t)u->x + v->x, my = (int64_t)u->y + v->y;
    int64_t dx = (int64_t)v->x - u->x, dy = (int64_t)v->y - u->y;
    int n = w->npoly[p], inside = 0;
    for (int i = 0; i < n; i++) {
        const fxr_pt2 *a = &w->poly[p][i], *b = &w->poly[p][(i + 1) % n];
        int64_t ax = 2 * (int64_t)a->x, ay = 2 * (int64_t)a->y, bx = 2 * (int64_t)b->x, by = 2 * (int64_t)b->y;
        int64_t ex = bx - ax, ey = by - ay;
        int64_t cr = ex * (my - ay) - ey * (mx - ax);
        if (cr == 0 && (mx - ax) * (mx - bx) <= 0 && (my - ay) * (my - by) <= 0)
            return ex * dx + ey * dy > 0 ? ON_SAME : ON_OPPOSITE;
        if ((ay > my) != (by > my)) {
            /* The edge crosses the horizontal through m; count it when the
               crossing is to the right of m. */
            if (by > ay ? cr > 0 : cr < 0) inside ^= 1;
        }
    }
    return inside ? INSIDE : OUTSIDE;
}

/* Rank of turn from direction (ix,iy) to (ox,oy): higher = more
   counter-clockwise; going straight back ranks lowest. */
static int turn_half(int64_t ix, int64_t iy, int64_t ox, int64_t oy)
{
    int64_t cr = ix * oy - iy * ox, dt = ix * ox + iy * oy;
    if (cr == 0) return dt > 0 ? 2 : 0;
    return cr > 0 ? 3 : 1;
}

static bool more_ccw(const fxr_wa_work *w, int from, int cand, int best)
{
    const fxr_pt2 *f = &w->node[w->sel_from[from]], *t = &w->node[w->sel_to[from]];
    int64_t ix = (int64_t)t->x - f->x, iy = (int64_t)t->y - f->y;
    const fxr_pt2 *c = &w->node[w->sel_to[cand]], *b = &w->node[w->sel_to[best]];
    int64_t cx = (int64_t)c->x - t->x, cy = (int64_t)c->y - t->y;
    int64_t bx = (int64_t)b->x - t->x, by = (int64_t)b->y - t->y;
    int hc = turn_half(ix, iy, cx, cy), hb = turn_half(ix, iy, bx, by);
    if (hc != hb) return hc > hb;
    return bx * cy - by * cx > 0;   /* same half-plane: c is anticlockwise of b */
}

static int load_poly(fxr_wa_work *w, int p, const fxr_pt2 *v, int n)
{
    if (n < 3 || n > FXR_WA_MAX_VERTS) return FXR_CLIP_EBADINPUT;
    int m = 0;
    for (int i = 0; i < n; i++) {
        if (!fxr_clip_pt_ok(&v[i])) return FXR_CLIP_EBADINPUT;
        /* drop repeated consecutive vertices (zero-length edges) */
        if (m > 0 && w->poly[p][m - 1].x == v[i].x && w->poly[p][m - 1].y == v[i].y) continue;
        w->poly[p][m].x = v[i].x; w->poly[p][m].y = v[i].y;
        m++;
    }
    if (m > 1 && w->poly[p][m - 1].x == w->poly[p][0].x && w->poly[p][m - 1].y == w->poly[p][0].y) m--;
    if (m < 3) return FXR_CLIP_EBADINPUT;
    int64_t area = fxr_poly_area2_q16(w->poly[p], m);
    if (area == 0) return FXR_CLIP_EBADINPUT;
    if (area < 0)
        for (int i = 0, j = m - 1; i < j; i++, j--) {
            fxr_q16 tx = w->poly[p][i].x, ty = w->poly[p][i].y;
            w->poly[p][i].x = w->poly[p][j].x; w->poly[p][i].y = w->poly[p][j].y;
            w->poly[p][j].x = tx; w->poly[p][j].y = ty;
        }
    w->npoly[p] = m;
    return 0;
}

int fxr_clip_weiler_atherton(fxr_wa_work *w, const fxr_pt2 *a, int na, const fxr_pt2 *b, int nb,
                             fxr_pt2 *out, int out_cap, int *piece_len, int piece_cap)
{
    int rc;
    if (out_cap < 0 || piece_cap < 0) return FXR_CLIP_EBADINPUT;
    if ((rc = load_poly(w, 0, a, na)) < 0 || (rc = load_poly(w, 1, b, nb)) < 0) return rc;
    w->nnodes = 0;
    w->nsplit = 0;
    w->nsel = 0;
    for (int p = 0; p < 2; p++)
        for (int i = 0; i < w->npoly[p]; i++) {
            int nd = add_node(w, w->poly[p][i].x, w->poly[p][i].y);
            if (nd < 0) return nd;
            w->vnode[p][i] = (int16_t)nd;
        }
    for (int i = 0; i < w->npoly[0]; i++)
        for (int j = 0; j < w->npoly[1]; j++)
            if ((rc = intersect_edges(w, i, j)) < 0) return rc;
    if ((rc = build_ring(w, 0)) < 0 || (rc = build_ring(w, 1)) < 0) return rc;

    /* Choose the boundary sub-edges of the intersection. */
    for (int p = 0; p < 2; p++) {
        int m = w->nring[p];
        for (int k = 0; k < m; k++) {
            int u = w->ring[p][k], v = w->ring[p][(k + 1) % m];
            if (u == v) continue;
            int c = classify(w, 1 - p, &w->node[u], &w->node[v]);
            if (c == INSIDE || (p == 0 && c == ON_SAME)) {
                if (w->nsel >= 2 * FXR_WA_MAX_NODES) return FXR_CLIP_ECAPACITY;
                w->sel_from[w->nsel] = (int16_t)u;
                w->sel_to[w->nsel] = (int16_t)v;
                w->sel_used[w->nsel] = 0;
                w->nsel++;
            }
        }
    }

    /* Link them into loops. */
    int pieces = 0, nout = 0;
    for (int e0 = 0; e0 < w->nsel; e0++) {
        if (w->sel_used[e0]) continue;
        int start = w->sel_from[e0], cur = e0, first = nout, steps = 0;
        w->sel_used[e0] = 1;
        for (;;) {
            if (nout >= out_cap) return FXR_CLIP_ECAPACITY;
            out[nout].x = w->node[w->sel_from[cur]].x;
            out[nout].y = w->node[w->sel_from[cur]].y;
            nout++;
            int at = w->sel_to[cur];
            if (at == start) break;
            int best = -1;
            for (int e = 0; e < w->nsel; e++)
                if (!w->sel_used[e] && w->sel_from[e] == at && (best < 0 || more_ccw(w, cur, e, best)))
                    best = e;
            if (best < 0 || ++steps > w->nsel) return FXR_CLIP_ETOPOLOGY;
            w->sel_used[best] = 1;
            cur = best;
        }
        /* Drop straight-through vertices (inserted nodes on straight runs). */
        int len = nout - first;
        for (int changed = 1; changed && len >= 3;) {
            changed = 0;
            for (int i = 0; i < len && len >= 3; i++) {
                fxr_pt2 *pa = &out[first + (i + len - 1) % len], *pb = &out[first + i], *pc = &out[first + (i + 1) % len];
                int64_t cr = fxr_clip_orient(pa, pb, pc);
                int64_t dt = ((int64_t)pb->x - pa->x) * ((int64_t)pc->x - pb->x) + ((int64_t)pb->y - pa->y) * ((int64_t)pc->y - pb->y);
                if (cr == 0 && dt >= 0) {
                    for (int j = i; j + 1 < len; j++) { out[first + j].x = out[first + j + 1].x; out[first + j].y = out[first + j + 1].y; }
                    len--;
                    changed = 1;
                }
            }
        }
        if (len < 3 || fxr_poly_area2_q16(&out[first], len) <= 0) {
            nout = first;          /* zero-area loop (touching contact) */
            continue;
        }
        if (pieces >= piece_cap) return FXR_CLIP_ECAPACITY;
        piece_len[pieces++] = len;
        nout = first + len;
    }
    return pieces;
}
