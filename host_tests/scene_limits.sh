#!/bin/sh
# The documented limits of the scene file (docs/scene-format.md, "Limits"),
# through fxr-render: each one at its value renders (exit 0, the image
# written) and one past it is refused before anything is drawn (exit 2, one
# message "FILE:LINE: ..." naming the line that asks for too much and the
# limit, nothing written).  The limits are the core's build-time values,
# read from the messages of this build (a scene far past each limit), so
# the test follows CORE_DEFS.  Also: errors of the float -> fixed bridge
# name the line of their directive.
#   Usage: scene_limits.sh FXR_RENDER TMPDIR
set -u
r=$1; d=$2
rm -rf "$d"; mkdir -p "$d"
fails=0; n=0; skips=0

head3='fxr-scene 1
camera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10
material m ambient 0.2 0.2 0.2 diffuse 0.8 0.8 0.8 specular 0 0 0 shininess 1'

# run SCENE: fxr-render core only, image to $d/out/c.png; sets rc, lines, left, msg
run() {
  rm -rf "$d/out"; mkdir -p "$d/out"
  "$r" "$1" -o "$d/out/c.png" >"$d/stdout" 2>"$d/stderr"
  rc=$?
  lines=$(wc -l <"$d/stderr")
  left=$(ls -A "$d/out" | wc -l)
  msg=$(cat "$d/stderr")
}
# ok NAME SCENE: renders, exit 0, image written
ok() {
  n=$((n + 1)); run "$2"
  if [ $rc -eq 0 ] && [ -s "$d/out/c.png" ]; then
    echo "limits: ok   $1: exit 0"
  else
    echo "limits: FAIL $1: exit $rc (want 0), image $( [ -s "$d/out/c.png" ] && echo written || echo missing): $msg"
    fails=$((fails + 1))
  fi
}
# refused NAME SCENE PATTERN: exit 2, one stderr line matching PATTERN, nothing written
refused() {
  n=$((n + 1)); run "$2"
  if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && [ "$left" -eq 0 ] && printf '%s\n' "$msg" | grep -q -- "$3"; then
    echo "limits: ok   $1: exit 2: $msg"
  else
    echo "limits: FAIL $1: exit $rc (want 2), $lines stderr lines (want 1), $left files left (want 0), message (want /$3/): $msg"
    fails=$((fails + 1))
  fi
}
skip() { skips=$((skips + 1)); echo "limits: skip $1"; }
# limit_of SCENE SED: the number the refusal message of SCENE states (its
# message stays in $d/stderr: $(last))
limit_of() { run "$1"; printf '%s\n' "$msg" | sed -n "$2" | head -1; }
last() { cat "$d/stderr"; }

# ---- size W H: 1..FXR_MAX_FB_DIM -------------------------------------------
printf '%s\nsize 100000 8\n' "$head3" >"$d/size-far.scene"
max=$(limit_of "$d/size-far.scene" 's/.*size W 100000 is out of range \[1, \([0-9]*\)\].*/\1/p')
if [ -z "$max" ]; then
  n=$((n + 1)); fails=$((fails + 1)); echo "limits: FAIL size: no limit in the message for size 100000: $(last)"
else
  printf '%s\nsize %d 8\nobject quad material m\n' "$head3" "$max" >"$d/size-w.scene"
  ok "size W $max (FXR_MAX_FB_DIM)" "$d/size-w.scene"
  printf '%s\nsize 8 %d\nobject quad material m\n' "$head3" "$max" >"$d/size-h.scene"
  ok "size H $max" "$d/size-h.scene"
  printf '%s\nsize %d 8\nobject quad material m\n' "$head3" $((max + 1)) >"$d/size-w1.scene"
  refused "size W $((max + 1))" "$d/size-w1.scene" "size-w1.scene:4: size W $((max + 1)) is out of range \[1, $max\]"
  printf '%s\n\nsize 8 %d\n' "$head3" $((max + 1)) >"$d/size-h1.scene"
  refused "size H $((max + 1))" "$d/size-h1.scene" "size-h1.scene:5: size H $((max + 1)) is out of range \[1, $max\]"
fi

# ---- lights: at most FXR_MAX_LIGHTS ------------------------------------------
lights() { i=0; while [ $i -lt "$1" ]; do echo "light point pos $i 2 3 color 0.1 0.1 0.1"; i=$((i + 1)); done; }
{ printf '%s\nsize 8 8\n' "$head3"; lights 40; } >"$d/lights-far.scene"
max=$(limit_of "$d/lights-far.scene" 's/.*too many lights (at most \([0-9]*\).*/\1/p')
if [ -z "$max" ]; then
  n=$((n + 1)); fails=$((fails + 1)); echo "limits: FAIL lights: no limit in the message for 40 lights: $(last)"
