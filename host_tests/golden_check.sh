#!/bin/sh
# Golden tests and the demo table: every example scene rendered by the core
# and by the OSMesa reference, compared by fxr-render --json.
#
#   golden_check.sh test FXR_RENDER BOUNDS OUTDIR SCENE...   check each scene against its
#                                                           line in BOUNDS (+ one idiff check)
#   golden_check.sh demo FXR_RENDER OUTDIR SCENE...          write OUTDIR/<scene>{,-ref,-diff}.png
#                                                           and print the summary table
# Exit 0 when every scene passes (test) / renders (demo), 1 otherwise.
# GOLDEN_FLAGS: extra fxr-render options (test-golden-compact: --compact,
# the same bounds with the meshes in the core's compact form).
set -u
flags=${GOLDEN_FLAGS:-}
mode=$1; render=$2; shift 2
if [ "$mode" = test ]; then bounds=$1; shift; fi
out=$1; shift

if [ ! -x "$render" ]; then
  echo "golden: $render is not built" >&2; exit 1
fi
if [ $# -eq 0 ]; then
  echo "golden: FAIL: no examples/*.scene to render (the examples are not in the tree yet)"; exit 1
fi
mkdir -p "$out"
nscenes=$#

# json FIELD: the number of FIELD in $json
num() { printf '%s\n' "$json" | sed -n "s/.*\"$1\": \([-0-9.eE+]*\).*/\1/p"; }

fails=0
if [ "$mode" = demo ]; then
  printf '%-22s %9s %7s %18s %15s %9s %10s\n' scene "PSNR dB" "max err" "cov px" "depth max/mean" "core ms" "OSMesa ms"
fi
for sc in "$@"; do
  name=$(basename "$sc" .scene)
  errf="$out/.$name.err"
  # shellcheck disable=SC2086
  json=$("$render" "$sc" $flags --ref osmesa --json --frames 3 -o "$out/$name.png" --ref-out "$out/$name-ref.png" \
         --diff-out "$out/$name-diff.png" --depth-out "$out/$name-depth.png" 2>"$errf")
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "golden: FAIL $name: fxr-render exit $rc: $(cat "$errf")"
    fails=$((fails + 1)); rm -f "$errf"; continue
  fi
  rm -f "$errf"
  psnr=$(num psnr_db); maxe=$(num max_abs); covpx=$(num coverage_mismatch_px); covpct=$(num coverage_mismatch_pct)
  dmax=$(num depth_max_lsb); dmean=$(num depth_mean_lsb); dp99=$(num depth_p99_lsb); cms=$(num render_ms); rms=$(num ref_ms)
  if [ "$mode" = demo ]; then
    printf '%-22s %9.2f %7.0f %18s %15s %9.3f %10.3f\n' "$name" "$psnr" "$maxe" "$covpx ($(printf %.3f "$covpct")%)" \
      "$(printf '%.0f/%.2f' "$dmax" "$dmean")" "$cms" "$rms"
    continue
  fi
  # a line NAME+compact (GOLDEN_FLAGS=--compact) overrides NAME's
  line=
  if [ -n "$flags" ]; then line=$(grep -E "^$name\+${flags#--}[[:space:]]" "$bounds" | head -1); fi
  [ -n "$line" ] || line=$(grep -E "^$name[[:space:]]" "$bounds" | head -1)
  if [ -z "$line" ]; then
    echo "golden: FAIL $name: no bounds line in $bounds (add: $name MIN_PSNR MAX_COV_PCT MAX_DEPTH_LSB MAX_DEPTH_MEAN_LSB MAX_DEPTH_P99_LSB)"
    fails=$((fails + 1)); continue
  fi
  read -r _n bpsnr bcov bdmax bdmean bdp99 _rest <<EOF
$line
EOF
  if [ -z "${bdp99:-}" ]; then
    echo "golden: FAIL $name: bounds line has fewer than 5 numbers: $line"
    fails=$((fails + 1)); continue
  fi
  verdict=$(awk -v p="$psnr" -v c="$covpct" -v d="$dmax" -v m="$dmean" -v q="$dp99" \
                -v bp="$bpsnr" -v bc="$bcov" -v bd="$bdmax" -v bm="$bdmean" -v bq="$bdp99" '
    function v(ok) { return ok ? "ok" : "FAIL" }
    BEGIN {
      f = (p >= bp) && (c <= bc) && (d <= bd) && (m <= bm) && (q <= bq)
      printf "%s  PSNR %.2f >= %s %s | coverage %.4f%% <= %s%% %s | depth max %d <= %s %s | mean %.3f <= %s %s | p99 %d <= %s %s\n",
        f ? "pass" : "FAIL", p, bp, v(p >= bp), c, bc, v(c <= bc), d, bd, v(d <= bd), m, bm, v(m <= bm), q, bq, v(q <= bq)
    }')
  echo "golden${flags:+ ($flags)}: $name: $verdict"
  case "$verdict" in FAIL*) fails=$((fails + 1)) ;; esac
done

if [ "$mode" = test ]; then
  # Second opinion on one scene with OIIO's idiff (exit 0 pass, 1 warn, 2+ fail).
  # -fail 0.004 is ~1/255: a pixel "fails" when a channel is off by > 1 level;
  # the scene passes when at most FAILPCT % of the pixels fail.
  idl=$(grep -E '^idiff[[:space:]]' "$bounds" | head -1)
  if [ -n "$idl" ]; then
    read -r _k iname ipct _rest <<EOF
$idl
EOF
    if [ -f "$out/$iname.png" ] && [ -f "$out/$iname-ref.png" ]; then
      idiff -fail 0.004 -failpercent "$ipct" -warn 0.004 -warnpercent "$ipct" "$out/$iname.png" "$out/$iname-ref.png" >"$out/.idiff.txt" 2>&1
      irc=$?
      summary=$(grep -E 'PASS|WARNING|FAILURE|Mean error|RMS|Peak|PSNR' "$out/.idiff.txt" | tr '\n' ';')
      if [ $irc -le 1 ]; then
        echo "golden: idiff $iname (-fail 0.004 -failpercent $ipct): exit $irc ok: $summary"
      else
        echo "golden: idiff $iname (-fail 0.004 -failpercent $ipct): exit $irc FAIL: $summary"
        fails=$((fails + 1))
      fi
      rm -f "$out/.idiff.txt"
    else
      echo "golden: FAIL idiff: $iname was not rendered"
      fails=$((fails + 1))
    fi
  else
    echo "golden: FAIL: no 'idiff SCENE FAILPCT' line in $bounds"
    fails=$((fails + 1))
  fi
  if [ $fails -ne 0 ]; then echo "golden: $fails failed"; exit 1; fi
  echo "golden: all $nscenes scenes within bounds"
fi
[ $fails -eq 0 ]
