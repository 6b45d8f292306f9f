#!/usr/bin/env python3
"""Write every model of the lesson series into this folder.

    python3 models/make_models.py             (from any directory)
    python3 models/make_models.py --out DIR   (write elsewhere, e.g. to compare)

The files imitate what 3ds Max's ASCII exporter (AsciiExport 2.00) writes, so
that the lessons can be tested on known geometry before they meet the real
exports in ../shared/corpus/. What Max does, and therefore what we do:

  * Max is right-handed with Z up; the front of a model faces -Y.
  * A triangle A, B, C is counter-clockwise seen from outside:
    (B - A) x (C - A) points out of the surface.
  * Each object keeps its mesh in object (local) space, but *MESH_VERTEX is
    written in world space, i.e. already multiplied by the node's *NODE_TM.
  * *MESH_FACENORMAL / *MESH_VERTEXNORMAL stay in object space.
  * *NODE_TM is written as rows: ROW0..2 are the images of the local X, Y, Z
    axes, ROW3 is the translation (world = x*ROW0 + y*ROW1 + z*ROW2 + ROW3).
  * A linked node names its parent with *NODE_PARENT (parents are written
    first); its *NODE_TM and *MESH_VERTEX are still world space at frame 0.
    Animated nodes carry sampled tracks (see "Animated hierarchies" below).
  * Numbers have 4 decimals, blocks are indented with tabs, lines end in LF.

Python 3 standard library only. The output is deterministic: running the
script twice gives identical files.
"""

import argparse
import math
import os
import struct
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple, Union

OUT_DIR = os.path.dirname(os.path.abspath(__file__))  # changed by --out

# One fixed export date keeps the files reproducible.
EXPORT_DATE = "Sun Dec 13 12:00:00 2026"

Vec3 = Tuple[float, float, float]
Mat3 = Tuple[Vec3, Vec3, Vec3]  # rows, as in *TM_ROW0..2

IDENTITY: Mat3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


# ---------------------------------------------------------------------------
# Vector and matrix helpers (row vectors, like Max and D3DX)
# ---------------------------------------------------------------------------

def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def normalize(a):
    length = math.sqrt(dot(a, a))
    return (a[0] / length, a[1] / length, a[2] / length)


def vec_mat(v, m: Mat3):
    """v times a 3x3 matrix of rows: the rotation part of a NODE_TM."""
    return (v[0] * m[0][0] + v[1] * m[1][0] + v[2] * m[2][0],
            v[0] * m[0][1] + v[1] * m[1][1] + v[2] * m[2][1],
            v[0] * m[0][2] + v[1] * m[1][2] + v[2] * m[2][2])


def mat_mul(a: Mat3, b: Mat3) -> Mat3:
    """Row-vector order: the result applies a first, then b."""
    return tuple(vec_mat(row, b) for row in a)


def rotation(axis, degrees) -> Mat3:
    """Right-handed rotation about an axis, as rows (images of X, Y, Z)."""
    k = normalize(axis)
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))

    def rotate(v):  # Rodrigues' formula
        return add(add(scale(v, c), scale(cross(k, v), s)),
                   scale(k, dot(k, v) * (1.0 - c)))

    return (rotate((1, 0, 0)), rotate((0, 1, 0)), rotate((0, 0, 1)))


def rotation_to_max_axis_angle(m: Mat3):
    """Decompose a rotation the way *TM_ROTAXIS / *TM_ROTANGLE state it.

    Max's angle is left-handed: it writes the axis of the right-handed
    rotation negated (a node turned +30 deg about +Z says axis 0 0 -1,
    angle 0.5236). For the same rotation Max sometimes writes the equivalent
    pair (-axis, 2*pi - angle); we always write the angle in [0, pi].
    """
    r = [[m[j][i] for j in range(3)] for i in range(3)]  # column j of R is row j of m
    cos_angle = max(-1.0, min(1.0, (r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0))
    angle = math.acos(cos_angle)
    if angle < 1e-6:
        return (0.0, 0.0, 0.0), 0.0  # Max writes an all-zero axis for "no rotation"
    if angle > math.pi - 1e-6:
        # Half a turn: R + I = 2 k k^T, so its longest column points along k.
        columns = [(r[0][j] + (j == 0), r[1][j] + (j == 1), r[2][j] + (j == 2)) for j in range(3)]
        axis = normalize(max(columns, key=lambda col: dot(col, col)))
    else:
        # The antisymmetric part of R is sin(angle) times the cross-product matrix of k.
        axis = normalize((r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]))
    return (-axis[0], -axis[1], -axis[2]), angle


# ---------------------------------------------------------------------------
# Scene description: what a Max scene holds before it is exported
# ---------------------------------------------------------------------------

@dataclass
class Face:
    a: int
    b: int
    c: int
    # Edge visibility AB, BC, CA: the diagonal that splits a quad is hidden (0).
    edges: Tuple[int, int, int] = (1, 1, 0)
    smoothing: Tuple[int, ...] = (1,)  # smoothing group numbers 1..32; () = none
    mtlid: int = 0


@dataclass
class Mesh:
    vertices: List[Vec3] = field(default_factory=list)  # object space
    faces: List[Face] = field(default_factory=list)
    tverts: List[Vec3] = field(default_factory=list)    # u, v, w; v = 0 is the image's bottom
    tfaces: List[Tuple[int, int, int]] = field(default_factory=list)


@dataclass
class Map:
    name: str
    bitmap: str  # an absolute path on the author's machine, as real exports have


@dataclass
class Material:
    name: str
    ambient: Vec3
    diffuse: Vec3
    specular: Vec3 = (0.9, 0.9, 0.9)
    shine: float = 0.1
    shine_strength: float = 0.0
    self_illum: float = 0.0
    diffuse_map: Optional[Map] = None
    # asa44: how the material shows through (Max's Extended Parameters and its maps).
    transparency: float = 0.0
    two_sided: bool = False
    xp_type: str = "Filter"             # *MATERIAL_XP_TYPE: Filter, Subtractive or Additive
    self_illum_map: Optional[Map] = None
    opacity_map: Optional[Map] = None
    # A Multi/Sub-Object material: its sub-materials, chosen per face by *MESH_MTLID.
    submaterials: List["Material"] = field(default_factory=list)


@dataclass
class Animation:
    """A node's *TM_ANIMATION: the samples as Max writes them, already thinned.

    pos:   (tick, local translation) -- absolute, relative to the parent.
    rot:   (tick, Max axis, Max angle) -- each one a rotation relative to the
           previous sample, Max's left-handed angle (see `sample_rotation`).
    scale: (tick, scale factors) -- written with a 0 0 0 0 scale axis.
    An empty list means the controller has no keys: Max writes no track.
    """
    pos: List[Tuple[int, Vec3]] = field(default_factory=list)
    rot: List[Tuple[int, Vec3, float]] = field(default_factory=list)
    scale: List[Tuple[int, Vec3]] = field(default_factory=list)
    # A key-framed controller ("Force Sample" off) in place of a channel's samples:
    # {"pos" | "rot" | "scale": (block, [key lines])}, e.g. ("*CONTROL_POS_BEZIER", [...]).
    keyed: Dict[str, Tuple[str, List[str]]] = field(default_factory=dict)


@dataclass
class GeomObject:
    name: str
    mesh: Mesh
    rotation: Mat3 = IDENTITY
    position: Vec3 = (0.0, 0.0, 0.0)
    # Max writes *MATERIAL_REF when the node has a material, otherwise the
    # node's *WIREFRAME_COLOR; never both (checked on all 357 objects of the corpus).
    material_ref: Optional[int] = None
    wire_color: Optional[Vec3] = None
    parent: Optional[str] = None        # *NODE_PARENT
    scale: Vec3 = (1.0, 1.0, 1.0)       # along the node's own axes, before the rotation
    animation: Optional[Animation] = None
    # asa44: *NODE_VISIBILITY_TRACK as a Bezier float controller: (tick, value, in, out) keys.
    visibility: Optional[List[Tuple[int, float, float, float]]] = None

    def tm_rows(self) -> Mat3:
        """*TM_ROW0..2: the images of the local axes, scale included."""
        return tuple(scale(self.rotation[i], self.scale[i]) for i in range(3))

    def to_world(self, v):
        return add(vec_mat(v, self.tm_rows()), self.position)


@dataclass
class HelperObject:
    """A *HELPEROBJECT of class "Dummy": a node with a box but no mesh."""
    name: str
    rotation: Mat3 = IDENTITY
    position: Vec3 = (0.0, 0.0, 0.0)
    box_size: float = 10.0              # edge of the dummy's cube
    parent: Optional[str] = None
    scale: Vec3 = (1.0, 1.0, 1.0)
    animation: Optional[Animation] = None

    def tm_rows(self) -> Mat3:
        return tuple(scale(self.rotation[i], self.scale[i]) for i in range(3))

    def to_world(self, v):
        return add(vec_mat(v, self.tm_rows()), self.position)


@dataclass
class ExportOptions:
    """The check boxes of Max's ASCII export dialog that change the mesh block."""
    mapping: bool = False        # "Mapping Coordinates": *MESH_NUMTVERTEX ...
    vertex_colors: bool = False  # "Vertex Colors": *MESH_NUMCVERTEX ...
    normals: bool = False        # "Mesh Normals": *MESH_NORMALS { ... }


# ---------------------------------------------------------------------------
# The ASE writer
# ---------------------------------------------------------------------------

def f4(x: float) -> str:
    """A number as Max prints it: 4 decimals.

    Max itself sometimes prints "-0.0000"; we print "0.0000" so that the output
    does not depend on the last bit of sin/cos on the machine that runs this.
    """
    text = "%.4f" % x
    return "0.0000" if text == "-0.0000" else text


def f4s(values: Sequence[float]) -> str:
    return "\t".join(f4(x) for x in values)


class AseWriter:
    """Collects lines; `with w.block("*NAME"):` writes `*NAME {` ... `}`."""

    def __init__(self):
        self.lines: List[str] = []
        self.depth = 0

    def line(self, text: str):
        self.lines.append("\t" * self.depth + text)

    @contextmanager
    def block(self, header: str):
        self.line(header + " {")
        self.depth += 1
        yield
        self.depth -= 1
        self.line("}")

    def save(self, file_name: str):
        with open(os.path.join(OUT_DIR, file_name), "w", encoding="ascii", newline="\n") as out:
            out.write("\n".join(self.lines) + "\n")


def write_header(w: AseWriter):
    w.line("*3DSMAX_ASCIIEXPORT\t200")
    w.line('*COMMENT "AsciiExport Version  2.00 - %s"' % EXPORT_DATE)


def write_scene(w: AseWriter, max_file_name: str):
    with w.block("*SCENE"):
        w.line('*SCENE_FILENAME "%s"' % max_file_name)
        w.line("*SCENE_FIRSTFRAME 0")
        w.line("*SCENE_LASTFRAME 100")
        w.line("*SCENE_FRAMESPEED 30")
        w.line("*SCENE_TICKSPERFRAME 160")
        w.line("*SCENE_BACKGROUND_STATIC " + f4s((0, 0, 0)))
        w.line("*SCENE_AMBIENT_STATIC " + f4s((0, 0, 0)))


