/* The PLY test set (host_tests/data/ply): every file loads, or fails with
 * the expected error, and matches its SOURCES.md entry (vertex and face
 * counts, face-size histogram, normals/colours present).  Plus content
 * checks on particular files and the bunny's bounding box.
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "fxr/ply.h"
#include "fxr/mesh.h"
#include "scene.h"

/* These inputs were written for the default header limits (FXR_PLY_MAX_ELEMENTS
   16, FXR_PLY_MAX_PROPERTIES 64): a build with fewer refuses most of them with
   FXR_PLY_E_HEADER_LIMIT (which ply_header_limits checks at every limit), so
   such a test is skipped there, and says so. */
#define NEED_DEFAULT_LIMITS()                                                                              \
    do {                                                                                                   \
        if (FXR_PLY_MAX_ELEMENTS < 16 || FXR_PLY_MAX_PROPERTIES < 64)                                      \
            FXR_SKIP("inputs written for FXR_PLY_MAX_ELEMENTS >= 16, FXR_PLY_MAX_PROPERTIES >= 64");      \
    } while (0)

/* Malformed files and the error each must give (class = code; line for
   header/ASCII errors). */
static const struct { const char *file; int code; uint32_t line; } expected_errors[] = {
    { "assimp__invalid_crash-30d6d0f7.ply", FXR_PLY_E_HEADER_SYNTAX, 7 },  /* NUL bytes in line 7 "property " */
    { "assimp__invalid_empty.ply", FXR_PLY_E_MAGIC, 1 },
    { "plyrs__single_elements_err_ascii.ply", FXR_PLY_E_BODY_TRUNC, 9 },  /* 2 points declared, 1 given */
};

static uint8_t *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    uint8_t *b;
    long n;
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return b;
}

typedef struct {
    char name[128];
    long nverts, nfaces;      /* -1: "-" */
    long sizes[16];           /* face-size histogram, sizes 0..15 */
    int malformed;
    int normals, rgb;
} entry;

/* Parses host_tests/data/ply/SOURCES.md into entries. */
static int read_sources(entry *e, int max)
{
    char path[512];
    size_t len;
    char *txt, *p;
    int n = 0;
    snprintf(path, sizeof path, "%s/ply/SOURCES.md", fxr_test_data_dir());
    txt = (char *)slurp(path, &len);
    if (!txt)
        return -1;
    txt[len] = '\0';
    for (p = strstr(txt, "\n### "); p && n < max; p = strstr(p + 1, "\n### ")) {
        char *end = strstr(p + 1, "\n### "), *q, *vsec;
        entry *x = &e[n];
        memset(x, 0, sizeof *x);
        sscanf(p + 5, "%127s", x->name);
        if (end)
            *end = '\0';
        q = strstr(p, "- vertices: ");
        x->nverts = q && q[12] != '-' ? atol(q + 12) : -1;
        q = strstr(p, "; faces: ");
        x->nfaces = q && q[9] != '-' ? atol(q + 9) : -1;
        q = strstr(p, "face sizes: ");
        if (q) {
            q += 12;
            while (*q >= '0' && *q <= '9') {
                long s = strtol(q, &q, 10), c;
                if (*q != ':')
                    break;
                c = strtol(q + 1, &q, 10);
                if (s >= 0 && s < 16)
                    x->sizes[s] = c;
                if (*q == ',')
                    q++;
                while (*q == ' ')
                    q++;
            }
        }
        x->malformed = strstr(p, "malformed on purpose: YES") != NULL;
        vsec = strstr(p, "vertex[");
        if (vsec) {
            char *fsec = strstr(vsec, "; face[");
            char save = 0;
            if (fsec) {
                save = *fsec;
                *fsec = '\0';
            }
            x->normals = strstr(vsec, " nx:") != NULL;
            x->rgb = strstr(vsec, " red:") != NULL;
            if (fsec)
                *fsec = save;
        }
        if (end)
            *end = '\n';
        n++;
    }
    free(txt);
    return n;
}

