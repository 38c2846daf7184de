/* RV32 entry for QEMU virt with -bios none: the reset ROM jumps to
   0x80000000 in M-mode on hart 0 (virt has one hart unless -smp).  Set the
   stack and global pointers, point mtvec at the fault handler, enter C. */
    .section .text.start, "ax"
    .globl _start
_start:
    la sp, __stack_top
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    la t0, fxr_rv_trap
    /* Zicsr is its own extension for binutils 2.40; it is not in -march
       because rv32imac_zicsr would not match a libgcc multilib. */
    .option push
    .option arch, +zicsr
    csrw mtvec, t0
    .option pop
    call fxr_rv_start
1:  j 1b
