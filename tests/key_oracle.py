#!/usr/bin/env python3
"""tests/key_oracle.py - an independent evaluator of ASE node animation, sampled and key-framed.

    key_oracle.py STEP_EXE MODEL [MODEL...]
    key_oracle.py --self-test
    key_oracle.py --write-mixed PATH

Written from the text of the key-framed tracks' specification and from the ASE
files alone, not from the steps' C++ code, so that two programs written from one
text can be held against each other. For each MODEL it reads the file itself
(the *SCENE timing, every node with its *NODE_TM and parent, every channel of
every *TM_ANIMATION: sampled, linear, Bezier or TCB), computes every node's world
matrix at 100 ticks or more spread over the scene (first to last frame, every
key-framed key's own tick among them), runs `STEP_EXE --print-world FRAME MODEL`
at each, and compares.

How it computes (the docs' rules, asa22 to asa26, and the specification):
- everything in Max's axes and GLM's column vectors: a *NODE_TM's row i is the
  matrix's column i; a rotation (axis, angle) of the file is angleAxis(-angle,
  axis) in Max's axes (docs/conventions.md: Max's angles turn left-handed);
- static local = inverse(parent's *NODE_TM) * *NODE_TM; a node without any track
  keeps it as it is; a node with a track rebuilds local = T * R * (scale along
  its axes), each channel from its track, or from the static local taken apart
  (translation, column lengths, a mirror's sign on all three, the rest a rotation);
- sampled tracks as asa26: rotations are deltas accumulated from the identity,
  a track's sampling step is its shortest gap (at least 1 tick), a gap longer
  than the step holds and moves only in its last step, before the first sample
  the static value holds, after the last the last sample;
- key-framed tracks as the specification: rotation keys are deltas accumulated
  the same way, before the first key its value, linear / Bezier / TCB
  (Kochanek-Bartels with Ease, rotations by squad);
- world = parent world * local, parents first; at the end the course's axes,
  S * W * S with S the swap of y and z (docs/conventions.md, docs/asa21_tm.md).

The corpus's key-framed files (bear1704-KGCA_C-/.../Effect3d/1111.ASE and Job_change.ase)
exercise only TCB with continuity -1 (straight segments) and Bezier channels; `--write-mixed
PATH` writes a small file with every kind of channel (tension, bias, ease, uneven keys, scale
axes, a mirrored node, sampled and key-framed channels in one node) to run a step on as well.

Prints, per model, the largest error of the 3x3 part (absolute) and of the
translation (divided by the model's size, the diagonal of the box around every
*MESH_VERTEX and every node's position), and one line per node and tick beyond
the tolerance. Exit 0 when all agree, 1 when any disagrees (or the step fails),
2 on a usage error.
"""
import bisect
import math
import os
import re
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

# Tolerance. --print-world prints 6 decimals, so a printed entry is off by up to
# 5e-7 from the step's float; the step computes in 32-bit floats (about 6e-8
# relative a product), through hierarchies up to ~20 deep and rotation tracks of
# hundreds of accumulated, renormalised deltas, which leaves a few 1e-6, at worst
# about 1e-5. 1e-4 leaves room for that and is still 1/100 of a degree or of a
# model's size: a wrong rule (a held pose, a wrong tangent, a wrong sign) is
# 1e-2 or more on every file it touches.
TOLERANCE = 1e-4
SCENE_KEYS = ("*SCENE_FIRSTFRAME", "*SCENE_LASTFRAME", "*SCENE_TICKSPERFRAME")
NODE_KINDS = ("*GEOMOBJECT", "*HELPEROBJECT", "*CAMERAOBJECT", "*LIGHTOBJECT", "*SHAPEOBJECT")


# ---------------------------------------------------------------- small maths
def vadd(a, b): return [x + y for x, y in zip(a, b)]
def vsub(a, b): return [x - y for x, y in zip(a, b)]
def vscale(a, k): return [x * k for x in a]
def vlerp(a, b, u): return [x + (y - x) * u for x, y in zip(a, b)]
def vlen(a): return math.sqrt(sum(x * x for x in a))


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def qconj(q): return (q[0], -q[1], -q[2], -q[3])
def qdot(a, b): return sum(x * y for x, y in zip(a, b))
def qneg(q): return tuple(-x for x in q)


def qnormalize(q):
    n = math.sqrt(qdot(q, q))
    return tuple(x / n for x in q)


def angle_axis(angle, axis):
    """The quaternion of a turn by angle (right-handed, radians) about axis."""
    n = vlen(axis)
    if n < 1e-6:
        return (1.0, 0.0, 0.0, 0.0)  # a zero axis is no turn (asa24)
    s = math.sin(angle / 2) / n
    return (math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s)


def max_rotation(axis, angle):
    """A file's (axis, angle) in Max's axes: Max's angles turn left-handed."""
    return angle_axis(-angle, axis)


def slerp(a, b, t, shorter=True):
    if shorter and qdot(a, b) < 0:
        b = qneg(b)
    c = max(-1.0, min(1.0, qdot(a, b)))
    theta = math.acos(c)
    if math.sin(theta) < 1e-9:
        return qnormalize(tuple(x + (y - x) * t for x, y in zip(a, b)))
    wa = math.sin((1 - t) * theta) / math.sin(theta)
    wb = math.sin(t * theta) / math.sin(theta)
    return qnormalize(tuple(wa * x + wb * y for x, y in zip(a, b)))


def qlog(q):
    """(axis * halfAngle) of a unit quaternion, 0 for the identity."""
    v = q[1:]
    s = vlen(v)
    if s < 1e-12:
        return [0.0, 0.0, 0.0]
    return vscale(list(v), math.atan2(s, q[0]) / s)


def qexp(v):
    theta = vlen(v)
    if theta < 1e-12:
        return (1.0, 0.0, 0.0, 0.0)
    k = math.sin(theta) / theta
    return (math.cos(theta), v[0] * k, v[1] * k, v[2] * k)


