/* fxr clipping: outcodes, Cohen-Sutherland, Cyrus-Beck, Sutherland-Hodgman
 * (2D and homogeneous clip space), Weiler-Atherton, and clipping to a
 * non-rectangular visible region (round panels).  docs/clipping.md explains
 * each algorithm, its termination argument and its measured error.
 *
 * Conventions:
 *   - 2D points are fxr_pt2 in Q16.16.  Every 2D clipper accepts coordinates
 *     with |x|, |y| <= FXR_CLIP2D_LIMIT (8192.0) and returns FXR_CLIP_EBADINPUT
 *     otherwise: with that limit (2^29 raw) every edge vector fits 30 bits,
 *     every cross product 61 bits, the doubled coordinates of the
 *     Weiler-Atherton midpoint test 31 bits: no intermediate can overflow
 *     (host_tests/test_clip_limits.c runs the limits under UBSan).
 *   - Regions are closed: a point on an edge is inside.  A segment that only
 *     touches a region is accepted as a zero-length segment (both ends equal).
 *   - Every output array comes with its capacity; nothing is allocated.
 *     Errors are negative return values (FXR_CLIP_E*), never silent truncation.
 *   - Homogeneous clipping (fxr_clip_triangle, fxr_clip_line_homog) works on
 *     clip coordinates in Q16.16 before the perspective divide.
 */
#ifndef FXR_CLIP_H
#define FXR_CLIP_H

#include <stddef.h>
#include "fxr/transform.h"

/** Attributes carried through homogeneous clipping per vertex (colour,
    normal, eye position, 1/w, ...), int32 in any fixed-point format (they are
    interpolated linearly, rounded to nearest).  Values 1..64.  Default 9: what
    fxr_render carries at most (FXR_MAX_VARYINGS; render.c stops the build
    when it is smaller).  Each costs 4 bytes per clip vertex: about 100
    bytes of stack in fxr_clip_triangle. */
#ifndef FXR_CLIP_MAX_ATTR
#define FXR_CLIP_MAX_ATTR 9
#endif
#if FXR_CLIP_MAX_ATTR < 1 || FXR_CLIP_MAX_ATTR > 64
#error "FXR_CLIP_MAX_ATTR must be 1..64"
#endif

/* Largest polygon fxr_clip_triangle returns: a triangle cut by the 7 planes
   (4 guard-band planes, near, far, and w >= FXR_CLIP_W_MIN) is the
   intersection of a triangle with 7 half-planes of its own plane, which has
   at most 3 + 7 = 10 edges. */
#define FXR_CLIP_MAX_VERTS 10

/* Smallest w (raw Q16.16 units) a vertex may have after homogeneous
   clipping: every output vertex has w >= FXR_CLIP_W_MIN, so the perspective
   divide never sees w <= 0. */
#define FXR_CLIP_W_MIN 1

/* Extra outcode bit beside FXR_CLIP_LEFT..FXR_CLIP_FAR (transform.h):
   w < FXR_CLIP_W_MIN.  Set by fxr_clip_outcode_guard together with the bits
   of the other planes the vertex violates. */
#define FXR_CLIP_WMIN 64u
#define FXR_CLIP_ALL_PLANES 127u

/* Error returns (negative). */
#define FXR_CLIP_EBADINPUT  (-1)  /* coordinate out of range, bad count, not convex */
#define FXR_CLIP_ECAPACITY  (-2)  /* an output or workspace array is too small */
#define FXR_CLIP_ETOPOLOGY  (-3)  /* Weiler-Atherton could not close a boundary loop */
#define FXR_CLIP_EITER      (-4)  /* Cohen-Sutherland iteration bound hit (never happens; tested) */

#define FXR_CLIP2D_LIMIT ((fxr_q16)(8192 * 65536))

typedef struct { fxr_q16 x, y; } fxr_pt2;   /* Q16.16 */

/* ------------------------------------------------------------------ */
/* Homogeneous clip space (the render pipeline's entry points).        */

/** Per-vertex data carried through clipping: clip-space position (Q16.16)
    and nattr attributes. */
typedef struct { fxr_vec4 pos; int32_t attr[FXR_CLIP_MAX_ATTR]; } fxr_clip_vert;

/** Outcode against the guard band for x/y (|x|,|y| <= FXR_GUARD_BAND*w) and
    exact z in [-w, w]; FXR_CLIP_WMIN when w < FXR_CLIP_W_MIN (a vertex with
    w <= 0 always has FXR_CLIP_WMIN set, plus whatever else it violates). */
