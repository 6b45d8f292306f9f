#!/usr/bin/env bash
# The exercise of asa47: --print-triangles SURFACE prints, after the line of headings
# "triangle      a      b      c", one line per triangle of the surface: its number and the
# three vertex numbers the index buffer holds for it (the numbers of --print-vertices), in the
# order they are drawn. Checked on the textured box (one surface: 12 triangles over its 24
# vertices, each used; triangle 0 is the file's face 0, its corners A, C, B) and on the
# sub-material box (surface 2: 2 triangles, over the 4 vertices of --print-vertices 2); a
# surface that is not there is a usage error (exit status 2).
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
box=$source/models/asa00_textured.ASE sub=$source/models/asa00_submaterial.ASE
"$program" "$box" --print-triangles 0 > "$out/box.txt"
"$program" "$box" --print-vertices 0 > "$out/box_vertices.txt"
[ "$(head -1 "$out/box.txt")" = "triangle      a      b      c" ]
[ "$(tail -n +2 "$out/box.txt" | wc -l)" -eq 12 ]
[ "$(tail -n +2 "$out/box.txt" | awk '{ print $1 }' | tr '\n' ' ')" = "0 1 2 3 4 5 6 7 8 9 10 11 " ]
# The vertex numbers used are those --print-vertices lists: all 24.
used=$(tail -n +2 "$out/box.txt" | awk '{ print $2; print $3; print $4 }' | sort -n | uniq | tr '\n' ' ')
listed=$(tail -n +3 "$out/box_vertices.txt" | awk '{ print $1 }' | sort -n | tr '\n' ' ')
[ "$used" = "$listed" ] && [ "$(echo $used | wc -w)" -eq 24 ]
# Triangle 0 is the file's face 0, drawn A, C, B: the positions of its three vertices.
face=$(grep -m1 -E '\*MESH_FACE +0:' "$box")
corner() { echo "$face" | sed -E "s/.*[[:space:]]$1: *([0-9]+).*/\1/"; }
position() { grep -E "\*MESH_VERTEX +$1[[:space:]]" "$box" | awk '{ printf "%.4f %.4f %.4f", $3, $4, $5 }'; }
shown() { awk -v v="$1" 'NR > 2 && $1 == v { printf "%.4f %.4f %.4f", $2, $3, $4 }' "$out/box_vertices.txt"; }
read -r _ a b c < <(sed -n 2p "$out/box.txt")
[ "$(shown "$a")" = "$(position "$(corner A)")" ]
[ "$(shown "$b")" = "$(position "$(corner C)")" ]
[ "$(shown "$c")" = "$(position "$(corner B)")" ]
# A sub-material's surface: its own triangles, over its own vertices.
"$program" "$sub" --print-triangles 2 > "$out/sub.txt"
[ "$(tail -n +2 "$out/sub.txt" | wc -l)" -eq 2 ]
used=$(tail -n +2 "$out/sub.txt" | awk '{ print $2; print $3; print $4 }' | sort -n | uniq | tr '\n' ' ')
listed=$("$program" "$sub" --print-vertices 2 | tail -n +3 | awk '{ print $1 }' | sort -n | tr '\n' ' ')
[ "$used" = "$listed" ]
# A surface that is not there.
status=0
"$program" "$box" --print-triangles 1 > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ]
