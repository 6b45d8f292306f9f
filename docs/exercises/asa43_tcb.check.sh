#!/usr/bin/env bash
# The exercise of asa43: --straight-tcb sets every TCB position key's continuity to -1 (Max's
# dialog "0"): then each segment of the TCB box's path is a straight line between its keys. Its
# first segment runs from (20, 0, 0) at frame 0 to (35, 30, 0) at frame 20 (the course's axes);
# at frames 5, 10 and 15 the box must be on that line (it is not with the file's continuities),
# and at its keys where the keys are.
# Run by tests/exercise.sh: PROGRAM SOURCE_DIR OUT_DIR.
set -eu
program=$1 source=$2 out=$3
for frame in 0 5 10 15 20; do
  "$program" "$source/models/asa00_keys.ASE" --print-world $frame --straight-tcb > "$out/world$frame.txt" 2> /dev/null
done
python3 - "$out" <<'PY'
import sys
def position(frame):
    for line in open("%s/world%d.txt" % (sys.argv[1], frame)):
        name, *m = line.split("\t")
        if name == "TCB":
            return [float(m[12]), float(m[13]), float(m[14])]
a, b = (20.0, 0.0, 0.0), (35.0, 30.0, 0.0)
for frame, key in ((0, a), (20, b)):
    assert max(abs(p - k) for p, k in zip(position(frame), key)) < 1e-3, (frame, position(frame))
d = [y - x for x, y in zip(a, b)]
for frame in (5, 10, 15):
    p = [y - x for x, y in zip(a, position(frame))]
    cross = (p[1] * d[2] - p[2] * d[1], p[2] * d[0] - p[0] * d[2], p[0] * d[1] - p[1] * d[0])
    off = sum(c * c for c in cross) ** 0.5 / sum(c * c for c in d) ** 0.5
    assert off < 1e-3, "frame %d is %.4f off the line" % (frame, off)
PY
