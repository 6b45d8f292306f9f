#!/usr/bin/env python3
"""Check that ASE files are what the lessons expect from a 3ds Max export.

    python3 models/check_models.py [FILE.ASE ...]   (default: the project's own models/asa00_*.ASE)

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
For files with a hierarchy or *TM_ANIMATION (the robot arm) it also checks
  * the hierarchy: each *NODE_PARENT names an earlier node (parents first),
    a *HELPEROBJECT has its *HELPER_CLASS and a bounding box around its pivot;
  * the samples: ticks on frames of the scene and increasing, unit rotation
    axes with angles in [0, pi] (0 only for the first sample of a track
    that starts after frame 0), no position or scale sample that repeats the
    previous one (the exporter leaves those out); it lists where tracks hold;
  * the two oracles of docs/testing.md (asa25 --check) at the first frame:
    the local matrix from the tracks equals inverse(parent NODE_TM) * NODE_TM,
    and the world matrix from the tracks puts the local-space vertices back on
    the file's *MESH_VERTEX; and that the file would catch the opposite sign
    of the rotation angles (the oracles must fail with it).
It prints what it found (counts, how many texture vertices serve more than one
position vertex, the tracks) and exits with status 1 if a check failed.

It is strict on purpose, for the project's own models: solids, nodes not
mirrored and scaled only where *TM_SCALE says so. Real exports break some of
these rules (a mirrored node, a room modelled to be seen from inside, a
rotation sample with an angle above pi) without being wrong.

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
    """Rows: a rotation scaled along the node's own axes by *TM_SCALE (1 1 1
    for every node but the robot arm's lamp), never mirrored, no scale axis."""
    tm = obj.find("*NODE_TM")
    rows = [tm.find("*TM_ROW%d" % i).numbers() for i in range(4)]
    tm_scale = tm.find("*TM_SCALE").numbers()
    report.require(abs(tm.find("*TM_SCALEAXISANG").numbers()[0]) < 1e-6, tm.line,
                   '"%s": a scale axis is not expected here' % name)
    unit = [[x / tm_scale[i] for x in rows[i]] for i in range(3)]
    for i in range(3):
        for j in range(3):
            expected = 1.0 if i == j else 0.0
            report.require(abs(dot(unit[i], unit[j]) - expected) < 2e-3, tm.line,
                           '"%s": *TM_ROW0..2 divided by *TM_SCALE are not orthonormal' % name)
    report.require(dot(cross(rows[0], rows[1]), rows[2]) > 0, tm.line,
                   '"%s": NODE_TM is mirrored' % name)
    report.require(max(abs(x - y) for x, y in zip(tm.find("*TM_POS").numbers(), rows[3])) < 1e-3,
                   tm.line, '"%s": *TM_POS differs from *TM_ROW3' % name)
    decomposed = rotation_rows(tm.find("*TM_ROTAXIS").numbers(), tm.find("*TM_ROTANGLE").numbers()[0])
    worst = max(abs(decomposed[i][j] - unit[i][j]) for i in range(3) for j in range(3))
    report.require(worst < 2e-3, tm.line,
                   '"%s": *TM_ROTAXIS/*TM_ROTANGLE do not give *TM_ROW0..2 (off by %.4f)' % (name, worst))
    return rows, tm_scale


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
    # (A flat sheet, asa44's signs and sprites, has volume 0 and open edges: it faces no way.)
    inward = sum(1 for v in volumes.values() if v < 0 or (v == 0 and boundary == 0))
    report.require(inward == 0, mesh_line, '"%s": %d of %d connected pieces face inward (signed volume <= 0)'
                   % (name, inward, len(volumes)))
    return sum(volumes.values()), len(volumes), away / len(faces), boundary


def check_object(report, obj, material_count):
    name = obj.find("*NODE_NAME").args.strip('"')
    rows, tm_scale = check_node_tm(report, obj, name)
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
            # Max writes object space: turn the normal by the NODE_TM to compare
            # (by its inverse transpose: n_i / s_i^2 through the scaled rows).
            turned = rows_times([n[k] / tm_scale[k] ** 2 for k in range(3)], rows[:3])
            if dot(turned, geometric) > 0.99 * length(geometric) * length(turned):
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


# --- animation: the two oracles of docs/testing.md ------------------------------
#
# Matrices here are 4x4 in GLM's column-vector form (a list of 4 rows, m[r][c]):
# *TM_ROWi fills column i. The exporter's rules, as docs/exporter.md states
# them and as they were checked on the corpus:
#   local(t) = T(pos(t)) * R(t) * S(t),  world(t) = parentWorld(t) * local(t)
#   R_k = delta_k * R_(k-1), delta_k = angleAxis(-angle_k, axis_k), R_(-1) = identity
# A track that is missing takes that component from the static local matrix
# inverse(parent NODE_TM) * NODE_TM; a sample that is missing means the value
# was held since the previous one.

