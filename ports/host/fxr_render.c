/* fxr-render: scene file in; the core's frame (and optionally the OSMesa
 * reference and their comparison) out.  Contract in docs/host-port.md:
 *
 *   fxr-render SCENE [-o OUT.png] [--depth-out DEPTH.png] [--format rgb565|rgb888]
 *              [--ref osmesa] [--ref-out REF.png] [--diff-out DIFF.png] [--json]
 *              [--frames N] [--tol LEVELS] [--ref-depth-out REFDEPTH.png] [--compact]
 *
 * --compact renders the meshes in the core's compact form (int16 positions
 * and normals, fxr_mesh.positions16), as fxr-bake --compact bakes them.
 *
 * Exit 0 ok; 2 bad input (one message naming the file and line); 1 any other
 * failure.  Files are written only after everything succeeded, each to a
 * temporary name first and renamed into place, so a failed run leaves no
 * file (and no half-written one).
 */
#define _XOPEN_SOURCE 700   /* realpath */
#include "core_bridge.h"
#include "image.h"
#include "ref.h"
#include "scene.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The core side (ports/hosted/core_bridge.c) is linked when it exists; a
   build without it says so instead of failing to link. */
#pragma weak fxr_bridge_render

static void usage(FILE *to)
{
    fprintf(to,
            "usage: fxr-render SCENE [-o OUT.png] [--depth-out DEPTH.png] [--format rgb565|rgb888]\n"
            "                  [--ref osmesa] [--ref-out REF.png] [--diff-out DIFF.png] [--json]\n"
            "                  [--frames N] [--tol LEVELS] [--ref-depth-out REFDEPTH.png] [--compact]\n");
}

/* Prints s as a JSON string literal. */
static void json_str(const char *s)
{
    putchar('"');
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') printf("\\%c", c);
        else if (c < 0x20) printf("\\u%04x", c);
        else putchar(c);
    }
    putchar('"');
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

/* Canonical "DIR/NAME" of path in out (DIR through realpath), or 0 when
   its directory does not exist (the path can then only be compared as a
   string). */
static int canonical(const char *path, char *out, size_t outlen)
{
    char dir[PATH_MAX], real[PATH_MAX];
    const char *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    size_t dl = slash ? (size_t)(slash - path) : 1;
    if (dl >= sizeof dir)
        return 0;
    if (slash) {
        memcpy(dir, path, dl);
        dir[dl] = '\0';
        if (dl == 0)
            strcpy(dir, "/");
    } else {
        strcpy(dir, ".");
    }
    if (!realpath(dir, real))
        return 0;
    return snprintf(out, outlen, "%s/%s", real, name) < (int)outlen;
}

/* Whether paths a and b name the same file: the same string, the same
   existing file (device and inode: hard links, symbolic links), or the same
   name in the same directory however the directory is spelled. */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    char ca[PATH_MAX + 256], cb[PATH_MAX + 256];
    if (!strcmp(a, b))
        return 1;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    return canonical(a, ca, sizeof ca) && canonical(b, cb, sizeof cb) && !strcmp(ca, cb);
}

typedef struct {
    const char *final;
    char tmp[4200];
    int written;
} output;

/* Removes the temporary files of outputs[0..n). */
static void discard(output *o, int n)
{
    for (int i = 0; i < n; i++)
        if (o[i].written)
            unlink(o[i].tmp);
}

