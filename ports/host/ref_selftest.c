/* fxr-ref-selftest: checks the OSMesa reference itself, before anything is
 * compared against it.
 *   1. the GLSL lighting program (used for the Phong model and per-pixel
 *      shading) gives the same image as fixed-function GL for Blinn objects;
 *   2. analytic pixels: ambient-only and a head-on diffuse quad have known
 *      colours, and the depth of a quad at a known distance is the value
 *      the GL depth mapping gives;
 *   3. the context really has 16 depth bits, the renderer is llvmpipe, and
 *      an unknown driver name is refused (not a crash).
 * Usage: fxr-ref-selftest SCENE...   (scenes for check 1)
 * Prints one line per check; exit 0 when all pass, 1 otherwise.
 */
#define _POSIX_C_SOURCE 200809L
#include "image.h"
#include "ref.h"
#include "scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void report(int ok, const char *what, const char *fmt, double v, double bound)
{
    printf("%s %-58s ", ok ? "PASS" : "FAIL", what);
    printf(fmt, v, bound);
    printf("\n");
    if (!ok)
        failures++;
}

static void to_rgb(const fxr_ref_image *r, uint8_t *rgb)
{
    size_t n = (size_t)r->width * r->height;
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 3; c++)
            rgb[3 * i + c] = r->rgba[4 * i + c];
}

static int glsl_vs_fixed(const char *path)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    char err[1024];
    if (!s || fxr_host_scene_load(s, path, err, sizeof err)) {
        printf("FAIL %s: %s\n", path, s ? err : "out of memory");
        free(s);
        failures++;
        return 1;
    }
    fxr_ref_image a, b;
    fxr_ref_osmesa_force_glsl(0);
    int ra = fxr_ref_osmesa_render(s, 1, &a, err, sizeof err);
    fxr_ref_osmesa_force_glsl(1);
    int rb = ra ? 1 : fxr_ref_osmesa_render(s, 1, &b, err, sizeof err);
    fxr_ref_osmesa_force_glsl(0);
    if (ra || rb) {
        printf("FAIL %s: %s\n", path, err);
        failures++;
        if (!ra)
            fxr_ref_image_free(&a);
        fxr_host_scene_free(s);
        free(s);
        return 1;
    }
    size_t n = (size_t)s->width * s->height;
    uint8_t *ca = malloc(n * 3), *cb = malloc(n * 3);
    fxr_cmp c;
    uint8_t clear[3] = {0, 0, 0};
    if (ca && cb) {
        to_rgb(&a, ca);
        to_rgb(&b, cb);
        if (fxr_img_compare(ca, a.depth, cb, b.depth, s->width, s->height, 1, clear, 1, &c, NULL, err, sizeof err) == 0) {
            char what[256];
            /* Same equation in float on both paths: only rounding of the
               last bit may differ. */
            snprintf(what, sizeof what, "%s: GLSL vs fixed-function max |d|", path);
            report(c.max_abs <= 2, what, "%.0f levels (bound <= %.0f)", c.max_abs, 2);
            snprintf(what, sizeof what, "%s: GLSL vs fixed-function coverage", path);
            report(c.coverage_mismatch_px == 0, what, "%.0f px differ (bound %.0f)", (double)c.coverage_mismatch_px, 0);
            snprintf(what, sizeof what, "%s: GLSL vs fixed-function depth", path);
            report(c.depth_max_lsb == 0, what, "max %.0f LSB (bound %.0f)", c.depth_max_lsb, 0);
        } else {
            printf("FAIL %s: %s\n", path, err);
            failures++;
        }
    }
    free(ca);
    free(cb);
    fxr_ref_image_free(&a);
    fxr_ref_image_free(&b);
    fxr_host_scene_free(s);
    free(s);
    return 0;
}

static int render_text(const char *text, fxr_ref_image *img)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    char err[1024];
    int r = s ? fxr_host_scene_parse(s, text, strlen(text), "selftest.scene", err, sizeof err) : 1;
    if (!r)
        r = fxr_ref_osmesa_render(s, 1, img, err, sizeof err);
    if (r)
        printf("FAIL analytic scene: %s\n", err);
    if (s)
        fxr_host_scene_free(s);
    free(s);
    return r;
}

