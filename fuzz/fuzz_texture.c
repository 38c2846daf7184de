/* libFuzzer target for textures: the hosted texture loader (ports/hosted/
 * texture_host.c: size limits, mipmap chains, palettes, format conversion)
 * on random images, then the textured triangle path (core/src/raster_tex.c:
 * the small-triangle and general paths, perspective segments, levels,
 * every filter / wrap / environment / framebuffer format) on random
 * window-space triangles with any texture coordinates.  Checked on every
 * input, not only "no crash":
 *   - the loader fails exactly when the image breaks a stated limit (a side
 *     beyond FXR_TEX_MAX_DIM, `mipmap` on a non-power-of-two size, more
 *     colours than a p4 / p8 palette holds), with a message naming the
 *     scene line and no texels left behind; otherwise fxr_texture_check
 *     accepts the texture, and every texel the core reads (fxr_tex_texel,
 *     with wrapping) equals the host's (what the OSMesa reference gets),
 *     and for the exact formats (rgb888, xrgb8888, p4, p8) the image pixel;
 *   - no write outside the band: the colour rows have padding filled with a
 *     canary that must survive, and the buffers are exactly sized heap
 *     blocks (ASan catches any byte beyond them);
 *   - coverage: with depth off a textured triangle writes exactly the
 *     pixels an exact integer reference says (pixel centres, top-left
 *     rule), the same as an untextured one;
 *   - REPLACE of a nearest RGB565 texture on an RGB565 band writes texels:
 *     every written pixel is a texel value of one of its levels.
 * Build and run: make fuzz-texture [FUZZ_SECONDS=60] (host_tests/fuzz_texture.mk).
 * Input layout: a stream of bytes read by take(); running out gives zeros.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fxr/raster.h"
#include "fxr/texture.h"
#include "../core/src/tex_internal.h"
#include "scene.h"

#define S FXR_SUBPIXEL_BITS
#define MAXW 64
#define MAXH 48
#define PAD 8
#define CANARY 0xA5

typedef struct { const uint8_t *p; size_t n; } stream;

static uint32_t take(stream *s, int bytes)
{
    uint32_t v = 0;
    for (int i = 0; i < bytes; i++) {
        v = (v << 8) | (s->n ? *s->p : 0);
        if (s->n) { s->p++; s->n--; }
    }
    return v;
}

static void fail(const char *why)
{
    fprintf(stderr, "fuzz_texture: %s\n", why);
    abort();
}

/* ---- the image the loader decodes ------------------------------------ */

static struct {
    int w, h, ncolours, fail;
    const uint8_t *bytes;
    size_t n;
} img;

/* The installed image reader: a w x h image whose pixels are drawn from
   ncolours colours (so palette formats succeed or fail on their limit),
   or the reader's own failure. */
static int fuzz_reader(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen)
{
    if (img.fail) {
        snprintf(err, errlen, "%s: cannot decode (fuzz)", path);
        return 2;
    }
    size_t np = (size_t)img.w * (size_t)img.h;
    uint8_t *p = malloc(np * 3u);
    if (!p)
        abort();
    for (size_t i = 0; i < np; i++) {
        uint32_t b = img.n ? img.bytes[i % img.n] : 0;
        /* colour k of ncolours: distinct RGB triples */
        uint32_t k = (uint32_t)((b + i / 7u * (img.ncolours > 16)) % (uint32_t)img.ncolours);
        p[3 * i] = (uint8_t)(k * 37u);
        p[3 * i + 1] = (uint8_t)(k >> 3 ^ (k * 11u));
        p[3 * i + 2] = (uint8_t)(k / 7u * 29u + k % 7u);
    }
    *w = img.w; *h = img.h; *rgb = p;
    return 0;
}

/* The distinct colours the reader produces (the oracle of the palette limit). */
static int distinct_colours(void)
{
    int w, h;
    uint8_t *rgb;
    char err[64];
    if (fuzz_reader("x", &w, &h, &rgb, err, sizeof err))
        return 0;
    static uint8_t seen[1 << 24];
    int n = 0;
    size_t np = (size_t)w * (size_t)h;
    for (size_t i = 0; i < np; i++) {
        uint32_t c = ((uint32_t)rgb[3 * i] << 16) | ((uint32_t)rgb[3 * i + 1] << 8) | rgb[3 * i + 2];
        if (!seen[c]) { seen[c] = 1; n++; }
    }
    for (size_t i = 0; i < np; i++)
        seen[((uint32_t)rgb[3 * i] << 16) | ((uint32_t)rgb[3 * i + 1] << 8) | rgb[3 * i + 2]] = 0;
    free(rgb);
    return n;
}

