/* make test-template, host half: ports/template's main.c, lcd_sink.c and the
 * protocol layer (ports/linux-lcd/panel.c), unchanged, on a board whose SPI
 * feeds the controller model (ports/linux-lcd/panel_model.c) and whose DMA
 * finishes only when the sink next waits (board_idle): the pixels of band n
 * are read from their buffer after the core has rendered band n + 1 into
 * the other one.  Checks: the panel memory equals the scene rendered
 * directly (full-frame RGB565_BE), every pixel written once, no protocol
 * error, every band but the last went out by DMA, and DMA transfers were
 * completed while the sink waited.  Build: main.c with -Dmain=template_main. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "board.h"
#include "lcd_sink.h"
#include "panel_model.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, TEMPLATE_SCENE);
int template_main(void);

static lcd_model model;
static int dc = -1, reset_level = -1;
static const uint8_t *dma_bytes;
static size_t dma_n;
static unsigned dma_started, dma_done_in_idle, blocking_writes;

int board_init(void) { return 0; }

void board_pin(int pin, int level)
{
    if (pin == BOARD_PIN_DC) dc = level;
    if (pin == BOARD_PIN_RESET) {
        if (reset_level == 0 && level == 1) lcd_model_hw_reset(&model);
        reset_level = level;
    }
}

int board_spi_write(const uint8_t *bytes, size_t n)
{
    if (dma_bytes) { fprintf(stderr, "template-host: SPI write while a DMA transfer is in flight\n"); exit(1); }
    lcd_model_feed(&model, dc, bytes, n);
    blocking_writes++;
    return 0;
}

int board_spi_write_dma(const uint8_t *bytes, size_t n)
{
    if (dma_bytes) { fprintf(stderr, "template-host: DMA started while one is in flight\n"); exit(1); }
    if (dc != 1) { fprintf(stderr, "template-host: pixel DMA with DC low\n"); exit(1); }
    dma_bytes = bytes; dma_n = n;
    dma_started++;
    return 0;
}

void board_idle(void)
{
    /* the "DMA-complete interrupt": the bytes are read from the buffer now */
    if (dma_bytes) {
        lcd_model_feed(&model, 1, dma_bytes, dma_n);
        dma_bytes = NULL;
        dma_done_in_idle++;
        lcd_sink_dma_done();
    }
}

void board_delay_ms(uint32_t ms) { (void)ms; }

static void copy_rows(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    (void)user; (void)y0; (void)rows; (void)fb;   /* one full-frame band: nothing to do */
}

int main(void)
{
    const fxr_scene *sc = &CAT(fxr_scene_, TEMPLATE_SCENE);
    lcd_model_init(&model, LCD_ST7789);
    lcd_model_frame_start(&model);
    int rc = template_main();
    if (rc) { printf("template-host: FAIL template main returned %d\n", rc); return 1; }
    lcd_model_flush(&model);

    size_t w = (size_t)sc->width, h = (size_t)sc->height;
    uint8_t *ref = calloc(w * h, 2);
    uint16_t *depth = calloc(w * h, 2);
    uint32_t sb = fxr_render_scratch_size(4096);
    void *scratch = malloc(sb);
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = ref; t.band.depth = depth; t.band.width = (int32_t)w; t.band.height = (int32_t)h;
    t.band.stride = (int32_t)w * 2; t.band.format = FXR_FMT_RGB565_BE;
    t.band_ready = copy_rows; t.scratch = scratch; t.scratch_bytes = sb;
    if (!ref || !depth || !scratch || fxr_render(sc, &t, NULL) != FXR_OK) { printf("template-host: FAIL reference render\n"); return 1; }
    uint32_t want = lcd_crc32(0, ref, w * h * 2);
    uint32_t got = lcd_model_crc(&model, 0, 0, (int)w, (int)h);
    uint32_t once = lcd_model_covered_once(&model, 0, 0, (int)w, (int)h);
    unsigned bands = (unsigned)((h + TEMPLATE_ROWS - 1) / TEMPLATE_ROWS);
    int fail = 0;
#define CHECK(cond, ...) do { if (!(cond)) { printf("template-host: FAIL " __VA_ARGS__); printf("\n"); fail = 1; } } while (0)
    CHECK(got == want, "panel memory CRC 0x%08x, the scene rendered directly 0x%08x", (unsigned)got, (unsigned)want);
    CHECK(once == w * h, "%u of %zu pixels written exactly once", (unsigned)once, w * h);
    CHECK(model.errors == 0, "controller model: %d protocol errors, first: %s", model.errors, model.first_error);
    CHECK(dma_started == bands, "%u bands sent by DMA, expected %u", dma_started, bands);
    CHECK(dma_done_in_idle == bands, "%u DMA transfers completed while the sink waited, expected %u", dma_done_in_idle, bands);
    if (!fail)
        printf("template-host: ok %zux%zu frame through lcd_sink + panel.c: panel memory CRC 0x%08x = direct render, "
               "%u pixels written once, %u bands by DMA (band n read from its buffer only when band n+1 was handed over, the last at flush), "
               "%u blocking writes (init, windows), no protocol error\n",
               w, h, (unsigned)got, (unsigned)once, dma_started, blocking_writes);
    free(ref); free(depth); free(scratch);
    return fail;
}
