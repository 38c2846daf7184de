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
#define FXR_HS_MAX_TEXTURES 32
/* Largest |s * width| and |t * height| of any vertex (texels): u, v stay
   within Q16.16 with room for the rasterizer's differences. */
#define FXR_HS_MAX_TEXEL_COORD 16384

/* A polygon mesh in doubles (vertex list + face list, as in the notes). */
typedef struct {
    double (*pos)[3];        /* nverts */
    double (*normal)[3];     /* nverts, or NULL when the file has none */
    uint8_t (*color)[3];     /* nverts, or NULL */
    double (*uv)[2];         /* nverts texture coordinates (s, t), or NULL (PLY u v, generated shapes) */
    double (*corner_uv)[2];  /* texture coordinates per face corner (indexed like face_idx), or NULL:
                                the cube's faces each map the whole image; takes precedence over uv */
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
enum { HS_TEX_RGB565, HS_TEX_RGB888, HS_TEX_XRGB8888, HS_TEX_L8, HS_TEX_P4, HS_TEX_P8 };
enum { HS_TEXENV_MODULATE, HS_TEXENV_REPLACE };

/* `texture NAME FILE [filter nearest|linear] [wrap repeat|clamp] [mipmap]
   [format rgb565|rgb888|xrgb8888|l8|p4|p8]`: the image is decoded (8-bit
   RGB, rows flipped so row 0 is the image's bottom, GL's t = 0) and
   converted once into the core's texel format (texels), with `mipmap`
   followed by its mipmap levels (each the rounded 2x2 box average of the
   one above, per channel in the texel's own scale): both renderers map
   exactly these texels and levels (docs/textures.md). */
typedef struct {
    char name[64];
    char path[1024];                 /* resolved */
    int filter;                      /* 0 nearest, 1 linear */
    int wrap;                        /* 0 repeat, 1 clamp (s and t) */
    int mipmap;
    int format;                      /* HS_TEX_* (default rgb565) */
    int line;                        /* line of the `texture` directive */
    int width, height;
    void *texels;                    /* every level in the core format, rows packed (fxr_tex_bpp bytes per
                                        texel; p4: (width + 1) / 2 bytes per row), row 0 = image bottom */
    uint32_t stride;                 /* bytes per row of level 0 */
    int nlevels;                     /* 1, or with `mipmap` the chain down to 1x1 */
    size_t level_off[FXR_TEX_MAX_LEVELS];    /* byte offset of each level in texels (4-byte aligned) */
    uint32_t level_stride[FXR_TEX_MAX_LEVELS];
    uint8_t palette[256][3];         /* p4 / p8: the image's colours (exact, in first-seen order) */
    int npalette;
} fxr_host_texture;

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
    int texture;                     /* index into textures, or -1 */
    int texture_line;                /* line of the `texture` option */
    int tex_env;                     /* HS_TEXENV_* (`texenv`, default modulate as GL) */
    double texscale[2];              /* `texscale S [T]`: texture coordinates multiplied (default 1 1) */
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
    int ntextures;
    fxr_host_texture textures[FXR_HS_MAX_TEXTURES];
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

/* Texture images (texture_host.c).  Decoding is done by the image reader
   the program installs (fxr_host_image_read_oiio in image_read_oiio.cpp
   for programs linked with OpenImageIO) or else by the fxr-imgcat helper
   program (run as a child process: programs that must run under valgrind
   cannot link OpenImageIO).  A reader returns 0 and malloc'ed 8-bit RGB
   rows, top row first, or 2 with a message "FILE: why". */
typedef int (*fxr_host_image_reader)(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen);
void fxr_host_set_image_reader(fxr_host_image_reader fn);
int fxr_host_image_read_oiio(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen);
/* The image, decoded by the installed reader (or fxr-imgcat) */
int fxr_host_image_read(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen);
/* Loads t->path into t->texels (format, palette, size limits, mipmap
   sizes): 0, or 2 with "SCENE:LINE: why" (LINE: the texture directive). */
int fxr_host_texture_load(fxr_host_texture *t, const char *scene_path, char *err, size_t errlen);
/* Converts 8-bit RGB rows (top first) into t's format: 0, or 2 with a
   message (too many colours for a palette). */
int fxr_host_texture_convert(fxr_host_texture *t, const uint8_t *rgb, int w, int h, char *err, size_t errlen);
void fxr_host_texture_free(fxr_host_texture *t);
/* 8-bit R, G, B of texel (i, j) of t (GL's unorm conversion of 5/6-bit
   channels: round(x 255 / max)); i, j in range. */
void fxr_host_texel_rgb(const fxr_host_texture *t, int i, int j, uint8_t rgb[3]);
/* Opens path for reading ("rb") when it is a regular file.  Returns the
   stream, or NULL with *why (strerror, or "not a regular file...") for
   anything else: a device (/dev/zero never ends), a FIFO (opening it
   would block), a directory. */
FILE *fxr_host_fopen_regular(const char *path, const char **why);

/* PLY file -> host mesh through the freestanding core reader (ply_file.c).
   Returns 0, or 2 with "FILE: line N: what" / "FILE: byte N: what" in err. */
int fxr_host_ply_load(fxr_host_mesh *m, const char *path, char *err, size_t errlen);

#endif
