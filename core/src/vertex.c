/* Vertex stage: per-object matrices and lighting products, per-vertex
   transform + project + light (see vertex.h for the formats). */
#include "vertex.h"
#include "xmath.h"
#include "fxr/clip.h"

#define S FXR_SUBPIXEL_BITS

/* ---- per object ---------------------------------------------------- */

typedef struct { fxr_xf a[4][4]; } xmat;

/* o = a * b for Q16.16 matrices, in the software float (nothing rounded to
   Q16.16 in between) */
static void xmat_mul_q16(xmat *o, const fxr_mat4 *a, const fxr_mat4 *b)
{
    fxr_xf x, y;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            fxr_xf *s = &o->a[i][j];
            fxr_xf_set(s, 0, 0);
            for (int k = 0; k < 4; k++) {
                fxr_xf_set(&x, a->m[4 * i + k], -16);
                fxr_xf_set(&y, b->m[4 * k + j], -16);
                fxr_xf_madd(s, &x, &y);
            }
        }
}

/* row i of P * MV: the projection's Q16.16 rows, its depth row from the
   Q32.32 coefficients (z_c = za z_e + zb) */
static void proj_row(fxr_xf *out, const fxr_projection *p, int i, const xmat *MV)
{
    fxr_xf pe[4];
    for (int k = 0; k < 4; k++) {
        if (i == 2)
            fxr_xf_set(&pe[k], k == 2 ? p->za : k == 3 ? p->zb : 0, -32);
        else
            fxr_xf_set(&pe[k], p->m.m[4 * i + k], -16);
    }
    for (int j = 0; j < 4; j++) {
        fxr_xf_set(&out[j], 0, 0);
        for (int k = 0; k < 4; k++)
            fxr_xf_madd(&out[j], &pe[k], &MV->a[k][j]);
    }
}

/* One row (4 entries) into row-mantissa form: the largest entry in
   [2^29, 2^30). */
static void row_store(vtx_rows *r, int i, const fxr_xf *e)
{
    int32_t lg = -100000;
    for (int j = 0; j < 4; j++) {
        int32_t l = fxr_xf_log2(&e[j]);
        if (l > lg) lg = l;
    }
    int32_t f = lg == -100000 ? 0 : 29 - lg;
    r->f[i] = f;
    for (int j = 0; j < 4; j++)
        r->m[i][j] = (int32_t)fxr_xf_to_fixed(&e[j], f);
}

/* acc = row . (p, 1): the row's value times 2^(16 + f) */
static inline int64_t row_acc(const vtx_rows *r, int i, const fxr_vec3 *p)
{
    return fxr_sdot3_64(r->m[i][0], p->x, r->m[i][1], p->y, r->m[i][2], p->z)
         + (int64_t)((uint64_t)(int64_t)r->m[i][3] << 16);
}

/* The same for a compact position, fed in as the raw Q16.16 number p16
   (value p16 2^-16; the object's rows carry the 2^(pos_exp[j] + 16)), so its
   columns keep the full mantissa beside the translation: 32 x 16 products
   (two 16 x 16 on the M0). */
static inline int64_t row_acc16(const vtx_rows *r, int i, const int16_t *p)
{
    return fxr_smul32x16(r->m[i][0], p[0]) + fxr_smul32x16(r->m[i][1], p[1]) + fxr_smul32x16(r->m[i][2], p[2])
         + (int64_t)((uint64_t)(int64_t)r->m[i][3] << 16);
}

static inline int64_t vacc(const vtx_prep *P, const vtx_rows *r, int i, uint32_t v)
{
    const fxr_mesh *m = P->o->mesh;
    if (FXR_MESH_FORMS == 2 || (FXR_MESH_FORMS == 3 && P->compact))
        return row_acc16(r, i, &m->positions16[3 * (size_t)v]);
    return row_acc(r, i, &m->positions[v]);
}

/* acc * 2^-s rounded, saturated to int32 */
static int32_t acc_to32(int64_t acc, int32_t s)
{
    if (s >= 63)
        return 0;
    if (s <= 0) {
        if (s < -31 || acc > ((int64_t)INT32_MAX >> -s) || acc < ((int64_t)INT32_MIN >> -s))
            return acc > 0 ? INT32_MAX : acc < 0 ? INT32_MIN : 0;
        return (int32_t)(uint32_t)((uint64_t)acc << -s);
    }
    /* round half up without overflowing near INT64_MAX */
    return fxr_sat64(((acc >> (s - 1)) + 1) >> 1);
}

