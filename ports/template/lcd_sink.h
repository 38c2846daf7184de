/* ports/template: the smallest complete display sink for an SPI panel
 * (ST7789 / ILI9341) on a bare-metal MCU, for fxr_render()'s bands.
 *
 * It reuses the Linux LCD port's protocol layer unchanged
 * (ports/linux-lcd/panel.c: init sequence, MADCTL rotation,
 * CASET/RASET/RAMWR window, RGB565 big-endian pixels), over the board's SPI
 * and pins (board.h).  Per band: wait for the previous band's DMA, set the
 * window (blocking, 11 bytes), then start the DMA of the band's pixels and
 * return, so the core renders the next band into its other buffer meanwhile
 * (fxr_target.color2); the core calls lcd_sink_wait before it draws into a
 * buffer again, which waits (board_idle) until the DMA-complete interrupt
 * has called lcd_sink_dma_done for that buffer.
 *
 *   static lcd_sink display;
 *   lcd_sink_init(&display, LCD_ST7789, 240, 240, 0);
 *   fxr_target t = { ... band.format = FXR_FMT_RGB565_BE ...,
 *                    .band_ready = lcd_sink_band, .user = &display,
 *                    .color2 = second_buffer, .buffer_wait = lcd_sink_wait };
 *   fxr_render(&scene, &t, NULL);
 *   lcd_sink_flush(&display);          (before touching the buffers)
 *
 * One display per program (the interrupt handler has no argument).  No libc,
 * no heap, no float.
 */
#ifndef FXR_TEMPLATE_LCD_SINK_H
#define FXR_TEMPLATE_LCD_SINK_H

#include "fxr/render.h"
#include "panel.h"      /* ports/linux-lcd/panel.h */

typedef struct {
    lcd_panel panel;
    lcd_bus bus;
    int dc;                         /* DC level driven now (-1: unknown) */
    const void *volatile dma_buf;   /* colour buffer the DMA reads, NULL when idle */
    int err;                        /* first error (negative), 0 if none */
    uint32_t bands, dma_waits;      /* statistics: bands sent, waits that had to idle */
} lcd_sink;

/* Reset pulse, init sequence, backlight on.  type LCD_ST7789 or
   LCD_ILI9341, portrait size (240x240, 240x320), rotation 0..3.
   Returns 0, or -1 (bad size/rotation) or the bus error. */
int lcd_sink_init(lcd_sink *s, int type, int native_w, int native_h, int rotation);
/* fxr_band_fn: sends rows [y0, y0 + rows) of band (FXR_FMT_RGB565_BE,
   the panel's full width).  Errors are kept in s->err. */
void lcd_sink_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band);
/* fxr_buffer_wait_fn: returns once no DMA reads `color`. */
void lcd_sink_wait(void *user, const void *color);
/* Waits for the transfer in flight (end of frame).  Returns s->err. */
int lcd_sink_flush(lcd_sink *s);
/* Call from the DMA-complete interrupt handler. */
void lcd_sink_dma_done(void);

#endif /* FXR_TEMPLATE_LCD_SINK_H */
