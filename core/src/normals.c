/* Face and vertex normals (see fxr/shade.h).
 *
 * Face normals are computed exactly in 64-bit integers from coordinates
 * relative to the first vertex (Q16.16 differences up to 2^32 raw), shifted
 * down only as far as needed to rule out overflow, then scaled by a power of
 * two into [0.5, 1] so the direction keeps 16 bits whatever the polygon's
 * size.
 */
#include "fxr/shade.h"
#include "fxr/config_id.h"

static uint64_t uabs64(int64_t v) { return v < 0 ? (uint64_t)0 - (uint64_t)v : (uint64_t)v; }

static int bitlen64(uint64_t v)
{
    int n = 0;
    if (v >> 32) { n = 32; v >>= 32; }
    return v ? n + 32 - fxr_clz32((uint32_t)v) : n;
}

/* Writes (x, y, z) scaled by 2^-k so the largest |component| is in
   [2^15, 2^16] raw (Q16.16 [0.5, 1]).  False and zeros for the zero vector. */
static bool scale_out(fxr_vec3 *n, int64_t x, int64_t y, int64_t z)
{
    uint64_t mx = uabs64(x) | uabs64(y) | uabs64(z);
    if (mx == 0) {
        n->x = n->y = n->z = 0;
        return false;
    }
    int sh = bitlen64(mx) - 16;                    /* top bit lands on bit 15 */
    if (sh > 0) {
        /* Round to nearest: the offset cannot overflow (|v| < 2^62). */
        int64_t h = (int64_t)1 << (sh - 1);
        x = (x + h) >> sh; y = (y + h) >> sh; z = (z + h) >> sh;
    } else if (sh < 0) {
        int64_t f = (int64_t)1 << -sh;             /* multiply: << of negatives is UB */
        x *= f; y *= f; z *= f;
    }
    n->x = (fxr_q16)x; n->y = (fxr_q16)y; n->z = (fxr_q16)z;
    return true;
}

bool fxr_normal_cross(fxr_vec3 *n, const fxr_vec3 *p0, const fxr_vec3 *p1, const fxr_vec3 *p2)
{
    int64_t a[3] = { (int64_t)p1->x - p0->x, (int64_t)p1->y - p0->y, (int64_t)p1->z - p0->z };
    int64_t b[3] = { (int64_t)p2->x - p0->x, (int64_t)p2->y - p0->y, (int64_t)p2->z - p0->z };
    /* Differences reach 2^32; bring them under 2^30 so each product is below
       2^60 and the difference of two below 2^61. */
    uint64_t mx = 0;
    for (int i = 0; i < 3; i++)
        mx |= uabs64(a[i]) | uabs64(b[i]);
    int sh = bitlen64(mx) - 30;
    if (sh > 0)
        for (int i = 0; i < 3; i++) { a[i] >>= sh; b[i] >>= sh; }
    return scale_out(n, a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

static const fxr_vec3 *vert(const fxr_vec3 *pts, const uint32_t *idx, int i)
{
    return idx ? &pts[idx[i]] : &pts[i];
}

bool fxr_normal_newell(fxr_vec3 *n, const fxr_vec3 *pts, const uint32_t *idx, int count)
{
    if (count < 3 || pts == NULL) {
        n->x = n->y = n->z = 0;
        return false;
    }
    const fxr_vec3 *r = vert(pts, idx, 0);
    const int64_t rx = r->x, ry = r->y, rz = r->z;
    /* Newell's sum is translation invariant, so work relative to vertex 0
       (keeps a small polygon far from the origin exact).  Overflow bound:
       with |rel| < 2^B each term (a - b)(c + d) is below 2^(2B+2), count of
       them below 2^63 when 2B + 2 + log2(count) <= 63. */
    uint64_t mx = 0;
    for (int i = 1; i < count; i++) {
        const fxr_vec3 *p = vert(pts, idx, i);
        mx |= uabs64(p->x - rx) | uabs64(p->y - ry) | uabs64(p->z - rz);
    }
    int lc = bitlen64((uint64_t)count - 1);        /* ceil(log2(count)) */
    int bmax = (61 - lc) >> 1;                   /* lc <= 31: nonnegative */
    int sh = bitlen64(mx) - bmax;
    if (sh < 0)
        sh = 0;
    int64_t nx = 0, ny = 0, nz = 0;
    const fxr_vec3 *q = vert(pts, idx, count - 1);
    int64_t qx = (q->x - rx) >> sh, qy = (q->y - ry) >> sh, qz = (q->z - rz) >> sh;
    for (int i = 0; i < count; i++) {
        const fxr_vec3 *p = vert(pts, idx, i);
        int64_t px = (p->x - rx) >> sh, py = (p->y - ry) >> sh, pz = (p->z - rz) >> sh;
        /* edge q -> p: the notes' (y_i - y_{i+1})(z_i + z_{i+1}) with i = q */
        nx += (qy - py) * (qz + pz);
        ny += (qz - pz) * (qx + px);
        nz += (qx - px) * (qy + py);
        qx = px; qy = py; qz = pz;
    }
    return scale_out(n, nx, ny, nz);
}

static int32_t add_sat32(int32_t a, int32_t b)
{
    int64_t s = (int64_t)a + b;
    return s > INT32_MAX ? INT32_MAX : s < INT32_MIN ? INT32_MIN : (int32_t)s;
}

int fxr_normals_vertex(fxr_vec3q14 *out, const fxr_vec3 *pos, uint32_t nverts,
                       const fxr_index *tri, uint32_t ntris)
{
    FXR_CONFIG_REF();
    if (nverts > 0 && out == NULL)
        return -1;
    for (uint32_t i = 0; i < nverts; i++)
        out[i].x = out[i].y = out[i].z = 0;
    if (ntris > 0 && (tri == NULL || pos == NULL))
        return -1;
    /* Validate every index before touching pos: no out-of-bounds read. */
    for (uint32_t i = 0; i < 3 * (uint64_t)ntris; i++)
        if ((uint32_t)tri[i] >= nverts)
            return -1;
    /* out doubles as the accumulator: each face adds its unit normal
       (<= 2^14 per component), so a vertex may have up to 131071 faces
       before the saturating sum clips. */
    for (uint32_t t = 0; t < ntris; t++) {
        const fxr_index *f = &tri[3 * (uint64_t)t];
        fxr_vec3 fn;
        fxr_vec3q14 u;
        if (!fxr_normal_cross(&fn, &pos[f[0]], &pos[f[1]], &pos[f[2]]))
            continue;                              /* degenerate: no direction */
        fxr_vec3_normalize_q14(&u, &fn);
        for (int k = 0; k < 3; k++) {
            fxr_vec3q14 *o = &out[f[k]];
            o->x = add_sat32(o->x, u.x); o->y = add_sat32(o->y, u.y); o->z = add_sat32(o->z, u.z);
        }
    }
    uint32_t zero = 0;
    for (uint32_t i = 0; i < nverts; i++) {
        fxr_vec3 acc;
        acc.x = out[i].x; acc.y = out[i].y; acc.z = out[i].z;
        if (!fxr_vec3_normalize_q14(&out[i], &acc))
            zero++;
    }
    return zero > (uint32_t)INT32_MAX ? INT32_MAX : (int)zero;
}