def write_map_diffuse(w: AseWriter, m: Map, key="*MAP_DIFFUSE", subno=1):
    with w.block(key):
        w.line('*MAP_NAME "%s"' % m.name)
        w.line('*MAP_CLASS "Bitmap"')
        w.line("*MAP_SUBNO %d" % subno)
        w.line("*MAP_AMOUNT 1.0000")
        w.line('*BITMAP "%s"' % m.bitmap)
        w.line("*MAP_TYPE Screen")
        w.line("*UVW_U_OFFSET 0.0000")
        w.line("*UVW_V_OFFSET 0.0000")
        w.line("*UVW_U_TILING 1.0000")
        w.line("*UVW_V_TILING 1.0000")
        w.line("*UVW_ANGLE 0.0000")
        w.line("*UVW_BLUR 1.0000")
        w.line("*UVW_BLUR_OFFSET 0.0000")
        w.line("*UVW_NOUSE_AMT 1.0000")
        w.line("*UVW_NOISE_SIZE 1.0000")
        w.line("*UVW_NOISE_LEVEL 1")
        w.line("*UVW_NOISE_PHASE 0.0000")
        w.line("*BITMAP_FILTER Pyramidal")


def write_material_body(w: AseWriter, m: Material):
    """The inside of a *MATERIAL or *SUBMATERIAL block."""
    w.line('*MATERIAL_NAME "%s"' % m.name)
    w.line('*MATERIAL_CLASS "%s"' % ("Multi/Sub-Object" if m.submaterials else "Standard"))
    w.line("*MATERIAL_AMBIENT " + f4s(m.ambient))
    w.line("*MATERIAL_DIFFUSE " + f4s(m.diffuse))
    w.line("*MATERIAL_SPECULAR " + f4s(m.specular))
    w.line("*MATERIAL_SHINE " + f4(m.shine))
    w.line("*MATERIAL_SHINESTRENGTH " + f4(m.shine_strength))
    w.line("*MATERIAL_TRANSPARENCY " + f4(m.transparency))
    w.line("*MATERIAL_WIRESIZE 1.0000")
    if m.submaterials:
        # As in the corpus's Multi/Sub-Object materials: the count, then the numbered blocks.
        w.line("*NUMSUBMTLS %d" % len(m.submaterials))
        for k, sub in enumerate(m.submaterials):
            with w.block("*SUBMATERIAL %d" % k):
                write_material_body(w, sub)
        return
    w.line("*MATERIAL_SHADING Blinn")
    w.line("*MATERIAL_XP_FALLOFF 0.0000")
    w.line("*MATERIAL_SELFILLUM " + f4(m.self_illum))
    if m.two_sided:
        w.line("*MATERIAL_TWOSIDED")
    w.line("*MATERIAL_FALLOFF In")
    w.line("*MATERIAL_XP_TYPE " + m.xp_type)
    if m.diffuse_map:
        write_map_diffuse(w, m.diffuse_map)
    if m.self_illum_map:  # Max's map channels: 5 self-illumination, 6 opacity
        write_map_diffuse(w, m.self_illum_map, "*MAP_SELFILLUM", 5)
    if m.opacity_map:
        write_map_diffuse(w, m.opacity_map, "*MAP_OPACITY", 6)


def write_material_list(w: AseWriter, materials: Sequence[Material]):
    with w.block("*MATERIAL_LIST"):
        w.line("*MATERIAL_COUNT %d" % len(materials))
        for i, m in enumerate(materials):
            with w.block("*MATERIAL %d" % i):
                write_material_body(w, m)


def write_node_tm(w: AseWriter, obj: Union[GeomObject, HelperObject]):
    """The node's world matrix at the export frame (frame 0)."""
    axis, angle = rotation_to_max_axis_angle(obj.rotation)
    rows = obj.tm_rows()
    with w.block("*NODE_TM"):
        w.line('*NODE_NAME "%s"' % obj.name)
        w.line("*INHERIT_POS 0 0 0")
        w.line("*INHERIT_ROT 0 0 0")
        w.line("*INHERIT_SCL 0 0 0")
        for i in range(3):
            w.line("*TM_ROW%d %s" % (i, f4s(rows[i])))
        w.line("*TM_ROW3 " + f4s(obj.position))
        w.line("*TM_POS " + f4s(obj.position))
        w.line("*TM_ROTAXIS " + f4s(axis))
        w.line("*TM_ROTANGLE " + f4(angle))
        # Only the robot arm's lamp is scaled, along its own axes (no scale axis).
        w.line("*TM_SCALE " + f4s(obj.scale))
        w.line("*TM_SCALEAXIS " + f4s((0, 0, 0)))
        w.line("*TM_SCALEAXISANG 0.0000")


def write_tm_animation(w: AseWriter, name: str, anim: Animation):
    """*TM_ANIMATION with sampled controllers, laid out as AsciiExport 2.00 does.

    Tracks come in the order position, rotation, scale; a track whose
    controller has no keys is left out. Max separates the scale factors from
    the scale axis with a space, not a tab (in every corpus file).
    """
    def keyed(channel):
        block, lines = anim.keyed[channel]
        with w.block(block):
            for text in lines:
                w.line(text)

    with w.block("*TM_ANIMATION"):
        w.line('*NODE_NAME "%s"' % name)
        if "pos" in anim.keyed:
            keyed("pos")
        elif anim.pos:
            with w.block("*CONTROL_POS_TRACK"):
                for tick, p in anim.pos:
                    w.line("*CONTROL_POS_SAMPLE %d\t%s" % (tick, f4s(p)))
        if "rot" in anim.keyed:
            keyed("rot")
        elif anim.rot:
            with w.block("*CONTROL_ROT_TRACK"):
                for tick, axis, angle in anim.rot:
                    w.line("*CONTROL_ROT_SAMPLE %d\t%s\t%s" % (tick, f4s(axis), f4(angle)))
        if "scale" in anim.keyed:
            keyed("scale")
        elif anim.scale:
            with w.block("*CONTROL_SCALE_TRACK"):
                for tick, s in anim.scale:
                    w.line("*CONTROL_SCALE_SAMPLE %d\t%s %s" % (tick, f4s(s), f4s((0, 0, 0, 0))))


def smoothing_mask(groups: Sequence[int]) -> int:
    mask = 0
    for g in groups:
        mask |= 1 << (g - 1)
    return mask


def face_normal(mesh: Mesh, f: Face) -> Vec3:
    va, vb, vc = mesh.vertices[f.a], mesh.vertices[f.b], mesh.vertices[f.c]
    return normalize(cross(sub(vb, va), sub(vc, va)))


def corner_normals(mesh: Mesh, face_normals: Sequence[Vec3]):
    """Vertex normals per face corner, as Max's smoothing groups define them.

    A corner's normal averages the normals of the faces around that vertex
    that share at least one smoothing group with its own face; a face without
    smoothing groups keeps its flat normal.
    """
    faces_of_vertex = [[] for _ in mesh.vertices]
    for i, f in enumerate(mesh.faces):
        for v in (f.a, f.b, f.c):
            faces_of_vertex[v].append(i)
    masks = [smoothing_mask(f.smoothing) for f in mesh.faces]
    result = []
    for i, f in enumerate(mesh.faces):
        corners = []
        for v in (f.a, f.b, f.c):
            if masks[i] == 0:
                corners.append(face_normals[i])
                continue
            total = (0.0, 0.0, 0.0)
            for j in faces_of_vertex[v]:
                if masks[j] & masks[i]:
                    total = add(total, face_normals[j])
            corners.append(normalize(total))
        result.append(corners)
    return result


def write_mesh(w: AseWriter, obj: GeomObject, options: ExportOptions):
    mesh = obj.mesh
    with w.block("*MESH"):
        w.line("*TIMEVALUE 0")
        w.line("*MESH_NUMVERTEX %d" % len(mesh.vertices))
        w.line("*MESH_NUMFACES %d" % len(mesh.faces))
        with w.block("*MESH_VERTEX_LIST"):
            for i, v in enumerate(mesh.vertices):
                w.line("*MESH_VERTEX %4d\t%s" % (i, f4s(obj.to_world(v))))
        with w.block("*MESH_FACE_LIST"):
            for i, f in enumerate(mesh.faces):
                ab, bc, ca = f.edges
                w.line("*MESH_FACE %4d:    A: %4d B: %4d C: %4d AB: %4d BC: %4d CA: %4d"
                       "\t *MESH_SMOOTHING %s \t*MESH_MTLID %d"
                       % (i, f.a, f.b, f.c, ab, bc, ca,
                          ",".join(str(g) for g in f.smoothing), f.mtlid))
        if options.mapping:
            w.line("*MESH_NUMTVERTEX %d" % len(mesh.tverts))
            if mesh.tverts:
                with w.block("*MESH_TVERTLIST"):
                    for i, t in enumerate(mesh.tverts):
                        w.line("*MESH_TVERT %d\t%s" % (i, f4s(t)))
                w.line("*MESH_NUMTVFACES %d" % len(mesh.tfaces))
                with w.block("*MESH_TFACELIST"):
                    for i, (a, b, c) in enumerate(mesh.tfaces):
                        w.line("*MESH_TFACE %d\t%d\t%d\t%d" % (i, a, b, c))
        if options.vertex_colors:
            w.line("*MESH_NUMCVERTEX 0")
        if options.normals:
            # Computed from the object-space vertices: Max writes normals in
            # object space although the vertices above are in world space.
            normals = [face_normal(mesh, f) for f in mesh.faces]
            corners = corner_normals(mesh, normals)
            with w.block("*MESH_NORMALS"):
                for i, f in enumerate(mesh.faces):
                    w.line("*MESH_FACENORMAL %d\t%s" % (i, f4s(normals[i])))
                    w.depth += 1
                    for v, n in zip((f.a, f.b, f.c), corners[i]):
                        w.line("*MESH_VERTEXNORMAL %d\t%s" % (v, f4s(n)))
                    w.depth -= 1


def write_geomobject(w: AseWriter, obj: GeomObject, options: ExportOptions):
    with w.block("*GEOMOBJECT"):
        w.line('*NODE_NAME "%s"' % obj.name)
        if obj.parent is not None:
            w.line('*NODE_PARENT "%s"' % obj.parent)
        write_node_tm(w, obj)
        write_mesh(w, obj, options)
        w.line("*PROP_MOTIONBLUR 0")
        w.line("*PROP_CASTSHADOW 1")
        w.line("*PROP_RECVSHADOW 1")
        if obj.animation is not None:
            write_tm_animation(w, obj.name, obj.animation)
        if obj.visibility is not None:  # as in the corpus's Job_change.ase: after the tracks
            with w.block("*NODE_VISIBILITY_TRACK"):
                with w.block("*CONTROL_FLOAT_BEZIER"):
                    for tick, value, tan_in, tan_out in obj.visibility:
                        w.line("*CONTROL_BEZIER_FLOAT_KEY %d\t%s\t%s\t%s\t15" % (tick, f4(value), f4(tan_in), f4(tan_out)))
        if obj.material_ref is not None:
            w.line("*MATERIAL_REF %d" % obj.material_ref)
        else:
            w.line("*WIREFRAME_COLOR " + f4s(obj.wire_color))


