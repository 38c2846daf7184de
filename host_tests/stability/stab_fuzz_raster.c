/* fuzz/fuzz_raster.c's checks as a function for the regression replay. */
#define LLVMFuzzerTestOneInput stab_fuzz_raster_one
#include "../../fuzz/fuzz_raster.c"
