/* fxr-bench: the core against OSMesa (llvmpipe on one thread, softpipe) on
 * the standard scenes, in one run; writes docs/performance.md.
 *
 *   fxr-bench [-o OUT.md] [--quick] [--only NAME[,NAME]] [--size WxH]
 *   fxr-bench --cg SCENE WxH ROWS FRAMES   (renders only; run under callgrind)
 *   fxr-bench --rss SCENE WxH ROWS         (prints the process max RSS)
 *
 * What is timed: fxr_render() alone on an fxr_scene built once by
 * fxr_bridge_build (loading, conversion and image output are outside), after
 * warm-up frames, many frames in one process; median, quartiles, min, max.
 * OSMesa runs in a forked child per driver (Mesa reads GALLIUM_DRIVER once
 * per process), through fxr_ref_render (median of N frames, clear ..
 * glFinish, after an untimed warm-up frame).  Instructions come from
 * callgrind (`--toggle-collect=fxr_render`, N frames, divided by N); the
 * per-function split maps every counted source line back to the core
 * function that contains it, so inlined code is charged to where it is
 * written.  --quick (CI) renders each scene a few times and checks that the
 * numbers are sane (images, coverage, the band render equals the full-frame
 * render, callgrind parses); it asserts nothing about time.
 */
#define _GNU_SOURCE
#include "bridge_build.h"
#include "ref.h"
#include "../fw/fw.h"   /* fxr_fw_crc32: the firmware's frame CRC, one implementation */
#include "scene.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* ---- scenes and sizes ---------------------------------------------------- */

typedef struct {
    const char *name, *path, *what;
} bench_scene;

static const bench_scene SCENES[] = {
    { "fill", "examples/bench/fill.scene", "fill-bound: 4 large overlapping quads, Gouraud, depth" },
    { "spheres", "examples/spheres.scene", "reference: two 64x32 UV spheres, Gouraud, 1 light, depth, cull" },
    { "bunny", "examples/bench/bunny.scene", "geometry-bound: Stanford bunny, 69,451 triangles, Gouraud" },
    { "phong", "examples/bench/phong.scene", "per-pixel Phong + specular table, the two spheres" },
};
#define NSCENES ((int)(sizeof SCENES / sizeof SCENES[0]))

static const int SIZES[][2] = { { 320, 240 }, { 240, 240 }, { 640, 480 } };
#define NSIZES ((int)(sizeof SIZES / sizeof SIZES[0]))

enum { BAND_ROWS = 16 };
#define FMT FXR_FMT_RGB565          /* what the SPI panels take */

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

/* CPU time of this thread, ms: it
   leaves out the time the thread waits for a core, which on a loaded
   shared machine is most of the noise of wall time. */
static double thread_cpu_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "fxr-bench: ");
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    exit(1);
}

/* Bounded copy (truncates; always terminated). */
static void scpy(char *d, size_t n, const char *s)
{
    size_t k = strlen(s);
    if (k >= n)
        k = n - 1;
    memcpy(d, s, k);
    d[k] = 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}


/* A scene loaded at one size and converted for the core. */
typedef struct {
    fxr_host_scene *host;
    fxr_bridge_scene b;
    uint32_t nverts, ntris;
    size_t scene_bytes;          /* the core's const scene data (flash on firmware) */
} loaded;

static int load(loaded *L, const char *path, int w, int h, char *err, size_t n)
{
    memset(L, 0, sizeof *L);
    L->host = calloc(1, sizeof *L->host);
    if (!L->host)
        die("out of memory");
    if (fxr_host_scene_load(L->host, path, err, n))
        return 2;
    L->host->width = w;
    L->host->height = h;
    if (fxr_bridge_build(&L->b, L->host, path, err, n)) {
        fxr_host_scene_free(L->host);
        return 2;
    }
    for (uint32_t i = 0; i < L->b.scene.nobjects; i++) {
        const fxr_mesh *m = L->b.scene.objects[i].mesh;
        L->nverts += m->nverts;
        L->ntris += m->ntris;
        L->scene_bytes += (size_t)m->nverts * sizeof(fxr_vec3) + (m->normals ? (size_t)m->nverts * sizeof(fxr_vec3q14) : 0) +
                          (size_t)m->ntris * 3 * sizeof(fxr_index) +
                          (m->face_normals ? (size_t)m->ntris * sizeof(fxr_vec3q14) : 0) +
                          (m->edge_flags ? (size_t)m->ntris : 0);
    }
    return 0;
}

static void unload(loaded *L)
{
    fxr_bridge_free(&L->b);
    fxr_host_scene_free(L->host);
    free(L->host);
}

/* ---- the core, timed ---------------------------------------------------- */

typedef struct {
    int w, h, rows, frames;
    double med, q1, q3, min, max;           /* CPU ms per frame (thread CPU time) */
    double wall_med;                        /* wall-clock ms per frame, median */
    fxr_stats st;
    uint32_t covered;                       /* pixels whose depth is not the clear value */
    uint32_t crc;                           /* of the colour frame */
    size_t color_bytes, depth_bytes, scratch_bytes;
} core_result;

typedef struct {
    uint8_t *color;                         /* whole frame, for the check frame */
    uint16_t *depth;
    int w, bpp;
} frame_copy;

static void copy_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    frame_copy *f = (frame_copy *)user;
    for (int32_t r = 0; r < rows; r++) {
        memcpy(f->color + (size_t)(y0 + r) * (size_t)f->w * (size_t)f->bpp,
               (const uint8_t *)band->color + (size_t)r * (size_t)band->stride, (size_t)f->w * (size_t)f->bpp);
        memcpy(f->depth + (size_t)(y0 + r) * (size_t)f->w, band->depth + (size_t)r * (size_t)band->width,
               (size_t)f->w * sizeof *f->depth);
    }
}

typedef struct {
    void *color, *scratch;
    uint16_t *depth;
    fxr_target t;
} target_bufs;

static void target_make(target_bufs *tb, const loaded *L, int rows, core_result *r)
{
    int w = L->host->width, h = L->host->height, bpp = fxr_format_bpp(FMT);
    if (rows > h)
        rows = h;
    r->color_bytes = (size_t)w * (size_t)rows * (size_t)bpp;
    r->depth_bytes = (size_t)w * (size_t)rows * sizeof(uint16_t);
    /* room for every vertex of every object: each vertex is transformed and
       lit once per frame, in both the full-frame and the band mode */
    uint32_t sb = fxr_render_scratch_bytes(&L->b.scene, rows);
    r->scratch_bytes = sb;
    tb->color = malloc(r->color_bytes);
    tb->depth = malloc(r->depth_bytes);
    tb->scratch = malloc(sb ? sb : 1);
    if (!tb->color || !tb->depth || !tb->scratch)
        die("out of memory for %dx%d buffers", w, rows);
    memset(&tb->t, 0, sizeof tb->t);
    tb->t.band.color = tb->color;
    tb->t.band.depth = tb->depth;
    tb->t.band.width = w;
    tb->t.band.height = rows;
    tb->t.band.stride = w * bpp;
    tb->t.band.format = (uint8_t)FMT;
    tb->t.scratch = tb->scratch;
    tb->t.scratch_bytes = sb;
}

static void target_free(target_bufs *tb)
{
    free(tb->color);
    free(tb->depth);
    free(tb->scratch);
}

