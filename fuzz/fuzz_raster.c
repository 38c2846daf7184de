/* libFuzzer target for the triangle path: homogeneous clipping, projection
 * and rasterization of random clip-space triangles (and raw window-space
 * triangles, lines and points) with random raster states, band layouts and
 * framebuffer formats.  Checked on every input, not only "no crash":
 *   - no write outside the band: the colour rows have padding bytes filled
 *     with a canary that must survive, and the buffers are exactly sized
 *     heap blocks (ASan catches any byte beyond them);
 *   - fxr_clip_triangle's postcondition: w >= FXR_CLIP_W_MIN, |x|,|y| <=
 *     FXR_GUARD_BAND*w, |z| <= w, at most FXR_CLIP_MAX_VERTS vertices, and
 *     fxr_project accepts every output vertex;
 *   - coverage: with depth off, every triangle covers exactly the pixels an
 *     exact integer reference (pixel centres, top-left rule) says, and its
 *     return value is that count;
 *   - varyings handed to the fragment callback stay within the range of the
 *     vertex values (+- 1 % of the range + 2 LSB + the triangle's extent in
 *     pixels: the rounded per-pixel gradients, 0.5 LSB per pixel and axis);
 *   - lines write at most one pixel per major-axis step (+1), points one.
 * Build and run: make fuzz-raster [FUZZ_SECONDS=60] (host_tests/fuzz_raster.mk).
 * Input layout: a stream of bytes read by take(); running out gives zeros.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef FUZZ_DEBUG
#include <stdio.h>
#endif
#include "fxr/raster.h"
#include "fxr/clip.h"

#define S FXR_SUBPIXEL_BITS
#define MAXW 48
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

/* A signed value of one of several magnitudes: small, pixel-sized, near the
   rasterizer's limit, beyond it, and the int32 extremes. */
static int32_t take_coord(stream *s, int32_t unit)
{
    uint32_t sel = take(s, 1), raw = take(s, 4);
    int32_t v = (int32_t)raw;
    switch (sel % 8) {
    case 0: return (int32_t)(raw % 64u) - 8;
    case 1: return (int32_t)(raw % (uint32_t)(unit * 64)) - unit * 8;
    case 2: return (int32_t)(raw % (uint32_t)(unit * 1024)) - unit * 512;
    case 3: return FXR_RASTER_COORD_MAX - (int32_t)(raw % 4u);
    case 4: return -FXR_RASTER_COORD_MAX - 2 + (int32_t)(raw % 4u);
    case 5: return (sel & 8) ? INT32_MAX - (int32_t)(raw % 4u) : INT32_MIN + (int32_t)(raw % 4u);
    default: return v;
    }
}

typedef struct {
    int32_t lo[FXR_MAX_VARYINGS], hi[FXR_MAX_VARYINGS];
    int nvary;
    int64_t extent_px;   /* bounding-box width + height of the triangle, pixels */
    long calls;
} frag_ctx;

static void frag(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b)
{
    frag_ctx *c = (frag_ctx *)(uintptr_t)user;
    for (int k = 0; k < c->nvary; k++) {
        int64_t range = (int64_t)c->hi[k] - c->lo[k];
        /* each per-pixel gradient is rounded (<= 0.5 LSB) and the plane is
           evaluated from the top vertex, so a pixel (dx, dy) pixels away may
           be off by 0.5 (|dx| + |dy|) <= the triangle's extent in pixels */
        int64_t tol = range / 100 + 2 + c->extent_px;
        if ((int64_t)v[k] < (int64_t)c->lo[k] - tol || (int64_t)v[k] > (int64_t)c->hi[k] + tol) {
#ifdef FUZZ_DEBUG
            fprintf(stderr, "varying %d = %d outside [%d, %d] +- %lld\n", k, v[k], c->lo[k], c->hi[k], (long long)tol);
#endif
            abort();
        }
    }
    c->calls++;
    *r = 200; *g = 100; *b = 50;
}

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
                abort();
}

/* Exact coverage reference: pixel centres, top-left rule (left edges and
   horizontal top edges are inside), within the band rows and the first
   min(frame_w, band width) columns; 0 when a vertex is beyond
   FXR_RASTER_COORD_MAX (the rasterizer rejects such triangles). */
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
                /* inward normal (nx, ny) of edge p->q: interior has E > 0 */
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

static long count_marked(const target *t)
{
    long n = 0;
    for (int32_t r = 0; r < t->fb.height; r++)
        for (int32_t x = 0; x < t->fb.width; x++) {
            uint8_t rgb[3];
            fxr_fb_get(&t->fb, x, r, rgb);
            n += rgb[0] || rgb[1] || rgb[2];
        }
    return n;
}

static const uint8_t black[3] = {0, 0, 0};

/* Draws one triangle twice: exact coverage with depth off (compared with
   the reference), then with the random state and the varying check. */
