/* The transform pipeline, stage by stage, against a double-precision
 * reference built from the same (exactly converted) fixed-point inputs:
 * model transforms (as glTranslate/glRotate/glScale), look-at (gluLookAt),
 * projections (glFrustum/glOrtho/gluPerspective), clip coordinates,
 * perspective divide + viewport + 16-bit depth, the end-to-end paths from
 * eye space and from world space (where the depth bound holds and where it
 * does not), extreme inputs, outcodes, and the integer 2D transforms.
 *
 * Units: LSB = 2^-16 (Q16.16); window x/y in pixels; depth in 16-bit depth
 * buffer units ("depth LSB"), continuous before the final rounding.
 */
#include "measure.h"
#include "fxr/transform.h"
#include <math.h>
#include <string.h>

#define EPS 1e-9
#define LSB (1.0 / 65536.0)
#define SUB ((double)FXR_SUBPIXEL_ONE)

static double d(int32_t v) { return fxr_q16_to_d(v); }

/* ---- double references (GL definitions, row-major, column vectors) ---- */

static void dm_identity(double *m)
{
    for (int i = 0; i < 16; i++)
        m[i] = (i % 5 == 0);
}

static void dm_mul(double *o, const double *a, const double *b)
{
    double t[16];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += a[4 * r + k] * b[4 * k + c];
            t[4 * r + c] = s;
        }
    memcpy(o, t, sizeof t);
}

static void dm_point(double *o, const double *m, const double *p)
{
    for (int r = 0; r < 4; r++)
        o[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
}

static void dm_rotate(double *m, double ang, double x, double y, double z)
{
    dm_identity(m);
    double l = sqrt(x * x + y * y + z * z);
    if (l == 0)
        return;
    x /= l; y /= l; z /= l;
    double c = cos(ang), s = sin(ang), t = 1 - c;
    m[0] = x * x * t + c;     m[1] = x * y * t - z * s; m[2] = x * z * t + y * s;
    m[4] = y * x * t + z * s; m[5] = y * y * t + c;     m[6] = y * z * t - x * s;
    m[8] = x * z * t - y * s; m[9] = y * z * t + x * s; m[10] = z * z * t + c;
}

static void dm_look_at(double *m, const double *e, const double *c, const double *up)
{
    double f[3] = { c[0] - e[0], c[1] - e[1], c[2] - e[2] };
    double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; i++) f[i] /= fl;
    double s[3] = { f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0] };
    double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; i++) s[i] /= sl;
    double u[3] = { s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0] };
    dm_identity(m);
    for (int i = 0; i < 3; i++) { m[i] = s[i]; m[4 + i] = u[i]; m[8 + i] = -f[i]; }
    m[3] = -(s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
    m[7] = -(u[0] * e[0] + u[1] * e[1] + u[2] * e[2]);
    m[11] = f[0] * e[0] + f[1] * e[1] + f[2] * e[2];
}

static void dm_frustum(double *m, double l, double r, double b, double t, double n, double f)
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = 2 * n / (r - l); m[2] = (r + l) / (r - l);
    m[5] = 2 * n / (t - b); m[6] = (t + b) / (t - b);
    m[10] = -(f + n) / (f - n); m[11] = -2 * f * n / (f - n);
    m[14] = -1;
}

static void dm_ortho(double *m, double l, double r, double b, double t, double n, double f)
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = 2 / (r - l); m[3] = -(r + l) / (r - l);
    m[5] = 2 / (t - b); m[7] = -(t + b) / (t - b);
    m[10] = -2 / (f - n); m[11] = -(f + n) / (f - n);
    m[15] = 1;
}

static void dm_perspective(double *m, double fovy, double aspect, double n, double f)
{
    double ct = 1 / tan(fovy / 2);
    memset(m, 0, 16 * sizeof *m);
    m[0] = ct / aspect; m[5] = ct;
    m[10] = (f + n) / (n - f); m[11] = 2 * f * n / (n - f);
    m[14] = -1;
}

/* clip -> window (subpixels, y down, as transform.h) and continuous depth. */
typedef struct { double x, y, depth; } dwin;
static void d_window(dwin *o, const double *clip, const fxr_viewport *vp)
{
    double xn = clip[0] / clip[3], yn = clip[1] / clip[3], zn = clip[2] / clip[3];
    if (zn < -1) zn = -1;
    if (zn > 1) zn = 1;
    o->x = (vp->x + (xn + 1) * vp->width / 2) * SUB;
    o->y = (vp->y + (1 - yn) * vp->height / 2) * SUB;
    o->depth = (zn + 1) / 2 * 65535.0;
}

static double angle_rad(fxr_angle a) { return (a & 0xFFFFu) * (2 * FXR_PI / 65536.0); }

/* ---- model transforms ---- */

FXR_TEST(transform_translate_scale_exact)
{
    fxr_mat4 m;
    fxr_vec3 p = { FXR_Q16_INT(3), -FXR_Q16_INT(5), 7 };
    fxr_vec4 o;
    fxr_mat4_translate(&m, FXR_Q16_INT(10), 1, FXR_Q16_MIN);
    fxr_mat4_mul_point(&o, &m, &p);
    FXR_CHECK("translate(10, 1 LSB, MIN)", o.x == FXR_Q16_INT(13) && o.y == -FXR_Q16_INT(5) + 1 && o.z == FXR_Q16_MIN + 7 && o.w == FXR_Q16_ONE);
    fxr_mat4_scale(&m, FXR_Q16_INT(2), -FXR_Q16_HALF, FXR_Q16_INT(1000));
    fxr_mat4_mul_point(&o, &m, &p);
    FXR_CHECK("scale(2, -0.5, 1000)", o.x == FXR_Q16_INT(6) && o.y == FXR_Q16_INT(5) / 2 && o.z == 7000);
    fxr_vec3 big = { FXR_Q16_INT(20000), 0, 0 };
    fxr_mat4_scale(&m, FXR_Q16_INT(2), 0, 0);
    fxr_mat4_mul_point(&o, &m, &big);
    FXR_CHECK_EQ_INT("scale overflow saturates", o.x, FXR_Q16_MAX);
}

/* Bound of one glRotate entry in LSB: the unit axis (normalize: 0.5006 LSB
   per component at the default FXR_RSQRT_NEWTON) enters xy(1-c) twice
   (|1-c| <= 2), the sin/cos table error (<= 1.18 LSB measured, 1.64
   documented) enters c, t = 1-c and the s term, plus three roundings. */
#define ROT_ENTRY_BOUND (2 * 2 * fxr_normalize_bound(16) + 3 * 1.64 + 1.5)

