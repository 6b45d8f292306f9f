#!/usr/bin/env python3
"""tests/malformed/make_binary_cases.py OUT_DIR - the binary cases of the malformed corpus.

Section 3.1's binary file (steps/asa31_binary/binary_format.h, docs/asa31_binary.md)
written a second time, from the documented layout alone: a small valid model
(BIN_VALID.asb: a pyramid with a material, texture faces and a track), then one
broken copy per thing a reader must refuse. cases.txt lists each with the error it
must give. run.sh calls this once per test run; nothing here is committed as binary.
"""
import math
import os
import struct
import sys

MAGIC = b"ASEBIN\x1a\n"
SECTIONS = ["STRINGS", "SCENE", "MATERIALS", "NODES", "MESHES", "VERTICES", "FACES", "TEX_VERTICES",
            "TEX_FACES", "WORLD_VERTICES", "POS_KEYS", "ROT_KEYS", "SCALE_KEYS"]
ELEMENT = [1, 24, 24, 184, 72, 12, 12, 8, 12, 12, 16, 20, 32]
HEADER = 40 + 24 * len(SECTIONS)


def fnv1a(data):
    """FNV-1a, 64 bits, over little-endian 32-bit words, then the last bytes one at a time."""
    h = 0xcbf29ce484222325
    whole = len(data) // 4 * 4
    for (w,) in struct.iter_unpack("<I", bytes(data[:whole])):
        h = ((h ^ w) * 0x100000001b3) & 0xffffffffffffffff
    for b in data[whole:]:
        h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
    return h


class Model:
    """The sections of a valid little model, as lists of packed records."""

    def __init__(self):
        self.strings = bytearray()
        s = self.string
        identity = [1.0 if c == r else 0.0 for c in range(4) for r in range(4)]
        self.scene = [struct.pack("<4i2I", 0, 20, 30, 160, *s(""))]
        self.materials = [struct.pack("<i3f2I", -1, 0.8, 0.5, 0.2, *s("")),
                          struct.pack("<i3f2I", 0, 0.3, 0.6, 0.9, *s(""))]  # a submaterial of material 0
        self.nodes = [struct.pack("<6I2i16f16f6I", *s("Pyramid"), *s("GEOMOBJECT"), *s(""), -1, 12,
                                  *identity, *identity, 0, 3, 0, 3, 0, 2)]
        self.meshes = [struct.pack("<2I2iI3f10I", *s("Pyramid"), 0, 0, 1, 0.5, 0.5, 0.5,
                                   0, 5, 0, 6, 0, 3, 0, 6, 0, 5)]
        verts = [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1), (0, 1.5, 0)]
        self.vertices = [struct.pack("<3f", *v) for v in verts]
        faces = [(0, 2, 1), (0, 3, 2), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)]
        self.faces = [struct.pack("<3i", *f) for f in faces]
        self.tvertices = [struct.pack("<2f", *t) for t in [(0, 0), (1, 0), (0.5, 1)]]
        self.tfaces = [struct.pack("<3i", 0, 1, 2) for _ in faces]
        self.world = list(self.vertices)
        self.pos = [struct.pack("<i3f", t, 0, 0.1 * i, 0) for i, t in enumerate([0, 1600, 3200])]
        half = [math.sin(a / 2) for a in (0, 0.5, 1.0)]
        self.rot = [struct.pack("<i4f", t, 0, h, 0, math.sqrt(1 - h * h)) for t, h in zip([0, 1600, 3200], half)]
        self.scale = [struct.pack("<i3f4f", t, 1, 1, 1, 0, 0, 0, 1) for t in [0, 3200]]

    def string(self, text):
        data = text.encode()
        ref = (len(self.strings), len(data))
        self.strings += data
        return ref

    def lists(self):
        return [[bytes([b]) for b in self.strings], self.scene, self.materials, self.nodes, self.meshes,
                self.vertices, self.faces, self.tvertices, self.tfaces, self.world, self.pos, self.rot, self.scale]

    def write(self, version=1, mark=0x01020304):
        """The file's bytes and each section's offset."""
        body = bytearray(HEADER)
        offsets = []
        for i, items in enumerate(self.lists()):
            while len(body) % 16:
                body.append(0)
            offsets.append(len(body))
            struct.pack_into("<IIQQ", body, 40 + 24 * i, i, ELEMENT[i], len(body), len(items))
            for item in items:
                assert len(item) == ELEMENT[i], (SECTIONS[i], len(item))
                body += item
        body[0:8] = MAGIC
        struct.pack_into("<IIII", body, 8, version, mark, HEADER, len(SECTIONS))
        struct.pack_into("<Q", body, 24, len(body))
        self.seal(body)
        return body, offsets

    @staticmethod
    def seal(body):
        struct.pack_into("<Q", body, 32, fnv1a(body[HEADER:]))


