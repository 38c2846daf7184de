/* Model, view and projection matrices; perspective divide and viewport
   (see fxr/transform.h for the spaces and formats). */
#include "fxr/transform.h"
#include "xmath.h"

static fxr_q16 ratio(int64_t num_q32, int64_t den_q16)
{
    /* (Q32.32 / Q16.16) -> Q16.16 with one rounding, saturated */
    return fxr_sat64(fxr_div64_round(num_q32, den_q16));
}

void fxr_mat4_translate(fxr_mat4 *m, fxr_q16 x, fxr_q16 y, fxr_q16 z)
{
    fxr_mat4_identity(m);
    m->m[3] = x; m->m[7] = y; m->m[11] = z;
}

void fxr_mat4_scale(fxr_mat4 *m, fxr_q16 x, fxr_q16 y, fxr_q16 z)
{
    fxr_mat4_identity(m);
    m->m[0] = x; m->m[5] = y; m->m[10] = z;
}

void fxr_mat4_rotate(fxr_mat4 *m, fxr_angle angle, const fxr_vec3 *axis)
{
    fxr_vec3 a;
    fxr_mat4_identity(m);
    if (!fxr_vec3_normalize(&a, axis))
        return;
    fxr_q16 c = fxr_cos(angle), s = fxr_sin(angle), t = FXR_Q16_ONE - c;
    fxr_q16 x = a.x, y = a.y, z = a.z;
    m->m[0] = fxr_mul(fxr_mul(x, x), t) + c;
    m->m[1] = fxr_mul(fxr_mul(x, y), t) - fxr_mul(z, s);
    m->m[2] = fxr_mul(fxr_mul(x, z), t) + fxr_mul(y, s);
    m->m[4] = fxr_mul(fxr_mul(y, x), t) + fxr_mul(z, s);
    m->m[5] = fxr_mul(fxr_mul(y, y), t) + c;
    m->m[6] = fxr_mul(fxr_mul(y, z), t) - fxr_mul(x, s);
    m->m[8] = fxr_mul(fxr_mul(x, z), t) - fxr_mul(y, s);
    m->m[9] = fxr_mul(fxr_mul(y, z), t) + fxr_mul(x, s);
    m->m[10] = fxr_mul(fxr_mul(z, z), t) + c;
}

bool fxr_mat4_look_at(fxr_mat4 *m, const fxr_vec3 *eye, const fxr_vec3 *target, const fxr_vec3 *up)
{
    fxr_vec3 d, f, s, u, t;
    fxr_mat4_identity(m);
    fxr_vec3_sub(&d, target, eye);
    if (!fxr_vec3_normalize(&f, &d))
        return false;
    fxr_vec3_cross(&t, &f, up);
    if (!fxr_vec3_normalize(&s, &t))
        return false;
    fxr_vec3_cross(&u, &s, &f);
    m->m[0] = s.x; m->m[1] = s.y; m->m[2] = s.z;
    m->m[4] = u.x; m->m[5] = u.y; m->m[6] = u.z;
    m->m[8] = -f.x; m->m[9] = -f.y; m->m[10] = -f.z;
    m->m[3] = fxr_sat64(-((fxr_vec3_dot64(&s, eye) + 32768) >> 16));
    m->m[7] = fxr_sat64(-((fxr_vec3_dot64(&u, eye) + 32768) >> 16));
    m->m[11] = fxr_sat64((fxr_vec3_dot64(&f, eye) + 32768) >> 16);
    return true;
}

/* round(num 2^sh / den) for sh = 16 or 32, den != 0, by long division in
   16-bit steps (no intermediate beyond 2^48 for |den| <= 2^32), saturated
   to int64 */
