/* Example "scene": one baked scene (tools/fxr-bake output) rendered by
 * fxr_render() into the firmware's bands.  Compiled once per scene with
 * -DFW_SCENE=NAME -DFW_SCENE_W=W -DFW_SCENE_H=H (ports/fw/rules.mk,
 * FW_SCENES); it defines fxr_example_NAME over fxr_scene_NAME, and the core
 * of that image is built with the scene's pruned NAME_config.h.
 *
 * Animation: frame f turns every object about the world y axis by f/32 of
 * a turn (model' = R_y(f) * model), so each frame is different work.  The
 * baked scene is const (flash); the firmware copies the scene and object
 * records to RAM byte by byte (no struct assignment: it could become a
 * memcpy call) and points the copy at its own objects.
 *
 * Vertex scratch: sink->scratch_bytes (FXR_FW_SCRATCH_BYTES), or with
 * -DFW_SCENE_FULL_SCRATCH=1 exactly fxr_render_scratch_bytes(scene, band
 * rows) (the core's fastest mode: every vertex once per frame) out of that
 * arena (FXR_ERR_SCRATCH when it is smaller).
 */
#include "../example.h"
#include "fxr/render.h"

#if !defined(FW_SCENE) || !defined(FW_SCENE_W) || !defined(FW_SCENE_H)
#error "build with -DFW_SCENE=NAME -DFW_SCENE_W=W -DFW_SCENE_H=H (ports/fw/rules.mk)"
#endif
/** Largest number of objects a scene may have (RAM copies of the records). */
#ifndef FW_SCENE_MAX_OBJECTS
#define FW_SCENE_MAX_OBJECTS 8
#endif
/** 1: pass fxr_render_scratch_bytes(scene, band rows) of the arena (see above). */
#ifndef FW_SCENE_FULL_SCRATCH
#define FW_SCENE_FULL_SCRATCH 0
#endif

#define FW_CAT2(a, b) a##b
#define FW_CAT(a, b) FW_CAT2(a, b)
#define FW_STR2(a) #a
#define FW_STR(a) FW_STR2(a)
#define FW_BAKED FW_CAT(fxr_scene_, FW_SCENE)

extern const fxr_scene FW_BAKED;

static fxr_scene sc_scene;
static fxr_object sc_objects[FW_SCENE_MAX_OBJECTS];

static void sc_copy(void *dst, const void *src, uint32_t n)
{
    uint8_t *d = (uint8_t *)dst;
    const uint8_t *s = (const uint8_t *)src;
    while (n--) *d++ = *s++;
}

static int sc_render(fxr_band_sink *sink)
{
    const fxr_scene *baked = &FW_BAKED;
    if (baked->width != FW_SCENE_W || baked->height != FW_SCENE_H ||
        baked->nobjects > FW_SCENE_MAX_OBJECTS)
        return FXR_ERR_ARG;

    fxr_mat4 spin;
    fxr_vec3 yaxis;
    fxr_vec3_set(&yaxis, 0, FXR_Q16_ONE, 0);
    fxr_mat4_rotate(&spin, (fxr_angle)(sink->frame * (FXR_ANGLE_TURN / 32)), &yaxis);
    sc_copy(&sc_scene, baked, (uint32_t)sizeof sc_scene);
    for (uint32_t i = 0; i < baked->nobjects; i++) {
        sc_copy(&sc_objects[i], &baked->objects[i], (uint32_t)sizeof sc_objects[i]);
        fxr_mat4_mul(&sc_objects[i].model, &spin, &baked->objects[i].model);  /* Q16.16 */
    }
    sc_scene.objects = sc_objects;

    fxr_target t;
    t.band.color = sink->band.color;
    t.band.depth = sink->band.depth;
    t.band.width = sink->band.width;
    t.band.height = sink->band.height;
    t.band.stride = sink->band.stride;
    t.band.y0 = 0;
    t.band.format = sink->band.format;
    t.band_ready = sink->band_ready;
    t.user = sink->user;
    t.scratch = sink->scratch;
#if FW_SCENE_FULL_SCRATCH
    /* The core's fastest mode, sized by the core itself for this scene and
       band height (never a byte count fixed by the build): every vertex
       processed once per frame.  sink->scratch is an arena of
       FXR_FW_SCRATCH_BYTES. */
    uint32_t need = fxr_render_scratch_bytes(&sc_scene, sink->band.height);
    if (need > sink->scratch_bytes)
        return FXR_ERR_SCRATCH;
    t.scratch_bytes = need;
#else
    t.scratch_bytes = sink->scratch_bytes;
#endif
    t.color2 = sink->color2;             /* two-buffer mode: the port's second buffer */
    t.buffer_wait = sink->buffer_wait;

    fxr_stats st;
    int rc = fxr_render(&sc_scene, &t, &st);
    if (rc == 0) sink->pixels += st.pixels_drawn;
    return rc;
}

#ifndef FXR_FW_SCRATCH_BYTES
#define FXR_FW_SCRATCH_BYTES 0
#endif

const fxr_example FW_CAT(fxr_example_, FW_SCENE) = {
    FW_STR(FW_SCENE), FW_SCENE_W, FW_SCENE_H, FXR_FMT_RGB565, 1, FXR_FW_SCRATCH_BYTES, sc_render
};
