/* lcd-vm-check: runs inside the test VM after fxr-lcd drew some frames.
 *
 * Inputs: the fxr_spisim transfer log (every SPI transfer with the DC,
 * PROBE, RESET and BL levels the kernel read at that moment and a
 * CLOCK_MONOTONIC time), the kernel's gpio_value trace events (what the
 * port set, in order, trace_clock=mono) and the CRCs the host computed for
 * the same frames.  Checks:
 *   - RESET: exactly one pulse, low >= 10 ms then high, >= 120 ms before
 *     the first SPI byte; every transfer happens with RESET high;
 *   - BL: switched on before the first frame and on for every frame byte;
 *   - PROBE: one rising and one falling edge per frame, every frame's bytes
 *     inside its high phase, low at the end;
 *   - DC: every DC-low transfer is exactly one command byte; the model
 *     decodes the stream with the recorded DC levels without a protocol
 *     error; the command sequence equals what the protocol layer emits;
 *   - per frame: every pixel of the panel written exactly once and the
 *     decoded frame's CRC-32 equals the host's.
 * Also: `lcd-vm-check --qemu-exit N` writes N to the isa-debug-exit port.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/io.h>

#include "panel.h"
#include "panel_model.h"

#define MAX_EVENTS 100000
#define MAX_FRAMES 64

typedef struct { uint64_t t_ns; int role, value; } gpio_event;   /* role: L_* */
enum { L_DC = 0, L_RESET = 1, L_BL = 2, L_PROBE = 3 };

typedef struct {
    int gpio_event;            /* 1: a GPIO set (gpio, value); 0: an SPI transfer */
    unsigned gpio; int value;
    uint8_t dc, probe, reset, bl;
    uint32_t speed, len, mode;
    uint64_t t_ns;
    const uint8_t *data;
} xfer;

static int failures;
static void fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void fail(const char *fmt, ...)
{
    va_list ap;
    failures++;
    printf("lcd-vm-check: FAIL: ");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
}
static void pass(const char *what) { printf("lcd-vm-check: ok: %s\n", what); }

static uint8_t *read_all(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    size_t cap = 1 << 20, len = 0;
    uint8_t *b;
    if (!f)
        return NULL;
    b = malloc(cap);
    while (b) {
        size_t k = fread(b + len, 1, cap - len, f);
        len += k;
        if (len < cap) break;
        cap *= 2;
        uint8_t *nb = realloc(b, cap);
        if (!nb) { free(b); b = NULL; }
        else b = nb;
    }
    fclose(f);
    *n = len;
    return b;
}

static uint32_t le32(const uint8_t *p) { return p[0] | (p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24); }

/* ---- reference stream: what panel.c emits for this configuration ----- */
typedef struct { uint8_t *cmds; size_t n, cap; } ref_bus;
static int ref_write(void *c, int dc, const uint8_t *b, size_t n)
{
    ref_bus *r = c;
    if (dc) return 0;
    for (size_t i = 0; i < n; i++) {
        if (r->n == r->cap) { r->cap = r->cap ? r->cap * 2 : 256; r->cmds = realloc(r->cmds, r->cap); }
        if (!r->cmds) return -12;
        r->cmds[r->n++] = b[i];
    }
    return 0;
}
static int ref_line(void *c, int l, int v) { (void)c; (void)l; (void)v; return 0; }
static int ref_delay(void *c, uint32_t ms) { (void)c; (void)ms; return 0; }

/* A frame ended: its pixels must all be written once and match the host. */
static void end_frame(lcd_model *m, const lcd_panel *ref, int frame, int nframes,
                      const uint32_t *want_crc, int *crc_ok)
{
    uint32_t c, cov;
    lcd_model_flush(m);
    if (frame < 0 || frame >= nframes)
        return;
    c = lcd_model_crc(m, ref->x_off, ref->y_off, ref->width, ref->height);
    cov = lcd_model_covered_once(m, ref->x_off, ref->y_off, ref->width, ref->height);
    if (cov != (uint32_t)(ref->width * ref->height))
        fail("frame %d: %u of %d pixels written exactly once", frame, cov, ref->width * ref->height);
    if (c != want_crc[frame])
        fail("frame %d: decoded CRC 0x%08x, host computed 0x%08x", frame, c, want_crc[frame]);
    else
        ++*crc_ok;
}

