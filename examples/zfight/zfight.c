/* The z-fighting demonstration: renders each examples/zfight scene with the
 * core and with OSMesa (16-bit depth), and counts, in the decal's footprint,
 * the pixels where the ground (drawn first, farther) wins over the decal
 * (drawn second, nearer): "wrong quad wins".  For the grazing pair it counts
 * the pixels where the moved decal (the notes' wrong solution) differs from
 * the polygon-offset decal (gap or bleed).
 *
 *   zfight [--ref osmesa] [--out DIR] [--markdown] SCENE_DIR
 *
 * Writes DIR/<scene>.png (core) and DIR/<scene>-ref.png (OSMesa) and prints
 * one line per scene (or a Markdown table).
 */
#define _POSIX_C_SOURCE 200809L
#include "core_bridge.h"
#include "image.h"
#include "ref.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    uint8_t *rgb;
    uint16_t *z;
} frame;

static int render_core(const fxr_host_scene *s, frame *f, char *err, size_t n)
{
    size_t px = (size_t)s->width * (size_t)s->height;
    f->rgb = malloc(px * 3);
    f->z = malloc(px * 2);
    if (!f->rgb || !f->z) { snprintf(err, n, "out of memory"); return 1; }
    fxr_bridge_stats st;
    return fxr_bridge_render(s, 0, f->rgb, f->z, &st, err, n);
}

static int render_ref(const fxr_host_scene *s, frame *f, char *err, size_t n)
{
    fxr_ref_image img;
    int r = fxr_ref_render("osmesa", s, 1, &img, err, n);
    if (r) return r;
    size_t px = (size_t)s->width * (size_t)s->height;
    f->rgb = malloc(px * 3);
    f->z = malloc(px * 2);
    if (!f->rgb || !f->z) { fxr_ref_image_free(&img); snprintf(err, n, "out of memory"); return 1; }
    for (size_t i = 0; i < px; i++) {
        memcpy(f->rgb + 3 * i, img.rgba + 4 * i, 3);
        f->z[i] = img.depth[i];
    }
    fxr_ref_image_free(&img);
    return 0;
}

static void frame_free(frame *f) { free(f->rgb); free(f->z); f->rgb = NULL; f->z = NULL; }

/* decal pixels are blue-dominant, ground red-dominant */
static int is_decal(const uint8_t *p) { return p[2] > p[0]; }
static int is_ground(const uint8_t *p) { return p[0] > p[2]; }

typedef struct { long footprint, wrong; } counts;

/* Footprint: the decal alone (ground removed) covers these pixels. */
static counts count_fight(const frame *full, const frame *decal_only, int npx)
{
    counts c = { 0, 0 };
    for (int i = 0; i < npx; i++) {
        if (!is_decal(decal_only->rgb + 3 * i)) continue;
        c.footprint++;
        if (is_ground(full->rgb + 3 * i)) c.wrong++;
    }
    return c;
}

static long count_diff(const frame *a, const frame *b, int npx)
{
    long d = 0;
    for (int i = 0; i < npx; i++)
        if (is_decal(a->rgb + 3 * i) != is_decal(b->rgb + 3 * i)) d++;
    return d;
}

static int load(fxr_host_scene *s, const char *dir, const char *name)
{
    char path[2048], err[1024];
    snprintf(path, sizeof path, "%s/%s.scene", dir, name);
    int r = fxr_host_scene_load(s, path, err, sizeof err);
    if (r) fprintf(stderr, "%s\n", err);
    return r;
}

