/* Built-in frame sources for fxr-lcd (frames.h).  Integer only, so a frame
   is the same bytes on every host; the cube goes through the core's
   transform pipeline (Q16.16 model/view/projection, fxr_project to window
   subpixels). */
#include "frames.h"

#include <string.h>

static const char *const example_names[LCD_EXAMPLE_COUNT] = { "pattern", "cube" };

int lcd_example_find(const char *name)
{
    for (int i = 0; i < LCD_EXAMPLE_COUNT; i++)
        if (strcmp(name, example_names[i]) == 0)
            return i;
    return -1;
}

const char *lcd_example_name(int example)
{
    return example >= 0 && example < LCD_EXAMPLE_COUNT ? example_names[example] : "?";
}

void lcd_put565be(const fxr_framebuffer *fb, int32_t x, int32_t row, int r, int g, int b)
{
    uint8_t *p;
    unsigned v;
    if (x < 0 || x >= fb->width || row < 0 || row >= fb->height)
        return;
    /* 8-bit channels -> 5:6:5, high byte first (the panel's wire order). */
    v = ((unsigned)(r & 0xF8) << 8) | ((unsigned)(g & 0xFC) << 3) | ((unsigned)(b & 0xFF) >> 3);
    p = (uint8_t *)fb->color + (size_t)row * (size_t)fb->stride + (size_t)x * 2;
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}

/* ---- pattern ---------------------------------------------------------- */

static void pattern_band(uint32_t frame, int32_t w, int32_t h, const fxr_framebuffer *fb, int32_t rows)
{
    static const uint8_t bars[8][3] = {
        {255, 255, 255}, {255, 255, 0}, {0, 255, 255}, {0, 255, 0},
        {255, 0, 255}, {255, 0, 0}, {0, 0, 255}, {0, 0, 0}
    };
    int32_t sq = w / 6;                                   /* moving square side */
    int32_t sx = (int32_t)((frame * 7u) % (uint32_t)(w - sq));
    int32_t sy = h / 2 + h / 8;
    for (int32_t r = 0; r < rows; r++) {
        int32_t y = fb->y0 + r;
        for (int32_t x = 0; x < w; x++) {
            int cr, cg, cb;
            if (x == 0 || y == 0 || x == w - 1 || y == h - 1) {
                cr = 255; cg = 255; cb = 255;             /* border: catches an off-by-one window */
            } else if (y < h / 2) {
                const uint8_t *c = bars[(x * 8) / w];
                cr = c[0]; cg = c[1]; cb = c[2];
            } else if (x >= sx && x < sx + sq && y >= sy && y < sy + sq) {
                cr = 255; cg = 128; cb = 0;
            } else {
                cr = cg = cb = (int)((x * 255) / (w - 1));  /* grey ramp: every 565 level */
                cb = (cb + (int)frame * 16) & 255;
            }
            lcd_put565be(fb, x, r, cr, cg, cb);
        }
    }
}

/* ---- cube ------------------------------------------------------------- */

typedef struct { int32_t x, y; bool ok; } cube_pt;   /* pixel coordinates */

static void cube_project(uint32_t frame, int32_t w, int32_t h, cube_pt pts[8])
{
    fxr_mat4 rot, view, mv;
    fxr_projection proj;
    fxr_vec3 axis, eye, target, up;
    fxr_viewport vp;
    /* 4 degrees per frame about a skew axis: every face turns into view. */
    fxr_angle a = (fxr_angle)((frame * (FXR_ANGLE_TURN / 90u)) & (FXR_ANGLE_TURN - 1u));
    fxr_vec3_set(&axis, FXR_Q16_ONE, 2 * FXR_Q16_ONE, FXR_Q16_HALF);
    fxr_mat4_rotate(&rot, a, &axis);
    fxr_vec3_set(&eye, 0, 0, FXR_Q16_INT(7));            /* Q16.16 world: the corners (sqrt 3 out) stay inside 45 degrees */
    fxr_vec3_set(&target, 0, 0, 0);
    fxr_vec3_set(&up, 0, FXR_Q16_ONE, 0);
    fxr_mat4_look_at(&view, &eye, &target, &up);
    fxr_mat4_mul(&mv, &view, &rot);
    fxr_projection_perspective(&proj, fxr_angle_from_deg(FXR_Q16_INT(45)),
                               fxr_div(FXR_Q16_INT(w), FXR_Q16_INT(h)), FXR_Q16_ONE, FXR_Q16_INT(20));
    vp.x = 0; vp.y = 0; vp.width = w; vp.height = h;
    for (int i = 0; i < 8; i++) {
        fxr_vec3 p, e;
        fxr_vec4 pe, clip;
        fxr_window win;
        /* corners of the cube [-1, 1]^3, Q16.16 object space */
        fxr_vec3_set(&p, (i & 1) ? FXR_Q16_ONE : -FXR_Q16_ONE, (i & 2) ? FXR_Q16_ONE : -FXR_Q16_ONE,
                     (i & 4) ? FXR_Q16_ONE : -FXR_Q16_ONE);
        fxr_mat4_mul_point(&pe, &mv, &p);                 /* Q16.16 eye space */
        fxr_vec3_set(&e, pe.x, pe.y, pe.z);
        fxr_projection_apply(&clip, &proj, &e);           /* Q16.16 clip space */
        pts[i].ok = fxr_clip_outcode(&clip) == 0 && fxr_project(&win, &clip, &vp);
        /* window subpixels -> the pixel whose square holds the point */
        pts[i].x = win.x >> FXR_SUBPIXEL_BITS;
        pts[i].y = win.y >> FXR_SUBPIXEL_BITS;
        if (!pts[i].ok) pts[i].x = pts[i].y = 0;
    }
}

