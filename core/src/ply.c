/* PLY reader: header parser and body reader (see fxr/ply.h for the
 * accepted format, the number rules and the error contract).
 *
 * The header is parsed into a small fixed table (element and property
 * descriptors that point into the caller's buffer, no copies); the body is
 * then read element by element, property by property, through one reader
 * that hides ASCII tokens vs binary fields.  Nothing is written to the
 * output counts until the whole body has been read.
 */
#include "ply_internal.h"

enum { T_NONE = 0, T_CHAR, T_UCHAR, T_SHORT, T_USHORT, T_INT, T_UINT, T_FLOAT, T_DOUBLE };
static const uint8_t type_size[9] = { 0, 1, 1, 2, 2, 4, 4, 4, 8 };
static const int64_t type_min[9] = { 0, -128, 0, -32768, 0, -2147483647 - 1, 0, 0, 0 };
static const int64_t type_max[9] = { 0, 127, 255, 32767, 65535, 2147483647, 4294967295ll, 0, 0 };

enum { R_NONE = 0, R_X, R_Y, R_Z, R_NX, R_NY, R_NZ, R_RED, R_GREEN, R_BLUE, R_INDICES, R_U, R_V };
enum { K_OTHER = 0, K_VERTEX, K_FACE };

typedef struct {
    uint32_t name_off;     /* into buf */
    uint16_t name_len;
    uint8_t type;          /* scalar type, or list item type */
    uint8_t count_type;    /* T_NONE for a scalar, else the list count type */
    uint8_t role;          /* R_* */
    uint32_t line;         /* header line, for messages */
} ply_prop;

typedef struct {
    uint32_t name_off;
    uint16_t name_len;
    uint8_t kind;          /* K_* */
    uint32_t count;        /* declared rows */
    uint32_t line;
    uint16_t first_prop, nprops;
} ply_elem;

typedef struct {
    ply_elem elem[FXR_PLY_MAX_ELEMENTS];
    ply_prop prop[FXR_PLY_MAX_PROPERTIES];
    uint32_t nelem, nprop;
    int vertex, face;      /* element index, -1 if absent */
    bool has_normals, has_rgb, has_uv;
    uint8_t format;
    uint32_t body;         /* offset of the first body byte */
    uint32_t end_line;     /* line of end_header */
    uint32_t body_line;    /* first body line (ASCII) */
} ply_header;

static int fail(fxr_ply_error *err, int code, uint32_t line, size_t byte)
{
    if (err) {
        err->code = code;
        err->line = line;
        err->byte = byte > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)byte;
    }
    return code;
}

static bool tok_is(const uint8_t *buf, size_t off, size_t n, const char *s)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (s[i] == '\0' || buf[off + i] != (uint8_t)s[i])
            return false;
    return s[n] == '\0';
}

static uint8_t type_from_name(const uint8_t *buf, size_t off, size_t n)
{
    static const char *const names[16] = {
        "char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16",
        "int", "int32", "uint", "uint32", "float", "float32", "double", "float64"
    };
    uint8_t i;
    for (i = 0; i < 16; i++)
        if (tok_is(buf, off, n, names[i]))
            return (uint8_t)(T_CHAR + i / 2u);
    return T_NONE;
}

static bool same_name(const uint8_t *buf, uint32_t a, uint16_t alen, uint32_t b, uint16_t blen)
{
    uint16_t i;
    if (alen != blen)
        return false;
    for (i = 0; i < alen; i++)
        if (buf[a + i] != buf[b + i])
            return false;
    return true;
}

static uint8_t role_of(uint8_t kind, const uint8_t *buf, size_t off, size_t n)
{
    if (kind == K_VERTEX) {
        static const char *const names[9] = { "x", "y", "z", "nx", "ny", "nz", "red", "green", "blue" };
        uint8_t i;
        /* texture coordinates under their common names */
        static const char *const tex_u[4] = { "u", "s", "texture_u", "texture_s" };
        static const char *const tex_v[4] = { "v", "t", "texture_v", "texture_t" };
        for (i = 0; i < 9; i++)
            if (tok_is(buf, off, n, names[i]))
                return (uint8_t)(R_X + i);
        for (i = 0; i < 4; i++) {
            if (tok_is(buf, off, n, tex_u[i]))
                return R_U;
            if (tok_is(buf, off, n, tex_v[i]))
                return R_V;
        }
    } else if (kind == K_FACE) {
        if (tok_is(buf, off, n, "vertex_indices") || tok_is(buf, off, n, "vertex_index"))
            return R_INDICES;
    }
    return R_NONE;
}

