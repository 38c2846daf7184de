/* Host bridge: parsed float scene -> fixed-point fxr_scene -> fxr_render.
 * See bridge_build.h and core_bridge.h.
 *
 * Precision: what the file's units must not decide.  Each mesh is stored
 * relative to the centre of its bounding box and divided by a power of two
 * so its coordinates lie in [-1, 1] (the "mesh frame"); the object's model
 * matrix M = T * Rn..R1 * S is composed in double, the mesh frame folded in
 * (M * Tc * 2^k), and only the product is rounded to Q16.16.  A radius-10000
 * sphere at scale 0.00015 then has the same numbers in the core as a
 * radius-1 sphere at scale 1.5 (docs/host-port.md, "Precision").
 */
#define _POSIX_C_SOURCE 200809L
#include "core_bridge.h"
#include "bridge_build.h"
#include "fxr/mesh.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int fail(char *err, size_t n, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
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

/* ---- 4x4 matrices in double, laid out as fxr_mat4 (row major, column 3
   the translation) ---------------------------------------------------- */

typedef struct { double m[16]; } dmat4;

static void dm_identity(dmat4 *a)
{
    memset(a, 0, sizeof *a);
    a->m[0] = a->m[5] = a->m[10] = a->m[15] = 1.0;
}

static void dm_mul(dmat4 *out, const dmat4 *a, const dmat4 *b)
{
    dmat4 r;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a->m[4 * i + k] * b->m[4 * k + j];
            r.m[4 * i + j] = s;
        }
    *out = r;
}

/* out = a * (translate t) * (scale sx, sy, sz) */
static void dm_post_ts(dmat4 *a, const double t[3], double sx, double sy, double sz)
{
    dmat4 b;
    dm_identity(&b);
    b.m[0] = sx; b.m[5] = sy; b.m[10] = sz;
    b.m[3] = t[0]; b.m[7] = t[1]; b.m[11] = t[2];
    dm_mul(a, a, &b);
}

static void dm_point(const dmat4 *a, const double p[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a->m[4 * i] * p[0] + a->m[4 * i + 1] * p[1] + a->m[4 * i + 2] * p[2] + a->m[4 * i + 3];
}

static int dm_q16(fxr_mat4 *out, const dmat4 *a)
{
    for (int i = 0; i < 16; i++)
        if (!q16(a->m[i], &out->m[i]))
            return 0;
    return 1;
}

/* glRotated: angle in degrees about (x, y, z), normalised. */
static void dm_rotate(dmat4 *r, double deg, double x, double y, double z)
{
    double l = sqrt(x * x + y * y + z * z);
    x /= l; y /= l; z /= l;
    double a = deg * M_PI / 180.0, c = cos(a), s = sin(a), t = 1.0 - c;
    dm_identity(r);
    r->m[0] = x * x * t + c;     r->m[1] = x * y * t - z * s; r->m[2] = x * z * t + y * s;
    r->m[4] = y * x * t + z * s; r->m[5] = y * y * t + c;     r->m[6] = y * z * t - x * s;
    r->m[8] = x * z * t - y * s; r->m[9] = y * z * t + x * s; r->m[10] = z * z * t + c;
}

/* M = T * Rn ... R1 * S (docs/scene-format.md) */
static void model_matrix(dmat4 *M, const fxr_host_object *o)
{
    dmat4 R;
    dm_identity(M);
    M->m[0] = o->scale[0]; M->m[5] = o->scale[1]; M->m[10] = o->scale[2];
    for (int i = 0; i < o->nrot; i++) {
        dm_rotate(&R, o->rot[i][0], o->rot[i][1], o->rot[i][2], o->rot[i][3]);
        dm_mul(M, &R, M);
    }
    M->m[3] += o->translate[0];
    M->m[7] += o->translate[1];
    M->m[11] += o->translate[2];
}

static void norm3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0) { v[0] /= l; v[1] /= l; v[2] /= l; }
}