static int64_t ratio_sh(int64_t num, int64_t den, int sh)
{
    if (den < 0) { num = -num; den = -den; }
    int64_t r, q = fxr_sdivmod64(num, den, &r);         /* r has num's sign */
    for (int k = 16; k < sh; k += 16) {
        if (q > (INT64_MAX >> 16) || q < (INT64_MIN >> 16))
            return q > 0 ? INT64_MAX : INT64_MIN;
        int64_t r1 = r * 65536;
        int64_t r2;
        q = q * 65536 + fxr_sdivmod64(r1, den, &r2);
        r = r2;
    }
    if (q > (INT64_MAX >> 16) || q < (INT64_MIN >> 16))
        return q > 0 ? INT64_MAX : INT64_MIN;
    return q * 65536 + fxr_div64_round(r * 65536, den);
}

static void projection_z_row(fxr_projection *p)
{
    int64_t fn = (int64_t)p->f - p->n;
    /* A and B from the Q16.16 n and f, one rounding each into Q32.32 */
    if (p->ortho) {
        p->za = ratio_sh(-2 * 65536, fn, 32);
        p->zb = ratio_sh(-((int64_t)p->f + p->n), fn, 32);
        p->m.m[10] = ratio(-2 * ((int64_t)1 << 32), fn);
        p->m.m[11] = ratio(-((int64_t)p->f + p->n) * 65536, fn);
    } else {
        p->za = ratio_sh(-((int64_t)p->f + p->n), fn, 32);
        p->zb = ratio_sh(-2 * ((int64_t)p->f * p->n), fn, 16);   /* 2 f n: Q32.32, < 2^61 */
        p->m.m[10] = ratio(-((int64_t)p->f + p->n) * 65536, fn);
        p->m.m[11] = ratio(-2 * ((int64_t)p->f * p->n), fn);
    }
}

bool fxr_projection_frustum(fxr_projection *p, fxr_q16 l, fxr_q16 r, fxr_q16 b, fxr_q16 t, fxr_q16 n, fxr_q16 f)
{
    /* n + f < 32768 keeps the exact depth row of fxr_projection_apply
       inside int64 ((f + n) z_e + 2 f n < 2^62 + 2^61 for every z_e). */
    if (l == r || b == t || n <= 0 || f <= n || (int64_t)f + n > INT32_MAX)
        return false;
    int64_t rl = (int64_t)r - l, tb = (int64_t)t - b;
    fxr_mat4 *m = &p->m;
    for (int i = 0; i < 16; i++)
        m->m[i] = 0;
    m->m[0] = ratio(2 * (int64_t)n * 65536, rl);
    m->m[2] = ratio(((int64_t)r + l) * 65536, rl);
    m->m[5] = ratio(2 * (int64_t)n * 65536, tb);
    m->m[6] = ratio(((int64_t)t + b) * 65536, tb);
    m->m[14] = -FXR_Q16_ONE;
    p->n = n; p->f = f; p->ortho = false;
    projection_z_row(p);
    return true;
}

bool fxr_projection_ortho(fxr_projection *p, fxr_q16 l, fxr_q16 r, fxr_q16 b, fxr_q16 t, fxr_q16 n, fxr_q16 f)
{
    if (l == r || b == t || n == f)
        return false;
    int64_t rl = (int64_t)r - l, tb = (int64_t)t - b;
    fxr_mat4 *m = &p->m;
    for (int i = 0; i < 16; i++)
        m->m[i] = 0;
    m->m[0] = ratio(2 * ((int64_t)1 << 32), rl);
    m->m[3] = ratio(-((int64_t)r + l) * 65536, rl);
    m->m[5] = ratio(2 * ((int64_t)1 << 32), tb);
    m->m[7] = ratio(-((int64_t)t + b) * 65536, tb);
    m->m[15] = FXR_Q16_ONE;
    p->n = n; p->f = f; p->ortho = true;
    projection_z_row(p);
    return true;
}

