/* ST7789 / ILI9341 protocol: init sequences, rotation, windows, pixels.
   See panel.h for the conventions; the byte stream is what the datasheets'
   4-line serial interface (SCL, SDA, CSX, D/CX) expects.

   Freestanding C99 (no libc, no OS): the Linux port (fxr-lcd) and the
   bare-metal template (ports/template) compile this same file, so it
   formats its few error messages itself and copies nothing with memcpy. */
#include "panel.h"

const char *lcd_panel_type_name(int type)
{
    return type == LCD_ST7789 ? "st7789" : type == LCD_ILI9341 ? "ili9341" : "?";
}

static int same(const char *a, const char *b)
{
    while (*a && *a == *b) { a++; b++; }
    return *a == *b;
}

int lcd_panel_type_from_name(const char *name)
{
    if (same(name, "st7789")) return LCD_ST7789;
    if (same(name, "ili9341")) return LCD_ILI9341;
    return -1;
}

/* A bounded message: text and decimal integers appended, always
   terminated, silently cut at errlen - 1 (as snprintf would). */
typedef struct { char *buf; size_t len, cap; } msg;

static void msg_init(msg *m, char *buf, size_t cap)
{
    m->buf = buf; m->len = 0; m->cap = cap;
    if (cap) buf[0] = 0;
}

static void msg_s(msg *m, const char *s)
{
    while (*s) {
        if (m->len + 1 < m->cap) { m->buf[m->len++] = *s; m->buf[m->len] = 0; }
        s++;
    }
}

static void msg_d(msg *m, int v)
{
    char t[12];
    int i = (int)sizeof t - 1;
    unsigned u = v < 0 ? 0u - (unsigned)v : (unsigned)v;
    t[i] = 0;
    do { t[--i] = (char)('0' + u % 10u); u /= 10u; } while (u);
    if (v < 0) t[--i] = '-';
    msg_s(m, t + i);
}

int lcd_panel_setup(lcd_panel *p, int type, int native_w, int native_h, int rotation,
                    const lcd_bus *bus, char *err, size_t errlen)
{
    int ok = 0;
    msg m;
    msg_init(&m, err, errlen);
    if (type == LCD_ST7789)
        ok = native_w == 240 && (native_h == 240 || native_h == 320);
    else if (type == LCD_ILI9341)
        ok = native_w == 240 && native_h == 320;
    else {
        msg_s(&m, "unknown panel type "); msg_d(&m, type);
        return -1;
    }
    if (!ok) {
        msg_s(&m, lcd_panel_type_name(type)); msg_s(&m, " panels are ");
        msg_s(&m, type == LCD_ST7789 ? "240x240 or 240x320" : "240x320");
        msg_s(&m, ", not "); msg_d(&m, native_w); msg_s(&m, "x"); msg_d(&m, native_h);
        msg_s(&m, " (give the portrait size; --rotate turns it)");
        return -1;
    }
    if (rotation < 0 || rotation > 3) {
        msg_s(&m, "rotation "); msg_d(&m, rotation); msg_s(&m, ": must be 0..3 quarter turns");
        return -1;
    }
    p->x_off = p->y_off = 0;
    p->cmd_bytes = p->data_bytes = 0;
    p->type = type;
    p->native_w = native_w;
    p->native_h = native_h;
    p->rotation = rotation;
    p->width = (rotation & 1) ? native_h : native_w;
    p->height = (rotation & 1) ? native_w : native_h;
    p->bus = bus;
    if (type == LCD_ST7789) {
        /* RGB-ordered glass; rotations as MX/MY/MV combinations. */
        static const uint8_t mad[4] = { 0x00, LCD_MADCTL_MX | LCD_MADCTL_MV,
                                        LCD_MADCTL_MX | LCD_MADCTL_MY, LCD_MADCTL_MY | LCD_MADCTL_MV };
        p->madctl = mad[rotation];
        /* The ST7789 GRAM is 240x320; a 240x240 glass shows rows 0..239 of
           it, so the turns that mirror rows (MY) see it at offset 80. */
        if (native_h == 240) {
            if (rotation == 2) p->y_off = 80;
            if (rotation == 3) p->x_off = 80;
        }
    } else {
        /* ILI9341 modules are BGR glass, and its scan starts mirrored in x. */
        static const uint8_t mad[4] = { LCD_MADCTL_MX | LCD_MADCTL_BGR, LCD_MADCTL_MV | LCD_MADCTL_BGR,
                                        LCD_MADCTL_MY | LCD_MADCTL_BGR,
                                        LCD_MADCTL_MX | LCD_MADCTL_MY | LCD_MADCTL_MV | LCD_MADCTL_BGR };
        p->madctl = mad[rotation];
    }
    return 0;
}

