/* The `fxr-scene 1` parser (docs/scene-format.md is the contract).
 *
 * One pass over the text, one logical line at a time: comments stripped,
 * `object` lines joined across trailing backslashes, split into tokens that
 * remember their physical line (so a message about a continued line names the
 * line the bad token is on).  Every directive is checked completely: unknown
 * keywords, missing or malformed numbers, values out of range, options that
 * do not belong to the directive, options given twice and unsupported
 * combinations are errors "FILE:LINE: message".  Nothing is silently
 * ignored or reordered.  After the last line, every object's mesh is
 * generated (built-in shapes) or read (PLY, through fxr_host_ply_load);
 * on any failure everything allocated is freed and the scene is left empty.
 */
#define _POSIX_C_SOURCE 200809L   /* open, fstat, fcntl, fdopen */
#include "scene.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The PLY reader and its mesh release live in ply_file.c / mesh_host.c
   (another part of the port).  Weak references let programs that do not link
   them (unit tests of this file alone, the fuzz target) still link: a PLY
   object then fails with a clear message instead of a link error. */
#if defined(__GNUC__) || defined(__clang__)
#pragma weak fxr_host_ply_load
#pragma weak fxr_host_mesh_free
#pragma weak fxr_host_texture_load
#pragma weak fxr_host_texture_free
#endif

/* Limits beyond which a value is "absurd": they keep every later stage (the
   fixed-point conversion, the allocations) away from overflow, far outside
   any sensible scene. */
/* Pixels per side: the core's largest framebuffer (FXR_MAX_FB_DIM,
   fxr/raster.h), through scene.h. */
#define HS_MAX_SIZE FXR_HS_MAX_SIZE
#define HS_MAX_COORD 1.0e6        /* |position|, |translate|, near/far, ortho bounds */
#define HS_MAX_SCALE 1.0e6
#define HS_MAX_ANGLE 36000.0      /* |rotate degrees| */
#define HS_MAX_OFFSET 1.0e4       /* |polygon offset factor|, |units| */
#define HS_MAX_DIV 1024           /* sphere slices/stacks, grid nx/ny */
#define HS_MAX_ATT 1.0e6
#define HS_MAX_LINE 65536         /* bytes per logical line */
#define HS_MAX_TOKENS 256         /* tokens per logical line */
#define HS_MAX_SCENE_VERTS (4u << 20)   /* vertices of all meshes together */

typedef struct {
    const char *path;
    char *err;
    size_t errlen;
    fxr_host_scene *s;
    int last_line;                  /* last physical line of the text */
    /* where things were first given, for "given twice" messages */
    int line_version, line_size, line_clear, line_camera, line_depth, line_cull, line_ambient;
    int material_line[FXR_HS_MAX_MATERIALS];
    /* the current logical line */
    char *buf;                      /* joined text, tokens point into it */
    char *tok[HS_MAX_TOKENS];
    int tline[HS_MAX_TOKENS];
    int ntok, at;
    int line;                       /* line of the first token */
} parser;

