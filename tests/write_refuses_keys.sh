#!/usr/bin/env bash
# tests/write_refuses_keys.sh STEP_EXE KEYED_MODEL SAMPLED_MODEL OUT_DIR
# asa42 (section 4.2): the binary file (asa37) holds samples, not keys. --write of a model with a
# key-framed channel must fail with one error line that says so, and write nothing; a sampled
# model still writes, and its .asb still loads.
set -u
exe=$1 keyed=$2 sampled=$3 out=$4
mkdir -p "$out"
rm -f "$out/keyed.asb" "$out/sampled.asb"
"$exe" "$keyed" --write "$out/keyed.asb" > /dev/null 2> "$out/stderr"; status=$?
lines=$(grep -c ': error: ' "$out/stderr")  # (warnings may come before it: asa42 warns for TCB blocks)
if [ $status -ne 1 ] || [ "$lines" -ne 1 ] || ! grep -q ': error: .*key-framed' "$out/stderr" || [ -e "$out/keyed.asb" ]; then
  echo "FAIL: --write of $keyed: exit $status, $lines error lines, file written: $([ -e "$out/keyed.asb" ] && echo yes || echo no)"
  cat "$out/stderr"; exit 1
fi
echo "pass: refused: $(grep ': error: ' "$out/stderr")"
"$exe" "$sampled" --write "$out/sampled.asb" > /dev/null || { echo "FAIL: --write of $sampled"; exit 1; }
"$exe" "$out/sampled.asb" --check || { echo "FAIL: the .asb of $sampled does not load or check"; exit 1; }
echo "pass: $sampled written and read back"
