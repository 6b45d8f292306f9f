#!/usr/bin/env python3
"""tests/texture_vertex_count.py - the original's summary point 5, counted.

    texture_vertex_count.py CORPUS_DIR MODELS_DIR

The original's closing summary says (point 5) that a mesh has at most as many
positions as texture coordinates: *MESH_NUMVERTEX <= *MESH_NUMTVERTEX, because
Max can share one position between several texture vertices. It is a rule of
thumb, not a rule of the format. This script counts it over every .ASE file of
the shared corpus and of models/ and prints, in a fixed order, how many meshes
with texture vertices keep it and which do not. The test compares the printout
with tests/golden/corpus/positions_vs_texture_vertices.txt, so the docs can
quote the numbers honestly and a change in the corpus shows.

The counts are read from the *MESH_NUMVERTEX and *MESH_NUMTVERTEX lines of each
*GEOMOBJECT (UTF-16 files are decoded by their byte-order mark).
"""
import os
import re
import sys


def read_text(path):
    data = open(path, "rb").read()
    if data[:2] == b"\xff\xfe":
        return data[2:].decode("utf-16-le", "replace")
    if data[:2] == b"\xfe\xff":
        return data[2:].decode("utf-16-be", "replace")
    return data.decode("latin-1")


def meshes(text):
    """(node name, positions, texture vertices) for each *GEOMOBJECT."""
    found = []
    for block in re.split(r"^\s*\*GEOMOBJECT\s*\{", text, flags=re.M)[1:]:
        name = re.search(r'\*NODE_NAME\s+"([^"]*)"', block)
        nv = re.search(r"\*MESH_NUMVERTEX\s+(\d+)", block)
        nt = re.search(r"\*MESH_NUMTVERTEX\s+(\d+)", block)
        if nv:
            found.append((name.group(1) if name else "?", int(nv.group(1)), int(nt.group(1)) if nt else 0))
    return found


def files_under(root):
    for folder, dirs, names in os.walk(root):
        dirs.sort()
        for n in sorted(names):
            if n.lower().endswith(".ase"):
                yield os.path.join(folder, n)


def main():
    corpus, models = sys.argv[1:3]
    total = textured = keeps = fewer = 0
    exceptions = []
    file_count = 0
    for label, root in (("corpus", corpus), ("models", models)):
        for path in files_under(root):
            file_count += 1
            rel = label + "/" + os.path.relpath(path, root)
            for name, nv, nt in meshes(read_text(path)):
                total += 1
                if nt == 0:
                    continue
                textured += 1
                if nv <= nt:
                    keeps += 1
                    fewer += nv < nt
                else:
                    exceptions.append("  %s  %s  %d positions, %d texture vertices" % (rel, name, nv, nt))
    print("%d files, %d meshes, %d of them with texture vertices" % (file_count, total, textured))
    print("positions <= texture vertices in %d of the %d meshes with texture vertices" % (keeps, textured))
    print("  (fewer positions than texture vertices in %d, as many in %d)" % (fewer, keeps - fewer))
    print("more positions than texture vertices in %d%s" % (len(exceptions), ":" if exceptions else ""))
    for line in exceptions:
        print(line)


if __name__ == "__main__":
    main()
