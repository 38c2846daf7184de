/* Stack high-water mark by painting: the reset code fills the unused stack
 * with a pattern before main; after the run the deepest overwritten word
 * marks the peak.  A frame that reserves stack without writing it is not
 * seen (under-count of at most that frame's untouched slots): the figure is
 * a measured lower bound, the -fstack-usage call-graph sum an upper one. */
#include "fw.h"

void fxr_fw_stack_paint(uint32_t *limit, uint32_t *sp)
{
    /* The caller's own frame is above sp; leave 64 bytes of margin for the
       calls between here and the store loop. */
    uint32_t *end = sp - 16;
    for (uint32_t *p = limit; p < end; p++)
        *(volatile uint32_t *)p = FXR_FW_STACK_PAINT;
}

uint32_t fxr_fw_stack_peak(const uint32_t *limit, const uint32_t *top)
{
    const uint32_t *p = limit;
    while (p < top && *(const volatile uint32_t *)p == FXR_FW_STACK_PAINT)
        p++;
    return (uint32_t)((const uint8_t *)top - (const uint8_t *)p);
}
