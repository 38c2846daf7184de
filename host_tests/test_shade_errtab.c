/* `make shade-error-table`: built once per power-table configuration
   (FXR_POW_TABLE_SIZE x FXR_POW_TABLE_LERP x FXR_POW_TABLE_RANGE) with
   -DSHADE_ERRTAB_MAIN by host_tests/shade.mk; prints one Markdown row of
   the measured errors (the table in docs/shading.md).  In the fxr-tests
   build (no SHADE_ERRTAB_MAIN) this file is empty. */
#ifdef SHADE_ERRTAB_MAIN
#include "test_shade_ref.h"
#include <stdio.h>

int main(void)
{
    double pmax, pmean;
    shade_stats st;
    pow_measure(&pmax, &pmean);
    shade_measure(12345, 100000, &st);
    printf("| %4d | %-7s | %-6s | %.2e | %.2e | %.2e (%.2f/255) | %.2e | %.2e | %.2e | %.2e |\n",
           FXR_POW_TABLE_SIZE, FXR_POW_TABLE_LERP ? "linear" : "nearest", FXR_POW_TABLE_RANGE ? "[x0,1]" : "[0,1]",
           pmax, pmean, st.max_err, st.max_err * 255, st.mean_err, st.max_err_hv05, st.max_rel, st.max_err_hv);
    return 0;
}
#else
typedef int fxr_shade_errtab_empty;   /* ISO C wants a declaration */
#endif
