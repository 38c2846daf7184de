/* Accuracy and robustness of the light equation (core/src/shade_*.c)
   against the double-precision reference of test_shade_ref.c.

   Bounds per power-table configuration: the values measured by
   `make shade-error-table` (docs/shading.md) rounded up by ~25%, except the
   default (256 entries, linear, [x0, 1]), whose stated bound is 1/255 of
   full scale. */
#include "check.h"
#include "test_shade_ref.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include "fxr/transform.h"

#define B255 (1.0 / 255)

/* The option matrix builds these tests with fewer Newton steps and with
   light types or the specular term compiled out.  The error bounds below
   are for FXR_RSQRT_NEWTON >= 1 (one step: rsqrt within 6e-5; none: 7.8e-3,
   docs/fixed-point.md); with 0 the cases still run, and say what they
   measured. */
#define NEWTON_OK (FXR_RSQRT_NEWTON >= 1)
#define WHY_NEWTON "error bounds are for FXR_RSQRT_NEWTON >= 1 (0 Newton steps: rsqrt relative error 7.8e-3)"
#define SHADE_LE(casename, v, max) FXR_CHECK_LE_WHEN(NEWTON_OK, WHY_NEWTON, casename, v, max)
static int type_on(int t)
{
    return t == FXR_LIGHT_DIRECTIONAL ? FXR_ENABLE_DIRECTIONAL : t == FXR_LIGHT_POINT ? FXR_ENABLE_POINT : FXR_ENABLE_SPOT;
}
/* fxr_shade leaves out lights of a type compiled out (fxr_light_check
   reports them): cases of that type do not apply */
#define WHY_TYPE "cases with a light type compiled out (FXR_ENABLE_DIRECTIONAL / POINT / SPOT 0) not run"

typedef struct {
    int size, lerp, range;
    double table, eq, rel, hv;    /* table alone; light eq. (gain <= 1); err/gain; |s+v| < 0.1 */
} shade_bound;

static const shade_bound bounds[] = {
    {   64, 0, 0, 0.80,   0.74,   0.74,   0.37 },
    {   64, 0, 1, 0.093,  0.11,   0.079,  0.057 },
    {   64, 1, 0, 0.27,   0.42,   0.35,   0.086 },
    {   64, 1, 1, 0.0036, 0.0056, 0.0038, 0.0072 },
    {  256, 0, 0, 0.28,   0.30,   0.19,   0.052 },
    {  256, 0, 1, 0.024,  0.029,  0.021,  0.012 },
    {  256, 1, 0, 0.031,  0.044,  0.032,  0.011 },
    {  256, 1, 1, 0.0004, B255,   B255,   2 * B255 },
    { 1024, 0, 0, 0.070,  0.083,  0.066,  0.036 },
    { 1024, 0, 1, 0.0058, 0.0090, 0.0061, 0.0064 },
    { 1024, 1, 0, 0.0038, 0.0046, 0.0034, 0.0063 },
    { 1024, 1, 1, 0.0003, B255,   B255,   2 * B255 },
};

static const shade_bound *bound(void)
{
    for (size_t i = 0; i < sizeof bounds / sizeof bounds[0]; i++)
        if (bounds[i].size == FXR_POW_TABLE_SIZE && bounds[i].lerp == FXR_POW_TABLE_LERP && bounds[i].range == FXR_POW_TABLE_RANGE)
            return &bounds[i];
    return &bounds[0];   /* unreachable: shade.h rejects other configurations */
}

