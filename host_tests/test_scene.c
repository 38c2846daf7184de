/* Scene parser (ports/hosted/scene.c) and built-in shapes (shapes_host.c):
   every keyword, the defaults, continuation lines, relative paths, and the
   exact topology of cube / sphere / quad / grid. */
#include "check.h"
#include "scene.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#pragma weak fxr_host_ply_load

static fxr_host_scene *new_scene(void)
{
    fxr_host_scene *s = calloc(1, sizeof *s);
    if (!s) {
        fprintf(stderr, "out of memory\n");
        exit(1);
    }
    return s;
}

static int parse(fxr_host_scene *s, const char *text, char *err, size_t n)
{
    return fxr_host_scene_parse(s, text, strlen(text), "t.scene", err, n);
}

#define NEAR(c, v, want) FXR_CHECK_LE(c, fabs((double)(v) - (double)(want)), 1e-12)

FXR_TEST(scene_every_keyword)
{
    char path[512], err[1024];
    snprintf(path, sizeof path, "%s/scenes/all_keywords.scene", fxr_test_data_dir());
    fxr_host_scene *s = new_scene();
    int r = fxr_host_scene_load(s, path, err, sizeof err);
    FXR_CHECK_EQ_INT("load all_keywords.scene", r, 0);
    if (r) {
        printf("  %s\n", err);
        free(s);
        return;
    }
    FXR_CHECK_EQ_INT("size W", s->width, 160);
    FXR_CHECK_EQ_INT("size H", s->height, 120);
    NEAR("clear B", s->clear[2], 0.3);
    FXR_CHECK_EQ_INT("perspective", s->ortho, 0);
    NEAR("eye Y", s->eye[1], 2);
    NEAR("eye Z", s->eye[2], 6);
    NEAR("up Y", s->up[1], 1);
    NEAR("fovy", s->fovy, 40);
    NEAR("near", s->znear, 1);
    NEAR("far", s->zfar, 20);
    FXR_CHECK_EQ_INT("depth on", s->depth_enabled, 1);
    FXR_CHECK_EQ_INT("depth func", s->depth_func, HS_DEPTH_LEQUAL);
    FXR_CHECK_EQ_INT("cull", s->cull, HS_CULL_BACK);
    NEAR("ambient", s->ambient[0], 0.1);
    FXR_CHECK_EQ_INT("lights", s->nlights, 3);
    FXR_CHECK_EQ_INT("light 0 type", s->lights[0].type, HS_LIGHT_DIRECTIONAL);
    NEAR("light 0 dir Z", s->lights[0].dir[2], -1);
    NEAR("light 0 ambient", s->lights[0].ambient[1], 0.05);
    NEAR("light 0 default att KC", s->lights[0].att[0], 1);
    FXR_CHECK_EQ_INT("light 1 type", s->lights[1].type, HS_LIGHT_POINT);
    NEAR("light 1 pos X", s->lights[1].pos[0], 3);
    NEAR("light 1 color B", s->lights[1].color[2], 0.3);
    NEAR("light 1 att KL", s->lights[1].att[1], 0.1);
    NEAR("light 1 att KQ", s->lights[1].att[2], 0.01);
    NEAR("light 1 default ambient", s->lights[1].ambient[0], 0);
    FXR_CHECK_EQ_INT("light 2 type", s->lights[2].type, HS_LIGHT_SPOT);
    NEAR("spot pos Y", s->lights[2].pos[1], 4);
    NEAR("spot dir Y", s->lights[2].dir[1], -1);
    NEAR("spot cutoff", s->lights[2].cutoff_deg, 30);
    NEAR("spot exponent", s->lights[2].exponent, 8);
    FXR_CHECK_EQ_INT("materials", s->nmaterials, 2);
    FXR_CHECK("material 0 name", strcmp(s->materials[0].name, "red") == 0);
    NEAR("red diffuse R", s->materials[0].diffuse[0], 0.8);
    NEAR("red shininess", s->materials[0].shininess, 32);
    FXR_CHECK_EQ_INT("red default model blinn", s->materials[0].model, HS_MODEL_BLINN);
    FXR_CHECK_EQ_INT("blue model phong", s->materials[1].model, HS_MODEL_PHONG);
    NEAR("blue specular G", s->materials[1].specular[1], 1);

    FXR_CHECK_EQ_INT("objects", s->nobjects, 4);
    fxr_host_object *o = &s->objects[0];
    FXR_CHECK_EQ_INT("cube shape", o->shape, HS_SHAPE_CUBE);
    FXR_CHECK_EQ_INT("cube material", o->material, 0);
    FXR_CHECK_EQ_INT("cube shading", o->shading, HS_SHADE_FLAT);
    FXR_CHECK_EQ_INT("cube normals", o->normals, HS_NORMALS_NEWELL);
    FXR_CHECK_EQ_INT("cube normals given", o->normals_given, 1);
    NEAR("cube uniform scale Z", o->scale[2], 0.5);
    FXR_CHECK_EQ_INT("cube rotates", o->nrot, 2);
    NEAR("rotate 1 deg", o->rot[0][0], 30);
    NEAR("rotate 1 AY", o->rot[0][2], 1);
    NEAR("rotate 2 deg", o->rot[1][0], 10);
    NEAR("rotate 2 AX", o->rot[1][1], 1);
    NEAR("cube translate X", o->translate[0], -1.5);
    FXR_CHECK_EQ_INT("cube line", o->line, 14);
    FXR_CHECK_EQ_INT("cube verts", o->mesh.nverts, 8);
    FXR_CHECK_EQ_INT("cube faces", o->mesh.nfaces, 6);

    o = &s->objects[1];
    FXR_CHECK_EQ_INT("sphere shape", o->shape, HS_SHAPE_SPHERE);
    FXR_CHECK_EQ_INT("sphere slices", o->slices, 24);
    FXR_CHECK_EQ_INT("sphere stacks", o->stacks, 12);
    FXR_CHECK_EQ_INT("sphere shading phong", o->shading, HS_SHADE_PHONG);
    FXR_CHECK_EQ_INT("sphere normals vertex", o->normals, HS_NORMALS_VERTEX);
    NEAR("sphere scale Y (continued line)", o->scale[1], 0.8);
    NEAR("sphere translate X (continued line)", o->translate[0], 1.5);
    FXR_CHECK_EQ_INT("sphere line", o->line, 15);
    FXR_CHECK_EQ_INT("sphere triangles", o->mesh.nfaces, 24 * (2 * 12 - 2));

    o = &s->objects[2];
    FXR_CHECK_EQ_INT("grid shape", o->shape, HS_SHAPE_GRID);
    FXR_CHECK_EQ_INT("grid nx", o->nx, 4);
    FXR_CHECK_EQ_INT("grid ny", o->ny, 3);
    FXR_CHECK_EQ_INT("grid line after continuation", o->line, 18);
    FXR_CHECK_EQ_INT("grid normals face", o->normals, HS_NORMALS_FACE);
    FXR_CHECK_EQ_INT("grid mode line", o->mode, HS_MODE_LINE);
    NEAR("grid offset factor", o->offset_factor, 1);
    NEAR("grid offset units", o->offset_units, 1);
    FXR_CHECK_EQ_INT("grid faces", o->mesh.nfaces, 12);

    o = &s->objects[3];
    FXR_CHECK_EQ_INT("quad shape", o->shape, HS_SHAPE_QUAD);
    FXR_CHECK_EQ_INT("quad mode point", o->mode, HS_MODE_POINT);
    FXR_CHECK_EQ_INT("quad default shading", o->shading, HS_SHADE_GOURAUD);
    FXR_CHECK_EQ_INT("quad default normals vertex", o->normals, HS_NORMALS_VERTEX);
    FXR_CHECK_EQ_INT("quad normals not given", o->normals_given, 0);
    NEAR("quad translate Z", o->translate[2], -2);
    NEAR("quad default scale", o->scale[0], 1);
    FXR_CHECK_EQ_INT("quad colors material", o->colors, HS_COLORS_MATERIAL);
    FXR_CHECK_EQ_INT("quad colors line", o->colors_line, 19);
    FXR_CHECK_EQ_INT("cube default colors", s->objects[0].colors, HS_COLORS_MATERIAL);
    FXR_CHECK_EQ_INT("cube colors not given", s->objects[0].colors_line, 0);
    /* lines of the directives, for the bridge's messages */
    FXR_CHECK_EQ_INT("size line", s->size_line, 3);
    FXR_CHECK_EQ_INT("camera line", s->camera_line, 5);
    FXR_CHECK_EQ_INT("light 0 line", s->lights[0].line, 9);
    FXR_CHECK_EQ_INT("light 2 line", s->lights[2].line, 11);
    FXR_CHECK_EQ_INT("material 0 line", s->materials[0].line, 12);
    FXR_CHECK_EQ_INT("material 1 line", s->materials[1].line, 13);
    fxr_host_scene_free(s);
    free(s);
}

