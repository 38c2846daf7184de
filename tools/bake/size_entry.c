/* The smallest firmware that renders one baked scene: what the size report
   (scripts/bake-sizes --doc) links, with --gc-sections only what the scene
   reaches stays.  FXR_SIZE_SCRATCH bytes of vertex scratch and bands of
   FXR_SIZE_ROWS rows of the scene's width, RGB565 + depth: the sizes
   fxr-bake --scratch/--rows was told, so its memory modes are the ones
   this build can take. */
#include "fxr/render.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, FXR_BAKE_NAME);

#ifndef FXR_SIZE_W
#define FXR_SIZE_W 320
#endif
#ifndef FXR_SIZE_ROWS
#define FXR_SIZE_ROWS 16
#endif
#ifndef FXR_SIZE_SCRATCH
#define FXR_SIZE_SCRATCH 4096
#endif
uint16_t fxr_size_color[FXR_SIZE_W * FXR_SIZE_ROWS], fxr_size_depth[FXR_SIZE_W * FXR_SIZE_ROWS];
uint32_t fxr_size_scratch[FXR_SIZE_SCRATCH / 4];

int fxr_size_render(const fxr_scene *sc, fxr_band_fn band_ready, void *user);
int fxr_size_render(const fxr_scene *sc, fxr_band_fn band_ready, void *user)
{
    fxr_target t;
    t.band.color = fxr_size_color; t.band.depth = fxr_size_depth; t.band.width = sc->width;
    t.band.height = FXR_SIZE_ROWS; t.band.stride = sc->width * 2; t.band.y0 = 0; t.band.format = FXR_FMT_RGB565;
    t.band_ready = band_ready; t.user = user;
    t.scratch = fxr_size_scratch; t.scratch_bytes = sizeof fxr_size_scratch;
    t.color2 = 0; t.buffer_wait = 0;
    if (sc->width > FXR_SIZE_W)
        return FXR_ERR_ARG;
    return fxr_render(sc, &t, 0);
}

void fxr_size_entry(void);
void fxr_size_entry(void)
{
    (void)fxr_size_render(&CAT(fxr_scene_, FXR_BAKE_NAME), 0, 0);
}