FXR_TEST(shade_random_100k)
{
    const shade_bound *b = bound();
    shade_stats st;
    shade_measure(12345, 100000, &st);
    printf("shade_random_100k: %ld samples gain<=1: max %.6f (%.3f/255, sample %ld, f %.2f) mean %.7f; "
           "%ld gain>1: max err/gain %.2e (sample %ld), max abs %.6f; %ld |s+v|<0.1: max %.6f; boundary %ld\n",
           st.samples, st.max_err, st.max_err * 255, st.worst_index, st.worst_f, st.mean_err,
           st.gain_samples, st.max_rel, st.worst_rel_index, st.max_err_any, st.hv_samples, st.max_err_hv, st.boundary);
    SHADE_LE("gain <= 1, |s+v| >= 0.1: max error", st.max_err, b->eq);
    SHADE_LE("gain > 1: max error / gain", st.max_rel, b->rel);
    SHADE_LE("|s+v| < 0.1: max error", st.max_err_hv, b->hv);
    /* the sampler must actually exercise each class (|s+v| matters to the
       specular term only) */
    FXR_CHECK_GE("samples with gain <= 1", st.samples, 50000);
    if (FXR_ENABLE_POINT)   /* gains > 1 come from attenuation: point and spot lights */
        FXR_CHECK_GE("samples with gain > 1", st.gain_samples, 5000);
    if (FXR_ENABLE_SPECULAR)
        FXR_CHECK_GE("samples with |s+v| < 0.1", st.hv_samples, 20);
}

FXR_TEST(shade_pow_table)
{
    const shade_bound *b = bound();
    double mx, mean;
    pow_measure(&mx, &mean);
    printf("shade_pow_table: max %.3e mean %.3e\n", mx, mean);
    FXR_CHECK_LE("table max error", mx, b->table);

    static fxr_pow_table t;
    FXR_CHECK("exponent -1 LSB rejected", !fxr_pow_table_build(&t, -1));
    FXR_CHECK("exponent 128 + 1 LSB rejected", !fxr_pow_table_build(&t, FXR_Q16_INT(128) + 1));
    FXR_CHECK("exponent 0 accepted", fxr_pow_table_build(&t, 0));
    /* x^0 = 1 everywhere, including 0^0 and clamped negative x (GL) */
    const int32_t xs[] = { INT32_MIN, -1, 0, 1, 1 << 20, 1 << 27, (1 << 28) - 1, 1 << 28, INT32_MAX };
    for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++)
        FXR_CHECK_EQ_INT("f = 0", fxr_pow_lookup28(&t, xs[i]), 16384);
    FXR_CHECK_EQ_INT("f = 0, Q1.14 lookup at -2", fxr_pow_lookup(&t, -32768), 16384);

    /* f = 1 and f = 128 with x just below 1: the steepest part. */
    const double fs[] = { 1, 128 };
    for (int k = 0; k < 2; k++) {
        FXR_CHECK("build", fxr_pow_table_build(&t, FXR_Q16_INT((int)fs[k])));
        double worst = 0;
        for (int j = 0; j <= 4096; j++) {
            int32_t x28 = (1 << 28) - j * 64;           /* 1 - j 2^-22 */
            double e = fabs(fxr_pow_lookup28(&t, x28) / 16384.0 - pow(x28 / 268435456.0, fs[k]));
            if (e > worst) worst = e;
        }
        printf("shade_pow_table: f = %g, x in [0.999, 1]: max %.3e\n", fs[k], worst);
        FXR_CHECK_LE(fs[k] == 1 ? "f = 1 near x = 1" : "f = 128 near x = 1", worst, b->table);
        FXR_CHECK_EQ_INT("x = 1 exactly", fxr_pow_lookup28(&t, 1 << 28), 16384);
        FXR_CHECK_EQ_INT("x > 1 clamps to 1", fxr_pow_lookup28(&t, INT32_MAX), 16384);
        FXR_CHECK_EQ_INT("x < 0 clamps to 0", fxr_pow_lookup28(&t, INT32_MIN), 0);
        FXR_CHECK_EQ_INT("Q1.14 lookup of 1", fxr_pow_lookup(&t, 16384), 16384);
        FXR_CHECK_EQ_INT("Q1.14 lookup beyond 1", fxr_pow_lookup(&t, 32767), 16384);
    }
    /* Fractional exponent: 0.5 is a square root (documented: below f = 1
       the lerp error near 0 is larger, sqrt(h)/4; checked on [0.1, 1]). */
    FXR_CHECK("build 0.5", fxr_pow_table_build(&t, FXR_Q16_ONE / 2));
    double worst = 0;
    for (int j = 0; j <= 1000; j++) {
        double x = 0.1 + 0.9 * j / 1000.0;
        int32_t x28 = (int32_t)lrint(x * 268435456.0);
        double e = fabs(fxr_pow_lookup28(&t, x28) / 16384.0 - sqrt(x28 / 268435456.0));
        if (e > worst) worst = e;
    }
    /* nearest-entry lookup (FXR_POW_TABLE_LERP 0): the table's own bound */
    FXR_CHECK_LE("f = 0.5 on [0.1, 1]", worst, FXR_POW_TABLE_LERP ? 0.5 / 255 : b->table);
}

