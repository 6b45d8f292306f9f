#!/usr/bin/env bash
# asa47: every ASE file under the folders (*.ase in any case, and files without an extension
# that start as ASE text does) through surface_counts.py --check PROGRAM: each surface's vertex and
# triangle counts, and the vertices of up to 12 surfaces a file, against the second reader.
#   asa47_surface_counts.sh PROGRAM FOLDER_OR_FILE...
set -u
program=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
list=$(mktemp)
trap 'rm -f "$list"' EXIT
for place in "$@"; do
  find "$place" -type f -iname '*.ase' -print0
  find "$place" -type f ! -name '*.*' -print0 | while IFS= read -r -d '' f; do
    head -c 20 "$f" | grep -q '^\*3DSMAX_ASCIIEXPORT' && printf '%s\0' "$f"
  done
done | sort -z > "$list"
xargs -0 python3 "$here/surface_counts.py" --check "$program" < "$list"
