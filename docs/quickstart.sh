#!/usr/bin/env bash
# docs/quickstart.sh - the README's first command: install what is missing, build
# every step, and run the newest step on its lesson model: in a window when there
# is a display, otherwise headless (the PNG's path is printed).
set -eu
cd "$(dirname "$0")/.."
bash .ci/install-deps
cmake --preset default > /dev/null
cmake --build --preset default --target steps
newest=$(ls -d steps/asa*/ | sort | tail -1 | xargs basename)
echo "running $newest"
exec "build/bin/$newest" "$@"
