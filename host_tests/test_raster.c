#define _DEFAULT_SOURCE /* M_PI */
/* Rasterizer: fill rule, depth interpolation (plane vs the notes' bilinear
   scanline form), polygon offset (piglit-style slope check), formats, and
   bounds safety. */
#include "check.h"
#include "fxr/raster.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define S FXR_SUBPIXEL_BITS
#define ONE (1 << S)

/* Coverage counting: varyings 0 and 1 carry x and y (subpixels << 8),
   which the plane equation reproduces exactly, so the fragment callback
   knows its pixel. */
typedef struct { int w, h; int *count; int oob; } counter;

static void count_frag(const void *user, const int32_t *v, int32_t *r, int32_t *g, int32_t *b)
{
    counter *c = (counter *)(void *)(uintptr_t)user;
    int x = v[0] >> (8 + S), y = v[1] >> (8 + S);
    if (x < 0 || x >= c->w || y < 0 || y >= c->h)
        c->oob++;
    else
        c->count[y * c->w + x]++;
    *r = *g = *b = 255;
}

static void vert(fxr_rvert *r, int32_t x, int32_t y, int32_t z14)
{
    memset(r, 0, sizeof *r);
    r->x = x; r->y = y; r->z14 = z14;
    r->v[0] = x * 256; r->v[1] = y * 256;
}

/* want when this build has it, else the first format it has (the option
   matrix builds one-format cores; buffers here hold 4 bytes a pixel) */
static int any_fmt(int want)
{
    if ((FXR_FORMATS >> want) & 1)
        return want;
    for (int f = 0; f < 5; f++)
        if ((FXR_FORMATS >> f) & 1)
            return f;
    return want;
}

static void fb_init(fxr_framebuffer *fb, void *color, uint16_t *depth, int w, int h, int fmt)
{
    fb->color = color; fb->depth = depth; fb->width = w; fb->height = h;
    fb->stride = w * fxr_format_bpp(fmt); fb->y0 = 0; fb->format = (uint8_t)fmt;
}

static void state_count(fxr_raster_state *st, counter *c)
{
    memset(st, 0, sizeof *st);
    st->nvary = 2;
    st->frag = count_frag;
    st->frag_user = c;
}

/* A grid of (n x n) cells spanning beyond a w x h frame, interior vertices
   jittered by up to 0.2 cell (so no cell folds over) in subpixels: every pixel must be covered by
   exactly one triangle. */
FXR_TEST(raster_fill_rule_random_grids)
{
    enum { W = 32, H = 32, N = 4, MESHES = 10000 };
    static int count[W * H];
    static uint8_t color[W * H * 4];
    uint64_t seed = 12345;
    fxr_framebuffer fb;
    fb_init(&fb, color, NULL, W, H, any_fmt(FXR_FMT_XRGB8888));
    counter c = { W, H, count, 0 };
    fxr_raster_state st;
    state_count(&st, &c);
    int32_t gx[N + 1][N + 1], gy[N + 1][N + 1];
    int worst_over = 0, worst_missing = 0, bad_meshes = 0;
    for (int m = 0; m < MESHES; m++) {
        memset(count, 0, sizeof count);
        double cell = (W + 8.0) / N;
        for (int i = 0; i <= N; i++)
            for (int j = 0; j <= N; j++) {
                double x = -4 + j * cell, y = -4 + i * cell;
                if (i > 0 && i < N && j > 0 && j < N) {
                    x += fxr_rand_range(&seed, -0.2, 0.2) * cell;
                    y += fxr_rand_range(&seed, -0.2, 0.2) * cell;
                }
                /* snap to subpixels; half of the meshes on exact pixel
                   centres/edges to exercise the tie rule */
                if (m & 1) { x = floor(x * 2 + 0.5) / 2; y = floor(y * 2 + 0.5) / 2; }
                gx[i][j] = (int32_t)floor(x * ONE + 0.5);
                gy[i][j] = (int32_t)floor(y * ONE + 0.5);
            }
        for (int i = 0; i < N; i++)
            for (int j = 0; j < N; j++) {
                fxr_rvert a, b, cc, d;
                vert(&a, gx[i][j], gy[i][j], 0);
                vert(&b, gx[i][j + 1], gy[i][j + 1], 0);
                vert(&cc, gx[i + 1][j + 1], gy[i + 1][j + 1], 0);
                vert(&d, gx[i + 1][j], gy[i + 1][j], 0);
                /* alternate diagonals and vertex orders (winding must not matter) */
                if ((i + j + m) & 1) {
                    fxr_raster_triangle(&fb, W, H, &st, &a, &b, &cc);
                    fxr_raster_triangle(&fb, W, H, &st, &d, &cc, &a);
                } else {
                    fxr_raster_triangle(&fb, W, H, &st, &a, &b, &d);
                    fxr_raster_triangle(&fb, W, H, &st, &b, &cc, &d);
                }
            }
        int over = 0, missing = 0;
        for (int p = 0; p < W * H; p++) {
            if (count[p] > 1) over++;
            if (count[p] == 0) missing++;
        }
        if (over || missing) bad_meshes++;
        if (over > worst_over) worst_over = over;
        if (missing > worst_missing) worst_missing = missing;
    }
    FXR_CHECK_EQ_INT("10000 jittered grids: meshes with a pixel drawn twice or missed", bad_meshes, 0);
    FXR_CHECK_EQ_INT("worst mesh: pixels drawn twice", worst_over, 0);
    FXR_CHECK_EQ_INT("worst mesh: pixels missed", worst_missing, 0);
    FXR_CHECK_EQ_INT("fragments outside the framebuffer", c.oob, 0);
}