def qmat(q):
    """3x3 rotation matrix (rows) of a unit quaternion, column vectors."""
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def mat_quat(m):
    """The quaternion of a 3x3 rotation matrix (rows), the largest-component method."""
    tr = m[0][0] + m[1][1] + m[2][2]
    cands = [tr, m[0][0] - m[1][1] - m[2][2], m[1][1] - m[0][0] - m[2][2], m[2][2] - m[0][0] - m[1][1]]
    k = max(range(4), key=lambda i: cands[i])
    big = math.sqrt(cands[k] + 1) * 0.5
    mult = 0.25 / big
    if k == 0:
        q = (big, (m[2][1] - m[1][2]) * mult, (m[0][2] - m[2][0]) * mult, (m[1][0] - m[0][1]) * mult)
    elif k == 1:
        q = ((m[2][1] - m[1][2]) * mult, big, (m[1][0] + m[0][1]) * mult, (m[0][2] + m[2][0]) * mult)
    elif k == 2:
        q = ((m[0][2] - m[2][0]) * mult, (m[1][0] + m[0][1]) * mult, big, (m[2][1] + m[1][2]) * mult)
    else:
        q = ((m[1][0] - m[0][1]) * mult, (m[0][2] + m[2][0]) * mult, (m[2][1] + m[1][2]) * mult, big)
    return qnormalize(q)


def mmul(a, b):
    n = len(a)
    return [[sum(a[r][k] * b[k][c] for k in range(n)) for c in range(n)] for r in range(n)]


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def affine_inverse(m):
    """Inverse of a 4x4 affine matrix (rows; last row 0 0 0 1)."""
    a = [row[:3] for row in m[:3]]
    d = det3(a)
    if abs(d) < 1e-30:
        raise ValueError("a *NODE_TM cannot be inverted")
    inv = [[(a[(c + 1) % 3][(r + 1) % 3] * a[(c + 2) % 3][(r + 2) % 3]
             - a[(c + 1) % 3][(r + 2) % 3] * a[(c + 2) % 3][(r + 1) % 3]) / d for c in range(3)] for r in range(3)]
    t = [m[r][3] for r in range(3)]
    it = [-sum(inv[r][k] * t[k] for k in range(3)) for r in range(3)]
    return [inv[0] + [it[0]], inv[1] + [it[1]], inv[2] + [it[2]], [0.0, 0.0, 0.0, 1.0]]


def compose(position, rotation, factors, axes):
    """T(position) * R(rotation) * A * diag(factors) * A^-1, A the scale axes (4x4 rows)."""
    a = qmat(axes)
    at = [[a[c][r] for c in range(3)] for r in range(3)]
    s = mmul(mmul(a, [[factors[0], 0, 0], [0, factors[1], 0], [0, 0, factors[2]]]), at)
    rs = mmul(qmat(rotation), s)
    return [rs[0] + [position[0]], rs[1] + [position[1]], rs[2] + [position[2]], [0.0, 0.0, 0.0, 1.0]]


def to_course(m):
    """S * M * S (y and z swapped on both sides), then GLM's column-major 16 floats."""
    p = (0, 2, 1, 3)
    return [m[p[r]][p[c]] for c in range(4) for r in range(4)]


# ---------------------------------------------------------------- the file
class Channel:
    """One channel (pos, rot or scale) of a node: its kind and its keys."""

    def __init__(self, what, kind, line):
        self.what, self.kind, self.line, self.keys = what, kind, line, []


# key line -> (channel, count of numbers after the tick)
KEY_LINES = {
    "*CONTROL_POS_SAMPLE": ("pos", 3), "*CONTROL_ROT_SAMPLE": ("rot", 4), "*CONTROL_SCALE_SAMPLE": ("scale", 7),
    "*CONTROL_POS_KEY": ("pos", 3), "*CONTROL_BEZIER_POS_KEY": ("pos", 10), "*CONTROL_TCB_POS_KEY": ("pos", 8),
    "*CONTROL_ROT_KEY": ("rot", 4), "*CONTROL_TCB_ROT_KEY": ("rot", 9),
    "*CONTROL_SCALE_KEY": ("scale", 7), "*CONTROL_BEZIER_SCALE_KEY": ("scale", 14),
    "*CONTROL_TCB_SCALE_KEY": ("scale", 12),
}
# block -> (channel, kind, its key line)
BLOCKS = {
    "*CONTROL_POS_TRACK": ("pos", "sample", "*CONTROL_POS_SAMPLE"),
    "*CONTROL_ROT_TRACK": ("rot", "sample", "*CONTROL_ROT_SAMPLE"),
    "*CONTROL_SCALE_TRACK": ("scale", "sample", "*CONTROL_SCALE_SAMPLE"),
    "*CONTROL_POS_LINEAR": ("pos", "linear", "*CONTROL_POS_KEY"),
    "*CONTROL_POS_BEZIER": ("pos", "bezier", "*CONTROL_BEZIER_POS_KEY"),
    "*CONTROL_POS_TCB": ("pos", "tcb", "*CONTROL_TCB_POS_KEY"),
    "*CONTROL_ROT_LINEAR": ("rot", "linear", "*CONTROL_ROT_KEY"),
    "*CONTROL_ROT_BEZIER": ("rot", "linear", "*CONTROL_ROT_KEY"),  # no tangents: as linear
    "*CONTROL_ROT_TCB": ("rot", "tcb", "*CONTROL_TCB_ROT_KEY"),
    "*CONTROL_SCALE_LINEAR": ("scale", "linear", "*CONTROL_SCALE_KEY"),
    "*CONTROL_SCALE_BEZIER": ("scale", "bezier", "*CONTROL_BEZIER_SCALE_KEY"),
    "*CONTROL_SCALE_TCB": ("scale", "tcb", "*CONTROL_TCB_SCALE_KEY"),
}