/* Renders the check frame (copied out through band_ready), then warm-up
   frames, then frames until budget_ms has passed (at least min_frames, at
   most max_frames), band_ready NULL so only the core is timed. */
static void run_core(const loaded *L, int rows, double budget_ms, int min_frames, int max_frames, core_result *r)
{
    memset(r, 0, sizeof *r);
    int w = L->host->width, h = L->host->height, bpp = fxr_format_bpp(FMT);
    r->w = w; r->h = h; r->rows = rows > h ? h : rows;
    target_bufs tb;
    target_make(&tb, L, rows, r);
    frame_copy fc;
    fc.w = w; fc.bpp = bpp;
    fc.color = malloc((size_t)w * (size_t)h * (size_t)bpp);
    fc.depth = malloc((size_t)w * (size_t)h * sizeof *fc.depth);
    if (!fc.color || !fc.depth)
        die("out of memory");
    tb.t.band_ready = copy_band;
    tb.t.user = &fc;
    int e = fxr_render(&L->b.scene, &tb.t, &r->st);
    if (e)
        die("fxr_render failed (%d)", e);
    r->crc = fxr_fw_crc32(0, fc.color, (uint32_t)((size_t)w * (size_t)h * (size_t)bpp));
    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
        r->covered += fc.depth[i] != 65535;
    free(fc.color);
    free(fc.depth);
    tb.t.band_ready = NULL;
    tb.t.user = NULL;
    fxr_stats st;
    double t_end = now_ms() + budget_ms * 0.1;
    for (int k = 0; k < 3 || now_ms() < t_end; k++)       /* warm-up: caches, branch predictors */
        if (k >= 50 || fxr_render(&L->b.scene, &tb.t, &st))
            break;
    double *t = malloc((size_t)max_frames * sizeof *t), *wt = malloc((size_t)max_frames * sizeof *wt);
    if (!t || !wt)
        die("out of memory");
    int n = 0;
    t_end = now_ms() + budget_ms;
    while (n < max_frames && (n < min_frames || now_ms() < t_end)) {
        double w0 = now_ms(), c0 = thread_cpu_ms();
        fxr_render(&L->b.scene, &tb.t, &st);
        t[n] = thread_cpu_ms() - c0;
        wt[n++] = now_ms() - w0;
    }
    qsort(t, (size_t)n, sizeof *t, cmp_double);
    qsort(wt, (size_t)n, sizeof *wt, cmp_double);
    r->frames = n;
    r->min = t[0];
    r->max = t[n - 1];
    r->q1 = t[n / 4];
    r->med = n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
    r->q3 = t[(3 * n) / 4 < n ? (3 * n) / 4 : n - 1];
    r->wall_med = n % 2 ? wt[n / 2] : 0.5 * (wt[n / 2 - 1] + wt[n / 2]);
    free(wt);
    free(t);
    target_free(&tb);
}

/* ---- OSMesa in a child process ------------------------------------------ */

typedef struct {
    int rc;
    int frames;
    double ms;                  /* wall ms per frame: fxr_ref_render's median */
    double cpu_ms;              /* process CPU ms per frame, median of the same frames */
    double ratio_cpu, ratio_wall; /* fxr/OSMesa, fxr timed in the same child around each OSMesa run */
    int rounds;
    uint32_t covered;
    char renderer[128];
    char err[256];
} ref_result;

/* driver: "llvmpipe" or "softpipe"; LP_NUM_THREADS=0: llvmpipe rasterizes
   on the calling thread, as the core does. */
static double median_of(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The load on a shared machine changes from second to second, so the
   ratio is not taken between runs seconds apart: the child times fxr
   (full frame, CPU and wall medians) right before and right after each of
   `rounds` OSMesa runs and divides the mean of the two by that run; the
   ratio reported is the median over the rounds. */
static void run_ref(const loaded *L, const char *driver, double budget_ms, int min_frames, int max_frames, int rounds,
                    double fxr_budget_ms, ref_result *out)
{
    const fxr_host_scene *s = L->host;
    memset(out, 0, sizeof *out);
    int fd[2];
    if (pipe(fd))
        die("pipe: %s", strerror(errno));
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0)
        die("fork: %s", strerror(errno));
    if (pid == 0) {
        ref_result r;
        memset(&r, 0, sizeof r);
        close(fd[0]);
        setenv("FXR_REF_DRIVER", driver, 1);
        setenv("LP_NUM_THREADS", "0", 1);
        fxr_ref_image img;
        /* a few frames to learn the frame time (llvmpipe compiles shader
           variants during the first frames: the median of 5 skips them),
           then as many as the budget holds, at least min_frames so that
           the compile frames of the new context stay outside the median */
        r.rc = fxr_ref_render("osmesa", s, 5, &img, r.err, sizeof r.err);
        if (r.rc == 0) {
            int frames = img.ms > 0 ? (int)(budget_ms / img.ms) : max_frames;
            if (frames < min_frames) frames = min_frames;
            if (frames > max_frames) frames = max_frames;
            fxr_ref_image_free(&img);
            double rc_cpu[8], rc_wall[8], rq_cpu[8], rq_wall[8];
            core_result before, after;
            if (rounds > 8) rounds = 8;
            run_core(L, L->host->height, fxr_budget_ms, 5, 100000, &before);
            for (int k = 0; k < rounds && r.rc == 0; k++) {
                r.rc = fxr_ref_render("osmesa", s, frames, &img, r.err, sizeof r.err);
                if (r.rc)
                    break;
                run_core(L, L->host->height, fxr_budget_ms, 5, 100000, &after);
                rc_cpu[k] = img.cpu_ms;
                rc_wall[k] = img.ms;
                rq_cpu[k] = img.cpu_ms > 0 ? 0.5 * (before.med + after.med) / img.cpu_ms : 0;
                rq_wall[k] = img.ms > 0 ? 0.5 * (before.wall_med + after.wall_med) / img.ms : 0;
                before.med = after.med;
                before.wall_med = after.wall_med;
                r.rounds = k + 1;
                if (k + 1 < rounds)
                    fxr_ref_image_free(&img);
            }
            if (r.rc == 0) {
                r.frames = frames;
                r.ms = median_of(rc_wall, r.rounds);
                r.cpu_ms = median_of(rc_cpu, r.rounds);
                r.ratio_cpu = median_of(rq_cpu, r.rounds);
                r.ratio_wall = median_of(rq_wall, r.rounds);
                scpy(r.renderer, sizeof r.renderer, img.renderer);
                for (size_t i = 0; i < (size_t)img.width * (size_t)img.height; i++)
                    r.covered += img.depth[i] != 65535;
                fxr_ref_image_free(&img);
            }
        }
        ssize_t wr = write(fd[1], &r, sizeof r);
        _exit(wr == (ssize_t)sizeof r ? 0 : 1);
    }
    close(fd[1]);
    size_t got = 0;
    while (got < sizeof *out) {
        ssize_t k = read(fd[0], (char *)out + got, sizeof *out - got);
        if (k <= 0)
            break;
        got += (size_t)k;
    }
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (got != sizeof *out) {
        memset(out, 0, sizeof *out);
        out->rc = 1;
        snprintf(out->err, sizeof out->err, "the %s child died (status 0x%x)", driver, status);
    }
}

/* ---- callgrind ------------------------------------------------------------ */

/* Core source functions: file -> line -> enclosing function, read from the
   sources (a definition starts at column 0, its body ends at the next `}`
   in column 0, or on the same line for one-liners). */
