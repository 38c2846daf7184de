/* fxr-report-probe: the sweep's timing and instruction-count program.
 *
 *   fxr-report-probe SCENE [--frames N] [--rgb565]
 *
 * Loads the scene, converts it once (fxr_bridge_build), then calls
 * fxr_render N times into one preallocated full-frame RGB888 target (with
 * --rgb565: RGB565, the firmware's format) and prints one JSON line: median,
 * min, max and quartiles of the render-only times (ms), and the CRC-32 of
 * the last frame's colour bytes (the firmware's frame CRC, ports/fw/crc32.c:
 * with --rgb565 it equals the `crc=` of the firmware image rendering the
 * same scene in one full-frame band).  Built per sweep configuration (tools/report.mk) WITHOUT
 * OpenImageIO or OSMesa, so valgrind can run it: OIIO's libhwy executes
 * rdtscp when loaded, which valgrind does not emulate (SIGILL).  Under
 * `valgrind --tool=callgrind --toggle-collect=fxr_render` with --frames 1
 * the collected instruction count is exactly one frame of the core.
 */
#define _POSIX_C_SOURCE 200809L   /* clock_gettime */
#include "bridge_build.h"
#include "scene.h"
#include "../../ports/fw/fw.h"   /* fxr_fw_crc32 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

int main(int argc, char **argv)
{
    const char *path = NULL;
    int frames = 1, rgb565 = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--rgb565")) {
            rgb565 = 1;
        } else if (!strcmp(argv[i], "--frames") && i + 1 < argc) {
            frames = atoi(argv[++i]);
            if (frames < 1 || frames > 100000) {
                fprintf(stderr, "fxr-report-probe: --frames takes 1..100000\n");
                return 1;
            }
        } else if (argv[i][0] == '-' || path) {
            fprintf(stderr, "usage: fxr-report-probe SCENE [--frames N] [--rgb565]\n");
            return 1;
        } else {
            path = argv[i];
        }
    }
    if (!path) {
        fprintf(stderr, "usage: fxr-report-probe SCENE [--frames N] [--rgb565]\n");
        return 1;
    }
    char err[1024] = "";
    fxr_host_scene *s = calloc(1, sizeof *s);
    if (!s || fxr_host_scene_load(s, path, err, sizeof err)) {
        fprintf(stderr, "%s\n", s ? err : "out of memory");
        free(s);
        return 1;
    }
    static fxr_bridge_scene b;
    if (fxr_bridge_build(&b, s, path, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        fxr_host_scene_free(s);
        free(s);
        return 2;
    }
    size_t npx = (size_t)s->width * (size_t)s->height;
    uint8_t *color = malloc(npx * 3);
    uint16_t *depth = malloc(npx * 2);
    uint32_t sb = fxr_render_scratch_bytes(&b.scene, s->height);   /* the fastest mode, as bench and firmware */
    void *scratch = malloc(sb ? sb : 1);
    double *t = calloc((size_t)frames, sizeof *t);
    if (!color || !depth || !scratch || !t) {
        fprintf(stderr, "fxr-report-probe: out of memory\n");
        return 1;
    }
    fxr_target tg;
    memset(&tg, 0, sizeof tg);
    tg.band.color = color;
    tg.band.depth = s->depth_enabled ? depth : NULL;
    tg.band.width = s->width;
    tg.band.height = s->height;
    uint32_t bpp = rgb565 ? 2 : 3;
    tg.band.stride = s->width * (int32_t)bpp;
    tg.band.format = rgb565 ? FXR_FMT_RGB565 : FXR_FMT_RGB888;
    tg.scratch = scratch;
    tg.scratch_bytes = sb;
    fxr_stats st;
    for (int f = 0; f < frames; f++) {
        double t0 = now_ms();
        int r = fxr_render(&b.scene, &tg, &st);
        t[f] = now_ms() - t0;
        if (r != FXR_OK) {
            fprintf(stderr, "%s: fxr_render failed (%d)\n", path, r);
            return 1;
        }
    }
    qsort(t, (size_t)frames, sizeof *t, cmp_double);
    uint32_t crc = fxr_fw_crc32(0, color, (uint32_t)(npx * bpp));
    printf("{\"scene\": \"%s\", \"frames\": %d, \"median_ms\": %.5f, \"min_ms\": %.5f, \"max_ms\": %.5f, "
           "\"q1_ms\": %.5f, \"q3_ms\": %.5f, \"pixels_drawn\": %u, \"triangles\": %u, \"format\": \"%s\", "
           "\"crc\": \"%08x\"}\n",
           path, frames, t[frames / 2], t[0], t[frames - 1], t[frames / 4], t[(3 * frames) / 4], st.pixels_drawn,
           st.triangles_in, rgb565 ? "rgb565" : "rgb888", (unsigned)crc);
    free(color); free(depth); free(scratch); free(t);
    fxr_bridge_free(&b);
    fxr_host_scene_free(s);
    free(s);
    return 0;
}
