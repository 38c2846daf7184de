/* Stability: depth precision against near/far, Q16.16 range ends and
 * overflow, w -> 0 and w < 0, the near plane, degenerate triangles,
 * framebuffer sizes, bands, the camera inside an object. */
#include "stab.h"
#include "fxr/clip.h"
#include "fxr/render.h"
#include "fxr/mesh.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define S FXR_SUBPIXEL_BITS
static fxr_q16 Q(double v) { return (fxr_q16)floor(v * 65536.0 + 0.5); }
static double D16(fxr_q16 v) { return v / 65536.0; }

/* ---------------------------------------------------------------- depth */

/* Stored depth of an eye-space point at distance d on the axis. */
static int core_depth16(const fxr_projection *p, fxr_q16 d)
{
    fxr_vec3 e = {0, 0, -d};
    fxr_vec4 c;
    fxr_window w;
    fxr_viewport vp = {0, 0, 64, 64};
    fxr_projection_apply(&c, p, &e);
    if (c.w < FXR_CLIP_W_MIN || !fxr_project(&w, &c, &vp))
        return -1;
    return fxr_depth16(w.z14);
}

/* GL: z_w = f (d - n) / ((f - n) d), stored round(65535 z_w). */
static double ref_zw(double n, double f, double d) { return f * (d - n) / ((f - n) * d); }

FXR_TEST(stab_depth_near_far)
{
    const char *G = "Depth precision against the near/far ratio";
    stab_note(G, "GL maps eye distance d (z_e = -d) to window depth z_w = (z_ndc + 1)/2 with\n"
                 "z_ndc = (f+n)/(f-n) - 2fn/((f-n) d), i.e. z_w = f (d - n) / ((f - n) d).  The 16-bit buffer\n"
                 "stores D = round(65535 z_w), so dD/dd = 65535 f n / ((f - n) d^2) and one depth LSB spans\n"
                 "**dz(d) = d^2 (f - n) / (65535 f n)**, which is d^2 / (65535 n) when f >> n (the formula of the\n"
                 "issue).  Two surfaces a gap g apart get the same D (z-fighting) once dz(d) > g:\n"
                 "**d_onset = sqrt(65535 g f n / (f - n))**.  Measured: the mean step (d2 - d1) / (D(d2) - D(d1))\n"
                 "over an interval the formula says is 200 LSB wide (the mean of dz over it is exactly\n"
                 "K d1 d2 with K = (f-n)/(65535 f n)), and the first distance (scanning d by 0.1 %) at which\n"
                 "D(d) = D(d + g) for g = 0.01.  n and f are the Q16.16 values the core uses.");
    const double ratios[4][2] = {{1, 100}, {1, 1e4}, {0.1, 1e4}, {0.01, 1e4}};
    for (int r = 0; r < 4; r++) {
        fxr_projection p;
        fxr_q16 nq = Q(ratios[r][0]), fq = Q(ratios[r][1]);
        FXR_CHECK("projection", fxr_projection_perspective(&p, fxr_angle_from_deg(Q(60)), Q(1), nq, fq));
        double n = D16(nq), f = D16(fq), K = (f - n) / (65535.0 * f * n);
        char name[128];
        /* depth vs double at 2000 distances spread geometrically from n to f */
        double worst = 0;
        for (int i = 0; i <= 2000; i++) {
            fxr_q16 dq = Q(n * pow(f / n, i / 2000.0));
            if (dq < nq) dq = nq;
            if (dq > fq) dq = fq;
            double want = floor(65535.0 * ref_zw(n, f, D16(dq)) + 0.5);
            double e = fabs(core_depth16(&p, dq) - want);
            if (e > worst) worst = e;
        }
        snprintf(name, sizeof name, "n %g, f %g (f/n = %.0e): stored depth at 2001 distances", n, f, f / n);
        stab_row(G, name, "D = round(65535 z_w) to within 1 LSB", worst, 1.0, "max |D - D_ref| = %.0f LSB", worst);
        /* mean step at a few distances */
        const double mult[4] = {2, 10, 100, 1000};
        for (int k = 0; k < 4; k++) {
            double d1 = n * mult[k];
            double inv2 = 1.0 / d1 - 200.0 * K;
            if (d1 >= f / 2 || inv2 <= 1.0 / f)
                continue;
            fxr_q16 d1q = Q(d1), d2q = Q(1.0 / inv2);
            int D1 = core_depth16(&p, d1q), D2 = core_depth16(&p, d2q);
            double step = (D16(d2q) - D16(d1q)) / (D2 - D1);
            double want = K * D16(d1q) * D16(d2q);
            double rel = fabs(step / want - 1);
            /* D1, D2 each within 1 LSB (row above) -> 2/200 relative, plus
               the Q16.16 rounding of d1, d2 */
            double bound = 2.0 / 200 + 2.0 / 65536 / (D16(d2q) - D16(d1q));
            snprintf(name, sizeof name, "f/n = %.0e: depth step at d = %g", f / n, D16(d1q));
            stab_row(G, name, "dz(d) = d^2 (f-n) / (65535 f n)", rel, bound,
                     "measured %.4g, formula %.4g (rel. diff %.2e)", step, want, rel);
        }
        /* z-fighting onset for a gap of 0.01 */
        double g = 0.01, onset = sqrt(65535.0 * g * f * n / (f - n)), first = -1;
        for (double d = n; d + g < f; d *= 1.001) {
            fxr_q16 a = Q(d), b = Q(d + g);
            if (core_depth16(&p, a) == core_depth16(&p, b)) {
                first = D16(a);
                break;
            }
        }
        double rel = first < 0 ? 1e9 : fabs(first / onset - 1);
        snprintf(name, sizeof name, "f/n = %.0e: z-fighting onset, gap 0.01", f / n);
        stab_row(G, name, "first equal depths near d_onset = sqrt(65535 g f n/(f-n))", rel, 0.05,
                 "first at d = %.4g, formula %.4g (rel. diff %.3f)", first, onset, rel);
    }
}

