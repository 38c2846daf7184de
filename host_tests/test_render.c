#define _DEFAULT_SOURCE /* M_PI */
/* Scene rendering: band rendering is byte-identical to a full-frame render;
   the vertex cache (scratch for every object or for one) changes nothing;
   bad targets are rejected; random scenes never write outside the band. */
#include "check.h"
#include "fxr/render.h"
#include "../ports/fw/fw.h"   /* fxr_fw_crc32: the firmware's frame CRC */

#include <math.h>
#include <stdlib.h>
#include <string.h>


static fxr_q16 Q(double v) { return (fxr_q16)floor(v * 65536.0 + 0.5); }
static fxr_q14 Q14(double v) { return (fxr_q14)floor(v * 16384.0 + 0.5); }

/* A UV sphere in doubles (test-local generator, same topology as the core's). */
typedef struct {
    fxr_vec3 pos[33 * 17];
    fxr_vec3q14 nrm[33 * 17];
    fxr_index idx[3 * 2 * 32 * 16];
    fxr_mesh mesh;
} sphere_mesh;

/* The scenes of these tests are full-form meshes (fxr_mesh.positions): a
   build that keeps only the compact form (FXR_MESH_FORMS 2) refuses them,
   which render_compact_meshes checks; the rest skip, counted. */
#if FXR_MESH_FORMS & 1
#define NEEDS_FULL_FORM() ((void)0)
#else
#define NEEDS_FULL_FORM() FXR_SKIP("full-form meshes compiled out (FXR_MESH_FORMS=2)")
#endif

static void make_sphere(sphere_mesh *s, int slices, int stacks)
{
    uint32_t n = 0, t = 0;
    for (int i = 0; i <= stacks; i++)
        for (int j = 0; j <= slices; j++, n++) {
            double ph = M_PI * i / stacks, th = 2 * M_PI * j / slices;
            double x = sin(ph) * sin(th), y = cos(ph), z = sin(ph) * cos(th);
            s->pos[n].x = Q(x); s->pos[n].y = Q(y); s->pos[n].z = Q(z);
            s->nrm[n].x = Q14(x); s->nrm[n].y = Q14(y); s->nrm[n].z = Q14(z);
        }
    for (int i = 0; i < stacks; i++)
        for (int j = 0; j < slices; j++) {
            fxr_index a = (fxr_index)(i * (slices + 1) + j), b = (fxr_index)((i + 1) * (slices + 1) + j);
            fxr_index c = (fxr_index)(b + 1), d = (fxr_index)(a + 1);
            if (i != stacks - 1) { s->idx[3 * t] = a; s->idx[3 * t + 1] = b; s->idx[3 * t + 2] = c; t++; }
            if (i != 0) { s->idx[3 * t] = a; s->idx[3 * t + 1] = c; s->idx[3 * t + 2] = d; t++; }
        }
    s->mesh.positions = s->pos; s->mesh.normals = s->nrm; s->mesh.indices = s->idx;
    s->mesh.face_normals = NULL; s->mesh.nverts = n; s->mesh.ntris = t;
}

typedef struct {
    sphere_mesh sph;
    fxr_vec3 qpos[4];
    fxr_vec3q14 qnrm[4];
    fxr_index qidx[6];
    fxr_mesh quad;
    fxr_pow_table pow;
    fxr_material mat[3];
    fxr_lighting L;
    fxr_object obj[4];
    fxr_scene scene;
} test_scene;

