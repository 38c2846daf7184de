/* fxr firmware main, shared by every target (host, Cortex-M, RISC-V).
 *
 * For each example of fxr_fw_examples[]: FXR_FW_FRAMES frames rendered into
 * one static band buffer of FXR_FW_BAND_ROWS rows, the CRC-32 of every band
 * row in frame order, then one line
 *     fxr example=NAME frames=N crc=0x%08x w=W h=H pixels=P
 * The line must be byte-identical on every target: scripts/fw-test compares
 * it with the host build's.  Bands arriving out of order, twice or not at all
 * are errors (the CRC would otherwise depend on the band height).
 *
 * Then the same frames again in two-buffer mode (FXR_FW_BAND2_ROWS > 0):
 * bands alternate between two colour buffers (fxr_target.color2) and the
 * display "transfer" is a simulated DMA: band_ready only queues the band,
 * and its rows are CRC'd when the core next waits for that buffer
 * (buffer_wait) or when the frame ends, the way a DMA-complete interrupt
 * would free it.  A core that drew into a buffer still being sent would
 * change the CRC.  The pass must give the single-buffer CRC; it prints
 *     fxr example=NAME frames=N crc=0x%08x w=W h=H pixels=P buffers=2
 *     fxr two-buffer example=NAME rows=R bands=B deferred=D
 * (D: transfers completed inside a later buffer_wait, i.e. overlapped with
 * rendering the next band).  Only the first pass is bracketed by the
 * instruction-count markers.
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

/** Rows of each of the two colour buffers of the two-buffer pass; 0: no
    such pass.  Default FXR_FW_BAND_ROWS / 2: the two buffers share the RAM
    of the single-buffer band (same RAM, bands half as tall), so the pass
    fits wherever the first one does.  With RAM to spare, FXR_FW_BAND_ROWS
    gives two full-height buffers (one more colour band of RAM). */
#ifndef FXR_FW_BAND2_ROWS
#define FXR_FW_BAND2_ROWS (FXR_FW_BAND_ROWS >= 2 ? FXR_FW_BAND_ROWS / 2 : 1)
#endif

#if FXR_FW_BAND_ROWS < 1 || FXR_FW_MAX_WIDTH < 1 || FXR_FW_MAX_BPP < 1 || FXR_FW_MAX_BPP > 4
#error "FXR_FW_BAND_ROWS, FXR_FW_MAX_WIDTH >= 1 and FXR_FW_MAX_BPP 1..4"
#endif
#if FXR_FW_BAND2_ROWS < 0
#error "FXR_FW_BAND2_ROWS must be >= 0 (0: no two-buffer pass)"
#endif

#define FW_MAX(a, b) ((a) > (b) ? (a) : (b))
#define FW_COLOR_ROWS FW_MAX(FXR_FW_BAND_ROWS, 2 * FXR_FW_BAND2_ROWS)
#define FW_DEPTH_ROWS FW_MAX(FXR_FW_BAND_ROWS, FXR_FW_BAND2_ROWS)

/* 32-bit words so every format's pixels are naturally aligned. */
static uint32_t fw_color[((uint32_t)FXR_FW_MAX_WIDTH * FW_COLOR_ROWS * FXR_FW_MAX_BPP + 3) / 4];
#if FXR_FW_DEPTH
static uint16_t fw_depth[(uint32_t)FXR_FW_MAX_WIDTH * FW_DEPTH_ROWS];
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
    int error;             /* a band broke the contract: 1 order/bounds, 2 buffer reused in flight */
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

/* A band handed over by the example: in order, inside the frame, inside
   the band buffer.  Returns 1 if it keeps the contract. */
static int fw_accept(fw_state *st, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    if (st->error || y0 != st->next_row || rows < 1 || rows > band->height ||
        rows > st->height - y0 || band->color == 0) {
        st->error = 1;
        return 0;
    }
    st->next_row += rows;
    return 1;
}

static void fw_crc_rows(fw_state *st, const void *color, int32_t stride, int32_t rows)
{
    const uint8_t *p = (const uint8_t *)color;
    for (int32_t r = 0; r < rows; r++)
        st->crc = fxr_fw_crc32(st->crc, p + (uint32_t)r * (uint32_t)stride, st->row_bytes);
}

static void fw_band_ready(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    fxr_fw_mark_end();
    fw_state *st = (fw_state *)user;
    if (fw_accept(st, y0, rows, band)) {
        fw_crc_rows(st, band->color, band->stride, rows);
        fxr_fw_display(st->name, st->frame, st->height, y0, rows, band);
    }
    fxr_fw_mark_begin();
}

/* ---- two-buffer mode: a simulated DMA --------------------------------
   band_ready queues a transfer of the band (at most one per buffer: the
   SPI sends one band after the other); buffer_wait(buf) completes, in
   order, every queued transfer up to the one reading buf, as a
   DMA-complete interrupt would before the core may draw there again.
   Completing a transfer = CRC its rows, read from the buffer at that
   moment. */