unsigned fxr_clip_outcode_guard(const fxr_vec4 *c);

/** Sutherland-Hodgman in homogeneous clip space.  Clips triangle v0 v1 v2
    against the planes in `planes` (FXR_CLIP_* bits; pass the OR of the three
    guard outcodes) together with the planes the vertices' own guard outcodes
    name (so a mask that is too small cannot break the postcondition), in the
    order w, near, far, left, right, bottom, top.  Interpolates pos and the
    first nattr attributes linearly in clip space at each cut.
    Returns the vertex count of the convex polygon written to out (room for
    FXR_CLIP_MAX_VERTS): 0 when fully clipped or when fewer than 3 vertices
    remain (zero area); FXR_CLIP_EBADINPUT when nattr is outside
    0..FXR_CLIP_MAX_ATTR.  Postcondition: every output vertex has w >=
    FXR_CLIP_W_MIN, |x|,|y| <= FXR_GUARD_BAND*w and |z| <= w (so
    fxr_project() accepts it); the winding of the input is preserved.
    out must not overlap v0, v1, v2; attributes beyond nattr are not written. */
int fxr_clip_triangle(fxr_clip_vert *out, const fxr_clip_vert *v0, const fxr_clip_vert *v1,
                      const fxr_clip_vert *v2, int nattr, unsigned planes);

/** Line segment a-b in homogeneous space (Liang-Barsky form of Cyrus-Beck
    against the same 7 planes as fxr_clip_triangle: guard band, near, far,
    w >= FXR_CLIP_W_MIN).  Clips in place, interpolating the first nattr
    attributes; returns false when fully outside (or nattr is out of range).
    On true both ends satisfy the fxr_clip_triangle postcondition. */
bool fxr_clip_line_homog(fxr_clip_vert *a, fxr_clip_vert *b, int nattr);

/* ------------------------------------------------------------------ */
/* 2D: Cohen-Sutherland (line vs axis-aligned rectangle).              */

/* The notes' outcode bits. */
#define FXR_CS_LEFT   8u
#define FXR_CS_TOP    4u
#define FXR_CS_RIGHT  2u
#define FXR_CS_BOTTOM 1u

typedef struct { fxr_q16 left, bottom, right, top; } fxr_rect;  /* Q16.16, left <= right, bottom <= top */

/* Clip steps are bounded: each one moves an endpoint onto one rectangle
   edge and the segment never leaves that edge's inner half-plane again
   (docs/clipping.md), so at most 4 steps happen. */
#define FXR_CS_MAX_STEPS 4

/** One clip step, for tracing the algorithm (tests, docs). */
typedef struct {
    unsigned code_p, code_q;  /* outcodes of both ends before the step */
    int end;                  /* 0: P was moved, 1: Q was moved */
    unsigned edge;            /* the FXR_CS_* bit clipped against */
    fxr_pt2 p, q;             /* both ends after the step */
} fxr_cs_step;

typedef struct {
    int nsteps;                         /* clip steps taken (0..FXR_CS_MAX_STEPS) */
    unsigned code_p, code_q;            /* final outcodes */
    fxr_cs_step step[FXR_CS_MAX_STEPS];
} fxr_cs_trace;

unsigned fxr_cs_outcode(const fxr_rect *r, fxr_q16 x, fxr_q16 y);

/** Clips segment p-q (in place) to the closed rectangle r.  Returns 1 when
    some part is visible (possibly a single point: p == q), 0 when rejected,
    FXR_CLIP_EBADINPUT for out-of-range input or a reversed rectangle,
    FXR_CLIP_EITER if the asserted step bound were ever exceeded.  trace may
    be NULL. */
int fxr_clip_cohen_sutherland(const fxr_rect *r, fxr_pt2 *p, fxr_pt2 *q, fxr_cs_trace *trace);

/* ------------------------------------------------------------------ */
/* 2D: convex polygons, Cyrus-Beck, Sutherland-Hodgman.                */

/** Winding of a convex polygon: +1 counter-clockwise (y up), -1 clockwise,
    0 when it is not strictly convex (collinear runs are allowed, a
    self-intersecting or reflex polygon is not), has fewer than 3 vertices,
    zero area, or a coordinate beyond FXR_CLIP2D_LIMIT. */
