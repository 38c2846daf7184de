/* QEMU virt (RV32): DRAM at 0x80000000 (128 MiB by default; the image and
   its stack use the first 4 MiB).  QEMU loads the ELF in place, so there is
   no flash: .data is loaded where it runs. */
ENTRY(_start)
FXR_MIN_STACK = 2048;
MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 4M
}
SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
        . = ALIGN(4);
    } > RAM
    .rodata : {
        *(.rodata .rodata.* .srodata .srodata.*)
        . = ALIGN(4);
    } > RAM
    .data : {
        __data_start = .;
        *(.data .data.*)
        __global_pointer$ = . + 0x800;
        *(.sdata .sdata.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        __bss_start = .;
        *(.sbss .sbss.* .bss .bss.* COMMON)
        . = ALIGN(16);
        __bss_end = .;
    } > RAM
    __stack_limit = __bss_end;
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    ASSERT(__stack_top - __stack_limit >= FXR_MIN_STACK, "fxr: RAM too small: less than FXR_MIN_STACK bytes left for the stack")
    /DISCARD/ : { *(.comment) }
}
