/* ARM semihosting (BKPT 0xAB in Thumb state) for the fxr firmware console
 * and exit.  QEMU routes the console to the chardev of -semihosting-config.
 *   SYS_WRITE0 (0x04): r1 = NUL-terminated string.
 *   SYS_EXIT_EXTENDED (0x20): r1 = {reason, subcode}; reason
 *   ADP_Stopped_ApplicationExit (0x20026) makes QEMU exit with status
 *   subcode.  Plain SYS_EXIT (0x18) cannot carry a status on 32-bit ARM.
 */
#include <stdint.h>
#include "fw.h"

static uint32_t semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void fxr_fw_write(const char *s, uint32_t n)
{
    char buf[65];
    while (n) {
        uint32_t k = n < 64u ? n : 64u;
        for (uint32_t i = 0; i < k; i++) buf[i] = s[i];
        buf[k] = 0;
        semihost(0x04u, buf);
        s += k;
        n -= k;
    }
}

void fxr_fw_exit(int code)
{
    uint32_t block[2] = {0x20026u, (uint32_t)code};
    semihost(0x20u, block);
    for (;;) {}   /* not reached under QEMU; a real board without a debugger parks here */
}