else
  { printf '%s\nsize 8 8\n' "$head3"; lights "$max"; echo "object quad material m"; } >"$d/lights.scene"
  ok "$max lights (FXR_MAX_LIGHTS)" "$d/lights.scene"
  { printf '%s\nsize 8 8\n' "$head3"; lights $((max + 1)); echo "object quad material m"; } >"$d/lights1.scene"
  refused "$((max + 1)) lights" "$d/lights1.scene" "lights1.scene:$((max + 5)): too many lights (at most $max"
fi

# ---- vertices per mesh: FXR_INDEX_BITS ---------------------------------------
printf '%s\nsize 8 8\nobject grid 1024 1024 material m\n' "$head3" >"$d/verts-far.scene"
run "$d/verts-far.scene"
max=$(printf '%s\n' "$msg" | sed -n 's/.*more than the \([0-9]*\) a mesh can index.*/\1/p')
if [ $rc -eq 0 ]; then
  skip "vertices per mesh: grid 1024 1024 renders: this build's index type holds every shape (FXR_INDEX_BITS 32)"
elif [ "$max" != 65535 ]; then
  n=$((n + 1)); fails=$((fails + 1)); echo "limits: FAIL vertices: expected the 16-bit limit 65535 in: $msg"
else
  # (NX+1)(NY+1) vertices, shared (Gouraud with vertex normals)
  printf '%s\nsize 8 8\nobject grid 254 256 material m\n' "$head3" >"$d/grid.scene"
  ok "grid 254 256: 65535 vertices" "$d/grid.scene"
  printf '%s\nsize 8 8\nobject grid 255 255 material m\n' "$head3" >"$d/grid1.scene"
  refused "grid 255 255: 65536 vertices" "$d/grid1.scene" "grid1.scene:5: the built-in grid needs 65536 vertices in the core, more than the 65535"
  printf '%s\nsize 8 8\nobject sphere 256 254 material m\n' "$head3" >"$d/sphere.scene"
  ok "sphere 256 254: 65535 vertices" "$d/sphere.scene"
  printf '%s\nsize 8 8\nobject sphere 255 255 material m\n' "$head3" >"$d/sphere1.scene"
  refused "sphere 255 255: 65536 vertices" "$d/sphere1.scene" "sphere1.scene:5: the built-in sphere needs 65536 vertices"
  # smooth shading with face normals: 3 per triangle (2 NX NY triangles)
  printf '%s\nsize 8 8\nobject grid 86 127 material m normals face\n' "$head3" >"$d/gridf.scene"
  ok "grid 86 127 gouraud normals face: 3 x 21844 = 65532 vertices" "$d/gridf.scene"
  printf '%s\nsize 8 8\nobject grid 33 331 material m normals face\n' "$head3" >"$d/gridf1.scene"
  refused "grid 33 331 gouraud normals face: 3 x 21846 = 65538 vertices" "$d/gridf1.scene" "gridf1.scene:5: the built-in grid needs 65538 vertices in the core (3 per triangle"
  # a PLY: one triangle and NV vertices
  plyv() {
    awk -v N="$1" 'BEGIN { print "ply"; print "format ascii 1.0"; print "element vertex " N
      print "property float x"; print "property float y"; print "property float z"
      print "element face 1"; print "property list uchar int vertex_indices"; print "end_header"
      for (i = 0; i < N; i++) printf "%.6f %.6f 0\n", (i % 256) / 128 - 1, int(i / 256) / 128 - 1
      print "3 0 1 256" }' >"$2"
  }
  plyv 65535 "$d/v65535.ply"; plyv 65536 "$d/v65536.ply"
  printf '%s\nsize 8 8\nobject v65535.ply material m\n' "$head3" >"$d/plyv.scene"
  ok "PLY with 65535 vertices" "$d/plyv.scene"
  printf '%s\nsize 8 8\nobject v65536.ply material m\n' "$head3" >"$d/plyv1.scene"
  refused "PLY with 65536 vertices" "$d/plyv1.scene" "plyv1.scene:5: '.*v65536.ply' needs 65536 vertices in the core, more than the 65535"
fi