static void build_scene(test_scene *ts, int w, int h)
{
    memset(ts, 0, sizeof *ts);
    make_sphere(&ts->sph, 32, 16);
    /* a large ground quad that crosses the near plane and goes behind the eye */
    const double qp[4][3] = { { -20, -1, 10 }, { 20, -1, 10 }, { 20, -1, -30 }, { -20, -1, -30 } };
    for (int k = 0; k < 4; k++) {
        ts->qpos[k].x = Q(qp[k][0]); ts->qpos[k].y = Q(qp[k][1]); ts->qpos[k].z = Q(qp[k][2]);
        ts->qnrm[k].x = 0; ts->qnrm[k].y = Q14(1); ts->qnrm[k].z = 0;
    }
    const fxr_index qi[6] = { 0, 1, 2, 2, 3, 0 };
    memcpy(ts->qidx, qi, sizeof qi);
    ts->quad.positions = ts->qpos; ts->quad.normals = ts->qnrm; ts->quad.indices = ts->qidx;
    ts->quad.nverts = 4; ts->quad.ntris = 2;
    FXR_CHECK("pow table", fxr_pow_table_build(&ts->pow, Q(32)));
    const double col[3][3] = { { 0.9, 0.3, 0.2 }, { 0.2, 0.6, 0.9 }, { 0.5, 0.5, 0.5 } };
    for (int m = 0; m < 3; m++) {
        ts->mat[m].ambient.r = ts->mat[m].diffuse.r = Q14(col[m][0]);
        ts->mat[m].ambient.g = ts->mat[m].diffuse.g = Q14(col[m][1]);
        ts->mat[m].ambient.b = ts->mat[m].diffuse.b = Q14(col[m][2]);
        ts->mat[m].specular.r = ts->mat[m].specular.g = ts->mat[m].specular.b = Q14(0.6);
        ts->mat[m].shininess = &ts->pow;
        ts->mat[m].model = (uint8_t)(m == 1 ? FXR_MODEL_PHONG : FXR_MODEL_BLINN);
    }
    fxr_vec3 eye = { Q(0), Q(0.5), Q(4) }, tgt = { 0, 0, 0 }, up = { 0, Q(1), 0 };
    fxr_mat4_look_at(&ts->scene.view, &eye, &tgt, &up);
    fxr_projection_perspective(&ts->scene.proj, fxr_angle_from_deg(Q(60)), Q((double)w / h), Q(0.5), Q(50));
    fxr_light wl;
    memset(&wl, 0, sizeof wl);
    wl.type = FXR_LIGHT_DIRECTIONAL;
    wl.to_light.x = Q14(0.4); wl.to_light.y = Q14(0.7); wl.to_light.z = Q14(0.59);
    wl.color.r = wl.color.g = wl.color.b = Q14(0.8);
    wl.kc = FXR_Q16_ONE;
    fxr_light_to_eye(&ts->L.light[0], &wl, &ts->scene.view);
    ts->L.nlights = 1;
#if FXR_MAX_LIGHTS >= 2
    memset(&wl, 0, sizeof wl);
    wl.type = FXR_LIGHT_POINT;
    wl.position.x = Q(2); wl.position.y = Q(2); wl.position.z = Q(2);
    wl.color.r = Q14(0.5); wl.color.g = Q14(0.4); wl.color.b = Q14(0.3);
    wl.kc = FXR_Q16_ONE; wl.kl = Q(0.1);
    fxr_light_to_eye(&ts->L.light[1], &wl, &ts->scene.view);
    ts->L.nlights = 2;
#endif
    ts->L.global_ambient.r = ts->L.global_ambient.g = ts->L.global_ambient.b = Q14(0.2);
    const uint8_t shade[4] = { FXR_SHADING_GOURAUD, FXR_SHADING_PHONG, FXR_SHADING_FLAT, FXR_SHADING_GOURAUD };
    const double tx[4] = { -0.8, 0.8, 0, 0 };
    for (int o = 0; o < 4; o++) {
        ts->obj[o].mesh = o == 3 ? &ts->quad : &ts->sph.mesh;
        ts->obj[o].material = &ts->mat[o == 3 ? 2 : o];
        ts->obj[o].shading = shade[o];
        fxr_mat4_translate(&ts->obj[o].model, Q(tx[o]), o == 2 ? Q(0.7) : 0, o == 2 ? Q(-1) : 0);
    }
    ts->obj[2].mode = FXR_MODE_FILL;
    ts->obj[3].offset_factor = Q(1); ts->obj[3].offset_units = Q(1);
    ts->scene.width = w; ts->scene.height = h;
    ts->scene.clear_rgb[0] = 10; ts->scene.clear_rgb[1] = 20; ts->scene.clear_rgb[2] = 30;
    ts->scene.depth_test = 1; ts->scene.depth_func = FXR_DEPTH_LESS; ts->scene.cull = FXR_CULL_BACK;
    ts->scene.lighting = &ts->L;
    ts->scene.objects = ts->obj; ts->scene.nobjects = 4;
}

/* A shading mode compiled in: the one asked for, else the first there is. */
static uint8_t shading_in(uint8_t want)
{
    const int on[3] = { FXR_ENABLE_FLAT, FXR_ENABLE_GOURAUD, FXR_ENABLE_PERPIXEL };
    if (on[want])
        return want;
    for (uint8_t m = 0; m < 3; m++)
        if (on[m])
            return m;
    return want;
}

