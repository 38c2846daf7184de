/* lcd_gpio.h on libgpiod 1.x (the v1 API: gpiod_chip_open_lookup,
   gpiod_line_request_output, one request per line). */
#define _POSIX_C_SOURCE 200809L
#include "lcd_gpio.h"

#include <errno.h>
#include <gpiod.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct lcd_gpio_chip { struct gpiod_chip *chip; char name[64]; };
struct lcd_gpio_line { struct gpiod_line *line; };

const char *lcd_gpio_backend(void)
{
    static char s[48];
    snprintf(s, sizeof s, "libgpiod %s", gpiod_version_string());
    return s;
}

int lcd_gpio_open(lcd_gpio_chip **out, const char *name, char *err, size_t errlen)
{
    struct gpiod_chip *c;
    lcd_gpio_chip *g;
    errno = 0;
    c = gpiod_chip_open_lookup(name);
    if (!c) {
        int e = errno ? errno : ENOENT;
        if (e == ENOENT)
            snprintf(err, errlen, "gpio chip '%s': no such chip (ENOENT); gpiodetect lists the chips", name);
        else if (e == ENOTTY || e == ENODEV)
            snprintf(err, errlen, "gpio chip '%s': not a GPIO chip (%s): it is not a /dev/gpiochipN "
                     "character device", name, e == ENOTTY ? "ENOTTY" : "ENODEV");
        else if (e == EACCES || e == EPERM)
            snprintf(err, errlen, "gpio chip '%s': permission denied (%s): run as root or join the gpio group",
                     name, strerror(e));
        else
            snprintf(err, errlen, "gpio chip '%s': cannot open: %s", name, strerror(e));
        return -e;
    }
    g = calloc(1, sizeof *g);
    if (!g) {
        gpiod_chip_close(c);
        snprintf(err, errlen, "out of memory");
        return -ENOMEM;
    }
    g->chip = c;
    snprintf(g->name, sizeof g->name, "%s [%s]", gpiod_chip_name(c), gpiod_chip_label(c));
    *out = g;
    return 0;
}

int lcd_gpio_request_output(lcd_gpio_line **out, lcd_gpio_chip *chip, const char *spec,
                            const char *role, const char *consumer, int initial,
                            char *err, size_t errlen)
{
    struct gpiod_line *l;
    lcd_gpio_line *g;
    char *end;
    long off;
    errno = 0;
    off = strtol(spec, &end, 10);
    if (*spec && *end == '\0') {
        if (off < 0 || off > 0xFFFF) {
            snprintf(err, errlen, "%s: %s line offset %s out of range: the chip has %u lines (EINVAL)",
                     chip->name, role, spec, gpiod_chip_num_lines(chip->chip));
            return -EINVAL;
        }
        l = gpiod_chip_get_line(chip->chip, (unsigned)off);
        if (!l) {
            int e = errno ? errno : EINVAL;
            if (e == EINVAL)
                snprintf(err, errlen, "%s: %s line offset %ld out of range: the chip has %u lines (EINVAL)",
                         chip->name, role, off, gpiod_chip_num_lines(chip->chip));
            else
                snprintf(err, errlen, "%s: %s line %ld: %s", chip->name, role, off, strerror(e));
            return -e;
        }
    } else {
        l = gpiod_chip_find_line(chip->chip, spec);
        if (!l) {
            int e = errno ? errno : ENOENT;
            snprintf(err, errlen, "%s: no line named '%s' for %s (%s)", chip->name, spec, role,
                     e == ENOENT ? "ENOENT" : strerror(e));
            return -e;
        }
    }
    errno = 0;
    if (gpiod_line_request_output(l, consumer, initial ? 1 : 0) < 0) {
        int e = errno ? errno : EIO;
        if (e == EBUSY) {
            const char *who;
            gpiod_line_update(l);
            who = gpiod_line_consumer(l);
            snprintf(err, errlen, "%s: %s line %u busy: requested by '%s' (EBUSY)", chip->name, role,
                     gpiod_line_offset(l), who ? who : "another consumer");
        } else {
            snprintf(err, errlen, "%s: %s line %u: cannot request as output: %s", chip->name, role,
                     gpiod_line_offset(l), strerror(e));
        }
        return -e;
    }
    g = calloc(1, sizeof *g);
    if (!g) {
        gpiod_line_release(l);
        snprintf(err, errlen, "out of memory");
        return -ENOMEM;
    }
    g->line = l;
    *out = g;
    return 0;
}

int lcd_gpio_set(lcd_gpio_line *line, int value)
{
    if (gpiod_line_set_value(line->line, value ? 1 : 0) < 0)
        return errno ? -errno : -EIO;
    return 0;
}

void lcd_gpio_release(lcd_gpio_line *line)
{
    if (!line) return;
    gpiod_line_release(line->line);
    free(line);
}

void lcd_gpio_close(lcd_gpio_chip *chip)
{
    if (!chip) return;
    gpiod_chip_close(chip->chip);
    free(chip);
}
