/* Vector and matrix arithmetic in Q16.16 (see fxr/vec.h). */
#include "fxr/vec.h"

/* 64-bit Q32.32 accumulator -> Q16.16, rounded, saturated. */
static fxr_q16 acc_to_q16(int64_t acc)
{
    /* (acc + 2^15) >> 16 without overflowing near INT64_MAX */
    int64_t r = (acc >> 16) + ((acc >> 15) & 1);
    return fxr_sat64(r);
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
    return acc_to_q16(fxr_vec3_dot64(a, b));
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
   then sum below 2^59 and the rsqrt keeps ~28 significant bits even for
   vectors a few LSB long.  Returns false for the zero vector. */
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
       argument as Q32.32: s >> 24 is s/2^56 in [1, 12), and r = 2^44/sqrt(s)
       in raw units (value in (0.28, 1], 15-16 significant bits). */
    fxr_q16 r = fxr_rsqrt64(s >> 24);
    *rinv = r;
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
    /* component / len = c * r * 2^-44; Q16.16 result = c * r * 2^-28 */
    o->x = (fxr_q16)((x * r + (1 << 27)) >> 28);
    o->y = (fxr_q16)((y * r + (1 << 27)) >> 28);
    o->z = (fxr_q16)((z * r + (1 << 27)) >> 28);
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
    o->x = (fxr_q14)((x * r + (1 << 29)) >> 30);
    o->y = (fxr_q14)((y * r + (1 << 29)) >> 30);
    o->z = (fxr_q14)((z * r + (1 << 29)) >> 30);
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
            int64_t acc = 0;
            for (int k = 0; k < 4; k++)
                acc += (int64_t)a->m[4 * r + k] * b->m[4 * k + c];
            t[4 * r + c] = acc_to_q16(acc);
        }
    for (int i = 0; i < 16; i++)
        out->m[i] = t[i];
}

void fxr_mat4_mul_vec4(fxr_vec4 *o, const fxr_mat4 *m, const fxr_vec4 *v)
{
    const fxr_q16 *a = m->m;
    fxr_q16 x = acc_to_q16((int64_t)a[0] * v->x + (int64_t)a[1] * v->y + (int64_t)a[2] * v->z + (int64_t)a[3] * v->w);
    fxr_q16 y = acc_to_q16((int64_t)a[4] * v->x + (int64_t)a[5] * v->y + (int64_t)a[6] * v->z + (int64_t)a[7] * v->w);
    fxr_q16 z = acc_to_q16((int64_t)a[8] * v->x + (int64_t)a[9] * v->y + (int64_t)a[10] * v->z + (int64_t)a[11] * v->w);
    fxr_q16 w = acc_to_q16((int64_t)a[12] * v->x + (int64_t)a[13] * v->y + (int64_t)a[14] * v->z + (int64_t)a[15] * v->w);
    o->x = x; o->y = y; o->z = z; o->w = w;
}

void fxr_mat4_mul_point(fxr_vec4 *o, const fxr_mat4 *m, const fxr_vec3 *p)
{
    const fxr_q16 *a = m->m;
    /* translation column enters as a Q32.32 term: a[3] << 16 */
    fxr_q16 x = acc_to_q16((int64_t)a[0] * p->x + (int64_t)a[1] * p->y + (int64_t)a[2] * p->z + (int64_t)a[3] * 65536);
    fxr_q16 y = acc_to_q16((int64_t)a[4] * p->x + (int64_t)a[5] * p->y + (int64_t)a[6] * p->z + (int64_t)a[7] * 65536);
    fxr_q16 z = acc_to_q16((int64_t)a[8] * p->x + (int64_t)a[9] * p->y + (int64_t)a[10] * p->z + (int64_t)a[11] * 65536);
    fxr_q16 w = acc_to_q16((int64_t)a[12] * p->x + (int64_t)a[13] * p->y + (int64_t)a[14] * p->z + (int64_t)a[15] * 65536);
    o->x = x; o->y = y; o->z = z; o->w = w;
}

void fxr_mat4_mul_dir(fxr_vec3 *o, const fxr_mat4 *m, const fxr_vec3 *d)
{
    const fxr_q16 *a = m->m;
    fxr_q16 x = acc_to_q16((int64_t)a[0] * d->x + (int64_t)a[1] * d->y + (int64_t)a[2] * d->z);
    fxr_q16 y = acc_to_q16((int64_t)a[4] * d->x + (int64_t)a[5] * d->y + (int64_t)a[6] * d->z);
    fxr_q16 z = acc_to_q16((int64_t)a[8] * d->x + (int64_t)a[9] * d->y + (int64_t)a[10] * d->z);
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
    /* det = row 0 of a dot row 0 of C; only its sign is used.  The Q32.32
       cofactors are at most 2^63 in magnitude; det may exceed int64 only for
       matrices far outside the supported range, so it is taken on >>16
       values. */
    int64_t det = (A(0,0) >> 8) * (c[0] >> 24) + (A(0,1) >> 8) * (c[1] >> 24) + (A(0,2) >> 8) * (c[2] >> 24);
#undef A
    uint64_t mx = 0;
    for (int i = 0; i < 9; i++) {
        uint64_t v = c[i] < 0 ? (uint64_t)0 - (uint64_t)c[i] : (uint64_t)c[i];
        if (v > mx) mx = v;
    }
    /* Scale by a power of two so the largest entry is in [0.5, 1) as
       Q16.16: keeps precision for tiny scales, avoids overflow for large. */
    int top = 0;
    for (uint64_t t = mx; t; t >>= 1)
        top++;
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
    fxr_q16 x = acc_to_q16((int64_t)a[0] * v->x + (int64_t)a[1] * v->y + (int64_t)a[2] * v->z);
    fxr_q16 y = acc_to_q16((int64_t)a[3] * v->x + (int64_t)a[4] * v->y + (int64_t)a[5] * v->z);
    fxr_q16 z = acc_to_q16((int64_t)a[6] * v->x + (int64_t)a[7] * v->y + (int64_t)a[8] * v->z);
    o->x = x; o->y = y; o->z = z;
}
