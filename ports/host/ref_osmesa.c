/* OSMesa reference renderer (llvmpipe pinned).  GL gets the scene's own
 * float parameters: it does its own transforms, clipping, rasterization,
 * depth test and lighting; nothing computed by the core goes in.
 *
 * Lighting mapping (docs/host-port.md):
 *   Blinn + flat/Gouraud        fixed-function GL lighting, LOCAL_VIEWER TRUE
 *   Phong (r.v) model, or       GLSL 1.20 program reading the same GL light /
 *   per-pixel (shading phong)   material state, per vertex or per fragment
 *   flat                        GL_FLAT, and the face normal fed at all three
 *                               vertices of each triangle (GL's flat colour is
 *                               the provoking = last vertex's; the core's flat
 *                               uses the face normal)
 * Textures (docs/textures.md): the host's texels (already in the core's
 * format) go to glTexImage2D in that format (RGB565 as
 * GL_UNSIGNED_SHORT_5_6_5, so GL makes its own 5/6-bit conversion; palette
 * images expanded to RGB8), GL filters them (GL_NEAREST / GL_LINEAR, with
 * `mipmap` GL_*_MIPMAP_NEAREST over levels GL builds itself with
 * glGenerateMipmap), wraps them (GL_REPEAT / GL_CLAMP_TO_EDGE) and combines
 * them with the lit colour (glTexEnvi GL_MODULATE / GL_REPLACE; the GLSL
 * programs do the same with texture2D); `texscale` is GL's texture matrix.
 * Facts this relies on (Mesa 22.3, Debian 12): -lOSMesa alone exports the
 * gl* entry points; glReadPixels rows are bottom-up; the buffer is complete
 * only after glFinish; an unknown GALLIUM_DRIVER crashes inside
 * OSMesaCreateContextExt, so the name is checked first; asking for depth 16
 * with stencil > 0 silently gives 24+8, so stencil is 0 and the bits we got
 * are verified.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES 1
#include "ref.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/* ---- matrices (column-major, as GL) in double ------------------------ */

static void perspective(double m[16], double fovy_deg, double aspect, double n, double f)
{
    /* gluPerspective */
    double t = 1.0 / tan(fovy_deg * M_PI / 360.0);
    memset(m, 0, 16 * sizeof *m);
    m[0] = t / aspect;
    m[5] = t;
    m[10] = (f + n) / (n - f);
    m[11] = -1.0;
    m[14] = 2.0 * f * n / (n - f);
}

static void ortho(double m[16], double l, double r, double b, double t, double n, double f)
{
    /* glOrtho */
    memset(m, 0, 16 * sizeof *m);
    m[0] = 2.0 / (r - l);
    m[5] = 2.0 / (t - b);
    m[10] = -2.0 / (f - n);
    m[12] = -(r + l) / (r - l);
    m[13] = -(t + b) / (t - b);
    m[14] = -(f + n) / (f - n);
    m[15] = 1.0;
}

static void normalize3(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0)
        for (int i = 0; i < 3; i++)
            v[i] /= l;
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void look_at(double m[16], const double eye[3], const double target[3], const double up[3])
{
    /* gluLookAt: rows s, u, -f; then translate by -eye */
    double f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]}, s[3], u[3];
    normalize3(f);
    cross3(f, up, s);
    normalize3(s);
    cross3(s, f, u);
    memset(m, 0, 16 * sizeof *m);
    for (int i = 0; i < 3; i++) {
        m[i * 4 + 0] = s[i];
        m[i * 4 + 1] = u[i];
        m[i * 4 + 2] = -f[i];
    }
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
    m[15] = 1.0;
}

/* ---- GLSL program for the Phong (r.v) model and per-pixel shading ---- */

/* The fixed-function equation (GL 2.1, 2.14.1) with the specular term
   chosen by `phong_model`; reads the same GL light/material state the
   fixed-function path uses, so both paths are set up identically. */
