#include "scene.h"
#include <stdint.h>
typedef struct { uint32_t triangles, pixels_drawn; double render_ms; } fxr_bridge_stats;
/* Renders s with the fixed-point core into rgb (width*height*3 bytes, top-down) and depth (width*height uint16, top-down; 65535 where nothing drawn, cleared to 65535). format: 0 = rgb888, 1 = rgb565 (expanded back to 8-bit in rgb). Returns 0, 2 with a message in err for scenes the core cannot represent (out of fixed-point range, too many vertices...), 1 on other failure. */
int fxr_bridge_render(const fxr_host_scene *s, int format, uint8_t *rgb, uint16_t *depth, fxr_bridge_stats *st, char *err, size_t errlen);
