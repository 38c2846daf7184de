/* Vector and matrix arithmetic in Q16.16 (see fxr/vec.h). */
#include "fxr/vec.h"

/* 64-bit Q32.32 accumulator -> Q16.16, rounded, saturated. */
static fxr_q16 acc_to_q16(int64_t acc)
{
    /* (acc + 2^15) >> 16 without overflowing near INT64_MAX */
    int64_t r = (acc >> 16) + ((acc >> 15) & 1);
    return fxr_sat64(r);
}

/* Overflow-free sum of up to four Q16.16 x Q16.16 products.  One product
   reaches 2^62, so four (or three) of them can exceed int64 - undefined
   behaviour, not saturation - when entries and coordinates are both near the
   ends of the Q16.16 range.  The sum is kept as hi * 4 + lo with hi the sum
   of the products >> 2 (|hi| <= 2^62) and lo the sum of their low two bits
   (0..12), which is exact and costs one shift and mask per product. */
typedef struct { int64_t hi; int32_t lo; } acc4;

static void acc4_add(acc4 *a, int32_t u, int32_t v)
{
    int64_t p = (int64_t)u * v;
    a->hi += p >> 2;
    a->lo += (int32_t)(p & 3);
}

static fxr_q16 acc4_to_q16(const acc4 *a)
{
    /* floor((4 hi + lo + 2^15) / 2^16) = floor((hi + floor((lo + 2^15) / 4)) / 2^14);
       |hi| <= 2^62 so hi + 2^14 cannot overflow. */
    int64_t r = (a->hi + ((a->lo + 32768) >> 2)) >> 14;
    return fxr_sat64(r);
}

/* Row r (entries e[0..n-1]) times (v0, v1, v2[, v3]), rounded, saturated. */
static fxr_q16 row_dot(const fxr_q16 *e, int n, fxr_q16 v0, fxr_q16 v1, fxr_q16 v2, fxr_q16 v3)
{
    acc4 acc = { 0, 0 };
    acc4_add(&acc, e[0], v0);
    acc4_add(&acc, e[1], v1);
    acc4_add(&acc, e[2], v2);
    if (n == 4)
        acc4_add(&acc, e[3], v3);
    return acc4_to_q16(&acc);
}

void fxr_vec3_add(fxr_vec3 *o, const fxr_vec3 *a, const fxr_vec3 *b)
{
    o->x = fxr_add_sat(a->x, b->x); o->y = fxr_add_sat(a->y, b->y); o->z = fxr_add_sat(a->z, b->z);
}

void fxr_vec3_sub(fxr_vec3 *o, const fxr_vec3 *a, const fxr_vec3 *b)
{
    o->x = fxr_sub_sat(a->x, b->x); o->y = fxr_sub_sat(a->y, b->y); o->z = fxr_sub_sat(a->z, b->z);
}

void fxr_vec3_scale(fxr_vec3 *o, const fxr_vec3 *a, fxr_q16 s)
{
    o->x = fxr_mul_sat(a->x, s); o->y = fxr_mul_sat(a->y, s); o->z = fxr_mul_sat(a->z, s);
}

int64_t fxr_vec3_dot64(const fxr_vec3 *a, const fxr_vec3 *b)
{
    return (int64_t)a->x * b->x + (int64_t)a->y * b->y + (int64_t)a->z * b->z;
}

fxr_q16 fxr_vec3_dot(const fxr_vec3 *a, const fxr_vec3 *b)
{
    /* not via dot64: that may overflow outside +-16384, this saturates */
    const fxr_q16 e[3] = { a->x, a->y, a->z };
    return row_dot(e, 3, b->x, b->y, b->z, 0);
}

void fxr_vec3_cross(fxr_vec3 *o, const fxr_vec3 *a, const fxr_vec3 *b)
{
    fxr_q16 x = acc_to_q16((int64_t)a->y * b->z - (int64_t)a->z * b->y);
    fxr_q16 y = acc_to_q16((int64_t)a->z * b->x - (int64_t)a->x * b->z);
    fxr_q16 z = acc_to_q16((int64_t)a->x * b->y - (int64_t)a->y * b->x);
    o->x = x; o->y = y; o->z = z;
}

static uint32_t uabs32(int32_t v) { return v < 0 ? 0u - (uint32_t)v : (uint32_t)v; }

fxr_q16 fxr_vec3_length(const fxr_vec3 *a)
{
    /* sum of squares in Q32.32 as unsigned: 3 * 2^62 fits uint64 */
    uint64_t s = (uint64_t)uabs32(a->x) * uabs32(a->x) + (uint64_t)uabs32(a->y) * uabs32(a->y)
               + (uint64_t)uabs32(a->z) * uabs32(a->z);
    uint64_t r = fxr_isqrt64(s);
    if (r * r + r < s)
        r++;
    return r > (uint64_t)INT32_MAX ? FXR_Q16_MAX : (fxr_q16)r;
}