static int32_t bitlen32(uint32_t v) { return v ? 32 - fxr_clz32(v) : 0; }

/* squared lengths of the rows of a 3x3 */
static void row_norms(fxr_xf (*N)[4], fxr_xf *n2)
{
    for (int i = 0; i < 3; i++) {
        fxr_xf_mul(&n2[i], &N[i][0], &N[i][0]);
        fxr_xf_madd(&n2[i], &N[i][1], &N[i][1]);
        fxr_xf_madd(&n2[i], &N[i][2], &N[i][2]);
    }
}




/* Rows orthogonal and of equal lengths (a rotation times a uniform scale),
   to 2^-15 relative in |row|^2 and in the dot products: the Q16.16
   rounding of a rotation (a look-at view times a spun model leaves up to
   ~2^-15.5), so a unit normal comes out unit to ~2^-15, the Q1.14 rounding
   of the renormalised one. */
static int rows_similar(fxr_xf (*N)[4], const fxr_xf *n2)
{
    int sim = n2[0].m != 0;
    const int64_t one = (int64_t)1 << 30, tol = (int64_t)1 << 15;
    fxr_xf t, r;
    for (int a = 0; a < 3 && sim; a++) {
        if (a > 0) {
            fxr_xf_div(&r, &n2[a], &n2[0]);
            int64_t l = fxr_xf_to_fixed(&r, 30);
            sim = l > one - tol && l < one + tol;
        }
        int b = (a + 1) % 3;
        fxr_xf_mul(&t, &N[a][0], &N[b][0]);
        fxr_xf_madd(&t, &N[a][1], &N[b][1]);
        fxr_xf_madd(&t, &N[a][2], &N[b][2]);
        fxr_xf_div(&r, &t, &n2[0]);
        int64_t dr = fxr_xf_to_fixed(&r, 30);
        sim = sim && dr > -tol && dr < tol;
    }
    return sim;
}

void fxr_vtx_prepare(vtx_prep *P, const fxr_scene *s, const fxr_object *o, int fmt)
{
    FXR_CONFIG_REF();
    /* one 4x4 product at a time on the stack (the M0 build runs in a few
       KB): MV, then the rows of P * MV as they are needed */
    xmat MV;
    xmat_mul_q16(&MV, &s->view, &o->model);
    /* compact only when the build takes compact meshes (FXR_MESH_FORMS:
       check_scene refuses them otherwise) */
    P->compact = (uint8_t)((FXR_MESH_FORMS & 2) && o->mesh->positions == NULL);
    const xmat *MP = &MV;             /* the matrix positions go through */
#if FXR_MESH_FORMS & 2
    xmat MVc;
    if (P->compact) {
        /* p = offset + diag(2^e) p16 with p16 fed in as raw Q16.16
           (value p16 2^-16): MV T(offset) S(2^(e + 16)) */
        const fxr_mesh *m = o->mesh;
        fxr_xf off[3];
        fxr_xf_set(&off[0], m->pos_offset.x, -16);
        fxr_xf_set(&off[1], m->pos_offset.y, -16);
        fxr_xf_set(&off[2], m->pos_offset.z, -16);
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 3; j++) {
                MVc.a[i][j].m = MV.a[i][j].m;
                MVc.a[i][j].e = MV.a[i][j].m ? MV.a[i][j].e + m->pos_exp[j] + 16 : 0;
            }
            MVc.a[i][3].m = MV.a[i][3].m; MVc.a[i][3].e = MV.a[i][3].e;
            for (int k = 0; k < 3; k++)
                fxr_xf_madd(&MVc.a[i][3], &MV.a[i][k], &off[k]);
        }
        MP = &MVc;
    }
#endif

    P->o = o;
    P->fmt = (uint8_t)fmt;
    for (int i = 0; i < 3 && FXR_VTX_EYE_USED; i++)
        row_store(&P->eye, i, MP->a[i]);

    /* viewport folded in: X = Kx (x + w), Y = Ky (w - y), Z = Kz (z + w) */
    int32_t kx = s->width * (FXR_SUBPIXEL_ONE / 2), ky = s->height * (FXR_SUBPIXEL_ONE / 2);
    fxr_xf K[3], t, w[4], r[4], e[4];
    fxr_xf_set(&K[0], kx, 0);
    fxr_xf_set(&K[1], ky, 0);
    fxr_xf_set(&K[2], 65535, 13);
    proj_row(w, &s->proj, 3, MP);
