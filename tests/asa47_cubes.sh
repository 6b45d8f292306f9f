#!/usr/bin/env bash
# asa47: the test cubes (tests/data/make_asa47_cubes.py) against numbers worked out by hand,
# in the manner of DarkRadiant's ASE tests (test/Models.cpp): a surface's vertex and triangle
# counts, and "there is a vertex at this position with this normal (colour, texture coordinate)".
#   asa47_cubes.sh PROGRAM DATA_DIR
set -u
program=$1 data=$2
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# count KIND VERTICES TRIANGLES: the cube's one surface, from --print-surfaces.
count() {
  local line
  line=$("$program" "$data/asa47_cube_$1.ASE" --print-surfaces | awk 'NR == 2 { print $1, $4, $5 }')
  [ "$line" = "0 $2 $3" ] && echo "ok: cube $1: 1 surface, $2 vertices, $3 triangles" || fail "cube $1: surface 0 is '$line', not '0 $2 $3'"
}
# has KIND "X Y Z" COLUMN "VALUES" [HOW_MANY]: a vertex of surface 0 at X Y Z whose columns from
# COLUMN on (5: u v, 7: r g b, 10: nx ny nz) are VALUES (to 0.001); and, with HOW_MANY, that many
# vertices at X Y Z in all.
has() {
  local rows
  rows=$("$program" "$data/asa47_cube_$1.ASE" --print-vertices 0 | tail -n +3)
  echo "$rows" | awk -v p="$2" -v col="$3" -v want="$4" '
    function near(a, b) { return a - b < 0.001 && b - a < 0.001 }
    BEGIN { np = split(p, pos, " "); nw = split(want, w, " ") }
    { ok = 1
      for (i = 1; i <= 3; ++i) if (!near($(i + 1), pos[i])) ok = 0
      for (i = 1; i <= nw; ++i) if (!near($(col + i - 1), w[i])) ok = 0
      if (ok) found = 1 }
    END { exit found ? 0 : 1 }' && echo "ok: cube $1: a vertex at ($2) with ($4)" || fail "cube $1: no vertex at ($2) with ($4) in columns $3 on"
  if [ $# -ge 5 ]; then
    local at
    at=$(echo "$rows" | awk -v p="$2" 'BEGIN { split(p, pos, " ") } $2 == pos[1] && $3 == pos[2] && $4 == pos[3]' | wc -l)
    [ "$at" -eq "$5" ] && echo "ok: cube $1: $5 vertices at ($2)" || fail "cube $1: $at vertices at ($2), not $5"
  fi
}

# Nothing differs at a position: 8 vertices. Each has its colour (r, g, b = 1 where x, y, z > 0)
# and the normal of the three sides' faces around it, each side 90 degrees of angle there:
# (1, 1, 1) / sqrt(3) = 0.5774 each, with the corner's signs.
count smooth 8 12
has smooth "16 -16 16" 7 "1 0 1" 1
has smooth "16 -16 16" 10 "0.5774 -0.5774 0.5774"
has smooth "-16 -16 -16" 10 "-0.5774 -0.5774 -0.5774"
has smooth "-16 16 -16" 7 "0 1 0"
# A smoothing group per side: each position is in three sides, three normals, 24 vertices.
count sides 24 12
has sides "16 16 16" 10 "1 0 0" 3
has sides "16 16 16" 10 "0 1 0"
has sides "16 16 16" 10 "0 0 1"
has sides "-16 -16 -16" 10 "-1 0 0"
has sides "-16 -16 -16" 10 "0 -1 0"
has sides "-16 -16 -16" 10 "0 0 -1"
# One smooth normal, but each side its own texture vertices: 24. At (16, 16, 16) the right and
# top sides' quads have their corner (1, 1) there, the back side its corner (0, 1).
count uv 24 12
has uv "16 16 16" 5 "1 1" 3
has uv "16 16 16" 5 "0 1"
has uv "16 16 16" 10 "0.5774 0.5774 0.5774"
# The file's normals, written in the node's axes; the node is turned 90 degrees about z, so each
# shown normal is the written one turned, and points out of the side at its world position.
count normals 24 12
has normals "16 16 16" 10 "1 0 0" 3
has normals "16 16 16" 10 "0 1 0"
has normals "16 16 16" 10 "0 0 1"
has normals "16 -16 -16" 10 "1 0 0"
has normals "16 -16 -16" 10 "0 -1 0"
has normals "16 -16 -16" 10 "0 0 -1"

[ "$failures" -eq 0 ] && echo "all cube expectations hold" || { echo "$failures failed"; exit 1; }
