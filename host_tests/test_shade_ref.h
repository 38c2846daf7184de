/* Double-precision reference of the fxr light equation and the seeded sample
 * generator shared by host_tests/test_shade.c (bounds for the configuration
 * the tests are built with) and host_tests/test_shade_errtab.c (the
 * `make shade-error-table` program, built once per table configuration).
 */
#ifndef FXR_TEST_SHADE_REF_H
#define FXR_TEST_SHADE_REF_H

#include "fxr/shade.h"

/* The equation of fxr/shade.h evaluated in double on the exact values of
   the fixed-point inputs.  Gates (n.s > 0 for the specular term, the spot
   cone) are decided as n.s > gate_ns and -s.d >= cos_cutoff + gate_spot, so
   a caller can evaluate both sides of a discontinuity.  *info (if not NULL)
   receives the two conditioning numbers the bounds are stated for: the
   gain (every rounding of the core is multiplied by the attenuation) and
   |s + v| (h = normalize(s + v) amplifies the Q1.14 rounding of s and v by
   1/|s + v| when light and viewer are nearly opposite). */
typedef struct {
    double gain;   /* largest attenuation of the lights that reach p */
    double hv;     /* smallest |s + v| of the lights with a Blinn term (2 if none) */
} shade_info;

void shade_ref(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n,
               double gate_ns, double gate_spot, double out[3], shade_info *info);

/* Largest channel error |core - ref| in units of full scale, accepting
   either side of a gate within `tol` of its threshold (the core's cosines
   carry ~1e-4 of error, so a point that close to a cutoff may land on
   either side).  *boundary is set when the two sides differ. */
double shade_err(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n,
                 double tol, int *boundary, shade_info *info);

typedef struct {
    double max_err, mean_err;      /* samples with gain <= 1, |s + v| >= 0.1; full scale = 1.0 */
    double max_rel;                /* samples with gain > 1: max of error / gain */
    double max_err_any;            /* all samples, absolute */
    long gain_samples;             /* samples with gain > 1 */
    double max_err_hv;             /* gain <= 1 but |s + v| < 0.1 (light opposite the viewer) */
    long hv_samples;
    long worst_rel_index;
    double max_err_hv05;           /* gain <= 1 and |s + v| >= 0.5: the table-limited part */
    long samples, boundary;        /* samples within tol of a gate */
    long worst_index;              /* sample with the largest error */
    double worst_f;                /* its shininess */
} shade_stats;

/* nsamples seeded random samples: 1..4 lights of all enabled types,
   shininess 1..128 (one in 8 fractional), models Phong and Blinn, and half
   of the samples placed near the highlight (n close to h or r close to v),
   where x^f is steepest.  Deterministic for a seed. */
void shade_measure(uint64_t seed, long nsamples, shade_stats *st);

/* Table alone: max and mean |lookup(x) - x^f| over f in {1, 1.5, 2, 3, 5,
   8, 10, 16, 20, 32, 50, 64, 100, 128} and 20001 x in [0, 1] each. */
void pow_measure(double *max_err, double *mean_err);

#endif
