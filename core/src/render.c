/* Scene rendering: vertex processing (transform, light, outcodes), triangle
 * set-up (trivial reject, cull, clip, project) and rasterization, band by
 * band.  See fxr/render.h.
 */
#include "fxr/render.h"
#include "fxr/clip.h"

/* One processed vertex in the caller's scratch. */
typedef struct {
    fxr_vec4 clip;          /* Q16.16 clip coordinates */
    fxr_vec3 eye;           /* Q16.16 eye-space position */
    fxr_window win;         /* valid when guard == 0 */
    uint8_t exact;          /* outcode against the view volume */
    uint8_t guard;          /* outcode against the guard band: 0 = projectable */
    int32_t vary[FXR_MAX_VARYINGS];
    uint32_t tag;           /* vertex index held (direct-mapped cache mode) */
} vcache;

uint32_t fxr_render_scratch_size(uint32_t max_verts)
{
    return max_verts * (uint32_t)sizeof(vcache);
}

/* Q1.14 colour -> Q8.16 (0..255 << 16): c * 255 / 16384 * 65536 = c * 1020 */
static inline int32_t c14_to_816(fxr_q14 c) { return c * 1020; }
static inline int32_t c14_to_8(fxr_q14 c) { return (c * 255 + 8192) >> 14; }

typedef struct {
    const fxr_lighting *L;
    const fxr_material *m;
    int vcol;               /* varyings 6..8 carry the vertex colour (Q1.14) */
} phong_ctx;

#if FXR_ENABLE_VERTEX_COLORS
/* 0..255 -> Q1.14, round(c * 16384 / 255) = (c * 16448 + 128) >> 8 for
   every byte (checked exhaustively by host_tests/test_render.c; no divide) */
static inline fxr_q14 c8_to_q14(uint8_t c) { return (fxr_q14)(((uint32_t)c * 16448u + 128u) >> 8); }

/* GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE: the material with its
   ambient and diffuse replaced by one colour (field by field: no struct
   copy, which could become a memcpy call). */
static void color_material(fxr_material *out, const fxr_material *m, fxr_q14 r, fxr_q14 g, fxr_q14 b)
{
    out->ambient.r = out->diffuse.r = r;
    out->ambient.g = out->diffuse.g = g;
    out->ambient.b = out->diffuse.b = b;
    out->specular.r = m->specular.r; out->specular.g = m->specular.g; out->specular.b = m->specular.b;
    out->shininess = m->shininess;
    out->model = m->model;
}
#endif

/* Per-pixel lighting: varyings are the eye-space normal (Q16.16, not unit
   after interpolation) and the eye-space position (Q16.16). */
#if FXR_ENABLE_PERPIXEL
static void phong_frag(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b)
{
    const phong_ctx *pc = (const phong_ctx *)user;
    fxr_vec3 n, p;
    fxr_vec3q14 nu;
    fxr_rgb14 c;
    n.x = v[0]; n.y = v[1]; n.z = v[2];
    p.x = v[3]; p.y = v[4]; p.z = v[5];
    fxr_vec3_normalize_q14(&nu, &n);
#if FXR_ENABLE_VERTEX_COLORS
    if (pc->vcol) {
        fxr_material mm;
        color_material(&mm, pc->m, (fxr_q14)v[6], (fxr_q14)v[7], (fxr_q14)v[8]);
        fxr_shade(pc->L, &mm, &p, &nu, &c);
    } else
#endif
    fxr_shade(pc->L, pc->m, &p, &nu, &c);
    *r = c14_to_8(c.r); *g = c14_to_8(c.g); *b = c14_to_8(c.b);
}
#else
#define phong_frag ((fxr_frag_fn)0)
#endif

static void set_rgb_vary(int32_t *vary, const fxr_rgb14 *c)
{
    vary[0] = c14_to_816(c->r);
    vary[1] = c14_to_816(c->g);
    vary[2] = c14_to_816(c->b);
}

typedef struct {
    fxr_mat4 mv;
    fxr_mat3 nm;
} obj_xform;