FXR_TEST(transform_rotate)
{
    uint64_t st = FXR_SEED ^ 0x20;
    double worst = 0;
    fxr_mat4 m;
    double r[16];
    for (int i = 0; i < FXR_NRAND; i++) {
        int bits = 1 + (int)(fxr_rand_u64(&st) % 31);
        fxr_vec3 axis = { (int32_t)fxr_rand_logmag(&st, bits, 1), (int32_t)fxr_rand_logmag(&st, bits, 1),
                          (int32_t)fxr_rand_logmag(&st, bits, 1) };
        if (i % 5 == 0) axis.y = axis.z = 0;          /* principal axes */
        fxr_angle a = (fxr_angle)fxr_rand_u64(&st);
        fxr_mat4_rotate(&m, a, &axis);
        dm_rotate(r, angle_rad(a), axis.x, axis.y, axis.z);
        for (int k = 0; k < 16; k++) {
            double e = fabs(d(m.m[k]) - r[k]) / LSB;
            if (e > worst) worst = e;
        }
    }
    FXR_MEASURE_LE("model", "fxr_mat4_rotate entry vs glRotate", "Q16.16", "any axis, any angle", worst, ROT_ENTRY_BOUND, "LSB");
    fxr_vec3 zero = { 0, 0, 0 };
    fxr_mat4_rotate(&m, 1234, &zero);
    FXR_CHECK("zero axis gives identity", m.m[0] == FXR_Q16_ONE && m.m[1] == 0 && m.m[5] == FXR_Q16_ONE && m.m[10] == FXR_Q16_ONE);
    fxr_vec3 zax = { 0, 0, FXR_Q16_ONE }, p = { FXR_Q16_ONE, 0, 0 };
    fxr_vec4 o;
    fxr_mat4_rotate(&m, 16384, &zax);
    fxr_mat4_mul_point(&o, &m, &p);
    /* exact when normalize is (FXR_RSQRT_NEWTON >= 1); else within the bound */
    FXR_CHECK("rotate 90 deg about z: x -> y (counter-clockwise, as glRotate)",
              abs(o.x) <= (FXR_RSQRT_NEWTON >= 1 ? 0 : 8) && abs(o.y - FXR_Q16_ONE) <= (FXR_RSQRT_NEWTON >= 1 ? 0 : 8));
}

FXR_TEST(transform_model_composition)
{
    /* M = T R S as glTranslate; glRotate; glScale, applied to points of an
       object; compared with the double product of the exact matrices. */
    uint64_t st = FXR_SEED ^ 0x21;
    double worst_rel = 0, worst_abs = 0;
    for (int i = 0; i < FXR_NRAND / 10; i++) {
        double s[3], t[3];
        for (int k = 0; k < 3; k++) {
            s[k] = exp(fxr_rand_range(&st, log(0.01), log(100.0))) * ((fxr_rand_u64(&st) & 1) ? -1 : 1);
            t[k] = fxr_rand_range(&st, -1000, 1000);
        }
        fxr_vec3 axis = { fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)) };
        fxr_angle a = (fxr_angle)fxr_rand_u64(&st);
        fxr_mat4 S, R, T, TR, M;
        fxr_mat4_scale(&S, fxr_d_to_q16(s[0]), fxr_d_to_q16(s[1]), fxr_d_to_q16(s[2]));
        fxr_mat4_rotate(&R, a, &axis);
        fxr_mat4_translate(&T, fxr_d_to_q16(t[0]), fxr_d_to_q16(t[1]), fxr_d_to_q16(t[2]));
        fxr_mat4_mul(&TR, &T, &R);
        fxr_mat4_mul(&M, &TR, &S);
        double dS[16], dR[16], dT[16], dM[16];
        dm_identity(dS); dS[0] = d(S.m[0]); dS[5] = d(S.m[5]); dS[10] = d(S.m[10]);
        dm_identity(dT); dT[3] = d(T.m[3]); dT[7] = d(T.m[7]); dT[11] = d(T.m[11]);
        dm_rotate(dR, angle_rad(a), axis.x, axis.y, axis.z);
        dm_mul(dM, dT, dR);
        dm_mul(dM, dM, dS);
        for (int k = 0; k < 8; k++) {
            fxr_vec3 p = { fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)) };
            double dp[3] = { d(p.x), d(p.y), d(p.z) }, ro[4];
            fxr_vec4 o;
            fxr_mat4_mul_point(&o, &M, &p);
            dm_point(ro, dM, dp);
            /* bound: rotate entries times |S p|_1, plus the roundings of
               R S (0.5 LSB x |p|_1), of T R (0 - exact) and of the product */
            double sp = fabs(dS[0] * dp[0]) + fabs(dS[5] * dp[1]) + fabs(dS[10] * dp[2]);
            double allowed = (ROT_ENTRY_BOUND * sp + 0.5 * (fabs(dp[0]) + fabs(dp[1]) + fabs(dp[2])) + 1.0) * LSB + EPS;
            const int32_t *g = &o.x;
            for (int r = 0; r < 3; r++) {
                double e = fabs(d(g[r]) - ro[r]);
                if (e > allowed) {
                    char c[64];
                    snprintf(c, sizeof c, "T R S point, scales %.3g %.3g %.3g", s[0], s[1], s[2]);
                    FXR_CHECK_LE(c, e, allowed);
                }
                if (e > worst_abs) worst_abs = e;
                if (e / LSB / (sp + 1) > worst_rel) worst_rel = e / LSB / (sp + 1);
            }
        }
    }
    FXR_MEASURE_LE("model", "T R S point error / (|S p|_1 + 1)", "Q16.16", "|s| 0.01..100, |t| <= 1000, |p| <= 1", worst_rel, ROT_ENTRY_BOUND + 1.5, "LSB");
    fxr_measure_print("model", "T R S point error (absolute)", "Q16.16", "|s| 0.01..100, |t| <= 1000, |p| <= 1", worst_abs, NAN, "units");
}

/* ---- view ---- */

