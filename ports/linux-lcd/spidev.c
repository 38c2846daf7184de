/* spidev transport (spidev.h). */
#define _POSIX_C_SOURCE 200809L
#include "spidev.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

/* spidev's bufsiz (bytes per message), 0 if unknown. */
static unsigned long spidev_bufsiz(void)
{
    unsigned long v = 0;
    FILE *f = fopen("/sys/module/spidev/parameters/bufsiz", "r");
    if (f) {
        if (fscanf(f, "%lu", &v) != 1) v = 0;
        fclose(f);
    }
    return v;
}

int lcd_spi_open(lcd_spi *s, const char *path, uint32_t speed_hz, int spi_mode, size_t xfer, char *err, size_t errlen)
{
    uint8_t mode = (uint8_t)(spi_mode & 3), bits = 8;   /* SPI_MODE_0..3 = CPOL/CPHA bits */
    unsigned long bufsiz;
    memset(s, 0, sizeof *s);
    s->fd = -1;
    snprintf(s->path, sizeof s->path, "%s", path);
    if (xfer == 0) {
        snprintf(err, errlen, "%s: transfer size must be >= 1 byte", path);
        return -EINVAL;
    }
    s->fd = open(path, O_RDWR | O_CLOEXEC);
    if (s->fd < 0) {
        int e = errno;
        if (e == ENOENT)
            snprintf(err, errlen, "%s: no such SPI device (ENOENT): enable SPI (Raspberry Pi: "
                     "dtparam=spi=on) so spidev creates /dev/spidevB.C", path);
        else
            snprintf(err, errlen, "%s: cannot open SPI device: %s", path, strerror(e));
        return -e;
    }
    if (ioctl(s->fd, SPI_IOC_WR_MODE, &mode) < 0) {
        int e = errno;
        snprintf(err, errlen, "%s: not a spidev device (%s)", path, e == ENOTTY ? "ENOTTY" : strerror(e));
        close(s->fd);
        s->fd = -1;
        return -e;
    }
    if (ioctl(s->fd, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0
        || ioctl(s->fd, SPI_IOC_WR_MAX_SPEED_HZ, &speed_hz) < 0) {
        int e = errno;
        snprintf(err, errlen, "%s: controller refuses 8-bit words at %u Hz: %s", path,
                 (unsigned)speed_hz, strerror(e));
        close(s->fd);
        s->fd = -1;
        return -e;
    }
    uint8_t got = 0xFF;
    errno = 0;
    if (ioctl(s->fd, SPI_IOC_RD_MODE, &got) < 0 || got != mode) {
        int e = errno ? errno : EINVAL;
        snprintf(err, errlen, "%s: controller does not keep SPI mode %d", path, spi_mode);
        close(s->fd);
        s->fd = -1;
        return -e;
    }
    bufsiz = spidev_bufsiz();
    if (bufsiz && xfer > bufsiz) {
        snprintf(err, errlen, "%s: transfer size %zu exceeds spidev's bufsiz %lu (use --xfer %lu or "
                 "boot with spidev.bufsiz=%zu)", path, xfer, bufsiz, bufsiz, xfer);
        close(s->fd);
        s->fd = -1;
        return -EMSGSIZE;
    }
    s->speed_hz = speed_hz;
    s->xfer = xfer;
    return 0;
}

int lcd_spi_write(lcd_spi *s, const uint8_t *b, size_t n)
{
    while (n) {
        struct spi_ioc_transfer t;
        size_t k = n < s->xfer ? n : s->xfer;
        memset(&t, 0, sizeof t);
        t.tx_buf = (uint64_t)(uintptr_t)b;
        t.len = (uint32_t)k;
        t.speed_hz = s->speed_hz;
        t.bits_per_word = 8;
        if (ioctl(s->fd, SPI_IOC_MESSAGE(1), &t) < 0)
            return -errno;
        s->transfers++;
        b += k;
        n -= k;
    }
    return 0;
}

void lcd_spi_close(lcd_spi *s)
{
    if (s->fd >= 0)
        close(s->fd);
    s->fd = -1;
}