def make_key(kind, what, tick, nums):
    """A key as a dict; rotations still as the file's delta (axis, angle) in Max's axes."""
    key = {"tick": tick}
    if what == "pos":
        key["v"] = nums[0:3]
        rest = nums[3:]
    elif what == "rot":
        key["delta"] = max_rotation(nums[0:3], nums[3])
        rest = nums[4:]
    else:
        key["v"] = nums[0:3]
        key["axes"] = max_rotation(nums[3:6], nums[6])
        rest = nums[7:]
    if kind == "bezier":
        key["in"], key["out"] = rest[0:3], rest[3:6]  # then the flags, ignored
    elif kind == "tcb":
        key["tcb"] = rest[0:5]  # tension continuity bias easeIn easeOut
    return key


class Node:
    def __init__(self, name, kind):
        self.name, self.kind, self.parent_name, self.parent = name, kind, "", -1
        self.tm = [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]
        self.channels = {}


class Model:
    def __init__(self, path):
        self.path = path
        self.first, self.last, self.tpf = 0.0, 100.0, 160.0
        self.nodes, self.points = [], []
        with open(path, encoding="latin-1") as f:
            self.lines = f.read().splitlines()
        self.parse()

    def error(self, line, what):
        raise ValueError("%s:%d: %s" % (self.path, line, what))

    def numbers(self, line_no, words, count):
        try:
            nums = [float(w) for w in words[:count]]
        except ValueError:
            self.error(line_no, "expected %d numbers" % count)
        if len(nums) < count:
            self.error(line_no, "expected %d numbers, found %d" % (count, len(nums)))
        return nums

    def parse(self):
        depth, node, block_stack = 0, None, []
        for i, text in enumerate(self.lines, 1):
            words = text.split()
            if not words:
                continue
            key = words[0]
            if key == "}":
                depth -= 1
                if block_stack:
                    block_stack.pop()
                continue
            opens = words[-1] == "{"
            if depth == 0 and opens:
                node = Node("", key[1:]) if key in NODE_KINDS else None
                if node:
                    self.nodes.append(node)
                    self.own = node
                    self.tms = 0
            if depth == 1 and block_stack == ["*SCENE"] and key in SCENE_KEYS:
                value = self.numbers(i, words[1:], 1)[0]
                if key == "*SCENE_FIRSTFRAME": self.first = value
                if key == "*SCENE_LASTFRAME": self.last = value
                if key == "*SCENE_TICKSPERFRAME": self.tpf = value
            if key == "*MESH_VERTEX" or key == "*TM_ROW3":
                self.points.append(self.numbers(i, words[-3:], 3))
            if node is not None and depth >= 1:
                self.node_line(i, key, words, text, block_stack)
            if opens:
                depth += 1
                block_stack.append(key)

    def quoted(self, text):
        m = re.search(r'"(.*)"', text)
        return m.group(1) if m else ""

    def node_line(self, i, key, words, text, stack):
        where = stack[1:]  # the blocks inside the node's own block
        if not where:
            if key == "*NODE_NAME":
                self.own.name = self.quoted(text)
            elif key == "*NODE_PARENT":
                self.own.parent_name = self.quoted(text)
            elif key == "*NODE_TM":
                self.tms += 1
                if self.tms == 2:  # a camera's or light's target: a node of its own
                    self.nodes.append(Node("", "TARGET"))
                self.tm_node = self.nodes[-1]
            elif key == "*TM_ANIMATION":
                self.anim_node = self.own
            return
        if where[0] == "*NODE_TM" and len(where) == 1:
            if key == "*NODE_NAME" and self.tm_node.kind == "TARGET":
                self.tm_node.name = self.quoted(text)
            m = re.match(r"\*TM_ROW([0-3])$", key)
            if m:
                c = int(m.group(1))
                for r, v in enumerate(self.numbers(i, words[1:], 3)):
                    self.tm_node.tm[r][c] = v
        elif where[0] == "*TM_ANIMATION":
            self.animation_line(i, key, words, text, where)

    def animation_line(self, i, key, words, text, where):
        if len(where) == 1:
            if key == "*NODE_NAME":
                name = self.quoted(text)
                last = self.nodes[-1]
                self.anim_node = last if (last.kind == "TARGET" and last.name == name) else self.own
            elif words[-1] == "{":
                if key in BLOCKS:
                    what, kind, _ = BLOCKS[key]
                    self.channel = Channel(what, kind, i)
                    self.anim_node.channels[what] = self.channel
                else:
                    self.channel = None
                    print("%s:%d: note: %s is not a transform track the oracle reads" % (self.path, i, key),
                          file=sys.stderr)
            return
        if len(where) == 2 and self.channel is not None and where[1] in BLOCKS:
            expected = BLOCKS[where[1]][2]
            if key != expected:
                self.error(i, "%s in %s (expected %s)" % (key, where[1], expected))
            what, count = KEY_LINES[key]
            nums = self.numbers(i, words[1:], count + 1)
            tick = nums[0]
            if self.channel.keys and tick < self.channel.keys[-1]["tick"]:
                self.error(i, "tick %g goes back" % tick)
            self.channel.keys.append(make_key(self.channel.kind, what, tick, nums[1:]))

    def finish(self):
        """Parents, static locals, the rotations' accumulation."""
        latest = {}
        for idx, n in enumerate(self.nodes):
            n.parent = latest.get(n.parent_name, -1) if n.parent_name else -1
            latest[n.name] = idx
        for n in self.nodes:
            pw = self.nodes[n.parent].tm if n.parent >= 0 else None
            n.local = mmul(affine_inverse(pw), n.tm) if pw else [row[:] for row in n.tm]
            n.rest = rest_of(n.local)
            for ch in n.channels.values():
                prepare(ch)
        size_lo = [min(p[k] for p in self.points) for k in range(3)] if self.points else [0] * 3
        size_hi = [max(p[k] for p in self.points) for k in range(3)] if self.points else [0] * 3
        self.size = max(vlen(vsub(size_hi, size_lo)), 1e-6)