/* gluLookAt in double: what the core's fxr_mat4_look_at computes. */
static void view_matrix(dmat4 *V, const fxr_host_scene *s)
{
    double f[3] = {s->target[0] - s->eye[0], s->target[1] - s->eye[1], s->target[2] - s->eye[2]}, r[3], u[3];
    norm3(f);
    r[0] = f[1] * s->up[2] - f[2] * s->up[1];
    r[1] = f[2] * s->up[0] - f[0] * s->up[2];
    r[2] = f[0] * s->up[1] - f[1] * s->up[0];
    norm3(r);
    u[0] = r[1] * f[2] - r[2] * f[1];
    u[1] = r[2] * f[0] - r[0] * f[2];
    u[2] = r[0] * f[1] - r[1] * f[0];
    dm_identity(V);
    for (int i = 0; i < 3; i++) {
        V->m[i] = r[i];
        V->m[4 + i] = u[i];
        V->m[8 + i] = -f[i];
    }
    V->m[3] = -(r[0] * s->eye[0] + r[1] * s->eye[1] + r[2] * s->eye[2]);
    V->m[7] = -(u[0] * s->eye[0] + u[1] * s->eye[1] + u[2] * s->eye[2]);
    V->m[11] = f[0] * s->eye[0] + f[1] * s->eye[1] + f[2] * s->eye[2];
}

/* ---- meshes ---------------------------------------------------------- */

void fxr_bridge_free(fxr_bridge_scene *b)
{
    if (b->objects) {
        for (uint32_t i = 0; i < b->scene.nobjects; i++) {
            free(b->pos[i]); free(b->nrm[i]); free(b->fnrm[i]); free(b->idx[i]); free(b->edges[i]); free(b->col[i]);
            if (b->tc) free(b->tc[i]);
            if (b->c16)
                free(b->c16[i]);
        }
    }
    free(b->c16);
    free(b->objects); free(b->meshes); free(b->materials); free(b->shininess);
    free(b->pos); free(b->nrm); free(b->fnrm); free(b->idx); free(b->edges); free(b->col); free(b->tc);
    if (b->tex_data)
        for (int i = 0; i < b->ntextures; i++)
            free(b->tex_data[i]);
    free(b->tex_data); free(b->textures); free(b->tex_levels); free(b->tex_palette);
    memset(b, 0, sizeof *b);
}

/* The polygon's normal (unnormalised): `newell` Newell's sum over its
   edges; else the cross product of its first two edges, falling back to
   Newell's when that corner is degenerate (collinear or repeated vertices).
   The OSMesa reference uses the same definition (docs/scene-format.md). */
static void face_normal(const fxr_host_mesh *m, uint32_t f, int newell, double n[3])
{
    uint32_t s = m->face_start[f], c = m->face_start[f + 1] - s;
    const uint32_t *v = m->face_idx + s;
    n[0] = n[1] = n[2] = 0;
    if (!newell && c >= 3) {
        const double *p0 = m->pos[v[0]], *p1 = m->pos[v[1]], *p2 = m->pos[v[2]];
        double a[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
        double b[3] = { p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2] };
        n[0] = a[1] * b[2] - a[2] * b[1];
        n[1] = a[2] * b[0] - a[0] * b[2];
        n[2] = a[0] * b[1] - a[1] * b[0];
        if (n[0] != 0 || n[1] != 0 || n[2] != 0)
            return;
    }
    for (uint32_t i = 0; i < c; i++) {
        const double *p = m->pos[v[i]], *q = m->pos[v[(i + 1) % c]];
        n[0] += (p[1] - q[1]) * (p[2] + q[2]);
        n[1] += (p[2] - q[2]) * (p[0] + q[0]);
        n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
}

/* The mesh frame: positions are stored as (p - c) / 2^k, with c the centre
   of the bounding box (on the Q16.16 grid) and the smallest k that puts
   every stored coordinate in [-1, 1]. */
typedef struct { double c[3]; double scale; } mesh_frame;

static void frame_of(const fxr_host_mesh *m, mesh_frame *fr)
{
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int a = 0; a < 3; a++) {
            double x = m->pos[v][a];
            if (v == 0 || x < lo[a]) lo[a] = x;
            if (v == 0 || x > hi[a]) hi[a] = x;
        }
    double h = 0;
    for (int a = 0; a < 3; a++) {
        fr->c[a] = floor((lo[a] + hi[a]) * 0.5 * 65536.0 + 0.5) / 65536.0;
        double e = fmax(hi[a] - fr->c[a], fr->c[a] - lo[a]);
        if (e > h)
            h = e;
    }
    int k = 0;
    if (h > 0) {
        double f = frexp(h, &k);      /* h = f 2^k, f in [0.5, 1) */
        if (f == 0.5)
            k--;                       /* h is a power of two: h / 2^k = 1 */
    }
    fr->scale = ldexp(1.0, k);
}

/* Whether polygon edge i -> j (local corner numbers of an n-gon) is an edge
   of the polygon's outline (GL's edge flag), not an inner diagonal. */
static int outline_edge(uint32_t i, uint32_t j, uint32_t n)
{
    return j == (i + 1) % n || i == (j + 1) % n;
}

