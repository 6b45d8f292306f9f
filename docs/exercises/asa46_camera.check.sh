#!/usr/bin/env bash
# The exercise of asa46: --print-on-screen WxH prints, for each camera of the file, the pixel
# where each node's pivot lands in a window of W x H (x to the right, y down from the top left),
# at --frame. Checked on tests/data/asa46_two_cameras.ASE, against numbers worked by hand from
# the file: the Free camera "Front" stands 100 in front of the cube's pivot (the middle of its
# bottom face) and 20 above it, with a horizontal field of view of 60 degrees. In 480x360 the
# pivot is at x 240 and y 180 + 180 * 20 / (100 * tan(30) * 360 / 480) = 263.1; in 360x360, at
# y 180 + 180 * 20 / (100 * tan(30)) = 242.4 (the vertical field of view follows the window).
# The Target camera "Corner" has its target in the middle of the picture, and so has models/
# anim2.ASE's camera at frame 50 (within 0.5 pixel). A size that is not WxH is a usage error.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
two=$source/tests/data/asa46_two_cameras.ASE
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit (d < -0.5 || d > 0.5) ? 1 : 0 }'; }
at() { awk -v camera="$2" -v node="$3" '/^[^ ]/ { c = $1 } c == camera && $1 == node && $2 == "at" { sub(",", "", $3); print $3, $4 }' "$1"; }
"$program" "$two" --print-on-screen 480x360 > "$out/wide.txt"
[ "$(head -1 "$out/wide.txt")" = "Front (480x360):" ]
read -r x y <<< "$(at "$out/wide.txt" Front Cube)"
near "$x" 240 && near "$y" 263.1
read -r x y <<< "$(at "$out/wide.txt" Corner Corner.Target)"
near "$x" 240 && near "$y" 180
"$program" "$two" --print-on-screen 360x360 > "$out/square.txt"
read -r x y <<< "$(at "$out/square.txt" Front Cube)"
near "$x" 180 && near "$y" 242.4
"$program" "$source/models/anim2.ASE" --print-on-screen 480x360 --frame 50 > "$out/anim2.txt"
read -r x y <<< "$(at "$out/anim2.txt" Camera01 Camera01.Target)"
near "$x" 240 && near "$y" 180
status=0
"$program" "$two" --print-on-screen 480 > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ]
