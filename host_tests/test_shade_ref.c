/* Double-precision reference of fxr_shade and the seeded accuracy sampler
   (see test_shade_ref.h).  No tests here: test_shade.c asserts the bounds,
   test_shade_errtab.c prints the table of docs/shading.md. */
#include "test_shade_ref.h"
#include "check.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

static double q14d(fxr_q14 v) { return v / 16384.0; }
static double q16d(fxr_q16 v) { return v / 65536.0; }

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void norm3(double *v)
{
    double l = sqrt(dot3(v, v));
    if (l > 0) { v[0] /= l; v[1] /= l; v[2] /= l; }
    else { v[0] = v[1] = v[2] = 0; }
}

static double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

/* x^f with x clamped to [0, 1] and 0^0 = 1, as the tables define it. */
static double powc(double x, double f)
{
    x = clamp01(x);
    if (f == 0)
        return 1.0;
    return pow(x, f);
}

void shade_ref(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *pp, const fxr_vec3q14 *nn,
               double gate_ns, double gate_spot, double out[3], shade_info *info)
{
    double g = 0, hvmin = 2;
    const double ka[3] = { q14d(m->ambient.r), q14d(m->ambient.g), q14d(m->ambient.b) };
    const double kd[3] = { q14d(m->diffuse.r), q14d(m->diffuse.g), q14d(m->diffuse.b) };
    const double ks[3] = { q14d(m->specular.r), q14d(m->specular.g), q14d(m->specular.b) };
    const double ga[3] = { q14d(L->global_ambient.r), q14d(L->global_ambient.g), q14d(L->global_ambient.b) };
    double p[3] = { q16d(pp->x), q16d(pp->y), q16d(pp->z) };
    double n[3] = { q14d(nn->x), q14d(nn->y), q14d(nn->z) };          /* as given */
    double v[3] = { -p[0], -p[1], -p[2] };
    norm3(v);
    double c[3];
    for (int k = 0; k < 3; k++)
        c[k] = ga[k] * ka[k];
    bool spec_on = m->shininess && (ks[0] > 0 || ks[1] > 0 || ks[2] > 0) && FXR_ENABLE_SPECULAR;
    for (int li = 0; li < L->nlights; li++) {
        const fxr_light *l = &L->light[li];
        double s[3], att = 1, spot = 1;
        if (l->type == FXR_LIGHT_DIRECTIONAL) {
            s[0] = q14d(l->to_light.x); s[1] = q14d(l->to_light.y); s[2] = q14d(l->to_light.z);
            norm3(s);
        } else {
            s[0] = q16d(l->position.x) - p[0]; s[1] = q16d(l->position.y) - p[1]; s[2] = q16d(l->position.z) - p[2];
            double d = sqrt(dot3(s, s));
            norm3(s);
            double den = q16d(l->kc) + q16d(l->kl) * d + q16d(l->kq) * d * d;
            /* the core saturates att at the largest Q16.16 value */
            att = den > 0 ? 1.0 / den : 32768.0;
            if (att > 32768.0) att = 32768.0;
            if (l->type == FXR_LIGHT_SPOT && l->spot_cos_cutoff > -16384) {
                double sd[3] = { q14d(l->spot_dir.x), q14d(l->spot_dir.y), q14d(l->spot_dir.z) };
                norm3(sd);
                double x = -dot3(s, sd);
                if (x < q14d(l->spot_cos_cutoff) + gate_spot)
                    continue;
                spot = l->spot_exp ? powc(x, q16d(l->spot_exp->exponent)) : 1.0;
            }
        }
        if (att > g) g = att;
        double ns = dot3(n, s);
        double diff = ns > 0 ? ns : 0;
        double sp = 0;
        if (spec_on && ns > gate_ns) {
            double x;
            if (m->model == FXR_MODEL_PHONG) {
                double r[3] = { 2 * ns * n[0] - s[0], 2 * ns * n[1] - s[1], 2 * ns * n[2] - s[2] };
                x = dot3(r, v);
            } else {
                double h[3] = { s[0] + v[0], s[1] + v[1], s[2] + v[2] };
                double hl = sqrt(dot3(h, h));
                if (hl < hvmin) hvmin = hl;
                norm3(h);
                x = dot3(n, h);
            }
            sp = powc(x, q16d(m->shininess->exponent));
        }
        const double la[3] = { q14d(l->ambient.r), q14d(l->ambient.g), q14d(l->ambient.b) };
        const double lc[3] = { q14d(l->color.r), q14d(l->color.g), q14d(l->color.b) };
        for (int k = 0; k < 3; k++)
            c[k] += att * spot * (la[k] * ka[k] + diff * lc[k] * kd[k] + sp * lc[k] * ks[k]);
    }
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(c[k]);
    if (info) { info->gain = g; info->hv = hvmin; }
}