/* ---- hand-built cases ---- */

static void set_rgb(fxr_rgb14 *c, double r, double g, double b)
{
    c->r = (fxr_q14)lrint(r * 16384); c->g = (fxr_q14)lrint(g * 16384); c->b = (fxr_q14)lrint(b * 16384);
}

static void set_v16(fxr_vec3 *v, double x, double y, double z)
{
    v->x = (fxr_q16)lrint(x * 65536); v->y = (fxr_q16)lrint(y * 65536); v->z = (fxr_q16)lrint(z * 65536);
}

static void set_u14(fxr_vec3q14 *u, double x, double y, double z)
{
    fxr_vec3 t;
    set_v16(&t, x, y, z);
    fxr_vec3_normalize_q14(u, &t);
}

static fxr_pow_table shine1, shine128, spot10;

static void setup(fxr_lighting *L, fxr_material *m, int f128)
{
    static int built;
    if (!built) {
        fxr_pow_table_build(&shine1, FXR_Q16_ONE);
        fxr_pow_table_build(&shine128, FXR_Q16_INT(128));
        fxr_pow_table_build(&spot10, FXR_Q16_INT(10));
        built = 1;
    }
    memset(L, 0, sizeof *L);
    memset(m, 0, sizeof *m);
    set_rgb(&L->global_ambient, 0.2, 0.2, 0.2);
    set_rgb(&m->ambient, 0.3, 0.4, 0.5);
    set_rgb(&m->diffuse, 0.3, 0.25, 0.2);      /* sums stay below 1: nothing hides in the clamp */
    set_rgb(&m->specular, 0.5, 0.45, 0.55);
    m->shininess = f128 ? &shine128 : &shine1;
    m->model = FXR_MODEL_BLINN;
    L->nlights = 1;
    set_rgb(&L->light[0].color, 1, 1, 1);
    set_rgb(&L->light[0].ambient, 0.1, 0.2, 0.3);
    L->light[0].kc = FXR_Q16_ONE;
}

static double err_of(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n, double tol)
{
    int b;
    shade_info info;
    return shade_err(L, m, p, n, tol, &b, &info);
}

static int in_range(const fxr_rgb14 *o)
{
    return o->r >= 0 && o->r <= 16384 && o->g >= 0 && o->g <= 16384 && o->b >= 0 && o->b <= 16384;
}

FXR_TEST(shade_highlight_peak)
{
    /* x = r.v or n.h just below 1, f = 1 and 128, both models: directional
       light and a viewer placed symmetric about n, n tilted by theta. */
    const shade_bound *b = bound();
    fxr_lighting L;
    fxr_material m;
    double worst = 0;
    if (!FXR_ENABLE_DIRECTIONAL)
        FXR_SKIP("a directional light: FXR_ENABLE_DIRECTIONAL 0");
    for (int f128 = 0; f128 < 2; f128++)
        for (int model = 0; model < 2; model++)
            for (int k = 0; k <= 400; k++) {
                setup(&L, &m, f128);
                m.model = (uint8_t)model;
                double a = 0.7;                                  /* half angle between s and v */
                L.light[0].type = FXR_LIGHT_DIRECTIONAL;
                set_u14(&L.light[0].to_light, sin(a), 0, cos(a));
                fxr_vec3 p;
                set_v16(&p, 5 * sin(a), 0, -5 * cos(a) + 0.0);  /* v = normalize(-p) = (-sin a, 0, cos a) */
                double th = k * 0.00005;                         /* 0 .. 0.02 rad */
                fxr_vec3q14 n;
                set_u14(&n, sin(th) * 0.6, sin(th) * 0.8, cos(th));
                double e = err_of(&L, &m, &p, &n, 0);
                if (e > worst) worst = e;
            }
    printf("shade_highlight_peak: max %.3e (%.3f/255)\n", worst, worst * 255);
    SHADE_LE("x just below 1, f = 1 and 128", worst, b->eq);
}

