// ase_data.h - asa03 (section 1.3): data structures for geometry.
//
// A *GEOMOBJECT's *MESH holds a vertex list and a face list. Their sizes come
// first (*MESH_NUMVERTEX, *MESH_NUMFACES), so the lesson allocates the arrays
// from the counts and then fills them from *MESH_VERTEX_LIST and *MESH_FACE_LIST.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "common/timeline.h"

namespace ase {

// Positions are stored in the viewer's Y-up space: the parser reads Max's x, y, z
// as x, z, y (asa05, section 1.4).
struct AseVertex {
    float x, y, z;
};

struct AseFace {
    int a, b, c;  // indices into the vertex list
};

// asa13 (section 1.7): a texture vertex, stored as Direct3D wants it: u, 1 - v.
struct AseTexVertex {
    float u, v;
};

struct AseMesh {
    std::string nodeName;            // *NODE_NAME of the GEOMOBJECT
    bool hasWireColor = false;       // asa12 (section 1.6): Max's object colour, *WIREFRAME_COLOR r g b
    float wireColor[3] = {0, 0, 0};
    std::vector<AseVertex> vertices;  // *MESH_NUMVERTEX of them
    std::vector<AseFace> faces;       // *MESH_NUMFACES of them
    // asa13 (section 1.7): texture coordinates. T-face i gives, for face i's corners, the
    // texture vertices to use (read a, c, b like the faces).
    std::vector<AseTexVertex> tvertices;  // *MESH_NUMTVERTEX of them
    std::vector<AseFace> tfaces;          // *MESH_NUMTVFACES of them (as many as faces)
    int materialRef = -1;                 // *MATERIAL_REF: index into AseFile::materials, -1 for none
    int node = -1;                        // asa22 (section 2.1): this GEOMOBJECT's node in AseFile::nodes
    std::vector<AseVertex> worldVertices; // asa25 (section 2.4): the vertices as the file wrote them, for --check
    // asa31 (section 3.1): each face's *MESH_MTLID as written (0 where the face line has none);
    // the face uses sub-material (id modulo the count), see ase_submaterial.cpp.
    std::vector<int> faceMtlIds;          // one per face
    // asa32 (section 3.2): vertex colours, *MESH_CVERTLIST and *MESH_CFACELIST (read a, c, b).
    std::vector<AseVertex> cvertices;     // r, g, b in x, y, z
    std::vector<AseFace> cfaces;          // *MESH_NUMCVFACES of them (as many as faces), or none
    // asa34 (section 3.4): each face's *MESH_SMOOTHING groups, one bit per group (group g is bit g - 1).
    std::vector<unsigned> faceSmoothing;  // one per face (0: no group, the face is flat)
    // asa33 (section 3.3): *MESH_NORMALS, read x, z, y like positions, in the node's local space:
    // a normal for each face and for each of its corners (stored a, c, b like the face).
    std::vector<glm::vec3> faceNormals;    // one per face, or none when the file has no *MESH_NORMALS
    std::vector<glm::vec3> cornerNormals;  // three per face, or none
};

// asa35 (section 3.5): a *LIGHTOBJECT: its node (position and direction, and the tracks that move
// them) and its *LIGHT_SETTINGS at time 0.
struct AseLight {
    enum Type { kOmni, kSpot, kDirectional } type = kOmni;
    std::string typeName;            // *LIGHT_TYPE as written: Omni, Target, Free, Directional
    int node = -1;                   // in AseFile::nodes
    glm::vec3 color{1.0f};           // *LIGHT_COLOR r g b
    float intensity = 1.0f;          // *LIGHT_INTENS
    float hotspot = 43.0f, falloff = 45.0f;  // *LIGHT_HOTSPOT, *LIGHT_FALLOFF: a spot's cone, full angles in degrees
    bool on = true;                  // *LIGHT_USELIGHT
};

// asa46: a *CAMERAOBJECT: its node (where it is and where it looks: down its local -Z, Max's, with
// +Y up; (0, -1, 0) and (0, 0, 1) in the lesson's axes), its target's node and its *CAMERA_SETTINGS.
struct AseCamera {
    std::string typeName;         // *CAMERA_TYPE as written: Target or Free
    int node = -1, target = -1;   // in AseFile::nodes; target: its "<name>.Target" node (-1: none)
    int line = 0;                 // where the *CAMERAOBJECT starts, for messages
    float fov = 0.7853982f;       // *CAMERA_FOV: the HORIZONTAL field of view in radians (Max's default, 45 degrees)
    float nearRange = 0, farRange = 1000;  // *CAMERA_NEAR, *CAMERA_FAR: Max's environment ranges, not clip planes
    float hither = 0, yon = 0;    // *CAMERA_HITHER, *CAMERA_YON: the clip planes, only when clipped by hand (else 0)
    float targetDistance = 0;     // *CAMERA_TDIST
    bool hasFov = false;          // *CAMERA_FOV was written
};

// asa24 (section 2.3): the samples of a node's *TM_ANIMATION, in Direct3D's axes like
// everything else. Ticks are the scene's clock (asa23, section 2.2), in order.
struct AsePosKey {
    int tick;
    glm::vec3 position;  // *CONTROL_POS_SAMPLE: the node's position in its parent (x, z, y)
};
struct AseRotKey {
    int tick;
    glm::quat rotation;  // the rotation at this tick: the sample's delta accumulated from identity
};
struct AseScaleKey {
    int tick;
    glm::vec3 scale;     // *CONTROL_SCALE_SAMPLE: the factors (x, z, y) ...
    glm::quat axes;      // ... along these axes (the sample's axis and angle)
};
// asa42 (section 4.2): how a channel goes from key to key. Sampled: asa24's samples, asa26's
// interpolation. Key-framed (Max's controllers, "Force Sample" off): linear, Bezier (tangents), TCB.
enum class KeyKind { kSampled, kLinear, kBezier, kTcb };
// asa43 (section 4.3): a TCB key's tension, continuity and bias (-1 to 1; Max's "25" is 0), and
// its ease in and ease out (0 to 1): Kochanek and Bartels's parameters (ITCBKey in Max's SDK).
struct AseTcb {
    float tension = 0, continuity = 0, bias = 0, easeIn = 0, easeOut = 0;
};
// asa42: a key-framed key's shape. Bezier: the tangents in units a tick (`in` points back
// from the key), read x, z, y like the values. asa43: TCB's parameters.
template <class V>
struct AseKeyShape {
    V in{}, out{};
    AseTcb tcb;
};
struct AseTrack {
    std::vector<AsePosKey> position;   // *CONTROL_POS_TRACK, or the keys of a position controller
    std::vector<AseRotKey> rotation;   // *CONTROL_ROT_TRACK, or the keys (accumulated the same way)
    std::vector<AseScaleKey> scale;    // *CONTROL_SCALE_TRACK, or the keys
    bool Empty() const { return position.empty() && rotation.empty() && scale.empty(); }
    // asa42: each channel's kind, and a key-framed channel's shapes (one a key).
    KeyKind positionKind = KeyKind::kSampled, rotationKind = KeyKind::kSampled, scaleKind = KeyKind::kSampled;
    std::vector<AseKeyShape<glm::vec3>> positionShape, scaleShape;
    std::vector<AseTcb> rotationTcb;  // asa43: a key-framed rotation's (Max writes no rotation tangents)
    bool KeyFramed() const {
        return positionKind != KeyKind::kSampled || rotationKind != KeyKind::kSampled || scaleKind != KeyKind::kSampled;
    }
};
// asa42: a float track (*NODE_VISIBILITY_TRACK's): samples (*CONTROL_FLOAT_SAMPLE) or a float controller.
struct AseFloatKey {
    int tick;
    float value;
};
struct AseFloatTrack {
    KeyKind kind = KeyKind::kSampled;
    std::vector<AseFloatKey> keys;
    std::vector<AseKeyShape<float>> shape;  // one a key of a key-framed track
};

// asa22 (section 2.1): a node of the scene's hierarchy. Every object is one: a *GEOMOBJECT,
// a *HELPEROBJECT (dummy, bone), a *CAMERAOBJECT or *LIGHTOBJECT (whose second
// *NODE_TM is a node of its own, its target "<name>.Target").
struct AseNode {
    std::string name;          // *NODE_NAME
    std::string kind;          // "GEOMOBJECT", "HELPEROBJECT", ... ("TARGET" for a camera's or light's target)
    std::string parentName;    // *NODE_PARENT, "" for none
    int parent = -1;           // index of the parent node, -1 at the root
    int line = 0;              // where the node's block starts, for messages
    // asa21 (section 2.1): the node's matrix (*NODE_TM), converted to Direct3D's axes: its world matrix.
    glm::mat4 tmWorld{1.0f};
    // asa22 (section 2.1): the matrix relative to the parent: inverse(parent's world) * world.
    glm::mat4 tmLocal{1.0f};
    AseTrack track;  // asa24 (section 2.3): its *TM_ANIMATION (a camera's second one is its target's)
    AseFloatTrack visibility;  // asa44: its *NODE_VISIBILITY_TRACK (no keys: always 1)
};

// asa32 (section 3.2): how a map lies on the surface: *UVW_U_OFFSET, *UVW_V_OFFSET,
// *UVW_U_TILING, *UVW_V_TILING and *UVW_ANGLE (radians) of a *MAP_DIFFUSE block.
struct AseUvTransform {
    float uOffset = 0, vOffset = 0, uTiling = 1, vTiling = 1, angle = 0;
};

// asa13 (section 1.7): a *MATERIAL of the *MATERIAL_LIST.
struct AseMaterial {
    float diffuse[3] = {0.8f, 0.8f, 0.8f};  // *MATERIAL_DIFFUSE r g b
    std::string bitmap;                    // *MAP_DIFFUSE's *BITMAP path, as written ("" for none)
    int bitmapLine = 0;                    // where it was written, for the warning when it is missing
    std::vector<AseMaterial> submaterials; // *SUBMATERIAL blocks of a Multi/Sub-Object material
    // asa31 (section 3.1): the rest of a Standard material (asa32: and the map's placement).
    std::string name;                       // *MATERIAL_NAME
    float ambient[3] = {0.2f, 0.2f, 0.2f};  // *MATERIAL_AMBIENT r g b
    float specular[3] = {0.9f, 0.9f, 0.9f}; // *MATERIAL_SPECULAR r g b
    float shine = 0.1f;                     // *MATERIAL_SHINE: glossiness, 0 to 1
    float shineStrength = 0.0f;             // *MATERIAL_SHINESTRENGTH: specular level, 0 to 1 (or more)
    float transparency = 0.0f;              // *MATERIAL_TRANSPARENCY: 0 opaque, 1 invisible
    AseUvTransform uv;                      // of the *MAP_DIFFUSE
    int numSubMtls = 0;                     // *NUMSUBMTLS (0: a Standard material)
    int numSubMtlsLine = 0;                 // where it was written, for messages
    std::vector<int> submaterialLines;      // where each *SUBMATERIAL block starts (0: not given)
    // asa44: how Max shows it through: both sides, lit by itself, its opacity map and how it is blended.
    bool twoSided = false;                  // *MATERIAL_TWOSIDED: no back-face culling
    float selfIllum = 0.0f;                 // *MATERIAL_SELFILLUM: 0 lit by the lights, 1 by itself
    std::string selfIllumBitmap, opacityBitmap;  // *MAP_SELFILLUM's and *MAP_OPACITY's *BITMAP ("" for none)
    int selfIllumLine = 0, opacityLine = 0;
    enum Blend { kFilter, kSubtractive, kAdditive } blend = kFilter;  // *MATERIAL_XP_TYPE
};

// asa23 (section 2.2): the scene's timing, from the *SCENE block. Time in an ASE file is
// counted in ticks: frame = tick / ticksPerFrame, seconds = frame / frameSpeed.
// Without a *SCENE block: Max's defaults, 160 ticks a frame and 30 frames a second.
struct AseScene {
    int firstFrame = 0;       // *SCENE_FIRSTFRAME
    int lastFrame = 100;      // *SCENE_LASTFRAME
    int frameSpeed = 30;      // *SCENE_FRAMESPEED, frames a second
    int ticksPerFrame = 160;  // *SCENE_TICKSPERFRAME

