#define _DEFAULT_SOURCE /* M_PI */
/* Textures (docs/textures.md): the sampling arithmetic against GL's
   formulas in double, the specialised span loops against the generic one,
   band independence, the perspective error bound and GL's mipmap level
   against exact references, and the checks of bad textures. */
#include "check.h"
#include "fxr/render.h"
#include "../core/src/tex_internal.h"   /* fxr_tex_triangle: the rasterizer alone */
#include "../ports/fw/fw.h"             /* fxr_fw_crc32 */

#include <math.h>
#include <stdlib.h>
#include <string.h>

static fxr_q16 Q(double v) { return (fxr_q16)floor(v * 65536.0 + 0.5); }
static fxr_q14 Q14(double v) { return (fxr_q14)floor(v * 16384.0 + 0.5); }

/* Whether this build samples textures of format fmt with filter and
   nlevels levels (FXR_ENABLE_TEXTURES, FXR_TEX_FORMATS, FXR_ENABLE_TEX_LINEAR,
   FXR_ENABLE_TEX_MIPMAP: the option matrix compiles each out). */
static int tex_built(int fmt, int filter, int nlevels)
{
    return FXR_ENABLE_TEXTURES && ((FXR_TEX_FORMATS >> fmt) & 1) && (filter != FXR_TEX_LINEAR || FXR_ENABLE_TEX_LINEAR) &&
           (nlevels <= 1 || FXR_ENABLE_TEX_MIPMAP);
}
#define TEX_SKIP_WHY "its texture format, filter or mipmaps are compiled out (FXR_ENABLE_TEXTURES, FXR_TEX_FORMATS, FXR_ENABLE_TEX_LINEAR, FXR_ENABLE_TEX_MIPMAP)"
#define NEED_TEX(fmt, filter, nlevels) do { if (!tex_built(fmt, filter, nlevels)) FXR_SKIP(TEX_SKIP_WHY); } while (0)

/* ---- textures made here --------------------------------------------- */

typedef struct {
    fxr_texture t;
    fxr_tex_level lv[FXR_TEX_MAX_LEVELS];
    uint8_t *data;
    uint8_t pal[768];
} test_tex;

static uint32_t bytes_per(int fmt) { return fmt == FXR_TEX_RGB565 ? 2u : fmt == FXR_TEX_RGB888 ? 3u : fmt == FXR_TEX_XRGB8888 ? 4u : 1u; }

/* A w x h texture of `fmt` with a pattern (seeded), and with `mip` its
   box-filtered chain (as the hosted loader builds it). */
static void tex_make(test_tex *T, int fmt, int w, int h, int mip, int filter, int wrap, uint64_t seed)
{
    memset(T, 0, sizeof *T);
    int nl = 1;
    if (mip) {
        int m = w > h ? w : h;
        while (m > 1) { m >>= 1; nl++; }
    }
    size_t off[FXR_TEX_MAX_LEVELS], total = 0;
    uint32_t bpp = bytes_per(fmt);
    for (int k = 0; k < nl; k++) {
        uint32_t wk = (uint32_t)w >> k ? (uint32_t)w >> k : 1u, hk = (uint32_t)h >> k ? (uint32_t)h >> k : 1u;
        uint32_t stride = fmt == FXR_TEX_P4 ? (wk + 1) / 2 : wk * bpp;
        off[k] = total;
        T->lv[k].width = (uint16_t)wk; T->lv[k].height = (uint16_t)hk; T->lv[k].stride = stride;
        total += ((size_t)stride * hk + 3u) & ~(size_t)3u;
    }
    T->data = calloc(total + 4, 1);
    for (int k = 0; k < nl; k++)
        T->lv[k].texels = T->data + off[k];
    for (int q = 0; q < 768; q++)
        T->pal[q] = (uint8_t)(fxr_rand_u64(&seed) >> 56);
    /* level 0: smooth waves + sharp edges + noise, per channel */
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            uint8_t *row = T->data + (size_t)j * T->lv[0].stride;
            uint32_t n = (uint32_t)(fxr_rand_u64(&seed) >> 58);
            uint32_t c[3] = { (uint32_t)(128 + 90 * sin(i * 0.31) + n) & 255u, (uint32_t)(((i / 8 + j / 8) & 1) ? 220 : 40),
                              (uint32_t)(128 + 100 * cos(j * 0.23 + i * 0.05)) & 255u };
            switch (fmt) {
            case FXR_TEX_RGB565: { uint16_t v = (uint16_t)(((c[0] >> 3) << 11) | ((c[1] >> 2) << 5) | (c[2] >> 3)); memcpy(row + 2 * i, &v, 2); break; }
            case FXR_TEX_RGB888: row[3 * i] = (uint8_t)c[0]; row[3 * i + 1] = (uint8_t)c[1]; row[3 * i + 2] = (uint8_t)c[2]; break;
            case FXR_TEX_XRGB8888: { uint32_t v = (c[0] << 16) | (c[1] << 8) | c[2]; memcpy(row + 4 * i, &v, 4); break; }
            case FXR_TEX_L8: row[i] = (uint8_t)c[0]; break;
            case FXR_TEX_P4: row[i >> 1] |= (uint8_t)((c[0] & 15u) << ((i & 1) ? 0 : 4)); break;
            default: row[i] = (uint8_t)c[2]; break;
            }
        }
    for (int k = 1; k < nl; k++) {
        uint32_t pw = T->lv[k - 1].width, ph = T->lv[k - 1].height;
        for (uint32_t y = 0; y < T->lv[k].height; y++)
            for (uint32_t x = 0; x < T->lv[k].width; x++) {
                uint32_t sum[3] = {0, 0, 0};
                for (int q = 0; q < 4; q++) {
                    uint32_t sx = 2 * x + (uint32_t)(q & 1), sy = 2 * y + (uint32_t)(q >> 1);
                    if (sx >= pw) sx = pw - 1;
                    if (sy >= ph) sy = ph - 1;
                    const uint8_t *r = (const uint8_t *)T->lv[k - 1].texels + sy * T->lv[k - 1].stride;
                    uint32_t ch[3];
                    if (fmt == FXR_TEX_RGB565) { uint16_t v; memcpy(&v, r + 2 * sx, 2); ch[0] = v >> 11; ch[1] = (v >> 5) & 63; ch[2] = v & 31; }
                    else if (fmt == FXR_TEX_XRGB8888) { uint32_t v; memcpy(&v, r + 4 * sx, 4); ch[0] = (v >> 16) & 255; ch[1] = (v >> 8) & 255; ch[2] = v & 255; }
                    else if (fmt == FXR_TEX_RGB888) { ch[0] = r[3 * sx]; ch[1] = r[3 * sx + 1]; ch[2] = r[3 * sx + 2]; }
                    else ch[0] = ch[1] = ch[2] = r[sx];
                    for (int c = 0; c < 3; c++) sum[c] += ch[c];
                }
                uint8_t *d = (uint8_t *)T->lv[k].texels + y * T->lv[k].stride;
                uint32_t c[3] = { (sum[0] + 2) >> 2, (sum[1] + 2) >> 2, (sum[2] + 2) >> 2 };
                if (fmt == FXR_TEX_RGB565) { uint16_t v = (uint16_t)((c[0] << 11) | (c[1] << 5) | c[2]); memcpy(d + 2 * x, &v, 2); }
                else if (fmt == FXR_TEX_XRGB8888) { uint32_t v = (c[0] << 16) | (c[1] << 8) | c[2]; memcpy(d + 4 * x, &v, 4); }
                else if (fmt == FXR_TEX_RGB888) { d[3 * x] = (uint8_t)c[0]; d[3 * x + 1] = (uint8_t)c[1]; d[3 * x + 2] = (uint8_t)c[2]; }
                else d[x] = (uint8_t)c[0];
            }
    }
    T->t.levels = T->lv;
    T->t.palette = (fmt == FXR_TEX_P4 || fmt == FXR_TEX_P8) ? T->pal : NULL;
    T->t.format = (uint8_t)fmt;
    T->t.nlevels = (uint8_t)nl;
    T->t.filter = (uint8_t)filter;
    T->t.wrap_s = T->t.wrap_t = (uint8_t)wrap;
}

