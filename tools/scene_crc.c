/* fxr-scene-crc SCENE...: renders each scene file with the core (the hosted
 * loader and the bridge, as fxr-render does) in RGB888 and in RGB565 and
 * prints, per format, one line
 *     NAME WxH FORMAT COLOR_CRC DEPTH_CRC
 * NAME is the file name without ".scene"; the CRCs are CRC-32 (zlib's, the
 * firmware's fxr_fw_crc32) of the frame as fxr_bridge_render returns it:
 * RGB bytes top-down (RGB565 expanded to 8 bits by bit replication) and the
 * 16-bit depth values as little-endian bytes.  scripts/frame-crcs compares
 * the lines with host_tests/frame_crcs.txt.  Exit 0; 2 with the loader's or
 * the bridge's message on a bad scene; 1 on other failures.
 */
#include "core_bridge.h"
#include "scene.h"
#include "../ports/fw/fw.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static uint32_t crc_depth(const uint16_t *z, size_t n)
{
    uint32_t crc = 0;
    for (size_t i = 0; i < n; i++) {
        uint8_t b[2] = { (uint8_t)(z[i] & 0xFFu), (uint8_t)(z[i] >> 8) };
        crc = fxr_fw_crc32(crc, b, 2);
    }
    return crc;
}

int main(int argc, char **argv)
{
    static fxr_host_scene s;
    char err[1024];
    if (argc < 2) {
        fprintf(stderr, "usage: fxr-scene-crc SCENE...\n");
        return 2;
    }
    for (int a = 1; a < argc; a++) {
        int rc = fxr_host_scene_load(&s, argv[a], err, sizeof err);
        if (rc) {
            fprintf(stderr, "%s\n", err);
            return rc;
        }
        const char *base = strrchr(argv[a], '/');
        base = base ? base + 1 : argv[a];
        size_t nl = strlen(base);
        if (nl > 6 && !strcmp(base + nl - 6, ".scene"))
            nl -= 6;
        size_t npx = (size_t)s.width * (size_t)s.height;
        uint8_t *rgb = malloc(npx * 3);
        uint16_t *z = malloc(npx * sizeof *z);
        if (!rgb || !z) {
            fprintf(stderr, "%s: out of memory\n", argv[a]);
            return 1;
        }
        for (int f = 0; f < 2; f++) {
            fxr_bridge_stats st;
            rc = fxr_bridge_render(&s, f, rgb, z, &st, err, sizeof err);
            if (rc) {
                fprintf(stderr, "%s: %s\n", argv[a], err);
                return rc == 2 ? 2 : 1;
            }
            printf("%.*s %dx%d %s 0x%08x 0x%08x\n", (int)nl, base, s.width, s.height, f ? "rgb565" : "rgb888",
                   (unsigned)fxr_fw_crc32(0, rgb, (uint32_t)(npx * 3)), (unsigned)crc_depth(z, npx));
        }
        free(rgb);
        free(z);
        fxr_host_scene_free(&s);
    }
    return fflush(stdout) == 0 && !ferror(stdout) ? 0 : 1;
}
