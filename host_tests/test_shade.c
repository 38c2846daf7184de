/* Accuracy and robustness of the light equation (core/src/shade_*.c)
   against the double-precision reference of test_shade_ref.c. */
#include "check.h"
#include "test_shade_ref.h"
#include <math.h>
#include <string.h>

FXR_TEST(shade_random_100k)
{
    shade_stats st;
    shade_measure(12345, 100000, &st);
    printf("shade_random_100k: %ld samples gain<=1: max %.6f (%.3f/255, sample %ld, f %.2f) mean %.7f; "
           "%ld gain>1: max err/gain %.2e (sample %ld), max abs %.6f; %ld |s+v|<0.1: max %.6f; boundary %ld\n",
           st.samples, st.max_err, st.max_err * 255, st.worst_index, st.worst_f, st.mean_err,
           st.gain_samples, st.max_rel, st.worst_rel_index, st.max_err_any, st.hv_samples, st.max_err_hv, st.boundary);
    FXR_CHECK_LE("100k samples max", st.max_err, 1.0 / 255);
}