static void tex_free(test_tex *T) { free(T->data); T->data = NULL; }

/* The raw channel values of texel (i, j) of a level, and the channel maxima. */
static void raw_texel(const fxr_texture *t, int level, int i, int j, double *c, double *mx)
{
    const fxr_tex_level *l = &t->levels[level];
    const uint8_t *r = (const uint8_t *)l->texels + (size_t)j * l->stride;
    mx[0] = mx[1] = mx[2] = 255;
    switch (t->format) {
    case FXR_TEX_RGB565: { uint16_t v; memcpy(&v, r + 2 * i, 2); c[0] = v >> 11; c[1] = (v >> 5) & 63; c[2] = v & 31; mx[0] = mx[2] = 31; mx[1] = 63; return; }
    case FXR_TEX_RGB888: c[0] = r[3 * i]; c[1] = r[3 * i + 1]; c[2] = r[3 * i + 2]; return;
    case FXR_TEX_XRGB8888: { uint32_t v; memcpy(&v, r + 4 * i, 4); c[0] = (v >> 16) & 255; c[1] = (v >> 8) & 255; c[2] = v & 255; return; }
    case FXR_TEX_L8: c[0] = c[1] = c[2] = r[i]; return;
    default: {
        int k = t->format == FXR_TEX_P4 ? (r[i >> 1] >> ((i & 1) ? 0 : 4)) & 15 : r[i];
        c[0] = t->palette[3 * k]; c[1] = t->palette[3 * k + 1]; c[2] = t->palette[3 * k + 2];
        return;
    }
    }
}

static int wrapd(long i, int n, int mode)
{
    if (mode == FXR_TEX_CLAMP) return i < 0 ? 0 : i >= n ? n - 1 : (int)i;
    long r = i % n;
    return (int)(r < 0 ? r + n : r);
}

/* GL's sample in double: nearest texel, or bilinear with the exact
   fractions (GL 3.8.8), as factors of 4096. */
static void gl_sample(const fxr_texture *t, int level, double u, double v, double *out)
{
    const fxr_tex_level *l = &t->levels[level];
    double c[3], mx[3];
    if (t->filter == FXR_TEX_NEAREST) {
        raw_texel(t, level, wrapd((long)floor(u), l->width, t->wrap_s), wrapd((long)floor(v), l->height, t->wrap_t), c, mx);
        for (int k = 0; k < 3; k++) out[k] = 4096.0 * c[k] / mx[k];
        return;
    }
    double us = u - 0.5, vs = v - 0.5, fa = us - floor(us), fb = vs - floor(vs);
    long i0 = (long)floor(us), j0 = (long)floor(vs);
    double acc[3] = {0, 0, 0};
    for (int q = 0; q < 4; q++) {
        int di = q & 1, dj = q >> 1;
        raw_texel(t, level, wrapd(i0 + di, l->width, t->wrap_s), wrapd(j0 + dj, l->height, t->wrap_t), c, mx);
        double w = (di ? fa : 1 - fa) * (dj ? fb : 1 - fb);
        for (int k = 0; k < 3; k++) acc[k] += w * 4096.0 * c[k] / mx[k];
    }
    for (int k = 0; k < 3; k++) out[k] = acc[k];
}

/* ---- sampling ----------------------------------------------------------- */

/* The factors of every format, filter and wrap against GL's formulas:
   nearest within 0.52 of 4096 x texel / max (the rounding of mfac, also
   checked exhaustively for whole texels); bilinear within 0.52 + 2 x 4096 /
   256 (the 8-bit weights: each of the two lerps moves by less than 1/256
   of the channel range). */
FXR_TEST(tex_factors_match_gl_sampling)
{
    uint64_t seed = 77;
    const int fmts[6] = { FXR_TEX_RGB565, FXR_TEX_RGB888, FXR_TEX_XRGB8888, FXR_TEX_L8, FXR_TEX_P4, FXR_TEX_P8 };
    const int sizes[3][2] = { { 64, 32 }, { 40, 24 }, { 1, 7 } };
    for (int f = 0; f < 6; f++)
        for (int sz = 0; sz < 3; sz++)
            for (int filt = 0; filt < 2; filt++)
                for (int wr = 0; wr < 2; wr++) {
                    test_tex T;
                    tex_make(&T, fmts[f], sizes[sz][0], sizes[sz][1], 0, filt, wr, seed + (uint64_t)f);
                    double worst = 0;
                    for (int n = 0; n < 3000; n++) {
                        /* coordinates anywhere within 3 periods, some at texel edges */
                        int32_t u = (int32_t)(fxr_rand_u64(&seed) % (uint64_t)(6 * sizes[sz][0] * 65536)) - 3 * sizes[sz][0] * 65536;
                        int32_t v = (int32_t)(fxr_rand_u64(&seed) % (uint64_t)(6 * sizes[sz][1] * 65536)) - 3 * sizes[sz][1] * 65536;
                        if (n % 7 == 0) u &= ~0xFFFF;
                        if (n % 11 == 0) v = (v & ~0xFFFF) | 0x8000;
                        uint16_t m[3];
                        double ref[3];
                        fxr_tex_factors(&T.t, 0, u, v, m);
                        gl_sample(&T.t, 0, u / 65536.0, v / 65536.0, ref);
                        for (int k = 0; k < 3; k++)
                            if (fabs(m[k] - ref[k]) > worst) worst = fabs(m[k] - ref[k]);
                    }
                    char name[96];
                    snprintf(name, sizeof name, "format %d size %dx%d %s %s", fmts[f], sizes[sz][0], sizes[sz][1],
                             filt ? "linear" : "nearest", wr ? "clamp" : "repeat");
                    FXR_CHECK_LE(name, worst, filt ? 0.52 + 2.0 * 4096.0 / 256.0 : 0.52);
                    tex_free(&T);
                }
}

/* The factor of every whole texel value of every channel scale within 0.5
   of 4096 x / max, with both ends exact (REPLACE then maps a texel back to
   itself on a framebuffer of the same scale: docs/textures.md). */
FXR_TEST(tex_factor_tables_exact)
{
    const int maxes[3] = { 31, 63, 255 };
    for (int q = 0; q < 3; q++) {
        double worst = 0;
        for (int x = 0; x <= maxes[q]; x++) {
            uint32_t F = (uint32_t)x << 16;
            uint32_t m = q == 0 ? fxr_tex_mfac5(F) : q == 1 ? fxr_tex_mfac6(F) : fxr_tex_mfac8(F);
            double e = fabs(m - 4096.0 * x / maxes[q]);
            if (e > worst) worst = e;
            /* REPLACE on a framebuffer of the same scale gives the texel back */
            uint32_t out = ((uint32_t)(maxes[q] << 8) * m + (1u << 19)) >> 20;
            FXR_CHECK_EQ_INT(q == 0 ? "5-bit replace round trip" : q == 1 ? "6-bit replace round trip" : "8-bit replace round trip",
                             out, x);
        }
        FXR_CHECK_LE(q == 0 ? "5-bit factors" : q == 1 ? "6-bit factors" : "8-bit factors", worst, 0.5);
    }
}

/* fxr_tex_texel: every format's texel at wrapped coordinates (any
   integers, both wrap modes) as GL's unorm conversion to 8 bits,
   round(255 x / max), exactly. */