static void object_xform(obj_xform *x, const fxr_scene *s, const fxr_object *o)
{
    fxr_mat4_mul(&x->mv, &s->view, &o->model);
    fxr_mat3_normal_from_mat4(&x->nm, &x->mv);
}

static void eye_normal(fxr_vec3q14 *out, const obj_xform *x, const fxr_vec3q14 *n)
{
    fxr_vec3 a, b;
    a.x = fxr_q16_from_q14(n->x); a.y = fxr_q16_from_q14(n->y); a.z = fxr_q16_from_q14(n->z);
    fxr_mat3_mul_vec3(&b, &x->nm, &a);
    fxr_vec3_normalize_q14(out, &b);
}

/* Transform, outcode, project and light vertex i of the object into c. */
static void process_vertex(vcache *c, uint32_t i, const fxr_scene *s, const fxr_object *o, const obj_xform *x,
                           const fxr_viewport *vp)
{
    const fxr_mesh *m = o->mesh;
    int gouraud = FXR_ENABLE_GOURAUD && o->shading == FXR_SHADING_GOURAUD;
    int phong = FXR_ENABLE_PERPIXEL && o->shading == FXR_SHADING_PHONG;
    fxr_vec4 e;
    c->tag = i;
    fxr_mat4_mul_point(&e, &x->mv, &m->positions[i]);
    c->eye.x = e.x; c->eye.y = e.y; c->eye.z = e.z;
    fxr_projection_apply(&c->clip, &s->proj, &c->eye);
    c->exact = (uint8_t)fxr_clip_outcode(&c->clip);
    c->guard = (uint8_t)fxr_clip_outcode_guard(&c->clip);
    if (c->guard == 0 && !fxr_project(&c->win, &c->clip, vp))
        c->guard = FXR_CLIP_NEAR;          /* cannot happen by the outcode; stay safe */
    if (gouraud || phong) {
        fxr_vec3q14 n;
        eye_normal(&n, x, &m->normals[i]);
        const fxr_material *mat = o->material;
#if FXR_ENABLE_VERTEX_COLORS
        fxr_material mm;
        if (o->colors == FXR_COLORS_VERTEX) {
            const uint8_t *vc = &m->colors[3 * (size_t)i];
            color_material(&mm, mat, c8_to_q14(vc[0]), c8_to_q14(vc[1]), c8_to_q14(vc[2]));
            mat = &mm;
        }
#endif
        if (gouraud) {
            fxr_rgb14 col;
            fxr_shade(s->lighting, mat, &c->eye, &n, &col);
            set_rgb_vary(c->vary, &col);
        } else {
            c->vary[0] = fxr_q16_from_q14(n.x); c->vary[1] = fxr_q16_from_q14(n.y); c->vary[2] = fxr_q16_from_q14(n.z);
            c->vary[3] = c->eye.x; c->vary[4] = c->eye.y; c->vary[5] = c->eye.z;
#if FXR_ENABLE_VERTEX_COLORS
            if (o->colors == FXR_COLORS_VERTEX) {
                c->vary[6] = mat->diffuse.r; c->vary[7] = mat->diffuse.g; c->vary[8] = mat->diffuse.b;
            }
#endif
        }
    }
}

static void process_vertices(vcache *vc, const fxr_scene *s, const fxr_object *o, const obj_xform *x,
                             const fxr_viewport *vp)
{
    for (uint32_t i = 0; i < o->mesh->nverts; i++)
        process_vertex(&vc[i], i, s, o, x, vp);
}

/* Where an object's processed vertices come from.  full: vc holds every
   vertex (index = slot).  Otherwise vc is a direct-mapped cache of `mask +
   1` slots (a power of two, possibly 1) filled on demand: any scratch size
   works, a larger one repeats less vertex work. */
typedef struct {
    vcache *vc;
    uint32_t mask;
    int full;
    const fxr_scene *s;
    const fxr_object *o;
    const obj_xform *x;
    const fxr_viewport *vp;
    vcache tmp[2];          /* for triangle vertices whose slots collide */
    vcache own[4];          /* the cache when the caller's scratch is smaller */
} vsource;

