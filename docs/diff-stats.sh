#!/usr/bin/env bash
# docs/diff-stats.sh [--check] - the size of every lesson's diff, in docs/index.md.
# For each pair of neighbouring steps (the sorted folders steps/asa*/) it runs
# `diff -ruN` of the two folders, leaving out the step READMEs and tests.cmake (as
# docs/step-diff.sh does), and counts the files that differ and the lines added
# and removed. The table is written into docs/index.md between the two marker
# lines below; nothing else of the page changes.
#   bash docs/diff-stats.sh           # rewrite the table
#   bash docs/diff-stats.sh --check   # exit 1 if the table in docs/index.md is stale (harness.diff_stats)
set -eu
cd "$(dirname "$0")/.."
begin='<!-- diff-stats: begin (written by docs/diff-stats.sh; do not edit by hand) -->'
end='<!-- diff-stats: end -->'
page=docs/index.md
mode=${1:-write}
case $mode in write|--check) ;; *) echo "usage: $0 [--check]" >&2; exit 2 ;; esac

# counts FROM TO: prints "FILES ADDED REMOVED" for diff -ruN FROM TO.
counts() {
  { diff -ruN --exclude=README.md --exclude=README.ko.md --exclude=tests.cmake "steps/$1" "steps/$2" || [ $? -eq 1 ]; } | awk '
    /^diff / { files++; header = 2; next }        # a file header: "diff", then "---" and "+++"
    header > 0 && /^(---|\+\+\+) / { header--; next }
    /^Binary files / { files++; next }
    { header = 0 }
    /^\+/ { added++ }
    /^-/ { removed++ }
    END { printf "%d %d %d\n", files, added, removed }'
}

table() {
  echo "$begin"
  echo
  echo "| step | diff against | files changed | lines added | lines removed |"
  echo "| --- | --- | ---: | ---: | ---: |"
  local previous="" step files added removed
  for dir in $(ls -d steps/asa*/ | sort); do
    step=$(basename "$dir")
    if [ -n "$previous" ]; then
      read -r files added removed < <(counts "$previous" "$step")
      echo "| $step | $previous | $files | $added | $removed |"
    fi
    previous=$step
  done
  echo
  echo "$end"
}

grep -q -x -F "$begin" "$page" && grep -q -x -F "$end" "$page" || {
  echo "$page has no diff-stats markers: add the two lines" >&2
  printf '  %s\n  %s\n' "$begin" "$end" >&2
  exit 2
}
fresh=$(mktemp)
trap 'rm -f "$fresh" "$fresh.table"' EXIT
table > "$fresh.table"
# The page with everything between the markers (the markers too) replaced by the new table.
awk -v table="$fresh.table" -v begin="$begin" -v end="$end" '
  $0 == begin { while ((getline line < table) > 0) print line; skipping = 1; next }
  $0 == end { skipping = 0; next }
  !skipping { print }' "$page" > "$fresh"
rm -f "$fresh.table"

if [ "$mode" = --check ]; then
  if cmp -s "$fresh" "$page"; then
    echo "PASS: the diff table in $page is up to date"
    exit 0
  fi
  diff -u "$page" "$fresh" | sed 's/^/  /' | head -40
  echo "FAIL: the diff table in $page is stale: run bash docs/diff-stats.sh and commit docs/index.md"
  exit 1
fi
if cmp -s "$fresh" "$page"; then
  echo "$page: the diff table was already up to date"
else
  cat "$fresh" > "$page"
  echo "$page: diff table rewritten"
fi
