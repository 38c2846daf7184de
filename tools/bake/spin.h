/* The motion a baked configuration covers (fxr-bake --spin N): frame 0 is
   the scene as baked, frames 1..N the N frames of the firmware's spin,
   k = f - 1: every object turned about the world y axis by k/N of a turn,
   model' = R_y(k/N turn) * model, with the core's fxr_mat4_rotate and
   fxr_mat4_mul exactly as ports/fw/examples/scene.c computes them. */
#ifndef FXR_BAKE_SPIN_H
#define FXR_BAKE_SPIN_H
#include "fxr/fxr.h"

static inline void fxr_bake_frame_model(fxr_mat4 *out, const fxr_mat4 *model, int f, int spin)
{
    if (f == 0) {
        for (int i = 0; i < 16; i++) out->m[i] = model->m[i];
        return;
    }
    fxr_mat4 r;
    fxr_vec3 y;
    fxr_vec3_set(&y, 0, FXR_Q16_ONE, 0);
    fxr_mat4_rotate(&r, (fxr_angle)((uint32_t)(f - 1) * (FXR_ANGLE_TURN / (uint32_t)spin)), &y);
    fxr_mat4_mul(out, &r, model);
}
#endif