/* ---- the band -------------------------------------------------------- */

typedef struct {
    fxr_framebuffer fb;
    int32_t frame_w, frame_h;
    uint8_t *color;
    size_t color_bytes;
    uint16_t *depth;
    int row_bytes;
} target;

static void check_canary(const target *t)
{
    for (int32_t r = 0; r < t->fb.height; r++)
        for (int32_t k = t->row_bytes; k < t->fb.stride; k++)
            if (t->color[(size_t)r * (size_t)t->fb.stride + (size_t)k] != CANARY)
                fail("a byte of the row padding was written");
}

/* Exact coverage (fuzz_raster.c's reference): pixel centres, top-left
   rule, within the band rows and min(frame_w, band width) columns; 0 when
   a vertex is beyond FXR_RASTER_COORD_MAX. */
static long ref_coverage(const target *t, const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    const fxr_rvert *v[3] = {a, b, c};
    for (int k = 0; k < 3; k++)
        if (v[k]->x < -FXR_RASTER_COORD_MAX || v[k]->x > FXR_RASTER_COORD_MAX ||
            v[k]->y < -FXR_RASTER_COORD_MAX || v[k]->y > FXR_RASTER_COORD_MAX)
            return 0;
    int64_t area = ((int64_t)b->x - a->x) * ((int64_t)c->y - a->y) - ((int64_t)c->x - a->x) * ((int64_t)b->y - a->y);
    if (area == 0)
        return 0;
    int32_t jlo = t->fb.y0 < 0 ? 0 : t->fb.y0;
    int32_t jhi = t->fb.y0 + t->fb.height < t->frame_h ? t->fb.y0 + t->fb.height : t->frame_h;
    int32_t ihi = t->frame_w < t->fb.width ? t->frame_w : t->fb.width;
    long n = 0;
    for (int32_t j = jlo; j < jhi; j++)
        for (int32_t i = 0; i < ihi; i++) {
            int64_t px = (int64_t)i * (1 << S) + (1 << (S - 1)), py = (int64_t)j * (1 << S) + (1 << (S - 1));
            int in = 1;
            for (int e = 0; e < 3 && in; e++) {
                const fxr_rvert *p = v[e], *q = v[(e + 1) % 3];
                int64_t nx = -((int64_t)q->y - p->y), ny = (int64_t)q->x - p->x;
                if (area < 0) { nx = -nx; ny = -ny; }
                int64_t E = nx * (px - p->x) + ny * (py - p->y);
                if (E < 0 || (E == 0 && !(nx > 0 || (nx == 0 && ny > 0))))
                    in = 0;
            }
            n += in;
        }
    return n;
}

/* A signed value of one of several magnitudes (fuzz_raster.c's). */
static int32_t take_coord(stream *s, int32_t unit)
{
    uint32_t sel = take(s, 1), raw = take(s, 4);
    switch (sel % 8) {
    case 0: return (int32_t)(raw % 64u) - 8;
    case 1: return (int32_t)(raw % (uint32_t)(unit * 64)) - unit * 8;
    case 2: return (int32_t)(raw % (uint32_t)(unit * 1024)) - unit * 512;
    case 3: return FXR_RASTER_COORD_MAX - (int32_t)(raw % 4u);
    case 4: return -FXR_RASTER_COORD_MAX - 2 + (int32_t)(raw % 4u);
    case 5: return (sel & 8) ? INT32_MAX - (int32_t)(raw % 4u) : INT32_MIN + (int32_t)(raw % 4u);
    default: return (int32_t)raw;
    }
}

/* A texture coordinate (Q16.16 texels): inside the texture, a few periods
   out, as far as the hosted loaders go (2^14 texels), or any int32 (what
   fxr_tex_vertex_uv saturates to). */
static int32_t take_uv(stream *s, int32_t size)
{
    uint32_t sel = take(s, 1), raw = take(s, 4);
    switch (sel % 6) {
    case 0: case 1: return (int32_t)((uint64_t)raw % ((uint64_t)size << 16));
    case 2: return (int32_t)((int64_t)((uint64_t)raw % ((uint64_t)size << 20)) - ((int64_t)size << 19));
    case 3: return (int32_t)(raw % (1u << 31)) - (1 << 30);
    case 4: return (sel & 8) ? INT32_MAX - (int32_t)(raw % 4u) : INT32_MIN + (int32_t)(raw % 4u);
    default: return (int32_t)raw;
    }
}

