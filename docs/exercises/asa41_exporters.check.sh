#!/usr/bin/env bash
# The exercise of asa41: *MESH_NUMTFACES read as *MESH_NUMTVFACES, the way the step reads
# Blender 2.49's *MESH_NUMCFACES. The textured lesson model with that key loads with exactly
# one warning, at the key's line, and draws the very picture of the file with the right key;
# a wrong count with that key is one error line that names the key the file wrote.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
model=$source/models/asa00_textured.ASE
line=$(grep -n '\*MESH_NUMTVFACES' "$model" | head -1 | cut -d: -f1)
mkdir -p "$out/slip"
sed 's/\*MESH_NUMTVFACES/*MESH_NUMTFACES/' "$model" > "$out/slip/textured.ASE"
cp "$source"/models/*.bmp "$out/slip/" 2> /dev/null || true
"$program" "$out/slip/textured.ASE" --load-only > /dev/null 2> "$out/stderr.txt"
[ "$(wc -l < "$out/stderr.txt")" -eq 1 ]
grep -qx "$out/slip/textured.ASE:$line: warning: \*MESH_NUMTFACES is read as \*MESH_NUMTVFACES, the texture face count" "$out/stderr.txt"
"$program" "$model" --headless --size 240x180 --screenshot "$out/right.png" > /dev/null
"$program" "$out/slip/textured.ASE" --headless --size 240x180 --screenshot "$out/slip.png" > /dev/null 2>&1
cmp "$out/right.png" "$out/slip.png"
# A count that is not the face count: one error line, with the key as written.
sed 's/\*MESH_NUMTVFACES.*/*MESH_NUMTFACES 1/' "$model" > "$out/slip/wrong.ASE"
status=0
"$program" "$out/slip/wrong.ASE" --load-only > /dev/null 2> "$out/wrong.txt" || status=$?
[ "$status" -eq 1 ] && [ "$(wc -l < "$out/wrong.txt")" -eq 1 ]
grep -q "error: \*MESH_NUMTFACES 1 differs from \*MESH_NUMFACES " "$out/wrong.txt"