bool fxr_projection_perspective(fxr_projection *p, fxr_angle fovy, fxr_q16 aspect, fxr_q16 n, fxr_q16 f)
{
    fxr_angle fv = fovy & 0xFFFFu;
    if (fv == 0 || fv >= FXR_ANGLE_TURN / 2u || aspect <= 0 || n <= 0 || f <= n
        || (int64_t)f + n > INT32_MAX)          /* see fxr_projection_frustum */
        return false;
    /* t = n tan(fovy/2); the matrix only needs cot(fovy/2) = cos/sin, one
       rounding: m0 = cot/aspect, m5 = cot.  fovy/2 falls on half a binary
       unit when fovy is odd; truncating it would cost 0.5 unit (7.7e-5 rad,
       a 1.5% error of cot at fovy = 1 degree), so both factors are taken
       as sums over the two neighbouring units, 2 sin and 2 cos of the exact
       half angle to within the chord error (< 1.2e-9), in Q15.16 (< 2^17).
       The Q16.16 table error (<= 1.2e-5 each, docs/fixed-point.md)
       dominates for small fovy. */
    fxr_angle h = fv >> 1, h1 = h + (fv & 1u);
    int64_t s2 = (int64_t)fxr_sin(h) + fxr_sin(h1);   /* 2 sin(fovy/2), Q16.16 */
    int64_t c2 = (int64_t)fxr_cos(h) + fxr_cos(h1);   /* 2 cos(fovy/2), Q16.16 */
    fxr_mat4 *m = &p->m;
    for (int i = 0; i < 16; i++)
        m->m[i] = 0;
    m->m[5] = ratio(c2 * 65536, s2);
    /* cot / aspect = c2 / (s2 aspect): Q16.16 * Q16.16 denominator (< 2^48)
       under a Q32 numerator (c2 <= 2^17, shifted: < 2^49) */
    m->m[0] = ratio(c2 << 32, s2 * aspect);
    m->m[14] = -FXR_Q16_ONE;
    p->n = n; p->f = f; p->ortho = false;
    projection_z_row(p);
    return true;
}

void fxr_projection_apply(fxr_vec4 *clip, const fxr_projection *p, const fxr_vec3 *e)
{
    fxr_vec4 o;
    fxr_mat4_mul_point(&o, &p->m, e);
    /* z_c = round(za z_e + zb) in Q16.16, exactly: za z_e (Q32.32 x
       Q16.16) needs 96 bits, so za = zh 2^32 + zl is split and the result
       is zh z_e + (zl z_e + zb 2^16) / 2^32, rounded once */
    int64_t zh = p->za >> 32;
    uint32_t zl = (uint32_t)p->za;
    int64_t hi = zh * e->z + (p->zb >> 16);
    int64_t lo = (int64_t)zl * e->z + (int64_t)(p->zb & 0xFFFF) * 65536;
    int64_t z = hi + (((lo >> 1) + ((int64_t)1 << 30)) >> 31);     /* floor: arithmetic shift */
    o.z = fxr_sat64(z);
    fxr_vec4_copy(clip, &o);
}

unsigned fxr_clip_outcode(const fxr_vec4 *c)
{
    unsigned code = 0;
    /* -w in 64 bits: w = INT32_MIN (a saturated value) would overflow */
    int64_t w = c->w;
    if (c->x < -w) code |= FXR_CLIP_LEFT;
    if (c->x > w) code |= FXR_CLIP_RIGHT;
    if (c->y < -w) code |= FXR_CLIP_BOTTOM;
    if (c->y > w) code |= FXR_CLIP_TOP;
    if (c->z < -w) code |= FXR_CLIP_NEAR;
    if (c->z > w) code |= FXR_CLIP_FAR;
    if (w <= 0) code |= FXR_CLIP_NEAR;
    return code;
}

