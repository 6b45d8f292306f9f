#!/usr/bin/env bash
# The exercise of asa44: --print-visibility FRAME prints, for each node with a visibility track
# (or faded by its parent's), its name, a tab and its visibility at FRAME with 4 decimals.
# - The lesson model's Ghost fades by Bezier keys with flat tangents: 1 at frame 0, 0.3 at
#   frame 50, 0 at frame 100. Half way between two keys with flat tangents the cubic is at the
#   mean of their values (3s^2 - 2s^3 = 1/2 at s = 1/2): 0.65 at frame 25, 0.15 at frame 75.
# - Before the first key and after the last the value holds: 0 at frame 200.
# - The overlap model has no visibility track: nothing is printed.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
model=$source/models/asa00_visibility.ASE
check() {
  "$program" "$model" --print-visibility "$1" > "$out/frame$1.txt"
  printf 'Ghost\t%s\n' "$2" | cmp - "$out/frame$1.txt"
}
check 0 1.0000
check 25 0.6500
check 50 0.3000
check 75 0.1500
check 200 0.0000
"$program" "$source/models/asa00_overlap.ASE" --print-visibility 0 > "$out/none.txt"
[ ! -s "$out/none.txt" ]