FXR_TEST(tex_texel_is_gl_unorm)
{
    const int fmts[6] = { FXR_TEX_RGB565, FXR_TEX_RGB888, FXR_TEX_XRGB8888, FXR_TEX_L8, FXR_TEX_P4, FXR_TEX_P8 };
    uint64_t seed = 31;
    for (int f = 0; f < 6; f++)
        for (int wr = 0; wr < 2; wr++) {
            test_tex T;
            tex_make(&T, fmts[f], 40, 16, 0, FXR_TEX_NEAREST, wr, 3 + (uint64_t)f);
            long bad = 0;
            for (int n = 0; n < 4000; n++) {
                int32_t i = (int32_t)(fxr_rand_u64(&seed) % 400) - 200, j = (int32_t)(fxr_rand_u64(&seed) % 160) - 80;
                uint8_t got[3];
                double c[3], mx[3];
                fxr_tex_texel(&T.t, 0, i, j, got);
                raw_texel(&T.t, 0, wrapd(i, 40, wr), wrapd(j, 16, wr), c, mx);
                for (int k = 0; k < 3; k++)
                    bad += got[k] != (int)floor(255.0 * c[k] / mx[k] + 0.5);
            }
            char name[64];
            snprintf(name, sizeof name, "format %d %s: channels not round(255 x / max)", fmts[f], wr ? "clamp" : "repeat");
            FXR_CHECK_EQ_INT(name, bad, 0);
            tex_free(&T);
        }
}

/* GL's level choice: lambda = log2(rho) within (d - 1/2, d + 1/2] gives
   level d, lambda <= 1/2 level 0, clamped to the last level. */
FXR_TEST(tex_level_of_rho2_is_gl_rounding)
{
    uint64_t seed = 5;
    for (int n = 0; n < 200000; n++) {
        double lam = fxr_rand_range(&seed, -3.0, 14.0);
        double rho2 = pow(2.0, 2 * lam);
        uint64_t raw = (uint64_t)(rho2 * 4294967296.0);
        double lq = 0.5 * log2((double)raw / 4294967296.0);
        int want = lq <= 0.5 ? 0 : (int)ceil(lq + 0.5) - 1;
        if (want > 12) want = 12;
        /* skip values within double rounding of a boundary */
        double frac = lq - floor(lq);
        if (fabs(frac - 0.5) < 1e-9)
            continue;
        int got = fxr_tex_level_of_rho2(raw, 13);
        if (got != want) {
            char c[80];
            snprintf(c, sizeof c, "lambda %.9f", lq);
            FXR_CHECK_EQ_INT(c, got, want);
        }
    }
}

/* ---- rendering through fxr_render ------------------------------------ */

/* A grid of n x n quads over [-1, 1]^2 in z = 0 (normal +z) with
   texture coordinates (x + 1)/2 s, (y + 1)/2 s + off. */
typedef struct {
    fxr_vec3 pos[33 * 33];
    fxr_vec3q14 nrm[33 * 33];
    fxr_q16 tc[2 * 33 * 33];
    fxr_index idx[6 * 32 * 32];
    fxr_mesh mesh;
} grid_mesh;

static void make_grid(grid_mesh *g, int n, double s, double off)
{
    uint32_t v = 0, t = 0;
    for (int i = 0; i <= n; i++)
        for (int j = 0; j <= n; j++, v++) {
            double x = -1 + 2.0 * j / n, y = -1 + 2.0 * i / n;
            g->pos[v].x = Q(x); g->pos[v].y = Q(y); g->pos[v].z = 0;
            g->nrm[v].x = 0; g->nrm[v].y = 0; g->nrm[v].z = Q14(1);
            g->tc[2 * v] = Q((x + 1) / 2 * s + off);
            g->tc[2 * v + 1] = Q((y + 1) / 2 * s - off);
        }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            fxr_index a = (fxr_index)(i * (n + 1) + j), b = (fxr_index)(a + 1), c = (fxr_index)(a + n + 2), d = (fxr_index)(a + n + 1);
            g->idx[6 * t] = a; g->idx[6 * t + 1] = b; g->idx[6 * t + 2] = c;
            g->idx[6 * t + 3] = c; g->idx[6 * t + 4] = d; g->idx[6 * t + 5] = a;
            t++;
        }
    memset(&g->mesh, 0, sizeof g->mesh);
    g->mesh.positions = g->pos; g->mesh.normals = g->nrm; g->mesh.indices = g->idx; g->mesh.texcoords = g->tc;
    g->mesh.nverts = v; g->mesh.ntris = 2 * t;
}

typedef struct {
    grid_mesh big, small;
    fxr_material mat;
    fxr_pow_table pow;
    fxr_lighting L;
    fxr_object obj[3];
    fxr_scene scene;
} tex_scene;

/* Three textured objects: a ground plane of 2 huge triangles at a grazing
   angle (the general path, perspective segments, near-plane clipping), a
   16x16 grid facing the camera (small triangles: the fast path), and a
   second ground grid further away (mixed). */
static void build_tex_scene(tex_scene *ts, const fxr_texture *tex, int shading, int env, int w, int h, double s)
{
    memset(ts, 0, sizeof *ts);
    make_grid(&ts->big, 1, 8 * s, 0.3);
    make_grid(&ts->small, 16, s, -0.1);
    ts->mat.ambient.r = ts->mat.ambient.g = ts->mat.ambient.b = Q14(0.9);
    ts->mat.diffuse.r = Q14(0.8); ts->mat.diffuse.g = Q14(0.7); ts->mat.diffuse.b = Q14(0.9);
    ts->mat.specular.r = ts->mat.specular.g = ts->mat.specular.b = Q14(0.4);
    FXR_CHECK("pow table", fxr_pow_table_build(&ts->pow, Q(16)));
    ts->mat.shininess = &ts->pow;
    fxr_vec3 eye = { Q(0.2), Q(0.9), Q(3.5) }, tgt = { 0, Q(0.1), 0 }, up = { 0, Q(1), 0 };
    fxr_mat4_look_at(&ts->scene.view, &eye, &tgt, &up);
    fxr_projection_perspective(&ts->scene.proj, fxr_angle_from_deg(Q(60)), Q((double)w / h), Q(0.5), Q(60));
    fxr_light wl;
    memset(&wl, 0, sizeof wl);
    wl.type = FXR_LIGHT_DIRECTIONAL;
    wl.to_light.x = Q14(0.3); wl.to_light.y = Q14(0.8); wl.to_light.z = Q14(0.52);
    wl.color.r = wl.color.g = wl.color.b = Q14(0.8);
    wl.kc = FXR_Q16_ONE;
    fxr_light_to_eye(&ts->L.light[0], &wl, &ts->scene.view);
    ts->L.nlights = 1;
    ts->L.global_ambient.r = ts->L.global_ambient.g = ts->L.global_ambient.b = Q14(0.2);
    fxr_mat4 R, S, T, tmp;
    const fxr_vec3 ax = { FXR_Q16_ONE, 0, 0 }, ay = { 0, FXR_Q16_ONE, 0 };
    for (int o = 0; o < 3; o++) {
        fxr_object *ob = &ts->obj[o];
        ob->mesh = o == 1 ? &ts->small.mesh : &ts->big.mesh;
        ob->material = &ts->mat;
        ob->shading = (uint8_t)shading;
        ob->texture = tex;
        ob->tex_env = (uint8_t)env;
    }
    /* ground: scale 20, rotate -90 about x, down 1 (crosses the near plane) */
    fxr_mat4_scale(&S, Q(20), Q(20), Q(20));
    fxr_mat4_rotate(&R, fxr_angle_from_deg(Q(-90)), &ax);
    fxr_mat4_translate(&T, 0, Q(-1), Q(-8));
    fxr_mat4_mul(&tmp, &R, &S);
    fxr_mat4_mul(&ts->obj[0].model, &T, &tmp);
    fxr_mat4_scale(&S, Q(0.9), Q(0.9), Q(0.9));
    fxr_mat4_rotate(&R, fxr_angle_from_deg(Q(25)), &ay);
    fxr_mat4_translate(&T, Q(0.4), Q(0.2), Q(0));
    fxr_mat4_mul(&tmp, &R, &S);
    fxr_mat4_mul(&ts->obj[1].model, &T, &tmp);
    fxr_mat4_scale(&S, Q(3), Q(3), Q(3));
    fxr_mat4_rotate(&R, fxr_angle_from_deg(Q(-80)), &ax);
    fxr_mat4_translate(&T, Q(-1.5), Q(-0.6), Q(-4));
    fxr_mat4_mul(&tmp, &R, &S);
    fxr_mat4_mul(&ts->obj[2].model, &T, &tmp);
    ts->obj[2].offset_factor = Q(1); ts->obj[2].offset_units = Q(2);
    ts->scene.width = w; ts->scene.height = h;
    ts->scene.clear_rgb[0] = 10; ts->scene.clear_rgb[1] = 20; ts->scene.clear_rgb[2] = 30;
    ts->scene.depth_test = 1; ts->scene.depth_func = FXR_DEPTH_LEQUAL; ts->scene.cull = FXR_CULL_OFF;
    ts->scene.lighting = &ts->L;
    ts->scene.objects = ts->obj; ts->scene.nobjects = 3;
}

