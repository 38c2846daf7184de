/* Host port of the firmware main: the same main.c and examples, console on
 * stdout, so `build/fw/host/NAME` prints the line every target must match.
 *
 * It is also the host simulator: the display hook turns the bands into
 * frames, and with FXR_FW_DUMP=DIR set every frame is written as
 * DIR/NAME-NNN.ppm (`make fw-anim` makes animated GIFs of them).  Frames per
 * second of the whole run go to stderr, so stdout stays the firmware's line. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "fw.h"

#define SIM_MAX_W 640
#define SIM_MAX_H 480
static uint8_t sim_rgb[SIM_MAX_W * SIM_MAX_H * 3];
static uint32_t sim_frames;

void fxr_fw_write(const char *s, uint32_t n) { fwrite(s, 1, n, stdout); }

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + t.tv_nsec * 1e-9;
}
static double sim_t0;

void fxr_fw_exit(int code)
{
    fflush(stdout);
    double dt = now_s() - sim_t0;
    if (sim_frames && getenv("FXR_FW_DUMP"))
        fprintf(stderr, "fxr-sim: %u frames in %.3f s (%.1f frames/s, image output included)\n", sim_frames, dt,
                sim_frames / (dt > 0 ? dt : 1e-9));
    exit(code);
}

int fxr_fw_report(void) { return 0; }

void fxr_fw_display(const char *name, uint32_t frame, int32_t height, int32_t y0, int32_t rows,
                    const fxr_framebuffer *band)
{
    const char *dir = getenv("FXR_FW_DUMP");
    if (!dir || band->width > SIM_MAX_W || height > SIM_MAX_H)
        return;
    for (int32_t r = 0; r < rows; r++)
        for (int32_t x = 0; x < band->width; x++)
            fxr_fb_get(band, x, r, sim_rgb + 3 * ((size_t)(y0 + r) * (size_t)band->width + (size_t)x));
    if (y0 + rows < height)
        return;                               /* not the frame's last band yet */
    char path[1024];
    snprintf(path, sizeof path, "%s/%s-%03u.ppm", dir, name, frame);
    FILE *f = fopen(path, "wb");
    if (!f || fprintf(f, "P6\n%d %d\n255\n", band->width, height) < 0 ||
        fwrite(sim_rgb, 1, (size_t)band->width * (size_t)height * 3, f) != (size_t)band->width * (size_t)height * 3) {
        fprintf(stderr, "fxr-sim: %s: cannot write\n", path);
        if (f) fclose(f);
        exit(1);
    }
    fclose(f);
    sim_frames++;
}

int main(void)
{
    sim_t0 = now_s();
    fxr_fw_exit(fxr_fw_main());
}
