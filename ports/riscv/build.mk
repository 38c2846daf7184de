# RV32 firmware targets for QEMU virt (scripts/fw-run).
include ports/fw/rules.mk
FW_RV_SRCS := ports/riscv/start.S ports/riscv/startup.c
$(eval $(call fw_target,rv32imac,riscv64-unknown-elf-gcc,-march=rv32imac -mabi=ilp32 -mcmodel=medany,ports/riscv,virt.ld,$(FW_RV_SRCS)))
$(eval $(call fw_target,rv32i,riscv64-unknown-elf-gcc,-march=rv32i -mabi=ilp32 -mcmodel=medany,ports/riscv,virt.ld,$(FW_RV_SRCS)))