static void analytic(void)
{
    /* A quad filling the middle of the view at z = 0, camera at z = 4,
       near 1, far 10: window depth = (f+n)/(2(f-n)) + f n/((f-n) z_eye) + 1/2
       with z_eye = -4 -> 0.8333, stored as 0.8333 * 65535 = 54612.5. */
    const char *head = "fxr-scene 1\nsize 32 32\n"
                       "camera eye 0 0 4 target 0 0 0 up 0 1 0 fovy 60 near 1 far 10\n";
    char text[1024];
    fxr_ref_image img;
    /* ambient only: 0.2 (global) x 1 (material) -> 51 */
    snprintf(text, sizeof text, "%smaterial m ambient 1 1 1 diffuse 0 0 0 specular 0 0 0 shininess 0\n"
                                "object quad material m\n", head);
    if (render_text(text, &img) == 0) {
        size_t mid = (size_t)16 * 32 + 16;
        report(abs((int)img.rgba[4 * mid] - 51) <= 1, "ambient only: 0.2 x 1.0 -> 51", "R = %.0f (bound 51 +- %.0f)", img.rgba[4 * mid], 1);
        double zw = (10.0 + 1.0) / (2 * 9.0) + 10.0 * 1.0 / (9.0 * -4.0) + 0.5;
        double want = zw * 65535.0;
        report(fabs(img.depth[mid] - want) <= 1.0, "quad depth at z_eye = -4: 0.8333 x 65535", "%.0f LSB (bound 54612.5 +- %.0f)", img.depth[mid], 1);
        report(img.depth[0] == 65535 && img.rgba[0] == 0, "background: cleared depth and colour", "depth %.0f (bound %.0f)", img.depth[0], 65535);
        report(img.depth_bits == 16, "context depth bits", "%.0f (bound %.0f)", img.depth_bits, 16);
        report(strstr(img.renderer, "llvmpipe") != NULL, "renderer is llvmpipe", "", 0, 0);
        printf("     renderer: %s; GL %s\n", img.renderer, img.version);
        fxr_ref_image_free(&img);
    }
    /* head-on directional light, diffuse only: 0.5 x 1 x (n.l = 1) -> 127.5,
       GL rounds to nearest: 127 or 128; ambient 0 */
    snprintf(text, sizeof text, "%sambient 0 0 0\nlight directional dir 0 0 -1 color 0.5 0.5 0.5\n"
                                "material m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 0\n"
                                "object quad material m\n", head);
    if (render_text(text, &img) == 0) {
        size_t mid = (size_t)16 * 32 + 16;
        report(fabs(img.rgba[4 * mid] - 127.5) <= 1.0, "diffuse head-on: 0.5 x 1.0 x 1.0 -> 127.5", "R = %.0f (bound 127.5 +- %.0f)", img.rgba[4 * mid], 1);
        fxr_ref_image_free(&img);
    }
    /* Blinn with LOCAL_VIEWER at the centre of the quad: L = V = +z, h = +z,
       so specular = 1 x 0.25 -> with diffuse 0.5: 0.75 -> 191.25 */
    snprintf(text, sizeof text, "%sambient 0 0 0\nlight directional dir 0 0 -1 color 1 1 1\n"
                                "material m ambient 0 0 0 diffuse 0.5 0.5 0.5 specular 0.25 0.25 0.25 shininess 16\n"
                                "material p ambient 0 0 0 diffuse 0.5 0.5 0.5 specular 0.25 0.25 0.25 shininess 16 model phong\n"
                                "object quad material %%s shading phong\n", head);
    for (int k = 0; k < 2; k++) {
        char t2[1200];
        snprintf(t2, sizeof t2, text, k ? "p" : "m");
        if (render_text(t2, &img) == 0) {
            size_t mid = (size_t)16 * 32 + 16;
            report(fabs(img.rgba[4 * mid] - 191.25) <= 1.5, k ? "per-pixel Phong model at the view axis -> 191.25" : "per-pixel Blinn at the view axis -> 191.25",
                   "R = %.0f (bound 191.25 +- %.1f)", img.rgba[4 * mid], 1.5);
            fxr_ref_image_free(&img);
        }
    }
}

