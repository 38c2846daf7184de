/* fxr-bake: scene file -> C source for firmware.
 *
 *   fxr-bake [--compact] SCENE NAME OUT_DIR [--spin N] [--scratch BYTES --rows R[,R...]]
 *
 * --compact writes the meshes in the core's compact form (fxr_mesh.
 * positions16: int16 positions with a per-mesh offset and power-of-two
 * steps, int16 normals), half the bytes of positions and normals; its error
 * is measured by make test-golden-compact (docs/performance.md).
 *
 * Writes OUT_DIR/NAME_scene.c (the fixed-point scene as const data: meshes,
 * texture coordinates, textures (every level's texels in the format the
 * scene's `texture ... format` chose), materials, power tables, eye-space
 * lights, camera; all in flash) and
 * OUT_DIR/NAME_config.h (an FXR_CONFIG_FILE that compiles out what the scene
 * does not use).  The data is exactly what fxr-render renders (both come
 * from fxr_bridge_build), so a baked scene gives the same pixels.
 *
 * What the config leaves out is proven for the frames it covers: the scene
 * as baked and, with --spin N, each of the N frames of the firmware's
 * animation (ports/fw/examples/scene.c: frame k turns every object about
 * the world y axis, model' = R_y(k/N of a turn) * model, with the core's
 * own fxr_mat4_rotate and fxr_mat4_mul; N divides 65536).  Proofs:
 *   - the clipper: every vertex of every object in every frame is inside
 *     the near/far planes and the guard band with a margin, in exact
 *     128-bit integer arithmetic on the Q16.16 matrices (clip_proof());
 *   - the fast and general triangle paths, the normal matrix: every frame
 *     rendered with the full core, fxr_stats.paths says what it needed;
 *   - the memory modes (--scratch, --rows: the caller's vertex scratch and
 *     band heights): the modes fxr_render can pick for those sizes.
 * A frame outside what the config covers may need what is compiled out;
 * fxr_render then returns FXR_ERR_FORMAT (or FXR_ERR_SCRATCH), never a
 * different picture.
 * Exit 0 ok, 2 bad input (message names the file and line), 1 other failure;
 * nothing is written on bad input.
 */
#define _POSIX_C_SOURCE 200809L
#include "bridge_build.h"
#include "bake/spin.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_vec3(FILE *f, const char *name, const fxr_vec3 *v, uint32_t n)
{
    fprintf(f, "static const fxr_vec3 %s[%u] = {\n", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "    {%d, %d, %d},\n", v[i].x, v[i].y, v[i].z);
    if (!n) fprintf(f, "    {0, 0, 0}\n");
    return fprintf(f, "};\n") < 0;
}

static int write_vec3q14(FILE *f, const char *name, const fxr_vec3q14 *v, uint32_t n)
{
    fprintf(f, "static const fxr_vec3q14 %s[%u] = {\n", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "    {%d, %d, %d},\n", v[i].x, v[i].y, v[i].z);
    if (!n) fprintf(f, "    {0, 0, 0}\n");
    return fprintf(f, "};\n") < 0;
}

static int write_i16(FILE *f, const char *name, const int16_t *v, uint32_t n)
{
    fprintf(f, "static const int16_t %s[%u] = {", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "%s%d,", i % 12 == 0 ? "\n    " : " ", v[i]);
    if (!n) fprintf(f, "\n    0");
    return fprintf(f, "\n};\n") < 0;
}

static void write_rgb14(FILE *f, const fxr_rgb14 *c)
{
    fprintf(f, "{%d, %d, %d}", c->r, c->g, c->b);
}

static void write_pow(FILE *f, const char *name, const fxr_pow_table *t)
{
    fprintf(f, "static const fxr_pow_table %s = {\n    {", name);
    for (int i = 0; i <= FXR_POW_TABLE_SIZE; i++)
        fprintf(f, "%s%u,", i % 16 == 0 ? "\n     " : " ", t->v[i]);
    /* exponent, then the lookup mapping (x0, mul, pshift): without them
       every lookup would read entry 0 */
    fprintf(f, "\n    },\n    %d, %d, %uu, %u\n};\n", t->exponent, t->x0, t->mul, t->pshift);
}

static void write_mat4(FILE *f, const fxr_mat4 *m)
{
    fprintf(f, "{{");
    for (int i = 0; i < 16; i++)
        fprintf(f, "%s%d", i ? ", " : "", m->m[i]);
    fprintf(f, "}}");
}

/* ---- what the frames need --------------------------------------------- */

typedef struct {
    int spin;                        /* frames of the spin (0: none) */
    long scratch;                    /* the caller's vertex scratch, bytes (-1: not given) */
    int nrows, rows[8];              /* band heights the caller renders with */
} bake_opts;

/* Every frame rendered with the full core (this program's libfxr, every
   option on): the OR of fxr_stats.paths.  Returns 0 or an fxr_render error. */
static int frame_paths(const fxr_scene *s, int spin, uint32_t *paths)
{
    enum { ROWS = 16 };
    fxr_object *objs = calloc(s->nobjects ? s->nobjects : 1, sizeof *objs);
    uint16_t *color = malloc((size_t)s->width * ROWS * 2), *depth = malloc((size_t)s->width * ROWS * 2);
    uint32_t sb = fxr_render_scratch_bytes(s, ROWS);
    void *scratch = malloc(sb ? sb : 1);
    int r = 0;
    *paths = 0;
    if (!objs || !color || !depth || !scratch)
        r = FXR_ERR_ARG;
    for (int f = 0; r == 0 && f <= spin; f++) {
        fxr_scene sc = *s;
        for (uint32_t i = 0; i < s->nobjects; i++) {
            objs[i] = s->objects[i];
            fxr_bake_frame_model(&objs[i].model, &s->objects[i].model, f, spin);
        }
        sc.objects = objs;
        fxr_target t;
        memset(&t, 0, sizeof t);
        t.band.color = color; t.band.depth = depth; t.band.width = s->width; t.band.height = ROWS;
        t.band.stride = s->width * 2; t.band.format = FXR_FMT_RGB565;
        t.scratch = scratch; t.scratch_bytes = sb;
        fxr_stats st;
        r = fxr_render(&sc, &t, &st);
        *paths |= st.paths;
    }
    free(objs); free(color); free(depth); free(scratch);
    return r;
}