def rest_of(local):
    """The static local taken apart: translation, rotation, scale (a mirror on all three)."""
    cols = [[local[r][c] for r in range(3)] for c in range(3)]
    scale = [vlen(col) for col in cols]
    m3 = [row[:3] for row in local[:3]]
    if det3(m3) < 0:
        scale = [-s for s in scale]
    rot = [[cols[c][r] / scale[c] for c in range(3)] for r in range(3)]
    return {"pos": [local[r][3] for r in range(3)], "rot": mat_quat(rot), "scale": scale,
            "sign": -1.0 if det3(m3) < 0 else 1.0}


def prepare(ch):
    """Rotation keys: accumulate the deltas (q_i = delta_i * q_{i-1}); TCB: its tangents."""
    if ch.what == "rot":
        q = (1.0, 0.0, 0.0, 0.0)
        for k in ch.keys:
            q = qnormalize(qmul(k["delta"], q))
            k["q"] = q
    if ch.kind == "sample":
        step = 1 << 30
        for a, b in zip(ch.keys, ch.keys[1:]):
            step = min(step, max(b["tick"] - a["tick"], 1))
        ch.step = step
    if ch.kind == "tcb":
        if ch.what == "rot":
            tcb_rotation_points(ch.keys)
        else:
            tcb_tangents(ch.keys, "v")


# ---------------------------------------------------------------- key-framed curves
def ease(u, a, b):
    a, b = min(max(a, 0.0), 1.0), min(max(b, 0.0), 1.0)
    if a + b == 0:
        return u
    if a + b > 1:
        a, b = a / (a + b), b / (a + b)
    k = 1.0 / (2.0 - a - b)
    if u < a:
        return k / a * u * u
    if u < 1 - b:
        return k * (2 * u - a)
    if b == 0:
        return 1.0
    return 1 - k / b * (1 - u) ** 2


def tcb_weights(key):
    t, c, b = key["tcb"][0:3]
    return ((1 - t) * (1 + c) * (1 + b) / 2, (1 - t) * (1 - c) * (1 - b) / 2,   # out: Dp, Dn
            (1 - t) * (1 - c) * (1 + b) / 2, (1 - t) * (1 + c) * (1 - b) / 2)   # in: Dp, Dn


def tcb_tangents(keys, field):
    """Kochanek-Bartels tangents of vector keys: key['out'], key['in']."""
    n = len(keys) - 1
    for i in range(1, n):
        dp = vsub(keys[i][field], keys[i - 1][field])
        dn = vsub(keys[i + 1][field], keys[i][field])
        dtp = keys[i]["tick"] - keys[i - 1]["tick"]
        dtn = keys[i + 1]["tick"] - keys[i]["tick"]
        op, on, ip, inn = tcb_weights(keys[i])
        total = dtp + dtn
        keys[i]["out"] = vscale(vadd(vscale(dp, op), vscale(dn, on)), 2 * dtn / total if total else 1)
        keys[i]["in"] = vscale(vadd(vscale(dp, ip), vscale(dn, inn)), 2 * dtp / total if total else 1)
    if n == 1:
        chord = vsub(keys[1][field], keys[0][field])
        keys[0]["out"] = vscale(chord, 1 - keys[0]["tcb"][0])
        keys[1]["in"] = vscale(chord, 1 - keys[1]["tcb"][0])
    elif n >= 2:
        keys[0]["out"] = vscale(vsub(vscale(vsub(keys[1][field], keys[0][field]), 1.5), vscale(keys[1]["in"], 0.5)),
                                1 - keys[0]["tcb"][0])
        keys[n]["in"] = vscale(vsub(vscale(vsub(keys[n][field], keys[n - 1][field]), 1.5),
                                    vscale(keys[n - 1]["out"], 0.5)), 1 - keys[n]["tcb"][0])


def tcb_rotation_points(keys):
    """Squad's inner points a_i, b_i of the absolute quaternions (flipped to one hemisphere)."""
    for i in range(1, len(keys)):
        if qdot(keys[i]["q"], keys[i - 1]["q"]) < 0:
            keys[i]["q"] = qneg(keys[i]["q"])
    n = len(keys) - 1
    q = [k["q"] for k in keys]
    for i in range(1, n):
        gp = qlog(qmul(qconj(q[i - 1]), q[i]))
        gn = qlog(qmul(qconj(q[i]), q[i + 1]))
        dtp = keys[i]["tick"] - keys[i - 1]["tick"]
        dtn = keys[i + 1]["tick"] - keys[i]["tick"]
        op, on, ip, inn = tcb_weights(keys[i])
        total = dtp + dtn
        out = vscale(vadd(vscale(gp, op), vscale(gn, on)), 2 * dtn / total if total else 1)
        inn_ = vscale(vadd(vscale(gp, ip), vscale(gn, inn)), 2 * dtp / total if total else 1)
        keys[i]["a"] = qmul(q[i], qexp(vscale(vsub(out, gn), 0.5)))
        keys[i]["b"] = qmul(q[i], qexp(vscale(vsub(gp, inn_), 0.5)))
    if n >= 1:
        gn0 = qlog(qmul(qconj(q[0]), q[1]))
        keys[0]["a"] = qmul(q[0], qexp(vscale(vsub(vscale(gn0, 1 - keys[0]["tcb"][0]), gn0), 0.5)))
        gpn = qlog(qmul(qconj(q[n - 1]), q[n]))
        keys[n]["b"] = qmul(q[n], qexp(vscale(vsub(gpn, vscale(gpn, 1 - keys[n]["tcb"][0])), 0.5)))


