/* The pruning options fxr-bake sets (FXR_ENABLE_CLIP, FXR_ENABLE_FAST_PATH,
   FXR_ENABLE_GENERAL_PATH, FXR_ENABLE_OFFSET, FXR_DEPTH_FUNCS,
   FXR_SIMILARITY_ONLY, FXR_ENABLE_FACE_CROSS, FXR_ORTHO_ONLY,
   FXR_RENDER_MODES): for each, a scene that needs what the option leaves
   out.  With the option at its default the scene renders and
   fxr_stats.paths reports the path it took (what fxr-bake's proofs read);
   with the option pruning it (the option matrix) fxr_render returns
   FXR_ERR_FORMAT (FXR_ERR_SCRATCH for a memory mode) - never a different
   picture.  That the pruned builds render the same pixels as the full core
   where the scene does not need it is make test-bake's check. */
#include "check.h"
#include "fxr/render.h"
#include "fxr/mesh.h"

#include <stdlib.h>
#include <string.h>

#define Q(x) ((int32_t)((x) * 65536.0))
#define Q14(x) ((int16_t)((x) * 16384.0))

typedef struct {
    fxr_vec3 pos[1200];
    fxr_vec3q14 nrm[1200];
    fxr_index idx[3 * 2400];
    fxr_mesh mesh;
    fxr_material mat;
    fxr_lighting L;
    fxr_object obj;
    fxr_scene scene;
} pscene;

/* One Gouraud sphere of radius 1 at the origin (or a flat unit quad), seen
   from z = 4, 160x120, one directional light, no specular; within what
   this build has: a depth function it keeps (LESS, else LEQUAL), an
   orthographic camera where FXR_ORTHO_ONLY. */
static void build(pscene *p, int shape)
{
    memset(p, 0, sizeof *p);
    uint32_t nv, nt;
    bool hn = false;
    uint32_t a = shape == FXR_SHAPE_SPHERE ? 24 : 1, b = shape == FXR_SHAPE_SPHERE ? 12 : 1;
    FXR_CHECK_EQ_INT("shape size", fxr_shape_size(shape, a, b, &nv, &nt), FXR_OK);
    FXR_CHECK_EQ_INT("shape build", fxr_shape_build(shape, a, b, p->pos, p->nrm, 1200, p->idx, 2400, &hn), FXR_OK);
    p->mesh.positions = p->pos; p->mesh.normals = hn ? p->nrm : NULL; p->mesh.indices = p->idx;
    p->mesh.nverts = nv; p->mesh.ntris = nt;
    p->mat.ambient.r = p->mat.diffuse.r = Q14(0.8);
    p->mat.ambient.g = p->mat.diffuse.g = Q14(0.4);
    p->mat.ambient.b = p->mat.diffuse.b = Q14(0.2);
    fxr_vec3 eye = { 0, 0, Q(4) }, tgt = { 0, 0, 0 }, up = { 0, Q(1), 0 };
    fxr_mat4_look_at(&p->scene.view, &eye, &tgt, &up);
    if (FXR_ORTHO_ONLY)
        fxr_projection_ortho(&p->scene.proj, Q(-2), Q(2), Q(-1.5), Q(1.5), Q(0.5), Q(50));
    else
        fxr_projection_perspective(&p->scene.proj, fxr_angle_from_deg(Q(60)), Q(160.0 / 120.0), Q(0.5), Q(50));
    fxr_light wl;
    memset(&wl, 0, sizeof wl);
    wl.type = FXR_LIGHT_DIRECTIONAL;
    wl.to_light.x = Q14(0.4); wl.to_light.y = Q14(0.7); wl.to_light.z = Q14(0.59);
    wl.color.r = wl.color.g = wl.color.b = Q14(0.8);
    wl.kc = FXR_Q16_ONE;
    fxr_light_to_eye(&p->L.light[0], &wl, &p->scene.view);
    p->L.nlights = 1;
    p->obj.mesh = &p->mesh; p->obj.material = &p->mat;
    p->obj.shading = hn ? FXR_SHADING_GOURAUD : FXR_SHADING_FLAT;
    fxr_mat4_identity(&p->obj.model);
    p->scene.width = 160; p->scene.height = 120;
    p->scene.depth_test = 1; p->scene.depth_func = ((FXR_DEPTH_FUNCS) & 1) ? FXR_DEPTH_LESS : FXR_DEPTH_LEQUAL;
    p->scene.cull = FXR_CULL_BACK;
    p->scene.lighting = &p->L;
    p->scene.objects = &p->obj; p->scene.nobjects = 1;
}

