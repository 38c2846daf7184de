/* PLY reader: every error path with its code and place, every type in
 * all three formats, line-end variants, truncation at every length, and
 * the hosted loader's messages.
 */
#define _POSIX_C_SOURCE 200809L   /* fileno, ftruncate */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "check.h"
#include "fxr/ply.h"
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

#define MAXV 64
static fxr_vec3 g_pos[MAXV], g_nrm[MAXV];
static uint8_t g_rgb[3 * MAXV];
static uint32_t g_fs[MAXV + 1], g_fi[4 * MAXV];

static const fxr_ply_limits default_lim = { MAXV, MAXV, 4 * MAXV, 8 };

static int parse_lim(const void *buf, size_t len, const fxr_ply_limits *lim, fxr_ply_mesh *m, fxr_ply_error *e)
{
    memset(m, 0, sizeof *m);
    m->pos = g_pos;
    m->normal = g_nrm;
    m->rgb = g_rgb;
    m->face_start = g_fs;
    m->face_idx = g_fi;
    e->code = -1;
    e->line = 12345;
    e->byte = 12345;
    return fxr_ply_parse((const uint8_t *)buf, len, lim, m, e);
}

static int parse(const char *txt, fxr_ply_mesh *m, fxr_ply_error *e)
{
    return parse_lim(txt, strlen(txt), &default_lim, m, e);
}

#define HDR "ply\nformat ascii 1.0\n"
#define VXYZ "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
#define FACE "element face 1\nproperty list uchar int vertex_indices\n"
#define TRI_BODY "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"