static const char *glsl_light =
    "uniform int nlights;\n"
    "uniform int phong_model;\n"
    "uniform int color_material;\n"
    "vec4 fxr_light(vec3 P, vec3 N, vec3 col) {\n"
    "  bool cm = color_material != 0;\n"
    "  vec3 c = cm ? gl_FrontMaterial.emission.rgb + gl_LightModel.ambient.rgb * col\n"
    "              : gl_FrontLightModelProduct.sceneColor.rgb;\n"
    "  vec3 V = normalize(-P);\n"
    "  for (int i = 0; i < 8; i++) {\n"
    "    if (i >= nlights) break;\n"
    "    vec3 L; float att = 1.0;\n"
    "    if (gl_LightSource[i].position.w == 0.0) {\n"
    "      L = normalize(gl_LightSource[i].position.xyz);\n"
    "    } else {\n"
    "      vec3 d = gl_LightSource[i].position.xyz - P;\n"
    "      float dist = length(d);\n"
    "      L = d / dist;\n"
    "      att = 1.0 / (gl_LightSource[i].constantAttenuation + gl_LightSource[i].linearAttenuation * dist\n"
    "                   + gl_LightSource[i].quadraticAttenuation * dist * dist);\n"
    "      if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "        float sd = dot(-L, normalize(gl_LightSource[i].spotDirection));\n"
    "        float e = gl_LightSource[i].spotExponent;\n"
    "        att *= sd < gl_LightSource[i].spotCosCutoff ? 0.0 : (e == 0.0 ? 1.0 : pow(max(sd, 0.0), e));\n"
    "      }\n"
    "    }\n"
    "    float ndl = dot(N, L);\n"
    "    vec3 la = cm ? gl_LightSource[i].ambient.rgb * col : gl_FrontLightProduct[i].ambient.rgb;\n"
    "    vec3 ld = cm ? gl_LightSource[i].diffuse.rgb * col : gl_FrontLightProduct[i].diffuse.rgb;\n"
    "    vec3 t = la + max(ndl, 0.0) * ld;\n"
    "    if (ndl > 0.0) {\n"
    "      float s = phong_model != 0 ? max(dot(reflect(-L, N), V), 0.0) : max(dot(N, normalize(L + V)), 0.0);\n"
    "      float sh = gl_FrontMaterial.shininess;\n"
    "      t += (sh == 0.0 ? 1.0 : pow(s, sh)) * gl_FrontLightProduct[i].specular.rgb;\n"
    "    }\n"
    "    c += att * t;\n"
    "  }\n"
    "  return vec4(clamp(c, 0.0, 1.0), gl_FrontMaterial.diffuse.a);\n"
    "}\n";

static const char *vs_vertex =
    "void main() {\n"
    "  vec4 pe = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vec3 n = normalize(gl_NormalMatrix * gl_Normal);\n"
    "  gl_FrontColor = fxr_light(pe.xyz / pe.w, n, gl_Color.rgb);\n"
    "  gl_BackColor = gl_FrontColor;\n"
    "  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
/* tex_env: 0 untextured, 1 GL_MODULATE, 2 GL_REPLACE (as glTexEnvi) */
static const char *glsl_tex =
    "uniform int tex_env;\n"
    "uniform sampler2D tex;\n"
    "vec4 fxr_tex(vec4 c) {\n"
    "  if (tex_env == 0) return c;\n"
    "  vec4 t = texture2D(tex, gl_TexCoord[0].st);\n"
    "  return tex_env == 1 ? vec4(c.rgb * t.rgb, c.a) : vec4(t.rgb, c.a);\n"
    "}\n";
static const char *fs_vertex =
    "void main() { gl_FragColor = fxr_tex(gl_Color); }\n";
static const char *vs_pixel =
    "varying vec3 vpos;\n"
    "varying vec3 vnorm;\n"
    "varying vec3 vcol;\n"
    "void main() {\n"
    "  vec4 pe = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vpos = pe.xyz / pe.w;\n"
    "  vnorm = gl_NormalMatrix * gl_Normal;\n"
    "  vcol = gl_Color.rgb;\n"
    "  gl_TexCoord[0] = gl_TextureMatrix[0] * gl_MultiTexCoord0;\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char *fs_pixel =
    "varying vec3 vpos;\n"
    "varying vec3 vnorm;\n"
    "varying vec3 vcol;\n"
    "void main() { gl_FragColor = fxr_tex(fxr_light(vpos, normalize(vnorm), vcol)); }\n";

static GLuint compile(GLenum type, const char *body, int with_light, char *err, size_t errlen)
{
    const char *src[4] = {"#version 120\n", with_light ? glsl_light : "", type == GL_FRAGMENT_SHADER ? glsl_tex : "", body};
    GLuint sh = glCreateShader(type);
    glShaderSource(sh, 4, src, NULL);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        glGetShaderInfoLog(sh, sizeof log, NULL, log);
        snprintf(err, errlen, "GLSL compile failed: %s", log);
        glDeleteShader(sh);
        return 0;
    }
    return sh;
}

static GLuint program(const char *vs, const char *fs, int fs_light, char *err, size_t errlen)
{
    GLuint v = compile(GL_VERTEX_SHADER, vs, 1, err, errlen);
    if (!v)
        return 0;
    GLuint f = compile(GL_FRAGMENT_SHADER, fs, fs_light, err, errlen);
    if (!f) {
        glDeleteShader(v);
        return 0;
    }
    GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[512] = "";
        glGetProgramInfoLog(p, sizeof log, NULL, log);
        snprintf(err, errlen, "GLSL link failed: %s", log);
        glDeleteProgram(p);
        return 0;
    }
    return p;
}

/* ---- geometry -------------------------------------------------------- */

/* Polygon normal: cross of the first two edges (normals face) or Newell's
   sum over all edges (normals newell, and the fallback for a degenerate
   first corner).  Unnormalized; GL_NORMALIZE normalizes after transform. */