def hermite(s, p0, m0, p1, m1):
    h00, h10 = 2 * s ** 3 - 3 * s ** 2 + 1, s ** 3 - 2 * s ** 2 + s
    h01, h11 = -2 * s ** 3 + 3 * s ** 2, s ** 3 - s ** 2
    return [h00 * a + h10 * b + h01 * c + h11 * d for a, b, c, d in zip(p0, m0, p1, m1)]


def bezier(u, p0, p1, p2, p3):
    w = ((1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3)
    return [w[0] * a + w[1] * b + w[2] * c + w[3] * d for a, b, c, d in zip(p0, p1, p2, p3)]


def segment(keys, tick):
    """(i, u): the key at or before tick and the fraction to the next; u None when held."""
    ticks = [k["tick"] for k in keys]
    if tick <= ticks[0]:
        return 0, None
    if tick >= ticks[-1]:
        return len(keys) - 1, None
    i = bisect.bisect_right(ticks, tick) - 1  # equal ticks: the later key wins
    return i, (tick - ticks[i]) / (ticks[i + 1] - ticks[i])


def key_value(ch, tick):
    """A key-framed channel's value at tick: a vector, a quaternion, or (factors, axes)."""
    keys = ch.keys
    i, u = segment(keys, tick)
    field = "q" if ch.what == "rot" else "v"
    if u is None:
        k = keys[i]
        return (k["v"], k["axes"]) if ch.what == "scale" else k[field]
    a, b = keys[i], keys[i + 1]
    if ch.what == "rot":
        if ch.kind == "linear":
            return slerp(a["q"], b["q"], u)
        s = ease(u, a["tcb"][4], b["tcb"][3])  # the leaving key's easeOut, the arriving key's easeIn
        outer = slerp(a["q"], b["q"], s)
        inner = slerp(a["a"], b["b"], s, shorter=False)
        return slerp(outer, inner, 2 * s * (1 - s), shorter=False)
    dt = b["tick"] - a["tick"]
    if ch.kind == "linear":
        v = vlerp(a["v"], b["v"], u)
    elif ch.kind == "bezier":
        v = bezier(u, a["v"], vadd(a["v"], vscale(a["out"], dt / 3)), vadd(b["v"], vscale(b["in"], dt / 3)), b["v"])
    else:
        s = ease(u, a["tcb"][4], b["tcb"][3])
        v = hermite(s, a["v"], a["out"], b["v"], b["in"])
    if ch.what == "scale":
        return v, slerp(a["axes"], b["axes"], u)
    return v


def sample_value(ch, tick):
    """A sampled channel as asa26: None before the first sample; a gap longer than the step holds."""
    keys = ch.keys
    ticks = [k["tick"] for k in keys]
    j = bisect.bisect_right(ticks, tick) - 1
    if j < 0:
        return None
    a = keys[j]
    b = keys[j + 1] if j + 1 < len(keys) else a
    t = 0.0
    if b is not a:
        step = min(ch.step, b["tick"] - a["tick"])
        start = b["tick"] - step
        t = 0.0 if tick <= start else (tick - start) / step
    if ch.what == "pos":
        return vlerp(a["v"], b["v"], t)
    if ch.what == "rot":
        return a["q"] if t <= 0 else slerp(a["q"], b["q"], t)
    return vlerp(a["v"], b["v"], t), (a["axes"] if t <= 0 else slerp(a["axes"], b["axes"], t))


def local_at(node, tick):
    if not any(ch.keys for ch in node.channels.values()):
        return node.local
    rest = node.rest
    values = {}
    for what, ch in node.channels.items():
        if ch.keys:
            values[what] = sample_value(ch, tick) if ch.kind == "sample" else key_value(ch, tick)
    pos = values.get("pos") or rest["pos"]
    rot = values.get("rot") or rest["rot"]
    if values.get("scale") is not None:
        factors, axes = values["scale"]
        factors = vscale(factors, rest["sign"])  # the exporter writes no mirror in a scale
    else:
        factors, axes = rest["scale"], (1.0, 0.0, 0.0, 0.0)
    return compose(pos, rot, factors, axes)


def worlds_at(model, tick):
    worlds = []
    for n in model.nodes:
        local = local_at(n, tick)
        worlds.append(mmul(worlds[n.parent], local) if n.parent >= 0 else local)
    return [to_course(w) for w in worlds]


# ---------------------------------------------------------------- against the step
def ticks_of(model):
    lo, hi = model.first * model.tpf, model.last * model.tpf
    keyed = sorted({k["tick"] for n in model.nodes for ch in n.channels.values() if ch.kind != "sample"
                    for k in ch.keys if lo <= k["tick"] <= hi})
    spread = max(100 - len(keyed), 2)
    while True:  # 100 ticks at least: the keys' own and evenly spread ones (some may coincide)
        ticks = sorted(set(keyed) | {lo + (hi - lo) * j / (spread - 1) for j in range(spread)})
        if len(ticks) >= 100 or hi <= lo:
            return ticks
        spread += 1


def step_worlds(exe, path, frame_text):
    run = subprocess.run([exe, "--print-world", frame_text, path], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if run.returncode != 0:
        raise RuntimeError("%s --print-world %s %s: exit %d: %s" % (exe, frame_text, path, run.returncode,
                                                                    run.stderr.decode(errors="replace").strip()))
    result = []
    for line in run.stdout.decode(errors="replace").splitlines():
        name, *numbers = line.split("\t")
        result.append((name, [float(x) for x in numbers]))
    return result


def check_model(exe, path):
    model = Model(path)
    model.finish()
    frames = [repr(t / model.tpf) for t in ticks_of(model)]
    with ThreadPoolExecutor(max_workers=2) as pool:  # two processes at a time: the machine is shared
        printed = list(pool.map(lambda f: step_worlds(exe, path, f), frames))
    worst_rot, worst_move, bad = 0.0, 0.0, 0
    for frame, theirs in zip(frames, printed):
        tick = float(frame) * model.tpf  # the tick the step computes from the printed frame
        ours = worlds_at(model, tick)
        if [n for n, _ in theirs] != [n.name for n in model.nodes]:
            print("  %s frame %s: the step prints nodes %s, the file has %s" %
                  (path, frame, [n for n, _ in theirs], [n.name for n in model.nodes]))
            return False, 0, 0
        for node, mine, (_, step) in zip(model.nodes, ours, theirs):
            rot = max(abs(mine[c * 4 + r] - step[c * 4 + r]) for c in range(3) for r in range(3))
            move = vlen([mine[12 + r] - step[12 + r] for r in range(3)]) / model.size
            worst_rot, worst_move = max(worst_rot, rot), max(worst_move, move)
            if rot > TOLERANCE or move > TOLERANCE:
                bad += 1
                print("  DIFFER %s frame %s (tick %g): rotation part %.6f, translation %.6f of the size" %
                      (node.name, frame, tick, rot, move))
                print("    oracle %s" % " ".join("%.6f" % x for x in mine))
                print("    step   %s" % " ".join("%.6f" % x for x in step))
    print("%s: %d nodes, %d ticks, size %.3f: max error rotation %.2e, translation %.2e: %s" %
          (path, len(model.nodes), len(frames), model.size, worst_rot, worst_move,
           "agree" if not bad else "%d disagreements" % bad))
    return not bad, worst_rot, worst_move


# ---------------------------------------------------------------- self-test
def self_test():
    failures = []

    def expect(what, ok):
        print("  %s %s" % ("ok  " if ok else "FAIL", what))
        if not ok:
            failures.append(what)

    def close(a, b, eps=1e-9):
        return all(abs(x - y) <= eps for x, y in zip(a, b))

    def tcb_channel(ticks, values, t=0.0, c=0.0, b=0.0, ein=0.0, eout=0.0):
        ch = Channel("pos", "tcb", 0)
        ch.keys = [{"tick": tk, "v": list(v), "tcb": [t, c, b, ein, eout]} for tk, v in zip(ticks, values)]
        prepare(ch)
        return ch

    # 1. T = C = B = 0, even keys: Catmull-Rom, written here on its own (the usual matrix form).
    def catmull_rom(p0, p1, p2, p3, u):
        return [0.5 * (2 * b + (-a + c) * u + (2 * a - 5 * b + 4 * c - d) * u * u + (-a + 3 * b - 3 * c + d) * u ** 3)
                for a, b, c, d in zip(p0, p1, p2, p3)]
    pts = [[0, 0, 0], [10, 5, -3], [12, 20, 1], [30, 18, 7], [31, 40, -9], [50, 41, 2]]
    ch = tcb_channel([0, 100, 200, 300, 400, 500], pts)
    worst = max(vlen(vsub(key_value(ch, 100 * i + 100 * u), catmull_rom(*pts[i - 1:i + 3], u)))
                for i in range(1, 4) for u in (0.1, 0.25, 0.5, 0.8, 0.99))
    expect("TCB 0 0 0 on even keys is Catmull-Rom (max difference %.1e)" % worst, worst < 1e-9)
    expect("an interior tangent is (v[i+1] - v[i-1]) / 2", close(ch.keys[2]["out"], vscale(vsub(pts[3], pts[1]), 0.5))
           and close(ch.keys[2]["in"], vscale(vsub(pts[3], pts[1]), 0.5)))
    expect("the curve passes through its keys", all(close(key_value(ch, 100 * i), pts[i]) for i in range(6)))

    # 2. C = -1 (Max's continuity 0): straight segments; on even keys exactly the linear blend.
    ch = tcb_channel([0, 100, 200, 300], pts[:4], c=-1.0)
    worst = max(vlen(vsub(key_value(ch, 100 * i + 100 * u), vlerp(pts[i], pts[i + 1], u)))
                for i in range(3) for u in (0.1, 0.3, 0.5, 0.9))
    expect("C = -1 on even keys is the linear blend (max difference %.1e)" % worst, worst < 1e-9)
    ticks = [0, 50, 400, 450]
    ch = tcb_channel(ticks, pts[:4], c=-1.0)
    worst = 0.0
    for i in range(3):
        chord = vsub(pts[i + 1], pts[i])
        for u in (0.2, 0.5, 0.7):
            off = vsub(key_value(ch, ticks[i] + (ticks[i + 1] - ticks[i]) * u), pts[i])
            k = sum(x * y for x, y in zip(off, chord)) / sum(x * x for x in chord)
            worst = max(worst, vlen(vsub(off, vscale(chord, k))))
    expect("C = -1 on uneven keys stays on each chord (max distance %.1e)" % worst, worst < 1e-9)

    # 3. Bezier: tangents along the chord, a third of it each, is the straight line at even speed.
    ch = Channel("pos", "bezier", 0)
    v0, v1 = [0.0, 0.0, 0.0], [0.0, 0.0, -17.2637]  # Job_change.ase's Cylinder03, ticks 3200 and 3360
    ch.keys = [{"tick": 3200, "v": v0, "in": [0, 0, 0], "out": [0, 0, -17.2637 / 160]},
               {"tick": 3360, "v": v1, "in": [0, 0, 17.2637 / 160], "out": [0, 0, 0]}]
    worst = max(vlen(vsub(key_value(ch, 3200 + 160 * u), vlerp(v0, v1, u))) for u in (0.1, 0.5, 0.77))
    expect("Bezier with chord tangents is a line (max difference %.1e)" % worst, worst < 1e-9)
    expect("Bezier holds the first key before it, the last after it",
           close(key_value(ch, 0), v0) and close(key_value(ch, 9999), v1))

    # 4. Ease.
    expect("Ease(u, 0, 0) = u", all(abs(ease(u, 0, 0) - u) < 1e-15 for u in (0.1, 0.5, 0.9)))
    expect("Ease(0.25, 0.5, 0.5) = 2 * 0.25^2", abs(ease(0.25, 0.5, 0.5) - 0.125) < 1e-15)
    us = [j / 1000 for j in range(1001)]
    for a, b in ((0.3, 0.0), (0.0, 0.4), (0.2, 0.6), (0.9, 0.8), (1.5, -1)):
        e = [ease(u, a, b) for u in us]
        mono = all(y >= x - 1e-15 for x, y in zip(e, e[1:]))
        jump = max(abs(y - x) for x, y in zip(e, e[1:]))
        expect("Ease(u, %g, %g): 0 to 1, rising, no jump" % (a, b),
               abs(e[0]) < 1e-12 and abs(e[-1] - 1) < 1e-12 and mono and jump < 3e-3)
    ch = tcb_channel([0, 100], [[0, 0, 0], [10, 0, 0]], c=-1.0, ein=0.5, eout=0.5)
    expect("an eased segment starts slow: at u = 0.1 it is at %.4f of the chord" % (key_value(ch, 10)[0] / 10),
           abs(key_value(ch, 10)[0] / 10 - hermite(ease(0.1, 0.5, 0.5), [0], [10], [10], [10])[0] / 10) < 1e-12
           and key_value(ch, 10)[0] < 0.5)

    # 5. Rotations: relative keys, squad's inner points, a uniform turn stays uniform.
    rch = Channel("rot", "tcb", 0)
    angles = [0.5, 0.5, 0.5, 0.5]
    rch.keys = [{"tick": 100 * i, "delta": max_rotation([0, 0, 1], a), "tcb": [0, 0, 0, 0, 0]}
                for i, a in enumerate(angles)]
    prepare(rch)
    expect("rotation keys accumulate: the last is 2 rad about Max's -z",
           close(rch.keys[-1]["q"], angle_axis(-2.0, [0, 0, 1]), 1e-12))
    worst = max(abs(qdot(key_value(rch, 100 + 100 * u), angle_axis(-(1.0 + 0.5 * u), [0, 0, 1]))) - 1
                for u in (0.1, 0.5, 0.9))
    expect("TCB 0 0 0 turning evenly about one axis is the even turn", abs(worst) < 1e-12)
    rch = Channel("rot", "tcb", 0)
    rch.keys = [{"tick": 100 * i, "delta": max_rotation(ax, a), "tcb": [0, 0, 0, 0, 0]}
                for i, (ax, a) in enumerate([([1, 0, 0], 0.2), ([0, 1, 0], 0.7), ([0.3, 0, 1], 0.9), ([1, 1, 0], 0.4)])]
    prepare(rch)
    q = [k["q"] for k in rch.keys]
    shoemake = qmul(q[1], qexp(vscale(vadd(qlog(qmul(qconj(q[1]), q[2])), qlog(qmul(qconj(q[1]), q[0]))), -0.25)))
    expect("the inner points are Shoemake's q exp(-(log(q^-1 q+) + log(q^-1 q-)) / 4)",
           close(rch.keys[1]["a"], shoemake, 1e-12) and close(rch.keys[1]["b"], shoemake, 1e-12))
    expect("squad passes through its keys", all(abs(abs(qdot(key_value(rch, 100 * i), q[i])) - 1) < 1e-12 for i in range(4)))
    # the axes: a delta of Max's is angleAxis(angle, (x, z, y)) in the course's axes (asa24's ReadAxisAngle)
    m = [[0.0] * 4 for _ in range(4)]
    r = qmat(max_rotation([0.2, 0.5, 0.8], 0.9))
    for i in range(3):
        m[i][:3] = r[i]
    m[3][3] = 1.0
    mine = to_course(m)
    course = qmat(angle_axis(0.9, [0.2, 0.8, 0.5]))
    expect("Max's (axis, angle) becomes angleAxis(angle, (x, z, y)) in the course's axes",
           all(abs(mine[c * 4 + rr] - course[rr][c]) < 1e-12 for c in range(3) for rr in range(3)))

    # 6. Sampled tracks: a gap longer than the step is a hold (asa26).
    sch = Channel("pos", "sample", 0)
    sch.keys = [{"tick": 0, "v": [0, 0, 0]}, {"tick": 100, "v": [1, 0, 0]}, {"tick": 500, "v": [2, 0, 0]}]
    prepare(sch)
    expect("sampled: linear within a step, held in a gap, moving in its last step",
           close(sample_value(sch, 50), [0.5, 0, 0]) and close(sample_value(sch, 300), [1, 0, 0])
           and close(sample_value(sch, 450), [1.5, 0, 0]) and close(sample_value(sch, 900), [2, 0, 0])
           and sample_value(sch, -1) is None)
    # 7. The mixed file reads back with every channel of its kind, and parents resolved.
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "mixed.ASE")
        with open(path, "w") as f:
            f.write(mixed_file())
        model = Model(path)
        model.finish()
    kinds = [sorted((w, ch.kind, len(ch.keys)) for w, ch in n.channels.items()) for n in model.nodes]
    expect("the mixed file reads back: %s" % kinds, kinds[0] == [("pos", "sample", 4), ("rot", "tcb", 4),
                                                                ("scale", "bezier", 2)]
           and kinds[1] == [("pos", "tcb", 4), ("rot", "linear", 3), ("scale", "tcb", 3)]
           and [n.parent for n in model.nodes] == [-1, 0, 1, 2] and model.nodes[3].rest["sign"] == -1.0)
    print("self-test: %s" % ("FAIL, %d checks" % len(failures) if failures else "PASS"))
    return 1 if failures else 0


# A small file that mixes every kind of channel, sampled and key-framed, in one node and
# across a hierarchy of four levels, with uneven keys, tension, continuity, bias and ease, a
# scale along turned axes and a mirrored node: `--write-mixed PATH` writes it, to run a step on.
MIXED_NODES = [
    ("GEOMOBJECT", "Parent", "", (1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 10), [
        ("*CONTROL_POS_TRACK", "*CONTROL_POS_SAMPLE", ["0 0 0 10", "160 2 0 10", "320 4 1 10", "1600 6 3 12"]),
        ("*CONTROL_ROT_TCB", "*CONTROL_TCB_ROT_KEY", [
            "0 0 0 1 0 0.2 0.3 -0.4 0 0.3", "800 0 1 0 0.6 -0.3 -0.2 0.5 0.2 0.1",
            "2000 1 0 1 0.9 0 0 0 0.4 0.4", "3200 0 0 1 1.2 0 0 0 0 0"]),
        ("*CONTROL_SCALE_BEZIER", "*CONTROL_BEZIER_SCALE_KEY", [
            "400 1 1 1 0 0 0 0 0 0 0 0.001 0.0005 0 15", "2400 1.8 1.2 0.9 0 0 0 0 -0.0002 0 0.0003 0 0 0 15"])]),
    ("HELPEROBJECT", "Child", "Parent", (1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 10), [
        ("*CONTROL_POS_TCB", "*CONTROL_TCB_POS_KEY", [
            "0 5 0 0 0.1 -0.5 0.2 0 0", "480 6 2 1 0 0 0 0.3 0.5", "2560 3 4 -2 0.5 0.5 -0.5 0 0.2",
            "3200 5 5 5 0 0 0 0 0"]),
        ("*CONTROL_ROT_LINEAR", "*CONTROL_ROT_KEY", ["0 1 0 0 0", "1600 0 0 1 0.8", "3200 0 1 1 -0.5"]),
        ("*CONTROL_SCALE_TCB", "*CONTROL_TCB_SCALE_KEY", [
            "0 1 1 1 0 0 0 0 0 0 0 0 0", "1600 2 1 0.5 0 0 1 0.4 0.2 -0.3 0.1 0.5 0.5", "3200 1 1 1 0 0 1 0.4 0 0 0 0 0"])]),
    ("HELPEROBJECT", "Grandchild", "Child", (1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 15), [
        ("*CONTROL_POS_LINEAR", "*CONTROL_POS_KEY", ["0 0 0 5", "3200 2 -2 5"]),
        ("*CONTROL_ROT_TRACK", "*CONTROL_ROT_SAMPLE", ["800 1 0 0 0.2", "960 1 0 0 0.2", "1120 0 1 0 0.3"]),
        ("*CONTROL_SCALE_LINEAR", "*CONTROL_SCALE_KEY", ["0 1 1 1 0 0 0 0", "3200 2 2 2 1 0 0 0.5"])]),
    ("HELPEROBJECT", "Mirror", "Grandchild", (-1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 2, 15), [
        ("*CONTROL_ROT_BEZIER", "*CONTROL_ROT_KEY", ["0 0 0 1 0", "3200 0 0 1 0.7"]),
        ("*CONTROL_SCALE_TCB", "*CONTROL_TCB_SCALE_KEY", [
            "0 1 1 1 0 0 0 0 0 0 0 0 0", "1600 1.5 1.5 1.5 0 0 0 0 0 0 0 0 0"])]),
]


def mixed_file():
    out = ["*3DSMAX_ASCIIEXPORT\t200", "*SCENE {", "\t*SCENE_FIRSTFRAME 0", "\t*SCENE_LASTFRAME 20",
           "\t*SCENE_FRAMESPEED 30", "\t*SCENE_TICKSPERFRAME 160", "}"]
    for kind, name, parent, tm, channels in MIXED_NODES:
        out += ["*%s {" % kind, '\t*NODE_NAME "%s"' % name] + (['\t*NODE_PARENT "%s"' % parent] if parent else [])
        out += ["\t*NODE_TM {", '\t\t*NODE_NAME "%s"' % name]
        out += ["\t\t*TM_ROW%d %g\t%g\t%g" % ((r,) + tuple(tm[3 * r:3 * r + 3])) for r in range(4)] + ["\t}"]
        if kind == "GEOMOBJECT":
            out += ["\t*MESH {", "\t\t*TIMEVALUE 0", "\t\t*MESH_NUMVERTEX 3", "\t\t*MESH_NUMFACES 1",
                    "\t\t*MESH_VERTEX_LIST {", "\t\t\t*MESH_VERTEX 0\t-10 0 0", "\t\t\t*MESH_VERTEX 1\t10 0 0",
                    "\t\t\t*MESH_VERTEX 2\t0 0 20", "\t\t}", "\t\t*MESH_FACE_LIST {",
                    "\t\t\t*MESH_FACE 0: A: 0 B: 1 C: 2 AB: 1 BC: 1 CA: 1 *MESH_SMOOTHING 1 *MESH_MTLID 0",
                    "\t\t}", "\t}"]
        out += ["\t*TM_ANIMATION {", '\t\t*NODE_NAME "%s"' % name]
        for block, line, keys in channels:
            out += ["\t\t%s {" % block] + ["\t\t\t%s %s" % (line, k.replace(" ", "\t")) for k in keys] + ["\t\t}"]
        out += ["\t}", "}"]
    return "\n".join(out) + "\n"


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) >= 3 and not argv[1].startswith("-") and not os.access(argv[1], os.X_OK):
        print("key_oracle.py: %s is not an executable" % argv[1], file=sys.stderr)
        return 2
    if len(argv) == 3 and argv[1] == "--write-mixed":
        with open(argv[2], "w") as f:
            f.write(mixed_file())
        return 0
    if len(argv) < 3 or argv[1].startswith("-"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        print("usage: key_oracle.py STEP_EXE MODEL [MODEL...] | --self-test | --write-mixed PATH", file=sys.stderr)
        return 2
    ok = True
    for path in argv[2:]:
        try:
            agree, _, _ = check_model(argv[1], path)
        except (OSError, ValueError, RuntimeError) as e:
            print("%s: error: %s" % (path, e))
            agree = False
        ok = ok and agree
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
