/* fxr linux-lcd: a model of an ST7789 / ILI9341 controller that decodes the
 * byte stream + DC levels the way the chip does, for the tests (host
 * protocol tests and the VM checker).
 *
 * It keeps the controller's memory in its address space (columns x pages as
 * set by CASET/RASET, i.e. after MADCTL's row/column exchange) and records
 * every protocol error: a parameter with no command, a wrong parameter count,
 * an unknown command, pixels outside RAMWR or beyond the window, an odd
 * number of pixel bytes, a pixel written twice in one frame.  It does not
 * model the glass (MADCTL's mapping to physical rows is checked by value).
 */
#ifndef FXR_LCD_PANEL_MODEL_H
#define FXR_LCD_PANEL_MODEL_H

#include <stddef.h>
#include <stdint.h>

#define LCD_MODEL_DIM 320          /* GRAM is at most 240x320; both axes 320 covers MV */
#define LCD_MODEL_MAX_LOG 256      /* commands remembered in order */

typedef struct {
    int type;                      /* LCD_ST7789 / LCD_ILI9341 */
    uint16_t mem[LCD_MODEL_DIM * LCD_MODEL_DIM];   /* RGB565 values, [page * DIM + column] */
    uint8_t hits[LCD_MODEL_DIM * LCD_MODEL_DIM];   /* writes per pixel since lcd_model_frame_start */
    /* decoder state */
    int cmd;                       /* current command, -1 none */
    int expect;                    /* parameters it takes, -1 = pixel stream (RAMWR) */
    int nparam;
    uint8_t param[16];
    int xs, xe, ys, ye;            /* window (inclusive, GRAM coordinates) */
    int cx, cy;                    /* write pointer */
    int have_high; uint8_t high;   /* first byte of a pixel seen */
    int window_full;               /* the pointer wrapped past the window end */
    /* controller registers */
    int reset_seen, sleeping, display_on, inverted, colmod, madctl;
    /* results */
    uint64_t pixels;               /* pixels written (total) */
    uint32_t ncmd;
    uint8_t cmd_log[LCD_MODEL_MAX_LOG];
    int errors;
    char first_error[200];
} lcd_model;

/* Power-on/hardware-reset state of a controller of this type. */
void lcd_model_init(lcd_model *m, int type);
/* RESET line low then high (resets registers, memory keeps its content). */
void lcd_model_hw_reset(lcd_model *m);
/* Bytes on the wire with DC at dc. */
void lcd_model_feed(lcd_model *m, int dc, const uint8_t *b, size_t n);
/* End of the byte stream (or of a frame): checks the last command's count. */
void lcd_model_flush(lcd_model *m);
/* Forget the per-pixel write counts (a new frame starts). */
void lcd_model_frame_start(lcd_model *m);
/* Counts pixels of the rectangle written exactly once since frame_start. */
uint32_t lcd_model_covered_once(const lcd_model *m, int x0, int y0, int w, int h);
/* CRC-32 (IEEE, as zlib) of the rectangle as RGB565 big-endian rows. */
uint32_t lcd_model_crc(const lcd_model *m, int x0, int y0, int w, int h);

/* CRC-32 (IEEE 802.3, reflected 0xEDB88320, as zlib's crc32()). */
uint32_t lcd_crc32(uint32_t crc, const uint8_t *p, size_t n);

#endif /* FXR_LCD_PANEL_MODEL_H */