#if FXR_ENABLE_CLIP
    row_store(&P->clip, 3, w);
#endif
    row_store(&P->win, 3, w);
    for (int i = 0; i < 3; i++) {
        proj_row(r, &s->proj, i, MP);
#if FXR_ENABLE_CLIP
        row_store(&P->clip, i, r);
#endif
        for (int j = 0; j < 4; j++) {
            t.m = i == 1 ? -r[j].m : r[j].m;           /* y is flipped: w - y */
            t.e = r[j].e;
            fxr_xf_add(&t, &w[j], &t);
            fxr_xf_mul(&e[j], &K[i], &t);
        }
        row_store(&P->win, i, e);
    }

    /* |window| bounds of projectable vertices -> shifts (vertex.h) */
    int32_t lx = bitlen32((uint32_t)((FXR_GUARD_BAND + 1) * kx)) + 1;
    int32_t ly = bitlen32((uint32_t)((FXR_GUARD_BAND + 1) * ky)) + 1;
    int32_t lz = 31;
    P->cx = lx + P->win.f[0] - P->win.f[3];
    P->cy = ly + P->win.f[1] - P->win.f[3];
    P->cz = lz + P->win.f[2] - P->win.f[3];
    P->shx = 61 - lx;
    P->shy = 61 - ly;
    P->shz = 61 - lz;
    P->gxlo = (1 - FXR_GUARD_BAND) * kx;
    P->gxhi = (1 + FXR_GUARD_BAND) * kx;
    P->gylo = (1 - FXR_GUARD_BAND) * ky;
    P->gyhi = (1 + FXR_GUARD_BAND) * ky;
    P->wsub = 2 * kx;
    P->hsub = 2 * ky;

    /* normal matrix.  A rotation times a uniform scale (the rows of MV's
       3x3 orthogonal, of equal lengths): that 3x3 over its row length,
       which keeps unit normals unit (to 2^-15), so no per-vertex
       renormalisation is needed.  Otherwise the cofactor matrix (det *
       MV^-T: it transforms normals like the inverse transpose, the sign of
       det restored), scaled so its largest row has unit length. */
    fxr_xf n2[3];
    fxr_xf (*N)[4] = MV.a;            /* the rows to scale: MV's 3x3 or its cofactors */
    row_norms(N, n2);
    int sim = rows_similar(N, n2);
    int neg = 0;
#if !FXR_SIMILARITY_ONLY
    fxr_xf C[3][4];
    if (!sim) {
        N = C;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
                fxr_xf_mul(&N[i][j], &MV.a[i2][j1], &MV.a[i1][j2]);
                fxr_xf_neg(&N[i][j]);
                fxr_xf_madd(&N[i][j], &MV.a[i1][j1], &MV.a[i2][j2]);
            }
        fxr_xf det;
        fxr_xf_mul(&det, &MV.a[0][0], &N[0][0]);
        fxr_xf_madd(&det, &MV.a[0][1], &N[0][1]);
        fxr_xf_madd(&det, &MV.a[0][2], &N[0][2]);
        neg = det.m < 0;
        row_norms(N, n2);
    }
#endif
    int big = 0;
    for (int i = 1; i < 3; i++)
        if (fxr_xf_log2(&n2[i]) > fxr_xf_log2(&n2[big]) ||
            (fxr_xf_log2(&n2[i]) == fxr_xf_log2(&n2[big]) && (n2[i].m > n2[big].m)))
            big = i;
    /* 1 / |row| by the software float: |row| = sqrt(n2) with n2 = m 2^e;
       sqrt through fxr_isqrt64 of the mantissa at an even exponent */
    fxr_xf inv;
    fxr_xf_set(&inv, 0, 0);
    if (n2[big].m > 0) {
        int64_t m = n2[big].m;
        int32_t ex = n2[big].e;
        if (ex & 1) { m >>= 1; ex++; }
        uint32_t r = fxr_isqrt64((uint64_t)m);   /* sqrt(m 2^ex) = r 2^(ex/2) */
        fxr_xf one_x, rx;
        fxr_xf_set(&one_x, 1, 0);
        fxr_xf_set(&rx, r, ex / 2);
        fxr_xf_div(&inv, &one_x, &rx);
    }
    if (neg)
        fxr_xf_neg(&inv);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            fxr_xf_mul(&t, &N[i][j], &inv);
            int64_t v = fxr_xf_to_fixed(&t, 16);
            P->nm[i][j] = (int32_t)(v > 65536 ? 65536 : v < -65536 ? -65536 : v);
        }
    P->renorm = (uint8_t)!sim;

    fxr_shade_prepare(&P->sp, s->lighting, o->material);
    P->shading = o->shading;
    P->vcol = (uint8_t)(FXR_ENABLE_VERTEX_COLORS && o->colors == FXR_COLORS_VERTEX);
    P->need_eye = (uint8_t)(P->sp.need_pos || o->shading == FXR_SHADING_PHONG);
    P->rec_bytes = fxr_vtx_rec_bytes(o);
    P->uv_off = 0;