FXR_TEST(transform_look_at)
{
    uint64_t st = FXR_SEED ^ 0x22;
    double worst_rot = 0, worst_pt = 0;
    fxr_mat4 m;
    double r[16];
    int tested = 0;
    for (int i = 0; i < FXR_NRAND / 4; i++) {
        fxr_vec3 e = { fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)) };
        fxr_vec3 c = { fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)) };
        fxr_vec3 up = { fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)) };
        double de[3] = { d(e.x), d(e.y), d(e.z) }, dc[3] = { d(c.x), d(c.y), d(c.z) }, du[3] = { d(up.x), d(up.y), d(up.z) };
        double f[3] = { dc[0] - de[0], dc[1] - de[1], dc[2] - de[2] };
        double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), ul = sqrt(du[0] * du[0] + du[1] * du[1] + du[2] * du[2]);
        double cr[3] = { f[1] * du[2] - f[2] * du[1], f[2] * du[0] - f[0] * du[2], f[0] * du[1] - f[1] * du[0] };
        double sinang = sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]) / (fl * ul);
        /* the documented use: up at least 30 degrees off the view direction,
           |up| >= 0.25 */
        if (fl < 1 || ul < 0.25 || sinang < 0.5)
            continue;
        tested++;
        FXR_CHECK("look_at accepts a valid camera", fxr_mat4_look_at(&m, &e, &c, &up));
        dm_look_at(r, de, dc, du);
        /* rotation rows: f (normalize, nb = 0.5 LSB per component), s =
           normalize(f x up): (sqrt(3) nb |up| + 0.87) / |f x up| + nb,
           u = s x f: both errors + 0.5 */
        double nb = fxr_normalize_bound(16);
        double es = (1.7321 * nb * ul + 0.87) / (sinang * ul) + nb;
        double rot_bound = es + 1.7321 * nb + 0.5 + 0.5 + EPS;
        for (int k = 0; k < 11; k++) {
            if (k == 3 || k == 7) continue;
            double ek = fabs(d(m.m[k]) - r[k]) / LSB;
            if (ek > worst_rot) worst_rot = ek;
            if (ek > rot_bound)
                FXR_CHECK_LE("look_at rotation entry", ek, rot_bound);
        }
        /* eye-space points: error ~ rotation error x distance to the camera */
        for (int k = 0; k < 4; k++) {
            fxr_vec3 p = { fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), fxr_d_to_q16(fxr_rand_range(&st, -100, 100)) };
            double dp[3] = { d(p.x), d(p.y), d(p.z) }, ro[4];
            fxr_vec4 o;
            fxr_mat4_mul_point(&o, &m, &p);
            dm_point(ro, r, dp);
            double dist = sqrt((dp[0] - de[0]) * (dp[0] - de[0]) + (dp[1] - de[1]) * (dp[1] - de[1]) + (dp[2] - de[2]) * (dp[2] - de[2]));
            double allowed = (rot_bound * sqrt(3) * dist + 1.5) * LSB + EPS;
            const int32_t *g = &o.x;
            for (int q = 0; q < 3; q++) {
                double ep = fabs(d(g[q]) - ro[q]);
                if (ep > allowed)
                    FXR_CHECK_LE("look_at eye-space point", ep, allowed);
                double rel = (ep / LSB - 1.5) / (dist + 1e-9);
                if (rel > worst_pt) worst_pt = rel;
            }
        }
    }
    FXR_CHECK_GE("look_at cases tested", tested, FXR_NRAND / 20);
    FXR_MEASURE_LE("view", "fxr_mat4_look_at rotation entries vs gluLookAt", "Q16.16", "|eye|,|target| <= 100, up >= 30 deg off", worst_rot, (1.7321 * fxr_normalize_bound(16) + 0.87 / 0.25) / 0.5 + 2.7321 * fxr_normalize_bound(16) + 1.0, "LSB");
    fxr_measure_print("view", "eye-space point error per unit camera distance", "Q16.16", "|p| <= 100", worst_pt, NAN, "LSB");
    fxr_vec3 e = { 0, 0, FXR_Q16_INT(5) }, up = { 0, FXR_Q16_ONE, 0 };
    FXR_CHECK("eye == target -> false", !fxr_mat4_look_at(&m, &e, &e, &up));
    FXR_CHECK("false leaves identity", m.m[0] == FXR_Q16_ONE && m.m[3] == 0 && m.m[11] == 0);
    fxr_vec3 t = { 0, FXR_Q16_INT(9), FXR_Q16_INT(5) };
    FXR_CHECK("up parallel to view -> false", !fxr_mat4_look_at(&m, &e, &t, &up));
    fxr_vec3 o = { 0, 0, 0 };
    FXR_CHECK("standard camera", fxr_mat4_look_at(&m, &e, &o, &up));
#if FXR_RSQRT_NEWTON >= 1
    FXR_CHECK("standard camera is a translation by -5", m.m[0] == FXR_Q16_ONE && m.m[5] == FXR_Q16_ONE && m.m[10] == FXR_Q16_ONE && m.m[11] == -FXR_Q16_INT(5));
#endif
}

/* ---- projection matrices ---- */

