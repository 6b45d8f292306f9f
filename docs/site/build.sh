#!/usr/bin/env bash
# docs/site/build.sh - the course as a static website, in build-site/.
#
#   bash docs/site/build.sh [--test]
#
# Builds the web pages of the viewer steps (the `web` preset, build-web/) for the live
# canvases, then docs/site/build.mjs turns docs/ into build-site/: the series, a page per
# lesson (its screenshot, live canvas, teacher's notes and code diff), the other docs pages
# and every repository file they link to. From Debian and npm packages only (npm ci from
# web/package-lock.json); nothing is downloaded while the site is built.
# --test: then opens every page in headless Chromium (docs/site/test.mjs): no console
# error, every link and image resolves, a screenshot of each page in build-site/screenshots/.
# Serve it locally:  python3 -m http.server -d build-site 8000   (then http://127.0.0.1:8000/)
set -eu
cd "$(dirname "$0")/../.."
bash .ci/install-deps-web
export NODE_PATH=/usr/share/nodejs
[ -f build-web/CMakeCache.txt ] || cmake --preset web > /dev/null
nice -n 10 cmake --build --preset web > /dev/null
node docs/site/build.mjs build-site build-web/web
if [ "${1:-}" = --test ]; then
  node docs/site/test.mjs build-site
fi