/* The test scene within what this build has (the option matrix compiles
   features out): no depth test without a depth buffer, shading modes that
   exist, fill mode without lines, only the light types and terms compiled
   in.  The properties the tests check (bands = full frame, the vertex cache
   changes nothing, no write outside the band) must hold for every build. */
static void fit_config(test_scene *ts)
{
    ts->scene.depth_test = (uint8_t)(ts->scene.depth_test && FXR_ENABLE_DEPTH);
    for (uint32_t o = 0; o < 4; o++) {
        ts->obj[o].shading = shading_in(ts->obj[o].shading);
        if (!FXR_ENABLE_LINES)
            ts->obj[o].mode = FXR_MODE_FILL;
    }
    int n = 0;
    for (int l = 0; l < ts->L.nlights; l++) {
        int t = ts->L.light[l].type;
        if ((t == FXR_LIGHT_DIRECTIONAL && FXR_ENABLE_DIRECTIONAL) || (t == FXR_LIGHT_POINT && FXR_ENABLE_POINT) ||
            (t == FXR_LIGHT_SPOT && FXR_ENABLE_SPOT))
            ts->L.light[n++] = ts->L.light[l];
    }
    ts->L.nlights = n;
    if (!FXR_ENABLE_SPECULAR)
        for (int m = 0; m < 3; m++)
            ts->mat[m].specular.r = ts->mat[m].specular.g = ts->mat[m].specular.b = 0;
}

/* RGB565 (the firmware's band format) when this build has it, else the
   first format it has (the option matrix builds one-format cores). */
static int fmt_in(void)
{
    if (FXR_FORMATS & (1 << FXR_FMT_RGB565))
        return FXR_FMT_RGB565;
    for (int f = 0; f < 5; f++)
        if ((FXR_FORMATS >> f) & 1)
            return f;
    return FXR_FMT_RGB565;
}

typedef struct { uint32_t crc; int32_t next_row; int bad_order; size_t bytes; } band_sink;

static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    band_sink *s = (band_sink *)user;
    if (y0 != s->next_row) s->bad_order++;
    s->next_row = y0 + rows;
    size_t row_bytes = (size_t)fb->width * (size_t)fxr_format_bpp(fb->format);
    for (int32_t r = 0; r < rows; r++) {
        s->crc = fxr_fw_crc32(s->crc, (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride, (uint32_t)row_bytes);
        s->bytes += row_bytes;
    }
}

static int render_bands(const fxr_scene *sc, int rows, uint32_t scratch_verts, band_sink *sink, fxr_stats *st)
{
    int w = sc->width, fmt = fmt_in(), bpp = fxr_format_bpp(fmt);
    void *color = malloc((size_t)w * (size_t)rows * 4);
    uint16_t *depth = malloc((size_t)w * (size_t)rows * 2);
    uint32_t sb = fxr_render_scratch_size(scratch_verts);
    void *scratch = sb ? malloc(sb) : NULL;
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = w; t.band.height = rows;
    t.band.stride = w * bpp; t.band.format = (uint8_t)fmt;
    t.band_ready = on_band; t.user = sink;
    t.scratch = scratch; t.scratch_bytes = sb;
    memset(sink, 0, sizeof *sink);
    int r = fxr_render(sc, &t, st);
    free(color); free(depth); free(scratch);
    return r;
}

