# Cortex-M firmware targets (QEMU machines in scripts/fw-run).
include ports/fw/rules.mk
FW_CM_SRCS := ports/cortex-m/startup.c ports/cortex-m/semihost.c
$(eval $(call fw_target,m0,arm-none-eabi-gcc,-mcpu=cortex-m0 -mthumb -mfloat-abi=soft,ports/cortex-m,microbit.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m3,arm-none-eabi-gcc,-mcpu=cortex-m3 -mthumb -mfloat-abi=soft,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m4f,arm-none-eabi-gcc,-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
$(eval $(call fw_target,m7,arm-none-eabi-gcc,-mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16,ports/cortex-m,mps2.ld,$(FW_CM_SRCS)))