#define MAXNAMES 1024
static char *names[MAXNAMES];
static int nnames;

static int name_id(const char *s)
{
    for (int i = 0; i < nnames; i++)
        if (strcmp(names[i], s) == 0)
            return i;
    if (nnames == MAXNAMES)
        return MAXNAMES - 1;
    names[nnames] = strdup(s);
    return nnames++;
}

typedef struct {
    char rel[160];       /* "core/src/render.c" */
    int nlines;
    int *fn;             /* fn[line] = name id, -1 outside functions */
} src_map;
static src_map srcs[96];
static int nsrcs;

static void map_file(const char *rel)
{
    FILE *f = fopen(rel, "r");
    if (!f || nsrcs == (int)(sizeof srcs / sizeof srcs[0])) {
        if (f) fclose(f);
        return;
    }
    char **lines = NULL;
    int n = 0, cap = 0;
    char buf[4096];
    while (fgets(buf, sizeof buf, f)) {
        if (n == cap) {
            cap = cap ? 2 * cap : 256;
            lines = realloc(lines, (size_t)cap * sizeof *lines);
            if (!lines)
                die("out of memory");
        }
        lines[n++] = strdup(buf);
    }
    fclose(f);
    src_map *m = &srcs[nsrcs++];
    snprintf(m->rel, sizeof m->rel, "%s", rel);
    m->nlines = n;
    m->fn = malloc((size_t)(n + 2) * sizeof *m->fn);
    if (!m->fn)
        die("out of memory");
    for (int i = 0; i < n + 2; i++)
        m->fn[i] = -1;
    for (int i = 0; i < n; i++) {
        const char *l = lines[i];
        if (!(l[0] == '_' || (l[0] >= 'a' && l[0] <= 'z') || (l[0] >= 'A' && l[0] <= 'Z')) ||
            strncmp(l, "typedef", 7) == 0 || strncmp(l, "struct", 6) == 0 || strncmp(l, "enum", 4) == 0)
            continue;
        const char *p = strchr(l, '(');
        if (!p)
            continue;
        const char *e = p;
        while (e > l && e[-1] == ' ')
            e--;
        const char *b = e;
        while (b > l && (b[-1] == '_' || (b[-1] >= 'a' && b[-1] <= 'z') || (b[-1] >= 'A' && b[-1] <= 'Z') ||
                         (b[-1] >= '0' && b[-1] <= '9')))
            b--;
        if (b == e || (e - b) >= 96)
            continue;
        char name[96];
        memcpy(name, b, (size_t)(e - b));
        name[e - b] = 0;
        if (strcmp(name, "__attribute__") == 0)
            continue;                             /* the definition follows on the next line */
        /* find the body: a `{` before any `;` ends a prototype */
        int j = i, body = -1;
        for (; j < n && j < i + 12; j++) {
            const char *q = j == i ? p : lines[j];
            const char *brace = strchr(q, '{'), *semi = strchr(q, ';');
            if (brace && (!semi || brace < semi)) { body = j; break; }
            if (semi)
                break;
        }
        if (body < 0)
            continue;
        int end = -1;
        const char *close = strrchr(lines[body], '}');
        if (close && close > strchr(lines[body], '{'))
            end = body;                           /* one-liner */
        else
            for (int k = body + 1; k < n; k++)
                if (lines[k][0] == '}') { end = k; break; }
        if (end < 0)
            continue;
        int id = name_id(name);
        for (int k = i; k <= end; k++)
            m->fn[k + 1] = id;                    /* callgrind lines are 1-based */
        i = end;
    }
    for (int i = 0; i < n; i++)
        free(lines[i]);
    free(lines);
}

static void map_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t k = strlen(e->d_name);
        if (k > 2 && (strcmp(e->d_name + k - 2, ".c") == 0 || strcmp(e->d_name + k - 2, ".h") == 0)) {
            char rel[300];
            snprintf(rel, sizeof rel, "%s/%s", dir, e->d_name);
            map_file(rel);
        }
    }
    closedir(d);
}

static const src_map *find_src(const char *path)
{
    const char *c = NULL, *p = path;
    while ((p = strstr(p, "core/"))) { c = p; p++; }
    if (!c)
        return NULL;
    for (int i = 0; i < nsrcs; i++)
        if (strcmp(srcs[i].rel, c) == 0)
            return &srcs[i];
    return NULL;
}

/* Where the instructions go.  A function not named here (fixed-point
   helpers, fxr_shade, the clipper, memset...) is charged to the category
   of the code that calls it, so fxr_shade per vertex is "vertex" and per
   pixel (from phong_frag) is "span". */
enum { CAT_NONE = -1, CAT_VERTEX, CAT_SETUP, CAT_SPAN, CAT_CLEAR, CAT_FRAME, NCAT };
static const char *CAT_NAME[NCAT] = { "vertex processing + lighting",
                                      "triangle set-up + edge walk (per row, per perspective segment)",
                                      "spans (the per-pixel loops: depth, colour, pack; per-pixel shading)", "band clear",
                                      "per-frame/per-object" };
static const struct { const char *fn; int cat; } CATS[] = {
    { "process_vertex", CAT_VERTEX }, { "process_vertices", CAT_VERTEX }, { "eye_normal", CAT_VERTEX },
    { "set_rgb_vary", CAT_VERTEX }, { "flat_colour", CAT_VERTEX }, { "fetch", CAT_VERTEX },
    { "vsource_init", CAT_VERTEX },
    { "draw_object_band", CAT_SETUP }, { "draw_tri", CAT_SETUP }, { "to_rvert", CAT_SETUP }, { "culled", CAT_SETUP },
    { "fxr_tri_area2", CAT_SETUP }, { "fxr_raster_triangle", CAT_SETUP }, { "in_range", CAT_SETUP },
    { "floordiv", CAT_SETUP }, { "grad", CAT_SETUP }, { "grad_limit", CAT_SETUP }, { "plane_setup", CAT_SETUP },
    { "plane_at", CAT_SETUP }, { "edge_init", CAT_SETUP }, { "edge_step", CAT_SETUP },
    { "fxr_polygon_offset_z14", CAT_SETUP }, { "object_in_band", CAT_SETUP }, { "fxr_raster_line", CAT_SETUP },
    { "fxr_raster_point", CAT_SETUP },
    { "to_channels", CAT_SETUP }, { "persp_setup", CAT_SETUP }, { "persp_eval", CAT_SETUP },
    { "span", CAT_SPAN }, { "span_general", CAT_SPAN }, { "span_fast", CAT_SPAN }, { "chan_to_rgb8", CAT_SPAN },
    { "depth_pass", CAT_SPAN }, { "fxr_pack_px", CAT_SPAN }, { "fxr_pack565", CAT_SPAN },
    { "fxr_to5", CAT_SPAN }, { "fxr_to6", CAT_SPAN }, { "phong_frag", CAT_SPAN }, { "fxr_dither", CAT_SPAN },
    { "fxr_fb_clear", CAT_CLEAR },
    { "fxr_render", CAT_FRAME }, { "check_scene", CAT_FRAME }, { "object_xform", CAT_FRAME },
};

static int cat_of(int id)
{
    if (id < 0)
        return CAT_NONE;
    for (size_t i = 0; i < sizeof CATS / sizeof CATS[0]; i++)
        if (strcmp(CATS[i].fn, names[id]) == 0)
            return CATS[i].cat;
    return CAT_NONE;
}