static void draw_tri(target *t, const fxr_raster_state *st, frag_ctx *fc,
                     const fxr_rvert *a, const fxr_rvert *b, const fxr_rvert *c)
{
    fxr_raster_state plain;
    fxr_rvert wa, wb, wc;
    const fxr_rvert *src[3] = {a, b, c};
    fxr_rvert *dst[3] = {&wa, &wb, &wc};
    memset(&plain, 0, sizeof plain);
    plain.nvary = 3;
    for (int k = 0; k < 3; k++) {
        memcpy(dst[k], src[k], sizeof wa);
        dst[k]->v[0] = dst[k]->v[1] = dst[k]->v[2] = 255 << 16;
    }
    fxr_fb_clear(&t->fb, black, 65535);
    uint32_t n = fxr_raster_triangle(&t->fb, t->frame_w, t->frame_h, &plain, &wa, &wb, &wc);
    long want = ref_coverage(t, a, b, c);
    if ((long)n != want || count_marked(t) != want)
        abort();
    check_canary(t);

    for (int k = 0; k < st->nvary; k++) {
        int32_t lo = a->v[k], hi = a->v[k];
        for (int m = 1; m < 3; m++) {
            if (src[m]->v[k] < lo) lo = src[m]->v[k];
            if (src[m]->v[k] > hi) hi = src[m]->v[k];
        }
        fc->lo[k] = lo; fc->hi[k] = hi;
    }
    fc->nvary = st->frag ? st->nvary : 0;
    {
        int64_t xl = a->x, xh = a->x, yl = a->y, yh = a->y;
        for (int m = 1; m < 3; m++) {
            if (src[m]->x < xl) xl = src[m]->x;
            if (src[m]->x > xh) xh = src[m]->x;
            if (src[m]->y < yl) yl = src[m]->y;
            if (src[m]->y > yh) yh = src[m]->y;
        }
        fc->extent_px = ((xh - xl) + (yh - yl)) / (1 << S) + 2;
    }
    fc->calls = 0;
#ifdef FUZZ_DEBUG
    fprintf(stderr, "tri (%d,%d,%d) (%d,%d,%d) (%d,%d,%d) frame %dx%d band y0 %d h %d w %d\n", a->x, a->y, a->v[0],
            b->x, b->y, b->v[0], c->x, c->y, c->v[0], t->frame_w, t->frame_h, t->fb.y0, t->fb.height, t->fb.width);
#endif
    uint32_t n2 = fxr_raster_triangle(&t->fb, t->frame_w, t->frame_h, st, a, b, c);
    if ((long)n2 > want || (st->frag && fc->calls != (long)n2))
        abort();
    check_canary(t);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    stream s = {data, size};
    target t;
    fxr_raster_state st;
    frag_ctx fc;
    memset(&t, 0, sizeof t);
    memset(&st, 0, sizeof st);
    memset(&fc, 0, sizeof fc);

    /* framebuffer: frame, band, format, padding */
    static const uint8_t formats[5] = {FXR_FMT_RGB565, FXR_FMT_RGB565_BE, FXR_FMT_RGB888, FXR_FMT_XRGB8888, FXR_FMT_L8};
    t.frame_w = 1 + (int32_t)(take(&s, 1) % MAXW);
    t.frame_h = 1 + (int32_t)(take(&s, 1) % MAXH);
    t.fb.format = formats[take(&s, 1) % 5];
    int bpp = fxr_format_bpp(t.fb.format);
    if (bpp == 0)
        return 0;
    t.fb.width = t.frame_w + (int32_t)(take(&s, 1) % 3) - 1;   /* narrower, equal or wider than the frame */
    if (t.fb.width < 1) t.fb.width = 1;
    t.fb.height = 1 + (int32_t)(take(&s, 1) % (uint32_t)t.frame_h);
    t.fb.y0 = (int32_t)(take(&s, 1) % (uint32_t)(t.frame_h + 4)) - 2;
    t.row_bytes = t.fb.width * bpp;
    /* padding in whole alignment units: 16- and 32-bit formats store
       through uint16_t / uint32_t pointers, so their rows must stay aligned
       (raster.h: stride a multiple of the pixel's alignment) */
    int align = (bpp == 2 || bpp == 4) ? bpp : 1;
    t.fb.stride = t.row_bytes + align * (int32_t)(take(&s, 1) % PAD);
    t.color_bytes = (size_t)t.fb.stride * (size_t)t.fb.height;
    t.color = malloc(t.color_bytes);
    int with_depth = take(&s, 1) & 1;
    t.depth = with_depth ? malloc((size_t)t.fb.width * (size_t)t.fb.height * sizeof *t.depth) : NULL;
    if (!t.color || (with_depth && !t.depth))
        abort();
    memset(t.color, CANARY, t.color_bytes);
    t.fb.color = t.color;
    t.fb.depth = t.depth;
    fxr_fb_clear(&t.fb, black, 65535);
    check_canary(&t);

    /* state */
    uint32_t flags = take(&s, 1);
    st.depth_test = flags & 1;
    st.depth_write = (flags >> 1) & 1;
    st.depth_func = (flags >> 2) & 1;
    st.offset_on = (flags >> 3) & 1;
    st.offset_factor = (fxr_q16)take(&s, 4);
    st.offset_units = (fxr_q16)take(&s, 4);
    if ((flags >> 4) & 1) {
        st.frag = frag;
        st.frag_user = &fc;
        st.nvary = 1 + (int)(take(&s, 1) % FXR_MAX_VARYINGS);
    } else {
        st.nvary = 3;
    }
    /* varyings: bounded formats (colours Q8.16, Q1.14 vectors, Q16.16
       positions up to +-4096) */
    int32_t vmax = st.frag ? (1 << 28) : (255 << 16);

    int mode = (int)(take(&s, 1) % 3);
    int32_t unit = 1 << S;
    if (mode == 0) {
        /* clip space -> clip -> project -> fan -> raster */
        fxr_clip_vert in[3], out[FXR_CLIP_MAX_VERTS];
        fxr_viewport vp = {0, 0, t.frame_w, t.frame_h};
        int32_t big = (int32_t)(take(&s, 1) % 4);
        for (int k = 0; k < 3; k++) {
            int32_t *c = &in[k].pos.x;
            for (int m = 0; m < 4; m++) {
                int32_t raw = (int32_t)take(&s, 4);
                /* mostly values around w = 1.0, sometimes anything */
                c[m] = big == 0 ? raw : big == 1 ? raw % (4 * 65536) : big == 2 ? raw % (64 * 65536) : raw % 512;
            }
            for (int m = 0; m < FXR_CLIP_MAX_ATTR; m++)
                in[k].attr[m] = m < st.nvary ? (int32_t)(take(&s, 4) % (uint32_t)vmax) : 0;
        }
        unsigned planes = fxr_clip_outcode_guard(&in[0].pos) | fxr_clip_outcode_guard(&in[1].pos) |
                          fxr_clip_outcode_guard(&in[2].pos);
        if (take(&s, 1) & 1)
            planes = take(&s, 1) & FXR_CLIP_ALL_PLANES;   /* a mask that is too small must not matter */
        int n = fxr_clip_triangle(out, &in[0], &in[1], &in[2], st.nvary, planes);
        if (n < 0 || n > FXR_CLIP_MAX_VERTS || n == 1 || n == 2)
            abort();
        fxr_rvert rv[FXR_CLIP_MAX_VERTS];
        memset(rv, 0, sizeof rv);
        for (int k = 0; k < n; k++) {
            const fxr_vec4 *p = &out[k].pos;
            int64_t gw = (int64_t)FXR_GUARD_BAND * p->w;
            if (p->w < FXR_CLIP_W_MIN || (int64_t)p->x > gw || (int64_t)p->x < -gw || (int64_t)p->y > gw ||
                (int64_t)p->y < -gw || p->z > p->w || p->z < -p->w)
                abort();
            fxr_window w;
            if (!fxr_project(&w, p, &vp))
                abort();
            rv[k].x = w.x; rv[k].y = w.y; rv[k].z14 = w.z14;
            rv[k].w = p->w;   /* clip w for perspective correction, >= FXR_CLIP_W_MIN */
            if (w.z14 < 0 || w.z14 > FXR_Z14_FAR)
                abort();
            for (int m = 0; m < st.nvary; m++)
                rv[k].v[m] = out[k].attr[m];
        }
        for (int k = 1; k + 1 < n; k++)
            draw_tri(&t, &st, &fc, &rv[0], &rv[k], &rv[k + 1]);
    } else {
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        for (int k = 0; k < 3; k++) {
            v[k].x = take_coord(&s, unit);
            v[k].y = take_coord(&s, unit);
            v[k].z14 = (int32_t)take(&s, 4);
            if (take(&s, 1) & 1)
                v[k].z14 = (int32_t)((uint32_t)v[k].z14 % (uint32_t)FXR_Z14_FAR);
            /* clip w > 0 (raster.h): the whole range, 1 LSB to INT32_MAX */
            v[k].w = 1 + (int32_t)(take(&s, 4) % (uint32_t)INT32_MAX);
            for (int m = 0; m < st.nvary; m++)
                v[k].v[m] = (int32_t)(take(&s, 4) % (uint32_t)vmax);
        }
        if (mode == 1) {
            draw_tri(&t, &st, &fc, &v[0], &v[1], &v[2]);
        } else {
            int64_t off = (int64_t)(int32_t)take(&s, 4);
            fc.nvary = 0;
            fc.calls = 0;
            uint32_t n = fxr_raster_line(&t.fb, t.frame_w, t.frame_h, &st, &v[0], &v[1], off);
            int64_t dx = (int64_t)v[1].x - v[0].x, dy = (int64_t)v[1].y - v[0].y;
            if (dx < 0) dx = -dx;
            if (dy < 0) dy = -dy;
            int64_t steps = (dx > dy ? dx : dy) / unit + 2;
            if ((int64_t)n > steps || (int64_t)n > (int64_t)t.fb.width * t.fb.height)
                abort();
            check_canary(&t);
            n = fxr_raster_point(&t.fb, t.frame_w, t.frame_h, &st, &v[2], off);
            if (n > 1)
                abort();
            check_canary(&t);
        }
    }
    free(t.color);
    free(t.depth);
    return 0;
}
