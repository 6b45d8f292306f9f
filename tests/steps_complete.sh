#!/usr/bin/env bash
# tests/steps_complete.sh SOURCE_DIR BIN_DIR
# Every folder in steps/ must have: a main.cpp, an executable built from it (the
# top CMakeLists.txt makes one for every folder steps/asa*/), a README.md, a docs
# page docs/STEP.md, and at least one golden in tests/golden/STEP/.
set -u
src=$1 bin=$2
missing=0 count=0
for dir in "$src"/steps/*/; do
  step=$(basename "$dir")
  count=$((count + 1))
  problems=()
  [ -f "$dir/main.cpp" ] || problems+=("no steps/$step/main.cpp")
  [ -x "$bin/$step" ] || problems+=("no executable $bin/$step (is the step built? cmake --build --preset default)")
  [ -f "$dir/README.md" ] || problems+=("no steps/$step/README.md")
  [ -f "$src/docs/$step.md" ] || problems+=("no docs/$step.md")
  [ -n "$(find "$src/tests/golden/$step" -maxdepth 1 \( -name "*.png" -o -name "*.txt" \) 2>/dev/null)" ] || problems+=("no golden in tests/golden/$step/")
  if [ ${#problems[@]} -eq 0 ]; then
    echo "  complete  $step"
  else
    for p in "${problems[@]}"; do echo "  MISSING   $step: $p"; done
    missing=$((missing + 1))
  fi
done
echo "$((count - missing)) of $count steps complete"
[ $count -gt 0 ] && [ $missing -eq 0 ]
