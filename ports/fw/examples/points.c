/* Example "points": the notes' cube (8 corners, 12 edges) and a sphere of
 * 150 points, animated, transformed and projected by the core and plotted
 * as depth-tested dots into an RGB565 band with a 16-bit depth band.
 *
 * It exists before fxr_render() does, so the firmware/QEMU machinery has a
 * real workload: the CRC covers the window coordinates and depths produced
 * by fxr_mat4_rotate/translate/scale/mul/mul_point, fxr_mat4_look_at,
 * fxr_projection_perspective/apply, fxr_clip_outcode, fxr_project,
 * fxr_vec3_normalize, fxr_depth16 and fxr_sin/cos (inside rotate), so any
 * target whose 64-bit helpers or shifts differ from the host's changes it.
 * The plotting is this file's own (not the core rasterizer).
 */
#include "../example.h"
#include "fxr/transform.h"

#define PT_W 128
#define PT_H 96
#define SPHERE_GRID 5                          /* points per cube-face side */
#define SPHERE_PTS (6 * SPHERE_GRID * SPHERE_GRID)
#define EDGE_STEPS_LOG2 5                      /* 33 samples per cube edge */

typedef struct {
    fxr_window w;       /* subpixel x, y; z14 depth */
    uint8_t visible;    /* inside the view volume (outcode 0) and projected */
} pt_vert;

/* Per-frame results, reused by every band (static: no heap, and 1.9 KB is
   too much for an M0 stack). */
static pt_vert pt_cube[8];
static pt_vert pt_sphere[SPHERE_PTS];

static const int8_t cube_corner[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}
};
static const uint8_t cube_edge[12][2] = {
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4},
    {0, 4}, {1, 5}, {2, 6}, {3, 7}
};

