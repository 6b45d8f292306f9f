#!/usr/bin/env bash
# asa47: surface_counts.py --check catches a wrong answer: PROGRAM's output changed in one number
# (a vertex count of --print-surfaces; a normal of --print-vertices) must fail the check, and the
# unchanged output must pass it.
#   surface_counts_selftest.sh PROGRAM MODEL
set -u
program=$1 model=$2
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# wrapper NAME AWK_PROGRAM: runs PROGRAM and passes its output through the awk program.
wrapper() {
  printf '#!/usr/bin/env bash\n"%s" "$@" | awk %q\nexit ${PIPESTATUS[0]}\n' "$program" "$2" > "$dir/$1"
  chmod +x "$dir/$1"
}
wrapper same '{ print }'
wrapper count_plus_one 'NR == 2 && $1 == "0" && NF > 4 && $4 ~ /^[0-9]+$/ { $4 = $4 + 1 } { print }'
wrapper normal_flipped 'NR == 3 && /^ *[0-9]+ / { $12 = -$12 } { print }'
status=0
python3 "$here/surface_counts.py" --check "$dir/same" "$model" > "$dir/out" || { echo "FAIL: the unchanged output fails"; cat "$dir/out"; status=1; }
for broken in count_plus_one normal_flipped; do
  if python3 "$here/surface_counts.py" --check "$dir/$broken" "$model" > "$dir/out"; then
    echo "FAIL: $broken passes the check"; status=1
  else
    echo "ok: $broken fails: $(grep -m1 -e 'expected' "$dir/out")"
  fi
done
exit $status
