/* ports/template's board functions for a Raspberry Pi Pico (RP2040) with an
 * ST7789 240x240 module on SPI0 -- NOT BUILT HERE (no Pico SDK on the
 * machine that tests fxr; docs/integration.md).  Pins (change to yours):
 *   GP18 SCK, GP19 MOSI (SPI0), GP17 CS (held low: the panel is alone on
 *   the bus), GP20 DC, GP21 RESET, GP22 backlight.
 * Pixels go out by one DMA channel paced by the SPI's TX DREQ; its
 * completion interrupt waits for the last bits to leave the shifter, then
 * frees the buffer (lcd_sink_dma_done).
 */
#include "pico/stdlib.h"
#include "hardware/dma.h"
#include "hardware/irq.h"
#include "hardware/spi.h"

#include "board.h"
#include "lcd_sink.h"

#define PIN_SCK 18
#define PIN_MOSI 19
#define PIN_CS 17
#define PIN_DC 20
#define PIN_RST 21
#define PIN_BL 22
#define SPI_HZ (40 * 1000 * 1000)   /* spi_init picks the nearest rate the divider gives */

static int dma_ch = -1;

static void drain_rx(void)
{
    while (spi_is_readable(spi0))
        (void)spi_get_hw(spi0)->dr;
    spi_get_hw(spi0)->icr = SPI_SSPICR_RORIC_BITS;   /* TX-only: RX overran, harmless */
}

static void dma_done_irq(void)
{
    if (dma_hw->ints0 & (1u << dma_ch)) {
        dma_hw->ints0 = 1u << dma_ch;
        while (spi_is_busy(spi0))               /* the FIFO's last bytes are still shifting */
            tight_loop_contents();
        drain_rx();
        lcd_sink_dma_done();
    }
}

int board_init(void)
{
    spi_init(spi0, SPI_HZ);
    spi_set_format(spi0, 8, SPI_CPOL_0, SPI_CPHA_0, SPI_MSB_FIRST);
    gpio_set_function(PIN_SCK, GPIO_FUNC_SPI);
    gpio_set_function(PIN_MOSI, GPIO_FUNC_SPI);
    const uint pins[] = { PIN_CS, PIN_DC, PIN_RST, PIN_BL };
    for (unsigned i = 0; i < sizeof pins / sizeof pins[0]; i++) {
        gpio_init(pins[i]);
        gpio_set_dir(pins[i], GPIO_OUT);
        gpio_put(pins[i], pins[i] == PIN_RST);  /* RESET idle high, the rest low (CS asserted) */
    }
    dma_ch = dma_claim_unused_channel(true);
    dma_channel_config c = dma_channel_get_default_config(dma_ch);
    channel_config_set_transfer_data_size(&c, DMA_SIZE_8);
    channel_config_set_dreq(&c, spi_get_dreq(spi0, true));
    channel_config_set_read_increment(&c, true);
    channel_config_set_write_increment(&c, false);
    dma_channel_configure(dma_ch, &c, &spi_get_hw(spi0)->dr, NULL, 0, false);
    dma_channel_set_irq0_enabled(dma_ch, true);
    irq_set_exclusive_handler(DMA_IRQ_0, dma_done_irq);
    irq_set_enabled(DMA_IRQ_0, true);
    return 0;
}

void board_pin(int pin, int level)
{
    gpio_put(pin == BOARD_PIN_DC ? PIN_DC : pin == BOARD_PIN_RESET ? PIN_RST : PIN_BL, level != 0);
}

int board_spi_write(const uint8_t *bytes, size_t n)
{
    spi_write_blocking(spi0, bytes, n);         /* returns once the bytes are out */
    return 0;
}

int board_spi_write_dma(const uint8_t *bytes, size_t n)
{
    dma_channel_transfer_from_buffer_now(dma_ch, bytes, n);
    return 0;
}

void board_idle(void)
{
    /* Busy-wait: a bare __wfi() here could sleep through an interrupt that
       fired between the sink's check and the instruction. */
    tight_loop_contents();
}

void board_delay_ms(uint32_t ms)
{
    sleep_ms(ms);
}
