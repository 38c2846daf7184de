/* fxr PLY reader: a byte buffer in, an indexed polygon mesh out.
 *
 * Freestanding (no libc, no heap): the caller passes the whole file as a
 * buffer (it may be in flash) and output arrays with hard limits on every
 * count.  Two calls:
 *   fxr_ply_read_header()  parses the header only and reports the declared
 *                          counts, so a hosted caller can size its arrays;
 *   fxr_ply_parse()        reads header + body into the caller's arrays.
 *
 * Accepted (the PLY 1.0 format as written by Greg Turk's ply.c, plus what
 * real files do):
 *   - format ascii / binary_little_endian / binary_big_endian, version 1.0;
 *   - scalar types char int8 uchar uint8 short int16 ushort uint16 int int32
 *     uint uint32 float float32 double float64;
 *   - list properties with any integer count type and any item type;
 *   - any other elements and properties (skipped, lists included);
 *   - comment / obj_info lines anywhere in the header, blank header lines,
 *     spaces and tabs anywhere between tokens;
 *   - LF, CRLF or bare-CR line ends, mixed.  The body of a binary file
 *     starts right after end_header's line end: "\r\n" counts as one line
 *     end (assimp writes LF headers whose end_header alone ends in CRLF)
 *     unless the magic line ended in a bare CR, in which case only the CR
 *     is consumed (the first body byte may then be 0x0A);
 *   - elements in any order (face before vertex: index range checks use the
 *     vertex count declared in the header, which is known before the body);
 *   - elements with zero rows;
 *   - data after the last declared element is ignored (RPly's example file
 *     has an extra face row).
 *
 * Interpreted properties: vertex x y z (required), nx ny nz (all three, or
 * ignored), red green blue (all three, or ignored; integer types must hold
 * 0..255, float types are scaled from [0, 1] to 0..255, rounded, clamped);
 * texture coordinates u v, s t, texture_u texture_v or texture_s texture_t
 * (a pair, or ignored; when a file has several, the first u-like and the
 * first v-like property are used, the others skipped; Q16.16 as positions);
 * face vertex_indices or vertex_index (a list with an integer item type;
 * polygons of 3 or more vertices).  Other vertex/face properties (alpha,
 * confidence, per-face texcoord lists...) are skipped.
 *
 * Numbers: positions and normals become Q16.16.  Float and double fields
 * are converted from their IEEE-754 bits with integer arithmetic, ASCII
 * decimals by exact decimal arithmetic; both round to the nearest Q16.16
 * value with ties toward +inf (the fxr rounding rule), so an ASCII file and
 * its binary twin give the same mesh whenever their values agree to 2^-17.
 * A value outside [-32768, 32768 - 2^-16] is an error (FXR_PLY_E_Q16_RANGE),
 * NaN and infinities are FXR_PLY_E_NOT_FINITE.
 *
 * Errors: every malformed input gives one specific code plus its place: the
 * 1-based line for the header and for ASCII bodies, the byte offset (from
 * the start of the buffer) for binary bodies.  The parser reads only
 * buf[0 .. len), every loop consumes input or counts down a declared count
 * bounded by the buffer, and on any error the output counts are 0.
 */
#ifndef FXR_PLY_H
#define FXR_PLY_H

#include <stddef.h>
#include <stdint.h>
#include <stdbool.h>
#include "fxr/vec.h"

/** Elements a header may declare (vertex, face and up to 14 others).
    Values 2..255, default 16; more is FXR_PLY_E_HEADER_LIMIT. */
#ifndef FXR_PLY_MAX_ELEMENTS
#define FXR_PLY_MAX_ELEMENTS 16
#endif
/** Properties a header may declare, over all elements.  Values 3..65535,
    default 64 (each costs 16 bytes of stack in the parser; with the
    defaults fxr_ply_parse needs about 1.7 KB of stack on Cortex-M4). */
#ifndef FXR_PLY_MAX_PROPERTIES
#define FXR_PLY_MAX_PROPERTIES 64
#endif
#if FXR_PLY_MAX_ELEMENTS < 2 || FXR_PLY_MAX_ELEMENTS > 255
#error "FXR_PLY_MAX_ELEMENTS must be 2..255"
#endif
#if FXR_PLY_MAX_PROPERTIES < 3 || FXR_PLY_MAX_PROPERTIES > 65535
#error "FXR_PLY_MAX_PROPERTIES must be 3..65535"
#endif