/* ------------------------------------------------- coverage machinery */

typedef struct { double x, y, z, w; } dvec4;

/* Double Sutherland-Hodgman against w >= eps, z >= -w, z <= w. */
static int ref_clip(dvec4 *out, const dvec4 *in, int n)
{
    dvec4 a[16], b[16];
    memcpy(a, in, sizeof(dvec4) * (size_t)n);
    for (int pl = 0; pl < 3; pl++) {
        int m = 0;
        for (int i = 0; i < n; i++) {
            const dvec4 *p = &a[i], *q = &a[(i + 1) % n];
            double dp = pl == 0 ? p->w - 1.0 / 65536 : pl == 1 ? p->z + p->w : p->w - p->z;
            double dq = pl == 0 ? q->w - 1.0 / 65536 : pl == 1 ? q->z + q->w : q->w - q->z;
            if (dp >= 0) b[m++] = *p;
            if ((dp >= 0) != (dq >= 0)) {
                double t = dp / (dp - dq);
                dvec4 c = {p->x + t * (q->x - p->x), p->y + t * (q->y - p->y), p->z + t * (q->z - p->z),
                           p->w + t * (q->w - p->w)};
                b[m++] = c;
            }
        }
        n = m;
        memcpy(a, b, sizeof(dvec4) * (size_t)n);
        if (n < 3) return 0;
    }
    memcpy(out, a, sizeof(dvec4) * (size_t)n);
    return n;
}

/* Pixel-centre coverage of a window-space polygon (double, y down). */
static long ref_cover_poly(uint8_t *mask, int W, int H, const double *wx, const double *wy, int n)
{
    long cnt = 0;
    double area = 0;
    for (int i = 0; i < n; i++)
        area += wx[i] * wy[(i + 1) % n] - wx[(i + 1) % n] * wy[i];
    if (area == 0) return 0;
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            double px = i + 0.5, py = j + 0.5;
            int in = 1;
            for (int k = 0; k < n && in; k++) {
                double e = (wx[(k + 1) % n] - wx[k]) * (py - wy[k]) - (wy[(k + 1) % n] - wy[k]) * (px - wx[k]);
                if ((area > 0 ? e : -e) < 0) in = 0;
            }
            if (in && !mask[(size_t)j * W + i]) { mask[(size_t)j * W + i] = 1; cnt++; }
        }
    return cnt;
}

static long ref_cover_clip(uint8_t *mask, int W, int H, const fxr_vec4 *tri)
{
    dvec4 in[3], out[16];
    for (int k = 0; k < 3; k++) {
        in[k].x = D16(tri[k].x); in[k].y = D16(tri[k].y); in[k].z = D16(tri[k].z); in[k].w = D16(tri[k].w);
    }
    int n = ref_clip(out, in, 3);
    double wx[16], wy[16];
    for (int k = 0; k < n; k++) {
        wx[k] = (out[k].x / out[k].w + 1) * 0.5 * W;
        wy[k] = (1 - out[k].y / out[k].w) * 0.5 * H;
    }
    return n ? ref_cover_poly(mask, W, H, wx, wy, n) : 0;
}

typedef struct { long core, ref, mismatch; double perim; int ok_post; int zmin, zmax; } cover_cmp;

/* The core's path: guard outcodes, fxr_clip_triangle, fxr_project, fan,
   fxr_raster_triangle into an L8 frame (with depth), vs the double path. */
