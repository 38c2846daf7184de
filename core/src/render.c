/* Scene rendering: the frame and band loop around the vertex stage
 * (vertex.c) and the rasterizers (raster_fast.c, raster_tri.c).
 *
 * Memory modes, chosen from the scratch the caller gives (fxr/render.h):
 *   binned   every object's vertex records + object set-ups + one link per
 *            triangle: vertices are transformed once per frame, each
 *            triangle is rejected, culled and lit once per frame and linked
 *            into the band where it starts; a band draws only its own list
 *            (plus the triangles carried over from the band above), in
 *            submission order.
 *   frame    the same without the links: every band walks every triangle
 *            of the objects that reach it, rejecting by y before any set-up.
 *   object   room for the largest object's records: per band, per object.
 *   cache    less: a direct-mapped vertex cache (any size, even none).
 * The pixels are the same in every mode and for every band height: a
 * triangle's set-up and coverage depend only on its vertices.
 */
#include "fxr/render.h"
#include "fxr/clip.h"
#include "vertex.h"
#include "raster_internal.h"
#include "tex_internal.h"

/* the memory modes compiled in (FXR_RENDER_MODES) */
#define HAS_MODE(m) (((FXR_RENDER_MODES) & (m)) != 0)
#define HAS_FULL_MODE (HAS_MODE(FXR_RENDER_BINNED) || HAS_MODE(FXR_RENDER_FRAME))
#define HAS_BAND_MODE (HAS_MODE(FXR_RENDER_FRAME) || HAS_MODE(FXR_RENDER_OBJECT) || HAS_MODE(FXR_RENDER_CACHE))
/* What check_scene's refusals let the compiler fold: an object is filled
   when lines and points are compiled out; the general path has 3 varyings
   (colours) without per-pixel shading */
#define IS_FILL(o) (!FXR_ENABLE_LINES || (o)->mode == FXR_MODE_FILL)
#define NVARY3(d) (!FXR_ENABLE_PERPIXEL || (d)->nvary == 3)

#if FXR_CLIP_MAX_ATTR < FXR_MAX_VARYINGS
#error "FXR_CLIP_MAX_ATTR must be >= FXR_MAX_VARYINGS (render.c carries up to that many attributes through clipping)"
#endif
#if FXR_ENABLE_PERPIXEL && FXR_MAX_VARYINGS < (FXR_ENABLE_VERTEX_COLORS ? 9 : 6)
#error "per-pixel lighting needs FXR_MAX_VARYINGS >= 6 (9 with FXR_ENABLE_VERTEX_COLORS)"
#endif

uint32_t fxr_render_scratch_size(uint32_t max_verts)
{
    return max_verts * (uint32_t)sizeof(vrec_max) + 8u;
}

/* ---- scratch layout ------------------------------------------------- */

#define ALIGN8(n) (((n) + 7u) & ~(uint32_t)7u)

static uint32_t obj_rec_bytes(const fxr_object *o)
{
    return fxr_vtx_rec_bytes(o);
}

typedef struct {
    uint32_t recs, preps, tables, links;   /* byte counts of each part */
} layout;

static void scene_layout(layout *L, const fxr_scene *s, int32_t rows)
{
    uint32_t recs = 0, ntris = 0;
    for (uint32_t i = 0; i < s->nobjects; i++) {
        recs += ALIGN8(s->objects[i].mesh->nverts * obj_rec_bytes(&s->objects[i]));
        ntris += s->objects[i].mesh->ntris;
    }
    uint32_t nb = rows > 0 ? (uint32_t)((s->height + rows - 1) / rows) : 1u;
    L->recs = recs;
    L->preps = ALIGN8(s->nobjects * (uint32_t)sizeof(vtx_prep));
    /* per object: record offset and first triangle id (+1 sentinel) */
    L->tables = ALIGN8((2u * s->nobjects + 1u) * 4u);
    /* per triangle: next link; per band: head and tail */
    L->links = ALIGN8(ntris * 4u + 2u * nb * 4u);
}

uint32_t fxr_render_scratch_bytes(const fxr_scene *s, int32_t band_rows)
{
    if (!s || !s->objects)
        return 0;
    layout L;
    scene_layout(&L, s, band_rows);
    return L.recs + L.preps + L.tables + L.links + 8u;
}

/* ---- colours -------------------------------------------------------- */

/* Q1.14 colour -> Q8.16 (0..255 << 16): c * 255 / 16384 * 65536 = c * 1020 */
static inline int32_t c14_to_816(fxr_q14 c) { return c * 1020; }

/* ---- per-pixel lighting callback ----------------------------------- */

typedef struct {
    const fxr_shade_prep *sp;
    int vcol;               /* varyings 6..8 carry the vertex colour (Q1.14) */
} phong_ctx;

#if FXR_ENABLE_PERPIXEL
/* Varyings: the eye-space normal (Q16.16, not unit after interpolation),
   the eye-space position (Q16.16), optionally the vertex colour. */
static void phong_frag(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b)
{
    const phong_ctx *pc = (const phong_ctx *)user;
    fxr_vec3 n, p;
    fxr_vec3q14 nu;
    fxr_rgb14 c, kad;
    n.x = v[0]; n.y = v[1]; n.z = v[2];
    p.x = v[3]; p.y = v[4]; p.z = v[5];
    fxr_vec3_normalize_q14(&nu, &n);
    const fxr_rgb14 *kp = NULL;
    if (FXR_ENABLE_VERTEX_COLORS && pc->vcol) {
        kad.r = v[6]; kad.g = v[7]; kad.b = v[8];
        kp = &kad;
    }
    fxr_shade_eval(pc->sp, &p, &nu, kp, &c);
    *r = (c.r * 255 + 8192) >> 14; *g = (c.g * 255 + 8192) >> 14; *b = (c.b * 255 + 8192) >> 14;
}
#else
#define phong_frag ((fxr_frag_fn)0)
#endif

/* ---- vertex sources ------------------------------------------------- */

/* Where an object's processed vertices come from in one band: `full`
   records of every vertex (slot = index), or a direct-mapped cache of
   mask + 1 slots (a power of two) filled on demand. */
typedef struct {
    uint8_t *base;
    uint32_t stride, mask;
    int full;
    const vtx_prep *P;
#if HAS_MODE(FXR_RENDER_CACHE)
    vrec_max tmp[2];        /* triangle vertices whose slots collide */
    vrec_max own[4];        /* the cache when the caller's scratch is smaller */
#endif
} vsource;

static inline vrec *rec_at(const vsource *src, uint32_t slot)
{
    return (vrec *)(void *)(src->base + (size_t)slot * src->stride);
}

