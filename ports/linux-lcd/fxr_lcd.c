/* fxr-lcd: renders frames band by band and pushes them to an ST7789 or
   ILI9341 SPI panel through spidev, driving DC/RESET/BL/PROBE with libgpiod.
   Run with --help for the options; docs/linux-lcd.md for wiring. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bridge_build.h"
#include "frames.h"
#include "lcd_async.h"
#include "lcd_gpio.h"
#include "panel.h"
#include "panel_model.h"
#include "scene.h"
#include "spidev.h"

typedef struct {
    const char *spi_path, *chip_name, *dc, *reset, *bl, *probe, *consumer;
    int panel_type, native_w, native_h, rotation;
    int x_off, y_off, have_offset;
    uint32_t speed_hz;
    int spi_mode;
    size_t xfer;
    int band_rows;
    int buffers;               /* 1: send each band before rendering the next; 2: two band
                                  buffers, a sender thread sends band n while n + 1 renders */
    long frames;               /* 0 = until SIGINT/SIGTERM */
    int example;               /* LCD_EXAMPLE_*, -1 = scene file */
    const char *scene;
    int print_crc, dry_run;
} options;

/* A scene file as a frame source: parsed (ports/hosted/scene.h), bridged to
   a fixed-point fxr_scene (bridge_build.h) and drawn by fxr_render(). */
typedef struct {
    fxr_host_scene *hs;        /* heap: the struct is ~300 KB */
    fxr_bridge_scene b;
    int built;
    uint16_t *depth;           /* one band of depth, or NULL (scene without depth test) */
    void *scratch;
    uint32_t scratch_bytes;
} scene_source;

typedef struct {
    lcd_spi spi;
    lcd_gpio_chip *chip;
    lcd_gpio_line *line[4];    /* DC, RESET, BL, PROBE */
    int dc_state;              /* level the DC line drives now, -1 unknown */
    int dry_run;
    lcd_panel panel;
    int err;                   /* first error inside a band callback */
    uint32_t crc;              /* CRC-32 of the frame so far (RGB565_BE rows) */
    size_t row_bytes;
    scene_source scene;        /* used when a SCENE file is given */
    int buffers;               /* 1 or 2 (options.buffers) */
    void *pixels2;             /* the second band buffer (buffers == 2) */
    lcd_async async;           /* the sender thread (buffers == 2) */
} lcd_ctx;

enum { L_DC = 0, L_RESET = 1, L_BL = 2, L_PROBE = 3 };



static volatile sig_atomic_t stop_requested;
static void on_signal(int sig) { (void)sig; stop_requested = 1; }

/* ---- the lcd_bus over spidev + libgpiod -------------------------------- */

static int bus_write(void *c, int dc, const uint8_t *b, size_t n)
{
    lcd_ctx *x = c;
    int r;
    if (x->dry_run)
        return 0;
    if (dc != x->dc_state) {   /* DC settles before the first clock of the transfer */
        if ((r = lcd_gpio_set(x->line[L_DC], dc)))
            return r;
        x->dc_state = dc;
    }
    return lcd_spi_write(&x->spi, b, n);
}

static int bus_set_line(void *c, int line, int value)
{
    lcd_ctx *x = c;
    lcd_gpio_line *l = line == LCD_LINE_RESET ? x->line[L_RESET]
                     : line == LCD_LINE_BL ? x->line[L_BL] : x->line[L_PROBE];
    if (x->dry_run || !l)
        return 0;   /* PROBE is optional */
    return lcd_gpio_set(l, value);
}

static int bus_delay_ms(void *c, uint32_t ms)
{
    lcd_ctx *x = c;
    struct timespec t, rem;
    if (x->dry_run)
        return 0;
    t.tv_sec = ms / 1000;
    t.tv_nsec = (long)(ms % 1000) * 1000000L;
    while (nanosleep(&t, &rem) < 0) {   /* at least ms, also when a signal arrives */
        if (errno != EINTR)
            return -errno;
        t = rem;
    }
    return 0;
}

