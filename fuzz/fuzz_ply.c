/* libFuzzer target for the freestanding PLY reader (and the triangulator
 * behind it).  Checks the reader's contract on every input, not just "no
 * crash": on error the counts are 0 and the error place lies inside the
 * buffer; on success the face offsets are monotonic, every index is below
 * the vertex count, and triangulation yields sum(n - 2) triangles.
 * Build and run: make fuzz-ply [FUZZ_SECONDS=60] (host_tests/fuzz_ply.mk).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "fxr/ply.h"
#include "fxr/mesh.h"

#define MAXV 1024
#define MAXF 1024
#define MAXI 8192
#define MAXP 64

static fxr_vec3 pos[MAXV], nrm[MAXV];
static uint8_t rgb[3 * MAXV];
static uint32_t fstart[MAXF + 1], fidx[MAXI];
static fxr_index tris[3 * MAXI];
static int32_t scratch[4 * MAXP];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fxr_ply_limits lim = { MAXV, MAXF, MAXI, MAXP };
    fxr_ply_mesh m;
    fxr_ply_info info;
    fxr_ply_error e;
    int rc, hrc;
    uint32_t f, k, nt = 0, want;

    hrc = fxr_ply_read_header(data, size, &info, &e);
    if (hrc != e.code || (hrc == FXR_PLY_OK && info.body_offset > size))
        abort();
    memset(&m, 0, sizeof m);
    m.pos = pos;
    m.normal = nrm;
    m.rgb = rgb;
    m.face_start = fstart;
    m.face_idx = fidx;
    rc = fxr_ply_parse(data, size, &lim, &m, &e);
    if (fxr_ply_strerror(rc) == NULL || e.code != rc)
        abort();
    if (rc != FXR_PLY_OK) {
        if (m.nverts || m.nfaces || m.nindices || m.has_normals || m.has_rgb || e.byte > size)
            abort();
        /* a header error must be the same from both entry points */
        if (hrc != FXR_PLY_OK && hrc != rc)
            abort();
        return 0;
    }
    if (hrc != FXR_PLY_OK || m.nverts != info.nverts || m.nfaces != info.nfaces)
        abort();
    /* the header's sizing promise to hosted callers */
    if (m.nindices > info.max_indices_bound || m.has_normals != info.has_normals || m.has_rgb != info.has_rgb)
        abort();
    /* tight limits (what small firmware passes): either the same mesh or a
       limit error, never anything else */
    {
        static fxr_vec3 pos2[8];
        static uint32_t fs2[9], fi2[24];
        fxr_ply_limits tight = { 8, 8, 24, 4 };
        fxr_ply_mesh t;
        fxr_ply_error e2;
        int rc2;
        memset(&t, 0, sizeof t);
        t.pos = pos2;
        t.face_start = fs2;
        t.face_idx = fi2;
        rc2 = fxr_ply_parse(data, size, &tight, &t, &e2);
        if (rc2 == FXR_PLY_OK) {
            if (t.nverts != m.nverts || t.nindices != m.nindices || t.has_normals || t.has_rgb ||
                memcmp(pos2, pos, sizeof(fxr_vec3) * t.nverts) != 0 || memcmp(fi2, fidx, 4u * t.nindices) != 0)
                abort();
        } else if (rc2 != FXR_PLY_E_TOO_MANY_VERTS && rc2 != FXR_PLY_E_TOO_MANY_FACES &&
                   rc2 != FXR_PLY_E_TOO_MANY_INDICES && rc2 != FXR_PLY_E_POLY_TOO_BIG) {
            abort();
        } else if (t.nverts || t.nfaces || t.nindices) {
            abort();
        }
    }
    if (m.face_start[0] != 0 || (m.nfaces && m.face_start[m.nfaces] != m.nindices))
        abort();
    for (f = 0; f < m.nfaces; f++) {
        if (m.face_start[f + 1] < m.face_start[f] + 3 || m.face_start[f + 1] - m.face_start[f] > MAXP)
            abort();
        for (k = m.face_start[f]; k < m.face_start[f + 1]; k++)
            if (m.face_idx[k] >= m.nverts)
                abort();
    }
    want = fxr_mesh_count_triangles(m.face_start, m.nfaces);
    if (want > MAXI)
        abort();
    if (m.nverts <= 65536u) {
        rc = fxr_mesh_triangulate(m.pos, m.nverts, m.face_start, m.face_idx, m.nfaces, tris, MAXI, &nt,
                                  scratch, 4 * MAXP);
        if (rc != FXR_OK || nt != want)
            abort();
        for (k = 0; k < 3u * nt; k++)
            if (tris[k] >= m.nverts)
                abort();
    }
    return 0;
}