    // The driver's frames: the clock turns seconds into frames with these.
    Timeline Times() const { return {double(firstFrame), double(lastFrame), double(frameSpeed)}; }
    // Max's own unit of time: a frame is ticksPerFrame ticks, and a track's keys are at ticks.
    double TickAtFrame(double frame) const { return frame * ticksPerFrame; }
    double FrameAtTick(double tick) const { return tick / ticksPerFrame; }
    // The tick the driver's clock is at, `seconds` after the first frame.
    double TickAt(double seconds) const { return TickAtFrame(Times().FrameAt(seconds)); }
};

// asa11 (section 1.6): a file holds any number of *GEOMOBJECTs, one AseMesh each.
struct AseFile {
    AseScene scene;                      // asa23 (section 2.2)
    std::vector<AseMaterial> materials;  // asa13 (section 1.7)
    std::vector<AseMesh> geometries;     // asa22 (section 2.1): vertices in their node's local space
    std::vector<AseNode> nodes;          // asa22 (section 2.1): in file order, so parents come first
    std::string textSource;              // asa37 (section 3.7): the text file a binary file was written from
    std::vector<AseLight> lights;        // asa35 (section 3.5)
    std::vector<AseCamera> cameras;      // asa46
};

// Reads every *GEOMOBJECT of the file. Throws InputError on bad input.
AseFile LoadAseFile(const std::string& path);

}  // namespace ase