/* A fan of triangles around a random centre covering a large polygon that
   contains the frame: exactly-once coverage again. */
FXR_TEST(raster_fill_rule_fans)
{
    /* count_frag finds a fragment's pixel from its interpolated varyings,
       which pass through fxr_recip (perspective-correct path): 0 Newton
       steps (relative error 7.8e-3) misplace them on these 100-pixel
       triangles.  Coverage itself does not use fxr_recip; the small
       triangles of raster_fill_rule_random_grids still check it. */
    if (FXR_RSQRT_NEWTON < 1)
        FXR_SKIP("finds pixels from varyings, which need FXR_RSQRT_NEWTON >= 1 on 100-px triangles");
    enum { W = 40, H = 30, FANS = 2000 };
    static int count[W * H];
    static uint8_t color[W * H * 4];
    uint64_t seed = 777;
    fxr_framebuffer fb;
    fb_init(&fb, color, NULL, W, H, any_fmt(FXR_FMT_XRGB8888));
    counter c = { W, H, count, 0 };
    fxr_raster_state st;
    state_count(&st, &c);
    int bad = 0;
    for (int f = 0; f < FANS; f++) {
        memset(count, 0, sizeof count);
        int n = 6 + (int)(fxr_rand_unit(&seed) * 20);   /* gaps < 0.6 pi: the fan stays convex and contains the frame */
        double cx = fxr_rand_range(&seed, 5, W - 5), cy = fxr_rand_range(&seed, 5, H - 5);
        double ang[32];
        for (int k = 0; k < n; k++)
            ang[k] = (k + fxr_rand_range(&seed, 0.1, 0.9)) * 2 * M_PI / n;
        fxr_rvert ctr, p0, p1;
        vert(&ctr, (int32_t)floor(cx * ONE), (int32_t)floor(cy * ONE), 0);
        for (int k = 0; k < n; k++) {
            double a0 = ang[k], a1 = ang[(k + 1) % n];
            /* far enough to contain the frame: radius 100 px */
            vert(&p0, (int32_t)floor((cx + 100 * cos(a0)) * ONE), (int32_t)floor((cy + 100 * sin(a0)) * ONE), 0);
            vert(&p1, (int32_t)floor((cx + 100 * cos(a1)) * ONE), (int32_t)floor((cy + 100 * sin(a1)) * ONE), 0);
            fxr_raster_triangle(&fb, W, H, &st, &ctr, &p0, &p1);
        }
        for (int p = 0; p < W * H; p++)
            if (count[p] != 1) { bad++; break; }
    }
    FXR_CHECK_EQ_INT("2000 random fans: fans with a pixel not covered exactly once", bad, 0);
}

/* The notes' bilinear scanline interpolation (edge lerps, then across the
   span) and the rasterizer's plane equation give the same depth within 1 LSB. */
