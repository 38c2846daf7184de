/* The notes' cube (vertex list + face list) through the fixed-point
 * pipeline: model (glRotate x2), view (gluLookAt), projection
 * (gluPerspective), clip coordinates, perspective divide and viewport, and
 * the 16-bit depth an OSMesa 16-bit depth buffer would store.
 *
 * Prints one table row per vertex: object coordinates, clip coordinates
 * (Q16.16), outcode, window x/y in pixels (subpixel precision, origin top
 * left, y down) and depth16; then the face list with each face's facing as
 * seen from the camera.  Exits non-zero if any step fails.
 *
 * Usage: cube_pipeline            (no arguments)
 */
#include "fxr/transform.h"
#include <stdio.h>

/* Vertex list and face list of the lecture notes (seeds: "Data Structures"):
   faces are counter-clockwise seen from outside. */
static const int cube_v[8][3] = {
    { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 },
    { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 },
};
static const int cube_f[6][4] = {
    { 0, 1, 2, 3 }, { 1, 5, 6, 2 }, { 5, 4, 7, 6 }, { 4, 0, 3, 7 }, { 3, 2, 6, 7 }, { 4, 5, 1, 0 },
};

static double q(fxr_q16 v) { return v / 65536.0; }   /* printing only */

int main(int argc, char **argv)
{
    (void)argv;
    if (argc != 1) {
        fprintf(stderr, "usage: cube_pipeline (no arguments)\n");
        return 2;
    }
    const fxr_viewport vp = { 0, 0, 640, 480 };
    fxr_mat4 ry, rx, model, view, mv;
    fxr_projection proj;
    fxr_vec3 yaxis = { 0, FXR_Q16_ONE, 0 }, xaxis = { FXR_Q16_ONE, 0, 0 };
    /* model = glRotate(30, 0,1,0) * glRotate(20, 1,0,0) */
    fxr_mat4_rotate(&ry, fxr_angle_from_deg(FXR_Q16_INT(30)), &yaxis);
    fxr_mat4_rotate(&rx, fxr_angle_from_deg(FXR_Q16_INT(20)), &xaxis);
    fxr_mat4_mul(&model, &ry, &rx);
    /* view = gluLookAt(eye (3, 2, 5), centre 0, up +y) */
    fxr_vec3 eye = { FXR_Q16_INT(3), FXR_Q16_INT(2), FXR_Q16_INT(5) }, centre = { 0, 0, 0 };
    if (!fxr_mat4_look_at(&view, &eye, &centre, &yaxis)) {
        fprintf(stderr, "cube_pipeline: look-at failed\n");
        return 1;
    }
    fxr_mat4_mul(&mv, &view, &model);
    /* projection = gluPerspective(60 deg, 4/3, near 1, far 100) */
    if (!fxr_projection_perspective(&proj, fxr_angle_from_deg(FXR_Q16_INT(60)), FXR_Q16_INT(4) / 3,
                                    FXR_Q16_INT(1), FXR_Q16_INT(100))) {
        fprintf(stderr, "cube_pipeline: projection rejected\n");
        return 1;
    }
    printf("fxr cube pipeline: model rotate(30, y) * rotate(20, x); lookAt (3,2,5) -> (0,0,0), up +y;\n");
    printf("perspective 60 deg, aspect 4/3, near 1, far 100; viewport %dx%d, %d subpixel bits\n\n",
           (int)vp.width, (int)vp.height, FXR_SUBPIXEL_BITS);
    printf(" v | object     |  clip x     clip y     clip z     clip w   | out | window x  window y  | depth16\n");
    printf("---+------------+-----------------------------------------------+-----+---------------------+--------\n");
    fxr_window win[8];
    for (int i = 0; i < 8; i++) {
        fxr_vec3 p = { FXR_Q16_INT(cube_v[i][0]), FXR_Q16_INT(cube_v[i][1]), FXR_Q16_INT(cube_v[i][2]) }, e;
        fxr_vec4 ev, clip;
        fxr_mat4_mul_point(&ev, &mv, &p);                  /* eye space, Q16.16 */
        fxr_vec3_set(&e, ev.x, ev.y, ev.z);
        fxr_projection_apply(&clip, &proj, &e);            /* clip space, Q16.16 */
        unsigned oc = fxr_clip_outcode(&clip);
        if (oc != 0 || !fxr_project(&win[i], &clip, &vp)) {
            fprintf(stderr, "cube_pipeline: vertex %d outside the view volume (outcode %u)\n", i, oc);
            return 1;
        }
        printf(" %d | %2d %2d %2d   | %9.5f  %9.5f  %9.5f  %9.5f  | %3u | %8.4f  %8.4f   | %6u\n", i,
               cube_v[i][0], cube_v[i][1], cube_v[i][2], q(clip.x), q(clip.y), q(clip.z), q(clip.w), oc,
               win[i].x / (double)FXR_SUBPIXEL_ONE, win[i].y / (double)FXR_SUBPIXEL_ONE, (unsigned)fxr_depth16(win[i].z14));
    }
    /* Facing: twice the signed area of the projected quad in subpixels^2.
       Window y points down, so a face that is counter-clockwise in GL's
       y-up window space (front-facing) has a negative area here. */
    printf("\n face | vertices | area (px^2) | facing\n");
    printf("------+----------+-------------+-------\n");
    int front = 0;
    for (int f = 0; f < 6; f++) {
        int64_t a2 = 0;
        for (int k = 0; k < 4; k++) {
            const fxr_window *p0 = &win[cube_f[f][k]], *p1 = &win[cube_f[f][(k + 1) % 4]];
            a2 += (int64_t)p0->x * p1->y - (int64_t)p1->x * p0->y;
        }
        double area = -(double)a2 / 2 / ((double)FXR_SUBPIXEL_ONE * FXR_SUBPIXEL_ONE);
        front += a2 < 0;
        printf("   %d  | %d,%d,%d,%d  | %11.2f | %s\n", f, cube_f[f][0], cube_f[f][1], cube_f[f][2], cube_f[f][3],
               area, a2 < 0 ? "front" : "back");
    }
    printf("\n%d front-facing faces (a convex solid seen from outside shows 1 to 3)\n", front);
    if (front < 1 || front > 3) {
        fprintf(stderr, "cube_pipeline: %d front faces is impossible for a cube\n", front);
        return 1;
    }
    return 0;
}
