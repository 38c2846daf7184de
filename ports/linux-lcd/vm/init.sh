#!/bin/sh
# PID 1 of the fxr-lcd VM test (Debian's kernel, busybox, our modules).
# Prints "fxr-vm: ..." lines and ends with FXR-LCD-VM: PASS or FAIL, then
# writes the verdict to QEMU's isa-debug-exit port (1 = pass, 0 = fail).
export PATH=/bin:/usr/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mkdir -p /tmp && mount -t tmpfs tmp /tmp
fails=0
say() { echo "fxr-vm: $*"; }
bad() { echo "fxr-vm: FAIL: $*"; fails=$((fails + 1)); }
finish() {
    if [ "$fails" -eq 0 ]; then echo "FXR-LCD-VM: PASS"; lcd-vm-check --qemu-exit 1
    else echo "FXR-LCD-VM: FAIL ($fails failures)"; lcd-vm-check --qemu-exit 0; fi
    poweroff -f
}
M=/lib/modules/fxr
LAB=fxr-lcd-sim
for m in configfs irq_sim gpio-sim; do
    insmod "$M/$m.ko" || { bad "insmod $m.ko"; finish; }
done
insmod "$M/fxr_spisim.ko" chip_label=$LAB dc_line=0 reset_line=1 bl_line=2 probe_line=3 \
    || { bad "insmod fxr_spisim.ko"; finish; }
mount -t configfs none /sys/kernel/config || { bad "mount configfs"; finish; }
mount -t debugfs none /sys/kernel/debug
mount -t tracefs none /sys/kernel/tracing || { bad "mount tracefs"; finish; }

# gpio-sim bank: 8 named lines; line 7 hogged so a request of it is EBUSY
d=/sys/kernel/config/gpio-sim/fxr
mkdir $d $d/bank0 || { bad "gpio-sim configfs missing"; finish; }
echo 8 > $d/bank0/num_lines
echo $LAB > $d/bank0/label
i=0
for n in DC RESET BL PROBE AUX4 AUX5 AUX6 AUX7; do
    mkdir $d/bank0/line$i && echo $n > $d/bank0/line$i/name
    i=$((i + 1))
done
mkdir $d/bank0/line7/hog && echo fxr-hog > $d/bank0/line7/hog/name && echo output-high > $d/bank0/line7/hog/direction
echo 1 > $d/live || { bad "gpio-sim: live = 1 refused"; finish; }
chip=$(cat $d/bank0/chip_name)
sim=/sys/devices/platform/$(cat $d/dev_name)/$chip
[ -c /dev/$chip ] || { bad "/dev/$chip missing"; finish; }
[ -c /dev/spidev0.0 ] || { bad "/dev/spidev0.0 missing (fxr_spisim + spidev)"; finish; }
say "gpio-sim $chip ($sim), spidev bufsiz $(cat /sys/module/spidev/parameters/bufsiz)"
gpiodetect
gpioinfo $chip

FX="--spi /dev/spidev0.0 --chip $LAB --dc DC --reset 1 --bl BL --probe PROBE --example pattern --frames 1"
# expect_err TEXT ARGS...: fxr-lcd must exit non-zero, quickly, saying TEXT
expect_err() {
    want="$1"; shift
    out=$(timeout 30 fxr-lcd "$@" 2>&1); rc=$?
    if [ $rc -eq 0 ]; then bad "fxr-lcd $* succeeded, expected '$want'"
    elif [ $rc -ge 124 ]; then bad "fxr-lcd $* hung or was killed (rc $rc)"
    elif ! echo "$out" | grep -qF -- "$want"; then bad "fxr-lcd $*: message '$out' lacks '$want'"
    else say "ok: rc $rc: $out"; fi
}
expect_err "'gpiochip9': no such chip (ENOENT)"  $FX --chip gpiochip9
expect_err "'/dev/null': not a GPIO chip (ENOTTY)" $FX --chip /dev/null
expect_err "not a GPIO chip (ENOTTY)"            $FX --chip /dev/spidev0.0
expect_err "DC line offset 8 out of range: the chip has 8 lines (EINVAL)" $FX --dc 8
expect_err "BL line 7 busy: requested by 'fxr-hog' (EBUSY)" $FX --bl 7
expect_err "no line named 'NOPE' for RESET (ENOENT)" $FX --reset NOPE
expect_err "/dev/spidev1.0: no such SPI device (ENOENT)" $FX --spi /dev/spidev1.0
expect_err "/dev/null: not a spidev device (ENOTTY)" $FX --spi /dev/null
expect_err "exceeds spidev's bufsiz 4096"        $FX --xfer 8192
expect_err "wrong panel size"                    $FX --panel ili9341 --size 240x240
if gpioinfo $chip | grep -q fxr-lcd; then bad "lines still requested after the failed runs"; gpioinfo $chip; fi