#if HAS_MODE(FXR_RENDER_CACHE)
static void vsource_cache(vsource *src, uint8_t *mem, uint32_t bytes, const vtx_prep *P)
{
    src->P = P;
    src->full = 0;
    src->stride = P->rec_bytes;
    uint32_t entries = bytes / src->stride;
    src->base = mem;
    if (entries < 4) {
        src->base = (uint8_t *)(void *)src->own;
        entries = 4;
    }
    uint32_t cap = 1;
    while (cap <= entries / 2)
        cap *= 2;
    src->mask = cap - 1;
    for (uint32_t k = 0; k < cap; k++)
        rec_at(src, k)->tag = (fxr_index)~(fxr_index)0;   /* no vertex index reaches this */
}
#endif

static void process(const vtx_prep *P, uint32_t i, vrec *r)
{
    fxr_vtx_position(P, i, r);
    r->tag = (fxr_index)i;
#if FXR_ENABLE_TEXTURES
    if (P->uv_off)
        fxr_tex_vertex_uv(P->o->texture, &P->o->mesh->texcoords[2 * (size_t)i], (int32_t *)(void *)((uint8_t *)r + P->uv_off));
#endif
}

#if HAS_MODE(FXR_RENDER_CACHE)
static vrec *fetch(vsource *src, uint32_t i, const vrec *a, const vrec *b, int k)
{
    if (src->full)
        return rec_at(src, i);
    vrec *c = rec_at(src, i & src->mask);
    if ((c == a && a->tag != i) || (c == b && b->tag != i)) {
        /* the slot holds another vertex of this same triangle: keep it */
        c = (vrec *)(void *)&src->tmp[k];
        process(src->P, i, c);
        return c;
    }
    if (c->tag != i)
        process(src->P, i, c);
    return c;
}
#endif

/* ---- triangles ------------------------------------------------------- */

typedef struct {
    const fxr_scene *s;
    const fxr_framebuffer *fb;
    fxr_stats *stats;
    const vtx_prep *P;
    fxr_raster_state st;    /* for the general path, lines and points */
    fxr_fast_state fs;
    phong_ctx pc;
    int nvary;              /* general path varyings: 3 (Gouraud, flat), 6 or 9 (per-pixel) */
    int32_t band_top, band_bot;   /* band rows in subpixels */
    int err;                /* FXR_ERR_FORMAT: a triangle needed a path compiled out */
    uint32_t slow;          /* triangles drawn here, not by draw_recs' fast path */
#if FXR_ENABLE_TEXTURES
    int textured;           /* the object has a texture: its triangles go to raster_tex.c */
    fxr_tex_state ts;
#endif
} draw_ctx;

/* Options that make a frame fail when a triangle needs what they leave out */
#define RENDER_CAN_FAIL (!FXR_ENABLE_CLIP || !FXR_ENABLE_FAST_PATH || !FXR_ENABLE_GENERAL_PATH)

/* noinline: binned mode calls it from two loops */
#if HAS_MODE(FXR_RENDER_BINNED) && defined(__GNUC__)
__attribute__((noinline))
#endif
static void set_state(draw_ctx *d, const fxr_scene *s, const vtx_prep *P)
{
    const fxr_object *o = P->o;
    d->P = P;
    d->st.depth_test = s->depth_test;
    d->st.depth_write = 1;
    d->st.depth_func = s->depth_func;
    d->st.offset_on = FXR_ENABLE_OFFSET && (o->offset_factor != 0 || o->offset_units != 0);
    d->st.offset_factor = o->offset_factor;
    d->st.offset_units = o->offset_units;
    d->pc.sp = &P->sp;
    d->pc.vcol = P->vcol;
    int perpixel = FXR_ENABLE_PERPIXEL && o->shading == FXR_SHADING_PHONG;
    d->nvary = perpixel ? (P->vcol ? 9 : 6) : 3;
    d->st.nvary = d->nvary;
    d->st.frag = perpixel ? phong_frag : (fxr_frag_fn)0;
    d->st.frag_user = &d->pc;
    d->fs.depth_test = s->depth_test;
    d->fs.depth_func = s->depth_func;
    d->fs.colour = FXR_FAST_GOURAUD;
    d->fs.zoff = 0;
#if FXR_ENABLE_TEXTURES
    d->textured = o->texture != NULL;
    if (d->textured) {
        d->ts.tex = o->texture;
        d->ts.env = o->tex_env;
        d->ts.flat = (uint8_t)(o->shading == FXR_SHADING_FLAT);
        d->ts.nvary = (uint8_t)d->nvary;
        d->ts.depth_test = s->depth_test;
        d->ts.depth_func = s->depth_func;
        d->ts.offset_on = d->st.offset_on;
        d->ts.offset_factor = o->offset_factor;
        d->ts.offset_units = o->offset_units;
        d->ts.frag = d->st.frag;
        d->ts.frag_user = d->st.frag_user;
    }
#endif
}

/* Face orientation test on window-space area: true when the triangle must
   be dropped (culled or zero area). */
static int culled(const fxr_scene *s, int64_t area2)
{
    if (area2 == 0)
        return 1;
    if (s->cull == FXR_CULL_BACK)
        return area2 < 0;
    if (s->cull == FXR_CULL_FRONT)
        return area2 > 0;
    return 0;
}

/* Twice the signed window area, > 0 for CCW in GL's y-up sense (window y
   points down): 32-bit products when the triangle is small. */
static inline int64_t rec_area2(const vrec *a, const vrec *b, const vrec *c)
{
    int32_t x10 = b->x - a->x, y10 = b->y - a->y, x20 = c->x - a->x, y20 = c->y - a->y;
#if FXR_NO_MUL64
    /* no 32x32->64 multiply: 32-bit products when the triangle is small */
    uint32_t m = (uint32_t)(x10 < 0 ? -x10 : x10) | (uint32_t)(y10 < 0 ? -y10 : y10)
               | (uint32_t)(x20 < 0 ? -x20 : x20) | (uint32_t)(y20 < 0 ? -y20 : y20);
    if (m < (1u << 15))
        return -(int64_t)(x10 * y20 - x20 * y10);
#endif
    return -(fxr_smul64(x10, y20) - fxr_smul64(x20, y10));
}

static void to_rvert(fxr_rvert *r, const vrec *v)
{
    r->x = v->x; r->y = v->y; r->z14 = vrec_z14(v); r->w = v->w;
}

/* general-path varyings of a record: Gouraud colours in the channel scale
   with the half (fill: the span format shifted back) or Q8.16 (lines and
   points, whose records hold Q1.14); per-pixel: normal Q16.16, eye
   position Q16.16, vertex colour Q1.14 */