static void face_normal(const fxr_host_mesh *m, uint32_t f, int newell, double n[3])
{
    uint32_t s0 = m->face_start[f], cnt = m->face_start[f + 1] - s0;
    const uint32_t *ix = m->face_idx + s0;
    n[0] = n[1] = n[2] = 0;
    if (!newell && cnt >= 3) {
        const double *a = m->pos[ix[0]], *b = m->pos[ix[1]], *c = m->pos[ix[2]];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        cross3(e1, e2, n);
        if (n[0] != 0 || n[1] != 0 || n[2] != 0)
            return;
    }
    for (uint32_t k = 0; k < cnt; k++) {
        const double *a = m->pos[ix[k]], *b = m->pos[ix[(k + 1) % cnt]];
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
}

/* Vertex normals when the mesh has none: the sum of the unit normals of the
   polygons at each vertex (Newell's normal, so the result does not depend
   on how a polygon is cut into triangles; a degenerate polygon adds
   nothing), normalized.  The definition of docs/scene-format.md, computed
   here on its own. */
static double (*vertex_normals(const fxr_host_mesh *m))[3]
{
    double (*vn)[3] = calloc(m->nverts ? m->nverts : 1, sizeof *vn);
    if (!vn)
        return NULL;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t s0 = m->face_start[f], cnt = m->face_start[f + 1] - s0;
        double n[3];
        face_normal(m, f, 1, n);
        normalize3(n);
        for (uint32_t k = 0; k < cnt; k++)
            for (int d = 0; d < 3; d++)
                vn[m->face_idx[s0 + k]][d] += n[d];
    }
    for (uint32_t v = 0; v < m->nverts; v++)
        normalize3(vn[v]);
    return vn;
}

/* One object's triangles as unshared vertex arrays (3 vertices each), built
   once before the timed frames, drawn with glDrawArrays. */
typedef struct {
    GLfloat *pos, *nrm;          /* 3 per vertex */
    GLubyte *col;                /* 3 per vertex, or NULL (colors material) */
    GLfloat *tc;                 /* 2 per vertex, or NULL (untextured) */
    GLboolean *edge;             /* 1 per vertex: the edge from it is a polygon edge */
    GLsizei n, cap;              /* vertices, room */
} tri_arrays;

/* A polygon corner as GLU's tessellator sees it (also the new vertices its
   combine callback makes). */
typedef struct tess_vert {
    GLdouble xyz[3];
    double n[3];
    double col[3];
    double uv[2];
    struct tess_vert *next;      /* combine pool */
} tess_vert;

typedef struct {
    tri_arrays *t;
    GLboolean edge;              /* GLU's current edge flag */
    int failed;                  /* GLU error or out of memory */
    GLenum glu_error;
    tess_vert *pool;             /* vertices made by the combine callback */
} tess_ctx;

static int put(tri_arrays *t, const double *p, const double *n, const double *col, const double *uv, int boundary)
{
    if (t->n == t->cap) {
        if (t->cap > 0x3fffffff)
            return -1;
        GLsizei cap = t->cap ? 2 * t->cap : 64;
        GLfloat *np = realloc(t->pos, (size_t)cap * 3 * sizeof *np);
        if (np) t->pos = np;
        GLfloat *nn = np ? realloc(t->nrm, (size_t)cap * 3 * sizeof *nn) : NULL;
        if (nn) t->nrm = nn;
        GLboolean *ne = nn ? realloc(t->edge, (size_t)cap * sizeof *ne) : NULL;
        if (ne) t->edge = ne;
        GLubyte *nc = ne && t->col ? realloc(t->col, (size_t)cap * 3) : NULL;
        if (nc) t->col = nc;
        GLfloat *nt = ne && t->tc ? realloc(t->tc, (size_t)cap * 2 * sizeof *nt) : NULL;
        if (nt) t->tc = nt;
        if (!np || !nn || !ne || (t->col && !nc) || (t->tc && !nt))
            return -1;
        t->cap = cap;
    }
    GLsizei k = t->n++;
    for (int c = 0; c < 3; c++) {
        t->pos[3 * k + c] = (GLfloat)p[c];
        t->nrm[3 * k + c] = (GLfloat)n[c];
        if (t->col)
            t->col[3 * k + c] = (GLubyte)floor(col[c] + 0.5);
    }
    if (t->tc) {
        t->tc[2 * k] = (GLfloat)uv[0];
        t->tc[2 * k + 1] = (GLfloat)uv[1];
    }
    t->edge[k] = boundary ? GL_TRUE : GL_FALSE;
    return 0;
}

