/* OpenImageIO image output and the core-vs-reference comparison
 * (image_oiio.cpp, C++; C interface).  All buffers are top-down rows.
 */
#ifndef FXR_HOST_IMAGE_H
#define FXR_HOST_IMAGE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Writes an RGB8 image (w*h*3) / a 16-bit grey image (w*h) to `path`; the
   format follows the extension (any OIIO writer), `format_ext` overrides it
   when the path itself has a temporary suffix (NULL: use path).  Returns 0,
   or 1 with a message. */
int fxr_img_write_rgb(const char *path, const char *format_ext, const uint8_t *rgb, int w, int h, char *err, size_t errlen);
int fxr_img_write_gray16(const char *path, const char *format_ext, const uint16_t *z, int w, int h, char *err, size_t errlen);

typedef struct {
    /* colour, over all pixels, in 8-bit levels (0..255) */
    double rmse, psnr_db;            /* psnr = 20 log10(255 / rmse), capped at 100 dB when equal */
    double max_abs;                  /* largest |a - b| of any channel */
    int max_x, max_y, max_c;         /* where (top-down), which channel */
    long over_tol_px;                /* pixels with some channel |a - b| > tol */
    double over_tol_pct;
    /* coverage: "covered" = depth != 65535, or colour != clear when depth is off */
    long covered_a, covered_b, covered_both, a_only, b_only;
    long coverage_mismatch_px;       /* a_only + b_only */
    double coverage_mismatch_pct;    /* of the pixels covered by either */
    /* depth over pixels both cover, in 16-bit LSB */
    double depth_max_lsb, depth_mean_lsb;
    int depth_max_x, depth_max_y;
    double depth_p99_lsb;            /* 99th percentile of |delta| */
    double depth_over2_pct;          /* % of both-covered pixels with |delta| > 2 LSB */
} fxr_cmp;

/* Compares image a (the core) with b (the reference).  depth_cov: use the
   depth buffers for coverage and compare them; else coverage from colour vs
   `clear` and no depth numbers.  tol: per-channel tolerance in levels.
   diff_rgb (w*h*3, may be NULL) receives the heat map: |a - b| (max over
   channels) through the "inferno" map saturating at 32 levels; pixels only
   a covers cyan, only b covers magenta.  Returns 0 or 1 with a message. */
int fxr_img_compare(const uint8_t *a_rgb, const uint16_t *a_z, const uint8_t *b_rgb, const uint16_t *b_z,
                    int w, int h, int depth_cov, const uint8_t clear[3], int tol,
                    fxr_cmp *out, uint8_t *diff_rgb, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif
#endif