#define MAX_TOK 6

static int parse_header(const uint8_t *buf, size_t len, ply_header *h, fxr_ply_error *err)
{
    size_t pos, i;
    uint32_t line = 1;
    bool cr_only, have_format = false;

    h->nelem = 0;
    h->nprop = 0;
    h->vertex = -1;
    h->face = -1;
    h->has_normals = false;
    h->has_rgb = false;
    h->has_uv = false;
    h->format = FXR_PLY_ASCII;
    h->body = 0;

    if (buf == NULL && len != 0)
        return fail(err, FXR_PLY_E_ARG, 0, 0);
    if (len < 3 || buf[0] != 'p' || buf[1] != 'l' || buf[2] != 'y') {
        /* "pl" alone is a cut-off magic, anything else is not PLY */
        if (len < 3 && len > 0 && buf[0] == 'p' && (len < 2 || buf[1] == 'l'))
            return fail(err, FXR_PLY_E_HEADER_TRUNC, 1, len);
        return fail(err, FXR_PLY_E_MAGIC, 1, 0);
    }
    i = 3;
    while (i < len && (buf[i] == ' ' || buf[i] == '\t'))
        i++;
    if (i == len)
        return fail(err, FXR_PLY_E_HEADER_TRUNC, 1, len);
    if (buf[i] != '\n' && buf[i] != '\r')
        return fail(err, FXR_PLY_E_MAGIC, 1, i);
    cr_only = buf[i] == '\r' && (i + 1 >= len || buf[i + 1] != '\n');
    pos = (buf[i] == '\r' && i + 1 < len && buf[i + 1] == '\n') ? i + 2 : i + 1;
    line = 2;

    for (;;) {
        size_t e = pos, next, ts[MAX_TOK], tl[MAX_TOK];
        uint32_t nt = 0;
        bool terminated;

        if (pos >= len)
            return fail(err, FXR_PLY_E_HEADER_TRUNC, line, len);
        while (e < len && buf[e] != '\n' && buf[e] != '\r')
            e++;
        terminated = e < len;
        if (!terminated)
            next = len;
        else if (buf[e] == '\r' && e + 1 < len && buf[e + 1] == '\n')
            next = e + 2;
        else
            next = e + 1;

        /* tokens split on spaces and tabs */
        i = pos;
        while (i < e) {
            size_t t0;
            while (i < e && (buf[i] == ' ' || buf[i] == '\t'))
                i++;
            if (i == e)
                break;
            t0 = i;
            while (i < e && buf[i] != ' ' && buf[i] != '\t')
                i++;
            if (nt == 0 && (tok_is(buf, t0, i - t0, "comment") || tok_is(buf, t0, i - t0, "obj_info"))) {
                nt = 1;
                ts[0] = t0;
                tl[0] = i - t0;
                break;   /* free text, any bytes */
            }
            if (nt == MAX_TOK)
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, t0);
            ts[nt] = t0;
            tl[nt] = i - t0;
            nt++;
        }
        if (nt == 0) {
            /* blank line: allowed, but not a header that just stops */
            if (!terminated)
                return fail(err, FXR_PLY_E_HEADER_TRUNC, line, len);
            pos = next;
            line++;
            continue;
        }
        if (tok_is(buf, ts[0], tl[0], "comment") || tok_is(buf, ts[0], tl[0], "obj_info")) {
            if (!terminated)
                return fail(err, FXR_PLY_E_HEADER_TRUNC, line, len);
            pos = next;
            line++;
            continue;
        }
        for (i = pos; i < e; i++)
            if (buf[i] != '\t' && (buf[i] < 0x20 || buf[i] > 0x7E))
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, i);

        if (tok_is(buf, ts[0], tl[0], "end_header")) {
            if (nt != 1)
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[1]);
            h->end_line = line;
            h->body_line = line + 1;
            if (!terminated)
                h->body = (uint32_t)len;
            else if (buf[e] == '\r' && cr_only)
                h->body = (uint32_t)(e + 1);
            else
                h->body = (uint32_t)next;
            break;
        }
        if (!terminated)
            return fail(err, FXR_PLY_E_HEADER_TRUNC, line, len);

        if (tok_is(buf, ts[0], tl[0], "format")) {
            if (nt != 3 || have_format)
                return fail(err, FXR_PLY_E_FORMAT, line, ts[0]);
            if (tok_is(buf, ts[1], tl[1], "ascii"))
                h->format = FXR_PLY_ASCII;
            else if (tok_is(buf, ts[1], tl[1], "binary_little_endian"))
                h->format = FXR_PLY_BINARY_LE;
            else if (tok_is(buf, ts[1], tl[1], "binary_big_endian"))
                h->format = FXR_PLY_BINARY_BE;
            else
                return fail(err, FXR_PLY_E_FORMAT, line, ts[1]);
            if (!tok_is(buf, ts[2], tl[2], "1.0") && !tok_is(buf, ts[2], tl[2], "1"))
                return fail(err, FXR_PLY_E_FORMAT, line, ts[2]);
            have_format = true;
        } else if (tok_is(buf, ts[0], tl[0], "element")) {
            ply_elem *el;
            uint64_t c = 0;
            uint32_t k;
            if (nt != 3 || tl[1] > 0xFFFFu)
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[0]);
            for (i = 0; i < tl[2]; i++) {
                uint8_t d = buf[ts[2] + i];
                if (d < '0' || d > '9')
                    return fail(err, FXR_PLY_E_COUNT, line, ts[2]);
                c = c * 10u + (uint64_t)(d - '0');
                if (c > 0xFFFFFFFFull)
                    return fail(err, FXR_PLY_E_COUNT, line, ts[2]);
            }
            if (h->nelem == FXR_PLY_MAX_ELEMENTS)
                return fail(err, FXR_PLY_E_HEADER_LIMIT, line, ts[0]);
            for (k = 0; k < h->nelem; k++)
                if (same_name(buf, h->elem[k].name_off, h->elem[k].name_len, (uint32_t)ts[1], (uint16_t)tl[1]))
                    return fail(err, FXR_PLY_E_DUPLICATE, line, ts[1]);
            el = &h->elem[h->nelem];
            el->name_off = (uint32_t)ts[1];
            el->name_len = (uint16_t)tl[1];
            el->count = (uint32_t)c;
            el->line = line;
            el->first_prop = (uint16_t)h->nprop;
            el->nprops = 0;
            el->kind = K_OTHER;
            if (tok_is(buf, ts[1], tl[1], "vertex")) {
                el->kind = K_VERTEX;
                h->vertex = (int)h->nelem;
            } else if (tok_is(buf, ts[1], tl[1], "face")) {
                el->kind = K_FACE;
                h->face = (int)h->nelem;
            }
            h->nelem++;
        } else if (tok_is(buf, ts[0], tl[0], "property")) {
            ply_elem *el;
            ply_prop *p;
            uint32_t k, name;
            uint8_t ct = T_NONE, it;
            if (h->nelem == 0)
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[0]);
            el = &h->elem[h->nelem - 1];
            if (nt >= 2 && tok_is(buf, ts[1], tl[1], "list")) {
                if (nt != 5)
                    return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[0]);
                ct = type_from_name(buf, ts[2], tl[2]);
                if (ct == T_NONE || ct == T_FLOAT || ct == T_DOUBLE)
                    return fail(err, FXR_PLY_E_TYPE, line, ts[2]);
                it = type_from_name(buf, ts[3], tl[3]);
                if (it == T_NONE)
                    return fail(err, FXR_PLY_E_TYPE, line, ts[3]);
                name = 4;
            } else {
                if (nt != 3)
                    return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[0]);
                it = type_from_name(buf, ts[1], tl[1]);
                if (it == T_NONE)
                    return fail(err, FXR_PLY_E_TYPE, line, ts[1]);
                name = 2;
            }
            if (tl[name] > 0xFFFFu)
                return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[name]);
            if (h->nprop == FXR_PLY_MAX_PROPERTIES)
                return fail(err, FXR_PLY_E_HEADER_LIMIT, line, ts[0]);
            for (k = el->first_prop; k < h->nprop; k++)
                if (same_name(buf, h->prop[k].name_off, h->prop[k].name_len, (uint32_t)ts[name], (uint16_t)tl[name]))
                    return fail(err, FXR_PLY_E_DUPLICATE, line, ts[name]);
            p = &h->prop[h->nprop];
            p->name_off = (uint32_t)ts[name];
            p->name_len = (uint16_t)tl[name];
            p->type = it;
            p->count_type = ct;
            p->line = line;
            p->role = role_of(el->kind, buf, ts[name], tl[name]);
            for (k = el->first_prop; k < h->nprop; k++)
                if (p->role == R_INDICES && h->prop[k].role == R_INDICES)
                    return fail(err, FXR_PLY_E_DUPLICATE, line, ts[name]);
            if (p->role == R_INDICES && (ct == T_NONE || it == T_FLOAT || it == T_DOUBLE))
                return fail(err, FXR_PLY_E_PROP_KIND, line, ts[name]);
            if (p->role != R_NONE && p->role != R_INDICES && ct != T_NONE)
                return fail(err, FXR_PLY_E_PROP_KIND, line, ts[name]);
            h->nprop++;
            el->nprops++;
        } else {
            return fail(err, FXR_PLY_E_HEADER_SYNTAX, line, ts[0]);
        }
        pos = next;
        line++;
    }

    if (!have_format)
        return fail(err, FXR_PLY_E_FORMAT, h->end_line, h->body);
    if (h->vertex >= 0) {
        const ply_elem *el = &h->elem[h->vertex];
        uint32_t k, seen = 0;   /* bit r set when role r is present */
        for (k = el->first_prop; k < (uint32_t)el->first_prop + el->nprops; k++) {
            /* a second texture coordinate of the same role (u and s, say):
               the first one is used, the others skipped */
            uint8_t r = h->prop[k].role;
            if ((r == R_U || r == R_V) && (seen & (1u << r)))
                h->prop[k].role = R_NONE;
            seen |= 1u << h->prop[k].role;
        }
        if ((seen & ((1u << R_X) | (1u << R_Y) | (1u << R_Z))) != ((1u << R_X) | (1u << R_Y) | (1u << R_Z)))
            return fail(err, FXR_PLY_E_NO_XYZ, el->line, el->name_off);
        h->has_normals = (seen & ((1u << R_NX) | (1u << R_NY) | (1u << R_NZ))) == ((1u << R_NX) | (1u << R_NY) | (1u << R_NZ));
        h->has_rgb = (seen & ((1u << R_RED) | (1u << R_GREEN) | (1u << R_BLUE))) == ((1u << R_RED) | (1u << R_GREEN) | (1u << R_BLUE));
        h->has_uv = (seen & ((1u << R_U) | (1u << R_V))) == ((1u << R_U) | (1u << R_V));
        /* an incomplete normal, colour or texture coordinate set is just skipped */
        for (k = el->first_prop; k < (uint32_t)el->first_prop + el->nprops; k++) {
            uint8_t r = h->prop[k].role;
            if ((!h->has_normals && r >= R_NX && r <= R_NZ) || (!h->has_rgb && r >= R_RED && r <= R_BLUE) ||
                (!h->has_uv && (r == R_U || r == R_V)))
                h->prop[k].role = R_NONE;
        }
    }
    if (h->face >= 0) {
        const ply_elem *el = &h->elem[h->face];
        uint32_t k;
        bool found = false;
        for (k = el->first_prop; k < (uint32_t)el->first_prop + el->nprops; k++)
            found = found || h->prop[k].role == R_INDICES;
        if (!found)
            return fail(err, FXR_PLY_E_NO_INDICES, el->line, el->name_off);
    }
    return FXR_PLY_OK;
}