static void cover_compare(cover_cmp *c, int W, int H, const fxr_vec4 *tri)
{
    uint8_t *img = calloc((size_t)W * H, 1), *mask = calloc((size_t)W * H, 1);
    uint16_t *dep = malloc((size_t)W * H * 2);
    fxr_framebuffer fb = {img, dep, W, H, W, 0, FXR_FMT_L8};
    const uint8_t black[3] = {0, 0, 0};
    fxr_fb_clear(&fb, black, 65535);
    fxr_raster_state st;
    memset(&st, 0, sizeof st);
    st.nvary = 3;
    fxr_clip_vert v[3], out[FXR_CLIP_MAX_VERTS];
    memset(v, 0, sizeof v);
    unsigned planes = 0;
    for (int k = 0; k < 3; k++) {
        fxr_vec4_copy(&v[k].pos, &tri[k]);
        planes |= fxr_clip_outcode_guard(&tri[k]);
    }
    int n = fxr_clip_triangle(out, &v[0], &v[1], &v[2], 0, planes);
    fxr_viewport vp = {0, 0, W, H};
    fxr_rvert rv[FXR_CLIP_MAX_VERTS];
    memset(rv, 0, sizeof rv);
    c->ok_post = n >= 0;
    c->zmin = 65535; c->zmax = 0;
    for (int k = 0; k < n; k++) {
        fxr_window w;
        if (!fxr_project(&w, &out[k].pos, &vp)) { c->ok_post = 0; continue; }
        rv[k].x = w.x; rv[k].y = w.y; rv[k].z14 = w.z14; rv[k].w = out[k].pos.w;
        rv[k].v[0] = rv[k].v[1] = rv[k].v[2] = 255 << 16;
        int d = fxr_depth16(w.z14);
        if (d < c->zmin) c->zmin = d;
        if (d > c->zmax) c->zmax = d;
    }
    c->core = 0;
    for (int k = 1; k + 1 < n; k++)
        c->core += fxr_raster_triangle(&fb, W, H, &st, &rv[0], &rv[k], &rv[k + 1]);
    c->ref = ref_cover_clip(mask, W, H, tri);
    c->mismatch = 0;
    for (size_t i = 0; i < (size_t)W * H; i++)
        c->mismatch += (img[i] != 0) != (mask[i] != 0);
    /* perimeter of the visible part in pixels, from the double polygon */
    c->perim = 0;
    {
        dvec4 in[3], o[16];
        for (int k = 0; k < 3; k++) {
            in[k].x = D16(tri[k].x); in[k].y = D16(tri[k].y); in[k].z = D16(tri[k].z); in[k].w = D16(tri[k].w);
        }
        int m = ref_clip(o, in, 3);
        for (int k = 0; k < m; k++) {
            const dvec4 *p = &o[k], *q = &o[(k + 1) % m];
            double ax = (p->x / p->w + 1) * 0.5 * W, ay = (1 - p->y / p->w) * 0.5 * H;
            double bx = (q->x / q->w + 1) * 0.5 * W, by = (1 - q->y / q->w) * 0.5 * H;
            /* only the part inside the frame matters; clamp for the bound */
            ax = fmin(fmax(ax, 0), W); bx = fmin(fmax(bx, 0), W);
            ay = fmin(fmax(ay, 0), H); by = fmin(fmax(by, 0), H);
            c->perim += hypot(bx - ax, by - ay);
        }
    }
    free(img); free(mask); free(dep);
}

/* Pixel centres within 1/16 pixel of an edge may flip (vertex snapping to
   the subpixel grid, one rounding per clipped coordinate). */
static double cover_bound(const cover_cmp *c) { return 2 + 0.125 * c->perim * (16.0 / (1 << S) > 1 ? 16.0 / (1 << S) : 1); }

static void cover_row(const char *G, const char *name, const char *expect, int W, int H, const fxr_vec4 *tri)
{
    cover_cmp c;
    cover_compare(&c, W, H, tri);
    FXR_CHECK("clip postcondition: every output vertex projects", c.ok_post);
    stab_row(G, name, expect, (double)c.mismatch, cover_bound(&c),
             "%ld px drawn, double %ld, %ld differ%s", c.core, c.ref, c.mismatch, c.ok_post ? "" : "; PROJECT FAILED");
}

static void v4(fxr_vec4 *v, double x, double y, double z, double w) { v->x = Q(x); v->y = Q(y); v->z = Q(z); v->w = Q(w); }

FXR_TEST(stab_w_near_plane)
{
    const char *G = "w -> 0, w < 0 and the near plane";
    stab_note(G, "Clip-space triangles through fxr_clip_triangle (guard band, near, far, w >= FXR_CLIP_W_MIN),\n"
                 "fxr_project and fxr_raster_triangle on a 64x48 frame, against a double Sutherland-Hodgman\n"
                 "(w >= 2^-16, -w <= z <= w), double projection and pixel-centre coverage.  Bound on the\n"
                 "differing pixels: 2 + perimeter/8 (centres within 1/16 px of an edge may flip by the\n"
                 "vertex snapping).  Every clipped vertex must be accepted by fxr_project (checked).");
    fxr_vec4 t[3];
    v4(&t[0], 0.5, 0.5, 0, 1.0 / 65536); v4(&t[1], -0.5, -0.5, 0, 1); v4(&t[2], 0.5, -0.5, 0, 1);
    cover_row(G, "one vertex with w = 2^-16 (1 LSB)", "cut at the guard band, no overflow", 64, 48, t);
    v4(&t[0], 0.5, 0.5, 0, 0);
    cover_row(G, "one vertex with w = 0", "cut at w = FXR_CLIP_W_MIN", 64, 48, t);
    v4(&t[0], 0.3, 0.4, 0.5, -1);
    cover_row(G, "one vertex with w = -1 (behind the eye)", "only the w > 0 part drawn", 64, 48, t);
    v4(&t[0], 0.3, 0.4, 0.5, -1); v4(&t[1], -0.3, 0.2, 0.1, -0.5); v4(&t[2], 0.1, -0.2, 0.3, -2);
    cover_row(G, "all vertices w < 0", "nothing drawn (GL: -w <= x <= w has no solution)", 64, 48, t);
    v4(&t[0], 1, 1, 0, 1.0 / 65536); v4(&t[1], 2, 1, 0, 1.0 / 65536); v4(&t[2], 1, 2, 0, 1.0 / 65536);
    cover_row(G, "all vertices w = 2^-16", "nothing drawn (all outside the guard band)", 64, 48, t);

    /* the near plane through a real projection: z_e = -n exactly, and 1 LSB either side */
    fxr_projection p;
    FXR_CHECK("projection", fxr_projection_perspective(&p, fxr_angle_from_deg(Q(60)), Q(4.0 / 3), Q(1), Q(100)));
    const double dz[3] = {0, -1.0 / 65536, 1.0 / 65536};
    const char *names[3] = {"triangle exactly on the near plane (z_e = -n)", "1 LSB inside the near plane",
                            "1 LSB outside the near plane"};
    const char *exp[3] = {"drawn, depth 0 (z = -w is inside)", "drawn, depth 0..1", "not drawn"};
    for (int k = 0; k < 3; k++) {
        fxr_vec3 e[3] = {{Q(-0.3), Q(-0.2), 0}, {Q(0.3), Q(-0.2), 0}, {0, Q(0.3), 0}};
        for (int m = 0; m < 3; m++) {
            e[m].z = Q(-1 + dz[k]);
            fxr_projection_apply(&t[m], &p, &e[m]);
        }
        cover_cmp c;
        cover_compare(&c, 64, 48, t);
        FXR_CHECK("near plane: postcondition", c.ok_post);
        double bad = k == 2 ? (double)c.core : (double)c.mismatch + (c.core == 0 ? 1e6 : 0) + (c.zmax > 1 ? 1e6 : 0);
        stab_row(G, names[k], exp[k], bad, k == 2 ? 0 : cover_bound(&c),
                 "%ld px drawn (double %ld), depth %d..%d, %ld differ", c.core, c.ref, c.core ? c.zmin : -1,
                 c.core ? c.zmax : -1, c.mismatch);
    }
    /* crossing the near plane with a vertex behind the eye */
    {
        fxr_vec3 e[3] = {{Q(-2), Q(-1), Q(-5)}, {Q(2), Q(-1), Q(-5)}, {0, Q(-1), Q(3)}};
        for (int m = 0; m < 3; m++)
            fxr_projection_apply(&t[m], &p, &e[m]);
        cover_row(G, "ground triangle crossing the near plane, apex behind the eye", "cut at z = -w", 64, 48, t);
    }
}

