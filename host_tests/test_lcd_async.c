/* Two-buffer mode of the linux-lcd port (ports/linux-lcd/lcd_async.c): the
   bands go out from a sender thread while the next band renders into the
   other buffer.  Checked here:
   - the bytes on the bus (every write with its DC level, every line change)
     are exactly those of single-buffer mode, for both panels, several
     rotations, band heights (odd ones with padded rows) and transfer sizes,
     and they decode to the reference frame;
   - the overlap is real: a bus that holds band n's pixel data until the
     renderer, having drawn band n + 1 into the other buffer, asks for band
     n's buffer back (buffer_wait before band n + 2) lets every such band
     through, and each of those waits blocks until the band is sent: band
     n was on the bus while band n + 1 was drawn (a synchronous sender
     would hold the gate until its deadline);
   - a bus error inside the thread reaches the caller, and nothing is sent
     after it. */
#define _POSIX_C_SOURCE 200809L
#include "check.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../ports/linux-lcd/frames.h"
#include "../ports/linux-lcd/lcd_async.h"
#include "../ports/linux-lcd/panel.h"
#include "../ports/linux-lcd/panel_model.h"

/* A bus that logs everything it is asked to do, in order. */
typedef struct {
    uint8_t *log;
    size_t n, cap;
    int oom;
    int fail_at_write, writes;   /* the fail_at_write-th write returns -EIO (< 0: never) */
    int attempts;                /* writes asked for, failed ones included */
    /* gate: band k's pixel data waits until the renderer called buffer_wait
       for band k + 2 (lcd_async.waits reached waits_base + k + 3) */
    lcd_async *gate;
    uint64_t waits_base;         /* lcd_async.waits at the start of the frame */
    int band_seen;               /* bands whose pixel data arrived (RAMWR count) */
    int gated_ok, gated_timeout; /* bands let through by the renderer / by the deadline */
    int last_band;
    int in_pixels;               /* the current band's data has started */
} log_bus;