FXR_TEST(raster_depth_plane_vs_bilinear)
{
    if (!FXR_ENABLE_DEPTH)
        FXR_SKIP("reads the depth buffer: FXR_ENABLE_DEPTH 0");
    enum { W = 64, H = 64, TRIS = 3000 };
    static uint16_t depth[W * H];
    static uint8_t color[W * H * 4];
    uint64_t seed = 99;
    fxr_framebuffer fb;
    fb_init(&fb, color, depth, W, H, any_fmt(FXR_FMT_XRGB8888));
    fxr_raster_state st;
    memset(&st, 0, sizeof st);
    st.depth_test = 1; st.depth_write = 1; st.depth_func = FXR_DEPTH_LESS; st.nvary = 3;
    double worst = 0;
    long checked = 0;
    for (int t = 0; t < TRIS; t++) {
        for (int i = 0; i < W * H; i++) depth[i] = 65535;
        double px[3], py[3], pz[3];
        fxr_rvert v[3];
        for (int k = 0; k < 3; k++) {
            px[k] = floor(fxr_rand_range(&seed, -10, W + 10) * ONE) / ONE;
            py[k] = floor(fxr_rand_range(&seed, -10, H + 10) * ONE) / ONE;
            pz[k] = floor(fxr_rand_range(&seed, 0, 65000)) ;
            vert(&v[k], (int32_t)(px[k] * ONE), (int32_t)(py[k] * ONE), (int32_t)pz[k] << 14);
        }
        fxr_raster_triangle(&fb, W, H, &st, &v[0], &v[1], &v[2]);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                if (depth[y * W + x] == 65535) continue;
                double xc = x + 0.5, yc = y + 0.5;
                /* f(R1), f(R2): lerp along the two edges the scanline crosses */
                double xs[2], zs[2];
                int n = 0;
                for (int e = 0; e < 3 && n < 2; e++) {
                    int a = e, b = (e + 1) % 3;
                    double y1 = py[a], y2 = py[b];
                    if (y1 == y2) continue;
                    double lo = fmin(y1, y2), hi = fmax(y1, y2);
                    if (yc < lo || yc >= hi) continue;
                    double ta = (yc - y1) / (y2 - y1);
                    xs[n] = px[a] + ta * (px[b] - px[a]);
                    zs[n] = (y2 - yc) / (y2 - y1) * pz[a] + (yc - y1) / (y2 - y1) * pz[b];
                    n++;
                }
                if (n < 2 || xs[0] == xs[1]) continue;
                /* f(P) = (x - x1)/(x2 - x1) f(R2) + (x2 - x)/(x2 - x1) f(R1) */
                double zp = (xc - xs[0]) / (xs[1] - xs[0]) * zs[1] + (xs[1] - xc) / (xs[1] - xs[0]) * zs[0];
                double d = fabs(depth[y * W + x] - zp);
                if (d > worst) {
                    worst = d;
                    if (getenv("FXR_DEBUG")) printf("tri %d px %d,%d got %d want %f: (%g,%g,%g) (%g,%g,%g) (%g,%g,%g)\n", t, x, y, depth[y*W+x], zp, px[0],py[0],pz[0],px[1],py[1],pz[1],px[2],py[2],pz[2]);
                }
                checked++;
            }
    }
    FXR_CHECK_GE("pixels compared", checked, 100000);
    FXR_CHECK_LE("max |plane - bilinear| depth, LSB", worst, 1.0);
}

/* Polygon offset slope, as piglit measures it: for planes rotated about
   the x and y axes, offset(factor 1, units 0) lies within
   [max(|dz/dx|,|dz/dy|), sqrt(dz/dx^2 + dz/dy^2)] (+-10%); units = +-1 moves
   depth by exactly one LSB. */