static void rec_vary(const draw_ctx *d, const vrec *v, int32_t *out)
{
    if (NVARY3(d)) {
        if (IS_FILL(d->P->o)) {
            int fmt = d->fb->format;
            for (int k = 0; k < 3; k++)
                out[k] = (int32_t)((uint32_t)v->c[k] << fxr_span_shift(fmt, k));
        } else {
            out[0] = c14_to_816((fxr_q14)v->c[0]); out[1] = c14_to_816((fxr_q14)v->c[1]); out[2] = c14_to_816((fxr_q14)v->c[2]);
        }
        return;
    }
    const vrec_pp *q = (const vrec_pp *)(const void *)v;
    out[0] = q->n[0] * 4; out[1] = q->n[1] * 4; out[2] = q->n[2] * 4;
    out[3] = q->p[0]; out[4] = q->p[1]; out[5] = q->p[2];
    if (d->nvary == 9) {
        out[6] = v->c[0]; out[7] = v->c[1]; out[8] = v->c[2];
    }
}

/* A flat colour (Q1.14) as rec_vary would give it for a record */
static void flat_vary(const draw_ctx *d, const uint16_t *c14, int32_t *out)
{
    if (IS_FILL(d->P->o)) {
        uint16_t sp[3];
        int fmt = d->fb->format;
        fxr_span_from_c14(fmt, c14[0], c14[1], c14[2], sp);
        for (int k = 0; k < 3; k++)
            out[k] = (int32_t)((uint32_t)sp[k] << fxr_span_shift(fmt, k));
    } else {
        for (int k = 0; k < 3; k++)
            out[k] = c14_to_816((fxr_q14)c14[k]);
    }
}

/* The flat colour of triangle t (GL: the provoking, last, vertex) as three
   Q1.14 values. */
static void flat_colour(const draw_ctx *d, uint32_t t, const fxr_index *idx, uint16_t *out)
{
    const vtx_prep *P = d->P;
    const fxr_mesh *m = P->o->mesh;
    fxr_vec3q14 n;
    fxr_vec3 e;
    fxr_rgb14 col, kad;
    if (!FXR_ENABLE_FACE_CROSS || m->face_normals || m->face_normals16) {
        fxr_vec3q14 fnm;
        fxr_mesh_face_normal(m, t, &fnm);
        fxr_vtx_normal(P, &fnm, &n);
    } else {
#if FXR_ENABLE_FACE_CROSS
        /* cross product in eye space: no normal matrix needed */
        fxr_vec3 p0, p1, p2, e1, e2, cr;
        fxr_vtx_eye(P, idx[0], &p0);
        fxr_vtx_eye(P, idx[1], &p1);
        fxr_vtx_eye(P, idx[2], &p2);
        fxr_vec3_sub(&e1, &p1, &p0);
        fxr_vec3_sub(&e2, &p2, &p0);
        fxr_vec3_cross(&cr, &e1, &e2);
        fxr_vec3_normalize_q14(&n, &cr);
        d->stats->paths |= FXR_PATH_FACE_CROSS;
#endif
    }
    if (FXR_VTX_EYE_USED && P->sp.need_pos)
        fxr_vtx_eye(P, idx[2], &e);
    else
        e.x = e.y = e.z = 0;
    const fxr_rgb14 *kp = NULL;
#if FXR_ENABLE_VERTEX_COLORS
    if (P->vcol) {
        const uint8_t *vc = &m->colors[3 * (size_t)idx[2]];
        kad.r = (fxr_q14)(((uint32_t)vc[0] * 16448u + 128u) >> 8);
        kad.g = (fxr_q14)(((uint32_t)vc[1] * 16448u + 128u) >> 8);
        kad.b = (fxr_q14)(((uint32_t)vc[2] * 16448u + 128u) >> 8);
        kp = &kad;
    }
#else
    (void)kad;
#endif
    fxr_shade_eval(&P->sp, &e, &n, kp, &col);
    out[0] = (uint16_t)col.r; out[1] = (uint16_t)col.g; out[2] = (uint16_t)col.b;
}

#if FXR_ENABLE_TEXTURES
/* A record's texture coordinates (vertex.h: after the shading record). */
static inline const int32_t *rec_uv(const draw_ctx *d, const vrec *r)
{
    return (const int32_t *)(const void *)((const uint8_t *)r + d->P->uv_off);
}
#endif

/* Draws one projected triangle (already culled) in the object's mode;
   general: draw_recs has made (or ruled out) the fast path's attempt. */
static void draw_rverts(draw_ctx *d, const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, unsigned edges,
                        int general)
{
    const fxr_scene *s = d->s;
    uint32_t n = 0;
    d->stats->triangles_drawn++;
    d->slow++;
#if FXR_ENABLE_TEXTURES
    if (d->textured) {
        d->stats->pixels_drawn += fxr_tex_triangle(d->fb, s->width, s->height, &d->ts, a, b, c);
        (void)edges;
        return;
    }
#endif
    if (IS_FILL(d->P->o)) {
        unsigned paths = 0;
        if (general) {
            paths = FXR_PATH_GENERAL;
#if FXR_ENABLE_GENERAL_PATH
            n = fxr_general_triangle(d->fb, s->width, s->height, &d->st, a, b, c, NVARY3(d));
#endif
        } else {
            n = fxr_tri_draw(d->fb, s->width, s->height, &d->st, a, b, c, NVARY3(d), &paths);
        }
        d->stats->paths |= paths;
        if ((!FXR_ENABLE_GENERAL_PATH && (paths & FXR_PATH_GENERAL)) || (!FXR_ENABLE_FAST_PATH && (paths & FXR_PATH_SMALL)))
            d->err = FXR_ERR_FORMAT;          /* it needed the rasterizer compiled out */
    } else {
#if FXR_ENABLE_LINES
        int64_t off = 0;
        if (FXR_ENABLE_OFFSET && d->st.offset_on)
            off = fxr_polygon_offset_z14(a, b, c, d->st.offset_factor, d->st.offset_units);
        if (d->P->o->mode == FXR_MODE_LINE) {
            if (edges & 1u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, a, b, off);
            if (edges & 2u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, b, c, off);
            if (edges & 4u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, c, a, off);
        } else {
            if (edges & 1u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, a, off);
            if (edges & 2u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, b, off);
            if (edges & 4u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, c, off);
        }
#else
        (void)edges;
#endif
    }
    d->stats->pixels_drawn += n;
}

/* A projectable, front-facing triangle of records: the fast path when it
   can, else the general one.  flat: NULL, or the triangle's colour (Q1.14). */
