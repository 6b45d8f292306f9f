#!/usr/bin/env python3
"""tests/make_big_grid.py OUT.ASE [N] - a big single-mesh ASE file for the text-path benchmark.

An N x N grid (default 500: 251,001 vertices, 500,000 faces, about 69 MB), written as
3ds Max writes a mesh: *SCENE, one *GEOMOBJECT with its *NODE_TM, *MESH_VERTEX_LIST
and *MESH_FACE_LIST with edge flags, smoothing group and material id on every face.
Written at benchmark time into the build folder; never committed.
"""
import sys


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 500
    verts = (n + 1) * (n + 1)
    faces = 2 * n * n
    with open(out, "w", newline="\r\n") as f:
        w = f.write
        w('*3DSMAX_ASCIIEXPORT\t200\n*COMMENT "AsciiExport Version  2,00 - benchmark grid"\n')
        w("*SCENE {\n\t*SCENE_FILENAME \"grid.max\"\n\t*SCENE_FIRSTFRAME 0\n\t*SCENE_LASTFRAME 100\n"
          "\t*SCENE_FRAMESPEED 30\n\t*SCENE_TICKSPERFRAME 160\n}\n")
        w('*GEOMOBJECT {\n\t*NODE_NAME "Grid"\n\t*NODE_TM {\n\t\t*NODE_NAME "Grid"\n'
          "\t\t*INHERIT_POS 0 0 0\n\t\t*INHERIT_ROT 0 0 0\n\t\t*INHERIT_SCL 0 0 0\n"
          "\t\t*TM_ROW0 1.0000\t0.0000\t0.0000\n\t\t*TM_ROW1 0.0000\t1.0000\t0.0000\n"
          "\t\t*TM_ROW2 0.0000\t0.0000\t1.0000\n\t\t*TM_ROW3 0.0000\t0.0000\t0.0000\n"
          "\t\t*TM_POS 0.0000\t0.0000\t0.0000\n\t}\n")
        w(f"\t*MESH {{\n\t\t*TIMEVALUE 0\n\t\t*MESH_NUMVERTEX {verts}\n\t\t*MESH_NUMFACES {faces}\n"
          "\t\t*MESH_VERTEX_LIST {\n")
        step = 100.0 / n
        lines = []
        i = 0
        for y in range(n + 1):
            for x in range(n + 1):
                z = ((x * 7 + y * 13) % 17) * 0.05
                lines.append(f"\t\t\t*MESH_VERTEX {i:5d}\t{x * step - 50:.4f}\t{y * step - 50:.4f}\t{z:.4f}\n")
                i += 1
            if len(lines) > 50000:
                w("".join(lines)); lines = []
        w("".join(lines)); lines = []
        w("\t\t}\n\t\t*MESH_FACE_LIST {\n")
        i = 0
        for y in range(n):
            for x in range(n):
                a = y * (n + 1) + x
                b, c, d = a + 1, a + n + 2, a + n + 1
                for (p, q, r) in ((a, b, c), (c, d, a)):
                    lines.append(f"\t\t\t*MESH_FACE {i:5d}:    A: {p:5d} B: {q:5d} C: {r:5d} AB:    1 BC:    1 CA:    0"
                                 f"\t *MESH_SMOOTHING 1 \t*MESH_MTLID 0\n")
                    i += 1
            if len(lines) > 50000:
                w("".join(lines)); lines = []
        w("".join(lines))
        w("\t\t}\n\t}\n\t*PROP_MOTIONBLUR 0\n\t*PROP_CASTSHADOW 1\n\t*PROP_RECVSHADOW 1\n"
          "\t*WIREFRAME_COLOR 0.6000\t0.8941\t0.6000\n}\n")


if __name__ == "__main__":
    main()
