/* The float -> fixed bridge (ports/hosted/core_bridge.c), what fxr-render,
 * fxr-bake and fxr-lcd draw:
 *   - PLY polygons are triangulated by the core's fxr_mesh_triangulate:
 *     concave, clockwise and collinear-vertex faces are tiled by triangles
 *     of the polygon's own orientation, and the edge flags mark exactly the
 *     polygon's outline (issue 17, item 1);
 *   - `colors vertex` fills fxr_mesh.colors from the PLY (uchar and float
 *     colours), flat shading gives each triangle its polygon's colour at
 *     its provoking (last) corner; `colors material` leaves them out (item 2);
 *   - meshes are stored in their own frame (|coordinate| <= 1) and the model
 *     matrix is composed in double: a mesh in large units at a small scale
 *     lands where the same mesh in unit size does (item 4);
 *   - an object or point light beyond FXR_EYE_COORD_MAX in eye space is
 *     refused at its line, the limit itself is accepted (item 5);
 *   - the bridge's errors name the line of the directive (item 9).
 */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "bridge_build.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define HEAD "fxr-scene 1\nsize 64 48\n"                                              \
             "camera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n"          \
             "material m ambient 0.1 0.1 0.1 diffuse 0.8 0.8 0.8 specular 0.5 0.5 0.5 shininess 32\n"

static fxr_host_scene *scene_of(const char *text, const char *path)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    char err[1024];
    if (!s)
        return NULL;
    if (fxr_host_scene_parse(s, text, strlen(text), path, err, sizeof err) != 0) {
        printf("  parse: %s\n", err);
        free(s);
        return NULL;
    }
    return s;
}

static void scene_done(fxr_host_scene *s)
{
    if (s) {
        fxr_host_scene_free(s);
        free(s);
    }
}

/* Builds text; returns the bridge's result and its message in err. */
static int build(const char *text, const char *path, char *err, size_t errlen)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    fxr_bridge_scene b;
    if (!s)
        return -1;
    int r = fxr_host_scene_parse(s, text, strlen(text), path, err, errlen);
    if (r == 0) {
        r = fxr_bridge_build(&b, s, path, err, errlen);
        if (r == 0)
            fxr_bridge_free(&b);
    }
    scene_done(s);
    return r;
}

static const char *golden_dir(void)
{
    static char d[512];
    snprintf(d, sizeof d, "%s/../golden", fxr_test_data_dir());
    return d;
}

/* Signed area of triangle (a, b, c) of stored positions, in the xy plane. */
static double area2(const fxr_vec3 *p, fxr_index a, fxr_index b, fxr_index c)
{
    return ((double)p[b].x - p[a].x) * ((double)p[c].y - p[a].y) - ((double)p[b].y - p[a].y) * ((double)p[c].x - p[a].x);
}

FXR_TEST(bridge_triangulates_concave_clockwise_collinear)
{
    char path[600], text[2048], err[1024];
    snprintf(path, sizeof path, "%s/t.scene", golden_dir());
    for (int flat = 0; flat < 2; flat++) {
        snprintf(text, sizeof text, HEAD "object polygons.ply material m shading %s\n", flat ? "flat" : "gouraud normals vertex");
        fxr_host_scene *s = scene_of(text, path);
        FXR_CHECK("polygons.ply loads", s != NULL);
        if (!s)
            return;
        fxr_bridge_scene b;
        int r = fxr_bridge_build(&b, s, path, err, sizeof err);
        FXR_CHECK_EQ_INT("bridge builds polygons.ply", r, 0);
        if (r) {
            printf("  %s\n", err);
            scene_done(s);
            return;
        }
        const fxr_host_mesh *hm = &s->objects[0].mesh;
        const fxr_mesh *m = &b.meshes[0];
        uint32_t t = 0;
        FXR_CHECK_EQ_INT("faces in polygons.ply", hm->nfaces, 6);
        for (uint32_t f = 0; f < hm->nfaces; f++) {
            uint32_t s0 = hm->face_start[f], n = hm->face_start[f + 1] - s0;
            const uint32_t *fv = hm->face_idx + s0;
            char name[96];
            snprintf(name, sizeof name, "%s face %u (%u vertices)", flat ? "flat" : "gouraud", f, n);
            /* the polygon's signed area from the same stored positions */
            double pa = 0, sum = 0, worst = 1e300;
            for (uint32_t k = 0; k < n; k++) {
                const fxr_vec3 *p = &m->positions[fv[k]], *q = &m->positions[fv[(k + 1) % n]];
                pa += (double)p->x * q->y - (double)q->x * p->y;
            }
            int sgn = pa > 0 ? 1 : -1;
            uint32_t outline = 0, dup = 0;
            unsigned char seen[64] = {0};
            for (uint32_t k = 0; k + 2 < n; k++, t++) {
                const fxr_index *tri = m->indices + 3 * t;
                double a = area2(m->positions, tri[0], tri[1], tri[2]) * sgn;
                sum += a;
                if (a < worst)
                    worst = a;
                for (int e = 0; e < 3; e++) {
                    if (!(m->edge_flags[t] & (1u << e)))
                        continue;
                    /* a flagged edge must be the polygon edge (i, i+1) or (i+1, i) */
                    uint32_t i, u = tri[e], v = tri[(e + 1) % 3];
                    for (i = 0; i < n; i++)
                        if ((fv[i] == u && fv[(i + 1) % n] == v) || (fv[i] == v && fv[(i + 1) % n] == u))
                            break;
                    if (i == n) {
                        dup += 100;      /* a diagonal flagged as outline */
                        continue;
                    }
                    if (seen[i]++)
                        dup++;
                    outline++;
                }
            }
            /* every triangle strictly of the polygon's orientation (no flipped
               fan triangle over a reflex corner, no zero-area one over a
               collinear corner), together exactly the polygon's area */
            FXR_CHECK_GE(name, worst, 1.0);
            FXR_CHECK_LE(name, fabs(sum - fabs(pa)), 1e-9 * fabs(pa));
            /* every outline edge flagged exactly once, no diagonal flagged */
            FXR_CHECK_EQ_INT(name, outline, n);
            FXR_CHECK_EQ_INT(name, dup, 0);
        }
        FXR_CHECK_EQ_INT("all triangles accounted for", t, m->ntris);
        fxr_bridge_free(&b);
        scene_done(s);
    }
}