enum {
    FXR_PLY_OK = 0,
    FXR_PLY_E_ARG,             /* NULL buffer / output array, zero limit */
    FXR_PLY_E_MAGIC,           /* first line is not "ply" (empty file too) */
    FXR_PLY_E_HEADER_TRUNC,    /* buffer ends before end_header */
    FXR_PLY_E_HEADER_SYNTAX,   /* unknown keyword, wrong token count, bytes that are not text */
    FXR_PLY_E_FORMAT,          /* format line missing, repeated, unknown, bad version */
    FXR_PLY_E_TYPE,            /* unknown type name; list count type not an integer type */
    FXR_PLY_E_COUNT,           /* element count not a decimal that fits 32 bits */
    FXR_PLY_E_HEADER_LIMIT,    /* more elements/properties than FXR_PLY_MAX_* */
    FXR_PLY_E_DUPLICATE,       /* element or property name declared twice */
    FXR_PLY_E_NO_VERTEX,       /* no vertex element */
    FXR_PLY_E_NO_XYZ,          /* vertex element lacks x, y or z */
    FXR_PLY_E_NO_INDICES,      /* face element lacks vertex_indices */
    FXR_PLY_E_PROP_KIND,       /* x/y/z/nx../red.. declared as a list, indices as a scalar or with a float item type */
    FXR_PLY_E_TOO_MANY_VERTS,  /* vertex count > limit */
    FXR_PLY_E_TOO_MANY_FACES,  /* face count > limit */
    FXR_PLY_E_TOO_MANY_INDICES,/* sum of polygon sizes > limit */
    FXR_PLY_E_POLY_TOO_BIG,    /* a face list count > max polygon size */
    FXR_PLY_E_POLY_TOO_SMALL,  /* a face with fewer than 3 vertices */
    FXR_PLY_E_BODY_TRUNC,      /* body ends before the declared data */
    FXR_PLY_E_NUMBER,          /* ASCII token is not a number of the property's type */
    FXR_PLY_E_VALUE_RANGE,     /* integer outside its type; negative list count; colour outside 0..255 */
    FXR_PLY_E_Q16_RANGE,       /* position/normal outside Q16.16 */
    FXR_PLY_E_NOT_FINITE,      /* binary NaN or infinity */
    FXR_PLY_E_INDEX_RANGE,     /* face index < 0 or >= vertex count */
    FXR_PLY_E_COUNT_
};

/* Hard limits on every count: max_verts >= 1, max_poly >= 3 (else
   FXR_PLY_E_ARG); max_faces and max_indices may be 0 (point clouds). */
typedef struct {
    uint32_t max_verts;        /* entries of pos / normal / rgb */
    uint32_t max_faces;        /* face_start has max_faces + 1 entries */
    uint32_t max_indices;      /* entries of face_idx */
    uint32_t max_poly;         /* largest polygon (list count) accepted */
} fxr_ply_limits;

/* Output: caller-owned arrays, filled by fxr_ply_parse. */
typedef struct {
    fxr_vec3 *pos;             /* [max_verts] Q16.16 object space; required */
    fxr_vec3 *normal;          /* [max_verts] Q16.16 as in the file (not renormalised), or NULL */
    uint8_t *rgb;              /* [3 * max_verts] 0..255, or NULL */
    uint32_t *face_start;      /* [max_faces + 1] polygon f = face_idx[face_start[f] .. face_start[f+1]) */
    uint32_t *face_idx;        /* [max_indices] vertex indices < nverts */
    uint32_t nverts, nfaces, nindices;
    bool has_normals;          /* normal[] filled (file has nx ny nz and normal != NULL) */
    bool has_rgb;              /* rgb[] filled */
    fxr_q16 *uv;               /* [2 * max_verts] texture coordinates s, t (Q16.16), or NULL */
    bool has_uv;               /* uv[] filled */
} fxr_ply_mesh;

enum { FXR_PLY_ASCII = 0, FXR_PLY_BINARY_LE = 1, FXR_PLY_BINARY_BE = 2 };

/* What the header declares (fxr_ply_read_header). */
typedef struct {
    uint8_t format;            /* FXR_PLY_ASCII / _BINARY_LE / _BINARY_BE */
    bool has_normals, has_rgb; /* vertex element has nx ny nz / red green blue */
    bool has_faces;            /* a face element with vertex indices */
    bool has_uv;               /* vertex element has texture coordinates (u v, s t, texture_u texture_v...) */
    uint32_t nverts, nfaces;   /* declared row counts */
    uint32_t vertex_line, face_line; /* header lines of the two elements (0: absent) */
    uint32_t body_offset;      /* first body byte */
    /* Upper bound on the total number of face indices the body can hold:
       each binary index takes >= its type's size, each ASCII index >= 2
       bytes (a digit and a separator).  Lets a hosted caller size face_idx
       without a second pass. */
    uint32_t max_indices_bound;
} fxr_ply_info;

typedef struct {
    int code;                  /* FXR_PLY_OK or FXR_PLY_E_* */
    uint32_t line;             /* 1-based line, or 0 when the place is a byte offset */
    uint32_t byte;             /* byte offset into the buffer (always set) */
} fxr_ply_error;

/* Parses the header.  Returns FXR_PLY_OK or an error code (also in *err,
   which may be NULL). */
int fxr_ply_read_header(const uint8_t *buf, size_t len, fxr_ply_info *info, fxr_ply_error *err);

/* Parses the whole file into out (whose array pointers the caller set).
   On error the counts and flags of out are 0/false and *err says what and
   where.  Returns FXR_PLY_OK or an error code. */
int fxr_ply_parse(const uint8_t *buf, size_t len, const fxr_ply_limits *lim,
                  fxr_ply_mesh *out, fxr_ply_error *err);

/* A short English description of an error code ("truncated header" ...),
   never NULL. */
const char *fxr_ply_strerror(int code);

#endif /* FXR_PLY_H */
