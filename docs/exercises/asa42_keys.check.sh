#!/usr/bin/env bash
# The exercise of asa42: --print-keys prints every key of every key-framed channel of the lesson
# model, in the course's axes (Max's x y z as x z y), a Bezier key with its in and out tangents;
# a sampled channel (the Mixed box's rotation) prints no keys.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
"$program" "$source/models/asa00_keys.ASE" --print-keys > "$out/keys.txt" 2> /dev/null
grep -qx 'Linear position 4800 -60.0000 40.0000 0.0000' "$out/keys.txt"
grep -qx 'Bezier position 0 -20.0000 0.0000 0.0000 in 0.0000 0.0000 0.0000 out 0.0000 0.0125 0.0000' "$out/keys.txt"
grep -qx 'Bezier scale 8000 1.6000 0.6000 1.6000 in 0.0000 0.0000 0.0000 out 0.0000 0.0000 0.0000' "$out/keys.txt"
grep -q '^Linear rotation 8000 1.5708 ' "$out/keys.txt"
grep -q '^Mixed position ' "$out/keys.txt"
if grep -q '^Mixed rotation' "$out/keys.txt"; then exit 1; fi
[ "$(grep -c '' "$out/keys.txt")" -eq 16 ]  # Linear 4 + 3, Bezier 3 + 3, Mixed 3 (asa42 reads no TCB keys)