int fxr_ply_read_header(const uint8_t *buf, size_t len, fxr_ply_info *info, fxr_ply_error *err)
{
    ply_header h;
    int rc;
    if (info == NULL)
        return fail(err, FXR_PLY_E_ARG, 0, 0);
    info->format = FXR_PLY_ASCII;
    info->has_normals = info->has_rgb = info->has_faces = info->has_uv = false;
    info->nverts = info->nfaces = info->body_offset = info->max_indices_bound = 0;
    info->vertex_line = info->face_line = 0;
    if (len > 0xFFFFFFFEu)   /* offsets are 32-bit */
        return fail(err, FXR_PLY_E_ARG, 0, 0);
    rc = parse_header(buf, len, &h, err);
    if (rc != FXR_PLY_OK)
        return rc;
    info->format = h.format;
    info->has_normals = h.has_normals;
    info->has_rgb = h.has_rgb;
    info->has_uv = h.has_uv;
    info->body_offset = h.body;
    if (h.vertex >= 0) {
        info->nverts = h.elem[h.vertex].count;
        info->vertex_line = h.elem[h.vertex].line;
    }
    if (h.face >= 0) {
        const ply_elem *el = &h.elem[h.face];
        uint32_t k, body = (uint32_t)(len - h.body);
        info->has_faces = true;
        info->nfaces = el->count;
        info->face_line = el->line;
        for (k = el->first_prop; k < (uint32_t)el->first_prop + el->nprops; k++)
            if (h.prop[k].role == R_INDICES)
                info->max_indices_bound = h.format == FXR_PLY_ASCII ? body / 2u + 1u : body / type_size[h.prop[k].type];
    }
    if (err) {
        err->code = FXR_PLY_OK;
        err->line = 0;
        err->byte = 0;
    }
    return FXR_PLY_OK;
}

