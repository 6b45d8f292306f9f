#!/usr/bin/env bash
# tests/fuzz.sh - builds the fuzz preset and runs the libFuzzer targets of tests/fuzz/.
#
#   tests/fuzz.sh [STEP] [SECONDS]            fuzz each target of STEP for SECONDS (default 10)
#   tests/fuzz.sh --replay [STEP] [SECONDS]   CI: every seed and saved finding once, then
#                                             SECONDS (default 1) of fuzzing a target
#
# Kinds: reader (every step), mesh (asa03 on), create (asa06 on), anim (asa25 on),
# binary (asa38 on), dds (asa45 on).
# STEP: a step's name or its start (asa26, asa2), "all" or nothing for every step.
# The seeds are made at run time in build-fuzz/fuzz/seeds/ (never committed: some
# are other people's files): models/*.ASE, tests/malformed/*.ASE and the files under
# 200 KB of the shared corpus (ASE_CORPUS_DIR, default ../shared/corpus). What fuzzing
# finds to keep lands in build-fuzz/fuzz/corpus/KIND/ (one a kind; kept between runs,
# so earlier steps replay what the newest step's run built);
# a crash lands in build-fuzz/fuzz/findings/TARGET/, its log in build-fuzz/fuzz/logs/.
# The project's own minimised findings live in tests/fuzz/regressions/ and are
# replayed by every target. Exit status: 0 when no target crashed, 1 otherwise.
# Each target runs alone, under nice, with -rss_limit_mb=2048.
set -u
cd "$(dirname "$0")/.."
root=$(pwd)
replay=0
if [ "${1:-}" = "--replay" ]; then replay=1; shift; fi
step=${1:-all}
[ "$step" = all ] && step=asa
seconds=${2:-$([ $replay = 1 ] && echo 1 || echo 10)}
build=$root/build-fuzz
work=$build/fuzz
corpus_dir=${ASE_CORPUS_DIR:-$root/../shared/corpus}

bash .ci/install-deps
mkdir -p "$build"
command -v clang++ > /dev/null || { echo "fuzz.sh: no clang++: run .ci/install-deps" >&2; exit 1; }
cmake --preset fuzz > "$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }

# The targets of the steps asked for, in step order, kinds reader, mesh, create, anim, binary.
targets=()
for dir in $(ls -d steps/"$step"*/ 2> /dev/null | sort); do
  name=$(basename "$dir") number=$((10#${name:3:2}))
  targets+=("fuzz_reader_$name")
  [ $number -ge 3 ] && targets+=("fuzz_mesh_$name")
  [ $number -ge 6 ] && targets+=("fuzz_create_$name")
  [ $number -ge 25 ] && targets+=("fuzz_anim_$name")
  [ $number -ge 38 ] && targets+=("fuzz_binary_$name")
  [ $number -ge 45 ] && targets+=("fuzz_dds_$name")
done
[ ${#targets[@]} -gt 0 ] || { echo "fuzz.sh: no step matches '$step'" >&2; exit 2; }
start=$SECONDS
nice -n 10 cmake --build --preset fuzz --target "${targets[@]}" > "$build/build.log" 2>&1 ||
  { tail -30 "$build/build.log" >&2; exit 1; }
echo "fuzz.sh: built ${#targets[@]} targets in $((SECONDS - start)) s"

# The seeds, made afresh: a file's path, slashes as '_', is its name.
rm -rf "$work/seeds"
mkdir -p "$work/seeds" "$work/logs" "$work/findings"
for f in models/*.ASE tests/malformed/*.ASE models/*.dds tests/malformed/*.dds; do cp "$f" "$work/seeds/${f//\//_}"; done
# Binary files (section 3.1): the malformed corpus's valid one and its broken copies, and
# the models written by asa38 when the default build has it (tests/run.sh builds it).
python3 tests/malformed/make_binary_cases.py "$work/seeds/binary" > /dev/null
for f in "$work"/seeds/binary/*.asb; do mv "$f" "$work/seeds/binary_$(basename "$f")"; done
rmdir "$work/seeds/binary"
if [ -x build/bin/asa38_binary_read ]; then
  for f in models/*.ASE; do build/bin/asa38_binary_read "$f" --write "$work/seeds/$(basename "$f" .ASE).asb" > /dev/null 2>&1; done
fi
if [ -d "$corpus_dir" ]; then
  (cd "$corpus_dir" && find . -type f -iname '*.ase' -size -200k) | while read -r f; do
    f=${f#./}; cp "$corpus_dir/$f" "$work/seeds/corpus_${f//\//_}"
  done
else
  echo "fuzz.sh: warning: no corpus at $corpus_dir; seeding from models/ and tests/malformed/ only" >&2
fi
echo "fuzz.sh: $(ls "$work/seeds" | wc -l) seeds, $(ls tests/fuzz/regressions | wc -l) regressions"

failures=0
for target in "${targets[@]}"; do
  kind=${target#fuzz_}; kind=${kind%%_*}
  log=$work/logs/$target.log
  mkdir -p "$work/findings/$target" "$work/corpus/$kind"
  options=(-rss_limit_mb=2048 -timeout=20 -dict=tests/fuzz/ase.dict -print_final_stats=1
           -artifact_prefix="$work/findings/$target/")
  if [ $replay = 1 ]; then
    # A scratch corpus first: libFuzzer adds what it finds to the first folder.
    scratch=$(mktemp -d "$work/scratch.XXXXXX")
    nice -n 10 "$build/bin/$target" "${options[@]}" -max_total_time="$seconds" \
      "$scratch" "$work/seeds" tests/fuzz/regressions > "$log" 2>&1
    status=$?
    rm -rf "$scratch"
  else
    # Inputs of at most FUZZ_MAX_LEN bytes (longer seeds are cut): a mutation of a
    # 200 KB file costs 50 times one of 4 KB.
    nice -n 10 "$build/bin/$target" "${options[@]}" -max_total_time="$seconds" -max_len="${FUZZ_MAX_LEN:-8192}" \
      "$work/corpus/$kind" "$work/seeds" tests/fuzz/regressions > "$log" 2>&1
    status=$?
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | cut -d' ' -f2)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | cut -d' ' -f2)
  if [ $status -eq 0 ]; then
    printf '  ok     %-34s %9s runs  cov %5s  ft %6s\n' "$target" "${runs:-?}" "${cov:-?}" "${ft:-?}"
  else
    printf '  CRASH  %-34s exit %d: %s\n' "$target" $status "$(grep -m1 -E 'ERROR|runtime error|fuzz check failed|deadly' "$log")"
    echo "         log $log; input $(ls -t "$work/findings/$target" | head -1 | sed "s|^|$work/findings/$target/|")"
    failures=$((failures + 1))
  fi
done
echo "fuzz.sh: ${#targets[@]} targets, $failures crashed, $((SECONDS - start)) s in all"
[ $failures -eq 0 ]