FXR_TEST(shade_light_at_point)
{
    fxr_lighting L;
    fxr_material m;
    fxr_vec3 p;
    fxr_vec3q14 n;
    fxr_rgb14 o;
    for (int type = FXR_LIGHT_POINT; type <= FXR_LIGHT_SPOT; type++) {
        if (!type_on(type)) {
            fxr_test_skip(WHY_TYPE);
            continue;
        }
        setup(&L, &m, 1);
        L.light[0].type = (uint8_t)type;
        set_v16(&p, 1.25, -2.5, -7);
        set_v16(&L.light[0].position, 1.25, -2.5, -7);     /* exactly at p: s = 0 */
        set_u14(&L.light[0].spot_dir, 0, 0, -1);
        L.light[0].spot_cos_cutoff = -FXR_Q14_ONE;         /* cutoff 180: s = 0 still lit */
        set_u14(&n, 0, 0, 1);
        fxr_shade(&L, &m, &p, &n, &o);
        /* no diffuse or specular (n.s = 0), ambient with att = 1/kc = 1 */
        long want = lrint(((double)L.global_ambient.r * m.ambient.r + (double)L.light[0].ambient.r * m.ambient.r) / 16384);
        SHADE_LE("light at p: |red - (0.2 + 0.1) * 0.3|, Q1.14 LSB", labs(o.r - want), 0);
        SHADE_LE("light at p vs ref", err_of(&L, &m, &p, &n, 0), 1e-4);
        /* zero denominator (kc = kl = kq = 0): largest attenuation, no NaN */
        L.light[0].kc = 0;
        fxr_shade(&L, &m, &p, &n, &o);
        FXR_CHECK("light at p, zero attenuation coefficients: in range", in_range(&o));
        FXR_CHECK_EQ_INT("light at p, att saturated: red clamps to 1", o.r, 16384);
        SHADE_LE("light at p, zero coefficients vs ref", err_of(&L, &m, &p, &n, 0), 1e-4);
    }
}

FXR_TEST(shade_light_behind)
{
    fxr_lighting L;
    fxr_material m;
    fxr_vec3 p;
    fxr_vec3q14 n;
    fxr_rgb14 o;
    for (int type = 0; type < 3; type++)
        for (int model = 0; model < 2; model++) {
            if (!type_on(type)) {
                fxr_test_skip(WHY_TYPE);
                continue;
            }
            setup(&L, &m, 0);
            m.model = (uint8_t)model;
            L.light[0].type = (uint8_t)type;
            set_v16(&p, 0, 0, -5);
            set_u14(&n, 0, 0, 1);                               /* faces the viewer */
            set_v16(&L.light[0].position, 0.3, 0.1, -9);       /* behind the surface */
            set_u14(&L.light[0].to_light, 0.3, 0.1, -1);
            set_u14(&L.light[0].spot_dir, 0, 0, 1);            /* spot points at p */
            L.light[0].spot_cos_cutoff = 0;
            fxr_shade(&L, &m, &p, &n, &o);
            /* ambient only: global 0.2 * 0.3 + light 0.1 * 0.3 * att * spot */
            double ref[3];
            shade_ref(&L, &m, &p, &n, 0, 0, ref, NULL);
            SHADE_LE("light behind: no diffuse/specular (vs ref)", fabs(o.r / 16384.0 - ref[0]), 1e-4);
            FXR_CHECK_LE("light behind: ref is ambient only", ref[0], 0.2 * 0.3 + 0.1 * 0.3 + 1e-9);
            SHADE_LE("light behind vs ref", err_of(&L, &m, &p, &n, 0), 1e-4);
        }
}

