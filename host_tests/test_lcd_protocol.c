/* Protocol tests of the linux-lcd port: the bytes and DC levels panel.c
   emits decode, through the controller model, back into exactly the frame
   that was rendered, for every band height; init sequences keep the
   datasheets' order and delays; the model catches broken streams. */
#include "check.h"

#include <stdlib.h>
#include <string.h>

#include "../ports/linux-lcd/frames.h"
#include "../ports/linux-lcd/panel.h"
#include "../ports/linux-lcd/panel_model.h"

/* A bus that decodes into a model as it goes and keeps a timeline. */
#define REC_MAX 4096
typedef struct {
    lcd_model *m;
    int reset_level;
    uint64_t now_ms;            /* simulated time: only delays advance it */
    /* timeline of commands and line changes (first REC_MAX) */
    int n;
    struct { int kind; int value; uint64_t t_ms; } ev[REC_MAX];   /* kind: 0 command (value = byte), 1 + line */
    int fail_after;             /* writes before one returns -EIO; < 0 never */
    int writes;
    size_t max_len_dc0;         /* longest DC-low write */
} rec_bus;

static void rec(rec_bus *b, int kind, int value)
{
    if (b->n < REC_MAX) {
        b->ev[b->n].kind = kind;
        b->ev[b->n].value = value;
        b->ev[b->n].t_ms = b->now_ms;
        b->n++;
    }
}

static int rb_write(void *c, int dc, const uint8_t *p, size_t n)
{
    rec_bus *b = c;
    if (b->fail_after >= 0 && b->writes >= b->fail_after)
        return -5;
    b->writes++;
    if (!dc) {
        if (n > b->max_len_dc0) b->max_len_dc0 = n;
        for (size_t i = 0; i < n; i++) rec(b, 0, p[i]);
    }
    lcd_model_feed(b->m, dc, p, n);
    return 0;
}

static int rb_line(void *c, int line, int v)
{
    rec_bus *b = c;
    rec(b, 1 + line, v);
    if (line == LCD_LINE_RESET) {
        if (b->reset_level == 0 && v == 1) lcd_model_hw_reset(b->m);
        b->reset_level = v;
    }
    return 0;
}

static int rb_delay(void *c, uint32_t ms) { ((rec_bus *)c)->now_ms += ms; return 0; }

static void bus_init(rec_bus *b, lcd_bus *bus, lcd_model *m, int type)
{
    memset(b, 0, sizeof *b);
    b->m = m;
    b->reset_level = -1;
    b->fail_after = -1;
    lcd_model_init(m, type);
    bus->ctx = b;
    bus->write = rb_write;
    bus->set_line = rb_line;
    bus->delay_ms = rb_delay;
}

typedef struct { lcd_panel *p; size_t max_write; int err; } push_ctx;
static void push(void *u, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    push_ctx *c = u;
    if (!c->err)
        c->err = lcd_panel_band(c->p, y0, rows, band->color, (size_t)band->stride, c->max_write);
}

/* Renders one full frame into a single buffer (the reference image). */
static uint8_t *reference_frame(int example, uint32_t frame, int w, int h)
{
    uint8_t *buf = calloc((size_t)w * (size_t)h, 2);
    fxr_framebuffer fb = { buf, NULL, w, h, w * 2, 0, FXR_FMT_RGB565_BE };
    if (buf && lcd_example_render(example, frame, w, h, &fb, NULL, NULL) != FXR_OK) {
        free(buf);
        return NULL;
    }
    return buf;
}

/* Sends frame `frame` in bands of `rows` and compares the model's memory with
   the reference pixel by pixel.  Returns mismatching pixels (+ errors). */