/* ---- body ---------------------------------------------------------- */

typedef struct {
    const uint8_t *buf;
    size_t len, pos;
    size_t last;          /* start of the field read last (for messages) */
    uint32_t line;        /* ASCII: line of pos */
    uint8_t format;
    fxr_ply_error *err;
} reader;

/* What the caller wants from a field. */
enum { W_SKIP = 0, W_INT, W_Q16, W_COLOR };

typedef struct {
    int64_t i;            /* W_INT */
    fxr_q16 q;            /* W_Q16 */
    uint8_t c;            /* W_COLOR */
} value;

static int rd_fail(reader *r, int code, size_t at)
{
    return fail(r->err, code, r->format == FXR_PLY_ASCII ? r->line : 0u, at);
}

static uint8_t color_from_q16(fxr_q16 q)
{
    int64_t c = ((int64_t)q * 255 + 32768) >> 16;   /* Q16.16 in [0,1] -> 0..255, rounded */
    return (uint8_t)(c < 0 ? 0 : c > 255 ? 255 : c);
}

/* Converts an integer field value to what is wanted. */
static int want_int(reader *r, int64_t v, uint8_t type, int want, value *out, size_t at)
{
    if (v < type_min[type] || v > type_max[type])
        return rd_fail(r, FXR_PLY_E_VALUE_RANGE, at);
    if (want == W_INT) {
        out->i = v;
    } else if (want == W_Q16) {
        if (v < -32768 || v > 32767)
            return rd_fail(r, FXR_PLY_E_Q16_RANGE, at);
        out->q = (fxr_q16)(v * 65536);
    } else if (want == W_COLOR) {
        if (v < 0 || v > 255)
            return rd_fail(r, FXR_PLY_E_VALUE_RANGE, at);
        out->c = (uint8_t)v;
    }
    return FXR_PLY_OK;
}

