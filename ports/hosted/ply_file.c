/* PLY file -> fxr_host_mesh through the freestanding core reader.
 *
 * The whole file is read into memory (regular files only; the header is
 * checked as it arrives, so a file that is not PLY is refused after its
 * first bytes), the header is parsed first to size
 * the arrays (fxr_ply_read_header), then fxr_ply_parse fills them.  The
 * positions and normals arrive in Q16.16 and are converted to double
 * exactly (q / 65536), so the hosted mesh holds the same numbers the
 * firmware would: both renderers see identical geometry.
 */
#define _POSIX_C_SOURCE 200809L   /* fileno, fstat */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "fxr/ply.h"
#include "scene.h"

/* Largest polygon the hosted loader accepts (the core triangulator has its
   own limit, FXR_MESH_MAX_POLY). */
#define HOST_PLY_MAX_POLY 65536u
/* Longest header accepted: real headers are a few hundred bytes (comments
   included); a file still in its header after 1 MiB is not a mesh. */
#define HOST_PLY_MAX_HEADER ((size_t)1 << 20)
/* Largest file: the core's reader takes 32-bit offsets. */
#define HOST_PLY_MAX_FILE ((size_t)0xFFFFFFF0u)

static void ply_message(char *err, size_t errlen, const char *path, const fxr_ply_error *e);

/* Grows *buf to hold at least want bytes (+1). */
static int reserve(uint8_t **buf, size_t *cap, size_t want)
{
    uint8_t *nb;
    if (want <= *cap)
        return 0;
    nb = realloc(*buf, want + 1u);
    if (nb == NULL)
        return -1;
    *buf = nb;
    *cap = want;
    return 0;
}

/* Reads up to want - *n more bytes; returns 1 at the end of the file, 0
   when more may follow, -1 on a read error. */
static int read_more(FILE *f, uint8_t *buf, size_t *n, size_t want)
{
    while (*n < want) {
        size_t got = fread(buf + *n, 1, want - *n, f);
        *n += got;
        if (got == 0)
            return ferror(f) ? -1 : 1;
    }
    return 0;
}

/* Reads a PLY file whole.  Only regular files (a device such as /dev/zero
   never ends, a FIFO blocks).  The header is read first, in growing pieces
   that end at a line end, and checked as it arrives: a file that is not PLY
   is refused at its first bytes (nothing more is read), and a header still
   open after HOST_PLY_MAX_HEADER bytes is refused as well.  Then the body,
   up to the size the file has. */
static int read_all(const char *path, uint8_t **out, size_t *len, char *err, size_t errlen)
{
    const char *why;
    FILE *f = fxr_host_fopen_regular(path, &why);
    uint8_t *buf = NULL;
    size_t n = 0, cap = 0, want = 4096;
    struct stat st;
    fxr_ply_info info;
    fxr_ply_error e;
    int end = 0;
    *out = NULL;
    *len = 0;
    if (f == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, why);
        return 2;
    }
    if (fstat(fileno(f), &st) != 0) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        fclose(f);
        return 2;
    }
    if ((uint64_t)st.st_size > HOST_PLY_MAX_FILE) {   /* the core uses 32-bit offsets */
        snprintf(err, errlen, "%s: file larger than 4 GB", path);
        fclose(f);
        return 2;
    }
    for (;;) {
        size_t cut;
        int rc;
        if (reserve(&buf, &cap, want) != 0)
            goto oom;
        end = read_more(f, buf, &n, want);
        if (end < 0)
            goto read_error;
        /* a piece ends at a line end (a line cut in two could read as a
           different error than the whole line) unless the file ended */
        cut = n;
        if (!end)
            while (cut > 0 && buf[cut - 1] != '\n' && buf[cut - 1] != '\r')
                cut--;
        rc = fxr_ply_read_header(buf, cut, &info, &e);
        if (rc == FXR_PLY_OK)
            break;
        if (rc != FXR_PLY_E_HEADER_TRUNC || end) {
            ply_message(err, errlen, path, &e);
            free(buf);
            fclose(f);
            return 2;
        }
        if (n >= HOST_PLY_MAX_HEADER) {
            snprintf(err, errlen, "%s: no end_header in the first %u bytes (a PLY header is text of a few hundred bytes)",
                     path, (unsigned)HOST_PLY_MAX_HEADER);
            free(buf);
            fclose(f);
            return 2;
        }
        want = want * 2 < HOST_PLY_MAX_HEADER ? want * 2 : HOST_PLY_MAX_HEADER;
    }
    /* the body: the rest of the file (which may still grow while read) */
    while (!end) {
        size_t size = (size_t)st.st_size > n ? (size_t)st.st_size : n + 65536u;
        if (size > HOST_PLY_MAX_FILE) {
            snprintf(err, errlen, "%s: file larger than 4 GB", path);
            free(buf);
            fclose(f);
            return 2;
        }
        if (reserve(&buf, &cap, size) != 0)
            goto oom;
        end = read_more(f, buf, &n, size);
        if (end < 0)
            goto read_error;
        st.st_size = 0;
    }
    fclose(f);
    *out = buf;
    *len = n;
    return 0;
oom:
    snprintf(err, errlen, "%s: out of memory", path);
    free(buf);
    fclose(f);
    return 2;
read_error:
    snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
    free(buf);
    fclose(f);
    return 2;
}

static void ply_message(char *err, size_t errlen, const char *path, const fxr_ply_error *e)
{
    if (e->line != 0)
        snprintf(err, errlen, "%s: line %u: %s", path, (unsigned)e->line, fxr_ply_strerror(e->code));
    else
        snprintf(err, errlen, "%s: byte %u: %s", path, (unsigned)e->byte, fxr_ply_strerror(e->code));
}

