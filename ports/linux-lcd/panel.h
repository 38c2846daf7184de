/* fxr linux-lcd: the panel protocol layer for ST7789 and ILI9341 SPI panels.
 *
 * Freestanding C99 (no libc, no OS calls; ports/template builds it for bare
 * metal): everything reaches the wire through an
 * lcd_bus (bytes with the DC level, the RESET/BL/PROBE lines, delays), so
 * the same code drives spidev + libgpiod on Linux and a recording bus in the
 * host tests.  Conventions:
 *   - DC low (0) = the byte is a command, DC high (1) = parameter or pixel
 *     data; every command is sent as its own 1-byte write with DC low;
 *   - pixels are RGB565 big-endian (high byte first), the MIPI DBI
 *     COLMOD 0x55 "16 bit/pixel" order both controllers take on SPI;
 *   - coordinates are logical (after rotation), x right, y down, windows
 *     inclusive as in CASET/RASET; the panel adds its GRAM offset;
 *   - functions return 0 or the bus's negative errno; none allocate.
 */
#ifndef FXR_LCD_PANEL_H
#define FXR_LCD_PANEL_H

#include <stddef.h>
#include <stdint.h>

enum { LCD_ST7789 = 0, LCD_ILI9341 = 1 };
enum { LCD_LINE_RESET = 0, LCD_LINE_BL = 1, LCD_LINE_PROBE = 2 };

/* MIPI DCS / controller command bytes used here (ST7789V and ILI9341
   datasheets, "System Function Command" tables). */
enum {
    LCD_SWRESET = 0x01, LCD_SLPIN = 0x10, LCD_SLPOUT = 0x11, LCD_NORON = 0x13,
    LCD_INVOFF = 0x20, LCD_INVON = 0x21, LCD_GAMSET = 0x26, LCD_DISPOFF = 0x28,
    LCD_DISPON = 0x29, LCD_CASET = 0x2A, LCD_RASET = 0x2B, LCD_RAMWR = 0x2C,
    LCD_MADCTL = 0x36, LCD_VSCRSADD = 0x37, LCD_COLMOD = 0x3A,
    /* ILI9341 extended commands (datasheet section 8.3) */
    LCD_ILI_FRMCTR1 = 0xB1, LCD_ILI_DFUNCTR = 0xB6, LCD_ILI_PWCTR1 = 0xC0,
    LCD_ILI_PWCTR2 = 0xC1, LCD_ILI_VMCTR1 = 0xC5, LCD_ILI_VMCTR2 = 0xC7,
    LCD_ILI_GMCTRP1 = 0xE0, LCD_ILI_GMCTRN1 = 0xE1, LCD_ILI_3GAMMA = 0xF2
};

/* MADCTL bits (both controllers): row/column order, exchange, BGR. */
enum { LCD_MADCTL_MY = 0x80, LCD_MADCTL_MX = 0x40, LCD_MADCTL_MV = 0x20, LCD_MADCTL_BGR = 0x08 };

/* Delays the datasheets require (ms), used by the init sequence and checked
   by the tests: RESX low >= 10 us (we hold 10 ms), 120 ms after reset
   release or SWRESET before SLPOUT, 120 ms after SLPOUT before the next
   sleep command (and ST7789's 5 ms before any command; we wait the 120). */
enum { LCD_T_RESET_LOW_MS = 10, LCD_T_RESET_MS = 120, LCD_T_SWRESET_MS = 150, LCD_T_SLPOUT_MS = 120 };

typedef struct {
    void *ctx;
    /* n bytes with DC at dc (0 command, 1 data).  n >= 1. */
    int (*write)(void *ctx, int dc, const uint8_t *bytes, size_t n);
    /* LCD_LINE_*; the bus ignores lines it has none of (PROBE optional). */
    int (*set_line)(void *ctx, int line, int value);
    int (*delay_ms)(void *ctx, uint32_t ms);
} lcd_bus;

typedef struct {
    int type;                   /* LCD_ST7789 / LCD_ILI9341 */
    int native_w, native_h;     /* panel size in its portrait orientation */
    int rotation;               /* 0..3 quarter turns */
    int width, height;          /* logical size after rotation */
    int x_off, y_off;           /* GRAM offset added to logical coordinates */
    uint8_t madctl;             /* MADCTL value for the rotation */
    const lcd_bus *bus;
    uint64_t cmd_bytes, data_bytes;  /* sent so far (statistics) */
} lcd_panel;

/* Name of a type ("st7789") and the reverse (-1 if unknown). */
const char *lcd_panel_type_name(int type);
int lcd_panel_type_from_name(const char *name);

/* Checks the type/size/rotation combination and fills p.  Sizes: ST7789
   240x240 or 240x320, ILI9341 240x320 (native portrait WxH).  Returns 0, or
   -1 with a one-line reason in err. */
int lcd_panel_setup(lcd_panel *p, int type, int native_w, int native_h, int rotation,
                    const lcd_bus *bus, char *err, size_t errlen);

/* Overrides the GRAM offset for modules whose glass sits elsewhere in the
   controller's 240x320 memory.  Returns 0, or -1 with a reason when the
   shifted window leaves the memory. */
int lcd_panel_set_offset(lcd_panel *p, int x_off, int y_off, char *err, size_t errlen);

/* Hardware reset pulse (RESET low, then high) and the init sequence; the
   display is on and in 16-bit colour afterwards.  Backlight unchanged. */
int lcd_panel_init(lcd_panel *p);
int lcd_panel_backlight(lcd_panel *p, int on);
/* PROBE high at frame start, low at frame end (for a logic analyser). */
int lcd_panel_frame_begin(lcd_panel *p);
int lcd_panel_frame_end(lcd_panel *p);
/* CASET, RASET, RAMWR for the inclusive logical window; then pixels. */
int lcd_panel_window(lcd_panel *p, int x0, int y0, int x1, int y1);
/* Sends one band: rows [y0, y0 + rows) of the full width, each row `stride`
   bytes apart in `rgb565be`.  Contiguous rows go out in writes of at most
   max_write bytes (the transport's transfer size). */
int lcd_panel_band(lcd_panel *p, int y0, int rows, const uint8_t *rgb565be, size_t stride,
                   size_t max_write);

/* One command with its parameters (DC low for the command, high for the
   rest); exposed for the tests and for tools. */
int lcd_panel_command(lcd_panel *p, uint8_t cmd, const uint8_t *params, size_t n);

#endif /* FXR_LCD_PANEL_H */
