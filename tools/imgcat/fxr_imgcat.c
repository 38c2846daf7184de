/* fxr-imgcat IMAGE: the image decoded by OpenImageIO, on stdout as
 *   "FXRIMG W H\n" followed by W * H * 3 bytes of 8-bit RGB, top row first,
 * or "ERR message\n" with exit status 2.  Programs that must run under
 * valgrind (fxr-report-probe: OpenImageIO's libhwy executes RDTSCP when it
 * is loaded, which valgrind does not emulate) decode texture images through
 * this child process instead (ports/hosted/texture_host.c).
 */
#include "scene.h"
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    if (argc != 2) {
        printf("ERR usage: fxr-imgcat IMAGE\n");
        return 2;
    }
    int w, h;
    uint8_t *rgb;
    char err[1024] = "";
    if (fxr_host_image_read_oiio(argv[1], &w, &h, &rgb, err, sizeof err)) {
        printf("ERR %s\n", err);
        return 2;
    }
    printf("FXRIMG %d %d\n", w, h);
    size_t n = (size_t)w * (size_t)h * 3u;
    int ok = fwrite(rgb, 1, n, stdout) == n && fflush(stdout) == 0;
    free(rgb);
    return ok ? 0 : 1;
}
