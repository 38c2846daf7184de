/* The smallest firmware that renders one baked scene: what the Cortex-M4
   size report links (with --gc-sections only what the scene reaches stays). */
#include "fxr/render.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, FXR_BAKE_NAME);

#define W 320
#define ROWS 16
static uint16_t color[W * ROWS], depth[W * ROWS];
static uint8_t scratch[4096];

void fxr_size_entry(void);
void fxr_size_entry(void)
{
    fxr_target t;
    t.band.color = color; t.band.depth = depth; t.band.width = W; t.band.height = ROWS;
    t.band.stride = W * 2; t.band.y0 = 0; t.band.format = FXR_FMT_RGB565;
    t.band_ready = 0; t.user = 0;
    t.scratch = scratch; t.scratch_bytes = sizeof scratch;
    t.color2 = 0; t.buffer_wait = 0;
    (void)fxr_render(&CAT(fxr_scene_, FXR_BAKE_NAME), &t, 0);
}