FXR_TEST(shade_spot_cutoff)
{
    /* Spot at the origin pointing down -z, 30 degree cone, exponent 10;
       p on a plane z = -4 at angles around the cutoff. */
    const shade_bound *b = bound();
    fxr_lighting L;
    fxr_material m;
    fxr_vec3q14 n;
    if (!FXR_ENABLE_SPOT)
        FXR_SKIP("a spot light: FXR_ENABLE_SPOT 0");
    setup(&L, &m, 0);
    L.light[0].type = FXR_LIGHT_SPOT;
    set_v16(&L.light[0].position, 0, 0, 0);
    set_u14(&L.light[0].spot_dir, 0, 0, -1);
    L.light[0].spot_cos_cutoff = (fxr_q14)lrint(cos(30 * 3.14159265358979323846 / 180) * 16384);
    L.light[0].spot_exp = &spot10;
    set_u14(&n, 0, 0, 1);
    double cut = acos(L.light[0].spot_cos_cutoff / 16384.0);   /* the cutoff the core sees */
    int inside = 0, outside = 0, boundary = 0;
    double worst = 0, worst_edge = 0;
    for (int k = -200; k <= 200; k++) {
        double ang = cut + k * 1e-5;
        fxr_vec3 p;
        set_v16(&p, 4 * tan(ang), 0, -4);
        shade_info info;
        int bnd = 0;
        double e = shade_err(&L, &m, &p, &n, 0, &bnd, &info);       /* exact gate */
        double et = shade_err(&L, &m, &p, &n, 5e-4, &bnd, &info);   /* either side */
        if (k == 0 || abs(k) < 20) {
            if (et > worst_edge) worst_edge = et;
            boundary++;
        } else {
            if (e > worst) worst = e;
            if (k < 0) inside++; else outside++;
        }
    }
    printf("shade_spot_cutoff: away from the edge max %.3e, within 2e-4 rad of it max %.3e (either side)\n", worst, worst_edge);
    SHADE_LE("spot: 2e-4..2e-3 rad from the cutoff, exact gate", worst, b->eq);
    SHADE_LE("spot: at the cutoff, either side accepted", worst_edge, b->eq);
    FXR_CHECK_GE("spot cases inside", inside, 100);
    FXR_CHECK_GE("spot cases outside", outside, 100);
    (void)boundary;
    /* cutoff 90 degrees (cos 0) and 180 (no cone) */
    L.light[0].spot_cos_cutoff = 0;
    fxr_vec3 p;
    set_v16(&p, 3, 0, -0.001);
    SHADE_LE("spot cutoff 90", err_of(&L, &m, &p, &n, 5e-4), b->eq);
    L.light[0].spot_cos_cutoff = -FXR_Q14_ONE;
    set_v16(&p, 3, 0, 2);                                      /* behind the spot */
    SHADE_LE("spot cutoff 180", err_of(&L, &m, &p, &n, 0), b->eq);
}

FXR_TEST(shade_zero_normal)
{
    fxr_lighting L;
    fxr_material m;
    fxr_vec3 p;
    fxr_vec3q14 n = { 0, 0, 0 };
    fxr_rgb14 o;
    for (int type = 0; type < 3; type++)
        for (int model = 0; model < 2; model++) {
            if (!type_on(type)) {
                fxr_test_skip(WHY_TYPE);
                continue;
            }
            setup(&L, &m, model);
            m.model = (uint8_t)model;
            L.light[0].type = (uint8_t)type;
            set_v16(&p, 1, 2, -5);
            set_v16(&L.light[0].position, 0, 5, 0);
            set_u14(&L.light[0].to_light, 0, 1, 0);
            set_u14(&L.light[0].spot_dir, 0.2, -1, -1);
            L.light[0].spot_cos_cutoff = 0;
            fxr_shade(&L, &m, &p, &n, &o);
            FXR_CHECK("zero normal: in range", in_range(&o));
            SHADE_LE("zero normal vs ref (ambient only)", err_of(&L, &m, &p, &n, 0), 1e-4);
        }
}

