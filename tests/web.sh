#!/usr/bin/env bash
# tests/web.sh - the web build and its browser test (CI runs it from .ci/run).
#
#   bash tests/web.sh [STEP...]
#
# 1. installs what is missing (.ci/install-deps, .ci/install-deps-web),
# 2. builds image_compare on the desktop (build/) and every viewer step for the web
#    (the `web` preset, build-web/),
# 3. opens each step's page in headless Chromium, compares its first frame with the
#    step's desktop golden under the browser rule, and checks a key, a drag, the timeline
#    and the file picker (web/test/browser.mjs; docs/web.md explains the rule).
# Artifacts (the browser's pictures, diffs, differences.json) land in build-web/test-output/.
set -eu
cd "$(dirname "$0")/.."
bash .ci/install-deps
bash .ci/install-deps-web
export NODE_PATH=/usr/share/nodejs  # Debian's emcc finds its acorn module there
start=$(date +%s)
[ -f build/CMakeCache.txt ] || cmake --preset default > /dev/null
cmake --build build --target image_compare -j2 > /dev/null
[ -f build-web/CMakeCache.txt ] || cmake --preset web > /dev/null
nice -n 10 cmake --build --preset web
built=$(date +%s)
echo "web build: $((built - start)) s"
rm -rf build-web/test-output
node web/test/browser.mjs build-web/web build/bin/image_compare tests/golden build-web/test-output "$@"
echo "browser test: $(( $(date +%s) - built )) s"
