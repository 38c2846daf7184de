/* The GL 1.x light equation in fixed point (see fxr/shade.h for the exact
 * equation, docs/shading.md for the formats and the measured error).
 *
 * Number formats on the per-point path:
 *   positions, P_l - p        Q16.16 eye space
 *   s, v, h, n, spot_dir      Q1.14 (unit or nearly)
 *   cosines n.s, n.h, r.v     Q2.28: exact dot products of Q1.14 vectors,
 *                             kept at 28 bits for the power tables
 *   d = |P_l - p|             Q16.16 unsigned (uint32: up to 65536)
 *   kc + kl d + kq d^2        Q16.16 in uint64 (up to 2^47)
 *   att, att * spot           Q16.16 unsigned, saturated at INT32_MAX
 *   colour products           Q2.28 (Q1.14 x Q1.14), accumulated in Q1.14
 *
 * Why the cosines get a length correction: s, v, h are rounded to Q1.14, so
 * their length is 1 +- a few 2^-15.  A length error e moves x = n.h by e,
 * and x^128 by 128 e (0.8/255 per Q1.14 step).  Direction errors only move x
 * to second order near the highlight (n ~ h), so dividing x by the rounded
 * vector's length removes the first-order error.  That length is |u|^2 = 1
 * + e exactly in Q2.28 (3 multiplies), and 1/|u| = 1 - e/2 to 1e-8 here, so
 * the division is one more 32-bit multiply (unitfix).
 */
#include "fxr/shade.h"
#include "fxr/render.h"   /* FXR_ENABLE_VERTEX_COLORS */
#include "fxr/config_id.h"
#include "shade_internal.h"
#include "fixed_tables.h"
#include "xmath.h"

#define Q28_ONE ((int32_t)1 << 28)

static uint32_t uabs32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

/* Colour component clamped to [0, lim] (Q1.14): negative or oversized
   inputs cannot overflow the 32-bit colour sums below. */
static int32_t col(fxr_q14 c, int32_t lim) { return c < 0 ? 0 : c > lim ? lim : c; }

/* The three components of c through col(); out of line in a build for size
   (-Os): the per-object set-up clamps five colours */
#if defined(__GNUC__) && defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
static void col3(const fxr_rgb14 *c, int32_t lim, int32_t *o)
{
    o[0] = col(c->r, lim); o[1] = col(c->g, lim); o[2] = col(c->b, lim);
}

/* x (Q2.28) divided by the length of a vector whose squared length is
   1 + e (e Q2.28, small): x (1 - e/2).  (x >> 14) * (e >> 2) stays below
   2^30 for |x| < 2^30 and |e| < 2^16 (vectors within 2^-13 of unit). */
static int32_t unitfix(int32_t x, int32_t e)
{
    if (e > (1 << 16)) e = 1 << 16;
    if (e < -(1 << 16)) e = -(1 << 16);
    return x - (((x >> 14) * (e >> 2)) >> 13);
}

#if FXR_ENABLE_SPECULAR
/* Q2.28 x Q2.28 -> Q2.28, |a|, |b| <= 2^29, with 32-bit multiplies only
   (Cortex-M0 has no 32x32->64): split into 14-bit halves. */
static int32_t mul28(int32_t a, int32_t b)
{
    int32_t ah = a >> 14, bh = b >> 14;           /* floor: al, bl in [0, 2^14) */
    int32_t al = a & 0x3FFF, bl = b & 0x3FFF;
    return ah * bh + ((ah * bl + al * bh + ((al * bl) >> 14) + (1 << 13)) >> 14);
}
#endif

static int32_t dot14(const fxr_vec3q14 *a, const fxr_vec3q14 *b)
{
    /* Q1.14 components |a| < 2^15, |b| <= 2^14 + 1: sum below 1.5 * 2^30. */
    return a->x * b->x + a->y * b->y + a->z * b->z;      /* Q2.28 */
}

/* |u|^2 - 1 in Q2.28 for a Q1.14 vector with components <= 2^14 + 1.
   (Unused in a build with every light type and specular compiled out.) */
#if defined(__GNUC__)
__attribute__((unused))
#endif
static int32_t len_err(const fxr_vec3q14 *u)
{
    return (int32_t)((uint32_t)(u->x * u->x) + (uint32_t)(u->y * u->y) + (uint32_t)(u->z * u->z) - (uint32_t)Q28_ONE);
}

