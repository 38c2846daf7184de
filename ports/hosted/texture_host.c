/* Texture images for hosted programs: decode (through the installed image
 * reader), flip to GL's row order, convert into the core's texel format
 * (docs/textures.md).  Both renderers map exactly the texels made here: the
 * core through the bridge, the OSMesa reference through glTexImage2D.
 *
 * Conversions from 8-bit RGB:
 *   rgb565     round(c * 31 / 255) and round(c * 63 / 255) per channel
 *   rgb888     as is; xrgb8888 as 0x00RRGGBB
 *   l8         Rec. 601 luma (77 R + 150 G + 29 B + 128) >> 8
 *   p4 / p8    the image's own colours as the palette, in first-seen order
 *              (row 0 first); more than 16 / 256 colours is an error (no
 *              quantizer: the texels stay exactly the image's)
 * Limits (errors naming the texture's line): 1..FXR_TEX_MAX_DIM texels per
 * side; mipmapped textures power-of-two sized.
 */
#define _POSIX_C_SOURCE 200809L
#include "scene.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Programs linked with image_read_oiio.cpp decode in-process; the others
   (no OpenImageIO: valgrind runs them) through fxr-imgcat. */
#if defined(__GNUC__) || defined(__clang__)
#pragma weak fxr_host_image_read_oiio
#endif

static fxr_host_image_reader reader;

void fxr_host_set_image_reader(fxr_host_image_reader fn) { reader = fn; }

/* ---- fxr-imgcat: the decoder as a child process --------------------- */

/* The helper's output: "FXRIMG W H\n" then W * H * 3 bytes of RGB rows,
   top first; or "ERR message\n" and exit status 2. */
static int imgcat_path(char *out, size_t outlen)
{
    const char *env = getenv("FXR_IMGCAT");
    if (env && *env) {
        snprintf(out, outlen, "%s", env);
        return access(out, X_OK) == 0;
    }
    /* next to the running program (build/fxr-imgcat) */
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0)
        return 0;
    self[n] = '\0';
    char *slash = strrchr(self, '/');
    if (!slash)
        return 0;
    *slash = '\0';
    snprintf(out, outlen, "%s/fxr-imgcat", self);
    return access(out, X_OK) == 0;
}

static int read_imgcat(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen)
{
    char prog[4200];
    if (!imgcat_path(prog, sizeof prog)) {
        snprintf(err, errlen, "%s: this program has no image reader and fxr-imgcat was not found next to it "
                              "(or in $FXR_IMGCAT)", path);
        return 2;
    }
    /* the path is passed through the shell single-quoted */
    char cmd[8500];
    size_t k = (size_t)snprintf(cmd, sizeof cmd, "'%s' '", prog);
    for (const char *c = path; *c && k + 8 < sizeof cmd; c++) {
        if (*c == '\'') { memcpy(cmd + k, "'\\''", 4); k += 4; }
        else cmd[k++] = *c;
    }
    if (k + 8 >= sizeof cmd) {
        snprintf(err, errlen, "%s: path too long", path);
        return 2;
    }
    memcpy(cmd + k, "' 2>&1", 7);
    FILE *f = popen(cmd, "r");
    if (!f) {
        snprintf(err, errlen, "%s: cannot run %s: %s", path, prog, strerror(errno));
        return 2;
    }
    char head[600];
    int rc = 2;
    uint8_t *px = NULL;
    if (!fgets(head, sizeof head, f)) {
        snprintf(err, errlen, "%s: %s gave no output", path, prog);
    } else if (!strncmp(head, "ERR ", 4)) {
        head[strcspn(head, "\n")] = '\0';
        snprintf(err, errlen, "%s", head + 4);
    } else {
        int ww = 0, hh = 0;
        if (sscanf(head, "FXRIMG %d %d", &ww, &hh) != 2 || ww < 1 || hh < 1 || ww > 65536 || hh > 65536) {
            snprintf(err, errlen, "%s: unexpected output from %s", path, prog);
        } else {
            size_t n = (size_t)ww * (size_t)hh * 3u;
            px = malloc(n);
            if (!px) {
                snprintf(err, errlen, "%s: out of memory", path);
            } else if (fread(px, 1, n, f) != n) {
                snprintf(err, errlen, "%s: %s output truncated", path, prog);
            } else {
                *w = ww; *h = hh; *rgb = px; px = NULL;
                rc = 0;
            }
        }
    }
    free(px);
    int st = pclose(f);
    if (rc == 0 && st != 0) {
        free(*rgb);
        *rgb = NULL;
        snprintf(err, errlen, "%s: %s failed", path, prog);
        rc = 2;
    }
    return rc;
}