FXR_TEST(scene_defaults_and_ortho)
{
    char path[512], err[1024];
    fxr_host_scene *s = new_scene();
    snprintf(path, sizeof path, "%s/scenes/ortho.scene", fxr_test_data_dir());
    int r = fxr_host_scene_load(s, path, err, sizeof err);
    FXR_CHECK_EQ_INT("load ortho.scene", r, 0);
    if (r == 0) {
        FXR_CHECK_EQ_INT("ortho", s->ortho, 1);
        NEAR("left", s->left, -2);
        NEAR("right", s->right, 2);
        NEAR("bottom", s->bottom, -2);
        NEAR("top", s->top, 2);
        NEAR("near", s->znear, 0.5);
        FXR_CHECK_EQ_INT("depth off", s->depth_enabled, 0);
        NEAR("default clear", s->clear[0] + s->clear[1] + s->clear[2], 0);
        fxr_host_scene_free(s);
    }
    snprintf(path, sizeof path, "%s/scenes/nolight.scene", fxr_test_data_dir());
    r = fxr_host_scene_load(s, path, err, sizeof err);
    FXR_CHECK_EQ_INT("load nolight.scene", r, 0);
    if (r == 0) {
        FXR_CHECK_EQ_INT("no lights", s->nlights, 0);
        NEAR("default global ambient R", s->ambient[0], 0.2);
        NEAR("default global ambient B", s->ambient[2], 0.2);
        FXR_CHECK_EQ_INT("default depth", s->depth_enabled, 1);
        FXR_CHECK_EQ_INT("default depth func", s->depth_func, HS_DEPTH_LESS);
        FXR_CHECK_EQ_INT("default cull", s->cull, HS_CULL_OFF);
        FXR_CHECK_EQ_INT("default shading", s->objects[0].shading, HS_SHADE_GOURAUD);
        FXR_CHECK_EQ_INT("default mode", s->objects[0].mode, HS_MODE_FILL);
        NEAR("default offset", fabs(s->objects[0].offset_factor) + fabs(s->objects[0].offset_units), 0);
        fxr_host_scene_free(s);
    }
    /* flat shading defaults to face normals */
    const char *t = "fxr-scene 1\nsize 8 8\ncamera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\n"
                    "material m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 0\n"
                    "object cube material m shading flat\n"
                    "depth 16\n";
    r = parse(s, t, err, sizeof err);
    FXR_CHECK_EQ_INT("flat default parse", r, 0);
    if (r == 0) {
        FXR_CHECK_EQ_INT("flat -> face normals", s->objects[0].normals, HS_NORMALS_FACE);
        FXR_CHECK_EQ_INT("depth 16 -> less", s->depth_func, HS_DEPTH_LESS);
        fxr_host_scene_free(s);
    }
    free(s);
}