/* Normalises an int32 vector (Q16.16 here) to Q1.14, and writes its length
   in the input's units (Q16.16, uint32, saturating) to *len when len is not
   NULL.  As fxr_vec3_normalize_q14: shift the largest component to bit 28
   so the squares keep 28+ bits, then one fxr_rsqrt64.  Zero gives (0,0,0),
   length 0 and false. */
#if FXR_ENABLE_POINT || FXR_ENABLE_SPECULAR
static bool unit_q14(fxr_vec3q14 *o, uint32_t *len, int32_t x, int32_t y, int32_t z)
{
    uint32_t mx = uabs32(x) | uabs32(y) | uabs32(z);
    if (mx == 0) {
        o->x = o->y = o->z = 0;
        if (len) *len = 0;
        return false;
    }
    int sh = 28 - (31 - fxr_clz32(mx));
    int32_t a, b, c;
    if (sh >= 0) {
        a = (int32_t)((uint32_t)x << sh); b = (int32_t)((uint32_t)y << sh); c = (int32_t)((uint32_t)z << sh);
    } else {
        a = x >> -sh; b = y >> -sh; c = z >> -sh;
    }
    /* |a|,|b|,|c| < 2^29: s in [2^56, 3 * 2^58). */
    uint64_t s = (uint64_t)((int64_t)a * a) + (uint64_t)((int64_t)b * b) + (uint64_t)((int64_t)c * c);
    /* s >> 24 read as Q32.32 is s / 2^56, so r = 2^44 / sqrt(s) raw, in
       (18918, 65536]: a common scale factor, so its 15-16 bits limit only
       the length (corrected by unitfix), not the direction. */
    int64_t r = fxr_rsqrt64(s >> 24);
    o->x = (fxr_q14)((a * r + (1 << 29)) >> 30);
    o->y = (fxr_q14)((b * r + (1 << 29)) >> 30);
    o->z = (fxr_q14)((c * r + (1 << 29)) >> 30);
    if (len) {
        /* sqrt(s) = s r / 2^44; (s >> 20) r < 3 * 2^54 fits. */
        uint64_t l = (((s >> 20) * (uint64_t)r) + (1u << 23)) >> 24;
        if (sh >= 0)
            l = (l + (((uint64_t)1 << sh) >> 1)) >> sh;
        else
            l <<= -sh;
        *len = l > UINT32_MAX ? UINT32_MAX : (uint32_t)l;
    }
    return true;
}
#endif

#if FXR_ENABLE_POINT
static int clz64(uint64_t v)
{
    return (v >> 32) ? fxr_clz32((uint32_t)(v >> 32)) : 32 + fxr_clz32((uint32_t)v);
}

#endif

/* 1 / (kc + kl d + kq d^2) in Q16.16, saturated at INT32_MAX, with no
   division: the denominator is formed in uint64 Q16.16 (it cannot overflow:
   kq d^2 < 2^31 * 2^64 / 2^32 = 2^63, kl d / 2^16 < 2^47), reduced to a
   mantissa M in [1, 2) times 2^k, and 1/M comes from fxr_recip (table +
   Newton).  Relative error <= 2^-15 (mantissa truncation + recip). */
#if FXR_ENABLE_POINT
static uint32_t attenuation(fxr_q16 kc, fxr_q16 kl, fxr_q16 kq, uint32_t d)
{
    uint64_t ukc = kc > 0 ? (uint64_t)kc : 0, ukl = kl > 0 ? (uint64_t)kl : 0, ukq = kq > 0 ? (uint64_t)kq : 0;
    uint64_t d2 = (uint64_t)d * d;                       /* Q32.32 */
    uint64_t den = ukc + ((ukl * d) >> 16) + ukq * (d2 >> 32) + ((ukq * (uint32_t)d2) >> 32);   /* Q16.16 */
    if (den == 0)
        return (uint32_t)INT32_MAX;                      /* GL would divide by zero: largest value */
    int k = (63 - clz64(den)) - 16;                      /* den = M * 2^k, M in [2^16, 2^17) raw */
    uint32_t mant = k >= 0 ? (uint32_t)(den >> k) : (uint32_t)(den << -k);
    uint32_t r = (uint32_t)fxr_recip((fxr_q16)mant);    /* 2^32 / M in (2^15, 2^16] */
    if (k >= 0)
        return k >= 32 ? 0 : (r + ((1u << k) >> 1)) >> k;
    if (-k >= 16)
        return (uint32_t)INT32_MAX;
    uint32_t a = r << -k;                                /* r <= 2^16, -k <= 15: < 2^32 */
    return a > (uint32_t)INT32_MAX ? (uint32_t)INT32_MAX : a;
}
#endif

