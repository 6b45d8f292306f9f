#!/usr/bin/env bash
# tests/run.sh [default|asan] - the whole test suite, from a fresh clone.
# Installs what is missing (.ci/install-deps), configures with the preset, builds
# every step and test, and runs CTest. "asan" builds with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-asan/ and runs the same tests. The corpus of
# real exports is optional (docs/corpus.md): without it, its tests are skipped.
set -eu
preset=${1:-default}
cd "$(dirname "$0")/.."
bash .ci/install-deps
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset"
status=0
ctest --preset "$preset" || status=$?
# Without the corpus of real exports its tests are skipped, not failed: say so once.
build=build
[ "$preset" = asan ] && build=build-asan
corpus=$(sed -n 's/^ASE_CORPUS_DIR:PATH=//p' "$build/CMakeCache.txt")
if [ -n "$corpus" ] && [ ! -f "$corpus/MANIFEST.md" ]; then
  echo "The tests that read the corpus were skipped: no corpus at $corpus: set ASE_CORPUS_DIR=/path/to/corpus and re-run cmake (see docs/corpus.md)"
fi
exit $status