static long roundtrip(lcd_model *m, lcd_panel *p, rec_bus *b, int example, uint32_t frame,
                      int rows, size_t max_write, const uint8_t *ref, char *why, size_t whylen)
{
    uint8_t *band = calloc((size_t)rows, (size_t)p->width * 2 + 6);
    int stride = p->width * 2 + ((rows & 1) ? 6 : 0);   /* odd band heights: padded rows */
    fxr_framebuffer fb = { band, NULL, p->width, rows, stride, 0, FXR_FMT_RGB565_BE };
    push_ctx c = { p, max_write, 0 };
    long bad = 0;
    (void)b;
    why[0] = 0;
    if (!band) return -1;
    lcd_model_frame_start(m);
    if (lcd_example_render(example, frame, p->width, p->height, &fb, push, &c) != FXR_OK || c.err) {
        snprintf(why, whylen, "render/push failed (%d)", c.err);
        free(band);
        return -1;
    }
    lcd_model_flush(m);
    for (int y = 0; y < p->height; y++)
        for (int x = 0; x < p->width; x++) {
            size_t mi = (size_t)(y + p->y_off) * LCD_MODEL_DIM + (size_t)(x + p->x_off);
            uint16_t want = (uint16_t)((ref[((size_t)y * (size_t)p->width + (size_t)x) * 2] << 8)
                                       | ref[((size_t)y * (size_t)p->width + (size_t)x) * 2 + 1]);
            if (m->mem[mi] != want || m->hits[mi] != 1) {
                if (!bad)
                    snprintf(why, whylen, "first bad pixel (%d,%d): 0x%04X written %d times, want 0x%04X once",
                             x, y, m->mem[mi], m->hits[mi], want);
                bad++;
            }
        }
    if (m->errors) {
        snprintf(why, whylen, "model: %s", m->first_error);
        bad += m->errors;
    }
    free(band);
    return bad;
}

FXR_TEST(test_lcd_crc32_vector)
{
    FXR_CHECK_EQ_INT("crc32(\"123456789\")", lcd_crc32(0, (const uint8_t *)"123456789", 9), 0xCBF43926u);
    FXR_CHECK_EQ_INT("crc32 of nothing", lcd_crc32(0, NULL, 0), 0);
}

/* Every band height 1..H for the two native sizes (odd heights with the
   pattern, even ones with the cube), and a sample of heights for every
   rotation of every panel with both frames. */
FXR_TEST(test_lcd_roundtrip_every_band_height)
{
    static const struct { int type, w, h, rot, all_heights; } cfg[] = {
        { LCD_ST7789, 240, 240, 0, 1 }, { LCD_ILI9341, 240, 320, 0, 1 },
        { LCD_ST7789, 240, 240, 1, 0 }, { LCD_ST7789, 240, 240, 2, 0 }, { LCD_ST7789, 240, 240, 3, 0 },
        { LCD_ST7789, 240, 320, 0, 0 }, { LCD_ST7789, 240, 320, 1, 0 },
        { LCD_ILI9341, 240, 320, 1, 0 }, { LCD_ILI9341, 240, 320, 2, 0 }, { LCD_ILI9341, 240, 320, 3, 0 },
    };
    static const int sample[] = { 1, 2, 3, 7, 16, 17, 31, 64, 100, 239, 240, 241, 320 };
    static lcd_model m;
    static rec_bus b;
    for (size_t k = 0; k < sizeof cfg / sizeof cfg[0]; k++) {
        lcd_panel p;
        lcd_bus bus;
        char err[200], name[400];
        bus_init(&b, &bus, &m, cfg[k].type);
        FXR_CHECK("setup", lcd_panel_setup(&p, cfg[k].type, cfg[k].w, cfg[k].h, cfg[k].rot, &bus, err, sizeof err) == 0);
        FXR_CHECK_EQ_INT("init", lcd_panel_init(&p), 0);
        for (uint32_t frame = 0; frame < 2; frame++) {
            int ex = frame ? LCD_EXAMPLE_CUBE : LCD_EXAMPLE_PATTERN;
            uint8_t *ref = reference_frame(ex, frame, p.width, p.height);
            FXR_CHECK("reference frame", ref != NULL);
            if (!ref) return;
            int nh = cfg[k].all_heights ? p.height : (int)(sizeof sample / sizeof sample[0]);
            for (int i = 0; i < nh; i++) {
                int rows = cfg[k].all_heights ? i + 1 : sample[i];
                if (rows > p.height) continue;
                /* all heights: each frame takes every other height (the
                   per-pixel write count already catches a stale pixel) */
                if (cfg[k].all_heights && (rows & 1) != (int)frame) continue;
                char why[240];
                /* transfer sizes: odd, small and the spidev default */
                size_t mw = (size_t[]){ 4096, 61, 1 << 20 }[(size_t)rows % 3];
                long bad = roundtrip(&m, &p, &b, ex, frame, rows, mw, ref, why, sizeof why);
                snprintf(name, sizeof name, "%s %dx%d rot %d band %d frame %u xfer %zu: %s",
                         lcd_panel_type_name(cfg[k].type), cfg[k].w, cfg[k].h, cfg[k].rot, rows, frame, mw, why);
                FXR_CHECK_EQ_INT(name, bad, 0);
            }
            free(ref);
        }
        FXR_CHECK_EQ_INT("commands always one byte per DC-low write", (long long)b.max_len_dc0, 1);
    }
}

