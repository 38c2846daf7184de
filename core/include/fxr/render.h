/* fxr scene rendering: the whole pipeline for a fixed-point scene, in bands.
 *
 * A scene is plain const data (it can live in flash: fxr-bake emits it):
 * meshes, objects with their model matrices and materials, lights, camera.
 * fxr_render() draws it into caller-owned band buffers and calls band_ready
 * after each band.  Nothing is allocated; the caller passes a vertex scratch
 * array sized for the largest mesh (fxr_render_scratch_size() says how many
 * bytes).
 */
#ifndef FXR_RENDER_H
#define FXR_RENDER_H

#include "fxr/transform.h"
#include "fxr/shade.h"
#include "fxr/raster.h"
#include "fxr/texture.h"

/* fxr_index (FXR_INDEX_BITS) is declared in fxr/shade.h. */

/** Shading modes compiled in (1) or out (0); a scene object using a mode
    that is compiled out makes fxr_render return FXR_ERR_FORMAT.  Default:
    all three. */
#ifndef FXR_ENABLE_FLAT
#define FXR_ENABLE_FLAT 1
#endif
#ifndef FXR_ENABLE_GOURAUD
#define FXR_ENABLE_GOURAUD 1
#endif
#ifndef FXR_ENABLE_PERPIXEL
#define FXR_ENABLE_PERPIXEL 1
#endif
/** Per-vertex colours (GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE: the
    vertex colour replaces the material's ambient and diffuse colours) for
    objects with colors == FXR_COLORS_VERTEX: 1 (default) or 0 (such an
    object makes fxr_render return FXR_ERR_FORMAT). */
#ifndef FXR_ENABLE_VERTEX_COLORS
#define FXR_ENABLE_VERTEX_COLORS 1
#endif
/** Mesh forms the core reads (fxr_mesh): bit 0 full (32-bit positions and
    normals), bit 1 compact (int16, positions16); default both.  A mesh in a
    form compiled out makes fxr_render return FXR_ERR_FORMAT; fxr-bake keeps
    the one its scene uses. */
#ifndef FXR_MESH_FORMS
#define FXR_MESH_FORMS 3
#endif
#if FXR_MESH_FORMS < 1 || FXR_MESH_FORMS > 3
#error "FXR_MESH_FORMS: 1 (full), 2 (compact) or 3 (both)"
#endif

/** Memory modes of fxr_render compiled in (see fxr_render_scratch_bytes):
    a mask of FXR_RENDER_BINNED (1), FXR_RENDER_FRAME (2), FXR_RENDER_OBJECT
    (4), FXR_RENDER_CACHE (8).  fxr_render takes the first compiled-in mode,
    in that order, that the scratch holds (binned needs more than one band
    unless frame is compiled out); the pixels are the same in every mode.
    None holds: FXR_ERR_SCRATCH (cache mode holds in any scratch, even none).
    Default 15 (all); fxr-bake --scratch keeps the modes a given scratch
    size and band height leave possible. */
#define FXR_RENDER_BINNED 1
#define FXR_RENDER_FRAME 2
#define FXR_RENDER_OBJECT 4
#define FXR_RENDER_CACHE 8
#ifndef FXR_RENDER_MODES
#define FXR_RENDER_MODES 15
#endif
#if (FXR_RENDER_MODES) < 1 || (FXR_RENDER_MODES) > 15
#error "FXR_RENDER_MODES must be a nonzero mask of FXR_RENDER_BINNED, _FRAME, _OBJECT, _CACHE (1..15)"
#endif
/** Homogeneous clipping compiled in (1, default) or out (0: a triangle with
    a vertex outside the guard band, behind the eye or beyond near/far makes
    fxr_render return FXR_ERR_FORMAT, even one that would be rejected whole;
    fxr-bake proves when a scene's vertices never get there). */
