#!/usr/bin/env python3
"""A second reader of ASE text, for asa47's --print-surfaces and --print-vertices.

It reads the file itself (no code of the steps) and works out what a loader that splits
corners must upload: per surface (a *GEOMOBJECT's faces of one sub-material) the distinct
corners, a corner being (position, texture vertex, colour vertex, normal), and the triangles.
Like DarkRadiant's ASE tests (test/Models.cpp), it then gives each vertex's colour and its
normal after the node matrix.

What a corner's normal is, as the lesson documents it (normals.h):
  - with *MESH_NORMALS: the *MESH_VERTEXNORMAL of the corner, made unit length in single
    precision (two corners share a normal when the unit vectors are the same floats);
  - without: from the smoothing groups: at the corner's vertex, the faces around it that share a
    group with the face, each weighted by its angle there, in the node's local space (two
    corners share it when the same faces are summed); a face in no group has its own
    normal (shared when the two faces' normals agree to 1e-5).
The vertices of a geometry are numbered as they are first met: faces in file order, corners
A, C, B (the lesson turns every face over when it swaps y and z). A face's *MESH_MTLID picks
sub-material (id modulo their count); the surfaces of a geometry are its sub-materials that
have faces, in order; a geometry without a material is one surface.

  surface_counts.py FILE                   per surface: surface mesh range vertices triangles
  surface_counts.py FILE --vertices S      surface S's vertices: index x y z u v r g b nx ny nz
                                           (the file's axes, v as written, normal after *NODE_TM)
  surface_counts.py --check PROGRAM FILE...  PROGRAM's --print-surfaces and --print-vertices
                                           against this reader; exit 1 on any difference
"""
import math
import re
import struct
import subprocess
import sys

TOKEN = re.compile(r'"[^"]*"|\S+')


def f32(x):
    return struct.unpack('<f', struct.pack('<f', x))[0]


def read_text(path):
    data = open(path, 'rb').read()
    if data[:2] in (b'\xff\xfe', b'\xfe\xff'):
        return data.decode('utf-16')
    return data.decode('latin-1')


def parse_tree(text):
    """Blocks as (key, tokens, children); every line a node, '{' opens its children."""
    root = ('', [], [])
    stack = [root]
    for line in text.splitlines():
        tokens = TOKEN.findall(line.strip())
        if not tokens:
            continue
        if tokens[0] == '}':
            if len(stack) > 1:
                stack.pop()
            continue
        opens = tokens[-1] == '{'
        node = (tokens[0], tokens[1:-1] if opens else tokens[1:], [], line)
        stack[-1][2].append(node)
        if opens:
            stack.append(node)
    return root


def child(node, key):
    return next((c for c in node[2] if c[0] == key), None)


def children(node, key):
    return [c for c in node[2] if c[0] == key]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def unit(v):
    length = math.sqrt(sum(x * x for x in v))
    return tuple(x / length for x in v) if length > 0 else None


def unit_f32(v):
    """v made unit length as the lesson does it: single precision, in its order x, z, y."""
    x, y, z = (f32(c) for c in v)
    length = f32(math.sqrt(f32(f32(f32(x * x) + f32(z * z)) + f32(y * y))))
    if length <= 0:
        return None
    return (f32(x / length), f32(y / length), f32(z / length))


class Matrix:
    """*NODE_TM: rows 0-2 are the node's axes (the columns of A), row 3 its position."""

    def __init__(self, rows):
        self.rows = rows
        a = [[rows[c][r] for c in range(3)] for r in range(3)]
        self.det = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                    + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
        # The cofactors of A: inverse(A) is their transpose over det, inverse(A)^T is them over det.
        self.cof = [[(a[(r + 1) % 3][(c + 1) % 3] * a[(r + 2) % 3][(c + 2) % 3]
                      - a[(r + 1) % 3][(c + 2) % 3] * a[(r + 2) % 3][(c + 1) % 3]) for c in range(3)] for r in range(3)]

    def to_local(self, p):
        d = sub(p, self.rows[3])
        return tuple(sum(self.cof[r][c] * d[r] for r in range(3)) / self.det for c in range(3))

    def normal_to_world(self, n):
        v = tuple(sum(self.cof[r][c] * n[c] for c in range(3)) / self.det for r in range(3))
        return unit(v) or (0.0, 0.0, 0.0)


def numbers(tokens, count, first=0):
    return [float(t) for t in tokens[first:first + count]]


def face_corners(line):
    m = re.search(r'A:\s*(\d+)\s+B:\s*(\d+)\s+C:\s*(\d+)', line)
    smoothing = re.search(r'\*MESH_SMOOTHING([^*]*)', line)
    mask = 0
    if smoothing:
        for g in re.split(r'[,\s]+', smoothing.group(1).strip()):
            if g and int(g) > 0:
                mask |= 1 << (int(g) - 1)
    mtl = re.search(r'\*MESH_MTLID\s+(\d+)', line)
    return (int(m.group(1)), int(m.group(2)), int(m.group(3))), mask, int(mtl.group(1)) if mtl else 0


