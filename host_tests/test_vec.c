/* vec.h / vec.c against double precision: normalize (including vectors a
 * few LSB long), cross, dot, length, the matrix products (also at the ends
 * of the range, where the 64-bit sums used to overflow), and the normal
 * matrix direction against the double inverse-transpose for random
 * non-uniform scale + rotation.  The reference always starts from the exact
 * fixed-point inputs, so each check measures the operation itself.
 */
#include "measure.h"
#include "fxr/vec.h"
#include "fxr/transform.h"
#include <math.h>
#include <string.h>

#define EPS 1e-6

static int32_t rand_comp(uint64_t *st, int bits)
{
    return (int32_t)fxr_rand_logmag(st, bits, 1);
}

FXR_TEST(vec_normalize)
{
    fxr_vec3 o, v;
    fxr_vec3q14 q;
    fxr_vec3_set(&v, 0, 0, 0);
    FXR_CHECK("zero vector returns false", !fxr_vec3_normalize(&o, &v));
    FXR_CHECK("zero vector writes 0", o.x == 0 && o.y == 0 && o.z == 0);
    FXR_CHECK("zero vector returns false (q14)", !fxr_vec3_normalize_q14(&q, &v));
#if FXR_RSQRT_NEWTON >= 1
    /* exact once the error is below half an LSB */
    fxr_vec3_set(&v, 1, 0, 0);
    FXR_CHECK("(1 LSB, 0, 0)", fxr_vec3_normalize(&o, &v) && o.x == FXR_Q16_ONE && o.y == 0 && o.z == 0);
    fxr_vec3_set(&v, 0, -1, 0);
    FXR_CHECK("(0, -1 LSB, 0) -> (0, -1, 0)", fxr_vec3_normalize(&o, &v) && o.y == -FXR_Q16_ONE);
#endif
    double b16 = fxr_normalize_bound(16), b14 = fxr_normalize_bound(14);
    double worst = 0, worst14 = 0, worst_tiny = 0, worst_len = 0;
    uint64_t st = FXR_SEED ^ 0x10;
    for (int i = 0; i < FXR_NRAND + 4; i++) {
        if (i == 0) fxr_vec3_set(&v, FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN);
        else if (i == 1) fxr_vec3_set(&v, FXR_Q16_MAX, FXR_Q16_MIN, 1);
        else if (i == 2) fxr_vec3_set(&v, 1, 1, 1);
        else if (i == 3) fxr_vec3_set(&v, -3, 2, 1);
        else {
            /* a common magnitude of 1..31 bits, so a third of the cases are a few LSB long */
            int bits = 1 + (int)(fxr_rand_u64(&st) % 31);
            fxr_vec3_set(&v, rand_comp(&st, bits), rand_comp(&st, bits), rand_comp(&st, bits));
            if (fxr_rand_u64(&st) % 4 == 0) v.z = 0;
        }
        double x = v.x, y = v.y, z = v.z, len = sqrt(x * x + y * y + z * z);
        FXR_CHECK("nonzero normalizes", fxr_vec3_normalize(&o, &v));
        FXR_CHECK("nonzero normalizes (q14)", fxr_vec3_normalize_q14(&q, &v));
        double e = fmax(fabs(o.x - x / len * 65536), fmax(fabs(o.y - y / len * 65536), fabs(o.z - z / len * 65536)));
        double e14 = fmax(fabs(q.x - x / len * 16384), fmax(fabs(q.y - y / len * 16384), fabs(q.z - z / len * 16384)));
        if (e > b16 || e14 > b14) {
            char c[96];
            snprintf(c, sizeof c, "normalize(%d, %d, %d raw)", v.x, v.y, v.z);
            FXR_CHECK_LE(c, e, b16);
            FXR_CHECK_LE(c, e14, b14);
        }
        if (e > worst) worst = e;
        if (e14 > worst14) worst14 = e14;
        uint64_t mx = (uint64_t)llabs(v.x) | (uint64_t)llabs(v.y) | (uint64_t)llabs(v.z);
        if (mx < 16 && e > worst_tiny) worst_tiny = e;
        double l = sqrt((double)o.x * o.x + (double)o.y * o.y + (double)o.z * o.z) - 65536;
        if (fabs(l) > worst_len) worst_len = fabs(l);
    }
    FXR_MEASURE_LE("vector", "fxr_vec3_normalize (per component)", "Q16.16 -> Q16.16", "any nonzero vector", worst, b16, "LSB");
    FXR_MEASURE_LE("vector", "fxr_vec3_normalize, vectors < 16 LSB long", "Q16.16 -> Q16.16", "components < 2^-12", worst_tiny, b16, "LSB");
    FXR_MEASURE_LE("vector", "fxr_vec3_normalize_q14 (per component)", "Q16.16 -> Q1.14", "any nonzero vector", worst14, b14, "Q1.14 LSB");
    FXR_MEASURE_LE("vector", "| |normalize(v)| - 1 |", "Q16.16", "any nonzero vector", worst_len, 1.7321 * b16, "LSB");
}