def identity4():
    return [[float(r == c) for c in range(4)] for r in range(4)]


def mul4(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def inverse_affine(m):
    """Inverse of a matrix whose last row is 0 0 0 1 (cofactors of the 3x3 part)."""
    a = [row[:3] for row in m[:3]]
    det = dot(a[0], cross(a[1], a[2]))
    cols = [cross(a[1], a[2]), cross(a[2], a[0]), cross(a[0], a[1])]  # columns of the inverse, times det
    out = identity4()
    for r in range(3):
        for c in range(3):
            out[r][c] = cols[c][r] / det
    for r in range(3):
        out[r][3] = -sum(out[r][k] * m[k][3] for k in range(3))
    return out


def translation4(p):
    m = identity4()
    for r in range(3):
        m[r][3] = p[r]
    return m


def angle_axis4(angle, axis):
    """glm::angleAxis(angle, axis) as a matrix: right-handed, axis normalised."""
    m = identity4()
    if length(axis) < 1e-9:
        return m
    x, y, z = (v / length(axis) for v in axis)
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    m[0][:3] = [c + x * x * t, x * y * t - z * s, x * z * t + y * s]
    m[1][:3] = [y * x * t + z * s, c + y * y * t, y * z * t - x * s]
    m[2][:3] = [z * x * t - y * s, z * y * t + x * s, c + z * z * t]
    return m


def transform4(m, p):
    return [sum(m[r][k] * p[k] for k in range(3)) + m[r][3] for r in range(3)]


def node_tm4(node):
    rows = [node.find("*NODE_TM").find("*TM_ROW%d" % i).numbers() for i in range(4)]
    m = identity4()
    for c in range(4):
        for r in range(3):
            m[r][c] = rows[c][r]
    return m


def split_static(local):
    """Translation, rotation and scale of a static local matrix (no scale axis).

    The scale is the length of each column; a mirror (negative determinant)
    goes into the x scale, as the exporter never writes the mirror sign."""
    a = [row[:3] for row in local[:3]]
    columns = [[a[r][c] for r in range(3)] for c in range(3)]
    scales = [length(col) for col in columns]
    if dot(a[0], cross(a[1], a[2])) < 0:
        scales[0] = -scales[0]
    rotation = identity4()
    for r in range(3):
        for c in range(3):
            rotation[r][c] = columns[c][r] / scales[c]
    return [local[r][3] for r in range(3)], rotation, scales


def track_samples(animation, track, sample):
    block = animation.find(track) if animation is not None else None
    return None if block is None else [(e.line, e.numbers()) for e in block.all(sample)]


def evaluate_local(node, static_local, tick, angle_sign=-1.0):
    """The local matrix at `tick` from the node's tracks (the last sample at or
    before tick; nothing is interpolated). angle_sign -1 is Max's convention;
    +1 is the classic mistake, for showing that the oracles catch it."""
    position, rotation, scales = split_static(static_local)
    animation = node.find("*TM_ANIMATION")
    pos = track_samples(animation, "*CONTROL_POS_TRACK", "*CONTROL_POS_SAMPLE")
    if pos:
        before = [v for _, v in pos if v[0] <= tick]
        if before:
            position = before[-1][1:4]
    rot = track_samples(animation, "*CONTROL_ROT_TRACK", "*CONTROL_ROT_SAMPLE")
    if rot is not None:
        rotation = identity4()
        for _, v in rot:
            if v[0] > tick:
                break
            rotation = mul4(angle_axis4(angle_sign * v[4], v[1:4]), rotation)
    scl = track_samples(animation, "*CONTROL_SCALE_TRACK", "*CONTROL_SCALE_SAMPLE")
    if scl:
        before = [v for _, v in scl if v[0] <= tick]
        if before:
            mirror = -1.0 if scales[0] < 0 else 1.0
            scales = [mirror * before[-1][1], before[-1][2], before[-1][3]]
    scale = identity4()
    for i in range(3):
        scale[i][i] = scales[i]
    return mul4(mul4(translation4(position), rotation), scale)


def gaps(ticks, first, last, step):
    """Frame ranges in which a track holds its value (no sample for longer than a step)."""
    held = []
    if ticks and ticks[0] > first:
        held.append((first, ticks[0] - step))
    for a, b in zip(ticks, ticks[1:]):
        if b - a > step:
            held.append((a, b - step))
    if ticks and ticks[-1] < last:
        held.append((ticks[-1], last))
    return held


def check_samples(report, name, animation, scene):
    """The samples are laid out as the exporter writes them."""
    tpf, first, last = scene
    described = []
    for track, sample, fields in (("*CONTROL_POS_TRACK", "*CONTROL_POS_SAMPLE", 4),
                                  ("*CONTROL_ROT_TRACK", "*CONTROL_ROT_SAMPLE", 5),
                                  ("*CONTROL_SCALE_TRACK", "*CONTROL_SCALE_SAMPLE", 8)):
        samples = track_samples(animation, track, sample)
        if samples is None:
            continue
        kind = sample.split("_")[1].lower()
        if not report.require(samples, animation.line, '"%s": empty %s' % (name, track)):
            continue
        ticks = []
        for line, v in samples:
            report.require(len(v) == fields, line, '"%s": %s has %d numbers, expected %d'
                           % (name, sample, len(v), fields))
            tick = int(v[0])
            report.require(tick % tpf == 0 and first * tpf <= tick <= last * tpf, line,
                           '"%s": tick %d is not a frame of the scene' % (name, tick))
            report.require(not ticks or tick > ticks[-1], line, '"%s": ticks do not increase' % name)
            ticks.append(tick)
            if kind == "rot":
                # Angle 0 ("no turn yet") only as the first sample of a track that
                # starts after frame 0: where a node held since frame 0 starts to turn.
                starts_late = not ticks[:-1] and tick > first * tpf
                report.require(abs(length(v[1:4]) - 1.0) < 1e-3 and
                               (0.0 < v[4] or (v[4] == 0.0 and starts_late)) and v[4] <= math.pi + 1e-4, line,
                               '"%s": a rotation sample needs a unit axis and an angle in (0, pi] '
                               '(0 only to start a track after frame 0)' % name)
        if kind != "rot":
            # The exporter leaves out a sample equal to the previous one.
            for (_, a), (line, b) in zip(samples, samples[1:]):
                report.require(a[1:] != b[1:], line, '"%s": sample repeats the previous one' % name)
        steps = [b - a for a, b in zip(ticks, ticks[1:])]
        step = min(steps) if steps else tpf
        held = gaps(ticks, first * tpf, last * tpf, step)
        text = "%s %d" % (kind, len(samples))
        if ticks[0] > first * tpf:
            text += " (none at tick %d)" % (first * tpf)
        if held:
            text += ", holds %s" % ", ".join("%g-%g" % (a / tpf, b / tpf) for a, b in held)
        described.append(text)
    return described


def check_animation(report, root, size):
    """Hierarchy, sample layout and the frame-0 oracles for files with *TM_ANIMATION."""
    nodes = [n for n in root.children if n.key in ("*GEOMOBJECT", "*HELPEROBJECT")]
    if not any(n.find("*TM_ANIMATION") for n in nodes) and not any(n.find("*NODE_PARENT") for n in nodes):
        return
    scene = root.find("*SCENE")
    tpf = int(scene.find("*SCENE_TICKSPERFRAME").args)
    first = int(scene.find("*SCENE_FIRSTFRAME").args)
    last = int(scene.find("*SCENE_LASTFRAME").args)
    tick = first * tpf

    seen, parents, static_locals = {}, {}, {}
    for n in nodes:
        name = n.find("*NODE_NAME").args.strip('"')
        parent = n.find("*NODE_PARENT")
        parent_name = parent.args.strip('"') if parent is not None else None
        # Parents come first; a name that repeats means the nearest earlier node.
        if parent_name is not None:
            report.require(parent_name in seen, parent.line,
                           '"%s": parent "%s" is not an earlier node' % (name, parent_name))
        parent_node = seen.get(parent_name)
        parents[id(n)] = parent_node
        parent_tm = node_tm4(parent_node) if parent_node is not None else identity4()
        static_locals[id(n)] = mul4(inverse_affine(parent_tm), node_tm4(n))
        seen[name] = n
        if n.key == "*HELPEROBJECT":
            report.require(n.find("*HELPER_CLASS") is not None, n.line, '"%s": no *HELPER_CLASS' % name)
            low, high = n.find("*BOUNDINGBOX_MIN"), n.find("*BOUNDINGBOX_MAX")
            if report.require(low is not None and high is not None, n.line, '"%s": no *BOUNDINGBOX_MIN/MAX' % name):
                position = node_tm4(n)
                report.require(all(low.numbers()[k] <= position[k][3] <= high.numbers()[k] for k in range(3)),
                               low.line, '"%s": the bounding box does not hold the node' % name)

    def oracles(angle_sign):
        """Worst local-matrix and vertex differences at the first frame."""
        worlds, worst_local, worst_vertex, per_node = {}, 0.0, 0.0, {}
        for n in nodes:
            local = evaluate_local(n, static_locals[id(n)], tick, angle_sign)
            parent = parents[id(n)]
            world = mul4(worlds[id(parent)], local) if parent is not None else local
            worlds[id(n)] = world
            if n.find("*TM_ANIMATION") is None:
                continue
            # 1. Track oracle: the tracks give the static local matrix.
            static = static_locals[id(n)]
            d_local = max(abs(local[r][c] - static[r][c]) / (1.0 if c < 3 else max(1.0, size))
                          for r in range(3) for c in range(4))
            # 2. Vertex oracle: the world matrix from the tracks puts the
            #    local-space vertices back where the file has them.
            d_vertex = 0.0
            mesh = n.find("*MESH")
            if mesh is not None:
                to_local = inverse_affine(node_tm4(n))
                for v in mesh.find("*MESH_VERTEX_LIST").all("*MESH_VERTEX"):
                    p = v.numbers()[1:4]
                    q = transform4(world, transform4(to_local, p))
                    d_vertex = max(d_vertex, max(abs(q[k] - p[k]) for k in range(3)))
            else:  # a helper: compare its pivot
                tm = node_tm4(n)
                d_vertex = max(abs(world[k][3] - tm[k][3]) for k in range(3))
            per_node[n.find("*NODE_NAME").args.strip('"')] = (d_local, d_vertex)
            worst_local, worst_vertex = max(worst_local, d_local), max(worst_vertex, d_vertex)
        return worst_local, worst_vertex, per_node

    local_tolerance, vertex_tolerance = 1e-3, 1e-3 * size
    worst_local, worst_vertex, per_node = oracles(-1.0)
    for n in nodes:
        name = n.find("*NODE_NAME").args.strip('"')
        animation = n.find("*TM_ANIMATION")
        parent = parents[id(n)]
        text = "  %-12s %-6s parent %-10s" % (name, "helper" if n.key == "*HELPEROBJECT" else "mesh",
                                             parent.find("*NODE_NAME").args.strip('"') if parent else "-")
        if animation is not None:
            report.require(animation.find("*NODE_NAME").args.strip('"') == name, animation.line,
                           '"%s": *TM_ANIMATION names another node' % name)
            d_local, d_vertex = per_node[name]
            report.require(d_local < local_tolerance, animation.line,
                           '"%s": track oracle: the tracks at frame %d give another local matrix (off by %.4f)'
                           % (name, first, d_local))
            report.require(d_vertex < vertex_tolerance, animation.line,
                           '"%s": vertex oracle: the tracks at frame %d move the vertices by %.4f'
                           % (name, first, d_vertex))
            text += "  " + "; ".join(check_samples(report, name, animation, (tpf, first, last)))
        else:
            text += "  no tracks"
        print(text)
    flipped_local, flipped_vertex, _ = oracles(+1.0)
    has_rot = any(track_samples(n.find("*TM_ANIMATION"), "*CONTROL_ROT_TRACK", "*CONTROL_ROT_SAMPLE")
                  for n in nodes)
    print("  frame %d oracles: local matrices off by %.5f (tolerance %g), vertices by %.4f (tolerance %.3f);"
          " with the rotation angles' sign flipped: %.4f and %.2f"
          % (first, worst_local, local_tolerance, worst_vertex, vertex_tolerance, flipped_local, flipped_vertex))
    if has_rot:
        # A model for the animation lessons must catch the classic sign mistake.
        first_track = next(n.find("*TM_ANIMATION") for n in nodes if n.find("*TM_ANIMATION") is not None)
        report.require(flipped_local > local_tolerance and flipped_vertex > vertex_tolerance, first_track.line,
                       "the rotation samples at frame %d cannot tell Max's angle sign from the opposite one" % first)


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
    for helper in root.all("*HELPEROBJECT"):
        check_node_tm(report, helper, helper.find("*NODE_NAME").args.strip('"'))
    corners = [v.numbers()[1:4] for obj in root.all("*GEOMOBJECT")
               for v in obj.find("*MESH").find("*MESH_VERTEX_LIST").all("*MESH_VERTEX")]
    size = length([max(c[k] for c in corners) - min(c[k] for c in corners) for k in range(3)])
    check_animation(report, root, size)
    helpers = len(root.all("*HELPEROBJECT"))
    print("  total: %d objects%s, %d vertices, %d faces, %d materials, %s"
          % (len(root.all("*GEOMOBJECT")), " and %d helpers" % helpers if helpers else "",
             totals[0], totals[1], len(materials),
             "OK" if report.errors == 0 else "%d errors" % report.errors))
    return report.errors


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    # The project's own models (anim2.ASE, copied from assimp, is a real export: not held to these rules).
    paths = sys.argv[1:] or sorted(glob.glob(os.path.join(here, "asa00_*.ASE")))
    errors = sum(check_file(p) for p in paths)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