int fxr_host_image_read(const char *path, int *w, int *h, uint8_t **rgb, char *err, size_t errlen)
{
    *rgb = NULL;
    *w = *h = 0;
    if (reader)
        return reader(path, w, h, rgb, err, errlen);
    if (fxr_host_image_read_oiio)
        return fxr_host_image_read_oiio(path, w, h, rgb, err, errlen);
    return read_imgcat(path, w, h, rgb, err, errlen);
}

/* ---- conversion ------------------------------------------------------ */

static uint32_t to5(uint32_t c) { return (c * 31u + 127u) / 255u; }
static uint32_t to6(uint32_t c) { return (c * 63u + 127u) / 255u; }

static int bpp_of(int format)
{
    switch (format) {
    case HS_TEX_RGB565: return 2;
    case HS_TEX_RGB888: return 3;
    case HS_TEX_XRGB8888: return 4;
    default: return 1;       /* l8, p8 (p4: half a byte) */
    }
}

/* Channels of texel i of a row in their own scale (5/6/5 bits for RGB565,
   else 8), and back. */
static void texel_get(int fmt, const uint8_t *row, uint32_t i, uint32_t *c)
{
    uint16_t v16;
    uint32_t v32;
    switch (fmt) {
    case HS_TEX_RGB565:
        memcpy(&v16, row + 2 * i, 2);
        c[0] = v16 >> 11; c[1] = (v16 >> 5) & 63u; c[2] = v16 & 31u;
        break;
    case HS_TEX_RGB888:
        c[0] = row[3 * i]; c[1] = row[3 * i + 1]; c[2] = row[3 * i + 2];
        break;
    case HS_TEX_XRGB8888:
        memcpy(&v32, row + 4 * i, 4);
        c[0] = (v32 >> 16) & 255u; c[1] = (v32 >> 8) & 255u; c[2] = v32 & 255u;
        break;
    default:
        c[0] = c[1] = c[2] = row[i];
        break;
    }
}

static void texel_put(int fmt, uint8_t *row, uint32_t i, const uint32_t *c)
{
    uint16_t v16;
    uint32_t v32;
    switch (fmt) {
    case HS_TEX_RGB565:
        v16 = (uint16_t)((c[0] << 11) | (c[1] << 5) | c[2]);
        memcpy(row + 2 * i, &v16, 2);
        break;
    case HS_TEX_RGB888:
        row[3 * i] = (uint8_t)c[0]; row[3 * i + 1] = (uint8_t)c[1]; row[3 * i + 2] = (uint8_t)c[2];
        break;
    case HS_TEX_XRGB8888:
        v32 = (c[0] << 16) | (c[1] << 8) | c[2];
        memcpy(row + 4 * i, &v32, 4);
        break;
    default:
        row[i] = (uint8_t)c[0];
        break;
    }
}

