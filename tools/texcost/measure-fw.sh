#!/usr/bin/env bash
# tools/texcost/measure-fw.sh FW_OUT "TARGETS" PLUGIN PROBE "SCENES"
#
# Instructions per textured fragment on the firmware targets (Cortex-M4F on
# mps2-an386, Cortex-M0+ Thumb-1 code on mps2-an385: scripts/fw-run), for
# the scenes of tools/texcost/ baked into firmware by ports/fw/texcost.mk
# (FW_OUT/TARGET/tcNAME.elf: one full-frame 320 x 240 RGB565 + 16-bit depth
# band, one frame).  Counted by the QEMU instruction-count plugin
# (tools/qemu-plugin/insn_count.c, exact and repeatable).  Prints one
# markdown table per target with the columns of tools/texcost/measure.sh
# (the x86 table):
#   fragments                pixels_drawn of the frame's fxr_stats (the
#                            image's `pixels=`);
#   span loops / fragment    the instructions executed inside raster_tex.c's
#                            rows* functions (the symbols of that image's
#                            raster_tex.o, counted with fn=ADDR:SIZE ranges
#                            during the frame): per-row set-up and the
#                            per-pixel loop;
#   textured path / fragment fxr_tex_triangle inclusive (set-up, perspective
#                            segments, loops, whatever it calls, libgcc
#                            helpers included): a second run whose plugin
#                            region opens at fxr_tex_triangle's first
#                            instruction and closes at the instruction after
#                            its one call site; the first N regions are the
#                            counted frame, N = the calls the first run saw
#                            inside the frame;
#   frame / fragment         the frame region of the firmware (main.c's
#                            markers around fxr_render, band callbacks and
#                            their CRC excluded).
# Before counting, each image must print exactly the host build's result
# line (FW_OUT/host/tcNAME: same sources and baked scene, CRC of the frame,
# fragments) and its CRC and fragment count must equal fxr-report-probe's on
# the scene file (the x86 run the x86 table counts, full core): the same
# pixels, so the same work.  Any mismatch or failed run: one message naming
# target and scene, exit 1, nothing printed for it.
# TEXCOST_CHECK=1 (`make test-texcost-fw`): only those checks, one line per
# image, no counting.
set -euo pipefail
[ $# = 5 ] || { echo "usage: tools/texcost/measure-fw.sh FW_OUT \"TARGETS\" PLUGIN PROBE \"SCENES\"" >&2; exit 2; }
out=$1 targets=$2 plugin=$3 probe=$4 scenes=$5
dir=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$dir/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
die() { echo "tex-cost-fw: $*" >&2; exit 1; }
export FW_TIMEOUT=${FW_TIMEOUT:-120}

# x86 reference of each scene: crc and fragments (fxr-report-probe --rgb565)
declare -A pcrc pfrag
for s in $scenes; do
  j=$("$probe" "$dir/$s.scene" --frames 1 --rgb565) || die "$s: fxr-report-probe failed"
  pcrc[$s]=$(printf '%s\n' "$j" | sed -n 's/.*"crc": "\([0-9a-f]*\)".*/\1/p')
  pfrag[$s]=$(printf '%s\n' "$j" | sed -n 's/.*"pixels_drawn": \([0-9]*\).*/\1/p')
  [ -n "${pcrc[$s]}" ] && [ -n "${pfrag[$s]}" ] || die "$s: no crc/pixels_drawn in fxr-report-probe's output: $j"
done

for t in $targets; do
  case $t in
    m4f) title="Cortex-M4F (QEMU mps2-an386)" ;;
    m0plus) title="Cortex-M0+ (Thumb-1 \`-mcpu=cortex-m0plus\` binary on QEMU mps2-an385)" ;;
    *) title="$t" ;;
  esac
  if [ "${TEXCOST_CHECK:-0}" = 0 ]; then
    echo "### $title"
    echo
    echo "| scene | fragments | span loops / fragment | textured path / fragment | frame / fragment | loops used |"
    echo "|---|---:|---:|---:|---:|---|"
  fi
  for s in $scenes; do
    ex=tc${s//-/}
    elf=$out/$t/$ex.elf
    texo=$out/$t/$ex/core/src/raster_tex.o
    [ -f "$elf" ] && [ -f "$texo" ] || die "$t $s: no $elf or $texo (make fw-texcost-build)"
    want=$("$out/host/$ex" | grep "^fxr example=$ex " | head -1) || die "$t $s: host image $out/host/$ex failed"
    hcrc=$(printf '%s\n' "$want" | sed -n 's/.* crc=0x\([0-9a-f]*\) .*/\1/p')
    hfrag=$(printf '%s\n' "$want" | sed -n 's/.* pixels=\([0-9]*\).*/\1/p')
    [ "$hcrc" = "${pcrc[$s]}" ] && [ "$hfrag" = "${pfrag[$s]}" ] ||
      die "$t $s: the firmware host build gives crc=$hcrc pixels=$hfrag, fxr-report-probe crc=${pcrc[$s]} pixels=${pfrag[$s]}"
    if [ "${TEXCOST_CHECK:-0}" != 0 ]; then
      got=$("$root/scripts/fw-run" "$t" "$elf" 2>&1) || die "$t $s: exit status $? under QEMU: $(printf '%s\n' "$got" | head -3)"
      line=$(printf '%s\n' "$got" | grep "^fxr example=$ex " | head -1 || true)
      [ "$line" = "$want" ] || die "$t $s: firmware printed '${line:-<no result line>}', the host build '$want'"
      echo "test-texcost-fw: ok $t $s crc=$hcrc pixels=$hfrag (= host build = fxr-report-probe)"
      nok=$((${nok:-0} + 1))
      continue
    fi
    # symbols: the rows* loops of raster_tex.o, and fxr_tex_triangle, in the ELF
    nm -S --defined-only "$elf" 2>/dev/null > "$tmp/nm" || arm-none-eabi-nm -S --defined-only "$elf" > "$tmp/nm"
    names=$(arm-none-eabi-nm --defined-only "$texo" | awk '$2 ~ /^[tT]$/ && $3 ~ /^rows/ {print $3}' | sort -u)
    [ -n "$names" ] || die "$t $s: no rows* function in $texo"
    fnargs="" used=""
    for n in $names fxr_tex_triangle; do
      l=$(awk -v n="$n" '$4 == n && $3 ~ /^[tT]$/' "$tmp/nm")
      [ "$(printf '%s\n' "$l" | grep -c .)" = 1 ] || die "$t $s: function $n is not exactly one symbol of $elf"
      a=$(echo "$l" | awk '{print $1}') z=$(echo "$l" | awk '{print $2}')
      fnargs="$fnargs${fnargs:+,}fn=0x$a:0x$z"
    done
    [ "$(echo "$fnargs" | tr , '\n' | grep -c .)" -le 32 ] || die "$t $s: more than 32 functions to count (plugin FN_MAX)"
    # run 1: the frame, the loops, fxr_tex_triangle's calls
    got=$(FW_PLUGIN_ARGS=$fnargs "$root/scripts/fw-run" "$t" "$elf" "$plugin" "$tmp/a" 2>&1) ||
      die "$t $s: exit status $? under QEMU: $(printf '%s\n' "$got" | head -3)"
    line=$(printf '%s\n' "$got" | grep "^fxr example=$ex " | head -1 || true)
    [ "$line" = "$want" ] || die "$t $s: firmware printed '${line:-<no result line>}', the host build '$want'"
    read -r frame regions unbal < <(sed -n 's/^insns-region=\([0-9]*\) regions=\([0-9]*\) .* unbalanced=\([0-9]*\)$/\1 \2 \3/p' "$tmp/a")
    [ -n "${frame:-}" ] && [ "$unbal" = 0 ] || die "$t $s: plugin output unusable: $(cat "$tmp/a")"
    loops=0 used=""
    k=0
    for n in $names fxr_tex_triangle; do
      k=$((k + 1))
      fl=$(grep '^fn=' "$tmp/a" | sed -n "${k}p")
      ins=$(echo "$fl" | sed -n 's/.* insns=\([0-9]*\) .*/\1/p') calls=$(echo "$fl" | sed -n 's/.* calls=\([0-9]*\)$/\1/p')
      [ -n "$ins" ] || die "$t $s: no plugin count for $n"
      if [ "$n" = fxr_tex_triangle ]; then ncalls=$calls; self=$ins
      else loops=$((loops + ins)); [ "$calls" -gt 0 ] && used="$used$n "; fi
    done
    [ "$ncalls" -gt 0 ] || die "$t $s: fxr_tex_triangle never called in the frame"
    # run 2: fxr_tex_triangle inclusive, from its entry to its one return site
    objdump=arm-none-eabi-objdump
    sites=$($objdump -d "$elf" | grep -E '^ *[0-9a-f]+:.*\<(b|bl|b\.w|blx)(\.[a-z]+)?[[:space:]].*<fxr_tex_triangle>$' || true)
    [ "$(printf '%s\n' "$sites" | grep -c .)" = 1 ] && printf '%s\n' "$sites" | grep -qE '[[:space:]]bl[[:space:]]' ||
      die "$t $s: need exactly one 'bl fxr_tex_triangle' (no tail call) in $elf, found: ${sites:-none}"
    ret=$(printf '0x%x' $((0x$(printf '%s\n' "$sites" | sed 's/^ *\([0-9a-f]*\):.*/\1/') + 4)))
    entry=0x$(awk '$4 == "fxr_tex_triangle" {print $1}' "$tmp/nm")
    # the plugin takes the last begin=/end= given: these replace fw-run's frame markers
    got=$(FW_PLUGIN_ARGS="begin=$entry,end=$ret,regions=$tmp/r" "$root/scripts/fw-run" "$t" "$elf" "$plugin" "$tmp/b" 2>&1) ||
      die "$t $s: exit status $? under QEMU (textured-path run)"
    read -r bregions bunbal < <(sed -n 's/^insns-region=[0-9]* regions=\([0-9]*\) .* unbalanced=\([0-9]*\)$/\1 \2/p' "$tmp/b")
    [ "${bunbal:-1}" = 0 ] && [ "$bregions" -ge "$ncalls" ] && [ "$(wc -l < "$tmp/r")" = "$bregions" ] ||
      die "$t $s: textured-path run: $(cat "$tmp/b"), need >= $ncalls balanced regions"
    tri=$(head -n "$ncalls" "$tmp/r" | awk '{s += $1} END {print s + 0}')
    [ "$tri" -ge $((loops + self)) ] && [ "$tri" -le "$frame" ] ||
      die "$t $s: textured path $tri outside [loops + own = $((loops + self)), frame = $frame]"
    awk -v s="$s" -v f="$hfrag" -v l="$loops" -v t="$tri" -v a="$frame" -v n="$used" \
      'BEGIN { printf "| %s | %d | %.1f | %.1f | %.1f | %s|\n", s, f, l / f, t / f, a / f, n }'
  done
  [ "${TEXCOST_CHECK:-0}" = 0 ] && echo
done
if [ "${TEXCOST_CHECK:-0}" != 0 ]; then echo "test-texcost-fw: ok (${nok:-0} images, every CRC and fragment count equals the host's and fxr-report-probe's)"; fi