#ifndef FXR_ENABLE_CLIP
#define FXR_ENABLE_CLIP 1
#endif
/** 1: every object's model-view matrix must be a rotation times a uniform
    scale (else fxr_render returns FXR_ERR_FORMAT): the normal matrix is its
    3x3 over the scale and no normal is renormalised, so neither the
    cofactor matrix nor the per-vertex normalisation is compiled in.
    Default 0 (any invertible model matrix).  The pixels are the same: the
    default build takes the same branch for such matrices. */
#ifndef FXR_SIMILARITY_ONLY
#define FXR_SIMILARITY_ONLY 0
#endif
/** Flat shading of a mesh without face normals: the face normal from a
    cross product in eye space (1, default), or compiled out (0: such an
    object makes fxr_render return FXR_ERR_FORMAT). */
#ifndef FXR_ENABLE_FACE_CROSS
#define FXR_ENABLE_FACE_CROSS 1
#endif
/** 1: the camera must be orthographic (else fxr_render returns
    FXR_ERR_FORMAT): clip w is the same at every vertex, so the perspective
    correction is compiled out (FXR_PERSPECTIVE must then be 0).  Default 0. */
#ifndef FXR_ORTHO_ONLY
#define FXR_ORTHO_ONLY 0
#endif
#if FXR_ORTHO_ONLY && FXR_PERSPECTIVE
#error "FXR_ORTHO_ONLY 1 needs FXR_PERSPECTIVE 0 (an orthographic camera has nothing to correct)"
#endif
/* Largest |eye-space coordinate| (units, not raw) of any vertex the core
   renders within the error bounds of docs/: eye-space positions are Q16.16
   and the light equation needs P_l - p in Q16.16 (shade.h).  Hosted loaders
   refuse scenes beyond it (with the line of the object) rather than render
   a saturated picture. */
#define FXR_EYE_COORD_MAX 16384

#if !FXR_ENABLE_FLAT && !FXR_ENABLE_GOURAUD && !FXR_ENABLE_PERPIXEL
#error "enable at least one of FXR_ENABLE_FLAT, FXR_ENABLE_GOURAUD, FXR_ENABLE_PERPIXEL"
#endif

/* An indexed triangle mesh (polygons are triangulated before: fxr/mesh.h). */
typedef struct {
    const fxr_vec3 *positions;      /* object space, Q16.16 */
    const fxr_vec3q14 *normals;     /* per-vertex unit normals, or NULL */
    const fxr_index *indices;       /* 3 per triangle, CCW = front */
    const fxr_vec3q14 *face_normals;/* per-triangle unit normals (flat shading), or NULL */
    const uint8_t *edge_flags;      /* per triangle, bit k: the edge from corner k to k+1
                                       is on the source polygon's outline (GL's edge flag):
                                       line mode draws only those edges, point mode only
                                       the corners whose bit is set; NULL = all */
    uint32_t nverts, ntris;
    const uint8_t *colors;          /* per-vertex R, G, B bytes (3 per vertex, 0..255), or NULL;
                                       used by objects with colors == FXR_COLORS_VERTEX */
    const fxr_q16 *texcoords;       /* per-vertex s, t (2 per vertex, Q16.16, 1.0 = one period of
                                       the texture, fxr/texture.h), or NULL; needed by textured objects */
    /* Compact form (flash on small parts; fxr-bake --compact writes it).
       With positions NULL, vertex i is at
         (pos_offset.x + 2^pos_exp[0] p16[3i], pos_offset.y + 2^pos_exp[1] p16[3i+1],
          pos_offset.z + 2^pos_exp[2] p16[3i+2])
       in object space (p16 = positions16); with normals (face_normals)
       NULL, normals16 (face_normals16) hold them as int16 Q1.14 triples.
       6 bytes a position or normal instead of 12; the offset and steps are
       folded into the object's matrices, so a vertex costs no more. */
    const int16_t *positions16;
    fxr_vec3 pos_offset;            /* Q16.16 */
    int8_t pos_exp[3];              /* -30..30 each */
    const int16_t *normals16;
    const int16_t *face_normals16;
} fxr_mesh;

