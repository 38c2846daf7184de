/* ports/template: what the board gives the display sink.  Replace
 * board_stub.c with these six functions for your MCU (SPI peripheral, DMA
 * channel, GPIO pins, a delay); nothing else in the template changes.
 * ports/pico/board_pico.c is one for the Raspberry Pi Pico (not built here).
 */
#ifndef FXR_TEMPLATE_BOARD_H
#define FXR_TEMPLATE_BOARD_H

#include <stddef.h>
#include <stdint.h>

enum { BOARD_PIN_DC = 0, BOARD_PIN_RESET = 1, BOARD_PIN_BL = 2 };

/* Set up the SPI (mode 0, 8-bit, MSB first), the DMA channel and its
   completion interrupt, and the DC/RESET/BL pins as outputs.  0, or a
   negative error. */
int board_init(void);
/* Drive a pin: DC (0 command, 1 data), RESET (active low), BL (1 on). */
void board_pin(int pin, int level);
/* Send n bytes on SPI (mode 0, MSB first, CS asserted around them) and
   return when the last bit is out.  0, or a negative error. */
int board_spi_write(const uint8_t *bytes, size_t n);
/* Start sending n bytes by DMA and return at once; when the transfer has
   ended, the DMA-complete interrupt handler calls lcd_sink_dma_done().
   0, or a negative error (nothing started).  A board without DMA can send
   the bytes here and call lcd_sink_dma_done() before returning. */
int board_spi_write_dma(const uint8_t *bytes, size_t n);
/* Sleep or wait for an interrupt (e.g. __WFI()): called while the sink
   waits for a DMA transfer to end. */
void board_idle(void);
/* Wait at least ms milliseconds. */
void board_delay_ms(uint32_t ms);

#endif /* FXR_TEMPLATE_BOARD_H */
