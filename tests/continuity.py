#!/usr/bin/env python3
"""tests/continuity.py - an interpolated animation has no jumps.

    continuity.py STEP_EXE MODEL [FIRST LAST]

Plays MODEL in an interpolating step (asa26_interpolation) in steps of 0.1 frame,
from FIRST to LAST (default 0 to 100), with `--print-world FRAME`, and fails on
any jump of a world matrix.

What counts as a jump: between two samples asa26 moves every part evenly
(positions linearly, rotations by slerp), so within one whole frame each 0.1
step moves a part by about a tenth of what it moves in the whole frame. A
0.1 step that moves a part by more than twice its tenth of the frame (plus
1e-5, the printed precision) is not motion the samples allow: it is a jump, as
where a track's first sample is not the static pose the part held before it.
The measure of a change is the largest difference of the 3x3 part of the
world matrix, or of its translation divided by the size of the animation (the
diagonal of the box around every node's position at every step), whichever is
larger.

Prints the largest jump ratio of each node (0.1-step change / the frame's
tenth) and one line for each jump found; exits 1 if there is one.
"""
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def worlds(exe, model, frame):
    out = subprocess.run([exe, "--print-world", "%.1f" % frame, model], check=True,
                         stdout=subprocess.PIPE).stdout.decode()
    result = {}
    for line in out.splitlines():
        name, *numbers = line.split("\t")
        result[name] = [float(x) for x in numbers]
    return result


def change(a, b, size):
    rot = max(abs(a[c * 4 + r] - b[c * 4 + r]) for c in range(3) for r in range(3))
    move = sum((a[12 + r] - b[12 + r]) ** 2 for r in range(3)) ** 0.5 / size
    return max(rot, move)


def main():
    exe, model = sys.argv[1:3]
    first, last = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) > 4 else (0, 100)
    tenths = list(range(first * 10, last * 10 + 1))
    with ThreadPoolExecutor(max_workers=2) as pool:  # two processes at a time
        poses = list(pool.map(lambda t: worlds(exe, model, t / 10.0), tenths))
    names = list(poses[0])
    lo = [min(p[n][12 + r] for p in poses for n in names) for r in range(3)]
    hi = [max(p[n][12 + r] for p in poses for n in names) for r in range(3)]
    size = max(sum((h - l) ** 2 for h, l in zip(hi, lo)) ** 0.5, 1e-6)

    jumps = 0
    print("%d poses of %d nodes, frames %d to %d in steps of 0.1; animation size %.3f" %
          (len(poses), len(names), first, last, size))
    for name in names:
        worst, worst_at = 0.0, first
        for k in range(len(poses) - 1):
            frame_start = (k // 10) * 10  # the whole frame this step lies in
            frame_end = min(frame_start + 10, len(poses) - 1)
            tenth = change(poses[frame_start][name], poses[frame_end][name], size) / (frame_end - frame_start)
            step = change(poses[k][name], poses[k + 1][name], size)
            allowed = 2.0 * tenth + 1e-5
            ratio = step / (tenth + 1e-5 / 2)
            if ratio > worst:
                worst, worst_at = ratio, tenths[k] / 10.0
            if step > allowed:
                jumps += 1
                print("  JUMP  %-12s frame %.1f to %.1f: the world matrix changes by %.4f, the samples allow %.4f" %
                      (name, tenths[k] / 10.0, tenths[k + 1] / 10.0, step, allowed))
        print("  %-12s largest 0.1-step change: %.2f times its share of the frame (at frame %.1f)" %
              (name, worst, worst_at))
    print("%s: %d jumps" % ("FAIL" if jumps else "PASS", jumps))
    return 1 if jumps else 0


if __name__ == "__main__":
    sys.exit(main())
