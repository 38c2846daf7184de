#!/bin/sh
# fxr-render's command-line contract: exit 2 with one message naming the file
# and line on bad input, and no file written; exit 0 and every requested file
# written on good input (needs the core bridge; without it: exit 1 and the
# reason).  Usage: fxr_render_cli.sh FXR_RENDER TMPDIR
set -u
r=$1; d=$2
rm -rf "$d"; mkdir -p "$d"
fails=0; n=0
data=host_tests/data/scenes

# expect NAME WANT_RC STDERR_PATTERN ARGS...: runs fxr-render ARGS with
# outputs in $d/out, checks the exit code, the message and that $d/out is empty.
expect() {
  name=$1; want=$2; pat=$3; shift 3
  n=$((n + 1))
  rm -rf "$d/out"; mkdir -p "$d/out"
  "$r" "$@" >"$d/stdout" 2>"$d/stderr"
  rc=$?
  lines=$(wc -l <"$d/stderr")
  left=$(ls -A "$d/out" | wc -l)
  if [ $rc -ne "$want" ] || ! grep -q -- "$pat" "$d/stderr" || [ "$lines" -ne 1 ] || [ "$left" -ne 0 ]; then
    echo "cli: FAIL $name: exit $rc (want $want), $lines stderr lines (want 1), $left files left (want 0): $(cat "$d/stderr")"
    fails=$((fails + 1))
  else
    echo "cli: ok   $name: exit $rc: $(cat "$d/stderr")"
  fi
}

o="-o $d/out/c.png --depth-out $d/out/z.png --ref-out $d/out/r.png --diff-out $d/out/d.png"
printf 'fxr-scene 1\nsize 8 8\nbogus 1\n' >"$d/unknown.scene"
printf 'fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nobject cube material nope\n' >"$d/nomat.scene"
printf 'fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nmaterial m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\nobject broken.ply material m\n' >"$d/badply.scene"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n2\n' >"$d/broken.ply"

# shellcheck disable=SC2086
expect "unknown keyword"  2 "unknown.scene:3: unknown keyword 'bogus'" "$d/unknown.scene" --ref osmesa $o
# shellcheck disable=SC2086
expect "unknown material" 2 "nomat.scene:4: unknown material 'nope'" "$d/nomat.scene" --ref osmesa $o
# shellcheck disable=SC2086
expect "malformed PLY"    2 "badply.scene:5: " "$d/badply.scene" --ref osmesa $o
printf 'fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nmaterial m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\nobject cube material m scale 40000\n' >"$d/huge.scene"
# the core cannot represent it (Q16.16): the bridge's exit 2, with file and line
# shellcheck disable=SC2086
expect "outside fixed point" 2 "huge.scene:5: " "$d/huge.scene" --ref osmesa $o
# shellcheck disable=SC2086
expect "missing scene"    2 "no-such.scene:0: cannot open" "$d/no-such.scene" --ref osmesa $o
expect "unknown option"   2 "unknown option '--bogus'" "$data/nolight.scene" --bogus -o "$d/out/c.png"
expect "bad --format"     2 "format takes rgb565 or rgb888" "$data/nolight.scene" --format rgb444
expect "bad --frames"     2 "frames takes a count" "$data/nolight.scene" --frames 0
expect "unknown --ref"    2 "unknown reference 'vulkan'" "$data/nolight.scene" --ref vulkan
expect "diff without ref" 2 "need --ref osmesa" "$data/nolight.scene" --diff-out "$d/out/d.png"

# Good input: every requested file, exit 0, JSON with the contract's fields.
n=$((n + 1))
rm -rf "$d/out"; mkdir -p "$d/out"
# shellcheck disable=SC2086
"$r" "$data/all_keywords.scene" --ref osmesa --json $o >"$d/stdout" 2>"$d/stderr"
rc=$?
if [ $rc -eq 1 ] && grep -q "built without the core bridge" "$d/stderr"; then
  left=$(ls -A "$d/out" | wc -l)
  echo "cli: FAIL good scene: the core bridge is not linked yet ($(cat "$d/stderr")); $left files written (want 0)"
  fails=$((fails + 1))
elif [ $rc -ne 0 ]; then
  echo "cli: FAIL good scene: exit $rc: $(cat "$d/stderr")"; fails=$((fails + 1))
else
  miss=""
  for f in c.png z.png r.png d.png; do [ -s "$d/out/$f" ] || miss="$miss $f"; done
  for k in width height triangles pixels_drawn render_ms psnr_db rmse max_abs over_tol_pct coverage_mismatch_px depth_max_lsb depth_mean_lsb ref_ms; do
    grep -q "\"$k\": " "$d/stdout" || miss="$miss json:$k"
  done
  tmp=$(ls -A "$d/out" | grep -c '\.tmp-' || true)
  if [ -n "$miss" ] || [ "$tmp" -ne 0 ]; then
    echo "cli: FAIL good scene: missing$miss; $tmp temporary files left"; fails=$((fails + 1))
  else
    echo "cli: ok   good scene: exit 0, 4 files, JSON complete"
  fi
fi
echo "cli: $((n - fails))/$n passed"
[ $fails -eq 0 ]