int fxr_convex_winding(const fxr_pt2 *poly, int n);

/* Cyrus-Beck edge decisions (trace). */
enum { FXR_CB_ENTERING = 1, FXR_CB_EXITING = 2, FXR_CB_PARALLEL_INSIDE = 3, FXR_CB_PARALLEL_OUTSIDE = 4 };

typedef struct {
    fxr_pt2 normal;       /* outward edge normal (edge vector rotated; not unit), Q16.16 */
    int64_t n_dot_c;      /* n . (B - A), Q32.32: its sign decides entering/exiting */
    int kind;             /* FXR_CB_* */
    fxr_q16 t_hit;        /* n.(E - A) / n.c, Q16.16 saturated (0 when parallel) */
    int32_t t_in, t_out;  /* running interval after this edge, Q2.30 */
} fxr_cb_step;

typedef struct {
    int nsteps;           /* edges examined (the loop stops early on rejection) */
    int cap;              /* capacity of step[] set by the caller */
    fxr_cb_step *step;    /* caller's array (may be NULL with cap 0) */
    int32_t t_in, t_out;  /* final interval, Q2.30 (1.0 = 1 << 30) */
} fxr_cb_trace;

#define FXR_T30_ONE ((int32_t)1 << 30)

/** Cyrus-Beck: clips segment a-b (in place) to the closed convex polygon
    poly (either winding: it is derived, and the outward normals with it).
    Returns 1 visible (possibly one point), 0 rejected, FXR_CLIP_EBADINPUT
    when poly is not convex (fxr_convex_winding == 0) or a coordinate is out
    of range.  trace may be NULL. */
int fxr_clip_cyrus_beck(const fxr_pt2 *poly, int n, fxr_pt2 *a, fxr_pt2 *b, fxr_cb_trace *trace);

/** Sutherland-Hodgman: subject polygon subj[0..ns) (any shape; a concave
    subject may give a polygon with zero-width bridges, see docs) against the
    convex polygon clip[0..nc) (either winding).  scratch has room for cap
    points like out.  Returns the output count (0 when nothing or less than
    3 vertices remain), FXR_CLIP_ECAPACITY when cap is too small (the bound
    is ns + nc for a convex subject, 2*ns worst case per pass), or
    FXR_CLIP_EBADINPUT.  The output keeps the subject's winding. */
int fxr_clip_sutherland_hodgman(fxr_pt2 *out, fxr_pt2 *scratch, int cap, const fxr_pt2 *subj, int ns,
                                const fxr_pt2 *clip, int nc);

/** Twice the signed area of a polygon (positive counter-clockwise), in
    Q32.32 scaled down by 2^16, i.e. Q16.16 square units times 2: exact to
    n * 2^-16 square units.  Coordinates within FXR_CLIP2D_LIMIT. */
int64_t fxr_poly_area2_q16(const fxr_pt2 *poly, int n);

/* ------------------------------------------------------------------ */
/* 2D: Weiler-Atherton (polygon vs polygon, both may be concave).      */

/** Workspace limits (caller-owned memory, no heap).  Values >= 3 / >= 16. */
#ifndef FXR_WA_MAX_VERTS
#define FXR_WA_MAX_VERTS 32      /* vertices per input polygon */
#endif
#ifndef FXR_WA_MAX_NODES
#define FXR_WA_MAX_NODES 256     /* distinct vertices + intersection points */
#endif
#if FXR_WA_MAX_VERTS < 3 || FXR_WA_MAX_NODES < 16 || FXR_WA_MAX_NODES > 32767
#error "FXR_WA_MAX_VERTS must be >= 3 and FXR_WA_MAX_NODES 16..32767"
#endif

typedef struct {
    fxr_pt2 node[FXR_WA_MAX_NODES];
    int nnodes;
    /* each polygon's boundary after inserting the intersection nodes */
    int16_t ring[2][FXR_WA_MAX_NODES];
    int nring[2];
    /* per-edge split list while building (node, sort key along the edge) */
    int16_t split_node[FXR_WA_MAX_NODES];
    int16_t split_edge[FXR_WA_MAX_NODES];
    int64_t split_key[FXR_WA_MAX_NODES];
    int nsplit;
    /* the chosen directed boundary edges of the intersection */
    int16_t sel_from[2 * FXR_WA_MAX_NODES], sel_to[2 * FXR_WA_MAX_NODES];
    uint8_t sel_used[2 * FXR_WA_MAX_NODES];
    int nsel;
    fxr_pt2 poly[2][FXR_WA_MAX_VERTS];   /* inputs, both made counter-clockwise */
    int16_t vnode[2][FXR_WA_MAX_VERTS];  /* node of each input vertex */
    int npoly[2];
} fxr_wa_work;

