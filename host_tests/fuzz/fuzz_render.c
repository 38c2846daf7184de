/* libFuzzer target: what fxr-render runs, end to end.  An input is a scene
 * text, optionally followed by a NUL byte and the bytes of a PLY file; the
 * PLY is written to mesh.ply next to the scene (a temporary directory, on
 * /dev/shm when there is one), so `object mesh.ply ...` loads it through the
 * real file path: ports/hosted/scene.c -> ply_file.c -> mesh_host.c ->
 * core_bridge.c -> fxr_render, into RGB888 and RGB565 full frames and an
 * RGB565 frame in 5-row bands with a 3-vertex scratch (the firmware's way).
 *
 * Besides crashes, leaks, hangs and ASan/UBSan findings it aborts when a
 * contract breaks:
 *   - the loader returns 0 or 2, and 2 with "FILE:LINE: message";
 *   - the bridge returns 0, 1 or 2 with a message, the same for both formats;
 *   - both formats draw the same depth buffer (depth does not depend on the
 *     colour format);
 *   - every RGB565 pixel, expanded to 8 bits, is within the rounding bound
 *     of the RGB888 pixel (FXR_RGB565_STEP_R/G/B: 5, 3, 5 levels);
 *   - the banded, scratch-starved RGB565 frame equals the full one, byte
 *     for byte, colour and depth.
 * Frames are at most MAX_SIDE pixels a side (larger sizes are scaled down
 * in the scene before rendering: the limit on frame size is not what this
 * target tests) and scenes of more than MAX_VERTS vertices are parsed but
 * not rendered, so each input takes milliseconds.  FXR_FUZZ_VERBOSE=1 prints
 * one line per input (what rendered, the largest RGB565-RGB888 difference).
 */
#define _POSIX_C_SOURCE 200809L
#include "bridge_build.h"
#include "core_bridge.h"
#include "scene.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_SIDE 96
#define MAX_VERTS 20000
#define BAND_ROWS 5
/* |expand(rgb565) - rgb888| per channel, from the same colour v (8-bit
   units; Gouraud spans round v to 5/6 bits directly, others go through
   8 bits first, which is closer): half a step (255/62 = 4.11, 255/126 =
   2.02) + bit replication's error (at most 0.68 for 5 bits, r = 3; 0.71 for
   6 bits, g = 15) + the 8-bit rounding (0.5) = 5.29 and 3.23 levels */
#define FXR_RGB565_STEP_R 5
#define FXR_RGB565_STEP_G 3
#define FXR_RGB565_STEP_B 5

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static char g_dir[256], g_scene[300], g_mesh[300];

static void cleanup(void)
{
    unlink(g_mesh);
    rmdir(g_dir);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    struct stat st;
    const char *base = stat("/dev/shm", &st) == 0 && S_ISDIR(st.st_mode) ? "/dev/shm" : getenv("TMPDIR");
    snprintf(g_dir, sizeof g_dir, "%s/fxr-fuzz-render-%ld", base ? base : "/tmp", (long)getpid());
    if (mkdir(g_dir, 0700) != 0) {
        perror(g_dir);
        abort();
    }
    snprintf(g_scene, sizeof g_scene, "%s/fuzz.scene", g_dir);
    snprintf(g_mesh, sizeof g_mesh, "%s/mesh.ply", g_dir);
    atexit(cleanup);
    return 0;
}

static void bad(const char *what, int rc, const char *msg)
{
    fprintf(stderr, "fuzz_render: %s (rc %d, message '%.300s')\n", what, rc, msg);
    abort();
}

typedef struct {
    uint8_t rgb[MAX_SIDE * MAX_SIDE * 3];
    uint16_t depth[MAX_SIDE * MAX_SIDE];
    int w, h, rows_seen;
} frame;

/* band_ready: copies the band's rows into a full frame (8-bit RGB). */
static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    frame *f = user;
    for (int32_t r = 0; r < rows; r++) {
        for (int32_t x = 0; x < band->width; x++) {
            fxr_fb_get(band, x, r, f->rgb + 3 * ((size_t)(y0 + r) * (size_t)f->w + (size_t)x));
            f->depth[(size_t)(y0 + r) * (size_t)f->w + (size_t)x] =
                band->depth ? band->depth[(size_t)r * (size_t)band->width + (size_t)x] : 65535;
        }
        f->rows_seen++;
    }
}

/* The scene in RGB565 bands of BAND_ROWS rows with room for 3 processed
   vertices (the direct-mapped cache path). */
static int render_banded(const fxr_host_scene *s, frame *f, char *err, size_t errlen)
{
    fxr_bridge_scene b;
    int e = fxr_bridge_build(&b, s, "scene", err, errlen);
    if (e)
        return e;
    static uint16_t color[MAX_SIDE * BAND_ROWS], depth[MAX_SIDE * BAND_ROWS];
    static uint8_t scratch[4096];
    uint32_t sb = fxr_render_scratch_size(3);
    if (sb > sizeof scratch)
        bad("scratch for 3 vertices larger than 4 KiB", (int)sb, "");
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color;
    t.band.depth = s->depth_enabled ? depth : NULL;
    t.band.width = s->width;
    t.band.height = BAND_ROWS;
    t.band.stride = s->width * 2;
    t.band.format = FXR_FMT_RGB565;
    t.band_ready = on_band;
    t.user = f;
    t.scratch = scratch;
    t.scratch_bytes = sb;
    f->w = s->width;
    f->h = s->height;
    f->rows_seen = 0;
    int r = fxr_render(&b.scene, &t, NULL);
    fxr_bridge_free(&b);
    if (r != FXR_OK) {
        snprintf(err, errlen, "fxr_render failed (%d)", r);
        return 1;
    }
    return 0;
}