static void draw_recs(draw_ctx *d, const vrec *r0, const vrec *r1, const vrec *r2, const uint16_t *flat,
                      unsigned edges)
{
    const fxr_object *o = d->P->o;
#if FXR_ENABLE_TEXTURES
    if (d->textured) {
        /* colours (or per-pixel varyings) as the general path takes them,
           then the texture coordinates */
        fxr_rvert tv[3];
        const vrec *rs[3] = { r0, r1, r2 };
        for (int k = 0; k < 3; k++) {
            to_rvert(&tv[k], rs[k]);
            if (flat)
                flat_vary(d, flat, tv[k].v);
            else
                rec_vary(d, rs[k], tv[k].v);
            tv[k].v[d->nvary] = rec_uv(d, rs[k])[0];
            tv[k].v[d->nvary + 1] = rec_uv(d, rs[k])[1];
        }
        draw_rverts(d, &tv[0], &tv[1], &tv[2], edges, 1);
        return;
    }
#endif
#if FXR_ENABLE_FAST_PATH
    if (IS_FILL(o) && NVARY3(d) && !FXR_DITHER) {
        if (flat) {
            d->fs.colour = FXR_FAST_FLAT;
            fxr_span_from_c14(d->fb->format, flat[0], flat[1], flat[2], d->fs.flat);
        } else {
            d->fs.colour = FXR_FAST_GOURAUD;
        }
        d->fs.zoff = 0;
        if (FXR_ENABLE_OFFSET && d->st.offset_on) {
            fxr_rvert a, b, c;
            to_rvert(&a, r0); to_rvert(&b, r1); to_rvert(&c, r2);
            d->fs.zoff = (int32_t)fxr_polygon_offset_z14(&a, &b, &c, d->st.offset_factor, d->st.offset_units);
        }
        int32_t n = fxr_fast_triangle(d->fb, d->s->width, d->s->height, &d->fs, r0, r1, r2);
        if (n >= 0) {
            d->stats->triangles_drawn++;
            d->stats->pixels_drawn += (uint32_t)n;
            return;                     /* FXR_PATH_SMALL: from the counts at the end of the frame */
        }
        if (n == -1)
            d->stats->paths |= FXR_PATH_SMALL;   /* declined, but not for its size */
    }
#if FXR_ENABLE_PERPIXEL
    if (o->mode == FXR_MODE_FILL && d->nvary > 3 && !d->st.offset_on) {
        fxr_phong_state ps;
        ps.depth_test = d->s->depth_test;
        ps.depth_func = d->s->depth_func;
        ps.vcol = d->P->vcol;
        ps.sp = &d->P->sp;
        int32_t n = fxr_fast_phong(d->fb, d->s->width, d->s->height, &ps, (const vrec_pp *)(const void *)r0,
                                   (const vrec_pp *)(const void *)r1, (const vrec_pp *)(const void *)r2);
        if (n >= 0) {
            d->stats->triangles_drawn++;
            d->stats->pixels_drawn += (uint32_t)n;
            return;
        }
        if (n == -1)
            d->stats->paths |= FXR_PATH_SMALL;
    }
#endif
#else
    /* no fast path: a triangle it would have taken (its attempt below the
       size limit) could get other pixels from the general path */
    if (IS_FILL(o) && ((NVARY3(d) && !FXR_DITHER) || (!NVARY3(d) && !d->st.offset_on)) &&
        fxr_fast_small(r0->x, r0->y, r1->x, r1->y, r2->x, r2->y)) {
        d->stats->paths |= FXR_PATH_SMALL;
        d->err = FXR_ERR_FORMAT;
        return;
    }
#endif
    fxr_rvert a, b, c;
    to_rvert(&a, r0); to_rvert(&b, r1); to_rvert(&c, r2);
    /* without Gouraud and per-pixel shading every object is flat
       (check_scene): flat is set */
    if (flat || !(FXR_ENABLE_GOURAUD || FXR_ENABLE_PERPIXEL)) {
        int32_t fv[3];
        flat_vary(d, flat, fv);
        for (int q = 0; q < 3; q++) a.v[q] = b.v[q] = c.v[q] = fv[q];
    } else {
        rec_vary(d, r0, a.v); rec_vary(d, r1, b.v); rec_vary(d, r2, c.v);
    }
    /* the fast path was tried above wherever fxr_tri_draw would try it */
    draw_rverts(d, &a, &b, &c, edges, 1);
}

#if FXR_ENABLE_CLIP
/* A triangle with a vertex outside the guard band, behind the eye or beyond
   near/far: Sutherland-Hodgman in clip space, then a fan.  Vertices the
   clipper passes through unchanged keep their records' window positions,
   so the triangle meets its unclipped neighbours exactly. */
static void draw_clipped(draw_ctx *d, const fxr_index *idx, const vrec **rs, const uint16_t *flat)
{
    const vtx_prep *P = d->P;
    int nv = d->nvary;
#if FXR_ENABLE_TEXTURES
    if (d->textured)
        nv += 2;        /* u, v after the colours (check_scene keeps nv <= FXR_MAX_VARYINGS) */
#endif
    fxr_clip_vert in[3], out[FXR_CLIP_MAX_VERTS];
    unsigned planes = 0;
    for (int k = 0; k < 3; k++) {
        fxr_vtx_clip(P, idx[k], &in[k].pos);
        planes |= fxr_clip_outcode_guard(&in[k].pos);
        if (flat) {
            flat_vary(d, flat, in[k].attr);
        } else {
            rec_vary(d, rs[k], in[k].attr);
        }
#if FXR_ENABLE_TEXTURES
        if (d->textured) {
            in[k].attr[d->nvary] = rec_uv(d, rs[k])[0];
            in[k].attr[d->nvary + 1] = rec_uv(d, rs[k])[1];
        }
#endif
    }
    d->stats->triangles_clipped++;
    int n = fxr_clip_triangle(out, &in[0], &in[1], &in[2], nv, planes);
    if (n < 3)
        return;
    fxr_viewport vp;
    vp.x = 0; vp.y = 0; vp.width = d->s->width; vp.height = d->s->height;
    fxr_rvert rv[FXR_CLIP_MAX_VERTS];
    for (int k = 0; k < n; k++) {
        int same = -1;
        for (int q = 0; q < 3 && same < 0; q++)
            if (!(vrec_flags(rs[q]) & VF_NOPROJ) && out[k].pos.x == in[q].pos.x && out[k].pos.y == in[q].pos.y &&
                out[k].pos.z == in[q].pos.z && out[k].pos.w == in[q].pos.w)
                same = q;
        if (same >= 0) {
            to_rvert(&rv[k], rs[same]);
        } else {
            fxr_window w;
            if (!fxr_project(&w, &out[k].pos, &vp))
                return;
            rv[k].x = w.x; rv[k].y = w.y; rv[k].z14 = w.z14; rv[k].w = out[k].pos.w;
        }
        for (int q = 0; q < nv; q++)
            rv[k].v[q] = out[k].attr[q];
    }
    int64_t area = 0;
    for (int k = 1; k + 1 < n; k++)
        area += fxr_tri_area2(&rv[0], &rv[k], &rv[k + 1]);
    if (culled(d->s, area))
        return;
    /* the clipped polygon's fan: its boundary is drawn (the edges made by
       clipping too, as GL draws a clipped polygon's boundary), the fan's
       inner diagonals are not */
    for (int k = 1; k + 1 < n; k++)
        draw_rverts(d, &rv[0], &rv[k], &rv[k + 1], (k == 1 ? 1u : 0u) | 2u | (k + 2 == n ? 4u : 0u), 0);
}
#endif