typedef struct { uint32_t crc; uint8_t *frame; int bpp; int w; } frame_sink;

static void frame_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    frame_sink *s = (frame_sink *)user;
    for (int32_t r = 0; r < rows; r++) {
        const uint8_t *src = (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride;
        s->crc = fxr_fw_crc32(s->crc, src, (size_t)fb->width * (size_t)s->bpp);
        if (s->frame)
            memcpy(s->frame + (size_t)(y0 + r) * (size_t)s->w * (size_t)s->bpp, src, (size_t)s->w * (size_t)s->bpp);
    }
}

/* Renders sc in bands of `rows` rows with `scratch_verts` records of
   scratch; the frame's CRC (and its bytes into frame when not NULL). */
static int render_frame(const fxr_scene *sc, int fmt, int rows, uint32_t scratch_verts, uint32_t *crc, uint8_t *frame,
                        fxr_stats *st)
{
    int w = sc->width, bpp = fxr_format_bpp(fmt);
    uint8_t *color = malloc((size_t)w * (size_t)rows * (size_t)bpp);
    uint16_t *depth = malloc((size_t)w * (size_t)rows * 2);
    uint32_t sb = fxr_render_scratch_size(scratch_verts);
    void *scratch = sb ? malloc(sb) : NULL;
    frame_sink s = { 0, frame, bpp, w };
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = w; t.band.height = rows;
    t.band.stride = w * bpp; t.band.format = (uint8_t)fmt;
    t.band_ready = frame_band; t.user = &s;
    t.scratch = scratch; t.scratch_bytes = sb;
    int r = fxr_render(sc, &t, st);
    free(color); free(depth); free(scratch);
    *crc = s.crc;
    return r;
}

/* The specialised RGB565 loops (nearest / linear, repeat / clamp, modulate /
   replace, linear / quadratic steps, clamp-free inside) give exactly the
   bytes of the generic loop: the generic one draws RGB565_BE (the same
   pixel value, bytes swapped). */
FXR_TEST(tex_fast_loops_equal_generic)
{
#if !FXR_ENABLE_TEX_FAST_LOOPS
    FXR_SKIP("FXR_ENABLE_TEX_FAST_LOOPS 0: no specialised loops, every format is drawn by the generic one");
#endif
    const int shadings[3] = { FXR_SHADING_FLAT, FXR_SHADING_GOURAUD, FXR_SHADING_PHONG };
    int cases = 0, skipped = 0;
    for (int mip = 0; mip < 2; mip++)
        for (int filt = 0; filt < 2; filt++)
            for (int wr = 0; wr < 2; wr++)
                for (int npot = 0; npot < 2; npot++)
                    for (int sh = 0; sh < 3; sh++)
                        for (int env = 0; env < 2; env++) {
                            if (mip && npot)
                                continue;
                            if (!tex_built(FXR_TEX_RGB565, filt, mip ? 2 : 1)) {
                                skipped++;
                                continue;
                            }
                            test_tex T;
                            tex_make(&T, FXR_TEX_RGB565, npot ? 40 : 64, npot ? 24 : 32, mip, filt, wr, 11);
                            tex_scene *ts = malloc(sizeof *ts);
                            build_tex_scene(ts, &T.t, shadings[sh], env, 160, 120, wr ? 1.0 : 2.5);
                            size_t n = 160 * 120;
                            uint8_t *a = calloc(n, 2), *b = calloc(n, 2);
                            uint32_t ca, cb;
                            fxr_stats st;
                            int ra = render_frame(&ts->scene, FXR_FMT_RGB565, 16, 2000, &ca, a, &st);
                            int rb = render_frame(&ts->scene, FXR_FMT_RGB565_BE, 16, 2000, &cb, b, NULL);
                            char name[128];
                            snprintf(name, sizeof name, "%s %s %s %s shading %d %s", mip ? "mipmap" : "one level",
                                     filt ? "linear" : "nearest", wr ? "clamp" : "repeat", npot ? "40x24" : "64x32", sh,
                                     env ? "replace" : "modulate");
                            FXR_CHECK_EQ_INT(name, ra, FXR_OK);
                            FXR_CHECK_EQ_INT(name, rb, FXR_OK);
                            long diff = 0;
                            for (size_t i = 0; i < n; i++)
                                if (a[2 * i] != b[2 * i + 1] || a[2 * i + 1] != b[2 * i])
                                    diff++;
                            FXR_CHECK_EQ_INT(name, diff, 0);
                            FXR_CHECK_GE(name, st.pixels_drawn, 4000);
                            cases++;
                            free(a); free(b); free(ts);
                            tex_free(&T);
                        }
    if (!cases)
        FXR_SKIP(TEX_SKIP_WHY);
    FXR_CHECK_EQ_INT("cases", cases + skipped, 2 * 2 * 2 * 2 * 3 * 2 - 2 * 2 * 3 * 2);
}

/* The same, triangle by triangle, on random input: random RGB565 texels
   (every channel value), sizes from 1 to 256 texels a side, random
   colours up to the channel maxima, u and v far from the origin either
   side, LESS and LEQUAL against a depth buffer of random values around
   the triangle's own (so the test passes and fails inside one span),
   repeat (powers of two, some mipmapped) and clamp-to-edge (any size,
   coordinates beyond the edges), spans starting at every alignment, small
   (fast path) and large (general path, with and without perspective)
   triangles.  The RGB565 band is drawn by the specialised loops (on
   x86-64 hosts their eight-lane SSE2 form, raster_tex.c x8_row), the
   RGB565_BE band by the generic loop, and the RGB565 frame once more in
   one-row bands (the general path's multi-row calls against one row a
   call): fragments, depth values and pixels must be equal. */