def indexed(block, key, width):
    out = {}
    for c in children(block, key) if block else []:
        out[int(c[1][0].rstrip(':'))] = numbers(c[1], width, 1)
    return [out[i] for i in sorted(out)]


class Mesh:
    def __init__(self, geom, materials):
        self.name = child(geom, '*NODE_NAME')[1][0].strip('"')
        tm = child(geom, '*NODE_TM')
        self.tm = Matrix([numbers(child(tm, '*TM_ROW%d' % r)[1], 3) for r in range(4)])
        ref = child(geom, '*MATERIAL_REF')
        self.subs = None if ref is None else materials[int(ref[1][0])]
        mesh = child(geom, '*MESH')
        self.positions = [tuple(v) for v in indexed(child(mesh, '*MESH_VERTEX_LIST'), '*MESH_VERTEX', 3)]
        faces = [face_corners(c[3]) for c in children(child(mesh, '*MESH_FACE_LIST') or ('', [], []), '*MESH_FACE')]
        self.faces = [f[0] for f in faces]
        self.smoothing = [f[1] for f in faces]
        self.mtl = [f[2] for f in faces]
        self.tverts = indexed(child(mesh, '*MESH_TVERTLIST'), '*MESH_TVERT', 2)
        self.tfaces = [tuple(int(x) for x in t) for t in indexed(child(mesh, '*MESH_TFACELIST'), '*MESH_TFACE', 3)]
        self.cverts = indexed(child(mesh, '*MESH_CVERTLIST'), '*MESH_VERTCOL', 3)
        self.cfaces = [tuple(int(x) for x in t) for t in indexed(child(mesh, '*MESH_CFACELIST'), '*MESH_CFACE', 3)]
        self.file_normals = None
        normals = child(mesh, '*MESH_NORMALS')
        if normals is not None:
            self.file_normals = {}
            face = -1
            for c in normals[2]:
                if c[0] == '*MESH_FACENORMAL':
                    face, corner = int(c[1][0]), 0
                elif c[0] == '*MESH_VERTEXNORMAL':
                    self.file_normals[(face, corner)] = tuple(numbers(c[1], 3, 1))
                    corner += 1
        self.local = [self.tm.to_local(p) for p in self.positions]
        self.build()

    def face_normal(self, i):
        a, b, c = (self.local[v] for v in self.faces[i])
        return unit(cross(sub(b, a), sub(c, a))) or (0.0, 0.0, 1.0)

    def angle(self, i, v):
        a, b, c = self.faces[i]
        others = [x for x in (a, b, c) if x != v] if (a, b, c).count(v) == 1 else [b, c]
        p = self.local[v]
        e1, e2 = sub(self.local[others[0]], p), sub(self.local[others[1]], p)
        l1, l2 = math.sqrt(sum(x * x for x in e1)), math.sqrt(sum(x * x for x in e2))
        if l1 == 0 or l2 == 0:
            return 0.0
        return math.acos(max(-1.0, min(1.0, sum(x * y for x, y in zip(e1, e2)) / (l1 * l2))))

    def corner_normal(self, i, k, around):
        """(key, local normal) of corner k (0, 1, 2 = A, B, C) of face i."""
        if self.file_normals is not None:
            n = self.file_normals[(i, k)]
            key = unit_f32(n)
            if key is not None:
                return ('file',) + key, n
            return ('flat',) + tuple(round(x, 5) for x in self.face_normal(i)), self.face_normal(i)
        groups, v = self.smoothing[i], self.faces[i][k]
        if groups:
            faces = [(f, self.angle(f, v)) for f in around[v] if self.smoothing[f] & groups]
            total = [0.0, 0.0, 0.0]
            for f, w in faces:
                total = [t + w * x for t, x in zip(total, self.face_normal(f))]
            n = unit(total)
            if n is not None:
                return ('smooth', frozenset(f for f, _ in faces)), n
        return ('flat',) + tuple(round(x, 5) for x in self.face_normal(i)), self.face_normal(i)

    def build(self):
        around = [[] for _ in self.positions]
        for i, f in enumerate(self.faces):
            for v in f:
                around[v].append(i)
        self.keys, self.vertices, self.corner_index = {}, [], []
        for i, f in enumerate(self.faces):
            for k in (0, 2, 1):  # A, C, B
                t = self.tfaces[i][k] if self.tfaces else -1
                c = self.cfaces[i][k] if self.cfaces else -1
                nkey, n = self.corner_normal(i, k, around)
                key = (f[k], t, c, nkey)
                if key not in self.keys:
                    self.keys[key] = len(self.vertices)
                    uv = self.tverts[t] if t >= 0 else (0.0, 1.0)
                    color = self.cverts[c] if c >= 0 else (1.0, 1.0, 1.0)
                    self.vertices.append(tuple(self.positions[f[k]]) + tuple(uv) + tuple(color) + self.tm.normal_to_world(n))
                self.corner_index.append(self.keys[key])

    def ranges(self):
        """The faces of each surface, in order."""
        if self.subs is None:
            return [list(range(len(self.faces)))]
        count = max(self.subs, 1)
        groups = [[] for _ in range(count)]
        for i in range(len(self.faces)):
            groups[self.mtl[i] % count if self.subs else 0].append(i)
        return [g for g in groups if g]