#if FXR_ENABLE_SPECULAR
static int32_t sat_neg(int32_t v) { return v == INT32_MIN ? INT32_MAX : -v; }
#endif

void fxr_shade_prepare(fxr_shade_prep *P, const fxr_lighting *L, const fxr_material *m)
{
    FXR_CONFIG_REF();
    int32_t ka[3], kd[3];
    col3(&m->ambient, FXR_Q14_ONE, ka);
    col3(&m->diffuse, FXR_Q14_ONE, kd);
    int32_t ks[3] = { 0, 0, 0 };
    P->shin = NULL;
#if FXR_ENABLE_SPECULAR
    col3(&m->specular, FXR_Q14_ONE, ks);
    if (m->shininess != NULL && (ks[0] | ks[1] | ks[2]) != 0)
        P->shin = m->shininess;
#endif
    P->model = m->model;
    int32_t ga[3];
    col3(&L->global_ambient, 32767, ga);
    for (int c = 0; c < 3; c++) {
        /* Global ambient Ia * ka, Q2.28 -> Q1.14. */
        uint32_t t = ((uint32_t)(ga[c] * ka[c]) + (1u << 13)) >> 14;
        P->base[c] = (uint16_t)(t > FXR_Q14_ONE ? FXR_Q14_ONE : t);
        /* what only vertex colours (kad) and specular read */
        if (FXR_ENABLE_VERTEX_COLORS)
            P->ga[c] = (uint16_t)ga[c];
        if (FXR_ENABLE_SPECULAR)
            P->ks[c] = (uint16_t)ks[c];
    }
    int nl = L->nlights < 0 ? 0 : L->nlights > FXR_MAX_LIGHTS ? FXR_MAX_LIGHTS : L->nlights;
    P->need_pos = P->shin != NULL && nl > 0;
    int k = 0;
    for (int li = 0; li < nl; li++) {
        const fxr_light *l = &L->light[li];
        fxr_shade_light_prep *q = &P->lp[k];
        q->l = l;
        if (l->type == FXR_LIGHT_DIRECTIONAL) {
#if FXR_ENABLE_DIRECTIONAL
            q->kind = SHL_DIR;
            q->s.x = l->to_light.x; q->s.y = l->to_light.y; q->s.z = l->to_light.z;
            if (uabs32(q->s.x) > 16385 || uabs32(q->s.y) > 16385 || uabs32(q->s.z) > 16385)
                continue;                             /* not a unit vector: fxr_light_check says so */
            q->es = len_err(&q->s);
#else
            continue;
#endif
        } else if (l->type == FXR_LIGHT_POINT || l->type == FXR_LIGHT_SPOT) {
#if FXR_ENABLE_POINT
#if FXR_ENABLE_SPOT
            q->kind = l->type == FXR_LIGHT_SPOT ? SHL_SPOT : SHL_POINT;
            if (q->kind == SHL_SPOT && l->spot_cos_cutoff > -FXR_Q14_ONE) {
                const fxr_vec3q14 *sd = &l->spot_dir;
                if (uabs32(sd->x) > 16385 || uabs32(sd->y) > 16385 || uabs32(sd->z) > 16385)
                    continue;                         /* no light at all (fxr_light_check says so) */
            }
#else
            if (l->type == FXR_LIGHT_SPOT)
                continue;
            q->kind = SHL_POINT;
#endif
            P->need_pos = 1;
#else
            continue;
#endif
        } else {
            continue;                                 /* unknown type */
        }
        int32_t la[3], lc[3];
        col3(&l->ambient, 32767, la);
        col3(&l->color, 32767, lc);
        for (int c = 0; c < 3; c++) {
            /* la, lc: only vertex colours read them; sk, sk14: specular */
            if (FXR_ENABLE_VERTEX_COLORS) {
                q->la[c] = (uint16_t)la[c];
                q->lc[c] = (uint16_t)lc[c];
            }
            q->ak[c] = (uint32_t)(la[c] * ka[c]);
            q->dk[c] = (uint32_t)(lc[c] * kd[c]);     /* Q2.28 light x material, < 2^29 */
            if (FXR_ENABLE_SPECULAR)
                q->sk[c] = (uint32_t)(lc[c] * ks[c]);
            q->dk14[c] = (uint16_t)((q->dk[c] + (1u << 13)) >> 14);
            if (FXR_ENABLE_SPECULAR)
                q->sk14[c] = (uint16_t)((q->sk[c] + (1u << 13)) >> 14);
            q->ak14[c] = (uint16_t)((q->ak[c] + (1u << 13)) >> 14);
        }
        k++;
    }
    P->nl = k;
    P->alldir = 1;
    for (int li = 0; li < k; li++)
        if (P->lp[li].kind != SHL_DIR)
            P->alldir = 0;
    P->simple = P->shin == NULL && P->alldir;
}

