#!/usr/bin/env python3
"""The example textures and the terrain mesh, generated (no third-party
images): deterministic, so running it again gives the committed files.

  crate.png    128x128  wooden crate: planks with grain, a frame, a brace
  terrain.png  256x256  grass, dirt and rock from tileable value noise
               (repeats without a seam: for `wrap repeat` with `texscale`)
  bricks.png   64x64    tileable bricks (the perspective ground plane)
  label.png    40x24    a non-power-of-two label, 12 colours (palette tests)
  ../meshes/terrain.ply  a 40x40-cell height field with u v per vertex
                         (binary little-endian PLY)

Usage: make-textures.py [OUT_DIR]   (default: the directory of this script)
"""
import math, os, struct, sys, zlib

OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))


def png(path, w, h, px):
    """8-bit RGB PNG (px: bytes, rows top first)."""
    raw = b''.join(b'\x00' + px[y * w * 3:(y + 1) * w * 3] for y in range(h))
    def chunk(t, d):
        return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    data = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + \
        chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
    with open(path, 'wb') as f:
        f.write(data)


def lcg(seed):
    s = [seed & 0xffffffff]
    def nxt():
        s[0] = (1103515245 * s[0] + 12345) & 0x7fffffff
        return s[0] / 0x7fffffff
    return nxt


def lattice(n, seed):
    r = lcg(seed)
    return [[r() for _ in range(n)] for _ in range(n)]


def vnoise(L, n, x, y):
    """tileable value noise on an n x n lattice, x, y in lattice units"""
    x0, y0 = int(math.floor(x)), int(math.floor(y))
    fx, fy = x - x0, y - y0
    fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    a = L[y0 % n][x0 % n]; b = L[y0 % n][(x0 + 1) % n]
    c = L[(y0 + 1) % n][x0 % n]; d = L[(y0 + 1) % n][(x0 + 1) % n]
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy


def clamp8(v):
    return max(0, min(255, int(round(v))))


def crate():
    W = H = 128
    grain = lattice(16, 7)
    px = bytearray()
    for y in range(H):
        for x in range(W):
            plank = x // 32
            g = vnoise(grain, 16, x / 40.0 + plank * 3.1, y / 5.0)
            ring = 0.5 + 0.5 * math.sin((x % 32) * 0.55 + g * 5.0 + plank)
            base = (156 + 26 * plank % 40, 104 + 8 * plank, 58)
            k = 0.78 + 0.22 * ring - 0.10 * g
            r, gg, b = base[0] * k, base[1] * k, base[2] * k
            if x % 32 in (0, 31):                      # plank seams
                r, gg, b = r * 0.45, gg * 0.45, b * 0.45
            frame = x < 12 or x >= W - 12 or y < 12 or y >= H - 12
            brace = abs(x - y) < 8 and not frame
            if frame or brace:
                r, gg, b = 196 * k, 146 * k, 86 * k
                edge = (x in (0, W - 1, 11, W - 12) or y in (0, H - 1, 11, H - 12)) if frame else abs(x - y) in (7,)
                if edge:
                    r, gg, b = 70, 44, 24
                if frame and ((x in (5, W - 6)) and (y in (5, H - 6))):   # nails
                    r, gg, b = 40, 40, 44
            px += bytes((clamp8(r), clamp8(gg), clamp8(b)))
    png(os.path.join(OUT, 'crate.png'), W, H, px)


def terrain_colour(x, y, L1, L2, n):
    h = 0.6 * vnoise(L1, n, x * n, y * n) + 0.4 * vnoise(L2, 2 * n, x * 2 * n, y * 2 * n)
    d = vnoise(L2, 2 * n, x * 2 * n + 7.3, y * 2 * n + 3.1)
    grass = (70 + 60 * d, 120 + 50 * h, 40 + 20 * d)
    dirt = (130 + 40 * d, 100 + 30 * d, 60 + 20 * h)
    rock = (120 + 50 * h, 118 + 50 * h, 112 + 50 * h)
    t = max(0.0, min(1.0, (h - 0.45) * 4))
    c = [grass[i] * (1 - t) + dirt[i] * t for i in range(3)]
    t2 = max(0.0, min(1.0, (d - 0.7) * 5))
    return [c[i] * (1 - t2) + rock[i] * t2 for i in range(3)]