def write_helperobject(w: AseWriter, obj: HelperObject):
    """Layout as in Turret_Deploy.ASE: the box is the world-space bounding box
    of the dummy's cube at the export frame (an axis-aligned box around the
    turned cube, as the corpus's turned biped nubs show)."""
    half = obj.box_size / 2.0
    corners = [obj.to_world((x, y, z)) for x in (-half, half) for y in (-half, half) for z in (-half, half)]
    with w.block("*HELPEROBJECT"):
        w.line('*NODE_NAME "%s"' % obj.name)
        if obj.parent is not None:
            w.line('*NODE_PARENT "%s"' % obj.parent)
        w.line('*HELPER_CLASS "Dummy"')
        write_node_tm(w, obj)
        w.line("*BOUNDINGBOX_MIN " + f4s([min(c[k] for c in corners) for k in range(3)]))
        w.line("*BOUNDINGBOX_MAX " + f4s([max(c[k] for c in corners) for k in range(3)]))
        if obj.animation is not None:
            write_tm_animation(w, obj.name, obj.animation)


def write_ase(file_name: str, materials: Sequence[Material],
              objects: Sequence[Union[GeomObject, HelperObject]], options: ExportOptions):
    """Nodes are written in the order given: parents before their children."""
    w = AseWriter()
    write_header(w)
    write_scene(w, file_name.rsplit(".", 1)[0] + ".max")
    write_material_list(w, materials)
    for obj in objects:
        if isinstance(obj, HelperObject):
            write_helperobject(w, obj)
        else:
            write_geomobject(w, obj, options)
    w.save(file_name)


# ---------------------------------------------------------------------------
# Primitives, built like Max's standard primitives (pivot at the base centre)
# ---------------------------------------------------------------------------

def quad(a, b, c, d, **face_args) -> List[Face]:
    """Two triangles of the quad a-b-c-d (counter-clockwise from outside).

    Both triangles end with the hidden diagonal (CA), which is how Max splits
    the quads of its primitives; a triangle that collapsed because two corners
    were welded (at a pole) is dropped.
    """
    faces = []
    for tri in ((a, b, c), (c, d, a)):
        if len(set(tri)) == 3:
            faces.append(Face(*tri, **face_args))
    return faces


def max_box(width, depth, height, bottom=0.0, mapping=False) -> Mesh:
    """Max's Box: 8 vertices, 12 faces, one smoothing group and material ID per side.

    With mapping it carries Max's 12 texture vertices, each side showing the
    whole image upright seen from outside. Max shares those texture vertices
    between sides: e.g. tvert 4 is used by vertex 0 on the front and by
    vertex 3 on the back, so one UV index belongs to two positions.
    """
    x, y, z0, z1 = width / 2.0, depth / 2.0, bottom, bottom + height
    mesh = Mesh(vertices=[(-x, -y, z0), (x, -y, z0), (-x, y, z0), (x, y, z0),
                          (-x, -y, z1), (x, -y, z1), (-x, y, z1), (x, y, z1)])
    sides = [  # quad (counter-clockwise from outside), smoothing group, material ID
        ((0, 2, 3, 1), 2, 1),  # bottom
        ((4, 5, 7, 6), 3, 0),  # top
        ((0, 1, 5, 4), 4, 4),  # front (-Y)
        ((1, 3, 7, 5), 5, 3),  # right (+X)
        ((3, 2, 6, 7), 6, 5),  # back (+Y)
        ((2, 0, 4, 6), 7, 2),  # left (-X)
    ]
    for corners, group, mtlid in sides:
        mesh.faces += quad(*corners, smoothing=(group,), mtlid=mtlid)
    if mapping:
        mesh.tverts = [(u, v, 0.0) for _ in range(3) for v in (0.0, 1.0) for u in (0.0, 1.0)]
        side_tverts = [(9, 11, 10, 8), (8, 9, 11, 10), (4, 5, 7, 6),
                       (0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 3, 2)]
        for a, b, c, d in side_tverts:
            mesh.tfaces += [(a, b, c), (c, d, a)]
    return mesh


def cylinder(radius, height, sides, bottom=0.0) -> Mesh:
    """Max's Cylinder (1 height and 1 cap segment): caps flat, sides smooth."""
    def ring(z):
        return [(radius * math.cos(2 * math.pi * i / sides),
                 radius * math.sin(2 * math.pi * i / sides), z) for i in range(sides)]

    top = bottom + height
    mesh = Mesh(vertices=[(0.0, 0.0, bottom)] + ring(bottom) + ring(top) + [(0.0, 0.0, top)])
    centre_bottom, centre_top = 0, 2 * sides + 1
    for i in range(sides):
        b0, b1 = 1 + i, 1 + (i + 1) % sides
        t0, t1 = b0 + sides, b1 + sides
        # Fan edges from the cap centre are hidden: the cap reads as one polygon.
        mesh.faces.append(Face(centre_bottom, b1, b0, edges=(0, 1, 0), smoothing=(2,), mtlid=1))
        mesh.faces += quad(b0, b1, t1, t0, smoothing=(1,), mtlid=2)
        mesh.faces.append(Face(centre_top, t0, t1, edges=(0, 1, 0), smoothing=(2,), mtlid=0))
    return mesh


def sphere(radius, segments) -> Mesh:
    """Max's Sphere: a pole vertex on top, rings of latitude, a pole below."""
    rings = segments // 2 - 1
    mesh = Mesh(vertices=[(0.0, 0.0, radius)])
    for k in range(1, rings + 1):
        phi = math.pi * k / (rings + 1)
        for i in range(segments):
            theta = 2 * math.pi * i / segments
            mesh.vertices.append((radius * math.sin(phi) * math.cos(theta),
                                  radius * math.sin(phi) * math.sin(theta),
                                  radius * math.cos(phi)))
    mesh.vertices.append((0.0, 0.0, -radius))
    south = len(mesh.vertices) - 1

    def at(k, i):
        return 1 + (k - 1) * segments + i % segments

    for i in range(segments):
        mesh.faces.append(Face(0, at(1, i), at(1, i + 1), edges=(1, 1, 1)))
        for k in range(1, rings):
            mesh.faces += quad(at(k, i), at(k + 1, i), at(k + 1, i + 1), at(k, i + 1))
        mesh.faces.append(Face(south, at(rings, i + 1), at(rings, i), edges=(1, 1, 1)))
    return mesh


def torus(major_radius, minor_radius, segments, sides) -> Mesh:
    """Max's Torus: the ring lies in the local XY plane around the local Z axis."""
    mesh = Mesh()
    for i in range(segments):
        theta = 2 * math.pi * i / segments
        for j in range(sides):
            phi = 2 * math.pi * j / sides
            r = major_radius + minor_radius * math.cos(phi)
            mesh.vertices.append((r * math.cos(theta), r * math.sin(theta),
                                  minor_radius * math.sin(phi)))

    def at(i, j):
        return (i % segments) * sides + j % sides

    for i in range(segments):
        for j in range(sides):
            # Around the ring, then around the tube: that order points outward.
            mesh.faces += quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1))
    return mesh


# ---------------------------------------------------------------------------
# The Utah teapot: Martin Newell's 32 bicubic Bezier patches (public domain),
# with the 4 bottom patches Frank Crow added. Units are the original ones
# (the pot is 3.15 tall); Z is up and the spout points to +X.
# ---------------------------------------------------------------------------

