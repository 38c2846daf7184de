/* fxr compile-time configuration.
 *
 * Every option is #ifndef-guarded: define it on the command line, or put your
 * choices in a header and build with -DFXR_CONFIG_FILE="my_config.h" (that
 * file is included first).  Each option says its values and its default.
 * Incoherent combinations stop the build with #error naming what to change.
 */
#ifndef FXR_CONFIG_H
#define FXR_CONFIG_H

#ifdef FXR_CONFIG_FILE
#include FXR_CONFIG_FILE
#endif

/** Newton-Raphson steps after the table seed in fxr_rsqrt()/fxr_recip().
    Values 0..3.  Default 2: worst relative error 2^-24 level, i.e. exact to
    the last Q16.16 bit for normal vectors (docs/fixed-point.md). */
#ifndef FXR_RSQRT_NEWTON
#define FXR_RSQRT_NEWTON 2
#endif

/** Sub-pixel bits of window x/y (vertex snapping).  Values 2..8.  Default 8:
    1/256 pixel, as llvmpipe snaps, so coverage and depth match the GL
    reference (4 bits moves steep faces by up to 18 depth LSB).  The largest
    framebuffer is FXR_MAX_FB_DIM (raster.h): 1638 px at 8 bits, 26214 at 4,
    with the default guard band (docs/fixed-point.md). */
#ifndef FXR_SUBPIXEL_BITS
#define FXR_SUBPIXEL_BITS 8
#endif

/** Guard band for x/y clipping: triangles are clipped against |x|,|y| <=
    FXR_GUARD_BAND * w instead of w, and the rasterizer scissors the rest.
    Values 1..16 (1 = exact clipping).  Default 4: a vertex may land up to
    1.5 viewport widths outside the viewport before it is cut. */
#ifndef FXR_GUARD_BAND
#define FXR_GUARD_BAND 4
#endif

#if FXR_GUARD_BAND < 1 || FXR_GUARD_BAND > 16
#error "FXR_GUARD_BAND must be 1..16"
#endif
#if FXR_RSQRT_NEWTON < 0 || FXR_RSQRT_NEWTON > 3
#error "FXR_RSQRT_NEWTON must be 0..3"
#endif
#if FXR_SUBPIXEL_BITS < 2 || FXR_SUBPIXEL_BITS > 8
#error "FXR_SUBPIXEL_BITS must be 2..8"
#endif

#endif /* FXR_CONFIG_H */