FXR_TEST(raster_polygon_offset_slope)
{
    double worst_lo = 1e9, worst_hi = 0;
    for (int rx = 0; rx < 80; rx += 7)
        for (int ry = 0; ry < 80; ry += 9) {
            double ax = rx * M_PI / 180, ay = ry * M_PI / 180;
            /* plane z = z0 + a x + b y in window space, in LSB per pixel */
            double a = 400 * tan(ay), b = 400 * tan(ax) ;
            double z0 = 30000;
            fxr_rvert v[3];
            double px[3] = { 10, 200, 40 }, py[3] = { 10, 30, 180 };
            for (int k = 0; k < 3; k++) {
                double z = z0 + a * (px[k] - 100) / 100 + b * (py[k] - 100) / 100;
                vert(&v[k], (int32_t)(px[k] * ONE), (int32_t)(py[k] * ONE), (int32_t)floor(z * 16384 + 0.5));
            }
            double dzdx = a / 100, dzdy = b / 100;
            double lo = fmax(fabs(dzdx), fabs(dzdy)), hi = sqrt(dzdx * dzdx + dzdy * dzdy);
            double o = fxr_polygon_offset_z14(&v[0], &v[1], &v[2], FXR_Q16_ONE, 0) / 16384.0;
            if (lo > 0.01) {
                double rlo = o / lo, rhi = o / hi;
                if (rlo < worst_lo) worst_lo = rlo;
                if (rhi > worst_hi) worst_hi = rhi;
            }
            FXR_CHECK_EQ_INT("offset(0, +1) in z14", fxr_polygon_offset_z14(&v[0], &v[1], &v[2], 0, FXR_Q16_ONE), 16384);
            FXR_CHECK_EQ_INT("offset(0, -1) in z14", fxr_polygon_offset_z14(&v[0], &v[1], &v[2], 0, -FXR_Q16_ONE), -16384);
        }
    FXR_CHECK_GE("offset / max(|dz/dx|,|dz/dy|), worst", worst_lo, 0.9);
    FXR_CHECK_LE("offset / sqrt(dzdx^2+dzdy^2), worst", worst_hi, 1.1);
}

/* units = +1 moves every rasterized depth value by exactly one LSB */
FXR_TEST(raster_polygon_offset_units_in_buffer)
{
    if (!FXR_ENABLE_DEPTH)
        FXR_SKIP("reads the depth buffer: FXR_ENABLE_DEPTH 0");
    enum { W = 48, H = 48 };
    static uint16_t d0[W * H], d1[W * H];
    static uint8_t color[W * H * 4];
    fxr_framebuffer fb;
    fxr_raster_state st;
    memset(&st, 0, sizeof st);
    st.depth_test = 1; st.depth_write = 1; st.nvary = 3;
    fxr_rvert v[3];
    vert(&v[0], 2 * ONE, 3 * ONE, 1000 << 14);
    vert(&v[1], 45 * ONE + 5, 10 * ONE, 20000 << 14);
    vert(&v[2], 20 * ONE + 3, 44 * ONE + 7, 9000 << 14);
    for (int i = 0; i < W * H; i++) d0[i] = d1[i] = 65535;
    fb_init(&fb, color, d0, W, H, any_fmt(FXR_FMT_XRGB8888));
    fxr_raster_triangle(&fb, W, H, &st, &v[0], &v[1], &v[2]);
    st.offset_on = 1; st.offset_units = FXR_Q16_ONE;
    fb_init(&fb, color, d1, W, H, any_fmt(FXR_FMT_XRGB8888));
    fxr_raster_triangle(&fb, W, H, &st, &v[0], &v[1], &v[2]);
    int bad = 0, n = 0;
    for (int i = 0; i < W * H; i++) {
        if (d0[i] == 65535) continue;
        n++;
        if (d1[i] != d0[i] + 1) bad++;
    }
    FXR_CHECK_GE("covered pixels", n, 500);
    FXR_CHECK_EQ_INT("pixels where units=+1 did not add exactly 1 LSB", bad, 0);
}

FXR_TEST(raster_565_rounding_exhaustive)
{
    enum { W = 256 };
    fxr_framebuffer fb;
    if (!(FXR_FORMATS & (1 << FXR_FMT_RGB565)))
        FXR_SKIP("RGB565 compiled out (FXR_FORMATS)");
#if FXR_DITHER
    /* Dithered: each pixel is one of the two 5/6-bit levels around c, and
       a 4x4 tile (one period of the Bayer matrix: thresholds (t + 0.5)/16)
       averages to c within 1/32 of a step; 0 and 255 stay exact. */
    static uint16_t tile[4 * 4];
    fb_init(&fb, tile, NULL, 4, 4, FXR_FMT_RGB565);
    double worst = 0;
    int outside = 0;
    for (int c = 0; c < 256; c++) {
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < 4; x++)
                fxr_fb_put(&fb, x, y, c, c, c);
        const int shift[3] = { 11, 5, 0 }, mask[3] = { 31, 63, 31 };
        for (int ch = 0; ch < 3; ch++) {
            double exact = c * mask[ch] / 255.0, sum = 0;
            for (int k = 0; k < 16; k++) {
                int q = (tile[k] >> shift[ch]) & mask[ch];
                if (q < floor(exact) || q > ceil(exact))
                    outside++;
                sum += q;
            }
            if (fabs(sum / 16 - exact) > worst)
                worst = fabs(sum / 16 - exact);
        }
    }
    FXR_CHECK_EQ_INT("dithered pixels not on one of the two levels around c", outside, 0);
    FXR_CHECK_LE("|4x4 tile mean - c * 31/255 (63/255)|, steps", worst, 1.0 / 32);