/* A module with its glass elsewhere in memory (--offset). */
FXR_TEST(test_lcd_roundtrip_offset)
{
    static lcd_model m;
    static rec_bus b;
    lcd_panel p;
    lcd_bus bus;
    char err[200], why[240];
    bus_init(&b, &bus, &m, LCD_ST7789);
    FXR_CHECK("setup", lcd_panel_setup(&p, LCD_ST7789, 240, 240, 1, &bus, err, sizeof err) == 0);
    FXR_CHECK("offset", lcd_panel_set_offset(&p, 37, 0, err, sizeof err) == 0);
    FXR_CHECK_EQ_INT("init", lcd_panel_init(&p), 0);
    uint8_t *ref = reference_frame(LCD_EXAMPLE_CUBE, 3, p.width, p.height);
    FXR_CHECK("reference", ref != NULL);
    if (!ref) return;
    long bad = roundtrip(&m, &p, &b, LCD_EXAMPLE_CUBE, 3, 16, 4096, ref, why, sizeof why);
    FXR_CHECK_EQ_INT(why, bad, 0);
    FXR_CHECK_EQ_INT("nothing written left of the offset", lcd_model_covered_once(&m, 0, 0, 37, 240), 0);
    free(ref);
}

/* Position of the first command `c` in the timeline, -1 if absent. */
static int find_cmd(const rec_bus *b, int c)
{
    for (int i = 0; i < b->n; i++)
        if (b->ev[i].kind == 0 && b->ev[i].value == c) return i;
    return -1;
}

static void check_init_order(int type)
{
    static lcd_model m;
    static rec_bus b;
    lcd_panel p;
    lcd_bus bus;
    char err[200];
    const char *tn = lcd_panel_type_name(type);
    bus_init(&b, &bus, &m, type);
    FXR_CHECK("setup", lcd_panel_setup(&p, type, 240, 320, 0, &bus, err, sizeof err) == 0);
    FXR_CHECK_EQ_INT(tn, lcd_panel_init(&p), 0);
    /* reset pulse: RESET high, low, high, first three line events */
    FXR_CHECK("reset pulse recorded", b.n >= 4);
    int r_low = -1, r_high = -1;
    for (int i = 0; i < b.n; i++) {
        if (b.ev[i].kind == 1 + LCD_LINE_RESET && b.ev[i].value == 0 && r_low < 0) r_low = i;
        if (b.ev[i].kind == 1 + LCD_LINE_RESET && b.ev[i].value == 1 && r_low >= 0 && r_high < 0) r_high = i;
    }
    FXR_CHECK("RESET goes low then high", r_low >= 0 && r_high > r_low);
    if (r_low < 0 || r_high < 0) return;
    FXR_CHECK_GE("RESET low time (ms)", (double)(b.ev[r_high].t_ms - b.ev[r_low].t_ms), 10);
    int sw = find_cmd(&b, LCD_SWRESET), so = find_cmd(&b, LCD_SLPOUT), cm = find_cmd(&b, LCD_COLMOD);
    int ma = find_cmd(&b, LCD_MADCTL), on = find_cmd(&b, LCD_DISPON), no = find_cmd(&b, LCD_NORON);
    /* datasheet order: hardware reset, SWRESET, ..., SLPOUT, ..., DISPON last */
    FXR_CHECK_EQ_INT("first command after the reset pulse is SWRESET", sw, r_high + 1);
    FXR_CHECK("SLPOUT after SWRESET", so > sw);
    FXR_CHECK("COLMOD after SWRESET (reset restores 18 bit)", cm > sw);
    FXR_CHECK("MADCTL after SWRESET", ma > sw);
    FXR_CHECK("NORON before DISPON", no >= 0 && no < on);
    FXR_CHECK_EQ_INT("DISPON is the last command", on, b.n - 1);
    FXR_CHECK_GE("reset release -> first command (ms)", (double)(b.ev[sw].t_ms - b.ev[r_high].t_ms), 120);
    FXR_CHECK_GE("SWRESET -> SLPOUT (ms, 120 in sleep-out)", (double)(b.ev[so].t_ms - b.ev[sw].t_ms), 120);
    FXR_CHECK_GE("SLPOUT -> next command (ms)", (double)(b.ev[so + 1].t_ms - b.ev[so].t_ms), 120);
    FXR_CHECK_EQ_INT("model: no protocol error", m.errors, 0);
    FXR_CHECK_EQ_INT("COLMOD 16 bit/pixel", m.colmod, 0x55);
    FXR_CHECK_EQ_INT("awake", m.sleeping, 0);
    FXR_CHECK_EQ_INT("display on", m.display_on, 1);
    FXR_CHECK_EQ_INT("MADCTL sent = setup's", m.madctl, p.madctl);
    if (type == LCD_ST7789) {
        FXR_CHECK_EQ_INT("st7789 IPS: inversion on", m.inverted, 1);
        FXR_CHECK_EQ_INT("st7789: 7 commands", (long long)m.ncmd, 7);
    } else {
        FXR_CHECK("ili9341: power control before SLPOUT", find_cmd(&b, LCD_ILI_PWCTR1) > sw && find_cmd(&b, LCD_ILI_PWCTR1) < so);
        FXR_CHECK("ili9341: gamma before SLPOUT", find_cmd(&b, LCD_ILI_GMCTRN1) > sw && find_cmd(&b, LCD_ILI_GMCTRN1) < so);
        FXR_CHECK_EQ_INT("ili9341: no inversion", m.inverted, 0);
    }
}

