/* QEMU microbit (nRF51822, Cortex-M0): hw/arm/nrf51_soc.c, flash 256 KiB at
   0x00000000 and SRAM 16 KiB at 0x20000000 (the nRF51822-QFAA sizes). */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K
}
INCLUDE cortex-m.ld
