#!/usr/bin/env bash
# tools/texcost/measure.sh PROBE: x86 instructions per textured fragment
# (callgrind, exact and repeatable) for the scenes of tools/texcost/, one
# frame of fxr_render in RGB565 with 16-bit depth (fxr-report-probe
# --rgb565).  Prints a markdown table: fragments written; instructions of
# the span loops (raster_tex.c's rows* functions: per row set-up and the
# per-pixel loop) per fragment; of the whole textured triangle path
# (fxr_tex_triangle inclusive: set-up, perspective segments, loops) per
# fragment; of the frame (fxr_render: clear, vertices, everything) per
# fragment.  docs/textures.md quotes it (make tex-cost).
set -euo pipefail
probe=$1
dir=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| scene | fragments | span loops / fragment | textured path / fragment | frame / fragment | loops used |"
echo "|---|---:|---:|---:|---:|---|"
for s in nearest linear nearest-persp linear-persp; do
  out=$(valgrind --tool=callgrind --toggle-collect=fxr_render --callgrind-out-file="$tmp/cg.$s" \
        "$probe" "$dir/$s.scene" --frames 1 --rgb565 2>/dev/null)
  frags=$(printf '%s\n' "$out" | sed -n 's/.*"pixels_drawn": \([0-9]*\).*/\1/p')
  callgrind_annotate --auto=no --inclusive=yes "$tmp/cg.$s" > "$tmp/inc.$s" 2>/dev/null
  callgrind_annotate --auto=no "$tmp/cg.$s" > "$tmp/self.$s" 2>/dev/null
  num() { tr -d , | awk '{print $1}'; }
  total=$(grep 'PROGRAM TOTALS' "$tmp/inc.$s" | num)
  tri=$(grep ':fxr_tex_triangle ' "$tmp/inc.$s" | head -1 | num)
  # (every file's lines of the loops: callgrind names inlined helpers by
  # the file they are written in, e.g. tex_internal.h:rows565_l_mask_mod)
  loops=$(grep -E '\.[ch]:rows[a-z0-9_]*( |$)' "$tmp/self.$s" | tr -d , | awk '{s += $1} END {print s + 0}')
  names=$(grep -oE '\.[ch]:rows[a-z0-9_]*' "$tmp/self.$s" | sed 's/^.*://' | sort -u | tr '\n' ' ')
  awk -v s="$s" -v f="$frags" -v l="$loops" -v t="$tri" -v a="$total" -v n="$names" \
    'BEGIN { printf "| %s | %d | %.1f | %.1f | %.1f | %s|\n", s, f, l / f, t / f, a / f, n }'
done