/* ---- the clipper: exact proof that no vertex needs it ------------------- */

typedef __int128 i128;

static int mul_ok(i128 a, i128 b, i128 *o) { return !__builtin_mul_overflow(a, b, o); }
static int add_ok(i128 a, i128 b, i128 *o) { return !__builtin_add_overflow(a, b, o); }
static i128 iabs(i128 v) { return v < 0 ? -v : v; }

/* o = A v for a 4x4 A and a 4-vector v, exactly; false on overflow */
static int mat_vec(i128 o[4], const i128 A[4][4], const i128 v[4])
{
    for (int i = 0; i < 4; i++) {
        i128 acc = 0, t;
        for (int k = 0; k < 4; k++)
            if (!mul_ok(A[i][k], v[k], &t) || !add_ok(acc, t, &acc))
                return 0;
        o[i] = acc;
    }
    return 1;
}

/* d (2^16) >= t + ceil(4 w 2^16 / den): the plane distance d beats the
   error scale t (2^-16 of its terms) and 4 units of the window
   coordinate's rounding (one unit = w / den in clip units) */
static int plane_ok(i128 d, i128 t, i128 w, i128 den)
{
    i128 lhs, q;
    if (!mul_ok(d, (i128)1 << 16, &lhs) || !mul_ok(w, (i128)4 << 16, &q))
        return 0;
    q = (q + den - 1) / den;
    return lhs - t >= q;
}

/* Why a vertex is not proven inside: "" when it is. */
static const char *vertex_inside(const i128 A[4][4], const i128 B[4][4], const i128 pv[4], i128 ps, int32_t kx, int32_t ky)
{
    /* p~ = (x, y, z, 1) in Q16.16 (times 2^E for a compact mesh with steps
       below 2^-16, see clip_proof); clip c = A p~ at 2^-80, and the error
       scale T_i = (row sum of |P| |V| |M|)_i * ps, ps >= sum |p~|, the same
       scale: every rounding of the core's set-up (31-bit mantissas, 30-bit
       rows) and of the reciprocal is far below 2^-16 of T */
    i128 c[4], T[4];
    if (!mat_vec(c, A, pv))
        return "clip coordinates overflow 128 bits";
    for (int i = 0; i < 4; i++) {
        i128 rs = B[i][0] + B[i][1] + B[i][2] + B[i][3];
        if (!mul_ok(rs, ps, &T[i]))
            return "error bound overflows 128 bits";
    }
    const i128 G = FXR_GUARD_BAND;
    i128 x = c[0], y = c[1], z = c[2], w = c[3], gw, gt;
    if (!(w > 0 && plane_ok(w, T[3], 0, 1)))
        return "w is not safely positive (the vertex is behind or at the eye plane)";
    if (!plane_ok(z + w, T[2] + T[3], w, (i128)1 << 20) || !plane_ok(w - z, T[2] + T[3], w, (i128)1 << 20))
        return "outside (or too close to) the near or far plane";
    if (!mul_ok(G, w, &gw) || !mul_ok(G, T[3], &gt))
        return "guard band bound overflows 128 bits";
    if (!plane_ok(gw + x, gt + T[0], w, kx) || !plane_ok(gw - x, gt + T[0], w, kx))
        return "outside (or too close to) the guard band in x";
    if (!plane_ok(gw + y, gt + T[1], w, ky) || !plane_ok(gw - y, gt + T[1], w, ky))
        return "outside (or too close to) the guard band in y";
    return "";
}

/* 0 when every vertex of every object in every frame is proven projectable
   (no clipper needed); else 1 with the first counterexample in why. */