FXR_TEST(stab_degenerate_triangles)
{
    const char *G = "Sub-pixel, needle, zero-area, collinear and duplicate-vertex triangles";
    stab_note(G, "Window-space triangles straight into fxr_raster_triangle (vertices on the subpixel grid,\n"
                 "so the exact pixel-centre coverage with the top-left rule is known: bound 0 differing\n"
                 "pixels), 256x256 frame.");
    const int W = 256, H = 256;
    uint8_t *img = calloc((size_t)W * H, 1), *mask = calloc((size_t)W * H, 1);
    fxr_framebuffer fb = {img, NULL, W, H, W, 0, FXR_FMT_L8};
    fxr_raster_state st;
    memset(&st, 0, sizeof st);
    st.nvary = 3;
    const int one = 1 << S;
    struct { const char *name, *expect; double v[3][2]; } cs[] = {
        {"sub-pixel triangle around a pixel centre", "exactly the one pixel", {{10.4, 10.4}, {10.7, 10.45}, {10.5, 10.7}}},
        {"sub-pixel triangle between centres", "no pixel", {{10.6, 10.6}, {10.9, 10.6}, {10.7, 10.9}}},
        {"needle 1000:1 (200 px long, 0.2 px wide)", "the centres inside it, no gaps from rounding", {{20, 20.4}, {220, 20.6}, {20, 20.6}}},
        {"needle 1000:1, diagonal", "the centres inside it", {{10, 10}, {210, 210}, {10.2, 10}}},
        {"zero area: collinear vertices", "nothing", {{5, 5}, {100, 50}, {195, 95}}},
        {"zero area: two equal vertices", "nothing", {{5, 5}, {5, 5}, {100, 7}}},
        {"zero area: three equal vertices", "nothing", {{50, 50}, {50, 50}, {50, 50}}},
        {"collinear within 1 subpixel (sliver)", "the centres inside it", {{0, 0}, {255, 128}, {128, 64.0625}}},
    };
    for (size_t k = 0; k < sizeof cs / sizeof cs[0]; k++) {
        memset(img, 0, (size_t)W * H);
        memset(mask, 0, (size_t)W * H);
        fxr_rvert rv[3];
        double wx[3], wy[3];
        memset(rv, 0, sizeof rv);
        for (int m = 0; m < 3; m++) {
            rv[m].x = (int32_t)lrint(cs[k].v[m][0] * one);
            rv[m].y = (int32_t)lrint(cs[k].v[m][1] * one);
            rv[m].w = FXR_Q16_ONE;
            rv[m].v[0] = rv[m].v[1] = rv[m].v[2] = 255 << 16;
            wx[m] = rv[m].x / (double)one;
            wy[m] = rv[m].y / (double)one;
        }
        uint32_t n = fxr_raster_triangle(&fb, W, H, &st, &rv[0], &rv[1], &rv[2]);
        /* exact reference with the top-left rule (integer edge functions) */
        long ref = 0;
        int64_t area = ((int64_t)rv[1].x - rv[0].x) * ((int64_t)rv[2].y - rv[0].y) -
                       ((int64_t)rv[2].x - rv[0].x) * ((int64_t)rv[1].y - rv[0].y);
        (void)wx; (void)wy;
        for (int j = 0; j < H && area; j++)
            for (int i = 0; i < W; i++) {
                int64_t px = (int64_t)i * one + one / 2, py = (int64_t)j * one + one / 2;
                int in = 1;
                for (int e = 0; e < 3 && in; e++) {
                    const fxr_rvert *p = &rv[e], *q = &rv[(e + 1) % 3];
                    int64_t nx = -((int64_t)q->y - p->y), ny = (int64_t)q->x - p->x;
                    if (area < 0) { nx = -nx; ny = -ny; }
                    int64_t E = nx * (px - p->x) + ny * (py - p->y);
                    if (E < 0 || (E == 0 && !(nx > 0 || (nx == 0 && ny > 0)))) in = 0;
                }
                if (in) { mask[(size_t)j * W + i] = 1; ref++; }
            }
        long diff = 0;
        for (size_t i = 0; i < (size_t)W * H; i++)
            diff += (img[i] != 0) != (mask[i] != 0);
        stab_row(G, cs[k].name, cs[k].expect, (double)diff + fabs((double)n - ref), 0,
                 "%u px drawn, exact %ld, %ld differ", n, ref, diff);
    }
    free(img); free(mask);
}