/* Shift v so its largest component has its top bit at bit 28: the squares
   then sum below 2^59 and the inverse length keeps ~29 significant bits even
   for vectors a few LSB long.  *rinv = 2^58 / |v'| (v' the shifted vector),
   i.e. 1/|v'| in Q2.30 relative to |v'| / 2^28 in [1, sqrt(3)].  Returns
   false for the zero vector. */
static bool normalize_raw(int32_t *x, int32_t *y, int32_t *z, int64_t *rinv)
{
    uint32_t mx = uabs32(*x) | uabs32(*y) | uabs32(*z);
    if (mx == 0)
        return false;
    int top = 31 - fxr_clz32(mx);            /* index of highest set bit */
    int sh = 28 - top;
    if (sh >= 0) { *x = (int32_t)((uint32_t)*x << sh); *y = (int32_t)((uint32_t)*y << sh); *z = (int32_t)((uint32_t)*z << sh); }
    else { *x >>= -sh; *y >>= -sh; *z >>= -sh; }
    uint64_t s = (uint64_t)((int64_t)*x * *x) + (uint64_t)((int64_t)*y * *y) + (uint64_t)((int64_t)*z * *z);
    /* |components| < 2^29, so s is in [2^56, 3*2^58).  rsqrt64 reads its
       argument as Q32.32: s >> 24 is S = s/2^56 in [1, 12), and r0 =
       2^44/sqrt(s) in Q16.16 (value in (0.28, 1]).  r0 has only 15-16
       significant bits (relative error up to 2.6e-5, i.e. ~2 LSB on a unit
       component), so one Newton step in Q2.30 refines it:
       r' = r (3 - S r^2) / 2 with S in Q4.28 (< 12, fits 32 bits). */
    uint64_t r = (uint64_t)(uint32_t)fxr_rsqrt64(s >> 24) << 14;    /* Q2.30 */
    uint64_t sq = s >> 28;                                          /* S, Q4.28 */
    uint64_t t = (sq * r) >> 28;                                    /* S r, Q2.30, < 2^32 */
    uint64_t u = (t * r) >> 30;                                     /* S r^2 ~ 1, Q2.30 */
    r = (r * ((3u << 30) - u)) >> 31;
    *rinv = (int64_t)r;
    return true;
}

bool fxr_vec3_normalize(fxr_vec3 *o, const fxr_vec3 *a)
{
    int32_t x = a->x, y = a->y, z = a->z;
    int64_t r;
    if (!normalize_raw(&x, &y, &z, &r)) {
        o->x = o->y = o->z = 0;
        return false;
    }
    /* component / len = c * r * 2^-58 (|c| < 2^29, r < 2^31: product < 2^60);
       Q16.16 result = c * r * 2^-42, rounded */
    o->x = (fxr_q16)((x * r + ((int64_t)1 << 41)) >> 42);
    o->y = (fxr_q16)((y * r + ((int64_t)1 << 41)) >> 42);
    o->z = (fxr_q16)((z * r + ((int64_t)1 << 41)) >> 42);
    return true;
}

bool fxr_vec3_normalize_q14(fxr_vec3q14 *o, const fxr_vec3 *a)
{
    int32_t x = a->x, y = a->y, z = a->z;
    int64_t r;
    if (!normalize_raw(&x, &y, &z, &r)) {
        o->x = o->y = o->z = 0;
        return false;
    }
    /* Q1.14 result = c * r * 2^-44, rounded */
    o->x = (fxr_q14)((x * r + ((int64_t)1 << 43)) >> 44);
    o->y = (fxr_q14)((y * r + ((int64_t)1 << 43)) >> 44);
    o->z = (fxr_q14)((z * r + ((int64_t)1 << 43)) >> 44);
    return true;
}

void fxr_mat4_identity(fxr_mat4 *m)
{
    for (int i = 0; i < 16; i++)
        m->m[i] = (i % 5 == 0) ? FXR_Q16_ONE : 0;
}

void fxr_mat4_copy(fxr_mat4 *d, const fxr_mat4 *s)
{
    for (int i = 0; i < 16; i++)
        d->m[i] = s->m[i];
}

void fxr_mat4_mul(fxr_mat4 *out, const fxr_mat4 *a, const fxr_mat4 *b)
{
    fxr_q16 t[16];
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) {
            acc4 acc = { 0, 0 };
            for (int k = 0; k < 4; k++)
                acc4_add(&acc, a->m[4 * r + k], b->m[4 * k + c]);
            t[4 * r + c] = acc4_to_q16(&acc);
        }
    for (int i = 0; i < 16; i++)
        out->m[i] = t[i];
}