def terrain():
    W = H = 256
    L1, L2 = lattice(8, 11), lattice(16, 12)
    px = bytearray()
    for y in range(H):
        for x in range(W):
            c = terrain_colour(x / W, y / H, L1, L2, 8)
            px += bytes(clamp8(v) for v in c)
    png(os.path.join(OUT, 'terrain.png'), W, H, px)


def bricks():
    W = H = 64
    L = lattice(16, 21)
    px = bytearray()
    for y in range(H):
        for x in range(W):
            row = y // 16
            xo = (x + (8 if row % 2 else 0)) % W
            mortar = y % 16 < 2 or xo % 32 < 2
            n = vnoise(L, 16, x / 4.0, y / 4.0)
            if mortar:
                c = (170 + 20 * n, 165 + 20 * n, 150 + 20 * n)
            else:
                b = (xo // 32 + row) % 3
                c = (150 + 30 * b + 40 * n, 60 + 10 * b + 25 * n, 45 + 20 * n)
            px += bytes(clamp8(v) for v in c)
    png(os.path.join(OUT, 'bricks.png'), W, H, px)


def label():
    W, H = 40, 24
    cols = [(250, 245, 230), (30, 30, 35), (200, 40, 40), (40, 90, 200), (240, 190, 40), (60, 160, 70),
            (140, 70, 160), (250, 130, 40), (120, 120, 120), (20, 140, 150), (230, 100, 150), (90, 60, 30)]
    px = bytearray()
    for y in range(H):
        for x in range(W):
            if y < 3 or y >= H - 3 or x < 3 or x >= W - 3:
                c = cols[1]
            elif 6 <= y < 18 and 6 <= x < 34:
                c = cols[2 + ((x - 6) // 3 + (y - 6) // 4) % 10]
            else:
                c = cols[0]
            px += bytes(c)
    png(os.path.join(OUT, 'label.png'), W, H, px)


def terrain_ply():
    """40x40 cells over [-1, 1]^2 (x, z), heights from the noise, u v over [0, 1]"""
    N = 40
    L1, L2 = lattice(8, 11), lattice(16, 12)
    verts, faces = [], []
    for i in range(N + 1):
        for j in range(N + 1):
            u, v = j / N, i / N
            hh = 0.6 * vnoise(L1, 8, u * 8, v * 8) + 0.4 * vnoise(L2, 16, u * 16, v * 16)
            x, z = -1 + 2 * u, 1 - 2 * v
            y = 0.35 * (hh - 0.5) + 0.25 * math.sin(u * 3.1) * math.cos(v * 2.3)
            verts.append((x, y, z, u, v))
    for i in range(N):
        for j in range(N):
            a = i * (N + 1) + j
            faces.append((a, a + 1, a + N + 2, a + N + 1))   # CCW seen from +y
    head = ('ply\nformat binary_little_endian 1.0\ncomment generated by examples/textures/make-textures.py\n'
            'element vertex %d\nproperty float x\nproperty float y\nproperty float z\nproperty float u\n'
            'property float v\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n'
            % (len(verts), len(faces))).encode()
    body = b''.join(struct.pack('<5f', *p) for p in verts) + \
        b''.join(struct.pack('<B4i', 4, *f) for f in faces)
    path = os.path.join(OUT, '..', 'meshes', 'terrain.ply')
    with open(path, 'wb') as f:
        f.write(head + body)


if __name__ == '__main__':
    crate(); terrain(); bricks(); label(); terrain_ply()