FXR_TEST(transform_projection_matrices)
{
    uint64_t st = FXR_SEED ^ 0x23;
    double wf = 0, wo = 0, wp = 0;
    fxr_projection p;
    double r[16];
    for (int i = 0; i < FXR_NRAND / 10; i++) {
        double n = exp(fxr_rand_range(&st, log(0.01), log(100.0)));
        double f = fmin(n * exp(fxr_rand_range(&st, log(1.01), log(1e4))), 32000.0);
        double w = exp(fxr_rand_range(&st, log(0.01), log(100.0))), h = exp(fxr_rand_range(&st, log(0.01), log(100.0)));
        double cx = fxr_rand_range(&st, -w, w), cy = fxr_rand_range(&st, -h, h);
        int32_t l = fxr_d_to_q16(cx - w / 2), rr = fxr_d_to_q16(cx + w / 2), b = fxr_d_to_q16(cy - h / 2), t = fxr_d_to_q16(cy + h / 2);
        int32_t qn = fxr_d_to_q16(n), qf = fxr_d_to_q16(f);
        if (l == rr || b == t || qn <= 0 || qf <= qn)
            continue;
        FXR_CHECK("frustum accepted", fxr_projection_frustum(&p, l, rr, b, t, qn, qf));
        dm_frustum(r, d(l), d(rr), d(b), d(t), d(qn), d(qf));
        for (int k = 0; k < 16; k++) {
            if (fabs(r[k]) >= 32768) continue;               /* saturated entries */
            double e = fabs(d(p.m.m[k]) - r[k]) / LSB;
            if (e > wf) wf = e;
        }
        FXR_CHECK("ortho accepted", fxr_projection_ortho(&p, l, rr, b, t, qn, qf));
        dm_ortho(r, d(l), d(rr), d(b), d(t), d(qn), d(qf));
        for (int k = 0; k < 16; k++) {
            if (fabs(r[k]) >= 32768) continue;
            double e = fabs(d(p.m.m[k]) - r[k]) / LSB;
            if (e > wo) wo = e;
        }
        /* gluPerspective: fovy 1..179 degrees */
        fxr_angle fovy = (fxr_angle)(182 + fxr_rand_u64(&st) % (32768 - 364));
        int32_t aspect = fxr_d_to_q16(exp(fxr_rand_range(&st, log(0.2), log(5.0))));
        FXR_CHECK("perspective accepted", fxr_projection_perspective(&p, fovy, aspect, qn, qf));
        dm_perspective(r, angle_rad(fovy), d(aspect), d(qn), d(qf));
        /* cot = cos/sin: the table errors (<= 1.64 LSB each) relative to
           sin(fovy/2) and cos(fovy/2), then one rounding (odd fovy: the
           half angle is between two binary units, see transform.c) */
        double hs = sin(angle_rad(fovy) / 2), hc = cos(angle_rad(fovy) / 2);
        double rel = 1.64 * LSB / hs + 1.64 * LSB / hc;
        for (int k = 0; k < 16; k++) {
            if (fabs(r[k]) >= 32768) continue;
            double e = fabs(d(p.m.m[k]) - r[k]) / LSB;
            double allowed = 0.5 + fabs(r[k]) * rel / LSB * 1.01 + EPS;
            if (k >= 8) allowed = 0.5 + EPS;                  /* the depth rows are exact ratios */
            if (e > allowed)
                FXR_CHECK_LE("perspective entry", e, allowed);
            if (k < 8 && e / (0.5 + fabs(r[k]) * rel / LSB) > wp) wp = e / (0.5 + fabs(r[k]) * rel / LSB);
        }
    }
    FXR_MEASURE_LE("projection", "fxr_projection_frustum entries vs glFrustum", "Q16.16", "n 0.01..100, f/n <= 1e4", wf, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("projection", "fxr_projection_ortho entries vs glOrtho", "Q16.16", "same", wo, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("projection", "fxr_projection_perspective entries / (0.5 + |m| * table error)", "Q16.16", "fovy 1..179 deg", wp, 1.01, "ratio");
    /* rejected volumes leave p untouched */
    memset(&p, 0x5A, sizeof p);
    FXR_CHECK("frustum l == r", !fxr_projection_frustum(&p, 0, 0, -1, 1, FXR_Q16_ONE, FXR_Q16_INT(10)));
    FXR_CHECK("frustum n <= 0", !fxr_projection_frustum(&p, -1, 1, -1, 1, 0, FXR_Q16_INT(10)));
    FXR_CHECK("frustum f <= n", !fxr_projection_frustum(&p, -1, 1, -1, 1, FXR_Q16_INT(10), FXR_Q16_INT(10)));
    FXR_CHECK("frustum n + f >= 32768", !fxr_projection_frustum(&p, -1, 1, -1, 1, FXR_Q16_INT(2), FXR_Q16_INT(32767)));
    FXR_CHECK("ortho n == f", !fxr_projection_ortho(&p, -1, 1, -1, 1, FXR_Q16_ONE, FXR_Q16_ONE));
    FXR_CHECK("perspective fovy 0", !fxr_projection_perspective(&p, 0, FXR_Q16_ONE, FXR_Q16_ONE, FXR_Q16_INT(10)));
    FXR_CHECK("perspective fovy half turn", !fxr_projection_perspective(&p, 32768, FXR_Q16_ONE, FXR_Q16_ONE, FXR_Q16_INT(10)));
    FXR_CHECK("perspective aspect 0", !fxr_projection_perspective(&p, 8192, 0, FXR_Q16_ONE, FXR_Q16_INT(10)));
    unsigned char *bytes = (unsigned char *)&p;
    int untouched = 1;
    for (size_t i = 0; i < sizeof p; i++)
        if (bytes[i] != 0x5A) untouched = 0;
    FXR_CHECK("rejected volumes leave p untouched", untouched);
    FXR_CHECK("ortho with n < 0 (as glOrtho) accepted", fxr_projection_ortho(&p, -1, 1, -1, 1, -FXR_Q16_INT(10), FXR_Q16_INT(10)));
}

/* ---- clip coordinates ---- */

/* Random eye point inside the frustum (l r b t at the near plane n), with
   w = -z_e log-uniform in [wlo, whi]. */
static void rand_eye_in_frustum(uint64_t *st, fxr_vec3 *e, double l, double r, double b, double t, double n, double wlo, double whi)
{
    double w = exp(fxr_rand_range(st, log(wlo), log(whi)));
    double xn = fxr_rand_range(st, -1, 1), yn = fxr_rand_range(st, -1, 1);
    double xe = ((xn * (r - l) + (r + l)) / 2) * w / n, ye = ((yn * (t - b) + (t + b)) / 2) * w / n;
    fxr_vec3_set(e, fxr_d_to_q16(xe), fxr_d_to_q16(ye), fxr_d_to_q16(-w));
}

FXR_TEST(transform_clip_coords)
{
    uint64_t st = FXR_SEED ^ 0x24;
    double wxy = 0, wz = 0, wzo = 0;
    fxr_projection p;
    double r[16];
    for (int i = 0; i < FXR_NRAND; i++) {
        int ortho = i & 1;
        double n = exp(fxr_rand_range(&st, log(0.05), log(50.0)));
        double f = fmin(n * exp(fxr_rand_range(&st, log(2.0), log(1e4))), 30000.0);
        double hw = n * exp(fxr_rand_range(&st, log(0.1), log(3.0)));
        int32_t qn = fxr_d_to_q16(n), qf = fxr_d_to_q16(f), ql = fxr_d_to_q16(-hw), qr = fxr_d_to_q16(hw * 1.2), qb = fxr_d_to_q16(-hw * 0.75), qt = fxr_d_to_q16(hw * 0.7);
        fxr_vec3 e;
        if (ortho) {
            fxr_projection_ortho(&p, ql, qr, qb, qt, qn, qf);
            dm_ortho(r, d(ql), d(qr), d(qb), d(qt), d(qn), d(qf));
            fxr_vec3_set(&e, fxr_d_to_q16(fxr_rand_range(&st, d(ql), d(qr))), fxr_d_to_q16(fxr_rand_range(&st, d(qb), d(qt))),
                         fxr_d_to_q16(-fxr_rand_range(&st, n, f)));
        } else {
            fxr_projection_frustum(&p, ql, qr, qb, qt, qn, qf);
            dm_frustum(r, d(ql), d(qr), d(qb), d(qt), d(qn), d(qf));
            rand_eye_in_frustum(&st, &e, d(ql), d(qr), d(qb), d(qt), d(qn), d(qn), d(qf));
        }
        double de[3] = { d(e.x), d(e.y), d(e.z) }, rc[4];
        dm_point(rc, r, de);
        fxr_vec4 c;
        fxr_projection_apply(&c, &p, &e);
        /* x, y, w: rounded matrix entries (0.5 LSB each) times the eye
           coordinates, plus one rounding */
        double allowed = (0.5 * (fabs(de[0]) + fabs(de[1]) + fabs(de[2]) + 1) + 0.5) * LSB + EPS;
        double ex = fmax(fabs(d(c.x) - rc[0]), fabs(d(c.y) - rc[1]));
        if (ex > allowed)
            FXR_CHECK_LE("clip x/y", ex, allowed);
        FXR_CHECK_LE("clip w", fabs(d(c.w) - rc[3]), allowed);
        double rel = (ex / LSB - 0.5) / (0.5 * (fabs(de[0]) + fabs(de[1]) + fabs(de[2]) + 1));
        if (rel > wxy) wxy = rel;
        /* z: the Q32.32 depth row (coefficients rounded once: 2^-33 each)
           with one rounding: 0.5 LSB + (|z_e| + 1) 2^-17 LSB */
        double ez = fabs(d(c.z) - rc[2]) / LSB - (fabs(de[2]) + 1) / 131072.0;
        if (ortho) { if (ez > wzo) wzo = ez; }
        else if (ez > wz) wz = ez;
    }
    FXR_MEASURE_LE("clip", "clip x/y/w: (error - 0.5) / (0.5 |e|_1 + 0.5)", "Q16.16", "eye points in the volume", wxy, 1.0 + EPS, "ratio");
    FXR_MEASURE_LE("clip", "clip z (perspective) vs exact GL depth row, less the Q32.32 coefficient term (|z_e| + 1) 2^-17", "Q16.16", "n 0.05..50, f/n 2..1e4", wz, 0.5 + 1e-6, "LSB");
    FXR_MEASURE_LE("clip", "clip z (ortho) vs exact GL depth row, less the same term", "Q16.16", "same", wzo, 0.5 + 1e-6, "LSB");
}

/* ---- perspective divide + viewport + depth ---- */

FXR_TEST(transform_project_window)
{
    /* Exact clip inputs (any Q16.16 w > 0, x/y within the guard band, z in
       [-w, w]): one rounding per output. */
    uint64_t st = FXR_SEED ^ 0x25;
    const fxr_viewport vps[3] = { { 0, 0, 1920, 1080 }, { 10, 20, 240, 320 }, { -5, 3, 1, 1 } };
    double wxy = 0, wz = 0;
    int d16_off = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        const fxr_viewport *vp = &vps[i % 3];
        int32_t w = (int32_t)fxr_rand_logmag(&st, 31, 0);
        int64_t g = (int64_t)FXR_GUARD_BAND * w;
        fxr_vec4 c;
        c.w = w;
        c.x = (int32_t)fmax(fmin((double)g * fxr_rand_range(&st, -1, 1), 2147483647.0), -2147483648.0);
        c.y = (int32_t)fmax(fmin((double)g * fxr_rand_range(&st, -1, 1), 2147483647.0), -2147483648.0);
        c.z = (int32_t)((double)w * fxr_rand_range(&st, -1, 1));
        fxr_window o;
        if (!fxr_project(&o, &c, vp)) {
            FXR_CHECK("project accepts clip inside the guard band", 0);
            continue;
        }
        double dc[4] = { c.x, c.y, c.z, c.w };
        dwin rw;
        d_window(&rw, dc, vp);
        double e = fmax(fabs(o.x - rw.x), fabs(o.y - rw.y)) / SUB;
        if (e > wxy) wxy = e;
        double ez = fabs(o.z14 / 16384.0 - rw.depth);
        if (ez > wz) wz = ez;
        /* z14 is within 2^-15 of the exact depth, so the stored 16-bit
           depth can differ from round(double) only where the exact depth is
           that close to a rounding tie (where the double reference itself
           may fall either side) */
        double tie_dist = fabs(rw.depth - floor(rw.depth) - 0.5);
        if (fxr_depth16(o.z14) != (uint16_t)floor(rw.depth + 0.5) && tie_dist > 0.5 / 16384 + 1e-9) d16_off++;
    }
    char b[64];
    snprintf(b, sizeof b, "%d subpixel bits", FXR_SUBPIXEL_BITS);
    FXR_MEASURE_LE("window", "window x/y from exact clip coords", b, "w > 0, |x|,|y| <= guard band w", wxy, 0.5 / SUB + EPS, "pixel");
    FXR_MEASURE_LE("window", "window depth (z14) from exact clip coords", "16-bit units, 14 fraction bits", "z in [-w, w]", wz, 0.5 / 16384 + EPS, "depth LSB");
    FXR_MEASURE_LE("window", "16-bit depth != round(double), away from ties", "uint16", "z in [-w, w]", d16_off, 0, "count");
}

/* The bound on continuous depth error (depth LSB) of an eye-space point at
   distance w: clip z is rounded once (2^-17), divided by w, scaled by
   65535/2, then z14 is rounded (2^-15 depth LSB). */
/* clip z error 0.5 LSB + (|z_e| + 1) 2^-17 LSB (the Q32.32 depth row), |z_e| = w */
static double eye_depth_bound(double w) { return 65535.0 / 2 * (LSB / 2 + LSB * (w + 1) / 131072.0) / w + 1.0 / 32768 + 1e-7; }

/* Bound on window x/y error (pixels) of an eye-space point: clip x/y error
   (see transform_clip_coords) over w, times W/2, plus the final rounding. */
static double eye_xy_bound(const double *de, double w, int size)
{
    return size / 2.0 * (0.5 * (fabs(de[0]) + fabs(de[1]) + fabs(de[2]) + 1) + 0.5) * LSB / w + 0.5 / SUB + 1e-7;
}

FXR_TEST(transform_eye_to_window)
{
    /* perspective volumes, eye-space inputs: where do x/y stay within 1/16
       pixel and depth within 1 LSB of round(double)? */
    static const double nears[] = { 0.1, 0.25, 0.5, 1, 3 };
    static const double ratios[] = { 10, 1e2, 1e3, 1e4 };
    const fxr_viewport vp = { 0, 0, 1920, 1080 };
    uint64_t st = FXR_SEED ^ 0x26;
    double worst_d16_by_n[5] = { 0 }, worst_xy_by_n[5] = { 0 }, worst_cd_by_n[5] = { 0 };
    double worst_xy_ok = 0;
    int worst_d16_ok = 0;
    for (int ni = 0; ni < 5; ni++)
        for (int ri = 0; ri < 4; ri++) {
            double n = nears[ni], f = n * ratios[ri];
            int32_t qn = fxr_d_to_q16(n), qf = fxr_d_to_q16(f);
            double hw = n * 0.7, hh = n * 0.45;          /* ~70 x 48 degree fov */
            int32_t ql = fxr_d_to_q16(-hw), qr = fxr_d_to_q16(hw), qb = fxr_d_to_q16(-hh), qt = fxr_d_to_q16(hh);
            fxr_projection p;
            FXR_CHECK("frustum accepted", fxr_projection_frustum(&p, ql, qr, qb, qt, qn, qf));
            double r[16];
            dm_frustum(r, d(ql), d(qr), d(qb), d(qt), d(qn), d(qf));
            for (int i = 0; i < FXR_NRAND / 20; i++) {
                fxr_vec3 e;
                /* half the points crowd the near plane, where depth is hardest */
                double whi = (i & 1) ? d(qf) : d(qn) * 2;
                rand_eye_in_frustum(&st, &e, d(ql), d(qr), d(qb), d(qt), d(qn), d(qn), whi);
                double de[3] = { d(e.x), d(e.y), d(e.z) }, rc[4];
                dm_point(rc, r, de);
                if (rc[3] <= 0 || fabs(rc[0]) > rc[3] || fabs(rc[1]) > rc[3] || fabs(rc[2]) > rc[3])
                    continue;                           /* rounding moved it out */
                fxr_vec4 c;
                fxr_window o;
                fxr_projection_apply(&c, &p, &e);
                FXR_CHECK("project inside the volume", fxr_project(&o, &c, &vp));
                dwin rw;
                d_window(&rw, rc, &vp);
                double w = rc[3];
                double exy = fmax(fabs(o.x - rw.x), fabs(o.y - rw.y)) / SUB;
                double ed = fabs(o.z14 / 16384.0 - rw.depth);
                int d16 = abs((int)fxr_depth16(o.z14) - (int)floor(rw.depth + 0.5));
                double bxy = eye_xy_bound(de, w, vp.width), bd = eye_depth_bound(w);
                if (exy > bxy) FXR_CHECK_LE("eye -> window x/y, derived bound", exy, bxy);
                if (ed > bd) FXR_CHECK_LE("eye -> window depth, derived bound", ed, bd);
                if (exy > worst_xy_by_n[ni]) worst_xy_by_n[ni] = exy;
                if (d16 > worst_d16_by_n[ni]) worst_d16_by_n[ni] = d16;
                if (ed > worst_cd_by_n[ni]) worst_cd_by_n[ni] = ed;
                /* the bounds, in the domain where they are claimed:
                   w >= 0.5 (x/y at 1920 px) and w >= 0.26 (depth) */
                if (w >= 0.5 && exy > worst_xy_ok) worst_xy_ok = exy;
                if (w >= 0.26 && d16 > worst_d16_ok) worst_d16_ok = d16;
            }
        }
    /* 1/16 pixel needs at least 4 subpixel bits (the rounding alone is half a subpixel) */
    double xy_claim = FXR_SUBPIXEL_BITS >= 4 ? 1.0 / 16 : 0.5 / SUB + 1.0 / 32;
    FXR_MEASURE_LE("eye-to-window", "window x/y, eye-space input, w >= 0.5, 1920x1080", "subpixels", "f/n up to 1e4", worst_xy_ok, xy_claim, "pixel");
    FXR_MEASURE_LE("eye-to-window", "|depth16 - round(double)|, eye-space input, w >= 0.26", "uint16", "f/n up to 1e4", worst_d16_ok, 1, "depth LSB");
    for (int ni = 0; ni < 5; ni++) {
        char q[96], rg[64];
        snprintf(q, sizeof q, "|depth16 - round(double)|, eye-space input, near = %g", nears[ni]);
        snprintf(rg, sizeof rg, "w in [n, f], f/n 10..1e4");
        fxr_measure_print("eye-to-window", q, "uint16", rg, worst_d16_by_n[ni], NAN, "depth LSB");
        snprintf(q, sizeof q, "depth before rounding (z14) vs double, eye-space input, near = %g", nears[ni]);
        FXR_MEASURE_LE("eye-to-window", q, "z14", rg, worst_cd_by_n[ni], eye_depth_bound(nears[ni]), "depth LSB");
        snprintf(q, sizeof q, "window x/y, eye-space input, near = %g, 1920x1080", nears[ni]);
        fxr_measure_print("eye-to-window", q, "subpixels", rg, worst_xy_by_n[ni], NAN, "pixel");
    }
}

FXR_TEST(transform_world_to_window)
{
    /* World-space inputs through a fixed-point look-at * model matrix: the
       eye-space rounding (and the view rotation error times the distance to
       the camera) adds to the depth error; find the worst case per near
       distance and per depth band w/n. */
    static const double nears[] = { 0.5, 1, 4, 16 };
    static const double bands[] = { 1.0, 1.25, 2, 4, 1e9 };   /* w/n band edges */
    const fxr_viewport vp = { 0, 0, 1920, 1080 };
    uint64_t st = FXR_SEED ^ 0x27;
    int worst[4][4] = { { 0 } };
    double worst_cd[4] = { 0 };
    double worst_xy[4] = { 0 }, worst_ez = 0;
    for (int ni = 0; ni < 4; ni++) {
        double n = nears[ni], f = fmin(n * 1e4, 32000.0);
        for (int cam = 0; cam < 50; cam++) {
            /* camera 5..50 near-distances from a target near the origin */
            double dist = n * fxr_rand_range(&st, 5, 50);
            double th = fxr_rand_range(&st, 0, 2 * FXR_PI), ph = fxr_rand_range(&st, -1.2, 1.2);
            fxr_vec3 tg = { fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), 0 };
            fxr_vec3 ey = { fxr_d_to_q16(d(tg.x) + dist * cos(ph) * cos(th)), fxr_d_to_q16(d(tg.y) + dist * sin(ph)),
                            fxr_d_to_q16(dist * cos(ph) * sin(th)) };
            fxr_vec3 up = { 0, FXR_Q16_ONE, 0 };
            fxr_mat4 V;
            fxr_projection P;
            if (!fxr_mat4_look_at(&V, &ey, &tg, &up))
                continue;
            int32_t qn = fxr_d_to_q16(n), qf = fxr_d_to_q16(f);
            fxr_angle fovy = 60 * 65536 / 360;
            FXR_CHECK("perspective", fxr_projection_perspective(&P, fovy, fxr_d_to_q16(16.0 / 9), qn, qf));
            double dV[16], dP[16], de[3] = { d(ey.x), d(ey.y), d(ey.z) }, dt[3] = { d(tg.x), d(tg.y), d(tg.z) }, du[3] = { 0, 1, 0 };
            dm_look_at(dV, de, dt, du);
            /* the reference uses the fixed projection's x/y rows (tested
               above) and the exact depth row, isolating the view error */
            dm_perspective(dP, angle_rad(fovy), d(fxr_d_to_q16(16.0 / 9)), d(qn), d(qf));
            dP[0] = d(P.m.m[0]); dP[5] = d(P.m.m[5]);
            for (int i = 0; i < 400; i++) {
                /* world points: eye-space position in the volume, mapped back
                   with the exact inverse view (rotation transpose) */
                double w = n * exp(fxr_rand_range(&st, 0, log(i & 1 ? 4.0 : 60.0)));
                double xe = fxr_rand_range(&st, -0.9, 0.9) * w / dP[0], ye = fxr_rand_range(&st, -0.9, 0.9) * w / dP[5], ze = -w;
                double pw[3];
                for (int k = 0; k < 3; k++)
                    pw[k] = dV[k] * (xe - dV[3]) + dV[4 + k] * (ye - dV[7]) + dV[8 + k] * (ze - dV[11]);
                fxr_vec3 q = { fxr_d_to_q16(pw[0]), fxr_d_to_q16(pw[1]), fxr_d_to_q16(pw[2]) };
                double dq[3] = { d(q.x), d(q.y), d(q.z) }, rv[4], rc[4];
                dm_point(rv, dV, dq);
                dm_point(rc, dP, rv);
                if (rc[3] <= 0 || fabs(rc[0]) > rc[3] || fabs(rc[1]) > rc[3] || fabs(rc[2]) > rc[3])
                    continue;
                fxr_vec4 ve, c;
                fxr_vec3 e3;
                fxr_window o;
                fxr_mat4_mul_point(&ve, &V, &q);
                fxr_vec3_set(&e3, ve.x, ve.y, ve.z);
                fxr_projection_apply(&c, &P, &e3);
                if (!fxr_project(&o, &c, &vp)) {
                    FXR_CHECK("project a visible point", 0);
                    continue;
                }
                dwin rw;
                d_window(&rw, rc, &vp);
                double ez = fabs(d(ve.z) - rv[2]) / LSB / (sqrt(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2]) + 1);
                if (ez > worst_ez) worst_ez = ez;
                int d16 = abs((int)fxr_depth16(o.z14) - (int)floor(rw.depth + 0.5));
                int band = 0;
                while (band < 3 && rc[3] / n >= bands[band + 1]) band++;
                if (d16 > worst[ni][band]) worst[ni][band] = d16;
                double cd = fabs(o.z14 / 16384.0 - rw.depth);
                if (cd > worst_cd[ni]) worst_cd[ni] = cd;
                double exy = fmax(fabs(o.x - rw.x), fabs(o.y - rw.y)) / SUB;
                if (exy > worst_xy[ni]) worst_xy[ni] = exy;
            }
        }
    }
    /* the view error itself, as transform_look_at bounds it (up is 90 deg
       off +-33 deg here) */
    FXR_MEASURE_LE("world-to-window", "eye z error per unit camera distance (+1)", "Q16.16", "look-at, |eye| <= 800", worst_ez, 6.0, "LSB");
    for (int ni = 0; ni < 4; ni++) {
        for (int b = 0; b < 4; b++) {
            char q[128], rg[64];
            snprintf(q, sizeof q, "|depth16 - round(double)|, world input, near = %g, w/n in [%g, %g)", nears[ni], bands[b], bands[b + 1]);
            snprintf(rg, sizeof rg, "camera 5..50 n from target, f = 1e4 n");
            fxr_measure_print("world-to-window", q, "uint16", rg, worst[ni][b], NAN, "depth LSB");
        }
        char q[96];
        snprintf(q, sizeof q, "depth before rounding (z14) vs double, world input, near = %g", nears[ni]);
        fxr_measure_print("world-to-window", q, "z14", "w in [n, 60 n]", worst_cd[ni], NAN, "depth LSB");
        snprintf(q, sizeof q, "window x/y, world input, near = %g, 1920x1080", nears[ni]);
        fxr_measure_print("world-to-window", q, "subpixels", "same", worst_xy[ni], NAN, "pixel");
    }
}