static int qemu_exit(int code)
{
    if (ioperm(0xf4, 4, 1) < 0) {
        perror("lcd-vm-check: ioperm(0xf4)");
        return 1;
    }
    outb((unsigned char)code, 0xf4);
    return 1;   /* not reached under QEMU with isa-debug-exit */
}

int main(int argc, char **argv)
{
    const char *log_path = "/sys/kernel/debug/fxr_spisim/log", *trace_path = "/sys/kernel/tracing/trace";
    const char *gpio_dbg = "/sys/kernel/debug/gpio", *label = "fxr-lcd-sim", *expect_path = NULL;
    int off[4] = { 0, 1, 2, 3 };
    int type = LCD_ST7789, nw = 240, nh = 240, rot = 0, band_rows = 16, nframes = 0;
    uint32_t speed = 0;
    int spi_mode = -1, xo = -1, yo = -1;
    uint32_t want_crc[MAX_FRAMES];
    int nwant = 0;

    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : "";
        if (!strcmp(a, "--qemu-exit")) return qemu_exit(atoi(v));
        else if (!strcmp(a, "--log")) log_path = v, i++;
        else if (!strcmp(a, "--trace")) trace_path = v, i++;
        else if (!strcmp(a, "--label")) label = v, i++;
        else if (!strcmp(a, "--lines")) { sscanf(v, "%d,%d,%d,%d", &off[0], &off[1], &off[2], &off[3]); i++; }
        else if (!strcmp(a, "--panel")) { type = lcd_panel_type_from_name(v); i++; }
        else if (!strcmp(a, "--size")) { sscanf(v, "%dx%d", &nw, &nh); i++; }
        else if (!strcmp(a, "--rotate")) rot = atoi(v), i++;
        else if (!strcmp(a, "--band")) band_rows = atoi(v), i++;
        else if (!strcmp(a, "--speed")) speed = (uint32_t)strtoul(v, NULL, 10), i++;
        else if (!strcmp(a, "--mode")) spi_mode = atoi(v), i++;
        else if (!strcmp(a, "--offset")) { sscanf(v, "%d,%d", &xo, &yo); i++; }
        else if (!strcmp(a, "--frames")) nframes = atoi(v), i++;
        else if (!strcmp(a, "--expect")) expect_path = v, i++;
        else { fprintf(stderr, "lcd-vm-check: unknown argument %s\n", a); return 2; }
    }
    if (nframes < 1 || nframes > MAX_FRAMES || !expect_path || type < 0 || band_rows < 1) {
        fprintf(stderr, "lcd-vm-check: need --frames 1..%d, --expect FILE, a valid --panel and --band\n", MAX_FRAMES);
        return 2;
    }

    /* host CRCs: "frame N crc32 0xXXXXXXXX" */
    {
        FILE *f = fopen(expect_path, "r");
        char line[128];
        if (!f) { fail("cannot read %s: %s", expect_path, strerror(errno)); return 1; }
        while (fgets(line, sizeof line, f) && nwant < MAX_FRAMES) {
            int k; unsigned c;
            if (sscanf(line, "frame %d crc32 0x%x", &k, &c) == 2 && k == nwant)
                want_crc[nwant++] = c;
        }
        fclose(f);
        if (nwant != nframes) { fail("%s holds %d frame CRCs, expected %d", expect_path, nwant, nframes); return 1; }
    }

    /* global GPIO number of the sim chip's line 0 */
    int base = -1;
    {
        FILE *f = fopen(gpio_dbg, "r");
        char line[256];
        while (f && fgets(line, sizeof line, f)) {
            int lo, hi;
            if (sscanf(line, "gpiochip%*d: GPIOs %d-%d,", &lo, &hi) == 2 && strstr(line, label))
                base = lo;
        }
        if (f) fclose(f);
        if (base < 0) { fail("no GPIO chip labelled %s in %s", label, gpio_dbg); return 1; }
    }

    /* gpio_value "set" events of our four lines, in trace order */
    static gpio_event ev[MAX_EVENTS];
    int nev = 0;
    {
        FILE *f = fopen(trace_path, "r");
        char line[512];
        if (!f) { fail("cannot read %s: %s", trace_path, strerror(errno)); return 1; }
        while (fgets(line, sizeof line, f)) {
            char *p = strstr(line, ": gpio_value: "), *q;
            if (strstr(line, "LOST")) fail("trace buffer lost events: %s", line);
            unsigned g; char kind[8]; int val;
            if (!p || sscanf(p + 14, "%u %7s %d", &g, kind, &val) != 3 || strcmp(kind, "set"))
                continue;
            q = p;
            while (q > line && q[-1] != ' ') q--;
            double t = strtod(q, NULL);   /* seconds, microsecond resolution */
            for (int r = 0; r < 4; r++)
                if ((int)g == base + off[r] && nev < MAX_EVENTS) {
                    ev[nev].t_ns = (uint64_t)(t * 1e9 + 0.5);
                    ev[nev].role = r;
                    ev[nev].value = val;
                    nev++;
                }
        }
        fclose(f);
    }

    /* SPI log */
    size_t loglen = 0;
    uint8_t *log = read_all(log_path, &loglen);
    if (!log) { fail("cannot read %s: %s", log_path, strerror(errno)); return 1; }
    size_t nx = 0, cap = 4096;
    xfer *xs = malloc(cap * sizeof *xs);
    size_t nspi = 0, ngpio_log = 0, first_spi = (size_t)-1;
    for (size_t p = 0; p < loglen;) {
        uint32_t magic = loglen - p >= 24 ? le32(log + p) : 0;
        if (nx == cap) { cap *= 2; xs = realloc(xs, cap * sizeof *xs); if (!xs) return 1; }
        xfer *x = &xs[nx];
        memset(x, 0, sizeof *x);
        if (magic == 0x46585247u) {   /* GPIO set, in order with the transfers */
            x->gpio_event = 1;
            x->gpio = le32(log + p + 4);
            x->value = (int)le32(log + p + 8);
            x->t_ns = le32(log + p + 16) | ((uint64_t)le32(log + p + 20) << 32);
            p += 24;
            nx++;
            ngpio_log++;
            continue;
        }
        if (loglen - p < 28 || magic != 0x46585253u) { fail("SPI log corrupt at byte %zu", p); return 1; }
        x->dc = log[p + 4]; x->probe = log[p + 5]; x->reset = log[p + 6]; x->bl = log[p + 7];
        x->mode = (uint32_t)(log[p + 10] | (log[p + 11] << 8));
        x->speed = le32(log + p + 12);
        x->len = le32(log + p + 16);
        x->t_ns = le32(log + p + 20) | ((uint64_t)le32(log + p + 24) << 32);
        x->data = log + p + 28;
        if (x->len > loglen - p - 28) { fail("SPI log record %zu truncated", nx); return 1; }
        if (first_spi == (size_t)-1) first_spi = nx;
        p += 28 + x->len;
        nx++;
        nspi++;
    }
    printf("lcd-vm-check: %zu SPI transfers + %zu GPIO sets in the kernel log (%zu bytes), "
           "%d GPIO set trace events, chip %s base %d\n", nspi, ngpio_log, loglen, nev, label, base);
    if (nspi == 0) { fail("no SPI transfer recorded"); return 1; }
    {   /* the trace and the log see the same tracepoint: same sets of our lines */
        int ours = 0;
        for (size_t i = 0; i < nx; i++)
            if (xs[i].gpio_event)
                for (int r = 0; r < 4; r++) ours += (int)xs[i].gpio - base == off[r];
        if (ours != nev) fail("kernel log holds %d sets of DC/RESET/BL/PROBE, the trace %d", ours, nev);
    }

    /* ---- RESET pulse ---- */
    {
        int lows = 0;
        uint64_t t_low = 0, t_high = 0;
        int last = -1;
        for (int i = 0; i < nev; i++) {
            if (ev[i].role != L_RESET) continue;
            if (ev[i].value == 0) { lows++; t_low = ev[i].t_ns; }
            else if (last == 0) t_high = ev[i].t_ns;
            last = ev[i].value;
        }
        if (lows != 1) fail("RESET went low %d times, expected one pulse", lows);
        else if (!t_high) fail("RESET never went high again after the low");
        else if (last != 1) fail("RESET ended at %d", last);
        else {
            double low_ms = (double)(t_high - t_low) / 1e6, wait_ms = (double)xs[first_spi].t_ns / 1e6 - (double)t_high / 1e6;
            if (low_ms < LCD_T_RESET_LOW_MS - 0.01) fail("RESET low for %.3f ms < %d ms", low_ms, LCD_T_RESET_LOW_MS);
            else if (wait_ms < LCD_T_RESET_MS - 0.01) fail("first SPI byte %.3f ms after reset release < %d ms", wait_ms, LCD_T_RESET_MS);
            else {
                char s[160];
                snprintf(s, sizeof s, "reset pulse: low %.1f ms, then high; first command %.1f ms later", low_ms, wait_ms);
                pass(s);
            }
        }
        size_t bad = 0;
        for (size_t i = 0; i < nx; i++) bad += !xs[i].gpio_event && xs[i].reset != 1;
        if (bad) fail("%zu SPI transfers with RESET not high", bad);
    }

    /* ---- BL ---- */
    {
        int on_events = 0, last = -1;
        uint64_t t_on = 0, t_first_probe = UINT64_MAX;
        for (int i = 0; i < nev; i++) {
            if (ev[i].role == L_BL) { if (ev[i].value == 1 && last != 1) { on_events++; t_on = ev[i].t_ns; } last = ev[i].value; }
            if (ev[i].role == L_PROBE && ev[i].value == 1 && t_first_probe == UINT64_MAX) t_first_probe = ev[i].t_ns;
        }
        if (on_events != 1) fail("backlight switched on %d times, expected once", on_events);
        else if (last != 1) fail("backlight ended at %d, expected on", last);
        else if (t_on > t_first_probe) fail("backlight switched on after the first frame started");
        else pass("backlight on before the first frame and stays on");
    }

    /* ---- PROBE edges ---- */
    {
        int rises = 0, falls = 0, last = 0, alt_ok = 1, seen = 0;
        for (int i = 0; i < nev; i++) {
            if (ev[i].role != L_PROBE) continue;
            if (!seen) { seen = 1; if (ev[i].value != 0) alt_ok = 0; last = ev[i].value; continue; }  /* initial level */
            if (ev[i].value == last) alt_ok = 0;
            if (ev[i].value) rises++; else falls++;
            last = ev[i].value;
        }
        if (!seen) fail("PROBE never driven");
        else if (!alt_ok) fail("PROBE did not alternate low/high/low (a repeated level or a high start)");
        else if (rises != nframes || falls != nframes)
            fail("PROBE rose %d and fell %d times for %d frames (expected exactly one toggle pair per frame)", rises, falls, nframes);
        else pass("PROBE: one high pulse per frame, low at the end");
    }

    /* ---- DC + decode + per-frame CRC ---- */
    {
        static lcd_model m;
        lcd_panel ref;
        ref_bus rb = { 0 };
        lcd_bus bus = { &rb, ref_write, ref_line, ref_delay };
        char err[200];
        int frame = -1, crc_ok = 0, in_frame = 0;
        size_t mode_bad = 0, dc_bad = 0, speed_bad = 0, bl_bad = 0, dc_unknown = 0, data_outside = 0;
        int reset_level = -1;
        size_t probe_mismatch = 0;
        if (lcd_panel_setup(&ref, type, nw, nh, rot, &bus, err, sizeof err)
            || (xo >= 0 && lcd_panel_set_offset(&ref, xo, yo, err, sizeof err))) { fail("%s", err); return 1; }
        lcd_panel_init(&ref);
        lcd_model_init(&m, type);
        for (size_t i = 0; i < nx; i++) {
            const xfer *x = &xs[i];
            if (x->gpio_event) {   /* the wires the model sees besides SCL/SDA/DC */
                int g = (int)x->gpio - base;
                if (g == off[L_RESET]) {
                    if (reset_level == 0 && x->value == 1) lcd_model_hw_reset(&m);
                    reset_level = x->value;
                } else if (g == off[L_PROBE]) {
                    if (x->value && !in_frame) {          /* frame starts */
                        lcd_model_flush(&m);
                        lcd_model_frame_start(&m);
                        frame++;
                        in_frame = 1;
                    } else if (!x->value && in_frame) {   /* frame ends */
                        in_frame = 0;
                        end_frame(&m, &ref, frame, nframes, want_crc, &crc_ok);
                    }
                }
                continue;
            }
            if (x->dc > 1 || x->probe > 1) { dc_unknown++; continue; }
            if (x->probe != in_frame) probe_mismatch++;
            if (x->dc == 0 && x->len != 1) dc_bad++;
            if (speed && x->speed != speed) speed_bad++;
            if (spi_mode >= 0 && (int)(x->mode & 3) != spi_mode) mode_bad++;
            if (x->bl != 1 && in_frame) bl_bad++;
            if (x->dc == 1 && !in_frame && m.cmd == LCD_RAMWR) data_outside++;
            lcd_model_feed(&m, x->dc, x->data, x->len);
        }
        if (in_frame) fail("the log ends inside frame %d: PROBE never fell", frame);
        lcd_model_flush(&m);
        if (probe_mismatch) fail("%zu transfers where the sampled PROBE level disagrees with the edge order", probe_mismatch);
        if (dc_unknown) fail("%zu transfers where the kernel could not read DC/PROBE", dc_unknown);
        if (dc_bad) fail("%zu DC-low transfers longer than one command byte", dc_bad);
        if (mode_bad) fail("%zu transfers not in SPI mode %d", mode_bad, spi_mode);
        if (speed_bad) fail("%zu transfers not at %u Hz", speed_bad, speed);
        if (bl_bad) fail("%zu frame transfers with the backlight off", bl_bad);
        if (data_outside) fail("%zu pixel transfers outside a PROBE-high frame", data_outside);
        if (m.errors) fail("panel model: %d protocol errors, first: %s", m.errors, m.first_error);
        else pass("panel model decoded the stream with the recorded DC levels: no protocol error");
        if (frame + 1 != nframes) fail("%d frames decoded, expected %d", frame + 1, nframes);
        if (crc_ok == nframes) {
            char s[96];
            snprintf(s, sizeof s, "%d frames: every pixel written once, CRCs equal the host's", nframes);
            pass(s);
        }
        /* command sequence: init as panel.c emits it, then CASET/RASET/RAMWR per band */
        size_t bands = (size_t)((ref.height + band_rows - 1) / band_rows);
        size_t want_n = rb.n + (size_t)nframes * bands * 3, bad_at = (size_t)-1;
        for (size_t i = 0; i < want_n && i < m.ncmd && i < LCD_MODEL_MAX_LOG; i++) {
            uint8_t w = i < rb.n ? rb.cmds[i] : (uint8_t[]){ LCD_CASET, LCD_RASET, LCD_RAMWR }[(i - rb.n) % 3];
            if (m.cmd_log[i] != w) { bad_at = i; break; }
        }
        if (m.ncmd != want_n) fail("%u commands on the wire, expected %zu (init %zu + 3 x %zu bands x %d frames)",
                                   m.ncmd, want_n, rb.n, bands, nframes);
        else if (bad_at != (size_t)-1) fail("command %zu is 0x%02X, the protocol layer sends 0x%02X", bad_at, m.cmd_log[bad_at],
                                            bad_at < rb.n ? rb.cmds[bad_at] : 0);
        else pass("command sequence equals the protocol layer's (init, then CASET/RASET/RAMWR per band)");
        if (m.madctl != ref.madctl || m.colmod != 0x55 || m.sleeping || !m.display_on)
            fail("controller state: MADCTL 0x%02X (want 0x%02X), COLMOD 0x%02X, sleeping %d, display on %d",
                 m.madctl, ref.madctl, m.colmod, m.sleeping, m.display_on);
        free(rb.cmds);
    }
    free(xs);
    free(log);
    printf("lcd-vm-check: %s (%d failures)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
