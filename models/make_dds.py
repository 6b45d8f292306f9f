#!/usr/bin/env python3
"""Write the DDS textures of asa45 and the model that shows them.

    python3 models/make_dds.py                    # models/asa45_*.dds and models/asa00_dds.ASE
    python3 models/make_dds.py --out DIR          # the same, written elsewhere
    python3 models/make_dds.py --big SIZE DIR     # DIR/asa45_big.dds (DXT5, SIZE x SIZE, mipmapped)
                                                  # and DIR/asa45_big.ASE, one box that maps it

The source is the project's own orientation image (asa00_orientation.bmp, 256x256), scaled to
64x64 with a box filter, with an alpha ramp added (0 at the left, 255 at the right) so the
formats with alpha have some. Each file holds the full mip chain (64x64 down to 1x1), each level
a 2x2 box filter of the one before. The DXT blocks are encoded here (a bounding-box encoder, the
simplest there is): the step decodes them with libsquish, a different program, and its unit test
compares that decode with this source. Python 3 standard library only; deterministic.
"""
import argparse
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_models as mm  # noqa: E402  (the ASE writer and Max's box)


def read_bmp(path):
    """A 24-bit bottom-up BMP as rows of (r, g, b), top row first."""
    data = open(path, "rb").read()
    offset, width, height, bits = struct.unpack_from("<I", data, 10)[0], *struct.unpack_from("<iiHH", data, 18)[:2], struct.unpack_from("<H", data, 28)[0]
    assert bits == 24 and height > 0, "expects a 24-bit bottom-up BMP"
    stride = (3 * width + 3) // 4 * 4
    rows = []
    for y in range(height):
        line = data[offset + (height - 1 - y) * stride:]
        rows.append([(line[3 * x + 2], line[3 * x + 1], line[3 * x]) for x in range(width)])
    return rows


