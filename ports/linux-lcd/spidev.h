/* fxr linux-lcd: the SPI transport, Linux spidev (/dev/spidevB.C).
 * Writes go out as SPI_IOC_MESSAGE(1) transfers of at most `xfer` bytes at
 * `speed` Hz in SPI mode `mode` (0..3), 8 bits per word; spidev refuses messages larger than
 * its bufsiz module parameter (4096 by default), which lcd_spi_open checks. */
#ifndef FXR_LCD_SPIDEV_H
#define FXR_LCD_SPIDEV_H

#include <stddef.h>
#include <stdint.h>

typedef struct {
    int fd;
    uint32_t speed_hz;
    size_t xfer;           /* largest transfer */
    char path[128];
    uint64_t transfers;    /* statistics */
} lcd_spi;

int lcd_spi_open(lcd_spi *s, const char *path, uint32_t speed_hz, int mode, size_t xfer, char *err, size_t errlen);
int lcd_spi_write(lcd_spi *s, const uint8_t *b, size_t n);   /* 0 or -errno */
void lcd_spi_close(lcd_spi *s);

#endif
