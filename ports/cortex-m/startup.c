/* Cortex-M startup for fxr firmware under QEMU (M0, M3, M4F, M7): vector
 * table, reset handler, fault handler.  No CMSIS, no libc.
 *
 * Reset: paint the stack (high-water measurement), copy .data from flash,
 * clear .bss, enable the FPU when the build uses it (__ARM_FP: M4F/M7 with
 * -mfloat-abi=hard; the core itself is integer-only, but a hard-float ABI
 * build may still move values through s-registers, which faults with the
 * FPU off), run the shared main, exit through semihosting with its status.
 */
#include <stdint.h>
#include "fw.h"

extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_limit[], __stack_top[];

void fxr_cm_reset(void) __attribute__((noreturn));
void fxr_cm_fault(void) __attribute__((noreturn));

void fxr_cm_reset(void)
{
    uint32_t *sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    fxr_fw_stack_paint(__stack_limit, sp);

    for (uint32_t *s = __data_load, *d = __data_start; d < __data_end; )
        *d++ = *s++;
    for (uint32_t *d = __bss_start; d < __bss_end; )
        *d++ = 0;

#if defined(__ARM_FP)
    /* CPACR (0xE000ED88): full access to CP10 and CP11 (the FPU). */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
    fxr_fw_exit(fxr_fw_main());
}

/* Any fault or unexpected exception: say so and stop with status 4, so a
   crash can never look like a run that printed nothing and exited 0. */
void fxr_cm_fault(void)
{
    fxr_fw_puts("fxr error=cpu-fault (unexpected exception)\n");
    fxr_fw_exit(4);
}

/* ARMv6-M/ARMv7-M vector table: initial SP, reset, then the 14 system
   exceptions (IRQs are never enabled, so none are listed). */
__attribute__((section(".vectors"), used))
void (*const fxr_cm_vectors[16])(void) = {
    (void (*)(void))(uintptr_t)__stack_top,
    fxr_cm_reset,
    fxr_cm_fault, fxr_cm_fault, fxr_cm_fault, fxr_cm_fault, fxr_cm_fault,  /* NMI, HardFault, MemManage, BusFault, UsageFault */
    0, 0, 0, 0,
    fxr_cm_fault, fxr_cm_fault, 0, fxr_cm_fault, fxr_cm_fault             /* SVC, DebugMon, -, PendSV, SysTick */
};
