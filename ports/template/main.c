/* ports/template: a complete firmware loop drawing a baked scene
 * (tools/fxr-bake) on an SPI panel through the display sink, two band
 * buffers, DMA overlapped with rendering.  Build with
 * -DTEMPLATE_SCENE=NAME (the baked fxr_scene_NAME), panel size
 * TEMPLATE_W x TEMPLATE_H (the scene's size).
 */
#include "fxr/render.h"
#include "board.h"
#include "lcd_sink.h"

#ifndef TEMPLATE_SCENE
#error "build with -DTEMPLATE_SCENE=NAME (fxr-bake's fxr_scene_NAME)"
#endif
#ifndef TEMPLATE_W
#define TEMPLATE_W 240
#endif
#ifndef TEMPLATE_H
#define TEMPLATE_H 240
#endif
/** Rows per band (two colour buffers of this many rows, one depth band). */
#ifndef TEMPLATE_ROWS
#define TEMPLATE_ROWS 16
#endif
/** Frames to draw; 0: forever. */
#ifndef TEMPLATE_FRAMES
#define TEMPLATE_FRAMES 0
#endif
/** Vertex scratch, bytes (any size works: fxr_render_scratch_size()). */
#ifndef TEMPLATE_SCRATCH
#define TEMPLATE_SCRATCH 4096
#endif

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, TEMPLATE_SCENE);

static uint16_t color[2][TEMPLATE_W * TEMPLATE_ROWS];   /* RGB565_BE, the panel's byte order */
static uint16_t depth[TEMPLATE_W * TEMPLATE_ROWS];
static uint32_t scratch[TEMPLATE_SCRATCH / 4];
static lcd_sink display;

int main(void)
{
    if (board_init() || lcd_sink_init(&display, LCD_ST7789, TEMPLATE_W, TEMPLATE_H, 0))
        return 1;
#if TEMPLATE_FRAMES > 0
    for (uint32_t frame = 0; frame < TEMPLATE_FRAMES; frame++) {
#else
    for (;;) {
#endif
        fxr_target t;
        t.band.color = color[0];
        t.band.depth = depth;
        t.band.width = TEMPLATE_W;
        t.band.height = TEMPLATE_ROWS;
        t.band.stride = TEMPLATE_W * 2;
        t.band.y0 = 0;
        t.band.format = FXR_FMT_RGB565_BE;
        t.band_ready = lcd_sink_band;
        t.user = &display;
        t.scratch = scratch;
        t.scratch_bytes = sizeof scratch;
        t.color2 = color[1];                 /* band n + 1 renders while band n is sent */
        t.buffer_wait = lcd_sink_wait;
        if (fxr_render(&CAT(fxr_scene_, TEMPLATE_SCENE), &t, 0) != FXR_OK)
            return 2;
        if (lcd_sink_flush(&display))        /* the last band's DMA, and any bus error */
            return 3;
    }
    return 0;
}
