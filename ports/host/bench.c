/* fxr-bench: the core against OSMesa (llvmpipe on one thread, softpipe) on
 * the standard scenes, in one run; writes docs/performance.md.
 *
 *   fxr-bench [-o OUT.md] [--quick] [--only NAME[,NAME]] [--size WxH]
 *   fxr-bench --cg SCENE WxH ROWS FRAMES   (renders only; run under callgrind)
 *   fxr-bench --rss SCENE WxH ROWS         (prints the process max RSS)
 *   fxr-bench --count [--only NAMES] [--size WxH] [--rows N] [--top N]
 *                                          (make count: callgrind split per scene)
 *   fxr-bench --check-budget FILE [--core-defs DEFS]   (make bench-quick)
 *   fxr-bench --write-budget FILE [--core-defs DEFS] [--cc CC]   (make bench-budget)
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
static unsigned char is_core_fn[MAXNAMES];   /* defined in the core's sources */
static short def_file[MAXNAMES];             /* 1 + the source map that defines it first */
static struct { int id, a, b; } dups[64];    /* a name defined in two files (source map indices) */
static int ndups;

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
        /* `int (name)(...)`: a definition protected from a macro of the same name */
        if (p[1] == '_' || (p[1] >= 'a' && p[1] <= 'z') || (p[1] >= 'A' && p[1] <= 'Z')) {
            const char *q = p + 1;
            while (*q == '_' || (*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9'))
                q++;
            if (q[0] == ')' && q[1] == '(' && q - p - 1 < 96) {
                b = p + 1;
                e = q;
            }
        }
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
        is_core_fn[id] = 1;
        if (!def_file[id])
            def_file[id] = (short)nsrcs;          /* this map is srcs[nsrcs - 1] */
        else if (def_file[id] != nsrcs && ndups < 64) {
            dups[ndups].id = id;
            dups[ndups].a = def_file[id] - 1;
            dups[ndups++].b = nsrcs - 1;
        }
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

/* Where the instructions go: ports/host/bench-categories.txt names, for
   each core source function, the category its instructions are charged to,
   or `caller`: charged to the category of the code that calls (or inlines)
   it, so fxr_shade per vertex is "vertex" and per pixel (from phong_frag) is
   "span".  Code outside the core (libc's memset, compiler helpers) is
   charged to its caller too.  A core function the file does not list is
   *unattributed*, and named: rename or add a function in the core, then add
   it to the file (the check of `make bench`/`bench-quick` fails above 5 %). */
enum { CAT_VERTEX, CAT_SETUP, CAT_SPAN, CAT_CLEAR, CAT_FRAME, NCAT };
static const char *CAT_KEY[NCAT] = { "vertex", "setup", "span", "clear", "frame" };
static const char *CAT_NAME[NCAT] = { "vertex processing + lighting",
                                      "triangle set-up + edge walk (per row, per perspective segment)",
                                      "spans (the per-pixel loops: depth, colour, pack; per-pixel shading)", "band clear",
                                      "per-frame/per-object" };
enum { KIND_CALLER = -1, KIND_UNLISTED = -2, KIND_EXTERNAL = -3 };
#define CATS_FILE "ports/host/bench-categories.txt"
static signed char listed_kind[MAXNAMES];   /* per name id, when listed_set: a category or KIND_CALLER */
static unsigned char listed_set[MAXNAMES];

static void load_categories(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        die("cannot read %s (run from the repository root): %s", path, strerror(errno));
    char l[512];
    int ln = 0;
    while (fgets(l, sizeof l, f)) {
        ln++;
        char *h = strchr(l, '#');
        if (h)
            *h = 0;
        char fn[256], cat[64], extra[8];
        int n = sscanf(l, "%255s %63s %7s", fn, cat, extra);
        if (n <= 0)
            continue;
        if (n != 2)
            die("%s:%d: want `FUNCTION CATEGORY`", path, ln);
        int k = strcmp(cat, "caller") == 0 ? KIND_CALLER : -9;
        for (int c = 0; c < NCAT; c++)
            if (strcmp(cat, CAT_KEY[c]) == 0)
                k = c;
        if (k == -9)
            die("%s:%d: unknown category '%s' (vertex, setup, span, clear, frame or caller)", path, ln, cat);
        char *colon = strchr(fn, ':');
        if (colon && (colon == fn || !colon[1]))
            die("%s:%d: want FUNCTION or FILE:FUNCTION, got '%s'", path, ln, fn);
        int id = name_id(fn);
        if (listed_set[id])
            die("%s:%d: %s is listed twice", path, ln, fn);
        listed_set[id] = 1;
        listed_kind[id] = (signed char)k;
        if (colon) {
            /* a static function whose name another file also uses: its
               lines in that file get the qualified name */
            *colon = 0;
            const char *file = fn, *func = colon + 1;
            int plain = name_id(func), found = 0;
            for (int i = 0; i < nsrcs; i++)
                if (strcmp(srcs[i].rel, file) == 0)
                    for (int l = 0; l < srcs[i].nlines + 2; l++)
                        if (srcs[i].fn[l] == plain) {
                            srcs[i].fn[l] = id;
                            found = 1;
                        }
            if (found)
                is_core_fn[id] = 1;
        }
    }
    fclose(f);
}

/* The id of a compiled function: FILE:NAME when the table qualifies NAME
   for the file callgrind gives (fl=), else NAME. */
static int fn_id(const char *fl, const char *name)
{
    const char *c = NULL, *p = fl;
    while ((p = strstr(p, "core/"))) { c = p; p++; }
    if (c) {
        char q[600];
        snprintf(q, sizeof q, "%s:%s", c, name);
        for (int i = 0; i < nnames; i++)
            if (listed_set[i] && strcmp(names[i], q) == 0)
                return i;
    }
    return name_id(name);
}

static int kind_of(int id)
{
    if (id < 0)
        return KIND_EXTERNAL;
    if (listed_set[id])
        return listed_kind[id];
    return is_core_fn[id] ? KIND_UNLISTED : KIND_EXTERNAL;
}

/* Who pays for a line of source function src (-1: not a core function's
   line) compiled into function fn: a category, NCAT + id (an unlisted core
   function), or -1 (a helper's own body: counted at its call sites). */
static int owner_of(int src, int fn)
{
    int k = kind_of(src);
    if (k >= 0)
        return k;
    if (k == KIND_UNLISTED)
        return NCAT + src;
    k = kind_of(fn);
    if (k >= 0)
        return k;
    if (k == KIND_UNLISTED)
        return NCAT + fn;
    return -1;
}

typedef struct {
    int ok;
    double total;                 /* Ir of all collected frames */
    double cat[NCAT], unattributed;   /* unattributed = total - sum of cat */
    double unlisted[MAXNAMES];    /* per core function missing from CATS_FILE */
    double self[MAXNAMES];        /* per source function (inline-aware) */
    uint32_t tris_in, tris_drawn, pixels, verts, crc;   /* the child's stats line */
    int frames;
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
    char fl[4096] = "", cur[4096] = "", cfl[4096] = "";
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
            /* the payer of this line: its own source function, else the
               compiled function it was inlined into (owner_of) */
            int owner = owner_of(src, fn);
            if (after_calls) {
                after_calls = 0;
                /* inclusive cost of a call to a helper (`caller` or outside
                   the core): charged to the calling line's payer; the
                   helper's own lines pay nothing (owner -1), so nothing
                   counts twice unless a helper calls a listed function */
                int k = kind_of(cfn);
                if (owner >= 0 && (k == KIND_CALLER || k == KIND_EXTERNAL)) {
                    if (owner < NCAT)
                        r->cat[owner] += ir;
                    else
                        r->unlisted[owner - NCAT] += ir;
                }
                continue;
            }
            r->self[src >= 0 ? src : (fn >= 0 ? fn : name_id("?"))] += ir;
            if (owner >= 0) {
                if (owner < NCAT)
                    r->cat[owner] += ir;
                else
                    r->unlisted[owner - NCAT] += ir;
            }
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
            fn = fn_id(fl, base_name(line + 3));
            scpy(cur, sizeof cur, fl);
            sm = find_src(cur);
        } else if (strncmp(line, "cfl=", 4) == 0 || strncmp(line, "cfi=", 4) == 0) {
            scpy(cfl, sizeof cfl, line + 4);
        } else if (strncmp(line, "cfn=", 4) == 0) {
            cfn = fn_id(cfl[0] ? cfl : fl, base_name(line + 4));   /* no cfl=: the caller's file */
            cfl[0] = 0;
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

static const char *fmt_count(char *b, size_t n, double v);

/* One callgrind measurement: `fxr-bench --cg SCENE WxH ROWS FRAMES` under
   valgrind, counting only inside fxr_render. */
typedef struct {
    const char *scene;
    int w, h, rows, frames;
    cg_result *r;
    int elsewhere;          /* run from / with an empty environment (PATH only) */
    char out[512], log[512];
    pid_t pid;
} cg_job;

static void cg_job_start(cg_job *j, const char *tmpdir, int seq)
{
    memset(j->r, 0, sizeof *j->r);
    snprintf(j->out, sizeof j->out, "%s/cg.%d.%d.out", tmpdir, (int)getpid(), seq);
    snprintf(j->log, sizeof j->log, "%s/cg.%d.%d.log", tmpdir, (int)getpid(), seq);
    char cmd[16384], scene[4096];
    if (!j->elsewhere || !realpath(j->scene, scene))
        scpy(scene, sizeof scene, j->scene);
    snprintf(cmd, sizeof cmd, "exec valgrind --tool=callgrind --callgrind-out-file='%s' --toggle-collect=fxr_render "
             "--compress-strings=no --compress-pos=no '%s' --cg '%s' %dx%d %d %d >'%s' 2>&1",
             j->out, self_exe, scene, j->w, j->h, j->rows, j->frames, j->log);
    if (strlen(cmd) + 1 >= sizeof cmd)
        die("callgrind command line too long");
    fflush(NULL);
    j->pid = fork();
    if (j->pid < 0)
        die("fork: %s", strerror(errno));
    if (j->pid == 0) {
        if (j->elsewhere) {
            /* another directory and an empty environment (PATH kept): the
               count must not depend on either */
            char path[4096];
            scpy(path, sizeof path, getenv("PATH") ? getenv("PATH") : "/usr/bin:/bin");
            if (chdir("/") || clearenv() || setenv("PATH", path, 1))
                _exit(126);
        }
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
}

static void cg_job_finish(cg_job *j, int status)
{
    cg_result *r = j->r;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        snprintf(r->err, sizeof r->err, "valgrind failed (see %s)", j->log);
        return;
    }
    cg_parse(j->out, r);
    FILE *lf = fopen(j->log, "r");
    char l[1024];
    int got = 0;
    while (lf && fgets(l, sizeof l, lf))
        if (sscanf(l, "fxr-bench-cg frames=%d triangles=%u drawn=%u pixels_drawn=%u verts=%u crc=%x", &r->frames,
                   &r->tris_in, &r->tris_drawn, &r->pixels, &r->verts, &r->crc) == 6)
            got = 1;
    if (lf)
        fclose(lf);
    if (r->ok && !got) {
        r->ok = 0;
        snprintf(r->err, sizeof r->err, "no stats line from the --cg run (see %s)", j->log);
    }
    if (r->ok) {
        int frames = j->frames;
        r->total /= frames;
        r->unattributed /= frames;
        for (int c = 0; c < NCAT; c++)
            r->cat[c] /= frames;
        for (int i = 0; i < nnames; i++) {
            r->self[i] /= frames;
            r->unlisted[i] /= frames;
        }
        remove(j->out);
        remove(j->log);
    }
}

/* Runs the jobs, `parallel` valgrind processes at a time; the outputs are
   parsed here, one after the other (the name table is this process's). */
static void cg_run_jobs(cg_job *jobs, int n, int parallel, const char *tmpdir)
{
    static int seq;
    int next = 0, running = 0;
    if (parallel < 1)
        parallel = 1;
    while (next < n || running) {
        while (next < n && running < parallel)
            cg_job_start(&jobs[next++], tmpdir, seq++), running++;
        int status;
        pid_t p = wait(&status);
        if (p < 0)
            die("wait: %s", strerror(errno));
        for (int i = 0; i < next; i++)
            if (jobs[i].pid == p) {
                jobs[i].pid = 0;
                cg_job_finish(&jobs[i], status);
                running--;
            }
    }
}

static void run_callgrind(const char *scene, int w, int h, int rows, int frames, const char *tmpdir, cg_result *r)
{
    cg_job j;
    memset(&j, 0, sizeof j);
    j.scene = scene; j.w = w; j.h = h; j.rows = rows; j.frames = frames; j.r = r;
    cg_run_jobs(&j, 1, 1, tmpdir);
}

/* Core functions that cost instructions without a category: "a 1.2 M, b 30 k". */
static void unlisted_list(char *b, size_t n, const cg_result *c)
{
    b[0] = 0;
    size_t k = 0;
    char v[32];
    for (int i = 0; i < nnames && k + 1 < n; i++)
        if (c->unlisted[i] != 0)
            k += (size_t)snprintf(b + k, n - k, "%s%s %s", k ? ", " : "", names[i], fmt_count(v, sizeof v, c->unlisted[i]));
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
    /* the frame's CRC-32 (the firmware's) when the band is the whole frame:
       computed after the render, outside what callgrind collects */
    uint32_t crc = 0;
    if (tb.t.band.height >= h)
        crc = fxr_fw_crc32(0, tb.color, (uint32_t)r.color_bytes);
    printf("fxr-bench-cg frames=%d triangles=%u drawn=%u pixels_drawn=%u verts=%u crc=%08x\n", frames, st.triangles_in,
           st.triangles_drawn, st.pixels_drawn, L.nverts, crc);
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
    double bytes_per_vertex;     /* of the scene's first object, fastest mode, full frame */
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

/* A private directory for callgrind's files (absolute: a job may run from /). */
static void make_tmpdir(char *out, size_t n)
{
    const char *tmp = getenv("TMPDIR");
    char t[512];
    snprintf(t, sizeof t, "%s/fxr-bench.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(t))
        die("mkdtemp %s: %s", t, strerror(errno));
    char abs[4096];
    if (!realpath(t, abs))
        die("realpath %s: %s", t, strerror(errno));
    scpy(out, n, abs);
}

static void first_line_of(const char *cmd, char *b, size_t n)
{
    snprintf(b, n, "unknown");
    fflush(NULL);
    FILE *p = popen(cmd, "r");
    if (!p)
        return;
    if (fgets(b, (int)n, p))
        b[strcspn(b, "\n")] = 0;
    pclose(p);
}

/* ---- make count: the instruction split for daily use ---------------------- */

static int scene_index(const char *name)
{
    for (int i = 0; i < NSCENES; i++)
        if (strcmp(SCENES[i].name, name) == 0)
            return i;
    return -1;
}

static void count_row(const char *name, const char *mode, const cg_result *c, const cg_result *full)
{
    char a[32], b[32], d[32], e[32], f[32], g[32], u[32];
    double drawn = full->tris_drawn ? full->tris_drawn : 1, px = full->pixels ? full->pixels : 1;
    printf("%-8s %-6s %9s %9s %7.0f %9s %7.0f %9s %7.1f %8s %8s %9s\n", name, mode, fmt_count(a, sizeof a, c->total),
           fmt_count(b, sizeof b, c->cat[CAT_VERTEX]), c->cat[CAT_VERTEX] / (full->verts ? full->verts : 1),
           fmt_count(d, sizeof d, c->cat[CAT_SETUP]), c->cat[CAT_SETUP] / drawn, fmt_count(e, sizeof e, c->cat[CAT_SPAN]),
           c->cat[CAT_SPAN] / px, fmt_count(f, sizeof f, c->cat[CAT_CLEAR]), fmt_count(g, sizeof g, c->cat[CAT_FRAME]),
           fmt_count(u, sizeof u, c->unattributed));
}

/* fxr-bench --count [--only NAMES] [--size WxH] [--rows N] [--top N] */
static int mode_count(int argc, char **argv)
{
    const char *only = "spheres,bunny,phong,fill";
    int w = 320, h = 240, rows = BAND_ROWS, top = 6;
    for (int i = 2; i < argc; i++) {
        if (strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            only = argv[++i];
        else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
            if (!parse_size(argv[++i], &w, &h))
                die("--size wants WxH, got '%s'", argv[i]);
        } else if (strcmp(argv[i], "--rows") == 0 && i + 1 < argc) {
            if ((rows = atoi(argv[++i])) < 1)
                die("--rows wants a band height >= 1, got '%s'", argv[i]);
        } else if (strcmp(argv[i], "--top") == 0 && i + 1 < argc) {
            if ((top = atoi(argv[++i])) < 0)
                die("--top wants a count >= 0, got '%s'", argv[i]);
        } else {
            fprintf(stderr, "usage: fxr-bench --count [--only NAME[,NAME]] [--size WxH] [--rows N] [--top N]\n");
            return 2;
        }
    }
    int sel[NSCENES], nsel = 0;
    char list[512];
    scpy(list, sizeof list, only);
    for (char *t = strtok(list, ","); t; t = strtok(NULL, ",")) {
        int k = scene_index(t);
        if (k < 0)
            die("--only: no scene '%s' (fill, spheres, bunny, phong)", t);
        if (nsel < NSCENES)
            sel[nsel++] = k;
    }
    if (run_cmd("valgrind --version >/dev/null 2>&1"))
        die("valgrind is not installed (scripts/deps test)");
    char tmpdir[4096];
    make_tmpdir(tmpdir, sizeof tmpdir);
    static cg_result res[2 * NSCENES];
    cg_job jobs[2 * NSCENES];
    memset(jobs, 0, sizeof jobs);
    for (int i = 0; i < nsel; i++)
        for (int m = 0; m < 2; m++) {
            cg_job *j = &jobs[2 * i + m];
            j->scene = SCENES[sel[i]].path;
            j->w = w; j->h = h; j->rows = m ? rows : h; j->frames = 1;
            j->r = &res[2 * i + m];
        }
    double t0 = now_ms();
    long np = sysconf(_SC_NPROCESSORS_ONLN);
    cg_run_jobs(jobs, 2 * nsel, np >= 2 ? 2 : 1, tmpdir);
    char rev[64];
    git_rev(rev, sizeof rev);
    printf("fxr count: x86-64 instructions per frame inside fxr_render (callgrind, exact), %dx%d RGB565 + 16-bit depth, "
           "scratch for every vertex; git %s; categories from %s\n", w, h, rev, CATS_FILE);
    printf("%-8s %-6s %9s %9s %7s %9s %7s %9s %7s %8s %8s %9s\n", "scene", "band", "total", "vertex", "/vert", "setup",
           "/tri", "span", "/frag", "clear", "frame", "unattrib");
    int bad = 0;
    for (int i = 0; i < nsel; i++) {
        const cg_result *f = &res[2 * i], *b = &res[2 * i + 1];
        if (!f->ok || !b->ok) {
            printf("%-8s failed: %s\n", SCENES[sel[i]].name, f->ok ? b->err : f->err);
            bad = 1;
            continue;
        }
        count_row(SCENES[sel[i]].name, "full", f, f);
        char mode[16];
        snprintf(mode, sizeof mode, "b%d", rows);
        count_row("", mode, b, f);
    }
    printf("(per vertex: vertex / vertices in the scene; per triangle: set-up / triangles drawn in the full frame; per "
           "fragment: span / fragments written; the band row uses the full frame's divisors)\n");
    for (int i = 0; i < nsel; i++) {
        const cg_result *f = &res[2 * i];
        if (!f->ok)
            continue;
        printf("%s: %u triangles, %u drawn, %u fragments, %u vertices, crc %08x", SCENES[sel[i]].name, f->tris_in,
               f->tris_drawn, f->pixels, f->verts, f->crc);
        if (top > 0) {
            printf("; own instructions by source function:");
            int idx[MAXNAMES], n = 0;
            for (int k = 0; k < nnames; k++)
                if (f->self[k] > 0)
                    idx[n++] = k;
            for (int a = 0; a < n && a < top; a++) {
                int best = a;
                for (int q = a + 1; q < n; q++)
                    if (f->self[idx[q]] > f->self[idx[best]])
                        best = q;
                int t = idx[a]; idx[a] = idx[best]; idx[best] = t;
                char v[32];
                printf("%s %s %s", a ? "," : "", names[idx[a]], fmt_count(v, sizeof v, f->self[idx[a]]));
            }
        }
        printf("\n");
        for (int m = 0; m < 2; m++) {
            char ul[2048];
            unlisted_list(ul, sizeof ul, &res[2 * i + m]);
            if (ul[0])
                printf("  UNATTRIBUTED (%s): core functions not in %s: %s\n", m ? "bands" : "full frame", CATS_FILE, ul);
        }
    }
    /* listed functions the core no longer defines: a rename left behind */
    char stale[2048] = "";
    size_t k = 0;
    for (int i = 0; i < nnames && k + 1 < sizeof stale; i++)
        if (listed_set[i] && !is_core_fn[i])
            k += (size_t)snprintf(stale + k, sizeof stale - k, "%s%s", k ? ", " : "", names[i]);
    if (stale[0])
        printf("note: %s lists functions the core sources do not define (renamed or removed?): %s\n", CATS_FILE, stale);
    for (int i = 0; i < ndups; i++) {
        char qa[400], qb[400];
        snprintf(qa, sizeof qa, "%s:%s", srcs[dups[i].a].rel, names[dups[i].id]);
        snprintf(qb, sizeof qb, "%s:%s", srcs[dups[i].b].rel, names[dups[i].id]);
        int la = 0, lb = 0;
        for (int k = 0; k < nnames; k++) {
            la |= listed_set[k] && strcmp(names[k], qa) == 0;
            lb |= listed_set[k] && strcmp(names[k], qb) == 0;
        }
        if (!la || !lb)
            printf("note: %s is defined in %s and %s: one category for both unless %s lists %s and %s\n",
                   names[dups[i].id], srcs[dups[i].a].rel, srcs[dups[i].b].rel, CATS_FILE, qa, qb);
    }
    printf("fxr count: %d callgrind runs in %.0f s\n", 2 * nsel, (now_ms() - t0) / 1e3);
    rmdir(tmpdir);
    return bad;
}

/* ---- the instruction budget (make bench-quick / make bench-budget) ------- */

typedef struct {
    char scene[512], core_defs[512], measured[1024];
    int w, h, rows;
    double insns, tol_pct;
} budget;

/* Reads FILE: `key value` lines (scene, size, rows, instructions,
   tolerance_pct, core_defs, measured); returns 0, or 1 with err set. */
static int budget_read(const char *path, budget *b, char *err, size_t n)
{
    memset(b, 0, sizeof *b);
    b->tol_pct = -1;
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, n, "%s: %s", path, strerror(errno));
        return 1;
    }
    char l[1200];
    int ln = 0, have = 0;
    while (fgets(l, sizeof l, f)) {
        ln++;
        l[strcspn(l, "\n")] = 0;
        if (l[0] == '#' || l[strspn(l, " \t")] == 0)
            continue;
        char key[32];
        int off = 0;
        if (sscanf(l, "%31s %n", key, &off) != 1) {
            snprintf(err, n, "%s:%d: want `key value`", path, ln);
            fclose(f);
            return 1;
        }
        const char *v = l + off;
        char tail;
        int ok = 1;
        if (strcmp(key, "scene") == 0)
            scpy(b->scene, sizeof b->scene, v), have |= 1;
        else if (strcmp(key, "size") == 0)
            ok = parse_size(v, &b->w, &b->h), have |= 2;
        else if (strcmp(key, "rows") == 0)
            ok = sscanf(v, "%d%c", &b->rows, &tail) == 1 && b->rows >= 1, have |= 4;
        else if (strcmp(key, "instructions") == 0)
            ok = sscanf(v, "%lf%c", &b->insns, &tail) == 1 && b->insns > 0, have |= 8;
        else if (strcmp(key, "tolerance_pct") == 0)
            ok = sscanf(v, "%lf%c", &b->tol_pct, &tail) == 1 && b->tol_pct >= 0 && b->tol_pct <= 100, have |= 16;
        else if (strcmp(key, "core_defs") == 0)
            scpy(b->core_defs, sizeof b->core_defs, v);
        else if (strcmp(key, "measured") == 0)
            scpy(b->measured, sizeof b->measured, v);
        else {
            snprintf(err, n, "%s:%d: unknown key '%s' (scene, size, rows, instructions, tolerance_pct, core_defs, measured)",
                     path, ln, key);
            fclose(f);
            return 1;
        }
        if (!ok) {
            snprintf(err, n, "%s:%d: bad value for %s: '%s'", path, ln, key, v);
            fclose(f);
            return 1;
        }
    }
    fclose(f);
    if (have != 31) {
        snprintf(err, n, "%s: needs scene, size, rows, instructions and tolerance_pct lines", path);
        return 1;
    }
    return 0;
}

static double measure_budget(const budget *b, int twice, char *err, size_t n)
{
    char tmpdir[4096];
    make_tmpdir(tmpdir, sizeof tmpdir);
    static cg_result r[2];
    cg_job j[2];
    memset(j, 0, sizeof j);
    for (int k = 0; k < 2; k++) {
        j[k].scene = b->scene; j[k].w = b->w; j[k].h = b->h; j[k].rows = b->rows; j[k].frames = 1; j[k].r = &r[k];
        j[k].elsewhere = k;
    }
    cg_run_jobs(j, twice ? 2 : 1, 2, tmpdir);
    rmdir(tmpdir);
    for (int k = 0; k < (twice ? 2 : 1); k++)
        if (!r[k].ok) {
            snprintf(err, n, "callgrind: %s", r[k].err);
            return -1;
        }
    if (twice && r[0].total != r[1].total) {
        snprintf(err, n, "the count is not repeatable: %.0f from the repository, %.0f from / with an empty environment",
                 r[0].total, r[1].total);
        return -1;
    }
    return r[0].total;
}

/* fxr-bench --check-budget FILE [--core-defs DEFS] */
static int mode_check_budget(const char *path, const char *core_defs)
{
    budget b;
    char err[1024];
    if (budget_read(path, &b, err, sizeof err))
        die("%s", err);
    if (run_cmd("valgrind --version >/dev/null 2>&1"))
        die("budget: valgrind is not installed (scripts/deps test): the instruction budget cannot be checked");
    if (strcmp(core_defs, b.core_defs) != 0)
        die("budget: %s was measured with CORE_DEFS='%s', this build has CORE_DEFS='%s': the budget holds for that "
            "build only (build without them, or measure a budget for this one: make bench-budget)", path, b.core_defs,
            core_defs);
    double v = measure_budget(&b, 0, err, sizeof err);
    if (v < 0)
        die("budget: %s", err);
    double limit = b.insns * (1 + b.tol_pct / 100);
    double pct = 100 * (v / b.insns - 1);
    printf("fxr-bench: budget %s %dx%d rows=%d: %.0f instructions/frame, budget %.0f (+%.0f %% = %.0f; %s): %+.2f %% -> %s\n",
           b.scene, b.w, b.h, b.rows, v, b.insns, b.tol_pct, limit, b.measured[0] ? b.measured : "no date", pct,
           v > limit ? "FAILED" : "ok");
    if (v > limit) {
        fprintf(stderr, "fxr-bench: BUDGET EXCEEDED: %s %dx%d rows=%d costs %.0f instructions/frame, %.2f %% above the "
                        "budget of %.0f in %s (allowed: +%.0f %%). Find the cause with `make count`; if the rise is "
                        "intended, `make bench-budget` rewrites the budget.\n",
                b.scene, b.w, b.h, b.rows, v, pct, b.insns, path, b.tol_pct);
        return 1;
    }
    if (pct < -b.tol_pct)
        printf("fxr-bench: %.2f %% below the budget: `make bench-budget` lowers it to this measurement\n", -pct);
    return 0;
}

/* fxr-bench --write-budget FILE [--core-defs DEFS] [--cc CC]: measures the
   budget's scene (that of the existing file, else the reference scene at
   320x240 in one full-frame band) twice, from here and from / with an empty
   environment, and rewrites FILE when both agree. */
static int mode_write_budget(const char *path, const char *core_defs, const char *cc)
{
    budget b;
    char err[1024];
    if (budget_read(path, &b, err, sizeof err)) {
        if (access(path, F_OK) == 0)
            die("%s", err);         /* exists but is broken: say so rather than guess */
        memset(&b, 0, sizeof b);
        scpy(b.scene, sizeof b.scene, "examples/spheres.scene");
        b.w = 320; b.h = 240; b.rows = 240; b.tol_pct = 2;
    }
    if (run_cmd("valgrind --version >/dev/null 2>&1"))
        die("valgrind is not installed (scripts/deps test)");
    double v = measure_budget(&b, 1, err, sizeof err);
    if (v < 0)
        die("%s", err);
    char rev[64], date[64], ccv[256], vg[128], cmd[600];
    git_rev(rev, sizeof rev);
    if (run_cmd("git diff --quiet HEAD -- core 2>/dev/null") != 0)
        scpy(rev + strlen(rev), sizeof rev - strlen(rev), " + uncommitted core/ changes");
    time_t now = time(NULL);
    strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&now));
    snprintf(cmd, sizeof cmd, "%s --version 2>/dev/null", cc);
    first_line_of(cmd, ccv, sizeof ccv);
    first_line_of("valgrind --version 2>/dev/null", vg, sizeof vg);
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f)
        die("cannot write %s: %s", tmp, strerror(errno));
    fprintf(f, "# The x86-64 instruction budget of the reference scene, enforced by `make bench-quick`\n"
               "# (part of `make test`): it fails when callgrind's count of fxr_render (one frame, exactly\n"
               "# repeatable) is more than tolerance_pct above `instructions`.  Rewritten from a measurement\n"
               "# by `make bench-budget` (ports/host/bench.c --write-budget); lower it as the core gets faster.\n"
               "# Measured twice (from the repository, and from / with an empty environment): identical.\n"
               "scene %s\nsize %dx%d\nrows %d\ninstructions %.0f\ntolerance_pct %g\ncore_defs %s\nmeasured %s, git %s, %s, %s\n",
            b.scene, b.w, b.h, b.rows, v, b.tol_pct, core_defs, date, rev, ccv, vg);
    if (fclose(f) || rename(tmp, path))
        die("writing %s failed: %s", path, strerror(errno));
    printf("fxr-bench: wrote %s: %s %dx%d rows=%d, %.0f instructions/frame (was %s)\n", path, b.scene, b.w, b.h, b.rows, v,
           b.insns > 0 ? fmt_count(cmd, sizeof cmd, b.insns) : "none");
    return 0;
}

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