/* The comparison itself on synthetic 8x6 images with known answers. */
static void compare_known(void)
{
    enum { W = 8, H = 6, N = W * H };
    uint8_t a[N * 3], b[N * 3], diff[N * 3];
    uint16_t za[N], zb[N];
    for (int i = 0; i < N * 3; i++)
        a[i] = b[i] = 100;
    b[(2 * W + 3) * 3 + 1] = 110;                  /* (3,2) G +10 */
    for (int c = 0; c < 3; c++)
        b[(5 * W + 5) * 3 + c] = 101;              /* (5,5) +1 on every channel */
    for (int i = 0; i < N; i++)
        za[i] = zb[i] = (i % W) < 6 ? 30000 : 65535; /* columns 0..5 covered */
    zb[0 * W + 6] = 30000;                         /* only the reference covers (6,0) */
    za[1 * W + 0] = 65535;                         /* only the reference covers (0,1) */
    za[4 * W + 2] = 30005;                         /* depth |d| 5 at (2,4) */
    za[3 * W + 1] = 29999;                         /* depth |d| 1 at (1,3) */
    fxr_cmp c;
    uint8_t clear[3] = {0, 0, 0};
    char err[256];
    if (fxr_img_compare(a, za, b, zb, W, H, 1, clear, 2, &c, diff, err, sizeof err)) {
        printf("FAIL compare: %s\n", err);
        failures++;
        return;
    }
    double rmse = sqrt((100.0 + 3.0) / (N * 3));
    report(fabs(c.rmse - rmse) < 1e-3, "compare: rmse of a known difference", "%.5f (bound %.5f +- 0.001)", c.rmse, rmse);
    report(fabs(c.psnr_db - 20 * log10(255 / rmse)) < 1e-2, "compare: psnr = 20 log10(255 / rmse)", "%.3f dB (bound %.3f)", c.psnr_db, 20 * log10(255 / rmse));
    report(c.max_abs == 10 && c.max_x == 3 && c.max_y == 2, "compare: max |d| 10 at (3,2)", "%.0f (bound %.0f, location checked)", c.max_abs, 10);
    report(c.over_tol_px == 1, "compare: pixels over tol 2 (only the +10 one)", "%.0f (bound %.0f)", (double)c.over_tol_px, 1);
    report(c.a_only == 0 && c.b_only == 2 && c.coverage_mismatch_px == 2, "compare: coverage mismatch, reference-only pixels", "%.0f px (bound %.0f)", (double)c.coverage_mismatch_px, 2);
    report(c.covered_both == 6 * H - 1, "compare: pixels both cover", "%.0f (bound %.0f)", (double)c.covered_both, 6 * H - 1);
    report(c.depth_max_lsb == 5 && c.depth_max_x == 2 && c.depth_max_y == 4, "compare: depth max 5 LSB at (2,4)", "%.0f (bound %.0f)", c.depth_max_lsb, 5);
    report(fabs(c.depth_mean_lsb - 6.0 / (6 * H - 1)) < 1e-9, "compare: depth mean over both-covered pixels", "%.5f (bound %.5f)", c.depth_mean_lsb, 6.0 / (6 * H - 1));
    report(c.depth_p99_lsb == 5 && fabs(c.depth_over2_pct - 100.0 / (6 * H - 1)) < 1e-9, "compare: depth p99 and share over 2 LSB", "p99 %.0f (bound %.0f)", c.depth_p99_lsb, 5);
    const uint8_t *ro = diff + (1 * W + 0) * 3, *same = diff + (0 * W + 0) * 3;
    report(ro[0] == 255 && ro[1] == 0 && ro[2] == 255 && same[0] < 8 && same[1] < 8 && same[2] < 8,
           "compare: heat map magenta where only the reference covers, dark where equal", "%.0f %.0f", ro[0], same[0]);
}

int main(int argc, char **argv)
{
    compare_known();
    analytic();
    for (int i = 1; i < argc; i++)
        glsl_vs_fixed(argv[i]);
    /* an unknown driver is refused before Mesa sees it */
    setenv("FXR_REF_DRIVER", "nosuchpipe", 1);
    fxr_host_scene *s = calloc(1, sizeof *s);
    char err[512] = "";
    const char *t = "fxr-scene 1\nsize 4 4\ncamera eye 0 0 4 target 0 0 0 up 0 1 0 fovy 60 near 1 far 10\n";
    fxr_ref_image img;
    int r = s && fxr_host_scene_parse(s, t, strlen(t), "d.scene", err, sizeof err) == 0 ? fxr_ref_osmesa_render(s, 1, &img, err, sizeof err) : -1;
    report(r == 1 && strstr(err, "nosuchpipe") != NULL, "unknown FXR_REF_DRIVER refused", "rc %.0f (bound %.0f)", r, 1);
    free(s);
    unsetenv("FXR_REF_DRIVER");
    printf("fxr-ref-selftest: %s (%d failed)\n", failures ? "FAILED" : "passed", failures);
    return failures ? 1 : 0;
}
