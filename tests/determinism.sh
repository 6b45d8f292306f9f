#!/usr/bin/env bash
# tests/determinism.sh STEP_EXE IMAGE_COMPARE OUT_DIR
# Renders the step three times: twice as usual, once with llvmpipe on one thread.
# All three must be identical to the last bit (image_compare --exact).
set -eu
exe=$1 compare=$2 out=$3
mkdir -p "$out"
"$exe" --headless --size 480x360 --screenshot "$out/first.png" > /dev/null
"$exe" --headless --size 480x360 --screenshot "$out/second.png" > /dev/null
LP_NUM_THREADS=1 "$exe" --headless --size 480x360 --screenshot "$out/one_thread.png" > /dev/null
"$compare" "$out/second.png" "$out/first.png" --exact
"$compare" "$out/one_thread.png" "$out/first.png" --exact
