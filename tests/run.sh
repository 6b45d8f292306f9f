#!/usr/bin/env bash
# tests/run.sh [default|asan] - the whole test suite, from a fresh clone.
# Installs what is missing (.ci/install-deps), configures with the preset, builds
# every step and test, and runs CTest. "asan" builds with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-asan/ and runs the same tests.
set -eu
preset=${1:-default}
cd "$(dirname "$0")/.."
bash .ci/install-deps
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