double shade_err(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n,
                 double tol, int *boundary, shade_info *info)
{
    fxr_rgb14 o;
    fxr_shade(L, m, p, n, &o);
    double got[3] = { q14d(o.r), q14d(o.g), q14d(o.b) };
    double best = 1e9, lo[3] = {0}, hi[3] = {0};
    const double gates[3] = { 0, tol, -tol };
    for (int g = 0; g < 3; g++) {
        double r[3], e = 0;
        shade_ref(L, m, p, n, gates[g], gates[g], r, g == 0 ? info : NULL);
        for (int k = 0; k < 3; k++) {
            double d = fabs(got[k] - r[k]);
            if (d > e) e = d;
        }
        if (e < best) best = e;
        if (g == 1) memcpy(hi, r, sizeof hi);
        if (g == 2) memcpy(lo, r, sizeof lo);
    }
    if (boundary)
        *boundary = fabs(hi[0] - lo[0]) + fabs(hi[1] - lo[1]) + fabs(hi[2] - lo[2]) > 1e-12;
    return best;
}

/* ---- sampler ---- */

static fxr_q14 to14(double v) { return (fxr_q14)lrint(v * 16384.0); }
static fxr_q16 to16(double v) { return (fxr_q16)lrint(v * 65536.0); }

static void rand_unit(uint64_t *st, double *u)
{
    do {
        for (int k = 0; k < 3; k++)
            u[k] = fxr_rand_range(st, -1, 1);
    } while (dot3(u, u) > 1 || dot3(u, u) < 1e-6);
    norm3(u);
}

static void unit14(fxr_vec3q14 *o, const double *u)
{
    fxr_vec3 t = { to16(u[0]), to16(u[1]), to16(u[2]) };
    fxr_vec3_normalize_q14(o, &t);
}

#define NSHINE 40
#define NSPOT 12
static fxr_pow_table shine_pool[NSHINE], spot_pool[NSPOT];
static int pools_built;

static void build_pools(void)
{
    if (pools_built)
        return;
    uint64_t st = 0x5eed5eedull;
    static const double fixed_f[] = { 1, 128, 2, 5, 10, 16, 32, 64, 100, 127.5, 1.25, 8 };
    for (int i = 0; i < NSHINE; i++) {
        double f = i < (int)(sizeof fixed_f / sizeof fixed_f[0]) ? fixed_f[i] : fxr_rand_range(&st, 1, 128);
        fxr_q16 fq = (i % 8 == 7) ? to16(f) : FXR_Q16_INT((int)f);   /* one in 8 fractional */
        if (fq < FXR_Q16_ONE) fq = FXR_Q16_ONE;
        if (!fxr_pow_table_build(&shine_pool[i], fq)) { fprintf(stderr, "pow table build failed\n"); exit(1); }
    }
    static const double spot_f[] = { 1, 2, 10, 50, 128, 0.5, 0 };
    for (int i = 0; i < NSPOT; i++) {
        double f = i < (int)(sizeof spot_f / sizeof spot_f[0]) ? spot_f[i] : fxr_rand_range(&st, 0, 128);
        if (!fxr_pow_table_build(&spot_pool[i], to16(f))) { fprintf(stderr, "pow table build failed\n"); exit(1); }
    }
    pools_built = 1;
}