FXR_TEST(bridge_vertex_colors)
{
    char path[600], err[1024];
    snprintf(path, sizeof path, "%s/t.scene", golden_dir());
    /* uchar colours, Gouraud: shared vertices carry the file's colours */
    fxr_host_scene *s = scene_of(HEAD "object colorsphere.ply material m colors vertex\n"
                                      "object colorsphere.ply material m\n", path);
    FXR_CHECK("colorsphere.ply loads", s != NULL);
    if (!s)
        return;
    fxr_bridge_scene b;
    int r = fxr_bridge_build(&b, s, path, err, sizeof err);
    FXR_CHECK_EQ_INT("bridge builds colorsphere", r, 0);
    if (r == 0) {
        const fxr_host_mesh *hm = &s->objects[0].mesh;
        uint32_t bad = 0;
        FXR_CHECK("colors vertex: mesh colours", b.meshes[0].colors != NULL);
        FXR_CHECK_EQ_INT("colors vertex: object", b.objects[0].colors, FXR_COLORS_VERTEX);
        FXR_CHECK_EQ_INT("shared vertices", b.meshes[0].nverts, hm->nverts);
        for (uint32_t v = 0; b.meshes[0].colors && v < hm->nverts; v++)
            bad += memcmp(&b.meshes[0].colors[3 * v], hm->color[v], 3) != 0;
        FXR_CHECK_EQ_INT("vertex colours = the PLY's", bad, 0);
        /* the default: the material, the file's colours not used */
        FXR_CHECK("default: no mesh colours", b.meshes[1].colors == NULL);
        FXR_CHECK_EQ_INT("default: colors material", b.objects[1].colors, FXR_COLORS_MATERIAL);
        fxr_bridge_free(&b);
    } else {
        printf("  %s\n", err);
    }
    scene_done(s);

    /* float colours on quads, flat: the provoking (last) corner of every
       triangle carries the polygon's last vertex's colour */
    s = scene_of(HEAD "object colorgrid_float.ply material m colors vertex shading flat\n", path);
    FXR_CHECK("colorgrid_float.ply loads", s != NULL);
    if (!s)
        return;
    r = fxr_bridge_build(&b, s, path, err, sizeof err);
    FXR_CHECK_EQ_INT("bridge builds colorgrid_float", r, 0);
    if (r == 0) {
        const fxr_host_mesh *hm = &s->objects[0].mesh;
        const fxr_mesh *m = &b.meshes[0];
        uint32_t bad = 0, badpos = 0, t = 0;
        FXR_CHECK("float colours read", hm->color != NULL);
        FXR_CHECK_EQ_INT("flat colours: one extra vertex per quad triangle", m->nverts, hm->nverts + 2 * hm->nfaces);
        FXR_CHECK_EQ_INT("fxr_host_core_verts agrees", fxr_host_core_verts(&s->objects[0]), m->nverts);
        for (uint32_t f = 0; f < hm->nfaces && hm->color; f++) {
            uint32_t s0 = hm->face_start[f], n = hm->face_start[f + 1] - s0;
            const uint8_t *want = hm->color[hm->face_idx[s0 + n - 1]];
            for (uint32_t k = 0; k + 2 < n; k++, t++) {
                fxr_index last = m->indices[3 * t + 2];
                bad += memcmp(&m->colors[3 * last], want, 3) != 0;
                /* the copy sits where a corner of the polygon is */
                uint32_t j;
                for (j = 0; j < n; j++)
                    if (memcmp(&m->positions[last], &m->positions[hm->face_idx[s0 + j]], sizeof(fxr_vec3)) == 0)
                        break;
                badpos += j == n;
            }
        }
        FXR_CHECK_EQ_INT("flat: polygon colour at the provoking corner", bad, 0);
        FXR_CHECK_EQ_INT("flat: provoking corner is a polygon corner", badpos, 0);
        fxr_bridge_free(&b);
    } else {
        printf("  %s\n", err);
    }
    scene_done(s);
}