FXR_TEST(render_bands_identical_to_full_frame)
{
    NEEDS_FULL_FORM();
    static test_scene ts;
    build_scene(&ts, 320, 240);
    fit_config(&ts);
    uint32_t sum = 3 * ts.sph.mesh.nverts + 4;
    band_sink full, b;
    fxr_stats st;
    FXR_CHECK_EQ_INT("full frame render", render_bands(&ts.scene, 240, sum, &full, &st), FXR_OK);
    FXR_CHECK_GE("pixels drawn in the full frame", st.pixels_drawn, 20000);
    FXR_CHECK_GE("triangles clipped (the ground quad crosses the near plane)", st.triangles_clipped, 1);
    const int heights[] = { 1, 7, 8, 16, 60, 100, 240 };
    for (size_t k = 0; k < sizeof heights / sizeof heights[0]; k++) {
        char name[64];
        snprintf(name, sizeof name, "band height %d, cached vertices", heights[k]);
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, heights[k], sum, &b, NULL), FXR_OK);
        FXR_CHECK_EQ_INT(name, b.crc, full.crc);
        FXR_CHECK_EQ_INT(name, b.bad_order, 0);
        FXR_CHECK_EQ_INT(name, b.bytes, (size_t)320 * 240 * fxr_format_bpp(fmt_in()));
        snprintf(name, sizeof name, "band height %d, per-band vertices", heights[k]);
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, heights[k], ts.sph.mesh.nverts, &b, NULL), FXR_OK);
        FXR_CHECK_EQ_INT(name, b.crc, full.crc);
        /* direct-mapped vertex caches of 0, 5, 64 and 300 vertices */
        const uint32_t caches[] = { 0, 5, 64, 300 };
        for (size_t c = 0; c < 4; c++) {
            snprintf(name, sizeof name, "band height %d, vertex cache of %u", heights[k], caches[c]);
            FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, heights[k], caches[c], &b, NULL), FXR_OK);
            FXR_CHECK_EQ_INT(name, b.crc, full.crc);
        }
    }
}

FXR_TEST(render_rejects_bad_targets)
{
    NEEDS_FULL_FORM();
    static test_scene ts;
    build_scene(&ts, 64, 48);
    fit_config(&ts);
    band_sink b;
    fxr_target t;
    memset(&t, 0, sizeof t);
    FXR_CHECK_EQ_INT("no colour buffer", fxr_render(&ts.scene, &t, NULL), FXR_ERR_ARG);
    if (!FXR_ENABLE_GOURAUD && !FXR_ENABLE_PERPIXEL)
        FXR_SKIP("smooth shading without normals: no smooth shading mode compiled in (FXR_ENABLE_GOURAUD 0, FXR_ENABLE_PERPIXEL 0)");
    ts.obj[0].shading = shading_in(FXR_SHADING_GOURAUD) == FXR_SHADING_GOURAUD ? FXR_SHADING_GOURAUD : FXR_SHADING_PHONG;
    ts.sph.mesh.normals = NULL;
    FXR_CHECK_EQ_INT("smooth shading without normals", render_bands(&ts.scene, 16, 2000, &b, NULL), FXR_ERR_ARG);
}

/* What a build compiles out is refused, what it has renders: a scene
   using one feature gives FXR_OK when the feature is compiled in and
   FXR_ERR_FORMAT when it is not (the option matrix builds both). */
FXR_TEST(render_compiled_out_refused)
{
    NEEDS_FULL_FORM();
    static test_scene ts;
    static uint8_t cols[3 * 33 * 17];
    const char *what[6] = { "depth test", "flat shading", "Gouraud shading", "per-pixel shading", "line mode",
                            "vertex colours" };
    const int on[6] = { FXR_ENABLE_DEPTH, FXR_ENABLE_FLAT, FXR_ENABLE_GOURAUD, FXR_ENABLE_PERPIXEL, FXR_ENABLE_LINES,
                        FXR_ENABLE_VERTEX_COLORS };
    for (int f = 0; f < 6; f++) {
        band_sink b;
        build_scene(&ts, 64, 48);
        fit_config(&ts);
        ts.scene.depth_test = 0;
        ts.scene.nobjects = 1;
        ts.obj[0].mode = FXR_MODE_FILL;
        ts.obj[0].shading = shading_in(FXR_SHADING_GOURAUD);
        if (f == 0) ts.scene.depth_test = 1;
        if (f >= 1 && f <= 3) ts.obj[0].shading = (uint8_t)(f - 1);
        if (f == 4) ts.obj[0].mode = FXR_MODE_LINE;
        if (f == 5) {
            ts.sph.mesh.colors = cols;
            ts.obj[0].colors = FXR_COLORS_VERTEX;
        }
        char name[96];
        snprintf(name, sizeof name, "a scene with %s, %s", what[f], on[f] ? "compiled in" : "compiled out");
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, 16, 2000, &b, NULL), on[f] ? FXR_OK : FXR_ERR_FORMAT);
    }
}

/* Random model matrices (huge scales, translations through and behind the
   eye, mirrored) and random band sizes: no write outside the band buffers
   (canaries; ASan for the heap), and no sanitizer report. */