typedef struct {
    int ok;
    double total;                 /* Ir of all collected frames */
    double cat[NCAT], unattributed;
    double self[MAXNAMES];        /* per source function (inline-aware) */
    char err[1200];
} cg_result;

/* "span.constprop.0" -> "span", "f'2" -> "f" */
static const char *base_name(const char *s)
{
    static char b[512];
    scpy(b, sizeof b, s);
    b[strcspn(b, ".'")] = 0;
    return b;
}

/* Parses a callgrind out file written with --compress-strings=no
   --compress-pos=no. */
static void cg_parse(const char *path, cg_result *r)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(r->err, sizeof r->err, "cannot read %s", path);
        return;
    }
    static char line[8192];
    char fl[4096] = "", cur[4096] = "";
    int fn = -1, cfn = -1, after_calls = 0;
    const src_map *sm = NULL;
    double summary = -1;
    while (fgets(line, sizeof line, f)) {
        size_t k = strlen(line);
        while (k && (line[k - 1] == '\n' || line[k - 1] == '\r'))
            line[--k] = 0;
        if (line[0] >= '0' && line[0] <= '9') {
            char *endp;
            long ln = strtol(line, &endp, 10);
            double ir = strtod(endp, NULL);
            int src = (sm && ln >= 0 && ln <= sm->nlines) ? sm->fn[ln] : -1;
            /* the category of this line: its own source function's, else
               the compiled function's it was inlined into */
            int owner = cat_of(src) != CAT_NONE ? cat_of(src) : cat_of(fn);
            if (after_calls) {
                after_calls = 0;
                /* inclusive cost of a call: charged to the caller's category
                   when the callee has none of its own (its lines are then
                   skipped below, so nothing counts twice) */
                if (owner != CAT_NONE && cat_of(cfn) == CAT_NONE)
                    r->cat[owner] += ir;
                continue;
            }
            r->self[src >= 0 ? src : (fn >= 0 ? fn : name_id("?"))] += ir;
            if (owner != CAT_NONE)
                r->cat[owner] += ir;
            continue;
        }
        if (strncmp(line, "fl=", 3) == 0) {
            scpy(fl, sizeof fl, line + 3);
            scpy(cur, sizeof cur, fl);
            sm = find_src(cur);
        } else if (strncmp(line, "fi=", 3) == 0 || strncmp(line, "fe=", 3) == 0) {
            scpy(cur, sizeof cur, line + 3);
            sm = find_src(cur);
        } else if (strncmp(line, "fn=", 3) == 0) {
            fn = name_id(base_name(line + 3));
            scpy(cur, sizeof cur, fl);
            sm = find_src(cur);
        } else if (strncmp(line, "cfn=", 4) == 0) {
            cfn = name_id(base_name(line + 4));
        } else if (strncmp(line, "calls=", 6) == 0) {
            after_calls = 1;
        } else if (strncmp(line, "summary:", 8) == 0 || strncmp(line, "totals:", 7) == 0) {
            summary = strtod(strchr(line, ':') + 1, NULL);
        }
    }
    fclose(f);
    if (summary <= 0) {
        snprintf(r->err, sizeof r->err, "%s: no collected instructions (was fxr_render reached?)", path);
        return;
    }
    double sum = 0;
    for (int c = 0; c < NCAT; c++)
        sum += r->cat[c];
    r->unattributed = summary - sum;
    r->total = summary;
    r->ok = 1;
}

static char self_exe[4096];

static int run_cmd(const char *cmd)
{
    fflush(NULL);
    int st = system(cmd);
    return (st != -1 && WIFEXITED(st)) ? WEXITSTATUS(st) : 1;
}

static void run_callgrind(const char *scene, int w, int h, int rows, int frames, const char *tmpdir, cg_result *r)
{
    memset(r, 0, sizeof *r);
    char out[512], log[512], cmd[6000];
    snprintf(out, sizeof out, "%s/cg.%d.out", tmpdir, (int)getpid());
    snprintf(log, sizeof log, "%s/cg.%d.log", tmpdir, (int)getpid());
    snprintf(cmd, sizeof cmd,
             "valgrind --tool=callgrind --callgrind-out-file='%s' --toggle-collect=fxr_render "
             "--compress-strings=no --compress-pos=no '%s' --cg '%s' %dx%d %d %d >'%s' 2>&1",
             out, self_exe, scene, w, h, rows, frames, log);
    if (run_cmd(cmd)) {
        snprintf(r->err, sizeof r->err, "valgrind failed (see %s)", log);
        return;
    }
    cg_parse(out, r);
    if (r->ok) {
        r->total /= frames;
        r->unattributed /= frames;
        for (int c = 0; c < NCAT; c++)
            r->cat[c] /= frames;
        for (int i = 0; i < nnames; i++)
            r->self[i] /= frames;
        remove(out);
        remove(log);
    }
}

/* ---- child modes ---------------------------------------------------------- */

static int parse_size(const char *s, int *w, int *h)
{
    char tail;
    return sscanf(s, "%dx%d%c", w, h, &tail) == 2 && *w > 0 && *h > 0 && *w <= 4096 && *h <= 4096;
}

