#!/bin/bash
# make test-gpio-vm: boots Debian 12's own kernel under QEMU (TCG) with an
# initramfs holding busybox, fxr-lcd, lcd-vm-check, the libgpiod tools and
# the out-of-tree irq_sim/gpio-sim/fxr_spisim modules, and runs init.sh.
# Usage: run-vm-test.sh OUTDIR HOST_FXR_LCD    (OUTDIR holds the static
# binaries and caches the kernel packages and module builds between runs)
# Pass = QEMU exit status 3 (isa-debug-exit, 1 written) and the console
# marker FXR-LCD-VM: PASS.  Everything is bounded by timeouts.
set -euo pipefail
OUT=${1:?usage: run-vm-test.sh OUTDIR HOST_FXR_LCD}
HOSTLCD=${2:?host fxr-lcd}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
VM_TIMEOUT=${FXR_VM_TIMEOUT:-300}
die() { echo "test-gpio-vm: FAIL: $*" >&2; exit 1; }
t_start=$(date +%s.%N)

command -v qemu-system-x86_64 >/dev/null || die "qemu-system-x86_64 missing (scripts/deps lcd)"
[ -x /bin/busybox ] || [ -x /usr/bin/busybox ] || die "busybox missing (busybox-static)"
BUSYBOX=$(command -v busybox)
{ ldd "$BUSYBOX" 2>&1 || true; } | grep -q 'not a dynamic' || die "$BUSYBOX is not static: install busybox-static"
for f in fxr-lcd lcd-vm-check; do [ -x "$OUT/$f" ] || die "$OUT/$f not built (make test-gpio-vm builds it)"; done

abi=$("$HERE/fetch-kernel.sh" "$OUT/kernel" | tail -n1) || die "could not fetch Debian's kernel (see above)"
"$HERE/build-modules.sh" "$OUT/kernel" "$abi" "$OUT/modules" || die "could not build the modules (see above)"
KROOT="$OUT/kernel/root"
VMLINUZ="$KROOT/boot/vmlinuz-$abi"

# ---- initramfs ----
R="$OUT/initramfs"
rm -rf "$R"
mkdir -p "$R"/{bin,usr/bin,proc,sys,dev,tmp,etc/fxr,lib/modules/fxr}
cp "$BUSYBOX" "$R/bin/busybox"
for a in $("$BUSYBOX" --list); do [ -e "$R/bin/$a" ] || ln -s busybox "$R/bin/$a"; done
cp "$OUT/fxr-lcd" "$OUT/lcd-vm-check" "$R/bin/"
cp "$HERE/init.sh" "$R/init"
chmod +x "$R/init"
cp "$KROOT/lib/modules/$abi/kernel/fs/configfs/configfs.ko"* "$R/lib/modules/fxr/" 2>/dev/null \
    || die "configfs.ko not in linux-image-$abi"
case $(ls "$R/lib/modules/fxr/") in *.xz) xz -d "$R"/lib/modules/fxr/*.xz ;; esac
cp "$OUT/modules/irq_sim.ko" "$OUT/modules/gpio-sim.ko" "$OUT/modules/fxr_spisim.ko" "$R/lib/modules/fxr/"
# the libgpiod tools (dynamic) with the libraries ldd names
for t in gpiodetect gpioinfo gpioset gpioget; do
    p=$(command -v $t) || die "$t missing (install gpiod)"
    cp "$p" "$R/usr/bin/"
    for lib in $(ldd "$p" | grep -o '/[^ ]*\.so[^ ]*'); do
        mkdir -p "$R$(dirname "$lib")"
        cp -L "$lib" "$R$lib"
    done
done
# scenarios and the host's CRCs for each
cp "$HERE/scenarios" "$R/etc/fxr/scenarios"
grep -v '^#' "$HERE/scenarios" | while read -r name panel size rot ex frames band xfer mode offset buffers; do
    [ -n "$name" ] || continue
    src=(--example "$ex")
    case $ex in *.scene) cp "$ROOT/examples/$ex" "$R/etc/fxr/$ex"; src=("$ROOT/examples/$ex") ;; esac
    off=(); [ "$offset" = - ] || off=(--offset "$offset")
    "$HOSTLCD" --dry-run --panel "$panel" --size "$size" --rotate "$rot" "${src[@]}" "${off[@]}" \
        --frames "$frames" --crc | grep '^frame ' > "$R/etc/fxr/expect-$name.txt" \
        || die "host fxr-lcd --dry-run failed for $name"
done
(cd "$R" && find . | LC_ALL=C sort | cpio -o -H newc --quiet) | gzip -1 > "$OUT/initrd.gz"

# ---- boot ----
# -accel tcg: this host's /dev/kvm hangs a stock kernel; timing is
# meaningless under emulation and only logic is checked.
set +e
timeout --kill-after=10 "$VM_TIMEOUT" qemu-system-x86_64 -accel tcg -m 512M -smp 1 \
    -nographic -no-reboot -monitor none -serial stdio -net none \
    -kernel "$VMLINUZ" -initrd "$OUT/initrd.gz" \
    -append "console=ttyS0 quiet loglevel=3 panic=-1 rdinit=/init" \
    -device isa-debug-exit,iobase=0xf4,iosize=0x04 </dev/null > "$OUT/console.log" 2>&1
rc=$?
set -e
t=$(echo "$(date +%s.%N) - $t_start" | bc)
grep -E '^(fxr-vm|lcd-vm-check|fxr-lcd|frame |FXR-LCD-VM)' "$OUT/console.log" | sed 's/\r$//' || true
if [ $rc -eq 124 ] || [ $rc -eq 137 ]; then
    tail -n 30 "$OUT/console.log"
    die "QEMU did not finish within ${VM_TIMEOUT}s (console: $OUT/console.log)"
fi
if [ $rc -eq 3 ] && grep -q '^FXR-LCD-VM: PASS' "$OUT/console.log"; then
    printf 'test-gpio-vm: PASS (kernel %s, %.1f s total, console %s)\n' "$abi" "$t" "$OUT/console.log"
    exit 0
fi
grep -q 'FXR-LCD-VM: FAIL' "$OUT/console.log" || tail -n 30 "$OUT/console.log"
die "QEMU exit status $rc (3 = pass, 1 = checks failed, 0 = no verdict/kernel panic); console: $OUT/console.log"
