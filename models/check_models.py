#!/usr/bin/env python3
"""Check that ASE files are what the lessons expect from a 3ds Max export.

    python3 models/check_models.py [FILE.ASE ...]   (default: every models/*.ASE)

For each *GEOMOBJECT it checks
  * the counts: *MESH_NUMVERTEX, *MESH_NUMFACES, *MESH_NUMTVERTEX ... agree with
    the lists, every index is in range, one *MESH_FACENORMAL per face with the
    face's own three vertices;
  * the *NODE_TM: rows orthonormal, *TM_POS = *TM_ROW3, and *TM_ROTAXIS /
    *TM_ROTANGLE (Max's left-handed angle) describe the same rotation;
  * the winding: no degenerate triangle, neighbouring triangles agree on their
    orientation, and the triangles face outward: (B - A) x (C - A) points out of
    the solid (every connected piece of the mesh has a positive signed volume);
  * the normals: in object space, as Max writes them (rotated by the NODE_TM
    they match the world-space geometry);
  * the texture mapping: no mirrored triangle in UV space, a bitmap that exists
    next to the file; for asa00_orientation.bmp also that the image stands
    upright on the side faces and that UV (0, 1) is its red top-left corner.
It prints what it found (counts, how many texture vertices serve more than one
position vertex) and exits with status 1 if a check failed.

It is strict on purpose, for the project's own models: solids, nodes neither
scaled nor mirrored. Real exports break some of these rules (a scaled node, a
room modelled to be seen from inside) without being wrong.

Python 3 standard library only. The parser is a sketch for checking, not the
lessons' parser: it trusts the file to be laid out like an export.
"""

import glob
import math
import os
import struct
import sys


class Block:
    """A `*KEY args {` ... `}` block, or a single `*KEY args` line (no children)."""

    def __init__(self, key, args, line):
        self.key, self.args, self.line = key, args, line
        self.children = []

    def find(self, key):
        return next((c for c in self.children if c.key == key), None)

    def all(self, key):
        return [c for c in self.children if c.key == key]

    def numbers(self):
        return [float(x) for x in self.args.split()]


def parse(text):
    root = Block("", "", 0)
    stack = [root]
    for number, raw in enumerate(text.split("\n"), 1):
        line = raw.strip()
        if not line:
            continue
        if line == "}":
            stack.pop()
            continue
        key, _, args = line.partition(" ")
        opens = args.endswith("{")
        block = Block(key, args[:-1].strip() if opens else args.strip(), number)
        stack[-1].children.append(block)
        if opens:
            stack.append(block)
    if len(stack) != 1:
        raise ValueError("unbalanced braces")
    return root


# --- small vector helpers ---------------------------------------------------

def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def length(a):
    return math.sqrt(dot(a, a))


def rows_times(v, rows):
    return [sum(v[k] * rows[k][i] for k in range(3)) for i in range(3)]


