/* Host bridge: parsed float scene -> fixed-point fxr_scene -> fxr_render.
 * See bridge_build.h and core_bridge.h.
 */
#define _POSIX_C_SOURCE 200809L
#include "core_bridge.h"
#include "bridge_build.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int fail(char *err, size_t n, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, n, fmt, ap);
    va_end(ap);
    return 2;
}

/* double -> Q16.16, rounded; false when outside the range */
static int q16(double v, fxr_q16 *out)
{
    double r = floor(v * 65536.0 + 0.5);
    if (!(r >= -2147483648.0 && r <= 2147483647.0))
        return 0;
    *out = (fxr_q16)r;
    return 1;
}

static fxr_q14 q14(double v)
{
    double r = floor(v * 16384.0 + 0.5);
    if (r > 32767) r = 32767;
    if (r < -32768) r = -32768;
    return (fxr_q14)r;
}

static void rgb14(fxr_rgb14 *c, const double *v)
{
    c->r = q14(v[0]); c->g = q14(v[1]); c->b = q14(v[2]);
}

static int vec3(fxr_vec3 *o, const double *v)
{
    return q16(v[0], &o->x) && q16(v[1], &o->y) && q16(v[2], &o->z);
}

static void unit14(fxr_vec3q14 *o, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    if (l > 0) { x /= l; y /= l; z /= l; }
    o->x = q14(x); o->y = q14(y); o->z = q14(z);
}

void fxr_bridge_free(fxr_bridge_scene *b)
{
    if (b->objects) {
        for (uint32_t i = 0; i < b->scene.nobjects; i++) {
            free(b->pos[i]); free(b->nrm[i]); free(b->fnrm[i]); free(b->idx[i]); free(b->edges[i]);
        }
    }
    free(b->objects); free(b->meshes); free(b->materials); free(b->shininess);
    free(b->pos); free(b->nrm); free(b->fnrm); free(b->idx); free(b->edges);
    memset(b, 0, sizeof *b);
}

/* Triangle list of a polygon face: quads (a,b,c),(c,d,a) as the notes'
   table; other polygons as a fan from the first vertex. */
static uint32_t face_tris(const fxr_host_mesh *m, uint32_t f, uint32_t (*out)[3], uint32_t cap)
{
    uint32_t s = m->face_start[f], n = m->face_start[f + 1] - s, k = 0;
    const uint32_t *v = m->face_idx + s;
    if (n < 3)
        return 0;
    if (n == 4) {
        if (cap < 2) return 0;
        out[0][0] = v[0]; out[0][1] = v[1]; out[0][2] = v[2];
        out[1][0] = v[2]; out[1][1] = v[3]; out[1][2] = v[0];
        return 2;
    }
    for (uint32_t i = 1; i + 1 < n && k < cap; i++, k++) {
        out[k][0] = v[0]; out[k][1] = v[i]; out[k][2] = v[i + 1];
    }
    return k;
}