void fxr_shade_eval(const fxr_shade_prep *P, const fxr_vec3 *p, const fxr_vec3q14 *n, const fxr_rgb14 *kad,
                    fxr_rgb14 *out)
{
    (void)p;   /* unused in a build with neither point lights nor specular */
    /* n used as given; components clamped to Q1.14's range so the dot
       products below stay in int32 whatever the caller passes. */
    fxr_vec3q14 nn;
    nn.x = n->x < -32767 ? -32767 : n->x > 32767 ? 32767 : n->x;
    nn.y = n->y < -32767 ? -32767 : n->y > 32767 ? 32767 : n->y;
    nn.z = n->z < -32767 ? -32767 : n->z > 32767 ? 32767 : n->z;

    uint32_t acc[3];
    /* without vertex colours no caller in the core passes kad (and a build
       without specular and point lights has only simple preps): the
       general loop below is then compiled out */
    if (!FXR_ENABLE_VERTEX_COLORS)
        kad = NULL;
    if ((P->simple || !(FXR_ENABLE_SPECULAR || FXR_ENABLE_POINT)) && !kad) {
        /* directional lights, no specular: the general path below with
           att * spot = 1 and sfac = 0, term by term (same bits) */
        uint32_t a0 = P->base[0], a1 = P->base[1], a2 = P->base[2];
        for (int li = 0; li < P->nl; li++) {
            const fxr_shade_light_prep *q = &P->lp[li];
            int32_t nsc = unitfix(dot14(&nn, &q->s), q->es);
            uint32_t c0 = q->ak14[0], c1 = q->ak14[1], c2 = q->ak14[2];
            if (nsc > 0) {
                uint32_t dfac = (uint32_t)(nsc + (1 << 13)) >> 14;
                if (dfac > 32767) dfac = 32767;
                c0 = (q->ak[0] + dfac * q->dk14[0] + (1u << 13)) >> 14;
                c1 = (q->ak[1] + dfac * q->dk14[1] + (1u << 13)) >> 14;
                c2 = (q->ak[2] + dfac * q->dk14[2] + (1u << 13)) >> 14;
            }
            a0 += c0; a1 += c1; a2 += c2;
            if (a0 > FXR_Q14_ONE) a0 = FXR_Q14_ONE;
            if (a1 > FXR_Q14_ONE) a1 = FXR_Q14_ONE;
            if (a2 > FXR_Q14_ONE) a2 = FXR_Q14_ONE;
        }
        out->r = (fxr_q14)a0; out->g = (fxr_q14)a1; out->b = (fxr_q14)a2;
        return;
    }
    int32_t kv[3] = { 0, 0, 0 };                      /* per-point ka = kd (vertex colours) */
    if (kad) {
        col3(kad, FXR_Q14_ONE, kv);
        for (int c = 0; c < 3; c++) {
            uint32_t t = ((uint32_t)((int32_t)P->ga[c] * kv[c]) + (1u << 13)) >> 14;
            acc[c] = t > FXR_Q14_ONE ? FXR_Q14_ONE : t;
        }
    } else {
        acc[0] = P->base[0]; acc[1] = P->base[1]; acc[2] = P->base[2];
    }

#if FXR_ENABLE_SPECULAR
    const bool spec_on = P->shin != NULL;
    /* View vector from the true eye at the origin (LOCAL_VIEWER); only the
       specular term uses it, so diffuse-only materials skip the rsqrt. */
    fxr_vec3q14 v = { 0, 0, 0 };
    if (spec_on && P->nl > 0)
        unit_q14(&v, NULL, sat_neg(p->x), sat_neg(p->y), sat_neg(p->z));
    const int32_t ev = len_err(&v);
    const int32_t nv = dot14(&nn, &v);
#endif

    for (int li = 0; li < P->nl; li++) {
        const fxr_shade_light_prep *q = &P->lp[li];
        fxr_vec3q14 s;
        int32_t es;
        uint32_t a = 65536;                           /* att * spot, Q16.16 */
        if (q->kind == SHL_DIR) {
            s.x = q->s.x; s.y = q->s.y; s.z = q->s.z;
            es = q->es;
        } else {
#if FXR_ENABLE_POINT
            const fxr_light *l = q->l;
            uint32_t d;
            unit_q14(&s, &d, fxr_sub_sat(l->position.x, p->x), fxr_sub_sat(l->position.y, p->y),
                     fxr_sub_sat(l->position.z, p->z));
            a = attenuation(l->kc, l->kl, l->kq, d);
#if FXR_ENABLE_SPOT
            if (q->kind == SHL_SPOT && l->spot_cos_cutoff > -FXR_Q14_ONE) {
                const fxr_vec3q14 *sd = &l->spot_dir;
                /* -s.d / (|s| |d|), Q2.28, vs the cutoff cosine in Q2.28. */
                int32_t xs = unitfix(-dot14(&s, sd), len_err(&s) + len_err(sd));
                int32_t cc = l->spot_cos_cutoff > FXR_Q14_ONE ? FXR_Q14_ONE : l->spot_cos_cutoff;
                if (xs < cc * (1 << 14))                  /* Q1.14 -> Q2.28, |cc| <= 2^14 */
                    continue;                         /* outside the cone: no light at all */
                uint32_t spot = l->spot_exp ? (uint32_t)fxr_pow_lookup28(l->spot_exp, xs) : FXR_Q14_ONE;
                uint64_t as = ((uint64_t)a * spot + (1u << 13)) >> 14;
                a = as > (uint64_t)INT32_MAX ? (uint32_t)INT32_MAX : (uint32_t)as;
            }
#endif
            es = len_err(&s);
#else
            continue;
#endif
        }
        if (a == 0)
            continue;

        const int32_t ns = dot14(&nn, &s);            /* Q2.28, |s| not yet divided out */
        const int32_t nsc = unitfix(ns, es);
        int32_t dfac = 0;                             /* max(0, n.s), Q1.14 */
        int32_t sfac = 0;                             /* x^f, Q1.14 */
        if (nsc > 0) {
            dfac = (nsc + (1 << 13)) >> 14;
            if (dfac > 32767) dfac = 32767;
#if FXR_ENABLE_SPECULAR
            if (spec_on) {
                int32_t x;
                if (P->model == FXR_MODEL_PHONG) {
                    /* r.v = 2 (n.s)(n.v) - s.v with r = 2(n.s)n - s; both
                       cosines clamped to +-1.5 (a normal longer than 1.5 is
                       outside the contract) so 2 * 1.5^2 + 1 fits Q2.28. */
                    int32_t a1 = ns > (3 << 27) ? (3 << 27) : ns;
                    int32_t b1 = nv > (3 << 27) ? (3 << 27) : nv < -(3 << 27) ? -(3 << 27) : nv;
                    x = 2 * mul28(a1, b1) - dot14(&s, &v);
                    x = unitfix(x, es + ev);
                } else {
                    /* h = normalize(s + v); s + v is Q2.14 (|.| <= 2^15). */
                    int32_t hx = s.x + v.x, hy = s.y + v.y, hz = s.z + v.z;
                    uint32_t hh = (uint32_t)(hx * hx) + (uint32_t)(hy * hy) + (uint32_t)(hz * hz);  /* Q4.28, < 3 * 2^30 */
                    if (hh == 0) {
                        x = 0;
                    } else {
                        /* hh << 4 as Q32.32 is |s + v|^2, so r = 1/|s + v| in
                           Q16.16 = 2^30 / sqrt(hh) raw (<= 2^30: no
                           saturation), and |hu_i| r <= sqrt(hh) r = 2^30
                           (+ rsqrt rounding): 32-bit products suffice. */
                        int32_t r = fxr_rsqrt64((uint64_t)hh << 4);
                        fxr_vec3q14 h;
                        h.x = (hx * r + (1 << 15)) >> 16;
                        h.y = (hy * r + (1 << 15)) >> 16;
                        h.z = (hz * r + (1 << 15)) >> 16;
                        x = unitfix(dot14(&nn, &h), len_err(&h));
                    }
                }
                sfac = fxr_pow_lookup28(P->shin, x);
            }
#endif
        }

        for (int c = 0; c < 3; c++) {
            uint32_t ak = q->ak[c], dk = q->dk[c], dk14 = q->dk14[c];
            if (kad) {
                ak = (uint32_t)((int32_t)q->la[c] * kv[c]);
                dk = (uint32_t)((int32_t)q->lc[c] * kv[c]);
                dk14 = (dk + (1u << 13)) >> 14;
            }
            uint32_t contrib;
            if (a <= 65536) {
                /* att * spot <= 1: all 32-bit.  Terms < 2^29 + 2^30 + 2^29. */
                /* Q2.28; sfac is 0 and sk14 unset without specular */
                uint32_t term = ak + (uint32_t)dfac * dk14 + (FXR_ENABLE_SPECULAR ? (uint32_t)sfac * q->sk14[c] : 0u);
                uint32_t t14 = (term + (1u << 13)) >> 14;                                  /* < 2^17 */
                contrib = a == 65536 ? t14 : (t14 * ((a + 2) >> 2) + (1u << 13)) >> 14;
            } else {
                /* att * spot > 1 (kc < 1, or d < 1 with kq): the factor
                   amplifies every rounding, so keep the products unrounded
                   and n.s at 28 bits (Q.56 sum < 2^60). */
                uint32_t ns28 = nsc > 0 ? (uint32_t)(nsc > (1 << 30) ? (1 << 30) : nsc) : 0;
                uint64_t t = ((uint64_t)ak << 28) + (uint64_t)ns28 * dk +
                             (FXR_ENABLE_SPECULAR ? (uint64_t)(uint32_t)sfac * q->sk[c] << 14 : 0u);
                uint64_t qq = ((t >> 28) * a + (1u << 29)) >> 30;                          /* Q1.14 */
                contrib = qq > FXR_Q14_ONE ? FXR_Q14_ONE : (uint32_t)qq;
            }
            /* Every contribution is >= 0, so clamping the running sum at 1
               gives the same result as clamping the total (and no overflow). */
            acc[c] += contrib;
            if (acc[c] > FXR_Q14_ONE)
                acc[c] = FXR_Q14_ONE;
        }
    }
    out->r = (fxr_q14)acc[0];
    out->g = (fxr_q14)acc[1];
    out->b = (fxr_q14)acc[2];
}