/* ---- extremes ---- */

static const char *b_cfg(void)
{
    static char b[64];
    snprintf(b, sizeof b, "S = %d, G = %d", FXR_SUBPIXEL_BITS, FXR_GUARD_BAND);
    return b;
}

FXR_TEST(transform_extremes)
{
    fxr_window o;
    const fxr_viewport vp = { 0, 0, 640, 480 };
    fxr_vec4 c = { 0, 0, 0, 1 };                      /* w = 1 LSB */
    FXR_CHECK("w = 1 LSB accepted", fxr_project(&o, &c, &vp));
    FXR_CHECK("w = 1 LSB: centre of the viewport", o.x == 320 * FXR_SUBPIXEL_ONE && o.y == 240 * FXR_SUBPIXEL_ONE && o.z14 == 65535 * 8192);
    c.x = FXR_GUARD_BAND; c.y = -FXR_GUARD_BAND; c.z = -1;
    FXR_CHECK("w = 1 LSB at the guard band corner", fxr_project(&o, &c, &vp));
    FXR_CHECK_EQ_INT("  x", o.x, (int32_t)((FXR_GUARD_BAND + 1) * 320 * FXR_SUBPIXEL_ONE));
    FXR_CHECK_EQ_INT("  y", o.y, (int32_t)((FXR_GUARD_BAND + 1) * 240 * FXR_SUBPIXEL_ONE));
    FXR_CHECK_EQ_INT("  z14 (near)", o.z14, 0);
    c.x = FXR_GUARD_BAND + 1;
    FXR_CHECK("x beyond the guard band rejected", !fxr_project(&o, &c, &vp));
    c.x = 0; c.w = 0;
    FXR_CHECK("w = 0 rejected", !fxr_project(&o, &c, &vp));
    c.w = FXR_Q16_MIN;
    FXR_CHECK("w = MIN rejected", !fxr_project(&o, &c, &vp));
    fxr_vec4 big = { FXR_Q16_MAX, -FXR_Q16_MAX, FXR_Q16_MAX, FXR_Q16_MAX };
    FXR_CHECK("x, w = MAX", fxr_project(&o, &big, &vp));
    FXR_CHECK("x, w = MAX: right/bottom edge, far", o.x == 640 * FXR_SUBPIXEL_ONE && o.y == 480 * FXR_SUBPIXEL_ONE && fxr_depth16(o.z14) == 65535);
    fxr_vec4 zout = { 0, 0, FXR_Q16_MIN, FXR_Q16_ONE };
    FXR_CHECK("z < -w clamps to the near plane", fxr_project(&o, &zout, &vp) && o.z14 == 0);
    /* viewport limits (docs/fixed-point.md): largest size, offset overflow */
    int32_t wmax = (INT32_MAX >> (FXR_SUBPIXEL_BITS - 1)) / (FXR_GUARD_BAND + 1);
    fxr_viewport huge = { 0, 0, wmax, wmax };
    fxr_vec4 corner = { 0, 0, 0, FXR_Q16_MAX / FXR_GUARD_BAND };
    corner.x = corner.w * FXR_GUARD_BAND;
    FXR_CHECK("largest viewport, guard band corner fits", fxr_project(&o, &corner, &huge));
    FXR_CHECK_GE("  x", o.x, 0);
    fxr_measure_print("window", "largest viewport width/height fxr_project accepts (this build)", b_cfg(), "(2^31-1 >> (S-1)) / (G+1)", wmax, NAN, "pixels");
    huge.width = wmax + 1;
    FXR_CHECK("viewport one pixel wider rejected", !fxr_project(&o, &corner, &huge));
    huge.width = 0;
    FXR_CHECK("viewport width 0 rejected", !fxr_project(&o, &corner, &huge));
    fxr_viewport off = { INT32_MAX / FXR_SUBPIXEL_ONE, 0, 640, 480 };
    FXR_CHECK("viewport offset overflowing int32 rejected", !fxr_project(&o, &corner, &off));

    /* near and far planes, near/far ratio 1e4: depth exactly 0 and 65535 */
    static const double nears[] = { 0.01, 0.1, 1, 3 };
    for (int i = 0; i < 4; i++) {
        fxr_projection p;
        int32_t n = fxr_d_to_q16(nears[i]), f = fxr_d_to_q16(nears[i] * 1e4);
        FXR_CHECK("frustum near/far 1e4", fxr_projection_frustum(&p, -n, n, -n, n, n, f));
        fxr_vec3 e = { n / 2, -n / 3, -n };
        fxr_vec4 cc;
        fxr_projection_apply(&cc, &p, &e);
        FXR_CHECK("point on the near plane: z_c == -w exactly", cc.z == -cc.w);
        FXR_CHECK("near plane -> depth 0", fxr_project(&o, &cc, &vp) && fxr_depth16(o.z14) == 0);
        FXR_CHECK_EQ_INT("near plane outcode", fxr_clip_outcode(&cc), 0);
        fxr_vec3 ef = { f / 2, f / 2, -f };
        fxr_projection_apply(&cc, &p, &ef);
        FXR_CHECK("point on the far plane: z_c == w exactly", cc.z == cc.w);
        FXR_CHECK("far plane -> depth 65535", fxr_project(&o, &cc, &vp) && fxr_depth16(o.z14) == 65535);
        /* z_c - w = 2 n (w - f) / (f - n): 1% beyond the far plane is at
           least 2e-4 * n clip units, above the clip z rounding (2^-17) */
        fxr_vec3 beyond = { 0, 0, -(int32_t)((int64_t)f * 101 / 100) };
        fxr_projection_apply(&cc, &p, &beyond);
        FXR_CHECK("1% beyond far: FAR outcode", (fxr_clip_outcode(&cc) & FXR_CLIP_FAR) != 0);
        /* eye points at the ends of the range: no overflow, saturated clip */
        fxr_vec3 ext = { FXR_Q16_MAX, FXR_Q16_MIN, FXR_Q16_MIN };
        fxr_projection_apply(&cc, &p, &ext);
        FXR_CHECK("extreme eye point: w = 32768 saturated", cc.w == FXR_Q16_MAX);
        fxr_vec3 ext2 = { 0, 0, FXR_Q16_MAX };
        fxr_projection_apply(&cc, &p, &ext2);
        FXR_CHECK("point far behind the camera: NEAR outcode", (fxr_clip_outcode(&cc) & FXR_CLIP_NEAR) != 0);
    }
    fxr_projection p;
    FXR_CHECK("largest accepted volume n + f = 32768 - 1 LSB",
              fxr_projection_frustum(&p, -FXR_Q16_ONE, FXR_Q16_ONE, -FXR_Q16_ONE, FXR_Q16_ONE, FXR_Q16_ONE, FXR_Q16_MAX - FXR_Q16_ONE));
    fxr_vec3 ext = { FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN };
    fxr_vec4 cc;
    fxr_projection_apply(&cc, &p, &ext);                 /* UBSan: numerator < 2^63 */
    FXR_CHECK("largest volume, extreme point saturates", cc.z == FXR_Q16_MAX || cc.z == FXR_Q16_MIN);
}