static int mode_cg(int argc, char **argv)
{
    int w, h, rows, frames;
    if (argc != 6 || !parse_size(argv[3], &w, &h) || (rows = atoi(argv[4])) < 1 || (frames = atoi(argv[5])) < 1) {
        fprintf(stderr, "usage: fxr-bench --cg SCENE WxH ROWS FRAMES\n");
        return 2;
    }
    loaded L;
    char err[512];
    if (load(&L, argv[2], w, h, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    core_result r;
    target_bufs tb;
    target_make(&tb, &L, rows, &r);
    fxr_stats st;
    for (int k = 0; k < frames; k++)
        if (fxr_render(&L.b.scene, &tb.t, &st))
            return 1;
    printf("frames=%d triangles=%u pixels_drawn=%u\n", frames, st.triangles_in, st.pixels_drawn);
    target_free(&tb);
    unload(&L);
    return 0;
}

static int mode_rss(int argc, char **argv)
{
    int w, h, rows;
    if (argc != 5 || !parse_size(argv[3], &w, &h) || (rows = atoi(argv[4])) < 1) {
        fprintf(stderr, "usage: fxr-bench --rss SCENE WxH ROWS\n");
        return 2;
    }
    loaded L;
    char err[512];
    if (load(&L, argv[2], w, h, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    long loaded_kb = ru.ru_maxrss;
    core_result r;
    target_bufs tb;
    target_make(&tb, &L, rows, &r);
    fxr_stats st;
    if (fxr_render(&L.b.scene, &tb.t, &st))
        return 1;
    getrusage(RUSAGE_SELF, &ru);
    printf("%ld %ld\n", loaded_kb, ru.ru_maxrss);
    target_free(&tb);
    unload(&L);
    return 0;
}

static int run_rss(const char *scene, int w, int h, int rows, long *loaded_kb, long *peak_kb)
{
    char cmd[6000];
    snprintf(cmd, sizeof cmd, "'%s' --rss '%s' %dx%d %d", self_exe, scene, w, h, rows);
    fflush(NULL);
    FILE *p = popen(cmd, "r");
    if (!p)
        return 1;
    int ok = fscanf(p, "%ld %ld", loaded_kb, peak_kb) == 2;
    return (pclose(p) == 0 && ok) ? 0 : 1;
}

/* ---- the run -------------------------------------------------------------- */

typedef struct {
    int scene, size;
    core_result full, band;
    ref_result llvm, soft;
    uint32_t ntris, nverts;
    size_t scene_bytes;
    int cg_done;
    cg_result cg_full, cg_band;
    long rss_loaded_kb, rss_peak_kb, rss_band_kb;
} row;

static int failures;

static void check(int ok, const char *fmt, ...)
{
    if (ok)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "\nfxr-bench: CHECK FAILED: ");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    failures++;
}

static void progress(int k, int n, const char *what, double t0)
{
    /* one line rewritten in place on a terminal, one line per step in logs */
    fprintf(stderr, isatty(2) ? "\r[%2d/%2d] %-58.58s %5.0f s" : "[%2d/%2d] %s (%.0f s)\n", k, n, what, (now_ms() - t0) / 1e3);
    fflush(stderr);
}

static const char *fmt_count(char *b, size_t n, double v)
{
    if (v >= 1e6)
        snprintf(b, n, "%.2f M", v / 1e6);
    else if (v >= 1e4)
        snprintf(b, n, "%.1f k", v / 1e3);
    else
        snprintf(b, n, "%.0f", v);
    return b;
}

static void machine(char *cpu, size_t n, int *ncpu)
{
    snprintf(cpu, n, "unknown CPU");
    FILE *f = fopen("/proc/cpuinfo", "r");
    char l[512];
    while (f && fgets(l, sizeof l, f))
        if (strncmp(l, "model name", 10) == 0) {
            char *p = strchr(l, ':');
            if (p) {
                p++;
                while (*p == ' ') p++;
                p[strcspn(p, "\n")] = 0;
                snprintf(cpu, n, "%s", p);
            }
            break;
        }
    if (f)
        fclose(f);
    *ncpu = (int)sysconf(_SC_NPROCESSORS_ONLN);
}

static void copy_file_into(FILE *out, const char *path, const char *start, const char *stop)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(out, "(%s not found)\n", path);
        return;
    }
    char l[2048];
    int on = 0;
    while (fgets(l, sizeof l, f)) {
        if (!on && strstr(l, start))
            on = 1;
        else if (on && stop && strstr(l, stop))
            break;
        if (on)
            fputs(l, out);
    }
    fclose(f);
}


static void git_rev(char *b, size_t n)
{
    snprintf(b, n, "unknown");
    FILE *p = popen("git rev-parse --short HEAD 2>/dev/null", "r");
    if (!p)
        return;
    if (fgets(b, (int)n, p))
        b[strcspn(b, "\n")] = 0;
    if (pclose(p) != 0)
        snprintf(b, n, "unknown (not a git checkout)");
}

static double loadavg1(void)
{
    double l = -1;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf", &l) != 1)
            l = -1;
        fclose(f);
    }
    return l;
}

static double load_start;

static void ratio_cell(FILE *o, const ref_result *r)
{
    if (r->rc || r->ratio_cpu <= 0)
        fprintf(o, " n/a |");
    else
        fprintf(o, " **%.2f** (wall %.2f) |", r->ratio_cpu, r->ratio_wall);
}

static void ms_cell(FILE *o, const ref_result *r)
{
    if (r->rc < 0)
        fprintf(o, " not run |");
    else if (r->rc)
        fprintf(o, " failed |");
    else
        fprintf(o, " %.3f (%.3f, %d x%d) |", r->cpu_ms, r->ms, r->frames, r->rounds);
}