static void rand_rgb(uint64_t *st, fxr_rgb14 *c, double lo, double hi)
{
    c->r = to14(fxr_rand_range(st, lo, hi));
    c->g = to14(fxr_rand_range(st, lo, hi));
    c->b = to14(fxr_rand_range(st, lo, hi));
}

static int rand_type(uint64_t *st)
{
    int types[3], nt = 0;
    if (FXR_ENABLE_DIRECTIONAL) types[nt++] = FXR_LIGHT_DIRECTIONAL;
    if (FXR_ENABLE_POINT) types[nt++] = FXR_LIGHT_POINT;
    if (FXR_ENABLE_SPOT) types[nt++] = FXR_LIGHT_SPOT;
    return types[fxr_rand_u64(st) % (uint64_t)nt];
}

/* One sample; returns the shininess exponent for reporting. */
static double make_sample(uint64_t *st, fxr_lighting *L, fxr_material *m, fxr_vec3 *p, fxr_vec3q14 *n)
{
    memset(L, 0, sizeof *L);
    memset(m, 0, sizeof *m);
    double pd[3];
    double far = fxr_rand_unit(st) < 0.05 ? 2000 : 20;
    for (int k = 0; k < 3; k++)
        pd[k] = fxr_rand_range(st, -far, far);
    p->x = to16(pd[0]); p->y = to16(pd[1]); p->z = to16(pd[2]);
    pd[0] = q16d(p->x); pd[1] = q16d(p->y); pd[2] = q16d(p->z);
    rand_rgb(st, &L->global_ambient, 0, 0.3);
    L->nlights = 1 + (int)(fxr_rand_u64(st) % 4);
    if (L->nlights > FXR_MAX_LIGHTS) L->nlights = FXR_MAX_LIGHTS;
    double s0[3] = { 0, 0, 1 };
    for (int i = 0; i < L->nlights; i++) {
        fxr_light *l = &L->light[i];
        l->type = (uint8_t)rand_type(st);
        rand_rgb(st, &l->color, 0, 1.5);
        if (fxr_rand_unit(st) < 0.5) rand_rgb(st, &l->ambient, 0, 0.3);
        double u[3];
        rand_unit(st, u);
        if (l->type == FXR_LIGHT_DIRECTIONAL) {
            unit14(&l->to_light, u);
            if (i == 0) { s0[0] = q14d(l->to_light.x); s0[1] = q14d(l->to_light.y); s0[2] = q14d(l->to_light.z); norm3(s0); }
        } else {
            double dist = exp(fxr_rand_range(st, log(0.05), log(fxr_rand_unit(st) < 0.05 ? 10000.0 : 200.0)));
            double lp[3];
            for (int k = 0; k < 3; k++) {
                lp[k] = pd[k] + u[k] * dist;
                if (lp[k] > 16000) lp[k] = 16000;
                if (lp[k] < -16000) lp[k] = -16000;
            }
            l->position.x = to16(lp[0]); l->position.y = to16(lp[1]); l->position.z = to16(lp[2]);
            double sv[3] = { q16d(l->position.x) - pd[0], q16d(l->position.y) - pd[1], q16d(l->position.z) - pd[2] };
            norm3(sv);
            if (i == 0) memcpy(s0, sv, sizeof s0);
            int at = (int)(fxr_rand_u64(st) % 3);
            if (at == 0) { l->kc = FXR_Q16_ONE; }
            else if (at == 1) { l->kc = to16(fxr_rand_range(st, 0.2, 2)); l->kl = to16(fxr_rand_range(st, 0, 0.3)); l->kq = to16(fxr_rand_range(st, 0, 0.05)); }
            else { l->kc = 0; l->kl = 0; l->kq = to16(fxr_rand_range(st, 0.5, 2)); }   /* inverse square: att > 1 near */
            if (l->type == FXR_LIGHT_SPOT) {
                /* aim near the point so it is often inside the cone */
                double dir[3], w[3];
                rand_unit(st, w);
                double spread = fxr_rand_range(st, 0, 0.8);
                for (int k = 0; k < 3; k++) dir[k] = -sv[k] + spread * w[k];
                norm3(dir);
                unit14(&l->spot_dir, dir);
                if (fxr_rand_unit(st) < 0.125) l->spot_cos_cutoff = -FXR_Q14_ONE;
                else l->spot_cos_cutoff = to14(cos(fxr_rand_range(st, 5, 90) * PI / 180));
                int e = (int)(fxr_rand_u64(st) % (NSPOT + 1));
                l->spot_exp = e == NSPOT ? NULL : &spot_pool[e];
            }
        }
    }
    rand_rgb(st, &m->ambient, 0, 0.6);
    rand_rgb(st, &m->diffuse, 0, 1);
    rand_rgb(st, &m->specular, 0, 1);
    m->shininess = &shine_pool[fxr_rand_u64(st) % NSHINE];
    m->model = (fxr_rand_u64(st) & 1) ? FXR_MODEL_PHONG : FXR_MODEL_BLINN;
    double f = q16d(m->shininess->exponent);
    double nd[3];
    if (fxr_rand_unit(st) < 0.5) {
        /* near the highlight: n = normalize(s + v) (then r = v and h = n),
           perturbed by about the width of the lobe, 1/sqrt(f) */
        double v[3] = { -pd[0], -pd[1], -pd[2] }, w[3];
        norm3(v);
        rand_unit(st, w);
        double sig = fxr_rand_range(st, 0, 2.0 / sqrt(f));
        for (int k = 0; k < 3; k++) nd[k] = s0[k] + v[k];
        norm3(nd);
        for (int k = 0; k < 3; k++) nd[k] += sig * w[k];
        if (dot3(nd, nd) < 1e-6) rand_unit(st, nd);
        norm3(nd);
    } else {
        rand_unit(st, nd);
    }
    unit14(n, nd);
    return f;
}

