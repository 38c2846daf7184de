/* fxr-bake: scene file -> C source for firmware.
 *
 *   fxr-bake [--compact] SCENE NAME OUT_DIR
 *
 * --compact writes the meshes in the core's compact form (fxr_mesh.
 * positions16: int16 positions with a per-mesh offset and power-of-two
 * steps, int16 normals), half the bytes of positions and normals; its error
 * is measured by make test-golden-compact (docs/performance.md).
 *
 * Writes OUT_DIR/NAME_scene.c (the fixed-point scene as const data: meshes,
 * texture coordinates, textures (every level's texels in the format the
 * scene's `texture ... format` chose), materials, power tables, eye-space
 * lights, camera; all in flash) and
 * OUT_DIR/NAME_config.h (an FXR_CONFIG_FILE that compiles out what the scene
 * does not use).  The data is exactly what fxr-render renders (both come
 * from fxr_bridge_build), so a baked scene gives the same pixels.
 * Exit 0 ok, 2 bad input (message names the file and line), 1 other failure;
 * nothing is written on bad input.
 */
#define _POSIX_C_SOURCE 200809L
#include "bridge_build.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_vec3(FILE *f, const char *name, const fxr_vec3 *v, uint32_t n)
{
    fprintf(f, "static const fxr_vec3 %s[%u] = {\n", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "    {%d, %d, %d},\n", v[i].x, v[i].y, v[i].z);
    if (!n) fprintf(f, "    {0, 0, 0}\n");
    return fprintf(f, "};\n") < 0;
}

static int write_vec3q14(FILE *f, const char *name, const fxr_vec3q14 *v, uint32_t n)
{
    fprintf(f, "static const fxr_vec3q14 %s[%u] = {\n", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "    {%d, %d, %d},\n", v[i].x, v[i].y, v[i].z);
    if (!n) fprintf(f, "    {0, 0, 0}\n");
    return fprintf(f, "};\n") < 0;
}

static int write_i16(FILE *f, const char *name, const int16_t *v, uint32_t n)
{
    fprintf(f, "static const int16_t %s[%u] = {", name, n ? n : 1);
    for (uint32_t i = 0; i < n; i++)
        fprintf(f, "%s%d,", i % 12 == 0 ? "\n    " : " ", v[i]);
    if (!n) fprintf(f, "\n    0");
    return fprintf(f, "\n};\n") < 0;
}

static void write_rgb14(FILE *f, const fxr_rgb14 *c)
{
    fprintf(f, "{%d, %d, %d}", c->r, c->g, c->b);
}

static void write_pow(FILE *f, const char *name, const fxr_pow_table *t)
{
    fprintf(f, "static const fxr_pow_table %s = {\n    {", name);
    for (int i = 0; i <= FXR_POW_TABLE_SIZE; i++)
        fprintf(f, "%s%u,", i % 16 == 0 ? "\n     " : " ", t->v[i]);
    /* exponent, then the lookup mapping (x0, mul, pshift): without them
       every lookup would read entry 0 */
    fprintf(f, "\n    },\n    %d, %d, %uu, %u\n};\n", t->exponent, t->x0, t->mul, t->pshift);
}

static void write_mat4(FILE *f, const fxr_mat4 *m)
{
    fprintf(f, "{{");
    for (int i = 0; i < 16; i++)
        fprintf(f, "%s%d", i ? ", " : "", m->m[i]);
    fprintf(f, "}}");
}

/* Texture i: every level's texels (uint16_t RGB565 and uint32_t XRGB8888
   as numbers, so the C is endian-neutral; bytes otherwise), the level table,
   the palette, the fxr_texture. */