static uint16_t rgb565(uint32_t r, uint32_t g, uint32_t b)
{
    return (uint16_t)(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
}

/* eye = MV p; clip = P eye; window = viewport(clip / w) when inside. */
static void pt_transform(pt_vert *out, const fxr_mat4 *mv, const fxr_projection *proj,
                         const fxr_viewport *vp, const fxr_vec3 *p)
{
    fxr_vec4 e4, clip;     /* Q16.16 eye space (w = 1), Q16.16 clip space */
    fxr_vec3 eye;
    fxr_mat4_mul_point(&e4, mv, p);
    fxr_vec3_set(&eye, e4.x, e4.y, e4.z);
    fxr_projection_apply(&clip, proj, &eye);
    out->visible = 0;
    if (fxr_clip_outcode(&clip) == 0 && fxr_project(&out->w, &clip, vp))
        out->visible = 1;
}

static void pt_frame(uint32_t frame)
{
    fxr_mat4 view, model, tmp, mv;
    fxr_projection proj;
    fxr_viewport vp = {0, 0, PT_W, PT_H};
    fxr_vec3 eye, target, up, axis, p;

    fxr_vec3_set(&eye, FXR_Q16_ONE / 2, FXR_Q16_ONE * 3 / 2, FXR_Q16_INT(4));
    fxr_vec3_set(&target, 0, 0, 0);
    fxr_vec3_set(&up, 0, FXR_Q16_ONE, 0);
    fxr_mat4_look_at(&view, &eye, &target, &up);
    /* 60 degree vertical field of view = 65536/6 binary units; aspect 4:3. */
    fxr_projection_perspective(&proj, FXR_ANGLE_TURN / 6, FXR_Q16_ONE * 4 / 3,
                               FXR_Q16_ONE / 2, FXR_Q16_INT(20));

    /* Cube: scale 0.7, spin about (1, 1, 0.5) by 1/40 turn per frame, at x = -1.1. */
    fxr_vec3_set(&axis, FXR_Q16_ONE, FXR_Q16_ONE, FXR_Q16_HALF);
    fxr_mat4_rotate(&tmp, (fxr_angle)(frame * (FXR_ANGLE_TURN / 40) + 1000u), &axis);
    fxr_mat4_scale(&model, FXR_Q16_ONE * 7 / 10, FXR_Q16_ONE * 7 / 10, FXR_Q16_ONE * 7 / 10);
    fxr_mat4_mul(&model, &tmp, &model);
    fxr_mat4_translate(&tmp, -FXR_Q16_ONE * 11 / 10, 0, 0);
    fxr_mat4_mul(&model, &tmp, &model);
    fxr_mat4_mul(&mv, &view, &model);
    for (int i = 0; i < 8; i++) {
        fxr_vec3_set(&p, FXR_Q16_ONE * cube_corner[i][0], FXR_Q16_ONE * cube_corner[i][1],
                     FXR_Q16_ONE * cube_corner[i][2]);
        pt_transform(&pt_cube[i], &mv, &proj, &vp, &p);
    }

    /* Sphere: cube-face grids pushed onto the unit sphere by normalisation,
       radius 0.9, turning about y by 1/64 turn per frame, at x = +1.1. */
    fxr_vec3_set(&axis, 0, FXR_Q16_ONE, 0);
    fxr_mat4_rotate(&tmp, (fxr_angle)(frame * (FXR_ANGLE_TURN / 64)), &axis);
    fxr_mat4_scale(&model, FXR_Q16_ONE * 9 / 10, FXR_Q16_ONE * 9 / 10, FXR_Q16_ONE * 9 / 10);
    fxr_mat4_mul(&model, &tmp, &model);
    fxr_mat4_translate(&tmp, FXR_Q16_ONE * 11 / 10, 0, 0);
    fxr_mat4_mul(&model, &tmp, &model);
    fxr_mat4_mul(&mv, &view, &model);
    int n = 0;
    for (int face = 0; face < 6; face++) {
        for (int i = 0; i < SPHERE_GRID; i++) {
            for (int j = 0; j < SPHERE_GRID; j++) {
                /* Grid cell centres in (-1, 1): (2k + 1)/GRID - 1, Q16.16. */
                fxr_q16 u = (fxr_q16)((2 * i + 1) * FXR_Q16_ONE / SPHERE_GRID - FXR_Q16_ONE);
                fxr_q16 v = (fxr_q16)((2 * j + 1) * FXR_Q16_ONE / SPHERE_GRID - FXR_Q16_ONE);
                fxr_q16 s = (face & 1) ? FXR_Q16_ONE : -FXR_Q16_ONE;
                fxr_vec3 c;
                if (face < 2) fxr_vec3_set(&c, s, u, v);
                else if (face < 4) fxr_vec3_set(&c, u, s, v);
                else fxr_vec3_set(&c, u, v, s);
                fxr_vec3_normalize(&p, &c);
                pt_transform(&pt_sphere[n++], &mv, &proj, &vp, &p);
            }
        }
    }
}

typedef struct {
    const fxr_framebuffer *fb;
    int32_t y0, rows;
    uint32_t written;
} pt_band;

static void pt_plot(pt_band *b, int32_t px, int32_t py, int32_t z14, uint16_t colour)
{
    if (px < 0 || px >= PT_W || py < b->y0 || py >= b->y0 + b->rows) return;
    uint32_t idx = (uint32_t)(py - b->y0) * PT_W + (uint32_t)px;
    uint16_t d = fxr_depth16(z14);          /* 0 near .. 65535 far */
    if (d >= b->fb->depth[idx]) return;     /* GL_LESS */
    b->fb->depth[idx] = d;
    ((uint16_t *)b->fb->color)[idx] = colour;
    b->written++;
}

/* Brightness from depth: the points span roughly depth16 56000..63000 here;
   (65535 - d) / 32 maps that to about 80..300, clamped to 255. */
static uint32_t pt_shade(int32_t z14)
{
    uint32_t s = (65535u - fxr_depth16(z14)) >> 5;
    return s > 255u ? 255u : s;
}

static int pt_render(fxr_band_sink *sink)
{
    fxr_framebuffer *fb = &sink->band;
    if (fb->color == 0 || fb->depth == 0 || fb->width != PT_W || fb->height < 1 ||
        fb->stride != PT_W * 2 || fb->format != FXR_FMT_RGB565)
        return FXR_ERR_ARG;
    pt_frame(sink->frame);

    void *color0 = fb->color;
    uint32_t n = 0;
    for (int32_t y0 = 0; y0 < PT_H; y0 += fb->height, n++) {
        pt_band b;
        fb->color = fxr_fw_band_buffer(sink, color0, n);
        b.fb = fb;
        b.y0 = y0;
        b.rows = PT_H - y0 < fb->height ? PT_H - y0 : fb->height;
        b.written = 0;
        fb->y0 = y0;
        /* Background: dark blue vertical gradient (proves band placement). */
        for (int32_t r = 0; r < b.rows; r++) {
            uint16_t bg = rgb565(16, 16, 40u + (uint32_t)(y0 + r) * 2u);
            uint16_t *row = (uint16_t *)fb->color + (uint32_t)r * PT_W;
            uint16_t *drow = fb->depth + (uint32_t)r * PT_W;
            for (int32_t x = 0; x < PT_W; x++) { row[x] = bg; drow[x] = 0xFFFFu; }
        }
        /* Sphere points: 2x2 dots, orange shaded by depth. */
        for (int i = 0; i < SPHERE_PTS; i++) {
            const pt_vert *v = &pt_sphere[i];
            if (!v->visible) continue;
            int32_t px = v->w.x >> FXR_SUBPIXEL_BITS, py = v->w.y >> FXR_SUBPIXEL_BITS;
            uint32_t s = pt_shade(v->w.z14);
            uint16_t c = rgb565(s, s / 2u, 32u);
            pt_plot(&b, px, py, v->w.z14, c);
            pt_plot(&b, px + 1, py, v->w.z14, c);
            pt_plot(&b, px, py + 1, v->w.z14, c);
            pt_plot(&b, px + 1, py + 1, v->w.z14, c);
        }
        /* Cube edges: 2^EDGE_STEPS_LOG2 + 1 samples, interpolated in window
           space (subpixel x, y; z14 in 64 bits: the z14 span times the step
           index exceeds 2^31). */
        for (int e = 0; e < 12; e++) {
            const pt_vert *a = &pt_cube[cube_edge[e][0]], *c = &pt_cube[cube_edge[e][1]];
            if (!a->visible || !c->visible) continue;
            for (int32_t k = 0; k <= (1 << EDGE_STEPS_LOG2); k++) {
                int32_t x = a->w.x + (((c->w.x - a->w.x) * k) >> EDGE_STEPS_LOG2);
                int32_t y = a->w.y + (((c->w.y - a->w.y) * k) >> EDGE_STEPS_LOG2);
                int32_t z = (int32_t)(a->w.z14 + ((((int64_t)c->w.z14 - a->w.z14) * k) >> EDGE_STEPS_LOG2));
                uint32_t s = pt_shade(z);
                pt_plot(&b, x >> FXR_SUBPIXEL_BITS, y >> FXR_SUBPIXEL_BITS, z, rgb565(s, 255u, s));
            }
        }
        sink->pixels += b.written;
        sink->band_ready(sink->user, y0, b.rows, fb);
    }
    fb->color = color0;
    return 0;
}

const fxr_example fxr_example_points = {
    "points", PT_W, PT_H, FXR_FMT_RGB565, 1, 0, pt_render
};