/* A PLY of the cube's 8 corners at centre c, half size h, as 6 quads. */
static int write_cube_ply(const char *path, double cx, double cy, double cz, double h)
{
    static const int f[6][4] = {{0, 1, 2, 3}, {1, 5, 6, 2}, {5, 4, 7, 6}, {4, 0, 3, 7}, {3, 2, 6, 7}, {4, 5, 1, 0}};
    static const int v[8][3] = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}};
    FILE *o = fopen(path, "w");
    if (!o)
        return -1;
    fprintf(o, "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n"
               "element face 6\nproperty list uchar int vertex_indices\nend_header\n");
    for (int i = 0; i < 8; i++)
        fprintf(o, "%.17g %.17g %.17g\n", cx + h * v[i][0], cy + h * v[i][1], cz + h * v[i][2]);
    for (int i = 0; i < 6; i++)
        fprintf(o, "4 %d %d %d %d\n", f[i][0], f[i][1], f[i][2], f[i][3]);
    return fclose(o);
}

/* Largest |world position the core would compute - the exact one|, over
   the mesh's vertices: (Q16.16 model matrix) x (Q16.16 stored position) in
   double against the scene's own transform of the file's coordinates. */
static double world_error(const fxr_bridge_scene *b, const fxr_host_scene *s, uint32_t oi, double *max_stored)
{
    const fxr_host_object *o = &s->objects[oi];
    const fxr_mesh *m = &b->meshes[oi];
    const fxr_q16 *M = b->objects[oi].model.m;
    double err = 0;
    *max_stored = 0;
    for (uint32_t v = 0; v < m->nverts; v++) {
        double p[3] = {m->positions[v].x / 65536.0, m->positions[v].y / 65536.0, m->positions[v].z / 65536.0};
        for (int a = 0; a < 3; a++)
            if (fabs(p[a]) > *max_stored)
                *max_stored = fabs(p[a]);
        for (int a = 0; a < 3; a++) {
            double w = (M[4 * a] * p[0] + M[4 * a + 1] * p[1] + M[4 * a + 2] * p[2]) / 65536.0 + M[4 * a + 3] / 65536.0;
            /* scene transform: uniform scale, then translate (no rotation here) */
            double want = o->scale[a] * o->mesh.pos[v][a] + o->translate[a];
            if (fabs(w - want) > err)
                err = fabs(w - want);
        }
    }
    return err;
}