void fxr_shade(const fxr_lighting *L, const fxr_material *m, const fxr_vec3 *p, const fxr_vec3q14 *n, fxr_rgb14 *out)
{
    fxr_shade_prep P;
    fxr_shade_prepare(&P, L, m);
    fxr_shade_eval(&P, p, n, NULL, out);
}

/* Q1.14 unit vector -> Q16.16 (times 4, by multiplication: left shifts of
   negative values are undefined in C). */
static void q14_to_q16(fxr_vec3 *o, const fxr_vec3q14 *u)
{
    o->x = u->x * 4; o->y = u->y * 4; o->z = u->z * 4;
}

void fxr_light_to_eye(fxr_light *eye, const fxr_light *world, const fxr_mat4 *view)
{
    /* Everything into temporaries first: eye may alias world. */
    fxr_vec4 p4;
    fxr_vec3 t, d;
    fxr_vec3q14 tl, sd;
    fxr_mat4_mul_point(&p4, view, &world->position);
    q14_to_q16(&t, &world->to_light);
    fxr_mat4_mul_dir(&d, view, &t);
    fxr_vec3_normalize_q14(&tl, &d);
    q14_to_q16(&t, &world->spot_dir);
    fxr_mat4_mul_dir(&d, view, &t);
    fxr_vec3_normalize_q14(&sd, &d);

    eye->type = world->type;
    eye->position.x = p4.x; eye->position.y = p4.y; eye->position.z = p4.z;
    eye->to_light.x = tl.x; eye->to_light.y = tl.y; eye->to_light.z = tl.z;
    eye->spot_dir.x = sd.x; eye->spot_dir.y = sd.y; eye->spot_dir.z = sd.z;
    eye->spot_cos_cutoff = world->spot_cos_cutoff;
    eye->spot_exp = world->spot_exp;
    eye->color.r = world->color.r; eye->color.g = world->color.g; eye->color.b = world->color.b;
    eye->ambient.r = world->ambient.r; eye->ambient.g = world->ambient.g; eye->ambient.b = world->ambient.b;
    eye->kc = world->kc; eye->kl = world->kl; eye->kq = world->kq;
}

