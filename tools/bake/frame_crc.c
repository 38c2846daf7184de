/* Renders a baked scene (fxr-bake output) in RGB565 bands and prints the
   CRC-32 of its frames:
       frame_crc SCRATCH ROWS SPIN LAST [SCENE [--compact]]
   renders frames 0..LAST (LAST <= SPIN): frame 0 the scene as baked, frame
   f > 0 the firmware's spin frame f - 1 of SPIN (spin.h), with a
   SCRATCH-byte vertex scratch and ROWS-row bands, and prints
   "crc=0x%08x frames=N" (the CRC of every band row of every frame, in
   order).  Built twice by scripts/bake-sizes: with the full core and with
   the scene's pruned config; the two lines must be equal.  With
   -DFXR_BAKE_COMPARE (full build only) it also loads SCENE through the
   hosted loader and the bridge (in compact form with --compact, for a scene
   fxr-bake --compact wrote) and checks that the loaded scene renders the
   same bytes (every frame) as the baked one. */
#include "fxr/render.h"
#include "spin.h"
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

typedef struct { uint32_t crc; } sink;

static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    sink *s = user;
    (void)y0;
    for (int32_t r = 0; r < rows; r++)
        s->crc = fxr_fw_crc32(s->crc, (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride, (size_t)fb->width * 2);
}

/* every frame of the motion; 0 or the first fxr_render error */
static int render_crc(const fxr_scene *sc, long scratch_bytes, int rows, int spin, int last, uint32_t *crc)
{
    uint16_t *color = malloc((size_t)sc->width * (size_t)rows * 2), *depth = malloc((size_t)sc->width * (size_t)rows * 2);
    void *scratch = malloc(scratch_bytes ? (size_t)scratch_bytes : 1);
    fxr_object *objs = calloc(sc->nobjects ? sc->nobjects : 1, sizeof *objs);
    sink s = { 0 };
    int r = 0;
    for (int f = 0; f <= last && r == 0; f++) {
        fxr_scene sf = *sc;
        for (uint32_t i = 0; i < sc->nobjects; i++) {
            objs[i] = sc->objects[i];
            fxr_bake_frame_model(&objs[i].model, &sc->objects[i].model, f, spin);
        }
        sf.objects = objs;
        fxr_target t;
        memset(&t, 0, sizeof t);
        t.band.color = color; t.band.depth = depth; t.band.width = sc->width; t.band.height = rows;
        t.band.stride = sc->width * 2; t.band.format = FXR_FMT_RGB565;
        t.band_ready = on_band; t.user = &s;
        t.scratch = scratch; t.scratch_bytes = (uint32_t)scratch_bytes;
        r = fxr_render(&sf, &t, NULL);
        if (r)
            fprintf(stderr, "frame_crc: frame %d: fxr_render failed (%d)\n", f, r);
    }
    free(color); free(depth); free(scratch); free(objs);
    *crc = s.crc;
    return r;
}

int main(int argc, char **argv)
{
    if (argc < 5) {
        fprintf(stderr, "usage: frame_crc SCRATCH ROWS SPIN LAST [SCENE]\n");
        return 2;
    }
    long scratch = atol(argv[1]);
    int rows = atoi(argv[2]), spin = atoi(argv[3]), last = atoi(argv[4]);
    if (scratch < 0 || rows < 1 || spin < 0 || (spin && 65536 % spin) || last < 0 || last > spin) {
        fprintf(stderr, "frame_crc: bad SCRATCH ROWS SPIN LAST\n");
        return 2;
    }
    uint32_t crc;
    const fxr_scene *sc = &CAT(fxr_scene_, FXR_BAKE_NAME);
    if (render_crc(sc, scratch, rows, spin, last, &crc))
        return 1;
    printf("crc=0x%08x frames=%d\n", crc, last + 1);
#ifdef FXR_BAKE_COMPARE
    if (argc < 6 || (argc == 7 && strcmp(argv[6], "--compact")) || argc > 7) {
        fprintf(stderr, "usage: frame_crc SCRATCH ROWS SPIN LAST SCENE [--compact] (the full build compares with SCENE)\n");
        return 2;
    }
    static fxr_host_scene hs;
    char err[512];
    fxr_bridge_scene b;
    int lr = fxr_host_scene_load(&hs, argv[5], err, sizeof err);
    hs.compact = argc == 7;     /* as fxr-bake --compact baked it */
    if (lr || fxr_bridge_build(&b, &hs, argv[5], err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    uint32_t crc2;
    /* the loaded scene has its own scratch needs: as much as binned mode takes */
    if (render_crc(&b.scene, (long)fxr_render_scratch_bytes(&b.scene, rows), rows, spin, last, &crc2)) {
        fprintf(stderr, "frame_crc: loaded scene failed\n");
        return 1;
    }
    printf("loaded crc=0x%08x\n", crc2);
    fxr_bridge_free(&b);
    fxr_host_scene_free(&hs);
    return crc2 == crc ? 0 : 1;
#else
    return 0;
#endif
}