/* Converts a float conversion result (rc from ply_num.c) to what is
   wanted: colours saturate, skipped fields only need a finite value (or
   any value for ASCII skipped fields: rc is never NOT_FINITE there). */
static int want_float(reader *r, int rc, fxr_q16 q, bool neg, int want, value *out, size_t at)
{
    if (want == W_COLOR) {
        if (rc == FXR_PLY_E_Q16_RANGE)
            q = neg ? FXR_Q16_MIN : FXR_Q16_MAX;
        else if (rc != FXR_PLY_OK)
            return rd_fail(r, rc, at);
        out->c = color_from_q16(q);
        return FXR_PLY_OK;
    }
    if (want == W_SKIP)
        return rc == FXR_PLY_E_NUMBER ? rd_fail(r, rc, at) : FXR_PLY_OK;
    if (rc != FXR_PLY_OK)
        return rd_fail(r, rc, at);
    out->q = q;
    return FXR_PLY_OK;
}

static int read_ascii(reader *r, uint8_t type, int want, value *out)
{
    const uint8_t *b = r->buf;
    size_t t0;
    /* whitespace, counting line ends (CRLF = one) */
    while (r->pos < r->len) {
        uint8_t c = b[r->pos];
        if (c == '\n') {
            r->line++;
        } else if (c == '\r') {
            if (!(r->pos + 1 < r->len && b[r->pos + 1] == '\n'))
                r->line++;
        } else if (c != ' ' && c != '\t' && c != '\f' && c != '\v') {
            break;
        }
        r->pos++;
    }
    if (r->pos == r->len) {
        /* report the file's last line, not the empty one after its final
           line end */
        if (r->len > 0 && (b[r->len - 1] == '\n' || b[r->len - 1] == '\r') && r->line > 1)
            r->line--;
        return rd_fail(r, FXR_PLY_E_BODY_TRUNC, r->pos);
    }
    t0 = r->pos;
    r->last = t0;
    while (r->pos < r->len) {
        uint8_t c = b[r->pos];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v')
            break;
        r->pos++;
    }
    if (type == T_FLOAT || type == T_DOUBLE) {
        fxr_q16 q = 0;
        bool neg = false;
        int rc = fxr_ply_dec_q16(b + t0, r->pos - t0, &q, &neg);
        return want_float(r, rc, q, neg, want, out, t0);
    } else {
        int64_t v = 0;
        int rc = fxr_ply_dec_int(b + t0, r->pos - t0, &v);
        if (rc != FXR_PLY_OK)
            return rd_fail(r, rc, t0);
        return want_int(r, v, type, want, out, t0);
    }
}