/* Bresenham from a to b, only the pixels in the band's rows. */
static void line_band(const fxr_framebuffer *fb, int32_t rows, const cube_pt *a, const cube_pt *b,
                      int cr, int cg, int cb)
{
    int32_t x = a->x, y = a->y, dx = b->x - a->x, dy = b->y - a->y;
    int32_t sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1, err;
    dx = dx < 0 ? -dx : dx;
    dy = dy < 0 ? -dy : dy;
    err = dx - dy;
    for (;;) {
        if (y >= fb->y0 && y < fb->y0 + rows)
            lcd_put565be(fb, x, y - fb->y0, cr, cg, cb);
        if (x == b->x && y == b->y)
            break;
        int32_t e2 = 2 * err;
        if (e2 > -dy) { err -= dy; x += sx; }
        if (e2 < dx) { err += dx; y += sy; }
    }
}

static void cube_band(const cube_pt pts[8], int32_t w, int32_t h, const fxr_framebuffer *fb, int32_t rows)
{
    for (int32_t r = 0; r < rows; r++) {
        int32_t y = fb->y0 + r;
        for (int32_t x = 0; x < w; x++)
            lcd_put565be(fb, x, r, 0, (int)((y * 96) / h), 40 + (int)((x * 64) / w));
    }
    /* 12 edges: corner pairs differing in one bit; colour by axis. */
    for (int i = 0; i < 8; i++)
        for (int bit = 1; bit < 8; bit <<= 1) {
            int j = i | bit;
            if ((i & bit) || !pts[i].ok || !pts[j].ok)
                continue;
            line_band(fb, rows, &pts[i], &pts[j], bit == 1 ? 255 : 64, bit == 2 ? 255 : 64,
                      bit == 4 ? 255 : 64);
        }
}

int lcd_example_render2(int example, uint32_t frame, int32_t width, int32_t height,
                        fxr_framebuffer *band, void *color2, fxr_buffer_wait_fn wait,
                        fxr_band_fn cb, void *user)
{
    cube_pt pts[8];
    if (!band || !band->color || band->format != FXR_FMT_RGB565_BE || band->width != width
        || band->height < 1 || band->stride < width * 2 || width < 8 || height < 8
        || example < 0 || example >= LCD_EXAMPLE_COUNT)
        return FXR_ERR_ARG;
    if (example == LCD_EXAMPLE_CUBE)
        cube_project(frame, width, height, pts);
    void *color0 = band->color;
    unsigned n = 0;
    for (int32_t y0 = 0; y0 < height; y0 += band->height, n++) {
        int32_t rows = height - y0 < band->height ? height - y0 : band->height;
        band->color = (color2 && (n & 1u)) ? color2 : color0;
        if (wait)
            wait(user, band->color);
        band->y0 = y0;
        if (example == LCD_EXAMPLE_PATTERN)
            pattern_band(frame, width, height, band, rows);
        else
            cube_band(pts, width, height, band, rows);
        if (cb)
            cb(user, y0, rows, band);
    }
    band->color = color0;
    return FXR_OK;
}

int lcd_example_render(int example, uint32_t frame, int32_t width, int32_t height,
                       fxr_framebuffer *band, fxr_band_fn cb, void *user)
{
    return lcd_example_render2(example, frame, width, height, band, NULL, NULL, cb, user);
}