TEAPOT_POINTS = [  # 306 control points; the patches below count them from 1
    (1.4, 0.0, 2.4), (1.4, -0.784, 2.4), (0.784, -1.4, 2.4), (0.0, -1.4, 2.4),
    (1.3375, 0.0, 2.53125), (1.3375, -0.749, 2.53125), (0.749, -1.3375, 2.53125), (0.0, -1.3375, 2.53125),
    (1.4375, 0.0, 2.53125), (1.4375, -0.805, 2.53125), (0.805, -1.4375, 2.53125), (0.0, -1.4375, 2.53125),
    (1.5, 0.0, 2.4), (1.5, -0.84, 2.4), (0.84, -1.5, 2.4), (0.0, -1.5, 2.4),
    (-0.784, -1.4, 2.4), (-1.4, -0.784, 2.4), (-1.4, 0.0, 2.4),
    (-0.749, -1.3375, 2.53125), (-1.3375, -0.749, 2.53125), (-1.3375, 0.0, 2.53125),
    (-0.805, -1.4375, 2.53125), (-1.4375, -0.805, 2.53125), (-1.4375, 0.0, 2.53125),
    (-0.84, -1.5, 2.4), (-1.5, -0.84, 2.4), (-1.5, 0.0, 2.4),
    (-1.4, 0.784, 2.4), (-0.784, 1.4, 2.4), (0.0, 1.4, 2.4),
    (-1.3375, 0.749, 2.53125), (-0.749, 1.3375, 2.53125), (0.0, 1.3375, 2.53125),
    (-1.4375, 0.805, 2.53125), (-0.805, 1.4375, 2.53125), (0.0, 1.4375, 2.53125),
    (-1.5, 0.84, 2.4), (-0.84, 1.5, 2.4), (0.0, 1.5, 2.4),
    (0.784, 1.4, 2.4), (1.4, 0.784, 2.4),
    (0.749, 1.3375, 2.53125), (1.3375, 0.749, 2.53125),
    (0.805, 1.4375, 2.53125), (1.4375, 0.805, 2.53125),
    (0.84, 1.5, 2.4), (1.5, 0.84, 2.4),
    (1.75, 0.0, 1.875), (1.75, -0.98, 1.875), (0.98, -1.75, 1.875), (0.0, -1.75, 1.875),
    (2.0, 0.0, 1.35), (2.0, -1.12, 1.35), (1.12, -2.0, 1.35), (0.0, -2.0, 1.35),
    (2.0, 0.0, 0.9), (2.0, -1.12, 0.9), (1.12, -2.0, 0.9), (0.0, -2.0, 0.9),
    (-0.98, -1.75, 1.875), (-1.75, -0.98, 1.875), (-1.75, 0.0, 1.875),
    (-1.12, -2.0, 1.35), (-2.0, -1.12, 1.35), (-2.0, 0.0, 1.35),
    (-1.12, -2.0, 0.9), (-2.0, -1.12, 0.9), (-2.0, 0.0, 0.9),
    (-1.75, 0.98, 1.875), (-0.98, 1.75, 1.875), (0.0, 1.75, 1.875),
    (-2.0, 1.12, 1.35), (-1.12, 2.0, 1.35), (0.0, 2.0, 1.35),
    (-2.0, 1.12, 0.9), (-1.12, 2.0, 0.9), (0.0, 2.0, 0.9),
    (0.98, 1.75, 1.875), (1.75, 0.98, 1.875),
    (1.12, 2.0, 1.35), (2.0, 1.12, 1.35),
    (1.12, 2.0, 0.9), (2.0, 1.12, 0.9),
    (2.0, 0.0, 0.45), (2.0, -1.12, 0.45), (1.12, -2.0, 0.45), (0.0, -2.0, 0.45),
    (1.5, 0.0, 0.225), (1.5, -0.84, 0.225), (0.84, -1.5, 0.225), (0.0, -1.5, 0.225),
    (1.5, 0.0, 0.15), (1.5, -0.84, 0.15), (0.84, -1.5, 0.15), (0.0, -1.5, 0.15),
    (-1.12, -2.0, 0.45), (-2.0, -1.12, 0.45), (-2.0, 0.0, 0.45),
    (-0.84, -1.5, 0.225), (-1.5, -0.84, 0.225), (-1.5, 0.0, 0.225),
    (-0.84, -1.5, 0.15), (-1.5, -0.84, 0.15), (-1.5, 0.0, 0.15),
    (-2.0, 1.12, 0.45), (-1.12, 2.0, 0.45), (0.0, 2.0, 0.45),
    (-1.5, 0.84, 0.225), (-0.84, 1.5, 0.225), (0.0, 1.5, 0.225),
    (-1.5, 0.84, 0.15), (-0.84, 1.5, 0.15), (0.0, 1.5, 0.15),
    (1.12, 2.0, 0.45), (2.0, 1.12, 0.45),
    (0.84, 1.5, 0.225), (1.5, 0.84, 0.225),
    (0.84, 1.5, 0.15), (1.5, 0.84, 0.15),
    # 121: handle
    (-1.6, 0.0, 2.025), (-1.6, -0.3, 2.025), (-1.5, -0.3, 2.25), (-1.5, 0.0, 2.25),
    (-2.3, 0.0, 2.025), (-2.3, -0.3, 2.025), (-2.5, -0.3, 2.25), (-2.5, 0.0, 2.25),
    (-2.7, 0.0, 2.025), (-2.7, -0.3, 2.025), (-3.0, -0.3, 2.25), (-3.0, 0.0, 2.25),
    (-2.7, 0.0, 1.8), (-2.7, -0.3, 1.8), (-3.0, -0.3, 1.8), (-3.0, 0.0, 1.8),
    (-1.5, 0.3, 2.25), (-1.6, 0.3, 2.025), (-2.5, 0.3, 2.25), (-2.3, 0.3, 2.025),
    (-3.0, 0.3, 2.25), (-2.7, 0.3, 2.025), (-3.0, 0.3, 1.8), (-2.7, 0.3, 1.8),
    (-2.7, 0.0, 1.575), (-2.7, -0.3, 1.575), (-3.0, -0.3, 1.35), (-3.0, 0.0, 1.35),
    (-2.5, 0.0, 1.125), (-2.5, -0.3, 1.125), (-2.65, -0.3, 0.9375), (-2.65, 0.0, 0.9375),
    (-2.0, -0.3, 0.9), (-1.9, -0.3, 0.6), (-1.9, 0.0, 0.6),
    (-3.0, 0.3, 1.35), (-2.7, 0.3, 1.575), (-2.65, 0.3, 0.9375), (-2.5, 0.3, 1.125),
    (-1.9, 0.3, 0.6), (-2.0, 0.3, 0.9),
    # 162: spout
    (1.7, 0.0, 1.425), (1.7, -0.66, 1.425), (1.7, -0.66, 0.6), (1.7, 0.0, 0.6),
    (2.6, 0.0, 1.425), (2.6, -0.66, 1.425), (3.1, -0.66, 0.825), (3.1, 0.0, 0.825),
    (2.3, 0.0, 2.1), (2.3, -0.25, 2.1), (2.4, -0.25, 2.025), (2.4, 0.0, 2.025),
    (2.7, 0.0, 2.4), (2.7, -0.25, 2.4), (3.3, -0.25, 2.4), (3.3, 0.0, 2.4),
    (1.7, 0.66, 0.6), (1.7, 0.66, 1.425), (3.1, 0.66, 0.825), (2.6, 0.66, 1.425),
    (2.4, 0.25, 2.025), (2.3, 0.25, 2.1), (3.3, 0.25, 2.4), (2.7, 0.25, 2.4),
    (2.8, 0.0, 2.475), (2.8, -0.25, 2.475), (3.525, -0.25, 2.49375), (3.525, 0.0, 2.49375),
    (2.9, 0.0, 2.475), (2.9, -0.15, 2.475), (3.45, -0.15, 2.5125), (3.45, 0.0, 2.5125),
    (2.8, 0.0, 2.4), (2.8, -0.15, 2.4), (3.2, -0.15, 2.4), (3.2, 0.0, 2.4),
    (3.525, 0.25, 2.49375), (2.8, 0.25, 2.475), (3.45, 0.15, 2.5125), (2.9, 0.15, 2.475),
    (3.2, 0.15, 2.4), (2.8, 0.15, 2.4),
    # 204: lid (205, 206, 216 and 223 are in the original data but unused)
    (0.0, 0.0, 3.15), (0.0, -0.002, 3.15), (0.002, 0.0, 3.15),
    (0.8, 0.0, 3.15), (0.8, -0.45, 3.15), (0.45, -0.8, 3.15), (0.0, -0.8, 3.15),
    (0.0, 0.0, 2.85),
    (0.2, 0.0, 2.7), (0.2, -0.112, 2.7), (0.112, -0.2, 2.7), (0.0, -0.2, 2.7),
    (-0.002, 0.0, 3.15), (-0.45, -0.8, 3.15), (-0.8, -0.45, 3.15), (-0.8, 0.0, 3.15),
    (-0.112, -0.2, 2.7), (-0.2, -0.112, 2.7), (-0.2, 0.0, 2.7),
    (0.0, 0.002, 3.15), (-0.8, 0.45, 3.15), (-0.45, 0.8, 3.15), (0.0, 0.8, 3.15),
    (-0.2, 0.112, 2.7), (-0.112, 0.2, 2.7), (0.0, 0.2, 2.7),
    (0.45, 0.8, 3.15), (0.8, 0.45, 3.15), (0.112, 0.2, 2.7), (0.2, 0.112, 2.7),
    (0.4, 0.0, 2.55), (0.4, -0.224, 2.55), (0.224, -0.4, 2.55), (0.0, -0.4, 2.55),
    (1.3, 0.0, 2.55), (1.3, -0.728, 2.55), (0.728, -1.3, 2.55), (0.0, -1.3, 2.55),
    (1.3, 0.0, 2.4), (1.3, -0.728, 2.4), (0.728, -1.3, 2.4), (0.0, -1.3, 2.4),
    (-0.224, -0.4, 2.55), (-0.4, -0.224, 2.55), (-0.4, 0.0, 2.55),
    (-0.728, -1.3, 2.55), (-1.3, -0.728, 2.55), (-1.3, 0.0, 2.55),
    (-0.728, -1.3, 2.4), (-1.3, -0.728, 2.4), (-1.3, 0.0, 2.4),
    (-0.4, 0.224, 2.55), (-0.224, 0.4, 2.55), (0.0, 0.4, 2.55),
    (-1.3, 0.728, 2.55), (-0.728, 1.3, 2.55), (0.0, 1.3, 2.55),
    (-1.3, 0.728, 2.4), (-0.728, 1.3, 2.4), (0.0, 1.3, 2.4),
    (0.224, 0.4, 2.55), (0.4, 0.224, 2.55),
    (0.728, 1.3, 2.55), (1.3, 0.728, 2.55),
    (0.728, 1.3, 2.4), (1.3, 0.728, 2.4),
    # 270: bottom
    (0.0, 0.0, 0.0),
    (1.5, 0.0, 0.15), (1.5, 0.84, 0.15), (0.84, 1.5, 0.15), (0.0, 1.5, 0.15),
    (1.5, 0.0, 0.075), (1.5, 0.84, 0.075), (0.84, 1.5, 0.075), (0.0, 1.5, 0.075),
    (1.425, 0.0, 0.0), (1.425, 0.798, 0.0), (0.798, 1.425, 0.0), (0.0, 1.425, 0.0),
    (-0.84, 1.5, 0.15), (-1.5, 0.84, 0.15), (-1.5, 0.0, 0.15),
    (-0.84, 1.5, 0.075), (-1.5, 0.84, 0.075), (-1.5, 0.0, 0.075),
    (-0.798, 1.425, 0.0), (-1.425, 0.798, 0.0), (-1.425, 0.0, 0.0),
    (-1.5, -0.84, 0.15), (-0.84, -1.5, 0.15), (0.0, -1.5, 0.15),
    (-1.5, -0.84, 0.075), (-0.84, -1.5, 0.075), (0.0, -1.5, 0.075),
    (-1.425, -0.798, 0.0), (-0.798, -1.425, 0.0), (0.0, -1.425, 0.0),
    (0.84, -1.5, 0.15), (1.5, -0.84, 0.15),
    (0.84, -1.5, 0.075), (1.5, -0.84, 0.075),
    (0.798, -1.425, 0.0), (1.425, -0.798, 0.0),
]

# Each patch: 4 rows of 4 control points. Along a row the surface runs around
# the pot (or around the handle/spout tube); from row to row it runs along the
# profile. With that order, d/d(row) x d/d(column) points out of the pot.
TEAPOT_PATCHES = {
    "rim": [
        (1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16),
        (4, 17, 18, 19, 8, 20, 21, 22, 12, 23, 24, 25, 16, 26, 27, 28),
        (19, 29, 30, 31, 22, 32, 33, 34, 25, 35, 36, 37, 28, 38, 39, 40),
        (31, 41, 42, 1, 34, 43, 44, 5, 37, 45, 46, 9, 40, 47, 48, 13),
    ],
    "upper body": [
        (13, 14, 15, 16, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60),
        (16, 26, 27, 28, 52, 61, 62, 63, 56, 64, 65, 66, 60, 67, 68, 69),
        (28, 38, 39, 40, 63, 70, 71, 72, 66, 73, 74, 75, 69, 76, 77, 78),
        (40, 47, 48, 13, 72, 79, 80, 49, 75, 81, 82, 53, 78, 83, 84, 57),
    ],
    "lower body": [
        (57, 58, 59, 60, 85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96),
        (60, 67, 68, 69, 88, 97, 98, 99, 92, 100, 101, 102, 96, 103, 104, 105),
        (69, 76, 77, 78, 99, 106, 107, 108, 102, 109, 110, 111, 105, 112, 113, 114),
        (78, 83, 84, 57, 108, 115, 116, 85, 111, 117, 118, 89, 114, 119, 120, 93),
    ],
    "handle": [
        (121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136),
        (124, 137, 138, 121, 128, 139, 140, 125, 132, 141, 142, 129, 136, 143, 144, 133),
        # The handle ends on point 69 of the body, a quirk of the original data.
        (133, 134, 135, 136, 145, 146, 147, 148, 149, 150, 151, 152, 69, 153, 154, 155),
        (136, 143, 144, 133, 148, 156, 157, 145, 152, 158, 159, 149, 155, 160, 161, 69),
    ],
    "spout": [
        (162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177),
        (165, 178, 179, 162, 169, 180, 181, 166, 173, 182, 183, 170, 177, 184, 185, 174),
        (174, 175, 176, 177, 186, 187, 188, 189, 190, 191, 192, 193, 194, 195, 196, 197),
        (177, 184, 185, 174, 189, 198, 199, 186, 193, 200, 201, 190, 197, 202, 203, 194),
    ],
    "lid knob": [  # the first row is one point: the knob's pole
        (204, 204, 204, 204, 207, 208, 209, 210, 211, 211, 211, 211, 212, 213, 214, 215),
        (204, 204, 204, 204, 210, 217, 218, 219, 211, 211, 211, 211, 215, 220, 221, 222),
        (204, 204, 204, 204, 219, 224, 225, 226, 211, 211, 211, 211, 222, 227, 228, 229),
        (204, 204, 204, 204, 226, 230, 231, 207, 211, 211, 211, 211, 229, 232, 233, 212),
    ],
    "lid": [
        (212, 213, 214, 215, 234, 235, 236, 237, 238, 239, 240, 241, 242, 243, 244, 245),
        (215, 220, 221, 222, 237, 246, 247, 248, 241, 249, 250, 251, 245, 252, 253, 254),
        (222, 227, 228, 229, 248, 255, 256, 257, 251, 258, 259, 260, 254, 261, 262, 263),
        (229, 232, 233, 212, 257, 264, 265, 234, 260, 266, 267, 238, 263, 268, 269, 242),
    ],
    "bottom": [  # the first row is one point: the centre of the base
        (270, 270, 270, 270, 279, 280, 281, 282, 275, 276, 277, 278, 271, 272, 273, 274),
        (270, 270, 270, 270, 282, 289, 290, 291, 278, 286, 287, 288, 274, 283, 284, 285),
        (270, 270, 270, 270, 291, 298, 299, 300, 288, 295, 296, 297, 285, 292, 293, 294),
        (270, 270, 270, 270, 300, 305, 306, 279, 297, 303, 304, 275, 294, 301, 302, 271),
    ],
}

