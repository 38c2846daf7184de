/* fxr firmware main, shared by every target (host, Cortex-M, RISC-V).
 *
 * For each example of fxr_fw_examples[]: FXR_FW_FRAMES frames rendered into
 * one static band buffer of FXR_FW_BAND_ROWS rows, the CRC-32 of every band
 * row in frame order, then one line
 *     fxr example=NAME frames=N crc=0x%08x w=W h=H
 * The line must be byte-identical on every target: scripts/fw-test compares
 * it with the host build's.  Bands arriving out of order, twice or not at all
 * are errors (the CRC would otherwise depend on the band height).
 *
 * Buffer sizes are compile-time (no heap): an example larger than
 * FXR_FW_MAX_WIDTH x FXR_FW_MAX_BPP or needing more scratch than
 * FXR_FW_SCRATCH_BYTES is refused with an error line and exit status 2.
 */
#include "fw.h"
#include "example.h"

/** Frames rendered per example (animation frames 0..N-1). */
#ifndef FXR_FW_FRAMES
#define FXR_FW_FRAMES 4
#endif
/** Rows per band buffer.  Any value >= 1; the CRC does not depend on it. */
#ifndef FXR_FW_BAND_ROWS
#define FXR_FW_BAND_ROWS 16
#endif
/** Widest example frame, pixels. */
#ifndef FXR_FW_MAX_WIDTH
#define FXR_FW_MAX_WIDTH 128
#endif
/** Largest bytes per pixel of the examples' formats (RGB565: 2). */
#ifndef FXR_FW_MAX_BPP
#define FXR_FW_MAX_BPP 2
#endif
/** 1: a uint16 depth band is allocated; 0: none (examples needing one fail). */
#ifndef FXR_FW_DEPTH
#define FXR_FW_DEPTH 1
#endif
/** Vertex scratch for fxr_render examples, bytes (multiple of 4). */
#ifndef FXR_FW_SCRATCH_BYTES
#define FXR_FW_SCRATCH_BYTES 0
#endif

#if FXR_FW_BAND_ROWS < 1 || FXR_FW_MAX_WIDTH < 1 || FXR_FW_MAX_BPP < 1 || FXR_FW_MAX_BPP > 4
#error "FXR_FW_BAND_ROWS, FXR_FW_MAX_WIDTH >= 1 and FXR_FW_MAX_BPP 1..4"
#endif

#define FW_BAND_PIXELS ((uint32_t)FXR_FW_MAX_WIDTH * FXR_FW_BAND_ROWS)

/* 32-bit words so every format's pixels are naturally aligned. */
static uint32_t fw_color[(FW_BAND_PIXELS * FXR_FW_MAX_BPP + 3) / 4];
#if FXR_FW_DEPTH
static uint16_t fw_depth[FW_BAND_PIXELS];
#endif
#if FXR_FW_SCRATCH_BYTES > 0
static uint32_t fw_scratch[(FXR_FW_SCRATCH_BYTES + 3) / 4];
#endif

/* Counters the markers touch: distinct bodies keep the compiler from
   merging the two functions (identical-code folding), and the totals let a
   debugger check the bracketing. */
static volatile uint32_t fw_begins, fw_ends;

__attribute__((noinline, noipa)) void fxr_fw_mark_begin(void) { fw_begins++; }
__attribute__((noinline, noipa)) void fxr_fw_mark_end(void) { fw_ends++; }

typedef struct {
    uint32_t crc;
    int32_t next_row;      /* first frame row not yet delivered */
    int32_t height;        /* frame height */
    uint32_t row_bytes;    /* colour bytes per row that enter the CRC */
    int error;             /* a band broke the order/bounds contract */
    const char *name;      /* example, frame: for the display hook */
    uint32_t frame;
} fw_state;

/* The display: called with every finished band after its CRC.  Firmware
   has none (this weak default); the host simulator (host_main.c) replaces
   it to write the frames as images. */
__attribute__((weak)) void fxr_fw_display(const char *name, uint32_t frame, int32_t height, int32_t y0, int32_t rows,
                                          const fxr_framebuffer *band)
{
    (void)name; (void)frame; (void)height; (void)y0; (void)rows; (void)band;
}

static void fw_band_ready(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    fxr_fw_mark_end();
    fw_state *st = (fw_state *)user;
    if (st->error || y0 != st->next_row || rows < 1 || rows > band->height ||
        rows > st->height - y0 || band->color == 0) {
        st->error = 1;
    } else {
        const uint8_t *p = (const uint8_t *)band->color;
        for (int32_t r = 0; r < rows; r++)
            st->crc = fxr_fw_crc32(st->crc, p + (uint32_t)r * (uint32_t)band->stride, st->row_bytes);
        fxr_fw_display(st->name, st->frame, st->height, y0, rows, band);
        st->next_row += rows;
    }
    fxr_fw_mark_begin();
}

/* Bytes per pixel, here rather than fxr_format_bpp() so the firmware does
   not depend on which formats a per-scene core config compiled in. */