def box_down(rows, factor):
    """RGBA rows scaled down by `factor` (a box filter, rounded)."""
    h, w, n = len(rows) // factor, len(rows[0]) // factor, factor * factor
    return [[tuple((sum(rows[y * factor + j][x * factor + i][c] for j in range(factor) for i in range(factor)) + n // 2) // n
                   for c in range(4)) for x in range(max(1, w))] for y in range(max(1, h))]


def mip_chain(level0):
    chain = [level0]
    while len(chain[-1]) > 1 or len(chain[-1][0]) > 1:
        chain.append(box_down(chain[-1], 2))
    return chain


def source_image(side=64):
    rgb = read_bmp(os.path.join(HERE, "asa00_orientation.bmp"))
    n = len(rgb)
    rgba = [[(*rgb[y][x], x * 255 // (n - 1)) for x in range(n)] for y in range(n)]
    return box_down(rgba, n // side) if side <= n else [[rgba[y * n // side][x * n // side] for x in range(side)] for y in range(side)]


def to565(c):
    return (c[0] * 31 + 127) // 255 << 11 | (c[1] * 63 + 127) // 255 << 5 | (c[2] * 31 + 127) // 255


def from565(v):
    r, g, b = v >> 11 & 31, v >> 5 & 63, v & 31
    return (r << 3 | r >> 2, g << 2 | g >> 4, b << 3 | b >> 2)


def palette_of(c0, c1):
    e0, e1 = from565(c0), from565(c1)  # c0 > c1: four colours, in DXT1 as in DXT3 and DXT5
    return [e0, e1, tuple((2 * a + b) // 3 for a, b in zip(e0, e1)), tuple((a + 2 * b) // 3 for a, b in zip(e0, e1))]


def colour_block(pixels):
    """8 bytes: two 565 end points and a 2-bit index per pixel (the nearest of the four colours).
    The end points tried: the block's bounding box, and its two pixels farthest apart; the better is kept."""
    lo = tuple(min(p[c] for p in pixels) for c in range(3))
    hi = tuple(max(p[c] for p in pixels) for c in range(3))
    far = max(((p, q) for p in pixels for q in pixels), key=lambda pq: sum((pq[0][c] - pq[1][c]) ** 2 for c in range(3)))
    best = None
    for a, b in ((hi, lo), far):
        c0, c1 = sorted((to565(a), to565(b)), reverse=True)
        if c0 == c1:  # one colour: index 0 everywhere
            candidate = (0, struct.pack("<HHI", c0, c1, 0))
        else:
            palette, bits, error = palette_of(c0, c1), 0, 0
            for i, p in enumerate(pixels):
                d = [sum((palette[k][c] - p[c]) ** 2 for c in range(3)) for k in range(4)]
                bits |= d.index(min(d)) << (2 * i)
                error += min(d)
            candidate = (error, struct.pack("<HHI", c0, c1, bits))
        if best is None or candidate[0] < best[0]:
            best = candidate
    return best[1]


def alpha_block_dxt3(pixels):
    bits = 0
    for i, p in enumerate(pixels):
        bits |= ((p[3] * 15 + 127) // 255) << (4 * i)
    return struct.pack("<Q", bits)


def alpha_block_dxt5(pixels):
    a0, a1 = max(p[3] for p in pixels), min(p[3] for p in pixels)
    if a0 == a1:
        return bytes((a0, a1)) + bytes(6)
    values = [a0, a1] + [((7 - k) * a0 + k * a1) // 7 for k in range(1, 7)]  # a0 > a1: eight values
    bits = 0
    for i, p in enumerate(pixels):
        bits |= min(range(8), key=lambda k: abs(values[k] - p[3])) << (3 * i)
    return bytes((a0, a1)) + bits.to_bytes(6, "little")


def blocks(rows, kind):
    h, w, out = len(rows), len(rows[0]), bytearray()
    for by in range(0, h, 4):
        for bx in range(0, w, 4):
            pixels = [rows[min(by + j, h - 1)][min(bx + i, w - 1)] for j in range(4) for i in range(4)]
            if kind == "DXT3":
                out += alpha_block_dxt3(pixels)
            elif kind == "DXT5":
                out += alpha_block_dxt5(pixels)
            out += colour_block(pixels)
    return out


# Uncompressed layouts: bits, (R, G, B, A) masks; the bytes of a pixel follow from the masks.
UNCOMPRESSED = {"BGRA32": (32, (0xff0000, 0xff00, 0xff, 0xff000000)),
                "RGBA32": (32, (0xff, 0xff00, 0xff0000, 0xff000000)),
                "BGR24": (24, (0xff0000, 0xff00, 0xff, 0))}


def pixels_bytes(rows, kind):
    bits, masks = UNCOMPRESSED[kind]
    out = bytearray()
    for row in rows:
        for p in row:
            value = sum((p[c] << ((masks[c] & -masks[c]).bit_length() - 1)) for c in range(4) if masks[c])
            out += value.to_bytes(bits // 8, "little")
    return out


def write_dds(path, chain, kind):
    h, w = len(chain[0]), len(chain[0][0])
    data = b"".join(blocks(level, kind) if kind.startswith("DXT") else pixels_bytes(level, kind) for level in chain)
    if kind.startswith("DXT"):
        pixel_format = struct.pack("<II4s5I", 32, 0x4, kind.encode(), 0, 0, 0, 0, 0)
        linear = len(blocks(chain[0][:4], kind)) * ((h + 3) // 4)
    else:
        bits, masks = UNCOMPRESSED[kind]
        pixel_format = struct.pack("<III5I", 32, 0x40 | (0x1 if masks[3] else 0), 0, bits, *masks)
        linear = w * bits // 8
    flags = 0x1 | 0x2 | 0x4 | 0x1000 | 0x20000 | (0x80000 if kind.startswith("DXT") else 0x8)
    header = struct.pack("<7I44x", 124, flags, h, w, linear, 0, len(chain)) + pixel_format
    header += struct.pack("<5I", 0x1000 | 0x8 | 0x400000, 0, 0, 0, 0)
    with open(path, "wb") as out:
        out.write(b"DDS " + header + data)


FORMATS = ["DXT1", "DXT3", "DXT5", "BGRA32", "RGBA32", "BGR24"]


def write_boxes_model(file_name, textures, spacing=60.0):
    """One 40-unit box per texture, three to a row, each with a material that maps it."""
    materials, objects = [], []
    for i, name in enumerate(textures):
        materials.append(mm.Material(name, ambient=(0.5882, 0.5882, 0.5882), diffuse=(0.5882, 0.5882, 0.5882),
                                     diffuse_map=mm.Map("Map #%d" % (i + 1), "C:\\3dsmax\\maps\\" + name)))
        x, y = (i % 3 - 1) * spacing, (i // 3) * spacing
        box = mm.max_box(40, 40, 40, mapping=True)  # the pivot at (x, y, 0); the writer moves the vertices
        objects.append(mm.GeomObject("Box%02d" % (i + 1), box, position=(x, y, 0.0), material_ref=i))
    mm.write_ase(file_name, materials, objects, mm.ExportOptions(mapping=True, vertex_colors=True, normals=True))


def main():
    parser = argparse.ArgumentParser(description="Write asa45's DDS textures and the model that shows them.")
    parser.add_argument("--out", default=HERE, help="output folder (default: this script's folder)")
    parser.add_argument("--big", nargs=2, metavar=("SIZE", "DIR"), help="write one big DXT5 texture and its box instead")
    args = parser.parse_args()
    if args.big:
        size, mm.OUT_DIR = int(args.big[0]), args.big[1]
        os.makedirs(mm.OUT_DIR, exist_ok=True)
        write_dds(os.path.join(mm.OUT_DIR, "asa45_big.dds"), mip_chain(source_image(size)), "DXT5")
        write_boxes_model("asa45_big.ASE", ["asa45_big.dds"])
        return
    mm.OUT_DIR = args.out
    os.makedirs(args.out, exist_ok=True)
    chain = mip_chain(source_image(64))
    names = []
    for kind in FORMATS:
        names.append("asa45_%s.dds" % kind.lower())
        write_dds(os.path.join(args.out, names[-1]), chain, kind)
    write_boxes_model("asa00_dds.ASE", names)


if __name__ == "__main__":
    main()
