#!/bin/sh
# Writes the meshes of the generated golden scenes into OUTDIR, next to a
# copy of each scene (host_tests/golden/README.md):
#   sphere_r1.ply, sphere_r10000.ply   the built-in 64x32 sphere's topology, radius 1 / 10000
#   bunny_x1.ply, bunny_x8000.ply      examples/data/bun_zipper.ply, coordinates x1 / x8000
# Usage: make-meshes.sh OUTDIR
set -eu
out=$1
here=$(dirname "$0")
mkdir -p "$out"
sphere() {
  awk -v R="$1" -v SL=64 -v ST=32 'BEGIN {
    pi = atan2(0, -1); row = SL + 1
    print "ply"; print "format ascii 1.0"
    print "comment fxr golden test: UV sphere " SL "x" ST ", radius " R " (host_tests/golden/generated/make-meshes.sh)"
    print "element vertex " (ST + 1) * row
    print "property float x"; print "property float y"; print "property float z"
    print "element face " SL * (2 * ST - 2); print "property list uchar int vertex_indices"; print "end_header"
    for (i = 0; i <= ST; i++) { phi = pi * i / ST
      for (j = 0; j <= SL; j++) { th = 2 * pi * j / SL
        printf "%.9g %.9g %.9g\n", R * sin(phi) * sin(th), R * cos(phi), R * sin(phi) * cos(th) } }
    for (i = 0; i < ST; i++) for (j = 0; j < SL; j++) {
      a = i * row + j; b = (i + 1) * row + j; c = b + 1; d = a + 1
      if (i != ST - 1) print "3 " a " " b " " c
      if (i != 0) print "3 " a " " c " " d }
  }' > "$out/$2.tmp" && mv "$out/$2.tmp" "$out/$2"
}
sphere 1 sphere_r1.ply
sphere 10000 sphere_r10000.ply
# the bunny: x y z (the first three numbers of each vertex row) times K
bunny() {
  awk -v K="$1" 'h == 0 { print; if ($1 == "element" && $2 == "vertex") nv = $3; if ($1 == "end_header") h = 1; next }
                 n < nv { printf "%.9g %.9g %.9g", $1 * K, $2 * K, $3 * K; for (i = 4; i <= NF; i++) printf " %s", $i; printf "\n"; n++; next }
                 { print }' "$here/../../../examples/data/bun_zipper.ply" > "$out/$2.tmp" && mv "$out/$2.tmp" "$out/$2"
}
bunny 1 bunny_x1.ply
bunny 8000 bunny_x8000.ply
cp "$here"/*.scene "$out/"