static uint32_t fw_bpp(int format)
{
    switch (format) {
    case FXR_FMT_RGB565: case FXR_FMT_RGB565_BE: return 2;
    case FXR_FMT_RGB888: return 3;
    case FXR_FMT_XRGB8888: return 4;
    case FXR_FMT_L8: return 1;
    default: return 0;
    }
}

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

static int fw_fail(const fxr_example *ex, const char *what, int32_t value)
{
    fxr_fw_puts("fxr example=");
    fxr_fw_puts(ex->name);
    fxr_fw_puts(" error=");
    fxr_fw_puts(what);
    fxr_fw_puts(" value=");
    if (value < 0) { fxr_fw_puts("-"); fxr_fw_put_u32(0u - (uint32_t)value); }
    else fxr_fw_put_u32((uint32_t)value);
    fxr_fw_puts("\n");
    return 2;
}

static int fw_run(const fxr_example *ex)
{
    uint32_t bpp = fw_bpp(ex->format);
    if (bpp == 0 || bpp > FXR_FW_MAX_BPP) return fw_fail(ex, "format", ex->format);
    if (ex->width < 1 || ex->width > FXR_FW_MAX_WIDTH) return fw_fail(ex, "width-exceeds-FXR_FW_MAX_WIDTH", ex->width);
    if (ex->height < 1) return fw_fail(ex, "height", ex->height);
    if (ex->depth && !FXR_FW_DEPTH) return fw_fail(ex, "needs-depth-FXR_FW_DEPTH=0", 0);
    if (ex->scratch_bytes > FXR_FW_SCRATCH_BYTES) return fw_fail(ex, "scratch-exceeds-FXR_FW_SCRATCH_BYTES", (int32_t)ex->scratch_bytes);

    fw_state st;
    st.crc = 0;
    st.height = ex->height;
    st.row_bytes = (uint32_t)ex->width * bpp;
    st.error = 0;
    uint32_t pixels = 0;
    for (uint32_t f = 0; f < FXR_FW_FRAMES; f++) {
        /* Static, so any field a later fxr_framebuffer/fxr_band_sink gains
           starts at zero (.bss) instead of stack garbage; zeroing a local
           would risk a compiler-generated memset call. */
        static fxr_band_sink sink;
        sink.band.color = fw_color;
#if FXR_FW_DEPTH
        sink.band.depth = ex->depth ? fw_depth : 0;
#else
        sink.band.depth = 0;
#endif
        sink.band.width = ex->width;
        sink.band.height = ex->height < FXR_FW_BAND_ROWS ? ex->height : FXR_FW_BAND_ROWS;
        sink.band.stride = (int32_t)st.row_bytes;
        sink.band.y0 = 0;
        sink.band.format = ex->format;
        sink.band_ready = fw_band_ready;
        sink.user = &st;
#if FXR_FW_SCRATCH_BYTES > 0
        sink.scratch = fw_scratch;
#else
        sink.scratch = 0;
#endif
        sink.scratch_bytes = FXR_FW_SCRATCH_BYTES;
        sink.frame = f;
        sink.pixels = 0;
        st.next_row = 0;
        st.name = ex->name;
        st.frame = f;

        fxr_fw_mark_begin();
        int rc = ex->render(&sink);
        fxr_fw_mark_end();

        if (rc != 0) return fw_fail(ex, "render", rc);
        if (st.error) return fw_fail(ex, "band-order-or-bounds", st.next_row);
        if (st.next_row != ex->height) return fw_fail(ex, "rows-delivered", st.next_row);
        pixels += sink.pixels;
    }
    fxr_fw_puts("fxr example=");
    fxr_fw_puts(ex->name);
    fxr_fw_puts(" frames=");
    fxr_fw_put_u32(FXR_FW_FRAMES);
    fxr_fw_puts(" crc=");
    fxr_fw_put_hex32(st.crc);
    fxr_fw_puts(" w=");
    fxr_fw_put_u32((uint32_t)ex->width);
    fxr_fw_puts(" h=");
    fxr_fw_put_u32((uint32_t)ex->height);
    fxr_fw_puts(" pixels=");
    fxr_fw_put_u32(pixels);
    fxr_fw_puts("\n");
    return 0;
}

int fxr_fw_main(void)
{
    int status = 0;
    int n = 0;
    /* Known answer of the CRC-32 used for every frame (zlib's crc32 of
       "123456789"): a miscompiled CRC would make every target disagree. */
    static const uint8_t crc_check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    if (fxr_fw_crc32(0, crc_check, 9) != 0xCBF43926u) {
        fxr_fw_puts("fxr error=crc32-self-test\n");
        return 2;
    }
    for (const fxr_example *const *ex = fxr_fw_examples; *ex; ex++, n++) {
        int rc = fw_run(*ex);
        if (rc) status = rc;
    }
    if (n == 0) { fxr_fw_puts("fxr error=no-examples-linked\n"); status = 2; }
    if (fxr_fw_report() != 0 && status == 0) status = 3;
    return status;
}