# Parts whose seams are welded into one surface; the lid, the handle and the
# spout are separate elements (they only touch or pierce the body), as in Max.
TEAPOT_ELEMENTS = [["rim", "upper body", "lower body", "bottom"],
                   ["lid knob", "lid"], ["handle"], ["spout"]]


def teapot_patch(index_row) -> List[List[Vec3]]:
    points = [TEAPOT_POINTS[i - 1] for i in index_row]
    return [points[4 * r:4 * r + 4] for r in range(4)]


def check_teapot_data():
    """Catch typing errors in the hand-typed data before anything is written.

    The pot, lid and bottom are surfaces of revolution: each of their patches
    is its neighbour turned by a quarter turn. The handle and the spout are
    symmetric about the XZ plane: the second patch of each pair is the first
    one mirrored in Y, read backwards along the rows.
    """
    assert len(TEAPOT_POINTS) == 306, len(TEAPOT_POINTS)
    assert sum(len(p) for p in TEAPOT_PATCHES.values()) == 32

    def same(p, q):
        return all(abs(p[k] - q[k]) < 1e-9 for k in range(3))

    for part, patches in TEAPOT_PATCHES.items():
        grids = [teapot_patch(p) for p in patches]
        if part in ("handle", "spout"):
            for first, second in ((0, 1), (2, 3)):
                for r in range(4):
                    for c in range(4):
                        x, y, z = grids[first][r][3 - c]
                        assert same(grids[second][r][c], (x, -y, z)), (part, second, r, c)
        else:
            # Rim, body and lid run from +X towards -Y, the bottom towards +Y.
            def turn(p):
                return (p[1], -p[0], p[2]) if part != "bottom" else (-p[1], p[0], p[2])
            for k in range(4):
                for r in range(4):
                    for c in range(4):
                        assert same(grids[(k + 1) % 4][r][c], turn(grids[k][r][c])), (part, k, r, c)


def bernstein(t):
    s = 1.0 - t
    return (s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t)


def bezier_point(grid, u, v) -> Vec3:
    """u runs along a row (column index), v from row to row."""
    bu, bv = bernstein(u), bernstein(v)
    p = (0.0, 0.0, 0.0)
    for r in range(4):
        for c in range(4):
            p = add(p, scale(grid[r][c], bv[r] * bu[c]))
    return p


def weld(mesh: Mesh, index_of: dict, p: Vec3) -> int:
    """Index of the vertex at p, added to the mesh unless one prints the same."""
    key = f4s(p)
    if key not in index_of:
        index_of[key] = len(mesh.vertices)
        mesh.vertices.append(p)
    return index_of[key]


def teapot_mesh(size: float, steps: int) -> Mesh:
    """Tessellate each patch into steps x steps quads.

    Within an element, points that print the same (4 decimals) become one
    vertex: this closes the seams between patches and merges the rows that
    collapse into the poles of the lid and the base, where `quad` then drops
    the degenerate triangles.
    """
    mesh = Mesh()
    for element in TEAPOT_ELEMENTS:
        index_of = {}  # welding happens within an element only
        for part in element:
            for patch in TEAPOT_PATCHES[part]:
                grid = teapot_patch(patch)
                ids = [[weld(mesh, index_of, scale(bezier_point(grid, c / steps, r / steps), size))
                        for c in range(steps + 1)] for r in range(steps + 1)]
                for r in range(steps):
                    for c in range(steps):
                        # Along the row first, then to the next row: outward.
                        mesh.faces += quad(ids[r][c], ids[r][c + 1], ids[r + 1][c + 1], ids[r + 1][c])
    return mesh


# ---------------------------------------------------------------------------
# The orientation texture: a 24-bit BMP written by hand
# ---------------------------------------------------------------------------

FONT_5X7 = {  # just the letters and digits the textures need
    "0": [".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."],
    "1": ["..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."],
    "2": [".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"],
    "B": ["####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."],
    "L": ["#....", "#....", "#....", "#....", "#....", "#....", "#####"],
    "R": ["####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"],
    "T": ["#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."],
}

WHITE, BLACK = (255, 255, 255), (0, 0, 0)


class Image:
    """RGB pixels, row 0 at the top (the way one looks at the picture)."""

    def __init__(self, width, height, color=BLACK):
        self.width, self.height = width, height
        self.rows = [[color] * width for _ in range(height)]

    def fill_rect(self, x0, y0, x1, y1, color):
        for y in range(max(0, y0), min(self.height, y1)):
            for x in range(max(0, x0), min(self.width, x1)):
                self.rows[y][x] = color

    def draw_text(self, text, cx, cy, pixel, color, outline):
        """Centred at (cx, cy); each font cell is pixel x pixel, with a black rim."""
        width = (6 * len(text) - 1) * pixel
        left, top = cx - width // 2, cy - 7 * pixel // 2
        for margin, ink in ((outline, BLACK), (0, color)):
            for k, ch in enumerate(text):
                for row, bits in enumerate(FONT_5X7[ch]):
                    for col, bit in enumerate(bits):
                        if bit == "#":
                            x = left + (6 * k + col) * pixel
                            y = top + row * pixel
                            self.fill_rect(x - margin, y - margin,
                                           x + pixel + margin, y + pixel + margin, ink)

    def draw_up_arrow(self, cx, top, height, color, outline):
        """A triangular head over a shaft, with a black rim `outline` pixels wide."""
        head = height * 2 // 5  # the head is the upper 40 %
        for grow, ink in ((outline, BLACK), (0, color)):
            half_shaft = height // 12 + grow
            self.fill_rect(cx - half_shaft, top + head - grow, cx + half_shaft + 1, top + height + grow, ink)
            for y in range(top - 2 * grow, top + head + grow):
                half = (y - top + 2 * grow) * 2 // 3  # 2 pixels wider every 3 rows
                self.fill_rect(cx - half, y, cx + half + 1, y + 1, ink)

    def save_bmp(self, file_name):
        """Uncompressed 24-bit BMP: BGR pixels, rows stored bottom row first."""
        row_size = (3 * self.width + 3) // 4 * 4
        pixel_bytes = bytearray()
        for row in reversed(self.rows):
            line = bytearray()
            for r, g, b in row:
                line += bytes((b, g, r))
            pixel_bytes += line + bytes(row_size - len(line))
        header_size = 14 + 40
        file_header = struct.pack("<2sIHHI", b"BM", header_size + len(pixel_bytes), 0, 0, header_size)
        info_header = struct.pack("<IiiHHIIiiII", 40, self.width, self.height, 1, 24, 0,
                                  len(pixel_bytes), 2835, 2835, 0, 0)
        with open(os.path.join(OUT_DIR, file_name), "wb") as out:
            out.write(file_header + info_header + pixel_bytes)


def make_orientation_image(file_name):
    """Four coloured quadrants named by their corner, and an arrow pointing up.

    A mirrored mapping shows the letters backwards and the colours swapped;
    an upside-down one shows the arrow pointing down.
    """
    size, half = 256, 128
    image = Image(size, size)
    quadrants = [("TL", 0, 0, (200, 30, 30)), ("TR", half, 0, (30, 160, 40)),
                 ("BL", 0, half, (30, 60, 200)), ("BR", half, half, (230, 200, 20))]
    for label, x, y, color in quadrants:
        image.fill_rect(x, y, x + half, y + half, color)
        image.draw_text(label, x + half // 2, y + half // 2, pixel=6, color=WHITE, outline=2)
    image.draw_up_arrow(half, top=92, height=72, color=WHITE, outline=2)
    image.save_bmp(file_name)


# ---------------------------------------------------------------------------
# Animated hierarchies: an animator's rig, evaluated and sampled like Max
# ---------------------------------------------------------------------------
#
# What the exporter writes, and what a reader must therefore do (checked on
# the corpus: see docs/exporter.md):
#
#   * local(t) = T(pos(t)) * R(t) * S(t) and world(t) = parentWorld(t) * local(t)
#     (column vectors; in the row form used here: S, then R, then T, then the
#     parent's world matrix).
#   * *NODE_TM and *MESH_VERTEX are the world matrix and world positions at
#     frame 0, the export frame.
#   * Samples every SAMPLE_STEP frames; a sample equal to the previous one is
#     left out, so a gap longer than the step means the value was held. The
#     first position and scale samples are always written; the rotation track
#     starts from identity and drops its tick-0 sample too when the node's
#     rotation at frame 0 is the identity.
#   * *CONTROL_ROT_SAMPLE is the rotation since the previous sample, in Max's
#     left-handed form: axis a, angle w means glm::angleAxis(-w, a), and
#     R_k = delta_k * R_(k-1) (column vectors).

TICKS_PER_FRAME = 160   # as write_scene writes it
LAST_FRAME = 100
SAMPLE_STEP = 5         # frames between samples (800 ticks), as MotionCaptureROM.ase


def transpose(m: Mat3) -> Mat3:
    return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))


def smoothstep(u):
    return u * u * (3.0 - 2.0 * u)


def keyed(keys):
    """A value keyed at frames, eased in and out between the keys.

    keys: [(frame, value), ...] with a float or a tuple as value. Two equal
    neighbouring keys hold the value between them.
    """
    def lerp(a, b, s):
        if isinstance(a, tuple):
            return tuple(x + (y - x) * s for x, y in zip(a, b))
        return a + (b - a) * s

    def at(frame):
        if frame <= keys[0][0]:
            return keys[0][1]
        for (f0, v0), (f1, v1) in zip(keys, keys[1:]):
            if frame < f1:
                return v0 if v0 == v1 else lerp(v0, v1, smoothstep((frame - f0) / (f1 - f0)))
            if frame == f1:
                return v1
        return keys[-1][1]

    return at


def constant(value):
    return lambda frame: value