FXR_TEST(render_random_scenes_stay_in_bounds)
{
    NEEDS_FULL_FORM();
    static test_scene ts;
    uint64_t seed = 2024;
    enum { W = 97, PAD = 256 };
    int canary = 0;
    for (int it = 0; it < 300; it++) {
        build_scene(&ts, W, 61);
        fit_config(&ts);
        for (int o = 0; o < 4; o++) {
            double sc = pow(10, fxr_rand_range(&seed, -3, 3.5));
            fxr_mat4 S, T, R, tmp;
            fxr_mat4_scale(&S, Q(sc * (fxr_rand_unit(&seed) < 0.2 ? -1 : 1)), Q(sc), Q(sc * fxr_rand_range(&seed, 0.01, 2)));
            fxr_vec3 ax = { Q(fxr_rand_range(&seed, -1, 1)), Q(fxr_rand_range(&seed, -1, 1)), Q(fxr_rand_range(&seed, -1, 1)) };
            fxr_mat4_rotate(&R, (fxr_angle)(fxr_rand_u64(&seed) & 0xFFFF), &ax);
            fxr_mat4_translate(&T, Q(fxr_rand_range(&seed, -30, 30)), Q(fxr_rand_range(&seed, -30, 30)), Q(fxr_rand_range(&seed, -30, 30)));
            fxr_mat4_mul(&tmp, &R, &S);
            fxr_mat4_mul(&ts.obj[o].model, &T, &tmp);
            ts.obj[o].mode = (uint8_t)(fxr_rand_u64(&seed) % 3);
            if (!FXR_ENABLE_LINES)
                ts.obj[o].mode = FXR_MODE_FILL;
        }
        int rows = 1 + (int)(fxr_rand_u64(&seed) % 61);
        int fmt = fmt_in(), bpp = fxr_format_bpp(fmt);
        uint8_t *cmem = malloc((size_t)W * rows * bpp + 2 * PAD);
        uint8_t *dmem = malloc((size_t)W * rows * 2 + 2 * PAD);
        memset(cmem, 0x5A, (size_t)W * rows * bpp + 2 * PAD);
        memset(dmem, 0x5A, (size_t)W * rows * 2 + 2 * PAD);
        uint32_t sb = fxr_render_scratch_size(ts.sph.mesh.nverts);
        void *scratch = malloc(sb);
        fxr_target t;
        memset(&t, 0, sizeof t);
        t.band.color = cmem + PAD; t.band.depth = (uint16_t *)(void *)(dmem + PAD);
        t.band.width = W; t.band.height = rows; t.band.stride = W * bpp; t.band.format = (uint8_t)fmt;
        t.scratch = scratch; t.scratch_bytes = sb;
        FXR_CHECK_EQ_INT("random scene renders", fxr_render(&ts.scene, &t, NULL), FXR_OK);
        for (int i = 0; i < PAD; i++) {
            size_t e = PAD + (size_t)W * rows * bpp + (size_t)i, ed = PAD + (size_t)W * rows * 2 + (size_t)i;
            if (cmem[i] != 0x5A || dmem[i] != 0x5A || cmem[e] != 0x5A || dmem[ed] != 0x5A)
                canary++;
        }
        free(cmem); free(dmem); free(scratch);
    }
    FXR_CHECK_EQ_INT("canary bytes overwritten around the band buffers", canary, 0);
}

/* Two-buffer band mode: bands alternate between the two colour buffers,
   every buffer is waited for before the core draws into it, and the pixels
   are those of single-buffer mode for every band height. */
typedef struct {
    band_sink crc;
    const void *buf[2];
    int wrong_buffer, waits, waits_on_sent, sent[2];
} two_sink;

static void two_on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    two_sink *s = (two_sink *)user;
    /* band n (0-based) must come from buffer n & 1 */
    int n = s->sent[0] + s->sent[1];
    if (fb->color != s->buf[n & 1]) s->wrong_buffer++;
    s->sent[n & 1]++;
    on_band(&s->crc, y0, rows, fb);
}

static void two_wait(void *user, const void *color)
{
    two_sink *s = (two_sink *)user;
    s->waits++;
    if (color != s->buf[0] && color != s->buf[1]) s->wrong_buffer++;
}