/* Lights the records the triangle needs (once: VF_LIT). */
static inline void light3(const draw_ctx *d, const fxr_index *idx, vrec *r0, vrec *r1, vrec *r2)
{
    if (!(FXR_ENABLE_GOURAUD || FXR_ENABLE_PERPIXEL) || d->P->shading == FXR_SHADING_FLAT)
        return;
    if (!(vrec_flags(r0) & VF_LIT)) fxr_vtx_light(d->P, idx[0], r0);
    if (!(vrec_flags(r1) & VF_LIT)) fxr_vtx_light(d->P, idx[1], r1);
    if (!(vrec_flags(r2) & VF_LIT)) fxr_vtx_light(d->P, idx[2], r2);
}

enum { TRI_SKIP = 0, TRI_DRAW = 1, TRI_CLIP = 2 };

/* Outcode of a record: stored for a vertex that is not projectable, from
   the window position otherwise (left, right, bottom, top; a projectable
   vertex is inside near/far). */
#if FXR_ENABLE_CLIP
static unsigned rec_outcode(const vtx_prep *P, const vrec *r)
{
    if (r->zf & VF_NOPROJ)
        return (unsigned)r->x;
    unsigned oc = 0;
    if (r->x < 0) oc |= FXR_CLIP_LEFT;
    if (r->x > P->wsub) oc |= FXR_CLIP_RIGHT;
    if (r->y > P->hsub) oc |= FXR_CLIP_BOTTOM;
    if (r->y < 0) oc |= FXR_CLIP_TOP;
    return oc;
}
#endif

/* Reject, cull (counting once per frame: count = 1) and light. */
static int classify(draw_ctx *d, const fxr_index *idx, vrec *r0, vrec *r1, vrec *r2, int count)
{
    if (!((r0->zf | r1->zf | r2->zf) & VF_NOPROJ)) {
        if (culled(d->s, rec_area2(r0, r1, r2))) {
            if (count)
                d->stats->triangles_culled++;
            return TRI_SKIP;
        }
        /* entirely beside the framebuffer: no lighting for it */
        int32_t w = d->P->wsub, h = d->P->hsub;
        if ((r0->x < 0 && r1->x < 0 && r2->x < 0) || (r0->x > w && r1->x > w && r2->x > w) ||
            (r0->y < 0 && r1->y < 0 && r2->y < 0) || (r0->y > h && r1->y > h && r2->y > h))
            return TRI_SKIP;
        light3(d, idx, r0, r1, r2);
        return TRI_DRAW;
    }
    d->stats->paths |= FXR_PATH_NOPROJ;
#if FXR_ENABLE_CLIP
    if (rec_outcode(d->P, r0) & rec_outcode(d->P, r1) & rec_outcode(d->P, r2))
        return TRI_SKIP;                               /* trivially outside */
    light3(d, idx, r0, r1, r2);
    return TRI_CLIP;
#else
    d->err = FXR_ERR_FORMAT;                           /* the clipper is compiled out */
    return TRI_SKIP;
#endif
}

static void draw_classified(draw_ctx *d, int kind, uint32_t t, const fxr_index *idx, const vrec *r0, const vrec *r1,
                            const vrec *r2)
{
    const fxr_mesh *m = d->P->o->mesh;
    unsigned edges = m->edge_flags ? m->edge_flags[t] : 7u;
    uint16_t fc[3];
    const uint16_t *flat = NULL;
    if (FXR_ENABLE_FLAT && d->P->shading == FXR_SHADING_FLAT) {
        flat_colour(d, t, idx, fc);
        flat = fc;
    }
    if (kind == TRI_DRAW) {
        draw_recs(d, r0, r1, r2, flat, edges);
    } else {
#if FXR_ENABLE_CLIP
        const vrec *rs[3] = { r0, r1, r2 };
        draw_clipped(d, idx, rs, flat);
#else
        d->err = FXR_ERR_FORMAT;
#endif
    }
}

static inline void rec_yrange(const vrec *a, const vrec *b, const vrec *c, int32_t *lo, int32_t *hi)
{
    int32_t l = a->y, h = a->y;
    if (b->y < l) l = b->y;
    if (b->y > h) h = b->y;
    if (c->y < l) l = c->y;
    if (c->y > h) h = c->y;
    *lo = l; *hi = h;
}

#if HAS_BAND_MODE
/* Every triangle of the object that reaches the band (frame, object and
   cache modes). */
static void draw_object_band(draw_ctx *d, vsource *src)
{
    const fxr_mesh *m = d->P->o->mesh;
    int first_band = d->fb->y0 == 0;
    /* one band for the whole frame: no y test */
    int whole = first_band && d->fb->height >= d->s->height;
    for (uint32_t t = 0; t < m->ntris; t++) {
        const fxr_index *idx = &m->indices[3 * t];
        vrec *r0, *r1, *r2;
        if (!HAS_MODE(FXR_RENDER_CACHE) || src->full) {
            r0 = rec_at(src, idx[0]); r1 = rec_at(src, idx[1]); r2 = rec_at(src, idx[2]);
        } else {
#if HAS_MODE(FXR_RENDER_CACHE)
            r0 = fetch(src, idx[0], NULL, NULL, 0);
            r1 = fetch(src, idx[1], r0, NULL, 0);
            r2 = fetch(src, idx[2], r0, r1, 1);
#endif
        }
        int count = first_band;
        if (!whole && !((vrec_flags(r0) | vrec_flags(r1) | vrec_flags(r2)) & VF_NOPROJ)) {
            /* skip a triangle entirely above or below the band before any
               set-up; count it once, in the first band it reaches */
            int32_t lo, hi;
            rec_yrange(r0, r1, r2, &lo, &hi);
            if (hi < d->band_top || lo > d->band_bot)
                continue;
            count = (lo >= d->band_top && lo < d->band_bot) || (first_band && lo < d->band_top);
        }
        int kind = classify(d, idx, r0, r1, r2, count);
        if (kind != TRI_SKIP)
            draw_classified(d, kind, t, idx, r0, r1, r2);
    }
}

#endif

#if HAS_MODE(FXR_RENDER_FRAME)
/* False when no triangle of the object can touch the band: every vertex is
   projectable and all lie above or all below it. */
static int object_in_band(const vsource *src, uint32_t n, const draw_ctx *d)
{
    int above = 1, below = 1;
    for (uint32_t i = 0; i < n; i++) {
        const vrec *r = rec_at(src, i);
        if (vrec_flags(r) & VF_NOPROJ)
            return 1;
        if (r->y >= d->band_top) above = 0;
        if (r->y <= d->band_bot) below = 0;
        if (!above && !below)
            return 1;
    }
    return n == 0 ? 0 : !(above || below);
}
#endif

/* ---- checks --------------------------------------------------------- */

static int exps_ok(const fxr_mesh *m)
{
    for (int a = 0; a < 3; a++)
        if (m->pos_exp[a] < -30 || m->pos_exp[a] > 30)
            return 0;
    return 1;
}