FXR_TEST(scene_comments_crlf_continuation)
{
    char err[1024];
    fxr_host_scene *s = new_scene();
    const char *t = "# leading comment\r\n\r\n   fxr-scene 1   # version\r\n"
                    "size 8 8\r\n"
                    "camera eye 0 0 5 target 0 0 0 up 0 1 0 fovy 45 near 1 far 10\r\n"
                    "material m ambient 0 0 0 diffuse 1 1 1 specular 0 0 0 shininess 0\r\n"
                    "object cube \\\r\n"
                    "   material m \\   # comment after the backslash is stripped first\n"
                    "\tscale 2 1 0.5 rotate 90 0 0 1 \\\n"
                    "   translate 1 2 3\n"
                    "object quad material m\n";
    int r = parse(s, t, err, sizeof err);
    FXR_CHECK_EQ_INT("CRLF + continuation parse", r, 0);
    if (r) {
        printf("  %s\n", err);
    } else {
        FXR_CHECK_EQ_INT("objects", s->nobjects, 2);
        NEAR("scale X", s->objects[0].scale[0], 2);
        NEAR("scale Z", s->objects[0].scale[2], 0.5);
        NEAR("rotate AZ", s->objects[0].rot[0][3], 1);
        NEAR("translate Z", s->objects[0].translate[2], 3);
        FXR_CHECK_EQ_INT("object line", s->objects[0].line, 7);
        FXR_CHECK_EQ_INT("second object line", s->objects[1].line, 11);
        fxr_host_scene_free(s);
    }
    free(s);
}