#else
    static uint16_t px[W];
    fb_init(&fb, px, NULL, W, 1, FXR_FMT_RGB565);
    int bad = 0;
    for (int c = 0; c < 256; c++)
        fxr_fb_put(&fb, c, 0, c, c, c);
    for (int c = 0; c < 256; c++) {
        unsigned v = px[c];
        if ((v >> 11) != (unsigned)floor(c * 31 / 255.0 + 0.5) || ((v >> 5) & 63) != (unsigned)floor(c * 63 / 255.0 + 0.5) ||
            (v & 31) != (unsigned)floor(c * 31 / 255.0 + 0.5))
            bad++;
    }
    FXR_CHECK_EQ_INT("8-bit values whose RGB565 is not round(c*31/255), round(c*63/255)", bad, 0);
#endif
    if (!(FXR_FORMATS & (1 << FXR_FMT_RGB565_BE)))
        FXR_SKIP("RGB565 checked; the RGB565_BE comparison needs RGB565_BE, compiled out (FXR_FORMATS)");
    /* big-endian variant carries the same value byte-swapped */
    static uint8_t be[2 * W];
    fb_init(&fb, be, NULL, W, 1, FXR_FMT_RGB565_BE);
    for (int c = 0; c < 256; c++)
        fxr_fb_put(&fb, c, 0, c, 255 - c, c / 2);
    static uint16_t le[W];
    fb_init(&fb, le, NULL, W, 1, FXR_FMT_RGB565);
    for (int c = 0; c < 256; c++)
        fxr_fb_put(&fb, c, 0, c, 255 - c, c / 2);
    int badbe = 0;
    for (int c = 0; c < 256; c++)
        if ((unsigned)(be[2 * c] << 8 | be[2 * c + 1]) != le[c]) badbe++;
    FXR_CHECK_EQ_INT("RGB565_BE pixels not equal to byte-swapped RGB565", badbe, 0);
}

/* Triangles with coordinates anywhere in the int32 range never write
   outside the buffer (ASan watches the heap buffers; the canaries catch
   in-bounds-of-allocation overruns). */