FXR_TEST(render_two_buffer_bands_match_single_buffer)
{
    NEEDS_FULL_FORM();
    static test_scene ts;
    build_scene(&ts, 160, 120);
    fit_config(&ts);
    uint32_t sum = 3 * ts.sph.mesh.nverts + 4;
    band_sink full;
    FXR_CHECK_EQ_INT("full frame render", render_bands(&ts.scene, 120, sum, &full, NULL), FXR_OK);
    const int heights[] = { 1, 5, 16, 40, 119, 120 };
    for (size_t k = 0; k < sizeof heights / sizeof heights[0]; k++) {
        int rows = heights[k];
        int fmt = fmt_in(), bpp = fxr_format_bpp(fmt);
        void *c0 = malloc((size_t)160 * rows * 4), *c1 = malloc((size_t)160 * rows * 4);
        uint16_t *depth = malloc((size_t)160 * rows * 2);
        uint32_t sb = fxr_render_scratch_size(sum);
        void *scratch = malloc(sb);
        two_sink s;
        memset(&s, 0, sizeof s);
        s.buf[0] = c0; s.buf[1] = c1;
        fxr_target t;
        memset(&t, 0, sizeof t);
        t.band.color = c0; t.band.depth = depth; t.band.width = 160; t.band.height = rows;
        t.band.stride = 160 * bpp; t.band.format = (uint8_t)fmt;
        t.band_ready = two_on_band; t.user = &s; t.scratch = scratch; t.scratch_bytes = sb;
        t.color2 = c1; t.buffer_wait = two_wait;
        char name[80];
        snprintf(name, sizeof name, "two buffers, band height %d", rows);
        FXR_CHECK_EQ_INT(name, fxr_render(&ts.scene, &t, NULL), FXR_OK);
        FXR_CHECK_EQ_INT(name, s.crc.crc, full.crc);
        FXR_CHECK_EQ_INT(name, s.wrong_buffer, 0);
        int bands = (120 + rows - 1) / rows;
        FXR_CHECK_EQ_INT(name, s.waits, bands);
        FXR_CHECK_EQ_INT(name, s.sent[0], (bands + 1) / 2);
        FXR_CHECK_EQ_INT(name, s.sent[1], bands / 2);
        free(c0); free(c1); free(depth); free(scratch);
    }
}

/* Vertex colours (GL_COLOR_MATERIAL, GL_AMBIENT_AND_DIFFUSE): a mesh whose
   every vertex colour is the material's ambient = diffuse colour renders
   exactly as the material does, in every shading mode; a different colour
   changes the picture; no colours, an unknown source, or the option compiled
   out are errors. */
FXR_TEST(render_vertex_colors)
{
    NEEDS_FULL_FORM();
    for (int c = 0; c < 256; c++) {
        uint32_t want = (uint32_t)((c * 16384 * 2 + 255) / 510);
        if ((((uint32_t)c * 16448u + 128u) >> 8) != want) {
            FXR_CHECK_EQ_INT("c8 -> Q1.14 multiply-shift", (((uint32_t)c * 16448u + 128u) >> 8), want);
            break;
        }
    }
    static test_scene ts;
    static uint8_t cols[3 * 33 * 17];
    const uint8_t rgb[3] = { 153, 51, 204 };   /* 0.6, 0.2, 0.8: exact in Q1.14 rounding of both paths */
    if (!FXR_ENABLE_VERTEX_COLORS)
        FXR_SKIP("FXR_ENABLE_VERTEX_COLORS 0 (render_compiled_out_refused checks that such objects are refused)");
    const int mode_on[3] = { FXR_ENABLE_FLAT, FXR_ENABLE_GOURAUD, FXR_ENABLE_PERPIXEL };
    for (int shade = 0; shade < 3; shade++) {
        band_sink a, b;
        if (!mode_on[shade])
            continue;   /* refused: render_compiled_out_refused */
        build_scene(&ts, 96, 64);
        fit_config(&ts);
        ts.scene.nobjects = 1;
        ts.obj[0].shading = (uint8_t)shade;
        for (int ch = 0; ch < 3; ch++) {
            fxr_q14 q = (fxr_q14)(((uint32_t)rgb[ch] * 16448u + 128u) >> 8);
            fxr_q14 *amb = ch == 0 ? &ts.mat[0].ambient.r : ch == 1 ? &ts.mat[0].ambient.g : &ts.mat[0].ambient.b;
            fxr_q14 *dif = ch == 0 ? &ts.mat[0].diffuse.r : ch == 1 ? &ts.mat[0].diffuse.g : &ts.mat[0].diffuse.b;
            *amb = *dif = q;
        }
        char name[80];
        snprintf(name, sizeof name, "material colours, shading %d", shade);
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, 16, 2000, &a, NULL), FXR_OK);
        for (uint32_t v = 0; v < ts.sph.mesh.nverts; v++) {
            cols[3 * v] = rgb[0]; cols[3 * v + 1] = rgb[1]; cols[3 * v + 2] = rgb[2];
        }
        ts.sph.mesh.colors = cols;
        ts.obj[0].colors = FXR_COLORS_VERTEX;
        ts.mat[0].ambient.r = ts.mat[0].diffuse.r = 0;   /* must not be used any more */
        snprintf(name, sizeof name, "vertex colours = material colours, shading %d", shade);
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, 16, 2000, &b, NULL), FXR_OK);
        FXR_CHECK_EQ_INT(name, b.crc, a.crc);
        for (uint32_t v = 0; v < ts.sph.mesh.nverts; v++)
            cols[3 * v] = (uint8_t)(v * 7);
        snprintf(name, sizeof name, "varying vertex colours change the picture, shading %d", shade);
        FXR_CHECK_EQ_INT(name, render_bands(&ts.scene, 16, 2000, &b, NULL), FXR_OK);
        FXR_CHECK(name, b.crc != a.crc);
    }
    band_sink b;
    ts.sph.mesh.colors = NULL;
    FXR_CHECK_EQ_INT("vertex colours without mesh colours", render_bands(&ts.scene, 16, 2000, &b, NULL), FXR_ERR_ARG);
    ts.sph.mesh.colors = cols;
    ts.obj[0].colors = 2;
    FXR_CHECK_EQ_INT("unknown colour source", render_bands(&ts.scene, 16, 2000, &b, NULL), FXR_ERR_ARG);
}