static void GLAPIENTRY tess_edge(GLboolean flag, void *user) { ((tess_ctx *)user)->edge = flag; }
static void GLAPIENTRY tess_begin(GLenum type, void *user)
{
    /* with an edge-flag callback GLU emits independent triangles only */
    if (type != GL_TRIANGLES)
        ((tess_ctx *)user)->failed = 1;
}
static void GLAPIENTRY tess_vertex(void *vd, void *user)
{
    tess_ctx *c = user;
    const tess_vert *v = vd;
    if (put(c->t, v->xyz, v->n, v->col, v->uv, c->edge))
        c->failed = 1;
}
static void GLAPIENTRY tess_combine(GLdouble xyz[3], void *vd[4], GLfloat w[4], void **out, void *user)
{
    tess_ctx *c = user;
    tess_vert *v = calloc(1, sizeof *v);
    if (!v) {
        c->failed = 1;
        *out = NULL;
        return;
    }
    for (int a = 0; a < 3; a++)
        v->xyz[a] = xyz[a];
    for (int i = 0; i < 4; i++) {
        const tess_vert *s = vd[i];
        if (!s)
            continue;
        for (int a = 0; a < 3; a++) {
            v->n[a] += w[i] * s->n[a];
            v->col[a] += w[i] * s->col[a];
        }
        v->uv[0] += w[i] * s->uv[0];
        v->uv[1] += w[i] * s->uv[1];
    }
    v->next = c->pool;
    c->pool = v;
    *out = v;
}
static void GLAPIENTRY tess_error(GLenum e, void *user)
{
    tess_ctx *c = user;
    c->failed = 1;
    c->glu_error = e;
}

/* Strictly convex in the sense of docs/scene-format.md: every corner turns
   the same way as the polygon's Newell normal, none is collinear.  Own
   code, in double, on the scene's coordinates. */
static int convex(const fxr_host_mesh *m, uint32_t f)
{
    uint32_t s0 = m->face_start[f], cnt = m->face_start[f + 1] - s0;
    const uint32_t *ix = m->face_idx + s0;
    double n[3];
    face_normal(m, f, 1, n);
    for (uint32_t k = 0; k < cnt; k++) {
        const double *a = m->pos[ix[(k + cnt - 1) % cnt]], *b = m->pos[ix[k]], *c = m->pos[ix[(k + 1) % cnt]];
        double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]}, x[3];
        cross3(e1, e2, x);
        if (!(x[0] * n[0] + x[1] * n[1] + x[2] * n[2] > 0))
            return 0;
    }
    return 1;
}

/* Triangulates on its own, independently of the core, following the
   contract of docs/scene-format.md: triangles as they are; strictly convex
   polygons as the fan (v0, v1, v2), (v2, v3, v0), (v3, v4, v0), ... (a quad (a,b,c),
   (c,d,a)), which fixes how Gouraud colours are interpolated; the others
   (concave, or with a collinear corner) by GLU's tessellator (gluTess*, odd winding rule, GLU's own plane: a
   triangulation of the same region, made by a well-known tool, so a wrong
   one in the core shows as coverage), which keeps the polygon's winding.
   Edge flags mark the polygon's outline edges (for GLU, its edge-flag
   callback), so line/point modes draw the polygon outline (as GL_POLYGON
   would), not the inner diagonals.
   Normals: the face normal at every vertex of the polygon's triangles
   (normals face/newell, and always for flat shading), else vn.
   Colours (colors vertex only): each vertex's own; with flat shading the
   colour of the polygon's last vertex at all of its vertices (GL_FLAT then
   takes it from whichever vertex GLU made the provoking one).
   Returns 0, or -1 with a message in err. */