#if FXR_ENABLE_TEXTURES
    if (o->texture)
        P->uv_off = o->shading == FXR_SHADING_PHONG ? (uint32_t)offsetof(vrec_pptex, uv) : (uint32_t)offsetof(vrec_tex, uv);
#endif
}

/* ---- per vertex ----------------------------------------------------- */

/* acc * 2^-s (floor) into int32; false when it does not fit */
static inline int fit31(int64_t acc, int32_t s, int32_t *out)
{
    int64_t v;
    if (s >= 0) {
        v = s >= 63 ? (acc < 0 ? -1 : 0) : acc >> s;
    } else {
        if (s < -31 || acc >= ((int64_t)1 << (31 + s)) || acc < -((int64_t)1 << (31 + s)))
            return 0;
        v = (int64_t)((uint64_t)acc << -s);
    }
    if (v > INT32_MAX || v < INT32_MIN)
        return 0;
    *out = (int32_t)v;
    return 1;
}

#if FXR_ENABLE_CLIP
void fxr_vtx_clip(const vtx_prep *P, uint32_t v, fxr_vec4 *clip)
{
    clip->x = acc_to32(vacc(P, &P->clip, 0, v), P->clip.f[0]);
    clip->y = acc_to32(vacc(P, &P->clip, 1, v), P->clip.f[1]);
    clip->z = acc_to32(vacc(P, &P->clip, 2, v), P->clip.f[2]);
    clip->w = acc_to32(vacc(P, &P->clip, 3, v), P->clip.f[3]);
}
#endif

void fxr_vtx_eye(const vtx_prep *P, uint32_t v, fxr_vec3 *eye)
{
    eye->x = acc_to32(vacc(P, &P->eye, 0, v), P->eye.f[0]);
    eye->y = acc_to32(vacc(P, &P->eye, 1, v), P->eye.f[1]);
    eye->z = acc_to32(vacc(P, &P->eye, 2, v), P->eye.f[2]);
}

/* The window position of vertex v; `compact` a constant in each caller, so
   the full and the compact form each get their own straight-line code. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline void position(const vtx_prep *P, uint32_t v, vrec *r, int compact)
{
    const fxr_mesh *m = P->o->mesh;
    const fxr_vec3 *p = compact ? NULL : &m->positions[v];
    const int16_t *p16 = compact ? &m->positions16[3 * (size_t)v] : NULL;
#define ACC(i) (compact ? row_acc16(&P->win, i, p16) : row_acc(&P->win, i, p))

    int64_t aw = ACC(3);
    r->w = acc_to32(aw, P->win.f[3]);
    if (aw > 0) {
        int32_t ew = 33 - fxr_clz64((uint64_t)aw);          /* wm = aw 2^-ew in [2^30, 2^31) */
        uint32_t wm = (uint32_t)(ew >= 0 ? (uint64_t)aw >> ew : (uint64_t)aw << -ew);
        uint32_t rw = fxr_recip31(wm);                     /* ~2^61 / wm */
        if (rw > (uint32_t)INT32_MAX)
            rw = (uint32_t)INT32_MAX;
        int32_t xq, yq, zq;
        if (fit31(ACC(0), ew + P->cx, &xq) && fit31(ACC(1), ew + P->cy, &yq) &&
            fit31(ACC(2), ew + P->cz, &zq)) {
            int64_t x = (fxr_smul64(xq, (int32_t)rw) + ((int64_t)1 << (P->shx - 1))) >> P->shx;
            int64_t y = (fxr_smul64(yq, (int32_t)rw) + ((int64_t)1 << (P->shy - 1))) >> P->shy;
            int64_t z = (fxr_smul64(zq, (int32_t)rw) + ((int64_t)1 << (P->shz - 1))) >> P->shz;
            if (x >= P->gxlo && x <= P->gxhi && y >= P->gylo && y <= P->gyhi && z >= 0 && z <= FXR_Z14_FAR) {
                r->x = (int32_t)x;
                r->y = (int32_t)y;
                r->zf = (uint32_t)z;
                return;
            }
        }
    }