void fxr_mat4_mul_vec4(fxr_vec4 *o, const fxr_mat4 *m, const fxr_vec4 *v)
{
    const fxr_q16 *a = m->m;
    fxr_q16 x = row_dot(a + 0, 4, v->x, v->y, v->z, v->w);
    fxr_q16 y = row_dot(a + 4, 4, v->x, v->y, v->z, v->w);
    fxr_q16 z = row_dot(a + 8, 4, v->x, v->y, v->z, v->w);
    fxr_q16 w = row_dot(a + 12, 4, v->x, v->y, v->z, v->w);
    o->x = x; o->y = y; o->z = z; o->w = w;
}

void fxr_mat4_mul_point(fxr_vec4 *o, const fxr_mat4 *m, const fxr_vec3 *p)
{
    const fxr_q16 *a = m->m;
    /* translation column: a[3] times w = 1.0 */
    fxr_q16 x = row_dot(a + 0, 4, p->x, p->y, p->z, FXR_Q16_ONE);
    fxr_q16 y = row_dot(a + 4, 4, p->x, p->y, p->z, FXR_Q16_ONE);
    fxr_q16 z = row_dot(a + 8, 4, p->x, p->y, p->z, FXR_Q16_ONE);
    fxr_q16 w = row_dot(a + 12, 4, p->x, p->y, p->z, FXR_Q16_ONE);
    o->x = x; o->y = y; o->z = z; o->w = w;
}

void fxr_mat4_mul_dir(fxr_vec3 *o, const fxr_mat4 *m, const fxr_vec3 *d)
{
    const fxr_q16 *a = m->m;
    fxr_q16 x = row_dot(a + 0, 3, d->x, d->y, d->z, 0);
    fxr_q16 y = row_dot(a + 4, 3, d->x, d->y, d->z, 0);
    fxr_q16 z = row_dot(a + 8, 3, d->x, d->y, d->z, 0);
    o->x = x; o->y = y; o->z = z;
}

void fxr_mat3_normal_from_mat4(fxr_mat3 *out, const fxr_mat4 *mm)
{
    const fxr_q16 *m = mm->m;
    /* a = upper 3x3; cofactor C[i][j] = (-1)^(i+j) minor(i,j), in Q32.32 */
#define A(r, c) ((int64_t)m[4 * (r) + (c)])
    int64_t c[9];
    c[0] = A(1,1) * A(2,2) - A(1,2) * A(2,1);
    c[1] = A(1,2) * A(2,0) - A(1,0) * A(2,2);
    c[2] = A(1,0) * A(2,1) - A(1,1) * A(2,0);
    c[3] = A(0,2) * A(2,1) - A(0,1) * A(2,2);
    c[4] = A(0,0) * A(2,2) - A(0,2) * A(2,0);
    c[5] = A(0,1) * A(2,0) - A(0,0) * A(2,1);
    c[6] = A(0,1) * A(1,2) - A(0,2) * A(1,1);
    c[7] = A(0,2) * A(1,0) - A(0,0) * A(1,2);
    c[8] = A(0,0) * A(1,1) - A(0,1) * A(1,0);
#undef A
    uint64_t mx = 0;
    for (int i = 0; i < 9; i++) {
        uint64_t v = c[i] < 0 ? (uint64_t)0 - (uint64_t)c[i] : (uint64_t)c[i];
        if (v > mx) mx = v;
    }
    int top = 0;                         /* bit length of the largest cofactor */
    for (uint64_t t = mx; t; t >>= 1)
        top++;
    /* det = row 0 of a dot row 0 of C; only its sign is used.  The
       cofactors are shifted to at most 30 bits first (|a| < 2^31, so the
       three products stay below 2^61 each); small matrices keep every bit,
       so the sign of a tiny mirrored scale is not lost. */
    int cs = top > 30 ? top - 30 : 0;
    int64_t det = (int64_t)m[0] * (c[0] >> cs) + (int64_t)m[1] * (c[1] >> cs) + (int64_t)m[2] * (c[2] >> cs);
    /* Scale by a power of two so the largest entry is in [0.5, 1] as
       Q16.16: keeps precision for tiny scales, avoids overflow for large. */
    int shift = top - 16;
    for (int i = 0; i < 9; i++) {
        int64_t v = c[i];
        int64_t q = shift >= 0 ? (v >> shift) : (int64_t)((uint64_t)v << -shift);
        out->m[i] = (fxr_q16)(det < 0 ? -q : q);
    }
}

void fxr_mat3_mul_vec3(fxr_vec3 *o, const fxr_mat3 *m, const fxr_vec3 *v)
{
    const fxr_q16 *a = m->m;
    fxr_q16 x = row_dot(a + 0, 3, v->x, v->y, v->z, 0);
    fxr_q16 y = row_dot(a + 3, 3, v->x, v->y, v->z, 0);
    fxr_q16 z = row_dot(a + 6, 3, v->x, v->y, v->z, 0);
    o->x = x; o->y = y; o->z = z;
}