FXR_TEST(ply_file_set)
{
    NEED_DEFAULT_LIMITS();
    static entry ents[64];
    int n = read_sources(ents, 64), i, files = 0;
    char path[512];
    DIR *d;
    struct dirent *de;

    FXR_CHECK_GE("SOURCES.md entries", n, 18);
    /* every .ply in the folder has an entry */
    snprintf(path, sizeof path, "%s/ply", fxr_test_data_dir());
    d = opendir(path);
    FXR_CHECK("opendir data/ply", d != NULL);
    while (d && (de = readdir(d)) != NULL) {
        size_t l = strlen(de->d_name);
        int found = 0;
        if (l < 4 || strcmp(de->d_name + l - 4, ".ply") != 0)
            continue;
        files++;
        for (i = 0; i < n; i++)
            found |= strcmp(ents[i].name, de->d_name) == 0;
        FXR_CHECK(de->d_name, found);
    }
    if (d)
        closedir(d);
    FXR_CHECK_EQ_INT("files vs entries", files, n);

    for (i = 0; i < n; i++) {
        const entry *x = &ents[i];
        fxr_host_mesh m;
        char err[600];
        int rc, k, want_code = -1;
        uint32_t want_line = 0;
        snprintf(path, sizeof path, "%s/ply/%s", fxr_test_data_dir(), x->name);
        for (k = 0; k < (int)(sizeof expected_errors / sizeof expected_errors[0]); k++)
            if (strcmp(expected_errors[k].file, x->name) == 0) {
                want_code = expected_errors[k].code;
                want_line = expected_errors[k].line;
            }
        FXR_CHECK(x->name, (want_code >= 0) == x->malformed);   /* table and SOURCES agree */
        err[0] = '\0';
        rc = fxr_host_ply_load(&m, path, err, sizeof err);
        if (want_code >= 0) {
            char msg[700];
            FXR_CHECK_EQ_INT(x->name, rc, 2);
            snprintf(msg, sizeof msg, "%s: line %u: %s", path, (unsigned)want_line, fxr_ply_strerror(want_code));
            if (strcmp(err, msg) != 0)
                fxr_check_fail(__FILE__, __LINE__, "%s: message \"%s\", expected \"%s\"", x->name, err, msg);
            FXR_CHECK_EQ_INT(x->name, m.nverts, 0);
            FXR_CHECK(x->name, m.pos == NULL && m.face_idx == NULL);
            continue;
        }
        if (rc != 0) {
            fxr_check_fail(__FILE__, __LINE__, "%s: load failed: %s", x->name, err);
            continue;
        }
        FXR_CHECK_EQ_INT(x->name, m.nverts, x->nverts);
        FXR_CHECK_EQ_INT(x->name, m.nfaces, x->nfaces < 0 ? 0 : x->nfaces);
        {
            long hist[16] = { 0 };
            uint32_t f, j, bad = 0;
            for (f = 0; f < m.nfaces; f++) {
                uint32_t s = m.face_start[f + 1] - m.face_start[f];
                hist[s < 16 ? s : 0]++;
                for (j = m.face_start[f]; j < m.face_start[f + 1]; j++)
                    bad += m.face_idx[j] >= m.nverts;
            }
            for (k = 0; k < 16; k++)
                if (hist[k] != x->sizes[k])
                    fxr_check_fail(__FILE__, __LINE__, "%s: faces of size %d: %ld, SOURCES says %ld", x->name, k, hist[k], x->sizes[k]);
            FXR_CHECK_EQ_INT(x->name, bad, 0);
        }
        FXR_CHECK_EQ_INT(x->name, m.normal != NULL, x->normals);
        FXR_CHECK_EQ_INT(x->name, m.color != NULL, x->rgb);
        fxr_host_mesh_free(&m);
    }
}

/* The core with exact limits (what firmware would pass): counts equal to
   the header, indices = the sum of polygon sizes; one less of any limit
   must fail with the matching error. */