/* Renders into one full-frame band; scratch: -1 as much as the fastest mode takes. */
static int render(const fxr_scene *sc, long scratch, fxr_stats *st)
{
    static uint16_t color[160 * 120], depth[160 * 120];
    uint32_t sb = scratch < 0 ? fxr_render_scratch_bytes(sc, 120) : (uint32_t)scratch;
    void *mem = malloc(sb ? sb : 1);
    fxr_target t;
    memset(&t, 0, sizeof t);
    t.band.color = color; t.band.depth = depth; t.band.width = 160; t.band.height = 120;
    t.band.stride = 320; t.band.format = FXR_FMT_RGB565;
    t.scratch = mem; t.scratch_bytes = sb;
    memset(st, 0, sizeof *st);
    int r = fxr_render(sc, &t, st);
    free(mem);
    return r;
}

/* want: the result with the option pruning (pruned != 0), FXR_OK otherwise;
   bit: the fxr_stats.paths bit the full build must report (0: none) */
static void expect(const char *what, const fxr_scene *sc, long scratch, int pruned, int want, uint32_t bit)
{
    fxr_stats st;
    int r = render(sc, scratch, &st);
    if (pruned) {
        FXR_CHECK_EQ_INT(what, r, want);
    } else {
        FXR_CHECK_EQ_INT(what, r, FXR_OK);
        if (bit)
            FXR_CHECK(what, (st.paths & bit) != 0);
    }
}

static pscene ps;

/* The test sphere has triangles for both rasterizer paths: a build with
   one of them out refuses it (pruning_triangle_paths checks that). */
#define NEEDS_BOTH_PATHS()                                                                  \
    do {                                                                                    \
        if (!FXR_ENABLE_FAST_PATH || !FXR_ENABLE_GENERAL_PATH)                              \
            FXR_SKIP("a triangle path compiled out: the test sphere needs both (pruning_triangle_paths)"); \
    } while (0)

FXR_TEST(pruning_clipper)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    /* the eye inside the sphere's bounds: vertices behind the eye */
    fxr_mat4_translate(&ps.obj.model, 0, 0, Q(3.6));
    ps.scene.cull = FXR_CULL_OFF;
    expect("a sphere around the eye needs the clipper (FXR_ENABLE_CLIP)", &ps.scene, -1, !FXR_ENABLE_CLIP,
           FXR_ERR_FORMAT, FXR_PATH_NOPROJ);
    /* inside the view volume: no clipper in any build */
    fxr_mat4_identity(&ps.obj.model);
    expect("a sphere inside the view volume", &ps.scene, -1, 0, FXR_OK, 0);
}

FXR_TEST(pruning_triangle_paths)
{
    build(&ps, FXR_SHAPE_QUAD);
    /* a quad filling the frame: larger than the fast path takes */
    fxr_mat4_scale(&ps.obj.model, Q(3), Q(3), Q(3));
    expect("a frame-filling quad needs the general path (FXR_ENABLE_GENERAL_PATH)", &ps.scene, -1,
           !FXR_ENABLE_GENERAL_PATH, FXR_ERR_FORMAT, FXR_PATH_GENERAL);
    /* small triangles: the fast path takes them; without it the general
       path could give other pixels, so such a frame is refused */
    if (!FXR_ENABLE_GENERAL_PATH)
        return;        /* the sphere also has triangles the fast path declines */
    build(&ps, FXR_SHAPE_SPHERE);
    expect("small triangles need the fast path (FXR_ENABLE_FAST_PATH)", &ps.scene, -1, !FXR_ENABLE_FAST_PATH,
           FXR_ERR_FORMAT, FXR_PATH_SMALL);
}