/* Every array the core will read is in a form it is built for
   (FXR_MESH_FORMS): full positions / normals / face normals, or int16. */
static int forms_ok(const fxr_mesh *m)
{
    if (!(FXR_MESH_FORMS & 1) && (m->positions || m->normals || m->face_normals))
        return 0;
    if (!(FXR_MESH_FORMS & 2) && ((!m->positions && m->positions16) || (!m->normals && m->normals16) ||
                                  (!m->face_normals && m->face_normals16)))
        return 0;
    return 1;
}

static int check_scene(const fxr_scene *s, const fxr_target *t)
{
    if (!s || !t)
        return FXR_ERR_ARG;
    const fxr_framebuffer *fb = &t->band;
    if (!fb->color || s->width <= 0 || s->height <= 0 || fb->width != s->width ||
        s->width > FXR_MAX_FB_DIM || s->height > FXR_MAX_FB_DIM ||
        fb->height <= 0 || fb->stride < fb->width * fxr_format_bpp(fb->format) || !s->lighting ||
        (s->nobjects && !s->objects))
        return FXR_ERR_ARG;
    if (fxr_format_bpp(fb->format) == 0)
        return FXR_ERR_FORMAT;
    /* rows and depth values are stored through aligned pointers */
    int bpp = fxr_format_bpp(fb->format);
    uintptr_t ca = bpp == 2 ? 1u : bpp == 4 ? 3u : 0u;
    if (((uintptr_t)fb->color & ca) || ((uintptr_t)t->color2 & ca) || ((uint32_t)fb->stride & (uint32_t)ca) ||
        ((uintptr_t)fb->depth & 1u))
        return FXR_ERR_ARG;
#if !FXR_ENABLE_DEPTH
    if (s->depth_test)
        return FXR_ERR_FORMAT;               /* built without a depth buffer */
#endif
    if (s->depth_test && !fb->depth)
        return FXR_ERR_ARG;
    if (s->depth_test && s->depth_func <= FXR_DEPTH_LEQUAL && !(((FXR_DEPTH_FUNCS) >> s->depth_func) & 1))
        return FXR_ERR_FORMAT;               /* depth function compiled out (FXR_DEPTH_FUNCS) */
    /* every light the scene uses must be compiled in (fxr_light_check) */
    const fxr_lighting *L = s->lighting;
    if (L->nlights < 0 || L->nlights > FXR_MAX_LIGHTS)
        return FXR_ERR_FORMAT;
    for (int i = 0; i < L->nlights; i++) {
        uint8_t ty = L->light[i].type;
        if ((ty == FXR_LIGHT_DIRECTIONAL && !FXR_ENABLE_DIRECTIONAL) || (ty == FXR_LIGHT_POINT && !FXR_ENABLE_POINT) ||
            (ty == FXR_LIGHT_SPOT && !FXR_ENABLE_SPOT))
            return FXR_ERR_FORMAT;
        if (ty > FXR_LIGHT_SPOT)
            return FXR_ERR_ARG;
    }
    for (uint32_t i = 0; i < s->nobjects; i++) {
        const fxr_object *o = &s->objects[i];
        if (!o->mesh || !o->material || o->shading > FXR_SHADING_PHONG || o->mode > FXR_MODE_POINT ||
            (o->mesh->ntris && !o->mesh->indices) ||
            ((o->mesh->ntris || o->mesh->nverts) && !o->mesh->positions && !o->mesh->positions16) ||
            ((FXR_MESH_FORMS & 2) && !o->mesh->positions && !exps_ok(o->mesh)))
            return FXR_ERR_ARG;
        if (!forms_ok(o->mesh))
            return FXR_ERR_FORMAT;            /* mesh form compiled out */
        if ((o->shading == FXR_SHADING_FLAT && !FXR_ENABLE_FLAT) ||
            (o->shading == FXR_SHADING_GOURAUD && !FXR_ENABLE_GOURAUD) ||
            (o->shading == FXR_SHADING_PHONG && !FXR_ENABLE_PERPIXEL))
            return FXR_ERR_FORMAT;            /* shading mode compiled out */
        /* smooth shading needs vertex normals: never fall back to flat */
        if (o->shading != FXR_SHADING_FLAT && !o->mesh->normals && !o->mesh->normals16)
            return FXR_ERR_ARG;
        if (o->colors > FXR_COLORS_VERTEX || (o->colors == FXR_COLORS_VERTEX && !o->mesh->colors))
            return FXR_ERR_ARG;
#if !FXR_ENABLE_VERTEX_COLORS
        if (o->colors == FXR_COLORS_VERTEX)
            return FXR_ERR_FORMAT;            /* built without vertex colours */
#endif
#if !FXR_ENABLE_SPECULAR
        const fxr_material *mt = o->material;
        if ((mt->specular.r | mt->specular.g | mt->specular.b) != 0 && mt->shininess)
            return FXR_ERR_FORMAT;            /* built without the specular term */
#endif
#if !FXR_ENABLE_LINES
        if (o->mode != FXR_MODE_FILL)
            return FXR_ERR_FORMAT;            /* built without lines/points */
#endif
#if !FXR_ENABLE_OFFSET
        if (o->offset_factor != 0 || o->offset_units != 0)
            return FXR_ERR_FORMAT;            /* built without polygon offset */
#endif
#if !FXR_ENABLE_FACE_CROSS
        if (o->shading == FXR_SHADING_FLAT && !o->mesh->face_normals && !o->mesh->face_normals16 && o->mesh->ntris)
            return FXR_ERR_FORMAT;            /* flat shading needs face normals in this build */
#endif
        if (o->texture) {
#if FXR_ENABLE_TEXTURES
            int te = fxr_texture_check(o->texture);
            if (te)
                return te;
            if (!o->mesh->texcoords || o->tex_env > FXR_TEX_REPLACE)
                return FXR_ERR_ARG;
            /* not implemented: textured lines and points; per-pixel
               shading with vertex colours (11 varyings) */
            if (o->mode != FXR_MODE_FILL || (o->shading == FXR_SHADING_PHONG && o->colors == FXR_COLORS_VERTEX))
                return FXR_ERR_FORMAT;
#else
            return FXR_ERR_FORMAT;            /* built without textures */
#endif
        }
    }
    if (t->scratch_bytes && !t->scratch)
        return FXR_ERR_SCRATCH;
    return FXR_OK;
}

/* ---- the frame -------------------------------------------------------- */

typedef struct {
    int mode;                   /* MODE_* */
    uint8_t *recs;              /* per object at rec_off[i] (binned, frame) */
    vtx_prep *preps;
    uint32_t *rec_off, *tri_base;
    uint32_t *next, *head, *tail;
    uint8_t *mem;               /* object / cache modes: the aligned scratch */
    uint32_t mem_bytes;
    uint32_t nb;
} frame_mem;