FXR_TEST(tex_fast_loops_random_triangles)
{
#if !FXR_ENABLE_TEX_FAST_LOOPS
    FXR_SKIP("FXR_ENABLE_TEX_FAST_LOOPS 0: no specialised loops, every format is drawn by the generic one");
#endif
    NEED_TEX(FXR_TEX_RGB565, FXR_TEX_NEAREST, 1);
    const int W = 203, H = 64;
    const size_t n = (size_t)W * H;
    uint16_t *ca = malloc(2 * n), *cb = malloc(2 * n), *da = malloc(2 * n), *db = malloc(2 * n);
    uint16_t *c1 = malloc(2 * n), *d1 = malloc(2 * n);
    uint64_t seed = 77;
    long frags = 0, tris = 0;
    for (int it = 0; it < 1500; it++) {
        const int lw = (int)(fxr_rand_u64(&seed) % 9), lh = (int)(fxr_rand_u64(&seed) % 9);
        const int filt = tex_built(FXR_TEX_RGB565, FXR_TEX_LINEAR, 1) ? (int)(fxr_rand_u64(&seed) & 1) : FXR_TEX_NEAREST;
        const int wrap = it % 3 == 2 ? FXR_TEX_CLAMP : FXR_TEX_REPEAT;
        /* clamp: any size (its loops take non-powers of two); repeat: powers of two, some mipmapped */
        const int tw = wrap == FXR_TEX_CLAMP ? 1 + (int)(fxr_rand_u64(&seed) % 200) : 1 << lw;
        const int th = wrap == FXR_TEX_CLAMP ? 1 + (int)(fxr_rand_u64(&seed) % 200) : 1 << lh;
        const int mip = wrap == FXR_TEX_REPEAT && it % 5 == 1 && tex_built(FXR_TEX_RGB565, filt, 2);
        test_tex T;
        tex_make(&T, FXR_TEX_RGB565, tw, th, mip, filt, wrap, (uint64_t)it);
        for (int k = 0; k < T.t.nlevels; k++)
            for (uint32_t i = 0; i < T.lv[k].width * T.lv[k].height; i++) {
                uint16_t v = (uint16_t)(fxr_rand_u64(&seed) >> 48);
                memcpy((uint8_t *)T.lv[k].texels + 2 * i, &v, 2);
            }
        fxr_tex_state ts;
        memset(&ts, 0, sizeof ts);
        ts.tex = &T.t;
        ts.env = (uint8_t)(it % 5 == 4 ? FXR_TEX_REPLACE : FXR_TEX_MODULATE);
        ts.nvary = 3;
        ts.depth_test = it % 7 != 6;
        ts.depth_func = (uint8_t)(it & 1 ? FXR_DEPTH_LEQUAL : FXR_DEPTH_LESS);
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        const double ext = it % 3 == 0 ? 24.0 : it % 3 == 1 ? 90.0 : 400.0;
        const double cx = fxr_rand_range(&seed, -20, W + 20), cy = fxr_rand_range(&seed, -10, H + 10);
        const double zc = fxr_rand_range(&seed, 0.001, 0.999) * FXR_Z14_FAR;
        const double u0 = fxr_rand_range(&seed, -3000, 3000), t0 = fxr_rand_range(&seed, -3000, 3000);
        for (int k = 0; k < 3; k++) {
            v[k].x = (int32_t)((cx + fxr_rand_range(&seed, -ext / 2, ext / 2)) * FXR_SUBPIXEL_ONE);
            v[k].y = (int32_t)((cy + fxr_rand_range(&seed, -ext / 4, ext / 4)) * FXR_SUBPIXEL_ONE);
            double z = zc + fxr_rand_range(&seed, -0.02, 0.02) * FXR_Z14_FAR;
            v[k].z14 = (int32_t)(z < 0 ? 0 : z > FXR_Z14_FAR ? FXR_Z14_FAR : z);
            v[k].w = it % 4 == 3 ? (int32_t)(fxr_rand_range(&seed, 1, 3) * 65536) : 65536;
            for (int c = 0; c < 3; c++) {   /* the channel value plus the rounding half (tex_internal.h) */
                const double top = (c == 1 ? 63.0 : 31.0) * 65536 + 32768;
                const uint64_t r = fxr_rand_u64(&seed) % 8;
                v[k].v[c] = (int32_t)(r == 0 ? 32768 : r == 1 ? top : fxr_rand_range(&seed, 32768, top));
            }
            /* clamp: around the texture, partly beyond its edges; repeat: anywhere */
            const double uc = wrap == FXR_TEX_CLAMP ? tw * 0.5 : u0, vc = wrap == FXR_TEX_CLAMP ? th * 0.5 : t0;
            v[k].v[3] = (int32_t)((uc + fxr_rand_range(&seed, -ext, ext) * tw / 32.0 * (mip ? 8 : 1)) * 65536);
            v[k].v[4] = (int32_t)((vc + fxr_rand_range(&seed, -ext, ext) * th / 32.0 * (mip ? 8 : 1)) * 65536);
        }
        /* stored depth: the triangle's own depth give or take, per pixel */
        for (size_t i = 0; i < n; i++) {
            double z = zc / 16384.0 + fxr_rand_range(&seed, -0.03, 0.03) * 65535.0;
            da[i] = db[i] = (uint16_t)(z < 0 ? 0 : z > 65535 ? 65535 : z);
            ca[i] = (uint16_t)(fxr_rand_u64(&seed) >> 48);
            cb[i] = (uint16_t)((ca[i] >> 8) | (ca[i] << 8));
        }
        memcpy(c1, ca, 2 * n);
        memcpy(d1, da, 2 * n);
        fxr_framebuffer fa = { ca, ts.depth_test ? da : NULL, W, H, 2 * W, 0, FXR_FMT_RGB565 };
        fxr_framebuffer fbe = { cb, ts.depth_test ? db : NULL, W, H, 2 * W, 0, FXR_FMT_RGB565_BE };
        const uint32_t ra = fxr_tex_triangle(&fa, W, H, &ts, &v[0], &v[1], &v[2]);
        const uint32_t rb = fxr_tex_triangle(&fbe, W, H, &ts, &v[0], &v[1], &v[2]);
        /* and in one-row bands: every call one row (the general path's
           multi-row calls against one row at a time) */
        uint32_t r1 = 0;
        for (int y = 0; y < H; y++) {
            fxr_framebuffer f1 = { c1 + (size_t)y * W, ts.depth_test ? d1 + (size_t)y * W : NULL, W, 1, 2 * W, y, FXR_FMT_RGB565 };
            r1 += fxr_tex_triangle(&f1, W, H, &ts, &v[0], &v[1], &v[2]);
        }
        char name[160];
        snprintf(name, sizeof name, "triangle %d (%dx%d%s %s %s %s %s, extent %.0f, w %s)", it, tw, th, mip ? " mipmapped" : "",
                 wrap == FXR_TEX_CLAMP ? "clamp" : "repeat", filt ? "linear" : "nearest", ts.env == FXR_TEX_REPLACE ? "replace" : "modulate",
                 !ts.depth_test ? "no depth" : ts.depth_func ? "lequal" : "less", ext, it % 4 == 3 ? "varies" : "1");
        FXR_CHECK_EQ_INT(name, ra, rb);
        FXR_CHECK_EQ_INT(name, r1, ra);
        long dpx = 0, ddz = 0, dband = 0;
        for (size_t i = 0; i < n; i++) {
            const uint16_t g = (uint16_t)((cb[i] >> 8) | (cb[i] << 8));
            if (ca[i] != g && !dpx++)
                printf("  %s: first differing pixel (%d, %d): 0x%04x, generic 0x%04x\n", name, (int)(i % (size_t)W),
                       (int)(i / (size_t)W), ca[i], g);
            if (da[i] != db[i])
                ddz++;
            if (c1[i] != ca[i] || d1[i] != da[i])
                dband++;
        }
        FXR_CHECK_EQ_INT(name, dpx, 0);
        FXR_CHECK_EQ_INT(name, ddz, 0);
        FXR_CHECK_EQ_INT(name, dband, 0);
        frags += (long)ra;
        tris += ra > 0;
        tex_free(&T);
        if (dpx || ddz || dband || ra != rb || r1 != ra)
            break;
    }
    printf("  tex_fast_loops_random_triangles: %ld triangles drew %ld fragments, equal to the generic loop\n", tris, frags);
    FXR_CHECK_GE("triangles that drew", tris, 1000);
    FXR_CHECK_GE("fragments", frags, 500000);
    free(ca); free(cb); free(da); free(db); free(c1); free(d1);
}