static int fail(parser *p, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(parser *p, int line, const char *fmt, ...)
{
    char msg[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (p->err && p->errlen)
        snprintf(p->err, p->errlen, "%s:%d: %s", p->path, line, msg);
    return 2;
}

/* ---- tokens ---------------------------------------------------------- */

static int more(const parser *p) { return p->at < p->ntok; }
static const char *peek(const parser *p) { return more(p) ? p->tok[p->at] : NULL; }
/* Line of the current token, or of the last one when the line ran out. */
static int cur_line(const parser *p)
{
    if (p->ntok == 0)
        return p->line;
    return p->tline[p->at < p->ntok ? p->at : p->ntok - 1];
}

/* Decimal float: [+-] digits [. digits] [e [+-] digits], at least one digit
   in the mantissa.  No hex, inf, nan or trailing junk (strtod accepts them). */
static int is_decimal(const char *t)
{
    const char *c = t;
    int digits = 0;
    if (*c == '+' || *c == '-')
        c++;
    while (isdigit((unsigned char)*c)) { c++; digits++; }
    if (*c == '.') {
        c++;
        while (isdigit((unsigned char)*c)) { c++; digits++; }
    }
    if (!digits)
        return 0;
    if (*c == 'e' || *c == 'E') {
        c++;
        if (*c == '+' || *c == '-')
            c++;
        if (!isdigit((unsigned char)*c))
            return 0;
        while (isdigit((unsigned char)*c))
            c++;
    }
    return *c == '\0';
}

static int num(parser *p, const char *what, double *out)
{
    if (!more(p))
        return fail(p, cur_line(p), "missing value for %s", what);
    const char *t = p->tok[p->at];
    int line = p->tline[p->at];
    if (!is_decimal(t))
        return fail(p, line, "bad number '%s' for %s", t, what);
    errno = 0;
    double v = strtod(t, NULL);
    if (!isfinite(v) || errno == ERANGE)
        return fail(p, line, "number '%s' for %s is out of range", t, what);
    *out = v;
    p->at++;
    return 0;
}

/* A number in [lo, hi]; lo_open/hi_open make that end exclusive. */
static int num_range(parser *p, const char *what, double lo, int lo_open, double hi, int hi_open, double *out)
{
    int line = more(p) ? p->tline[p->at] : cur_line(p);
    int r = num(p, what, out);
    if (r)
        return r;
    if ((lo_open ? !(*out > lo) : !(*out >= lo)) || (hi_open ? !(*out < hi) : !(*out <= hi)))
        return fail(p, line, "%s %g is out of range %c%g, %g%c", what, *out,
                    lo_open ? '(' : '[', lo, hi, hi_open ? ')' : ']');
    return 0;
}

static int integer(parser *p, const char *what, long lo, long hi, int *out)
{
    if (!more(p))
        return fail(p, cur_line(p), "missing value for %s", what);
    const char *t = p->tok[p->at];
    int line = p->tline[p->at];
    const char *c = t;
    if (*c == '+' || *c == '-')
        c++;
    if (!*c)
        return fail(p, line, "bad integer '%s' for %s", t, what);
    for (; *c; c++)
        if (!isdigit((unsigned char)*c))
            return fail(p, line, "bad integer '%s' for %s", t, what);
    errno = 0;
    long v = strtol(t, NULL, 10);
    if (errno == ERANGE || v < lo || v > hi)
        return fail(p, line, "%s %s is out of range [%ld, %ld]", what, t, lo, hi);
    *out = (int)v;
    p->at++;
    return 0;
}

static int vec3(parser *p, const char *what, double lim, double v[3])
{
    static const char *axis[3] = {"X", "Y", "Z"};
    char w[96];
    for (int i = 0; i < 3; i++) {
        snprintf(w, sizeof w, "%s %s", what, axis[i]);
        int r = num_range(p, w, -lim, 0, lim, 0, &v[i]);
        if (r)
            return r;
    }
    return 0;
}

static int color3(parser *p, const char *what, double v[3])
{
    static const char *ch[3] = {"R", "G", "B"};
    char w[96];
    for (int i = 0; i < 3; i++) {
        snprintf(w, sizeof w, "%s %s", what, ch[i]);
        int r = num_range(p, w, 0.0, 0, 1.0, 0, &v[i]);
        if (r)
            return r;
    }
    return 0;
}

/* The current token must be `kw`. */
static int expect(parser *p, const char *kw, const char *ctx)
{
    if (!more(p))
        return fail(p, cur_line(p), "%s: missing '%s'", ctx, kw);
    if (strcmp(p->tok[p->at], kw) != 0)
        return fail(p, p->tline[p->at], "%s: expected '%s', got '%s'", ctx, kw, p->tok[p->at]);
    p->at++;
    return 0;
}

/* One of the words in `words` (NULL terminated); returns its index in *out. */
static int choice(parser *p, const char *what, const char *const *words, int *out)
{
    if (!more(p))
        return fail(p, cur_line(p), "missing value for %s", what);
    const char *t = p->tok[p->at];
    for (int i = 0; words[i]; i++)
        if (strcmp(t, words[i]) == 0) {
            *out = i;
            p->at++;
            return 0;
        }
    char list[256] = "";
    for (int i = 0; words[i]; i++) {
        strncat(list, i ? "|" : "", sizeof list - strlen(list) - 1);
        strncat(list, words[i], sizeof list - strlen(list) - 1);
    }
    return fail(p, p->tline[p->at], "bad value '%s' for %s (expected %s)", t, what, list);
}

static int end_of_line(parser *p, const char *ctx)
{
    if (more(p))
        return fail(p, p->tline[p->at], "unexpected '%s' after %s", p->tok[p->at], ctx);
    return 0;
}

static int once(parser *p, int *first_line, const char *kw)
{
    if (*first_line)
        return fail(p, p->line, "'%s' given twice (first at line %d)", kw, *first_line);
    *first_line = p->line;
    return 0;
}

static double len3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* ---- directives ------------------------------------------------------ */

static int d_size(parser *p)
{
    int r = once(p, &p->line_size, "size");
    p->s->size_line = p->line;
    if (!r) r = integer(p, "size W", 1, HS_MAX_SIZE, &p->s->width);
    if (!r) r = integer(p, "size H", 1, HS_MAX_SIZE, &p->s->height);
    return r ? r : end_of_line(p, "size W H");
}

static int d_clear(parser *p)
{
    int r = once(p, &p->line_clear, "clear");
    if (!r) r = color3(p, "clear", p->s->clear);
    return r ? r : end_of_line(p, "clear R G B");
}

static int d_ambient(parser *p)
{
    int r = once(p, &p->line_ambient, "ambient");
    if (!r) r = color3(p, "ambient", p->s->ambient);
    return r ? r : end_of_line(p, "ambient R G B");
}

static int d_camera(parser *p, int ortho)
{
    fxr_host_scene *s = p->s;
    const char *ctx = ortho ? "camera-ortho" : "camera";
    int line = p->line;
    int r = once(p, &p->line_camera, "camera");
    s->ortho = ortho;
    s->camera_line = line;
    if (!r) r = expect(p, "eye", ctx);
    if (!r) r = vec3(p, "eye", HS_MAX_COORD, s->eye);
    if (!r) r = expect(p, "target", ctx);
    if (!r) r = vec3(p, "target", HS_MAX_COORD, s->target);
    if (!r) r = expect(p, "up", ctx);
    if (!r) r = vec3(p, "up", HS_MAX_COORD, s->up);
    if (r)
        return r;
    if (ortho) {
        r = expect(p, "left", ctx);
        if (!r) r = num_range(p, "left", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &s->left);
        if (!r) r = expect(p, "right", ctx);
        if (!r) r = num_range(p, "right", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &s->right);
        if (!r) r = expect(p, "bottom", ctx);
        if (!r) r = num_range(p, "bottom", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &s->bottom);
        if (!r) r = expect(p, "top", ctx);
        if (!r) r = num_range(p, "top", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &s->top);
    } else {
        r = expect(p, "fovy", ctx);
        if (!r) r = num_range(p, "fovy", 0.0, 1, 180.0, 1, &s->fovy);
    }
    if (!r) r = expect(p, "near", ctx);
    if (!r) r = num_range(p, "near", 0.0, 1, HS_MAX_COORD, 0, &s->znear);
    if (!r) r = expect(p, "far", ctx);
    if (!r) r = num_range(p, "far", 0.0, 1, HS_MAX_COORD, 0, &s->zfar);
    if (!r) r = end_of_line(p, ctx);
    if (r)
        return r;
    if (!(s->zfar > s->znear))
        return fail(p, line, "far %g must be greater than near %g", s->zfar, s->znear);
    if (ortho && !(s->right > s->left))
        return fail(p, line, "right %g must be greater than left %g", s->right, s->left);
    if (ortho && !(s->top > s->bottom))
        return fail(p, line, "top %g must be greater than bottom %g", s->top, s->bottom);
    double f[3] = {s->target[0] - s->eye[0], s->target[1] - s->eye[1], s->target[2] - s->eye[2]};
    double lf = len3(f), lu = len3(s->up);
    if (!(lf > 1e-9))
        return fail(p, line, "eye and target are the same point");
    if (!(lu > 1e-9))
        return fail(p, line, "up is the zero vector");
    double c[3] = {f[1] * s->up[2] - f[2] * s->up[1], f[2] * s->up[0] - f[0] * s->up[2], f[0] * s->up[1] - f[1] * s->up[0]};
    if (!(len3(c) > 1e-6 * lf * lu))
        return fail(p, line, "up is parallel to the view direction");
    return 0;
}

static int d_depth(parser *p)
{
    fxr_host_scene *s = p->s;
    int r = once(p, &p->line_depth, "depth");
    if (r)
        return r;
    if (more(p) && strcmp(peek(p), "off") == 0) {
        p->at++;
        s->depth_enabled = 0;
        return end_of_line(p, "depth off");
    }
    int bits;
    r = integer(p, "depth bits", 0, 64, &bits);
    if (r)
        return r;
    if (bits != 16)
        return fail(p, p->line, "unsupported depth buffer of %d bits (only 16, or 'depth off')", bits);
    s->depth_enabled = 1;
    s->depth_func = HS_DEPTH_LESS;
    if (more(p)) {
        static const char *const funcs[] = {"less", "lequal", NULL};
        r = expect(p, "func", "depth");
        if (!r) r = choice(p, "depth func", funcs, &s->depth_func);
        if (r)
            return r;
    }
    return end_of_line(p, "depth 16 [func less|lequal]");
}

static int d_cull(parser *p)
{
    static const char *const modes[] = {"off", "back", "front", NULL};
    int r = once(p, &p->line_cull, "cull");
    if (!r) r = choice(p, "cull", modes, &p->s->cull);
    return r ? r : end_of_line(p, "cull off|back|front");
}

static int d_light(parser *p)
{
    fxr_host_scene *s = p->s;
    static const char *const types[] = {"directional", "point", "spot", NULL};
    if (s->nlights >= FXR_HS_MAX_LIGHTS)
        return fail(p, p->line, "too many lights (at most %d: the core's FXR_MAX_LIGHTS)", FXR_HS_MAX_LIGHTS);
    fxr_host_light *L = &s->lights[s->nlights];
    memset(L, 0, sizeof *L);
    L->line = p->line;
    L->att[0] = 1.0;                    /* GL: constant attenuation 1, others 0 */
    L->cutoff_deg = 180.0;
    int r = choice(p, "light type", types, &L->type);
    if (r)
        return r;
    const char *tname = types[L->type];
    int got_dir = 0, got_pos = 0, got_color = 0, got_amb = 0, got_att = 0, got_cut = 0, got_exp = 0;
    while (more(p)) {
        const char *k = peek(p);
        int kl = p->tline[p->at];
        int *flag = NULL, allowed = 0;
        if (!strcmp(k, "dir")) { flag = &got_dir; allowed = L->type != HS_LIGHT_POINT; }
        else if (!strcmp(k, "pos")) { flag = &got_pos; allowed = L->type != HS_LIGHT_DIRECTIONAL; }
        else if (!strcmp(k, "color")) { flag = &got_color; allowed = 1; }
        else if (!strcmp(k, "ambient")) { flag = &got_amb; allowed = 1; }
        else if (!strcmp(k, "attenuation")) { flag = &got_att; allowed = L->type != HS_LIGHT_DIRECTIONAL; }
        else if (!strcmp(k, "cutoff")) { flag = &got_cut; allowed = L->type == HS_LIGHT_SPOT; }
        else if (!strcmp(k, "exponent")) { flag = &got_exp; allowed = L->type == HS_LIGHT_SPOT; }
        else
            return fail(p, kl, "unknown light option '%s'", k);
        if (!allowed)
            return fail(p, kl, "'%s' is not an option of a %s light", k, tname);
        if (*flag)
            return fail(p, kl, "light option '%s' given twice", k);
        *flag = 1;
        p->at++;
        if (flag == &got_dir) {
            r = vec3(p, "light dir", HS_MAX_COORD, L->dir);
            if (!r && !(len3(L->dir) > 1e-9))
                return fail(p, kl, "light dir is the zero vector");
        } else if (flag == &got_pos) {
            r = vec3(p, "light pos", HS_MAX_COORD, L->pos);
        } else if (flag == &got_color) {
            r = color3(p, "light color", L->color);
        } else if (flag == &got_amb) {
            r = color3(p, "light ambient", L->ambient);
        } else if (flag == &got_att) {
            r = num_range(p, "attenuation KC", 0.0, 0, HS_MAX_ATT, 0, &L->att[0]);
            if (!r) r = num_range(p, "attenuation KL", 0.0, 0, HS_MAX_ATT, 0, &L->att[1]);
            if (!r) r = num_range(p, "attenuation KQ", 0.0, 0, HS_MAX_ATT, 0, &L->att[2]);
            if (!r && L->att[0] == 0.0 && L->att[1] == 0.0 && L->att[2] == 0.0)
                return fail(p, kl, "attenuation 0 0 0 divides by zero");
        } else if (flag == &got_cut) {
            r = num_range(p, "spot cutoff", 0.0, 1, 90.0, 0, &L->cutoff_deg);
        } else {
            r = num_range(p, "spot exponent", 0.0, 0, 128.0, 0, &L->exponent);
        }
        if (r)
            return r;
    }
    int need_dir = L->type != HS_LIGHT_POINT, need_pos = L->type != HS_LIGHT_DIRECTIONAL;
    int need_spot = L->type == HS_LIGHT_SPOT;
    const char *missing = NULL;
    if (need_dir && !got_dir) missing = "dir X Y Z";
    else if (need_pos && !got_pos) missing = "pos X Y Z";
    else if (need_spot && !got_cut) missing = "cutoff DEG";
    else if (need_spot && !got_exp) missing = "exponent E";
    else if (!got_color) missing = "color R G B";
    if (missing)
        return fail(p, cur_line(p), "%s light: missing '%s'", tname, missing);
    s->nlights++;
    return 0;
}

static int find_material(const fxr_host_scene *s, const char *name)
{
    for (int i = 0; i < s->nmaterials; i++)
        if (strcmp(s->materials[i].name, name) == 0)
            return i;
    return -1;
}

static int d_material(parser *p)
{
    fxr_host_scene *s = p->s;
    if (!more(p))
        return fail(p, p->line, "missing value for material NAME");
    const char *name = p->tok[p->at];
    int nl = p->tline[p->at];
    if (strlen(name) >= sizeof s->materials[0].name)
        return fail(p, nl, "material name '%.20s...' is longer than %zu characters", name, sizeof s->materials[0].name - 1);
    int prev = find_material(s, name);
    if (prev >= 0)
        return fail(p, nl, "material '%s' already defined at line %d", name, p->material_line[prev]);
    if (s->nmaterials >= FXR_HS_MAX_MATERIALS)
        return fail(p, nl, "too many materials (at most %d)", FXR_HS_MAX_MATERIALS);
    p->at++;
    fxr_host_material *m = &s->materials[s->nmaterials];
    memset(m, 0, sizeof *m);
    memcpy(m->name, name, strlen(name) + 1);
    m->model = HS_MODEL_BLINN;
    m->line = p->line;
    int r = expect(p, "ambient", "material");
    if (!r) r = color3(p, "material ambient", m->ambient);
    if (!r) r = expect(p, "diffuse", "material");
    if (!r) r = color3(p, "material diffuse", m->diffuse);
    if (!r) r = expect(p, "specular", "material");
    if (!r) r = color3(p, "material specular", m->specular);
    if (!r) r = expect(p, "shininess", "material");
    if (!r) r = num_range(p, "shininess", 0.0, 0, 128.0, 0, &m->shininess);
    if (!r && more(p)) {
        static const char *const models[] = {"blinn", "phong", NULL};
        int which;
        r = expect(p, "model", "material");
        if (!r) r = choice(p, "material model", models, &which);
        if (!r) m->model = which == 0 ? HS_MODEL_BLINN : HS_MODEL_PHONG;
    }
    if (!r) r = end_of_line(p, "material");
    if (r)
        return r;
    p->material_line[s->nmaterials] = p->line;
    s->nmaterials++;
    return 0;
}

/* Resolves a PLY path relative to the directory of the scene file. */
static int resolve_path(parser *p, int line, const char *rel, char *out, size_t outlen)
{
    size_t dirlen = 0;
    if (rel[0] != '/') {
        const char *slash = strrchr(p->path, '/');
        if (slash)
            dirlen = (size_t)(slash - p->path) + 1;
    }
    if (dirlen + strlen(rel) + 1 > outlen)
        return fail(p, line, "path '%s' is too long", rel);
    memcpy(out, p->path, dirlen);
    memcpy(out + dirlen, rel, strlen(rel) + 1);
    return 0;
}

static int find_texture(const fxr_host_scene *s, const char *name)
{
    for (int i = 0; i < s->ntextures; i++)
        if (strcmp(s->textures[i].name, name) == 0)
            return i;
    return -1;
}

/* texture NAME FILE [filter nearest|linear] [wrap repeat|clamp] [mipmap]
   [format rgb565|rgb888|xrgb8888|l8|p4|p8] */
static int d_texture(parser *p)
{
    fxr_host_scene *s = p->s;
    if (!more(p))
        return fail(p, p->line, "missing value for texture NAME");
    const char *name = p->tok[p->at];
    int nl = p->tline[p->at];
    if (strlen(name) >= sizeof s->textures[0].name)
        return fail(p, nl, "texture name '%.20s...' is longer than %zu characters", name, sizeof s->textures[0].name - 1);
    int prev = find_texture(s, name);
    if (prev >= 0)
        return fail(p, nl, "texture '%s' already defined at line %d", name, s->textures[prev].line);
    if (s->ntextures >= FXR_HS_MAX_TEXTURES)
        return fail(p, nl, "too many textures (at most %d)", FXR_HS_MAX_TEXTURES);
    p->at++;
    fxr_host_texture *t = &s->textures[s->ntextures];
    memset(t, 0, sizeof *t);
    memcpy(t->name, name, strlen(name) + 1);
    t->line = p->line;
    t->format = HS_TEX_RGB565;
    if (!more(p))
        return fail(p, cur_line(p), "missing value for texture FILE");
    int r = resolve_path(p, p->tline[p->at], p->tok[p->at], t->path, sizeof t->path);
    if (r)
        return r;
    p->at++;
    int line_f = 0, line_w = 0, line_m = 0, line_fmt = 0;
    while (more(p)) {
        const char *k = p->tok[p->at];
        int kl = p->tline[p->at];
        int *seen;
        if (!strcmp(k, "filter")) seen = &line_f;
        else if (!strcmp(k, "wrap")) seen = &line_w;
        else if (!strcmp(k, "mipmap")) seen = &line_m;
        else if (!strcmp(k, "format")) seen = &line_fmt;
        else
            return fail(p, kl, "unknown texture option '%s' (expected filter, wrap, mipmap or format)", k);
        if (*seen)
            return fail(p, kl, "texture option '%s' given twice (first at line %d)", k, *seen);
        *seen = kl;
        p->at++;
        if (seen == &line_f) {
            static const char *const w[] = {"nearest", "linear", NULL};
            r = choice(p, "texture filter", w, &t->filter);
        } else if (seen == &line_w) {
            static const char *const w[] = {"repeat", "clamp", NULL};
            r = choice(p, "texture wrap", w, &t->wrap);
        } else if (seen == &line_m) {
            t->mipmap = 1;
        } else {
            static const char *const w[] = {"rgb565", "rgb888", "xrgb8888", "l8", "p4", "p8", NULL};
            r = choice(p, "texture format", w, &t->format);
        }
        if (r)
            return r;
    }
    if (t->mipmap && (t->format == HS_TEX_P4 || t->format == HS_TEX_P8))
        return fail(p, line_m, "'mipmap' is not supported with a palette format (the averaged levels need colours "
                               "outside the palette): use rgb565, rgb888, xrgb8888 or l8");
    s->ntextures++;
    return 0;
}

static int d_object(parser *p)
{
    fxr_host_scene *s = p->s;
    if (s->nobjects >= FXR_HS_MAX_OBJECTS)
        return fail(p, p->line, "too many objects (at most %d)", FXR_HS_MAX_OBJECTS);
    fxr_host_object *o = &s->objects[s->nobjects];
    memset(o, 0, sizeof *o);
    o->line = p->line;
    o->material = -1;
    o->shading = HS_SHADE_GOURAUD;
    o->mode = HS_MODE_FILL;
    o->scale[0] = o->scale[1] = o->scale[2] = 1.0;
    o->texture = -1;
    o->texscale[0] = o->texscale[1] = 1.0;
    int r = 0;

    if (!more(p))
        return fail(p, p->line, "missing value for object SHAPE");
    const char *shape = p->tok[p->at];
    int sl = p->tline[p->at];
    p->at++;
    if (!strcmp(shape, "cube")) {
        o->shape = HS_SHAPE_CUBE;
    } else if (!strcmp(shape, "quad")) {
        o->shape = HS_SHAPE_QUAD;
    } else if (!strcmp(shape, "sphere")) {
        o->shape = HS_SHAPE_SPHERE;
        r = integer(p, "sphere SLICES", 3, HS_MAX_DIV, &o->slices);
        if (!r) r = integer(p, "sphere STACKS", 2, HS_MAX_DIV, &o->stacks);
    } else if (!strcmp(shape, "grid")) {
        o->shape = HS_SHAPE_GRID;
        r = integer(p, "grid NX", 1, HS_MAX_DIV, &o->nx);
        if (!r) r = integer(p, "grid NY", 1, HS_MAX_DIV, &o->ny);
    } else if (!strcmp(shape, "material") || !strcmp(shape, "shading") || !strcmp(shape, "normals")) {
        return fail(p, sl, "missing value for object SHAPE (before '%s')", shape);
    } else {
        o->shape = HS_SHAPE_PLY;
        r = resolve_path(p, sl, shape, o->path, sizeof o->path);
    }
    if (r)
        return r;

    /* Options.  Transforms must be written in application order: scale,
       then rotates, then translate (M = T * Rn..R1 * S). */
    int line_mat = 0, line_sh = 0, line_nm = 0, line_sc = 0, line_tr = 0, line_off = 0, line_mode = 0, line_col = 0;
    int line_tex = 0, line_env = 0, line_tsc = 0;
    while (more(p)) {
        const char *k = p->tok[p->at];
        int kl = p->tline[p->at];
        int *seen = NULL;
        if (!strcmp(k, "material")) seen = &line_mat;
        else if (!strcmp(k, "shading")) seen = &line_sh;
        else if (!strcmp(k, "normals")) seen = &line_nm;
        else if (!strcmp(k, "scale")) seen = &line_sc;
        else if (!strcmp(k, "translate")) seen = &line_tr;
        else if (!strcmp(k, "offset")) seen = &line_off;
        else if (!strcmp(k, "mode")) seen = &line_mode;
        else if (!strcmp(k, "colors")) seen = &line_col;
        else if (!strcmp(k, "texture")) seen = &line_tex;
        else if (!strcmp(k, "texenv")) seen = &line_env;
        else if (!strcmp(k, "texscale")) seen = &line_tsc;
        else if (strcmp(k, "rotate") != 0)
            return fail(p, kl, "unknown object option '%s'", k);
        if (seen && *seen)
            return fail(p, kl, "object option '%s' given twice (first at line %d)", k, *seen);
        if (seen)
            *seen = kl;
        p->at++;
        if (!strcmp(k, "material")) {
            if (!more(p))
                return fail(p, cur_line(p), "missing value for object material NAME");
            const char *name = p->tok[p->at];
            int m = find_material(s, name);
            if (m < 0)
                return fail(p, p->tline[p->at], "unknown material '%s' (materials must be defined before use)", name);
            o->material = m;
            p->at++;
        } else if (!strcmp(k, "shading")) {
            static const char *const w[] = {"flat", "gouraud", "phong", NULL};
            int v;
            r = choice(p, "shading", w, &v);
            o->shading = v == 0 ? HS_SHADE_FLAT : v == 1 ? HS_SHADE_GOURAUD : HS_SHADE_PHONG;
        } else if (!strcmp(k, "normals")) {
            static const char *const w[] = {"face", "vertex", "newell", NULL};
            int v;
            r = choice(p, "normals", w, &v);
            o->normals = v == 0 ? HS_NORMALS_FACE : v == 1 ? HS_NORMALS_VERTEX : HS_NORMALS_NEWELL;
            o->normals_given = 1;
        } else if (!strcmp(k, "scale")) {
            if (o->nrot || line_tr)
                return fail(p, kl, "'scale' must come before 'rotate' and 'translate' (transforms apply in the order written: scale, rotate..., translate)");
            double v;
            r = num_range(p, "scale", -HS_MAX_SCALE, 0, HS_MAX_SCALE, 0, &v);
            if (r)
                return r;
            o->scale[0] = o->scale[1] = o->scale[2] = v;
            /* `scale X Y Z` when two more numbers follow. */
            if (more(p) && is_decimal(peek(p))) {
                r = num_range(p, "scale Y", -HS_MAX_SCALE, 0, HS_MAX_SCALE, 0, &o->scale[1]);
                if (!r) r = num_range(p, "scale Z", -HS_MAX_SCALE, 0, HS_MAX_SCALE, 0, &o->scale[2]);
                if (r)
                    return r;
            }
            for (int i = 0; i < 3; i++)
                if (!(fabs(o->scale[i]) >= 1e-9))
                    return fail(p, kl, "scale %g makes the object flat (must be non-zero)", o->scale[i]);
        } else if (!strcmp(k, "rotate")) {
            if (line_tr)
                return fail(p, kl, "'rotate' must come before 'translate' (transforms apply in the order written: scale, rotate..., translate)");
            if (o->nrot >= FXR_HS_MAX_ROTATES)
                return fail(p, kl, "too many rotates (at most %d)", FXR_HS_MAX_ROTATES);
            double *rt = o->rot[o->nrot];
            r = num_range(p, "rotate DEG", -HS_MAX_ANGLE, 0, HS_MAX_ANGLE, 0, &rt[0]);
            if (!r) r = num_range(p, "rotate AX", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &rt[1]);
            if (!r) r = num_range(p, "rotate AY", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &rt[2]);
            if (!r) r = num_range(p, "rotate AZ", -HS_MAX_COORD, 0, HS_MAX_COORD, 0, &rt[3]);
            if (r)
                return r;
            if (!(len3(rt + 1) > 1e-9))
                return fail(p, kl, "rotate axis is the zero vector");
            o->nrot++;
        } else if (!strcmp(k, "translate")) {
            r = vec3(p, "translate", HS_MAX_COORD, o->translate);
        } else if (!strcmp(k, "offset")) {
            r = num_range(p, "offset FACTOR", -HS_MAX_OFFSET, 0, HS_MAX_OFFSET, 0, &o->offset_factor);
            if (!r) r = num_range(p, "offset UNITS", -HS_MAX_OFFSET, 0, HS_MAX_OFFSET, 0, &o->offset_units);
        } else if (!strcmp(k, "texture")) {
            if (!more(p))
                return fail(p, cur_line(p), "missing value for object texture NAME");
            const char *name = p->tok[p->at];
            int ti = find_texture(s, name);
            if (ti < 0)
                return fail(p, p->tline[p->at], "unknown texture '%s' (textures must be defined before use)", name);
            o->texture = ti;
            o->texture_line = kl;
            p->at++;
        } else if (!strcmp(k, "texenv")) {
            static const char *const w[] = {"modulate", "replace", NULL};
            r = choice(p, "texenv", w, &o->tex_env);
        } else if (!strcmp(k, "texscale")) {
            r = num_range(p, "texscale S", -1024.0, 0, 1024.0, 0, &o->texscale[0]);
            o->texscale[1] = o->texscale[0];
            if (!r && more(p) && is_decimal(peek(p)))
                r = num_range(p, "texscale T", -1024.0, 0, 1024.0, 0, &o->texscale[1]);
        } else if (!strcmp(k, "colors")) {
            static const char *const w[] = {"material", "vertex", NULL};
            int v;
            r = choice(p, "colors", w, &v);
            o->colors = v == 0 ? HS_COLORS_MATERIAL : HS_COLORS_VERTEX;
            o->colors_line = kl;
        } else {
            static const char *const w[] = {"fill", "line", "point", NULL};
            int v;
            r = choice(p, "mode", w, &v);
            o->mode = v == 0 ? HS_MODE_FILL : v == 1 ? HS_MODE_LINE : HS_MODE_POINT;
        }
        if (r)
            return r;
    }
    if (o->material < 0)
        return fail(p, cur_line(p), "object: missing 'material NAME'");
    if ((line_env || line_tsc) && o->texture < 0)
        return fail(p, line_env ? line_env : line_tsc, "'%s' without 'texture NAME'", line_env ? "texenv" : "texscale");
    if (o->texture >= 0 && o->mode != HS_MODE_FILL)
        return fail(p, line_tex, "'texture' is not supported with 'mode %s' (textured lines and points are not "
                                 "implemented)", o->mode == HS_MODE_LINE ? "line" : "point");
    if (o->texture >= 0 && o->shading == HS_SHADE_PHONG && o->colors == HS_COLORS_VERTEX)
        return fail(p, line_tex, "'texture' is not supported with 'shading phong' and 'colors vertex' together "
                                 "(more varyings than the core interpolates)");
    if (!o->normals_given)
        o->normals = o->shading == HS_SHADE_FLAT ? HS_NORMALS_FACE : HS_NORMALS_VERTEX;
    else if (o->shading == HS_SHADE_FLAT && o->normals == HS_NORMALS_VERTEX)
        return fail(p, line_nm, "'normals vertex' is not supported with 'shading flat' (flat shading uses one normal per face: face or newell)");
    s->nobjects++;
    return 0;
}

static int directive(parser *p)
{
    const char *k = p->tok[0];
    p->at = 1;
    if (!p->line_version) {
        if (strcmp(k, "fxr-scene") != 0)
            return fail(p, p->line, "expected 'fxr-scene 1' as the first line, got '%s'", k);
        int v;
        int r = integer(p, "fxr-scene version", 0, 1000000, &v);
        if (r)
            return r;
        if (v != 1)
            return fail(p, p->line, "unsupported scene version %d (this reader knows 1)", v);
        p->line_version = p->line;
        return end_of_line(p, "fxr-scene 1");
    }
    if (!strcmp(k, "size")) return d_size(p);
    if (!strcmp(k, "clear")) return d_clear(p);
    if (!strcmp(k, "camera")) return d_camera(p, 0);
    if (!strcmp(k, "camera-ortho")) return d_camera(p, 1);
    if (!strcmp(k, "depth")) return d_depth(p);
    if (!strcmp(k, "cull")) return d_cull(p);
    if (!strcmp(k, "ambient")) return d_ambient(p);
    if (!strcmp(k, "light")) return d_light(p);
    if (!strcmp(k, "material")) return d_material(p);
    if (!strcmp(k, "object")) return d_object(p);
    if (!strcmp(k, "texture")) return d_texture(p);
    if (!strcmp(k, "fxr-scene"))
        return fail(p, p->line, "'fxr-scene' given twice (first at line %d)", p->line_version);
    return fail(p, p->line, "unknown keyword '%s'", k);
}

/* Splits buf (NUL terminated, one physical line's text appended after
   another) into tokens; tokens from physical line `line`. */
static int tokenize(parser *p, char *from, int line)
{
    char *c = from;
    for (;;) {
        while (*c == ' ' || *c == '\t' || *c == '\r' || *c == '\v' || *c == '\f')
            *c++ = '\0';
        if (!*c)
            return 0;
        if (p->ntok >= HS_MAX_TOKENS)
            return fail(p, line, "too many values on one line (at most %d)", HS_MAX_TOKENS);
        p->tok[p->ntok] = c;
        p->tline[p->ntok] = line;
        p->ntok++;
        while (*c && *c != ' ' && *c != '\t' && *c != '\r' && *c != '\v' && *c != '\f')
            c++;
    }
}

uint64_t fxr_host_core_verts(const fxr_host_object *o)
{
    const fxr_host_mesh *m = &o->mesh;
    uint64_t ntris = 0, big_tris = 0;
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t n = m->face_start[f + 1] - m->face_start[f];
        if (n < 3)
            continue;
        ntris += n - 2;
        if (n > 3)
            big_tris += n - 2;
    }
    int smooth = o->shading != HS_SHADE_FLAT;
    if (smooth && o->normals != HS_NORMALS_VERTEX)
        return 3 * ntris;
    uint64_t base = m->nverts;
    if (o->texture >= 0 && m->corner_uv) {
        /* textured with per-corner coordinates: every polygon corner its own vertex */
        base = 0;
        for (uint32_t f = 0; f < m->nfaces; f++)
            if (m->face_start[f + 1] - m->face_start[f] >= 3)
                base += m->face_start[f + 1] - m->face_start[f];
    }
    if (!smooth && o->colors == HS_COLORS_VERTEX)
        return base + big_tris;
    return base;
}

/* What the core cannot draw, refused at the object's line (after its mesh
   exists): polygons larger than the core's triangulator takes, `colors
   vertex` on a mesh without colours, more vertices than fxr_index holds. */
static int check_mesh(parser *p, const fxr_host_object *o)
{
    const fxr_host_mesh *m = &o->mesh;
    char what[1100];
    if (o->shape == HS_SHAPE_PLY)
        snprintf(what, sizeof what, "'%s'", o->path);
    else
        snprintf(what, sizeof what, "the built-in %s", o->shape == HS_SHAPE_CUBE ? "cube" : o->shape == HS_SHAPE_QUAD ? "quad"
                                                       : o->shape == HS_SHAPE_SPHERE ? "sphere" : "grid");
    for (uint32_t f = 0; f < m->nfaces; f++) {
        uint32_t n = m->face_start[f + 1] - m->face_start[f];
        if (n > FXR_HS_MAX_POLY)
            return fail(p, o->line, "%s: face %u has %u vertices, more than the %d the core triangulates (FXR_MESH_MAX_POLY)",
                        what, f, n, FXR_HS_MAX_POLY);
    }
    if (o->colors == HS_COLORS_VERTEX && !m->color)
        return fail(p, o->colors_line, "'colors vertex' needs per-vertex colours, but %s has none%s", what,
                    o->shape == HS_SHAPE_PLY ? " (no red green blue vertex properties)" : "");
    if (o->texture >= 0) {
        const fxr_host_texture *t = &p->s->textures[o->texture];
        if (!m->uv && !m->corner_uv)
            return fail(p, o->texture_line, "'texture' needs texture coordinates, but %s has none%s", what,
                        o->shape == HS_SHAPE_PLY ? " (no u v, s t or texture_u texture_v vertex properties)" : "");
        /* |s * width|, |t * height| within the core's texel range */
        uint32_t n = m->corner_uv ? m->face_start[m->nfaces] : m->nverts;
        const double (*uv)[2] = m->corner_uv ? (const double (*)[2])m->corner_uv : (const double (*)[2])m->uv;
        for (uint32_t i = 0; i < n; i++) {
            double su = fabs(uv[i][0] * o->texscale[0]) * t->width, sv = fabs(uv[i][1] * o->texscale[1]) * t->height;
            if (!(su <= FXR_HS_MAX_TEXEL_COORD && sv <= FXR_HS_MAX_TEXEL_COORD))
                return fail(p, o->texture_line, "%s: texture coordinate (%g, %g) times texscale is %g texels from 0 in "
                                                "texture '%s' (%dx%d), beyond the core's %d", what, uv[i][0], uv[i][1],
                            su > sv ? su : sv, t->name, t->width, t->height, FXR_HS_MAX_TEXEL_COORD);
        }
    }
    uint64_t nv = fxr_host_core_verts(o);
    if (nv > FXR_HS_MAX_MESH_VERTS) {
        int smooth = o->shading != HS_SHADE_FLAT;
        const char *why = smooth && o->normals != HS_NORMALS_VERTEX
                              ? " (3 per triangle: smooth shading with face normals gives each triangle its own vertices)"
                          : !smooth && o->colors == HS_COLORS_VERTEX
                              ? " (its own plus one per triangle of a polygon of more than 3 vertices: flat shading with colors vertex)"
                              : "";
        return fail(p, o->line, "%s needs %llu vertices in the core%s, more than the %u a mesh can index (FXR_INDEX_BITS=%d)",
                    what, (unsigned long long)nv, why, FXR_HS_MAX_MESH_VERTS, FXR_INDEX_BITS);
    }
    return 0;
}

/* Loads or generates o's mesh; *total counts the scene's vertices so far
   (a budget that keeps a scene of many huge spheres from exhausting memory). */
static int mesh_of(parser *p, fxr_host_object *o, uint32_t *total)
{
    if (o->shape != HS_SHAPE_PLY) {
        int a = o->shape == HS_SHAPE_SPHERE ? o->slices : o->nx;
        int b = o->shape == HS_SHAPE_SPHERE ? o->stacks : o->ny;
        uint32_t nv = o->shape == HS_SHAPE_CUBE ? 8u : o->shape == HS_SHAPE_QUAD ? 4u : (uint32_t)(a + 1) * (uint32_t)(b + 1);
        if (nv > HS_MAX_SCENE_VERTS - *total)
            return fail(p, o->line, "scene too large: more than %u vertices in all meshes", HS_MAX_SCENE_VERTS);
        *total += nv;
        if (fxr_host_shape(&o->mesh, o->shape, a, b))
            return fail(p, o->line, "cannot generate the shape (out of memory)");
        return check_mesh(p, o);
    }
    const char *why;
    FILE *f = fxr_host_fopen_regular(o->path, &why);
    if (!f)
        return fail(p, o->line, "cannot open '%s': %s", o->path, why);
    fclose(f);
    if (!fxr_host_ply_load)
        return fail(p, o->line, "cannot read '%s': this program was built without the PLY reader", o->path);
    char perr[512] = "";
    if (fxr_host_ply_load(&o->mesh, o->path, perr, sizeof perr) != 0) {
        memset(&o->mesh, 0, sizeof o->mesh);
        return fail(p, o->line, "%s", perr[0] ? perr : "cannot read the PLY file");
    }
    if (o->mesh.nverts == 0 || o->mesh.nfaces == 0)
        return fail(p, o->line, "'%s' has no faces", o->path);
    if (o->mesh.nverts > HS_MAX_SCENE_VERTS - *total)
        return fail(p, o->line, "scene too large: more than %u vertices in all meshes", HS_MAX_SCENE_VERTS);
    *total += o->mesh.nverts;
    return check_mesh(p, o);
}

static void release_mesh(fxr_host_mesh *m)
{
    if (fxr_host_mesh_free) {
        fxr_host_mesh_free(m);
    } else {
        /* Without mesh_host.c only shapes_host.c made meshes: one malloc
           per array (see there). */
        free(m->pos);
        free(m->normal);
        free(m->color);
        free(m->face_start);
        free(m->face_idx);
        free(m->uv);
        free(m->corner_uv);
    }
    memset(m, 0, sizeof *m);
}

void fxr_host_scene_free(fxr_host_scene *s)
{
    if (!s)
        return;
    for (int i = 0; i < s->nobjects && i < FXR_HS_MAX_OBJECTS; i++)
        release_mesh(&s->objects[i].mesh);
    s->nobjects = 0;
    for (int i = 0; i < s->ntextures && i < FXR_HS_MAX_TEXTURES; i++) {
        if (fxr_host_texture_free)
            fxr_host_texture_free(&s->textures[i]);
        else
            free(s->textures[i].texels);
        s->textures[i].texels = NULL;
    }
    s->ntextures = 0;
}

int fxr_host_scene_parse(fxr_host_scene *s, const char *text, size_t len, const char *path, char *err, size_t errlen)
{
    parser p;
    memset(&p, 0, sizeof p);
    p.path = path ? path : "<scene>";
    p.err = err;
    p.errlen = errlen;
    p.s = s;
    if (err && errlen)
        err[0] = '\0';
    memset(s, 0, sizeof *s);
    /* Defaults (GL's where GL has one). */
    s->depth_enabled = 1;
    s->depth_func = HS_DEPTH_LESS;
    s->cull = HS_CULL_OFF;
    s->ambient[0] = s->ambient[1] = s->ambient[2] = 0.2;

    p.buf = malloc(HS_MAX_LINE + 2);
    if (!p.buf)
        return fail(&p, 0, "out of memory");
    int r = 0;
    size_t pos = 0;
    int line = 0;
    size_t used = 0;        /* bytes of the logical line in buf */
    int continuing = 0;
    while (!r && pos < len) {
        /* One physical line: up to '\n' (a '\r' before it is whitespace). */
        size_t start = pos;
        while (pos < len && text[pos] != '\n')
            pos++;
        size_t end = pos;
        if (pos < len)
            pos++;
        line++;
        size_t n = end - start;
        if (memchr(text + start, '\0', n)) {
            r = fail(&p, line, "NUL byte in the scene text");
            break;
        }
        const char *hash = memchr(text + start, '#', n);
        if (hash)
            n = (size_t)(hash - (text + start));
        if (used + n + 1 > HS_MAX_LINE) {
            r = fail(&p, line, "line longer than %d bytes", HS_MAX_LINE);
            break;
        }
        char *seg = p.buf + used;
        memcpy(seg, text + start, n);
        seg[n] = '\0';
        /* Trailing backslash (after trailing blanks): continues the line. */
        size_t t = n;
        while (t > 0 && (seg[t - 1] == ' ' || seg[t - 1] == '\t' || seg[t - 1] == '\r' || seg[t - 1] == '\v' || seg[t - 1] == '\f'))
            t--;
        int cont = t > 0 && seg[t - 1] == '\\';
        if (cont)
            seg[t - 1] = ' ';
        if (!continuing) {
            p.ntok = 0;
            p.line = line;
        }
        r = tokenize(&p, seg, line);
        if (r)
            break;
        /* Each segment keeps its own terminator, so tokens of a continued
           line stay valid while the next segment is appended after it. */
        used += n + 1;
        if (cont) {
            if (p.ntok == 0 || strcmp(p.tok[0], "object") != 0) {
                r = fail(&p, line, "line continuation with '\\' is only allowed for 'object'");
                break;
            }
            continuing = 1;
            if (pos >= len) {
                r = fail(&p, line, "'\\' continues past the end of the file");
                break;
            }
            continue;
        }
        continuing = 0;
        used = 0;
        if (p.ntok == 0)
            continue;
        r = directive(&p);
    }
    p.last_line = line;
    if (!r && !p.line_version)
        r = fail(&p, line, "empty scene: expected 'fxr-scene 1' as the first line");
    if (!r && !p.line_size)
        r = fail(&p, line, "no 'size W H' line");
    if (!r && !p.line_camera)
        r = fail(&p, line, "no 'camera' or 'camera-ortho' line");
    /* textures first: an object's checks need the image size */
    for (int i = 0; !r && i < s->ntextures; i++) {
        if (!fxr_host_texture_load)
            r = fail(&p, s->textures[i].line, "cannot load texture '%s': this program was built without the texture loader",
                     s->textures[i].name);
        else
            r = fxr_host_texture_load(&s->textures[i], p.path, err, errlen);
    }
    uint32_t total = 0;
    for (int i = 0; !r && i < s->nobjects; i++)
        r = mesh_of(&p, &s->objects[i], &total);
    free(p.buf);
    if (r)
        fxr_host_scene_free(s);
    return r;
}

FILE *fxr_host_fopen_regular(const char *path, const char **why)
{
    /* O_NONBLOCK: opening a FIFO without a writer would wait forever */
    int fd = open(path, O_RDONLY | O_NONBLOCK);
    struct stat st;
    FILE *f;
    if (fd < 0) {
        *why = strerror(errno);
        return NULL;
    }
    if (fstat(fd, &st) != 0) {
        *why = strerror(errno);
        close(fd);
        return NULL;
    }
    if (!S_ISREG(st.st_mode)) {
        *why = S_ISDIR(st.st_mode) ? "a directory, not a regular file" : "not a regular file (a device, FIFO or socket)";
        close(fd);
        return NULL;
    }
    if (fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0 || !(f = fdopen(fd, "rb"))) {
        *why = strerror(errno);
        close(fd);
        return NULL;
    }
    return f;
}

int fxr_host_scene_load(fxr_host_scene *s, const char *path, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    const char *why;
    FILE *f = fxr_host_fopen_regular(path, &why);
    if (!f) {
        snprintf(err, errlen, "%s:0: cannot open: %s", path, why);
        return 2;
    }
    size_t cap = 1 << 16, n = 0;
    char *text = malloc(cap);
    int r = 0;
    while (text) {
        if (n == cap) {
            if (cap >= ((size_t)64 << 20)) {
                snprintf(err, errlen, "%s:0: scene file larger than 64 MiB", path);
                r = 2;
                break;
            }
            char *t = realloc(text, cap * 2);
            if (!t) {
                free(text);
                text = NULL;
                break;
            }
            text = t;
            cap *= 2;
        }
        size_t got = fread(text + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    if (!text) {
        fclose(f);
        snprintf(err, errlen, "%s:0: out of memory", path);
        return 1;
    }
    if (!r && ferror(f)) {
        snprintf(err, errlen, "%s:0: read error: %s", path, strerror(errno));
        r = 2;
    }
    fclose(f);
    if (!r)
        r = fxr_host_scene_parse(s, text, n, path, err, errlen);
    free(text);
    return r;
}