static int clip_proof(const fxr_scene *s, int spin, char *why, size_t n)
{
    /* P' rows at Q32.32: rows 0, 1, 3 of the Q16.16 matrix shifted, row 2
       (0, 0, za, zb) as vertex.c's proj_row takes it */
    i128 P[4][4], V[4][4];
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 4; k++) {
            P[i][k] = i == 2 ? (k == 2 ? (i128)s->proj.za : k == 3 ? (i128)s->proj.zb : 0)
                             : (i128)s->proj.m.m[4 * i + k] * 65536;
            V[i][k] = s->view.m[4 * i + k];
        }
    int32_t kx = s->width * (FXR_SUBPIXEL_ONE / 2), ky = s->height * (FXR_SUBPIXEL_ONE / 2);
    for (int f = 0; f <= spin; f++)
        for (uint32_t o = 0; o < s->nobjects; o++) {
            fxr_mat4 Mq;
            fxr_bake_frame_model(&Mq, &s->objects[o].model, f, spin);
            /* A = P' V M (2^-64) and B = |P'| |V| |M|, exactly */
            i128 VM[4][4], VMa[4][4], A[4][4], B[4][4], t;
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    i128 a = 0, b = 0;
                    for (int k = 0; k < 4; k++) {
                        a += V[i][k] * (i128)Mq.m[4 * k + j];      /* < 2^62 each */
                        b += iabs(V[i][k]) * iabs((i128)Mq.m[4 * k + j]);
                    }
                    VM[i][j] = a; VMa[i][j] = b;
                }
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    i128 a = 0, b = 0;
                    for (int k = 0; k < 4; k++) {
                        if (!mul_ok(P[i][k], VM[k][j], &t) || !add_ok(a, t, &a) ||
                            !mul_ok(iabs(P[i][k]), VMa[k][j], &t) || !add_ok(b, t, &b)) {
                            snprintf(why, n, "object %u: its matrices overflow 128 bits", o);
                            return 1;
                        }
                    }
                    A[i][j] = a; B[i][j] = b;
                }
            const fxr_mesh *m = s->objects[o].mesh;
            /* a compact mesh: p = offset + 2^e p16 per axis, exactly at
               Q16.16 times 2^E (E lifts the finest step to an integer);
               the core folds offset and steps into its matrices, so its
               rounding scales with |offset| + |2^e p16|, which ps takes */
            int E = 0;
            if (!m->positions)
                for (int k = 0; k < 3; k++)
                    if (-(m->pos_exp[k] + 16) > E) E = -(m->pos_exp[k] + 16);
            for (uint32_t v = 0; v < m->nverts; v++) {
                i128 pv[4], ps = 0;
                if (m->positions) {
                    pv[0] = m->positions[v].x; pv[1] = m->positions[v].y; pv[2] = m->positions[v].z;
                    for (int k = 0; k < 3; k++) ps += iabs(pv[k]);
                } else {
                    const int32_t off[3] = { m->pos_offset.x, m->pos_offset.y, m->pos_offset.z };
                    for (int k = 0; k < 3; k++) {
                        i128 st = (i128)m->positions16[3 * (size_t)v + k] * ((i128)1 << (m->pos_exp[k] + 16 + E));
                        pv[k] = ((i128)off[k] << E) + st;
                        ps += iabs((i128)off[k] << E) + iabs(st);
                    }
                }
                pv[3] = (i128)65536 << E;
                ps += pv[3];
                const char *r = vertex_inside((const i128 (*)[4])A, (const i128 (*)[4])B, pv, ps, kx, ky);
                if (*r) {
                    if (f == 0)
                        snprintf(why, n, "object %u vertex %u in the scene as baked: %s", o, v, r);
                    else
                        snprintf(why, n, "object %u vertex %u in spin frame %d: %s", o, v, f - 1, r);
                    return 1;
                }
            }
        }
    return 0;
}

/* ---- memory modes -------------------------------------------------------- */

#define BAKE_ALIGN8(n) (((n) + 7u) & ~(uint64_t)7u)

/* The modes fxr_render can take with `scratch` bytes and bands of `rows`
   rows, on any target: the chain binned, frame, object, cache, each mode
   "never" (it cannot fit), "certain" (it fits: the chain stops) or
   possible.  Binned and frame need the per-object set-up records, whose
   size depends on the target: this host's fxr_render_scratch_bytes (64-bit
   pointers, every option on: at least the target's) bounds them from
   above, the vertex records alone (no pointers) from below. */
static unsigned modes_for(const fxr_scene *s, long scratch, int rows, char *why, size_t n)
{
    uint64_t recs = 0, need = 0, ntris = 0;
    for (uint32_t i = 0; i < s->nobjects; i++) {
        uint64_t rb = s->objects[i].shading == FXR_SHADING_PHONG ? 44u : 24u;   /* fxr_vrec_pp, fxr_vrec */
        uint64_t b = s->objects[i].mesh->nverts * rb;
        recs += BAKE_ALIGN8(b);
        if (b > need) need = b;
        ntris += s->objects[i].mesh->ntris;
    }
    uint32_t nb = (uint32_t)((s->height + rows - 1) / rows);
    uint64_t ub_binned = fxr_render_scratch_bytes(s, rows);
    uint64_t links1 = BAKE_ALIGN8(ntris * 4 + 8), ub_frame = fxr_render_scratch_bytes(s, s->height) - links1;
    uint64_t sc = (uint64_t)scratch;
    unsigned m = 0;
    const char *pick = "cache (any scratch)";
    /* binned: only with more than one band (frame is compiled in whenever
       binned could be the choice with one band: see below) */
    if (nb > 1 && recs <= sc) {
        m |= FXR_RENDER_BINNED;
        if (ub_binned <= sc) { pick = "binned"; goto done; }
    }
    if (recs <= sc) {
        m |= FXR_RENDER_FRAME;
        if (ub_frame <= sc) { pick = "frame"; goto done; }
    }
    if (need <= sc) {
        m |= FXR_RENDER_OBJECT;
        if (need + 7 <= sc) { pick = "object"; goto done; }
    }
    m |= FXR_RENDER_CACHE;
done:
    snprintf(why, n, "%u-row bands: %s%s (binned needs at most %llu, frame %llu, object %llu)", rows, pick,
             strchr(pick, '(') ? "" : " fits", (unsigned long long)ub_binned, (unsigned long long)ub_frame,
             (unsigned long long)need);
    return m;
}

/* Texture i: every level's texels (uint16_t RGB565 and uint32_t XRGB8888
   as numbers, so the C is endian-neutral; bytes otherwise), the level table,
   the palette, the fxr_texture. */
