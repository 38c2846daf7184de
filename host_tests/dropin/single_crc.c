/* A program that uses fxr through build/fxr_single.h only (no core/include,
 * no core/src on its include path): renders a baked scene in 16-row RGB565
 * bands and prints the CRC-32 (zlib's) of the frame's rows, as
 * tools/bake/frame_crc.c does with the normal build, so
 * host_tests/dropin/amalgamate-test can compare the two lines.  The
 * definitions come from single_impl.c; the scene is fxr-bake's C with its
 * include pointed at fxr_single.h.  Build: -DSCENE=NAME. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fxr_single.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, SCENE);
extern const uint32_t CAT(CAT(fxr_scene_, SCENE), _sum_verts);

#define ROWS 16

static uint32_t crc32_update(uint32_t crc, const uint8_t *p, size_t n)
{
    crc = ~crc;
    while (n--) {
        crc ^= *p++;
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    uint32_t *crc = user;
    (void)y0;
    for (int32_t r = 0; r < rows; r++)
        *crc = crc32_update(*crc, (const uint8_t *)fb->color + (size_t)r * (size_t)fb->stride, (size_t)fb->width * 2);
}

int main(void)
{
    const fxr_scene *sc = &CAT(fxr_scene_, SCENE);
    uint32_t crc = 0, sb = fxr_render_scratch_size(CAT(CAT(fxr_scene_, SCENE), _sum_verts));
    uint16_t *color = malloc((size_t)sc->width * ROWS * 2), *depth = malloc((size_t)sc->width * ROWS * 2);
    void *scratch = malloc(sb ? sb : 1);
    fxr_target t;
    if (crc32_update(0, (const uint8_t *)"123456789", 9) != 0xCBF43926u || !color || !depth || !scratch) {
        fprintf(stderr, "single_crc: CRC self-test or allocation failed\n");
        return 1;
    }
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = sc->width; t.band.height = ROWS;
    t.band.stride = sc->width * 2; t.band.format = FXR_FMT_RGB565;
    t.band_ready = on_band; t.user = &crc;
    t.scratch = scratch; t.scratch_bytes = sb;
    int r = fxr_render(sc, &t, NULL);
    free(color); free(depth); free(scratch);
    if (r) {
        fprintf(stderr, "single_crc: fxr_render failed (%d)\n", r);
        return 1;
    }
    printf("crc=0x%08x\n", crc);
    return 0;
}