def rotation_rows(axis, angle):
    """Rows of the rotation Max means by *TM_ROTAXIS axis, *TM_ROTANGLE angle."""
    if length(axis) < 1e-6:
        return [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    k = [x / length(axis) for x in axis]
    c, s = math.cos(-angle), math.sin(-angle)  # Max's angle is left-handed

    def rotate(e):  # Rodrigues' formula
        kxe = cross(k, e)
        return [e[i] * c + kxe[i] * s + k[i] * dot(k, e) * (1 - c) for i in range(3)]

    return [rotate(e) for e in ([1, 0, 0], [0, 1, 0], [0, 0, 1])]


# --- the checks -------------------------------------------------------------

class Report:
    def __init__(self, path):
        self.path, self.errors = path, 0

    def fail(self, line, message):
        print("%s:%d: error: %s" % (self.path, line, message))
        self.errors += 1

    def require(self, condition, line, message):
        if not condition:
            self.fail(line, message)
        return condition


def read_indexed(block, key, count):
    """`*KEY i x y z` lines -> list of count entries (None where missing)."""
    values = [None] * count
    for entry in block.all(key):
        parts = entry.args.split()
        index = int(parts[0])
        if 0 <= index < count:
            values[index] = [float(x) for x in parts[1:]]
    return values


def check_node_tm(report, obj, name):
    tm = obj.find("*NODE_TM")
    rows = [tm.find("*TM_ROW%d" % i).numbers() for i in range(4)]
    for i in range(3):
        for j in range(3):
            expected = 1.0 if i == j else 0.0
            report.require(abs(dot(rows[i], rows[j]) - expected) < 2e-3, tm.line,
                           '"%s": *TM_ROW0..2 are not orthonormal (scaled nodes are not expected here)' % name)
    report.require(dot(cross(rows[0], rows[1]), rows[2]) > 0, tm.line,
                   '"%s": NODE_TM is mirrored' % name)
    report.require(max(abs(x - y) for x, y in zip(tm.find("*TM_POS").numbers(), rows[3])) < 1e-3,
                   tm.line, '"%s": *TM_POS differs from *TM_ROW3' % name)
    decomposed = rotation_rows(tm.find("*TM_ROTAXIS").numbers(), tm.find("*TM_ROTANGLE").numbers()[0])
    worst = max(abs(decomposed[i][j] - rows[i][j]) for i in range(3) for j in range(3))
    report.require(worst < 2e-3, tm.line,
                   '"%s": *TM_ROTAXIS/*TM_ROTANGLE do not give *TM_ROW0..2 (off by %.4f)' % (name, worst))
    return rows


def check_orientation(report, mesh_line, name, vertices, faces):
    """Winding: consistent between neighbours, and pointing out of the solid.

    The signed volume sum of (A . (B x C)) / 6 over the faces, measured from a
    point inside, is the enclosed volume when the faces point outward and its
    negative when they point inward. It is taken for each connected piece of
    the mesh (the teapot's lid, handle and spout are separate pieces), so that
    one flipped piece cannot hide behind a large correct one.
    """
    directed = {}
    for a, b, c in faces:
        for edge in ((a, b), (b, c), (c, a)):
            directed[edge] = directed.get(edge, 0) + 1
    twice = sum(1 for n in directed.values() if n > 1)
    report.require(twice == 0, mesh_line,
                   '"%s": %d edges run the same way in two faces (a flipped neighbour)' % (name, twice))
    boundary = sum(1 for (a, b) in directed if (b, a) not in directed)

    # Connected pieces: union-find over the vertices of each face.
    parent = list(range(len(vertices)))

    def root(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b, c in faces:
        parent[root(b)] = root(a)
        parent[root(c)] = root(a)

    centroid = [sum(v[k] for v in vertices) / len(vertices) for k in range(3)]
    volumes = {}
    away = 0
    for a, b, c in faces:
        pa, pb, pc = (sub(vertices[i], centroid) for i in (a, b, c))
        piece = root(a)
        volumes[piece] = volumes.get(piece, 0.0) + dot(pa, cross(pb, pc)) / 6.0
        normal = cross(sub(pb, pa), sub(pc, pa))
        if dot(normal, [pa[k] + pb[k] + pc[k] for k in range(3)]) > 0:
            away += 1
    inward = sum(1 for v in volumes.values() if v <= 0)
    report.require(inward == 0, mesh_line, '"%s": %d of %d connected pieces face inward (signed volume <= 0)'
                   % (name, inward, len(volumes)))
    return sum(volumes.values()), len(volumes), away / len(faces), boundary


def check_object(report, obj, material_count):
    name = obj.find("*NODE_NAME").args.strip('"')
    rows = check_node_tm(report, obj, name)
    mesh = obj.find("*MESH")
    nv = int(mesh.find("*MESH_NUMVERTEX").args)
    nf = int(mesh.find("*MESH_NUMFACES").args)
    vertex_list = mesh.find("*MESH_VERTEX_LIST")
    face_list = mesh.find("*MESH_FACE_LIST")
    report.require(len(vertex_list.children) == nv, vertex_list.line,
                   '"%s": *MESH_NUMVERTEX %d, but %d vertices listed' % (name, nv, len(vertex_list.children)))
    report.require(len(face_list.children) == nf, face_list.line,
                   '"%s": *MESH_NUMFACES %d, but %d faces listed' % (name, nf, len(face_list.children)))
    vertices = read_indexed(vertex_list, "*MESH_VERTEX", nv)
    faces = []
    for entry in face_list.all("*MESH_FACE"):
        parts = entry.args.replace(":", " ").split()
        a, b, c = int(parts[2]), int(parts[4]), int(parts[6])
        if not report.require(all(0 <= i < nv for i in (a, b, c)), entry.line,
                              '"%s": face uses a vertex out of range 0..%d' % (name, nv - 1)):
            continue
        faces.append((a, b, c))
        va, vb, vc = (vertices[i] for i in (a, b, c))
        report.require(length(cross(sub(vb, va), sub(vc, va))) > 1e-6, entry.line,
                       '"%s": degenerate face' % name)

    summary = {"name": name, "vertices": nv, "faces": nf, "tverts": 0, "shared_tverts": 0}
    volume, pieces, away, boundary = check_orientation(report, mesh.line, name, vertices, faces)
    summary.update(volume=volume, pieces=pieces, away=away, boundary=boundary)

    tv_count = mesh.find("*MESH_NUMTVERTEX")
    if tv_count is not None and int(tv_count.args) > 0:
        nt = int(tv_count.args)
        tverts = read_indexed(mesh.find("*MESH_TVERTLIST"), "*MESH_TVERT", nt)
        tfaces = [[int(x) for x in e.args.split()[1:4]] for e in mesh.find("*MESH_TFACELIST").all("*MESH_TFACE")]
        report.require(int(mesh.find("*MESH_NUMTVFACES").args) == nf == len(tfaces), mesh.line,
                       '"%s": texture faces and faces differ in number' % name)
        positions_of = {}
        mirrored = 0
        for (a, b, c), tface in zip(faces, tfaces):
            if not report.require(all(0 <= t < nt for t in tface), mesh.line,
                                  '"%s": texture face uses a tvert out of range' % name):
                continue
            for v, t in zip((a, b, c), tface):
                positions_of.setdefault(t, set()).add(v)
            ta, tb, tc = (tverts[t] for t in tface)
            # Faces are counter-clockwise seen from outside; an unmirrored
            # mapping keeps them counter-clockwise in UV (u right, v up).
            area = (tb[0] - ta[0]) * (tc[1] - ta[1]) - (tc[0] - ta[0]) * (tb[1] - ta[1])
            mirrored += area <= 0
        report.require(mirrored == 0, mesh.line, '"%s": %d faces have a mirrored mapping' % (name, mirrored))
        summary["tverts"] = nt
        summary["shared_tverts"] = sum(1 for vs in positions_of.values() if len(vs) > 1)
        summary["mapping"] = (vertices, faces, tverts, tfaces, mesh.find("*MESH_TFACELIST").line)

    normals = mesh.find("*MESH_NORMALS")
    if normals is not None:
        face_normals = normals.all("*MESH_FACENORMAL")
        report.require(len(face_normals) == nf, normals.line, '"%s": %d face normals for %d faces'
                       % (name, len(face_normals), nf))
        corners = normals.all("*MESH_VERTEXNORMAL")
        report.require(len(corners) == 3 * nf, normals.line, '"%s": expected 3 vertex normals per face' % name)
        world_match = 0
        for i, (fn, face) in enumerate(zip(face_normals, faces)):
            n = fn.numbers()[1:]
            va, vb, vc = (vertices[j] for j in face)
            geometric = cross(sub(vb, va), sub(vc, va))
            # Max writes object space: turn the normal by the NODE_TM to compare.
            if dot(rows_times(n, rows[:3]), geometric) > 0.99 * length(geometric):
                world_match += 1
            for k in range(3):
                vn = corners[3 * i + k] if 3 * i + k < len(corners) else None
                if vn is None:
                    break
                index = int(vn.args.split()[0])
                report.require(index == face[k], vn.line, '"%s": vertex normal %d of face %d names vertex %d'
                               % (name, k, i, index))
                report.require(dot(vn.numbers()[1:], n) > 0, vn.line,
                               '"%s": a vertex normal points against its face' % name)
        report.require(world_match == nf, normals.line,
                       '"%s": %d of %d face normals disagree with the winding' % (name, nf - world_match, nf))

    ref = obj.find("*MATERIAL_REF")
    wire = obj.find("*WIREFRAME_COLOR")
    report.require((ref is None) != (wire is None), obj.line,
                   '"%s": expected either *MATERIAL_REF or *WIREFRAME_COLOR' % name)
    if ref is not None:
        report.require(0 <= int(ref.args) < material_count, ref.line, '"%s": *MATERIAL_REF out of range' % name)
    return summary


def check_texture_orientation(report, summary, bitmap_path):
    """For the orientation texture: upright on the side faces, red at the top left."""
    vertices, faces, tverts, tfaces, tface_line = summary["mapping"]
    not_upright = 0
    for (a, b, c), (ta, tb, tc) in zip(faces, tfaces):
        pa, pb, pc = vertices[a], vertices[b], vertices[c]
        normal = cross(sub(pb, pa), sub(pc, pa))
        if abs(normal[2]) > 1e-6 * length(normal):
            continue  # top and bottom have no "up"
        # World direction in which v grows: solve the 2x2 mapping of the triangle.
        du1, dv1 = tverts[tb][0] - tverts[ta][0], tverts[tb][1] - tverts[ta][1]
        du2, dv2 = tverts[tc][0] - tverts[ta][0], tverts[tc][1] - tverts[ta][1]
        det = du1 * dv2 - du2 * dv1
        e1, e2 = sub(pb, pa), sub(pc, pa)
        up = [(-du2 * e1[k] + du1 * e2[k]) / det for k in range(3)]
        not_upright += up[2] <= 0.99 * length(up)
    report.require(not_upright == 0, tface_line, '"%s": the image is not upright on %d side faces'
                   % (summary["name"], not_upright))

    # The image itself, read the way Max reads UVs: v = 0 is the bottom row.
    # A BMP with a positive height stores its rows bottom row first.
    bitmap = Report(bitmap_path)
    with open(bitmap_path, "rb") as f:
        data = f.read()
    offset, = struct.unpack_from("<I", data, 10)
    width, height, _, bpp = struct.unpack_from("<iiHH", data, 18)
    if not bitmap.require(bpp == 24 and height > 0, 0, "expected a bottom-up 24-bit BMP"):
        return bitmap.errors
    row_size = (3 * width + 3) // 4 * 4

    def color_at(u, v):
        start = offset + int(v * (height - 1)) * row_size + 3 * int(u * (width - 1))
        b, g, r = data[start:start + 3]
        return r, g, b

    r, g, b = color_at(0.02, 0.98)
    bitmap.require(r > 150 and g < 80 and b < 80, 0, "UV (0, 1) should be the red top-left corner, is %s"
                   % ((r, g, b),))
    r, g, b = color_at(0.98, 0.02)
    bitmap.require(r > 150 and g > 150 and b < 80, 0, "UV (1, 0) should be the yellow bottom-right corner, is %s"
                   % ((r, g, b),))
    return bitmap.errors


def check_file(path):
    report = Report(path)
    raw = open(path, "rb").read()
    report.require(b"\r" not in raw, 1, "expected LF line endings")
    text = raw.decode("ascii")
    for number, line in enumerate(text.split("\n"), 1):
        stripped = line.lstrip("\t")
        if stripped.startswith(" "):
            report.fail(number, "indented with spaces")
            break
    root = parse(text)
    report.require(text.startswith("*3DSMAX_ASCIIEXPORT\t200\n"), 1, "missing *3DSMAX_ASCIIEXPORT 200 header")
    material_list = root.find("*MATERIAL_LIST")
    materials = material_list.all("*MATERIAL") if material_list else []
    if material_list:
        report.require(int(material_list.find("*MATERIAL_COUNT").args) == len(materials), material_list.line,
                       "*MATERIAL_COUNT differs from the number of materials")
    bitmaps = []
    for m in materials:
        diffuse_map = m.find("*MAP_DIFFUSE")
        if diffuse_map is not None:
            # Exports name the author's path; look for the file name next to the model.
            name = diffuse_map.find("*BITMAP").args.strip('"').replace("\\", "/").split("/")[-1]
            found = os.path.join(os.path.dirname(path), name)
            if report.require(os.path.exists(found), diffuse_map.line, "bitmap %s not found next to the file" % name):
                bitmaps.append(found)

    print("%s:" % os.path.basename(path))
    totals = [0, 0]
    for obj in root.all("*GEOMOBJECT"):
        s = check_object(report, obj, len(materials))
        totals[0] += s["vertices"]
        totals[1] += s["faces"]
        line = ("  %-12s %5d vertices %5d faces  volume %9.0f  pieces %d  open edges %3d"
                "  normals away from the centre %3.0f%%"
                % (s["name"], s["vertices"], s["faces"], s["volume"], s["pieces"], s["boundary"],
                   100 * s["away"]))
        if s["tverts"]:
            line += "  tverts %d (%d used by more than one vertex)" % (s["tverts"], s["shared_tverts"])
            if bitmaps and os.path.basename(bitmaps[0]) == "asa00_orientation.bmp":
                bitmap_errors = check_texture_orientation(report, s, bitmaps[0])
                report.errors += bitmap_errors
        print(line)
    print("  total: %d objects, %d vertices, %d faces, %d materials, %s"
          % (len(root.all("*GEOMOBJECT")), totals[0], totals[1], len(materials),
             "OK" if report.errors == 0 else "%d errors" % report.errors))
    return report.errors


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    paths = sys.argv[1:] or sorted(glob.glob(os.path.join(here, "*.ASE")))
    errors = sum(check_file(p) for p in paths)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