/** Intersection of polygons a[0..na) and b[0..nb) (simple, either winding,
    concave allowed) as one or more counter-clockwise polygons: the vertices
    of all pieces go to out[0..out_cap) one after another, piece k having
    piece_len[k] vertices (piece_cap entries).  Returns the number of pieces
    (0: the interiors do not overlap), or FXR_CLIP_EBADINPUT,
    FXR_CLIP_ECAPACITY, FXR_CLIP_ETOPOLOGY.  Degenerate contacts (shared
    vertices, a vertex on an edge, collinear overlapping edges) are handled
    exactly as docs/clipping.md describes: pieces of zero area (a shared
    point or edge) are not output. */
int fxr_clip_weiler_atherton(fxr_wa_work *w, const fxr_pt2 *a, int na, const fxr_pt2 *b, int nb,
                             fxr_pt2 *out, int out_cap, int *piece_len, int piece_cap);

/* ------------------------------------------------------------------ */
/* Non-rectangular visible region (round panels, masks).               */

#ifndef FXR_REGION_MAX_EDGES
#define FXR_REGION_MAX_EDGES 64   /* Values 3..1024 */
#endif
#if FXR_REGION_MAX_EDGES < 3 || FXR_REGION_MAX_EDGES > 1024
#error "FXR_REGION_MAX_EDGES must be 3..1024"
#endif

/** A convex visible region in window coordinates (Q16.16 pixels, y down as
    the framebuffer), stored counter-clockwise in the y-up sense with its
    bounding box for a cheap first test. */
typedef struct {
    fxr_pt2 v[FXR_REGION_MAX_EDGES];
    int n;
    fxr_q16 xmin, ymin, xmax, ymax;
} fxr_region;

/** Region from a convex polygon (either winding).  False (region emptied)
    when it is not convex, too large or out of range. */
bool fxr_region_init(fxr_region *r, const fxr_pt2 *poly, int n);

/** Region of a round panel: the regular nsides-gon circumscribed about the
    circle of centre (cx, cy) and radius rad (Q16.16 pixels), so every pixel
    of the glass is inside it (the polygon's extra area is measured in the
    tests).  nsides 3..FXR_REGION_MAX_EDGES. */
bool fxr_region_round(fxr_region *r, fxr_q16 cx, fxr_q16 cy, fxr_q16 rad, int nsides);

enum { FXR_REGION_OUTSIDE = 0, FXR_REGION_INSIDE = 1, FXR_REGION_CROSSING = 2 };

/** Classifies a screen-space polygon (e.g. a projected triangle, n >= 1)
    against the region: FXR_REGION_OUTSIDE when all its vertices lie outside
    one edge of the region (nothing of it can be visible: skip it),
    FXR_REGION_INSIDE when every vertex is inside (draw unclipped), else
    FXR_REGION_CROSSING (clip it with fxr_region_clip_poly, or scissor).
    Conservative: OUTSIDE is only returned for truly invisible geometry. */
int fxr_region_classify(const fxr_region *r, const fxr_pt2 *pts, int n);

/** The same for projected vertices as fxr_project() writes them (window
    subpixels, converted exactly: x << (16 - FXR_SUBPIXEL_BITS)), for the
    render pipeline's per-triangle test.  A vertex beyond FXR_CLIP2D_LIMIT
    pixels (possible inside a wide guard band) gives FXR_REGION_CROSSING
    unless the bounding box already rejects: never a wrong OUTSIDE. */
int fxr_region_classify_window(const fxr_region *r, const fxr_window *v, int n);

/** Sutherland-Hodgman of a screen-space polygon against the region. */
int fxr_region_clip_poly(const fxr_region *r, fxr_pt2 *out, fxr_pt2 *scratch, int cap, const fxr_pt2 *subj, int n);

/** Cyrus-Beck of a screen-space segment against the region (in place). */
int fxr_region_clip_line(const fxr_region *r, fxr_pt2 *a, fxr_pt2 *b);

#endif /* FXR_CLIP_H */
