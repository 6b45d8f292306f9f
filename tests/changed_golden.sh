#!/usr/bin/env bash
# tests/changed_golden.sh STEP_EXE IMAGE_COMPARE GOLDEN OUT_DIR
# Paints a block over a copy of a good golden and runs the real snapshot test
# against it: the test must fail, and say so with its figures and diff image.
set -u
exe=$1 compare=$2 golden=$3 out=$4
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
"$compare" --paint "$golden" "$out/changed.png" || exit 1
IMAGE_COMPARE=$compare ASE_UPDATE_GOLDENS= bash "$here/snapshot.sh" image "$exe" "$out/changed.png" "$out/run" > "$out/log" 2>&1
status=$?
cat "$out/log"
if [ $status -eq 0 ]; then
  echo "FAIL: the snapshot test passed against a golden with a painted block"
  exit 1
fi
grep -q "FAIL" "$out/log" && [ -f "$out/run/diff-changed.png" ] || { echo "FAIL: no failure report or diff image"; exit 1; }
echo "PASS: the changed golden was caught (exit $status)"