static void write_texture(FILE *f, int i, const fxr_texture *t, const char *name)
{
    fprintf(f, "/* texture '%s' */\n", name);
    for (int k = 0; k < t->nlevels; k++) {
        const fxr_tex_level *l = &t->levels[k];
        const uint8_t *px = (const uint8_t *)l->texels;
        size_t bytes = (size_t)l->stride * l->height;
        if (t->format == FXR_TEX_RGB565) {
            fprintf(f, "static const uint16_t tex%d_l%d[%zu] = {", i, k, bytes / 2);
            for (size_t q = 0; q < bytes / 2; q++) {
                uint16_t v;
                memcpy(&v, px + 2 * q, 2);
                fprintf(f, "%s0x%04x,", q % 12 == 0 ? "\n    " : " ", v);
            }
        } else if (t->format == FXR_TEX_XRGB8888) {
            fprintf(f, "static const uint32_t tex%d_l%d[%zu] = {", i, k, bytes / 4);
            for (size_t q = 0; q < bytes / 4; q++) {
                uint32_t v;
                memcpy(&v, px + 4 * q, 4);
                fprintf(f, "%s0x%06x,", q % 8 == 0 ? "\n    " : " ", v);
            }
        } else {
            fprintf(f, "static const uint8_t tex%d_l%d[%zu] = {", i, k, bytes);
            for (size_t q = 0; q < bytes; q++)
                fprintf(f, "%s%u,", q % 20 == 0 ? "\n    " : " ", px[q]);
        }
        fprintf(f, "\n};\n");
    }
    fprintf(f, "static const fxr_tex_level tex%d_levels[%d] = {\n", i, t->nlevels);
    for (int k = 0; k < t->nlevels; k++)
        fprintf(f, "    { tex%d_l%d, %u, %u, %u },\n", i, k, t->levels[k].width, t->levels[k].height, t->levels[k].stride);
    fprintf(f, "};\n");
    if (t->palette) {
        int n = t->format == FXR_TEX_P4 ? 16 : 256;
        fprintf(f, "static const uint8_t tex%d_pal[%d] = {", i, 3 * n);
        for (int q = 0; q < 3 * n; q++)
            fprintf(f, "%s%u,", q % 24 == 0 ? "\n    " : " ", t->palette[q]);
        fprintf(f, "\n};\n");
    }
    /* fxr_texture's fields in order: levels, palette, format, nlevels, filter, wrap_s, wrap_t */
    fprintf(f, "static const fxr_texture tex%d = { tex%d_levels, ", i, i);
    if (t->palette) fprintf(f, "tex%d_pal, ", i); else fprintf(f, "NULL, ");
    fprintf(f, "%u, %u, %u, %u, %u };\n\n", t->format, t->nlevels, t->filter, t->wrap_s, t->wrap_t);
}

/* What the scene uses, for the pruned configuration. */
typedef struct {
    int spec, dir, point, spot, lines, flat, gouraud, phong, depth, phong_model, blinn_model, vcolors, compact;
    int nlights;
    int textures, tex_formats, tex_linear, tex_mipmap;   /* what the textured objects' textures use */
    double max_shininess;
} usage;

static void scan(usage *u, const fxr_bridge_scene *b, const fxr_host_scene *s)
{
    memset(u, 0, sizeof *u);
    u->nlights = s->nlights;
    for (int i = 0; i < s->nlights; i++) {
        if (s->lights[i].type == HS_LIGHT_DIRECTIONAL) u->dir = 1;
        if (s->lights[i].type == HS_LIGHT_POINT) u->point = 1;
        if (s->lights[i].type == HS_LIGHT_SPOT) u->spot = u->point = 1;
    }
    for (uint32_t i = 0; i < b->scene.nobjects; i++) {
        const fxr_object *o = &b->objects[i];
        const fxr_material *m = o->material;
        if (m->specular.r || m->specular.g || m->specular.b) {
            u->spec = 1;
            if (m->model == FXR_MODEL_PHONG) u->phong_model = 1; else u->blinn_model = 1;
            double sh = s->materials[s->objects[i].material].shininess;
            if (sh > u->max_shininess) u->max_shininess = sh;
        }
        if (o->mode != FXR_MODE_FILL) u->lines = 1;
        if (o->shading == FXR_SHADING_FLAT) u->flat = 1;
        if (o->shading == FXR_SHADING_GOURAUD) u->gouraud = 1;
        if (o->shading == FXR_SHADING_PHONG) u->phong = 1;
        if (o->colors == FXR_COLORS_VERTEX) u->vcolors = 1;
        if (o->texture) {
            u->textures = 1;
            u->tex_formats |= 1 << o->texture->format;
            if (o->texture->filter == FXR_TEX_LINEAR) u->tex_linear = 1;
            if (o->texture->nlevels > 1) u->tex_mipmap = 1;
        }
    }
    u->depth = b->scene.depth_test;
    u->compact = s->compact;
}