/* The firmware figures of the reference scene: the data line scripts/fw-report
   writes into docs/firmware.md, `<!-- fw-reference-data git=REV key=N ... -->`. */
#define FW_DOC "docs/firmware.md"
static char fw_data[2048];
static int fw_data_read;

static const char *fw_data_line(void)
{
    if (!fw_data_read) {
        fw_data_read = 1;
        FILE *f = fopen(FW_DOC, "r");
        char l[2048];
        while (f && fgets(l, sizeof l, f))
            if (strncmp(l, "<!-- fw-reference-data ", 23) == 0)
                scpy(fw_data, sizeof fw_data, l + 23);
        if (f)
            fclose(f);
    }
    return fw_data[0] ? fw_data : NULL;
}

/* The word after `key=` in the data line into out (n bytes); 0 if absent. */
static int fw_word(const char *key, char *out, size_t n)
{
    const char *d = fw_data_line();
    char pat[80];
    snprintf(pat, sizeof pat, "%s=", key);
    const char *p = d ? strstr(d, pat) : NULL;
    if (!p || n == 0)
        return 0;
    p += strlen(pat);
    size_t k = strcspn(p, " \n");
    if (k >= n)
        k = n - 1;
    memcpy(out, p, k);
    out[k] = 0;
    return 1;
}