/* Full frame, RGB565, into px (w*h). */
/* One full frame into px (W x H pixels of the build's format, fmt_in()). */
static int render_frame(const fxr_scene *sc, void *px)
{
    int w = sc->width, h = sc->height, fmt = fmt_in();
    uint16_t *depth = malloc((size_t)w * (size_t)h * 2);
    uint32_t sb = fxr_render_scratch_bytes(sc, h);
    void *scratch = malloc(sb ? sb : 1);
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = px; t.band.depth = depth; t.band.width = w; t.band.height = h;
    t.band.stride = w * fxr_format_bpp(fmt); t.band.format = fmt;
    t.scratch = scratch; t.scratch_bytes = sb;
    int r = fxr_render(sc, &t, NULL);
    free(depth); free(scratch);
    return r;
}

/* Compact meshes (fxr_mesh.positions16 / normals16 / face_normals16):
   - lossless form (offset 0, step 2^-16: the int16 numbers are the Q16.16
     positions) renders exactly the bytes of the full form, in every shading
     mode, beside a full-form mesh in the same scene;
   - with an offset and coarser steps, the frame matches the full form of the
     same (reconstructed) positions but for a few edge pixels (the offset is
     folded into the matrices, rounded differently);
   - a step out of range, or no positions in either form, is FXR_ERR_ARG. */