bool fxr_project(fxr_window *out, const fxr_vec4 *c, const fxr_viewport *vp)
{
    int64_t w = c->w;
    if (w <= 0)
        return false;
    int64_t g = (int64_t)FXR_GUARD_BAND * w;
    if (c->x < -g || c->x > g || c->y < -g || c->y > g)
        return false;
    /* x_win = vx + (x/w + 1) * W/2, in subpixels: (x + w) W 2^(S-1) / w.
       |x + w| <= (G + 1) w < (G + 1) 2^31, so the product fits int64 while
       W 2^(S-1) (G + 1) < 2^32; the int32 result check below is stricter. */
    if (vp->width < 1 || vp->height < 1 || vp->width > (INT32_MAX >> (FXR_SUBPIXEL_BITS - 1)) / (FXR_GUARD_BAND + 1)
        || vp->height > (INT32_MAX >> (FXR_SUBPIXEL_BITS - 1)) / (FXR_GUARD_BAND + 1))
        return false;
    int64_t sx = fxr_div64_round(((int64_t)c->x + w) * vp->width * (FXR_SUBPIXEL_ONE / 2), w);
    /* y flipped (memory order): (w - y) H 2^(S-1) / w */
    int64_t sy = fxr_div64_round((w - (int64_t)c->y) * vp->height * (FXR_SUBPIXEL_ONE / 2), w);
    /* depth: (z/w + 1)/2 * 65535 * 2^14 = (z + w) 65535 2^13 / w */
    int64_t z = c->z;
    if (z < -w) z = -w;
    if (z > w) z = w;
    int64_t dz = fxr_div64_round((z + w) * (65535 * 8192), w);
    /* the viewport offset may still push a result out of int32 */
    int64_t ox = sx + (int64_t)vp->x * FXR_SUBPIXEL_ONE;
    int64_t oy = sy + (int64_t)vp->y * FXR_SUBPIXEL_ONE;
    if (ox < INT32_MIN || ox > INT32_MAX || oy < INT32_MIN || oy > INT32_MAX)
        return false;
    out->x = (int32_t)ox;
    out->y = (int32_t)oy;
    out->z14 = (int32_t)dz;
    return true;
}

void fxr_affine2d_identity(fxr_affine2d *m)
{
    m->a = FXR_Q16_ONE; m->b = 0; m->tx = 0;
    m->c = 0; m->d = FXR_Q16_ONE; m->ty = 0;
}

static void affine_premul(fxr_affine2d *m, fxr_q16 a, fxr_q16 b, fxr_q16 c, fxr_q16 d, fxr_q16 tx, fxr_q16 ty)
{
    /* m = [a b tx; c d ty] * m */
    fxr_q16 na = fxr_add_sat(fxr_mul_sat(a, m->a), fxr_mul_sat(b, m->c));
    fxr_q16 nb = fxr_add_sat(fxr_mul_sat(a, m->b), fxr_mul_sat(b, m->d));
    fxr_q16 ntx = fxr_add_sat(fxr_add_sat(fxr_mul_sat(a, m->tx), fxr_mul_sat(b, m->ty)), tx);
    fxr_q16 nc = fxr_add_sat(fxr_mul_sat(c, m->a), fxr_mul_sat(d, m->c));
    fxr_q16 nd = fxr_add_sat(fxr_mul_sat(c, m->b), fxr_mul_sat(d, m->d));
    fxr_q16 nty = fxr_add_sat(fxr_add_sat(fxr_mul_sat(c, m->tx), fxr_mul_sat(d, m->ty)), ty);
    m->a = na; m->b = nb; m->tx = ntx; m->c = nc; m->d = nd; m->ty = nty;
}

void fxr_affine2d_translate(fxr_affine2d *m, fxr_q16 tx, fxr_q16 ty) { affine_premul(m, FXR_Q16_ONE, 0, 0, FXR_Q16_ONE, tx, ty); }
void fxr_affine2d_scale(fxr_affine2d *m, fxr_q16 sx, fxr_q16 sy) { affine_premul(m, sx, 0, 0, sy, 0, 0); }
void fxr_affine2d_rotate(fxr_affine2d *m, fxr_angle a)
{
    fxr_q16 c = fxr_cos(a), s = fxr_sin(a);
    affine_premul(m, c, -s, s, c, 0, 0);
}

void fxr_affine2d_apply(const fxr_affine2d *m, int32_t x, int32_t y, int32_t *ox, int32_t *oy)
{
    int64_t X = (int64_t)m->a * x + (int64_t)m->b * y + m->tx;
    int64_t Y = (int64_t)m->c * x + (int64_t)m->d * y + m->ty;
    *ox = (int32_t)fxr_sat64((X + 32768) >> 16);
    *oy = (int32_t)fxr_sat64((Y + 32768) >> 16);
}