/* ------------------------------------------- Q16.16 range and overflow */

FXR_TEST(stab_range_overflow)
{
    const char *G = "Q16.16 range ends and overflowing coordinates";
    stab_note(G, "The core saturates: every matrix/vector product accumulates in 64 bits and clamps to\n"
                 "[-32768, 32768) (vec.h); the rasterizer rejects (draws nothing for) a triangle with a\n"
                 "window coordinate beyond FXR_RASTER_COORD_MAX; the 2D clippers reject coordinates beyond\n"
                 "FXR_CLIP2D_LIMIT with FXR_CLIP_EBADINPUT.  The host bridge rejects scene files whose\n"
                 "numbers do not fit Q16.16 (ports/hosted, its own tests).  Nothing wraps.");
    fxr_mat4 m;
    fxr_vec4 o;
    fxr_vec3 p = {FXR_Q16_MAX, FXR_Q16_MIN, FXR_Q16_MAX};
    fxr_mat4_scale(&m, Q(2), Q(2), Q(-2));
    fxr_mat4_mul_point(&o, &m, &p);
    double e = fabs((double)o.x - FXR_Q16_MAX) + fabs((double)o.y - FXR_Q16_MIN) + fabs((double)o.z - FXR_Q16_MIN);
    stab_row(G, "vertex (32767.99998, -32768, 32767.99998) scaled by (2, 2, -2)", "saturates to the range ends",
             e, 0, "(%d, %d, %d) raw", o.x, o.y, o.z);
    fxr_mat4_translate(&m, FXR_Q16_MAX, FXR_Q16_MAX, FXR_Q16_MIN);
    fxr_mat4_mul_point(&o, &m, &p);
    e = fabs((double)o.x - FXR_Q16_MAX) + fabs((double)o.y) + fabs((double)o.z - FXR_Q16_MIN);
    stab_row(G, "(max, min, max) translated by (max, max, min)", "x saturates to max, y = z = max + min = -1 LSB exactly",
             fabs((double)o.x - FXR_Q16_MAX) + fabs((double)o.y + 1) + fabs((double)o.z + 1), 0,
             "(%d, %d, %d) raw", o.x, o.y, o.z);
    (void)e;
    fxr_vec3 a = {FXR_Q16_MAX, FXR_Q16_MAX, FXR_Q16_MAX}, c;
    fxr_vec3_cross(&c, &a, &p);
    fxr_q16 d = fxr_vec3_dot(&a, &a);
    stab_row(G, "dot and cross of range-end vectors", "saturate (dot = max), no wrap",
             fabs((double)d - FXR_Q16_MAX), 0, "dot %d, cross (%d, %d, %d)", d, c.x, c.y, c.z);
    fxr_q16 n1 = fxr_mul_sat(FXR_Q16_MIN, FXR_Q16_MIN), n2 = fxr_div(FXR_Q16_MAX, 1), n3 = fxr_div(FXR_Q16_MIN, 0);
    stab_row(G, "mul_sat(min, min), div(max, 1 LSB), div(min, 0)", "max, max, min",
             fabs((double)n1 - FXR_Q16_MAX) + fabs((double)n2 - FXR_Q16_MAX) + fabs((double)n3 - FXR_Q16_MIN), 0,
             "%d, %d, %d", n1, n2, n3);
    {
        fxr_vec3 big = {FXR_Q16_MAX, FXR_Q16_MAX, FXR_Q16_MAX}, u;
        bool ok = fxr_vec3_normalize(&u, &big);
        double err = fabs(u.x / 65536.0 - 1 / sqrt(3.0));
        stab_row(G, "normalize (max, max, max)", "unit vector 1/sqrt(3) each", err, 2.0 / 65536,
                 "%s, x = %.6f (err %.2e)", ok ? "ok" : "FAILED", u.x / 65536.0, err);
    }
    /* rasterizer: exactly at the limit accepted, 1 beyond rejected */
    {
        uint8_t px[16];
        fxr_framebuffer fb = {px, NULL, 4, 4, 4, 0, FXR_FMT_L8};
        fxr_raster_state st;
        memset(&st, 0, sizeof st);
        st.nvary = 3;
        fxr_rvert v[3];
        memset(v, 0, sizeof v);
        int32_t L = FXR_RASTER_COORD_MAX;
        v[0].x = -L; v[0].y = -L; v[1].x = L; v[1].y = 0; v[2].x = 0; v[2].y = L;
        for (int k = 0; k < 3; k++) { v[k].w = FXR_Q16_ONE; v[k].v[0] = v[k].v[1] = v[k].v[2] = 255 << 16; }
        memset(px, 0, sizeof px);
        uint32_t n = fxr_raster_triangle(&fb, 4, 4, &st, &v[0], &v[1], &v[2]);
        stab_row(G, "triangle (-M,-M) (M,0) (0,M), M = FXR_RASTER_COORD_MAX, over a 4x4 frame", "all 16 pixels",
                 fabs((double)n - 16), 0, "%u px", n);
        v[1].x = L + 1;
        n = fxr_raster_triangle(&fb, 4, 4, &st, &v[0], &v[1], &v[2]);
        stab_row(G, "same with one coordinate FXR_RASTER_COORD_MAX + 1", "rejected: 0 pixels", (double)n, 0, "%u px", n);
        v[1].x = INT32_MAX; v[2].y = INT32_MIN;
        n = fxr_raster_triangle(&fb, 4, 4, &st, &v[0], &v[1], &v[2]);
        stab_row(G, "window coordinates INT32_MAX / INT32_MIN", "rejected: 0 pixels", (double)n, 0, "%u px", n);
    }
    /* 2D clipper at and beyond its limit (Cohen-Sutherland rectangle: a
       fuzz-clip2d finding, fixed) */
    {
        fxr_rect r = {FXR_CLIP2D_LIMIT, 0, FXR_CLIP2D_LIMIT, Q(10)};
        fxr_pt2 p0 = {0, Q(5)}, q0 = {FXR_CLIP2D_LIMIT, Q(5)};
        int rc = fxr_clip_cohen_sutherland(&r, &p0, &q0, NULL);
        stab_row(G, "Cohen-Sutherland, rectangle edge at FXR_CLIP2D_LIMIT", "accepted (closed region): the end point",
                 rc == 1 ? fabs((double)p0.x - FXR_CLIP2D_LIMIT) : 1e9, 0, "rc %d, p.x = %d", rc, p0.x);
        fxr_rect r2 = {(fxr_q16)0xDA0A0010, (fxr_q16)0xFFFB0000, 0, Q(1)};
        fxr_pt2 p1 = {Q(1), Q(1)}, q1 = {Q(2), Q(2)};
        rc = fxr_clip_cohen_sutherland(&r2, &p1, &q1, NULL);
        stab_row(G, "Cohen-Sutherland, rectangle corner beyond the limit (fuzz regression)",
                 "FXR_CLIP_EBADINPUT", rc == FXR_CLIP_EBADINPUT ? 0 : 1, 0, "rc %d", rc);
    }
}

