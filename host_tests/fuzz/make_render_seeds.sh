#!/bin/sh
# Writes the seed corpus of fuzz_render (host_tests/fuzz/corpus/render/):
# scene text, a NUL byte, the bytes of mesh.ply.  Rerun after changing the
# scene format or the seed list; the outputs are committed.
#   - every examples/*.scene that needs no PLY, as it is;
#   - every small PLY of the test sets (host_tests/data/ply, fuzz/corpus/ply,
#     under 8 KiB) behind a scene that loads it as mesh.ply, once per
#     shading mode, with the other object keywords varied;
#   - hand-made meshes: a concave L-shaped hexagon, vertex colours, a
#     collinear-vertex face, a clockwise face.
set -eu
cd "$(dirname "$0")/../.."
out=host_tests/fuzz/corpus/render
rm -f "$out"/*.in
for s in examples/*.scene; do
  grep -q '\.ply' "$s" && continue
  cp "$s" "$out/example-$(basename "$s" .scene).in"
done
head='fxr-scene 1
size 48 40
clear 0.1 0.1 0.2
camera eye 0.3 0.4 3 target 0 0 0 up 0 1 0 fovy 50 near 0.5 far 10
material m ambient 0.2 0.2 0.2 diffuse 0.7 0.6 0.5 specular 0.5 0.5 0.5 shininess 24
light directional dir -0.3 -0.5 -1 color 1 1 1
light point pos 1 2 3 color 0.6 0.6 0.6 attenuation 1 0.1 0
light spot pos -1 1 3 dir 0.3 -0.3 -1 color 0.5 0.5 0.5 cutoff 30 exponent 4
'
opts="shading flat|shading gouraud cull back|shading phong depth lequal|shading gouraud mode line|shading flat mode point"
seed() {  # NAME OBJECT-OPTIONS PLY-FILE
  { printf '%s' "$head"; printf 'object mesh.ply material m %s\n' "$2"; printf '\0'; cat "$3"; } >"$out/$1.in"
}
i=0
for p in host_tests/data/ply/*.ply fuzz/corpus/ply/*.ply; do
  [ "$(wc -c <"$p")" -lt 8192 ] || continue
  i=$((i + 1))
  o=$(echo "$opts" | cut -d'|' -f$(( (i % 5) + 1 )))
  # 'cull'/'depth' are scene directives, not object options: move them
  case $o in
    *"cull back"*) o=${o% cull back}; extra='cull back' ;;
    *"depth lequal"*) o=${o% depth lequal}; extra='depth 16 func lequal' ;;
    *) extra='' ;;
  esac
  { printf '%s' "$head"; [ -n "$extra" ] && printf '%s\n' "$extra"; printf 'object mesh.ply material m %s scale 0.8\n' "$o"; printf '\0'; cat "$p"; } \
    >"$out/ply-$(basename "$p" .ply).in"
done
tmp=$(mktemp)
printf 'ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n-0.5 1 0\n-1 1 0\n-1 -1 0\n1 -1 0\n1 -0.5 0\n-0.5 -0.5 0\n6 0 1 2 3 4 5\n' >"$tmp"
seed concave-l "shading flat" "$tmp"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n-1 -1 0 255 0 0\n1 -1 0 0 255 0\n1 1 0 0 0 255\n-1 1 0 255 255 0\n3 0 1 2\n3 0 2 3\n' >"$tmp"
seed vertex-colors "shading gouraud" "$tmp"
printf 'ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n-1 -1 0\n0 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n5 0 1 2 3 4\n' >"$tmp"
seed collinear "shading phong" "$tmp"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n-1 -1 0\n-1 1 0\n1 1 0\n1 -1 0\n4 0 1 2 3\n' >"$tmp"
seed clockwise "shading gouraud" "$tmp"
rm -f "$tmp"
echo "make_render_seeds: $(ls "$out" | wc -l) seeds in $out"