/* The band callback (fxr_band_fn) that fxr_render() and the examples call.
   One buffer: the band is sent before it returns.  Two buffers: it is
   handed to the sender thread (lcd_async.h) and the core renders the next
   band into the other buffer meanwhile. */
static void push_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    lcd_ctx *x = user;
    for (int32_t i = 0; i < rows; i++)
        x->crc = lcd_crc32(x->crc, (const uint8_t *)band->color + (size_t)i * (size_t)band->stride, x->row_bytes);
    if (x->err)
        return;
    if (x->buffers == 2)
        x->err = lcd_async_submit(&x->async, y0, rows, band->color, (size_t)band->stride);
    else
        x->err = lcd_panel_band(&x->panel, y0, rows, band->color, (size_t)band->stride,
                                x->dry_run ? (size_t)-1 : x->spi.xfer);
}

/* fxr_buffer_wait_fn: returns once the sender thread no longer reads buf. */
static void wait_band(void *user, const void *buf)
{
    lcd_ctx *x = user;
    if (x->buffers == 2)
        lcd_async_wait(&x->async, buf);
}

static void scene_close(scene_source *ss)
{
    if (ss->built) fxr_bridge_free(&ss->b);
    if (ss->hs) { fxr_host_scene_free(ss->hs); free(ss->hs); }
    free(ss->depth);
    free(ss->scratch);
    memset(ss, 0, sizeof *ss);
}

/* Loads and bridges the scene; its size must be the panel's (rotated) size.
   Returns 0, 2 for a bad scene or size (message in err), 1 out of memory. */
static int scene_open(scene_source *ss, const char *path, const lcd_panel *p, int band_rows,
                      char *err, size_t errlen)
{
    int r;
    memset(ss, 0, sizeof *ss);
    if (!(ss->hs = calloc(1, sizeof *ss->hs))) { snprintf(err, errlen, "out of memory"); return 1; }
    if ((r = fxr_host_scene_load(ss->hs, path, err, errlen))) {
        free(ss->hs);
        ss->hs = NULL;
        return r == 2 ? 2 : 1;
    }
    if (ss->hs->width != p->width || ss->hs->height != p->height) {
        snprintf(err, errlen, "wrong panel size: %s is %dx%d, the %s panel shows %dx%d at rotation %d "
                 "(change the scene's size line, or --size/--rotate)", path, ss->hs->width, ss->hs->height,
                 lcd_panel_type_name(p->type), p->width, p->height, p->rotation);
        scene_close(ss);
        return 2;
    }
    if ((r = fxr_bridge_build(&ss->b, ss->hs, path, err, errlen))) {
        scene_close(ss);
        return r == 2 ? 2 : 1;
    }
    ss->built = 1;
    /* Vertex scratch for every vertex of the scene: each vertex is
       transformed once per frame instead of once per band. */
    ss->scratch_bytes = fxr_render_scratch_size(ss->b.sum_verts);
    ss->scratch = malloc(ss->scratch_bytes ? ss->scratch_bytes : 1);
    if (ss->b.scene.depth_test)
        ss->depth = calloc((size_t)band_rows * (size_t)p->width, sizeof *ss->depth);
    if (!ss->scratch || (ss->b.scene.depth_test && !ss->depth)) {
        scene_close(ss);
        snprintf(err, errlen, "out of memory for the scene's buffers");
        return 1;
    }
    return 0;
}

/* One frame from the frame source into the panel, band by band: the
   example, or fxr_render() of the scene, both calling push_band.  With two
   buffers every transfer has ended when it returns (frame end). */