static void write_report(FILE *o, const row *rows, int nrows, int sizes[][2], int quick, int have_valgrind, double secs)
{
    char cpu[256], rev[64], b1[32];
    int ncpu;
    machine(cpu, sizeof cpu, &ncpu);
    git_rev(rev, sizeof rev);
    time_t now = time(NULL);
    char date[64];
    strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
    const char *renderer = "";
    for (int i = 0; i < nrows; i++)
        if (rows[i].llvm.rc == 0) { renderer = rows[i].llvm.renderer; break; }

    fprintf(o, "# Performance: fxr against OSMesa, measured\n\n");
    fprintf(o, "Generated by `make bench` (ports/host/bench.c)%s; do not edit by hand (the notes come from "
               "ports/host/bench-notes.md).\n\n", quick ? " in **--quick mode (CI smoke run: few frames, small size; the numbers mean nothing)**" : "");
    fprintf(o, "- run: %s, built from git `%s` (the commit checked out), %.0f s\n", date, rev, secs);
    fprintf(o, "- machine: **%s, nproc %d**, load average %.1f at the start and %.1f at the end of the run "
               "(a shared machine: absolute times move, the ratios of the same run are what to quote)\n",
            cpu, ncpu, load_start, loadavg1());
    fprintf(o, "- fxr: host build `-O2`, colour RGB565 (what the SPI panels take) + 16-bit depth; scratch for every "
               "vertex of the scene (each vertex transformed and lit once per frame)\n");
    fprintf(o, "- OSMesa: `%s`, RGBA8 + 16-bit depth, `LP_NUM_THREADS=0` (llvmpipe rasterizes on the calling thread) "
               "and `GALLIUM_DRIVER=softpipe`, each driver in its own child process of the same run\n\n", renderer);

    const row *ref = NULL;
    for (int i = 0; i < nrows; i++)
        if (strcmp(SCENES[rows[i].scene].name, "spheres") == 0 && rows[i].size == 0) { ref = &rows[i]; break; }
    if (ref) {
        const cg_result *c = &ref->cg_full;
        fprintf(o, "## The reference scene (spheres, %dx%d)\n\n", sizes[0][0], sizes[0][1]);
        fprintf(o, "| | fxr | target | OSMesa llvmpipe, 1 thread | OSMesa softpipe |\n|---|---|---|---|---|\n");
        fprintf(o, "| CPU ms/frame (this machine) | %.3f |  | %.3f | %.3f |\n", ref->full.med, ref->llvm.cpu_ms, ref->soft.cpu_ms);
        fprintf(o, "| wall ms/frame, median | %.3f |  | %.3f | %.3f |\n", ref->full.wall_med, ref->llvm.ms, ref->soft.ms);
        fprintf(o, "| ratio fxr/OSMesa, CPU time (wall) | | < 1 |");
        ratio_cell(o, &ref->llvm);
        ratio_cell(o, &ref->soft);
        fprintf(o, "\n");
        if (c->ok) {
            double spanpf = c->cat[CAT_SPAN] / ref->full.st.pixels_drawn;
            double pertri = (c->cat[CAT_VERTEX] + c->cat[CAT_SETUP]) / ref->full.st.triangles_in;
            fprintf(o, "| x86 instructions/frame (callgrind) | %s | <= 4 M %s | | |\n", fmt_count(b1, sizeof b1, c->total),
                    c->total <= 4e6 ? "(met)" : "(**not met**)");
            fprintf(o, "| span instructions per fragment written | %.1f | <= 12 %s | | |\n", spanpf,
                    spanpf <= 12 ? "(met)" : "(**not met**)");
            fprintf(o, "| vertex + set-up instructions per submitted triangle | %.0f | <= 350 %s | | |\n", pertri,
                    pertri <= 350 ? "(met)" : "(**not met**)");
            fprintf(o, "| all instructions per fragment written | %.0f | | | |\n", c->total / ref->full.st.pixels_drawn);
        }
        for (int i = 0; i < nrows; i++)
            if (strcmp(SCENES[rows[i].scene].name, "phong") == 0 && rows[i].cg_done && rows[i].cg_full.ok) {
                double pp = rows[i].cg_full.cat[CAT_SPAN] / rows[i].full.st.pixels_drawn;
                fprintf(o, "| per-pixel Phong (scene phong): span + shading instructions per fragment | %.0f | <= 30 %s | | |\n",
                        pp, pp <= 30 ? "(met)" : "(**not met**)");
            }
        fprintf(o, "\n");
    }

    fprintf(o, "## Time per frame, fxr and OSMesa in the same run\n\n");
    fprintf(o, "Times are **CPU time** per frame (on a loaded shared machine wall time mostly measures the wait for a "
               "core; CPU time leaves that out), with the wall-clock median beside. fxr: thread CPU time of each of N "
               "frames of `fxr_render` alone, after warm-up: median (N) [first-third quartile] min-max. OSMesa: median process "
               "CPU time (all threads) of B frames (clear .. glFinish) after an untimed warm-up frame, in a fresh context "
               "after a 5-frame run that sized B; in brackets the wall median of the same frames, B and the number of rounds R "
               "(median over them). **Ratio** = fxr CPU time / OSMesa CPU time per frame (**below 1: fxr is faster**), "
               "wall ratio beside: because the load changes from second to second, fxr is timed again for the ratio "
               "in the same child process right before and right after each OSMesa run (mean of the two, full frame), "
               "and the ratio is the median over the R rounds. Mtri/s = submitted triangles per CPU second; Mpx/s = covered pixels (final depth not the "
               "clear value) per CPU second; both fxr, full frame.\n\n");
    fprintf(o, "| scene | size | triangles | fragments written | covered px | fxr full frame CPU ms (N) [IQR] min-max | fxr wall median | fxr bands of %d CPU ms [IQR] | "
               "llvmpipe 1T CPU ms (wall, B xR) | softpipe CPU ms (wall, B xR) | fxr/llvmpipe | fxr/softpipe | Mtri/s | Mpx/s |\n", BAND_ROWS);
    fprintf(o, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < nrows; i++) {
        const row *r = &rows[i];
        fprintf(o, "| %s | %dx%d | %u | %u | %u | %.3f (%d) [%.3f-%.3f] %.3f-%.3f | %.3f | %.3f [%.3f-%.3f] |", SCENES[r->scene].name,
                r->full.w, r->full.h, r->ntris, r->full.st.pixels_drawn, r->full.covered, r->full.med, r->full.frames,
                r->full.q1, r->full.q3, r->full.min, r->full.max, r->full.wall_med, r->band.med, r->band.q1, r->band.q3);
        ms_cell(o, &r->llvm);
        ms_cell(o, &r->soft);
        ratio_cell(o, &r->llvm);
        ratio_cell(o, &r->soft);
        fprintf(o, " %.2f | %.1f |\n", r->ntris / r->full.med / 1e3, r->full.covered / r->full.med / 1e3);
    }
    fprintf(o, "\nScenes (examples/): ");
    for (int i = 0; i < NSCENES; i++)
        fprintf(o, "%s`%s` = %s (%s)", i ? "; " : "", SCENES[i].name, SCENES[i].path, SCENES[i].what);
    fprintf(o, ". The size overrides the scene's `size` line (the projection follows the aspect). Every band render "
               "is checked to give the full-frame render's pixels (CRC-32) and OSMesa's coverage is checked to be "
               "within 2%% of fxr's.\n\n");

    if (have_valgrind) {
        fprintf(o, "## Instructions (callgrind, x86-64 host, %dx%d)\n\n", sizes[0][0], sizes[0][1]);
        fprintf(o, "`valgrind --tool=callgrind --toggle-collect=fxr_render fxr-bench --cg SCENE WxH ROWS N`: only "
                   "instructions inside `fxr_render` are counted, over N frames, divided by N (exactly repeatable). "
                   "Categories: every counted source line is charged to the core function that contains it in the "
                   "source (so inlined code counts where it is written); helpers without a category of their own "
                   "(fixed-point maths, `fxr_shade`, the clipper) are charged to their caller, so lighting per "
                   "vertex is *vertex* and per pixel (per-pixel Phong) is *spans*.\n\n");
        fprintf(o, "| scene | instr/frame | bands of %d | per fragment written | per covered px | per submitted triangle | "
                   "vertex + lighting | per vertex | set-up + edge walk | per triangle drawn | spans | span per fragment | clear | frame/object | unattributed |\n", BAND_ROWS);
        fprintf(o, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (int i = 0; i < nrows; i++) {
            const row *r = &rows[i];
            const cg_result *c = &r->cg_full;
            if (!r->cg_done)
                continue;
            if (!c->ok) {
                fprintf(o, "| %s | failed: %s |\n", SCENES[r->scene].name, c->err);
                continue;
            }
            char bb[32] = "n/a", c0[32], c1[32], c2[32], c3[32], c4[32], c5[32];
            if (r->cg_band.ok)
                fmt_count(bb, sizeof bb, r->cg_band.total);
            double drawn = r->full.st.triangles_drawn ? r->full.st.triangles_drawn : 1;
            fprintf(o, "| %s | %s | %s | %.1f | %.1f | %.0f | %s | %.0f | %s | %.0f | %s | %.1f | %s | %s | %.0f |\n",
                    SCENES[r->scene].name, fmt_count(c0, sizeof c0, c->total), bb, c->total / r->full.st.pixels_drawn,
                    c->total / r->full.covered, c->total / r->ntris, fmt_count(c1, sizeof c1, c->cat[CAT_VERTEX]),
                    c->cat[CAT_VERTEX] / r->nverts, fmt_count(c2, sizeof c2, c->cat[CAT_SETUP]), c->cat[CAT_SETUP] / drawn,
                    fmt_count(c3, sizeof c3, c->cat[CAT_SPAN]), c->cat[CAT_SPAN] / r->full.st.pixels_drawn,
                    fmt_count(c4, sizeof c4, c->cat[CAT_CLEAR]), fmt_count(c5, sizeof c5, c->cat[CAT_FRAME]), c->unattributed);
        }
        fprintf(o, "\nColumns by category:");
        for (int c = 0; c < NCAT; c++)
            fprintf(o, "%s %s", c ? ";" : "", CAT_NAME[c]);
        fprintf(o, ". Per vertex = vertex category / vertices in the scene (each processed once per frame); per triangle "
                   "drawn = set-up / triangles that reached the rasterizer; span per fragment = spans / fragments written "
                   "(the cost of fragments that fail the depth test is included, so this is an upper bound of the "
                   "written-fragment cost).\n\n");
        for (int i = 0; i < nrows; i++) {
            const row *r = &rows[i];
            const cg_result *c = &r->cg_full;
            if (!r->cg_done || !c->ok)
                continue;
            int idx[MAXNAMES], n = 0;
            for (int k = 0; k < nnames; k++)
                if (c->self[k] > 0)
                    idx[n++] = k;
            for (int a = 0; a < n; a++)
                for (int b = a + 1; b < n; b++)
                    if (c->self[idx[b]] > c->self[idx[a]]) { int t = idx[a]; idx[a] = idx[b]; idx[b] = t; }
            fprintf(o, "**%s**, own instructions per frame by source function (inlined code counted where it is written):", SCENES[r->scene].name);
            for (int a = 0; a < n && a < 10; a++)
                fprintf(o, "%s `%s` %s (%.1f%%)", a ? "," : "", names[idx[a]], fmt_count(b1, sizeof b1, c->self[idx[a]]),
                        100.0 * c->self[idx[a]] / c->total);
            fprintf(o, ".\n\n");
        }
    } else {
        fprintf(o, "## Instructions\n\nvalgrind was not found: no instruction counts in this run (scripts/deps test installs it).\n\n");
    }

    if (have_valgrind) {
        fprintf(o, "## Where fxr stands (computed from the tables above)\n\n");
        for (int i = 0; i < nrows; i++) {
            const row *r = &rows[i];
            const cg_result *c = &r->cg_full;
            if (!r->cg_done || !c->ok)
                continue;
            int big = 0;
            for (int k = 1; k < NCAT; k++)
                if (c->cat[k] > c->cat[big])
                    big = k;
            fprintf(o, "- **%s** %dx%d: ", SCENES[r->scene].name, r->full.w, r->full.h);
            if (r->llvm.rc == 0 && r->llvm.ratio_cpu > 0) {
                double q = r->llvm.ratio_cpu;
                fprintf(o, "fxr takes %.2fx the CPU time of llvmpipe on one thread (%s), %.2fx softpipe's; ", q,
                        q > 1.05 ? "**slower**" : q < 0.95 ? "faster" : "about even", r->soft.ratio_cpu);
            }
            fprintf(o, "%s instructions per frame, %.0f%% in %s (vertex %.0f per vertex, set-up %.0f per drawn triangle, "
                       "spans %.1f per fragment written).\n", fmt_count(b1, sizeof b1, c->total), 100.0 * c->cat[big] / c->total,
                    CAT_NAME[big], c->cat[CAT_VERTEX] / r->nverts,
                    c->cat[CAT_SETUP] / (r->full.st.triangles_drawn ? r->full.st.triangles_drawn : 1),
                    c->cat[CAT_SPAN] / r->full.st.pixels_drawn);
        }
        fprintf(o, "\n");
    }

    fprintf(o, "## Memory\n\n");
    fprintf(o, "Core RAM computed from the sizes handed to `fxr_render` (colour RGB565 + 16-bit depth for the band, vertex "
               "scratch `fxr_render_scratch_size(all vertices)`); the scene's const data (Q16.16 positions, Q1.14 normals, "
               "indices, face normals and edge flags where the mesh has them) can live in flash. Process max RSS of `fxr-bench --rss` (load, convert, render one frame): it is "
               "dominated by the host's float scene loader, not by the core.\n\n");
    fprintf(o, "| scene | size | buffers full frame | buffers bands of %d | vertex scratch | core RAM full / bands | scene data (const) | max RSS after loading | max RSS full / bands |\n", BAND_ROWS);
    fprintf(o, "|---|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < nrows; i++) {
        const row *r = &rows[i];
        size_t ff = r->full.color_bytes + r->full.depth_bytes, bf = r->band.color_bytes + r->band.depth_bytes;
        fprintf(o, "| %s | %dx%d | %zu B | %zu B | %zu B | %.1f KiB / %.1f KiB | %.1f KiB |", SCENES[r->scene].name, r->full.w,
                r->full.h, ff, bf, r->full.scratch_bytes, (ff + r->full.scratch_bytes) / 1024.0,
                (bf + r->band.scratch_bytes) / 1024.0, r->scene_bytes / 1024.0);
        if (r->cg_done && r->rss_peak_kb)
            fprintf(o, " %ld KiB | %ld / %ld KiB |\n", r->rss_loaded_kb, r->rss_peak_kb, r->rss_band_kb);
        else
            fprintf(o, " | |\n");
    }
    fprintf(o, "\nThe vertex scratch is %u bytes per vertex here; any smaller scratch also works (render.h: per-band "
               "object cache, or a direct-mapped vertex cache) at the cost of repeated vertex work.\n\n",
            fxr_render_scratch_size(1));

    fprintf(o, "## Cortex-M4 / M0 instruction counts\n\n");
    FILE *fw = fopen("docs/firmware.md", "r");
    int found = 0;
    if (fw) {
        char l[2048];
        while (fgets(l, sizeof l, fw))
            if (strstr(l, "spheres")) {
                if (!found)
                    fprintf(o, "From docs/firmware.md (`make firmware-report`, QEMU instruction-count plugin), lines that name the reference scene:\n\n");
                fputs(l, o);
                found = 1;
            }
        fclose(fw);
    }
    if (!found)
        fprintf(o, "Not in this run: they come from the firmware port's QEMU instruction-count plugin "
                   "(`make firmware-report` -> docs/firmware.md, tools/qemu-plugin). This page quotes the reference "
                   "scene's rows from there once the firmware images render examples/spheres.scene.\n\n");
    else
        fprintf(o, "\n");
    copy_file_into(o, "ports/host/bench-notes.md", "<!-- notes -->", NULL);
}

int main(int argc, char **argv)
{
    ssize_t k = readlink("/proc/self/exe", self_exe, sizeof self_exe - 1);
    if (k <= 0)
        die("readlink /proc/self/exe failed");
    self_exe[k] = 0;
    if (argc > 1 && strcmp(argv[1], "--cg") == 0)
        return mode_cg(argc, argv);
    if (argc > 1 && strcmp(argv[1], "--rss") == 0)
        return mode_rss(argc, argv);

    const char *out_path = "docs/performance.md", *only = NULL;
    int quick = 0, fixed_w = 0, fixed_h = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--quick") == 0)
            quick = 1;
        else if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
            out_path = argv[++i];
        else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            only = argv[++i];
        else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
            if (!parse_size(argv[++i], &fixed_w, &fixed_h)) {
                fprintf(stderr, "fxr-bench: --size wants WxH, got '%s'\n", argv[i]);
                return 2;
            }
        } else {
            fprintf(stderr, "usage: fxr-bench [-o OUT.md] [--quick] [--only NAME[,NAME]] [--size WxH]\n"
                            "       fxr-bench --cg SCENE WxH ROWS FRAMES | --rss SCENE WxH ROWS\n");
            return 2;
        }
    }
    if (quick && strcmp(out_path, "docs/performance.md") == 0)
        out_path = "build/bench-quick.md";
    load_start = loadavg1();
    /* callgrind's files go to a private directory, removed at the end */
    const char *tmp = getenv("TMPDIR");
    char tmpdir[512];
    snprintf(tmpdir, sizeof tmpdir, "%s/fxr-bench.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(tmpdir))
        die("mkdtemp %s: %s", tmpdir, strerror(errno));
    int have_valgrind = run_cmd("valgrind --version >/dev/null 2>&1") == 0;
    map_dir("core/src");
    map_dir("core/include/fxr");
    if (nsrcs == 0)
        die("run from the repository root (core/src not found)");

    /* the plan: scenes x sizes */
    int sel[NSCENES], nsel = 0;
    for (int i = 0; i < NSCENES; i++) {
        if (only) {
            const char *p = strstr(only, SCENES[i].name);
            size_t l = strlen(SCENES[i].name);
            if (!p || (p != only && p[-1] != ',') || (p[l] != 0 && p[l] != ','))
                continue;
        }
        sel[nsel++] = i;
    }
    if (nsel == 0) {
        fprintf(stderr, "fxr-bench: --only '%s' names no scene (fill, spheres, bunny, phong)\n", only);
        return 2;
    }
    int sizes[NSIZES][2], nsz = 0;
    if (fixed_w) {
        sizes[0][0] = fixed_w; sizes[0][1] = fixed_h; nsz = 1;
    } else if (quick) {
        sizes[0][0] = 160; sizes[0][1] = 120; nsz = 1;     /* CI: only that it works */
    } else {
        for (int i = 0; i < NSIZES; i++) { sizes[i][0] = SIZES[i][0]; sizes[i][1] = SIZES[i][1]; }
        nsz = NSIZES;
    }
    int nrows = nsel * nsz;
    row *rows = calloc((size_t)nrows, sizeof *rows);
    if (!rows)
        die("out of memory");
    /* per step: fxr full + band, llvmpipe, softpipe; callgrind + RSS at the first size */
    int nfull = quick ? 1 : nsel;
    int steps = nrows * 2 + (quick ? 1 : nrows) + nfull * (have_valgrind ? 2 : 0), step = 0;
    double t0 = now_ms();
    double budget = quick ? 20 : 400, ref_budget = quick ? 1 : 600;
    int min_frames = quick ? 2 : 15, max_frames = quick ? 3 : 2000, ref_min = quick ? 6 : 12, ref_max = quick ? 6 : 200;
    char what[256], err[512];
    for (int si = 0; si < nsel; si++) {
        const bench_scene *bs = &SCENES[sel[si]];
        for (int zi = 0; zi < nsz; zi++) {
            row *r = &rows[si * nsz + zi];
            int w = sizes[zi][0], h = sizes[zi][1];
            r->scene = sel[si];
            r->size = zi;
            snprintf(what, sizeof what, "%s %dx%d: fxr full frame + bands of %d", bs->name, w, h, BAND_ROWS);
            progress(++step, steps, what, t0);
            loaded L;
            if (load(&L, bs->path, w, h, err, sizeof err))
                die("%s", err);
            r->ntris = L.ntris;
            r->nverts = L.nverts;
            r->scene_bytes = L.scene_bytes;
            run_core(&L, h, budget, min_frames, max_frames, &r->full);
            run_core(&L, BAND_ROWS, budget, min_frames, max_frames, &r->band);
            check(r->full.crc == r->band.crc, "%s %dx%d: bands of %d rows give other pixels than the full frame (crc %08x vs %08x)",
                  bs->name, w, h, BAND_ROWS, r->band.crc, r->full.crc);
            check(r->full.st.pixels_drawn > 0 && r->full.covered > 0, "%s %dx%d: nothing drawn", bs->name, w, h);
            check(r->full.st.pixels_drawn == r->band.st.pixels_drawn, "%s %dx%d: fragment counts differ full/band (%u vs %u)",
                  bs->name, w, h, r->full.st.pixels_drawn, r->band.st.pixels_drawn);
            check(r->full.med > 0 && isfinite(r->full.med) && r->band.med > 0 && r->full.wall_med > 0, "%s %dx%d: no time measured",
                  bs->name, w, h);
            check(r->full.st.triangles_in == L.ntris, "%s: %u triangles submitted, the scene has %u", bs->name,
                  r->full.st.triangles_in, L.ntris);
            /* three OSMesa rounds at the first size (the one the summary
               quotes), one at the others: the time limit of `make bench` */
            int rounds = (!quick && zi == 0) ? 3 : 1;
            double fxr_budget = quick ? 10 : 150;
            snprintf(what, sizeof what, "%s %dx%d: OSMesa llvmpipe, 1 thread (x%d, fxr around each)", bs->name, w, h, rounds);
            progress(++step, steps, what, t0);
            run_ref(&L, "llvmpipe", ref_budget, ref_min, ref_max, rounds, fxr_budget, &r->llvm);
            /* --quick: softpipe, callgrind and RSS only on the reference scene */
            int full_set = !quick || strcmp(bs->name, "spheres") == 0;
            snprintf(what, sizeof what, "%s %dx%d: OSMesa softpipe (x%d, fxr around each)", bs->name, w, h, rounds);
            if (full_set)
                progress(++step, steps, what, t0);
            if (full_set)
                run_ref(&L, "softpipe", ref_budget, ref_min, ref_max, rounds, fxr_budget, &r->soft);
            else {
                r->soft.rc = -1;
                scpy(r->soft.err, sizeof r->soft.err, "not run in --quick mode");
            }
            const ref_result *rr[2] = { &r->llvm, &r->soft };
            for (int q = 0; q < 2; q++) {
                check(rr[q]->rc <= 0, "%s %dx%d: OSMesa: %s", bs->name, w, h, rr[q]->err);
                /* same scene: coverage within 2% (edges differ by rounding) */
                if (rr[q]->rc == 0)
                    check(fabs((double)rr[q]->covered - r->full.covered) <= 0.02 * r->full.covered + 16,
                          "%s %dx%d: OSMesa %s covers %u pixels, fxr %u", bs->name, w, h, q ? "softpipe" : "llvmpipe",
                          rr[q]->covered, r->full.covered);
            }
            unload(&L);
            if (zi == 0 && have_valgrind && full_set) {
                int cgf = quick ? 1 : 3;
                snprintf(what, sizeof what, "%s %dx%d: callgrind, %d frame(s), full frame", bs->name, w, h, cgf);
                progress(++step, steps, what, t0);
                run_callgrind(bs->path, w, h, h, cgf, tmpdir, &r->cg_full);
                snprintf(what, sizeof what, "%s %dx%d: callgrind, bands of %d; process RSS", bs->name, w, h, BAND_ROWS);
                progress(++step, steps, what, t0);
                if (quick)
                    scpy(r->cg_band.err, sizeof r->cg_band.err, "not run in --quick mode");
                else
                    run_callgrind(bs->path, w, h, BAND_ROWS, cgf, tmpdir, &r->cg_band);
                r->cg_done = 1;
                check(r->cg_full.ok, "%s: callgrind: %s", bs->name, r->cg_full.err);
                check(quick || r->cg_band.ok, "%s: callgrind (bands): %s", bs->name, r->cg_band.err);
                if (r->cg_full.ok)
                    check(fabs(r->cg_full.unattributed) < 0.05 * r->cg_full.total,
                          "%s: %.0f of %.0f instructions not attributed to a category", bs->name,
                          r->cg_full.unattributed, r->cg_full.total);
                long a, b;
                check(run_rss(bs->path, w, h, h, &r->rss_loaded_kb, &r->rss_peak_kb) == 0, "%s: --rss run failed", bs->name);
                check(run_rss(bs->path, w, h, BAND_ROWS, &a, &b) == 0, "%s: --rss (bands) run failed", bs->name);
                r->rss_band_kb = b;
            }
        }
    }
    if (rmdir(tmpdir) && failures == 0)
        fprintf(stderr, "fxr-bench: %s left behind (%s)\n", tmpdir, strerror(errno));
    fprintf(stderr, "%sfxr-bench: %d measurements in %.0f s\n", isatty(2) ? "\r\033[K" : "", steps, (now_ms() - t0) / 1e3);
    FILE *out = fopen(out_path, "w");
    if (!out)
        die("cannot write %s: %s", out_path, strerror(errno));
    write_report(out, rows, nrows, sizes, quick, have_valgrind, (now_ms() - t0) / 1e3);
    if (fclose(out))
        die("writing %s failed", out_path);
    fprintf(stderr, "fxr-bench: wrote %s\n", out_path);
    if (failures) {
        fprintf(stderr, "fxr-bench: %d check(s) failed\n", failures);
        return 1;
    }
    return 0;
}
