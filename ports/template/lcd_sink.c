/* The display sink of ports/template (lcd_sink.h). */
#include "lcd_sink.h"
#include "board.h"

static lcd_sink *dma_owner;        /* the one display: the interrupt has no argument */

static int bus_write(void *ctx, int dc, const uint8_t *bytes, size_t n)
{
    lcd_sink *s = ctx;
    if (dc != s->dc) {             /* DC settles before the first clock */
        board_pin(BOARD_PIN_DC, dc);
        s->dc = dc;
    }
    return board_spi_write(bytes, n);
}

static int bus_set_line(void *ctx, int line, int value)
{
    (void)ctx;
    if (line == LCD_LINE_RESET) board_pin(BOARD_PIN_RESET, value);
    else if (line == LCD_LINE_BL) board_pin(BOARD_PIN_BL, value);
    /* LCD_LINE_PROBE: no pin here */
    return 0;
}

static int bus_delay_ms(void *ctx, uint32_t ms)
{
    (void)ctx;
    board_delay_ms(ms);
    return 0;
}

int lcd_sink_init(lcd_sink *s, int type, int native_w, int native_h, int rotation)
{
    char why[96];
    int r;
    s->bus.ctx = s;
    s->bus.write = bus_write;
    s->bus.set_line = bus_set_line;
    s->bus.delay_ms = bus_delay_ms;
    s->dc = -1;
    s->dma_buf = 0;
    s->err = 0;
    s->bands = s->dma_waits = 0;
    dma_owner = s;
    if (lcd_panel_setup(&s->panel, type, native_w, native_h, rotation, &s->bus, why, sizeof why))
        return -1;                 /* why: the reason, for a debugger or a log */
    if ((r = lcd_panel_init(&s->panel)) || (r = lcd_panel_backlight(&s->panel, 1)))
        return r;
    return 0;
}

void lcd_sink_dma_done(void)
{
    if (dma_owner)
        dma_owner->dma_buf = 0;
}

static void wait_idle(lcd_sink *s)
{
    if (s->dma_buf) {
        s->dma_waits++;
        while (s->dma_buf)
            board_idle();
    }
}

void lcd_sink_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    lcd_sink *s = user;
    size_t row_bytes = (size_t)s->panel.width * 2;
    int r;
    if (s->err)
        return;
    if (band->format != FXR_FMT_RGB565_BE || band->width != s->panel.width) {
        s->err = -22;              /* -EINVAL: the panel takes full-width RGB565_BE bands */
        return;
    }
    wait_idle(s);                  /* the bus is serial: the last band's pixels go first */
    if ((size_t)band->stride != row_bytes) {
        /* padded rows: one DMA per row would need a wait per row; send blocking */
        s->err = lcd_panel_band(&s->panel, y0, rows, band->color, (size_t)band->stride, (size_t)-1);
        s->bands++;
        return;
    }
    if ((r = lcd_panel_window(&s->panel, 0, y0, s->panel.width - 1, y0 + rows - 1))) {
        s->err = r;
        return;
    }
    if (s->dc != 1) {
        board_pin(BOARD_PIN_DC, 1);
        s->dc = 1;
    }
    s->dma_buf = band->color;
    if ((r = board_spi_write_dma(band->color, row_bytes * (size_t)rows))) {
        s->dma_buf = 0;
        s->err = r;
        return;
    }
    s->panel.data_bytes += row_bytes * (uint64_t)rows;
    s->bands++;
}

void lcd_sink_wait(void *user, const void *color)
{
    lcd_sink *s = user;
    if (s->dma_buf == color)
        wait_idle(s);
}

int lcd_sink_flush(lcd_sink *s)
{
    wait_idle(s);
    return s->err;
}
