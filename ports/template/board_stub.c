/* ports/template: stub board functions -- REPLACE THIS FILE for your MCU.
 * Each stub says what the real one does; as they stand they drive nothing,
 * so the template compiles and links (make test-template) without an SDK.
 */
#include "board.h"
#include "lcd_sink.h"

int board_init(void)
{
    /* e.g. spi_init(spi0, 40000000); gpio_set_function(...); dma_claim_unused_channel(true);
       irq_set_exclusive_handler(DMA_IRQ_0, handler)  (ports/pico/board_pico.c does all of it) */
    return 0;
}

void board_pin(int pin, int level)
{
    /* e.g. gpio_put(PIN_DC, level) (Pico SDK), HAL_GPIO_WritePin(...) (STM32 HAL) */
    (void)pin; (void)level;
}

int board_spi_write(const uint8_t *bytes, size_t n)
{
    /* e.g. spi_write_blocking(spi0, bytes, n); wait until the SPI is not busy */
    (void)bytes; (void)n;
    return 0;
}

int board_spi_write_dma(const uint8_t *bytes, size_t n)
{
    /* e.g. dma_channel_transfer_from_buffer_now(ch, bytes, n); the channel's
       completion interrupt handler calls lcd_sink_dma_done().  This stub
       "finishes" at once. */
    (void)bytes; (void)n;
    lcd_sink_dma_done();
    return 0;
}

void board_idle(void)
{
    /* e.g. __WFI(); (CMSIS) -- the DMA interrupt wakes the core */
}

void board_delay_ms(uint32_t ms)
{
    /* e.g. sleep_ms(ms) (Pico SDK), HAL_Delay(ms) (STM32 HAL) */
    (void)ms;
}