enum { MODE_BINNED, MODE_FRAME, MODE_OBJECT, MODE_CACHE };
#define NO_TRI 0xFFFFFFFFu

/* The first compiled-in mode the scratch holds (FXR_RENDER_MODES), or
   FXR_ERR_SCRATCH. */
static int frame_setup(frame_mem *F, const fxr_scene *s, const fxr_target *t)
{
    uintptr_t p = (uintptr_t)t->scratch;
    uint32_t bytes = t->scratch ? t->scratch_bytes : 0;
    uint32_t skip = (uint32_t)((8u - (p & 7u)) & 7u);        /* align to 8 inside the scratch */
    bytes = bytes > skip ? bytes - skip : 0;
    uint8_t *mem = t->scratch ? (uint8_t *)t->scratch + skip : NULL;
    F->recs = NULL; F->preps = NULL; F->rec_off = F->tri_base = NULL;
    F->next = F->head = F->tail = NULL;
    layout L;
    scene_layout(&L, s, t->band.height);
    F->nb = (uint32_t)((s->height + t->band.height - 1) / t->band.height);
    F->mem = mem;
    F->mem_bytes = bytes;
    uint32_t frame = L.recs + L.preps + L.tables;
    /* binned is worth its links only with more than one band (unless frame
       mode is compiled out) */
    int binned = HAS_MODE(FXR_RENDER_BINNED) && mem && bytes >= frame && bytes - frame >= L.links &&
                 (F->nb > 1 || !HAS_MODE(FXR_RENDER_FRAME));
    if (binned || (HAS_MODE(FXR_RENDER_FRAME) && mem && bytes >= frame)) {
        F->recs = mem;
        F->preps = (vtx_prep *)(void *)(mem + L.recs);
        F->rec_off = (uint32_t *)(void *)(mem + L.recs + L.preps);
        F->tri_base = F->rec_off + s->nobjects;
        uint32_t off = 0, tb = 0;
        for (uint32_t i = 0; i < s->nobjects; i++) {
            F->rec_off[i] = off;
            F->tri_base[i] = tb;
            off += ALIGN8(s->objects[i].mesh->nverts * obj_rec_bytes(&s->objects[i]));
            tb += s->objects[i].mesh->ntris;
        }
        F->tri_base[s->nobjects] = tb;
        if (binned) {
            F->mode = MODE_BINNED;
            F->next = (uint32_t *)(void *)(mem + frame);
            F->head = F->next + tb;
            F->tail = F->head + F->nb;
        } else {
            F->mode = MODE_FRAME;
        }
        return FXR_OK;
    }
    uint32_t need = 0;
    for (uint32_t i = 0; i < s->nobjects; i++) {
        uint32_t b = s->objects[i].mesh->nverts * obj_rec_bytes(&s->objects[i]);
        if (b > need) need = b;
    }
    if (HAS_MODE(FXR_RENDER_OBJECT) && mem && bytes >= need)
        F->mode = MODE_OBJECT;
    else if (HAS_MODE(FXR_RENDER_CACHE))
        F->mode = MODE_CACHE;
    else
        return FXR_ERR_SCRATCH;          /* no compiled-in mode fits this scratch */
    return FXR_OK;
}

#if HAS_FULL_MODE || HAS_MODE(FXR_RENDER_OBJECT)
static void vsource_full(vsource *src, uint8_t *base, const vtx_prep *P)
{
    src->base = base;
    src->stride = P->rec_bytes;
    src->full = 1;
    src->mask = 0;
    src->P = P;
}
#endif

#if HAS_FULL_MODE || HAS_MODE(FXR_RENDER_OBJECT)
static void position_pass(const vtx_prep *P, uint8_t *base)
{
    const fxr_mesh *m = P->o->mesh;
    uint32_t stride = P->rec_bytes;
    for (uint32_t i = 0; i < m->nverts; i++)
        process(P, i, (vrec *)(void *)(base + (size_t)i * stride));
}
#endif

/* What the per-pixel and per-scene options rule out of an object's set-up
   (FXR_SIMILARITY_ONLY, FXR_ORTHO_ONLY): FXR_ERR_FORMAT, else 0. */
static inline int prep_check(const vtx_prep *P, fxr_stats *stats)
{
    if (P->renorm)
        stats->paths |= FXR_PATH_RENORM;
    if (FXR_SIMILARITY_ONLY && P->renorm)
        return FXR_ERR_FORMAT;           /* not a rotation times a uniform scale */
    if (FXR_ORTHO_ONLY && (P->win.m[3][0] | P->win.m[3][1] | P->win.m[3][2]) != 0)
        return FXR_ERR_FORMAT;           /* w varies: a perspective camera */
    return 0;
}

#if HAS_MODE(FXR_RENDER_BINNED)
/* Binned mode, once per frame: reject, cull and light every triangle and
   link it into the list of the first band it reaches. */
static void bin_pass(frame_mem *F, draw_ctx *d, const fxr_scene *s, int32_t rows)
{
    for (uint32_t b = 0; b < F->nb; b++)
        F->head[b] = F->tail[b] = NO_TRI;
    int32_t rsub = rows * FXR_SUBPIXEL_ONE;
    for (uint32_t o = 0; o < s->nobjects; o++) {
        const vtx_prep *P = &F->preps[o];
        const fxr_mesh *m = P->o->mesh;
        vsource src;
        vsource_full(&src, F->recs + F->rec_off[o], P);
        set_state(d, s, P);
        uint32_t base = F->tri_base[o];
        for (uint32_t t = 0; t < m->ntris; t++) {
            const fxr_index *idx = &m->indices[3 * t];
            vrec *r0 = rec_at(&src, idx[0]), *r1 = rec_at(&src, idx[1]), *r2 = rec_at(&src, idx[2]);
            int kind = classify(d, idx, r0, r1, r2, 1);
            if (kind == TRI_SKIP)
                continue;
            uint32_t b0 = 0;
            if (kind == TRI_DRAW) {
                int32_t lo, hi;
                rec_yrange(r0, r1, r2, &lo, &hi);
                /* first row whose centre can be covered: (lo - HALF) / 2^S */
                int32_t j = lo < 0 ? 0 : (lo >> FXR_SUBPIXEL_BITS);
                if (hi < 0 || j >= s->height)
                    continue;
                b0 = (uint32_t)(j * FXR_SUBPIXEL_ONE / rsub);
            }
            uint32_t g = base + t;
            F->next[g] = NO_TRI;
            if (F->head[b0] == NO_TRI) F->head[b0] = g;
            else F->next[F->tail[b0]] = g;
            F->tail[b0] = g;
        }
    }
}

/* Binned mode, one band: merge the carried triangles with the band's own
   list (both in submission order), draw, and carry what goes on below. */