static void write_texture(FILE *f, int i, const fxr_texture *t, const char *name)
{
    fprintf(f, "/* texture '%s' */\n", name);
    for (int k = 0; k < t->nlevels; k++) {
        const fxr_tex_level *l = &t->levels[k];
        const uint8_t *px = (const uint8_t *)l->texels;
        size_t bytes = (size_t)l->stride * l->height;
        if (t->format == FXR_TEX_RGB565) {
            fprintf(f, "static const uint16_t tex%d_l%d[%zu] = {", i, k, bytes / 2);
            for (size_t q = 0; q < bytes / 2; q++) {
                uint16_t v;
                memcpy(&v, px + 2 * q, 2);
                fprintf(f, "%s0x%04x,", q % 12 == 0 ? "\n    " : " ", v);
            }
        } else if (t->format == FXR_TEX_XRGB8888) {
            fprintf(f, "static const uint32_t tex%d_l%d[%zu] = {", i, k, bytes / 4);
            for (size_t q = 0; q < bytes / 4; q++) {
                uint32_t v;
                memcpy(&v, px + 4 * q, 4);
                fprintf(f, "%s0x%06x,", q % 8 == 0 ? "\n    " : " ", v);
            }
        } else {
            fprintf(f, "static const uint8_t tex%d_l%d[%zu] = {", i, k, bytes);
            for (size_t q = 0; q < bytes; q++)
                fprintf(f, "%s%u,", q % 20 == 0 ? "\n    " : " ", px[q]);
        }
        fprintf(f, "\n};\n");
    }
    fprintf(f, "static const fxr_tex_level tex%d_levels[%d] = {\n", i, t->nlevels);
    for (int k = 0; k < t->nlevels; k++)
        fprintf(f, "    { tex%d_l%d, %u, %u, %u },\n", i, k, t->levels[k].width, t->levels[k].height, t->levels[k].stride);
    fprintf(f, "};\n");
    if (t->palette) {
        int n = t->format == FXR_TEX_P4 ? 16 : 256;
        fprintf(f, "static const uint8_t tex%d_pal[%d] = {", i, 3 * n);
        for (int q = 0; q < 3 * n; q++)
            fprintf(f, "%s%u,", q % 24 == 0 ? "\n    " : " ", t->palette[q]);
        fprintf(f, "\n};\n");
    }
    /* fxr_texture's fields in order: levels, palette, format, nlevels, filter, wrap_s, wrap_t */
    fprintf(f, "static const fxr_texture tex%d = { tex%d_levels, ", i, i);
    if (t->palette) fprintf(f, "tex%d_pal, ", i); else fprintf(f, "NULL, ");
    fprintf(f, "%u, %u, %u, %u, %u };\n\n", t->format, t->nlevels, t->filter, t->wrap_s, t->wrap_t);
}

/* What the scene uses, for the pruned configuration. */
typedef struct {
    int spec, dir, point, spot, lines, flat, gouraud, phong, depth, phong_model, blinn_model, vcolors, compact;
    int offset, face_cross, depth_funcs, ortho_only, nlights;
    int textures, tex_formats, tex_linear, tex_mipmap;   /* what the textured objects' textures use */
    double max_shininess;
    int clip;                        /* the clipper is needed (not proven otherwise) */
    char clip_why[256];
    uint32_t paths;                  /* fxr_stats.paths over every frame */
    unsigned modes;                  /* FXR_RENDER_MODES, 0: not given */
    char modes_why[4][200];
} usage;

static int scan(usage *u, const fxr_bridge_scene *b, const fxr_host_scene *s, const bake_opts *op, const char *path)
{
    memset(u, 0, sizeof *u);
    u->nlights = s->nlights;
    for (int i = 0; i < s->nlights; i++) {
        if (s->lights[i].type == HS_LIGHT_DIRECTIONAL) u->dir = 1;
        if (s->lights[i].type == HS_LIGHT_POINT) u->point = 1;
        if (s->lights[i].type == HS_LIGHT_SPOT) u->spot = u->point = 1;
    }
    for (uint32_t i = 0; i < b->scene.nobjects; i++) {
        const fxr_object *o = &b->objects[i];
        const fxr_material *m = o->material;
        if (m->specular.r || m->specular.g || m->specular.b) {
            u->spec = 1;
            if (m->model == FXR_MODEL_PHONG) u->phong_model = 1; else u->blinn_model = 1;
            double sh = s->materials[s->objects[i].material].shininess;
            if (sh > u->max_shininess) u->max_shininess = sh;
        }
        if (o->mode != FXR_MODE_FILL) u->lines = 1;
        if (o->shading == FXR_SHADING_FLAT) u->flat = 1;
        if (o->shading == FXR_SHADING_GOURAUD) u->gouraud = 1;
        if (o->shading == FXR_SHADING_PHONG) u->phong = 1;
        if (o->colors == FXR_COLORS_VERTEX) u->vcolors = 1;
        if (o->offset_factor || o->offset_units) u->offset = 1;
        if (o->shading == FXR_SHADING_FLAT && !o->mesh->face_normals && !o->mesh->face_normals16 && o->mesh->ntris)
            u->face_cross = 1;
        if (o->texture) {
            u->textures = 1;
            u->tex_formats |= 1 << o->texture->format;
            if (o->texture->filter == FXR_TEX_LINEAR) u->tex_linear = 1;
            if (o->texture->nlevels > 1) u->tex_mipmap = 1;
        }
    }
    const fxr_scene *sc = &b->scene;
    u->depth = sc->depth_test;
    u->compact = s->compact;
    u->depth_funcs = sc->depth_test ? 1 << sc->depth_func : 1;
    /* smooth shading under an orthographic camera: w is the same everywhere */
    u->ortho_only = (u->gouraud || u->phong) && sc->proj.ortho &&
                    !(sc->proj.m.m[12] | sc->proj.m.m[13] | sc->proj.m.m[14]);
    int r = frame_paths(sc, op->spin, &u->paths);
    if (r) {
        fprintf(stderr, "fxr-bake: %s: the full core refuses the scene (fxr_render %d)\n", path, r);
        return 1;
    }
    u->clip = clip_proof(sc, op->spin, u->clip_why, sizeof u->clip_why);
    if (!u->clip && (u->paths & FXR_PATH_NOPROJ)) {
        /* the proof's margin covers the core's rounding: a frame that
           disagrees is a bug here or in the core */
        fprintf(stderr, "fxr-bake: %s: proof and core disagree: every vertex proven inside the guard band, "
                        "but the core met one outside (fxr_stats.paths)\n", path);
        return 1;
    }
    if (op->scratch >= 0)
        for (int k = 0; k < op->nrows; k++)
            u->modes |= modes_for(sc, op->scratch, op->rows[k], u->modes_why[k < 4 ? k : 3], sizeof u->modes_why[0]);
    return 0;
}