FXR_TEST(ply_core_exact_limits)
{
    NEED_DEFAULT_LIMITS();
    static const char *files[] = { "teapot.ply", "trimesh__suzanne.ply", "happly__platonic_shelf.ply",
                                   "trimesh__fuze.ply", "plyrs__greg_turk_example2_ok_ascii.ply" };
    size_t i;
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[512];
        size_t len;
        uint8_t *buf;
        fxr_ply_info info;
        fxr_ply_error e;
        fxr_ply_limits lim;
        fxr_ply_mesh pm;
        uint32_t total;
        snprintf(path, sizeof path, "%s/ply/%s", fxr_test_data_dir(), files[i]);
        buf = slurp(path, &len);
        FXR_CHECK(files[i], buf != NULL);
        if (!buf)
            continue;
        FXR_CHECK_EQ_INT(files[i], fxr_ply_read_header(buf, len, &info, &e), FXR_PLY_OK);
        memset(&pm, 0, sizeof pm);
        lim.max_verts = info.nverts;
        lim.max_faces = info.nfaces;
        lim.max_indices = info.max_indices_bound;
        lim.max_poly = 8;
        pm.pos = malloc(sizeof(fxr_vec3) * info.nverts);
        pm.normal = malloc(sizeof(fxr_vec3) * info.nverts);
        pm.rgb = malloc(3u * info.nverts);
        pm.face_start = malloc(4u * (info.nfaces + 1u));
        pm.face_idx = malloc(4u * info.max_indices_bound);
        FXR_CHECK_EQ_INT(files[i], fxr_ply_parse(buf, len, &lim, &pm, &e), FXR_PLY_OK);
        total = pm.nindices;
        FXR_CHECK_EQ_INT(files[i], pm.face_start[pm.nfaces], total);
        FXR_CHECK_EQ_INT(files[i], pm.has_normals, info.has_normals);
        FXR_CHECK_EQ_INT(files[i], pm.has_rgb, info.has_rgb);
        lim.max_indices = total;
        FXR_CHECK_EQ_INT("exact max_indices", fxr_ply_parse(buf, len, &lim, &pm, &e), FXR_PLY_OK);
        lim.max_indices = total - 1;
        FXR_CHECK_EQ_INT("max_indices - 1", fxr_ply_parse(buf, len, &lim, &pm, &e), FXR_PLY_E_TOO_MANY_INDICES);
        FXR_CHECK_EQ_INT("counts zero after error", pm.nverts + pm.nfaces + pm.nindices, 0);
        lim.max_indices = total;
        lim.max_verts = info.nverts - 1;
        FXR_CHECK_EQ_INT("max_verts - 1", fxr_ply_parse(buf, len, &lim, &pm, &e), FXR_PLY_E_TOO_MANY_VERTS);
        lim.max_verts = info.nverts;
        lim.max_faces = info.nfaces - 1;
        FXR_CHECK_EQ_INT("max_faces - 1", fxr_ply_parse(buf, len, &lim, &pm, &e), FXR_PLY_E_TOO_MANY_FACES);
        lim.max_faces = info.nfaces;
        lim.max_poly = 3;
        {
            int want = strcmp(files[i], "teapot.ply") == 0 || strcmp(files[i], "trimesh__fuze.ply") == 0
                           ? FXR_PLY_OK : FXR_PLY_E_POLY_TOO_BIG;
            FXR_CHECK_EQ_INT("max_poly 3", fxr_ply_parse(buf, len, &lim, &pm, &e), want);
        }
        free(pm.pos);
        free(pm.normal);
        free(pm.rgb);
        free(pm.face_start);
        free(pm.face_idx);
        free(buf);
    }
}

static int load(fxr_host_mesh *m, const char *name)
{
    char path[512], err[600];
    int rc;
    snprintf(path, sizeof path, "%s/ply/%s", fxr_test_data_dir(), name);
    rc = fxr_host_ply_load(m, path, err, sizeof err);
    if (rc != 0)
        fxr_check_fail(__FILE__, __LINE__, "%s: %s", name, err);
    return rc;
}

/* happly's platonic shelf: binary LE doubles vs its ASCII twin (decimal
   text) must become the same Q16.16 mesh. */
