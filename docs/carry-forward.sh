#!/usr/bin/env bash
# docs/carry-forward.sh STEP - carries a fix made in one step into every later step.
# Make the change in steps/STEP/ (uncommitted), then run this: it takes that change
# (git diff of steps/STEP/, new files and its shaders/ included) and patches the same
# files of every later step that copied them (a new file is added to each). A step where the patch does not apply is named; fix it by hand.
# The step's README.md and tests.cmake are its own (not copied from step to step),
# so a change to them is never carried.
# Carry one fix at a time and commit it before the next: the diff of a later step
# would otherwise hold the earlier carried fix too.
#   bash docs/carry-forward.sh asa02
set -eu
cd "$(dirname "$0")/.."
[ $# -eq 1 ] || { echo "usage: $0 STEP" >&2; exit 2; }
from=$(basename "$(ls -d steps/"$1"*/ | head -1)")
# New files (a shader, a lesson file) are part of the change too: git diff shows them
# once they are marked as intended to be added (git add -N), which this does.
git add --intent-to-add -- "steps/$from/"
change=$(git diff --relative="steps/$from/" -- "steps/$from/" ":(exclude)steps/$from/README.md" ":(exclude)steps/$from/README.ko.md" ":(exclude)steps/$from/tests.cmake")
[ -n "$change" ] || { echo "no uncommitted change in steps/$from/ (README.md and tests.cmake are not carried)" >&2; exit 2; }
status=0
for dir in $(ls -d steps/asa*/ | sort); do
  step=$(basename "$dir")
  [[ "$step" > "$from" ]] || continue
  if printf '%s\n' "$change" | patch -s -p1 --no-backup-if-mismatch --dry-run -d "$dir" > /dev/null 2>&1; then
    printf '%s\n' "$change" | patch -s -p1 --no-backup-if-mismatch -d "$dir"
    echo "  carried into $step"
  else
    echo "  DOES NOT APPLY to $step: carry it by hand"
    status=1
  fi
done
exit $status