static bool rgb_in(const fxr_rgb14 *c, int32_t hi)
{
    return c->r >= 0 && c->g >= 0 && c->b >= 0 && c->r <= hi && c->g <= hi && c->b <= hi;
}

static bool is_unitish(const fxr_vec3q14 *u)
{
    /* Nonzero and no component beyond 1 + 1 LSB (a rounded unit vector). */
    return (u->x | u->y | u->z) != 0 && uabs32(u->x) <= 16385 && uabs32(u->y) <= 16385 && uabs32(u->z) <= 16385;
}

const char *fxr_material_check(const fxr_material *m)
{
    if (!rgb_in(&m->ambient, FXR_Q14_ONE) || !rgb_in(&m->diffuse, FXR_Q14_ONE) || !rgb_in(&m->specular, FXR_Q14_ONE))
        return "material colour outside [0, 1]";
    if (m->model != FXR_MODEL_BLINN && m->model != FXR_MODEL_PHONG)
        return "material model is neither blinn nor phong";
    bool spec = (m->specular.r | m->specular.g | m->specular.b) != 0;
#if !FXR_ENABLE_SPECULAR
    if (spec)
        return "material has a specular colour but FXR_ENABLE_SPECULAR is 0";
#endif
    if (spec && m->shininess == NULL)
        return "material has a specular colour but no shininess table";
    return NULL;
}