/* Sets up the vertex source of object o for one band (or the frame). */
static void vsource_init(vsource *src, vcache *scratch, uint32_t entries, int full,
                         const fxr_scene *s, const fxr_object *o, const obj_xform *x, const fxr_viewport *vp)
{
    src->s = s; src->o = o; src->x = x; src->vp = vp;
    src->full = full;
    src->vc = scratch;
    if (full)
        return;
    if (entries < 4) {
        src->vc = src->own;
        entries = 4;
    }
    uint32_t cap = 1;
    while (cap <= entries / 2)
        cap *= 2;
    src->mask = cap - 1;
    for (uint32_t k = 0; k < cap; k++)
        src->vc[k].tag = 0xFFFFFFFFu;       /* no vertex index reaches this */
}

static const vcache *fetch(vsource *src, uint32_t i, const vcache *a, const vcache *b, int k)
{
    if (src->full)
        return &src->vc[i];
    vcache *c = &src->vc[i & src->mask];
    if ((c == a && a->tag != i) || (c == b && b->tag != i)) {
        /* the slot holds another vertex of this same triangle: keep it */
        c = &src->tmp[k];
        process_vertex(c, i, src->s, src->o, src->x, src->vp);
        return c;
    }
    if (c->tag != i)
        process_vertex(c, i, src->s, src->o, src->x, src->vp);
    return c;
}

typedef struct {
    const fxr_scene *s;
    const fxr_framebuffer *fb;
    fxr_raster_state st;
    const fxr_object *o;
    fxr_stats *stats;
    int nvary;
} draw_ctx;

static void to_rvert(fxr_rvert *r, const fxr_window *w, int32_t cw, const int32_t *vary, int nvary)
{
    r->x = w->x; r->y = w->y; r->z14 = w->z14; r->w = cw;
    for (int k = 0; k < nvary; k++)
        r->v[k] = vary[k];
}

/* Draws one projected triangle (already culled) in the object's mode;
   edges: GL edge flags (bit k = edge k -> k+1 and corner k drawn). */
