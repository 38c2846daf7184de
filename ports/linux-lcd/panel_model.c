/* Controller model: decodes commands, parameters and pixels (panel_model.h). */
#include "panel_model.h"
#include "panel.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static void model_error(lcd_model *m, const char *fmt, ...)
{
    va_list ap;
    m->errors++;
    if (m->errors > 1)
        return;
    va_start(ap, fmt);
    vsnprintf(m->first_error, sizeof m->first_error, fmt, ap);
    va_end(ap);
}

/* Parameter count range of a command, or 0 for one the model does not know.
   RAMWR is reported as -1 (a pixel stream of any length). */
static int param_range(int type, int cmd, int *lo, int *hi)
{
    *lo = *hi = 0;
    switch (cmd) {
    case LCD_SWRESET: case LCD_SLPIN: case LCD_SLPOUT: case LCD_NORON:
    case LCD_INVOFF: case LCD_INVON: case LCD_DISPOFF: case LCD_DISPON:
        return 1;
    case LCD_CASET: case LCD_RASET: *lo = *hi = 4; return 1;
    case LCD_MADCTL: case LCD_COLMOD: case LCD_GAMSET: *lo = *hi = 1; return 1;
    case LCD_VSCRSADD: *lo = *hi = 2; return 1;
    case LCD_RAMWR: *lo = *hi = -1; return 1;
    default: break;
    }
    if (type == LCD_ILI9341) {
        switch (cmd) {
        case LCD_ILI_PWCTR1: case LCD_ILI_PWCTR2: case LCD_ILI_VMCTR2: case LCD_ILI_3GAMMA:
            *lo = *hi = 1; return 1;
        case LCD_ILI_VMCTR1: case LCD_ILI_FRMCTR1: *lo = *hi = 2; return 1;
        case LCD_ILI_DFUNCTR: *lo = 3; *hi = 4; return 1;   /* 4th (PCDIV) optional */
        case LCD_ILI_GMCTRP1: case LCD_ILI_GMCTRN1: *lo = *hi = 15; return 1;
        default: break;
        }
    }
    return 0;
}

void lcd_model_init(lcd_model *m, int type)
{
    memset(m, 0, sizeof *m);
    m->type = type;
    m->cmd = -1;
    lcd_model_hw_reset(m);
    m->reset_seen = 0;   /* power-on state, not a reset pulse yet */
}

void lcd_model_hw_reset(lcd_model *m)
{
    m->cmd = -1;
    m->nparam = 0;
    m->have_high = 0;
    m->sleeping = 1;
    m->display_on = 0;
    m->inverted = 0;
    m->colmod = 0x66;   /* datasheets' reset default: 18 bit/pixel */
    m->madctl = 0;
    m->xs = 0; m->ys = 0;
    m->xe = 239; m->ye = 319;
    m->reset_seen = 1;
}

/* The last command's parameters are complete: apply it. */
static void finish_command(lcd_model *m)
{
    int lo, hi;
    if (m->cmd < 0)
        return;
    if (m->cmd == LCD_RAMWR) {
        if (m->have_high)
            model_error(m, "RAMWR ended after an odd number of pixel bytes");
        m->cmd = -1;
        return;
    }
    param_range(m->type, m->cmd, &lo, &hi);
    if (m->nparam < lo)
        model_error(m, "command 0x%02X got %d parameter bytes, needs %d", m->cmd, m->nparam, lo);
    if (m->cmd == LCD_CASET || m->cmd == LCD_RASET) {
        int s = (m->param[0] << 8) | m->param[1], e = (m->param[2] << 8) | m->param[3];
        if (s > e)
            model_error(m, "%s start %d > end %d", m->cmd == LCD_CASET ? "CASET" : "RASET", s, e);
        if (m->cmd == LCD_CASET) { m->xs = s; m->xe = e; }
        else { m->ys = s; m->ye = e; }
    } else if (m->cmd == LCD_MADCTL) {
        m->madctl = m->param[0];
    } else if (m->cmd == LCD_COLMOD) {
        m->colmod = m->param[0];
    }
    m->cmd = -1;
}