/* The git tree of core/ checked out, "dirty" with uncommitted core/ changes. */
static void core_tree(char *b, size_t n)
{
    if (run_cmd("git diff --quiet HEAD -- core 2>/dev/null") != 0) {
        snprintf(b, n, "dirty");
        return;
    }
    first_line_of("git rev-parse --short HEAD:core 2>/dev/null", b, n);
}

/* The value of key in the data line (a number), or -1. */
static double fw_value(const char *key, char *rev, size_t n)
{
    const char *d = fw_data_line();
    if (!d)
        return -1;
    if (rev)
        fw_word("git", rev, n);
    char pat[80];
    snprintf(pat, sizeof pat, " %s=", key);
    const char *p = strstr(d, pat);
    return p ? strtod(p + strlen(pat), NULL) : -1;
}

static void target_row(FILE *o, const char *figure, double goal, double v, const char *unit_fmt, const char *note)
{
    char b[64], g[64];
    if (goal >= 1e5)
        fmt_count(g, sizeof g, goal);
    else
        snprintf(g, sizeof g, unit_fmt, goal);
    if (v < 0) {
        fprintf(o, "| %s | <= %s | not measured%s%s | |\n", figure, g, note ? " " : "", note ? note : "");
        return;
    }
    if (v >= 1e5)
        fmt_count(b, sizeof b, v);
    else
        snprintf(b, sizeof b, unit_fmt, v);
    fprintf(o, "| %s | <= %s | %s%s%s | %s |\n", figure, g, b, note ? " " : "", note ? note : "", v <= goal ? "met" : "**not met**");
}