int fxr_host_ply_load(fxr_host_mesh *m, const char *path, char *err, size_t errlen)
{
    uint8_t *buf = NULL;
    size_t len = 0, body;
    fxr_ply_info info;
    fxr_ply_error e;
    fxr_ply_limits lim;
    fxr_ply_mesh pm;
    uint32_t i;
    int rc;

    memset(m, 0, sizeof *m);
    memset(&pm, 0, sizeof pm);
    if (read_all(path, &buf, &len, err, errlen) != 0)
        return 2;
    if (fxr_ply_read_header(buf, len, &info, &e) != FXR_PLY_OK) {
        ply_message(err, errlen, path, &e);
        free(buf);
        return 2;
    }
    body = len - info.body_offset;
    /* A vertex row holds at least x, y, z (>= 1 byte each) and a face row a
       count and 3 indices: larger declared counts cannot fit the body, so
       say so instead of allocating for them. */
    if ((uint64_t)info.nverts > body / 3u + 1u || (uint64_t)info.nfaces > body / 4u + 1u) {
        bool v = (uint64_t)info.nverts > body / 3u + 1u;
        snprintf(err, errlen, "%s: line %u: %s: %u %s declared, the body has %zu bytes", path,
                 (unsigned)(v ? info.vertex_line : info.face_line), fxr_ply_strerror(FXR_PLY_E_BODY_TRUNC),
                 (unsigned)(v ? info.nverts : info.nfaces), v ? "vertices" : "faces", body);
        free(buf);
        return 2;
    }
    lim.max_verts = info.nverts ? info.nverts : 1u;
    lim.max_faces = info.nfaces;
    lim.max_indices = info.max_indices_bound;
    lim.max_poly = HOST_PLY_MAX_POLY;
    pm.pos = malloc(sizeof(fxr_vec3) * lim.max_verts);
    pm.normal = info.has_normals ? malloc(sizeof(fxr_vec3) * lim.max_verts) : NULL;
    pm.rgb = info.has_rgb ? malloc(3u * (size_t)lim.max_verts) : NULL;
    pm.uv = info.has_uv ? malloc(2u * sizeof(fxr_q16) * (size_t)lim.max_verts) : NULL;
    pm.face_start = malloc(sizeof(uint32_t) * ((size_t)lim.max_faces + 1u));
    pm.face_idx = malloc(sizeof(uint32_t) * ((size_t)lim.max_indices + 1u));
    if (pm.pos == NULL || (info.has_normals && pm.normal == NULL) || (info.has_rgb && pm.rgb == NULL) ||
        (info.has_uv && pm.uv == NULL) ||
        pm.face_start == NULL || pm.face_idx == NULL) {
        snprintf(err, errlen, "%s: out of memory", path);
        rc = 2;
        goto done;
    }
    if (fxr_ply_parse(buf, len, &lim, &pm, &e) != FXR_PLY_OK) {
        /* max_indices is the most a body of this size can hold, so
           reaching it means the lists are longer than the file */
        if (e.code == FXR_PLY_E_TOO_MANY_INDICES)
            e.code = FXR_PLY_E_BODY_TRUNC;
        ply_message(err, errlen, path, &e);
        rc = 2;
        goto done;
    }

    m->nverts = pm.nverts;
    m->nfaces = pm.nfaces;
    m->pos = malloc(sizeof *m->pos * (pm.nverts ? pm.nverts : 1u));
    if (pm.has_normals)
        m->normal = malloc(sizeof *m->normal * (pm.nverts ? pm.nverts : 1u));
    if (pm.has_rgb)
        m->color = malloc(sizeof *m->color * (pm.nverts ? pm.nverts : 1u));
    if (pm.has_uv)
        m->uv = malloc(sizeof *m->uv * (pm.nverts ? pm.nverts : 1u));
    if (m->pos == NULL || (pm.has_normals && m->normal == NULL) || (pm.has_rgb && m->color == NULL) ||
        (pm.has_uv && m->uv == NULL)) {
        snprintf(err, errlen, "%s: out of memory", path);
        fxr_host_mesh_free(m);
        rc = 2;
        goto done;
    }
    for (i = 0; i < pm.nverts; i++) {
        m->pos[i][0] = pm.pos[i].x / 65536.0;   /* Q16.16 -> double, exact */
        m->pos[i][1] = pm.pos[i].y / 65536.0;
        m->pos[i][2] = pm.pos[i].z / 65536.0;
        if (m->normal) {
            m->normal[i][0] = pm.normal[i].x / 65536.0;
            m->normal[i][1] = pm.normal[i].y / 65536.0;
            m->normal[i][2] = pm.normal[i].z / 65536.0;
        }
        if (m->uv) {
            m->uv[i][0] = pm.uv[2u * i] / 65536.0;
            m->uv[i][1] = pm.uv[2u * i + 1u] / 65536.0;
        }
        if (m->color) {
            m->color[i][0] = pm.rgb[3u * i];
            m->color[i][1] = pm.rgb[3u * i + 1u];
            m->color[i][2] = pm.rgb[3u * i + 2u];
        }
    }
    /* the face arrays move over as they are (shrunk to what was used) */
    m->face_start = pm.face_start;
    pm.face_start = NULL;
    {
        uint32_t *shrunk = realloc(pm.face_idx, sizeof(uint32_t) * ((size_t)pm.nindices + 1u));
        m->face_idx = shrunk ? shrunk : pm.face_idx;
        pm.face_idx = NULL;
    }
    rc = 0;
done:
    free(pm.pos);
    free(pm.normal);
    free(pm.rgb);
    free(pm.uv);
    free(pm.face_start);
    free(pm.face_idx);
    free(buf);
    return rc;
}