static int build_arrays(tri_arrays *t, const fxr_host_object *o, double (*vn)[3], char *err, size_t errlen)
{
    const fxr_host_mesh *m = &o->mesh;
    int per_face = o->normals != HS_NORMALS_VERTEX;
    int colors = o->colors == HS_COLORS_VERTEX && m->color;
    int flat = o->shading == HS_SHADE_FLAT;
    int textured = o->texture >= 0 && (m->uv || m->corner_uv);
    memset(t, 0, sizeof *t);
    t->col = colors ? malloc(1) : NULL;    /* grown by put() */
    t->tc = textured ? malloc(1) : NULL;
    if ((colors && !t->col) || (textured && !t->tc)) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    GLUtesselator *tess = gluNewTess();
    if (!tess) {
        snprintf(err, errlen, "gluNewTess failed");
        return -1;
    }
    tess_ctx c;
    memset(&c, 0, sizeof c);
    c.t = t;
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)tess_begin);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)tess_edge);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)tess_vertex);
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)tess_combine);
    gluTessCallback(tess, GLU_TESS_ERROR_DATA, (_GLUfuncptr)tess_error);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessNormal(tess, 0, 0, 0);     /* GLU finds the plane itself */
    tess_vert *tv = NULL;
    uint32_t tv_cap = 0;
    int rc = 0;
    for (uint32_t f = 0; f < m->nfaces && !rc; f++) {
        uint32_t s0 = m->face_start[f], cnt = m->face_start[f + 1] - s0;
        const uint32_t *ix = m->face_idx + s0;
        if (cnt < 3)
            continue;
        if (cnt > tv_cap) {
            tess_vert *n = realloc(tv, cnt * sizeof *tv);
            if (!n) {
                snprintf(err, errlen, "out of memory");
                rc = -1;
                break;
            }
            tv = n;
            tv_cap = cnt;
        }
        double fn[3];
        if (per_face)
            face_normal(m, f, o->normals == HS_NORMALS_NEWELL, fn);
        for (uint32_t k = 0; k < cnt; k++) {
            uint32_t v = ix[k];
            tess_vert *q = &tv[k];
            memset(q, 0, sizeof *q);
            for (int a = 0; a < 3; a++) {
                q->xyz[a] = m->pos[v][a];
                q->n[a] = per_face ? fn[a] : vn[v][a];
                if (colors)
                    q->col[a] = m->color[flat ? ix[cnt - 1] : v][a];
            }
            if (textured) {
                const double *uv = m->corner_uv ? m->corner_uv[s0 + k] : m->uv[v];
                q->uv[0] = uv[0];
                q->uv[1] = uv[1];
            }
        }
        if (cnt == 3 || convex(m, f)) {
            for (uint32_t k = 0; k + 2 < cnt && !rc; k++) {
                /* corners of triangle k, and whether each one's edge to the
                   next corner is a polygon edge */
                uint32_t c3[3] = {0, 1, 2};
                if (k > 0) {
                    c3[0] = k + 1; c3[1] = k + 2; c3[2] = 0;
                }
                for (int j = 0; j < 3 && !rc; j++) {
                    uint32_t a = c3[j], b = c3[(j + 1) % 3];
                    int outline = b == (a + 1) % cnt || a == (b + 1) % cnt;
                    rc = put(t, tv[a].xyz, tv[a].n, tv[a].col, tv[a].uv, outline);
                }
            }
            if (rc)
                snprintf(err, errlen, "out of memory");
            continue;
        }
        GLsizei before = t->n;
        c.edge = GL_TRUE;
        gluTessBeginPolygon(tess, &c);
        gluTessBeginContour(tess);
        for (uint32_t k = 0; k < cnt; k++)
            gluTessVertex(tess, tv[k].xyz, &tv[k]);
        gluTessEndContour(tess);
        gluTessEndPolygon(tess);
        while (c.pool) {
            tess_vert *nx = c.pool->next;
            free(c.pool);
            c.pool = nx;
        }
        if (c.failed || (t->n - before) % 3 != 0) {
            snprintf(err, errlen, "GLU tessellator failed on face %u (%s)", f,
                     c.glu_error ? (const char *)gluErrorString(c.glu_error) : "out of memory or not triangles");
            rc = -1;
        }
    }
    gluDeleteTess(tess);
    free(tv);
    return rc;
}

static void free_arrays(tri_arrays *t)
{
    free(t->pos);
    free(t->nrm);
    free(t->col);
    free(t->tc);
    free(t->edge);
    memset(t, 0, sizeof *t);
}

static void draw_arrays(const tri_arrays *t, int edges)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, t->pos);
    glNormalPointer(GL_FLOAT, 0, t->nrm);
    if (t->col) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(3, GL_UNSIGNED_BYTE, 0, t->col);
    } else {
        glDisableClientState(GL_COLOR_ARRAY);
    }
    if (t->tc) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, t->tc);
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    /* Edge flags only matter in line/point mode; in fill mode they would
       only slow Mesa down. */
    if (edges) {
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glEdgeFlagPointer(0, t->edge);
    } else {
        glDisableClientState(GL_EDGE_FLAG_ARRAY);
    }
    glDrawArrays(GL_TRIANGLES, 0, t->n);
}

/* ---- the frame ------------------------------------------------------- */

static int force_glsl;

typedef struct {
    GLuint prog_vertex, prog_pixel;
    tri_arrays *ta;              /* per object */
    GLuint tex[FXR_HS_MAX_TEXTURES];
} gl_state;

/* The scene's textures as GL texture objects (see the top of the file). */
static int make_textures(const fxr_host_scene *s, gl_state *g, char *err, size_t errlen)
{
    if (s->ntextures == 0)
        return 0;
    glGenTextures(s->ntextures, g->tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < s->ntextures; i++) {
        const fxr_host_texture *t = &s->textures[i];
        glBindTexture(GL_TEXTURE_2D, g->tex[i]);
        if (t->mipmap) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, t->nlevels - 1);
        }
        for (int k = 0; k < t->nlevels; k++) {
            int wk = t->width >> k ? t->width >> k : 1, hk = t->height >> k ? t->height >> k : 1;
            const void *px = (const uint8_t *)t->texels + t->level_off[k];
            uint8_t *rgb = NULL;
            switch (t->format) {
            case HS_TEX_RGB565:
                glTexImage2D(GL_TEXTURE_2D, k, GL_RGB565, wk, hk, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px);
                break;
            case HS_TEX_RGB888:
                glTexImage2D(GL_TEXTURE_2D, k, GL_RGB8, wk, hk, 0, GL_RGB, GL_UNSIGNED_BYTE, px);
                break;
            case HS_TEX_XRGB8888:
                glTexImage2D(GL_TEXTURE_2D, k, GL_RGB8, wk, hk, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, px);
                break;
            case HS_TEX_L8:
                glTexImage2D(GL_TEXTURE_2D, k, GL_LUMINANCE8, wk, hk, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
                break;
            default:
                /* palette images (one level): GL has no palette textures any
                   more; the palette's colours, texel by texel */
                rgb = malloc((size_t)wk * (size_t)hk * 3u);
                if (!rgb) {
                    snprintf(err, errlen, "out of memory for texture '%s'", t->name);
                    return -1;
                }
                for (int j = 0; j < hk; j++)
                    for (int x = 0; x < wk; x++)
                        fxr_host_texel_rgb(t, x, j, rgb + 3 * ((size_t)j * (size_t)wk + (size_t)x));
                glTexImage2D(GL_TEXTURE_2D, k, GL_RGB8, wk, hk, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
                free(rgb);
                break;
            }
        }
        GLint mag = t->filter ? GL_LINEAR : GL_NEAREST;
        GLint min = t->mipmap ? (t->filter ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST) : mag;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
        GLint wrap = t->wrap ? GL_CLAMP_TO_EDGE : GL_REPEAT;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    }
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while making the textures", (unsigned)e);
        return -1;
    }
    return 0;
}