FXR_TEST(shade_attenuation_extremes)
{
    const shade_bound *b = bound();
    struct { const char *name; double lp, pp; fxr_q16 kc, kl, kq; } cases[] = {
        { "huge distance, kq = 1", 16000, -16000, 0, 0, FXR_Q16_ONE },
        { "huge distance, kc = 1 kl = 1", 16000, -16000, FXR_Q16_ONE, FXR_Q16_ONE, 0 },
        { "huge distance, all coefficients tiny", 16000, -16000, 1, 1, 1 },
        { "huge distance, all coefficients huge", 16000, -16000, INT32_MAX, INT32_MAX, INT32_MAX },
        { "near, all coefficients huge", 0.5, 0.25, INT32_MAX, INT32_MAX, INT32_MAX },
        { "near, kc tiny (att 65536, saturates)", 0.5, 0.25, 1, 0, 0 },
        { "near, kq tiny", 0.5, 0.25, 0, 0, 1 },
        { "mid, kq tiny (att ~ 20)", 70, 0, 0, 0, 1 },
        { "mid, kl tiny", 70, 0, 0, 1, 0 },
        { "1 LSB away, kq = 1", 1.0 / 65536, 0, 0, 0, FXR_Q16_ONE },
        { "all zero", 3, 1, 0, 0, 0 },
    };
    fxr_lighting L;
    fxr_material m;
    fxr_vec3q14 n;
    double worst = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        for (int type = FXR_LIGHT_POINT; type <= FXR_LIGHT_SPOT; type++) {
            if (!type_on(type)) {
                fxr_test_skip(WHY_TYPE);
                continue;
            }
            setup(&L, &m, 0);
            /* ambient-free material except a small term, so an attenuation
               of 20 or 65536 is visible instead of saturating at once */
            set_rgb(&L.global_ambient, 0, 0, 0);
            set_rgb(&m.ambient, 0.001, 0.01, 0.1);
            set_rgb(&m.diffuse, 0.002, 0.02, 0.2);
            L.light[0].type = (uint8_t)type;
            L.light[0].kc = cases[i].kc; L.light[0].kl = cases[i].kl; L.light[0].kq = cases[i].kq;
            set_u14(&L.light[0].spot_dir, -1, -1, -1);
            L.light[0].spot_cos_cutoff = 0;
            fxr_vec3 p;
            set_v16(&L.light[0].position, cases[i].lp, cases[i].lp, cases[i].lp);
            set_v16(&p, cases[i].pp, cases[i].pp, cases[i].pp);
            set_u14(&n, 1, 1, 1);
            fxr_rgb14 o;
            fxr_shade(&L, &m, &p, &n, &o);
            FXR_CHECK(cases[i].name, in_range(&o));
            shade_info info;
            int bnd;
            double e = shade_err(&L, &m, &p, &n, 0, &bnd, &info);
            double g = info.gain > 1 ? info.gain : 1;
            /* relative bound for gains up to 2^15 (then the output saturates) */
            SHADE_LE(cases[i].name, e, g * b->rel);
            SHADE_LE(cases[i].name, e, B255);
            if (e > worst) worst = e;
        }
    printf("shade_attenuation_extremes: max %.3e\n", worst);
}