/* (s, t) times texscale -> Q16.16 */
static int tc_of(fxr_q16 *out, const double *uv, const double *scale)
{
    return q16(uv[0] * scale[0], &out[0]) && q16(uv[1] * scale[1], &out[1]);
}

static int build_mesh(fxr_bridge_scene *b, uint32_t oi, const fxr_host_object *ho, const mesh_frame *fr,
                      const char *path, char *err, size_t errlen)
{
    const fxr_host_mesh *hm = &ho->mesh;
    fxr_mesh *m = &b->meshes[oi];
    uint32_t ntris = 0, maxpoly = 3;
    for (uint32_t f = 0; f < hm->nfaces; f++) {
        uint32_t n = hm->face_start[f + 1] - hm->face_start[f];
        if (n > FXR_MESH_MAX_POLY)
            return fail(err, errlen, "%s:%d: face %u has %u vertices, more than the %d the core triangulates (FXR_MESH_MAX_POLY)",
                        path, ho->line, f, n, FXR_MESH_MAX_POLY);
        if (n >= 3)
            ntris += n - 2;
        if (n > maxpoly)
            maxpoly = n;
    }
    int smooth = ho->shading != HS_SHADE_FLAT;
    int vertex_normals = smooth && ho->normals == HS_NORMALS_VERTEX;
    int colors = ho->colors == HS_COLORS_VERTEX;
    if (colors && !hm->color)
        return fail(err, errlen, "%s:%d: 'colors vertex' on a mesh without per-vertex colours", path,
                    ho->colors_line ? ho->colors_line : ho->line);
    /* face normals with smooth shading: every triangle gets its own three
       vertices carrying the face normal (as the GL reference does) */
    int unshare = smooth && !vertex_normals;
    /* textured: texture coordinates per vertex (Q16.16, times texscale);
       per-corner coordinates (the cube) give every polygon corner its own
       vertex (fxr_host_core_verts counts the same) */
    int textured = ho->texture >= 0;
    int corner = textured && hm->corner_uv && !unshare;
    int shared = !unshare && !corner;
    /* flat shading takes the colour of a triangle's last (provoking)
       vertex: a triangle of a larger polygon gets a copy of its last corner
       carrying the polygon's colour, that of the polygon's last vertex */
    int flat_colors = !smooth && colors;
    uint64_t want = fxr_host_core_verts(ho);
    if (want > FXR_HS_MAX_MESH_VERTS)
        return fail(err, errlen, "%s:%d: %llu vertices: more than FXR_INDEX_BITS=%d allows", path, ho->line,
                    (unsigned long long)want, FXR_INDEX_BITS);
    uint32_t nverts = (uint32_t)want;
    fxr_vec3 *qpos = calloc(hm->nverts ? hm->nverts : 1, sizeof *qpos);   /* source vertices in the mesh frame */
    fxr_vec3 *ppos = malloc(maxpoly * sizeof *ppos);
    uint32_t *pidx = malloc((maxpoly + 1) * sizeof *pidx);
    fxr_index *ptri = malloc(3 * (maxpoly - 2) * sizeof *ptri);
    int32_t *scratch = malloc(fxr_mesh_scratch_words(maxpoly) * sizeof *scratch);
    b->pos[oi] = calloc(nverts ? nverts : 1, sizeof(fxr_vec3));
    b->idx[oi] = calloc(ntris ? 3 * (size_t)ntris : 1, sizeof(fxr_index));
    b->fnrm[oi] = calloc(ntris ? ntris : 1, sizeof(fxr_vec3q14));
    b->edges[oi] = calloc(ntris ? ntris : 1, 1);
    if (smooth)
        b->nrm[oi] = calloc(nverts ? nverts : 1, sizeof(fxr_vec3q14));
    if (colors)
        b->col[oi] = calloc(nverts ? 3 * (size_t)nverts : 1, 1);
    if (textured)
        b->tc[oi] = calloc(nverts ? 2 * (size_t)nverts : 1, sizeof(fxr_q16));
    uint32_t *src_of = calloc(nverts ? nverts : 1, sizeof *src_of);   /* core vertex -> mesh vertex */
    int e = 0;
    if (!qpos || !ppos || !pidx || !ptri || !scratch || !b->pos[oi] || !b->idx[oi] || !b->fnrm[oi] || !b->edges[oi] ||
        (smooth && !b->nrm[oi]) || (colors && !b->col[oi]) || (textured && !b->tc[oi]) || !src_of) {
        e = fail(err, errlen, "%s:%d: out of memory", path, ho->line);
        goto done;
    }
    for (uint32_t v = 0; v < hm->nverts; v++) {
        double p[3];
        for (int a = 0; a < 3; a++)
            p[a] = (hm->pos[v][a] - fr->c[a]) / fr->scale;
        if (!vec3(&qpos[v], p)) {   /* cannot happen: |p| <= 1 */
            e = fail(err, errlen, "%s:%d: vertex %u outside the Q16.16 range", path, ho->line, v);
            goto done;
        }
    }
    if (shared) {
        memcpy(b->pos[oi], qpos, hm->nverts * sizeof *qpos);
        if (colors)
            memcpy(b->col[oi], hm->color, 3 * (size_t)hm->nverts);
        for (uint32_t v = 0; v < hm->nverts; v++) {
            src_of[v] = v;
            if (textured && !tc_of(b->tc[oi] + 2 * (size_t)v, hm->uv[v], ho->texscale)) {
                e = fail(err, errlen, "%s:%d: texture coordinate of vertex %u outside the Q16.16 range", path, ho->line, v);
                goto done;
            }
        }
    }
    uint32_t t = 0, extra = hm->nverts, cbase = 0;
    if (corner) {
        extra = 0;
        for (uint32_t f = 0; f < hm->nfaces; f++)
            if (hm->face_start[f + 1] - hm->face_start[f] >= 3)
                extra += hm->face_start[f + 1] - hm->face_start[f];
    }
    for (uint32_t f = 0; f < hm->nfaces; f++) {
        uint32_t s0 = hm->face_start[f], nv = hm->face_start[f + 1] - s0;
        const uint32_t *fv = hm->face_idx + s0;
        if (nv < 3)
            continue;
        /* the core's own triangulation (fxr_mesh_triangulate: fan when
           convex, ear clipping when concave) of this polygon, in local
           corner numbers so each edge is known to be outline or diagonal */
        uint32_t pt = 0;
        uint32_t pstart[2] = {0, nv};
        for (uint32_t k = 0; k < nv; k++) {
            ppos[k] = qpos[fv[k]];
            pidx[k] = k;
        }
        int r = fxr_mesh_triangulate(ppos, nv, pstart, pidx, 1, ptri, nv - 2, &pt, scratch, fxr_mesh_scratch_words(maxpoly));
        if (r != FXR_OK || pt != nv - 2) {
            e = fail(err, errlen, "%s:%d: face %u: the core's triangulation failed (%d)", path, ho->line, f, r);
            goto done;
        }
        double fn[3];
        face_normal(hm, f, ho->normals == HS_NORMALS_NEWELL, fn);
        const uint8_t *fcol = colors ? hm->color[fv[nv - 1]] : NULL;
        for (uint32_t k = 0; k < pt; k++, t++) {
            uint32_t c3[3] = {ptri[3 * k], ptri[3 * k + 1], ptri[3 * k + 2]};
            unit14(&b->fnrm[oi][t], fn[0], fn[1], fn[2]);
            b->edges[oi][t] = (uint8_t)((outline_edge(c3[0], c3[1], nv) ? 1u : 0u) |
                                        (outline_edge(c3[1], c3[2], nv) ? 2u : 0u) |
                                        (outline_edge(c3[2], c3[0], nv) ? 4u : 0u));
            for (int c = 0; c < 3; c++) {
                uint32_t src = fv[c3[c]];
                uint32_t dst = src;
                const double *uv = textured ? (hm->corner_uv ? hm->corner_uv[s0 + c3[c]] : hm->uv[src]) : NULL;
                int fresh = 0;
                if (unshare) {
                    dst = 3 * t + (uint32_t)c;
                    b->pos[oi][dst] = qpos[src];
                    b->nrm[oi][dst] = b->fnrm[oi][t];
                    if (colors)
                        memcpy(&b->col[oi][3 * (size_t)dst], hm->color[src], 3);
                    fresh = 1;
                } else if (flat_colors && nv > 3 && c == 2) {
                    dst = extra++;
                    b->pos[oi][dst] = qpos[src];
                    memcpy(&b->col[oi][3 * (size_t)dst], fcol, 3);
                    fresh = 1;
                } else if (corner) {
                    dst = cbase + c3[c];
                    b->pos[oi][dst] = qpos[src];
                    if (colors)
                        memcpy(&b->col[oi][3 * (size_t)dst], hm->color[src], 3);
                    fresh = 1;
                }
                if (fresh) {
                    src_of[dst] = src;
                    if (textured && !tc_of(b->tc[oi] + 2 * (size_t)dst, uv, ho->texscale)) {
                        e = fail(err, errlen, "%s:%d: texture coordinate of face %u outside the Q16.16 range", path, ho->line, f);
                        goto done;
                    }
                }
                b->idx[oi][3 * t + c] = (fxr_index)dst;
            }
        }
        cbase += nv;
    }
    if (vertex_normals && hm->normal) {
        for (uint32_t v = 0; v < nverts; v++)
            unit14(&b->nrm[oi][v], hm->normal[src_of[v]][0], hm->normal[src_of[v]][1], hm->normal[src_of[v]][2]);
    } else if (vertex_normals) {
        /* the sum of the unit normals of the polygons at each vertex
           (Newell's, so it does not depend on how a polygon is cut into
           triangles; degenerate polygons add nothing), normalised */
        double (*vn)[3] = calloc(hm->nverts ? hm->nverts : 1, sizeof *vn);
        if (!vn) {
            e = fail(err, errlen, "%s:%d: out of memory", path, ho->line);
            goto done;
        }
        for (uint32_t f = 0; f < hm->nfaces; f++) {
            double fn[3];
            face_normal(hm, f, 1, fn);
            norm3(fn);
            for (uint32_t k = hm->face_start[f]; k < hm->face_start[f + 1]; k++)
                for (int a = 0; a < 3; a++)
                    vn[hm->face_idx[k]][a] += fn[a];
        }
        for (uint32_t v = 0; v < nverts; v++)
            unit14(&b->nrm[oi][v], vn[src_of[v]][0], vn[src_of[v]][1], vn[src_of[v]][2]);
        free(vn);
    }
    m->positions = b->pos[oi];
    m->normals = smooth ? b->nrm[oi] : NULL;
    m->indices = b->idx[oi];
    m->face_normals = b->fnrm[oi];
    m->edge_flags = b->edges[oi];
    m->nverts = nverts;
    m->ntris = t;
    m->colors = colors ? b->col[oi] : NULL;
    m->texcoords = textured ? b->tc[oi] : NULL;
    if (nverts > b->max_verts)
        b->max_verts = nverts;
    b->sum_verts += nverts;
done:
    free(qpos); free(ppos); free(pidx); free(ptri); free(scratch); free(src_of);
    return e;
}