int lcd_panel_set_offset(lcd_panel *p, int x_off, int y_off, char *err, size_t errlen)
{
    /* both controllers: 240 columns x 320 rows, exchanged by MADCTL MV */
    int cols = (p->madctl & LCD_MADCTL_MV) ? 320 : 240, rows = (p->madctl & LCD_MADCTL_MV) ? 240 : 320;
    if (x_off < 0 || y_off < 0 || x_off + p->width > cols || y_off + p->height > rows) {
        msg m;
        msg_init(&m, err, errlen);
        msg_s(&m, "offset "); msg_d(&m, x_off); msg_s(&m, ","); msg_d(&m, y_off);
        msg_s(&m, " puts the "); msg_d(&m, p->width); msg_s(&m, "x"); msg_d(&m, p->height);
        msg_s(&m, " window outside the controller's "); msg_d(&m, cols); msg_s(&m, "x"); msg_d(&m, rows);
        msg_s(&m, " memory");
        return -1;
    }
    p->x_off = x_off;
    p->y_off = y_off;
    return 0;
}

int lcd_panel_command(lcd_panel *p, uint8_t cmd, const uint8_t *params, size_t n)
{
    int r = p->bus->write(p->bus->ctx, 0, &cmd, 1);
    if (r) return r;
    p->cmd_bytes += 1;
    if (n) {
        r = p->bus->write(p->bus->ctx, 1, params, n);
        if (r) return r;
        p->data_bytes += n;
    }
    return 0;
}

static int delay(lcd_panel *p, uint32_t ms) { return p->bus->delay_ms(p->bus->ctx, ms); }

/* A command table: cmd, number of parameters, parameters, delay after (ms). */
typedef struct { uint8_t cmd, n; uint8_t arg[15]; uint16_t wait_ms; } lcd_step;

/* ST7789V: after SWRESET the registers hold usable defaults (porch, gate,
   VCOM, gamma), so the sequence only wakes it and sets the pixel format,
   as the ST7789V datasheet's power-on flow (9.1.3) does. */
static const lcd_step st7789_init[] = {
    { LCD_SWRESET, 0, {0}, LCD_T_SWRESET_MS },
    { LCD_SLPOUT, 0, {0}, LCD_T_SLPOUT_MS },
    { LCD_COLMOD, 1, {0x55}, 10 },           /* 65K colours, 16 bit/pixel */
    { LCD_MADCTL, 1, {0}, 0 },               /* filled from the rotation */
    { LCD_INVON, 0, {0}, 0 },                /* IPS glass: inversion on shows true colours */
    { LCD_NORON, 0, {0}, 10 },
    { LCD_DISPON, 0, {0}, 10 },
};

/* ILI9341: power, VCOM, frame rate and gamma as the datasheet's reference
   values (its section 8.3 defaults with the common module's VCOM), then
   wake-up.  Only documented commands (no vendor 0xEF/0xCF/0xED ones). */
static const lcd_step ili9341_init[] = {
    { LCD_SWRESET, 0, {0}, LCD_T_SWRESET_MS },
    { LCD_ILI_PWCTR1, 1, {0x23}, 0 },        /* GVDD 4.6 V */
    { LCD_ILI_PWCTR2, 1, {0x10}, 0 },
    { LCD_ILI_VMCTR1, 2, {0x3E, 0x28}, 0 },  /* VCOMH 4.25 V, VCOML -1.5 V */
    { LCD_ILI_VMCTR2, 1, {0x86}, 0 },
    { LCD_MADCTL, 1, {0}, 0 },               /* filled from the rotation */
    { LCD_VSCRSADD, 2, {0x00, 0x00}, 0 },
    { LCD_COLMOD, 1, {0x55}, 0 },            /* 16 bit/pixel */
    { LCD_ILI_FRMCTR1, 2, {0x00, 0x18}, 0 }, /* 79 Hz */
    { LCD_ILI_DFUNCTR, 3, {0x08, 0x82, 0x27}, 0 },
    { LCD_ILI_3GAMMA, 1, {0x00}, 0 },
    { LCD_GAMSET, 1, {0x01}, 0 },
    { LCD_ILI_GMCTRP1, 15, {0x0F, 0x31, 0x2B, 0x0C, 0x0E, 0x08, 0x4E, 0xF1, 0x37, 0x07, 0x10, 0x03, 0x0E, 0x09, 0x00}, 0 },
    { LCD_ILI_GMCTRN1, 15, {0x00, 0x0E, 0x14, 0x03, 0x11, 0x07, 0x31, 0xC1, 0x48, 0x08, 0x0F, 0x0C, 0x31, 0x36, 0x0F}, 0 },
    { LCD_SLPOUT, 0, {0}, LCD_T_SLPOUT_MS },
    { LCD_NORON, 0, {0}, 10 },
    { LCD_DISPON, 0, {0}, 10 },
};