FXR_TEST(scene_relative_ply_path)
{
    char path[512], err[1024];
    fxr_host_scene *s = new_scene();
    snprintf(path, sizeof path, "%s/scenes/ply_relative.scene", fxr_test_data_dir());
    int r = fxr_host_scene_load(s, path, err, sizeof err);
    char want[600];
    snprintf(want, sizeof want, "%s/scenes/meshes/tri.ply", fxr_test_data_dir());
    if (fxr_host_ply_load) {
        FXR_CHECK_EQ_INT("ply_relative.scene loads", r, 0);
        if (r == 0) {
            FXR_CHECK("resolved path", strcmp(s->objects[0].path, want) == 0);
            FXR_CHECK_EQ_INT("tri.ply vertices", s->objects[0].mesh.nverts, 3);
            FXR_CHECK_EQ_INT("tri.ply faces", s->objects[0].mesh.nfaces, 1);
            fxr_host_scene_free(s);
        } else {
            printf("  %s\n", err);
        }
    } else {
        /* Built without the PLY reader: the file is found (path resolved
           relative to the scene) and the message says why it is not read. */
        char msg[1400];
        snprintf(msg, sizeof msg, "%s:6: cannot read '%s': this program was built without the PLY reader", path, want);
        FXR_CHECK_EQ_INT("without PLY reader", r, 2);
        FXR_CHECK("message names the resolved path", strcmp(err, msg) == 0);
        if (strcmp(err, msg) != 0)
            printf("  got  %s\n  want %s\n", err, msg);
    }
    free(s);
}

/* ---- shapes ---------------------------------------------------------- */

static void face_is(const char *c, const fxr_host_mesh *m, uint32_t f, const uint32_t *want, int n)
{
    FXR_CHECK_EQ_INT(c, m->face_start[f + 1] - m->face_start[f], n);
    if (m->face_start[f + 1] - m->face_start[f] != (uint32_t)n)
        return;
    for (int k = 0; k < n; k++)
        FXR_CHECK_EQ_INT(c, m->face_idx[m->face_start[f] + (uint32_t)k], want[k]);
}

static void free_shape(fxr_host_mesh *m)
{
    free(m->pos);
    free(m->normal);
    free(m->color);
    free(m->face_start);
    free(m->face_idx);
    free(m->uv);
    free(m->corner_uv);
}

FXR_TEST(shape_cube_topology)
{
    fxr_host_mesh m;
    FXR_CHECK_EQ_INT("cube", fxr_host_shape(&m, HS_SHAPE_CUBE, 0, 0), 0);
    static const double v[8][3] = {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}};
    static const uint32_t f[6][4] = {{0, 1, 2, 3}, {1, 5, 6, 2}, {5, 4, 7, 6}, {4, 0, 3, 7}, {3, 2, 6, 7}, {4, 5, 1, 0}};
    FXR_CHECK_EQ_INT("cube verts", m.nverts, 8);
    FXR_CHECK_EQ_INT("cube faces", m.nfaces, 6);
    FXR_CHECK("cube has no normals", m.normal == NULL);
    for (int i = 0; i < 8; i++)
        for (int c = 0; c < 3; c++)
            NEAR("cube vertex", m.pos[i][c], v[i][c]);
    for (uint32_t i = 0; i < 6; i++) {
        face_is("cube face", &m, i, f[i], 4);
        /* outward: the Newell normal points away from the centre */
        double n[3] = {0, 0, 0}, ctr[3] = {0, 0, 0};
        for (int k = 0; k < 4; k++) {
            const double *a = m.pos[f[i][k]], *b = m.pos[f[i][(k + 1) % 4]];
            n[0] += (a[1] - b[1]) * (a[2] + b[2]);
            n[1] += (a[2] - b[2]) * (a[0] + b[0]);
            n[2] += (a[0] - b[0]) * (a[1] + b[1]);
            for (int c = 0; c < 3; c++)
                ctr[c] += a[c] / 4;
        }
        FXR_CHECK_GE("cube face CCW from outside", n[0] * ctr[0] + n[1] * ctr[1] + n[2] * ctr[2], 1.0);
    }
    free_shape(&m);
}