FXR_TEST(ply_binary_ascii_identical)
{
    NEED_DEFAULT_LIMITS();
    fxr_host_mesh a, b;
    uint32_t i, diff = 0;
    if (load(&a, "happly__platonic_shelf.ply") || load(&b, "happly__platonic_shelf_ascii.ply"))
        return;
    FXR_CHECK_EQ_INT("nverts", a.nverts, b.nverts);
    FXR_CHECK_EQ_INT("nfaces", a.nfaces, b.nfaces);
    if (a.nverts == b.nverts && a.nfaces == b.nfaces) {
        for (i = 0; i < a.nverts; i++)
            diff += memcmp(a.pos[i], b.pos[i], sizeof a.pos[i]) != 0;
        FXR_CHECK_EQ_INT("vertices that differ", diff, 0);
        FXR_CHECK("face_start equal", memcmp(a.face_start, b.face_start, 4u * (a.nfaces + 1u)) == 0);
        FXR_CHECK(" face_idx equal", memcmp(a.face_idx, b.face_idx, 4u * a.face_start[a.nfaces]) == 0);
    }
    fxr_host_mesh_free(&a);
    fxr_host_mesh_free(&b);
}

static void bbox(const fxr_host_mesh *m, double lo[3], double hi[3])
{
    uint32_t i;
    int k;
    for (k = 0; k < 3; k++) {
        lo[k] = INFINITY;
        hi[k] = -INFINITY;
    }
    for (i = 0; i < m->nverts; i++)
        for (k = 0; k < 3; k++) {
            lo[k] = fmin(lo[k], m->pos[i][k]);
            hi[k] = fmax(hi[k], m->pos[i][k]);
        }
}

/* Bounding boxes computed independently with Python (decimal module) over
   the ASCII files, min/max of x y z, then rounded to Q16.16:
     bun_zipper_res4: x [-0.0931466, 0.0581591] y [0.0336204, 0.181897]
                      z [-0.056644, 0.0578008] -> Q16.16 -6104..3812,
                      2203..11921, -3712..3788
     bun_zipper:      x [-0.0946899, 0.0610091] y [0.0329874, 0.187321]
                      z [-0.0618736, 0.0587997] -> -6206..3998,
                      2162..12276, -4055..3853 */
FXR_TEST(ply_bunny_bbox)
{
    NEED_DEFAULT_LIMITS();
    static const struct { const char *path; int32_t q[6]; } bb[] = {
        { "ply/bun_zipper_res4.ply", { -6104, 3812, 2203, 11921, -3712, 3788 } },
        { "../../examples/data/bun_zipper.ply", { -6206, 3998, 2162, 12276, -4055, 3853 } },
    };
    size_t i;
    for (i = 0; i < 2; i++) {
        fxr_host_mesh m;
        char path[512], err[600];
        double lo[3], hi[3];
        int k;
        snprintf(path, sizeof path, "%s/%s", fxr_test_data_dir(), bb[i].path);
        if (fxr_host_ply_load(&m, path, err, sizeof err) != 0) {
            fxr_check_fail(__FILE__, __LINE__, "%s", err);
            continue;
        }
        bbox(&m, lo, hi);
        for (k = 0; k < 3; k++) {
            FXR_CHECK_EQ_INT(bb[i].path, lo[k] * 65536.0, bb[i].q[2 * k]);
            FXR_CHECK_EQ_INT(bb[i].path, hi[k] * 65536.0, bb[i].q[2 * k + 1]);
        }
        if (i == 1) {
            FXR_CHECK_EQ_INT("bunny verts", m.nverts, 35947);
            FXR_CHECK_EQ_INT("bunny faces", m.nfaces, 69451);
        }
        fxr_host_mesh_free(&m);
    }
}