FXR_TEST(transform_outcode)
{
    fxr_vec4 c = { 0, 0, 0, FXR_Q16_ONE };
    FXR_CHECK_EQ_INT("centre", fxr_clip_outcode(&c), 0);
    c.x = FXR_Q16_ONE;
    FXR_CHECK_EQ_INT("x == w is inside", fxr_clip_outcode(&c), 0);
    c.x = FXR_Q16_ONE + 1; c.y = -FXR_Q16_ONE - 1; c.z = FXR_Q16_ONE + 1;
    FXR_CHECK_EQ_INT("right, bottom, far", fxr_clip_outcode(&c), FXR_CLIP_RIGHT | FXR_CLIP_BOTTOM | FXR_CLIP_FAR);
    fxr_vec4 m = { 0, 0, 0, FXR_Q16_MIN };                 /* -w overflowed int32 before */
    FXR_CHECK("w = MIN: outside", (fxr_clip_outcode(&m) & FXR_CLIP_NEAR) != 0);
    fxr_vec4 z = { 0, 0, 0, 0 };
    FXR_CHECK("w = 0: NEAR", (fxr_clip_outcode(&z) & FXR_CLIP_NEAR) != 0);
    fxr_vec4 l = { FXR_Q16_MIN, FXR_Q16_MAX, FXR_Q16_MIN, FXR_Q16_MAX };
    FXR_CHECK_EQ_INT("range ends: left, near", fxr_clip_outcode(&l), FXR_CLIP_LEFT | FXR_CLIP_NEAR);
}

