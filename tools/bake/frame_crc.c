/* Renders a baked scene (fxr-bake output) in 16-row RGB565 bands and prints
   the CRC-32 of the frame.  Built twice by tools/bake.mk: with the full core
   and with the scene's pruned config; the two lines must be equal.  With
   -DFXR_BAKE_COMPARE (full build only) it also loads the scene file through
   the hosted loader and the bridge (in compact form with --compact, for a
   scene fxr-bake --compact wrote) and checks that the loaded scene renders
   the same bytes as the baked one. */
#include "fxr/render.h"
#include "../../ports/fw/fw.h"   /* fxr_fw_crc32: the firmware's frame CRC */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef FXR_BAKE_COMPARE
#include "bridge_build.h"
#endif

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, FXR_BAKE_NAME);
extern const uint32_t CAT(CAT(fxr_scene_, FXR_BAKE_NAME), _sum_verts);

#define ROWS 16
typedef struct { uint32_t crc; } sink;


static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    sink *s = user;
    (void)y0;
    for (int32_t r = 0; r < rows; r++)
        s->crc = fxr_fw_crc32(s->crc, (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride, (size_t)fb->width * 2);
}

static int render_crc(const fxr_scene *sc, uint32_t verts, uint32_t *crc)
{
    uint16_t *color = malloc((size_t)sc->width * ROWS * 2), *depth = malloc((size_t)sc->width * ROWS * 2);
    uint32_t sb = fxr_render_scratch_size(verts);
    void *scratch = malloc(sb ? sb : 1);
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = sc->width; t.band.height = ROWS;
    t.band.stride = sc->width * 2; t.band.format = FXR_FMT_RGB565;
    t.band_ready = on_band; sink s = { 0 }; t.user = &s;
    t.scratch = scratch; t.scratch_bytes = sb;
    int r = fxr_render(sc, &t, NULL);
    free(color); free(depth); free(scratch);
    *crc = s.crc;
    return r;
}

int main(int argc, char **argv)
{
    uint32_t crc;
    const fxr_scene *sc = &CAT(fxr_scene_, FXR_BAKE_NAME);
    int r = render_crc(sc, CAT(CAT(fxr_scene_, FXR_BAKE_NAME), _sum_verts), &crc);
    if (r) {
        fprintf(stderr, "frame_crc: fxr_render failed (%d)\n", r);
        return 1;
    }
    printf("crc=0x%08x\n", crc);
#ifdef FXR_BAKE_COMPARE
    if (argc < 2 || (argc == 3 && strcmp(argv[2], "--compact")) || argc > 3) {
        fprintf(stderr, "usage: frame_crc SCENE [--compact]\n");
        return 2;
    }
    static fxr_host_scene hs;
    char err[512];
    fxr_bridge_scene b;
    int lr = fxr_host_scene_load(&hs, argv[1], err, sizeof err);
    hs.compact = argc == 3;     /* as fxr-bake --compact baked it */
    if (lr || fxr_bridge_build(&b, &hs, argv[1], err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    uint32_t crc2;
    if (render_crc(&b.scene, b.sum_verts, &crc2)) { fprintf(stderr, "frame_crc: loaded scene failed\n"); return 1; }
    printf("loaded crc=0x%08x\n", crc2);
    fxr_bridge_free(&b);
    fxr_host_scene_free(&hs);
    return crc2 == crc ? 0 : 1;
#else
    (void)argc; (void)argv;
    return 0;
#endif
}
