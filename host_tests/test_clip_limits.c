/* Range limits and hostile input: every clipper at the edges of its input
   range (UBSan reports any signed overflow), and Weiler-Atherton fed
   self-intersecting polygons (must return, never read or write out of
   bounds; the result is unspecified for such input). */
#include "check.h"
#include "test_clip_ref.h"

static fxr_q16 extreme(uint64_t *st)
{
    /* mostly the limits themselves and their neighbours */
    switch (fxr_rand_u64(st) % 5) {
    case 0: return FXR_CLIP2D_LIMIT;
    case 1: return -FXR_CLIP2D_LIMIT;
    case 2: return FXR_CLIP2D_LIMIT - (fxr_q16)(fxr_rand_u64(st) % 3);
    case 3: return 0;
    default: return (fxr_q16)((int64_t)(fxr_rand_u64(st) % (2 * (uint64_t)FXR_CLIP2D_LIMIT + 1)) - FXR_CLIP2D_LIMIT);
    }
}

FXR_TEST(clip_limits_2d)
{
    uint64_t st = 0x11a11;
    long ok = 0;
    for (int i = 0; i < 20000; i++) {
        fxr_pt2 poly[8], a, b, out[64], scr[64];
        int n = 3 + i % 5;
        for (int k = 0; k < n; k++) { poly[k].x = extreme(&st); poly[k].y = extreme(&st); }
        a.x = extreme(&st); a.y = extreme(&st); b.x = extreme(&st); b.y = extreme(&st);
        fxr_rect r = { -FXR_CLIP2D_LIMIT, -FXR_CLIP2D_LIMIT / 3, FXR_CLIP2D_LIMIT / 2, FXR_CLIP2D_LIMIT };
        fxr_pt2 p = a, q = b;
        int rc = fxr_clip_cohen_sutherland(&r, &p, &q, NULL);
        FXR_CHECK("CS at the limits", rc == 0 || rc == 1);
        if (rc == 1) FXR_CHECK("CS at the limits: inside", fxr_cs_outcode(&r, p.x, p.y) == 0 && fxr_cs_outcode(&r, q.x, q.y) == 0);
        rc = fxr_clip_cyrus_beck(poly, n, &a, &b, NULL);
        FXR_CHECK("CB at the limits", rc == 0 || rc == 1 || rc == FXR_CLIP_EBADINPUT);
        rc = fxr_clip_sutherland_hodgman(out, scr, 64, poly, n, poly, n);
        FXR_CHECK("SH at the limits", rc >= 0 || rc == FXR_CLIP_EBADINPUT);
        static fxr_wa_work wa;
        int len[16];
        rc = fxr_clip_weiler_atherton(&wa, poly, n, poly + 1, n - 1, out, 64, len, 16);
        FXR_CHECK("WA at the limits", rc >= FXR_CLIP_ETOPOLOGY);
        if (rc >= 0) ok++;
        fxr_region rg;
        if (fxr_region_init(&rg, poly, n)) {
            int k = fxr_region_classify(&rg, &a, 1);
            FXR_CHECK("region at the limits", k >= 0);
        }
    }
    fxr_pt2 over = { FXR_CLIP2D_LIMIT + 1, 0 }, zero = { 0, 0 };
    fxr_rect r = { 0, 0, 1, 1 };
    FXR_CHECK_EQ_INT("CS beyond the limit", fxr_clip_cohen_sutherland(&r, &over, &zero, NULL), FXR_CLIP_EBADINPUT);
    printf("  clip_limits_2d: 20000 extreme cases, %ld Weiler-Atherton results\n", ok);
}

FXR_TEST(clip_limits_homog)
{
    uint64_t st = 0x70b;
    const int32_t ext[6] = { INT32_MIN, INT32_MAX, 0, 1, -1, INT32_MIN + 1 };
    for (int i = 0; i < 50000; i++) {
        fxr_clip_vert v[3], out[FXR_CLIP_MAX_VERTS];
        for (int k = 0; k < 3; k++) {
            int32_t *c = &v[k].pos.x;
            for (int j = 0; j < 4; j++)
                c[j] = (i & 1) ? ext[fxr_rand_u64(&st) % 6] : (int32_t)(uint32_t)fxr_rand_u64(&st);
            for (int j = 0; j < FXR_CLIP_MAX_ATTR; j++) v[k].attr[j] = ext[fxr_rand_u64(&st) % 6];
        }
        int n = fxr_clip_triangle(out, &v[0], &v[1], &v[2], FXR_CLIP_MAX_ATTR, FXR_CLIP_ALL_PLANES);
        FXR_CHECK("triangle at the limits", n >= 0 && n <= FXR_CLIP_MAX_VERTS);
        for (int k = 0; k < n; k++) {
            FXR_CHECK("limits: w >= W_MIN", out[k].pos.w >= FXR_CLIP_W_MIN);
            FXR_CHECK("limits: inside", fxr_clip_outcode_guard(&out[k].pos) == 0);
        }
        if (fxr_clip_line_homog(&v[0], &v[1], FXR_CLIP_MAX_ATTR)) {
            FXR_CHECK("line at the limits: a", fxr_clip_outcode_guard(&v[0].pos) == 0);
            FXR_CHECK("line at the limits: b", fxr_clip_outcode_guard(&v[1].pos) == 0);
        }
    }
}

FXR_TEST(clip_wa_self_intersecting_input)
{
    /* Not supported (documented), but must stay in bounds and return. */
    uint64_t st = 0xbad;
    static fxr_wa_work wa;
    long topo = 0, okc = 0;
    for (int i = 0; i < 5000; i++) {
        fxr_pt2 a[12], b[12], out[256];
        int len[32];
        int na = 3 + i % 10, nb = 3 + (i / 10) % 10;
        for (int k = 0; k < na; k++) { a[k].x = Q(fxr_rand_range(&st, -5, 5)); a[k].y = Q(fxr_rand_range(&st, -5, 5)); }
        for (int k = 0; k < nb; k++) { b[k].x = Q(floor(fxr_rand_range(&st, -5, 5))); b[k].y = Q(floor(fxr_rand_range(&st, -5, 5))); }
        int rc = fxr_clip_weiler_atherton(&wa, a, na, b, nb, out, 256, len, 32);
        FXR_CHECK("self-intersecting: a defined return", rc >= FXR_CLIP_ECAPACITY || rc == FXR_CLIP_ETOPOLOGY || rc == FXR_CLIP_EBADINPUT);
        if (rc == FXR_CLIP_ETOPOLOGY) topo++;
        if (rc >= 0) okc++;
    }
    printf("  clip_wa_self_intersecting_input: 5000 pairs, %ld returned pieces, %ld ETOPOLOGY\n", okc, topo);
}