static int read_binary(reader *r, uint8_t type, int want, value *out)
{
    size_t n = type_size[type], at = r->pos, k;
    uint64_t u = 0;
    r->last = at;
    if (r->len - r->pos < n)
        return rd_fail(r, FXR_PLY_E_BODY_TRUNC, at);
    for (k = 0; k < n; k++) {
        size_t j = r->format == FXR_PLY_BINARY_LE ? n - 1u - k : k;   /* most significant first */
        u = (u << 8) | r->buf[at + j];
    }
    r->pos += n;
    if (type == T_FLOAT || type == T_DOUBLE) {
        fxr_q16 q = 0;
        bool neg = false;
        int rc = type == T_FLOAT ? fxr_ply_f32_q16((uint32_t)u, &q, &neg) : fxr_ply_f64_q16(u, &q, &neg);
        if (want == W_SKIP)
            return FXR_PLY_OK;   /* unread field: any bits */
        return want_float(r, rc, q, neg, want, out, at);
    } else {
        int64_t v;
        switch (type) {
        case T_CHAR: v = (int64_t)(int8_t)(uint8_t)u; break;
        case T_SHORT: v = (int64_t)(int16_t)(uint16_t)u; break;
        case T_INT: v = (int64_t)(int32_t)(uint32_t)u; break;
        default: v = (int64_t)u; break;
        }
        return want_int(r, v, type, want, out, at);
    }
}

static int read_field(reader *r, uint8_t type, int want, value *out)
{
    return r->format == FXR_PLY_ASCII ? read_ascii(r, type, want, out) : read_binary(r, type, want, out);
}

static void clear_out(fxr_ply_mesh *out)
{
    out->nverts = 0;
    out->nfaces = 0;
    out->nindices = 0;
    out->has_normals = false;
    out->has_rgb = false;
    out->has_uv = false;
}