/* ASCII / header error cases: text, code, line. */
static const struct { const char *name, *txt; int code; uint32_t line; } cases[] = {
    { "empty", "", FXR_PLY_E_MAGIC, 1 },
    { "bad magic", "plx\n", FXR_PLY_E_MAGIC, 1 },
    { "magic with junk", "ply 1\nformat ascii 1.0\n", FXR_PLY_E_MAGIC, 1 },
    { "magic only", "ply", FXR_PLY_E_HEADER_TRUNC, 1 },
    { "header stops", HDR VXYZ, FXR_PLY_E_HEADER_TRUNC, 7 },
    { "end_header cut", HDR VXYZ "end_hea", FXR_PLY_E_HEADER_TRUNC, 7 },
    { "unknown keyword", HDR "elemnt vertex 3\nend_header\n", FXR_PLY_E_HEADER_SYNTAX, 3 },
    { "property first", HDR "property float x\nend_header\n", FXR_PLY_E_HEADER_SYNTAX, 3 },
    { "element no count", HDR "element vertex\nend_header\n", FXR_PLY_E_HEADER_SYNTAX, 3 },
    { "end_header extra", HDR VXYZ "end_header now\n", FXR_PLY_E_HEADER_SYNTAX, 7 },
    { "control byte", HDR "element vertex 3\x01\nend_header\n", FXR_PLY_E_HEADER_SYNTAX, 3 },
    { "too many tokens", HDR "property list uchar int a b c\nend_header\n", FXR_PLY_E_HEADER_SYNTAX, 3 },
    { "no format", "ply\n" VXYZ "end_header\n", FXR_PLY_E_FORMAT, 6 },
    { "format version", "ply\nformat ascii 2.0\n", FXR_PLY_E_FORMAT, 2 },
    { "format name", "ply\nformat binary 1.0\n", FXR_PLY_E_FORMAT, 2 },
    { "format twice", HDR "format ascii 1.0\n", FXR_PLY_E_FORMAT, 3 },
    { "unknown type", HDR "element vertex 1\nproperty flt x\n", FXR_PLY_E_TYPE, 4 },
    { "float count type", HDR "element face 1\nproperty list float int vertex_indices\n", FXR_PLY_E_TYPE, 4 },
    { "unknown item type", HDR "element face 1\nproperty list uchar integer vertex_indices\n", FXR_PLY_E_TYPE, 4 },
    { "count overflow", HDR "element vertex 4294967296\n", FXR_PLY_E_COUNT, 3 },
    { "count huge", HDR "element vertex 99999999999999999999999999\n", FXR_PLY_E_COUNT, 3 },
    { "count negative", HDR "element vertex -1\n", FXR_PLY_E_COUNT, 3 },
    { "count not number", HDR "element vertex 3x\n", FXR_PLY_E_COUNT, 3 },
    { "duplicate element", HDR VXYZ "element vertex 1\n", FXR_PLY_E_DUPLICATE, 7 },
    { "duplicate property", HDR "element vertex 1\nproperty float x\nproperty double x\n", FXR_PLY_E_DUPLICATE, 5 },
    { "two index lists", HDR "element face 1\nproperty list uchar int vertex_indices\nproperty list uchar int vertex_index\n", FXR_PLY_E_DUPLICATE, 5 },
    { "no vertex element", HDR "element point 1\nproperty float x\nend_header\n1\n", FXR_PLY_E_NO_VERTEX, 5 },
    { "no z", HDR "element vertex 1\nproperty float x\nproperty float y\nend_header\n", FXR_PLY_E_NO_XYZ, 3 },
    { "no indices", HDR VXYZ "element face 1\nproperty list uchar int idx\nend_header\n", FXR_PLY_E_NO_INDICES, 7 },
    { "x is a list", HDR "element vertex 1\nproperty list uchar float x\n", FXR_PLY_E_PROP_KIND, 4 },
    { "indices scalar", HDR VXYZ "element face 1\nproperty int vertex_indices\n", FXR_PLY_E_PROP_KIND, 8 },
    { "float indices", HDR VXYZ "element face 1\nproperty list uchar float vertex_indices\n", FXR_PLY_E_PROP_KIND, 8 },
    { "too many verts", HDR "element vertex 65\nproperty float x\nproperty float y\nproperty float z\nend_header\n", FXR_PLY_E_TOO_MANY_VERTS, 3 },
    { "too many faces", HDR VXYZ "element face 65\nproperty list uchar int vertex_indices\nend_header\n", FXR_PLY_E_TOO_MANY_FACES, 7 },
    { "polygon too big", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n9 0 1 2 0 1 2 0 1 2\n", FXR_PLY_E_POLY_TOO_BIG, 13 },
    { "polygon too small", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", FXR_PLY_E_POLY_TOO_SMALL, 13 },
    { "body truncated", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", FXR_PLY_E_BODY_TRUNC, 13 },
    { "body empty", HDR VXYZ FACE "end_header\n", FXR_PLY_E_BODY_TRUNC, 9 },
    { "not a number", HDR VXYZ FACE "end_header\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", FXR_PLY_E_NUMBER, 11 },
    { "float count", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3.0 0 1 2\n", FXR_PLY_E_NUMBER, 13 },
    { "float index", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", FXR_PLY_E_NUMBER, 13 },
    { "uchar 256", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n", FXR_PLY_E_VALUE_RANGE, 13 },
    { "negative count", HDR VXYZ "element face 1\nproperty list char int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", FXR_PLY_E_VALUE_RANGE, 13 },
    { "negative skipped count", HDR VXYZ "property list short int extra\nend_header\n0 0 0 0\n1 0 0 -1 5\n", FXR_PLY_E_VALUE_RANGE, 10 },
    { "int 2^31", HDR "element vertex 1\nproperty int x\nproperty float y\nproperty float z\nend_header\n2147483648 0 0\n", FXR_PLY_E_VALUE_RANGE, 8 },
    { "colour 300", HDR "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty ushort red\nproperty uchar green\nproperty uchar blue\nend_header\n0 0 0 300 0 0\n", FXR_PLY_E_VALUE_RANGE, 11 },
    { "x out of Q16.16", HDR VXYZ "end_header\n0 0 0\n40000 0 0\n0 1 0\n", FXR_PLY_E_Q16_RANGE, 9 },
    { "int x out of Q16.16", HDR "element vertex 1\nproperty int x\nproperty float y\nproperty float z\nend_header\n32768 0 0\n", FXR_PLY_E_Q16_RANGE, 8 },
    { "index out of range", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", FXR_PLY_E_INDEX_RANGE, 13 },
    { "negative index", HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", FXR_PLY_E_INDEX_RANGE, 13 },
    { "face first, bad index", HDR FACE VXYZ "end_header\n3 0 1 7\n0 0 0\n1 0 0\n0 1 0\n", FXR_PLY_E_INDEX_RANGE, 10 },
};

FXR_TEST(ply_error_paths)
{
    NEED_DEFAULT_LIMITS();
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        fxr_ply_mesh m;
        fxr_ply_error e;
        int rc = parse(cases[i].txt, &m, &e);
        FXR_CHECK_EQ_INT(cases[i].name, rc, cases[i].code);
        FXR_CHECK_EQ_INT(cases[i].name, e.code, cases[i].code);
        FXR_CHECK_EQ_INT(cases[i].name, e.line, cases[i].line);
        FXR_CHECK_EQ_INT(cases[i].name, m.nverts + m.nfaces + m.nindices + m.has_normals + m.has_rgb, 0);
        FXR_CHECK(cases[i].name, strcmp(fxr_ply_strerror(rc), "unknown error") != 0);
    }
}

FXR_TEST(ply_header_limits)
{
    /* room for FXR_PLY_MAX_PROPERTIES + 1 property lines (up to 65536) */
    size_t cap = 256 + 32 * ((size_t)FXR_PLY_MAX_PROPERTIES + (size_t)FXR_PLY_MAX_ELEMENTS + 2);
    char *txt = malloc(cap);
    int k, n;
    FXR_CHECK("header buffer", txt != NULL);
    if (!txt)
        return;
    fxr_ply_mesh m;
    fxr_ply_error e;
    /* FXR_PLY_MAX_ELEMENTS + 1 elements */
    n = snprintf(txt, cap, HDR);
    for (k = 0; k <= FXR_PLY_MAX_ELEMENTS; k++)
        n += snprintf(txt + n, cap - (size_t)n, "element e%d 0\n", k);
    snprintf(txt + n, cap - (size_t)n, "end_header\n");
    FXR_CHECK_EQ_INT("elements", parse(txt, &m, &e), FXR_PLY_E_HEADER_LIMIT);
    FXR_CHECK_EQ_INT("elements line", e.line, 3 + FXR_PLY_MAX_ELEMENTS);
    /* FXR_PLY_MAX_PROPERTIES + 1 properties */
    n = snprintf(txt, cap, HDR "element vertex 0\n");
    for (k = 0; k <= FXR_PLY_MAX_PROPERTIES; k++)
        n += snprintf(txt + n, cap - (size_t)n, "property float p%d\n", k);
    FXR_CHECK_EQ_INT("properties", parse(txt, &m, &e), FXR_PLY_E_HEADER_LIMIT);
    FXR_CHECK_EQ_INT("properties line", e.line, 4 + FXR_PLY_MAX_PROPERTIES);
    free(txt);
    /* limits: indices (a mesh of x, y, z and a face list: 4 properties) */
    if (FXR_PLY_MAX_PROPERTIES < 4)
        fxr_test_skip("the max_indices cases need 4 properties: FXR_PLY_MAX_PROPERTIES 3 (the limit cases above ran)");
    else {
        fxr_ply_limits lim = { MAXV, MAXV, 5, 8 };
        const char *t = HDR VXYZ "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n";
        FXR_CHECK_EQ_INT("max_indices 5", parse_lim(t, strlen(t), &lim, &m, &e), FXR_PLY_E_TOO_MANY_INDICES);
        FXR_CHECK_EQ_INT("max_indices line", e.line, 14);   /* the second face */
        lim.max_indices = 6;
        FXR_CHECK_EQ_INT("max_indices 6", parse_lim(t, strlen(t), &lim, &m, &e), FXR_PLY_OK);
        lim.max_verts = 0;
        FXR_CHECK_EQ_INT("zero max_verts", parse_lim(t, strlen(t), &lim, &m, &e), FXR_PLY_E_ARG);
    }
    FXR_CHECK_EQ_INT("NULL out", fxr_ply_parse((const uint8_t *)"ply\n", 4, &default_lim, NULL, &e), FXR_PLY_E_ARG);
}

/* Zero-row elements, obj_info/comments anywhere, blank lines, extra tabs,
   unknown elements with lists, face before vertex. */
FXR_TEST(ply_accepts)
{
    NEED_DEFAULT_LIMITS();
    fxr_ply_mesh m;
    fxr_ply_error e;
    const char *t1 = "ply\r\nformat ascii 1.0\ncomment c\nobj_info o\nelement face 2\n\tproperty list uchar uint vertex_indices\n"
                     "element junk 2\nproperty list int double stuff\nproperty float w\ncomment between\n\n"
                     "element vertex 4\nproperty float x\nproperty float y\nobj_info mid\nproperty float z\n"
                     "element nothing 0\nproperty list uchar uchar q\nend_header\n"
                     "4 0 1 2 3\n3 3 2 1\n"
                     "2 1.5 -2e3 7\n0 1\n"
                     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    FXR_CHECK_EQ_INT("accepts", parse(t1, &m, &e), FXR_PLY_OK);
    FXR_CHECK_EQ_INT("nverts", m.nverts, 4);
    FXR_CHECK_EQ_INT("nfaces", m.nfaces, 2);
    FXR_CHECK_EQ_INT("nindices", m.nindices, 7);
    FXR_CHECK_EQ_INT("face 1 start", m.face_start[1], 4);
    FXR_CHECK_EQ_INT("face 1 idx", g_fi[4], 3);
    FXR_CHECK_EQ_INT("v2 x", g_pos[2].x, 65536);
    FXR_CHECK_EQ_INT("v2 y", g_pos[2].y, 65536);
    FXR_CHECK("no normals/colour", !m.has_normals && !m.has_rgb);
    {
        /* incomplete normal triple: ignored, not an error */
        const char *t2 = HDR "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nend_header\n1 2 3 4\n";
        FXR_CHECK_EQ_INT("partial normals", parse(t2, &m, &e), FXR_PLY_OK);
        FXR_CHECK("partial normals ignored", !m.has_normals);
        FXR_CHECK_EQ_INT("z", g_pos[0].z, 3 * 65536);
    }
    {
        /* a file with no faces at all (point cloud), no face arrays given */
        const char *t3 = HDR "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3";
        fxr_ply_limits lim = { 1, 0, 0, 3 };
        memset(&m, 0, sizeof m);
        m.pos = g_pos;
        FXR_CHECK_EQ_INT("point cloud", fxr_ply_parse((const uint8_t *)t3, strlen(t3), &lim, &m, &e), FXR_PLY_OK);
        FXR_CHECK_EQ_INT("point cloud nverts", m.nverts, 1);
    }
}

/* The same mesh in LF, CRLF, bare CR and mixed line ends. */
FXR_TEST(ply_line_ends)
{
    NEED_DEFAULT_LIMITS();
    const char *base = HDR "comment x\n" VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    char v[3][1024];
    size_t i, n = strlen(base), k;
    for (k = 0; k < 3; k++) {
        char *o = v[k];
        for (i = 0; i < n; i++) {
            if (base[i] == '\n') {
                int style = k == 2 ? (int)(i % 3) : (int)k;   /* 0 CRLF, 1 CR, 2 mixed */
                if (style == 0) {
                    *o++ = '\r';
                    *o++ = '\n';
                } else if (style == 1) {
                    *o++ = '\r';
                } else {
                    *o++ = '\n';
                }
            } else {
                *o++ = base[i];
            }
        }
        *o = '\0';
    }
    for (k = 0; k < 3; k++) {
        fxr_ply_mesh m;
        fxr_ply_error e;
        char bad[1024];
        char *p;
        FXR_CHECK_EQ_INT(k == 0 ? "CRLF" : k == 1 ? "CR" : "mixed", parse(v[k], &m, &e), FXR_PLY_OK);
        FXR_CHECK_EQ_INT("nverts", m.nverts, 3);
        FXR_CHECK_EQ_INT("nindices", m.nindices, 3);
        FXR_CHECK_EQ_INT("v1.x", g_pos[1].x, 65536);
        /* an error on body line 3 (file line 14) is reported there */
        strcpy(bad, v[k]);
        p = strstr(bad, "0 1 0");
        p[2] = '#';
        FXR_CHECK_EQ_INT("bad token", parse(bad, &m, &e), FXR_PLY_E_NUMBER);
        FXR_CHECK_EQ_INT(k == 0 ? "CRLF line" : k == 1 ? "CR line" : "mixed line", e.line, 13);
    }
}

/* ---- binary ---------------------------------------------------------- */

typedef struct { uint8_t b[4096]; size_t n; int be; } bin;

static void put(bin *o, uint64_t v, int size)
{
    int k;
    for (k = 0; k < size; k++) {
        int sh = o->be ? 8 * (size - 1 - k) : 8 * k;
        o->b[o->n++] = (uint8_t)(v >> sh);
    }
}
static void put_str(bin *o, const char *s)
{
    size_t l = strlen(s);
    memcpy(o->b + o->n, s, l);
    o->n += l;
}
static void put_f32(bin *o, float f) { uint32_t u; memcpy(&u, &f, 4); put(o, u, 4); }
static void put_f64(bin *o, double d) { uint64_t u; memcpy(&u, &d, 8); put(o, u, 8); }

/* Every scalar type: x as short, y as double, z as char; ignored fields of
   every other type (incl. aliases); normals as float32/int8/float64; colour
   as uint8/uchar/float; faces with ushort count and uint indices, a
   skipped list of doubles; written as binary LE, BE and ASCII, which must
   give identical meshes. */
static const char *all_types_header =
    "element vertex 3\n"
    "property int8 a\nproperty uint8 b\nproperty int16 c\nproperty uint16 d\nproperty int32 e\nproperty uint32 f\n"
    "property float32 g\nproperty float64 h\nproperty uchar i\nproperty ushort j\nproperty uint k\nproperty int l\n"
    "property short x\nproperty double y\nproperty char z\n"
    "property float32 nx\nproperty int8 ny\nproperty float64 nz\n"
    "property uint8 red\nproperty uchar green\nproperty float blue\n"
    "element face 2\nproperty list ushort uint vertex_indices\nproperty list uint8 double extra\n"
    "end_header\n";

static void write_all_types(bin *o, int fmt)
{
    static const char *fmts[3] = { "ascii", "binary_little_endian", "binary_big_endian" };
    char line[256];
    int v;
    o->n = 0;
    o->be = fmt == 2;
    snprintf(line, sizeof line, "ply\nformat %s 1.0\n", fmts[fmt]);
    put_str(o, line);
    put_str(o, all_types_header);
    for (v = 0; v < 3; v++) {
        if (fmt == 0) {
            snprintf(line, sizeof line, "-128 255 -32768 65535 -2147483648 4294967295 1e30 -1e300 7 8 9 -10 %d %.17g %d 0.25 -1 0.5 %d %d %g\n",
                     -300 + v, 0.1 * v, -100 + v, 10 * v, 255 - v, v / 2.0);
            put_str(o, line);
        } else {
            put(o, (uint8_t)-128, 1); put(o, 255, 1); put(o, (uint16_t)-32768, 2); put(o, 65535, 2);
            put(o, 0x80000000u, 4); put(o, 4294967295u, 4); put_f32(o, 1e30f); put_f64(o, -1e300);
            put(o, 7, 1); put(o, 8, 2); put(o, 9, 4); put(o, (uint32_t)-10, 4);
            put(o, (uint16_t)(-300 + v), 2); put_f64(o, 0.1 * v); put(o, (uint8_t)(-100 + v), 1);
            put_f32(o, 0.25f); put(o, (uint8_t)-1, 1); put_f64(o, 0.5);
            put(o, (uint64_t)(10 * v), 1); put(o, (uint64_t)(255 - v), 1); put_f32(o, (float)(v / 2.0));
        }
    }
    if (fmt == 0) {
        put_str(o, "3 0 1 2 2 1.5 2.5\n4 2 1 0 1 0\n");
    } else {
        put(o, 3, 2); put(o, 0, 4); put(o, 1, 4); put(o, 2, 4); put(o, 2, 1); put_f64(o, 1.5); put_f64(o, 2.5);
        put(o, 4, 2); put(o, 2, 4); put(o, 1, 4); put(o, 0, 4); put(o, 1, 4); put(o, 0, 1);
    }
}

FXR_TEST(ply_all_types_three_formats)
{
    NEED_DEFAULT_LIMITS();
    static fxr_vec3 pos0[3], nrm0[3];
    static uint8_t rgb0[9];
    static uint32_t fi0[7];
    static bin o;
    int fmt;
    for (fmt = 0; fmt < 3; fmt++) {
        fxr_ply_mesh m;
        fxr_ply_error e;
        write_all_types(&o, fmt);
        FXR_CHECK_EQ_INT(fmt == 0 ? "ascii" : fmt == 1 ? "LE" : "BE", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_OK);
        FXR_CHECK_EQ_INT("nverts", m.nverts, 3);
        FXR_CHECK_EQ_INT("nindices", m.nindices, 7);
        FXR_CHECK("normals + colours", m.has_normals && m.has_rgb);
        /* v2: x = -298, y = 0.2 (Q16.16 13107), z = -98; n = (0.25, -1, 0.5); rgb 20 253 255 (float 1.0) */
        FXR_CHECK_EQ_INT("x", g_pos[2].x, -298 * 65536);
        FXR_CHECK_EQ_INT("y", g_pos[2].y, 13107);
        FXR_CHECK_EQ_INT("z", g_pos[2].z, -98 * 65536);
        FXR_CHECK_EQ_INT("nx", g_nrm[2].x, 16384);
        FXR_CHECK_EQ_INT("ny", g_nrm[2].y, -65536);
        FXR_CHECK_EQ_INT("nz", g_nrm[2].z, 32768);
        FXR_CHECK_EQ_INT("red", g_rgb[6], 20);
        FXR_CHECK_EQ_INT("green", g_rgb[7], 253);
        FXR_CHECK_EQ_INT("blue", g_rgb[8], 255);
        FXR_CHECK_EQ_INT("blue 0.5", g_rgb[5], 128);   /* 127.5 rounds up */
        FXR_CHECK_EQ_INT("face 1 last", g_fi[6], 1);
        if (fmt == 0) {
            memcpy(pos0, g_pos, sizeof pos0);
            memcpy(nrm0, g_nrm, sizeof nrm0);
            memcpy(rgb0, g_rgb, sizeof rgb0);
            memcpy(fi0, g_fi, sizeof fi0);
        } else {
            FXR_CHECK("pos equal to ascii", memcmp(pos0, g_pos, sizeof pos0) == 0);
            FXR_CHECK("normals equal to ascii", memcmp(nrm0, g_nrm, sizeof nrm0) == 0);
            FXR_CHECK("colours equal to ascii", memcmp(rgb0, g_rgb, sizeof rgb0) == 0);
            FXR_CHECK("faces equal to ascii", memcmp(fi0, g_fi, sizeof fi0) == 0);
        }
    }
}

/* Every prefix of a binary file fails (and leaves counts 0); every prefix
   of an ASCII file either fails or parses (cut inside the last number),
   never reads past the length (ASan). */
FXR_TEST(ply_truncation_every_length)
{
    NEED_DEFAULT_LIMITS();
    static bin o;
    int fmt;
    for (fmt = 0; fmt < 3; fmt++) {
        size_t cut, oks = 0, hl;
        uint8_t *copy;
        write_all_types(&o, fmt);
        for (hl = 0; hl + 11 <= o.n && memcmp(o.b + hl, "end_header\n", 11) != 0; hl++)
            ;
        hl += 11;   /* first body byte */
        for (cut = 0; cut < o.n; cut++) {
            fxr_ply_mesh m;
            fxr_ply_error e;
            int rc, want;
            copy = malloc(cut ? cut : 1);   /* exact size: ASan sees any overread */
            memcpy(copy, o.b, cut);
            rc = parse_lim(copy, cut, &default_lim, &m, &e);
            free(copy);
            if (rc == FXR_PLY_OK) {
                oks++;
                continue;
            }
            /* "end_header" without its line end is a complete header */
            want = cut == 0 ? FXR_PLY_E_MAGIC : cut < hl - 1 ? FXR_PLY_E_HEADER_TRUNC : FXR_PLY_E_BODY_TRUNC;
            if (!(rc == want || (fmt == 0 && want == FXR_PLY_E_BODY_TRUNC && rc == FXR_PLY_E_NUMBER)))
                fxr_check_fail(__FILE__, __LINE__, "format %d cut at %zu: error %d, expected %d", fmt, cut, rc, want);
            FXR_CHECK_EQ_INT("counts after error", m.nverts + m.nfaces + m.nindices, 0);
            FXR_CHECK("error place", e.line != 12345 && e.byte <= cut);
        }
        if (fmt != 0)
            FXR_CHECK_EQ_INT("binary prefixes that parsed", oks, 0);
        else
            FXR_CHECK_EQ_INT("ascii prefixes that parsed", oks, 1);   /* only the one without the final "\n" */
    }
}

FXR_TEST(ply_binary_errors)
{
    NEED_DEFAULT_LIMITS();
    static bin o;
    fxr_ply_mesh m;
    fxr_ply_error e;
    const char *h = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    size_t hl = strlen(h);
    /* NaN y at byte hl + 4 */
    o.n = 0; o.be = 0;
    put_str(&o, h); put_f32(&o, 1); put_f32(&o, NAN); put_f32(&o, 0);
    FXR_CHECK_EQ_INT("nan", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_E_NOT_FINITE);
    FXR_CHECK_EQ_INT("nan line", e.line, 0);
    FXR_CHECK_EQ_INT("nan byte", e.byte, hl + 4);
    /* 1e6 is outside Q16.16 */
    o.n = 0;
    put_str(&o, h); put_f32(&o, 1e6f); put_f32(&o, 0); put_f32(&o, 0);
    FXR_CHECK_EQ_INT("1e6", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_E_Q16_RANGE);
    FXR_CHECK_EQ_INT("1e6 byte", e.byte, hl);
    /* index 1 of 1 vertex, at byte hl + 12 + 1 + 8 */
    o.n = 0;
    put_str(&o, h); put_f32(&o, 0); put_f32(&o, 0); put_f32(&o, 0);
    put(&o, 3, 1); put(&o, 0, 4); put(&o, 0, 4); put(&o, 1, 4);
    FXR_CHECK_EQ_INT("index", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_E_INDEX_RANGE);
    FXR_CHECK_EQ_INT("index byte", e.byte, hl + 21);
    /* truncated inside the last index */
    FXR_CHECK_EQ_INT("trunc", parse_lim(o.b, o.n - 2, &default_lim, &m, &e), FXR_PLY_E_BODY_TRUNC);
    FXR_CHECK_EQ_INT("trunc byte", e.byte, hl + 21);
    /* a skipped list whose count claims 4e9 doubles */
    {
        const char *h2 = "ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                         "element blob 1\nproperty list uint double data\nend_header\n";
        o.n = 0; o.be = 1;
        put_str(&o, h2); put(&o, 4000000000u, 4); put_f64(&o, 1);
        FXR_CHECK_EQ_INT("huge skipped list", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_E_BODY_TRUNC);
        FXR_CHECK_EQ_INT("huge skipped list byte", e.byte, strlen(h2) + 4);
    }
    /* end_header ends in CRLF: the body starts after both bytes */
    {
        const char *h3 = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty uchar x\nproperty uchar y\nproperty uchar z\nend_header\r\n";
        o.n = 0; o.be = 0;
        put_str(&o, h3); put(&o, 10, 1); put(&o, 13, 1); put(&o, 10, 1);
        FXR_CHECK_EQ_INT("CRLF end_header", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_OK);
        FXR_CHECK("CRLF body", g_pos[0].x == 10 * 65536 && g_pos[0].y == 13 * 65536 && g_pos[0].z == 10 * 65536);
    }
    /* CR-only header: only the CR ends end_header, 0x0A is data */
    {
        const char *h4 = "ply\rformat binary_little_endian 1.0\relement vertex 1\rproperty uchar x\rproperty uchar y\rproperty uchar z\rend_header\r";
        o.n = 0;
        put_str(&o, h4); put(&o, 10, 1); put(&o, 1, 1); put(&o, 2, 1);
        FXR_CHECK_EQ_INT("CR end_header", parse_lim(o.b, o.n, &default_lim, &m, &e), FXR_PLY_OK);
        FXR_CHECK("CR body", g_pos[0].x == 10 * 65536 && g_pos[0].y == 1 * 65536 && g_pos[0].z == 2 * 65536);
    }
}

/* ---- hosted messages --------------------------------------------------- */

static void write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fwrite(data, 1, n, f);
        fclose(f);
    }
}

FXR_TEST(ply_host_messages)
{
    NEED_DEFAULT_LIMITS();
    char path[64], err[512], want[600];
    fxr_host_mesh m;
    static bin o;
    const char *t = HDR VXYZ FACE "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n";
    snprintf(path, sizeof path, "/tmp/fxr_ply_test_%d.ply", (int)getpid());

    write_file(path, t, strlen(t));
    FXR_CHECK_EQ_INT("ascii error", fxr_host_ply_load(&m, path, err, sizeof err), 2);
    snprintf(want, sizeof want, "%s: line 13: face index out of range", path);
    if (strcmp(err, want) != 0)
        fxr_check_fail(__FILE__, __LINE__, "message \"%s\", expected \"%s\"", err, want);

    o.n = 0; o.be = 0;
    put_str(&o, "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
    put_f32(&o, 0); put_f32(&o, INFINITY); put_f32(&o, 0);
    write_file(path, o.b, o.n);
    FXR_CHECK_EQ_INT("binary error", fxr_host_ply_load(&m, path, err, sizeof err), 2);
    snprintf(want, sizeof want, "%s: byte %zu: NaN or infinite coordinate", path, o.n - 8);
    if (strcmp(err, want) != 0)
        fxr_check_fail(__FILE__, __LINE__, "message \"%s\", expected \"%s\"", err, want);

    /* a header that declares more vertices than the body could hold */
    t = HDR "element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n";
    write_file(path, t, strlen(t));
    FXR_CHECK_EQ_INT("huge count", fxr_host_ply_load(&m, path, err, sizeof err), 2);
    snprintf(want, sizeof want, "%s: line 3: truncated body (file ends before the declared data): 4000000000 vertices declared, the body has 6 bytes", path);
    if (strcmp(err, want) != 0)
        fxr_check_fail(__FILE__, __LINE__, "message \"%s\", expected \"%s\"", err, want);

    unlink(path);
    FXR_CHECK_EQ_INT("missing file", fxr_host_ply_load(&m, path, err, sizeof err), 2);
    snprintf(want, sizeof want, "%s: cannot open: No such file or directory", path);
    if (strcmp(err, want) != 0)
        fxr_check_fail(__FILE__, __LINE__, "message \"%s\", expected \"%s\"", err, want);
    FXR_CHECK("mesh empty after error", m.pos == NULL && m.nverts == 0);
}

/* Bytes this process has read through read() so far (/proc/self/io), or
   -1 when the kernel does not say. */
static long long bytes_read(void)
{
    FILE *f = fopen("/proc/self/io", "r");
    char line[128];
    long long v = -1;
    if (!f)
        return -1;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "rchar: %lld", &v) == 1)
            break;
    fclose(f);
    return v;
}

/* Loads path and returns how many bytes the load read (the /proc read
   itself is measured and subtracted). */
static long long load_cost(const char *path, fxr_host_mesh *m, char *err, size_t errlen, int *rc)
{
    long long a = bytes_read(), b = bytes_read(), c;
    *rc = fxr_host_ply_load(m, path, err, errlen);
    c = bytes_read();
    return a < 0 ? -1 : (c - b) - (b - a);
}

/* What is not a mesh is refused without reading it: a device (/dev/zero
   never ends), a large file that does not start as PLY, a header that
   never ends.  The bound: the first pieces the reader takes (4 KiB, then
   doubling) plus stdio's buffer. */
FXR_TEST(ply_host_stops_early)
{
    char path[64], err[512], want[600];
    fxr_host_mesh m;
    int rc;
    long long got;
    const long long first_piece = 64 * 1024;
    snprintf(path, sizeof path, "/tmp/fxr_ply_big_%d.ply", (int)getpid());

    /* 256 MiB of zeros (sparse): not PLY from byte 0 */
    FILE *f = fopen(path, "wb");
    FXR_CHECK("create the sparse file", f && ftruncate(fileno(f), 256L << 20) == 0);
    if (f)
        fclose(f);
    got = load_cost(path, &m, err, sizeof err, &rc);
    FXR_CHECK_EQ_INT("256 MiB of zeros: exit code", rc, 2);
    snprintf(want, sizeof want, "%s: line 1: not a PLY file (first line is not \"ply\")", path);
    if (strcmp(err, want) != 0)
        fxr_check_fail(__FILE__, __LINE__, "256 MiB of zeros: message \"%s\", expected \"%s\"", err, want);
    FXR_CHECK_GE("kernel reports bytes read (/proc/self/io)", got, 0);
    FXR_CHECK_LE("256 MiB of zeros: bytes read", got, first_piece);

    /* a PLY magic line, then 2 MiB of header lines that never end it */
    f = fopen(path, "wb");
    if (f) {
        fputs("ply\nformat ascii 1.0\n", f);
        for (int i = 0; i < (2 << 20) / 32; i++)
            fputs("comment 0123456789abcdef0123456\n", f);
        fputs("end_header\n", f);
        fclose(f);
    }
    got = load_cost(path, &m, err, sizeof err, &rc);
    FXR_CHECK_EQ_INT("2 MiB header: exit code", rc, 2);
    FXR_CHECK("2 MiB header: message names the bound", strstr(err, "no end_header in the first 1048576 bytes") != NULL);
    FXR_CHECK_LE("2 MiB header: bytes read", got, (1 << 20) + first_piece);
    unlink(path);

    /* a device: refused before reading anything */
    got = load_cost("/dev/zero", &m, err, sizeof err, &rc);
    FXR_CHECK_EQ_INT("/dev/zero: exit code", rc, 2);
    FXR_CHECK("/dev/zero: message", strcmp(err, "/dev/zero: cannot open: not a regular file (a device, FIFO or socket)") == 0);
    FXR_CHECK_LE("/dev/zero: bytes read", got, 0);
    /* a directory */
    rc = fxr_host_ply_load(&m, "/tmp", err, sizeof err);
    FXR_CHECK_EQ_INT("/tmp: exit code", rc, 2);
    FXR_CHECK("/tmp: message", strcmp(err, "/tmp: cannot open: a directory, not a regular file") == 0);
    FXR_CHECK("mesh empty after error", m.pos == NULL && m.nverts == 0);
}