/* Textured frames do not depend on the band height or the vertex scratch. */
FXR_TEST(tex_bands_identical_to_full_frame)
{
    NEED_TEX(FXR_TEX_RGB565, FXR_TEX_LINEAR, 2);
    const int heights[5] = { 1, 3, 7, 16, 60 };
    const uint32_t caches[3] = { 0, 12, 100000 };
    for (int mip = 0; mip < 2; mip++) {
        test_tex T;
        tex_make(&T, FXR_TEX_RGB565, 64, 64, mip, mip, FXR_TEX_REPEAT, 3);
        tex_scene *ts = malloc(sizeof *ts);
        build_tex_scene(ts, &T.t, FXR_SHADING_GOURAUD, FXR_TEX_MODULATE, 160, 120, 2.0);
        for (int fmt = 0; fmt < 5; fmt++) {
            uint32_t full, crc;
            FXR_CHECK_EQ_INT("full frame", render_frame(&ts->scene, fmt, 120, 100000, &full, NULL, NULL), FXR_OK);
            for (int k = 0; k < 5; k++)
                for (int c = 0; c < 3; c++) {
                    char name[96];
                    snprintf(name, sizeof name, "%s format %d band height %d scratch %u", mip ? "mipmapped" : "plain", fmt,
                             heights[k], caches[c]);
                    FXR_CHECK_EQ_INT(name, render_frame(&ts->scene, fmt, heights[k], caches[c], &crc, NULL, NULL), FXR_OK);
                    FXR_CHECK_EQ_INT(name, crc, full);
                }
        }
        free(ts);
        tex_free(&T);
    }
}

/* REPLACE of an RGB565 texture on an RGB565 framebuffer writes the texels
   themselves: every written pixel is a texel value of the texture. */
FXR_TEST(tex_replace_writes_texels)
{
    NEED_TEX(FXR_TEX_RGB565, FXR_TEX_NEAREST, 1);
    test_tex T;
    tex_make(&T, FXR_TEX_RGB565, 64, 32, 0, FXR_TEX_NEAREST, FXR_TEX_REPEAT, 9);
    static uint8_t seen[65536];
    memset(seen, 0, sizeof seen);
    for (int i = 0; i < 64 * 32; i++) {
        uint16_t v;
        memcpy(&v, (const uint8_t *)T.lv[0].texels + 2 * i, 2);
        seen[v] = 1;
    }
    tex_scene *ts = malloc(sizeof *ts);
    build_tex_scene(ts, &T.t, FXR_SHADING_GOURAUD, FXR_TEX_REPLACE, 160, 120, 2.0);
    ts->scene.clear_rgb[0] = ts->scene.clear_rgb[1] = ts->scene.clear_rgb[2] = 0;
    uint16_t *fr = calloc(160 * 120, 2);
    uint32_t crc;
    fxr_stats st;
    FXR_CHECK_EQ_INT("render", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 4000, &crc, (uint8_t *)fr, &st), FXR_OK);
    long bad = 0, drawn = 0;
    for (int i = 0; i < 160 * 120; i++) {
        if (fr[i] == 0)
            continue;
        drawn++;
        bad += !seen[fr[i]];
    }
    FXR_CHECK_GE("pixels drawn", drawn, 4000);
    FXR_CHECK_EQ_INT("pixels that are not a texel", bad, 0);
    free(fr); free(ts);
    tex_free(&T);
}

/* The same image as RGB888, XRGB8888 and (its colours fitting) P8 renders
   the same frame; as L8 what a grey image in RGB888 renders. */
FXR_TEST(tex_formats_agree)
{
    NEED_TEX(FXR_TEX_RGB888, FXR_TEX_LINEAR, 1);
    NEED_TEX(FXR_TEX_XRGB8888, FXR_TEX_LINEAR, 1);
    NEED_TEX(FXR_TEX_P8, FXR_TEX_LINEAR, 1);
    test_tex a, b, c;
    tex_make(&a, FXR_TEX_RGB888, 32, 32, 0, FXR_TEX_LINEAR, FXR_TEX_REPEAT, 4);
    tex_make(&b, FXR_TEX_XRGB8888, 32, 32, 0, FXR_TEX_LINEAR, FXR_TEX_REPEAT, 4);
    tex_make(&c, FXR_TEX_P8, 32, 32, 0, FXR_TEX_LINEAR, FXR_TEX_REPEAT, 4);
    /* c: index = (i + j) & 255 with the palette of a's texels at those indices */
    for (int j = 0; j < 32; j++)
        for (int i = 0; i < 32; i++) {
            int k = (i * 7 + j * 3) & 255;
            uint8_t *pa = (uint8_t *)a.lv[0].texels + (size_t)j * a.lv[0].stride + 3 * i;
            uint8_t *pb = (uint8_t *)b.lv[0].texels + (size_t)j * b.lv[0].stride + 4 * i;
            ((uint8_t *)c.lv[0].texels)[(size_t)j * c.lv[0].stride + i] = (uint8_t)k;
            pa[0] = c.pal[3 * k]; pa[1] = c.pal[3 * k + 1]; pa[2] = c.pal[3 * k + 2];
            uint32_t v = ((uint32_t)pa[0] << 16) | ((uint32_t)pa[1] << 8) | pa[2];
            memcpy(pb, &v, 4);
        }
    uint32_t crc[3];
    const fxr_texture *tx[3] = { &a.t, &b.t, &c.t };
    for (int q = 0; q < 3; q++) {
        tex_scene *ts = malloc(sizeof *ts);
        build_tex_scene(ts, tx[q], FXR_SHADING_GOURAUD, FXR_TEX_MODULATE, 128, 96, 2.0);
        FXR_CHECK_EQ_INT("render", render_frame(&ts->scene, FXR_FMT_XRGB8888, 96, 4000, &crc[q], NULL, NULL), FXR_OK);
        free(ts);
    }
    FXR_CHECK_EQ_INT("xrgb8888 vs rgb888", crc[1], crc[0]);
    FXR_CHECK_EQ_INT("p8 vs rgb888", crc[2], crc[0]);
    tex_free(&a); tex_free(&b); tex_free(&c);
}

/* ---- the rasterizer alone: perspective and levels ------------------- */

#if FXR_ENABLE_TEXTURES
/* Exact perspective-correct u at window position (px, py) of a triangle
   (window-space barycentrics, then 1/w weighting). */
static double exact_attr(const fxr_rvert *v, int k, double px, double py, int extrapolate)
{
    double x0 = v[0].x, y0 = v[0].y, x1 = v[1].x, y1 = v[1].y, x2 = v[2].x, y2 = v[2].y;
    double d = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    double l1 = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / d;
    double l2 = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / d;
    double l0 = 1 - l1 - l2;
    (void)extrapolate;
    double q0 = l0 / v[0].w, q1 = l1 / v[1].w, q2 = l2 / v[2].w;
    return (q0 * v[0].v[k] + q1 * v[1].v[k] + q2 * v[2].v[k]) / (q0 + q1 + q2);
}
#endif

/* An index texture: texel i of a 1024 x 1 XRGB8888 texture holds i, so a
   REPLACE fragment on an XRGB8888 framebuffer shows the texel it sampled.
   Random triangles with strong perspective (w from 1 to 8), small and
   large: every fragment's texel is floor(u) of the exact perspective u,
   except where u is within the stated bound of a texel edge:
   FXR_TEX_PERSPECTIVE_MAX_ERROR / 256 texel (affine triangles and
   quadratic segments) + 2^-10 (the plane and step rounding). */
