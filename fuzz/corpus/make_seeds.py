#!/usr/bin/env python3
"""Writes the binary seed inputs of fuzz_raster and fuzz_clip2d (run once;
the files are committed).  Each seed is a hand-made case in the byte layout
the target's take() reads, big-endian: see fuzz/fuzz_raster.c and
fuzz/fuzz_clip2d.c."""
import os, struct
here = os.path.dirname(os.path.abspath(__file__))

def be(fmt, *v):
    return struct.pack('>' + fmt, *v)

def raster_header(w, h, fmt, wsel, bh, y0, pad, depth, flags, of, ou, nv=None):
    b = bytes([w - 1, h - 1, fmt, wsel, bh - 1, y0 + 2, pad, depth, flags]) + be('i', of) + be('i', ou)
    if flags & 16:
        b += bytes([nv - 1])
    return b

def coord(sel, v):
    return bytes([sel]) + be('I', v & 0xffffffff)

seeds = {}
# clip-space triangle inside the view, Gouraud, depth on
q = 65536
tri = [(-q // 2, -q // 2, 0, q), (q // 2, -q // 2, 0, q), (0, q // 2, q // 4, q)]
b = raster_header(32, 24, 2, 1, 24, 0, 0, 1, 0b0011, 0, 0) + bytes([0, 0])
for p in tri:
    b += b''.join(be('i', c) for c in p) + b''.join(be('I', 100 << 16) for _ in range(3))
seeds['clip_inside'] = b + bytes([0])
# clip-space triangle crossing the near plane and w < 0
tri = [(0, 0, -2 * q, q), (q, 0, q // 2, q), (0, q, 0, -q)]
b = raster_header(16, 16, 0, 1, 5, 3, 2, 1, 0b11011, 2 * q, q, 4) + bytes([0]) + bytes([0])
for p in tri:
    b += b''.join(be('i', c) for c in p) + b''.join(be('I', 7 << 20) for _ in range(4))
seeds['clip_near_wneg'] = b + bytes([1, 0])
# window-space sliver, band of one row
S = 16
verts = [(coord(1, 3 * S), coord(1, 1 * S)), (coord(1, 40 * S), coord(1, 2 * S)), (coord(1, 3 * S + 1), coord(1, 1 * S + 3))]
b = raster_header(48, 8, 3, 2, 1, 4, 5, 0, 0, 0, 0) + bytes([1])
for x, y in verts:
    b += x + y + be('i', 1 << 20) + bytes([1]) + be('I', 65535) + b''.join(be('I', 255 << 16) for _ in range(3))
seeds['window_sliver_band1'] = b
# window-space coordinates at the rasterizer limit
verts = [(coord(3, 0), coord(4, 0)), (coord(4, 0), coord(3, 1)), (coord(0, 5), coord(0, 9))]
b = raster_header(1, 1, 4, 1, 1, 0, 0, 1, 0b00101, 0, 0) + bytes([1])
for x, y in verts:
    b += x + y + be('i', 5) + bytes([0]) + be('I', 65535) + b''.join(be('I', 9 << 16) for _ in range(3))
seeds['window_limits_1x1'] = b
# line and point, one of them on the frame border
verts = [(coord(1, 0), coord(1, 0)), (coord(1, 31 * S), coord(1, 31 * S)), (coord(1, 31 * S), coord(1, 0))]
b = raster_header(32, 32, 1, 1, 32, 0, 1, 1, 0b0011, 0, 0) + bytes([2])
for x, y in verts:
    b += x + y + be('i', 1 << 22) + bytes([1]) + be('I', 65535) + b''.join(be('I', 3 << 16) for _ in range(3))
seeds['line_point_diag'] = b + be('i', 3)
for name, data in seeds.items():
    with open(os.path.join(here, 'raster', name + '.bin'), 'wb') as f:
        f.write(data)

# clip2d: op byte, then points as Q16.16 int32
def pts(ps):
    return b''.join(be('i', int(round(x * 65536))) + be('i', int(round(y * 65536))) for x, y in ps)
sq = [(0, 0), (10, 0), (10, 10), (0, 10)]
cl = {}
cl['cs_through_corner'] = bytes([0]) + pts([(0, 0), (10, 10)]) + pts([(-5, -5), (15, 15)])
cl['cs_on_edge'] = bytes([0]) + pts([(0, 0), (10, 10)]) + pts([(0, -3), (0, 13)])
cl['cb_parallel_edge'] = bytes([1, 4]) + pts(sq) + pts([(-2, 10), (12, 10)])
cl['cb_diamond'] = bytes([1, 4]) + pts([(5, 0), (10, 5), (5, 10), (0, 5)]) + pts([(-1, -1), (11, 11)])
cl['sh_triangle_square'] = bytes([2, 3, 4]) + pts([(-3, 2), (14, 5), (4, 13)]) + pts(sq)
cl['sh_concave'] = bytes([2, 6, 4]) + pts([(-1, -1), (11, -1), (11, 11), (5, 2), (-1, 11), (-3, 5)]) + pts(sq)
cl['wa_overlap'] = bytes([3, 4, 5]) + pts(sq) + pts([(5, -2), (12, 5), (5, 12), (7, 5), (-2, 5)])
cl['wa_shared_edge'] = bytes([3, 4, 4]) + pts(sq) + pts([(10, 0), (20, 0), (20, 10), (10, 10)])
cl['region_round'] = bytes([4]) + pts([(120, 120)]) + be('i', 240 * 65536) + bytes([12]) + pts([(0, 0), (240, 0), (120, 250)])
for name, data in cl.items():
    # second byte: coordinate scale shift 0 (raw Q16.16)
    with open(os.path.join(here, 'clip2d', name + '.bin'), 'wb') as f:
        f.write(data[:1] + bytes([0]) + data[1:])