/* Values of particular files, read by hand from the files. */
FXR_TEST(ply_file_contents)
{
    NEED_DEFAULT_LIMITS();
    fxr_host_mesh m;
    if (load(&m, "plyrs__greg_turk_example2_ok_ascii.ply") == 0) {
        /* vertex 0: 0 0 0 255 0 0; vertex 6: 1 1 1 0 0 255; face 2: 4 7 6 5 4 */
        FXR_CHECK("v0 colour", m.color[0][0] == 255 && m.color[0][1] == 0 && m.color[0][2] == 0);
        FXR_CHECK("v6 colour", m.color[6][0] == 0 && m.color[6][2] == 255);
        FXR_CHECK("v6 pos", m.pos[6][0] == 1 && m.pos[6][1] == 1 && m.pos[6][2] == 1);
        FXR_CHECK_EQ_INT("face 2 size", m.face_start[3] - m.face_start[2], 4);
        FXR_CHECK_EQ_INT("face 2 first", m.face_idx[m.face_start[2]], 7);
        FXR_CHECK_EQ_INT("face 6 last", m.face_idx[m.face_start[7] - 1], 0);
        fxr_host_mesh_free(&m);
    }
    if (load(&m, "assimp__float-color.ply") == 0) {
        /* 200.0 200.0 0.0 with float colour 0 0 1 */
        FXR_CHECK("v2 pos", m.pos[2][0] == 200 && m.pos[2][1] == 200);
        FXR_CHECK("float colour -> 0 0 255", m.color[2][0] == 0 && m.color[2][1] == 0 && m.color[2][2] == 255);
        fxr_host_mesh_free(&m);
    }
    if (load(&m, "rply__input.ply") == 0) {
        /* "000 1 0", face "3 1 00000 2"; the extra face row is ignored */
        FXR_CHECK("v1", m.pos[1][0] == 0 && m.pos[1][1] == 1);
        FXR_CHECK("face", m.face_idx[0] == 1 && m.face_idx[1] == 0 && m.face_idx[2] == 2);
        fxr_host_mesh_free(&m);
    }
    if (load(&m, "trimesh__suzanne.ply") == 0) {
        uint32_t i;
        double worst = 0;
        for (i = 0; i < m.nverts; i++) {
            double l = sqrt(m.normal[i][0] * m.normal[i][0] + m.normal[i][1] * m.normal[i][1] + m.normal[i][2] * m.normal[i][2]);
            worst = fmax(worst, fabs(l - 1));
        }
        /* Blender writes unit normals with 6 decimals; Q16.16 adds 2^-17 */
        FXR_CHECK_LE("suzanne |n| - 1", worst, 2e-5);
        fxr_host_mesh_free(&m);
    }
}

/* The binary files against values decoded independently (Python struct
   over the same bytes): the big-endian tetrahedron and assimp's CRLF
   end_header cube (whose body starts after "\r\n"). */
FXR_TEST(ply_binary_contents)
{
    NEED_DEFAULT_LIMITS();
    fxr_host_mesh m;
    if (load(&m, "plyrs__tetrahedron_big_endian.ply") == 0) {
        /* (1,1,1) (1,-1,-1) (-1,1,-1) (-1,-1,1), face 0 = 0 1 2 */
        FXR_CHECK("tetra v0", m.pos[0][0] == 1 && m.pos[0][1] == 1 && m.pos[0][2] == 1);
        FXR_CHECK("tetra v1", m.pos[1][0] == 1 && m.pos[1][1] == -1 && m.pos[1][2] == -1);
        FXR_CHECK("tetra v3", m.pos[3][0] == -1 && m.pos[3][1] == -1 && m.pos[3][2] == 1);
        FXR_CHECK("tetra face 0", m.face_idx[0] == 0 && m.face_idx[1] == 1 && m.face_idx[2] == 2);
        fxr_host_mesh_free(&m);
    }
    if (load(&m, "assimp__cube_binary_header_with_RN_newline.ply") == 0) {
        /* a one-byte shift would scramble these: (0,0,0) (0,0,1) (0,1,1) (0,1,0) */
        FXR_CHECK("cube v0", m.pos[0][0] == 0 && m.pos[0][1] == 0 && m.pos[0][2] == 0);
        FXR_CHECK("cube v1", m.pos[1][0] == 0 && m.pos[1][1] == 0 && m.pos[1][2] == 1);
        FXR_CHECK("cube v2", m.pos[2][0] == 0 && m.pos[2][1] == 1 && m.pos[2][2] == 1);
        FXR_CHECK("cube v3", m.pos[3][0] == 0 && m.pos[3][1] == 1 && m.pos[3][2] == 0);
        FXR_CHECK("cube face 0", m.face_idx[0] == 0 && m.face_idx[1] == 1 && m.face_idx[2] == 2);
        fxr_host_mesh_free(&m);
    }
    if (load(&m, "trimesh__fuze.ply") == 0) {
        /* float (0.002047, -0.002871, 0.004031) rgba 192 192 192 255; the
           per-face texcoord lists and colours are skipped */
        FXR_CHECK_EQ_INT("fuze v0 x", m.pos[0][0] * 65536, 134);
        FXR_CHECK_EQ_INT("fuze v0 y", m.pos[0][1] * 65536, -188);
        FXR_CHECK_EQ_INT("fuze v0 z", m.pos[0][2] * 65536, 264);
        FXR_CHECK_EQ_INT("fuze v1 y", m.pos[1][1] * 65536, 429);
        FXR_CHECK("fuze colour", m.color[0][0] == 192 && m.color[0][1] == 192 && m.color[0][2] == 192);
        fxr_host_mesh_free(&m);
    }
}