enum { FXR_SHADING_FLAT = 0, FXR_SHADING_GOURAUD = 1, FXR_SHADING_PHONG = 2 };
enum { FXR_MODE_FILL = 0, FXR_MODE_LINE = 1, FXR_MODE_POINT = 2 };
enum { FXR_CULL_OFF = 0, FXR_CULL_BACK = 1, FXR_CULL_FRONT = 2 };
/* Where an object's ambient and diffuse colours come from. */
enum { FXR_COLORS_MATERIAL = 0, FXR_COLORS_VERTEX = 1 };

typedef struct {
    const fxr_mesh *mesh;
    const fxr_material *material;
    fxr_mat4 model;                 /* object -> world */
    uint8_t shading;                /* FXR_SHADING_* */
    uint8_t mode;                   /* FXR_MODE_* (glPolygonMode) */
    fxr_q16 offset_factor, offset_units;  /* glPolygonOffset; 0,0 = off */
    uint8_t colors;                 /* FXR_COLORS_MATERIAL (0) or FXR_COLORS_VERTEX (mesh->colors,
                                       GL_COLOR_MATERIAL + GL_AMBIENT_AND_DIFFUSE) */
    const fxr_texture *texture;     /* NULL, or the texture mapped with mesh->texcoords (fill mode;
                                       not with per-pixel shading and vertex colours together) */
    uint8_t tex_env;                /* FXR_TEX_MODULATE (0: the lit colour times the texel) or
                                       FXR_TEX_REPLACE (the texel) */
} fxr_object;

typedef struct {
    int32_t width, height;          /* framebuffer, pixels */
    uint8_t clear_rgb[3];
    fxr_mat4 view;                  /* world -> eye */
    fxr_projection proj;
    uint8_t depth_test;             /* 0: no depth buffer (painter's order) */
    uint8_t depth_func;             /* FXR_DEPTH_LESS / FXR_DEPTH_LEQUAL */
    uint8_t cull;                   /* FXR_CULL_* (CCW front, as GL) */
    const fxr_lighting *lighting;   /* eye-space lights + global ambient */
    const fxr_object *objects;
    uint32_t nobjects;
} fxr_scene;

typedef struct {
    uint32_t triangles_in;     /* submitted */
    uint32_t triangles_culled; /* back/front-face or zero area */
    uint32_t triangles_clipped;/* needed clipping (outcode not all zero) */
    uint32_t triangles_drawn;  /* reached the rasterizer (after clipping, per band) */
    uint32_t pixels_drawn;     /* fragments that passed the depth test and were written */
    uint32_t paths;            /* FXR_PATH_* bits: the optional paths the frame took */
} fxr_stats;

/* fxr_stats.paths: what a frame needed of the code a per-scene config can
   compile out (fxr-bake renders every frame of a scene's motion and keeps
   what any frame needed). */
enum {
    FXR_PATH_NOPROJ = 1,       /* a triangle with a vertex outside the guard band or near/far (clipper) */
    FXR_PATH_GENERAL = 2,      /* a triangle the fast path declined (general path) */
    FXR_PATH_SMALL = 4,        /* a triangle the fast path did not decline for its size */
    FXR_PATH_RENORM = 8,       /* a model-view matrix that is not a rotation times a uniform scale */
    FXR_PATH_FACE_CROSS = 16,  /* a flat face normal by cross product (mesh without face normals) */
    FXR_PATH_BINNED = 32,      /* the memory mode of fxr_render: binned, frame, object, cache */
    FXR_PATH_FRAME = 64,
    FXR_PATH_OBJECT = 128,
    FXR_PATH_CACHE = 256
};

