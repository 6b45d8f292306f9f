#!/usr/bin/env bash
# tests/benchmark.sh - prints the project's speed figures (it never fails on a slow machine):
#   1. a full build from scratch (configure + build, in a temporary build folder)
#   2. the whole test suite (ctest, default preset)
#   3. one headless render of each viewer step: process wall time, median of 5 runs
# Targets on the 2-core reference machine: build < 3 min, tests < 60 s, render < 0.5 s.
set -eu
cd "$(dirname "$0")/.."
bash .ci/install-deps
runs=5
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
start=$(now)
cmake -S . -B "$scratch/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$scratch/build" -j2 > /dev/null
build_time=$(seconds "$start" "$(now)")
printf '%-44s %8s s   (target < 180 s)\n' "full build from scratch (2 jobs)" "$build_time"

cmake --preset default > /dev/null && cmake --build --preset default > /dev/null
start=$(now)
ctest --preset default > /dev/null 2>&1 || echo "(the test suite has failures; its time is still below)"
printf '%-44s %8s s   (target < 60 s)\n' "whole test suite (ctest -j2)" "$(seconds "$start" "$(now)")"

for dir in steps/*/; do
  step=$(basename "$dir")
  "build/bin/$step" --help 2>/dev/null | grep -q -- --headless || continue  # text steps render nothing
  times=()
  for _ in $(seq $runs); do
    start=$(now)
    "build/bin/$step" --headless --size 640x480 --screenshot "$scratch/$step.png" > /dev/null
    times+=("$(seconds "$start" "$(now)")")
  done
  printf '%-44s %8s s   (target < 0.5 s; median of %d)\n' "headless render 640x480: $step" \
    "$(printf '%s\n' "${times[@]}" | median)" "$runs"
done