static int write_config(FILE *f, const char *name, const usage *u, const char *scene)
{
    fprintf(f, "/* Generated by fxr-bake from %s: the core options scene '%s' needs.\n"
               "   Build the core with -DFXR_CONFIG_FILE='\"%s_config.h\"'. */\n", scene, name, name);
    fprintf(f, "#define FXR_ENABLE_SPECULAR %d   /* a material has a nonzero specular colour */\n", u->spec);
    fprintf(f, "#define FXR_ENABLE_DIRECTIONAL %d\n#define FXR_ENABLE_POINT %d\n#define FXR_ENABLE_SPOT %d\n",
            u->dir, u->point, u->spot);
    fprintf(f, "#define FXR_ENABLE_LINES %d   /* polygon mode line/point */\n", u->lines);
    fprintf(f, "#define FXR_ENABLE_FLAT %d\n#define FXR_ENABLE_GOURAUD %d\n#define FXR_ENABLE_PERPIXEL %d\n",
            u->flat, u->gouraud, u->phong);
    fprintf(f, "#define FXR_ENABLE_DEPTH %d\n", u->depth);
    fprintf(f, "#define FXR_ENABLE_VERTEX_COLORS %d   /* an object has `colors vertex` */\n", u->vcolors);
    fprintf(f, "#define FXR_MESH_FORMS %d   /* %s meshes (fxr-bake%s) */\n", u->compact ? 2 : 1,
            u->compact ? "compact" : "full", u->compact ? " --compact" : "");
    if (!u->gouraud && !u->phong && !u->textures)
        fprintf(f, "#define FXR_PERSPECTIVE 0   /* flat colours are constant: nothing to correct */\n");
    fprintf(f, "#define FXR_ENABLE_TEXTURES %d   /* an object has a texture */\n", u->textures);
    if (u->textures)
        fprintf(f, "#define FXR_TEX_FORMATS 0x%02x   /* the textures' formats */\n#define FXR_ENABLE_TEX_LINEAR %d\n"
                   "#define FXR_ENABLE_TEX_MIPMAP %d\n", u->tex_formats, u->tex_linear, u->tex_mipmap);
    fprintf(f, "#define FXR_FORMATS (1 << 0)   /* RGB565 only: the firmware band format */\n");
    fprintf(f, "#define FXR_MAX_LIGHTS %d   /* the scene's lights (each costs ~90 bytes of lighting set-up) */\n",
            u->nlights > 0 ? u->nlights : 1);
    int vary = u->phong ? (u->vcolors ? 9 : 6) : 3;
    if (u->textures)
        vary = u->phong ? 8 : vary + 2 > 5 ? vary + 2 : 5;   /* u, v after the colours (never with both phong and vcolors) */
    if (vary > 9)
        vary = 9;
    fprintf(f, "#define FXR_MAX_VARYINGS %d   /* %s%s */\n#define FXR_CLIP_MAX_ATTR %d\n", vary,
            u->phong ? "per-pixel lighting: normal and position" : "colours only", u->textures ? ", texture u, v" : "", vary);
    return ferror(f);
}

