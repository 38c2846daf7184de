/* fxr linux-lcd: the GPIO lines fxr-lcd drives (DC, RESET, BL, PROBE),
 * behind a small interface so the libgpiod version stays in one file.
 *
 * lcd_gpio_v1.c implements it with libgpiod 1.x (Debian 12: 1.6.3, the v1
 * API); the build is pinned to 1.x (build.mk checks pkg-config).  A 2.x
 * build would add lcd_gpio_v2.c with gpiod_chip_request_lines().
 *
 * Each line is requested on its own: with a v1 bulk request,
 * gpiod_line_set_value() on one line of the group was measured to write the
 * group's first line and zero the others.
 *
 * Errors return a negative errno and a one-line message naming the device
 * and the line (ENOENT no such chip or line name, ENOTTY/ENODEV not a GPIO
 * chip, EINVAL offset out of range, EBUSY line used by another consumer).
 */
#ifndef FXR_LCD_GPIO_H
#define FXR_LCD_GPIO_H

#include <stddef.h>

typedef struct lcd_gpio_chip lcd_gpio_chip;
typedef struct lcd_gpio_line lcd_gpio_line;

/* name: "gpiochip0", "/dev/gpiochip0", a chip label or a number. */
int lcd_gpio_open(lcd_gpio_chip **out, const char *name, char *err, size_t errlen);
/* spec: a line offset ("24") or a line name ("DC").  role names the line in
   messages ("DC").  The line becomes an output driving `initial`. */
int lcd_gpio_request_output(lcd_gpio_line **out, lcd_gpio_chip *chip, const char *spec,
                            const char *role, const char *consumer, int initial,
                            char *err, size_t errlen);
int lcd_gpio_set(lcd_gpio_line *line, int value);
void lcd_gpio_release(lcd_gpio_line *line);
void lcd_gpio_close(lcd_gpio_chip *chip);
/* "libgpiod 1.6.3" */
const char *lcd_gpio_backend(void);

#endif
