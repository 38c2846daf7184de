/* fuzz/fuzz_clip2d.c's checks as a function for the regression replay. */
#define LLVMFuzzerTestOneInput stab_fuzz_clip2d_one
#include "../../fuzz/fuzz_clip2d.c"