int lcd_panel_init(lcd_panel *p)
{
    const lcd_step *seq = p->type == LCD_ST7789 ? st7789_init : ili9341_init;
    size_t n = p->type == LCD_ST7789 ? sizeof st7789_init / sizeof st7789_init[0]
                                     : sizeof ili9341_init / sizeof ili9341_init[0];
    int r;
    /* Reset pulse: high (idle), low, high, then wait for the controller. */
    if ((r = p->bus->set_line(p->bus->ctx, LCD_LINE_RESET, 1))) return r;
    if ((r = delay(p, 1))) return r;
    if ((r = p->bus->set_line(p->bus->ctx, LCD_LINE_RESET, 0))) return r;
    if ((r = delay(p, LCD_T_RESET_LOW_MS))) return r;
    if ((r = p->bus->set_line(p->bus->ctx, LCD_LINE_RESET, 1))) return r;
    if ((r = delay(p, LCD_T_RESET_MS))) return r;
    for (size_t i = 0; i < n; i++) {
        uint8_t arg[15];
        for (size_t k = 0; k < sizeof arg; k++)
            arg[k] = seq[i].arg[k];
        if (seq[i].cmd == LCD_MADCTL)
            arg[0] = p->madctl;
        if ((r = lcd_panel_command(p, seq[i].cmd, arg, seq[i].n))) return r;
        if (seq[i].wait_ms && (r = delay(p, seq[i].wait_ms))) return r;
    }
    return 0;
}

int lcd_panel_backlight(lcd_panel *p, int on) { return p->bus->set_line(p->bus->ctx, LCD_LINE_BL, on ? 1 : 0); }
int lcd_panel_frame_begin(lcd_panel *p) { return p->bus->set_line(p->bus->ctx, LCD_LINE_PROBE, 1); }
int lcd_panel_frame_end(lcd_panel *p) { return p->bus->set_line(p->bus->ctx, LCD_LINE_PROBE, 0); }

int lcd_panel_window(lcd_panel *p, int x0, int y0, int x1, int y1)
{
    uint8_t a[4];
    int r;
    if (x0 < 0 || y0 < 0 || x1 < x0 || y1 < y0 || x1 >= p->width || y1 >= p->height)
        return -22;   /* -EINVAL: never address outside the glass */
    x0 += p->x_off; x1 += p->x_off;
    y0 += p->y_off; y1 += p->y_off;
    a[0] = (uint8_t)(x0 >> 8); a[1] = (uint8_t)x0; a[2] = (uint8_t)(x1 >> 8); a[3] = (uint8_t)x1;
    if ((r = lcd_panel_command(p, LCD_CASET, a, 4))) return r;
    a[0] = (uint8_t)(y0 >> 8); a[1] = (uint8_t)y0; a[2] = (uint8_t)(y1 >> 8); a[3] = (uint8_t)y1;
    if ((r = lcd_panel_command(p, LCD_RASET, a, 4))) return r;
    return lcd_panel_command(p, LCD_RAMWR, NULL, 0);
}

static int send_data(lcd_panel *p, const uint8_t *d, size_t n, size_t max_write)
{
    while (n) {
        size_t k = n < max_write ? n : max_write;
        int r = p->bus->write(p->bus->ctx, 1, d, k);
        if (r) return r;
        p->data_bytes += k;
        d += k;
        n -= k;
    }
    return 0;
}

int lcd_panel_band(lcd_panel *p, int y0, int rows, const uint8_t *rgb565be, size_t stride,
                   size_t max_write)
{
    size_t row_bytes = (size_t)p->width * 2;
    int r;
    if (rows <= 0 || max_write == 0 || stride < row_bytes)
        return -22;
    if ((r = lcd_panel_window(p, 0, y0, p->width - 1, y0 + rows - 1)))
        return r;
    if (stride == row_bytes)   /* packed band: one stream, fewest transfers */
        return send_data(p, rgb565be, row_bytes * (size_t)rows, max_write);
    for (int i = 0; i < rows; i++)
        if ((r = send_data(p, rgb565be + (size_t)i * stride, row_bytes, max_write)))
            return r;
    return 0;
}