FXR_TEST(bridge_mesh_frame_large_units)
{
    char dir[] = "/tmp/fxr-bridge-XXXXXX", ply[600], scene[1200], err[1024];
    if (!mkdtemp(dir)) {
        FXR_CHECK("mkdtemp", 0);
        return;
    }
    /* the same world cube (centre (0.2, -0.1, 0.3), half size 1.5) from a
       file in unit size at scale 1.5 and from one 10000 times larger, far
       from the origin, at scale 0.00015 */
    static const struct { double c[3], h, scale; const char *name; } cases[] = {
        {{0.2 / 1.5, -0.1 / 1.5, 0.3 / 1.5}, 1.0, 1.5, "unit units"},
        {{0.2 / 0.00015, -0.1 / 0.00015, 0.3 / 0.00015}, 10000.0, 0.00015, "units of 1/10000 at an offset"},
    };
    double errs[2] = {0, 0};
    for (int i = 0; i < 2; i++) {
        snprintf(ply, sizeof ply, "%s/c%d.ply", dir, i);
        if (write_cube_ply(ply, cases[i].c[0], cases[i].c[1], cases[i].c[2], cases[i].h)) {
            FXR_CHECK("write the cube PLY", 0);
            continue;
        }
        snprintf(scene, sizeof scene, HEAD "object %s material m shading flat scale %.17g\n", ply, cases[i].scale);
        fxr_host_scene *s = scene_of(scene, "t.scene");
        FXR_CHECK(cases[i].name, s != NULL);
        if (!s)
            continue;
        fxr_bridge_scene b;
        int r = fxr_bridge_build(&b, s, "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT(cases[i].name, r, 0);
        if (r == 0) {
            double mx;
            errs[i] = world_error(&b, s, 0, &mx);
            /* stored in the mesh frame: within [-1, 1] */
            FXR_CHECK_LE(cases[i].name, mx, 1.0);
            /* the world positions to a few Q16.16 units, whatever the file's units */
            FXR_CHECK_LE(cases[i].name, errs[i], 4.0 / 65536.0);
            fxr_bridge_free(&b);
        } else {
            printf("  %s\n", err);
        }
        scene_done(s);
        remove(ply);
    }
    printf("  world error: unit file %.3g, 10000x file %.3g (Q16.16 unit %.3g)\n", errs[0], errs[1], 1.0 / 65536);
    rmdir(dir);
}

FXR_TEST(bridge_eye_space_limit)
{
    char text[1024], err[1024], want[256];
    /* quad corners at x = +-S; camera on the z axis: |eye x| = S exactly */
    static const char *cam = "fxr-scene 1\nsize 64 48\n"
                             "camera eye 0 0 100 target 0 0 0 up 0 1 0 fovy 45 near 1 far 1000\n"
                             "material m ambient 0.1 0.1 0.1 diffuse 0.8 0.8 0.8 specular 0 0 0 shininess 1\n";
    snprintf(text, sizeof text, "%sobject quad material m scale %d\n", cam, FXR_EYE_COORD_MAX);
    FXR_CHECK_EQ_INT("quad at FXR_EYE_COORD_MAX", build(text, "t.scene", err, sizeof err), 0);
    snprintf(text, sizeof text, "%sobject quad material m scale %d\n", cam, FXR_EYE_COORD_MAX + 1);
    FXR_CHECK_EQ_INT("quad one past FXR_EYE_COORD_MAX", build(text, "t.scene", err, sizeof err), 2);
    snprintf(want, sizeof want, "t.scene:5: object reaches eye-space coordinate %d, beyond the core's range of +-%d",
             FXR_EYE_COORD_MAX + 1, FXR_EYE_COORD_MAX);
    FXR_CHECK("eye-space limit message names the object's line", strncmp(err, want, strlen(want)) == 0);
    if (strncmp(err, want, strlen(want)) != 0)
        printf("  got  %s\n  want %s...\n", err, want);
    /* a point light: its eye-space position, at its own line */
    snprintf(text, sizeof text, "%slight point pos %d 0 100 color 1 1 1\nobject quad material m\n", cam, FXR_EYE_COORD_MAX);
    FXR_CHECK_EQ_INT("point light at FXR_EYE_COORD_MAX", build(text, "t.scene", err, sizeof err), 0);
    snprintf(text, sizeof text, "%slight point pos %d 0 100 color 1 1 1\nobject quad material m\n", cam, FXR_EYE_COORD_MAX + 1);
    FXR_CHECK_EQ_INT("point light one past", build(text, "t.scene", err, sizeof err), 2);
    FXR_CHECK("point light message names its line", strncmp(err, "t.scene:5: light position reaches eye-space coordinate", 54) == 0);
    if (strncmp(err, "t.scene:5: light position reaches eye-space coordinate", 54) != 0)
        printf("  got  %s\n", err);
}

/* Errors the bridge raises name the line of the directive (issue 17, item 9). */
FXR_TEST(bridge_errors_name_the_line)
{
    static const struct { const char *text, *msg; } cases[] = {
        {"fxr-scene 1\nsize 8 8\n# comment\ncamera eye 0 0 40000 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n",
         "t.scene:4: camera outside the Q16.16 range"},
        {"fxr-scene 1\nsize 8 8\n\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 20000 far 30000\n",
         "t.scene:4: camera volume not representable in Q16.16 (near 20000 far 30000)"},
        {"fxr-scene 1\nsize 8 8\ncamera eye 30000 30000 30000 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n",
         "t.scene:3: camera: the view matrix's translation"},
        {"fxr-scene 1\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nsize 8 8\n\n"
         "light point pos 0 40000 0 color 1 1 1\n",
         "t.scene:5: light position outside the Q16.16 range"},
        {"fxr-scene 1\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\nsize 8 8\n"
         "light directional dir 0 0 -1 color 1 1 1\nlight point pos 0 4 0 color 1 1 1 attenuation 40000 0 0\n",
         "t.scene:5: light attenuation outside the Q16.16 range"},
    };
    char err[1024];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char name[64];
        snprintf(name, sizeof name, "bridge error case %zu", i);
        int r = build(cases[i].text, "t.scene", err, sizeof err);
        FXR_CHECK_EQ_INT(name, r, 2);
        FXR_CHECK(name, strncmp(err, cases[i].msg, strlen(cases[i].msg)) == 0);
        if (strncmp(err, cases[i].msg, strlen(cases[i].msg)) != 0)
            printf("  case %zu\n    got  %s\n    want %s...\n", i, err, cases[i].msg);
    }
}