static void motion_text(char *t, size_t n, const bake_opts *op)
{
    if (op->spin)
        snprintf(t, n, "the scene as baked, and each of the %d frames of the firmware's spin\n"
                       "   (ports/fw/examples/scene.c: frame k turns every object about the world y\n"
                       "   axis, model' = R_y(k/%d turn) * model, k = 0..%d, as the core computes them)",
                 op->spin, op->spin, op->spin - 1);
    else
        snprintf(t, n, "the scene as baked (no motion: fxr-bake --spin N covers an animation)");
}

/* Bytes of the scene's const arrays (no pointers: the same on every target). */
static unsigned long long arrays_bytes(const fxr_bridge_scene *b)
{
    unsigned long long n = 0;
    for (uint32_t i = 0; i < b->scene.nobjects; i++) {
        const fxr_mesh *m = &b->meshes[i];
        n += (unsigned long long)m->nverts * (m->positions ? sizeof(fxr_vec3) : 6u) + 3ull * m->ntris * sizeof(fxr_index);
        if (m->normals) n += (unsigned long long)m->nverts * sizeof(fxr_vec3q14);
        if (m->normals16) n += 6ull * m->nverts;
        if (m->face_normals) n += (unsigned long long)m->ntris * sizeof(fxr_vec3q14);
        if (m->face_normals16) n += 6ull * m->ntris;
        if (m->edge_flags) n += m->ntris;
        if (m->colors) n += 3ull * m->nverts;
        if (b->materials[i].shininess) n += sizeof(fxr_pow_table);
    }
    for (int i = 0; i < b->lighting.nlights; i++)
        if (b->lighting.light[i].spot_exp) n += sizeof(fxr_pow_table);
    return n;
}

static int write_config(FILE *f, const char *name, const usage *u, const char *scene, const bake_opts *op,
                        const fxr_bridge_scene *b)
{
    char motion[512];
    motion_text(motion, sizeof motion, op);
    const fxr_scene *s = &b->scene;
    fprintf(f, "/* Generated by fxr-bake from %s: the core options scene '%s' needs.\n"
               "   Build the core with -DFXR_CONFIG_FILE='\"%s_config.h\"'.\n"
               "   Frames covered: %s.\n"
               "   What is compiled out is proven unused for those frames; a frame that\n"
               "   needs it anyway makes fxr_render return FXR_ERR_FORMAT. */\n",
            scene, name, name, motion);
    fprintf(f, "#define FXR_ENABLE_SPECULAR %d   /* a material has a nonzero specular colour */\n", u->spec);
    fprintf(f, "#define FXR_ENABLE_DIRECTIONAL %d\n#define FXR_ENABLE_POINT %d\n#define FXR_ENABLE_SPOT %d\n",
            u->dir, u->point, u->spot);
    fprintf(f, "#define FXR_ENABLE_LINES %d   /* polygon mode line/point */\n", u->lines);
    fprintf(f, "#define FXR_ENABLE_FLAT %d\n#define FXR_ENABLE_GOURAUD %d\n#define FXR_ENABLE_PERPIXEL %d\n",
            u->flat, u->gouraud, u->phong);
    fprintf(f, "#define FXR_ENABLE_DEPTH %d\n", u->depth);
    fprintf(f, "#define FXR_DEPTH_FUNCS %d   /* %s */\n", u->depth_funcs,
            !u->depth ? "no depth buffer: any" : u->depth_funcs == 1 ? "LESS" : "LEQUAL");
    fprintf(f, "#define FXR_ENABLE_OFFSET %d   /* an object has a polygon offset */\n", u->offset);
    fprintf(f, "#define FXR_ENABLE_VERTEX_COLORS %d   /* an object has `colors vertex` */\n", u->vcolors);
    fprintf(f, "#define FXR_ENABLE_FACE_CROSS %d   /* a flat object without face normals */\n", u->face_cross);
    fprintf(f, "#define FXR_MESH_FORMS %d   /* %s meshes (fxr-bake%s) */\n", u->compact ? 2 : 1,
            u->compact ? "compact" : "full", u->compact ? " --compact" : "");
    if (!u->gouraud && !u->phong && !u->textures) {
        fprintf(f, "#define FXR_PERSPECTIVE 0   /* flat colours are constant: nothing to correct */\n");
    } else if (u->ortho_only) {
        fprintf(f, "#define FXR_PERSPECTIVE 0   /* orthographic camera: w is the same at every vertex */\n");
        fprintf(f, "#define FXR_ORTHO_ONLY 1   /* (a perspective camera: FXR_ERR_FORMAT) */\n");
    }
    fprintf(f, "#define FXR_ENABLE_TEXTURES %d   /* an object has a texture */\n", u->textures);
    if (u->textures)
        fprintf(f, "#define FXR_TEX_FORMATS 0x%02x   /* the textures' formats */\n#define FXR_ENABLE_TEX_LINEAR %d\n"
                   "#define FXR_ENABLE_TEX_MIPMAP %d\n", u->tex_formats, u->tex_linear, u->tex_mipmap);
    fprintf(f, "#define FXR_FORMATS (1 << 0)   /* RGB565 only: the firmware band format */\n");
    fprintf(f, "#define FXR_MAX_LIGHTS %d   /* the scene's lights (each costs ~90 bytes of lighting set-up) */\n",
            u->nlights > 0 ? u->nlights : 1);
    int vary = u->phong ? (u->vcolors ? 9 : 6) : 3;
    if (u->textures)
        vary = u->phong ? 8 : vary + 2 > 5 ? vary + 2 : 5;   /* u, v after the colours (never with both phong and vcolors) */
    if (vary > 9)
        vary = 9;
    fprintf(f, "#define FXR_MAX_VARYINGS %d   /* %s%s */\n#define FXR_CLIP_MAX_ATTR %d\n", vary,
            u->phong ? "per-pixel lighting: normal and position" : "colours only", u->textures ? ", texture u, v" : "", vary);
    if (u->clip)
        fprintf(f, "#define FXR_ENABLE_CLIP 1   /* not proven unneeded: %s */\n", u->clip_why);
    else
        fprintf(f, "#define FXR_ENABLE_CLIP 0   /* proven: every vertex of every object in every frame covered is\n"
                   "   inside the near and far planes and the guard band |x|, |y| <= %d w, by more than 2^-16 of\n"
                   "   its terms plus 4 units of the window coordinate (exact 128-bit integer arithmetic on the\n"
                   "   Q16.16 model, view and projection matrices and Q16.16 vertices) */\n", FXR_GUARD_BAND);
    int small = (u->paths & FXR_PATH_SMALL) != 0, general = (u->paths & FXR_PATH_GENERAL) != 0;
    if (!small && !general)
        general = 1;                 /* nothing drawn at all: keep one rasterizer */
    fprintf(f, "#define FXR_ENABLE_FAST_PATH %d   /* %s */\n", small,
            small ? "small triangles" : "no triangle of any frame within the fast path's size limit");
    fprintf(f, "#define FXR_ENABLE_GENERAL_PATH %d   /* %s */\n", general,
            general ? "a triangle of some frame needs it (large, sliver, perspective colours, ...)"
                    : "every triangle of every frame took the fast path");
    int sim = !(u->paths & FXR_PATH_RENORM);
    fprintf(f, "#define FXR_SIMILARITY_ONLY %d   /* %s */\n", sim,
            sim ? "every model-view matrix of every frame is a rotation times a uniform scale"
                : "a model-view matrix needs the cofactor normal matrix");
    fprintf(f, "/* (paths and the normal matrix: every frame covered rendered with the full core, fxr_stats.paths = 0x%x) */\n",
            u->paths);
    if (u->modes) {
        fprintf(f, "#define FXR_RENDER_MODES (0");
        static const char *const mn[4] = { "BINNED", "FRAME", "OBJECT", "CACHE" };
        for (int k = 0; k < 4; k++)
            if (u->modes & (1u << k)) fprintf(f, " | FXR_RENDER_%s", mn[k]);
        fprintf(f, ")\n/* memory modes for a %ld-byte vertex scratch:", op->scratch);
        for (int k = 0; k < op->nrows && k < 4; k++)
            fprintf(f, "\n   %s", u->modes_why[k]);
        fprintf(f, " */\n");
    }
    /* RAM, for the band heights given (or 16 rows) */
    int rows = op->nrows ? op->rows[0] : 16;
    long band = (long)s->width * rows * 2;
    fprintf(f, "/* RAM budget (bytes): band buffers %d rows x %d px: colour %ld (RGB565)%s%ld;\n"
               "   vertex scratch %s%ld (binned mode needs at most %u with %d-row bands);\n"
               "   const data (flash): %llu in the scene's arrays (vertices, normals, indices, tables)\n"
               "   plus its records; stack: measured under QEMU, docs/sizes.md (make sizes). */\n",
            rows, s->width, band, u->depth ? " + depth " : ", no depth buffer", u->depth ? band : 0L,
            op->scratch >= 0 ? "given " : "for the fastest mode ", op->scratch >= 0 ? op->scratch : (long)fxr_render_scratch_bytes(s, rows),
            fxr_render_scratch_bytes(s, rows), rows, arrays_bytes(b));
    return ferror(f);
}