#if FXR_ENABLE_CLIP
    /* not projectable: the exact outcode from the clip coordinates */
    fxr_vec4 c;
    fxr_vtx_clip(P, v, &c);
    r->x = (int32_t)fxr_clip_outcode(&c);
#else
    r->x = 0;        /* no clipper: fxr_render refuses a triangle with this vertex */
#endif
    r->y = 0;
    r->zf = VF_NOPROJ;
#undef ACC
}

void fxr_vtx_position(const vtx_prep *P, uint32_t v, vrec *r)
{
#if FXR_MESH_FORMS == 3
    if (P->compact)
        position(P, v, r, 1);
    else
        position(P, v, r, 0);
#else
    (void)vacc;
    position(P, v, r, FXR_MESH_FORMS == 2);
#endif
}


void fxr_vtx_normal(const vtx_prep *P, const fxr_vec3q14 *n, fxr_vec3q14 *out)
{
    /* Q1.16 x Q1.14 = Q2.30 per term; the sums are taken mod 2^32 (for a
       unit normal and unit rows they are within +-2^30 by Cauchy-Schwarz;
       for anything else the result is garbage but defined) */
    int32_t v[3];
    for (int k = 0; k < 3; k++) {
        uint32_t a = (uint32_t)P->nm[k][0] * (uint32_t)n->x + (uint32_t)P->nm[k][1] * (uint32_t)n->y
                   + (uint32_t)P->nm[k][2] * (uint32_t)n->z;
        v[k] = (int32_t)(a + (1u << 15)) >> 16;            /* Q1.14, rounded */
    }
    if (!FXR_SIMILARITY_ONLY && P->renorm) {
        fxr_vec3 t;
        t.x = v[0]; t.y = v[1]; t.z = v[2];
        fxr_vec3_normalize_q14(out, &t);
        return;
    }
    out->x = v[0]; out->y = v[1]; out->z = v[2];
}

static inline fxr_q14 c8_to_q14(uint8_t c) { return (fxr_q14)(((uint32_t)c * 16448u + 128u) >> 8); }

void fxr_vtx_light(const vtx_prep *P, uint32_t i, vrec *r)
{
    const fxr_mesh *m = P->o->mesh;
    fxr_vec3q14 n, n0;
    fxr_vec3 e;
    fxr_rgb14 kad, col;
    fxr_mesh_normal(m, i, &n0);
    fxr_vtx_normal(P, &n0, &n);
    if (FXR_VTX_EYE_USED && P->need_eye)
        fxr_vtx_eye(P, i, &e);
    else
        e.x = e.y = e.z = 0;
    const fxr_rgb14 *kp = NULL;
#if FXR_ENABLE_VERTEX_COLORS
    if (P->vcol) {
        const uint8_t *vc = &m->colors[3 * (size_t)i];
        kad.r = c8_to_q14(vc[0]); kad.g = c8_to_q14(vc[1]); kad.b = c8_to_q14(vc[2]);
        kp = &kad;
    }
#else
    (void)kad;
#endif
    if (P->shading == FXR_SHADING_PHONG) {
        vrec_pp *q = (vrec_pp *)(void *)r;
        q->n[0] = (int16_t)n.x; q->n[1] = (int16_t)n.y; q->n[2] = (int16_t)n.z;
        q->p[0] = e.x; q->p[1] = e.y; q->p[2] = e.z;
        if (kp) {
            r->c[0] = (uint16_t)kp->r; r->c[1] = (uint16_t)kp->g; r->c[2] = (uint16_t)kp->b;
        }
    } else {
        fxr_shade_eval(&P->sp, &e, &n, kp, &col);
        if (!FXR_ENABLE_LINES || P->o->mode == FXR_MODE_FILL) {   /* lines compiled out: fill only (fxr_render) */
            fxr_span_from_c14(P->fmt, col.r, col.g, col.b, r->c);
        } else {
            r->c[0] = (uint16_t)col.r; r->c[1] = (uint16_t)col.g; r->c[2] = (uint16_t)col.b;   /* lines, points: Q1.14 */
        }
    }
    r->zf |= VF_LIT;
}
