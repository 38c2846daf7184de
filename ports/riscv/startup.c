/* RV32 startup and console for fxr firmware under QEMU virt:
 *   console: the NS16550A UART at 0x10000000 (THR at +0, LSR at +5, bit 5 =
 *            transmit holding register empty; QEMU needs no baud setup);
 *   exit:    the sifive_test finisher at 0x100000: 0x5555 exits QEMU with
 *            status 0, (code << 16) | 0x3333 with status code.
 * Startup: paint the stack, copy .data (a no-op when QEMU loaded it in
 * place, as it does for this RAM-only image), clear .bss, run main, exit.
 */
#include <stdint.h>
#include "fw.h"

#define UART_BASE   0x10000000u
#define UART_THR    (*(volatile uint8_t *)(UART_BASE + 0u))
#define UART_LSR    (*(volatile uint8_t *)(UART_BASE + 5u))
#define TEST_FINISHER (*(volatile uint32_t *)0x00100000u)

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_limit[], __stack_top[];

void fxr_rv_start(void) __attribute__((noreturn));
void fxr_rv_trap(void) __attribute__((noreturn, aligned(4)));

void fxr_fw_write(const char *s, uint32_t n)
{
    for (uint32_t i = 0; i < n; i++) {
        while (!(UART_LSR & 0x20u)) {}
        UART_THR = (uint8_t)s[i];
    }
}

void fxr_fw_exit(int code)
{
    TEST_FINISHER = code == 0 ? 0x5555u : (((uint32_t)code & 0xFFFFu) << 16) | 0x3333u;
    for (;;) {}
}

void fxr_rv_start(void)
{
    uint32_t *sp;
    __asm__ volatile("mv %0, sp" : "=r"(sp));
    fxr_fw_stack_paint(__stack_limit, sp);
    if ((uintptr_t)__data_load != (uintptr_t)__data_start)
        for (uint32_t *s = __data_load, *d = __data_start; d < __data_end; )
            *d++ = *s++;
    for (uint32_t *d = __bss_start; d < __bss_end; )
        *d++ = 0;
    fxr_fw_exit(fxr_fw_main());
}

/* Any trap (illegal instruction, misaligned or faulting access, ecall):
   report mcause and stop with status 4. */
void fxr_rv_trap(void)
{
    uint32_t cause;
    __asm__ volatile(".option push\n\t.option arch, +zicsr\n\tcsrr %0, mcause\n\t.option pop" : "=r"(cause));
    fxr_fw_puts("fxr error=cpu-trap mcause=");
    fxr_fw_put_hex32(cause);
    fxr_fw_puts("\n");
    fxr_fw_exit(4);
}