static int render_frame1(lcd_ctx *x, scene_source *ss, int example, uint32_t frame, fxr_framebuffer *band)
{
    void *color2 = x->buffers == 2 ? x->pixels2 : NULL;
    if (ss->built) {
        fxr_target t;
        fxr_stats st;
        memset(&t, 0, sizeof t);
        t.band.color = band->color;
        t.band.depth = ss->depth;
        t.band.width = band->width;
        t.band.height = band->height;
        t.band.stride = band->stride;
        t.band.format = band->format;
        t.band_ready = push_band;
        t.user = x;
        t.scratch = ss->scratch;
        t.scratch_bytes = ss->scratch_bytes;
        t.color2 = color2;
        t.buffer_wait = color2 ? wait_band : NULL;
        int r = fxr_render(&ss->b.scene, &t, &st);
        if (r != FXR_OK) {
            fprintf(stderr, "fxr-lcd: fxr_render failed (%d)\n", r);
            return -EINVAL;
        }
        return x->err;
    }
    if (lcd_example_render2(example, frame, x->panel.width, x->panel.height, band, color2,
                            color2 ? wait_band : NULL, push_band, x) != FXR_OK) {
        fprintf(stderr, "fxr-lcd: frame source rejected the %dx%d band\n", band->width, band->height);
        return -EINVAL;
    }
    return x->err;
}

static int render_frame(lcd_ctx *x, scene_source *ss, int example, uint32_t frame, fxr_framebuffer *band)
{
    int r = render_frame1(x, ss, example, frame, band);
    if (x->buffers == 2) {            /* the last bands may still be in flight */
        int e = lcd_async_drain(&x->async);
        if (e && !x->err) x->err = e;
        if (!r) r = x->err;
    }
    return r;
}

/* ---- command line ------------------------------------------------------ */

static void usage(FILE *f)
{
    fprintf(f,
        "usage: fxr-lcd --spi /dev/spidev0.0 --chip gpiochip0 --dc 24 --reset 25 --bl 18 [--probe 23]\n"
        "               [--panel st7789|ili9341] [--size 240x240] [--rotate 0..3] [--offset X,Y]\n"
        "               [--speed 32000000] [--mode 0..3] [--xfer 4096] [--band 16] [--buffers 1|2] [--frames N] [--crc]\n"
        "               [--consumer fxr-lcd]\n"
        "               SCENE | --example pattern|cube\n"
        "       fxr-lcd --dry-run [--panel ...] [--size ...] [--frames N] [--crc] SCENE | --example NAME   (no devices)\n"
        "  lines: an offset on the chip or a line name; --chip: name, path, label or number\n"
        "  --size: the panel's portrait size (st7789: 240x240, 240x320; ili9341: 240x320)\n"
        "  --offset: where the glass sits in the controller memory (default per rotation)\n"
        "  --mode: SPI mode (modules without a CS pin usually need 3); --xfer: bytes per transfer\n"
        "  --buffers 2 (default): two band buffers, band n is sent from a second thread while band n+1\n"
        "    renders; 1: each band is sent before the next is drawn (same bytes on the bus)\n"
        "  --frames 0 runs until SIGINT/SIGTERM; --crc prints each frame's CRC-32 (RGB565_BE rows)\n");
}

