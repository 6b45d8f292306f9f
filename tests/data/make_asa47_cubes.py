#!/usr/bin/env python3
"""Writes asa47's test cubes (tests/data/asa47_cube_*.ASE): one 32-unit box, 8 positions and
12 faces, in four versions that differ only in what a corner carries.

  smooth   every face in smoothing group 1, a colour per position: nothing differs at a
           position, so 8 vertices (each corner's normal is (+-1, +-1, +-1) / sqrt 3)
  sides    a smoothing group per side, as Max's box has: 3 normals at each position, 24
  uv       group 1, but each side its own 4 texture vertices: 3 at each position, 24
  normals  *MESH_NORMALS, one per side, written in the node's space; the node is turned 90
           degrees about z, so the normal the viewer shows is the written one turned: 24

Run: python3 tests/data/make_asa47_cubes.py tests/data
"""
import os
import sys

POSITIONS = [(-16, -16, -16), (16, -16, -16), (-16, 16, -16), (16, 16, -16),
             (-16, -16, 16), (16, -16, 16), (-16, 16, 16), (16, 16, 16)]
# Each side as a quad p q r t, drawn as the faces p q r and r t p (outward, counter-clockwise in Max).
SIDES = [((0, 2, 3, 1), (0, 0, -1)), ((4, 5, 7, 6), (0, 0, 1)), ((0, 1, 5, 4), (0, -1, 0)),
         ((1, 3, 7, 5), (1, 0, 0)), ((3, 2, 6, 7), (0, 1, 0)), ((2, 0, 4, 6), (-1, 0, 0))]
QUAD_UV = [(0, 0), (1, 0), (1, 1), (0, 1)]  # of p, q, r, t


def turn(p):  # 90 degrees about z: (x, y, z) -> (-y, x, z)
    return (-p[1], p[0], p[2])


def cube(kind):
    faces = []  # (corners, side)
    for s, (quad, _) in enumerate(SIDES):
        p, q, r, t = quad
        faces += [((p, q, r), s, (0, 1, 2)), ((r, t, p), s, (2, 3, 0))]
    positions = [turn(p) for p in POSITIONS] if kind == 'normals' else POSITIONS
    rows = [(0, 1, 0), (-1, 0, 0), (0, 0, 1), (0, 0, 0)] if kind == 'normals' else [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, 0, 0)]
    f = lambda v: '\t'.join('%.4f' % x for x in v)
    out = ['*3DSMAX_ASCIIEXPORT\t200', '*COMMENT "asa47 test cube: %s (tests/data/make_asa47_cubes.py)"' % kind,
           '*SCENE {', '\t*SCENE_FILENAME "asa47_cube_%s.max"' % kind, '\t*SCENE_FIRSTFRAME 0', '\t*SCENE_LASTFRAME 100',
           '\t*SCENE_FRAMESPEED 30', '\t*SCENE_TICKSPERFRAME 160', '}',
           '*GEOMOBJECT {', '\t*NODE_NAME "Cube"', '\t*NODE_TM {', '\t\t*NODE_NAME "Cube"']
    out += ['\t\t*TM_ROW%d %s' % (i, f(r)) for i, r in enumerate(rows)]
    out += ['\t}', '\t*MESH {', '\t\t*TIMEVALUE 0', '\t\t*MESH_NUMVERTEX 8', '\t\t*MESH_NUMFACES 12', '\t\t*MESH_VERTEX_LIST {']
    out += ['\t\t\t*MESH_VERTEX %d\t%s' % (i, f(p)) for i, p in enumerate(positions)]
    out += ['\t\t}', '\t\t*MESH_FACE_LIST {']
    for i, (c, s, _) in enumerate(faces):
        group = s + 2 if kind == 'sides' else 1
        out.append('\t\t\t*MESH_FACE %d:\tA: %d B: %d C: %d AB: 1 BC: 1 CA: 0\t *MESH_SMOOTHING %d \t*MESH_MTLID 0' % (i, c[0], c[1], c[2], group))
    out.append('\t\t}')
    if kind == 'uv':
        out += ['\t\t*MESH_NUMTVERTEX 24', '\t\t*MESH_TVERTLIST {']
        out += ['\t\t\t*MESH_TVERT %d\t%s' % (4 * s + k, f(QUAD_UV[k] + (0,))) for s in range(6) for k in range(4)]
        out += ['\t\t}', '\t\t*MESH_NUMTVFACES 12', '\t\t*MESH_TFACELIST {']
        out += ['\t\t\t*MESH_TFACE %d\t%d\t%d\t%d' % ((i,) + tuple(4 * s + k for k in q)) for i, (_, s, q) in enumerate(faces)]
        out.append('\t\t}')
    if kind == 'smooth':  # r, g, b = 1 where x, y, z is positive
        out += ['\t\t*MESH_NUMCVERTEX 8', '\t\t*MESH_CVERTLIST {']
        out += ['\t\t\t*MESH_VERTCOL %d\t%s' % (i, f(tuple(1 if x > 0 else 0 for x in p))) for i, p in enumerate(positions)]
        out += ['\t\t}', '\t\t*MESH_NUMCVFACES 12', '\t\t*MESH_CFACELIST {']
        out += ['\t\t\t*MESH_CFACE %d\t%d\t%d\t%d' % ((i,) + c) for i, (c, _, _) in enumerate(faces)]
        out.append('\t\t}')
    if kind == 'normals':  # the side's outward normal in the node's own axes (before the turn)
        out.append('\t\t*MESH_NORMALS {')
        for i, (c, s, _) in enumerate(faces):
            n = f(SIDES[s][1])
            out.append('\t\t\t*MESH_FACENORMAL %d\t%s' % (i, n))
            out += ['\t\t\t\t*MESH_VERTEXNORMAL %d\t%s' % (v, n) for v in c]
        out.append('\t\t}')
    out += ['\t}', '\t*WIREFRAME_COLOR 0.6000\t0.7000\t0.8000', '}', '']
    return '\n'.join(out)


if __name__ == '__main__':
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    for kind in ('smooth', 'sides', 'uv', 'normals'):
        with open(os.path.join(folder, 'asa47_cube_%s.ASE' % kind), 'w', newline='\n') as out:
            out.write(cube(kind))