static void command(lcd_model *m, uint8_t c)
{
    int lo, hi;
    finish_command(m);
    if (m->ncmd < LCD_MODEL_MAX_LOG)
        m->cmd_log[m->ncmd] = c;
    m->ncmd++;
    if (!m->reset_seen)
        model_error(m, "command 0x%02X before any hardware reset pulse", c);
    if (!param_range(m->type, c, &lo, &hi)) {
        model_error(m, "unknown command 0x%02X for %s", c, lcd_panel_type_name(m->type));
        return;
    }
    m->cmd = c;
    m->nparam = 0;
    m->expect = hi;
    switch (c) {
    case LCD_SWRESET: lcd_model_hw_reset(m); m->cmd = LCD_SWRESET; break;
    case LCD_SLPOUT: m->sleeping = 0; break;
    case LCD_SLPIN: m->sleeping = 1; break;
    case LCD_DISPON: m->display_on = 1; break;
    case LCD_DISPOFF: m->display_on = 0; break;
    case LCD_INVON: m->inverted = 1; break;
    case LCD_INVOFF: m->inverted = 0; break;
    case LCD_RAMWR: {
        /* GRAM is 240 columns x 320 pages; MADCTL's MV exchanges them. */
        int cols = (m->madctl & LCD_MADCTL_MV) ? 320 : 240;
        int pages = (m->madctl & LCD_MADCTL_MV) ? 240 : 320;
        if (m->xe >= cols || m->ye >= pages)
            model_error(m, "RAMWR window (%d..%d, %d..%d) outside the %dx%d GRAM",
                        m->xs, m->xe, m->ys, m->ye, cols, pages);
        if (m->sleeping)
            model_error(m, "RAMWR while the controller sleeps (no SLPOUT)");
        if (m->colmod != 0x55)
            model_error(m, "RAMWR with COLMOD 0x%02X, not 0x55 (16 bit/pixel)", m->colmod);
        m->cx = m->xs;
        m->cy = m->ys;
        m->have_high = 0;
        m->window_full = 0;
        break;
    }
    default: break;
    }
}

static void pixel(lcd_model *m, uint16_t v)
{
    if (m->window_full) {
        model_error(m, "pixel beyond the end of the RAMWR window");
        return;
    }
    if (m->cx < LCD_MODEL_DIM && m->cy < LCD_MODEL_DIM) {
        size_t i = (size_t)m->cy * LCD_MODEL_DIM + (size_t)m->cx;
        m->mem[i] = v;
        if (m->hits[i] < 255)
            m->hits[i]++;
    }
    m->pixels++;
    if (++m->cx > m->xe) {
        m->cx = m->xs;
        if (++m->cy > m->ye)
            m->window_full = 1;   /* the chip would wrap to the start: never intended here */
    }
}

void lcd_model_feed(lcd_model *m, int dc, const uint8_t *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (!dc) {
            command(m, b[i]);
            continue;
        }
        if (m->cmd < 0) {
            model_error(m, "data byte 0x%02X with no command (DC high after a complete command)", b[i]);
            continue;
        }
        if (m->cmd == LCD_RAMWR) {
            if (!m->have_high) {
                m->high = b[i];
                m->have_high = 1;
            } else {
                pixel(m, (uint16_t)((m->high << 8) | b[i]));   /* big-endian RGB565 */
                m->have_high = 0;
            }
            continue;
        }
        if (m->nparam >= m->expect) {
            model_error(m, "command 0x%02X: more than %d parameter bytes", m->cmd, m->expect);
            continue;
        }
        m->param[m->nparam++] = b[i];
    }
}

void lcd_model_flush(lcd_model *m) { finish_command(m); }

void lcd_model_frame_start(lcd_model *m) { memset(m->hits, 0, sizeof m->hits); }

uint32_t lcd_model_covered_once(const lcd_model *m, int x0, int y0, int w, int h)
{
    uint32_t n = 0;
    for (int y = y0; y < y0 + h && y < LCD_MODEL_DIM; y++)
        for (int x = x0; x < x0 + w && x < LCD_MODEL_DIM; x++)
            n += m->hits[(size_t)y * LCD_MODEL_DIM + (size_t)x] == 1;
    return n;
}

uint32_t lcd_crc32(uint32_t crc, const uint8_t *p, size_t n)
{
    crc = ~crc;
    while (n--) {
        crc ^= *p++;
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

uint32_t lcd_model_crc(const lcd_model *m, int x0, int y0, int w, int h)
{
    uint32_t crc = 0;
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++) {
            uint8_t be[2] = { 0, 0 };
            if (x < LCD_MODEL_DIM && y < LCD_MODEL_DIM) {
                uint16_t v = m->mem[(size_t)y * LCD_MODEL_DIM + (size_t)x];
                be[0] = (uint8_t)(v >> 8);
                be[1] = (uint8_t)v;
            }
            crc = lcd_crc32(crc, be, 2);
        }
    return crc;
}