FXR_TEST(raster_no_out_of_bounds_random)
{
    enum { W = 37, H = 23, PAD = 64 };
    uint64_t seed = 4242;
    uint8_t *mem = malloc((size_t)(W * H * 4 + 2 * PAD));
    uint16_t *dmem = malloc((size_t)(W * H + 2 * PAD) * 2);
    int canary_bad = 0;
    /* fxr_raster_line walks a line's whole major axis, culling pixel by
       pixel outside the frame (raster_line.c), up to 2^(29 - 2 S) steps
       for S sub-pixel bits: 8192 at the default 8, 2^25 at 2 (the option
       matrix), so fewer random lines there keep the run in seconds */
    const int ntris = FXR_SUBPIXEL_BITS >= 6 ? 20000 : 1000;
    for (int t = 0; t < ntris; t++) {
        memset(mem, 0xA5, (size_t)(W * H * 4 + 2 * PAD));
        for (int i = 0; i < W * H + 2 * PAD; i++) dmem[i] = 0xBEEF;
        for (int i = PAD; i < PAD + W * H; i++) dmem[i] = 65535;
        fxr_framebuffer fb;
        fb_init(&fb, mem + PAD, dmem + PAD, W, H, any_fmt(FXR_FMT_XRGB8888));
        fxr_raster_state st;
        memset(&st, 0, sizeof st);
        st.depth_test = 1; st.depth_write = 1; st.nvary = 3;
        st.offset_on = t & 1; st.offset_factor = (int32_t)fxr_rand_u64(&seed); st.offset_units = (int32_t)fxr_rand_u64(&seed);
        fxr_rvert v[3];
        for (int k = 0; k < 3; k++) {
            int scale = (int)(fxr_rand_u64(&seed) % 4);
            int64_t lim = scale == 0 ? 64 * ONE : scale == 1 ? 4096 * ONE : scale == 2 ? FXR_RASTER_COORD_MAX : INT32_MAX;
            memset(&v[k], 0, sizeof v[k]);
            v[k].x = (int32_t)((int64_t)(fxr_rand_u64(&seed) % (uint64_t)(2 * lim + 1)) - lim);
            v[k].y = (int32_t)((int64_t)(fxr_rand_u64(&seed) % (uint64_t)(2 * lim + 1)) - lim);
            v[k].z14 = (int32_t)fxr_rand_u64(&seed);
            for (int q = 0; q < 3; q++) v[k].v[q] = (int32_t)(fxr_rand_u64(&seed) & 0xFFFFFF);
        }
        fxr_raster_triangle(&fb, W, H, &st, &v[0], &v[1], &v[2]);
        fxr_raster_line(&fb, W, H, &st, &v[0], &v[1], (int64_t)(int32_t)fxr_rand_u64(&seed));
        fxr_raster_point(&fb, W, H, &st, &v[2], 0);
        for (int i = 0; i < PAD; i++)
            if (mem[i] != 0xA5 || mem[PAD + W * H * 4 + i] != 0xA5 || dmem[i] != 0xBEEF || dmem[PAD + W * H + i] != 0xBEEF)
                canary_bad++;
    }
    free(mem);
    free(dmem);
    FXR_CHECK_EQ_INT("canary bytes overwritten around colour/depth buffers", canary_bad, 0);
}

/* FXR_FORMATS is the mask of formats compiled in: exactly those have a pixel
   size, the others none (fxr_render then refuses the target).  The guards
   once tested an enum constant, which the preprocessor reads as 0: a
   one-format build kept all five formats (RGB565) or none at all. */
FXR_TEST(raster_formats_compiled_in)
{
    static const int bpp[5] = { 2, 2, 3, 4, 1 };
    static const char *const name[5] = { "RGB565", "RGB565_BE", "RGB888", "XRGB8888", "L8" };
    for (int f = 0; f < 5; f++) {
        char c[96];
        int in = (FXR_FORMATS >> f) & 1;
        snprintf(c, sizeof c, "%s %s (FXR_FORMATS 0x%x): bytes per pixel", name[f], in ? "compiled in" : "compiled out",
                 (unsigned)FXR_FORMATS);
        FXR_CHECK_EQ_INT(c, fxr_format_bpp(f), in ? bpp[f] : 0);
    }
}

/* The fast span's 64-bit RGB565 packing (raster_fast.c): for every red,
   green, blue integer part and any fraction bits, ((c & MASK) * 0x400801)
   >> 33 is the pixel the 32-bit targets build with shifts and masks. */
FXR_TEST(raster_565_packed_gather_exhaustive)
{
    const uint64_t mask = 0x1F001F800F800u;
    long bad = 0;
    const uint32_t fr[3] = { 0, 0x7FF, 0x2A5 };
    for (uint32_t r = 0; r < 32; r++)
        for (uint32_t g = 0; g < 64; g++)
            for (uint32_t b = 0; b < 32; b++)
                for (int f = 0; f < 3; f++) {
                    uint64_t R = (r << 11) | fr[f], G = (g << 10) | (fr[f] & 0x3FF), B = (b << 11) | fr[f];
                    uint64_t c = (R << 33) | (G << 17) | B;
                    uint16_t px = (uint16_t)(((c & mask) * 0x400801u) >> 33);
                    uint32_t rb = (uint32_t)((R << 16) | B), gg = (uint32_t)G;
                    uint16_t want = (uint16_t)(((rb >> 16) & 0xF800u) | ((gg >> 5) & 0x07E0u) | ((rb >> 11) & 0x1Fu));
                    if (px != want || want != ((r << 11) | (g << 5) | b))
                        bad++;
                }
    FXR_CHECK_EQ_INT("channel values whose 64-bit gather differs from the 32-bit pack", bad, 0);
}
