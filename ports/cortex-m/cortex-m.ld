/* fxr Cortex-M link layout, included by the per-machine scripts (which
   give MEMORY FLASH and RAM).  The vector table is first in flash (VTOR = 0
   on every QEMU machine used); the stack is all RAM above .bss, at least
   FXR_MIN_STACK bytes, so the stack-painting peak shows the real need. */
ENTRY(fxr_cm_reset)
FXR_MIN_STACK = 2048;

SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text .text.*)
        . = ALIGN(4);
    } > FLASH
    .rodata : {
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH
    .ARM.exidx : { *(.ARM.exidx .ARM.exidx.*) } > FLASH
    .data : {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM
    __stack_limit = __bss_end;
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__stack_top - __stack_limit >= FXR_MIN_STACK, "fxr: RAM too small: less than FXR_MIN_STACK bytes left for the stack")
    /DISCARD/ : { *(.comment) }
}