/* A window coordinate: mostly within 8 pixels of the frame (triangles that
   cover pixels), else take_coord's magnitudes. */
static int32_t take_xy(stream *s, int32_t unit, int32_t frame)
{
    uint32_t sel = take(s, 1);
    if (sel % 4 == 3)
        return take_coord(s, unit);
    return (int32_t)(take(s, 4) % (uint32_t)((frame + 16) * unit)) - 8 * unit;
}

static void frag(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b)
{
    (void)user;
    *r = (v[0] >> 16) & 255; *g = (v[1] >> 16) & 255; *b = 200;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    stream s = {data, size};

    /* ---- the loader ---- */
    fxr_host_set_image_reader(fuzz_reader);
    fxr_host_texture ht;
    memset(&ht, 0, sizeof ht);
    snprintf(ht.name, sizeof ht.name, "t");
    snprintf(ht.path, sizeof ht.path, "fuzz.png");
    ht.line = 7;
    ht.format = (int)(take(&s, 1) % 6);
    ht.filter = (int)(take(&s, 1) & 1);
    ht.wrap = (int)(take(&s, 1) & 1);
    int palette = ht.format == HS_TEX_P4 || ht.format == HS_TEX_P8;
    ht.mipmap = !palette && (take(&s, 1) & 1);   /* the parser refuses mipmap for p4 / p8 */
    uint32_t sz = take(&s, 1);
    if (sz < 8) {
        /* a long side: at and past the core's limit */
        img.w = FXR_TEX_MAX_DIM - 1 + (int)(sz % 3);
        img.h = 1 + (int)(sz & 1);
        if (sz & 4) { int q = img.w; img.w = img.h; img.h = q; }
    } else {
        img.w = 1 + (int)(take(&s, 1) % 40);
        img.h = 1 + (int)(take(&s, 1) % 40);
        if (sz & 1) {   /* powers of two (mipmaps) */
            img.w = 1 << (img.w % 7);
            img.h = 1 << (img.h % 7);
        }
    }
    img.ncolours = 1 + (int)(take(&s, 2) % 300);
    img.fail = take(&s, 1) == 0xFF;
    size_t nb = take(&s, 1);
    if (nb > s.n) nb = s.n;
    img.bytes = s.p; img.n = nb;
    s.p += nb; s.n -= nb;

    int ncol = distinct_colours();
    int want_fail = img.fail || img.w > FXR_TEX_MAX_DIM || img.h > FXR_TEX_MAX_DIM ||
                    (ht.mipmap && ((img.w & (img.w - 1)) || (img.h & (img.h - 1)))) ||
                    (ht.format == HS_TEX_P4 && ncol > 16) || (ht.format == HS_TEX_P8 && ncol > 256);
    char err[1024] = "";
    int r = fxr_host_texture_load(&ht, "fuzz.scene", err, sizeof err);
    if ((r != 0) != want_fail)
        fail(r ? "the loader refused an image within every limit" : "the loader accepted an image beyond a limit");
    if (r) {
        if (r != 2 || !strstr(err, "fuzz.scene:7: texture 't'") || ht.texels)
            fail("a refused image: not one message naming the scene line, or texels left behind");
        return 0;
    }

    /* the core's view of it (as ports/hosted/core_bridge.c builds it) */
    static const uint8_t fmt_of[] = { FXR_TEX_RGB565, FXR_TEX_RGB888, FXR_TEX_XRGB8888, FXR_TEX_L8, FXR_TEX_P4, FXR_TEX_P8 };
    fxr_tex_level lv[FXR_TEX_MAX_LEVELS];
    fxr_texture tex;
    memset(&tex, 0, sizeof tex);
    for (int k = 0; k < ht.nlevels; k++) {
        uint32_t w = (uint32_t)ht.width, h = (uint32_t)ht.height;
        lv[k].texels = (const uint8_t *)ht.texels + ht.level_off[k];
        lv[k].width = (uint16_t)(w >> k ? w >> k : 1);
        lv[k].height = (uint16_t)(h >> k ? h >> k : 1);
        lv[k].stride = ht.level_stride[k];
    }
    tex.levels = lv;
    tex.format = fmt_of[ht.format];
    tex.palette = palette ? &ht.palette[0][0] : NULL;
    tex.nlevels = (uint8_t)ht.nlevels;
    tex.filter = (uint8_t)(ht.filter ? FXR_TEX_LINEAR : FXR_TEX_NEAREST);
    tex.wrap_s = tex.wrap_t = (uint8_t)(ht.wrap ? FXR_TEX_CLAMP : FXR_TEX_REPEAT);
    if (fxr_texture_check(&tex) != FXR_OK)
        fail("fxr_texture_check refuses what the loader made");
    {
        int w, h;
        uint8_t *rgb;
        char e2[64];
        if (fuzz_reader("x", &w, &h, &rgb, e2, sizeof e2))
            abort();
        int exact = ht.format == HS_TEX_RGB888 || ht.format == HS_TEX_XRGB8888 || palette;
        for (int n = 0; n < 96; n++) {
            int32_t i = (int32_t)take(&s, 2) - 32768, j = (int32_t)take(&s, 2) - 32768;
            if (n < 64) { i = n % w; j = n / w % h; }   /* the first texels, then any (wrapped) */
            uint8_t a[3], b[3];
            fxr_tex_texel(&tex, 0, i, j, a);
            int wi = ht.wrap ? (i < 0 ? 0 : i >= w ? w - 1 : i) : ((i % w) + w) % w;
            int wj = ht.wrap ? (j < 0 ? 0 : j >= h ? h - 1 : j) : ((j % h) + h) % h;
            fxr_host_texel_rgb(&ht, wi, wj, b);
            if (memcmp(a, b, 3))
                fail("fxr_tex_texel differs from the host's texel");
            if (exact && memcmp(a, rgb + ((size_t)(h - 1 - wj) * (size_t)w + (size_t)wi) * 3u, 3))
                fail("an exact format's texel differs from the image pixel");
        }
        free(rgb);
    }

    /* ---- textured triangles ---- */
    static const uint8_t formats[5] = {FXR_FMT_RGB565, FXR_FMT_RGB565_BE, FXR_FMT_RGB888, FXR_FMT_XRGB8888, FXR_FMT_L8};
    target t;
    memset(&t, 0, sizeof t);
    t.frame_w = 1 + (int32_t)(take(&s, 1) % MAXW);
    t.frame_h = 1 + (int32_t)(take(&s, 1) % MAXH);
    t.fb.format = formats[take(&s, 1) % 5];
    int bpp = fxr_format_bpp(t.fb.format);
    t.fb.width = t.frame_w + (int32_t)(take(&s, 1) % 3) - 1;
    if (t.fb.width < 1) t.fb.width = 1;
    t.fb.height = 1 + (int32_t)(take(&s, 1) % (uint32_t)t.frame_h);
    t.fb.y0 = (int32_t)(take(&s, 1) % (uint32_t)(t.frame_h + 4)) - 2;
    t.row_bytes = t.fb.width * bpp;
    int align = (bpp == 2 || bpp == 4) ? bpp : 1;
    t.fb.stride = t.row_bytes + align * (int32_t)(take(&s, 1) % PAD);
    t.color_bytes = (size_t)t.fb.stride * (size_t)t.fb.height;
    t.color = malloc(t.color_bytes);
    t.depth = malloc((size_t)t.fb.width * (size_t)t.fb.height * sizeof *t.depth);
    if (!t.color || !t.depth)
        abort();
    memset(t.color, CANARY, t.color_bytes);
    t.fb.color = t.color;
    t.fb.depth = t.depth;

    /* REPLACE of nearest RGB565 texels on RGB565: the texel values, and a
       clear value that is none of them */
    static uint8_t is_texel[65536];
    int texel_check = ht.format == HS_TEX_RGB565 && !ht.filter && t.fb.format == FXR_FMT_RGB565;
    uint16_t sentinel = 0;
    if (texel_check) {
        memset(is_texel, 0, sizeof is_texel);
        for (int k = 0; k < ht.nlevels; k++)
            for (uint32_t j = 0; j < lv[k].height; j++)
                for (uint32_t i = 0; i < lv[k].width; i++) {
                    uint16_t v;
                    memcpy(&v, (const uint8_t *)lv[k].texels + j * lv[k].stride + 2 * i, 2);
                    is_texel[v] = 1;
                }
        while (is_texel[sentinel])
            sentinel++;
    }

    int ntri = 1 + (int)(take(&s, 1) % 4);
    for (int n = 0; n < ntri; n++) {
        fxr_tex_state ts;
        memset(&ts, 0, sizeof ts);
        uint32_t flags = take(&s, 1);
        ts.tex = &tex;
        ts.env = (flags & 1) ? FXR_TEX_REPLACE : FXR_TEX_MODULATE;
        ts.flat = (flags >> 1) & 1;
        ts.depth_test = (flags >> 2) & 1;
        ts.depth_func = (flags >> 3) & 1;
        ts.offset_on = (flags >> 4) & 1;
        ts.offset_factor = (fxr_q16)take(&s, 4);
        ts.offset_units = (fxr_q16)take(&s, 4);
        int perpixel = (flags >> 5) & 1;
        ts.nvary = perpixel ? 6 : 3;
        if (perpixel) { ts.frag = frag; ts.frag_user = NULL; }
        /* colour varyings in the framebuffer's channel scale (with the
           rounding half); per-pixel varyings Q16.16 up to +-4096 */
        int32_t cmax[3] = {255, 255, 255};
        if (t.fb.format == FXR_FMT_RGB565 || t.fb.format == FXR_FMT_RGB565_BE) { cmax[0] = cmax[2] = 31; cmax[1] = 63; }
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        int32_t unit = 1 << S;
        for (int k = 0; k < 3; k++) {
            v[k].x = take_xy(&s, unit, t.frame_w);
            v[k].y = take_xy(&s, unit, t.frame_h);
            v[k].z14 = (int32_t)(take(&s, 4) % (uint32_t)FXR_Z14_FAR);
            v[k].w = 1 + (int32_t)(take(&s, 4) % (uint32_t)INT32_MAX);
            if (take(&s, 1) & 1)
                v[k].w = 65536 + (int32_t)(take(&s, 2) * 16u);   /* w 1 .. 17: ordinary perspective */
            for (int m = 0; m < ts.nvary; m++)
                v[k].v[m] = perpixel ? (int32_t)(take(&s, 4) % (1u << 29)) - (1 << 28)
                                     : (int32_t)(take(&s, 4) % ((uint32_t)cmax[m] << 16 | 1u)) + 32768;
            v[k].v[ts.nvary] = take_uv(&s, ht.width);
            v[k].v[ts.nvary + 1] = take_uv(&s, ht.height);
            if (ts.flat && k)
                for (int m = 0; m < 3; m++)
                    v[k].v[m] = v[0].v[m];
        }
        if (texel_check) {
            for (int32_t r2 = 0; r2 < t.fb.height; r2++)
                for (int32_t x = 0; x < t.fb.width; x++)
                    memcpy(t.color + (size_t)r2 * (size_t)t.fb.stride + 2u * (size_t)x, &sentinel, 2);
        } else {
            static const uint8_t grey[3] = {1, 2, 3};
            fxr_fb_clear(&t.fb, grey, 65535);
        }
        for (size_t q = 0; q < (size_t)t.fb.width * (size_t)t.fb.height; q++)
            t.depth[q] = 65535;
        uint32_t got = fxr_tex_triangle(&t.fb, t.frame_w, t.frame_h, &ts, &v[0], &v[1], &v[2]);
        check_canary(&t);
        long want = ref_coverage(&t, &v[0], &v[1], &v[2]);
        if (!ts.depth_test ? (long)got != want : (long)got > want)
            fail("textured coverage differs from the exact reference");
#ifdef FUZZ_STATS
        fprintf(stderr, "tri %d: fragments %u of %ld, texel check %d, env %d, level count %d, filter %d\n", n, got, want,
                texel_check, ts.env, ht.nlevels, ht.filter);
#endif
        if (texel_check && ts.env == FXR_TEX_REPLACE) {
            long changed = 0;
            for (int32_t r2 = 0; r2 < t.fb.height; r2++)
                for (int32_t x = 0; x < t.fb.width; x++) {
                    uint16_t p;
                    memcpy(&p, t.color + (size_t)r2 * (size_t)t.fb.stride + 2u * (size_t)x, 2);
                    if (p == sentinel)
                        continue;
                    changed++;
                    if (!is_texel[p])
                        fail("REPLACE wrote a pixel that is no texel of the texture");
                }
            if (changed != (long)got)
                fail("REPLACE: written pixels differ from the fragment count");
        }
    }
    free(t.color);
    free(t.depth);
    fxr_host_texture_free(&ht);
    return 0;
}