class Refused(Exception):
    """The file breaks a rule of the format (an index outside its list): a loader must refuse it."""


def load(path):
    try:
        return load_checked(path)
    except (IndexError, KeyError, AttributeError, TypeError, ValueError, ZeroDivisionError) as e:
        raise Refused('%s: %s: %s' % (path, type(e).__name__, e))


def load_checked(path):
    root = parse_tree(read_text(path))
    materials = [len(children(m, '*SUBMATERIAL')) for m in children(child(root, '*MATERIAL_LIST') or ('', [], []), '*MATERIAL')]
    meshes = [Mesh(g, materials) for g in children(root, '*GEOMOBJECT')]
    surfaces = []
    for m, mesh in enumerate(meshes):
        for r, faces in enumerate(mesh.ranges()):
            used = sorted({mesh.corner_index[3 * f + k] for f in faces for k in range(3)})
            surfaces.append((m, r, used, len(faces)))
    return meshes, surfaces


def surface_lines(surfaces):
    return ['%d %d %d %d %d' % (s, m, r, len(used), tris) for s, (m, r, used, tris) in enumerate(surfaces)]


def vertex_rows(meshes, surfaces, s):
    m, _, used, _ = surfaces[s]
    return [[i] + list(meshes[m].vertices[i]) for i in used]


def run(program, path, *args):
    """PROGRAM's exit status, stdout lines (split at line feeds only: a name may hold a CR), stderr."""
    out = subprocess.run([program, path] + list(args), capture_output=True)
    text = out.stdout.decode('latin-1')
    return out.returncode, (text[:-1] if text.endswith('\n') else text).split('\n'), out.stderr.decode('latin-1')


def lines_of(program, path, *args):
    status, lines, errors = run(program, path, *args)
    if status != 0:
        raise RuntimeError('%s %s %s: exit %d: %s' % (program, path, ' '.join(args), status, errors.strip()))
    return lines


def check(program, path, tolerance=2e-3):
    """Returns the list of differences between PROGRAM and this reader for FILE."""
    try:
        meshes, surfaces = load(path)
    except Refused:
        status, _, errors = run(program, path, '--print-surfaces')
        return [] if status == 1 and ': error: ' in errors else ['%s: refused here, not by %s' % (path, program)]
    status, listed, errors = run(program, path, '--print-surfaces')
    if status == 1 and ': error: ' in errors:
        print('%s: not compared: %s refuses it: %s' % (path, program, errors.strip()))
        return None
    printed = [' '.join(line.split()[:5]) for line in listed[1:-1]]
    problems = ['%s: --print-surfaces %r, expected %r' % (path, a, b)
                for a, b in zip(printed + [''] * len(surfaces), surface_lines(surfaces) + [''] * len(printed)) if a != b]
    # Every vertex of up to 12 surfaces spread over the file (all of them in a small file).
    step = max(1, len(surfaces) // 12)
    for s in range(0, len(surfaces), step):
        rows = [[float(x) for x in line.split()] for line in lines_of(program, path, '--print-vertices', str(s))[2:]]
        expected = vertex_rows(meshes, surfaces, s)
        if len(rows) != len(expected):
            problems.append('%s: surface %d has %d vertices printed, expected %d' % (path, s, len(rows), len(expected)))
            continue
        for got, want in zip(rows, expected):
            scale = [1.0] + [max(1.0, abs(x)) for x in want[1:4]] + [1.0] * 8
            if any(abs(g - w) > tolerance * k for g, w, k in zip(got, want, scale)):
                problems.append('%s: surface %d vertex %s, expected %s' %
                                (path, s, ' '.join('%.4f' % x for x in got), ' '.join('%.4f' % x for x in want)))
                break
    return problems


def main(argv):
    if len(argv) >= 3 and argv[0] == '--check':
        problems, compared = [], 0
        for path in argv[2:]:
            found = check(argv[1], path)
            if found is None:
                continue
            compared += 1
            try:
                surfaces = load(path)[1]
                what = '%d surfaces, %d vertices' % (len(surfaces), sum(len(u) for _, _, u, _ in surfaces))
            except Refused:
                what = 'refused'
            print('%s: %s: %s' % (path, what, 'agree' if not found else '%d differences' % len(found)))
            problems += found
        for p in problems[:40]:
            print(p)
        print('%d of %d files compared, %d differences' % (compared, len(argv) - 2, len(problems)))
        return 1 if problems or compared == 0 else 0
    if len(argv) == 1:
        for line in surface_lines(load(argv[0])[1]):
            print(line)
        return 0
    if len(argv) == 3 and argv[1] == '--vertices':
        meshes, surfaces = load(argv[0])
        for row in vertex_rows(meshes, surfaces, int(argv[2])):
            print('%d ' % row[0] + ' '.join('%.4f' % x for x in row[1:]))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
