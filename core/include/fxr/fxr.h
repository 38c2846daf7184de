/* fxr - a freestanding C99 fixed-point 3D rendering core.
 *
 * Include this one header for everything.  Conventions, kept everywhere:
 *
 *  Numbers    No float anywhere in the core.  Q16.16 (fxr_q16) for positions,
 *             matrices and distances; Q1.14 (fxr_q14) for unit vectors,
 *             cosines and colours; binary angles (65536 = one turn).  Every
 *             narrowing rounds to nearest; out-of-range results saturate, they
 *             never wrap (fixed.h).  Error bounds: docs/fixed-point.md.
 *  Spaces     GL's: right-handed world and eye space, the camera looks down
 *             -z; clip space -w <= x, y, z <= w; NDC z in [-1, 1] maps to
 *             window depth [0, 1], stored as round(65535 z) in a 16-bit
 *             buffer: 0 is near, 65535 far (transform.h).
 *  Window     Origin at the TOP-left of the framebuffer, y down (memory and
 *             panel order; GL's window y flipped), pixel centres at (i + 0.5,
 *             j + 0.5), vertices snapped to 1/2^FXR_SUBPIXEL_BITS pixel.
 *  Coverage   A pixel belongs to a triangle when its centre is inside; centres
 *             on an edge follow the top-left rule, so triangles sharing an edge
 *             draw every pixel along it exactly once (raster.h).
 *  Winding    Counter-clockwise (as seen by the camera, in GL's y-up sense) is
 *             the front face; cull off|back|front as glCullFace.
 *  Depth      LESS or LEQUAL; polygon offset o = m*factor + r*units with
 *             m = max(|dz/dx|, |dz/dy|), r = one 16-bit unit, added before the
 *             test and clamped to the buffer range.
 *  Lighting   GL 1.x fixed-function equation in eye space with a local viewer;
 *             Blinn-Phong or Phong per material; flat (last vertex, as GL),
 *             Gouraud or per-pixel (shade.h).
 *  Memory     No heap, no globals, no libc: the caller owns the scene data
 *             (const, may live in flash), the band buffers and the vertex
 *             scratch.  GCC's implicit memcpy/memset is avoided (no aggregate
 *             copies).  The core never writes outside the buffers it is given,
 *             whatever the input coordinates.
 *  Determinism The same inputs give the same framebuffer bytes on every
 *             target (x86-64, Cortex-M0/M3/M4/M7, RV32): only integer
 *             arithmetic with defined rounding.
 *  Honesty    An option or mode that is not compiled in, or not implemented,
 *             is an error (#error at build time, FXR_ERR_* at run time),
 *             never silently ignored.
 *
 * Configuration: config.h (and the option blocks of each header); override
 * with -D or -DFXR_CONFIG_FILE="my_config.h".
 */
#ifndef FXR_FXR_H
#define FXR_FXR_H

#include "fxr/config.h"
#include "fxr/fixed.h"
#include "fxr/vec.h"
#include "fxr/transform.h"
#include "fxr/raster.h"
#include "fxr/shade.h"
#include "fxr/render.h"

#endif /* FXR_FXR_H */