static int save(const char *out, const char *name, const char *suffix, const frame *f, int w, int h)
{
    char path[2048], err[512];
    if (!out) return 0;
    snprintf(path, sizeof path, "%s/%s%s.png", out, name, suffix);
    if (fxr_img_write_rgb(path, NULL, f->rgb, w, h, err, sizeof err)) {
        fprintf(stderr, "zfight: %s\n", err);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = NULL, *out = NULL;
    int ref = 0, md = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--ref") && i + 1 < argc && !strcmp(argv[i + 1], "osmesa")) { ref = 1; i++; }
        else if (!strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "--markdown")) md = 1;
        else if (argv[i][0] != '-' && !dir) dir = argv[i];
        else { fprintf(stderr, "usage: zfight [--ref osmesa] [--out DIR] [--markdown] SCENE_DIR\n"); return 2; }
    }
    if (!dir) { fprintf(stderr, "usage: zfight [--ref osmesa] [--out DIR] [--markdown] SCENE_DIR\n"); return 2; }
    static const char *fights[] = { "zfight-1e-4", "zfight-1e-3", "zfight-1e-2", "zfight-offset" };
    static const char *label[] = { "1e-4 apart, no offset", "1e-3 apart, no offset", "1e-2 apart, no offset",
                                   "1e-4 apart, offset (-1, -1)" };
    if (md) {
        printf("| case | decal footprint (px) | core: wrong quad wins | %s |\n", ref ? "OSMesa llvmpipe: wrong quad wins" : "");
        printf("|---|---|---|%s\n", ref ? "---|" : "");
    }
    static fxr_host_scene s;
    char err[1024];
    for (int k = 0; k < 4; k++) {
        if (load(&s, dir, fights[k])) return 2;
        int w = s.width, h = s.height, npx = w * h;
        frame full = { 0 }, dec = { 0 }, rfull = { 0 }, rdec = { 0 };
        if (render_core(&s, &full, err, sizeof err) || (ref && render_ref(&s, &rfull, err, sizeof err))) {
            fprintf(stderr, "zfight: %s: %s\n", fights[k], err);
            return 1;
        }
        /* the decal alone: drop the ground (object 0) */
        fxr_host_object ground = s.objects[0];
        s.objects[0] = s.objects[1];
        s.nobjects = 1;
        int e = render_core(&s, &dec, err, sizeof err) || (ref && render_ref(&s, &rdec, err, sizeof err));
        s.objects[1] = s.objects[0];
        s.objects[0] = ground;
        s.nobjects = 2;
        if (e) { fprintf(stderr, "zfight: %s: %s\n", fights[k], err); return 1; }
        counts c = count_fight(&full, &dec, npx), rc = { 0, 0 };
        if (ref) rc = count_fight(&rfull, &rdec, npx);
        /* "wins": the decal should; report the share it loses */
        double pc = c.footprint ? 100.0 * c.wrong / c.footprint : 0, pr = rc.footprint ? 100.0 * rc.wrong / rc.footprint : 0;
        if (md) {
            if (ref) printf("| %s | %ld | %.2f%% (%ld px) | %.2f%% (%ld px) |\n", label[k], c.footprint, pc, c.wrong, pr, rc.wrong);
            else printf("| %s | %ld | %.2f%% (%ld px) |\n", label[k], c.footprint, pc, c.wrong);
        } else {
            printf("zfight %-16s footprint=%ld core_wrong=%ld (%.2f%%)", fights[k], c.footprint, c.wrong, pc);
            if (ref) printf(" osmesa_wrong=%ld (%.2f%%)", rc.wrong, pr);
            printf("\n");
        }
        if (save(out, fights[k], "", &full, w, h) || (ref && save(out, fights[k], "-ref", &rfull, w, h))) return 1;
        frame_free(&full); frame_free(&dec); frame_free(&rfull); frame_free(&rdec);
        fxr_host_scene_free(&s);
    }
    /* the wrong solution at a grazing view, against the offset fix */
    static fxr_host_scene a, b;
    if (load(&a, dir, "zfight-moved-grazing") || load(&b, dir, "zfight-offset-grazing")) return 2;
    frame fa = { 0 }, fb = { 0 };
    if (render_core(&a, &fa, err, sizeof err) || render_core(&b, &fb, err, sizeof err)) {
        fprintf(stderr, "zfight: grazing: %s\n", err);
        return 1;
    }
    long d = count_diff(&fa, &fb, a.width * a.height);
    if (md) printf("\nGrazing view: the decal moved 0.5 units closer differs from the offset decal in %ld pixels (gap or bleed).\n", d);
    else printf("zfight grazing moved-vs-offset differing_px=%ld\n", d);
    if (save(out, "zfight-moved-grazing", "", &fa, a.width, a.height) || save(out, "zfight-offset-grazing", "", &fb, b.width, b.height))
        return 1;
    frame_free(&fa); frame_free(&fb);
    fxr_host_scene_free(&a);
    fxr_host_scene_free(&b);
    return 0;
}
