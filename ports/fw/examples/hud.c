/* Example "hud": a 2D overlay in an 8-bit intensity (L8) band with no
 * depth buffer - the cheapest band a firmware can have.  A rotating,
 * pulsing square of dots and a sine-wave trace, placed by the core's
 * integer 2D transforms (fxr_affine2d_identity/scale/rotate/translate/
 * apply) and fxr_sin.  It also exercises the per-example build options:
 * ports/fw/build.mk gives it FXR_FW_MAX_WIDTH=160, FXR_FW_MAX_BPP=1 and no
 * depth band (FW_EXAMPLE_DEFS_hud).
 */
#include "../example.h"
#include "fxr/transform.h"

#define HUD_W 160
#define HUD_H 120
#define HUD_SIDE_DOTS 24        /* dots per side of the square */
#define HUD_WAVE_DOTS 160       /* one per column */

static int32_t hud_sq_x[4 * HUD_SIDE_DOTS], hud_sq_y[4 * HUD_SIDE_DOTS];
static int32_t hud_wave_y[HUD_WAVE_DOTS];

static void hud_frame(uint32_t frame)
{
    fxr_affine2d m;
    /* Square of half-side 40 px: scale pulses 0.75..1.25 with the frame, it
       turns 1/50 turn per frame about its centre at (80, 56). */
    fxr_q16 pulse = FXR_Q16_ONE + (fxr_sin((fxr_angle)(frame * 4096u)) >> 2);   /* Q16.16 */
    fxr_affine2d_identity(&m);
    fxr_affine2d_scale(&m, pulse, pulse);
    fxr_affine2d_rotate(&m, (fxr_angle)(frame * (FXR_ANGLE_TURN / 50)));
    fxr_affine2d_translate(&m, FXR_Q16_INT(80), FXR_Q16_INT(56));
    int n = 0;
    for (int side = 0; side < 4; side++) {
        for (int k = 0; k < HUD_SIDE_DOTS; k++) {
            int32_t t = -40 + (80 * k) / HUD_SIDE_DOTS;   /* pixels along the side */
            int32_t x = side == 0 ? t : side == 1 ? 40 : side == 2 ? -t : -40;
            int32_t y = side == 0 ? -40 : side == 1 ? t : side == 2 ? 40 : -t;
            fxr_affine2d_apply(&m, x, y, &hud_sq_x[n], &hud_sq_y[n]);
            n++;
        }
    }
    /* Trace: y = 104 + 12 sin(2 pi (x / 80 + frame / 16)), rounded. */
    for (int32_t x = 0; x < HUD_WAVE_DOTS; x++) {
        fxr_angle a = (fxr_angle)((uint32_t)x * (FXR_ANGLE_TURN / 80) + frame * (FXR_ANGLE_TURN / 16));
        hud_wave_y[x] = 104 + fxr_q16_round(fxr_sin(a) * 12);
    }
}

static uint32_t hud_put(const fxr_framebuffer *fb, int32_t y0, int32_t rows, int32_t x, int32_t y, uint8_t v)
{
    if (x < 0 || x >= HUD_W || y < y0 || y >= y0 + rows) return 0;
    ((uint8_t *)fb->color)[(uint32_t)(y - y0) * (uint32_t)fb->stride + (uint32_t)x] = v;
    return 1;
}

static int hud_render(fxr_band_sink *sink)
{
    fxr_framebuffer *fb = &sink->band;
    if (fb->color == 0 || fb->width != HUD_W || fb->height < 1 || fb->stride < HUD_W ||
        fb->format != FXR_FMT_L8)
        return FXR_ERR_ARG;
    hud_frame(sink->frame);
    void *color0 = fb->color;
    uint32_t n = 0;
    for (int32_t y0 = 0; y0 < HUD_H; y0 += fb->height, n++) {
        int32_t rows = HUD_H - y0 < fb->height ? HUD_H - y0 : fb->height;
        fb->color = fxr_fw_band_buffer(sink, color0, n);
        uint32_t written = 0;
        fb->y0 = y0;
        /* Grid every 20 px on black; counters, not x % 20, so M0 and RV32I
           do not pay a divide call per pixel. */
        int32_t gy = (y0 % 20);
        for (int32_t r = 0; r < rows; r++) {
            uint8_t *row = (uint8_t *)fb->color + (uint32_t)r * (uint32_t)fb->stride;
            int32_t gx = 0;
            for (int32_t x = 0; x < HUD_W; x++) {
                row[x] = (gy == 0 || gx == 0) ? 40 : 0;
                if (++gx == 20) gx = 0;
            }
            if (++gy == 20) gy = 0;
        }
        for (int i = 0; i < 4 * HUD_SIDE_DOTS; i++)
            written += hud_put(fb, y0, rows, hud_sq_x[i], hud_sq_y[i], 255);
        for (int32_t x = 0; x < HUD_WAVE_DOTS; x++)
            written += hud_put(fb, y0, rows, x, hud_wave_y[x], 180);
        sink->pixels += written;
        sink->band_ready(sink->user, y0, rows, fb);
    }
    fb->color = color0;
    return 0;
}

const fxr_example fxr_example_hud = {
    "hud", HUD_W, HUD_H, FXR_FMT_L8, 0, 0, hud_render
};