static int absdiff(int a, int b) { return a > b ? a - b : b - a; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static fxr_host_scene s;          /* ~300 KB: not on the stack */
    static frame f888, f565, fband;
    char err[1024];
    const uint8_t *nul = memchr(data, 0, size);
    size_t tlen = nul ? (size_t)(nul - data) : size;

    /* the PLY part (empty without a NUL) becomes mesh.ply */
    FILE *m = fopen(g_mesh, "wb");
    if (!m)
        bad("cannot write mesh.ply", 0, g_mesh);
    if (nul && size > tlen + 1 && fwrite(nul + 1, 1, size - tlen - 1, m) != size - tlen - 1)
        bad("cannot write mesh.ply", 0, g_mesh);
    if (fclose(m) != 0)
        bad("cannot write mesh.ply", 0, g_mesh);

    memset(err, 'x', sizeof err);
    int rc = fxr_host_scene_parse(&s, (const char *)data, tlen, g_scene, err, sizeof err);
    if (rc != 0) {
        if (rc != 2 || !memchr(err, '\0', sizeof err) || strncmp(err, g_scene, strlen(g_scene)) != 0 ||
            err[strlen(g_scene)] != ':')
            bad("the loader failed without \"FILE:LINE: message\"", rc, memchr(err, '\0', sizeof err) ? err : "(unterminated)");
        return 0;
    }
    uint64_t verts = 0;
    for (int i = 0; i < s.nobjects; i++)
        verts += s.objects[i].mesh.nverts;
    if (verts > MAX_VERTS) {
        fxr_host_scene_free(&s);
        return 0;
    }
    if (s.width > MAX_SIDE)
        s.width = MAX_SIDE;
    if (s.height > MAX_SIDE)
        s.height = MAX_SIDE;
    size_t npx = (size_t)s.width * (size_t)s.height;

    char err2[1024], err3[1024];
    memset(err, 'x', sizeof err);
    memset(err2, 'x', sizeof err2);
    err3[0] = '\0';
    int r888 = fxr_bridge_render(&s, 0, f888.rgb, f888.depth, NULL, err, sizeof err);
    int r565 = fxr_bridge_render(&s, 1, f565.rgb, f565.depth, NULL, err2, sizeof err2);
    int rband = r565 == 0 ? render_banded(&s, &fband, err3, sizeof err3) : r565;
    if (r888 < 0 || r888 > 2 || (r888 && (!memchr(err, '\0', sizeof err) || !err[0])))
        bad("rgb888: bad failure", r888, memchr(err, '\0', sizeof err) ? err : "(unterminated)");
    if (r565 != r888)
        bad("rgb565 and rgb888 disagree on whether the scene renders", r565, memchr(err2, '\0', sizeof err2) ? err2 : "");
    if (rband != r565)
        bad("the banded render disagrees with the full one", rband, err3);
    if (r888 == 0) {
        if (memcmp(f888.depth, f565.depth, npx * sizeof *f888.depth) != 0)
            bad("the depth buffer depends on the colour format", 0, "");
        for (size_t i = 0; i < npx; i++) {
            const uint8_t *a = f565.rgb + 3 * i, *b = f888.rgb + 3 * i;
            if (absdiff(a[0], b[0]) > FXR_RGB565_STEP_R || absdiff(a[1], b[1]) > FXR_RGB565_STEP_G ||
                absdiff(a[2], b[2]) > FXR_RGB565_STEP_B) {
                char msg[160];
                snprintf(msg, sizeof msg, "pixel %zu: rgb565 %u %u %u, rgb888 %u %u %u", i, a[0], a[1], a[2], b[0], b[1], b[2]);
                bad("an RGB565 pixel is beyond the rounding bound of the RGB888 one", 0, msg);
            }
        }
        if (fband.rows_seen != s.height)
            bad("the bands did not cover the frame", fband.rows_seen, "");
        if (memcmp(fband.rgb, f565.rgb, npx * 3) != 0 || memcmp(fband.depth, f565.depth, npx * sizeof *f565.depth) != 0)
            bad("5-row bands with a 3-vertex scratch give other pixels than the full frame", 0, "");
    }
    if (getenv("FXR_FUZZ_VERBOSE")) {
        int md[3] = {0, 0, 0};
        for (size_t i = 0; r888 == 0 && i < npx; i++)
            for (int c = 0; c < 3; c++)
                if (absdiff(f565.rgb[3 * i + c], f888.rgb[3 * i + c]) > md[c])
                    md[c] = absdiff(f565.rgb[3 * i + c], f888.rgb[3 * i + c]);
        fprintf(stderr, "fuzz_render: %dx%d, %llu vertices: rc %d%s%s; |rgb565 - rgb888| max %d %d %d\n", s.width, s.height,
                (unsigned long long)verts, r888, r888 ? ": " : "", r888 ? err : "", md[0], md[1], md[2]);
    }
    fxr_host_scene_free(&s);
    return 0;
}