@dataclass
class RigNode:
    """A node of an animated hierarchy, described the way an animator keys it.

    position, rotation and scale give the local transform at a frame, relative
    to the parent (rotation as rows, like *TM_ROW0..2). `animated` names the
    controllers that carry keys ("pos", "rot", "scale"): Max writes a track
    for those only. A node without mesh is a Dummy helper.
    """
    name: str
    parent: Optional[str]
    position: Callable[[float], Vec3]
    rotation: Callable[[float], Mat3] = constant(IDENTITY)
    scale: Callable[[float], Vec3] = constant((1.0, 1.0, 1.0))
    animated: Tuple[str, ...] = ()
    mesh: Optional[Mesh] = None
    material_ref: Optional[int] = None
    dummy_size: float = 10.0


def rig_world(nodes: Sequence[RigNode], frame: float) -> Dict[str, Tuple[Mat3, Mat3, Vec3]]:
    """name -> (world rotation, world rows with scale, world position) at a frame."""
    world = {}
    for node in nodes:
        rot, pos, s = node.rotation(frame), node.position(frame), node.scale(frame)
        rows = tuple(scale(rot[i], s[i]) for i in range(3))
        if node.parent is None:
            world[node.name] = (rot, rows, pos)
            continue
        parent_rot, parent_rows, parent_pos = world[node.parent]
        # A scaled parent would shear its children; our rigs scale leaves only.
        assert parent_rows == parent_rot, "scale only nodes without children"
        world[node.name] = (mat_mul(rot, parent_rot), mat_mul(rows, parent_rows),
                            add(parent_pos, vec_mat(pos, parent_rows)))
    return world


def sample_frames():
    return range(0, LAST_FRAME + 1, SAMPLE_STEP)


def sample_values(value_at) -> List[Tuple[int, Vec3]]:
    """Position or scale samples: the first always, then each one that changed."""
    samples, last_text = [], None
    for frame in sample_frames():
        v = value_at(frame)
        if f4s(v) != last_text:
            samples.append((frame * TICKS_PER_FRAME, v))
            last_text = f4s(v)
    return samples


def sample_rotation(rotation_at) -> List[Tuple[int, Vec3, float]]:
    """Rotation samples: each the rotation since the previous sample.

    In rows, R_k = R_(k-1) . delta_k ("previous, then delta"; in GLM's column
    form R_k = delta_k * R_(k-1)). The delta is written the way *TM_ROTAXIS /
    *TM_ROTANGLE state a rotation: axis negated, angle in [0, pi].

    A held rotation gives no sample, nor does an identity at frame 0. A track
    that starts from the identity later, though, starts with a sample of no
    turn (angle 0, about the axis of the turn to come, as Max writes a turn
    too small for 4 decimals) at the last frame before the motion: from
    there a reader that interpolates moves the node, where without it the
    node would hold its static pose up to the first turned sample and then
    jump to it.

    The delta is taken from the rotation a reader accumulates out of the
    printed samples, so 4-decimal rounding does not add up over the animation
    (a turn that comes back ends where it started).
    """
    samples = []
    accumulated = IDENTITY  # what a reader has after the samples written so far
    previous = IDENTITY     # the true rotation at the previous sample
    last_frame = None       # the previous sample frame looked at
    for frame in sample_frames():
        r = rotation_at(frame)
        if max(abs(r[i][j] - previous[i][j]) for i in range(3) for j in range(3)) < 1e-9:
            last_frame = frame
            continue  # unchanged: Max leaves the sample out
        start = last_frame if not samples and last_frame is not None and last_frame > 0 else None
        last_frame = frame
        previous = r
        axis, angle = rotation_to_max_axis_angle(mat_mul(transpose(accumulated), r))
        if f4(angle) == "0.0000":
            continue
        axis = tuple(float(f4(x)) for x in axis)
        angle = float(f4(angle))
        if start is not None:
            # The first turn of a track that held the identity since frame 0:
            # a sample of no turn where the motion starts (the static pose).
            samples.append((start * TICKS_PER_FRAME, axis, 0.0))
        samples.append((frame * TICKS_PER_FRAME, axis, angle))
        accumulated = mat_mul(accumulated, rotation(axis, -math.degrees(angle)))
    return samples


def export_rig(nodes: Sequence[RigNode]) -> List[Union[GeomObject, HelperObject]]:
    """Max's export of a rig: world matrices at frame 0 and the sampled tracks."""
    world = rig_world(nodes, 0)
    objects = []
    for node in nodes:
        animation = None
        if node.animated:
            animation = Animation(
                pos=sample_values(node.position) if "pos" in node.animated else [],
                rot=sample_rotation(node.rotation) if "rot" in node.animated else [],
                scale=sample_values(node.scale) if "scale" in node.animated else [])
        rot, _, pos = world[node.name]
        common = dict(rotation=rot, position=pos, parent=node.parent,
                      scale=node.scale(0), animation=animation)
        if node.mesh is None:
            objects.append(HelperObject(node.name, box_size=node.dummy_size, **common))
        else:
            objects.append(GeomObject(node.name, node.mesh, material_ref=node.material_ref, **common))
    return objects


# ---------------------------------------------------------------------------
# The models
# ---------------------------------------------------------------------------

def default_material(name, diffuse, **extra) -> Material:
    """A Standard material whose ambient is a darker copy of the diffuse colour."""
    return Material(name, ambient=scale(diffuse, 0.6), diffuse=diffuse, **extra)


def make_pyramid():
    """The first model of the series: a square pyramid, hand-checked numbers."""
    mesh = Mesh(vertices=[(0, 0, 60), (-40, -40, 0), (40, -40, 0),
                          (40, 40, 0), (-40, 40, 0), (0, 0, 0)])
    # Each side has its own smoothing group (flat); the base is 4 triangles
    # around a centre vertex, all in group 1.
    for i, (a, b, c) in enumerate([(1, 2, 0), (2, 3, 0), (3, 4, 0), (4, 1, 0)]):
        mesh.faces.append(Face(a, b, c, edges=(1, 1, 1), smoothing=(2 + i,)))
    for a, b, c in [(5, 2, 1), (5, 3, 2), (5, 4, 3), (5, 1, 4)]:
        mesh.faces.append(Face(a, b, c, edges=(1, 1, 1), smoothing=(1,)))
    material = Material("Pyramid", ambient=(0.5882, 0.4706, 0.2353), diffuse=(0.8941, 0.7216, 0.3608))
    write_ase("asa00_pyramid.ASE", [material],
              [GeomObject("Pyramid01", mesh, material_ref=0)],
              ExportOptions(vertex_colors=True, normals=True))


def make_teapot():
    """The Utah teapot, 12 Max units to one teapot unit: about 77 wide, 38 tall."""
    check_teapot_data()
    material = default_material("Teapot", (0.7529, 0.3412, 0.1882), shine=0.25, shine_strength=0.6)
    write_ase("asa00_teapot.ASE", [material],
              [GeomObject("Teapot01", teapot_mesh(size=12.0, steps=8), material_ref=0)],
              ExportOptions(vertex_colors=True, normals=True))
    # The same teapot exported without "Mesh Normals": only the smoothing groups say where it
    # is smooth (asa34, section 3.4, computes its normals from them).
    write_ase("asa00_teapot_groups.ASE", [material],
              [GeomObject("Teapot01", teapot_mesh(size=12.0, steps=8), material_ref=0)],
              ExportOptions(vertex_colors=True, normals=False))


def make_torus():
    """A torus stood up on the ground: its NODE_TM turns it +90 deg about X and
    moves it, so world-space vertices and object-space normals differ."""
    material = default_material("Torus", (0.2157, 0.5647, 0.3765))
    obj = GeomObject("Torus01", torus(40.0, 12.0, segments=24, sides=12),
                     rotation=rotation((1, 0, 0), 90.0), position=(20.0, 10.0, 52.0),
                     material_ref=0)
    write_ase("asa00_torus.ASE", [material], [obj], ExportOptions(vertex_colors=True, normals=True))


def make_robot():
    """A little robot facing -Y, feet on z = 0, about 170 units tall.

    Twenty parts, each its own object with its pivot where an artist would put
    it (a limb's pivot at its joint). Parts that belong to a turned parent (the
    eyes on the turned head, the hands at the end of the arms) are placed as if
    linked to it, but the file has no hierarchy: every NODE_TM is a world matrix.
    """
    body, joint, accent, eye = range(4)
    materials = [
        default_material("Robot_Body", (0.6196, 0.6863, 0.7647), shine=0.3, shine_strength=0.5),
        default_material("Robot_Joint", (0.2510, 0.2627, 0.2902)),
        default_material("Robot_Accent", (0.9412, 0.5098, 0.1176)),
        default_material("Robot_Eye", (0.2000, 0.9020, 1.0000), self_illum=0.8),
    ]
    objects = []

    def part(name, mesh, rot=IDENTITY, pos=(0.0, 0.0, 0.0), material=None, wire=None):
        objects.append(GeomObject(name, mesh, rot, pos, material_ref=material, wire_color=wire))
        return rot, pos

    def child_frame(parent, offset, rot=IDENTITY):
        """World rotation and pivot of a part placed in its parent's frame."""
        parent_rot, parent_pos = parent
        return mat_mul(rot, parent_rot), add(parent_pos, vec_mat(offset, parent_rot))

    # The robot's own left is +X (it faces -Y); its right is -X.
    for side, x in (("L", 14.0), ("R", -14.0)):
        part("Foot_" + side, max_box(20, 32, 8), pos=(x, -4.0, 0.0), material=accent)
        part("Leg_" + side, cylinder(7, 38, 16), pos=(x, 0.0, 8.0), material=joint)
    part("Pelvis", max_box(44, 26, 12), pos=(0.0, 0.0, 46.0), material=body)
    torso = part("Torso", max_box(56, 34, 52), pos=(0.0, 0.0, 58.0), material=body)
    # Two parts without a material: Max exports their wireframe colour instead.
    part("ChestLight", max_box(24, 3, 14), *child_frame(torso, (0.0, -17.0, 26.0)),
         wire=(0.1020, 0.8000, 0.1020))
    part("Backpack", max_box(36, 12, 36), *child_frame(torso, (0.0, 22.0, 8.0)), material=accent)
    part("Neck", cylinder(7, 8, 12), pos=(0.0, 0.0, 110.0), material=joint)
    head = part("Head", max_box(40, 32, 30), rotation((0, 0, 1), 15.0), (0.0, 0.0, 118.0),
                material=body)
    # The eyes are cylinders whose axis (local Z) is turned to look forward (-Y).
    for side, x in (("L", 9.0), ("R", -9.0)):
        part("Eye_" + side, cylinder(4.5, 3, 12),
             *child_frame(head, (x, -16.0, 19.0), rotation((1, 0, 0), 90.0)), material=eye)
    antenna = part("Antenna", cylinder(1.5, 18, 8),
                   *child_frame(head, (8.0, 0.0, 30.0), rotation((0, 1, 0), 15.0)), material=joint)
    part("AntennaBall", sphere(3.5, 12), *child_frame(antenna, (0.0, 0.0, 20.0)),
         wire=(0.8431, 0.0235, 0.1059))
    # Arms hang from the shoulder pivot (their boxes reach down from it):
    # the left one swings a little outward, the right one reaches forward.
    arm_rotations = {"L": rotation((0, 1, 0), -12.0),
                     "R": mat_mul(rotation((0, 1, 0), 10.0), rotation((1, 0, 0), -35.0))}
    for side, sign in (("L", 1.0), ("R", -1.0)):
        part("Shoulder_" + side, cylinder(8, 10, 16), rotation((0, 1, 0), 90.0 * sign),
             (28.0 * sign, 0.0, 100.0), material=joint)
        arm = part("Arm_" + side, max_box(10, 10, 36, bottom=-36.0), arm_rotations[side],
                   (33.0 * sign, 0.0, 100.0), material=body)
        part("Hand_" + side, max_box(13, 13, 12, bottom=-12.0),
             *child_frame(arm, (0.0, 0.0, -36.0)), material=accent)
    write_ase("asa00_robot.ASE", materials, objects, ExportOptions())