static void draw_tri(draw_ctx *d, const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c, unsigned edges)
{
    const fxr_scene *s = d->s;
    uint32_t n = 0;
    d->stats->triangles_drawn++;
    if (d->o->mode == FXR_MODE_FILL) {
        n = fxr_raster_triangle(d->fb, s->width, s->height, &d->st, a, b, c);
    } else {
        int64_t off = 0;
        if (d->st.offset_on)
            off = fxr_polygon_offset_z14(a, b, c, d->o->offset_factor, d->o->offset_units);
        if (d->o->mode == FXR_MODE_LINE) {
            if (edges & 1u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, a, b, off);
            if (edges & 2u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, b, c, off);
            if (edges & 4u) n += fxr_raster_line(d->fb, s->width, s->height, &d->st, c, a, off);
        } else {
            if (edges & 1u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, a, off);
            if (edges & 2u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, b, off);
            if (edges & 4u) n += fxr_raster_point(d->fb, s->width, s->height, &d->st, c, off);
        }
    }
    d->stats->pixels_drawn += n;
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

static void flat_colour(int32_t *vary, const fxr_scene *s, const fxr_object *o, const obj_xform *x,
                        const vcache *c0, const vcache *c1, const vcache *c2, uint32_t t)
{
    const fxr_mesh *m = o->mesh;
    fxr_vec3q14 n;
    fxr_rgb14 col;
    if (m->face_normals) {
        eye_normal(&n, x, &m->face_normals[t]);
    } else {
        /* cross product in eye space: no model normal matrix needed */
        fxr_vec3 e1, e2, cr;
        fxr_vec3_sub(&e1, &c1->eye, &c0->eye);
        fxr_vec3_sub(&e2, &c2->eye, &c0->eye);
        fxr_vec3_cross(&cr, &e1, &e2);
        fxr_vec3_normalize_q14(&n, &cr);
    }
    /* GL's flat shading takes the provoking (last) vertex's lit colour */
    const fxr_material *mat = o->material;
#if FXR_ENABLE_VERTEX_COLORS
    fxr_material mm;
    if (o->colors == FXR_COLORS_VERTEX) {
        const uint8_t *vc = &m->colors[3 * (size_t)c2->tag];
        color_material(&mm, mat, c8_to_q14(vc[0]), c8_to_q14(vc[1]), c8_to_q14(vc[2]));
        mat = &mm;
    }
#endif
    fxr_shade(s->lighting, mat, &c2->eye, &n, &col);
    set_rgb_vary(vary, &col);
}

static void draw_object_band(draw_ctx *d, vsource *src, const obj_xform *x, const fxr_viewport *vp)
{
    const fxr_object *o = d->o;
    const fxr_mesh *m = o->mesh;
    const fxr_scene *s = d->s;
    int flat = FXR_ENABLE_FLAT && o->shading == FXR_SHADING_FLAT;
    int nv = d->nvary;
    /* the band's rows in subpixels (a row is drawn when its centre is in) */
    int32_t band_top = d->fb->y0 * FXR_SUBPIXEL_ONE, band_bot = (d->fb->y0 + d->fb->height) * FXR_SUBPIXEL_ONE;
    for (uint32_t t = 0; t < m->ntris; t++) {
        const fxr_index *idx = &m->indices[3 * t];
        unsigned edges = m->edge_flags ? m->edge_flags[t] : 7u;
        const vcache *c0 = fetch(src, idx[0], NULL, NULL, 0);
        const vcache *c1 = fetch(src, idx[1], c0, NULL, 0);
        const vcache *c2 = fetch(src, idx[2], c0, c1, 1);
        if (c0->exact & c1->exact & c2->exact)
            continue;                                  /* trivially outside */
        if ((c0->guard | c1->guard | c2->guard) == 0) {
            /* projectable: skip a triangle entirely above or below the band
               before any set-up (each band walks the whole triangle list) */
            int32_t ylo = c0->win.y, yhi = c0->win.y;
            if (c1->win.y < ylo) ylo = c1->win.y;
            if (c1->win.y > yhi) yhi = c1->win.y;
            if (c2->win.y < ylo) ylo = c2->win.y;
            if (c2->win.y > yhi) yhi = c2->win.y;
            if (yhi < band_top || ylo > band_bot)
                continue;
        }
        int32_t fv[FXR_MAX_VARYINGS];
        const int32_t *v0 = c0->vary, *v1 = c1->vary, *v2 = c2->vary;
        int projectable = (c0->guard | c1->guard | c2->guard) == 0;
        fxr_rvert a, b, c;
        if (projectable) {
            /* cull on the window-space area before any lighting work */
            to_rvert(&a, &c0->win, c0->clip.w, v0, 0);
            to_rvert(&b, &c1->win, c1->clip.w, v1, 0);
            to_rvert(&c, &c2->win, c2->clip.w, v2, 0);
            if (culled(s, fxr_tri_area2(&a, &b, &c))) {
                d->stats->triangles_culled++;
                continue;
            }
        }
        if (flat) {
            flat_colour(fv, s, o, x, c0, c1, c2, t);
            v0 = v1 = v2 = fv;
        }
        if (projectable) {
            for (int q = 0; q < nv; q++) {
                a.v[q] = v0[q]; b.v[q] = v1[q]; c.v[q] = v2[q];
            }
            draw_tri(d, &a, &b, &c, edges);
            continue;
        }
        /* needs clipping: Sutherland-Hodgman in clip space, then a fan */
        d->stats->triangles_clipped++;
        fxr_clip_vert in[3], out[FXR_CLIP_MAX_VERTS];
        const vcache *cs[3] = { c0, c1, c2 };
        const int32_t *vs[3] = { v0, v1, v2 };
        for (int k = 0; k < 3; k++) {
            fxr_vec4_copy(&in[k].pos, &cs[k]->clip);
            for (int q = 0; q < nv; q++)
                in[k].attr[q] = vs[k][q];
        }
        int n = fxr_clip_triangle(out, &in[0], &in[1], &in[2], nv, (unsigned)(c0->guard | c1->guard | c2->guard));
        if (n < 3)
            continue;
        fxr_rvert rv[FXR_CLIP_MAX_VERTS];
        int ok = 1;
        for (int k = 0; k < n && ok; k++) {
            fxr_window w;
            ok = fxr_project(&w, &out[k].pos, vp);
            to_rvert(&rv[k], &w, out[k].pos.w, out[k].attr, nv);
        }
        if (!ok)
            continue;
        int64_t area = 0;
        for (int k = 1; k + 1 < n; k++)
            area += fxr_tri_area2(&rv[0], &rv[k], &rv[k + 1]);
        if (culled(s, area)) {
            d->stats->triangles_culled++;
            continue;
        }
        /* the clipped polygon's fan: its boundary is drawn (the edges made
           by clipping too, as GL draws a clipped polygon's boundary), the
           fan's inner diagonals are not; the source triangle's edge flags
           are not tracked through clipping (all its surviving edges draw) */
        for (int k = 1; k + 1 < n; k++)
            draw_tri(d, &rv[0], &rv[k], &rv[k + 1],
                     (k == 1 ? 1u : 0u) | 2u | (k + 2 == n ? 4u : 0u));
    }
}

/* False when no triangle of the object can touch the band: every vertex is
   projectable (inside the guard band) and all lie above or all below it.
   Clipped geometry stays inside the hull of its vertices, so this is exact
   for the projectable case; any unprojectable vertex keeps the object. */
static int object_in_band(const vcache *vc, uint32_t n, const fxr_framebuffer *fb)
{
    int32_t top = fb->y0 * FXR_SUBPIXEL_ONE, bot = (fb->y0 + fb->height) * FXR_SUBPIXEL_ONE;
    int above = 1, below = 1;
    for (uint32_t i = 0; i < n; i++) {
        if (vc[i].guard)
            return 1;
        if (vc[i].win.y >= top) above = 0;
        if (vc[i].win.y <= bot) below = 0;
        if (!above && !below)
            return 1;
    }
    return n == 0 ? 0 : !(above || below);
}

static int check_scene(const fxr_scene *s, const fxr_target *t, uint32_t *max_verts, uint32_t *sum_verts)
{
    const fxr_framebuffer *fb = &t->band;
    if (!s || !t || !fb->color || s->width <= 0 || s->height <= 0 || fb->width != s->width ||
        s->width > FXR_MAX_FB_DIM || s->height > FXR_MAX_FB_DIM ||
        fb->height <= 0 || fb->stride < fb->width * fxr_format_bpp(fb->format))
        return FXR_ERR_ARG;
    if (fxr_format_bpp(fb->format) == 0)
        return FXR_ERR_FORMAT;
#if !FXR_ENABLE_DEPTH
    if (s->depth_test)
        return FXR_ERR_FORMAT;               /* built without a depth buffer */
#endif
    if (s->depth_test && !fb->depth)
        return FXR_ERR_ARG;
    *max_verts = 0;
    *sum_verts = 0;
    for (uint32_t i = 0; i < s->nobjects; i++) {
        const fxr_object *o = &s->objects[i];
        if (!o->mesh || !o->material || o->shading > FXR_SHADING_PHONG || o->mode > FXR_MODE_POINT)
            return FXR_ERR_ARG;
        if ((o->shading == FXR_SHADING_FLAT && !FXR_ENABLE_FLAT) ||
            (o->shading == FXR_SHADING_GOURAUD && !FXR_ENABLE_GOURAUD) ||
            (o->shading == FXR_SHADING_PHONG && !FXR_ENABLE_PERPIXEL))
            return FXR_ERR_FORMAT;            /* shading mode compiled out */
        /* smooth shading needs vertex normals: never fall back to flat */
        if (o->shading != FXR_SHADING_FLAT && !o->mesh->normals)
            return FXR_ERR_ARG;
        if (o->colors > FXR_COLORS_VERTEX || (o->colors == FXR_COLORS_VERTEX && !o->mesh->colors))
            return FXR_ERR_ARG;
#if !FXR_ENABLE_VERTEX_COLORS
        if (o->colors == FXR_COLORS_VERTEX)
            return FXR_ERR_FORMAT;            /* built without vertex colours */
#endif
#if !FXR_ENABLE_LINES
        if (o->mode != FXR_MODE_FILL)
            return FXR_ERR_FORMAT;            /* built without lines/points */
#endif
        if (o->mesh->nverts > *max_verts)
            *max_verts = o->mesh->nverts;
        *sum_verts += o->mesh->nverts;
    }
    if (t->scratch_bytes && !t->scratch)
        return FXR_ERR_SCRATCH;
    return FXR_OK;
}

int fxr_render(const fxr_scene *s, fxr_target *t, fxr_stats *stats)
{
    uint32_t max_verts, sum_verts;
    int err = check_scene(s, t, &max_verts, &sum_verts);
    if (err)
        return err;
    fxr_stats local;
    if (!stats)
        stats = &local;
    stats->triangles_in = stats->triangles_culled = stats->triangles_clipped = 0;
    stats->triangles_drawn = stats->pixels_drawn = 0;
    for (uint32_t i = 0; i < s->nobjects; i++)
        stats->triangles_in += s->objects[i].mesh->ntris;

    fxr_viewport vp;
    vp.x = 0; vp.y = 0; vp.width = s->width; vp.height = s->height;
    vcache *vc = (vcache *)t->scratch;
    uint32_t entries = t->scratch ? t->scratch_bytes / (uint32_t)sizeof(vcache) : 0;
    /* Scratch for every object's vertices: transform and light once per
       frame, and skip an object in the bands its vertices cannot reach.
       Else per band: all of an object's vertices when they fit, or a
       direct-mapped cache of what fits (RAM traded for time). */
    int frame_cached = entries >= sum_verts;
    if (frame_cached) {
        uint32_t base = 0;
        for (uint32_t i = 0; i < s->nobjects; i++) {
            obj_xform x;
            object_xform(&x, s, &s->objects[i]);
            process_vertices(vc + base, s, &s->objects[i], &x, &vp);
            base += s->objects[i].mesh->nverts;
        }
    }
    fxr_framebuffer fb;
    fb.color = t->band.color; fb.depth = t->band.depth; fb.width = t->band.width;
    fb.stride = t->band.stride; fb.format = t->band.format;
    int32_t rows = t->band.height;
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
        uint32_t base = 0;
        for (uint32_t i = 0; i < s->nobjects; i++) {
            const fxr_object *o = &s->objects[i];
            obj_xform x;
            vsource src;
            object_xform(&x, s, o);
            if (frame_cached) {
                vsource_init(&src, vc + base, 0, 1, s, o, &x, &vp);
                if (!object_in_band(vc + base, o->mesh->nverts, &fb))
                    { base += o->mesh->nverts; continue; }
            } else if (entries >= o->mesh->nverts) {
                process_vertices(vc, s, o, &x, &vp);
                vsource_init(&src, vc, 0, 1, s, o, &x, &vp);
            } else {
                vsource_init(&src, vc, entries, 0, s, o, &x, &vp);
            }
            base += o->mesh->nverts;
            draw_ctx d;
            phong_ctx pc;
            d.s = s; d.fb = &fb; d.o = o; d.stats = stats;
            d.st.depth_test = s->depth_test;
            d.st.depth_write = 1;
            d.st.depth_func = s->depth_func;
            d.st.offset_on = (o->offset_factor != 0 || o->offset_units != 0);
            d.st.offset_factor = o->offset_factor;
            d.st.offset_units = o->offset_units;
            pc.L = s->lighting; pc.m = o->material;
            pc.vcol = FXR_ENABLE_VERTEX_COLORS && o->colors == FXR_COLORS_VERTEX;
            int perpixel = FXR_ENABLE_PERPIXEL && o->shading == FXR_SHADING_PHONG;
            d.nvary = perpixel ? (pc.vcol ? 9 : 6) : 3;
            d.st.nvary = d.nvary;
            d.st.frag = perpixel ? phong_frag : (fxr_frag_fn)0;
            d.st.frag_user = &pc;
            draw_object_band(&d, &src, &x, &vp);
        }
        if (t->band_ready)
            t->band_ready(t->user, fb.y0, fb.height, &fb);
    }
    return FXR_OK;
}
