#!/bin/bash
# make test-lcd-errors: fxr-lcd's errors that need no hardware (and that
# --buffers 1 and 2 give the same frame CRCs in a dry run).  Every case
# must exit non-zero within 10 s and print the expected message naming the
# device.  (EINVAL offset, EBUSY line and the spidev cases need a GPIO chip
# and an SPI device: the VM test runs those against gpio-sim.)
set -u
LCD=${1:?usage: test-errors.sh path/to/fxr-lcd}
fails=0; n=0
tmp=$(mktemp); trap 'rm -f "$tmp"' EXIT
check() {   # check WANT_RC TEXT ARGS...
    local want_rc=$1 want=$2; shift 2
    n=$((n + 1))
    timeout 10 "$LCD" "$@" >"$tmp" 2>&1; local rc=$?
    if [ $rc -ne "$want_rc" ]; then
        echo "test-lcd-errors: FAIL: fxr-lcd $* exited $rc, want $want_rc: $(cat "$tmp")"; fails=$((fails + 1))
    elif ! grep -qF -- "$want" "$tmp"; then
        echo "test-lcd-errors: FAIL: fxr-lcd $*: '$(cat "$tmp")' lacks '$want'"; fails=$((fails + 1))
    fi
}
L="--dc 24 --reset 25 --bl 18 --example pattern --frames 1"
nochip=/dev/gpiochip-fxr-test-none
[ -e $nochip ] && { echo "test-lcd-errors: $nochip exists?"; exit 1; }
check 1 "gpio chip '$nochip': no such chip (ENOENT)" --chip $nochip $L
check 1 "gpio chip 'gpiochip977': no such chip (ENOENT)" --chip gpiochip977 $L
check 1 "gpio chip '/dev/null': not a GPIO chip (ENOTTY)" --chip /dev/null $L
check 2 "wrong panel size: st7789 panels are 240x240 or 240x320, not 240x241" --size 240x241 $L
check 2 "wrong panel size: ili9341 panels are 240x320, not 240x240" --panel ili9341 --size 240x240 $L
check 2 "--size '240': expected WIDTHxHEIGHT" --size 240 $L
check 2 "unknown panel 'st7735'" --panel st7735 $L
check 2 "--dc, --reset and --bl are required" --example cube
check 2 "nothing to show" --dc 1 --reset 2 --bl 3
check 2 "unknown example 'teapot'" $L --example teapot
check 2 "wrong panel size: examples/cube.scene is 320x240, the st7789 panel shows 240x240" --dc 1 --reset 2 --bl 3 examples/cube.scene
check 2 "examples/no-such.scene:0: cannot open" --dc 1 --reset 2 --bl 3 examples/no-such.scene
# a good scene is loaded before any device: then the missing chip is the error
check 1 "no such chip (ENOENT)" --chip $nochip --dc 1 --reset 2 --bl 3 --panel ili9341 --size 240x320 --rotate 1 examples/cube.scene
check 2 "--speed '5': 1000..125000000 Hz" --speed 5 $L
check 2 "unknown option '--bogus'" --bogus $L
check 2 "--buffers '3': 1 or 2 band buffers" --buffers 3 $L
check 0 "dry run: no devices" --dry-run --example cube --frames 2
check 0 "1 band buffer (dry run: no devices)" --dry-run --example cube --frames 2 --buffers 1
check 0 "2 band buffers (dry run: no devices)" --dry-run --panel ili9341 --size 240x320 --rotate 1 examples/cube.scene --frames 2
# two buffers (sender thread) and one: the same frame CRCs, scene and example
for src in "--example cube --band 7" "--panel ili9341 --size 240x320 --rotate 1 examples/cube.scene --band 16"; do
    n=$((n + 1))
    a=$(timeout 10 "$LCD" --dry-run --crc --frames 3 $src --buffers 1 | grep '^frame ')
    b=$(timeout 10 "$LCD" --dry-run --crc --frames 3 $src --buffers 2 | grep '^frame ')
    if [ -z "$a" ] || [ "$a" != "$b" ]; then
        echo "test-lcd-errors: FAIL: $src: --buffers 2 CRCs '$b' differ from --buffers 1 '$a'"; fails=$((fails + 1))
    fi
done
if [ $fails -eq 0 ]; then echo "test-lcd-errors: PASS ($n cases)"; else echo "test-lcd-errors: FAIL ($fails of $n)"; exit 1; fi
