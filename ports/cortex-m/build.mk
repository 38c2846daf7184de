# Cortex-M firmware targets (QEMU machines in scripts/fw-run).
include ports/fw/rules.mk
FW_CM_SRCS := ports/cortex-m/startup.c ports/cortex-m/semihost.c
$(eval $(call fw_target,m0,arm-none-eabi-gcc,-mcpu=cortex-m0 -mthumb -mfloat-abi=soft,ports/cortex-m,microbit.ld,$(FW_CM_SRCS)))
# m0plus: an ARMv6-M (Thumb-1) binary for Cortex-M0+, run on mps2-an385 (the
# M3 board: 4 MiB of RAM, and an M3 executes every ARMv6-M instruction), so
# scenes too big for the microbit are counted as M0+ code (RP2040-class parts).
$(eval $(call fw_target,m0plus,arm-none-eabi-gcc,-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m3,arm-none-eabi-gcc,-mcpu=cortex-m3 -mthumb -mfloat-abi=soft,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m4f,arm-none-eabi-gcc,-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m7,arm-none-eabi-gcc,-mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