int main(int argc, char **argv)
{
    bake_opts op;
    memset(&op, 0, sizeof op);
    op.scratch = -1;
    const char *usage_line = "usage: fxr-bake [--compact] SCENE NAME OUT_DIR [--spin N] [--scratch BYTES --rows R[,R...]]\n";
    const char *pos[3];
    int npos = 0, compact = 0;
    for (int a = 1; a < argc; a++) {
        char *end = NULL;
        if (strncmp(argv[a], "--", 2) != 0) {
            if (npos == 3) {
                fprintf(stderr, "fxr-bake: unexpected argument '%s'\n%s", argv[a], usage_line);
                return 2;
            }
            pos[npos++] = argv[a];
        } else if (strcmp(argv[a], "--compact") == 0) {
            compact = 1;
        } else if (strcmp(argv[a], "--spin") == 0 && a + 1 < argc) {
            long v = strtol(argv[++a], &end, 10);
            if (*end || v < 1 || v > 65536 || 65536 % v) {
                fprintf(stderr, "fxr-bake: --spin %s: frames per turn must divide 65536 (1..65536)\n", argv[a]);
                return 2;
            }
            op.spin = (int)v;
        } else if (strcmp(argv[a], "--scratch") == 0 && a + 1 < argc) {
            long v = strtol(argv[++a], &end, 10);
            if (*end || v < 0 || v > 0x7FFFFFFFL) {
                fprintf(stderr, "fxr-bake: --scratch %s: bytes, 0..2^31-1\n", argv[a]);
                return 2;
            }
            op.scratch = v;
        } else if (strcmp(argv[a], "--rows") == 0 && a + 1 < argc) {
            char *q = argv[++a];
            op.nrows = 0;
            for (;;) {
                long v = strtol(q, &end, 10);
                if (end == q || v < 1 || v > 65535 || op.nrows == 8 || (*end && *end != ',')) {
                    fprintf(stderr, "fxr-bake: --rows %s: up to 8 band heights (1..65535), comma-separated\n", argv[a]);
                    return 2;
                }
                op.rows[op.nrows++] = (int)v;
                if (!*end) break;
                q = end + 1;
            }
        } else {
            fprintf(stderr, "fxr-bake: unknown or incomplete option '%s'\n%s", argv[a], usage_line);
            return 2;
        }
    }
    if (npos != 3) {
        fputs(usage_line, stderr);
        return 2;
    }
    if ((op.scratch >= 0) != (op.nrows > 0)) {
        fprintf(stderr, "fxr-bake: --scratch and --rows go together (the memory mode depends on both)\n");
        return 2;
    }
    const char *path = pos[0], *name = pos[1], *dir = pos[2];
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_')) {
            fprintf(stderr, "fxr-bake: NAME must be a C identifier of [a-z0-9_]: '%s'\n", name);
            return 2;
        }
    static fxr_host_scene hs;
    char err[1024];
    int r = fxr_host_scene_load(&hs, path, err, sizeof err);
    if (r) {
        fprintf(stderr, "%s\n", err);
        return r;
    }
    hs.compact = compact;
    fxr_bridge_scene b;
    r = fxr_bridge_build(&b, &hs, path, err, sizeof err);
    if (r) {
        fprintf(stderr, "%s\n", err);
        fxr_host_scene_free(&hs);
        return r;
    }
    /* what the frames need, before anything is written */
    static usage u;
    if (scan(&u, &b, &hs, &op, path)) {
        fxr_bridge_free(&b);
        fxr_host_scene_free(&hs);
        return 1;
    }
    char cpath[4096], hpath[4096], tmpc[4200], tmph[4200];
    snprintf(cpath, sizeof cpath, "%s/%s_scene.c", dir, name);
    snprintf(hpath, sizeof hpath, "%s/%s_config.h", dir, name);
    snprintf(tmpc, sizeof tmpc, "%s.tmp", cpath);
    snprintf(tmph, sizeof tmph, "%s.tmp", hpath);
    FILE *f = fopen(tmpc, "w");
    FILE *h = fopen(tmph, "w");
    if (!f || !h) {
        fprintf(stderr, "fxr-bake: %s: %s\n", dir, strerror(errno));
        if (f) { fclose(f); remove(tmpc); }
        if (h) { fclose(h); remove(tmph); }
        fxr_bridge_free(&b); fxr_host_scene_free(&hs);
        return 1;
    }
    const fxr_scene *s = &b.scene;
    fprintf(f, "/* Generated by fxr-bake from %s: do not edit. */\n#include \"fxr/render.h\"\n\n", path);
    char nm[256];
    /* textures used by an object (an unused one is not baked) */
    int tex_used[FXR_HS_MAX_TEXTURES] = {0};
    for (int i = 0; i < hs.nobjects; i++)
        if (hs.objects[i].texture >= 0)
            tex_used[hs.objects[i].texture] = 1;
    for (int i = 0; i < b.ntextures; i++)
        if (tex_used[i])
            write_texture(f, i, &b.textures[i], hs.textures[i].name);
    for (uint32_t i = 0; i < s->nobjects; i++) {
        /* what the core reads of this object's mesh: face normals only in
           flat shading, edge flags only in line and point mode (the rest
           stays out of flash) */
        fxr_mesh mesh = b.meshes[i];
        const fxr_mesh *m = &mesh;
        if (s->objects[i].shading != FXR_SHADING_FLAT)
            mesh.face_normals = NULL, mesh.face_normals16 = NULL;
        if (s->objects[i].mode == FXR_MODE_FILL)
            mesh.edge_flags = NULL;
        if (m->positions) {
            snprintf(nm, sizeof nm, "o%u_pos", i);
            write_vec3(f, nm, m->positions, m->nverts);
        } else {
            snprintf(nm, sizeof nm, "o%u_pos16", i);
            write_i16(f, nm, m->positions16, 3 * m->nverts);
        }
        if (m->normals) {
            snprintf(nm, sizeof nm, "o%u_nrm", i);
            write_vec3q14(f, nm, m->normals, m->nverts);
        } else if (m->normals16) {
            snprintf(nm, sizeof nm, "o%u_nrm16", i);
            write_i16(f, nm, m->normals16, 3 * m->nverts);
        }
        if (m->face_normals) {
            snprintf(nm, sizeof nm, "o%u_fnrm", i);
            write_vec3q14(f, nm, m->face_normals, m->ntris);
        } else if (m->face_normals16) {
            snprintf(nm, sizeof nm, "o%u_fnrm16", i);
            write_i16(f, nm, m->face_normals16, 3 * m->ntris);
        }
        fprintf(f, "static const fxr_index o%u_idx[%u] = {", i, m->ntris ? 3 * m->ntris : 1);
        for (uint32_t k = 0; k < 3 * m->ntris; k++)
            fprintf(f, "%s%u,", k % 24 == 0 ? "\n    " : " ", (unsigned)m->indices[k]);
        if (!m->ntris) fprintf(f, "0");
        fprintf(f, "\n};\n");
        if (m->edge_flags) {
            fprintf(f, "static const uint8_t o%u_edges[%u] = {", i, m->ntris ? m->ntris : 1);
            for (uint32_t k = 0; k < m->ntris; k++)
                fprintf(f, "%s%u,", k % 32 == 0 ? "\n    " : " ", m->edge_flags[k]);
            if (!m->ntris) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        if (m->colors) {
            /* `colors vertex`: R, G, B per vertex */
            fprintf(f, "static const uint8_t o%u_col[%u] = {", i, m->nverts ? 3 * m->nverts : 1);
            for (uint32_t k = 0; k < 3 * m->nverts; k++)
                fprintf(f, "%s%u,", k % 24 == 0 ? "\n    " : " ", m->colors[k]);
            if (!m->nverts) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        if (m->texcoords) {
            /* s, t per vertex, Q16.16 */
            fprintf(f, "static const fxr_q16 o%u_tc[%u] = {", i, m->nverts ? 2 * m->nverts : 1);
            for (uint32_t k = 0; k < 2 * m->nverts; k++)
                fprintf(f, "%s%d,", k % 12 == 0 ? "\n    " : " ", m->texcoords[k]);
            if (!m->nverts) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        fprintf(f, "static const fxr_mesh o%u_mesh = {\n", i);
        if (m->positions) fprintf(f, "    .positions = o%u_pos,\n", i);
        if (m->normals) fprintf(f, "    .normals = o%u_nrm,\n", i);
        fprintf(f, "    .indices = o%u_idx,\n", i);
        if (m->face_normals) fprintf(f, "    .face_normals = o%u_fnrm,\n", i);
        if (m->edge_flags) fprintf(f, "    .edge_flags = o%u_edges,\n", i);
        fprintf(f, "    .nverts = %u, .ntris = %u,\n", m->nverts, m->ntris);
        if (m->colors) fprintf(f, "    .colors = o%u_col,\n", i);
        if (m->texcoords) fprintf(f, "    .texcoords = o%u_tc,\n", i);
        if (m->positions16)
            fprintf(f, "    .positions16 = o%u_pos16, .pos_offset = {%d, %d, %d}, .pos_exp = {%d, %d, %d},\n", i,
                    m->pos_offset.x, m->pos_offset.y, m->pos_offset.z, m->pos_exp[0], m->pos_exp[1], m->pos_exp[2]);
        if (m->normals16) fprintf(f, "    .normals16 = o%u_nrm16,\n", i);
        if (m->face_normals16) fprintf(f, "    .face_normals16 = o%u_fnrm16,\n", i);
        fprintf(f, "};\n");
        const fxr_material *mt = &b.materials[i];
        /* no specular colour: no power table in flash (the bridge leaves
           the pointer NULL too, so both render the same) */
        if (mt->shininess) {
            snprintf(nm, sizeof nm, "o%u_pow", i);
            write_pow(f, nm, mt->shininess);
        }
        fprintf(f, "static const fxr_material o%u_mat = { ", i);
        write_rgb14(f, &mt->ambient); fprintf(f, ", ");
        write_rgb14(f, &mt->diffuse); fprintf(f, ", ");
        write_rgb14(f, &mt->specular);
        if (mt->shininess) fprintf(f, ", &o%u_pow, %u };\n\n", i, mt->model);
        else fprintf(f, ", NULL, %u };\n\n", mt->model);
    }
    const fxr_lighting *L = &b.lighting;
    for (int i = 0; i < L->nlights; i++)
        if (L->light[i].spot_exp) {
            snprintf(nm, sizeof nm, "l%d_spot", i);
            write_pow(f, nm, L->light[i].spot_exp);
        }
    fprintf(f, "static const fxr_lighting lighting = {\n    {\n");
    for (int i = 0; i < L->nlights; i++) {
        const fxr_light *l = &L->light[i];
        fprintf(f, "        { %u, {%d, %d, %d}, {%d, %d, %d}, {%d, %d, %d}, %d, ", l->type,
                l->position.x, l->position.y, l->position.z, l->to_light.x, l->to_light.y, l->to_light.z,
                l->spot_dir.x, l->spot_dir.y, l->spot_dir.z, l->spot_cos_cutoff);
        if (l->spot_exp) fprintf(f, "&l%d_spot, ", i); else fprintf(f, "NULL, ");
        write_rgb14(f, &l->color); fprintf(f, ", ");
        write_rgb14(f, &l->ambient);
        fprintf(f, ", %d, %d, %d },\n", l->kc, l->kl, l->kq);
    }
    if (!L->nlights) fprintf(f, "        { 0 }\n");
    fprintf(f, "    },\n    %d, ", L->nlights);
    write_rgb14(f, &L->global_ambient);
    fprintf(f, "\n};\n\nstatic const fxr_object objects[%u] = {\n", s->nobjects ? s->nobjects : 1);
    for (uint32_t i = 0; i < s->nobjects; i++) {
        const fxr_object *o = &s->objects[i];
        fprintf(f, "    { &o%u_mesh, &o%u_mat, ", i, i);
        write_mat4(f, &o->model);
        /* fxr_object's fields in order: ..., offset_factor, offset_units, colors, texture, tex_env */
        fprintf(f, ", %u, %u, %d, %d, %u, ", o->shading, o->mode, o->offset_factor, o->offset_units, o->colors);
        if (o->texture) fprintf(f, "&tex%d, %u },\n", (int)(o->texture - b.textures), o->tex_env);
        else fprintf(f, "NULL, 0 },\n");
    }
    if (!s->nobjects) fprintf(f, "    { 0 }\n");
    fprintf(f, "};\n\nconst fxr_scene fxr_scene_%s = {\n    %d, %d, {%u, %u, %u},\n    ", name, s->width, s->height,
            s->clear_rgb[0], s->clear_rgb[1], s->clear_rgb[2]);
    write_mat4(f, &s->view);
    fprintf(f, ",\n    { ");
    write_mat4(f, &s->proj.m);
    fprintf(f, ", %d, %d, %d, INT64_C(%lld), INT64_C(%lld) },\n", s->proj.n, s->proj.f, s->proj.ortho ? 1 : 0,
            (long long)s->proj.za, (long long)s->proj.zb);
    fprintf(f, "    %u, %u, %u, &lighting, objects, %u\n};\n", s->depth_test, s->depth_func, s->cull, s->nobjects);
    fprintf(f, "const uint32_t fxr_scene_%s_max_verts = %u;\nconst uint32_t fxr_scene_%s_sum_verts = %u;\n",
            name, b.max_verts, name, b.sum_verts);
    int bad = ferror(f) | write_config(h, name, &u, path, &op, &b);
    bad |= fclose(f) != 0;
    bad |= fclose(h) != 0;
    if (bad || rename(tmpc, cpath) != 0 || rename(tmph, hpath) != 0) {
        fprintf(stderr, "fxr-bake: writing %s: %s\n", cpath, strerror(errno));
        remove(tmpc); remove(tmph);
        fxr_bridge_free(&b); fxr_host_scene_free(&hs);
        return 1;
    }
    fxr_bridge_free(&b);
    fxr_host_scene_free(&hs);
    return 0;
}