typedef struct {
    const void *color;
    int32_t y0, rows, stride;
} fw_xfer;

static struct {
    fw_state *st;
    fw_xfer q[2];
    uint32_t n;            /* queued transfers, oldest first */
    uint32_t bands;        /* handed over by the core */
    uint32_t deferred;     /* completed inside a later buffer_wait */
} fw_dma;

static void fw_dma_complete_oldest(void)
{
    fw_crc_rows(fw_dma.st, fw_dma.q[0].color, fw_dma.q[0].stride, fw_dma.q[0].rows);
    /* field by field: a struct copy could become a memcpy call */
    fw_dma.q[0].color = fw_dma.q[1].color;
    fw_dma.q[0].y0 = fw_dma.q[1].y0;
    fw_dma.q[0].rows = fw_dma.q[1].rows;
    fw_dma.q[0].stride = fw_dma.q[1].stride;
    fw_dma.n--;
}

static void fw_dma_band_ready(void *user, int32_t y0, int32_t rows, const fxr_framebuffer *band)
{
    fw_state *st = (fw_state *)user;
    /* A buffer still queued, or a third band in flight, means the core drew
       into a buffer that was being sent: a broken contract, not a CRC. */
    for (uint32_t i = 0; i < fw_dma.n; i++)
        if (fw_dma.q[i].color == band->color && !st->error) st->error = 2;
    if (fw_dma.n == 2 && !st->error) st->error = 2;
    if (!fw_accept(st, y0, rows, band))
        return;                          /* st->error is set: fw_run fails the example */
    fw_dma.q[fw_dma.n].color = band->color;
    fw_dma.q[fw_dma.n].y0 = y0;
    fw_dma.q[fw_dma.n].rows = rows;
    fw_dma.q[fw_dma.n].stride = band->stride;
    fw_dma.n++;
    fw_dma.bands++;
}

static void fw_dma_buffer_wait(void *user, const void *color)
{
    (void)user;
    for (uint32_t i = 0; i < fw_dma.n; i++) {
        if (fw_dma.q[i].color != color)
            continue;
        for (uint32_t k = 0; k <= i; k++) {
            fw_dma_complete_oldest();
            fw_dma.deferred++;
        }
        return;
    }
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

/* One pass over the example's frames: buffers = 1 (the measured pass) or
   2 (two-buffer mode, FXR_FW_BAND2_ROWS-row buffers, simulated DMA). */
static int fw_run(const fxr_example *ex, int buffers, uint32_t *crc_out)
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
    int32_t rows = buffers == 2 ? FXR_FW_BAND2_ROWS : FXR_FW_BAND_ROWS;
    fw_dma.st = &st;
    fw_dma.n = 0;
    fw_dma.bands = 0;
    fw_dma.deferred = 0;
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
        sink.band.height = ex->height < rows ? ex->height : rows;
        sink.band.stride = (int32_t)st.row_bytes;
        sink.band.y0 = 0;
        sink.band.format = ex->format;
        sink.band_ready = buffers == 2 ? fw_dma_band_ready : fw_band_ready;
        sink.user = &st;
        /* the second buffer follows the first band's rows in fw_color */
        sink.color2 = buffers == 2 ? (uint8_t *)fw_color + (uint32_t)sink.band.height * st.row_bytes : 0;
        sink.buffer_wait = buffers == 2 ? fw_dma_buffer_wait : 0;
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

        if (buffers == 1) fxr_fw_mark_begin();
        int rc = ex->render(&sink);
        if (buffers == 1) fxr_fw_mark_end();
        /* The frame is over: the port waits for the transfers in flight. */
        while (fw_dma.n)
            fw_dma_complete_oldest();

        if (rc != 0) return fw_fail(ex, "render", rc);
        if (st.error == 2) return fw_fail(ex, "two-buffer-drawn-while-in-flight", st.next_row);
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
    fxr_fw_puts(buffers == 2 ? " buffers=2\n" : "\n");
    if (buffers == 2) {
        fxr_fw_puts("fxr two-buffer example=");
        fxr_fw_puts(ex->name);
        fxr_fw_puts(" rows=");
        fxr_fw_put_u32((uint32_t)rows);
        fxr_fw_puts(" bands=");
        fxr_fw_put_u32(fw_dma.bands);
        fxr_fw_puts(" deferred=");
        fxr_fw_put_u32(fw_dma.deferred);
        fxr_fw_puts("\n");
    }
    *crc_out = st.crc;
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
        uint32_t crc1 = 0, crc2 = 0;
        int rc = fw_run(*ex, 1, &crc1);
        if (rc == 0 && FXR_FW_BAND2_ROWS > 0) {
            rc = fw_run(*ex, 2, &crc2);
            if (rc == 0 && crc2 != crc1)
                rc = fw_fail(*ex, "two-buffer-crc-differs", 0);
        }
        if (rc) status = rc;
    }
    if (n == 0) { fxr_fw_puts("fxr error=no-examples-linked\n"); status = 2; }
    if (fxr_fw_report() != 0 && status == 0) status = 3;
    return status;
}