/* Called after each band: rows [y0, y0 + rows) are final in band->color.
   The port may start an asynchronous transfer of band->color (DMA) and
   return at once: the core does not draw into that colour buffer again
   before buffer_wait (below) has returned for it. */
typedef void (*fxr_band_fn)(void *user, int32_t y0, int32_t rows,
                            const fxr_framebuffer *band);
/* Called before the core draws into a colour buffer (every band, the first
   of a frame included): returns once the port no longer reads `color` (e.g.
   it spins on, or sleeps until, a flag its DMA-complete interrupt sets).
   The core knows nothing of interrupts or threads; it only calls this. */
typedef void (*fxr_buffer_wait_fn)(void *user, const void *color);

/* Two-buffer band mode: with color2 set, bands alternate between
   band.color (even bands) and color2 (odd bands), so the port can send band
   n while the core renders band n + 1.  color2 has band.color's geometry
   (stride, height); the depth buffer is shared (the display never reads
   it).  The pixels of every band are those of single-buffer mode.  When
   fxr_render returns, the last band(s) may still be in flight: the port
   waits for them itself before it touches the buffers. */
typedef struct {
    fxr_framebuffer band;      /* colour + depth buffers, band.height rows tall */
    fxr_band_fn band_ready;    /* may be NULL */
    void *user;
    void *scratch;             /* vertex scratch, fxr_render_scratch_size() bytes */
    uint32_t scratch_bytes;
    void *color2;              /* second colour buffer (two-buffer mode), or NULL */
    fxr_buffer_wait_fn buffer_wait; /* may be NULL (buffers are free as soon as band_ready returns) */
} fxr_target;

/* Scratch bytes for the fastest mode of fxr_render with bands of band_rows
   rows: every vertex transformed and lit once per frame, every triangle
   rejected, culled and lit once per frame and linked into the band where it
   starts (24 bytes per Gouraud or flat vertex with 16-bit indices, 44 per
   per-pixel-lit vertex, 4 per triangle, ~1 KB per object).  Any scratch size
   works (even none): with room for the vertices and objects but not the
   links, every band walks every triangle of the objects that reach it;
   with room for the largest object, vertices are processed once per band;
   with less, the scratch is a direct-mapped vertex cache (fewer bytes, more
   repeated vertex work).  The pixels are the same in every case.  The
   scratch needs no particular alignment (fxr_render aligns inside it). */
uint32_t fxr_render_scratch_bytes(const fxr_scene *s, int32_t band_rows);
/* Bytes that hold max_verts processed vertices of any shading mode (a
   bound for sizing a vertex cache; fxr_render_scratch_bytes is exact). */
uint32_t fxr_render_scratch_size(uint32_t max_verts);

/* Renders the scene.  Returns 0, or a negative FXR_ERR_* when the target is
   unusable (no buffers, band not as wide as the frame, scratch_bytes without
   scratch) or the scene needs a feature compiled out (FXR_ERR_FORMAT).
   Fields of fxr_target and fxr_object added later are zero in a
   zero-initialised struct; set every field (or memset the struct) before
   the call. */
int fxr_render(const fxr_scene *s, fxr_target *t, fxr_stats *stats);

enum { FXR_OK = 0, FXR_ERR_ARG = -1, FXR_ERR_SCRATCH = -2, FXR_ERR_FORMAT = -3 };

/* Every call of fxr_render refers to the configuration it was compiled
   with (fxr/config_id.h): a program whose units disagree on the options
   that change struct layouts fails to link, naming the configuration. */
#include "fxr/config_id.h"
#if FXR_CONFIG_CHECK
static inline int fxr_render_checked_(const fxr_scene *s, fxr_target *t, fxr_stats *stats)
{
    FXR_CONFIG_REF();
    return (fxr_render)(s, t, stats);
}
#define fxr_render(s, t, stats) fxr_render_checked_(s, t, stats)
#endif

#endif /* FXR_RENDER_H */
