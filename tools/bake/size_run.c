/* The size report's stack run (scripts/bake-sizes --doc): size_entry.c's
   render as a firmware main under QEMU (ports/cortex-m startup, stack
   painting), frame 0 and the first FXR_SIZE_SPIN_FRAMES frames of the
   firmware's spin (spin.h), then the frames' CRC (it must equal the host's
   frame_crc) and the stack peak (ports/fw/fw_report.c). */
#include "fxr/render.h"
#include "spin.h"
#include "../../ports/fw/fw.h"

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
extern const fxr_scene CAT(fxr_scene_, FXR_BAKE_NAME);
int fxr_size_render(const fxr_scene *sc, fxr_band_fn band_ready, void *user);

#ifndef FXR_SIZE_SPIN
#define FXR_SIZE_SPIN 32
#endif
#ifndef FXR_SIZE_SPIN_FRAMES
#define FXR_SIZE_SPIN_FRAMES 3
#endif
#ifndef FXR_SIZE_MAX_OBJECTS
#define FXR_SIZE_MAX_OBJECTS 16
#endif

void fxr_fw_puts(const char *s)
{
    uint32_t n = 0;
    while (s[n]) n++;
    fxr_fw_write(s, n);
}

void fxr_fw_put_u32(uint32_t v)
{
    char buf[10];
    uint32_t i = sizeof buf;
    do { buf[--i] = (char)('0' + v % 10u); v /= 10u; } while (v && i);
    fxr_fw_write(buf + i, (uint32_t)sizeof buf - i);
}

void fxr_fw_put_hex32(uint32_t v)
{
    char buf[10];
    buf[0] = '0'; buf[1] = 'x';
    for (int i = 0; i < 8; i++)
        buf[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 15u];
    fxr_fw_write(buf, 10);
}

static uint32_t run_crc;

static void on_band(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *fb)
{
    (void)user; (void)y0;
    for (int32_t r = 0; r < rows; r++)
        run_crc = fxr_fw_crc32(run_crc, (const uint8_t *)fb->color + (uint32_t)r * (uint32_t)fb->stride,
                               (uint32_t)fb->width * 2u);
}

static fxr_scene sc;
static fxr_object objs[FXR_SIZE_MAX_OBJECTS];

static void copy_bytes(void *dst, const void *src, uint32_t n)
{
    uint8_t *d = (uint8_t *)dst;
    const uint8_t *s = (const uint8_t *)src;
    while (n--) *d++ = *s++;
}

int fxr_fw_main(void)
{
    const fxr_scene *baked = &CAT(fxr_scene_, FXR_BAKE_NAME);
    if (baked->nobjects > FXR_SIZE_MAX_OBJECTS) {
        fxr_fw_puts("fxr size-run error=too-many-objects\n");
        return 2;
    }
    copy_bytes(&sc, baked, (uint32_t)sizeof sc);
    for (int f = 0; f <= FXR_SIZE_SPIN_FRAMES; f++) {
        for (uint32_t i = 0; i < baked->nobjects; i++) {
            copy_bytes(&objs[i], &baked->objects[i], (uint32_t)sizeof objs[i]);
            fxr_bake_frame_model(&objs[i].model, &baked->objects[i].model, f, FXR_SIZE_SPIN);
        }
        sc.objects = objs;
        int r = fxr_size_render(&sc, on_band, 0);
        if (r) {
            fxr_fw_puts("fxr size-run error=render frame=");
            fxr_fw_put_u32((uint32_t)f);
            fxr_fw_puts("\n");
            return 1;
        }
    }
    fxr_fw_puts("fxr size-run crc=");
    fxr_fw_put_hex32(run_crc);
    fxr_fw_puts(" frames=");
    fxr_fw_put_u32(FXR_SIZE_SPIN_FRAMES + 1);
    fxr_fw_puts("\n");
    return fxr_fw_report();
}