FXR_TEST(tex_perspective_within_bound)
{
    NEED_TEX(FXR_TEX_XRGB8888, FXR_TEX_NEAREST, 1);
#if FXR_ENABLE_TEXTURES
    const int W = 256, H = 192;
    test_tex T;
    memset(&T, 0, sizeof T);
    uint32_t *tx = malloc(1024 * 4);
    for (int i = 0; i < 1024; i++) tx[i] = (uint32_t)i;
    T.lv[0].texels = tx; T.lv[0].width = 1024; T.lv[0].height = 1; T.lv[0].stride = 4096;
    T.t.levels = T.lv; T.t.format = FXR_TEX_XRGB8888; T.t.nlevels = 1; T.t.filter = FXR_TEX_NEAREST;
    T.t.wrap_s = T.t.wrap_t = FXR_TEX_CLAMP;
    FXR_CHECK_EQ_INT("index texture", fxr_texture_check(&T.t), FXR_OK);
    fxr_tex_state ts;
    memset(&ts, 0, sizeof ts);
    ts.tex = &T.t; ts.env = FXR_TEX_REPLACE; ts.nvary = 3;
    uint32_t *fb_px = malloc((size_t)W * H * 4);
    fxr_framebuffer fb = { fb_px, NULL, W, H, W * 4, 0, FXR_FMT_XRGB8888 };
    uint64_t seed = 2024;
    const double bound = FXR_TEX_PERSPECTIVE_MAX_ERROR / 256.0 + 1.0 / 1024.0;
    double worst = 0;
    long frags = 0, near_edge = 0;
    for (int n = 0; n < 400; n++) {
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        double ext = n % 2 ? 28.0 : 200.0;          /* small (fast path) and large */
        double cx = fxr_rand_range(&seed, 20, W - 20), cy = fxr_rand_range(&seed, 20, H - 20);
        for (int k = 0; k < 3; k++) {
            v[k].x = (int32_t)((cx + fxr_rand_range(&seed, -ext / 2, ext / 2)) * FXR_SUBPIXEL_ONE);
            v[k].y = (int32_t)((cy + fxr_rand_range(&seed, -ext / 2, ext / 2)) * FXR_SUBPIXEL_ONE);
            v[k].z14 = 1 << 20;
            v[k].w = (int32_t)(fxr_rand_range(&seed, 1, n % 3 ? 8 : 1.05) * 65536);
            v[k].v[3] = (int32_t)(fxr_rand_range(&seed, 1, 1023) * 65536);
            v[k].v[4] = 32768;
            v[k].v[0] = v[k].v[1] = v[k].v[2] = 32768;
        }
        for (int i = 0; i < W * H; i++) fb_px[i] = 0xFFFFFFFFu;
        fxr_tex_triangle(&fb, W, H, &ts, &v[0], &v[1], &v[2]);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                uint32_t got = fb_px[y * W + x];
                if (got == 0xFFFFFFFFu)
                    continue;
                frags++;
                double u = exact_attr(v, 3, (x + 0.5) * FXR_SUBPIXEL_ONE, (y + 0.5) * FXR_SUBPIXEL_ONE, 0) / 65536.0;
                long want = (long)floor(u);
                if (want < 0) want = 0;
                if (want > 1023) want = 1023;
                if ((long)got != want) {
                    /* the distance from u to the edge between the two texels */
                    double edge = (long)got > want ? (double)got : (double)want;
                    double dist = fabs(u - edge);
                    if ((long)got - want > 1 || want - (long)got > 1)
                        dist = 1e9;
                    if (dist > worst) worst = dist;
                    near_edge++;
                }
            }
    }
    printf("  tex_perspective_within_bound: %ld fragments, %ld on the other side of a texel edge, farthest %.5f texel (bound %.5f)\n",
           frags, near_edge, worst, bound);
    FXR_CHECK_GE("fragments", frags, 100000);
    FXR_CHECK_LE("texel-edge distance of a different texel", worst, bound);
    free(fb_px); free(tx);
#endif
}

/* GL's mipmap level per 2x2 quad, computed in double from the exact
   perspective u, v at the quad's pixels, against the level the core used
   (each level of a level-index texture holds its number).  Perspective
   triangles (the general path) follow GL's quads: a different level only
   where lambda is within 0.01 of a boundary.  Affine triangles use one
   level per triangle (the documented approximation): the share of
   fragments whose level differs from GL's per-quad level and the largest
   |lambda_GL - boundary| among them are measured and bounded. */
FXR_TEST(tex_mipmap_levels_as_gl)
{
    NEED_TEX(FXR_TEX_L8, FXR_TEX_NEAREST, 2);
#if FXR_ENABLE_TEXTURES
    const int W = 256, H = 192;
    const int tw = 256;
    test_tex T;
    memset(&T, 0, sizeof T);
    uint8_t *buf = calloc(2 * tw * tw + 64, 1);
    size_t off = 0;
    for (int k = 0; k < 9; k++) {
        int s = tw >> k;
        T.lv[k].texels = buf + off; T.lv[k].width = (uint16_t)s; T.lv[k].height = (uint16_t)s; T.lv[k].stride = (uint32_t)s;
        memset(buf + off, k * 20, (size_t)s * s);
        off += (size_t)s * s;
    }
    T.t.levels = T.lv; T.t.format = FXR_TEX_L8; T.t.nlevels = 9; T.t.filter = FXR_TEX_NEAREST;
    T.t.wrap_s = T.t.wrap_t = FXR_TEX_REPEAT;
    FXR_CHECK_EQ_INT("level texture", fxr_texture_check(&T.t), FXR_OK);
    fxr_tex_state ts;
    memset(&ts, 0, sizeof ts);
    ts.tex = &T.t; ts.env = FXR_TEX_REPLACE; ts.nvary = 3;
    uint8_t *fb_px = malloc((size_t)W * H);
    fxr_framebuffer fb = { fb_px, NULL, W, H, W, 0, FXR_FMT_L8 };
    uint64_t seed = 99;
    long persp_frags = 0, persp_bad = 0, aff_frags = 0, aff_bad = 0;
    double persp_worst = 0, aff_worst = 0;
    for (int n = 0; n < 400; n++) {
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        int small = n % 2;
        double ext = small ? 28.0 : 220.0;
        double cx = fxr_rand_range(&seed, 20, W - 20), cy = fxr_rand_range(&seed, 20, H - 20);
        double scale = pow(2.0, fxr_rand_range(&seed, -1, 6));
        for (int k = 0; k < 3; k++) {
            double px = cx + fxr_rand_range(&seed, -ext / 2, ext / 2), py = cy + fxr_rand_range(&seed, -ext / 2, ext / 2);
            v[k].x = (int32_t)(px * FXR_SUBPIXEL_ONE);
            v[k].y = (int32_t)(py * FXR_SUBPIXEL_ONE);
            v[k].z14 = 1 << 20;
            v[k].w = (int32_t)(fxr_rand_range(&seed, 1, small ? 1.003 : 6) * 65536);
            v[k].v[3] = (int32_t)(px * scale * 65536);
            v[k].v[4] = (int32_t)((py * scale + fxr_rand_range(&seed, -8, 8)) * 65536);
        }
        for (int i = 0; i < W * H; i++) fb_px[i] = 255;
        fxr_tex_triangle(&fb, W, H, &ts, &v[0], &v[1], &v[2]);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int got = fb_px[y * W + x];
                if (got == 255)
                    continue;
                got /= 20;
                double qx = (x & ~1) + 0.5, qy = (y & ~1) + 0.5, s1 = FXR_SUBPIXEL_ONE;
                double u0 = exact_attr(v, 3, qx * s1, qy * s1, 1), v0 = exact_attr(v, 4, qx * s1, qy * s1, 1);
                double ux = exact_attr(v, 3, (qx + 1) * s1, qy * s1, 1) - u0, vx = exact_attr(v, 4, (qx + 1) * s1, qy * s1, 1) - v0;
                double uy = exact_attr(v, 3, qx * s1, (qy + 1) * s1, 1) - u0, vy = exact_attr(v, 4, qx * s1, (qy + 1) * s1, 1) - v0;
                double rho2 = fmax(ux * ux + vx * vx, uy * uy + vy * vy) / (65536.0 * 65536.0);
                double lam = 0.5 * log2(rho2);
                int want = lam <= 0.5 ? 0 : (int)ceil(lam + 0.5) - 1;
                if (want > 8) want = 8;
                double dist = fabs(lam - (floor(lam - 0.5) + 1.5));   /* to the nearest boundary d + 1/2 */
                if (small) aff_frags++; else persp_frags++;
                if (got != want) {
                    if (small) { aff_bad++; if (dist > aff_worst) aff_worst = dist; }
                    else { persp_bad++; if (dist > persp_worst) persp_worst = dist; }
                }
            }
    }
    printf("  tex_mipmap_levels_as_gl: perspective %ld fragments, %ld at another level (lambda within %.4f of a boundary);"
           " affine %ld fragments, %ld (%.2f%%) at another level (within %.4f)\n",
           persp_frags, persp_bad, persp_worst, aff_frags, aff_bad, aff_frags ? 100.0 * aff_bad / aff_frags : 0.0, aff_worst);
    FXR_CHECK_GE("perspective fragments", persp_frags, 100000);
    FXR_CHECK_GE("affine fragments", aff_frags, 10000);
    FXR_CHECK_LE("perspective: lambda distance of a different level", persp_worst, 0.01);
    FXR_CHECK_LE("affine: lambda distance of a different level", aff_worst, 0.02);
    free(fb_px); free(buf);