/* Every valid file triangulates through the core: n - 2 triangles per
   polygon and indices inside the mesh. */
FXR_TEST(ply_files_triangulate)
{
    NEED_DEFAULT_LIMITS();
    static const char *files[] = { "trimesh__suzanne.ply", "happly__platonic_shelf.ply",
                                   "plyrs__greg_turk_example2_ok_ascii.ply", "tinyply__cube_quad_ascii.ply", "teapot.ply" };
    size_t i;
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        fxr_host_mesh m;
        fxr_vec3 *p;
        fxr_index *t;
        int32_t scratch[4 * 16];
        uint32_t nt = 0, want, k, bad = 0;
        if (load(&m, files[i]))
            continue;
        p = malloc(sizeof *p * m.nverts);
        for (k = 0; k < m.nverts; k++)
            fxr_vec3_set(&p[k], (fxr_q16)lrint(m.pos[k][0] * 65536), (fxr_q16)lrint(m.pos[k][1] * 65536), (fxr_q16)lrint(m.pos[k][2] * 65536));
        want = fxr_mesh_count_triangles(m.face_start, m.nfaces);
        t = malloc(sizeof *t * 3u * want);
        uint32_t maxface = 0;
        for (k = 0; k < m.nfaces; k++)
            if (m.face_start[k + 1] - m.face_start[k] > maxface)
                maxface = m.face_start[k + 1] - m.face_start[k];
        int rc = fxr_mesh_triangulate(p, m.nverts, m.face_start, m.face_idx, m.nfaces, t, want, &nt, scratch, 64);
        /* a face larger than FXR_MESH_MAX_POLY (the option matrix sets 3) is refused */
        FXR_CHECK_EQ_INT(files[i], rc, maxface > FXR_MESH_MAX_POLY ? FXR_ERR_ARG : FXR_OK);
        FXR_CHECK_EQ_INT(files[i], nt, maxface > FXR_MESH_MAX_POLY ? 0 : want);
        for (k = 0; k < 3u * nt; k++)
            bad += t[k] >= m.nverts;
        FXR_CHECK_EQ_INT(files[i], bad, 0);
        free(p);
        free(t);
        fxr_host_mesh_free(&m);
    }
}

/* The hand-made fuzz seeds (fuzz/corpus/ply) are valid files: each loads. */
FXR_TEST(ply_fuzz_seeds_load)
{
    NEED_DEFAULT_LIMITS();
    static const struct { const char *name; uint32_t nv, nf; int normals, rgb; } seeds[] = {
        { "all_types_le.ply", 3, 1, 1, 1 }, { "all_types_be.ply", 3, 1, 1, 1 },
        { "cr_only_ascii.ply", 3, 1, 0, 0 }, { "face_first_concave.ply", 6, 1, 0, 0 },
        { "numbers_ascii.ply", 4, 0, 0, 0 },
    };
    size_t i;
    for (i = 0; i < sizeof seeds / sizeof seeds[0]; i++) {
        char path[512], err[600];
        fxr_host_mesh m;
        snprintf(path, sizeof path, "%s/../../fuzz/corpus/ply/%s", fxr_test_data_dir(), seeds[i].name);
        if (fxr_host_ply_load(&m, path, err, sizeof err) != 0) {
            fxr_check_fail(__FILE__, __LINE__, "%s", err);
            continue;
        }
        FXR_CHECK_EQ_INT(seeds[i].name, m.nverts, seeds[i].nv);
        FXR_CHECK_EQ_INT(seeds[i].name, m.nfaces, seeds[i].nf);
        FXR_CHECK_EQ_INT(seeds[i].name, m.normal != NULL, seeds[i].normals);
        FXR_CHECK_EQ_INT(seeds[i].name, m.color != NULL, seeds[i].rgb);
        fxr_host_mesh_free(&m);
    }
}