const char *fxr_light_check(const fxr_light *l)
{
    switch (l->type) {
    case FXR_LIGHT_DIRECTIONAL:
        if (!FXR_ENABLE_DIRECTIONAL)
            return "directional light, but FXR_ENABLE_DIRECTIONAL is 0";
        if (!is_unitish(&l->to_light))
            return "directional light: to_light is not a unit vector";
        break;
    case FXR_LIGHT_POINT:
        if (!FXR_ENABLE_POINT)
            return "point light, but FXR_ENABLE_POINT is 0";
        break;
    case FXR_LIGHT_SPOT:
        if (!FXR_ENABLE_SPOT)
            return "spot light, but FXR_ENABLE_SPOT is 0";
        if (l->spot_cos_cutoff != -FXR_Q14_ONE && (l->spot_cos_cutoff < 0 || l->spot_cos_cutoff > FXR_Q14_ONE))
            return "spot light: cutoff must be 0..90 degrees or 180";
        if (!is_unitish(&l->spot_dir))
            return "spot light: spot_dir is not a unit vector";
        break;
    default:
        return "unknown light type";
    }
    if (!rgb_in(&l->color, 32767) || !rgb_in(&l->ambient, 32767))
        return "light colour outside [0, 2)";
    if (l->type != FXR_LIGHT_DIRECTIONAL && (l->kc < 0 || l->kl < 0 || l->kq < 0))
        return "negative attenuation coefficient";
    return NULL;
}

