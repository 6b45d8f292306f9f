#!/usr/bin/env bash
# tests/snapshot.sh - one snapshot test: run a step, compare its output with a golden.
#
#   snapshot.sh text|stdout|image STEP_EXE GOLDEN OUT_DIR [STEP ARGUMENTS...]
#
# text:   the step writes its output with --out; it must equal GOLDEN byte for byte.
# stdout: what the step prints (a --print-... option) must equal GOLDEN byte for byte.
# image: the step renders headless at 480x360; compared by image_compare (beside
#        this script's build output, $IMAGE_COMPARE) under the snapshot tolerance of
#        docs/testing.md (at most 0.1 % of the pixels over 4/255).
#        The headless backend is the step's default, or ASE_HEADLESS_BACKEND (osmesa,
#        egl), which the step reads itself; the STEP.egl tests set it to egl.
# On failure: actual, expected and diff land in OUT_DIR, and their paths are printed.
# Goldens are rewritten only with ASE_UPDATE_GOLDENS=1; a missing golden fails.
set -u
kind=$1 exe=$2 golden=$3 out=$4
shift 4
mkdir -p "$out"
name=$(basename "$golden")
actual="$out/actual-$name"
rm -f "$actual"

if [ "$kind" = text ]; then
  "$exe" "$@" --out "$actual" || { echo "FAIL: $exe exited with $?"; exit 1; }
elif [ "$kind" = stdout ]; then
  "$exe" "$@" > "$actual" || { echo "FAIL: $exe exited with $?"; exit 1; }
else
  [ -n "${ASE_HEADLESS_BACKEND:-}" ] && echo "backend: $ASE_HEADLESS_BACKEND (ASE_HEADLESS_BACKEND)"
  "$exe" "$@" --headless --size 480x360 --screenshot "$actual" || { echo "FAIL: $exe exited with $?"; exit 1; }
fi

if [ "${ASE_UPDATE_GOLDENS:-}" = 1 ]; then
  mkdir -p "$(dirname "$golden")"
  cp "$actual" "$golden"
  echo "UPDATED golden $golden - look at it before you commit it"
  exit 0
fi
if [ ! -f "$golden" ]; then
  echo "FAIL: no golden $golden"
  echo "      actual output: $actual"
  echo "      (check it, then create the golden with ASE_UPDATE_GOLDENS=1)"
  exit 1
fi

if [ "$kind" != image ]; then
  if cmp -s "$actual" "$golden"; then
    echo "PASS: output equals $golden"
    exit 0
  fi
  cp "$golden" "$out/expected-$name"
  diff -u "$golden" "$actual" | head -40
  echo "FAIL: output differs from $golden"
  echo "      actual:   $actual"
  echo "      expected: $out/expected-$name"
  exit 1
fi

cp "$golden" "$out/expected-$name"
"${IMAGE_COMPARE:?IMAGE_COMPARE is set by CTest}" "$actual" "$golden" --diff "$out/diff-$name"
status=$?
if [ $status -ne 0 ]; then
  echo "FAIL: $actual differs from $golden"
  echo "      actual:   $actual"
  echo "      expected: $out/expected-$name"
  echo "      diff:     $out/diff-$name"
fi
exit $status