static uint32_t draw_binned_band(frame_mem *F, draw_ctx *d, const fxr_scene *s, unsigned nband, uint32_t carry)
{
    uint32_t a = carry, b = F->head[nband], ctail = NO_TRI;
    carry = NO_TRI;
    uint32_t o = 0;
    const vtx_prep *P = NULL;
    vsource src;
    while (a != NO_TRI || b != NO_TRI) {
        uint32_t g;
        if (b == NO_TRI || (a != NO_TRI && a < b)) { g = a; a = F->next[a]; }
        else { g = b; b = F->next[b]; }
        if (!P || g >= F->tri_base[o + 1]) {
            if (!P) o = 0;
            while (g >= F->tri_base[o + 1]) o++;
            P = &F->preps[o];
            vsource_full(&src, F->recs + F->rec_off[o], P);
            set_state(d, s, P);
        }
        uint32_t tt = g - F->tri_base[o];
        const fxr_index *idx = &P->o->mesh->indices[3 * tt];
        vrec *r0 = rec_at(&src, idx[0]), *r1 = rec_at(&src, idx[1]), *r2 = rec_at(&src, idx[2]);
        int kind = ((vrec_flags(r0) | vrec_flags(r1) | vrec_flags(r2)) & VF_NOPROJ) ? TRI_CLIP : TRI_DRAW;
        int more = 1;
        if (kind == TRI_DRAW) {
            int32_t lo, hi;
            rec_yrange(r0, r1, r2, &lo, &hi);
            more = hi > d->band_bot;
        }
        draw_classified(d, kind, tt, idx, r0, r1, r2);
        if (more && nband + 1 < F->nb) {
            F->next[g] = NO_TRI;
            if (carry == NO_TRI) carry = g;
            else F->next[ctail] = g;
            ctail = g;
        }
    }
    return carry;
}
#endif

int (fxr_render)(const fxr_scene *s, fxr_target *t, fxr_stats *stats)
{
    FXR_CONFIG_REF();
    int err = check_scene(s, t);
    if (err)
        return err;
    fxr_stats local;
    if (!stats)
        stats = &local;
    stats->triangles_in = stats->triangles_culled = stats->triangles_clipped = 0;
    stats->triangles_drawn = stats->pixels_drawn = 0;
    stats->paths = 0;
    for (uint32_t i = 0; i < s->nobjects; i++)
        stats->triangles_in += s->objects[i].mesh->ntris;

    frame_mem F;
    err = frame_setup(&F, s, t);
    if (err)
        return err;
    stats->paths |= (uint32_t)FXR_PATH_BINNED << F.mode;
    draw_ctx d;
    d.s = s;
    d.stats = stats;
    d.err = 0;
    d.slow = 0;
#if HAS_FULL_MODE
    if (F.mode == MODE_BINNED || F.mode == MODE_FRAME) {
        for (uint32_t i = 0; i < s->nobjects; i++) {
            fxr_vtx_prepare(&F.preps[i], s, &s->objects[i], t->band.format);
            if ((err = prep_check(&F.preps[i], stats)) != 0)
                return err;
            position_pass(&F.preps[i], F.recs + F.rec_off[i]);
        }
    }
#endif
    fxr_framebuffer fb;
    fb.color = t->band.color; fb.depth = t->band.depth; fb.width = t->band.width;
    fb.stride = t->band.stride; fb.format = t->band.format;
    fb.y0 = 0; fb.height = t->band.height;
    d.fb = &fb;
    int32_t rows = t->band.height;
#if HAS_MODE(FXR_RENDER_BINNED)
    if (F.mode == MODE_BINNED) {
        d.band_top = 0; d.band_bot = INT32_MAX;
        bin_pass(&F, &d, s, rows);
        if (RENDER_CAN_FAIL && d.err)
            return d.err;                /* before any band is drawn */
    }
    uint32_t carry = NO_TRI;         /* binned: triangles continuing into this band, in order */
#endif
    unsigned nband = 0;
    for (int32_t y = 0; y < s->height; y += rows, nband++) {
        fb.y0 = y;
        fb.height = s->height - y < rows ? s->height - y : rows;
        /* two-buffer mode: odd bands go to color2 while the port sends the
           previous band from the other buffer */
        fb.color = (t->color2 && (nband & 1u)) ? t->color2 : t->band.color;
        if (t->buffer_wait)
            t->buffer_wait(t->user, fb.color);
        fxr_fb_clear(&fb, s->clear_rgb, 65535);
        /* the band's rows in subpixels (a row is drawn when its centre is in) */
        d.band_top = fb.y0 * FXR_SUBPIXEL_ONE;
        d.band_bot = (fb.y0 + fb.height) * FXR_SUBPIXEL_ONE;
#if HAS_MODE(FXR_RENDER_BINNED)
        if (F.mode == MODE_BINNED)
            carry = draw_binned_band(&F, &d, s, nband, carry);
#endif
#if HAS_BAND_MODE
        if (F.mode != MODE_BINNED) {
            for (uint32_t i = 0; i < s->nobjects; i++) {
                const fxr_object *o = &s->objects[i];
                vsource src;
                const vtx_prep *P;
#if HAS_MODE(FXR_RENDER_OBJECT) || HAS_MODE(FXR_RENDER_CACHE)
                vtx_prep localp;
#endif
#if HAS_MODE(FXR_RENDER_FRAME)
                if (F.mode == MODE_FRAME) {
                    P = &F.preps[i];
                    vsource_full(&src, F.recs + F.rec_off[i], P);
                    if (!object_in_band(&src, o->mesh->nverts, &d))
                        continue;
                }
#if HAS_MODE(FXR_RENDER_OBJECT) || HAS_MODE(FXR_RENDER_CACHE)
                else
#endif
#endif
#if HAS_MODE(FXR_RENDER_OBJECT) || HAS_MODE(FXR_RENDER_CACHE)
                {
                    fxr_vtx_prepare(&localp, s, o, t->band.format);
                    if ((err = prep_check(&localp, stats)) != 0)
                        return err;
                    P = &localp;
#if HAS_MODE(FXR_RENDER_OBJECT)
                    if (F.mode == MODE_OBJECT) {
                        position_pass(P, F.mem);
                        vsource_full(&src, F.mem, P);
                    }
#if HAS_MODE(FXR_RENDER_CACHE)
                    else
#endif
#endif
#if HAS_MODE(FXR_RENDER_CACHE)
                        vsource_cache(&src, F.mem, F.mem_bytes, P);
#endif
                }
#endif
                set_state(&d, s, P);
                draw_object_band(&d, &src);
            }
        }
#endif
        if (RENDER_CAN_FAIL && d.err)
            return d.err;                /* a triangle needed a path compiled out: no more bands */
        if (t->band_ready)
            t->band_ready(t->user, fb.y0, fb.height, &fb);
    }
    if (stats->triangles_drawn > d.slow)
        stats->paths |= FXR_PATH_SMALL;  /* the fast path drew some */
    return FXR_OK;
}