/* ---------------------------------------- framebuffers, bands, scenes */

typedef struct {
    fxr_vec3 pos[64];
    fxr_vec3q14 nrm[64];
    fxr_index idx[3 * 64];
    fxr_mesh mesh;
    fxr_material mat;
    fxr_lighting L;
    fxr_object obj;
    fxr_scene scene;
} mini_scene;

/* A unit cube (fxr_shape_build) scaled by `size`, camera at `eye` looking
   at the origin, cull off, one directional light. */
static void mini_build(mini_scene *m, int w, int h, double size, double ex, double ey, double ez)
{
    memset(m, 0, sizeof *m);
    uint32_t nv, nt;
    bool hn;
    FXR_CHECK_EQ_INT("cube size", fxr_shape_size(FXR_SHAPE_CUBE, 0, 0, &nv, &nt), FXR_OK);
    FXR_CHECK_EQ_INT("cube build", fxr_shape_build(FXR_SHAPE_CUBE, 0, 0, m->pos, m->nrm, 64, m->idx, 64, &hn), FXR_OK);
    m->mesh.positions = m->pos; m->mesh.normals = hn ? m->nrm : NULL; m->mesh.indices = m->idx;
    m->mesh.nverts = nv; m->mesh.ntris = nt;
    m->mat.ambient.r = m->mat.diffuse.r = 12000;
    m->mat.ambient.g = m->mat.diffuse.g = 8000;
    m->mat.ambient.b = m->mat.diffuse.b = 4000;
    m->L.nlights = 1;
    m->L.light[0].type = FXR_LIGHT_DIRECTIONAL;
    m->L.light[0].to_light.z = FXR_Q14_ONE;
    m->L.light[0].color.r = m->L.light[0].color.g = m->L.light[0].color.b = 12000;
    m->L.light[0].kc = FXR_Q16_ONE;
    m->L.global_ambient.r = m->L.global_ambient.g = m->L.global_ambient.b = 3000;
    m->obj.mesh = &m->mesh; m->obj.material = &m->mat;
    m->obj.shading = hn ? FXR_SHADING_GOURAUD : FXR_SHADING_FLAT;
    fxr_mat4_scale(&m->obj.model, Q(size), Q(size), Q(size));
    fxr_vec3 eye = {Q(ex), Q(ey), Q(ez)}, tgt = {0, 0, 0}, up = {0, Q(1), 0};
    if (ex == 0 && ey == 0 && ez == 0) {
        /* inside: look toward a corner so three faces and their edges cross the view */
        tgt.x = Q(1); tgt.y = Q(0.8); tgt.z = Q(-1.3);
    }
    FXR_CHECK("look_at", fxr_mat4_look_at(&m->scene.view, &eye, &tgt, &up));
    FXR_CHECK("projection", fxr_projection_perspective(&m->scene.proj, fxr_angle_from_deg(Q(60)),
                                                       Q((double)w / h), Q(0.05), Q(50)));
    m->scene.width = w; m->scene.height = h;
    /* painter's order in a build without a depth buffer (the option matrix) */
    m->scene.depth_test = FXR_ENABLE_DEPTH; m->scene.depth_func = FXR_DEPTH_LESS; m->scene.cull = FXR_CULL_OFF;
    m->scene.lighting = &m->L;
    m->scene.objects = &m->obj; m->scene.nobjects = 1;
}