/* Bytes the core keeps per cached vertex of an object in the fastest mode,
   through the public API only: the growth of fxr_render_scratch_bytes when
   the object's mesh gains 64 vertices (same triangles, objects, bands). */
static double bytes_per_vertex(const fxr_scene *s, uint32_t obj, int32_t rows)
{
    if (!s || obj >= s->nobjects || s->nobjects > 64)
        return -1;
    fxr_object objs[64];
    fxr_mesh m = *s->objects[obj].mesh;
    for (uint32_t i = 0; i < s->nobjects; i++)
        objs[i] = s->objects[i];
    fxr_scene t = *s;
    t.objects = objs;
    uint32_t base = fxr_render_scratch_bytes(&t, rows);
    m.nverts += 64;
    objs[obj].mesh = &m;
    uint32_t more = fxr_render_scratch_bytes(&t, rows);
    return more > base ? (more - base) / 64.0 : -1;
}

/* Issue 14's targets table, with this run's figures (x86) and those of the
   last `make firmware-report` (Cortex-M, from docs/firmware.md). */
static void targets_table(FILE *o, const row *rows, int nrows, const row *ref, const char *rev)
{
    const cg_result *c = &ref->cg_full, *cb = &ref->cg_band;
    fprintf(o, "### Targets (issue 14, reference scene %dx%d, RGB565 + 16-bit depth, Gouraud)\n\n", ref->full.w, ref->full.h);
    fprintf(o, "| figure | target | measured | |\n|---|---|---|---|\n");
    double drawn = ref->full.st.triangles_drawn ? ref->full.st.triangles_drawn : 1;
    target_row(o, "x86-64 instructions/frame, full frame (callgrind)", 4.0e6, c->ok ? c->total : -1, "%.0f", NULL);
    target_row(o, "x86-64 instructions/frame, 16-row bands", 4.5e6, cb->ok ? cb->total : -1, "%.0f",
               cb->ok ? NULL : "(not run in --quick mode)");
    target_row(o, "per vertex (transform + light + project)", 250, c->ok ? c->cat[CAT_VERTEX] / ref->nverts : -1, "%.0f", NULL);
    target_row(o, "per drawn triangle (set-up + edge walk)", 350, c->ok ? c->cat[CAT_SETUP] / drawn : -1, "%.0f", NULL);
    target_row(o, "per written fragment (Gouraud + depth span)", 12,
               c->ok ? c->cat[CAT_SPAN] / ref->full.st.pixels_drawn : -1, "%.1f", NULL);
    double pp = -1;
    for (int i = 0; i < nrows; i++)
        if (strcmp(SCENES[rows[i].scene].name, "phong") == 0 && rows[i].cg_done && rows[i].cg_full.ok)
            pp = rows[i].cg_full.cat[CAT_SPAN] / rows[i].full.st.pixels_drawn;
    target_row(o, "per fragment, per-pixel Phong, one light (phong)", 60, pp, "%.0f", pp < 0 ? "(phong not in this run)" : NULL);
    char frev[64] = "", note[160];
    double m4 = fw_value("m4f", frev, sizeof frev), m0 = fw_value("m0plus", NULL, 0);
    double mb = fw_value("microbit160", NULL, 0), mf = fw_value("m0plus160full", NULL, 0);
    char fcore[64] = "", ccore[64] = "";
    core_tree(ccore, sizeof ccore);
    fw_word("core", fcore, sizeof fcore);
    (void)rev;
    if (fw_data_line())
        snprintf(note, sizeof note, "(%s, git `%s`%s)", FW_DOC, frev,
                 strcmp(fcore, ccore) == 0 && strcmp(ccore, "dirty") != 0 ? ", the same core/ as this run"
                                                                            : ", **core/ differs from this run's**");
    else
        snprintf(note, sizeof note, "(`make firmware-report` writes it to %s)", FW_DOC);
    target_row(o, "Cortex-M4F instructions/frame (QEMU mps2-an386)", 4.5e6, m4, "%.0f", note);
    target_row(o, "Cortex-M0+ instructions/frame, full vertex scratch (Thumb-1 binary on mps2-an385)", 12e6, m0, "%.0f", note);
    target_row(o, "16 KB Cortex-M0 (microbit, 160x120, 16-row bands, 1 KiB scratch) / M0+ full scratch, instructions/frame", 3,
               mb > 0 && mf > 0 ? mb / mf : -1, "%.2fx", note);
    target_row(o, "bytes per cached vertex (Gouraud object, `fxr_render_scratch_bytes` per added vertex)", 24,
               ref->bytes_per_vertex, "%.0f", NULL);
    fprintf(o, "\n");
}