/* ---- integer 2D affine transforms ---- */

FXR_TEST(transform_affine2d)
{
    uint64_t st = FXR_SEED ^ 0x28;
    double worst_apply = 0, worst_total = 0;
    for (int i = 0; i < FXR_NRAND / 10; i++) {
        fxr_affine2d m;
        double a = 1, b = 0, tx = 0, c = 0, dd = 1, ty = 0, sum_err = 0;   /* exact composition */
        fxr_affine2d_identity(&m);
        for (int k = 0; k < 4; k++) {
            double na, nb, ntx, nc, nd, nty, A, B, C, D, TX = 0, TY = 0;
            int op = (int)(fxr_rand_u64(&st) % 3);
            if (op == 0) {
                int32_t qx = fxr_d_to_q16(fxr_rand_range(&st, -500, 500)), qy = fxr_d_to_q16(fxr_rand_range(&st, -500, 500));
                fxr_affine2d_translate(&m, qx, qy);
                A = 1; B = 0; C = 0; D = 1; TX = d(qx); TY = d(qy);
            } else if (op == 1) {
                fxr_angle an = (fxr_angle)fxr_rand_u64(&st);
                fxr_affine2d_rotate(&m, an);
                A = cos(angle_rad(an)); B = -sin(angle_rad(an)); C = -B; D = A;
                sum_err += 1.64;                             /* sin/cos table */
            } else {
                int32_t sx = fxr_d_to_q16(exp(fxr_rand_range(&st, log(0.5), log(2.0)))), sy = fxr_d_to_q16(exp(fxr_rand_range(&st, log(0.5), log(2.0))));
                fxr_affine2d_scale(&m, sx, sy);
                A = d(sx); B = 0; C = 0; D = d(sy);
            }
            na = A * a + B * c; nb = A * b + B * dd; ntx = A * tx + B * ty + TX;
            nc = C * a + D * c; nd = C * b + D * dd; nty = C * tx + D * ty + TY;
            a = na; b = nb; tx = ntx; c = nc; dd = nd; ty = nty;
            sum_err = sum_err * 4 + 1.5;                     /* scales <= 2 amplify, 3 roundings */
        }
        for (int k = 0; k < 8; k++) {
            int32_t x = fxr_rand_i32(&st, -2048, 2048), y = fxr_rand_i32(&st, -2048, 2048), ox, oy;
            fxr_affine2d_apply(&m, x, y, &ox, &oy);
            /* the apply step alone: one rounding of the fixed matrix */
            double fx = d(m.a) * x + d(m.b) * y + d(m.tx), fy = d(m.c) * x + d(m.d) * y + d(m.ty);
            double ea = fmax(fabs(ox - fx), fabs(oy - fy));
            if (ea > worst_apply) worst_apply = ea;
            /* against the exact composition */
            double rx = a * x + b * y + tx, ry = c * x + dd * y + ty;
            double et = fmax(fabs(ox - rx), fabs(oy - ry));
            double allowed = 0.5 + sum_err * LSB * (fabs((double)x) + fabs((double)y) + 1000) + EPS;
            if (et > allowed) FXR_CHECK_LE("affine2d vs exact composition", et, allowed);
            if (et - 0.5 > worst_total) worst_total = et - 0.5;
        }
    }
    FXR_MEASURE_LE("2d", "fxr_affine2d_apply rounding", "int -> int", "|x|,|y| <= 2048", worst_apply, 0.5 + EPS, "pixel");
    fxr_measure_print("2d", "4 random ops vs exact composition, beyond rounding", "Q16.16", "|x|,|y| <= 2048, |t| <= 500, scales 0.5..2", worst_total, NAN, "pixel");
    fxr_affine2d m;
    int32_t ox, oy;
    fxr_affine2d_identity(&m);
    fxr_affine2d_rotate(&m, 16384);
    fxr_affine2d_apply(&m, 10, 0, &ox, &oy);
    FXR_CHECK("rotate quarter turn: (10, 0) -> (0, 10)", ox == 0 && oy == 10);
    fxr_affine2d_translate(&m, FXR_Q16_HALF, -FXR_Q16_HALF);
    fxr_affine2d_apply(&m, 0, 0, &ox, &oy);
    FXR_CHECK("translate by half a pixel rounds ties toward +inf", ox == 1 && oy == 0);
    fxr_affine2d_identity(&m);
    fxr_affine2d_scale(&m, FXR_Q16_INT(30000), FXR_Q16_INT(30000));
    fxr_affine2d_scale(&m, FXR_Q16_INT(30000), -FXR_Q16_INT(30000));
    fxr_affine2d_apply(&m, INT32_MAX, INT32_MIN, &ox, &oy);
    FXR_CHECK("saturating scale and apply at the range ends", ox == INT32_MAX && oy == INT32_MAX);
}