static void log_bytes(log_bus *b, const uint8_t *p, size_t n)
{
    if (b->oom) return;
    if (b->n + n > b->cap) {
        size_t cap = b->cap ? b->cap * 2 : 1 << 20;
        while (cap < b->n + n) cap *= 2;
        uint8_t *q = realloc(b->log, cap);
        if (!q) { b->oom = 1; return; }
        b->log = q; b->cap = cap;
    }
    memcpy(b->log + b->n, p, n);
    b->n += n;
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

/* On the first data write after a RAMWR (band k = band_seen - 1), in the
   sender thread: wait until the renderer asked for this buffer back.  It
   counts that wait and checks the queue under the same lock, and band k is
   still queued (we are sending it), so that wait is sure to block. */
static void gate_pixels(log_bus *b)
{
    int k = b->band_seen - 1;
    if (k > b->last_band - 2) return;         /* no band k + 2 in this frame */
    uint64_t want = b->waits_base + (uint64_t)k + 3;
    double deadline = now_s() + 5;            /* a deadlock guard, not a measurement */
    lcd_async *a = b->gate;
    pthread_mutex_lock(&a->mu);
    while (a->waits < want && now_s() < deadline) {
        pthread_mutex_unlock(&a->mu);
        struct timespec d = { 0, 100000 };
        nanosleep(&d, NULL);
        pthread_mutex_lock(&a->mu);
    }
    if (a->waits >= want) b->gated_ok++; else b->gated_timeout++;
    pthread_mutex_unlock(&a->mu);
}

static int lb_write(void *c, int dc, const uint8_t *p, size_t n)
{
    log_bus *b = c;
    b->attempts++;
    if (b->fail_at_write >= 0 && b->writes >= b->fail_at_write)
        return -EIO;
    b->writes++;
    if (!dc && n == 1 && p[0] == LCD_RAMWR) { b->band_seen++; b->in_pixels = 0; }
    if (dc && b->gate && b->band_seen > 0 && !b->in_pixels) { b->in_pixels = 1; gate_pixels(b); }
    uint8_t h[5] = { 'W', (uint8_t)dc, (uint8_t)(n >> 16), (uint8_t)(n >> 8), (uint8_t)n };
    log_bytes(b, h, 5);
    log_bytes(b, p, n);
    return 0;
}

static int lb_line(void *c, int line, int v)
{
    uint8_t e[3] = { 'L', (uint8_t)line, (uint8_t)v };
    log_bytes(c, e, 3);
    return 0;
}

static int lb_delay(void *c, uint32_t ms) { (void)c; (void)ms; return 0; }

static void lb_init(log_bus *b, lcd_bus *bus)
{
    memset(b, 0, sizeof *b);
    b->fail_at_write = -1;
    bus->ctx = b;
    bus->write = lb_write;
    bus->set_line = lb_line;
    bus->delay_ms = lb_delay;
}

static void lb_free(log_bus *b)
{
    free(b->log);
    b->log = NULL;
}

/* What fxr-lcd does per band: single-buffer send, or hand-over to the thread. */
typedef struct {
    lcd_panel *p;
    lcd_async *a;               /* NULL: single-buffer */
    log_bus *bus;
    size_t max_write;
    int err;
} run_ctx;

static void run_push(void *u, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    run_ctx *c = u;
    if (c->err) return;
    c->err = c->a ? lcd_async_submit(c->a, y0, rows, band->color, (size_t)band->stride)
                  : lcd_panel_band(c->p, y0, rows, band->color, (size_t)band->stride, c->max_write);
}

static void run_wait(void *u, const void *buf)
{
    run_ctx *c = u;
    lcd_async_wait(c->a, buf);
}

/* Sends `frames` frames of an example (PROBE around each, as fxr-lcd does)
   and returns the bus log through b.  buffers: 1 or 2. */
static int run(log_bus *b, int type, int w, int h, int rot, int example, int frames, int rows,
               size_t max_write, int buffers, int gate, lcd_async *stats)
{
    lcd_bus bus;
    lcd_panel p;
    char err[200];
    lb_init(b, &bus);
    if (lcd_panel_setup(&p, type, w, h, rot, &bus, err, sizeof err) || lcd_panel_init(&p))
        return -1;
    int stride = p.width * 2 + ((rows & 1) ? 6 : 0);      /* odd heights: padded rows */
    uint8_t *c0 = calloc((size_t)rows, (size_t)stride), *c1 = calloc((size_t)rows, (size_t)stride);
    lcd_async a;
    run_ctx c = { &p, buffers == 2 ? &a : NULL, b, max_write, 0 };
    int r = 0;
    if (!c0 || !c1 || (buffers == 2 && lcd_async_start(&a, &p, max_write))) { free(c0); free(c1); return -1; }
    b->gate = gate && buffers == 2 ? &a : NULL;
    b->last_band = (p.height + rows - 1) / rows - 1;
    for (int f = 0; f < frames && !r; f++) {
        fxr_framebuffer fb = { c0, NULL, p.width, rows, stride, 0, FXR_FMT_RGB565_BE };
        b->band_seen = 0;
        if (buffers == 2) b->waits_base = a.waits;   /* the sender is idle: no race */
        lcd_panel_frame_begin(&p);
        if (lcd_example_render2(example, (uint32_t)f, p.width, p.height, &fb, buffers == 2 ? c1 : NULL,
                                buffers == 2 ? run_wait : NULL, run_push, &c) != FXR_OK)
            r = -1;
        if (buffers == 2) {
            int e = lcd_async_drain(&a);
            if (e && !c.err) c.err = e;
        }
        if (c.err) r = c.err;
        lcd_panel_frame_end(&p);
    }
    if (buffers == 2) {
        lcd_async_stop(&a);
        if (stats) *stats = a;
    }
    free(c0); free(c1);
    return b->oom ? -1 : r;
}

FXR_TEST(test_lcd_two_buffer_same_bytes)
{
    static const struct { int type, w, h, rot, example, rows; size_t xfer; } cfg[] = {
        { LCD_ST7789, 240, 240, 0, LCD_EXAMPLE_CUBE, 16, 4096 },
        { LCD_ST7789, 240, 240, 2, LCD_EXAMPLE_PATTERN, 7, 61 },
        { LCD_ST7789, 240, 320, 1, LCD_EXAMPLE_CUBE, 1, 4096 },
        { LCD_ILI9341, 240, 320, 1, LCD_EXAMPLE_PATTERN, 24, 1000 },
        { LCD_ILI9341, 240, 320, 0, LCD_EXAMPLE_CUBE, 320, 1 << 20 },
        { LCD_ILI9341, 240, 320, 3, LCD_EXAMPLE_CUBE, 33, 4096 },
    };
    for (size_t i = 0; i < sizeof cfg / sizeof cfg[0]; i++) {
        static log_bus one, two;
        lcd_async st;
        char name[160];
        snprintf(name, sizeof name, "%s %dx%d rot %d %s, %d-row bands, %zu-byte writes",
                 lcd_panel_type_name(cfg[i].type), cfg[i].w, cfg[i].h, cfg[i].rot,
                 lcd_example_name(cfg[i].example), cfg[i].rows, cfg[i].xfer);
        int r1 = run(&one, cfg[i].type, cfg[i].w, cfg[i].h, cfg[i].rot, cfg[i].example, 3, cfg[i].rows, cfg[i].xfer, 1, 0, NULL);
        int r2 = run(&two, cfg[i].type, cfg[i].w, cfg[i].h, cfg[i].rot, cfg[i].example, 3, cfg[i].rows, cfg[i].xfer, 2, 0, &st);
        FXR_CHECK_EQ_INT(name, r1, 0);
        FXR_CHECK_EQ_INT(name, r2, 0);
        FXR_CHECK_EQ_INT(name, two.n, one.n);                        /* log bytes */
        FXR_CHECK(name, one.n == two.n && memcmp(one.log, two.log, one.n) == 0);
        int h = (cfg[i].rot & 1) ? cfg[i].w : cfg[i].h;
        FXR_CHECK_EQ_INT(name, st.bands, 3 * ((h + cfg[i].rows - 1) / cfg[i].rows));
        FXR_CHECK_EQ_INT(name, st.waits, st.bands);                  /* one wait per band */
        if (one.n != two.n || (one.n && memcmp(one.log, two.log, one.n))) {
            size_t k = 0;
            while (k < one.n && k < two.n && one.log[k] == two.log[k]) k++;
            fxr_check_fail(__FILE__, __LINE__, "%s: bus logs differ from byte %zu of %zu/%zu", name, k, one.n, two.n);
        }
        lb_free(&one);
        lb_free(&two);
    }
}

/* The log of a two-buffer run, decoded by the controller model, is the
   reference frame: the same bytes are also the right bytes. */
FXR_TEST(test_lcd_two_buffer_decodes_to_frame)
{
    static log_bus b;
    static lcd_model m;
    FXR_CHECK_EQ_INT("two-buffer run", run(&b, LCD_ST7789, 240, 240, 0, LCD_EXAMPLE_PATTERN, 1, 13, 4096, 2, 0, NULL), 0);
    lcd_model_init(&m, LCD_ST7789);
    int reset = -1;
    for (size_t k = 0; k < b.n; ) {
        if (b.log[k] == 'L') {
            if (b.log[k + 1] == LCD_LINE_RESET) {
                if (reset == 0 && b.log[k + 2] == 1) lcd_model_hw_reset(&m);
                reset = b.log[k + 2];
                if (reset == 1) lcd_model_frame_start(&m);
            }
            k += 3;
        } else {
            size_t n = ((size_t)b.log[k + 2] << 16) | ((size_t)b.log[k + 3] << 8) | b.log[k + 4];
            lcd_model_feed(&m, b.log[k + 1], b.log + k + 5, n);
            k += 5 + n;
        }
    }
    lcd_model_flush(&m);
    uint8_t *ref = calloc(240 * 240, 2);
    fxr_framebuffer fb = { ref, NULL, 240, 240, 480, 0, FXR_FMT_RGB565_BE };
    FXR_CHECK("reference", ref && lcd_example_render(LCD_EXAMPLE_PATTERN, 0, 240, 240, &fb, NULL, NULL) == FXR_OK);
    long bad = 0;
    for (int i = 0; ref && i < 240 * 240; i++)
        bad += m.mem[(size_t)(i / 240) * LCD_MODEL_DIM + (size_t)(i % 240)] != (uint16_t)((ref[2 * i] << 8) | ref[2 * i + 1]);
    FXR_CHECK_EQ_INT("pixels differing from the reference frame", bad, 0);
    FXR_CHECK_EQ_INT("model protocol errors", m.errors, 0);
    free(ref);
    lb_free(&b);
}

FXR_TEST(test_lcd_two_buffer_overlaps)
{
    static log_bus b;
    lcd_async st;
    /* 240x240, 16-row bands: 15 bands per frame, 13 of them gated (not the last two) */
    FXR_CHECK_EQ_INT("gated two-buffer run", run(&b, LCD_ST7789, 240, 240, 0, LCD_EXAMPLE_CUBE, 2, 16, 4096, 2, 1, &st), 0);
    FXR_CHECK_EQ_INT("bands held on the bus until band n+1 was drawn", b.gated_ok, 2 * 13);
    FXR_CHECK_EQ_INT("bands released by the deadline instead (no overlap)", b.gated_timeout, 0);
    FXR_CHECK_EQ_INT("buffer_wait calls that blocked on a band in flight", st.waits_blocked, 2 * 13);
    lb_free(&b);
}

FXR_TEST(test_lcd_two_buffer_bus_error)
{
    static log_bus b;
    lcd_bus bus;
    lcd_panel p;
    char err[200];
    lb_init(&b, &bus);
    FXR_CHECK_EQ_INT("setup", lcd_panel_setup(&p, LCD_ST7789, 240, 240, 0, &bus, err, sizeof err), 0);
    FXR_CHECK_EQ_INT("init", lcd_panel_init(&p), 0);
    uint8_t *c0 = calloc(16, 480), *c1 = calloc(16, 480);
    lcd_async a;
    FXR_CHECK("buffers and thread", c0 && c1 && lcd_async_start(&a, &p, 4096) == 0);
    if (!c0 || !c1) return;
    b.fail_at_write = b.writes + 9;          /* in the second band (5 writes + 2 of pixels each) */
    int before = b.attempts;
    run_ctx c = { &p, &a, &b, 4096, 0 };
    fxr_framebuffer fb = { c0, NULL, 240, 16, 480, 0, FXR_FMT_RGB565_BE };
    lcd_example_render2(LCD_EXAMPLE_CUBE, 0, 240, 240, &fb, c1, run_wait, run_push, &c);
    int e = lcd_async_drain(&a);
    lcd_async_stop(&a);
    FXR_CHECK_EQ_INT("drain returns the thread's bus error", e, -EIO);
    FXR_CHECK_EQ_INT("a later hand-over returns it too", c.err, -EIO);
    FXR_CHECK_EQ_INT("writes attempted: up to the failing one, none after", b.attempts - before, 10);
    free(c0); free(c1);
    lb_free(&b);
}