FXR_TEST(test_lcd_init_order_st7789) { check_init_order(LCD_ST7789); }
FXR_TEST(test_lcd_init_order_ili9341) { check_init_order(LCD_ILI9341); }

FXR_TEST(test_lcd_rotation_and_sizes)
{
    lcd_panel p;
    lcd_bus bus = { NULL, NULL, NULL, NULL };
    char err[200];
    static const struct { int type, w, h, rot, lw, lh, xo, yo, mad; } ok[] = {
        { LCD_ST7789, 240, 240, 0, 240, 240, 0, 0, 0x00 }, { LCD_ST7789, 240, 240, 1, 240, 240, 0, 0, 0x60 },
        { LCD_ST7789, 240, 240, 2, 240, 240, 0, 80, 0xC0 }, { LCD_ST7789, 240, 240, 3, 240, 240, 80, 0, 0xA0 },
        { LCD_ST7789, 240, 320, 1, 320, 240, 0, 0, 0x60 }, { LCD_ILI9341, 240, 320, 0, 240, 320, 0, 0, 0x48 },
        { LCD_ILI9341, 240, 320, 1, 320, 240, 0, 0, 0x28 }, { LCD_ILI9341, 240, 320, 3, 320, 240, 0, 0, 0xE8 },
    };
    for (size_t i = 0; i < sizeof ok / sizeof ok[0]; i++) {
        char name[64];
        snprintf(name, sizeof name, "%s %dx%d rot %d", lcd_panel_type_name(ok[i].type), ok[i].w, ok[i].h, ok[i].rot);
        FXR_CHECK(name, lcd_panel_setup(&p, ok[i].type, ok[i].w, ok[i].h, ok[i].rot, &bus, err, sizeof err) == 0);
        FXR_CHECK_EQ_INT(name, p.width, ok[i].lw);
        FXR_CHECK_EQ_INT(name, p.height, ok[i].lh);
        FXR_CHECK_EQ_INT(name, p.x_off, ok[i].xo);
        FXR_CHECK_EQ_INT(name, p.y_off, ok[i].yo);
        FXR_CHECK_EQ_INT(name, p.madctl, ok[i].mad);
    }
    static const struct { int type, w, h, rot; } bad[] = {
        { LCD_ST7789, 240, 241, 0 }, { LCD_ST7789, 320, 240, 0 }, { LCD_ILI9341, 240, 240, 0 },
        { LCD_ST7789, 240, 240, 4 }, { 7, 240, 240, 0 }, { LCD_ST7789, 0, 0, 0 },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = 0;
        FXR_CHECK("bad combination rejected", lcd_panel_setup(&p, bad[i].type, bad[i].w, bad[i].h, bad[i].rot, &bus, err, sizeof err) == -1);
        FXR_CHECK("with a reason", err[0] != 0);
    }
    /* offsets must keep the window inside the 240x320 (MV: 320x240) memory */
    lcd_panel_setup(&p, LCD_ST7789, 240, 240, 0, &bus, err, sizeof err);
    FXR_CHECK_EQ_INT("offset 0,80 at rotation 0", lcd_panel_set_offset(&p, 0, 80, err, sizeof err), 0);
    FXR_CHECK_EQ_INT("offset 0,81 at rotation 0", lcd_panel_set_offset(&p, 0, 81, err, sizeof err), -1);
    FXR_CHECK_EQ_INT("offset 1,0 at rotation 0", lcd_panel_set_offset(&p, 1, 0, err, sizeof err), -1);
    lcd_panel_setup(&p, LCD_ST7789, 240, 240, 1, &bus, err, sizeof err);
    FXR_CHECK_EQ_INT("offset 80,0 at rotation 1", lcd_panel_set_offset(&p, 80, 0, err, sizeof err), 0);
    FXR_CHECK_EQ_INT("offset 0,1 at rotation 1", lcd_panel_set_offset(&p, 0, 1, err, sizeof err), -1);
    FXR_CHECK_EQ_INT("negative offset", lcd_panel_set_offset(&p, -1, 0, err, sizeof err), -1);
    /* windows outside the glass are refused before any byte goes out */
    lcd_panel_setup(&p, LCD_ST7789, 240, 240, 0, &bus, err, sizeof err);
    FXR_CHECK_EQ_INT("window x1 = width", lcd_panel_window(&p, 0, 0, 240, 10), -22);
    FXR_CHECK_EQ_INT("window y0 < 0", lcd_panel_window(&p, 0, -1, 10, 10), -22);
    FXR_CHECK_EQ_INT("band of 0 rows", lcd_panel_band(&p, 0, 0, (const uint8_t *)"", 480, 4096), -22);
}