/* ---- textures -------------------------------------------------------- */

/* Every host texture as an fxr_texture: the host's levels (texture_host.c),
   copied into one allocation per texture. */
static int build_textures(fxr_bridge_scene *b, const fxr_host_scene *s, const char *path, char *err, size_t errlen)
{
    int nt = s->ntextures;
    b->ntextures = nt;
    b->textures = calloc(nt ? (size_t)nt : 1, sizeof *b->textures);
    b->tex_levels = calloc(nt ? (size_t)nt : 1, sizeof *b->tex_levels);
    b->tex_data = calloc(nt ? (size_t)nt : 1, sizeof *b->tex_data);
    b->tex_palette = calloc(nt ? (size_t)nt : 1, sizeof *b->tex_palette);
    if (!b->textures || !b->tex_levels || !b->tex_data || !b->tex_palette)
        return fail(err, errlen, "%s: out of memory", path);
    static const uint8_t fmt_of[] = { FXR_TEX_RGB565, FXR_TEX_RGB888, FXR_TEX_XRGB8888, FXR_TEX_L8, FXR_TEX_P4, FXR_TEX_P8 };
    for (int i = 0; i < nt; i++) {
        const fxr_host_texture *ht = &s->textures[i];
        fxr_texture *t = &b->textures[i];
        int fmt = fmt_of[ht->format];
        uint32_t w = (uint32_t)ht->width, h = (uint32_t)ht->height;
        int nl = ht->nlevels;
        size_t total = ht->level_off[nl - 1] + (size_t)ht->level_stride[nl - 1] * ((h >> (nl - 1)) ? (h >> (nl - 1)) : 1u);
        uint8_t *data = malloc(total ? total : 1);
        if (!data)
            return fail(err, errlen, "%s:%d: out of memory for texture '%s'", path, ht->line, ht->name);
        b->tex_data[i] = data;
        memcpy(data, ht->texels, total);
        for (int k = 0; k < nl; k++) {
            fxr_tex_level *l = &b->tex_levels[i][k];
            l->texels = data + ht->level_off[k];
            l->width = (uint16_t)(w >> k ? w >> k : 1);
            l->height = (uint16_t)(h >> k ? h >> k : 1);
            l->stride = ht->level_stride[k];
        }
        memcpy(b->tex_palette[i], ht->palette, sizeof b->tex_palette[i]);
        t->levels = b->tex_levels[i];
        t->palette = (fmt == FXR_TEX_P4 || fmt == FXR_TEX_P8) ? b->tex_palette[i] : NULL;
        t->format = (uint8_t)fmt;
        t->nlevels = (uint8_t)nl;
        t->filter = (uint8_t)(ht->filter ? FXR_TEX_LINEAR : FXR_TEX_NEAREST);
        t->wrap_s = t->wrap_t = (uint8_t)(ht->wrap ? FXR_TEX_CLAMP : FXR_TEX_REPEAT);
        int ce = fxr_texture_check(t);
        if (ce)
            return fail(err, errlen, "%s:%d: texture '%s': the core cannot sample it (%s)", path, ht->line, ht->name,
                        ce == FXR_ERR_FORMAT ? "its format, filter or mipmaps are compiled out" : "bad texture");
    }
    return 0;
}

