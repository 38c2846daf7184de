/* fxr linux-lcd: built-in frame sources, drawn band by band.
 *
 * A frame source fills one band of an RGB565_BE fxr_framebuffer at a time
 * and calls the band callback (fxr_band_fn, the same one fxr_render() calls)
 * after each band, so fxr-lcd pushes example bands and fxr_render() scene
 * bands to the panel the same way.  Frames are deterministic functions of the frame
 * number: the host computes the same CRC the VM test decodes from SPI.
 *
 *   pattern  colour bars, a grey ramp, a 1-pixel border and a square that
 *            moves 7 pixels per frame (tests every pixel and the edges)
 *   cube     a rotating wireframe cube: fxr_mat4_rotate, fxr_mat4_look_at,
 *            fxr_projection_perspective, fxr_project from the core
 */
#ifndef FXR_LCD_FRAMES_H
#define FXR_LCD_FRAMES_H

#include <stdint.h>

#include "fxr/render.h"

enum { LCD_EXAMPLE_PATTERN = 0, LCD_EXAMPLE_CUBE = 1, LCD_EXAMPLE_COUNT = 2 };

/* Index of an example name, -1 if unknown. */
int lcd_example_find(const char *name);
const char *lcd_example_name(int example);

/* Renders frame `frame` of the example at width x height into the band
   buffer `band` (color, width, height = rows per band, stride, format
   FXR_FMT_RGB565_BE), calling cb after each band with the rows it holds
   (the last band may be shorter).  Returns 0, or a negative FXR_ERR_* when
   the band is unusable. */
int lcd_example_render(int example, uint32_t frame, int32_t width, int32_t height,
                       fxr_framebuffer *band, fxr_band_fn cb, void *user);
/* The same in two-buffer mode, as fxr_render() does it with
   fxr_target.color2/buffer_wait: band n is drawn into band->color (n even)
   or color2 (n odd, same stride and rows), after wait(user, buffer) has
   returned.  color2 == NULL: lcd_example_render.  band->color is the first
   buffer again on return. */
int lcd_example_render2(int example, uint32_t frame, int32_t width, int32_t height,
                        fxr_framebuffer *band, void *color2, fxr_buffer_wait_fn wait,
                        fxr_band_fn cb, void *user);

/* Stores one colour in an RGB565_BE band (8-bit channels, truncated to 5:6:5
   like fxr_fb_put without dithering).  Coordinates outside are ignored. */
void lcd_put565be(const fxr_framebuffer *fb, int32_t x, int32_t row, int r, int g, int b);

#endif /* FXR_LCD_FRAMES_H */
