/* The 32-bit edge set-up of the fast triangle path (core/src/raster_internal.h)
   as the targets without a divide instruction build it (FXR_NO_DIV32 1:
   Cortex-M0/M0+), built here on the host and compared with the
   64-bit set-up, which divides: the same row position, remainder and steps
   on every edge, or those targets' frames would differ from every other
   target's. */
#define FXR_NO_DIV32 1
#include "../core/src/raster_internal.h"
#include "check.h"

FXR_TEST(edge_init32_no_divide_exact)
{
    uint64_t s = 0xed9e5eedu;
    const int32_t one = 1 << FXR_S, lim = 1 << 14;   /* fxr_edge_init32's range */
    long bad = 0, first = 0, n = 0;
    for (long k = 0; k < 300000; k++) {
        uint64_t r = fxr_rand_u64(&s);
        /* short edges (the fast path's) most of the time, any extent else */
        int32_t ext = (r & 3) ? 40 * one : lim - 1;
        int32_t xt = (int32_t)(fxr_rand_u64(&s) % (uint64_t)(2 * ext + 1)) - ext;
        int32_t yt = (int32_t)(fxr_rand_u64(&s) % (uint64_t)ext);
        int32_t dy = 1 + (int32_t)(fxr_rand_u64(&s) % (uint64_t)ext);
        int32_t dx = (int32_t)(fxr_rand_u64(&s) % (uint64_t)(2 * ext + 1)) - ext;
        if ((r >> 8) % 8 == 0)
            dx = 0;                                   /* vertical edges */
        int32_t yb = yt + dy, xb = xt + dx;
        if (yb >= lim || xb >= lim || xb <= -lim)
            continue;
        /* the edge's first row (the no-divide case), or a later one */
        int32_t jfirst = (yt - FXR_HALF + one - 1) >> FXR_S;
        int32_t jlast = (yb - FXR_HALF + one - 1) >> FXR_S;
        int32_t j = ((r >> 16) & 1) || jlast <= jfirst ? jfirst
                    : jfirst + (int32_t)(fxr_rand_u64(&s) % (uint64_t)(jlast - jfirst));
        fxr_edge a, b;
        fxr_edge_init32(&a, xt, yt, xb, yb, j);
        fxr_edge_init64(&b, xt, yt, xb, yb, j);
        n++;
        first += j == jfirst;
        if (a.i != b.i || a.e != b.e || a.D != b.D || a.sq != b.sq || a.sr != b.sr) {
            if (bad++ < 5)
                fxr_check_fail(__FILE__, __LINE__,
                               "edge (%d,%d)-(%d,%d) row %d: init32 i=%d e=%d sq=%d sr=%d, init64 i=%d e=%d sq=%d sr=%d",
                               (int)xt, (int)yt, (int)xb, (int)yb, (int)j, (int)a.i, (int)a.e, (int)a.sq,
                               (int)a.sr, (int)b.i, (int)b.e, (int)b.sq, (int)b.sr);
        }
    }
    FXR_CHECK_EQ_INT("edges where init32 != init64", bad, 0);
    /* the no-divide case must have been exercised, and the divide one too */
    FXR_CHECK_GE("edges set up on their first row (no divide)", (double)first, 100000.0);
    FXR_CHECK_GE("edges set up on a later row (divide)", (double)(n - first), 50000.0);
}