static void set_lights(const fxr_host_scene *s)
{
    GLfloat amb[4] = {(GLfloat)s->ambient[0], (GLfloat)s->ambient[1], (GLfloat)s->ambient[2], 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    for (int i = 0; i < s->nlights; i++) {
        const fxr_host_light *L = &s->lights[i];
        GLenum li = GL_LIGHT0 + (GLenum)i;
        GLfloat a[4] = {(GLfloat)L->ambient[0], (GLfloat)L->ambient[1], (GLfloat)L->ambient[2], 1};
        GLfloat c[4] = {(GLfloat)L->color[0], (GLfloat)L->color[1], (GLfloat)L->color[2], 1};
        glLightfv(li, GL_AMBIENT, a);
        glLightfv(li, GL_DIFFUSE, c);
        glLightfv(li, GL_SPECULAR, c);
        if (L->type == HS_LIGHT_DIRECTIONAL) {
            /* GL's w = 0 position points towards the light. */
            GLfloat p[4] = {(GLfloat)-L->dir[0], (GLfloat)-L->dir[1], (GLfloat)-L->dir[2], 0};
            glLightfv(li, GL_POSITION, p);
            glLightf(li, GL_SPOT_CUTOFF, 180);
        } else {
            GLfloat p[4] = {(GLfloat)L->pos[0], (GLfloat)L->pos[1], (GLfloat)L->pos[2], 1};
            glLightfv(li, GL_POSITION, p);
            glLightf(li, GL_CONSTANT_ATTENUATION, (GLfloat)L->att[0]);
            glLightf(li, GL_LINEAR_ATTENUATION, (GLfloat)L->att[1]);
            glLightf(li, GL_QUADRATIC_ATTENUATION, (GLfloat)L->att[2]);
            if (L->type == HS_LIGHT_SPOT) {
                GLfloat d[3] = {(GLfloat)L->dir[0], (GLfloat)L->dir[1], (GLfloat)L->dir[2]};
                glLightfv(li, GL_SPOT_DIRECTION, d);
                glLightf(li, GL_SPOT_CUTOFF, (GLfloat)L->cutoff_deg);
                glLightf(li, GL_SPOT_EXPONENT, (GLfloat)L->exponent);
            } else {
                glLightf(li, GL_SPOT_CUTOFF, 180);
            }
        }
        glEnable(li);
    }
}

static void draw_frame(const fxr_host_scene *s, const gl_state *g)
{
    glViewport(0, 0, s->width, s->height);
    glClearColor((GLfloat)s->clear[0], (GLfloat)s->clear[1], (GLfloat)s->clear[2], 1.0f);
    glClearDepth(1.0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (s->depth_enabled) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(s->depth_func == HS_DEPTH_LEQUAL ? GL_LEQUAL : GL_LESS);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glFrontFace(GL_CCW);
    if (s->cull == HS_CULL_OFF) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(s->cull == HS_CULL_BACK ? GL_BACK : GL_FRONT);
    }
    double pm[16], vm[16];
    if (s->ortho)
        ortho(pm, s->left, s->right, s->bottom, s->top, s->znear, s->zfar);
    else
        perspective(pm, s->fovy, (double)s->width / s->height, s->znear, s->zfar);
    look_at(vm, s->eye, s->target, s->up);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(pm);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(vm);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    set_lights(s);            /* positions/directions go through the view matrix */

    for (int i = 0; i < s->nobjects; i++) {
        const fxr_host_object *o = &s->objects[i];
        const fxr_host_material *mt = &s->materials[o->material];
        GLfloat a[4] = {(GLfloat)mt->ambient[0], (GLfloat)mt->ambient[1], (GLfloat)mt->ambient[2], 1};
        GLfloat d[4] = {(GLfloat)mt->diffuse[0], (GLfloat)mt->diffuse[1], (GLfloat)mt->diffuse[2], 1};
        GLfloat sp[4] = {(GLfloat)mt->specular[0], (GLfloat)mt->specular[1], (GLfloat)mt->specular[2], 1};
        GLfloat e[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, a);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, d);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, sp);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, (GLfloat)mt->shininess);
        int vcol = o->colors == HS_COLORS_VERTEX;
        if (vcol) {
            /* `colors vertex`: the vertex colours replace the material's
               ambient and diffuse (fixed function; the GLSL program reads
               gl_Color itself, uniform color_material) */
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
        } else {
            glDisable(GL_COLOR_MATERIAL);
        }
        glShadeModel(o->shading == HS_SHADE_FLAT ? GL_FLAT : GL_SMOOTH);
        GLuint prog = 0;
        if (o->shading == HS_SHADE_PHONG)
            prog = g->prog_pixel;
        else if (mt->model == HS_MODEL_PHONG || force_glsl)
            prog = g->prog_vertex;
        glUseProgram(prog);
        int tex_env = o->texture < 0 ? 0 : o->tex_env == HS_TEXENV_REPLACE ? 2 : 1;
        if (tex_env) {
            glEnable(GL_TEXTURE_2D);
            glBindTexture(GL_TEXTURE_2D, g->tex[o->texture]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, tex_env == 2 ? GL_REPLACE : GL_MODULATE);
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glScaled(o->texscale[0], o->texscale[1], 1.0);
            glMatrixMode(GL_MODELVIEW);
        } else {
            glDisable(GL_TEXTURE_2D);
        }
        if (prog) {
            glUniform1i(glGetUniformLocation(prog, "nlights"), s->nlights);
            glUniform1i(glGetUniformLocation(prog, "phong_model"), mt->model == HS_MODEL_PHONG);
            glUniform1i(glGetUniformLocation(prog, "color_material"), vcol);
            glUniform1i(glGetUniformLocation(prog, "tex_env"), tex_env);
            glUniform1i(glGetUniformLocation(prog, "tex"), 0);
        }
        GLenum mode = o->mode == HS_MODE_LINE ? GL_LINE : o->mode == HS_MODE_POINT ? GL_POINT : GL_FILL;
        glPolygonMode(GL_FRONT_AND_BACK, mode);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glDisable(GL_POLYGON_OFFSET_POINT);
        if (o->offset_factor != 0.0 || o->offset_units != 0.0) {
            glPolygonOffset((GLfloat)o->offset_factor, (GLfloat)o->offset_units);
            glEnable(mode == GL_LINE ? GL_POLYGON_OFFSET_LINE : mode == GL_POINT ? GL_POLYGON_OFFSET_POINT : GL_POLYGON_OFFSET_FILL);
        }
        /* M = T * Rn..R1 * S: GL post-multiplies, so call in that order. */
        glPushMatrix();
        glTranslated(o->translate[0], o->translate[1], o->translate[2]);
        for (int k = o->nrot - 1; k >= 0; k--)
            glRotated(o->rot[k][0], o->rot[k][1], o->rot[k][2], o->rot[k][3]);
        glScaled(o->scale[0], o->scale[1], o->scale[2]);
        draw_arrays(&g->ta[i], o->mode != HS_MODE_FILL);
        glPopMatrix();
    }
    glUseProgram(0);
    glFinish();
}

