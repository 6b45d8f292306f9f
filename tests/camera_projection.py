#!/usr/bin/env python3
"""tests/camera_projection.py STEP_EXE MODEL CAMERA OUT_DIR - asa46: the view through a camera of the
file, checked against a computation of its own. From the file's numbers alone, in Max's axes (no
x z y swap, no GLM): the camera's *NODE_TM (it looks down its local -Z with +Y up, X to the right)
and its *CAMERA_FOV read as the HORIZONTAL field of view project every face (*MESH_VERTEX, world space)
to the 480x360 picture; the box around what lies in the picture must be the box of the pixels the step draws, to
within 2 pixels. A target camera's -Z must point at its target's *NODE_TM position. Frame 0."""
import math, os, re, struct, subprocess, sys, zlib

W, H = 480, 360


def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path
    pos, idat, width = 8, b'', 0
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height, depth, colour = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and colour in (2, 6), 'an 8-bit RGB(A) picture'
            channels = 3 if colour == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), width * channels, [], bytearray(width * channels)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2, a if abs(p - a) <= min(abs(p - b), abs(p - c)) else b if abs(p - b) <= abs(p - c) else c][kind]
            line[i] = (line[i] + pred) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def drawn_box(path):
    width, height, channels, rows = read_png(path)
    background = rows[0][:3]  # the top-left corner is the clear colour in these pictures
    xs, ys = [], []
    for y, row in enumerate(rows):
        for x in range(width):
            if max(abs(row[x * channels + k] - background[k]) for k in range(3)) > 12:
                xs.append(x), ys.append(y)
    return min(xs), min(ys), max(xs) + 1, max(ys) + 1


def numbers(line):
    return [float(v) for v in line.split()[1:]]


def clip(polygon, keep):
    """Sutherland-Hodgman: the part of a convex 2D polygon where keep(point) >= 0 (keep is linear)."""
    out = []
    for i, p in enumerate(polygon):
        q = polygon[(i + 1) % len(polygon)]
        if keep(p) >= 0:
            out.append(p)
        if (keep(p) >= 0) != (keep(q) >= 0):
            t = keep(p) / (keep(p) - keep(q))
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def parse(path, camera):
    text = open(path, encoding='latin-1').read()
    triangles = []  # every face's three corners, world space
    for mesh in text.split('*GEOMOBJECT')[1:]:
        vertices = [numbers(m.group(0))[1:] for m in re.finditer(r'\*MESH_VERTEX\s+\d+\s+\S+\s+\S+\s+\S+', mesh)]
        for m in re.finditer(r'\*MESH_FACE\s+\d+:\s+A:\s*(\d+)\s+B:\s*(\d+)\s+C:\s*(\d+)', mesh):
            triangles.append([vertices[int(i)] for i in m.groups()])
    tms = {}
    for block in re.finditer(r'\*NODE_TM \{(.*?)\}', text, re.S):
        name = re.search(r'\*NODE_NAME "([^"]*)"', block.group(1)).group(1)
        rows = [numbers(re.search(r'\*TM_ROW%d.*' % r, block.group(1)).group(0)) for r in range(4)]
        tms.setdefault(name, rows)  # the camera's own NODE_TM comes first
    start = re.search(r'\*CAMERAOBJECT \{\s*\*NODE_NAME "%s"' % re.escape(camera), text).end()
    fov = float(re.search(r'\*CAMERA_FOV (\S+)', text[start:]).group(1))
    return triangles, tms, fov


def main():
    exe, model, camera, out = sys.argv[1:5]
    triangles, tms, fov = parse(model, camera)
    x_axis, y_axis, z_axis, eye = tms[camera]
    unit = lambda v: [c / math.sqrt(sum(d * d for d in v)) for c in v]
    x_axis, y_axis, z_axis = unit(x_axis), unit(y_axis), unit(z_axis)
    dot = lambda a, b: sum(p * q for p, q in zip(a, b))
    if camera + '.Target' in tms:
        to_target = unit([t - e for t, e in zip(tms[camera + '.Target'][3], eye)])
        off = math.degrees(math.acos(max(-1.0, min(1.0, -dot(to_target, z_axis)))))
        print('the target is %.3f degrees off the camera\'s -Z' % off)
        if off > 0.5:
            sys.exit('FAIL: a target camera must look down -Z at its target')
    half_across = math.tan(fov / 2)          # the horizontal field of view ...
    half_up = half_across * H / W            # ... and the vertical one of a 4:3 picture
    px, py = [], []
    for triangle in triangles:
        corners = []
        for v in triangle:
            d = [a - b for a, b in zip(v, eye)]
            depth = -dot(d, z_axis)
            assert depth > 0, 'a vertex behind the camera'
            corners.append(((dot(d, x_axis) / depth / half_across + 1) / 2 * W, (1 - dot(d, y_axis) / depth / half_up) / 2 * H))
        for keep in (lambda p: p[0], lambda p: W - p[0], lambda p: p[1], lambda p: H - p[1]):  # the picture's edges
            corners = clip(corners, keep) if corners else corners
        px += [p[0] for p in corners]
        py += [p[1] for p in corners]
    expected = (min(px), min(py), max(px), max(py))
    os.makedirs(out, exist_ok=True)
    png = "%s/%s.png" % (out, camera)
    subprocess.run([exe, model, '--camera', camera, '--headless', '--size', '%dx%d' % (W, H), '--screenshot', png],
                   check=True, stdout=subprocess.DEVNULL)
    drawn = drawn_box(png)
    print('expected box %.1f %.1f %.1f %.1f, drawn %d %d %d %d' % (expected + drawn))
    if max(abs(a - b) for a, b in zip(expected, drawn)) > 2:
        sys.exit('FAIL: the picture is not the view of the file\'s camera')
    print('pass: %s through "%s" is the projection of its vertices' % (model.split('/')[-1], camera))


main()
