#!/bin/bash
# Fetches Debian 12's own kernel image and headers (not installed: unpacked
# under $OUT) for the ABI that matches the installed linux-source-6.1, so the
# out-of-tree modules built from that source load into that kernel.
# Usage: fetch-kernel.sh OUTDIR      -> OUTDIR/root/{boot,usr/src,lib/modules}
# Idempotent: a second run with the same version does nothing.
set -euo pipefail
OUT=${1:?usage: fetch-kernel.sh OUTDIR}
mkdir -p "$OUT/debs"
OUT=$(cd "$OUT" && pwd)

die() { echo "fetch-kernel: $*" >&2; exit 1; }

srcver=$(dpkg-query -W -f='${Version}' linux-source-6.1 2>/dev/null) \
    || die "linux-source-6.1 is not installed (scripts/deps lcd)"
# linux-image-amd64 of the same version names the ABI (6.1.0-N-amd64).
abi_of() { apt-cache depends "$@" 2>/dev/null \
           | sed -n 's/.*Depends: linux-image-\(6\.1\.0-[0-9]*-amd64\).*/\1/p' | head -n1; }
abi=$(abi_of "linux-image-amd64=$srcver")
if [ -z "$abi" ] && [ "$(id -u)" = 0 ]; then
    # a fresh container may have no package lists yet
    timeout 300 apt-get update -qq >/dev/null 2>&1 || true
    abi=$(abi_of "linux-image-amd64=$srcver")
fi
if [ -z "$abi" ]; then
    # apt lists may be stale or the version superseded: take what apt offers.
    abi=$(abi_of linux-image-amd64)
    [ -n "$abi" ] || die "apt knows no linux-image-amd64 (run apt-get update)"
    echo "fetch-kernel: warning: no kernel for linux-source-6.1 $srcver; using $abi" >&2
fi
common=${abi%-amd64}-common
stamp="$OUT/root/.done-$abi"
if [ -f "$stamp" ]; then echo "$abi"; exit 0; fi

cd "$OUT/debs"
for p in "linux-image-$abi" "linux-headers-$abi" "linux-headers-$common"; do
    if ! ls "${p}"_*.deb >/dev/null 2>&1; then
        # Reaches only Debian's archive, through apt's own configuration.
        timeout 600 apt-get download -q "$p" >&2 || die "apt-get download $p failed"
    fi
done
rm -rf "$OUT/root"
mkdir -p "$OUT/root"
for d in "$OUT"/debs/linux-image-"$abi"_*.deb "$OUT"/debs/linux-headers-"$abi"_*.deb "$OUT"/debs/linux-headers-"$common"_*.deb; do
    dpkg-deb -x "$d" "$OUT/root"
done
[ -f "$OUT/root/boot/vmlinuz-$abi" ] || die "no vmlinuz-$abi in the package"
# The headers expect to live in /usr/src with kbuild in /usr/lib: point the
# include at the unpacked common tree and the scripts at linux-kbuild-6.1.
hdr="$OUT/root/usr/src/linux-headers-$abi"
sed -i "s|^include /usr/src/linux-headers-$common/Makefile|include $OUT/root/usr/src/linux-headers-$common/Makefile|" "$hdr/Makefile"
grep -q "^include $OUT/" "$hdr/Makefile" || die "unexpected $hdr/Makefile layout"
[ -d /usr/lib/linux-kbuild-6.1/scripts ] || die "linux-kbuild-6.1 is not installed (scripts/deps lcd)"
mkdir -p "$OUT/root/usr/lib"
ln -sfn /usr/lib/linux-kbuild-6.1 "$OUT/root/usr/lib/linux-kbuild-6.1"
touch "$stamp"
echo "$abi"
