#!/usr/bin/env bash
# tests/binary_roundtrip.sh all|animated STEP_EXE CORPUS_DIR MODELS_DIR OUT_DIR
# asa38 (section 3.8): a model written as a binary file (--write) and read back must be the
# model the text gives. Each file is written to OUT_DIR, then both forms print the
# same things and the outputs must be equal byte for byte:
#   all:      every ASE file of the corpus and of models/: --print-tm, --print-tracks,
#             --print-scene, and --print-world at frame 0 and a middle frame; and where the
#             step has them (asa31, asa34, asa35 on) --print-materials, --print-lights, --compare-normals;
#   animated: every animated file (the oracle's list): --print-world at the first,
#             a fractional middle and the last frame, and --check.
# A file the text reader refuses must be refused by --write too (nothing written).
set -u
mode=$1 exe=$2 corpus=$3 models=$4 out=$5
mkdir -p "$out"
# The step's own print options (later steps hold more of the model, and print it).
extra=()
for option in --print-materials --print-lights --compare-normals; do
  "$exe" --help 2>&1 | grep -q -e "$option" && extra+=("$option")
done
if [ "$mode" = animated ]; then
  mapfile -t files < <(sed -n '/^animated=(/,/^)/p' "$(dirname "$0")/oracle.sh" | grep '^ *"' |
    sed -e 's/^ *"//' -e 's/"$//' -e "s|\$corpus|$corpus|" -e "s|\$models|$models|")
else
  mapfile -d '' files < <(find "$corpus" "$models" -type f \( -iname '*.ase' -o -name TestFormatDetection \) -print0 | sort -z)
fi
failures=0 count=0
for file in "${files[@]}"; do
  count=$((count + 1))
  name=$(basename "$file")
  asb="$out/$count-$name.asb"
  if ! "$exe" "$file" --write "$asb" > /dev/null 2> "$out/stderr"; then
    if grep -q 'error: .*has key-framed tracks' "$out/stderr"; then
      echo "  pass  $name (key-framed, refused by --write: asa42 on)"  # tests/write_refuses_keys.sh
    elif "$exe" "$file" --load-only > /dev/null 2>&1; then
      echo "  FAIL  $name: loads as text but --write fails: $(head -1 "$out/stderr")"; failures=$((failures + 1))
    else
      echo "  pass  $name (refused by both: $(head -1 "$out/stderr" | sed 's/.*error: //'))"
    fi
    continue
  fi
  read -r first last < <("$exe" "$file" --print-scene 2> /dev/null | sed -n '1s/frames \(-*[0-9]*\) to \(-*[0-9]*\),.*/\1 \2/p')
  middle=$(awk -v a="${first:-0}" -v b="${last:-0}" 'BEGIN { printf "%.2f", (a + b) / 2 + 0.37 }')
  if [ "$mode" = animated ]; then
    commands=("--print-world $first" "--print-world $middle" "--print-world $last" "--check")
  else
    commands=("--print-tm" "--print-tracks" "--print-scene --frame 1.5" "--print-world 0" "--print-world $middle" "${extra[@]}")
  fi
  bad=""
  for command in "${commands[@]}"; do
    # shellcheck disable=SC2086
    "$exe" "$file" $command > "$out/text.txt" 2> /dev/null; s1=$?
    # shellcheck disable=SC2086
    "$exe" "$asb" $command > "$out/binary.txt" 2> /dev/null; s2=$?
    if [ $s1 -ne $s2 ] || ! cmp -s "$out/text.txt" "$out/binary.txt"; then
      bad="$bad '$command' (exit $s1 / $s2, $(diff "$out/text.txt" "$out/binary.txt" | grep -c '^[<>]') lines differ)"
    fi
  done
  if [ -n "$bad" ]; then
    echo "  FAIL  $name:$bad"; failures=$((failures + 1))
  else
    echo "  pass  $name ($(stat -c %s "$file") bytes of text, $(stat -c %s "$asb") binary; ${#commands[@]} outputs equal)"
  fi
done
echo "binary round trip ($mode): $((count - failures)) of $count files pass"
[ $count -gt 0 ] && [ $failures -eq 0 ]
