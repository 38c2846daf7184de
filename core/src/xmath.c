/* Out-of-line helpers of xmath.h: the normalised reciprocal and the
   per-object software float. */
#include "xmath.h"
#include "fixed_tables.h"

uint32_t fxr_recip31(uint32_t m)
{
    /* M = 2m / 2^31 in [1, 2); the seed table is indexed by M's top bits
       and holds ~2^30 / M (Q2.30), as in fxr_recip. */
    uint32_t mq = m;                                 /* M in Q2.30 */
    uint32_t z = fxr_recip_seed[(m >> 24) - 64u];
    for (int i = 0; i < 2; i++) {
        /* z' = z (2 - M z), everything Q2.30; M z ~ 1 */
        uint32_t t = (uint32_t)(fxr_umul64(mq, z) >> 30);
        z = (uint32_t)(fxr_umul64(z, (2u << 30) - t) >> 30);
    }
    /* 2^61 / m = 2^60 / (M 2^30) * 2 ... = 2^31 / M = 2 z */
    return z << 1;
}

static void xf_norm(fxr_xf *r, int64_t m, int32_t e)
{
    if (m == 0) {
        r->m = 0; r->e = 0;
        return;
    }
    uint64_t u = m < 0 ? 0u - (uint64_t)m : (uint64_t)m;
    int lz = fxr_clz64(u);          /* want bit 61 as the top bit: lz == 2 */
    if (lz > 2) {
        u <<= lz - 2;
        e -= lz - 2;
    } else if (lz < 2) {
        int s = 2 - lz;
        u = (u + ((uint64_t)1 << (s - 1))) >> s;   /* rounded */
        e += s;
        if (u >> 62) { u >>= 1; e++; }            /* the rounding carried */
    }
    r->m = m < 0 ? -(int64_t)u : (int64_t)u;
    r->e = e;
}

void fxr_xf_set(fxr_xf *o, int64_t v, int32_t e)
{
    xf_norm(o, v, e);
}

void fxr_xf_mul(fxr_xf *o, const fxr_xf *a, const fxr_xf *b)
{
    /* 31-bit mantissas (|m| >> 31 < 2^31): the product is exact in 62 bits */
    int32_t am = (int32_t)(a->m >> 31), bm = (int32_t)(b->m >> 31);
    xf_norm(o, fxr_smul64(am, bm), a->e + b->e + 62);
}

void fxr_xf_add(fxr_xf *o, const fxr_xf *a, const fxr_xf *b)
{
    int64_t am = a->m, bm = b->m;
    int32_t ae = a->e, be = b->e;
    if (am == 0) { o->m = bm; o->e = be; return; }
    if (bm == 0) { o->m = am; o->e = ae; return; }
    if (ae < be) {
        int64_t tm = am; am = bm; bm = tm;
        int32_t te = ae; ae = be; be = te;
    }
    int32_t d = ae - be;
    if (d >= 62) { o->m = am; o->e = ae; return; }
    /* |am|, |bm| < 2^62: the sum of the aligned values < 2^63 */
    int64_t bs = d == 0 ? bm : (bm + ((int64_t)1 << (d - 1))) >> d;
    xf_norm(o, am + bs, ae);
}

void fxr_xf_madd(fxr_xf *o, const fxr_xf *a, const fxr_xf *b)
{
    fxr_xf t;
    fxr_xf_mul(&t, a, b);
    fxr_xf_add(o, o, &t);
}

uint64_t fxr_udivmod64_sub(uint64_t n, uint64_t d, uint64_t *rem)
{
    uint64_t q = 0;
    if (d <= n) {
        /* align d's top bit with n's, then one quotient bit per step */
        int s = fxr_clz64(d) - fxr_clz64(n);
        d <<= s;
        for (; s >= 0; s--) {
            q <<= 1;
            if (n >= d) {
                n -= d;
                q |= 1u;
            }
            d >>= 1;
        }
    }
    if (rem)
        *rem = n;
    return q;
}

void fxr_xf_div(fxr_xf *o, const fxr_xf *a, const fxr_xf *b)
{
    if (a->m == 0 || b->m == 0) {
        o->m = 0; o->e = 0;
        return;
    }
    /* a->m (< 2^62) over the 31-bit b mantissa: a quotient in (2^30, 2^32),
       i.e. 31-32 significant bits */
    int64_t bm = b->m >> 31;                       /* |bm| in [2^30, 2^31) */
    xf_norm(o, fxr_sdiv64(a->m, bm), a->e - b->e - 31);
}

int64_t fxr_xf_to_fixed(const fxr_xf *a, int32_t f)
{
    if (a->m == 0)
        return 0;
    int32_t s = -(a->e + f);                       /* value * 2^f = m * 2^-s */
    if (s >= 63)
        return 0;
    if (s <= 0) {
        if (-s >= 2)                               /* |m| >= 2^61: |m| 2^-s >= 2^63 */
            return a->m < 0 ? INT64_MIN : INT64_MAX;
        return (int64_t)((uint64_t)a->m << -s);    /* |m| < 2^62: fits */
    }
    return (a->m + ((int64_t)1 << (s - 1))) >> s;
}