static int parse_long(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_args(int argc, char **argv, options *o)
{
    long v;
    memset(o, 0, sizeof *o);
    o->spi_path = "/dev/spidev0.0";
    o->chip_name = "gpiochip0";
    o->consumer = "fxr-lcd";
    o->panel_type = LCD_ST7789;
    o->native_w = 240; o->native_h = 240;
    o->speed_hz = 32000000;
    o->xfer = 4096;
    o->band_rows = 16;
    o->buffers = 2;
    o->frames = 100;
    o->example = -1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *val = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED_VAL() do { if (!val) { fprintf(stderr, "fxr-lcd: %s needs a value\n", a); return -1; } i++; } while (0)
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); exit(0); }
        else if (!strcmp(a, "--spi")) { NEED_VAL(); o->spi_path = val; }
        else if (!strcmp(a, "--chip")) { NEED_VAL(); o->chip_name = val; }
        else if (!strcmp(a, "--dc")) { NEED_VAL(); o->dc = val; }
        else if (!strcmp(a, "--reset")) { NEED_VAL(); o->reset = val; }
        else if (!strcmp(a, "--bl")) { NEED_VAL(); o->bl = val; }
        else if (!strcmp(a, "--probe")) { NEED_VAL(); o->probe = val; }
        else if (!strcmp(a, "--consumer")) { NEED_VAL(); o->consumer = val; }
        else if (!strcmp(a, "--panel")) {
            NEED_VAL();
            if ((o->panel_type = lcd_panel_type_from_name(val)) < 0) {
                fprintf(stderr, "fxr-lcd: unknown panel '%s' (st7789 or ili9341)\n", val);
                return -1;
            }
        } else if (!strcmp(a, "--size")) {
            int w, h;
            char c;
            NEED_VAL();
            if (sscanf(val, "%dx%d%c", &w, &h, &c) != 2 || w <= 0 || h <= 0) {
                fprintf(stderr, "fxr-lcd: --size '%s': expected WIDTHxHEIGHT, e.g. 240x240\n", val);
                return -1;
            }
            o->native_w = w; o->native_h = h;
        } else if (!strcmp(a, "--offset")) {
            int xo, yo;
            char c;
            NEED_VAL();
            if (sscanf(val, "%d,%d%c", &xo, &yo, &c) != 2) {
                fprintf(stderr, "fxr-lcd: --offset '%s': expected X,Y (GRAM columns, rows)\n", val);
                return -1;
            }
            o->x_off = xo; o->y_off = yo; o->have_offset = 1;
        } else if (!strcmp(a, "--rotate")) {
            NEED_VAL();
            if (parse_long(val, 0, 3, &v)) { fprintf(stderr, "fxr-lcd: --rotate '%s': 0..3\n", val); return -1; }
            o->rotation = (int)v;
        } else if (!strcmp(a, "--speed")) {
            NEED_VAL();
            if (parse_long(val, 1000, 125000000, &v)) {
                fprintf(stderr, "fxr-lcd: --speed '%s': 1000..125000000 Hz\n", val);
                return -1;
            }
            o->speed_hz = (uint32_t)v;
        } else if (!strcmp(a, "--mode")) {
            NEED_VAL();
            if (parse_long(val, 0, 3, &v)) { fprintf(stderr, "fxr-lcd: --mode '%s': SPI mode 0..3\n", val); return -1; }
            o->spi_mode = (int)v;
        } else if (!strcmp(a, "--xfer")) {
            NEED_VAL();
            if (parse_long(val, 1, 1 << 22, &v)) { fprintf(stderr, "fxr-lcd: --xfer '%s': 1..4194304 bytes\n", val); return -1; }
            o->xfer = (size_t)v;
        } else if (!strcmp(a, "--band")) {
            NEED_VAL();
            if (parse_long(val, 1, 320, &v)) { fprintf(stderr, "fxr-lcd: --band '%s': 1..320 rows\n", val); return -1; }
            o->band_rows = (int)v;
        } else if (!strcmp(a, "--buffers")) {
            NEED_VAL();
            if (parse_long(val, 1, 2, &v)) { fprintf(stderr, "fxr-lcd: --buffers '%s': 1 or 2 band buffers\n", val); return -1; }
            o->buffers = (int)v;
        } else if (!strcmp(a, "--frames")) {
            NEED_VAL();
            if (parse_long(val, 0, 1000000000L, &v)) { fprintf(stderr, "fxr-lcd: --frames '%s': 0..1e9\n", val); return -1; }
            o->frames = v;
        } else if (!strcmp(a, "--example")) {
            NEED_VAL();
            if ((o->example = lcd_example_find(val)) < 0) {
                fprintf(stderr, "fxr-lcd: unknown example '%s' (pattern or cube)\n", val);
                return -1;
            }
        } else if (!strcmp(a, "--crc")) o->print_crc = 1;
        else if (!strcmp(a, "--dry-run")) o->dry_run = 1;
        else if (a[0] == '-' && a[1]) { fprintf(stderr, "fxr-lcd: unknown option '%s' (--help)\n", a); return -1; }
        else if (o->scene) { fprintf(stderr, "fxr-lcd: more than one scene ('%s', '%s')\n", o->scene, a); return -1; }
        else o->scene = a;