def entry(i):
    return 40 + 24 * i


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    model = Model()
    good, off = model.write()
    cases = {"BIN_VALID": bytes(good)}

    def edit(name, fmt, at, *values, reseal=False):
        data = bytearray(good)
        struct.pack_into(fmt, data, at, *values)
        if reseal:
            Model.seal(data)
        cases[name] = bytes(data)

    cases["BIN_TRUNCATED_MAGIC"] = good[:5]
    cases["BIN_TRUNCATED_HEADER"] = good[:24]
    cases["BIN_TRUNCATED_TABLE"] = good[:200]
    # Cut at every boundary where a section with elements starts, and inside the last.
    for i, name in enumerate(SECTIONS):
        if len(model.lists()[i]) and off[i] > HEADER:
            cases["BIN_TRUNCATED_AT_" + name] = good[:off[i]]
    cases["BIN_TRUNCATED_IN_SCALE_KEYS"] = good[:off[12] + 40]
    cases["BIN_WRONG_MAGIC"] = b"ASEBIM" + good[6:]
    edit("BIN_NEWER_VERSION", "<I", 8, 2)
    flipped = bytearray(good)
    flipped[12:16] = flipped[12:16][::-1]  # the mark as a big-endian writer leaves it
    cases["BIN_BIG_ENDIAN"] = bytes(flipped)
    edit("BIN_WRONG_ELEMENT_SIZE", "<I", entry(5) + 4, 16)
    edit("BIN_COUNT_BEYOND_FILE", "<Q", entry(5) + 16, 1 << 40)
    edit("BIN_COUNT_OVERFLOWS", "<Q", entry(6) + 16, (1 << 64) - 1)
    edit("BIN_OFFSET_BEYOND_FILE", "<Q", entry(8) + 8, 1 << 50)
    edit("BIN_OFFSET_MISALIGNED", "<Q", entry(6) + 8, off[6] + 4)
    edit("BIN_SECTIONS_OVERLAP", "<Q", entry(6) + 8, off[5])
    edit("BIN_FILE_SIZE_DISAGREES", "<Q", 24, len(good) + 16)
    data = bytearray(good)
    data[off[5] + 3] ^= 0x40  # a vertex changed, the checksum not
    cases["BIN_CHECKSUM_MISMATCH"] = bytes(data)
    # Damage inside the payload, sealed again: the checksum passes, the reference checks must not.
    edit("BIN_FACE_INDEX_OUT_OF_RANGE", "<i", off[6] + 12 * 4 + 8, 99, reseal=True)
    edit("BIN_TFACE_INDEX_OUT_OF_RANGE", "<i", off[8] + 4, -3, reseal=True)
    edit("BIN_RANGE_OUTSIDE_SECTION", "<I", off[4] + 32, 1000, reseal=True)  # the mesh's first vertex
    edit("BIN_STRING_OUTSIDE_SECTION", "<I", off[3] + 0, 100000, reseal=True)  # the node's name
    edit("BIN_PARENT_NOT_EARLIER", "<i", off[3] + 24, 0, reseal=True)  # node 0 its own parent
    edit("BIN_MATERIAL_REF_OUT_OF_RANGE", "<i", off[4] + 12, 7, reseal=True)
    edit("BIN_NODE_OUT_OF_RANGE", "<i", off[4] + 8, 3, reseal=True)
    edit("BIN_NAN_VERTEX", "<f", off[5] + 12 * 2 + 4, float("nan"), reseal=True)
    edit("BIN_INFINITE_KEY", "<f", off[11] + 20 + 8, float("inf"), reseal=True)
    edit("BIN_TICK_GOES_BACK", "<i", off[10] + 32, 100, reseal=True)  # key 2 before key 1
    edit("BIN_ZERO_TICKS_PER_FRAME", "<i", off[1] + 12, 0, reseal=True)
    data = bytearray(good)
    data[off[0] + 2] = ord("\n")  # a line break inside the node's name "Pyramid"
    Model.seal(data)
    cases["BIN_LINE_BREAK_IN_NAME"] = bytes(data)
    edit("BIN_TFACE_COUNT_DISAGREES", "<I", off[4] + 60, 5, reseal=True)
    data = bytearray(good)
    at = data.index(b"GEOMOBJECT", off[0])
    data[at + 9] = ord("X")  # the mesh's node is a "GEOMOBJECX": no geometry's node (fuzz finding 9)
    Model.seal(data)
    cases["BIN_MESH_NODE_NOT_GEOMOBJECT"] = bytes(data)

    for name, data in cases.items():
        with open(os.path.join(out, name + ".asb"), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