/* The model must reject broken streams, or the round trip proves nothing. */
FXR_TEST(test_lcd_model_catches_errors)
{
    static lcd_model m;
    static const uint8_t caset[4] = { 0, 0, 0, 1 }, raset[4] = { 0, 0, 0, 0 };
    struct { const char *name; int errors; } r[6];
    int k = 0;
    /* a setup that leaves the model ready for pixels */
#define READY() do { lcd_model_init(&m, LCD_ST7789); lcd_model_hw_reset(&m); \
        lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_SLPOUT, LCD_COLMOD }, 2); \
        lcd_model_feed(&m, 1, (const uint8_t[]){ 0x55 }, 1); \
        lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_CASET }, 1); lcd_model_feed(&m, 1, caset, 4); \
        lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RASET }, 1); lcd_model_feed(&m, 1, raset, 4); } while (0)

    READY();   /* control: a correct 2-pixel write */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_feed(&m, 1, (const uint8_t[]){ 1, 2, 3, 4 }, 4);
    lcd_model_flush(&m);
    FXR_CHECK_EQ_INT("correct stream: no error", m.errors, 0);
    FXR_CHECK_EQ_INT("correct stream: pixel 1", m.mem[1], 0x0304);

    READY();   /* RAMWR sent with DC high: the byte is taken as data */
    lcd_model_feed(&m, 1, (const uint8_t[]){ LCD_RAMWR, 1, 2 }, 3);
    lcd_model_flush(&m);
    r[k].name = "command byte with DC high"; r[k++].errors = m.errors;

    READY();   /* pixel data with DC low: taken as commands */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_feed(&m, 0, (const uint8_t[]){ 0xF8, 0x00 }, 2);
    lcd_model_flush(&m);
    r[k].name = "pixel bytes with DC low"; r[k++].errors = m.errors;

    READY();   /* three pixels into a two-pixel window */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_feed(&m, 1, (const uint8_t[]){ 1, 2, 3, 4, 5, 6 }, 6);
    lcd_model_flush(&m);
    r[k].name = "pixel beyond the window"; r[k++].errors = m.errors;

    READY();   /* odd pixel byte count */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_feed(&m, 1, (const uint8_t[]){ 1, 2, 3 }, 3);
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_NORON }, 1);
    lcd_model_flush(&m);
    r[k].name = "odd pixel bytes"; r[k++].errors = m.errors;

    READY();   /* CASET with 3 parameters */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_CASET }, 1);
    lcd_model_feed(&m, 1, caset, 3);
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_flush(&m);
    r[k].name = "CASET short of a parameter"; r[k++].errors = m.errors;

    lcd_model_init(&m, LCD_ST7789);   /* no reset pulse, sleeping */
    lcd_model_feed(&m, 0, (const uint8_t[]){ LCD_RAMWR }, 1);
    lcd_model_flush(&m);
    r[k].name = "RAMWR before reset and SLPOUT"; r[k++].errors = m.errors;