/* Self-test hook (fxr-ref-selftest): draw Blinn objects with the GLSL
   program too, to check it against fixed-function GL. */
void fxr_ref_osmesa_force_glsl(int on) { force_glsl = on; }

static double cpu_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

int fxr_ref_osmesa_render(const fxr_host_scene *s, int frames, fxr_ref_image *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (frames < 1)
        frames = 1;
    if (s->nlights > 8) {
        snprintf(err, errlen, "the OSMesa reference draws at most 8 lights (GL_MAX_LIGHTS); the scene has %d", s->nlights);
        return 2;
    }
    /* Pin the driver; a name Mesa does not know crashes it, so only the two
       software rasterizers of this Mesa are accepted. */
    const char *drv = getenv("FXR_REF_DRIVER");
    if (!drv || !*drv)
        drv = "llvmpipe";
    if (strcmp(drv, "llvmpipe") != 0 && strcmp(drv, "softpipe") != 0) {
        snprintf(err, errlen, "FXR_REF_DRIVER='%s': only llvmpipe or softpipe", drv);
        return 1;
    }
    setenv("GALLIUM_DRIVER", drv, 1);
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    /* One rasterizer thread, like the core (unless the caller chose). */
    setenv("LP_NUM_THREADS", "0", 0);

    int w = s->width, h = s->height;
    size_t npx = (size_t)w * (size_t)h;
    uint8_t *buf = malloc(npx * 4), *rows = malloc(npx * 4);
    uint16_t *zrows = malloc(npx * sizeof *zrows);
    gl_state g;
    memset(&g, 0, sizeof g);
    g.ta = calloc(s->nobjects ? (size_t)s->nobjects : 1, sizeof *g.ta);
    OSMesaContext ctx = NULL;
    int rc = 1;
    double *times = calloc((size_t)frames, sizeof *times), *cpu = calloc((size_t)frames, sizeof *cpu);
    if (!buf || !rows || !zrows || !g.ta || !times || !cpu) {
        snprintf(err, errlen, "out of memory for a %dx%d reference image", w, h);
        goto done;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx) {
        snprintf(err, errlen, "OSMesaCreateContextExt(RGBA, depth 16, stencil 0) failed");
        goto done;
    }
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        snprintf(err, errlen, "OSMesaMakeCurrent %dx%d failed", w, h);
        goto done;
    }
    GLint zbits = 0, sbits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &zbits);
    glGetIntegerv(GL_STENCIL_BITS, &sbits);
    out->depth_bits = zbits;
    if (zbits != 16 || sbits != 0) {
        snprintf(err, errlen, "OSMesa context has %d depth / %d stencil bits, wanted 16 / 0", zbits, sbits);
        goto done;
    }
    const char *ren = (const char *)glGetString(GL_RENDERER);
    const char *ver = (const char *)glGetString(GL_VERSION);
    snprintf(out->renderer, sizeof out->renderer, "%s", ren ? ren : "?");
    snprintf(out->version, sizeof out->version, "%s", ver ? ver : "?");
    if (!strstr(out->renderer, drv)) {
        snprintf(err, errlen, "GL renderer is '%s', not the pinned %s", out->renderer, drv);
        goto done;
    }
    g.prog_vertex = program(vs_vertex, fs_vertex, 0, err, errlen);
    if (!g.prog_vertex)
        goto done;
    g.prog_pixel = program(vs_pixel, fs_pixel, 1, err, errlen);
    if (!g.prog_pixel)
        goto done;
    if (make_textures(s, &g, err, errlen))
        goto done;
    for (int i = 0; i < s->nobjects; i++) {
        const fxr_host_object *o = &s->objects[i];
        double (*vn)[3] = NULL;
        int bad = 0;
        if (o->normals == HS_NORMALS_VERTEX && !o->mesh.normal) {
            vn = vertex_normals(&o->mesh);
            bad = !vn;
        }
        char why[256] = "out of memory";
        if (!bad)
            bad = build_arrays(&g.ta[i], o, vn ? vn : o->mesh.normal, why, sizeof why) != 0;
        free(vn);
        if (bad) {
            snprintf(err, errlen, "object %d (line %d): %s", i + 1, o->line, why);
            goto done;
        }
    }
    /* One untimed frame first: llvmpipe compiles its shaders and raster
       state on the first draw (about 0.7 s here), which is not drawing. */
    draw_frame(s, &g);
    for (int f = 0; f < frames; f++) {
        double t0 = now_ms(), c0 = cpu_now_ms();
        draw_frame(s, &g);
        times[f] = now_ms() - t0;
        cpu[f] = cpu_now_ms() - c0;
    }
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "GL error 0x%04x while drawing", (unsigned)e);
        goto done;
    }
    qsort(times, (size_t)frames, sizeof *times, cmp_double);
    out->ms = times[frames / 2];
    qsort(cpu, (size_t)frames, sizeof *cpu, cmp_double);
    out->cpu_ms = cpu[frames / 2];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, zrows);
    out->rgba = malloc(npx * 4);
    out->depth = malloc(npx * sizeof *out->depth);
    if (!out->rgba || !out->depth) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    /* GL rows are bottom-up; ours top-down. */
    for (int y = 0; y < h; y++) {
        memcpy(out->rgba + (size_t)y * w * 4, rows + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
        memcpy(out->depth + (size_t)y * w, zrows + (size_t)(h - 1 - y) * w, (size_t)w * sizeof *zrows);
    }
    for (size_t i = 0; i < npx; i++)
        out->rgba[i * 4 + 3] = 255;
    out->width = w;
    out->height = h;
    rc = 0;
done:
    if (ctx) {
        if (g.prog_vertex)
            glDeleteProgram(g.prog_vertex);
        if (g.prog_pixel)
            glDeleteProgram(g.prog_pixel);
        if (s->ntextures)
            glDeleteTextures(s->ntextures, g.tex);
        OSMesaDestroyContext(ctx);
    }
    if (g.ta)
        for (int i = 0; i < s->nobjects; i++)
            free_arrays(&g.ta[i]);
    free(g.ta);
    free(times);
    free(cpu);
    free(buf);
    free(rows);
    free(zrows);
    if (rc)
        fxr_ref_image_free(out);
    return rc;
}

int fxr_ref_render(const char *name, const fxr_host_scene *s, int frames, fxr_ref_image *out, char *err, size_t errlen)
{
    if (strcmp(name, "osmesa") == 0)
        return fxr_ref_osmesa_render(s, frames, out, err, errlen);
    memset(out, 0, sizeof *out);
    snprintf(err, errlen, "unknown reference '%s' (available: osmesa)", name);
    return 2;
}

void fxr_ref_image_free(fxr_ref_image *img)
{
    free(img->rgba);
    free(img->depth);
    img->rgba = NULL;
    img->depth = NULL;
}