typedef struct { uint8_t *frame; int32_t w, h, rows_seen, bad; } sink;

static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    sink *s = (sink *)user;
    if (y0 != s->rows_seen) s->bad++;
    for (int32_t r = 0; r < rows; r++)
        memcpy(s->frame + (size_t)(y0 + r) * (size_t)s->w * 3, (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride,
               (size_t)s->w * 3);
    s->rows_seen = y0 + rows;
}

/* Renders into an RGB888 frame with bands of `rows`; returns fxr_render's code. */
static int render(const fxr_scene *sc, int rows, uint8_t *frame, fxr_stats *stt, int *bad)
{
    int w = sc->width;
    uint8_t *color = malloc((size_t)w * (size_t)rows * 3 + 1);
    uint16_t *depth = malloc((size_t)w * (size_t)rows * 2 + 2);
    uint32_t sb = fxr_render_scratch_size(64);
    void *scratch = malloc(sb);
    sink s = {frame, w, sc->height, 0, 0};
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = w; t.band.height = rows;
    t.band.stride = w * 3; t.band.format = FXR_FMT_RGB888;
    t.band_ready = on_band; t.user = &s; t.scratch = scratch; t.scratch_bytes = sb;
    int r = fxr_render(sc, &t, stt);
    if (s.rows_seen != sc->height) s.bad++;
    *bad = s.bad;
    free(color); free(depth); free(scratch);
    return r;
}