void fxr_unit14_fast(int32_t x, int32_t y, int32_t z, fxr_vec3q14 *o)
{
    uint32_t m = (uint32_t)(x * x) + (uint32_t)(y * y) + (uint32_t)(z * z);   /* < 3 * 2^30 */
    if (m == 0) {
        o->x = o->y = o->z = 0;
        return;
    }
    int k = fxr_clz32(m) & ~1;                     /* even: m 2^k in [2^30, 2^32) */
    uint32_t mm = m << k;                          /* M = mm / 2^30 in [1, 4), Q2.30 */
    uint32_t r = fxr_rsqrt_seed[(mm >> 25) - 32u]; /* ~2^30 / sqrt(M) */
    /* one Newton step: r (3 - M r^2) / 2 */
    uint32_t t = (uint32_t)(fxr_umul64(mm, r) >> 30);
    uint32_t u = (uint32_t)(fxr_umul64(t, r) >> 30);
    r = (uint32_t)(fxr_umul64(r, 3u * (1u << 30) - u) >> 31);
    /* c 2^14 / sqrt(m) = c r 2^(k/2 - 31) */
    int sh = 31 - k / 2;
    int64_t half = (int64_t)1 << (sh - 1);
    o->x = (fxr_q14)((fxr_smul64(x, (int32_t)r) + half) >> sh);
    o->y = (fxr_q14)((fxr_smul64(y, (int32_t)r) + half) >> sh);
    o->z = (fxr_q14)((fxr_smul64(z, (int32_t)r) + half) >> sh);
}

void fxr_shade_eval_dir(const fxr_shade_prep *P, const fxr_vec3q14 *n, const fxr_vec3q14 *v, const fxr_rgb14 *kad,
                        fxr_rgb14 *out)
{
    uint32_t acc[3];
    int32_t kv[3] = { 0, 0, 0 };
    if (!FXR_ENABLE_VERTEX_COLORS)
        kad = NULL;                                   /* no caller passes one (ga, la, lc unset) */
    if (kad) {
        col3(kad, FXR_Q14_ONE, kv);
        for (int c = 0; c < 3; c++) {
            uint32_t t = ((uint32_t)((int32_t)P->ga[c] * kv[c]) + (1u << 13)) >> 14;
            acc[c] = t > FXR_Q14_ONE ? FXR_Q14_ONE : t;
        }
    } else {
        acc[0] = P->base[0]; acc[1] = P->base[1]; acc[2] = P->base[2];
    }
#if FXR_ENABLE_SPECULAR
    const int spec_on = P->shin != NULL;
    const int32_t ev = spec_on ? len_err(v) : 0;
    const int32_t nv = spec_on ? dot14(n, v) : 0;
#else
    (void)v;
#endif
    for (int li = 0; li < P->nl; li++) {
        const fxr_shade_light_prep *q = &P->lp[li];
        const fxr_vec3q14 *s = &q->s;
        const int32_t es = q->es;
        const int32_t ns = dot14(n, s);
        const int32_t nsc = unitfix(ns, es);
        uint32_t dfac = 0, sfac = 0;
        if (nsc > 0) {
            dfac = (uint32_t)(nsc + (1 << 13)) >> 14;
            if (dfac > 32767) dfac = 32767;
#if FXR_ENABLE_SPECULAR
            if (spec_on) {
                int32_t x;
                if (P->model == FXR_MODEL_PHONG) {
                    int32_t a1 = ns > (3 << 27) ? (3 << 27) : ns;
                    int32_t b1 = nv > (3 << 27) ? (3 << 27) : nv < -(3 << 27) ? -(3 << 27) : nv;
                    x = unitfix(2 * mul28(a1, b1) - dot14(s, v), es + ev);
                } else {
                    fxr_vec3q14 h;
                    fxr_unit14_fast(s->x + v->x, s->y + v->y, s->z + v->z, &h);
                    x = (h.x | h.y | h.z) ? unitfix(dot14(n, &h), len_err(&h)) : 0;
                }
                sfac = (uint32_t)fxr_pow_lookup28(P->shin, x);
            }
#endif
        }
        for (int c = 0; c < 3; c++) {
            uint32_t ak = q->ak[c], dk14 = q->dk14[c];
            if (kad) {
                ak = (uint32_t)((int32_t)q->la[c] * kv[c]);
                dk14 = ((uint32_t)((int32_t)q->lc[c] * kv[c]) + (1u << 13)) >> 14;
            }
            /* sfac is 0 and sk14 unset without specular */
            acc[c] += (ak + dfac * dk14 + (FXR_ENABLE_SPECULAR ? sfac * q->sk14[c] : 0u) + (1u << 13)) >> 14;
            if (acc[c] > FXR_Q14_ONE)
                acc[c] = FXR_Q14_ONE;
        }
    }
    out->r = (fxr_q14)acc[0];
    out->g = (fxr_q14)acc[1];
    out->b = (fxr_q14)acc[2];
}