int main(int argc, char **argv)
{
    int compact = argc == 5 && !strcmp(argv[1], "--compact");
    if (argc != 4 + compact) {
        fprintf(stderr, "usage: fxr-bake [--compact] SCENE NAME OUT_DIR\n");
        return 2;
    }
    const char *path = argv[1 + compact], *name = argv[2 + compact], *dir = argv[3 + compact];
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_')) {
            fprintf(stderr, "fxr-bake: NAME must be a C identifier of [a-z0-9_]: '%s'\n", name);
            return 2;
        }
    static fxr_host_scene hs;
    char err[1024];
    int r = fxr_host_scene_load(&hs, path, err, sizeof err);
    if (r) {
        fprintf(stderr, "%s\n", err);
        return r;
    }
    hs.compact = compact;
    fxr_bridge_scene b;
    r = fxr_bridge_build(&b, &hs, path, err, sizeof err);
    if (r) {
        fprintf(stderr, "%s\n", err);
        fxr_host_scene_free(&hs);
        return r;
    }
    char cpath[4096], hpath[4096], tmpc[4200], tmph[4200];
    snprintf(cpath, sizeof cpath, "%s/%s_scene.c", dir, name);
    snprintf(hpath, sizeof hpath, "%s/%s_config.h", dir, name);
    snprintf(tmpc, sizeof tmpc, "%s.tmp", cpath);
    snprintf(tmph, sizeof tmph, "%s.tmp", hpath);
    FILE *f = fopen(tmpc, "w");
    FILE *h = fopen(tmph, "w");
    if (!f || !h) {
        fprintf(stderr, "fxr-bake: %s: %s\n", dir, strerror(errno));
        if (f) { fclose(f); remove(tmpc); }
        if (h) { fclose(h); remove(tmph); }
        fxr_bridge_free(&b); fxr_host_scene_free(&hs);
        return 1;
    }
    const fxr_scene *s = &b.scene;
    fprintf(f, "/* Generated by fxr-bake from %s: do not edit. */\n#include \"fxr/render.h\"\n\n", path);
    char nm[256];
    /* textures used by an object (an unused one is not baked) */
    int tex_used[FXR_HS_MAX_TEXTURES] = {0};
    for (int i = 0; i < hs.nobjects; i++)
        if (hs.objects[i].texture >= 0)
            tex_used[hs.objects[i].texture] = 1;
    for (int i = 0; i < b.ntextures; i++)
        if (tex_used[i])
            write_texture(f, i, &b.textures[i], hs.textures[i].name);
    for (uint32_t i = 0; i < s->nobjects; i++) {
        /* what the core reads of this object's mesh: face normals only in
           flat shading, edge flags only in line and point mode (the rest
           stays out of flash) */
        fxr_mesh mesh = b.meshes[i];
        const fxr_mesh *m = &mesh;
        if (s->objects[i].shading != FXR_SHADING_FLAT)
            mesh.face_normals = NULL, mesh.face_normals16 = NULL;
        if (s->objects[i].mode == FXR_MODE_FILL)
            mesh.edge_flags = NULL;
        if (m->positions) {
            snprintf(nm, sizeof nm, "o%u_pos", i);
            write_vec3(f, nm, m->positions, m->nverts);
        } else {
            snprintf(nm, sizeof nm, "o%u_pos16", i);
            write_i16(f, nm, m->positions16, 3 * m->nverts);
        }
        if (m->normals) {
            snprintf(nm, sizeof nm, "o%u_nrm", i);
            write_vec3q14(f, nm, m->normals, m->nverts);
        } else if (m->normals16) {
            snprintf(nm, sizeof nm, "o%u_nrm16", i);
            write_i16(f, nm, m->normals16, 3 * m->nverts);
        }
        if (m->face_normals) {
            snprintf(nm, sizeof nm, "o%u_fnrm", i);
            write_vec3q14(f, nm, m->face_normals, m->ntris);
        } else if (m->face_normals16) {
            snprintf(nm, sizeof nm, "o%u_fnrm16", i);
            write_i16(f, nm, m->face_normals16, 3 * m->ntris);
        }
        fprintf(f, "static const fxr_index o%u_idx[%u] = {", i, m->ntris ? 3 * m->ntris : 1);
        for (uint32_t k = 0; k < 3 * m->ntris; k++)
            fprintf(f, "%s%u,", k % 24 == 0 ? "\n    " : " ", (unsigned)m->indices[k]);
        if (!m->ntris) fprintf(f, "0");
        fprintf(f, "\n};\n");
        if (m->edge_flags) {
            fprintf(f, "static const uint8_t o%u_edges[%u] = {", i, m->ntris ? m->ntris : 1);
            for (uint32_t k = 0; k < m->ntris; k++)
                fprintf(f, "%s%u,", k % 32 == 0 ? "\n    " : " ", m->edge_flags[k]);
            if (!m->ntris) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        if (m->colors) {
            /* `colors vertex`: R, G, B per vertex */
            fprintf(f, "static const uint8_t o%u_col[%u] = {", i, m->nverts ? 3 * m->nverts : 1);
            for (uint32_t k = 0; k < 3 * m->nverts; k++)
                fprintf(f, "%s%u,", k % 24 == 0 ? "\n    " : " ", m->colors[k]);
            if (!m->nverts) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        if (m->texcoords) {
            /* s, t per vertex, Q16.16 */
            fprintf(f, "static const fxr_q16 o%u_tc[%u] = {", i, m->nverts ? 2 * m->nverts : 1);
            for (uint32_t k = 0; k < 2 * m->nverts; k++)
                fprintf(f, "%s%d,", k % 12 == 0 ? "\n    " : " ", m->texcoords[k]);
            if (!m->nverts) fprintf(f, "0");
            fprintf(f, "\n};\n");
        }
        fprintf(f, "static const fxr_mesh o%u_mesh = {\n", i);
        if (m->positions) fprintf(f, "    .positions = o%u_pos,\n", i);
        if (m->normals) fprintf(f, "    .normals = o%u_nrm,\n", i);
        fprintf(f, "    .indices = o%u_idx,\n", i);
        if (m->face_normals) fprintf(f, "    .face_normals = o%u_fnrm,\n", i);
        if (m->edge_flags) fprintf(f, "    .edge_flags = o%u_edges,\n", i);
        fprintf(f, "    .nverts = %u, .ntris = %u,\n", m->nverts, m->ntris);
        if (m->colors) fprintf(f, "    .colors = o%u_col,\n", i);
        if (m->texcoords) fprintf(f, "    .texcoords = o%u_tc,\n", i);
        if (m->positions16)
            fprintf(f, "    .positions16 = o%u_pos16, .pos_offset = {%d, %d, %d}, .pos_exp = {%d, %d, %d},\n", i,
                    m->pos_offset.x, m->pos_offset.y, m->pos_offset.z, m->pos_exp[0], m->pos_exp[1], m->pos_exp[2]);
        if (m->normals16) fprintf(f, "    .normals16 = o%u_nrm16,\n", i);
        if (m->face_normals16) fprintf(f, "    .face_normals16 = o%u_fnrm16,\n", i);
        fprintf(f, "};\n");
        const fxr_material *mt = &b.materials[i];
        /* no specular colour: no power table in flash (the bridge leaves
           the pointer NULL too, so both render the same) */
        if (mt->shininess) {
            snprintf(nm, sizeof nm, "o%u_pow", i);
            write_pow(f, nm, mt->shininess);
        }
        fprintf(f, "static const fxr_material o%u_mat = { ", i);
        write_rgb14(f, &mt->ambient); fprintf(f, ", ");
        write_rgb14(f, &mt->diffuse); fprintf(f, ", ");
        write_rgb14(f, &mt->specular);
        if (mt->shininess) fprintf(f, ", &o%u_pow, %u };\n\n", i, mt->model);
        else fprintf(f, ", NULL, %u };\n\n", mt->model);
    }
    const fxr_lighting *L = &b.lighting;
    for (int i = 0; i < L->nlights; i++)
        if (L->light[i].spot_exp) {
            snprintf(nm, sizeof nm, "l%d_spot", i);
            write_pow(f, nm, L->light[i].spot_exp);
        }
    fprintf(f, "static const fxr_lighting lighting = {\n    {\n");
    for (int i = 0; i < L->nlights; i++) {
        const fxr_light *l = &L->light[i];
        fprintf(f, "        { %u, {%d, %d, %d}, {%d, %d, %d}, {%d, %d, %d}, %d, ", l->type,
                l->position.x, l->position.y, l->position.z, l->to_light.x, l->to_light.y, l->to_light.z,
                l->spot_dir.x, l->spot_dir.y, l->spot_dir.z, l->spot_cos_cutoff);
        if (l->spot_exp) fprintf(f, "&l%d_spot, ", i); else fprintf(f, "NULL, ");
        write_rgb14(f, &l->color); fprintf(f, ", ");
        write_rgb14(f, &l->ambient);
        fprintf(f, ", %d, %d, %d },\n", l->kc, l->kl, l->kq);
    }
    if (!L->nlights) fprintf(f, "        { 0 }\n");
    fprintf(f, "    },\n    %d, ", L->nlights);
    write_rgb14(f, &L->global_ambient);
    fprintf(f, "\n};\n\nstatic const fxr_object objects[%u] = {\n", s->nobjects ? s->nobjects : 1);
    for (uint32_t i = 0; i < s->nobjects; i++) {
        const fxr_object *o = &s->objects[i];
        fprintf(f, "    { &o%u_mesh, &o%u_mat, ", i, i);
        write_mat4(f, &o->model);
        /* fxr_object's fields in order: ..., offset_factor, offset_units, colors, texture, tex_env */
        fprintf(f, ", %u, %u, %d, %d, %u, ", o->shading, o->mode, o->offset_factor, o->offset_units, o->colors);
        if (o->texture) fprintf(f, "&tex%d, %u },\n", (int)(o->texture - b.textures), o->tex_env);
        else fprintf(f, "NULL, 0 },\n");
    }
    if (!s->nobjects) fprintf(f, "    { 0 }\n");
    fprintf(f, "};\n\nconst fxr_scene fxr_scene_%s = {\n    %d, %d, {%u, %u, %u},\n    ", name, s->width, s->height,
            s->clear_rgb[0], s->clear_rgb[1], s->clear_rgb[2]);
    write_mat4(f, &s->view);
    fprintf(f, ",\n    { ");
    write_mat4(f, &s->proj.m);
    fprintf(f, ", %d, %d, %d, INT64_C(%lld), INT64_C(%lld) },\n", s->proj.n, s->proj.f, s->proj.ortho ? 1 : 0,
            (long long)s->proj.za, (long long)s->proj.zb);
    fprintf(f, "    %u, %u, %u, &lighting, objects, %u\n};\n", s->depth_test, s->depth_func, s->cull, s->nobjects);
    fprintf(f, "const uint32_t fxr_scene_%s_max_verts = %u;\nconst uint32_t fxr_scene_%s_sum_verts = %u;\n",
            name, b.max_verts, name, b.sum_verts);
    usage u;
    scan(&u, &b, &hs);
    int bad = ferror(f) | write_config(h, name, &u, path);
    bad |= fclose(f) != 0;
    bad |= fclose(h) != 0;
    if (bad || rename(tmpc, cpath) != 0 || rename(tmph, hpath) != 0) {
        fprintf(stderr, "fxr-bake: writing %s: %s\n", cpath, strerror(errno));
        remove(tmpc); remove(tmph);
        fxr_bridge_free(&b); fxr_host_scene_free(&hs);
        return 1;
    }
    fxr_bridge_free(&b);
    fxr_host_scene_free(&hs);
    return 0;
}