FXR_TEST(render_compact_meshes)
{
    static test_scene ts;
    static int16_t p16[3 * 33 * 17], n16[3 * 33 * 17];
    static uint8_t a[160 * 120 * 4], b[160 * 120 * 4];
    build_scene(&ts, 160, 120);
    fit_config(&ts);
    const size_t npx = (size_t)160 * 120, bpp = (size_t)fxr_format_bpp(fmt_in());
    fxr_mesh *m = &ts.sph.mesh;
    for (uint32_t v = 0; v < m->nverts; v++) {
        fxr_vec3 *p = &ts.sph.pos[v];
        /* 3/8 of the unit sphere: every coordinate within int16 */
        p->x = p->x * 3 / 8; p->y = p->y * 3 / 8; p->z = p->z * 3 / 8;
        p16[3 * v] = (int16_t)p->x; p16[3 * v + 1] = (int16_t)p->y; p16[3 * v + 2] = (int16_t)p->z;
        n16[3 * v] = (int16_t)ts.sph.nrm[v].x; n16[3 * v + 1] = (int16_t)ts.sph.nrm[v].y;
        n16[3 * v + 2] = (int16_t)ts.sph.nrm[v].z;
    }
#if FXR_MESH_FORMS != 3
    /* one form compiled out (FXR_MESH_FORMS): a mesh in it is refused */
    if (!(FXR_MESH_FORMS & 1)) {
        FXR_CHECK_EQ_INT("full form compiled out", render_frame(&ts.scene, a), FXR_ERR_FORMAT);
        return;
    }
    m->positions = NULL; m->normals = NULL;
    m->positions16 = p16; m->normals16 = n16;
    m->pos_exp[0] = m->pos_exp[1] = m->pos_exp[2] = -16;
    FXR_CHECK_EQ_INT("compact form compiled out", render_frame(&ts.scene, a), FXR_ERR_FORMAT);
    return;
#endif
    FXR_CHECK_EQ_INT("full form", render_frame(&ts.scene, a), FXR_OK);
    m->positions = NULL; m->normals = NULL;
    m->positions16 = p16; m->normals16 = n16;
    m->pos_exp[0] = m->pos_exp[1] = m->pos_exp[2] = -16;
    FXR_CHECK_EQ_INT("lossless compact form", render_frame(&ts.scene, b), FXR_OK);
    int same = !memcmp(a, b, npx * bpp);
    FXR_CHECK("lossless compact form renders the full form's bytes (flat, Gouraud, per-pixel)", same);

    /* offset (0.25, -0.125, 0.5), steps 2^-15, 2^-14, 2^-13 */
    const int32_t off[3] = { 16384, -8192, 32768 };
    const int exps[3] = { -15, -14, -13 };
    for (uint32_t v = 0; v < m->nverts; v++)
        for (int k = 0; k < 3; k++) {
            int32_t *c = k == 0 ? &ts.sph.pos[v].x : k == 1 ? &ts.sph.pos[v].y : &ts.sph.pos[v].z;
            int sh = exps[k] + 16;
            int32_t q = (int32_t)floor((*c - off[k]) / (double)(1 << sh) + 0.5);
            p16[3 * v + k] = (int16_t)q;
            *c = off[k] + q * (1 << sh);      /* the position the compact form stands for */
        }
    m->pos_offset.x = off[0]; m->pos_offset.y = off[1]; m->pos_offset.z = off[2];
    for (int k = 0; k < 3; k++)
        m->pos_exp[k] = (int8_t)exps[k];
    FXR_CHECK_EQ_INT("compact form with offset and steps", render_frame(&ts.scene, b), FXR_OK);
    m->positions = ts.sph.pos; m->normals = ts.sph.nrm;
    FXR_CHECK_EQ_INT("full form of the same positions", render_frame(&ts.scene, a), FXR_OK);
    int diff = 0;
    for (size_t i = 0; i < npx; i++)
        diff += memcmp(&a[i * bpp], &b[i * bpp], bpp) != 0;
    FXR_CHECK_LE("pixels differing between the compact form and the full form of its positions", diff, 10);
    printf("compact form vs full form of its positions: %d of %d pixels differ\n", diff, 160 * 120);

    m->positions = NULL; m->normals = NULL;
    m->pos_exp[1] = 31;
    FXR_CHECK_EQ_INT("position step 2^31", render_frame(&ts.scene, b), FXR_ERR_ARG);
    m->pos_exp[1] = -31;
    FXR_CHECK_EQ_INT("position step 2^-31", render_frame(&ts.scene, b), FXR_ERR_ARG);
    m->pos_exp[1] = -14;
    m->positions16 = NULL;
    FXR_CHECK_EQ_INT("no positions in either form", render_frame(&ts.scene, b), FXR_ERR_ARG);
    uint32_t ntris = m->ntris;           /* vertices to transform but no triangles: still refused */
    m->ntris = 0;
    FXR_CHECK_EQ_INT("vertices without positions in either form, no triangles", render_frame(&ts.scene, b), FXR_ERR_ARG);
    m->ntris = ntris;
    m->positions16 = p16; m->normals16 = NULL;
    int smooth = 0;                     /* the sphere drawn smooth (a build may have flat only) */
    for (uint32_t o = 0; o < ts.scene.nobjects; o++)
        smooth |= ts.scene.objects[o].mesh == m && ts.scene.objects[o].shading != FXR_SHADING_FLAT;
    if (smooth)
        FXR_CHECK_EQ_INT("smooth shading without normals in either form", render_frame(&ts.scene, b), FXR_ERR_ARG);
}