static void face_normal(const fxr_host_mesh *m, uint32_t f, int newell, double n[3])
{
    uint32_t s = m->face_start[f], c = m->face_start[f + 1] - s;
    const uint32_t *v = m->face_idx + s;
    n[0] = n[1] = n[2] = 0;
    if (newell) {
        for (uint32_t i = 0; i < c; i++) {
            const double *p = m->pos[v[i]], *q = m->pos[v[(i + 1) % c]];
            n[0] += (p[1] - q[1]) * (p[2] + q[2]);
            n[1] += (p[2] - q[2]) * (p[0] + q[0]);
            n[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
    } else if (c >= 3) {
        const double *p0 = m->pos[v[0]], *p1 = m->pos[v[1]], *p2 = m->pos[v[2]];
        double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
        double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
        n[0] = a[1] * b[2] - a[2] * b[1];
        n[1] = a[2] * b[0] - a[0] * b[2];
        n[2] = a[0] * b[1] - a[1] * b[0];
    }
}

static int build_mesh(fxr_bridge_scene *b, uint32_t oi, const fxr_host_object *ho, const char *path,
                      char *err, size_t errlen)
{
    const fxr_host_mesh *hm = &ho->mesh;
    fxr_mesh *m = &b->meshes[oi];
    uint32_t ntris = 0;
    for (uint32_t f = 0; f < hm->nfaces; f++) {
        uint32_t n = hm->face_start[f + 1] - hm->face_start[f];
        if (n >= 3)
            ntris += n - 2;
    }
    int smooth = ho->shading != HS_SHADE_FLAT;
    int vertex_normals = smooth && ho->normals == HS_NORMALS_VERTEX;
    /* face normals with smooth shading: every triangle gets its own three
       vertices carrying the face normal (as the GL reference does) */
    int unshare = smooth && !vertex_normals;
    uint32_t nverts = unshare ? 3 * ntris : hm->nverts;
    if ((uint64_t)nverts > ((FXR_INDEX_BITS == 16) ? 65535u : 0xFFFFFFFFu))
        return fail(err, errlen, "%s:%d: %u vertices: more than FXR_INDEX_BITS=%d allows", path, ho->line,
                    nverts, FXR_INDEX_BITS);
    b->pos[oi] = calloc(nverts ? nverts : 1, sizeof(fxr_vec3));
    b->idx[oi] = calloc(ntris ? 3 * ntris : 1, sizeof(fxr_index));
    b->fnrm[oi] = calloc(ntris ? ntris : 1, sizeof(fxr_vec3q14));
    b->edges[oi] = calloc(ntris ? ntris : 1, 1);
    if (smooth)
        b->nrm[oi] = calloc(nverts ? nverts : 1, sizeof(fxr_vec3q14));
    if (!b->pos[oi] || !b->idx[oi] || !b->fnrm[oi] || !b->edges[oi] || (smooth && !b->nrm[oi]))
        return fail(err, errlen, "%s:%d: out of memory", path, ho->line);
    if (!unshare) {
        for (uint32_t v = 0; v < hm->nverts; v++)
            if (!vec3(&b->pos[oi][v], hm->pos[v]))
                return fail(err, errlen, "%s:%d: vertex %u outside the Q16.16 range", path, ho->line, v);
    }
    uint32_t t = 0;
    for (uint32_t f = 0; f < hm->nfaces; f++) {
        uint32_t tri[64][3];
        uint32_t n = face_tris(hm, f, tri, 64);
        if (hm->face_start[f + 1] - hm->face_start[f] > 66)
            return fail(err, errlen, "%s:%d: face %u has more than 66 vertices", path, ho->line, f);
        double fn[3];
        face_normal(hm, f, ho->normals == HS_NORMALS_NEWELL, fn);
        uint32_t nv = hm->face_start[f + 1] - hm->face_start[f];
        for (uint32_t k = 0; k < n; k++, t++) {
            unit14(&b->fnrm[oi][t], fn[0], fn[1], fn[2]);
            /* GL edge flags: which triangle edges are on the polygon's outline */
            b->edges[oi][t] = (uint8_t)(nv == 3 ? 7u : nv == 4 ? 3u
                                        : (k == 0 ? 1u : 0u) | 2u | (k + 1 == n ? 4u : 0u));
            for (int c = 0; c < 3; c++) {
                uint32_t src = tri[k][c];
                if (unshare) {
                    uint32_t dst = 3 * t + (uint32_t)c;
                    if (!vec3(&b->pos[oi][dst], hm->pos[src]))
                        return fail(err, errlen, "%s:%d: vertex %u outside the Q16.16 range", path, ho->line, src);
                    b->idx[oi][3 * t + c] = (fxr_index)dst;
                    b->nrm[oi][dst].x = b->fnrm[oi][t].x;
                    b->nrm[oi][dst].y = b->fnrm[oi][t].y;
                    b->nrm[oi][dst].z = b->fnrm[oi][t].z;
                } else {
                    b->idx[oi][3 * t + c] = (fxr_index)src;
                }
            }
        }
    }
    if (vertex_normals && hm->normal) {
        for (uint32_t v = 0; v < hm->nverts; v++)
            unit14(&b->nrm[oi][v], hm->normal[v][0], hm->normal[v][1], hm->normal[v][2]);
    } else if (vertex_normals) {
        /* the core's averaging: unit face normals of the triangles summed */
        if (fxr_normals_vertex(b->nrm[oi], b->pos[oi], nverts, b->idx[oi], t) < 0)
            return fail(err, errlen, "%s:%d: vertex normals: bad mesh indices", path, ho->line);
    }
    m->positions = b->pos[oi];
    m->normals = smooth ? b->nrm[oi] : NULL;
    m->indices = b->idx[oi];
    m->face_normals = b->fnrm[oi];
    m->edge_flags = b->edges[oi];
    m->nverts = nverts;
    m->ntris = t;
    if (nverts > b->max_verts)
        b->max_verts = nverts;
    b->sum_verts += nverts;
    return 0;
}

static int build_model(fxr_mat4 *M, const fxr_host_object *o, const char *path, char *err, size_t errlen)
{
    fxr_mat4 T, R, tmp;
    fxr_q16 sx, sy, sz, tx, ty, tz;
    if (!q16(o->scale[0], &sx) || !q16(o->scale[1], &sy) || !q16(o->scale[2], &sz) ||
        !q16(o->translate[0], &tx) || !q16(o->translate[1], &ty) || !q16(o->translate[2], &tz))
        return fail(err, errlen, "%s:%d: transform outside the Q16.16 range", path, o->line);
    fxr_mat4_scale(M, sx, sy, sz);
    for (int i = 0; i < o->nrot; i++) {
        fxr_q16 deg;
        fxr_vec3 ax;
        if (!q16(fmod(o->rot[i][0], 360.0), &deg) || !vec3(&ax, &o->rot[i][1]))
            return fail(err, errlen, "%s:%d: rotation outside the Q16.16 range", path, o->line);
        fxr_mat4_rotate(&R, fxr_angle_from_deg(deg), &ax);
        fxr_mat4_mul(&tmp, &R, M);
        fxr_mat4_copy(M, &tmp);
    }
    fxr_mat4_translate(&T, tx, ty, tz);
    fxr_mat4_mul(&tmp, &T, M);
    fxr_mat4_copy(M, &tmp);
    return 0;
}

int fxr_bridge_build(fxr_bridge_scene *b, const fxr_host_scene *s, const char *path, char *err, size_t errlen)
{
    memset(b, 0, sizeof *b);
    fxr_scene *fs = &b->scene;
    uint32_t n = (uint32_t)s->nobjects;
    if (s->nlights > FXR_MAX_LIGHTS)
        return fail(err, errlen, "%s: %d lights: the core is built with FXR_MAX_LIGHTS=%d", path, s->nlights, FXR_MAX_LIGHTS);
    b->objects = calloc(n ? n : 1, sizeof *b->objects);
    b->meshes = calloc(n ? n : 1, sizeof *b->meshes);
    b->materials = calloc(n ? n : 1, sizeof *b->materials);
    b->shininess = calloc(n ? n : 1, sizeof *b->shininess);
    b->pos = calloc(n ? n : 1, sizeof *b->pos);
    b->nrm = calloc(n ? n : 1, sizeof *b->nrm);
    b->fnrm = calloc(n ? n : 1, sizeof *b->fnrm);
    b->idx = calloc(n ? n : 1, sizeof *b->idx);
    b->edges = calloc(n ? n : 1, sizeof *b->edges);
    fs->nobjects = n;
    if (!b->objects || !b->meshes || !b->materials || !b->shininess || !b->pos || !b->nrm || !b->fnrm || !b->idx || !b->edges) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s: out of memory", path);
    }
    fs->width = s->width;
    fs->height = s->height;
    for (int c = 0; c < 3; c++)
        fs->clear_rgb[c] = (uint8_t)floor(s->clear[c] * 255.0 + 0.5);
    fxr_vec3 eye, target, up;
    if (!vec3(&eye, s->eye) || !vec3(&target, s->target) || !vec3(&up, s->up)) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s: camera outside the Q16.16 range", path);
    }
    if (!fxr_mat4_look_at(&fs->view, &eye, &target, &up)) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s: camera: eye equals target or up is parallel to the view direction", path);
    }
    fxr_q16 zn, zf;
    int okp = q16(s->znear, &zn) && q16(s->zfar, &zf);
    if (okp && s->ortho) {
        fxr_q16 l, r, bt, tp;
        okp = q16(s->left, &l) && q16(s->right, &r) && q16(s->bottom, &bt) && q16(s->top, &tp) &&
              fxr_projection_ortho(&fs->proj, l, r, bt, tp, zn, zf);
    } else if (okp) {
        fxr_q16 fovy, aspect;
        okp = q16(s->fovy, &fovy) && q16((double)s->width / s->height, &aspect) &&
              fxr_projection_perspective(&fs->proj, fxr_angle_from_deg(fovy), aspect, zn, zf);
    }
    if (!okp) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s: camera volume not representable in Q16.16 (near %g far %g)", path, s->znear, s->zfar);
    }
    fs->depth_test = (uint8_t)s->depth_enabled;
    fs->depth_func = s->depth_func == HS_DEPTH_LEQUAL ? FXR_DEPTH_LEQUAL : FXR_DEPTH_LESS;
    fs->cull = s->cull == HS_CULL_BACK ? FXR_CULL_BACK : s->cull == HS_CULL_FRONT ? FXR_CULL_FRONT : FXR_CULL_OFF;

    /* lights: world-space description -> eye space by the view matrix */
    fxr_lighting *L = &b->lighting;
    rgb14(&L->global_ambient, s->ambient);
    L->nlights = s->nlights;
    for (int i = 0; i < s->nlights; i++) {
        const fxr_host_light *hl = &s->lights[i];
        fxr_light w;
        memset(&w, 0, sizeof w);
        w.type = hl->type == HS_LIGHT_DIRECTIONAL ? FXR_LIGHT_DIRECTIONAL : hl->type == HS_LIGHT_POINT ? FXR_LIGHT_POINT : FXR_LIGHT_SPOT;
        if (!vec3(&w.position, hl->pos) || !q16(hl->att[0], &w.kc) || !q16(hl->att[1], &w.kl) || !q16(hl->att[2], &w.kq)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s: light %d outside the Q16.16 range", path, i + 1);
        }
        unit14(&w.to_light, -hl->dir[0], -hl->dir[1], -hl->dir[2]);
        unit14(&w.spot_dir, hl->dir[0], hl->dir[1], hl->dir[2]);
        rgb14(&w.color, hl->color);
        rgb14(&w.ambient, hl->ambient);
        if (w.type == FXR_LIGHT_SPOT) {
            fxr_q16 cut, ex;
            if (!q16(hl->cutoff_deg, &cut) || !q16(hl->exponent, &ex) || !fxr_pow_table_build(&b->spot_tables[i], ex)) {
                fxr_bridge_free(b);
                return fail(err, errlen, "%s: light %d: spot cutoff/exponent not representable", path, i + 1);
            }
            w.spot_cos_cutoff = fxr_q14_from_q16(fxr_cos(fxr_angle_from_deg(cut)));
            w.spot_exp = &b->spot_tables[i];
        }
        fxr_light_to_eye(&L->light[i], &w, &fs->view);
    }
    fs->lighting = L;

    for (uint32_t i = 0; i < n; i++) {
        const fxr_host_object *ho = &s->objects[i];
        const fxr_host_material *hm = &s->materials[ho->material];
        fxr_object *o = &b->objects[i];
        fxr_material *m = &b->materials[i];
        int e = build_mesh(b, i, ho, path, err, errlen);
        if (!e)
            e = build_model(&o->model, ho, path, err, errlen);
        if (e) {
            fxr_bridge_free(b);
            return e;
        }
        rgb14(&m->ambient, hm->ambient);
        rgb14(&m->diffuse, hm->diffuse);
        rgb14(&m->specular, hm->specular);
        m->model = hm->model == HS_MODEL_PHONG ? FXR_MODEL_PHONG : FXR_MODEL_BLINN;
        fxr_q16 sh;
        if (!q16(hm->shininess, &sh) || !fxr_pow_table_build(&b->shininess[i], sh)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: shininess %g not supported", path, ho->line, hm->shininess);
        }
        m->shininess = (m->specular.r | m->specular.g | m->specular.b) ? &b->shininess[i] : NULL;
        o->mesh = &b->meshes[i];
        o->material = m;
        o->shading = ho->shading == HS_SHADE_FLAT ? FXR_SHADING_FLAT : ho->shading == HS_SHADE_PHONG ? FXR_SHADING_PHONG : FXR_SHADING_GOURAUD;
        o->mode = ho->mode == HS_MODE_LINE ? FXR_MODE_LINE : ho->mode == HS_MODE_POINT ? FXR_MODE_POINT : FXR_MODE_FILL;
        if (!q16(ho->offset_factor, &o->offset_factor) || !q16(ho->offset_units, &o->offset_units)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: polygon offset outside the Q16.16 range", path, ho->line);
        }
    }
    fs->objects = b->objects;
    return 0;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

