/* QEMU mps2-an385 (M3), mps2-an386 (M4F), mps2-an500 (M7): hw/arm/mps2.c maps
   ZBT SSRAM1 (4 MiB) at 0x00000000, where the vector table is read, and
   ZBT SSRAM2&3 (4 MiB) at 0x20000000.  SSRAM1 is RAM in QEMU; it is used as
   the "flash" image region. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE cortex-m.ld