int main(int argc, char **argv)
{
    const char *scene_path = NULL, *out_path = NULL, *depth_path = NULL, *ref_name = NULL;
    const char *ref_out = NULL, *diff_out = NULL, *ref_depth_out = NULL;
    int format = 0, json = 0, frames = 1, tol = 2, compact = 0;
    /* Every option at most once: a second -o would silently win over the
       first. */
    static const char *const once[] = {"-o", "--depth-out", "--ref", "--ref-out", "--diff-out", "--ref-depth-out",
                                       "--format", "--frames", "--tol", "--json", "--compact"};
    int seen[sizeof once / sizeof *once] = {0};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = 1;
        for (size_t k = 0; k < sizeof once / sizeof *once; k++)
            if (!strcmp(a, once[k]) && seen[k]++) {
                fprintf(stderr, "fxr-render: %s given twice\n", a);
                return 2;
            }
        if (!strcmp(a, "-o")) out_path = v;
        else if (!strcmp(a, "--depth-out")) depth_path = v;
        else if (!strcmp(a, "--ref")) ref_name = v;
        else if (!strcmp(a, "--ref-out")) ref_out = v;
        else if (!strcmp(a, "--diff-out")) diff_out = v;
        else if (!strcmp(a, "--ref-depth-out")) ref_depth_out = v;
        else if (!strcmp(a, "--format")) {
            if (v && !strcmp(v, "rgb888")) format = 0;
            else if (v && !strcmp(v, "rgb565")) format = 1;
            else {
                fprintf(stderr, "fxr-render: --format takes rgb565 or rgb888\n");
                return 2;
            }
        } else if (!strcmp(a, "--frames")) {
            if (!v || parse_int(v, 1, 100000, &frames)) {
                fprintf(stderr, "fxr-render: --frames takes a count 1..100000\n");
                return 2;
            }
        } else if (!strcmp(a, "--tol")) {
            if (!v || parse_int(v, 0, 255, &tol)) {
                fprintf(stderr, "fxr-render: --tol takes a level 0..255\n");
                return 2;
            }
        } else if (!strcmp(a, "--json")) {
            takes = 0;
            json = 1;
        } else if (!strcmp(a, "--compact")) {
            takes = 0;
            compact = 1;
        } else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage(stdout);
            return fflush(stdout) || ferror(stdout) ? 1 : 0;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "fxr-render: unknown option '%s' (fxr-render --help lists them)\n", a);
            return 2;
        } else {
            takes = 0;
            if (scene_path) {
                fprintf(stderr, "fxr-render: more than one scene ('%s', '%s')\n", scene_path, a);
                return 2;
            }
            scene_path = a;
        }
        if (takes) {
            if (!v) {
                fprintf(stderr, "fxr-render: %s needs a value\n", a);
                return 2;
            }
            i++;
        }
    }
    if (!scene_path) {
        usage(stderr);
        return 2;
    }
    if (ref_name && strcmp(ref_name, "osmesa") != 0) {
        fprintf(stderr, "fxr-render: unknown reference '%s' (available: osmesa)\n", ref_name);
        return 2;
    }
    if ((ref_out || diff_out || ref_depth_out) && !ref_name) {
        fprintf(stderr, "fxr-render: --ref-out, --ref-depth-out and --diff-out need --ref osmesa\n");
        return 2;
    }
    /* Two outputs naming one file would leave only the last written (and
       -o x --depth-out x a depth image under the colour name); an output
       naming the scene would overwrite the input. */
    {
        const char *names[] = {"-o", "--depth-out", "--ref-out", "--diff-out", "--ref-depth-out", "the scene"};
        const char *paths[] = {out_path, depth_path, ref_out, diff_out, ref_depth_out, scene_path};
        for (int a = 0; a < 5; a++)
            for (int b = a + 1; b < 6; b++)
                if (paths[a] && paths[b] && same_file(paths[a], paths[b])) {
                    fprintf(stderr, "fxr-render: %s and %s name the same file (%s)\n", names[a], names[b], paths[b]);
                    return 2;
                }
    }

    char err[1024] = "";
    fxr_host_scene *s = calloc(1, sizeof *s);
    if (!s) {
        fprintf(stderr, "fxr-render: out of memory\n");
        return 1;
    }
    int rc = fxr_host_scene_load(s, scene_path, err, sizeof err);
    if (rc) {
        fprintf(stderr, "%s\n", err);
        free(s);
        return rc;
    }
    s->compact = compact;
    int w = s->width, h = s->height;
    size_t npx = (size_t)w * (size_t)h;
    uint8_t *rgb = malloc(npx * 3), *ref_rgb = NULL, *diff = NULL;
    uint16_t *depth = malloc(npx * sizeof *depth);
    double *times = calloc((size_t)frames, sizeof *times);
    fxr_ref_image ref;
    memset(&ref, 0, sizeof ref);
    fxr_bridge_stats st;
    memset(&st, 0, sizeof st);
    fxr_cmp cmp;
    memset(&cmp, 0, sizeof cmp);
    output outs[5];
    int nout = 0;
    memset(outs, 0, sizeof outs);
    if (!rgb || !depth || !times) {
        fprintf(stderr, "fxr-render: out of memory for a %dx%d frame\n", w, h);
        rc = 1;
        goto done;
    }

    /* The core. */
    if (!fxr_bridge_render) {
        fprintf(stderr, "fxr-render: built without the core bridge (ports/hosted/core_bridge.c is missing): cannot render with the core\n");
        rc = 1;
        goto done;
    }
    for (int f = 0; f < frames; f++) {
        err[0] = '\0';
        rc = fxr_bridge_render(s, format, rgb, depth, &st, err, sizeof err);
        if (rc) {
            /* fxr_bridge_render does not know the file name: it names the
               line as "scene:LINE: ..."; make it "FILE:LINE: ...". */
            if (!strncmp(err, "scene:", 6))
                fprintf(stderr, "%s:%s\n", scene_path, err + 6);
            else
                fprintf(stderr, "%s: %s\n", scene_path, err[0] ? err : "the core could not render the scene");
            rc = rc == 2 ? 2 : 1;
            goto done;
        }
        times[f] = st.render_ms;
    }
    qsort(times, (size_t)frames, sizeof *times, cmp_double);
    st.render_ms = times[frames / 2];

    /* The reference and the comparison. */
    if (ref_name) {
        rc = fxr_ref_render(ref_name, s, frames, &ref, err, sizeof err);
        if (rc) {
            fprintf(stderr, "%s: reference: %s\n", scene_path, err);
            goto done;
        }
        ref_rgb = malloc(npx * 3);
        diff = diff_out ? malloc(npx * 3) : NULL;
        if (!ref_rgb || (diff_out && !diff)) {
            fprintf(stderr, "fxr-render: out of memory\n");
            rc = 1;
            goto done;
        }
        for (size_t i = 0; i < npx; i++)
            for (int c = 0; c < 3; c++) {
                unsigned v = ref.rgba[4 * i + (size_t)c];
                if (format == 1) {
                    /* Compare like with like: the reference through the same
                       RGB565 quantization (round to nearest) and the 8-bit
                       expansion by bit replication. */
                    if (c == 1) {
                        unsigned g6 = (v * 63 + 127) / 255;
                        v = (g6 << 2) | (g6 >> 4);
                    } else {
                        unsigned r5 = (v * 31 + 127) / 255;
                        v = (r5 << 3) | (r5 >> 2);
                    }
                }
                ref_rgb[3 * i + (size_t)c] = (uint8_t)v;
            }
        uint8_t clear8[3];
        for (int c = 0; c < 3; c++) {
            /* The clear colour as both sides store it (GL rounds to nearest). */
            unsigned v = (unsigned)(s->clear[c] * 255.0 + 0.5);
            if (format == 1) {
                unsigned q = c == 1 ? (v * 63 + 127) / 255 : (v * 31 + 127) / 255;
                v = c == 1 ? (q << 2) | (q >> 4) : (q << 3) | (q >> 2);
            }
            clear8[c] = (uint8_t)v;
        }
        rc = fxr_img_compare(rgb, depth, ref_rgb, ref.depth, w, h, s->depth_enabled, clear8, tol, &cmp, diff, err, sizeof err);
        if (rc) {
            fprintf(stderr, "fxr-render: %s\n", err);
            rc = 1;
            goto done;
        }
    }

    /* Everything rendered: write each file under a temporary name, then
       rename them all into place. */
    {
        const char *paths[5] = {out_path, depth_path, ref_name ? ref_out : NULL, ref_name ? diff_out : NULL,
                                ref_name ? ref_depth_out : NULL};
        for (int k = 0; k < 5; k++) {
            if (!paths[k])
                continue;
            output *o = &outs[nout++];
            o->final = paths[k];
            if (snprintf(o->tmp, sizeof o->tmp, "%s.tmp-%ld", paths[k], (long)getpid()) >= (int)sizeof o->tmp) {
                fprintf(stderr, "fxr-render: output path too long: %s\n", paths[k]);
                rc = 1;
                goto done;
            }
            int wr;
            if (k == 0) wr = fxr_img_write_rgb(o->tmp, o->final, rgb, w, h, err, sizeof err);
            else if (k == 1) wr = fxr_img_write_gray16(o->tmp, o->final, depth, w, h, err, sizeof err);
            else if (k == 2) wr = fxr_img_write_rgb(o->tmp, o->final, ref_rgb, w, h, err, sizeof err);
            else if (k == 3) wr = fxr_img_write_rgb(o->tmp, o->final, diff, w, h, err, sizeof err);
            else wr = fxr_img_write_gray16(o->tmp, o->final, ref.depth, w, h, err, sizeof err);
            o->written = 1;   /* a failed writer may have created the file */
            if (wr) {
                fprintf(stderr, "fxr-render: cannot write %s\n", err);
                rc = 1;
                goto done;
            }
        }
    }

    /* The report, before the files move into place: when stdout cannot take
       it (a full disk, a closed pipe) the run fails and leaves nothing. */
    if (json) {
        printf("{\"scene\": ");
        json_str(scene_path);
        printf(", \"width\": %d, \"height\": %d, \"format\": \"%s\", \"frames\": %d, "
               "\"triangles\": %u, \"pixels_drawn\": %u, \"render_ms\": %.4f",
               w, h, format ? "rgb565" : "rgb888", frames, st.triangles, st.pixels_drawn, st.render_ms);
        if (ref_name) {
            printf(", \"ref\": ");
            json_str(ref_name);
            printf(", \"ref_renderer\": ");
            json_str(ref.renderer);
            printf(", \"ref_ms\": %.4f, \"psnr_db\": %.3f, \"rmse\": %.4f, "
                   "\"max_abs\": %.0f, \"max_abs_x\": %d, \"max_abs_y\": %d, \"tol\": %d, \"over_tol_pct\": %.4f, "
                   "\"covered_core\": %ld, \"covered_ref\": %ld, \"coverage_mismatch_px\": %ld, "
                   "\"coverage_mismatch_pct\": %.4f, \"core_only_px\": %ld, \"ref_only_px\": %ld, "
                   "\"depth_compared\": %s, \"depth_max_lsb\": %.0f, \"depth_mean_lsb\": %.4f, "
                   "\"depth_p99_lsb\": %.0f, \"depth_over2_pct\": %.4f",
                   ref.ms, cmp.psnr_db, cmp.rmse, cmp.max_abs, cmp.max_x, cmp.max_y, tol,
                   cmp.over_tol_pct, cmp.covered_a, cmp.covered_b, cmp.coverage_mismatch_px, cmp.coverage_mismatch_pct,
                   cmp.a_only, cmp.b_only, s->depth_enabled ? "true" : "false", cmp.depth_max_lsb, cmp.depth_mean_lsb,
                   cmp.depth_p99_lsb, cmp.depth_over2_pct);
        }
        printf("}\n");
    } else {
        printf("%s: %dx%d, %u triangles, %u pixels drawn, core %.3f ms", scene_path, w, h, st.triangles, st.pixels_drawn, st.render_ms);
        if (ref_name)
            printf("; vs %s (%s, %.3f ms): PSNR %.2f dB, max |d| %.0f at (%d,%d), %.3f%% px over %d, coverage mismatch %ld px, depth max %.0f / mean %.3f LSB",
                   ref_name, ref.renderer, ref.ms, cmp.psnr_db, cmp.max_abs, cmp.max_x, cmp.max_y, cmp.over_tol_pct, tol,
                   cmp.coverage_mismatch_px, cmp.depth_max_lsb, cmp.depth_mean_lsb);
        printf("\n");
    }
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "fxr-render: cannot write the report to stdout: %s\n", strerror(errno));
        rc = 1;
        goto done;
    }
    for (int k = 0; k < nout; k++) {
        if (rename(outs[k].tmp, outs[k].final) != 0) {
            fprintf(stderr, "fxr-render: cannot rename %s to %s: %s\n", outs[k].tmp, outs[k].final, strerror(errno));
            /* all or nothing: the files already moved go too */
            for (int j = 0; j < k; j++)
                unlink(outs[j].final);
            rc = 1;
            goto done;
        }
        outs[k].written = 0;
    }
    rc = 0;
done:
    discard(outs, nout);
    fxr_ref_image_free(&ref);
    free(rgb);
    free(depth);
    free(ref_rgb);
    free(diff);
    free(times);
    fxr_host_scene_free(s);
    free(s);
    return rc;
}