int fxr_bridge_render(const fxr_host_scene *s, int format, uint8_t *rgb, uint16_t *depth, fxr_bridge_stats *st,
                      char *err, size_t errlen)
{
    fxr_bridge_scene b;
    int e = fxr_bridge_build(&b, s, "scene", err, errlen);
    if (e)
        return e;
    int fmt = format == 1 ? FXR_FMT_RGB565 : FXR_FMT_RGB888;
    int bpp = fxr_format_bpp(fmt);
    size_t npx = (size_t)s->width * (size_t)s->height;
    void *color = malloc(npx * (size_t)bpp);
    uint32_t sb = fxr_render_scratch_bytes(&b.scene, s->height);
    void *scratch = malloc(sb ? sb : 1);
    if (!color || !scratch) {
        free(color); free(scratch); fxr_bridge_free(&b);
        snprintf(err, errlen, "out of memory");
        return 1;
    }
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color;
    t.band.depth = depth;
    t.band.width = s->width;
    t.band.height = s->height;
    t.band.stride = s->width * bpp;
    t.band.format = (uint8_t)fmt;
    t.scratch = scratch;
    t.scratch_bytes = sb;
    fxr_stats fst;
    if (!s->depth_enabled) {
        /* no depth buffer in the scene: report the cleared value */
        for (size_t i = 0; i < npx; i++)
            depth[i] = 65535;
        t.band.depth = NULL;
    }
    double t0 = now_ms();
    int r = fxr_render(&b.scene, &t, &fst);
    double t1 = now_ms();
    if (r != FXR_OK) {
        free(color); free(scratch); fxr_bridge_free(&b);
        snprintf(err, errlen, "fxr_render failed (%d)", r);
        return 1;
    }
    fxr_framebuffer fb;
    memcpy(&fb, &t.band, sizeof fb);
    fb.y0 = 0;
    for (int y = 0; y < s->height; y++)
        for (int x = 0; x < s->width; x++)
            fxr_fb_get(&fb, x, y, rgb + 3 * ((size_t)y * (size_t)s->width + (size_t)x));
    if (st) {
        st->triangles = fst.triangles_in;
        st->pixels_drawn = fst.pixels_drawn;
        st->render_ms = t1 - t0;
    }
    free(color); free(scratch); fxr_bridge_free(&b);
    return 0;
}
