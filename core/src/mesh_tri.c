/* Polygon triangulation: fan for strictly convex polygons, ear clipping for
 * the others (concave, or with collinear corners) (method and guarantees in fxr/mesh.h).
 *
 * Number formats: positions Q16.16; inside a polygon, coordinates relative
 * to its first vertex, arithmetic-shifted right by `sh` so that every
 * |coordinate| < 2^24.  Then a difference is < 2^25, a 2D cross product
 * < 2^51 and a Newell component over at most 4096 edges < 2^63: exact in
 * int64.
 */
#include "fxr/mesh.h"

#define FXR_INDEX_MAX ((uint32_t)(fxr_index)~(fxr_index)0)

uint32_t fxr_mesh_count_triangles(const uint32_t *face_start, uint32_t nfaces)
{
    uint64_t t = 0;
    uint32_t f;
    if (face_start == NULL)
        return nfaces == 0 ? 0u : UINT32_MAX;
    for (f = 0; f < nfaces; f++) {
        uint32_t n;
        if (face_start[f + 1] < face_start[f])
            return UINT32_MAX;
        n = face_start[f + 1] - face_start[f];
        if (n < 3)
            return UINT32_MAX;
        t += n - 2u;
        if (t >= UINT32_MAX)
            return UINT32_MAX;
    }
    return (uint32_t)t;
}

static int64_t rel(const fxr_vec3 *p, const fxr_vec3 *o, int axis, int sh)
{
    int64_t d = axis == 0 ? (int64_t)p->x - o->x : axis == 1 ? (int64_t)p->y - o->y : (int64_t)p->z - o->z;
    return d >> sh;   /* arithmetic shift (checked by host_tests/test_fixed.c) */
}

/* (b - a) x (c - b) in 2D: > 0 for a left (counter-clockwise) turn. */
static int64_t turn(const int32_t *u, const int32_t *v, int32_t a, int32_t b, int32_t c)
{
    return ((int64_t)u[b] - u[a]) * ((int64_t)v[c] - v[b]) - ((int64_t)v[b] - v[a]) * ((int64_t)u[c] - u[b]);
}

/* Point r inside or on triangle (a, b, c) of orientation sgn. */
static bool in_tri(const int32_t *u, const int32_t *v, int32_t a, int32_t b, int32_t c, int32_t r, int sgn)
{
    int64_t s0 = turn(u, v, a, b, r) * sgn;
    int64_t s1 = turn(u, v, b, c, r) * sgn;
    int64_t s2 = turn(u, v, c, a, r) * sgn;
    return s0 >= 0 && s1 >= 0 && s2 >= 0;
}

static void emit(fxr_index *out, uint32_t *nt, uint32_t a, uint32_t b, uint32_t c)
{
    out[3u * *nt] = (fxr_index)a;
    out[3u * *nt + 1u] = (fxr_index)b;
    out[3u * *nt + 2u] = (fxr_index)c;
    (*nt)++;
}

/* Ear clipping of polygon idx[0..n) (n >= 4) with projected coordinates
   u, v of orientation sgn (+1 counter-clockwise, -1 clockwise). */
static void ear_clip(const uint32_t *idx, uint32_t n, const int32_t *u, const int32_t *v,
                     int32_t *prev, int32_t *next, int sgn, fxr_index *out, uint32_t *nt)
{
    uint32_t m = n, k;
    int32_t cur = 0;
    for (k = 0; k < n; k++) {
        prev[k] = (int32_t)((k + n - 1u) % n);
        next[k] = (int32_t)((k + 1u) % n);
    }
    while (m > 3u) {
        int32_t i = cur, cut = -1, convex = -1;
        uint32_t tries;
        for (tries = 0; tries < m && cut < 0; tries++, i = next[i]) {
            int32_t p = prev[i], q = next[i], r;
            bool ear = true;
            if (turn(u, v, p, i, q) * sgn <= 0)
                continue;
            if (convex < 0)
                convex = i;
            for (r = next[q]; r != p; r = next[r]) {
                /* a vertex at the same place as a corner (a polygon that
                   touches itself there) does not block the ear */
                if ((u[r] == u[p] && v[r] == v[p]) || (u[r] == u[i] && v[r] == v[i]) ||
                    (u[r] == u[q] && v[r] == v[q]))
                    continue;
                if (in_tri(u, v, p, i, q, r, sgn)) {
                    ear = false;
                    break;
                }
            }
            if (ear)
                cut = i;
        }
        if (cut < 0)
            cut = convex >= 0 ? convex : cur;   /* no ear: keep going, n - 2 cuts in all */
        emit(out, nt, idx[prev[cut]], idx[cut], idx[next[cut]]);
        next[prev[cut]] = next[cut];
        prev[next[cut]] = prev[cut];
        cur = next[cut];
        m--;
    }
    emit(out, nt, idx[prev[cur]], idx[cur], idx[next[cur]]);
}