size_t fxr_bridge_compact_size(const fxr_mesh *m)
{
    return 3 * ((size_t)m->nverts * (1u + (m->normals != NULL)) + (size_t)m->ntris * (m->face_normals != NULL));
}

uint32_t fxr_bridge_compact_mesh(fxr_mesh *m, int16_t *c16)
{
    int64_t lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0}, off[3] = {0, 0, 0};
    const fxr_vec3 *p = m->positions;
    for (uint32_t v = 0; v < m->nverts; v++) {
        int32_t c[3] = { p[v].x, p[v].y, p[v].z };
        for (int a = 0; a < 3; a++) {
            if (v == 0 || c[a] < lo[a]) lo[a] = c[a];
            if (v == 0 || c[a] > hi[a]) hi[a] = c[a];
        }
    }
    /* per axis, the smallest shift k with every (c - off) / 2^k, rounded,
       in int16 (clamping the extremes of a box exactly 2^16 steps wide, as
       the bridge's [-1, 1] frame makes them, to use one step less was
       measured worse: every cube corner moves) */
    int k[3];
    uint32_t step = 1;
    for (int a = 0; a < 3; a++) {
        off[a] = lo[a] + ((hi[a] - lo[a]) >> 1);
        for (k[a] = 0;; k[a]++) {
            int64_t r = (int64_t)1 << k[a] >> 1;
            if (((lo[a] - off[a] + r) >> k[a]) >= -32768 && ((hi[a] - off[a] + r) >> k[a]) <= 32767)
                break;
        }
        if (((uint32_t)1 << k[a]) > step)
            step = (uint32_t)1 << k[a];
    }
    int16_t *q = c16;
    for (uint32_t v = 0; v < m->nverts; v++) {
        int64_t c[3] = { p[v].x, p[v].y, p[v].z };
        for (int a = 0; a < 3; a++)
            *q++ = (int16_t)((c[a] - off[a] + ((int64_t)1 << k[a] >> 1)) >> k[a]);
    }
    m->positions16 = c16;
    m->pos_offset.x = (int32_t)off[0];
    m->pos_offset.y = (int32_t)off[1];
    m->pos_offset.z = (int32_t)off[2];
    for (int a = 0; a < 3; a++)
        m->pos_exp[a] = (int8_t)(k[a] - 16);
    m->positions = NULL;
    if (m->normals) {
        m->normals16 = q;
        for (uint32_t v = 0; v < m->nverts; v++) {
            *q++ = (int16_t)m->normals[v].x; *q++ = (int16_t)m->normals[v].y; *q++ = (int16_t)m->normals[v].z;
        }
        m->normals = NULL;
    }
    if (m->face_normals) {
        m->face_normals16 = q;
        for (uint32_t t = 0; t < m->ntris; t++) {
            *q++ = (int16_t)m->face_normals[t].x; *q++ = (int16_t)m->face_normals[t].y;
            *q++ = (int16_t)m->face_normals[t].z;
        }
        m->face_normals = NULL;
    }
    return step;
}