FXR_TEST(vec_cross_dot_length)
{
    fxr_vec3 a, b, o;
    uint64_t st = FXR_SEED ^ 0x11;
    double wc = 0, wd = 0, wd64 = 0, wl = 0;
    for (int i = 0; i < FXR_NRAND; i++) {
        /* |components| < 128 keeps cross and dot inside Q16.16 and exact in double */
        fxr_vec3_set(&a, rand_comp(&st, 23), rand_comp(&st, 23), rand_comp(&st, 23));
        fxr_vec3_set(&b, rand_comp(&st, 23), rand_comp(&st, 23), rand_comp(&st, 23));
        double ax = fxr_q16_to_d(a.x), ay = fxr_q16_to_d(a.y), az = fxr_q16_to_d(a.z);
        double bx = fxr_q16_to_d(b.x), by = fxr_q16_to_d(b.y), bz = fxr_q16_to_d(b.z);
        fxr_vec3_cross(&o, &a, &b);
        double e = fmax(fabs(fxr_q16_to_d(o.x) - (ay * bz - az * by)),
                   fmax(fabs(fxr_q16_to_d(o.y) - (az * bx - ax * bz)), fabs(fxr_q16_to_d(o.z) - (ax * by - ay * bx)))) * 65536;
        if (e > wc) wc = e;
        double d = ax * bx + ay * by + az * bz;
        double ed = fabs(fxr_q16_to_d(fxr_vec3_dot(&a, &b)) - d) * 65536;
        if (ed > wd) wd = ed;
        double ed64 = fabs((double)fxr_vec3_dot64(&a, &b) - d * 4294967296.0);
        if (ed64 > wd64) wd64 = ed64;
        /* length over the full range (saturates at 32768) */
        fxr_vec3_set(&a, rand_comp(&st, 31), rand_comp(&st, 31), rand_comp(&st, 31));
        double ax2 = a.x, ay2 = a.y, az2 = a.z;
        double l = fmin(sqrt(ax2 * ax2 + ay2 * ay2 + az2 * az2), 2147483647.0);
        double el = fabs(fxr_vec3_length(&a) - l);
        if (el > wl) wl = el;
    }
    FXR_MEASURE_LE("vector", "fxr_vec3_cross", "Q16.16", "|result| < 32768", wc, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("vector", "fxr_vec3_dot", "Q16.16", "|result| < 32768", wd, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("vector", "fxr_vec3_dot64", "Q32.32", "components within +-16384", wd64, 0, "Q32.32 LSB");
    FXR_MEASURE_LE("vector", "fxr_vec3_length", "Q16.16", "full range, saturating", wl, 0.5 + EPS, "LSB");
    /* extremes: saturation instead of wrapping */
    fxr_vec3_set(&a, FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("length(MIN, MIN, MIN) saturates", fxr_vec3_length(&a), FXR_Q16_MAX);
    fxr_vec3_set(&b, FXR_Q16_MAX, FXR_Q16_MAX, FXR_Q16_MAX);
    FXR_CHECK_EQ_INT("dot(MIN.., MAX..) saturates", fxr_vec3_dot(&a, &b), FXR_Q16_MIN);
    FXR_CHECK_EQ_INT("dot(MIN.., MIN..) saturates", fxr_vec3_dot(&a, &a), FXR_Q16_MAX);
    fxr_vec3_set(&b, FXR_Q16_MAX, FXR_Q16_MIN, 0);
    fxr_vec3_cross(&o, &a, &b);
    /* x = 0 - MIN*MIN, y = MIN*MAX - 0, z = MIN*MIN - MIN*MAX */
    FXR_CHECK("cross at the range ends saturates", o.x == FXR_Q16_MIN && o.y == FXR_Q16_MIN && o.z == FXR_Q16_MAX);
    fxr_vec3_set(&a, 1, 0, 0);
    fxr_vec3_set(&b, 0, 1, 0);
    fxr_vec3_cross(&o, &a, &b);
    FXR_CHECK_EQ_INT("cross(1 LSB x, 1 LSB y).z rounds to 0", o.z, 0);
}

static void mat_to_d(double *d, const fxr_q16 *m, int n)
{
    for (int i = 0; i < n; i++)
        d[i] = fxr_q16_to_d(m[i]);
}

static double clamp_q16(double v)
{
    return fmin(fmax(v, -32768.0), 32767.0 + 65535.0 / 65536);
}

FXR_TEST(vec_mat4_products)
{
    uint64_t st = FXR_SEED ^ 0x12;
    double wm = 0, wv = 0, wp = 0, wdir = 0;
    fxr_mat4 a, b, o;
    for (int it = 0; it < FXR_NRAND / 16; it++) {
        /* entries < 2^19 raw (8.0): products and sums exact in double; every
           8th matrix takes full-range entries and exercises saturation */
        int bits = it % 8 == 0 ? 31 : 19;
        for (int i = 0; i < 16; i++) {
            a.m[i] = rand_comp(&st, bits);
            b.m[i] = rand_comp(&st, bits);
        }
        double da[16], db[16];
        mat_to_d(da, a.m, 16);
        mat_to_d(db, b.m, 16);
        fxr_mat4_mul(&o, &a, &b);
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) {
                double ref = 0;
                for (int k = 0; k < 4; k++)
                    ref += da[4 * r + k] * db[4 * k + c];
                /* full-range sums are not exact in double: compare those only
                   where the result saturates (relative error 2^-50 there) */
                double e = fabs(fxr_q16_to_d(o.m[4 * r + c]) - clamp_q16(ref)) * 65536;
                if (bits == 31 && fabs(ref) < 32768)
                    continue;
                if (e > wm) wm = e;
            }
        fxr_vec4 v, ovv, opp;
        fxr_vec3 p, op;
        v.x = rand_comp(&st, 19); v.y = rand_comp(&st, 19); v.z = rand_comp(&st, 19); v.w = rand_comp(&st, 19);
        fxr_vec3_set(&p, v.x, v.y, v.z);
        fxr_mat4_mul_vec4(&ovv, &a, &v);
        fxr_mat4_mul_point(&opp, &a, &p);
        fxr_mat4_mul_dir(&op, &a, &p);
        const int32_t *gv = &ovv.x, *gp = &opp.x, *gd = &op.x;
        double vin[4] = { fxr_q16_to_d(v.x), fxr_q16_to_d(v.y), fxr_q16_to_d(v.z), fxr_q16_to_d(v.w) };
        for (int r = 0; r < 4; r++) {
            double rv = 0, rp = da[4 * r + 3], rd = 0;
            for (int k = 0; k < 4; k++)
                rv += da[4 * r + k] * vin[k];
            for (int k = 0; k < 3; k++) {
                rp += da[4 * r + k] * vin[k];
                rd += da[4 * r + k] * vin[k];
            }
            if (bits == 31)
                continue;              /* inexact reference; see the extremes below */
            double ev = fabs(fxr_q16_to_d(gv[r]) - clamp_q16(rv)) * 65536;
            double ep = fabs(fxr_q16_to_d(gp[r]) - clamp_q16(rp)) * 65536;
            if (ev > wv) wv = ev;
            if (ep > wp) wp = ep;
            if (r < 3) {
                double ed = fabs(fxr_q16_to_d(gd[r]) - clamp_q16(rd)) * 65536;
                if (ed > wdir) wdir = ed;
            }
        }
    }
    FXR_MEASURE_LE("matrix", "fxr_mat4_mul (per entry)", "Q16.16", "saturating", wm, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("matrix", "fxr_mat4_mul_vec4", "Q16.16", "saturating", wv, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("matrix", "fxr_mat4_mul_point", "Q16.16", "saturating", wp, 0.5 + EPS, "LSB");
    FXR_MEASURE_LE("matrix", "fxr_mat4_mul_dir", "Q16.16", "saturating", wdir, 0.5 + EPS, "LSB");

    /* The ends of the range: four products of 2^62 exceed int64 (UBSan
       aborts on the overflow); the exact sum is what must come out. */
    for (int i = 0; i < 16; i++) { a.m[i] = FXR_Q16_MIN; b.m[i] = FXR_Q16_MIN; }
    fxr_mat4_mul(&o, &a, &b);
    FXR_CHECK_EQ_INT("MIN-matrix squared saturates", o.m[5], FXR_Q16_MAX);
    a.m[2] = a.m[3] = FXR_Q16_MAX;                  /* row 0: MIN MIN MAX MAX */
    fxr_mat4_mul(&o, &a, &b);                        /* 2^62 + 2^62 - 2 (2^62 - 2^31) */
    FXR_CHECK_EQ_INT("mixed-sign extreme sum is exact", o.m[0], FXR_Q16_ONE);
    fxr_vec4 v = { FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN }, ov;
    fxr_mat4_mul_vec4(&ov, &a, &v);
    FXR_CHECK_EQ_INT("mul_vec4 extreme row 0 exact", ov.x, FXR_Q16_ONE);
    FXR_CHECK_EQ_INT("mul_vec4 extreme row 1 saturates", ov.y, FXR_Q16_MAX);
    fxr_vec3 p = { FXR_Q16_MIN, FXR_Q16_MIN, FXR_Q16_MIN }, od;
    fxr_mat4_mul_point(&ov, &a, &p);
    FXR_CHECK_EQ_INT("mul_point extreme saturates", ov.y, FXR_Q16_MAX);
    fxr_mat4_mul_dir(&od, &a, &p);
    FXR_CHECK_EQ_INT("mul_dir extreme saturates", od.z, FXR_Q16_MAX);
    /* aliasing: out == input */
    fxr_mat4_identity(&a);
    a.m[1] = FXR_Q16_INT(2);
    fxr_mat4_copy(&b, &a);
    fxr_mat4_mul(&a, &a, &a);
    FXR_CHECK_EQ_INT("mat4_mul in place", a.m[1], FXR_Q16_INT(4));
    fxr_vec4 w = { FXR_Q16_ONE, FXR_Q16_ONE, 0, FXR_Q16_ONE };
    fxr_mat4_mul_vec4(&w, &b, &w);
    FXR_CHECK("mul_vec4 in place", w.x == FXR_Q16_INT(3) && w.y == FXR_Q16_ONE);
}

/* 3x3 double inverse-transpose of the upper 3x3 of m (row-major 4x4). */
static int inv_transpose3(double *it, const double *m)
{
#define M(r, c) m[4 * (r) + (c)]
    double c00 = M(1,1) * M(2,2) - M(1,2) * M(2,1), c01 = M(1,2) * M(2,0) - M(1,0) * M(2,2), c02 = M(1,0) * M(2,1) - M(1,1) * M(2,0);
    double c10 = M(0,2) * M(2,1) - M(0,1) * M(2,2), c11 = M(0,0) * M(2,2) - M(0,2) * M(2,0), c12 = M(0,1) * M(2,0) - M(0,0) * M(2,1);
    double c20 = M(0,1) * M(1,2) - M(0,2) * M(1,1), c21 = M(0,2) * M(1,0) - M(0,0) * M(1,2), c22 = M(0,0) * M(1,1) - M(0,1) * M(1,0);
    double det = M(0,0) * c00 + M(0,1) * c01 + M(0,2) * c02;
#undef M
    if (det == 0)
        return 0;
    double c[9] = { c00, c01, c02, c10, c11, c12, c20, c21, c22 };
    for (int i = 0; i < 9; i++)
        it[i] = c[i] / det;                 /* inverse-transpose = cofactors / det */
    return 1;
}

FXR_TEST(vec_normal_matrix)
{
    uint64_t st = FXR_SEED ^ 0x13;
    double worst = 0, worst_ratio = 0;
    int wrong_side = 0;
    for (int it = 0; it < FXR_NRAND / 10; it++) {
        /* M = T R S: scales 0.05..20 with random signs, random axis/angle */
        double s[3];
        for (int k = 0; k < 3; k++) {
            s[k] = exp(fxr_rand_range(&st, log(0.05), log(20.0)));
            if (fxr_rand_u64(&st) & 1) s[k] = -s[k];
        }
        fxr_mat4 S, R, T, M, TR;
        fxr_mat3 N;
        fxr_vec3 axis = { fxr_d_to_q16(fxr_rand_range(&st, -1, 1)), fxr_d_to_q16(fxr_rand_range(&st, -1, 1)),
                          fxr_d_to_q16(fxr_rand_range(&st, -1, 1)) };
        fxr_mat4_scale(&S, fxr_d_to_q16(s[0]), fxr_d_to_q16(s[1]), fxr_d_to_q16(s[2]));
        fxr_mat4_rotate(&R, (fxr_angle)(fxr_rand_u64(&st) & 0xFFFF), &axis);
        fxr_mat4_translate(&T, fxr_d_to_q16(fxr_rand_range(&st, -100, 100)), 0, FXR_Q16_INT(-7));
        fxr_mat4_mul(&TR, &T, &R);
        fxr_mat4_mul(&M, &TR, &S);
        fxr_mat3_normal_from_mat4(&N, &M);
        double dm[16], inv[9];
        mat_to_d(dm, M.m, 16);
        if (!inv_transpose3(inv, dm))
            continue;
        /* condition number of the fixed 3x3 (~ max|s| / min|s|) scales the
           direction error of a 16-bit normal matrix */
        double smax = fmax(fabs(s[0]), fmax(fabs(s[1]), fabs(s[2]))), smin = fmin(fabs(s[0]), fmin(fabs(s[1]), fabs(s[2])));
        double cond = smax / smin;
        for (int k = 0; k < 4; k++) {
            double nx = fxr_rand_range(&st, -1, 1), ny = fxr_rand_range(&st, -1, 1), nz = fxr_rand_range(&st, -1, 1);
            double nl = sqrt(nx * nx + ny * ny + nz * nz);
            if (nl < 1e-3) continue;
            fxr_vec3 n = { fxr_d_to_q16(nx / nl), fxr_d_to_q16(ny / nl), fxr_d_to_q16(nz / nl) }, o;
            double dn[3] = { fxr_q16_to_d(n.x), fxr_q16_to_d(n.y), fxr_q16_to_d(n.z) };
            fxr_mat3_mul_vec3(&o, &N, &n);
            double r[3], g[3] = { fxr_q16_to_d(o.x), fxr_q16_to_d(o.y), fxr_q16_to_d(o.z) };
            for (int i = 0; i < 3; i++)
                r[i] = inv[3 * i] * dn[0] + inv[3 * i + 1] * dn[1] + inv[3 * i + 2] * dn[2];
            double rl = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), gl = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
            double dot = (r[0] * g[0] + r[1] * g[1] + r[2] * g[2]) / (rl * gl);
            if (dot < 0)
                wrong_side++;
            double cr[3] = { r[1] * g[2] - r[2] * g[1], r[2] * g[0] - r[0] * g[2], r[0] * g[1] - r[1] * g[0] };
            double ang = atan2(sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]), rl * gl * dot);
            if (ang > worst) worst = ang;
            /* 16-bit entries (largest in [0.5, 1], error < 1 LSB each: |dN n|
               <= 3 * 2^-16 max|N|) plus the rounded product (sqrt(3) 2^-17),
               against |N n| >= max|N| / cond: < 5 * 2^-16 * cond radians */
            double allowed = 5.0 * cond / 65536.0;
            if (ang / cond > worst_ratio) worst_ratio = ang / cond;
            if (ang > allowed) {
                char c[96];
                snprintf(c, sizeof c, "normal matrix, scales (%.3g %.3g %.3g)", s[0], s[1], s[2]);
                FXR_CHECK_LE(c, ang, allowed);
            }
        }
    }
    FXR_MEASURE_LE("matrix", "normal matrix: normals on the wrong side", "Q16.16 mat3", "scales 0.05..20, signs mixed", wrong_side, 0, "count");
    FXR_MEASURE_LE("matrix", "normal matrix direction error / cond(M)", "Q16.16 mat3", "scales 0.05..20, signs mixed", worst_ratio, 5.0 / 65536.0, "rad");
    fxr_measure_print("matrix", "normal matrix direction error (cond up to 400)", "Q16.16 mat3", "scales 0.05..20, signs mixed", worst, NAN, "rad");

    /* A tiny mirrored scale keeps the inverse-transpose's orientation (the
       determinant's sign used to be lost below ~0.06). */
    fxr_mat4 S;
    fxr_mat3 N;
    fxr_mat4_scale(&S, fxr_d_to_q16(-0.01), fxr_d_to_q16(0.01), fxr_d_to_q16(0.01));
    fxr_mat3_normal_from_mat4(&N, &S);
    FXR_CHECK("scale(-0.01, 0.01, 0.01): normal x flips", N.m[0] < 0 && N.m[4] > 0 && N.m[8] > 0);
    fxr_mat4_scale(&S, FXR_Q16_INT(-2), FXR_Q16_INT(-2), FXR_Q16_INT(-2));
    fxr_mat3_normal_from_mat4(&N, &S);
    FXR_CHECK("scale(-2): normals flip (inverse-transpose is -1/2)", N.m[0] < 0 && N.m[4] < 0 && N.m[8] < 0);
    fxr_mat4_scale(&S, FXR_Q16_INT(30000), FXR_Q16_INT(30000), -FXR_Q16_INT(30000));
    fxr_mat3_normal_from_mat4(&N, &S);
    FXR_CHECK("scale(30000, 30000, -30000): no overflow, signs kept", N.m[0] > 0 && N.m[4] > 0 && N.m[8] < 0);
}