FXR_TEST(shape_sphere_topology)
{
    fxr_host_mesh m;
    FXR_CHECK_EQ_INT("sphere 64 32", fxr_host_shape(&m, HS_SHAPE_SPHERE, 64, 32), 0);
    FXR_CHECK_EQ_INT("64x32 vertices", m.nverts, 65 * 33);
    FXR_CHECK_EQ_INT("64x32 triangles", m.nfaces, 3968);
    NEAR("north pole y", m.pos[0][1], 1);
    NEAR("south pole y", m.pos[32 * 65][1], -1);
    /* vertex (i=16, j=16): phi = pi/2, theta = pi/2 -> (1, 0, 0) */
    NEAR("equator x", m.pos[16 * 65 + 16][0], 1);
    NEAR("equator y", m.pos[16 * 65 + 16][1], 0);
    double maxdev = 0;
    for (uint32_t k = 0; k < m.nverts; k++) {
        double l = sqrt(m.pos[k][0] * m.pos[k][0] + m.pos[k][1] * m.pos[k][1] + m.pos[k][2] * m.pos[k][2]);
        maxdev = fmax(maxdev, fabs(l - 1));
        for (int c = 0; c < 3; c++)
            maxdev = fmax(maxdev, fabs(m.normal[k][c] - m.pos[k][c]));
    }
    FXR_CHECK_LE("radius 1, normal = position", maxdev, 1e-12);
    /* first stack: only (a,c,d) is dropped -> face 0 = (a,b,c) of cell (0,0) */
    uint32_t f0[3] = {0, 65, 66};
    face_is("cell (0,0) (a,b,c)", &m, 0, f0, 3);
    /* cell (1,0): faces 64 and 65 are (a,b,c), (a,c,d) */
    uint32_t f64[3] = {65, 130, 131}, f65[3] = {65, 131, 66};
    face_is("cell (1,0) (a,b,c)", &m, 64, f64, 3);
    face_is("cell (1,0) (a,c,d)", &m, 65, f65, 3);
    /* last stack: only (a,c,d) */
    uint32_t flast[3] = {31 * 65 + 63, 32 * 65 + 64, 31 * 65 + 64};
    face_is("cell (31,63) (a,c,d)", &m, m.nfaces - 1, flast, 3);
    free_shape(&m);
    FXR_CHECK_EQ_INT("sphere 2 slices rejected", fxr_host_shape(&m, HS_SHAPE_SPHERE, 2, 4), -1);
    FXR_CHECK_EQ_INT("sphere 1 stack rejected", fxr_host_shape(&m, HS_SHAPE_SPHERE, 8, 1), -1);
}

FXR_TEST(shape_quad_grid_topology)
{
    fxr_host_mesh m;
    FXR_CHECK_EQ_INT("quad", fxr_host_shape(&m, HS_SHAPE_QUAD, 0, 0), 0);
    static const double q[4][3] = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    FXR_CHECK_EQ_INT("quad verts", m.nverts, 4);
    FXR_CHECK_EQ_INT("quad faces", m.nfaces, 1);
    for (int i = 0; i < 4; i++)
        for (int c = 0; c < 3; c++)
            NEAR("quad vertex", m.pos[i][c], q[i][c]);
    uint32_t f[4] = {0, 1, 2, 3};
    face_is("quad face", &m, 0, f, 4);
    free_shape(&m);

    FXR_CHECK_EQ_INT("grid 3 2", fxr_host_shape(&m, HS_SHAPE_GRID, 3, 2), 0);
    FXR_CHECK_EQ_INT("grid verts", m.nverts, 12);
    FXR_CHECK_EQ_INT("grid faces", m.nfaces, 6);
    /* vertex (i=1, j=2) = index 6 at (-1 + 4/3, 0, 0) */
    NEAR("grid vertex x", m.pos[6][0], -1.0 + 4.0 / 3.0);
    NEAR("grid vertex y", m.pos[6][1], 0);
    NEAR("grid corner", m.pos[11][0] + m.pos[11][1], 2);
    /* cell (i=1, j=2): face 5 = (6, 7, 11, 10) */
    uint32_t g[4] = {6, 7, 11, 10};
    face_is("grid cell (1,2)", &m, 5, g, 4);
    free_shape(&m);
    FXR_CHECK_EQ_INT("grid 0 rejected", fxr_host_shape(&m, HS_SHAPE_GRID, 0, 2), -1);
    FXR_CHECK_EQ_INT("unknown shape", fxr_host_shape(&m, 99, 1, 1), -1);
}
