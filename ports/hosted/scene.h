/* Hosted scene description: the `fxr-scene 1` file (docs/scene-format.md)
 * parsed into float parameters.  Both renderers start from this struct: the
 * core through core_bridge.c (-> fixed-point fxr_scene), the OSMesa reference
 * directly (GL does its own transforms).  Host only: stdio, malloc, double.
 */
#ifndef FXR_HOSTED_SCENE_H
#define FXR_HOSTED_SCENE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* The core's limits (fxr/mesh.h includes render.h, raster.h, shade.h): the
   parser refuses what the core cannot render, at the line that asks for it,
   with these values, so the documented limits and the code cannot drift. */
#include "fxr/mesh.h"

#define FXR_HS_MAX_LIGHTS FXR_MAX_LIGHTS          /* 8 by default */
#define FXR_HS_MAX_SIZE FXR_MAX_FB_DIM            /* pixels per side: 1638 at 8 subpixel bits */
#define FXR_HS_MAX_POLY FXR_MESH_MAX_POLY         /* vertices per PLY face: 256 */
/* Vertices one core mesh may have (fxr_index): 65535 with FXR_INDEX_BITS 16. */
#define FXR_HS_MAX_MESH_VERTS ((uint32_t)(FXR_INDEX_BITS == 16 ? 65535u : 0xFFFFFFFFu))
#define FXR_HS_MAX_MATERIALS 64
#define FXR_HS_MAX_OBJECTS 256
#define FXR_HS_MAX_ROTATES 16

/* A polygon mesh in doubles (vertex list + face list, as in the notes). */
typedef struct {
    double (*pos)[3];        /* nverts */
    double (*normal)[3];     /* nverts, or NULL when the file has none */
    uint8_t (*color)[3];     /* nverts, or NULL */
    uint32_t nverts;
    uint32_t *face_start;    /* nfaces + 1 offsets into face_idx */
    uint32_t *face_idx;
    uint32_t nfaces;
} fxr_host_mesh;

void fxr_host_mesh_free(fxr_host_mesh *m);

enum { HS_SHAPE_PLY, HS_SHAPE_CUBE, HS_SHAPE_SPHERE, HS_SHAPE_QUAD, HS_SHAPE_GRID };
enum { HS_LIGHT_DIRECTIONAL, HS_LIGHT_POINT, HS_LIGHT_SPOT };
enum { HS_SHADE_FLAT, HS_SHADE_GOURAUD, HS_SHADE_PHONG };
enum { HS_NORMALS_FACE, HS_NORMALS_VERTEX, HS_NORMALS_NEWELL };
enum { HS_MODE_FILL, HS_MODE_LINE, HS_MODE_POINT };
enum { HS_CULL_OFF, HS_CULL_BACK, HS_CULL_FRONT };
enum { HS_DEPTH_LESS, HS_DEPTH_LEQUAL };
enum { HS_MODEL_BLINN, HS_MODEL_PHONG };
enum { HS_COLORS_MATERIAL, HS_COLORS_VERTEX };

typedef struct {
    int type;
    double pos[3], dir[3];           /* world space; dir = direction light travels */
    double color[3], ambient[3];
    double cutoff_deg, exponent;     /* spot */
    double att[3];                   /* kc kl kq */
    int line;                        /* line of the `light` directive, for messages */
} fxr_host_light;

typedef struct {
    char name[64];
    double ambient[3], diffuse[3], specular[3], shininess;
    int model;
    int line;                        /* line of the `material` directive */
} fxr_host_material;

typedef struct {
    int shape;                       /* HS_SHAPE_* */
    char path[1024];                 /* PLY: resolved path (relative to the scene file) */
    int slices, stacks;              /* sphere */
    int nx, ny;                      /* grid */
    int material;                    /* index into materials */
    int shading, normals, mode;
    int normals_given;               /* 0: default (face for flat, vertex otherwise) */
    double scale[3];
    int nrot;
    double rot[FXR_HS_MAX_ROTATES][4];   /* deg, ax, ay, az in file order */
    double translate[3];
    double offset_factor, offset_units;
    int colors;                      /* HS_COLORS_MATERIAL (default) or HS_COLORS_VERTEX */
    int colors_line;                 /* line of the `colors` option (0: not given) */
    int line;                        /* line of the `object` keyword, for messages */
    fxr_host_mesh mesh;              /* filled by fxr_host_scene_load (shape generated or PLY read) */
} fxr_host_object;

typedef struct {
    int width, height;
    int size_line, camera_line;      /* lines of `size` and the camera, for messages */
    double clear[3];
    int ortho;
    double eye[3], target[3], up[3];
    double fovy, znear, zfar;
    double left, right, bottom, top; /* ortho */
    int depth_enabled, depth_func;
    int cull;
    double ambient[3];
    int nlights;
    fxr_host_light lights[FXR_HS_MAX_LIGHTS];
    int nmaterials;
    fxr_host_material materials[FXR_HS_MAX_MATERIALS];
    int nobjects;
    fxr_host_object objects[FXR_HS_MAX_OBJECTS];
    /* Not from the file: set by the caller (fxr-render --compact, fxr-bake
       --compact) for meshes in the core's compact form (int16 positions
       with a per-mesh offset and power-of-two step, int16 normals). */
    int compact;
} fxr_host_scene;

/* Parses a scene file and loads/generates every object's mesh.  Returns 0,
   or 2 for bad input with one message "FILE:LINE: what" in err; frees
   everything it allocated on failure. */
int fxr_host_scene_load(fxr_host_scene *s, const char *path, char *err, size_t errlen);
/* Same from a string (path used for messages and relative paths). */
int fxr_host_scene_parse(fxr_host_scene *s, const char *text, size_t len, const char *path, char *err, size_t errlen);
void fxr_host_scene_free(fxr_host_scene *s);

/* Vertices the core mesh of object o has once the bridge has built it
   (docs/scene-format.md, "Limits"): the mesh's own vertices, except that
   smooth shading with face normals gives every triangle its own three
   vertices, and flat shading with `colors vertex` gives each triangle of a
   polygon of more than 3 vertices one extra vertex (its provoking corner,
   carrying the polygon's colour).  The parser refuses objects above
   FXR_HS_MAX_MESH_VERTS with this count; the bridge sizes its arrays by it. */
uint64_t fxr_host_core_verts(const fxr_host_object *o);

/* Built-in shapes, generated in doubles (libm), same topology as the core's
   fixed-point generator in core/src/mesh_shapes.c (docs/scene-format.md). */
int fxr_host_shape(fxr_host_mesh *m, int shape, int a, int b);

/* Opens path for reading ("rb") when it is a regular file.  Returns the
   stream, or NULL with *why (strerror, or "not a regular file...") for
   anything else: a device (/dev/zero never ends), a FIFO (opening it
   would block), a directory. */
FILE *fxr_host_fopen_regular(const char *path, const char **why);

/* PLY file -> host mesh through the freestanding core reader (ply_file.c).
   Returns 0, or 2 with "FILE: line N: what" / "FILE: byte N: what" in err. */
int fxr_host_ply_load(fxr_host_mesh *m, const char *path, char *err, size_t errlen);

#endif
