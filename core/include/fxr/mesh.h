/* fxr meshes: polygons -> triangles, and the built-in shapes.
 *
 * Input polygons are the PLY reader's layout (vertex list + face list, as
 * in the notes): polygon f is face_idx[face_start[f] .. face_start[f+1]).
 * Output is the fxr_mesh index format of fxr/render.h: 3 fxr_index per
 * triangle, counter-clockwise = front, winding kept from the polygon.
 * Nothing is allocated: the caller passes the arrays (sized with the
 * *_count / *_size functions) and, for triangulation, a scratch array.
 */
#ifndef FXR_MESH_H
#define FXR_MESH_H

#include <stddef.h>
#include "fxr/render.h"

/** Largest polygon fxr_mesh_triangulate accepts (vertices).  Values
    3..4096, default 256.  Bounds the 64-bit sums of the convexity and ear
    tests (see mesh_tri.c) and the scratch size. */
#ifndef FXR_MESH_MAX_POLY
#define FXR_MESH_MAX_POLY 256
#endif
#if FXR_MESH_MAX_POLY < 3 || FXR_MESH_MAX_POLY > 4096
#error "FXR_MESH_MAX_POLY must be 3..4096"
#endif

/* Triangles the polygons become: sum of (size - 2).  Returns UINT32_MAX if
   a polygon has fewer than 3 vertices or the sum overflows. */
uint32_t fxr_mesh_count_triangles(const uint32_t *face_start, uint32_t nfaces);

/* int32_t words of scratch fxr_mesh_triangulate needs for polygons of up
   to max_poly vertices (4 per vertex: projected x, y, prev, next). */
static inline uint32_t fxr_mesh_scratch_words(uint32_t max_poly) { return 4u * max_poly; }

/* Triangulates every polygon into tri_idx (3 * max_tris entries) and
 * writes the triangle count to *ntris.
 *
 * Method, per polygon of n vertices v0..v(n-1):
 *   n == 3: the triangle itself.
 *   strictly convex (every corner turns the same way as the polygon's
 *   Newell normal, none is collinear): a fan from v0.  Triangle 0 is
 *   (v0, v1, v2), triangle k >= 1 is (v(k+1), v(k+2), v0): the fan
 *   triangle rotated so that a quad (a,b,c,d) gives (a,b,c), (c,d,a), the
 *   notes' triangle table.
 *   concave, or with a collinear corner (a fan there would cut a zero-area
 *   triangle, losing outline edges in line mode and that corner's colour
 *   and normal): ear clipping (Meisters 1975) in the plane that drops the
 *   largest axis of the Newell normal: repeatedly cut the first ear (a
 *   strictly convex corner whose triangle contains no other remaining vertex, on
 *   its edges included), scanning on from the last cut, until three
 *   vertices are left.  O(n^2) per cut, exact integer orientation tests.
 *   If no ear exists (self-intersecting or degenerate input) the next
 *   convex corner, or else the next corner, is cut, so the loop always
 *   ends after n - 2 cuts and the output count is always n - 2.
 * Each triangle keeps the polygon's vertex order, so the winding of the
 * input is preserved.  Positions are used relative to the polygon's first
 * vertex, shifted right just enough that its extent fits 2^24 units
 * (256.0 in Q16.16: no shift at all for ordinary models), which keeps
 * every product and sum in 64 bits.
 *
 * Returns FXR_OK, FXR_ERR_ARG (a NULL array, a polygon < 3 or > the limit
 * FXR_MESH_MAX_POLY, an index >= nverts or beyond the fxr_index type),
 * FXR_ERR_SCRATCH (scratch_words < fxr_mesh_scratch_words(largest
 * polygon), or more triangles than max_tris).  On error *ntris = 0. */
int fxr_mesh_triangulate(const fxr_vec3 *pos, uint32_t nverts,
                         const uint32_t *face_start, const uint32_t *face_idx, uint32_t nfaces,
                         fxr_index *tri_idx, uint32_t max_tris, uint32_t *ntris,
                         int32_t *scratch, uint32_t scratch_words);

/* Built-in shapes (docs/scene-format.md), generated in fixed point with
 * the topology the hosted double-precision generator uses too:
 *   FXR_SHAPE_CUBE   the notes' 8 vertices (+-1), faces (0,1,2,3)
 *                    (1,5,6,2) (5,4,7,6) (4,0,3,7) (3,2,6,7) (4,5,1,0), each
 *                    quad (a,b,c,d) -> (a,b,c), (c,d,a): 12 triangles; no
 *                    vertex normals (normals untouched, *has_normals false).
 *   FXR_SHAPE_SPHERE a = SLICES >= 3, b = STACKS >= 2; radius 1; vertex
 *                    (i,j), i = 0..STACKS, j = 0..SLICES, index
 *                    i*(SLICES+1)+j, phi = pi i/STACKS, theta = 2 pi j/SLICES,
 *                    p = (sin phi sin theta, cos phi, sin phi cos theta),
 *                    normal = p; per cell a=(i,j) b=(i+1,j) c=(i+1,j+1)
 *                    d=(i,j+1): (a,b,c) unless i = STACKS-1, (a,c,d) unless
 *                    i = 0.  Angles are binary angles rounded to nearest
 *                    (exact when STACKS and SLICES divide 32768 and 65536),
 *                    sin/cos from fxr_sin/fxr_cos.
 *   FXR_SHAPE_QUAD   (-1,-1,0) (1,-1,0) (1,1,0) (-1,1,0), (0,1,2) (2,3,0),
 *                    normal +z.
 *   FXR_SHAPE_GRID   a = NX >= 1, b = NY >= 1: vertex (i,j), i = 0..NY,
 *                    j = 0..NX, index i*(NX+1)+j at (-1 + 2j/NX,
 *                    -1 + 2i/NY, 0) rounded; per cell a=(i,j) b=(i,j+1)
 *                    c=(i+1,j+1) d=(i+1,j): (a,b,c), (c,d,a); normal +z.
 * All triangles are counter-clockwise seen from outside (+z for the flat
 * shapes).
 */
enum { FXR_SHAPE_CUBE = 0, FXR_SHAPE_SPHERE = 1, FXR_SHAPE_QUAD = 2, FXR_SHAPE_GRID = 3 };

/* Vertex and triangle counts of a shape.  Returns FXR_OK, or FXR_ERR_ARG
   for an unknown shape, parameters out of range, or more vertices than the
   fxr_index type can address (counts then 0). */
int fxr_shape_size(int shape, uint32_t a, uint32_t b, uint32_t *nverts, uint32_t *ntris);

/* Generates a shape into caller arrays: pos[max_verts] (Q16.16),
   normals[max_verts] (Q1.14 unit, may be NULL), idx[3 * max_tris].
   *has_normals (may be NULL) says whether normals were written.  Returns
   FXR_OK, FXR_ERR_ARG (as fxr_shape_size, or NULL pos/idx) or
   FXR_ERR_SCRATCH (arrays too small). */
int fxr_shape_build(int shape, uint32_t a, uint32_t b,
                    fxr_vec3 *pos, fxr_vec3q14 *normals, uint32_t max_verts,
                    fxr_index *idx, uint32_t max_tris, bool *has_normals);

#endif /* FXR_MESH_H */