int fxr_ply_parse(const uint8_t *buf, size_t len, const fxr_ply_limits *lim,
                  fxr_ply_mesh *out, fxr_ply_error *err)
{
    ply_header h;
    reader r;
    value v;
    uint32_t e, nidx = 0, nv_decl = 0;
    bool want_normals, want_rgb, want_uv;
    int rc;

    if (out == NULL)
        return fail(err, FXR_PLY_E_ARG, 0, 0);
    clear_out(out);
    if (lim == NULL || out->pos == NULL || lim->max_verts == 0 || lim->max_poly < 3 || len > 0xFFFFFFFEu)
        return fail(err, FXR_PLY_E_ARG, 0, 0);
    rc = parse_header(buf, len, &h, err);
    if (rc != FXR_PLY_OK)
        return rc;
    if (h.vertex >= 0) {
        nv_decl = h.elem[h.vertex].count;
        if (nv_decl > lim->max_verts)
            return fail(err, FXR_PLY_E_TOO_MANY_VERTS, h.elem[h.vertex].line, h.elem[h.vertex].name_off);
    }
    if (h.face >= 0) {
        if (h.elem[h.face].count > lim->max_faces)
            return fail(err, FXR_PLY_E_TOO_MANY_FACES, h.elem[h.face].line, h.elem[h.face].name_off);
        if (out->face_start == NULL || (out->face_idx == NULL && lim->max_indices > 0))
            return fail(err, FXR_PLY_E_ARG, 0, 0);
    }
    if (out->face_start != NULL)
        out->face_start[0] = 0;
    want_normals = h.has_normals && out->normal != NULL;
    want_rgb = h.has_rgb && out->rgb != NULL;
    want_uv = h.has_uv && out->uv != NULL;

    r.buf = buf;
    r.len = len;
    r.pos = h.body;
    r.line = h.body_line;
    r.format = h.format;
    r.err = err;
    r.last = h.body;
    v.i = 0;
    v.q = 0;
    v.c = 0;

    for (e = 0; e < h.nelem; e++) {
        const ply_elem *el = &h.elem[e];
        /* faces are only stored when there are vertices to index */
        uint8_t kind = (el->kind == K_FACE && h.vertex < 0) ? K_OTHER : el->kind;
        uint32_t row;
        for (row = 0; row < el->count; row++) {
            uint32_t k;
            for (k = el->first_prop; k < (uint32_t)el->first_prop + el->nprops; k++) {
                const ply_prop *p = &h.prop[k];
                uint8_t role = kind == K_OTHER ? (uint8_t)R_NONE : p->role;
                if (p->count_type == T_NONE) {
                    int want = W_SKIP;
                    if (role >= R_X && role <= R_Z)
                        want = W_Q16;
                    else if (role >= R_NX && role <= R_NZ && want_normals)
                        want = W_Q16;
                    else if (role >= R_RED && role <= R_BLUE && want_rgb)
                        want = W_COLOR;
                    else if ((role == R_U || role == R_V) && want_uv)
                        want = W_Q16;
                    rc = read_field(&r, p->type, want, &v);
                    if (rc != FXR_PLY_OK)
                        goto failed;
                    switch (want == W_SKIP ? R_NONE : role) {
                    case R_X: out->pos[row].x = v.q; break;
                    case R_Y: out->pos[row].y = v.q; break;
                    case R_Z: out->pos[row].z = v.q; break;
                    case R_NX: out->normal[row].x = v.q; break;
                    case R_NY: out->normal[row].y = v.q; break;
                    case R_NZ: out->normal[row].z = v.q; break;
                    case R_RED: out->rgb[3u * row] = v.c; break;
                    case R_GREEN: out->rgb[3u * row + 1u] = v.c; break;
                    case R_BLUE: out->rgb[3u * row + 2u] = v.c; break;
                    case R_U: out->uv[2u * row] = v.q; break;
                    case R_V: out->uv[2u * row + 1u] = v.q; break;
                    default: break;
                    }
                } else {
                    size_t at;
                    uint32_t n, j;
                    rc = read_field(&r, p->count_type, W_INT, &v);
                    if (rc != FXR_PLY_OK)
                        goto failed;
                    at = r.last;
                    if (v.i < 0) {
                        rc = rd_fail(&r, FXR_PLY_E_VALUE_RANGE, at);
                        goto failed;
                    }
                    n = (uint32_t)v.i;
                    if (role == R_INDICES) {
                        if (n < 3u) {
                            rc = rd_fail(&r, FXR_PLY_E_POLY_TOO_SMALL, at);
                            goto failed;
                        }
                        if (n > lim->max_poly) {
                            rc = rd_fail(&r, FXR_PLY_E_POLY_TOO_BIG, at);
                            goto failed;
                        }
                        if (n > lim->max_indices - nidx) {
                            rc = rd_fail(&r, FXR_PLY_E_TOO_MANY_INDICES, at);
                            goto failed;
                        }
                        for (j = 0; j < n; j++) {
                            rc = read_field(&r, p->type, W_INT, &v);
                            if (rc != FXR_PLY_OK)
                                goto failed;
                            if (v.i < 0 || v.i >= (int64_t)nv_decl) {
                                rc = rd_fail(&r, FXR_PLY_E_INDEX_RANGE, r.last);
                                goto failed;
                            }
                            out->face_idx[nidx++] = (uint32_t)v.i;
                        }
                        out->face_start[row + 1u] = nidx;
                    } else if (r.format != FXR_PLY_ASCII) {
                        /* binary skip in one step: n * size bytes must be there */
                        uint64_t bytes = (uint64_t)n * type_size[p->type];
                        if (bytes > r.len - r.pos) {
                            rc = rd_fail(&r, FXR_PLY_E_BODY_TRUNC, r.pos);
                            goto failed;
                        }
                        r.pos += (size_t)bytes;
                    } else {
                        /* each item consumes a token, so this ends at the
                           end of the buffer at the latest */
                        for (j = 0; j < n; j++) {
                            rc = read_field(&r, p->type, W_SKIP, &v);
                            if (rc != FXR_PLY_OK)
                                goto failed;
                        }
                    }
                }
            }
        }
    }
    if (h.vertex < 0) {
        rc = fail(err, FXR_PLY_E_NO_VERTEX, h.end_line, h.body);
        goto failed;
    }
    out->nverts = nv_decl;
    out->nfaces = h.face >= 0 ? h.elem[h.face].count : 0u;
    out->nindices = nidx;
    out->has_normals = want_normals;
    out->has_rgb = want_rgb;
    out->has_uv = want_uv;
    if (err) {
        err->code = FXR_PLY_OK;
        err->line = 0;
        err->byte = 0;
    }
    return FXR_PLY_OK;

failed:
    clear_out(out);
    return rc;
}

