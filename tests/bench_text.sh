#!/usr/bin/env bash
# tests/bench_text.sh [BUILD_DIR] - section 3.1's figures: the text path against the binary
# one on a big single mesh. Never fails on a slow machine; prints figures.
#
# Makes BUILD_DIR/bench/grid500.ASE (tests/make_big_grid.py: a 500 x 500 grid, 251,001
# vertices, 500,000 faces, about 69 MB; never committed) and its .asb, then measures,
# in one run, each the median of 5 (wall seconds, CPU seconds, peak resident MB):
#   asa31 text load    asa31_binary grid500.ASE --load-only  (parse, model arrays, no OpenGL)
#   asa31 binary load  asa31_binary grid500.asb --load-only  (the same model from the binary file)
#   ..., file only     the same with --print-scene: the file read into an AseFile and no more
#                      (no render arrays, no camera box), the formats compared alone
#   assimp info        assimp's importer on the ASE file
#   fgets + sscanf     tests/bench_fgets.c: the original's own loop, vertices and faces only
#   new memory         tests/bench_touch.c: the arrays the binary load makes, as new memory
#                      written once: the floor of any load that fills them
# and then the text load of every step that parses meshes (asa03 on: each carries the
# reader of asa01), each against the loop in the same run.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/bin
dir=$build/bench
mkdir -p "$dir"
n=500  # the grid's side: (n + 1)^2 vertices, 2 n^2 faces
grid=$dir/grid500.ASE
[ -f "$grid" ] || python3 tests/make_big_grid.py "$grid" $n
"$bin/asa31_binary" "$grid" --write "$dir/grid500.asb" > /dev/null
runs=5
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
measure() {  # prints "WALL CPU MB" of a command: medians of $runs runs
  local walls=() cpus=() mems=()
  for _ in $(seq $runs); do
    /usr/bin/time -f "%e %U %S %M" -o "$dir/time" "$@" > /dev/null 2>&1 || true
    read -r wall user sys kb < "$dir/time"
    walls+=("$wall"); cpus+=("$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')"); mems+=("$(awk -v k="$kb" 'BEGIN { print k / 1024 }')")
  done
  echo "$(printf '%s\n' "${walls[@]}" | median) $(printf '%s\n' "${cpus[@]}" | median) $(printf '%s\n' "${mems[@]}" | median)"
}
printf '%s: %s bytes of text, %s bytes of binary\n' "$(basename "$grid")" "$(stat -c %s "$grid")" "$(stat -c %s "$dir/grid500.asb")"
printf '%-28s %10s %10s %10s\n' "" "wall s" "CPU s" "peak MB"
declare -A wall cpu
row() {
  local name=$1; shift
  read -r w c m < <(measure "$@")
  wall[$name]=$w cpu[$name]=$c
  printf '%-28s %10s %10s %10.1f\n' "$name" "$w" "$c" "$m"
}
row "asa31 text load" "$bin/asa31_binary" "$grid" --load-only
row "asa31 binary load" "$bin/asa31_binary" "$dir/grid500.asb" --load-only
row "asa31 text, file only" "$bin/asa31_binary" "$grid" --print-scene
row "asa31 binary, file only" "$bin/asa31_binary" "$dir/grid500.asb" --print-scene
if command -v assimp > /dev/null; then row "assimp info" assimp info "$grid"; fi
if [ -x "$bin/bench_fgets" ]; then row "fgets + sscanf (C)" "$bin/bench_fgets" "$grid"; fi
# The floor of the binary load on this machine: the bytes of the arrays it makes (the
# model's, as many as the binary file holds, and the render arrays: a 44-byte vertex a
# vertex, three 4-byte indices a face), as new memory written once (tests/bench_touch.c).
floor_bytes=$(( $(stat -c %s "$dir/grid500.asb") + (n + 1) * (n + 1) * 44 + 2 * n * n * 3 * 4 ))
if [ -x "$bin/bench_touch" ]; then row "new memory, written once" "$bin/bench_touch" "$floor_bytes"; fi
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", (b > 0 ? a / b : 0) }'; }
echo "binary load: $(ratio "${wall[asa31 text load]}" "${wall[asa31 binary load]}") x faster than the text load (wall), $(ratio "${cpu[asa31 text load]}" "${cpu[asa31 binary load]}") x (CPU)"
echo "binary file only: $(ratio "${wall[asa31 text, file only]}" "${wall[asa31 binary, file only]}") x faster than the text file only (wall), $(ratio "${cpu[asa31 text, file only]}" "${cpu[asa31 binary, file only]}") x (CPU)"
[ -n "${wall[new memory, written once]+x}" ] &&
  echo "binary load floor: $((floor_bytes / 1000000)) MB of arrays into new memory take ${wall[new memory, written once]} s here: the text load is $(ratio "${wall[asa31 text load]}" "${wall[new memory, written once]}") x that (the most any binary load of these arrays can gain)"
[ -n "${wall[fgets + sscanf (C)]+x}" ] &&
  echo "text load: $(ratio "${wall[asa31 text load]}" "${wall[fgets + sscanf (C)]}") x the fgets + sscanf loop (wall), $(ratio "${cpu[asa31 text load]}" "${cpu[fgets + sscanf (C)]}") x (CPU)"

# Every step from asa03 on: the text load (--load-only; asa03 prints its arrays to /dev/null).
printf '\n%-28s %10s %10s %10s %14s\n' "text load, every step" "wall s" "CPU s" "peak MB" "x the loop"
for folder in steps/asa*/; do
  step=$(basename "$folder")
  [ "$((10#${step:3:2}))" -ge 3 ] || continue
  if "$bin/$step" --help 2>&1 | grep -q -- --load-only; then args=(--load-only); else args=(--out /dev/null); fi
  read -r w c m < <(measure "$bin/$step" "$grid" "${args[@]}")
  printf '%-28s %10s %10s %10.1f %14s\n' "$step" "$w" "$c" "$m" "$(ratio "$w" "${wall[fgets + sscanf (C)]:-0}")"
done
exit 0