# ---- vertices per PLY face: FXR_MESH_MAX_POLY ---------------------------------
# a regular N-gon
polyply() {
  awk -v N="$1" 'BEGIN { pi = atan2(0, -1); print "ply"; print "format ascii 1.0"; print "element vertex " N
    print "property float x"; print "property float y"; print "property float z"
    print "element face 1"; print "property list ushort int vertex_indices"; print "end_header"
    for (i = 0; i < N; i++) printf "%.6f %.6f 0\n", cos(2 * pi * i / N), sin(2 * pi * i / N)
    printf "%d", N; for (i = 0; i < N; i++) printf " %d", i; printf "\n" }' >"$2"
}
polyply 5000 "$d/poly-far.ply"
printf '%s\nsize 8 8\nobject poly-far.ply material m\n' "$head3" >"$d/poly-far.scene"
max=$(limit_of "$d/poly-far.scene" 's/.*face 0 has 5000 vertices, more than the \([0-9]*\) the core triangulates.*/\1/p')
if [ -z "$max" ]; then
  n=$((n + 1)); fails=$((fails + 1)); echo "limits: FAIL face size: no limit in the message for a 5000-gon: $(last)"
else
  polyply "$max" "$d/poly.ply"; polyply $((max + 1)) "$d/poly1.ply"
  printf '%s\nsize 8 8\nobject poly.ply material m\n' "$head3" >"$d/poly.scene"
  ok "a $max-vertex face (FXR_MESH_MAX_POLY)" "$d/poly.scene"
  printf '%s\nsize 8 8\nobject poly1.ply material m\n' "$head3" >"$d/poly1.scene"
  refused "a $((max + 1))-vertex face" "$d/poly1.scene" "poly1.scene:5: '.*poly1.ply': face 0 has $((max + 1)) vertices, more than the $max the core triangulates"
fi

# ---- eye-space coordinates: FXR_EYE_COORD_MAX ----------------------------------
# quad corners at x = +-S, camera on the z axis: the largest |eye x| is S
cam='fxr-scene 1
size 16 16
camera eye 0 0 100 target 0 0 0 up 0 1 0 fovy 45 near 1 far 1000
material m ambient 0.2 0.2 0.2 diffuse 0.8 0.8 0.8 specular 0 0 0 shininess 1'
printf '%s\nobject quad material m scale 1000000\n' "$cam" >"$d/eye-far.scene"
max=$(limit_of "$d/eye-far.scene" 's/.*beyond the core.s range of +-\([0-9]*\) (FXR_EYE_COORD_MAX).*/\1/p')
if [ -z "$max" ]; then
  n=$((n + 1)); fails=$((fails + 1)); echo "limits: FAIL eye space: no limit in the message for scale 1e6: $(last)"
else
  printf '%s\nobject quad material m scale %d\n' "$cam" "$max" >"$d/eye.scene"
  ok "quad reaching eye-space $max (FXR_EYE_COORD_MAX)" "$d/eye.scene"
  printf '%s\nobject quad material m scale %d\n' "$cam" $((max + 1)) >"$d/eye1.scene"
  refused "quad reaching eye-space $((max + 1))" "$d/eye1.scene" "eye1.scene:5: object reaches eye-space coordinate $((max + 1)), beyond"
  printf '%s\nlight point pos %d 0 100 color 1 1 1\nobject quad material m\n' "$cam" "$max" >"$d/leye.scene"
  ok "point light at eye-space $max" "$d/leye.scene"
  printf '%s\nlight point pos %d 0 100 color 1 1 1\nobject quad material m\n' "$cam" $((max + 1)) >"$d/leye1.scene"
  refused "point light at eye-space $((max + 1))" "$d/leye1.scene" "leye1.scene:5: light position reaches eye-space coordinate $((max + 1))"
fi

# ---- bridge errors name their line ---------------------------------------------
printf 'fxr-scene 1\nsize 8 8\n\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 20000 far 30000\n' >"$d/volume.scene"
refused "camera volume" "$d/volume.scene" "volume.scene:4: camera volume not representable in Q16.16"
printf 'fxr-scene 1\nsize 8 8\ncamera eye 0 0 40000 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n' >"$d/camq.scene"
refused "camera outside Q16.16" "$d/camq.scene" "camq.scene:3: camera outside the Q16.16 range"
printf 'fxr-scene 1\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nsize 8 8\nlight point pos 0 40000 0 color 1 1 1\n' >"$d/lightq.scene"
refused "light outside Q16.16" "$d/lightq.scene" "lightq.scene:4: light position outside the Q16.16 range"

echo "limits: $((n - fails))/$n passed, $skips skipped"
[ $fails -eq 0 ]