FXR_TEST(stab_framebuffers_bands)
{
    const char *G = "Framebuffer sizes, band heights, camera inside an object";
    stab_note(G, "Whole scenes through fxr_render (a cube, flat, one light, cull off).  Bands are\n"
                 "compared byte for byte with the full-frame render; `uncovered` counts pixels left at the\n"
                 "clear colour, which must be 0 when the camera is inside a closed box.");
    static mini_scene m;
    fxr_stats st;
    int bad;
    /* camera inside the cube: every pixel sees a face */
    mini_build(&m, 64, 48, 2.0, 0, 0, 0);
    uint8_t *full = calloc(64 * 48 * 3, 1), *band = calloc(64 * 48 * 3, 1);
    int rc = render(&m.scene, 48, full, &st, &bad);
    long unc = 0;
    for (int i = 0; i < 64 * 48; i++)
        unc += full[3 * i] == 0 && full[3 * i + 1] == 0 && full[3 * i + 2] == 0;
    stab_row(G, "camera at the centre of a cube of side 4, looking at a corner",
             "every pixel covered by an inner face", (double)unc + (rc ? 1e6 : 0), 0,
             "%ld uncovered of 3072; %u triangles drawn, %u clipped (vertices behind the eye)", unc, st.triangles_drawn, st.triangles_clipped);
    const int heights[3] = {1, 3, 47};
    for (int k = 0; k < 3; k++) {
        memset(band, 0, 64 * 48 * 3);
        rc = render(&m.scene, heights[k], band, NULL, &bad);
        long diff = 0;
        for (int i = 0; i < 64 * 48 * 3; i++) diff += band[i] != full[i];
        char name[96];
        snprintf(name, sizeof name, "same scene in bands of %d row%s", heights[k], heights[k] > 1 ? "s" : "");
        stab_row(G, name, "byte-identical to the full frame, bands in order", (double)diff + bad + (rc ? 1e6 : 0), 0,
                 "%ld bytes differ, %d order errors", diff, bad);
    }
    free(full); free(band);
    /* a scene whose world coordinates overflow Q16.16: a box from x = 10000
       to x = 50000 (saturates at 32768) at z = -20000, seen from the origin
       down -z with far = 30000.  Saturation keeps it on the right of the
       frame; a wrap would send x = 50000 to -15536, the left edge. */
    {
        mini_build(&m, 64, 48, 1.0, 0, 0, 0);
        fxr_mat4 sc, tr;
        fxr_mat4_scale(&sc, Q(20000), Q(2000), Q(1));
        fxr_mat4_translate(&tr, Q(30000), 0, Q(-20000));
        fxr_mat4_mul(&m.obj.model, &tr, &sc);
        fxr_vec3 eye = {0, 0, 0}, tgt = {0, 0, Q(-1)}, up = {0, Q(1), 0};
        FXR_CHECK("look_at", fxr_mat4_look_at(&m.scene.view, &eye, &tgt, &up));
        FXR_CHECK("projection", fxr_projection_perspective(&m.scene.proj, fxr_angle_from_deg(Q(60)), Q(64.0 / 48),
                                                           Q(1), Q(30000)));
        uint8_t *f = calloc(64 * 48 * 3, 1);
        rc = render(&m.scene, 48, f, &st, &bad);
        long left = 0, right = 0;
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 64; x++) {
                const uint8_t *p = f + 3 * (y * 64 + x);
                int cov = p[0] || p[1] || p[2];
                if (x < 38) left += cov; else right += cov;
            }
        /* x_ndc of x = 10000 at z = -20000: 10000 / (20000 tan 30 * 4/3) = 0.65 -> column 52.8 */
        stab_row(G, "scene with world x up to 50000 (beyond Q16.16), far 30000",
                 "vertices saturate at 32768: drawn only right of x_ndc 0.65, nothing on the left (no wrap)",
                 (double)left + (right == 0 ? 1e6 : 0) + (rc ? 1e6 : 0), 0,
                 "%ld px covered left of column 38, %ld right of it", left, right);
        free(f);
    }
    /* 1x1 and 1xN frames, cube in front of the camera */
    const int sizes[4][2] = {{1, 1}, {1, 97}, {97, 1}, {2, 2}};
    for (int k = 0; k < 4; k++) {
        int w = sizes[k][0], h = sizes[k][1];
        mini_build(&m, w, h, 0.5, 0.3, 0.4, 3);
        uint8_t *f = calloc((size_t)w * h * 3, 1);
        rc = render(&m.scene, 1, f, &st, &bad);
        char name[96];
        snprintf(name, sizeof name, "%dx%d frame, bands of 1 row", w, h);
        stab_row(G, name, "renders, every row delivered once, no access outside", (double)bad + (rc ? 1e6 : 0), 0,
                 "rc %d, %u px drawn", rc, st.pixels_drawn);
        free(f);
    }
    /* the largest frame the subpixel format allows: one row of FXR_MAX_FB_DIM
       pixels and one column of it, a triangle reaching the guard band ends */
    {
        int32_t W = FXR_MAX_FB_DIM;
        uint8_t *px = calloc((size_t)W, 1);
        fxr_framebuffer fb = {px, NULL, W, 1, W, 0, FXR_FMT_L8};
        fxr_raster_state rs;
        memset(&rs, 0, sizeof rs);
        rs.nvary = 3;
        fxr_viewport vp = {0, 0, W, 1};
        fxr_vec4 c[3];
        v4(&c[0], -FXR_GUARD_BAND, -1, 0, 1); v4(&c[1], FXR_GUARD_BAND, -1, 0, 1); v4(&c[2], 0, FXR_GUARD_BAND, 0, 1);
        fxr_rvert rv[3];
        memset(rv, 0, sizeof rv);
        int ok = 1;
        for (int k = 0; k < 3; k++) {
            fxr_window wv;
            ok &= fxr_project(&wv, &c[k], &vp);
            rv[k].x = wv.x; rv[k].y = wv.y; rv[k].z14 = wv.z14; rv[k].w = c[k].w;
            rv[k].v[0] = rv[k].v[1] = rv[k].v[2] = 255 << 16;
        }
        uint32_t n = fxr_raster_triangle(&fb, W, 1, &rs, &rv[0], &rv[1], &rv[2]);
        /* the row y = 0.5 px (NDC y = 0): the triangle spans x_ndc in
           [-G + ..]: at NDC y 0 the edges are at x = -+G (1 - 1/(G+1)) */
        double half = FXR_GUARD_BAND * (1 - 1.0 / (FXR_GUARD_BAND + 1));
        double xl = (1 - half) * 0.5 * W, xr = (1 + half) * 0.5 * W;
        long want = 0;
        for (int32_t i = 0; i < W; i++) want += i + 0.5 >= xl && i + 0.5 < xr;
        char name[128];
        snprintf(name, sizeof name, "%dx1 frame (FXR_MAX_FB_DIM), triangle to the guard band ends", W);
        stab_row(G, name, "fxr_project accepts every vertex; the whole row covered",
                 fabs((double)n - want) + (ok ? 0 : 1e6), 0, "%u px, expected %ld%s", n, want, ok ? "" : ", PROJECT FAILED");
        vp.width = W + 1;
        fxr_window wv;
        int beyond = fxr_project(&wv, &c[1], &vp);
        fxr_rvert r2 = rv[1];
        r2.x = FXR_RASTER_COORD_MAX + 1;
        uint32_t nb = fxr_raster_triangle(&fb, W, 1, &rs, &rv[0], &r2, &rv[2]);
        stab_row(G, "a vertex at FXR_RASTER_COORD_MAX + 1 (a frame wider than FXR_MAX_FB_DIM)",
                 "the rasterizer rejects the triangle: 0 px", (double)nb, 0,
                 "%u px (fxr_project itself %s the guard-band vertex of a %d px wide viewport)", nb,
                 beyond ? "accepts" : "rejects", W + 1);
        free(px);
        px = calloc((size_t)W, 1);
        fxr_framebuffer fc = {px, NULL, 1, W, 1, 0, FXR_FMT_L8};
        fxr_viewport vc = {0, 0, 1, W};
        ok = 1;
        for (int k = 0; k < 3; k++) {
            fxr_vec4 cc;
            v4(&cc, D16(c[k].y), D16(c[k].x), 0, 1);
            fxr_window w2;
            ok &= fxr_project(&w2, &cc, &vc);
            rv[k].x = w2.x; rv[k].y = w2.y; rv[k].z14 = w2.z14;
        }
        n = fxr_raster_triangle(&fc, 1, W, &rs, &rv[0], &rv[1], &rv[2]);
        snprintf(name, sizeof name, "1x%d frame, same triangle transposed", W);
        stab_row(G, name, "the whole column covered", fabs((double)n - want) + (ok ? 0 : 1e6), 0,
                 "%u px, expected %ld", n, want);
        free(px);
    }
}
