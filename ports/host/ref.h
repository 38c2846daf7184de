/* The GL reference renderer behind a small interface, so that another
 * backend (EGL surfaceless + llvmpipe pbuffer, once OSMesa is gone: Mesa
 * removed it in 25.1) can be added without touching fxr-render or the
 * comparison.  A backend renders an fxr_host_scene from its own float
 * parameters (GL computes transforms, clipping, rasterization) into RGBA8
 * rows and the 16-bit depth buffer, both top-down.
 */
#ifndef FXR_HOST_REF_H
#define FXR_HOST_REF_H

#include "scene.h"
#include <stddef.h>
#include <stdint.h>

typedef struct {
    int width, height;
    uint8_t *rgba;          /* width*height*4, top-down rows, alpha 255 */
    uint16_t *depth;        /* width*height, top-down, 0..65535; 65535 = cleared */
    double ms;              /* median time of one frame (clear .. glFinish), after one untimed warm-up frame */
    double cpu_ms;          /* median process CPU time of one frame, same frames (fxr-bench: a loaded machine's wall time is mostly waiting) */
    int depth_bits;         /* what the context really has (GL_DEPTH_BITS) */
    char renderer[128];     /* GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" */
    char version[128];      /* GL_VERSION */
} fxr_ref_image;

/* Renders s with backend `name` ("osmesa"), `frames` times (>= 1; the image
   of the last frame is kept, ms is the median).  Returns 0; 2 with a
   message for scenes the backend cannot draw (e.g. more lights than GL has);
   1 for other failures (no context, wrong depth bits, unknown backend). */
int fxr_ref_render(const char *name, const fxr_host_scene *s, int frames, fxr_ref_image *out, char *err, size_t errlen);
void fxr_ref_image_free(fxr_ref_image *img);

/* Backends. */
int fxr_ref_osmesa_render(const fxr_host_scene *s, int frames, fxr_ref_image *out, char *err, size_t errlen);
/* Test hook: 1 = draw Blinn flat/Gouraud objects with the GLSL per-vertex
   program instead of fixed-function GL (fxr-ref-selftest compares both). */
void fxr_ref_osmesa_force_glsl(int on);

#endif