def make_textured():
    """A 60-unit cube with the orientation image on all six sides.

    Max's box mapping shows the image upright on every side seen from outside:
    on the front (-Y) side u runs with +X and v with +Z, so the bottom-left
    corner has UV (0, 0) and the top-left quadrant (red, "TL") is at the top
    left for a viewer in front of the cube.
    """
    make_orientation_image("asa00_orientation.bmp")
    material = Material("Orientation", ambient=(0.5882, 0.5882, 0.5882), diffuse=(0.5882, 0.5882, 0.5882),
                        diffuse_map=Map("Map #1", r"C:\3dsmax\maps\asa00_orientation.bmp"))
    cube = GeomObject("Box01", max_box(60, 60, 60, mapping=True), material_ref=0)
    write_ase("asa00_textured.ASE", [material], [cube],
              ExportOptions(mapping=True, vertex_colors=True, normals=True))


def make_digit_image(file_name, digit, color):
    """128x128: one big white digit, outlined in black, on a coloured ground."""
    image = Image(128, 128, color)
    image.draw_text(digit, 64, 64, pixel=12, color=WHITE, outline=3)
    image.save_bmp(file_name)


def make_submaterial():
    """A 60-unit cube with a Multi/Sub-Object material of 4 sub-materials (asa31 (section 3.1)).

    Sub-materials 0, 1 and 2 map an image of their own number (red "0", green
    "1", blue "2"); sub-material 3 has no map, only a yellow diffuse colour.
    Each side of the box has its own *MESH_MTLID, and three of them are beyond
    the count, so they show the modulo Max takes (id mod 4):

        side    top  front  left    right  back  bottom
        id        5      6  3       4      0     1
        shows     1      2  yellow  0      0     1

    The lesson's camera sees the top, the front and the left side.
    """
    colors = [(200, 40, 40), (40, 150, 50), (40, 70, 200)]
    subs = []
    for k, c in enumerate(colors):
        make_digit_image("asa00_sub%d.bmp" % k, str(k), c)
        subs.append(Material("Sub_%d" % k, ambient=(0.5882, 0.5882, 0.5882), diffuse=(0.5882, 0.5882, 0.5882),
                             diffuse_map=Map("Map #%d" % (k + 1), r"C:\3dsmax\maps\asa00_sub%d.bmp" % k)))
    subs.append(default_material("Sub_3_Yellow", (0.9020, 0.7843, 0.0784)))
    material = Material("Sub_Ids", ambient=(0.5882, 0.5882, 0.5882), diffuse=(0.5882, 0.5882, 0.5882),
                        submaterials=subs)
    mesh = max_box(60, 60, 60, mapping=True)
    # max_box's sides in order: bottom, top, front, right, back, left; two faces each.
    for side, mtlid in enumerate((1, 5, 6, 4, 0, 3)):
        for face in mesh.faces[2 * side:2 * side + 2]:
            face.mtlid = mtlid
    write_ase("asa00_submaterial.ASE", [material], [GeomObject("Box01", mesh, material_ref=0)],
              ExportOptions(mapping=True, vertex_colors=True, normals=True))


def plane(width, height, facing_back=False) -> Mesh:
    """A standing quad in Max's XZ plane, its pivot at the bottom centre, mapped with the whole
    image; it faces -Y (the front), or +Y with facing_back."""
    x = width / 2.0
    u0, u1 = (1.0, 0.0) if facing_back else (0.0, 1.0)  # the image upright seen from the side it faces
    mesh = Mesh(vertices=[(-x, 0, 0), (x, 0, 0), (x, 0, height), (-x, 0, height)],
                tverts=[(u0, 0.0, 0.0), (u1, 0.0, 0.0), (u1, 1.0, 0.0), (u0, 1.0, 0.0)])
    corners = (1, 0, 3, 2) if facing_back else (0, 1, 2, 3)
    mesh.faces = quad(*corners)
    mesh.tfaces = [(f.a, f.b, f.c) for f in mesh.faces]  # the texture vertices are numbered as the vertices
    return mesh


def make_glow_image(file_name):
    """A soft white disc on black: as an opacity map, opaque in the middle and clear at the rim."""
    size = 64
    image = Image(size, size)
    for y in range(size):
        for x in range(size):
            r = math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) / (size / 2)
            level = int(round(255 * max(0.0, 1.0 - r)))
            image.rows[y][x] = (level, level, level)
    image.save_bmp(file_name)


def make_visibility():
    """asa44: what shows through. In front of an opaque wall, a row of boxes: opaque, transparent
    (Filter), Additive and self-illuminated; in front of them two signs facing away from the camera
    (one two-sided, one not: only the first is seen from behind), a box that fades out by its
    visibility track (1 at frame 0, 0.3 at frame 50, 0 at frame 100) and an additive glow sprite
    whose opacity and self-illumination are a soft disc (asa00_glow.bmp)."""
    make_glow_image("asa00_glow.bmp")
    glow = Map("Glow", r"C:\3dsmax\maps\asa00_glow.bmp")
    materials = [
        default_material("Wall", (0.80, 0.78, 0.72)),
        default_material("Opaque", (0.25, 0.40, 0.75)),
        default_material("Glass", (0.40, 0.85, 0.90), transparency=0.6),
        default_material("Glow", (0.95, 0.55, 0.15), transparency=0.4, xp_type="Additive"),
        default_material("Lamp", (0.30, 0.85, 0.30), self_illum=1.0),
        default_material("TwoSided", (0.90, 0.30, 0.50), two_sided=True),
        default_material("OneSided", (0.90, 0.30, 0.50)),
        default_material("Ghost", (0.85, 0.80, 0.30)),
        default_material("Spark", (1.00, 0.60, 0.20), two_sided=True, xp_type="Additive",
                         self_illum_map=glow, opacity_map=glow),
    ]
    fade = [(0, 1.0, 0.0, 0.0), (50 * TICKS_PER_FRAME, 0.3, 0.0, 0.0), (100 * TICKS_PER_FRAME, 0.0, 0.0, 0.0)]
    objects = [GeomObject("Wall", max_box(280, 4, 60, mapping=True), position=(50, 60, 0), material_ref=0)]
    for k, name in enumerate(["Opaque", "Glass", "Glow", "Lamp"]):
        objects.append(GeomObject(name, max_box(30, 30, 30, mapping=True), position=(-75 + 50 * k, 0, 0), material_ref=1 + k))
    objects += [
        GeomObject("Sign_TwoSided", plane(30, 30, facing_back=True), position=(-75, -50, 0), material_ref=5),
        GeomObject("Sign_OneSided", plane(30, 30, facing_back=True), position=(-25, -50, 0), material_ref=6),
        GeomObject("Ghost", max_box(30, 30, 30, mapping=True), position=(25, -50, 0), material_ref=7, visibility=fade),
        GeomObject("Spark", plane(50, 50), position=(75, -50, 0), material_ref=8),
    ]
    write_ase("asa00_visibility.ASE", materials, objects, ExportOptions(mapping=True, normals=True))


def make_overlap():
    """asa44: the draw order. Two transparent quads facing the camera, half overlapping: Red first
    in the file, Blue second. Their position tracks swap them: at frame 0 Red is 20 units nearer the
    camera, at frame 100 Blue is. The nearer one's colour must win where they overlap."""
    materials = [default_material("Red", (0.95, 0.10, 0.10), transparency=0.4, two_sided=True),
                 default_material("Blue", (0.10, 0.20, 0.95), transparency=0.4, two_sided=True)]
    objects = []
    for k, name in enumerate(["Red", "Blue"]):
        # Each moves to the other's place: the pair turned half round, as if seen from the other side.
        start = (-12 + 24 * k, -10 + 20 * k, 0)
        track = [(0, start), (100 * TICKS_PER_FRAME, (-start[0], -start[1], 0))]
        objects.append(GeomObject(name, plane(40, 40), position=track[0][1], material_ref=k,
                                  animation=Animation(pos=track)))
    write_ase("asa00_overlap.ASE", materials, objects, ExportOptions(mapping=True, normals=True))