FXR_TEST(pruning_offset)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    ps.obj.offset_factor = Q(1); ps.obj.offset_units = Q(1);
    expect("an object with a polygon offset (FXR_ENABLE_OFFSET)", &ps.scene, -1, !FXR_ENABLE_OFFSET, FXR_ERR_FORMAT, 0);
}

FXR_TEST(pruning_depth_funcs)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    if (!FXR_ENABLE_DEPTH)
        FXR_SKIP("FXR_ENABLE_DEPTH 0: no depth function at all");
    ps.scene.depth_func = FXR_DEPTH_LESS;
    expect("depth function LESS (FXR_DEPTH_FUNCS bit 0)", &ps.scene, -1, !((FXR_DEPTH_FUNCS) & 1), FXR_ERR_FORMAT, 0);
    ps.scene.depth_func = FXR_DEPTH_LEQUAL;
    expect("depth function LEQUAL (FXR_DEPTH_FUNCS bit 1)", &ps.scene, -1, !((FXR_DEPTH_FUNCS) & 2), FXR_ERR_FORMAT, 0);
}

FXR_TEST(pruning_similarity)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    fxr_mat4_scale(&ps.obj.model, Q(1), Q(0.5), Q(1));
    expect("a non-uniform scale needs the general normal matrix (FXR_SIMILARITY_ONLY)", &ps.scene, -1,
           FXR_SIMILARITY_ONLY, FXR_ERR_FORMAT, FXR_PATH_RENORM);
    fxr_mat4_scale(&ps.obj.model, Q(0.5), Q(0.5), Q(0.5));
    expect("a uniform scale is a similarity", &ps.scene, -1, 0, FXR_OK, 0);
}

FXR_TEST(pruning_face_cross)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    ps.obj.shading = FXR_SHADING_FLAT;
    if (!FXR_ENABLE_FLAT)
        FXR_SKIP("FXR_ENABLE_FLAT 0");
    expect("flat shading without face normals (FXR_ENABLE_FACE_CROSS)", &ps.scene, -1, !FXR_ENABLE_FACE_CROSS,
           FXR_ERR_FORMAT, FXR_PATH_FACE_CROSS);
}

FXR_TEST(pruning_ortho_only)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    fxr_projection_perspective(&ps.scene.proj, fxr_angle_from_deg(Q(60)), Q(160.0 / 120.0), Q(0.5), Q(50));
    expect("a perspective camera (FXR_ORTHO_ONLY)", &ps.scene, -1, FXR_ORTHO_ONLY, FXR_ERR_FORMAT, 0);
    fxr_projection_ortho(&ps.scene.proj, Q(-2), Q(2), Q(-1.5), Q(1.5), Q(0.5), Q(50));
    expect("an orthographic camera", &ps.scene, -1, 0, FXR_OK, 0);
}

FXR_TEST(pruning_render_modes)
{
    NEEDS_BOTH_PATHS();
    build(&ps, FXR_SHAPE_SPHERE);
    /* no scratch: only the vertex-cache mode fits */
    expect("no scratch needs the cache mode (FXR_RENDER_MODES bit FXR_RENDER_CACHE)", &ps.scene, 0,
           !((FXR_RENDER_MODES) & FXR_RENDER_CACHE), FXR_ERR_SCRATCH, FXR_PATH_CACHE);
    /* the full scratch: the fastest mode compiled in */
    expect("the full scratch renders in a compiled-in mode", &ps.scene, -1, 0, FXR_OK, 0);
}