int fxr_mesh_triangulate(const fxr_vec3 *pos, uint32_t nverts,
                         const uint32_t *face_start, const uint32_t *face_idx, uint32_t nfaces,
                         fxr_index *tri_idx, uint32_t max_tris, uint32_t *ntris,
                         int32_t *scratch, uint32_t scratch_words)
{
    uint32_t f, nt = 0;
    if (ntris == NULL)
        return FXR_ERR_ARG;
    *ntris = 0;
    if (nfaces == 0)
        return FXR_OK;
    if (pos == NULL || face_start == NULL || face_idx == NULL || tri_idx == NULL)
        return FXR_ERR_ARG;
    for (f = 0; f < nfaces; f++) {
        const uint32_t *idx = face_idx + face_start[f];
        uint32_t n, k;
        const fxr_vec3 *o;
        int64_t ext = 0, nx = 0, ny = 0, nz = 0, an[3];
        int sh = 0, drop, sgn;
        int32_t *u, *v;
        bool convex = true;

        if (face_start[f + 1] < face_start[f])
            return FXR_ERR_ARG;
        n = face_start[f + 1] - face_start[f];
        if (n < 3 || n > FXR_MESH_MAX_POLY)
            return FXR_ERR_ARG;
        for (k = 0; k < n; k++)
            if (idx[k] >= nverts || idx[k] > FXR_INDEX_MAX)
                return FXR_ERR_ARG;
        if (n - 2u > max_tris - nt)
            return FXR_ERR_SCRATCH;
        if (n == 3) {
            emit(tri_idx, &nt, idx[0], idx[1], idx[2]);
            continue;
        }
        if (scratch == NULL || scratch_words < fxr_mesh_scratch_words(n))
            return FXR_ERR_SCRATCH;

        /* shift so the polygon's extent (relative to v0) fits 2^24 */
        o = &pos[idx[0]];
        for (k = 1; k < n; k++) {
            int a;
            for (a = 0; a < 3; a++) {
                int64_t d = rel(&pos[idx[k]], o, a, 0);
                if (d < 0)
                    d = -d;
                if (d > ext)
                    ext = d;
            }
        }
        while ((ext >> sh) >= (1 << 24))
            sh++;
        /* Newell normal (x2 area vector) from the shifted coordinates */
        for (k = 0; k < n; k++) {
            const fxr_vec3 *pi = &pos[idx[k]], *pj = &pos[idx[(k + 1u) % n]];
            int64_t xi = rel(pi, o, 0, sh), yi = rel(pi, o, 1, sh), zi = rel(pi, o, 2, sh);
            int64_t xj = rel(pj, o, 0, sh), yj = rel(pj, o, 1, sh), zj = rel(pj, o, 2, sh);
            nx += (yi - yj) * (zi + zj);
            ny += (zi - zj) * (xi + xj);
            nz += (xi - xj) * (yi + yj);
        }
        an[0] = nx < 0 ? -nx : nx;
        an[1] = ny < 0 ? -ny : ny;
        an[2] = nz < 0 ? -nz : nz;
        drop = an[2] >= an[0] && an[2] >= an[1] ? 2 : an[0] >= an[1] ? 0 : 1;
        sgn = drop == 2 ? (nz > 0) - (nz < 0) : drop == 0 ? (nx > 0) - (nx < 0) : (ny > 0) - (ny < 0);
        if (sgn == 0)
            goto fan;   /* zero area: every split is as good; keep the fan */
        /* project dropping the dominant axis, (u, v) in cyclic order so
           the 2D orientation has the sign of that normal component */
        u = scratch;
        v = scratch + n;
        for (k = 0; k < n; k++) {
            const fxr_vec3 *p = &pos[idx[k]];
            int ua = (drop + 1) % 3, va = (drop + 2) % 3;
            u[k] = (int32_t)rel(p, o, ua, sh);
            v[k] = (int32_t)rel(p, o, va, sh);
        }
        /* strictly convex only: a fan over a collinear corner would cut a
           zero-area triangle (its outline edges lost in line mode, the
           corner's colour and normal in every mode); ear clipping cuts
           only strict corners */
        for (k = 0; k < n && convex; k++) {
            int32_t a = (int32_t)((k + n - 1u) % n), c = (int32_t)((k + 1u) % n);
            if (turn(u, v, a, (int32_t)k, c) * sgn <= 0)
                convex = false;
        }
        if (!convex) {
            ear_clip(idx, n, u, v, scratch + 2u * n, scratch + 3u * n, sgn, tri_idx, &nt);
            continue;
        }
    fan:
        emit(tri_idx, &nt, idx[0], idx[1], idx[2]);
        for (k = 1; k + 2u <= n - 1u; k++)
            emit(tri_idx, &nt, idx[k + 1u], idx[k + 2u], idx[0]);
    }
    *ntris = nt;
    return FXR_OK;
}