#undef NEED_VAL
    }
    if (o->scene && o->example >= 0) {
        fprintf(stderr, "fxr-lcd: give a SCENE or --example, not both\n");
        return -1;
    }
    if (!o->scene && o->example < 0) {
        fprintf(stderr, "fxr-lcd: nothing to show: give a SCENE file or --example pattern|cube\n");
        return -1;
    }
    if (!o->dry_run && (!o->dc || !o->reset || !o->bl)) {
        fprintf(stderr, "fxr-lcd: --dc, --reset and --bl are required (line offsets or names)\n");
        return -1;
    }
    return 0;
}

/* ---- main -------------------------------------------------------------- */

static void cleanup(lcd_ctx *x)
{
    lcd_async_stop(&x->async);
    free(x->pixels2);
    x->pixels2 = NULL;
    scene_close(&x->scene);
    for (int i = 0; i < 4; i++)
        lcd_gpio_release(x->line[i]);
    lcd_gpio_close(x->chip);
    lcd_spi_close(&x->spi);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

int main(int argc, char **argv)
{
    options o;
    lcd_ctx x;
    lcd_bus bus;
    fxr_framebuffer band;
    uint8_t *pixels;
    char err[256];
    int r;
    long done = 0;
    double t0, t1;
    uint64_t bytes0, xfers0;

    if (parse_args(argc, argv, &o)) {
        usage(stderr);
        return 2;
    }
    memset(&x, 0, sizeof x);
    x.spi.fd = -1;
    x.dc_state = -1;
    x.dry_run = o.dry_run;
    x.buffers = o.buffers;
    bus.ctx = &x;
    bus.write = bus_write;
    bus.set_line = bus_set_line;
    bus.delay_ms = bus_delay_ms;
    if (lcd_panel_setup(&x.panel, o.panel_type, o.native_w, o.native_h, o.rotation, &bus, err, sizeof err)) {
        fprintf(stderr, "fxr-lcd: wrong panel size: %s\n", err);
        return 2;
    }
    if (o.have_offset && lcd_panel_set_offset(&x.panel, o.x_off, o.y_off, err, sizeof err)) {
        fprintf(stderr, "fxr-lcd: wrong panel size: %s\n", err);
        return 2;
    }
    /* The scene is loaded before any device is touched: a bad scene file
       or size never resets the panel. */
    if (o.scene && (r = scene_open(&x.scene, o.scene, &x.panel, o.band_rows, err, sizeof err))) {
        fprintf(stderr, "fxr-lcd: %s\n", err);
        return r;
    }

    if (!o.dry_run) {
        struct { const char *spec, *role; int initial; } want[4] = {
            { o.dc, "DC", 0 }, { o.reset, "RESET", 1 }, { o.bl, "BL", 0 }, { o.probe, "PROBE", 0 } };
        if ((r = lcd_gpio_open(&x.chip, o.chip_name, err, sizeof err))) {
            fprintf(stderr, "fxr-lcd: %s\n", err);
            return 1;
        }
        for (int i = 0; i < 4; i++) {
            if (!want[i].spec)
                continue;
            r = lcd_gpio_request_output(&x.line[i], x.chip, want[i].spec, want[i].role, o.consumer,
                                        want[i].initial, err, sizeof err);
            if (r) {
                fprintf(stderr, "fxr-lcd: %s\n", err);
                cleanup(&x);
                return 1;
            }
        }
        x.dc_state = 0;
        if ((r = lcd_spi_open(&x.spi, o.spi_path, o.speed_hz, o.spi_mode, o.xfer, err, sizeof err))) {
            fprintf(stderr, "fxr-lcd: %s\n", err);
            cleanup(&x);
            return 1;
        }
    }

    pixels = calloc((size_t)o.band_rows, (size_t)x.panel.width * 2);
    if (o.buffers == 2)
        x.pixels2 = calloc((size_t)o.band_rows, (size_t)x.panel.width * 2);
    if (!pixels || (o.buffers == 2 && !x.pixels2)) {
        free(pixels);
        fprintf(stderr, "fxr-lcd: out of memory for a %d-row band\n", o.band_rows);
        cleanup(&x);
        return 1;
    }
    memset(&band, 0, sizeof band);
    band.color = pixels;
    band.width = x.panel.width;
    band.height = o.band_rows;
    band.stride = x.panel.width * 2;
    band.format = FXR_FMT_RGB565_BE;
    x.row_bytes = (size_t)x.panel.width * 2;

    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);

    r = lcd_panel_init(&x.panel);
    if (!r) r = lcd_panel_backlight(&x.panel, 1);
    if (r) {
        fprintf(stderr, "fxr-lcd: panel init on %s failed: %s\n", o.spi_path, strerror(-r));
        free(pixels);
        cleanup(&x);
        return 1;
    }
    /* From here to cleanup() the sender thread owns the bus while a frame
       is drawn (init above ran on this thread, before it existed). */
    if (o.buffers == 2 && (r = lcd_async_start(&x.async, &x.panel, x.dry_run ? (size_t)-1 : x.spi.xfer))) {
        fprintf(stderr, "fxr-lcd: cannot start the SPI sender thread: %s\n", strerror(r));
        free(pixels);
        cleanup(&x);
        return 1;
    }
    bytes0 = x.panel.cmd_bytes + x.panel.data_bytes;
    xfers0 = x.spi.transfers;
    t0 = now_s();
    while ((o.frames == 0 || done < o.frames) && !stop_requested) {
        x.crc = 0;
        if ((r = lcd_panel_frame_begin(&x.panel)))
            break;
        if ((r = render_frame(&x, &x.scene, o.example, (uint32_t)done, &band)) == -EINVAL && !x.err) {
            lcd_panel_frame_end(&x.panel);
            free(pixels);
            cleanup(&x);
            return 1;
        }
        if (r || (r = lcd_panel_frame_end(&x.panel)))
            break;
        if (o.print_crc)
            printf("frame %ld crc32 0x%08x\n", done, (unsigned)x.crc);
        done++;
    }
    t1 = now_s();
    if (r) {
        lcd_panel_frame_end(&x.panel);
        fprintf(stderr, "fxr-lcd: SPI/GPIO write failed after %ld frames on %s: %s\n", done,
                o.spi_path, strerror(-r));
        free(pixels);
        cleanup(&x);
        return 1;
    }
    if (!done)
        printf("fxr-lcd: stopped before the first frame\n");
    else {
        double per = (double)(x.panel.cmd_bytes + x.panel.data_bytes - bytes0) / (double)done;
        double dt = t1 - t0;
        printf("fxr-lcd: %s %dx%d rot %d, %s: %ld frames in %.3f s = %.2f frames/s, "
               "%.0f SPI bytes/frame (%d pixel bytes), %.1f transfers/frame, %d band buffer%s%s\n",
               lcd_panel_type_name(o.panel_type), x.panel.width, x.panel.height, o.rotation,
               o.scene ? o.scene : lcd_example_name(o.example), done, dt, dt > 0 ? (double)done / dt : 0.0, per,
               x.panel.width * x.panel.height * 2, (double)(x.spi.transfers - xfers0) / (double)done,
               o.buffers, o.buffers == 2 ? "s" : "", o.dry_run ? " (dry run: no devices)" : "");
    }
    free(pixels);
    cleanup(&x);
    return 0;
}