static int compact_all(fxr_bridge_scene *b)
{
    b->c16 = calloc(b->scene.nobjects ? b->scene.nobjects : 1, sizeof *b->c16);
    if (!b->c16)
        return 1;
    for (uint32_t i = 0; i < b->scene.nobjects; i++) {
        fxr_mesh *m = &b->meshes[i];
        size_t n = fxr_bridge_compact_size(m);
        if (!(b->c16[i] = malloc(n ? n * sizeof(int16_t) : 1)))
            return 1;
        fxr_bridge_compact_mesh(m, b->c16[i]);
    }
    return 0;
}

/* Largest |eye-space coordinate| of the object's vertices, in double. */
static double eye_extent(const fxr_host_mesh *m, const dmat4 *MV)
{
    double mx = 0;
    for (uint32_t v = 0; v < m->nverts; v++) {
        double e[3];
        dm_point(MV, m->pos[v], e);
        for (int a = 0; a < 3; a++)
            if (!(fabs(e[a]) <= mx))
                mx = fabs(e[a]);
    }
    return mx;
}

int fxr_bridge_build(fxr_bridge_scene *b, const fxr_host_scene *s, const char *path, char *err, size_t errlen)
{
    memset(b, 0, sizeof *b);
    fxr_scene *fs = &b->scene;
    uint32_t n = (uint32_t)s->nobjects;
    int cl = s->camera_line;
    if (s->nlights > FXR_MAX_LIGHTS)
        return fail(err, errlen, "%s:%d: %d lights: the core is built with FXR_MAX_LIGHTS=%d", path,
                    s->lights[FXR_MAX_LIGHTS - 1].line, s->nlights, FXR_MAX_LIGHTS);
    if (s->width < 1 || s->height < 1 || s->width > FXR_MAX_FB_DIM || s->height > FXR_MAX_FB_DIM)
        return fail(err, errlen, "%s:%d: size %dx%d: the core draws 1..%d pixels per side (FXR_MAX_FB_DIM)", path,
                    s->size_line, s->width, s->height, (int)FXR_MAX_FB_DIM);
    b->objects = calloc(n ? n : 1, sizeof *b->objects);
    b->meshes = calloc(n ? n : 1, sizeof *b->meshes);
    b->materials = calloc(n ? n : 1, sizeof *b->materials);
    b->shininess = calloc(n ? n : 1, sizeof *b->shininess);
    b->pos = calloc(n ? n : 1, sizeof *b->pos);
    b->nrm = calloc(n ? n : 1, sizeof *b->nrm);
    b->fnrm = calloc(n ? n : 1, sizeof *b->fnrm);
    b->idx = calloc(n ? n : 1, sizeof *b->idx);
    b->edges = calloc(n ? n : 1, sizeof *b->edges);
    b->col = calloc(n ? n : 1, sizeof *b->col);
    b->tc = calloc(n ? n : 1, sizeof *b->tc);
    fs->nobjects = n;
    if (!b->objects || !b->meshes || !b->materials || !b->shininess || !b->pos || !b->nrm || !b->fnrm || !b->idx ||
        !b->edges || !b->col || !b->tc) {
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
        return fail(err, errlen, "%s:%d: camera outside the Q16.16 range (eye, target and up within +-32767)", path, cl);
    }
    dmat4 V;
    view_matrix(&V, s);
    for (int i = 3; i < 12; i += 4)
        if (!(fabs(V.m[i]) < 32767.0)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: camera: the view matrix's translation %g is outside the Q16.16 range "
                                     "(the eye is too far from the world origin)", path, cl, V.m[i]);
        }
    if (!fxr_mat4_look_at(&fs->view, &eye, &target, &up)) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s:%d: camera: eye equals target or up is parallel to the view direction", path, cl);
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
        return fail(err, errlen, "%s:%d: camera volume not representable in Q16.16 (near %g far %g)", path, cl, s->znear, s->zfar);
    }
    {
        /* The depth row from the scene's own near and far, computed in double
           and rounded once into Q32.32 (transform.h): the Q16.16 n and f the
           core builder saw are not the scene's numbers (near 0.01 is
           0.0099945 in Q16.16, a 1-LSB depth bias at close range). */
        double n = s->znear, f = s->zfar, A, B;
        if (s->ortho) { A = -2.0 / (f - n); B = -(f + n) / (f - n); }
        else { A = -(f + n) / (f - n); B = -2.0 * f * n / (f - n); }
        if (!(fabs(A) < 2147483648.0 && fabs(B) < 2147483648.0)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: camera: depth range coefficients not representable (near %g far %g)", path, cl,
                        s->znear, s->zfar);
        }
        fs->proj.za = (int64_t)llround(A * 4294967296.0);
        fs->proj.zb = (int64_t)llround(B * 4294967296.0);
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
        if (!vec3(&w.position, hl->pos)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: light position outside the Q16.16 range (+-32767)", path, hl->line);
        }
        if (!q16(hl->att[0], &w.kc) || !q16(hl->att[1], &w.kl) || !q16(hl->att[2], &w.kq)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: light attenuation outside the Q16.16 range (at most 32767)", path, hl->line);
        }
        if (w.type != FXR_LIGHT_DIRECTIONAL) {
            double pe[3];
            dm_point(&V, hl->pos, pe);
            double mx = fmax(fabs(pe[0]), fmax(fabs(pe[1]), fabs(pe[2])));
            if (!(mx <= FXR_EYE_COORD_MAX)) {
                fxr_bridge_free(b);
                return fail(err, errlen, "%s:%d: light position reaches eye-space coordinate %.6g, beyond the core's "
                                         "range of +-%d (FXR_EYE_COORD_MAX)", path, hl->line, mx, FXR_EYE_COORD_MAX);
            }
        }
        unit14(&w.to_light, -hl->dir[0], -hl->dir[1], -hl->dir[2]);
        unit14(&w.spot_dir, hl->dir[0], hl->dir[1], hl->dir[2]);
        rgb14(&w.color, hl->color);
        rgb14(&w.ambient, hl->ambient);
        if (w.type == FXR_LIGHT_SPOT) {
            fxr_q16 cut, ex;
            if (!q16(hl->cutoff_deg, &cut) || !q16(hl->exponent, &ex) || !fxr_pow_table_build(&b->spot_tables[i], ex)) {
                fxr_bridge_free(b);
                return fail(err, errlen, "%s:%d: spot cutoff/exponent not representable", path, hl->line);
            }
            w.spot_cos_cutoff = fxr_q14_from_q16(fxr_cos(fxr_angle_from_deg(cut)));
            w.spot_exp = &b->spot_tables[i];
        }
        fxr_light_to_eye(&L->light[i], &w, &fs->view);
    }
    fs->lighting = L;
    if (build_textures(b, s, path, err, errlen)) {
        fxr_bridge_free(b);
        return 2;
    }

    for (uint32_t i = 0; i < n; i++) {
        const fxr_host_object *ho = &s->objects[i];
        const fxr_host_material *hm = &s->materials[ho->material];
        fxr_object *o = &b->objects[i];
        fxr_material *m = &b->materials[i];
        dmat4 M, MV;
        mesh_frame fr;
        model_matrix(&M, ho);
        dm_mul(&MV, &V, &M);
        double ext = eye_extent(&ho->mesh, &MV);
        if (!(ext <= FXR_EYE_COORD_MAX)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: object reaches eye-space coordinate %.6g, beyond the core's range of +-%d "
                                     "(FXR_EYE_COORD_MAX): scale it down or move the camera closer", path, ho->line,
                        ext, FXR_EYE_COORD_MAX);
        }
        frame_of(&ho->mesh, &fr);
        dm_post_ts(&M, fr.c, fr.scale, fr.scale, fr.scale);
        int e = build_mesh(b, i, ho, &fr, path, err, errlen);
        if (!e && !dm_q16(&o->model, &M))
            e = fail(err, errlen, "%s:%d: transform outside the Q16.16 range", path, ho->line);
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
            return fail(err, errlen, "%s:%d: shininess %g not supported", path, hm->line, hm->shininess);
        }
        m->shininess = (m->specular.r | m->specular.g | m->specular.b) ? &b->shininess[i] : NULL;
        o->mesh = &b->meshes[i];
        o->material = m;
        o->shading = ho->shading == HS_SHADE_FLAT ? FXR_SHADING_FLAT : ho->shading == HS_SHADE_PHONG ? FXR_SHADING_PHONG : FXR_SHADING_GOURAUD;
        o->mode = ho->mode == HS_MODE_LINE ? FXR_MODE_LINE : ho->mode == HS_MODE_POINT ? FXR_MODE_POINT : FXR_MODE_FILL;
        o->colors = ho->colors == HS_COLORS_VERTEX ? FXR_COLORS_VERTEX : FXR_COLORS_MATERIAL;
        o->texture = ho->texture >= 0 ? &b->textures[ho->texture] : NULL;
        o->tex_env = (uint8_t)(ho->tex_env == HS_TEXENV_REPLACE ? FXR_TEX_REPLACE : FXR_TEX_MODULATE);
        if (!q16(ho->offset_factor, &o->offset_factor) || !q16(ho->offset_units, &o->offset_units)) {
            fxr_bridge_free(b);
            return fail(err, errlen, "%s:%d: polygon offset outside the Q16.16 range", path, ho->line);
        }
    }
    fs->objects = b->objects;
    if (s->compact && compact_all(b)) {
        fxr_bridge_free(b);
        return fail(err, errlen, "%s: out of memory", path);
    }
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
