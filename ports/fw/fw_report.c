/* Firmware-side report, shared by the Cortex-M and RISC-V ports: the stack
 * high-water mark of the run.  The linker scripts give the stack region
 * [__stack_limit, __stack_top): everything between the end of .bss and the
 * top of RAM. */
#include "fw.h"

#ifndef FXR_FW_TARGET
#error "FXR_FW_TARGET (the target's name string) must be defined by the build"
#endif

extern uint32_t __stack_limit[], __stack_top[];

int fxr_fw_report(void)
{
    uint32_t region = (uint32_t)((uint8_t *)__stack_top - (uint8_t *)__stack_limit);
    uint32_t peak = fxr_fw_stack_peak(__stack_limit, __stack_top);
    fxr_fw_puts("fxr target=" FXR_FW_TARGET " stack-peak=");
    fxr_fw_put_u32(peak);
    fxr_fw_puts(" stack-region=");
    fxr_fw_put_u32(region);
    fxr_fw_puts("\n");
    if (peak >= region) {
        fxr_fw_puts("fxr error=stack-overflow (no painted word left)\n");
        return 1;
    }
    return 0;
}