#endif
}

/* ---- checks --------------------------------------------------------- */

FXR_TEST(tex_check_rejects_bad_textures)
{
    NEED_TEX(FXR_TEX_RGB565, FXR_TEX_LINEAR, 2);
    test_tex T;
    tex_make(&T, FXR_TEX_RGB565, 64, 32, 1, FXR_TEX_LINEAR, FXR_TEX_REPEAT, 1);
    FXR_CHECK_EQ_INT("good", fxr_texture_check(&T.t), FXR_OK);
    T.t.nlevels = 3;
    FXR_CHECK_EQ_INT("incomplete mipmap chain", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.nlevels = 7;
    T.lv[2].width = 15;
    FXR_CHECK_EQ_INT("level of the wrong size", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.lv[2].width = 16;
    T.lv[1].stride = 10;
    FXR_CHECK_EQ_INT("stride shorter than a row", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.lv[1].stride = 64;
    T.lv[0].texels = (const uint8_t *)T.lv[0].texels + 1;
    FXR_CHECK_EQ_INT("misaligned 16-bit texels", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.lv[0].texels = (const uint8_t *)T.lv[0].texels - 1;
    T.t.format = FXR_TEX_P8;
    FXR_CHECK_EQ_INT("palette format without a palette", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.format = 9;
    FXR_CHECK_EQ_INT("unknown format", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.format = FXR_TEX_RGB565;
    T.t.filter = 2;
    FXR_CHECK_EQ_INT("unknown filter", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.filter = FXR_TEX_NEAREST;
    T.t.wrap_t = 3;
    FXR_CHECK_EQ_INT("unknown wrap", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.wrap_t = FXR_TEX_CLAMP;
    T.lv[0].width = 40;
    T.t.nlevels = 1;
    T.lv[0].stride = 80;
    FXR_CHECK_EQ_INT("non-power-of-two without mipmaps", fxr_texture_check(&T.t), FXR_OK);
    T.t.nlevels = 7;
    FXR_CHECK_EQ_INT("non-power-of-two with mipmaps", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.t.nlevels = 1;
    T.lv[0].width = 5000;
    FXR_CHECK_EQ_INT("wider than FXR_TEX_MAX_DIM", fxr_texture_check(&T.t), FXR_ERR_ARG);
    T.lv[0].width = 64;
    T.lv[0].stride = 128;
    T.t.nlevels = 7;
    FXR_CHECK_EQ_INT("restored", fxr_texture_check(&T.t), FXR_OK);

    /* fxr_render: texture coordinates needed; textured lines, points and
       per-pixel shading with vertex colours are not implemented */
    tex_scene *ts = malloc(sizeof *ts);
    build_tex_scene(ts, &T.t, FXR_SHADING_GOURAUD, FXR_TEX_MODULATE, 64, 48, 1.0);
    uint32_t crc;
    FXR_CHECK_EQ_INT("textured scene", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL), FXR_OK);
    ts->big.mesh.texcoords = NULL;
    FXR_CHECK_EQ_INT("no texture coordinates", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL), FXR_ERR_ARG);
    ts->big.mesh.texcoords = ts->big.tc;
    ts->obj[1].mode = FXR_MODE_LINE;
    FXR_CHECK_EQ_INT("textured lines", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL), FXR_ERR_FORMAT);
    ts->obj[1].mode = FXR_MODE_FILL;
    static uint8_t cols[3 * 33 * 33];
    ts->small.mesh.colors = cols;
    ts->obj[1].colors = FXR_COLORS_VERTEX;
    ts->obj[1].shading = FXR_SHADING_PHONG;
    FXR_CHECK_EQ_INT("per-pixel, vertex colours and a texture", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL),
                     FXR_ERR_FORMAT);
    ts->obj[1].shading = FXR_SHADING_GOURAUD;
    FXR_CHECK_EQ_INT("Gouraud, vertex colours and a texture", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL),
                     FXR_OK);
    ts->obj[0].tex_env = 7;
    FXR_CHECK_EQ_INT("unknown environment", render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL), FXR_ERR_ARG);
    free(ts);
    tex_free(&T);
}

/* What the build compiles out is refused, never drawn wrongly:
   fxr_texture_check and fxr_render give FXR_ERR_FORMAT for a texture of a
   format, filter or level count this build cannot sample, and FXR_OK for
   the others. */
FXR_TEST(tex_compiled_out_refused)
{
    const int fmts[6] = { FXR_TEX_RGB565, FXR_TEX_RGB888, FXR_TEX_XRGB8888, FXR_TEX_L8, FXR_TEX_P4, FXR_TEX_P8 };
    int refused = 0;
    for (int f = 0; f < 6; f++)
        for (int filt = 0; filt < 2; filt++)
            for (int mip = 0; mip < 2; mip++) {
                if (mip && (fmts[f] == FXR_TEX_P4 || fmts[f] == FXR_TEX_P8))
                    continue;
                test_tex T;
                tex_make(&T, fmts[f], 16, 16, mip, filt, FXR_TEX_REPEAT, 2);
                int built = tex_built(fmts[f], filt, T.t.nlevels);
                char name[96];
                snprintf(name, sizeof name, "format %d %s%s: check", fmts[f], filt ? "linear" : "nearest", mip ? " mipmapped" : "");
                FXR_CHECK_EQ_INT(name, fxr_texture_check(&T.t), built ? FXR_OK : FXR_ERR_FORMAT);
                tex_scene *ts = malloc(sizeof *ts);
                build_tex_scene(ts, &T.t, FXR_SHADING_GOURAUD, FXR_TEX_MODULATE, 64, 48, 1.0);
                uint32_t crc;
                snprintf(name, sizeof name, "format %d %s%s: fxr_render", fmts[f], filt ? "linear" : "nearest", mip ? " mipmapped" : "");
                FXR_CHECK_EQ_INT(name, render_frame(&ts->scene, FXR_FMT_RGB565, 16, 100, &crc, NULL, NULL),
                                 built ? FXR_OK : FXR_ERR_FORMAT);
                refused += !built;
                free(ts);
                tex_free(&T);
            }
    printf("  tex_compiled_out_refused: %d of 20 format/filter/level combinations compiled out\n", refused);
}