T=/sys/kernel/tracing
echo 8192 > $T/buffer_size_kb
echo mono > $T/trace_clock
echo 'get == 0' > $T/events/gpio/gpio_value/filter
echo 1 > $T/events/gpio/gpio_value/enable
grep -v '^#' /etc/fxr/scenarios | while read name panel size rot ex frames band xfer mode offset buffers; do
    [ -n "$name" ] || continue
    off=""; [ "$offset" = - ] || off="--offset $offset"
    src="--example $ex"; case $ex in *.scene) src=/etc/fxr/$ex ;; esac
    echo clear > /sys/kernel/debug/fxr_spisim/log
    echo > $T/trace
    echo 1 > $T/tracing_on
    timeout 120 fxr-lcd --spi /dev/spidev0.0 --chip $LAB --dc DC --reset 1 --bl BL --probe PROBE \
        --panel $panel --size $size --rotate $rot $src --frames $frames --band $band \
        --xfer $xfer --mode $mode $off --buffers ${buffers:-2} --speed 32000000 --crc > /tmp/out 2>&1
    rc=$?
    echo 0 > $T/tracing_on
    cat /tmp/out
    stats=$(cat /sys/kernel/debug/fxr_spisim/stats)
    say "$name: $stats"
    case "$stats" in *" dropped_bytes 0 "*) ;; *) bad "$name: the SPI log overflowed"; echo 1 > /tmp/failed ;; esac
    [ $rc -eq 0 ] || { bad "$name: fxr-lcd exited $rc"; echo 1 > /tmp/failed; continue; }
    if ! grep '^frame ' /tmp/out | cmp -s - /etc/fxr/expect-$name.txt; then
        bad "$name: CRCs fxr-lcd computed in the VM differ from the host's"; echo 1 > /tmp/failed
    fi
    lcd-vm-check --label $LAB --lines 0,1,2,3 --panel $panel --size $size --rotate $rot --band $band \
        --speed 32000000 --mode $mode $off --frames $frames --expect /etc/fxr/expect-$name.txt \
        || { bad "$name: lcd-vm-check"; echo 1 > /tmp/failed; }
    # the checker must be able to fail: one wrong CRC has to be caught
    if [ "$name" = st7789-cube ]; then
        sed '2s/crc32 0x\(.\)/crc32 0x\1f/' /etc/fxr/expect-$name.txt > /tmp/tampered
        if cmp -s /tmp/tampered /etc/fxr/expect-$name.txt; then bad "could not tamper the expectation"
        elif lcd-vm-check --label $LAB --lines 0,1,2,3 --panel $panel --size $size --rotate $rot --band $band \
                --speed 32000000 --frames $frames --expect /tmp/tampered > /tmp/neg 2>&1; then
            bad "lcd-vm-check accepted a wrong frame CRC"; echo 1 > /tmp/failed
        else say "ok: lcd-vm-check rejects a wrong frame CRC: $(grep -m1 FAIL /tmp/neg)"; fi
    fi
    if [ "$name" = st7789-rot2 ]; then   # ... and a wrong SPI mode and rotation
        if lcd-vm-check --label $LAB --lines 0,1,2,3 --panel $panel --size $size --rotate 0 --band $band \
                --speed 32000000 --mode 0 --frames $frames --expect /etc/fxr/expect-$name.txt > /tmp/neg 2>&1; then
            bad "lcd-vm-check accepted SPI mode 0 and rotation 0 for a mode 3, rotation 2 run"; echo 1 > /tmp/failed
        else say "ok: lcd-vm-check rejects a wrong mode/rotation: $(grep FAIL /tmp/neg | head -n 3 | tr '\n' ' ')"; fi
    fi
done
[ -f /tmp/failed ] && fails=$((fails + 1))   # the loop ran in a subshell

# While fxr-lcd runs, gpio-sim's sysfs shows what it drives; SIGTERM ends it
# cleanly after the current frame.
fxr-lcd --spi /dev/spidev0.0 --chip $LAB --dc 0 --reset 1 --bl 2 --probe 3 --example cube --frames 0 > /tmp/bg 2>&1 &
pid=$!
n=0
while [ "$(cat $sim/sim_gpio2/value)" != 1 ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
bl=$(cat $sim/sim_gpio2/value); rst=$(cat $sim/sim_gpio1/value)
if [ "$bl" = 1 ] && [ "$rst" = 1 ]; then say "ok: sysfs while running: BL $bl, RESET $rst"
else bad "sysfs while running: BL '$bl' RESET '$rst' (want 1 1)"; fi
sleep 1
kill -TERM $pid
n=0
while kill -0 $pid 2>/dev/null && [ $n -lt 300 ]; do sleep 0.1; n=$((n + 1)); done
if kill -0 $pid 2>/dev/null; then bad "fxr-lcd ignored SIGTERM for 30 s"; kill -KILL $pid; fi
wait $pid; rc=$?
cat /tmp/bg
if [ $rc -ne 0 ] || ! grep -q 'frames/s' /tmp/bg; then bad "fxr-lcd --frames 0 after SIGTERM: rc $rc"; else say "ok: SIGTERM: clean exit with statistics"; fi
if gpioinfo $chip | grep -q '"fxr-lcd"'; then bad "lines still requested after exit"; fi
finish