/* Issue 18's cost of a textured fragment: the tables `make tex-cost` writes
   to TEXCOST_FILE (tools/texcost/report.sh: x86 callgrind, Cortex-M4F and
   M0+ under QEMU), copied with where they come from.  Not measured here:
   the firmware part builds eight images and runs QEMU (a few minutes). */
#define TEXCOST_FILE "tools/texcost/results.md"
static void texcost_section(FILE *o)
{
    fprintf(o, "## Textured fragments (issue 18)\n\n");
    FILE *f = fopen(TEXCOST_FILE, "r");
    char l[4096], rev[64] = "", tree[64] = "", date[64] = "", ccore[64] = "";
    int have_data = 0;
    if (f && fgets(l, sizeof l, f) && sscanf(l, "<!-- texcost-data git=%63s core=%63s date=%63s", rev, tree, date) == 3)
        have_data = 1;
    if (!have_data) {
        fprintf(o, "Not measured: %s is missing or has no data line; `make tex-cost` measures the instructions per "
                   "textured fragment on x86, Cortex-M4F and M0+ and writes it, and `make bench` copies it here.\n\n",
                TEXCOST_FILE);
        if (f)
            fclose(f);
        return;
    }
    core_tree(ccore, sizeof ccore);
    fprintf(o, "Instructions per written fragment of one 320 x 240 frame, RGB565 colour + 16-bit depth, one RGB565 "
               "texture (examples/textures/bricks.png, 64 x 64, repeat) modulated with the Gouraud colour, for the "
               "four scenes of tools/texcost/: `nearest` and `linear` (bilinear) on a quad filling the frame and facing "
               "the camera (constant w: affine spans), `nearest-persp` and `linear-persp` on a ground plane at a "
               "grazing angle (perspective-correct: the span is cut into segments, affine or quadratic in x). Columns: fragments written (the frame's "
               "`fxr_stats.pixels_drawn`); instructions in raster_tex.c's span loops (its `rows*` functions: per-row "
               "set-up and the per-pixel loop); in the whole textured path (`fxr_tex_triangle` inclusive: triangle "
               "set-up, perspective segments, loops, helpers); in the frame (clear, vertices, everything); each per "
               "fragment.\n\n"
               "x86-64: callgrind on `fxr-report-probe --rgb565` (the full core). Cortex-M4F and M0+: the same scenes "
               "baked by fxr-bake into firmware (ports/fw/texcost.mk: one full-frame band, full vertex scratch, the "
               "scene's pruned core), counted by the QEMU instruction-count plugin (tools/texcost/measure-fw.sh: the "
               "loops by address range, `fxr_tex_triangle` from its entry to its return site, the frame between the "
               "firmware's markers, band CRC callbacks excluded); the M0+ figures are a `-mcpu=cortex-m0plus` "
               "Thumb-1 binary run on mps2-an385. Every firmware image printed the CRC and fragment count of the "
               "host build of the same image and of fxr-report-probe: the same pixels on all three.\n\n"
               "(Copied from %s, written by `make tex-cost` at git `%s` on %s, core/ tree `%s`%s. `make bench` does not "
               "run it (it builds eight firmware images and runs QEMU): run `make tex-cost` first to refresh it.)\n\n",
            TEXCOST_FILE, rev, date, tree,
            strcmp(tree, ccore) == 0 && strcmp(ccore, "dirty") != 0 ? ": the same core/ as this run"
                                                                    : ": **core/ differs from this run's**");
    while (fgets(l, sizeof l, f))
        fputs(l, o);   /* ### one table per target */
    fclose(f);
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
        if (c->ok)
            fprintf(o, "| all instructions per fragment written | %.0f | | | |\n", c->total / ref->full.st.pixels_drawn);
        fprintf(o, "\n");
        targets_table(o, rows, nrows, ref, rev);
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
                   "vertex is *vertex* and per pixel (per-pixel Phong) is *spans*; the table is "
                   "ports/host/bench-categories.txt, and a core function it does not list is *unattributed* "
                   "(named below the table). `make count` prints the same split in 20 s.\n\n");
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
            char ul[2048];
            unlisted_list(ul, sizeof ul, c);
            if (ul[0])
                fprintf(o, "**%s, unattributed**: core functions not in %s (add them): %s.\n\n", SCENES[r->scene].name,
                        CATS_FILE, ul);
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
               "scratch `fxr_render_scratch_bytes(scene, band rows)`: the fastest mode); the scene's const data (Q16.16 positions, Q1.14 normals, "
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
    fprintf(o, "\nBytes per vertex of the scratch (its growth per added vertex of the first object):");
    for (int i = 0; i < nrows; i++)
        if (rows[i].size == 0)
            fprintf(o, " %s %.0f;", SCENES[rows[i].scene].name, rows[i].bytes_per_vertex);
    fprintf(o, " any smaller scratch also works (render.h: without the per-triangle links, with room for the "
               "largest object, or a direct-mapped vertex cache) at the cost of repeated work.\n\n");

    /* the reference scene on the MCUs: the section of docs/firmware.md
       between the fw-reference markers (scripts/fw-report) */
    FILE *fw = fopen(FW_DOC, "r");
    int on = 0, found = 0;
    char l[4096];
    while (fw && fgets(l, sizeof l, fw)) {
        if (strncmp(l, "<!-- fw-reference:begin", 23) == 0) { on = found = 1; continue; }
        if (strncmp(l, "<!-- fw-reference:end", 21) == 0) break;
        if (on && strncmp(l, "<!-- ", 5) != 0)
            fputs(l, o);
    }
    if (fw)
        fclose(fw);
    if (found)
        fprintf(o, "(Copied from %s, written by `make firmware-report`: it is as recent as that run, stated above.)\n\n", FW_DOC);
    else
        fprintf(o, "## Reference scene on Cortex-M\n\nNot in %s: `make firmware-report` measures the reference scene on "
                   "Cortex-M4F and M0+ under QEMU (ports/fw/reference.mk) and `make bench` then copies its section here.\n\n", FW_DOC);
    texcost_section(o);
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
    map_dir("core/src");
    map_dir("core/include/fxr");
    if (nsrcs == 0)
        die("run from the repository root (core/src not found)");
    load_categories(CATS_FILE);
    if (argc > 1 && strcmp(argv[1], "--count") == 0)
        return mode_count(argc, argv);
    if (argc > 1 && (strcmp(argv[1], "--check-budget") == 0 || strcmp(argv[1], "--write-budget") == 0)) {
        const char *defs = "", *cc = "cc";
        int i = 3;
        for (; i + 1 < argc; i += 2)
            if (strcmp(argv[i], "--core-defs") == 0)
                defs = argv[i + 1];
            else if (strcmp(argv[i], "--cc") == 0)
                cc = argv[i + 1];
            else
                break;
        if (argc < 3 || i != argc) {
            fprintf(stderr, "usage: fxr-bench --check-budget|--write-budget FILE [--core-defs DEFS] [--cc CC]\n");
            return 2;
        }
        /* CORE_DEFS as make passes it: surrounding blanks do not count */
        char d[512];
        scpy(d, sizeof d, defs + strspn(defs, " \t"));
        for (size_t k = strlen(d); k && (d[k - 1] == ' ' || d[k - 1] == '\t'); k--)
            d[k - 1] = 0;
        return argv[1][2] == 'c' ? mode_check_budget(argv[2], d) : mode_write_budget(argv[2], d, cc);
    }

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
                            "       fxr-bench --cg SCENE WxH ROWS FRAMES | --rss SCENE WxH ROWS\n"
                            "       fxr-bench --count [--only NAME[,NAME]] [--size WxH] [--rows N] [--top N]\n"
                            "       fxr-bench --check-budget|--write-budget FILE [--core-defs DEFS] [--cc CC]\n");
            return 2;
        }
    }
    if (quick && strcmp(out_path, "docs/performance.md") == 0)
        out_path = "build/bench-quick.md";
    load_start = loadavg1();
    /* callgrind's files go to a private directory, removed at the end */
    char tmpdir[4096];
    make_tmpdir(tmpdir, sizeof tmpdir);
    int have_valgrind = run_cmd("valgrind --version >/dev/null 2>&1") == 0;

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
            r->bytes_per_vertex = bytes_per_vertex(&L.b.scene, 0, h);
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
                if (r->cg_full.ok) {
                    char ul[2048];
                    unlisted_list(ul, sizeof ul, &r->cg_full);
                    check(fabs(r->cg_full.unattributed) < 0.05 * r->cg_full.total,
                          "%s: %.0f of %.0f instructions not attributed to a category (core functions not in %s: %s)",
                          bs->name, r->cg_full.unattributed, r->cg_full.total, CATS_FILE, ul[0] ? ul : "none; a helper "
                          "calls a listed function, which counts it twice");
                }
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