int fxr_host_texture_convert(fxr_host_texture *t, const uint8_t *rgb, int w, int h, char *err, size_t errlen)
{
    free(t->texels);
    t->texels = NULL;
    uint32_t stride = t->format == HS_TEX_P4 ? (uint32_t)(w + 1) / 2u : (uint32_t)w * (uint32_t)bpp_of(t->format);
    /* the level chain: level k is max(1, w >> k) x max(1, h >> k), each
       level 4-byte aligned (32-bit texels) */
    int nl = 1;
    if (t->mipmap) {
        int m = w > h ? w : h;
        while (m > 1) { m >>= 1; nl++; }
    }
    size_t total = 0;
    for (int k = 0; k < nl; k++) {
        uint32_t wk = (uint32_t)w >> k ? (uint32_t)w >> k : 1u, hk = (uint32_t)h >> k ? (uint32_t)h >> k : 1u;
        t->level_stride[k] = k == 0 ? stride : wk * (uint32_t)bpp_of(t->format);
        t->level_off[k] = total;
        total += ((size_t)t->level_stride[k] * hk + 3u) & ~(size_t)3u;
    }
    uint8_t *px = calloc(total + 4u, 1);
    if (!px) {
        snprintf(err, errlen, "out of memory for a %dx%d texture", w, h);
        return 2;
    }
    t->npalette = 0;
    int maxpal = t->format == HS_TEX_P4 ? 16 : 256;
    for (int j = 0; j < h; j++) {
        /* row j of the texture is row h - 1 - j of the file (t = 0 at the bottom) */
        const uint8_t *src = rgb + (size_t)(h - 1 - j) * (size_t)w * 3u;
        uint8_t *dst = px + (size_t)j * stride;
        for (int i = 0; i < w; i++) {
            uint32_t r = src[3 * i], g = src[3 * i + 1], b = src[3 * i + 2];
            switch (t->format) {
            case HS_TEX_RGB565: {
                uint16_t v = (uint16_t)((to5(r) << 11) | (to6(g) << 5) | to5(b));
                memcpy(dst + 2 * i, &v, 2);
                break;
            }
            case HS_TEX_RGB888:
                dst[3 * i] = (uint8_t)r; dst[3 * i + 1] = (uint8_t)g; dst[3 * i + 2] = (uint8_t)b;
                break;
            case HS_TEX_XRGB8888: {
                uint32_t v = (r << 16) | (g << 8) | b;
                memcpy(dst + 4 * i, &v, 4);
                break;
            }
            case HS_TEX_L8:
                dst[i] = (uint8_t)((77u * r + 150u * g + 29u * b + 128u) >> 8);
                break;
            default: {
                int k;
                for (k = 0; k < t->npalette; k++)
                    if (t->palette[k][0] == r && t->palette[k][1] == g && t->palette[k][2] == b)
                        break;
                if (k == t->npalette) {
                    if (t->npalette == maxpal) {
                        free(px);
                        snprintf(err, errlen, "the image has more than %d colours, more than a %s palette holds "
                                              "(reduce its colours, or use rgb565/rgb888)", maxpal,
                                 t->format == HS_TEX_P4 ? "p4" : "p8");
                        return 2;
                    }
                    t->palette[k][0] = (uint8_t)r; t->palette[k][1] = (uint8_t)g; t->palette[k][2] = (uint8_t)b;
                    t->npalette++;
                }
                if (t->format == HS_TEX_P8)
                    dst[i] = (uint8_t)k;
                else
                    dst[i >> 1] |= (uint8_t)(k << ((i & 1) ? 0 : 4));
                break;
            }
            }
        }
    }
    /* mipmaps (no palette format: the parser refuses them): the rounded
       2x2 box average per channel in its own scale; a side already 1
       texel wide averages the pairs along the other */
    for (int k = 1; k < nl; k++) {
        uint32_t pw = (uint32_t)w >> (k - 1) ? (uint32_t)w >> (k - 1) : 1u, ph = (uint32_t)h >> (k - 1) ? (uint32_t)h >> (k - 1) : 1u;
        uint32_t wk = (uint32_t)w >> k ? (uint32_t)w >> k : 1u, hk = (uint32_t)h >> k ? (uint32_t)h >> k : 1u;
        const uint8_t *sp = px + t->level_off[k - 1];
        uint8_t *dp = px + t->level_off[k];
        for (uint32_t y = 0; y < hk; y++)
            for (uint32_t x = 0; x < wk; x++) {
                uint32_t sum[3] = {0, 0, 0}, c[3];
                for (int q = 0; q < 4; q++) {
                    uint32_t sx = 2 * x + (uint32_t)(q & 1), sy = 2 * y + (uint32_t)(q >> 1);
                    if (sx >= pw) sx = pw - 1;
                    if (sy >= ph) sy = ph - 1;
                    texel_get(t->format, sp + (size_t)sy * t->level_stride[k - 1], sx, c);
                    for (int ch = 0; ch < 3; ch++)
                        sum[ch] += c[ch];
                }
                for (int ch = 0; ch < 3; ch++)
                    c[ch] = (sum[ch] + 2u) >> 2;
                texel_put(t->format, dp + (size_t)y * t->level_stride[k], x, c);
            }
    }
    t->texels = px;
    t->stride = stride;
    t->width = w;
    t->height = h;
    t->nlevels = nl;
    return 0;
}