FXR_TEST(shade_fuzz_no_overflow)
{
    /* Raw random int32 inputs, far outside the contract: the result must
       stay in [0, 1] and UBSan must stay quiet (the build traps on UB). */
    uint64_t st = 777;
    static fxr_pow_table t;
    fxr_pow_table_build(&t, FXR_Q16_INT(37));
    int bad = 0;
    for (int i = 0; i < 20000; i++) {
        fxr_lighting L;
        fxr_material m;
        memset(&L, 0, sizeof L);
        memset(&m, 0, sizeof m);
        int32_t *w = (int32_t *)(void *)&m.ambient;
        for (int k = 0; k < 9; k++) w[k] = (int32_t)fxr_rand_u64(&st);
        m.shininess = (i & 1) ? &t : NULL;
        m.model = (uint8_t)(fxr_rand_u64(&st) % 3);
        L.nlights = (int)(fxr_rand_u64(&st) % 20) - 2;
        L.global_ambient.r = (int32_t)fxr_rand_u64(&st);
        for (int li = 0; li < FXR_MAX_LIGHTS; li++) {
            fxr_light *l = &L.light[li];
            l->type = (uint8_t)(fxr_rand_u64(&st) % 4);
            int32_t *q = (int32_t *)(void *)&l->position;
            for (int k = 0; k < 9; k++) q[k] = (int32_t)fxr_rand_u64(&st) >> (fxr_rand_u64(&st) % 20);
            l->spot_cos_cutoff = (int32_t)fxr_rand_u64(&st) >> (fxr_rand_u64(&st) % 20);
            l->spot_exp = (i & 2) ? &t : NULL;
            l->color.r = (int32_t)fxr_rand_u64(&st); l->color.g = 20000; l->color.b = -5;
            l->ambient.r = (int32_t)fxr_rand_u64(&st); l->ambient.g = 32767; l->ambient.b = 0;
            l->kc = (int32_t)fxr_rand_u64(&st) >> (fxr_rand_u64(&st) % 31);
            l->kl = (int32_t)fxr_rand_u64(&st) >> (fxr_rand_u64(&st) % 31);
            l->kq = (int32_t)fxr_rand_u64(&st) >> (fxr_rand_u64(&st) % 31);
        }
        fxr_vec3 p = { (int32_t)fxr_rand_u64(&st), (int32_t)fxr_rand_u64(&st) >> 8, INT32_MIN };
        fxr_vec3q14 n = { (int32_t)fxr_rand_u64(&st), (int32_t)fxr_rand_u64(&st) >> 16, -32768 };
        fxr_rgb14 o;
        fxr_shade(&L, &m, &p, &n, &o);
        bad += !in_range(&o);
    }
    FXR_CHECK_EQ_INT("fuzz: outputs outside [0, 1]", bad, 0);
}

FXR_TEST(shade_light_to_eye)
{
    /* view = rotate 40 degrees about (1, 2, 3), then translate (-3, 1, -10) */
    fxr_mat4 r, t, view;
    fxr_vec3 axis;
    set_v16(&axis, 1, 2, 3);
    fxr_mat4_rotate(&r, fxr_angle_from_deg(FXR_Q16_INT(40)), &axis);
    fxr_mat4_translate(&t, FXR_Q16_INT(-3), FXR_Q16_INT(1), FXR_Q16_INT(-10));
    fxr_mat4_mul(&view, &t, &r);
    double M[16];
    for (int i = 0; i < 16; i++) M[i] = view.m[i] / 65536.0;
    fxr_light w, e;
    memset(&w, 0, sizeof w);
    memset(&e, 0, sizeof e);          /* padding compared by memcmp below */
    w.type = FXR_LIGHT_SPOT;
    set_v16(&w.position, 4, -5, 6);
    set_u14(&w.to_light, 0, 1, 0);
    set_u14(&w.spot_dir, 1, -1, 0.5);
    w.spot_cos_cutoff = 12345; w.spot_exp = &spot10;
    set_rgb(&w.color, 0.5, 0.6, 0.7); set_rgb(&w.ambient, 0.1, 0.2, 0.3);
    w.kc = 1; w.kl = 2; w.kq = 3;
    fxr_light_to_eye(&e, &w, &view);
    double pw[3] = { w.position.x / 65536.0, w.position.y / 65536.0, w.position.z / 65536.0 };
    for (int i = 0; i < 3; i++) {
        double pe = M[4 * i] * pw[0] + M[4 * i + 1] * pw[1] + M[4 * i + 2] * pw[2] + M[4 * i + 3];
        FXR_CHECK_LE("light position to eye", fabs(((const fxr_q16 *)&e.position)[i] / 65536.0 - pe), 1e-4);
    }
    const fxr_vec3q14 *dirs_w[2] = { &w.to_light, &w.spot_dir }, *dirs_e[2] = { &e.to_light, &e.spot_dir };
    for (int k = 0; k < 2; k++) {
        double d[3] = { dirs_w[k]->x / 16384.0, dirs_w[k]->y / 16384.0, dirs_w[k]->z / 16384.0 }, de[3], l = 0;
        for (int i = 0; i < 3; i++) { de[i] = M[4 * i] * d[0] + M[4 * i + 1] * d[1] + M[4 * i + 2] * d[2]; l += de[i] * de[i]; }
        l = sqrt(l);
        FXR_CHECK_LE("direction x", fabs(dirs_e[k]->x / 16384.0 - de[0] / l), 2.0 / 16384);
        FXR_CHECK_LE("direction y", fabs(dirs_e[k]->y / 16384.0 - de[1] / l), 2.0 / 16384);
        FXR_CHECK_LE("direction z", fabs(dirs_e[k]->z / 16384.0 - de[2] / l), 2.0 / 16384);
    }
    FXR_CHECK_EQ_INT("type copied", e.type, FXR_LIGHT_SPOT);
    FXR_CHECK_EQ_INT("cutoff copied", e.spot_cos_cutoff, 12345);
    FXR_CHECK("exponent table copied", e.spot_exp == &spot10);
    FXR_CHECK_EQ_INT("colour copied", e.color.b, w.color.b);
    FXR_CHECK_EQ_INT("ambient copied", e.ambient.g, w.ambient.g);
    FXR_CHECK_EQ_INT("kq copied", e.kq, 3);
    /* in place (eye == world) gives the same result */
    fxr_light a;
    memcpy(&a, &w, sizeof a);
    fxr_light_to_eye(&a, &a, &view);
    FXR_CHECK("in place == separate", memcmp(&a, &e, sizeof a) == 0);
}