def make_robot_arm():
    """An animated robot arm: a hierarchy of 9 nodes, one of them a Dummy.

    Base > Turntable (Dummy) > Shoulder > UpperArm > ForeArm > Hand > Finger_L,
    Finger_R, and a warning Lamp on the turntable. Max's axes: Z up, the arm
    reaches towards its own -Y (its front) and its joints bend about their
    local X. It picks something up on one side and puts it down on the other:

      frames  0-20  the turntable swings from +30 to -60 deg, the arm reaches
                    out, the fingers open (to 15); the lamp pulses
      frames 20-60  the turntable holds; the arm goes down (to 30), the hand
                    turns 90 deg about its own axis (20-35), the fingers
                    close on the object (40-50), the arm lifts (50-70)
      frames 60-90  the turntable swings to +90 deg (60-85), the lamp pulses
                    again, the arm lowers the object (70-85/90)
      frames 85-100 the fingers let go (85-95), then everything holds

    Frame 0 is the export frame: the turntable, the shoulder and the elbow
    are turned there (tick-0 rotation samples), the hand is not: its track
    has no tick-0 sample, and its first sample, at frame 20 where it starts
    to turn, is a turn of angle 0, its static pose, so nothing jumps. The lamp is a sphere squashed to a dome (scale
    1 1 0.6 at frame 0, in its NODE_TM too) and swells when it pulses.
    """
    paint, steel, dark, lamp = range(4)
    materials = [
        default_material("Arm_Paint", (0.9490, 0.6510, 0.0980), shine=0.3, shine_strength=0.5),
        default_material("Arm_Steel", (0.5490, 0.5686, 0.6000), shine=0.4, shine_strength=0.7),
        default_material("Arm_Dark", (0.1804, 0.1882, 0.2078)),
        default_material("Arm_Lamp", (1.0000, 0.1569, 0.0784), self_illum=0.9),
    ]

    def about(axis, degrees_at):
        return lambda frame: rotation(axis, degrees_at(frame))

    def wrist(frame):
        """Roll about the hand's own Z axis, then pitch about the forearm's X."""
        pitch, roll = hand_keys(frame)
        return mat_mul(rotation((0, 0, 1), roll), rotation((1, 0, 0), pitch))

    # Right-handed degrees; +X pitch tilts a part's +Z towards -Y (forward).
    yaw_keys = keyed([(0, 30.0), (20, -60.0), (60, -60.0), (85, 90.0)])
    shoulder_keys = keyed([(0, 20.0), (30, 60.0), (50, 60.0), (70, 15.0), (85, 55.0)])
    elbow_keys = keyed([(0, 45.0), (20, 60.0), (50, 60.0), (70, 75.0), (90, 50.0)])
    hand_keys = keyed([(0, (0.0, 0.0)), (20, (0.0, 0.0)), (35, (30.0, 90.0)),
                       (50, (30.0, 90.0)), (70, (20.0, 0.0)), (85, (35.0, 0.0))])
    finger_keys = keyed([(0, 4.0), (15, 11.0), (40, 11.0), (50, 6.5), (85, 6.5), (95, 11.0)])

    def lamp_scale(frame):
        """A squashed sphere (a dome) that swells twice a second while the
        turntable turns: wider and flatter at the top of a pulse."""
        pulsing = 0 <= frame <= 20 or 60 <= frame <= 90
        m = 1.0 + 0.3 * math.sin(math.pi * frame / 10.0) ** 2 if pulsing else 1.0
        return (m, m, 0.6 / m)

    nodes = [
        RigNode("Base", None, constant((0.0, 0.0, 0.0)),
                mesh=cylinder(40, 12, 24), material_ref=dark),
        RigNode("Turntable", "Base", constant((0.0, 0.0, 12.0)), about((0, 0, 1), yaw_keys),
                animated=("rot",), dummy_size=20.0),
        RigNode("Shoulder", "Turntable", constant((0.0, 0.0, 0.0)),
                mesh=max_box(34, 30, 22), material_ref=paint),
        RigNode("Lamp", "Turntable", constant((-13.0, 9.0, 22.0)), scale=lamp_scale,
                animated=("scale",), mesh=sphere(5, 12), material_ref=lamp),
        RigNode("UpperArm", "Shoulder", constant((0.0, 0.0, 22.0)), about((1, 0, 0), shoulder_keys),
                animated=("rot",), mesh=max_box(12, 12, 66, bottom=-6.0), material_ref=paint),
        RigNode("ForeArm", "UpperArm", constant((0.0, 0.0, 60.0)), about((1, 0, 0), elbow_keys),
                animated=("rot",), mesh=max_box(10, 10, 55, bottom=-5.0), material_ref=paint),
        RigNode("Hand", "ForeArm", constant((0.0, 0.0, 50.0)), wrist,
                animated=("rot",), mesh=max_box(26, 10, 8), material_ref=steel),
        RigNode("Finger_L", "Hand", lambda frame: (finger_keys(frame), 0.0, 8.0),
                animated=("pos",), mesh=max_box(3, 8, 16), material_ref=dark),
        RigNode("Finger_R", "Hand", lambda frame: (-finger_keys(frame), 0.0, 8.0),
                animated=("pos",), mesh=max_box(3, 8, 16), material_ref=dark),
    ]
    write_ase("asa00_robot_arm.ASE", materials, export_rig(nodes), ExportOptions())


def make_keys():
    """Five nodes moved by Max's key-framed controllers ("Force Sample" off), frames 0-100.

    Max's axes, a row along X, every node at its first keys' values at frame 0 (its NODE_TM):
      Linear  (x = -60) linear position keys (up, aside, back) and linear rotation keys
              (90 deg about Z, then 90 about X): straight lines, corners at the keys
      Bezier  (x = -20) a bounce of Bezier position keys (fast off the ground, flat at the
              top: the tangents, in units a tick), Bezier scale keys with flat tangents;
              its child Bezier_Ball sits on top and goes along
      TCB     (x = 20)  TCB position keys round a loop at uneven ticks (tension, continuity,
              bias and ease differ key by key), TCB rotation keys (turned 30 deg at frame 0,
              then about Z, X and Y), TCB scale keys
      Mixed   (x = 60)  a sampled rotation track (asa24) and Bezier position keys on one node
    A rotation key, like a rotation sample, is the turn since the previous key.
    """
    tpf = TICKS_PER_FRAME
    line_box, bezier_box, tcb_box, mixed_box, ball = range(5)
    materials = [
        default_material("Keys_Linear", (0.8510, 0.3255, 0.3098)),
        default_material("Keys_Bezier", (0.2510, 0.6118, 0.8510)),
        default_material("Keys_TCB", (0.4118, 0.7490, 0.3294)),
        default_material("Keys_Mixed", (0.9490, 0.7490, 0.2510)),
        default_material("Keys_Ball", (0.8000, 0.8000, 0.8000)),
    ]

    def transpose(m):
        return tuple(tuple(m[j][i] for j in range(3)) for i in range(3))

    def rot_keys(key_name, keys, tcb=None):
        """Rotation keys from absolute rotations (rows): each written as the turn since the last."""
        lines, previous = [], IDENTITY
        for k, (frame, r) in enumerate(keys):
            axis, angle = rotation_to_max_axis_angle(mat_mul(transpose(previous), r))
            extra = "\t" + f4s(tcb[k]) if tcb else ""
            lines.append("%s %d\t%s\t%s%s" % (key_name, frame * tpf, f4s(axis), f4(angle), extra))
            previous = r
        return lines

    def vec_keys(key_name, keys, scale_axis=False):
        """(frame, value, extra numbers) as key lines; a scale key's axis is written 0 0 0 0."""
        axis = " " + f4s((0, 0, 0, 0)) if scale_axis else ""
        return ["%s %d\t%s%s%s" % (key_name, frame * tpf, f4s(v), axis, "\t" + f4s(extra) if extra else "")
                for frame, v, extra in keys]

    def bezier(key_name, keys, scale_axis=False):
        """(frame, value, in tangent, out tangent) with Max's flags (0) at the end."""
        return [text + "\t0" for text in vec_keys(key_name, [(f, v, tuple(i) + tuple(o)) for f, v, i, o in keys],
                                                        scale_axis)]

    linear = Animation(keyed={
        "pos": ("*CONTROL_POS_LINEAR", vec_keys("*CONTROL_POS_KEY", [
            (0, (-60.0, 0.0, 0.0), ()), (30, (-60.0, 0.0, 40.0), ()), (60, (-45.0, 0.0, 20.0), ()),
            (100, (-60.0, 0.0, 0.0), ())])),
        "rot": ("*CONTROL_ROT_LINEAR", rot_keys("*CONTROL_ROT_KEY", [
            (0, IDENTITY), (50, rotation((0, 0, 1), 90)),
            (100, mat_mul(rotation((0, 0, 1), 90), rotation((1, 0, 0), 90)))]))})
    up = 50.0 / (50 * tpf)  # the bounce's mean speed, units a tick
    bounce = Animation(keyed={
        "pos": ("*CONTROL_POS_BEZIER", bezier("*CONTROL_BEZIER_POS_KEY", [
            (0, (-20.0, 0.0, 0.0), (0, 0, 0), (0, 0, 2 * up)),
            (50, (-20.0, 0.0, 50.0), (0, 0, 0), (0, 0, 0)),
            (100, (-20.0, 0.0, 0.0), (0, 0, 2 * up), (0, 0, 0))])),
        "scale": ("*CONTROL_SCALE_BEZIER", bezier("*CONTROL_BEZIER_SCALE_KEY", [
            (0, (1.0, 1.0, 1.0), (0, 0, 0), (0, 0, 0)),
            (50, (1.6, 1.6, 0.6), (0, 0, 0), (0, 0, 0)),
            (100, (1.0, 1.0, 1.0), (0, 0, 0), (0, 0, 0))], scale_axis=True))})
    tcb_start = rotation((0, 0, 1), 30)
    tcb = Animation(keyed={
        # tension, continuity, bias, ease in, ease out
        "pos": ("*CONTROL_POS_TCB", vec_keys("*CONTROL_TCB_POS_KEY", [
            (0, (20.0, 0.0, 0.0), (0, 0, 0, 0, 0)), (20, (35.0, 0.0, 30.0), (0.5, 0, 0, 0, 0)),
            (45, (20.0, 0.0, 55.0), (0, 0.5, 0, 0.5, 0.3)), (70, (5.0, 0.0, 30.0), (0, 0, 0.7, 0, 0)),
            (100, (20.0, 0.0, 0.0), (0, -1, 0, 0, 0))])),
        "rot": ("*CONTROL_ROT_TCB", rot_keys("*CONTROL_TCB_ROT_KEY", [
            (0, tcb_start), (25, mat_mul(tcb_start, rotation((0, 0, 1), 60))),
            (50, mat_mul(tcb_start, mat_mul(rotation((0, 0, 1), 60), rotation((1, 0, 0), 70)))),
            (75, mat_mul(tcb_start, rotation((0, 1, 0), 50))), (100, tcb_start)],
            tcb=[(0, 0, 0, 0, 0), (0, 0, 0, 0, 0), (0.3, 0, 0, 0, 0), (0, 0.3, 0.3, 0, 0), (0, 0, 0, 0.4, 0)])),
        "scale": ("*CONTROL_SCALE_TCB", vec_keys("*CONTROL_TCB_SCALE_KEY", [
            (0, (1.0, 1.0, 1.0), (0, 0, 0, 0, 0)), (40, (1.4, 1.4, 1.0), (0, 0, 0, 0, 0)),
            (100, (1.0, 1.0, 1.0), (0, 0, 0, 0, 0))], scale_axis=True))})
    mixed_start = rotation((0, 0, 1), 20)
    mixed = Animation(
        rot=sample_rotation(lambda frame: mat_mul(mixed_start, rotation((0, 0, 1), 3.6 * frame))),
        keyed={"pos": ("*CONTROL_POS_BEZIER", bezier("*CONTROL_BEZIER_POS_KEY", [
            (0, (60.0, 0.0, 0.0), (0, 0, 0), (0, 0, 0)), (50, (60.0, 0.0, 40.0), (0, 0, 0), (0, 0, 0)),
            (100, (60.0, 0.0, 0.0), (0, 0, 0), (0, 0, 0))]))})
    objects = [
        GeomObject("Linear", max_box(10, 16, 24), position=(-60.0, 0.0, 0.0), material_ref=line_box, animation=linear),
        GeomObject("Bezier", max_box(16, 16, 16), position=(-20.0, 0.0, 0.0), material_ref=bezier_box, animation=bounce),
        GeomObject("Bezier_Ball", sphere(5, 12), position=(-20.0, 0.0, 21.0), parent="Bezier", material_ref=ball),
        GeomObject("TCB", max_box(10, 16, 24), rotation=tcb_start, position=(20.0, 0.0, 0.0), material_ref=tcb_box,
                   animation=tcb),
        GeomObject("Mixed", max_box(24, 8, 16), rotation=mixed_start, position=(60.0, 0.0, 0.0),
                   material_ref=mixed_box, animation=mixed),
    ]
    write_ase("asa00_keys.ASE", materials, objects, ExportOptions())


def main():
    global OUT_DIR
    parser = argparse.ArgumentParser(description="Write the lesson models.")
    parser.add_argument("--out", default=OUT_DIR, help="output folder (default: this script's folder)")
    OUT_DIR = parser.parse_args().out
    os.makedirs(OUT_DIR, exist_ok=True)
    make_pyramid()
    make_teapot()
    make_torus()
    make_robot()
    make_textured()
    make_robot_arm()
    make_submaterial()
    make_keys()
    make_visibility()
    make_overlap()


if __name__ == "__main__":
    main()