#undef READY
    for (int i = 0; i < k; i++)
        FXR_CHECK_GE(r[i].name, r[i].errors, 1);
}

static int fail_write(void *c, int dc, const uint8_t *b, size_t n) { (void)c; (void)dc; (void)b; (void)n; return -5; }

FXR_TEST(test_lcd_bus_errors_propagate)
{
    static lcd_model m;
    static rec_bus b;
    lcd_panel p;
    lcd_bus bus;
    char err[200];
    bus_init(&b, &bus, &m, LCD_ST7789);
    lcd_panel_setup(&p, LCD_ST7789, 240, 240, 0, &bus, err, sizeof err);
    FXR_CHECK_EQ_INT("init ok", lcd_panel_init(&p), 0);
    uint8_t *band = calloc(16, 480);
    FXR_CHECK("band", band != NULL);
    if (!band) return;
    for (int n = 0; n < 6; n++) {   /* fail the n-th write of a band: window or pixels */
        b.writes = 0;
        b.fail_after = n;
        FXR_CHECK_EQ_INT("band write failure returned", lcd_panel_band(&p, 0, 16, band, 480, 1000), -5);
    }
    bus.write = fail_write;
    FXR_CHECK_EQ_INT("init write failure returned", lcd_panel_init(&p), -5);
    free(band);
}

/* Band callback copying each band into a full frame (480-byte rows). */
static void copy_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *bd)
{
    uint8_t *dst = user;
    for (int32_t r = 0; r < rows; r++)
        memcpy(dst + (size_t)(y0 + r) * 480, (const uint8_t *)bd->color + (size_t)r * (size_t)bd->stride, 480);
}

FXR_TEST(test_lcd_examples_deterministic)
{
    /* the frame does not depend on the band height, and frames differ */
    uint8_t *a = reference_frame(LCD_EXAMPLE_CUBE, 5, 240, 240);
    uint8_t *b2 = reference_frame(LCD_EXAMPLE_CUBE, 6, 240, 240);
    uint8_t *band = calloc(13, 480);
    uint8_t *c = calloc(240 * 240, 2);
    FXR_CHECK("buffers", a && b2 && band && c);
    if (!a || !b2 || !band || !c) return;
    FXR_CHECK("frames 5 and 6 differ", memcmp(a, b2, 240 * 240 * 2) != 0);
    fxr_framebuffer fb = { band, NULL, 240, 13, 480, 0, FXR_FMT_RGB565_BE };
    FXR_CHECK_EQ_INT("render ok", lcd_example_render(LCD_EXAMPLE_CUBE, 5, 240, 240, &fb, copy_band, c), FXR_OK);
    FXR_CHECK("13-row bands give the same frame", memcmp(a, c, 240 * 240 * 2) == 0);
    fb.format = FXR_FMT_RGB888;
    FXR_CHECK_EQ_INT("non-RGB565_BE band refused", lcd_example_render(LCD_EXAMPLE_CUBE, 5, 240, 240, &fb, NULL, NULL), FXR_ERR_ARG);
    free(a); free(b2); free(band); free(c);
}
