#!/bin/sh
# fxr-render's command-line contract: exit 2 with one message naming the file
# and line on bad input, and no file written; exit 0 and every requested file
# written on good input (needs the core bridge; without it: exit 1 and the
# reason).  Usage: fxr_render_cli.sh FXR_RENDER TMPDIR
set -u
r=$1; d=$2
# a tmpfs left mounted by an interrupted run (the full-disk case below)
umount "$d/full" 2>/dev/null
rm -rf "$d"; mkdir -p "$d"
fails=0; n=0; skips=0
data=host_tests/data/scenes

# expect NAME WANT_RC STDERR_PATTERN ARGS...: runs fxr-render ARGS with
# outputs in $d/out, checks the exit code, the message and that $d/out is
# empty.  A run that hangs is killed after 60 s (exit 124: a failure).
expect() {
  name=$1; want=$2; pat=$3; shift 3
  n=$((n + 1))
  rm -rf "$d/out"; mkdir -p "$d/out"
  timeout 60 "$r" "$@" >"$d/stdout" 2>"$d/stderr"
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

# Options given twice, outputs naming one file (however spelled), an output
# naming the scene: refused before rendering.
expect "-o twice"         2 "fxr-render: -o given twice" "$data/nolight.scene" -o "$d/out/a.png" -o "$d/out/b.png"
expect "--format twice"   2 "fxr-render: --format given twice" "$data/nolight.scene" --format rgb565 --format rgb888
expect "-o = --depth-out" 2 "-o and --depth-out name the same file" "$data/nolight.scene" -o "$d/out/x.png" --depth-out "$d/out/x.png"
expect "ref = diff (./)"  2 "--ref-out and --diff-out name the same file" "$data/nolight.scene" --ref osmesa \
  --ref-out "$d/out/r.png" --diff-out "$d/out/./r.png"
expect "-o = the scene"   2 "-o and the scene name the same file" "$d/unknown.scene" -o "$d/unknown.scene"

# Not regular files: refused at once (a device never ends, a FIFO blocks).
printf 'fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nmaterial m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 1\nobject /dev/zero material m\n' >"$d/zero.scene"
rm -f "$d/fifo"; mkfifo "$d/fifo"
sed "s|/dev/zero|fifo|" "$d/zero.scene" >"$d/fifo.scene"   # relative to the scene
expect "mesh /dev/zero"   2 "zero.scene:5: cannot open '/dev/zero': not a regular file" "$d/zero.scene" -o "$d/out/c.png"
expect "scene /dev/zero"  2 "/dev/zero:0: cannot open: not a regular file" /dev/zero -o "$d/out/c.png"
expect "scene directory"  2 ":0: cannot open: a directory" "$d" -o "$d/out/c.png"
expect "mesh FIFO"        2 "fifo.scene:5: cannot open '.*fifo': not a regular file" "$d/fifo.scene" -o "$d/out/c.png"
expect "scene FIFO"       2 "fifo:0: cannot open: not a regular file" "$d/fifo" -o "$d/out/c.png"

# --help: the usage on stdout, exit 0, nothing on stderr.
n=$((n + 1))
"$r" --help >"$d/stdout" 2>"$d/stderr"; rc=$?
if [ $rc -eq 0 ] && grep -q '^usage: fxr-render SCENE' "$d/stdout" && [ ! -s "$d/stderr" ]; then
  echo "cli: ok   --help: exit 0, usage on stdout"
else
  echo "cli: FAIL --help: exit $rc (want 0), stdout '$(head -1 "$d/stdout")', stderr '$(head -1 "$d/stderr")' (want usage on stdout, stderr empty)"
  fails=$((fails + 1))
fi

# Writes that fail: exit 1, one message, nothing left behind.
# failed_write NAME PATTERN DIR CMD...: DIR must hold after the run exactly
# what it held before.
failed_write() {
  name=$1; pat=$2; dir=$3; shift 3
  n=$((n + 1))
  before=$(ls -A "$dir" | sort | tr '\n' ' ')
  "$@" >"$d/stdout" 2>"$d/stderr"
  rc=$?
  after=$(ls -A "$dir" | sort | tr '\n' ' ')
  lines=$(wc -l <"$d/stderr")
  if [ $rc -ne 1 ] || ! grep -q -- "$pat" "$d/stderr" || [ "$lines" -ne 1 ] || [ "$before" != "$after" ]; then
    echo "cli: FAIL $name: exit $rc (want 1), $lines stderr lines (want 1, matching '$pat'), files before '$before' after '$after': $(cat "$d/stderr")"
    fails=$((fails + 1))
  else
    echo "cli: ok   $name: exit 1: $(cat "$d/stderr")"
  fi
}
# A file size limit (RLIMIT_FSIZE, any user): writes past it fail with EFBIG
# (SIGXFSZ ignored, as the shell passes it on).  The 320x240 colour PNG
# (~1.3 KB) fits under 64 blocks (32 or 64 KiB), the uncompressed PGM depth
# (77 KB) not: the run must remove the PNG it had already written.
rm -rf "$d/out"; mkdir -p "$d/out"
failed_write "file size limit, 2nd output" "z.pgm: File too large" "$d/out" \
  sh -c 'trap "" XFSZ; ulimit -f 64; exec "$@"' sh "$r" examples/cube.scene -o "$d/out/c.png" --depth-out "$d/out/z.pgm"
failed_write "file size limit, PNG" "c.png: File too large" "$d/out" \
  sh -c 'trap "" XFSZ; ulimit -f 1; exec "$@"' sh "$r" examples/cube.scene -o "$d/out/c.png"
# The report on stdout cannot be written: the files are not kept either.
failed_write "stdout full" "cannot write the report to stdout: No space left on device" "$d/out" \
  sh -c 'exec "$@" >/dev/full' sh "$r" examples/cube.scene --json -o "$d/out/c.png"
# A full file system (ENOSPC): a 64 KiB tmpfs filled up.  Mounting needs
# root (CAP_SYS_ADMIN); elsewhere this case is a counted skip.
mkdir -p "$d/full"
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=64k fxr-cli-full "$d/full" 2>"$d/mount.err"; then
  trap 'umount "$d/full" 2>/dev/null' EXIT
  dd if=/dev/zero of="$d/full/filler" bs=4k 2>/dev/null
  failed_write "full file system, PNG" "c.png: No space left on device" "$d/full" \
    "$r" examples/cube.scene -o "$d/full/c.png"
  failed_write "full file system, EXR depth" "z.exr: " "$d/full" \
    "$r" examples/cube.scene --depth-out "$d/full/z.exr"
  umount "$d/full"
else
  skips=$((skips + 1))
  echo "SKIP: cli full file system: cannot mount a tmpfs here ($( [ "$(id -u)" -eq 0 ] && head -1 "$d/mount.err" || echo "not root" ))"
fi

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
echo "cli: $((n - fails))/$n passed, $skips skipped"
[ $fails -eq 0 ]