const char *fxr_ply_strerror(int code)
{
    switch (code) {
    case FXR_PLY_OK: return "no error";
    case FXR_PLY_E_ARG: return "invalid arguments (missing output array or zero limit)";
    case FXR_PLY_E_MAGIC: return "not a PLY file (first line is not \"ply\")";
    case FXR_PLY_E_HEADER_TRUNC: return "truncated header (no end_header)";
    case FXR_PLY_E_HEADER_SYNTAX: return "malformed header line";
    case FXR_PLY_E_FORMAT: return "missing, repeated or unknown format line";
    case FXR_PLY_E_TYPE: return "unknown property type (or non-integer list count type)";
    case FXR_PLY_E_COUNT: return "element count is not a 32-bit unsigned number";
    case FXR_PLY_E_HEADER_LIMIT: return "too many elements or properties in the header";
    case FXR_PLY_E_DUPLICATE: return "element or property declared twice";
    case FXR_PLY_E_NO_VERTEX: return "no vertex element";
    case FXR_PLY_E_NO_XYZ: return "vertex element lacks x, y or z";
    case FXR_PLY_E_NO_INDICES: return "face element lacks a vertex_indices list";
    case FXR_PLY_E_PROP_KIND: return "property has the wrong kind (list vs scalar, float indices)";
    case FXR_PLY_E_TOO_MANY_VERTS: return "more vertices than the limit";
    case FXR_PLY_E_TOO_MANY_FACES: return "more faces than the limit";
    case FXR_PLY_E_TOO_MANY_INDICES: return "more face indices than the limit";
    case FXR_PLY_E_POLY_TOO_BIG: return "polygon larger than the limit";
    case FXR_PLY_E_POLY_TOO_SMALL: return "polygon with fewer than 3 vertices";
    case FXR_PLY_E_BODY_TRUNC: return "truncated body (file ends before the declared data)";
    case FXR_PLY_E_NUMBER: return "not a number of the property's type";
    case FXR_PLY_E_VALUE_RANGE: return "value outside its type's range";
    case FXR_PLY_E_Q16_RANGE: return "coordinate outside the Q16.16 range [-32768, 32768)";
    case FXR_PLY_E_NOT_FINITE: return "NaN or infinite coordinate";
    case FXR_PLY_E_INDEX_RANGE: return "face index out of range";
    default: return "unknown error";
    }
}
