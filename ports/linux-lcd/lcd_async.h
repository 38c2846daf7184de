/* fxr linux-lcd: two-buffer band transfer from a second thread.
 *
 * fxr_render()'s two-buffer mode (fxr_target.color2, buffer_wait; see
 * core/include/fxr/render.h) lets the port send band n while the core
 * renders band n + 1.  Here the "DMA" is a sender thread that owns the
 * panel's bus while a frame is drawn:
 *   - the band callback hands a finished band over (lcd_async_submit) and
 *     returns at once; the thread sends it with lcd_panel_band(), bands in
 *     the order they were handed over, so the bytes on the bus are those of
 *     single-buffer mode;
 *   - the core's buffer_wait (lcd_async_wait) blocks until no queued or
 *     in-flight transfer still reads that buffer;
 *   - lcd_async_drain waits for every transfer (frame end: before PROBE goes
 *     low, and before the buffers are touched or freed).
 * Between lcd_async_start and lcd_async_stop the caller must not use the
 * panel's bus itself except after a drain.  POSIX threads; no allocation.
 */
#ifndef FXR_LCD_ASYNC_H
#define FXR_LCD_ASYNC_H

#include <pthread.h>
#include <stddef.h>
#include <stdint.h>

#include "panel.h"

typedef struct {
    const uint8_t *pixels;     /* RGB565_BE rows */
    int y0, rows;
    size_t stride;
} lcd_async_band;

typedef struct {
    lcd_panel *panel;
    size_t max_write;
    pthread_t thread;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    lcd_async_band q[2];       /* q[0] is being sent when n > 0 (two buffers: two at most) */
    int n;
    int err;                   /* first bus error (negative errno); later bands are dropped */
    int stop, started;
    uint64_t bands;            /* handed over */
    uint64_t waits, waits_blocked;  /* buffer_wait calls, and those that found the buffer in flight */
} lcd_async;

/* Starts the sender thread.  Returns 0 or a positive pthread error. */
int lcd_async_start(lcd_async *a, lcd_panel *p, size_t max_write);
/* Queues rows [y0, y0 + rows) read from pixels (stride bytes per row);
   blocks while two bands are queued.  Returns the first error so far. */
int lcd_async_submit(lcd_async *a, int y0, int rows, const void *pixels, size_t stride);
/* Returns once no queued or in-flight transfer reads buffer `buf` (any
   address inside [buf, buf + its rows)): fxr_buffer_wait_fn's contract. */
void lcd_async_wait(lcd_async *a, const void *buf);
/* Waits for every transfer; returns the first bus error (0 if none). */
int lcd_async_drain(lcd_async *a);
/* Drains, then ends the thread. */
void lcd_async_stop(lcd_async *a);

/* fxr_buffer_wait_fn for fxr_target.buffer_wait with user = the lcd_async. */
void lcd_async_buffer_wait(void *user, const void *color);

#endif /* FXR_LCD_ASYNC_H */