void fxr_host_texel_rgb(const fxr_host_texture *t, int i, int j, uint8_t rgb[3])
{
    const uint8_t *row = (const uint8_t *)t->texels + (size_t)j * t->stride;   /* level 0 */
    uint16_t v16;
    uint32_t v32;
    int k;
    switch (t->format) {
    case HS_TEX_RGB565:
        memcpy(&v16, row + 2 * i, 2);
        rgb[0] = (uint8_t)(((v16 >> 11) * 255u + 15u) / 31u);
        rgb[1] = (uint8_t)((((v16 >> 5) & 63u) * 255u + 31u) / 63u);
        rgb[2] = (uint8_t)(((v16 & 31u) * 255u + 15u) / 31u);
        return;
    case HS_TEX_RGB888:
        rgb[0] = row[3 * i]; rgb[1] = row[3 * i + 1]; rgb[2] = row[3 * i + 2];
        return;
    case HS_TEX_XRGB8888:
        memcpy(&v32, row + 4 * i, 4);
        rgb[0] = (uint8_t)(v32 >> 16); rgb[1] = (uint8_t)(v32 >> 8); rgb[2] = (uint8_t)v32;
        return;
    case HS_TEX_L8:
        rgb[0] = rgb[1] = rgb[2] = row[i];
        return;
    case HS_TEX_P4:
        k = (row[i >> 1] >> ((i & 1) ? 0 : 4)) & 15;
        break;
    default:
        k = row[i];
        break;
    }
    rgb[0] = t->palette[k][0]; rgb[1] = t->palette[k][1]; rgb[2] = t->palette[k][2];
}

int fxr_host_texture_load(fxr_host_texture *t, const char *scene_path, char *err, size_t errlen)
{
    int w = 0, h = 0;
    uint8_t *rgb = NULL;
    char why[768] = "";
    int r = fxr_host_image_read(t->path, &w, &h, &rgb, why, sizeof why);
    if (r) {
        snprintf(err, errlen, "%s:%d: texture '%s': %s", scene_path, t->line, t->name, why[0] ? why : "cannot read the image");
        return 2;
    }
    if (w > FXR_TEX_MAX_DIM || h > FXR_TEX_MAX_DIM) {
        free(rgb);
        snprintf(err, errlen, "%s:%d: texture '%s': %s is %dx%d, more than the core's %d texels per side (FXR_TEX_MAX_DIM)",
                 scene_path, t->line, t->name, t->path, w, h, FXR_TEX_MAX_DIM);
        return 2;
    }
    if (t->mipmap && ((w & (w - 1)) || (h & (h - 1)))) {
        free(rgb);
        snprintf(err, errlen, "%s:%d: texture '%s': 'mipmap' needs power-of-two sizes, %s is %dx%d", scene_path, t->line,
                 t->name, t->path, w, h);
        return 2;
    }
    r = fxr_host_texture_convert(t, rgb, w, h, why, sizeof why);
    free(rgb);
    if (r) {
        snprintf(err, errlen, "%s:%d: texture '%s': %s: %s", scene_path, t->line, t->name, t->path, why);
        return 2;
    }
    return 0;
}

void fxr_host_texture_free(fxr_host_texture *t)
{
    free(t->texels);
    t->texels = NULL;
}
