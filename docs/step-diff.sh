#!/usr/bin/env bash
# docs/step-diff.sh STEP [OTHER] - what a lesson adds: the diff of its code against the
# step before it (or against OTHER). Step names may be abbreviated to their number:
#   bash docs/step-diff.sh asa05          # asa04_viewer_basic -> asa05_viewer_pyramid
#   bash docs/step-diff.sh asa03 asa06    # several lessons at once
# The step READMEs (README.md, README.ko.md) and tests.cmake files are left out: they are written for each step
# (what the lesson says to students, which tests the step has), not copied on.
set -eu
cd "$(dirname "$0")/../steps"
find_step() {
  local match=( "$1"*/ )
  [ -d "${match[0]}" ] || { echo "no step $1 in steps/" >&2; exit 2; }
  basename "${match[0]}"
}
[ $# -ge 1 ] || { echo "usage: $0 STEP [OTHER]" >&2; exit 2; }
to=$(find_step "$1")
if [ $# -ge 2 ]; then
  from=$to
  to=$(find_step "$2")
else
  from=$(ls -d asa*/ | sort | xargs -n1 basename | grep -B1 -x "$to" | head -1)
  [ "$from" != "$to" ] || { echo "$to is the first step" >&2; exit 2; }
fi
# (The sed drops the file times from the --- and +++ lines: only the code matters.)
{ diff -ruN --exclude=README.md --exclude=README.ko.md --exclude=tests.cmake "$from" "$to" || [ $? -eq 1 ]; } | sed -E 's/^(---|\+\+\+) ([^\t]*)\t.*/\1 \2/' 