void shade_measure(uint64_t seed, long nsamples, shade_stats *st)
{
    build_pools();
    uint64_t rs = seed;
    memset(st, 0, sizeof *st);
    st->worst_index = -1;
    double sum = 0;
    for (long i = 0; i < nsamples; i++) {
        fxr_lighting L;
        fxr_material m;
        fxr_vec3 p;
        fxr_vec3q14 n;
        double f = make_sample(&rs, &L, &m, &p, &n);
        int b = 0;
        shade_info info;
        double e = shade_err(&L, &m, &p, &n, 5e-4, &b, &info);
        st->boundary += b;
        if (e > st->max_err_any) st->max_err_any = e;
        if (info.hv < 0.1) {
            st->hv_samples++;
            if (e > st->max_err_hv) st->max_err_hv = e;
            continue;
        }
        if (info.gain > 1) {
            st->gain_samples++;
            if (e / info.gain > st->max_rel) { st->max_rel = e / info.gain; st->worst_rel_index = i; }
            continue;
        }
        sum += e;
        st->samples++;
        if (info.hv >= 0.5 && e > st->max_err_hv05) st->max_err_hv05 = e;
        if (e > st->max_err) { st->max_err = e; st->worst_index = i; st->worst_f = f; }
    }
    st->mean_err = st->samples ? sum / st->samples : 0;
}

void pow_measure(double *max_err, double *mean_err)
{
    static const double fs[] = { 1, 1.5, 2, 3, 5, 8, 10, 16, 20, 32, 50, 64, 100, 128 };
    static fxr_pow_table t;
    double mx = 0, sum = 0;
    long cnt = 0;
    for (size_t i = 0; i < sizeof fs / sizeof fs[0]; i++) {
        fxr_pow_table_build(&t, to16(fs[i]));
        double f = q16d(t.exponent);
        for (int j = 0; j <= 20000; j++) {
            int32_t x28 = (int32_t)lrint(j / 20000.0 * 268435456.0);
            double e = fabs(fxr_pow_lookup28(&t, x28) / 16384.0 - pow(x28 / 268435456.0, f));
            sum += e;
            cnt++;
            if (e > mx) mx = e;
        }
    }
    *max_err = mx;
    *mean_err = sum / cnt;
}

