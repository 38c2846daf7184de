#!/usr/bin/env python3
"""Writes the binary seed inputs of fuzz_texture (run once; the files are
committed): hand-made cases in the byte layout fuzz/fuzz_texture.c's take()
reads, big-endian."""
import os, struct
here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, 'texture')
os.makedirs(out, exist_ok=True)

def be(fmt, *v):
    return struct.pack('>' + fmt, *v)

def loader(fmt, filt, wrap, mip, sz, w=None, h=None, ncol=64, failb=0, pix=b''):
    b = bytes([fmt, filt, wrap])
    if fmt not in (4, 5):
        b += bytes([mip])
    b += bytes([sz])
    if sz >= 8:
        b += bytes([w, h])
    b += be('H', ncol - 1) + bytes([failb, len(pix)]) + pix
    return b + bytes(4 * 96)          # texel probes: the first 64 texels, then (-32768, -32768)

def band(fw, fh, fmt, wsel, bh, y0, pad):
    return bytes([fw - 1, fh - 1, fmt, wsel, bh - 1, y0 + 2, pad])

def coord(v):
    # take_xy's in-frame case: (raw % ((frame + 16) unit)) - 8 unit
    return bytes([0]) + be('I', v + 8 * S)

def uv(sel, v):
    return bytes([sel]) + be('I', v & 0xffffffff)

S = 256  # FXR_SUBPIXEL_ONE (FXR_SUBPIXEL_BITS 8)

def tri(flags, verts, nvary=3):
    b = bytes([flags]) + be('i', 0) + be('i', 0)
    for (x, y, z, w, cols, u, v) in verts:
        b += coord(x * S + S // 2) + coord(y * S + S // 3) + be('I', z)
        b += be('I', w - 1) + bytes([0])
        b += b''.join(be('I', c) for c in cols[:nvary])
        b += uv(5, u) + uv(5, v)
    return b

seeds = {}
pix = bytes(range(0, 256, 3))
# rgb565 nearest repeat 32x32 (sz odd: powers of two), REPLACE on RGB565, one band
seeds['rgb565_replace'] = loader(0, 0, 0, 0, 9, 5, 5, 200, 0, pix) + band(48, 40, 0, 1, 40, 0, 0) + bytes([0]) + \
    tri(1, [(2, 3, 1000, 65536, [0, 0, 0], 0, 0), (45, 8, 2000, 65536, [0, 0, 0], 40 << 16, 3 << 16),
            (20, 38, 3000, 65536, [0, 0, 0], 7 << 16, 45 << 16)])
# bilinear mipmapped 64x64 repeat, modulate, strong perspective, RGB888 band of 16 rows
seeds['linear_mip_persp'] = loader(1, 1, 0, 1, 9, 5, 5, 250, 0, pix) + band(64, 48, 2, 1, 16, 10, 3) + bytes([1]) + \
    tri(0, [(0, 47, 1000, 65536, [200 << 16] * 3, 0, 0), (63, 47, 1000, 65536, [100 << 16] * 3, 64 << 16, 0),
            (32, 2, 1000, 12 * 65536, [50 << 16] * 3, 32 << 16, 900 << 16)]) + \
    tri(2, [(0, 0, 10, 65536, [255 << 16] * 3, -(3 << 16), 5 << 16), (63, 0, 10, 3 * 65536, [255 << 16] * 3, 70 << 16, 9 << 16),
            (63, 47, 10, 8 * 65536, [255 << 16] * 3, 70 << 16, 80 << 16)])
# p4 with more than 16 colours: refused
seeds['p4_too_many_colours'] = loader(4, 0, 1, 0, 8, 20, 10, 40, 0, pix)
# p8 non-power-of-two 30x17 clamp, per-pixel modulate on L8
seeds['p8_npot_perpixel'] = loader(5, 1, 1, 0, 8, 29, 16, 100, 0, pix) + band(40, 30, 4, 2, 30, 0, 0) + bytes([0]) + \
    tri(32, [(1, 1, 0, 65536, [1 << 20] * 6, -(40 << 16), -(40 << 16)), (39, 5, 0, 65536, [1 << 22] * 6, 90 << 16, 0),
             (10, 29, 0, 65536, [0] * 6, 0, 90 << 16)], nvary=6)
# a side of FXR_TEX_MAX_DIM + 1 texels: refused; mipmap on 40x24: refused
seeds['too_wide'] = loader(0, 0, 0, 0, 2)
seeds['mipmap_npot'] = loader(2, 0, 0, 1, 8, 39, 23)
for name, b in seeds.items():
    with open(os.path.join(out, name + '.bin'), 'wb') as f:
        f.write(b)
