#!/bin/bash
# Builds the three out-of-tree modules the VM test loads into Debian's
# kernel: irq_sim and gpio-sim from linux-source-6.1 (Debian builds the
# kernel without CONFIG_IRQ_SIM/CONFIG_GPIO_SIM) and our fxr_spisim.
# Usage: build-modules.sh KERNELDIR(fetch-kernel.sh's OUTDIR) ABI MODDIR
# Idempotent: skips the build when the .ko files are newer than the inputs.
set -euo pipefail
KROOT=${1:?usage: build-modules.sh KERNELDIR ABI MODDIR}
ABI=${2:?abi}
MOD=${3:?moddir}
HERE=$(cd "$(dirname "$0")" && pwd)
die() { echo "build-modules: $*" >&2; exit 1; }
mkdir -p "$MOD"
MOD=$(cd "$MOD" && pwd)
KROOT=$(cd "$KROOT" && pwd)
HDR="$KROOT/root/usr/src/linux-headers-$ABI"
[ -f "$HDR/Makefile" ] || die "no kernel headers at $HDR (run fetch-kernel.sh first)"
TAR=/usr/src/linux-source-6.1.tar.xz
[ -f "$TAR" ] || die "$TAR missing: install linux-source-6.1 (scripts/deps lcd)"
if [ -f "$MOD/fxr_spisim.ko" ] && [ -f "$MOD/gpio-sim.ko" ] && [ -f "$MOD/irq_sim.ko" ] \
   && [ "$MOD/fxr_spisim.ko" -nt "$HERE/fxr_spisim.c" ] && [ "$MOD/fxr_spisim.ko" -nt "$HDR/Makefile" ] \
   && [ "$MOD/fxr_spisim.ko" -nt "$HERE/build-modules.sh" ] && [ "$MOD/fxr_spisim.ko" -nt "$TAR" ]; then
    exit 0
fi

# Only the three files we need, out of the 138 MB source tarball.
if [ ! -f "$MOD/src/.done" ] || [ "$TAR" -nt "$MOD/src/.done" ]; then
    rm -rf "$MOD/src"; mkdir -p "$MOD/src"
    tar -xJf "$TAR" -C "$MOD/src" --strip-components=1 \
        linux-source-6.1/drivers/gpio/gpio-sim.c linux-source-6.1/drivers/gpio/gpiolib.h \
        linux-source-6.1/kernel/irq/irq_sim.c || die "cannot extract gpio-sim/irq_sim from $TAR"
    touch "$MOD/src/.done"
fi
B="$MOD/kbuild"
rm -rf "$B"; mkdir -p "$B"
cp "$MOD/src/drivers/gpio/gpio-sim.c" "$MOD/src/drivers/gpio/gpiolib.h" "$HERE/fxr_spisim.c" "$B/"
# irq_sim is built-in-only code: as a module it needs a licence tag (its
# symbols are GPL exports) and must not use irq_to_desc(), which 6.1 does
# not export; generic_handle_irq() does the same lookup and is exported.
sed -e 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' \
    "$MOD/src/kernel/irq/irq_sim.c" > "$B/irq_sim.c"
grep -q 'generic_handle_irq(irqnum);' "$B/irq_sim.c" || die "irq_sim.c patch did not apply (source changed?)"
printf '\n#include <linux/module.h>\nMODULE_LICENSE("GPL");\nMODULE_DESCRIPTION("irq_sim built out of tree for the fxr VM test");\n' >> "$B/irq_sim.c"
printf 'obj-m := irq_sim.o gpio-sim.o fxr_spisim.o\n' > "$B/Kbuild"
make -s -C "$HDR" M="$B" modules >"$B/build.log" 2>&1 || { tail -n 40 "$B/build.log" >&2; die "module build failed (log: $B/build.log)"; }
cp "$B/irq_sim.ko" "$B/gpio-sim.ko" "$B/fxr_spisim.ko" "$MOD/"
