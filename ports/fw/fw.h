/* fxr firmware: what the shared main (ports/fw/main.c) needs from a port,
 * and the helpers it offers to ports.  A port (ports/cortex-m, ports/riscv,
 * ports/fw/host_main.c) provides fxr_fw_write, fxr_fw_exit and
 * fxr_fw_report, calls fxr_fw_main() and exits with its result.
 * Freestanding: no libc anywhere in a firmware image.
 */
#ifndef FXR_FW_H
#define FXR_FW_H

#include <stdint.h>
#include "fxr/raster.h"   /* fxr_framebuffer (display hook) */

/* Port: write n bytes to the console (semihosting, UART or stdout). */
void fxr_fw_write(const char *s, uint32_t n);
/* Port: stop with an exit status the host sees (0 = success). */
void fxr_fw_exit(int code) __attribute__((noreturn));
/* Port: print its own lines after the examples (stack high-water mark on
   firmware; nothing on the host).  Returns 0, or non-zero if the port found
   a fault (e.g. the stack overflowed its region). */
int fxr_fw_report(void);

/* Shared main: renders every linked example FXR_FW_FRAMES times, prints one
   line each; returns the exit status (0 = all examples rendered). */
int fxr_fw_main(void);

/* Region markers for the instruction-count plugin (tools/qemu-plugin):
   instructions executed between a begin and the next end are counted.
   main brackets each render call; the band sink closes the region while it
   CRCs a band, so the count is the renderer's work only. */
void fxr_fw_mark_begin(void);
void fxr_fw_mark_end(void);

/* CRC-32 (IEEE 802.3, reflected, as zlib's crc32()): pass 0 first. */
uint32_t fxr_fw_crc32(uint32_t crc, const uint8_t *p, uint32_t n);

/* Console helpers built on fxr_fw_write. */
void fxr_fw_puts(const char *s);
void fxr_fw_put_u32(uint32_t v);          /* decimal */
void fxr_fw_put_hex32(uint32_t v);        /* 0x%08x */

/* Stack painting (firmware ports): fill [limit, sp - margin) with a pattern
   at reset; fxr_fw_stack_peak then finds the deepest word overwritten. */
#define FXR_FW_STACK_PAINT 0xA5A5A5A5u
void fxr_fw_stack_paint(uint32_t *limit, uint32_t *sp);
/* Bytes of stack used at the deepest point, measured from top. */
uint32_t fxr_fw_stack_peak(const uint32_t *limit, const uint32_t *top);

/* Display hook: every finished band of every frame (after its CRC). */
void fxr_fw_display(const char *name, uint32_t frame, int32_t height, int32_t y0, int32_t rows,
                    const fxr_framebuffer *band);
#endif /* FXR_FW_H */