FXR_TEST(shade_checks)
{
    fxr_lighting L;
    fxr_material m;
    setup(&L, &m, 0);
    /* a specular colour in a build without the specular term is reported */
    FXR_CHECK(FXR_ENABLE_SPECULAR ? "good material" : "specular material, specular compiled out: reported",
              (fxr_material_check(&m) == NULL) == FXR_ENABLE_SPECULAR);
    m.diffuse.g = 16385;
    FXR_CHECK("diffuse > 1 rejected", fxr_material_check(&m) != NULL);
    m.diffuse.g = 0; m.shininess = NULL;
    FXR_CHECK("specular without table rejected", fxr_material_check(&m) != NULL);
    set_rgb(&m.specular, 0, 0, 0);
    FXR_CHECK("no specular, no table: fine", fxr_material_check(&m) == NULL);
    m.model = 7;
    FXR_CHECK("unknown model rejected", fxr_material_check(&m) != NULL);

    fxr_light *l = &L.light[0];
    l->type = FXR_LIGHT_DIRECTIONAL;
    FXR_CHECK("directional with zero direction rejected", fxr_light_check(l) != NULL);
    set_u14(&l->to_light, 0, 0, 1);
    /* a light of a type compiled out is reported, not accepted */
    FXR_CHECK("good directional (reported when compiled out)", (fxr_light_check(l) == NULL) == FXR_ENABLE_DIRECTIONAL);
    l->type = FXR_LIGHT_POINT;
    FXR_CHECK("good point (reported when compiled out)", (fxr_light_check(l) == NULL) == FXR_ENABLE_POINT);
    l->kl = -1;
    FXR_CHECK("negative kl rejected", fxr_light_check(l) != NULL);
    l->kl = 0; l->color.r = 32768;
    FXR_CHECK("light colour 2.0 rejected", fxr_light_check(l) != NULL);
    l->color.r = 32767; l->type = FXR_LIGHT_SPOT;
    set_u14(&l->spot_dir, 0, 0, -1);
    l->spot_cos_cutoff = -FXR_Q14_ONE;
    FXR_CHECK("spot cutoff 180 fine (reported when compiled out)", (fxr_light_check(l) == NULL) == FXR_ENABLE_SPOT);
    l->spot_cos_cutoff = -100;
    FXR_CHECK("spot cutoff 91 degrees rejected", fxr_light_check(l) != NULL);
    l->type = 9;
    FXR_CHECK("unknown type rejected", fxr_light_check(l) != NULL);
}
