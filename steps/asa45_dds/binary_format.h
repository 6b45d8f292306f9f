// binary_format.h - asa37 (section 3.7): the model as a binary file, the layout.
//
// The original's section 2.4 opens with what is left to do; one is a binary file instead
// of text. This is it: everything an AseFile holds (ase_data.h), laid out so that loading is a
// few large copies into the arrays, no line to split, no number to scan. The text stays the
// source: `asa37_binary_write MODEL.ASE --write MODEL.asb` makes it, asa38 opens it.
//
// The file (every number little-endian; docs/asa37_binary_write.md has every byte):
//   a header of 40 bytes: magic "ASEBIN\x1a\n", version 1, byte-order mark 0x01020304,
//   header size, section count, file size, FNV-1a checksum of every byte after the header;
//   a table of 24 bytes per section: id, element size, offset (a multiple of 16), count;
//   the sections, in table order, each on 16 bytes, none overlapping.
// Strings live in one section of bytes and are referred to by (offset, length) into it.
// A mesh's arrays are each a range (first, count) of a big shared array; a node's keys too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "ase_data.h"

namespace ase {
namespace binary {

constexpr char kMagic[8] = {'A', 'S', 'E', 'B', 'I', 'N', '\x1a', '\n'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::uint64_t kAlignment = 16;

enum Section : std::uint32_t {
    kStrings, kScene, kMaterials, kNodes, kMeshes, kLights,  // records (bytes for the strings)
    // The shared arrays of the meshes, in the order of MeshRecord::arrays.
    kVertices, kFaces, kTexVertices, kTexFaces, kWorldVertices, kMtlIds, kColorVertices, kColorFaces,
    kSmoothing, kFaceNormals, kCornerNormals,
    kPosKeys, kRotKeys, kScaleKeys,  // the nodes' keys
    kSectionCount
};
constexpr std::uint32_t kFirstMeshArray = kVertices, kMeshArrayCount = kCornerNormals - kVertices + 1;

constexpr std::uint32_t kNone = kSectionCount;
// What a section holds, and for a mesh array how the reader checks a mesh's range of it.
struct SectionInfo {
    const char* name;              // for messages: "section VERTICES ..."
    std::uint32_t elementSize;     // in bytes
    const char *element = "", *plural = "";  // "a vertex of mesh 0 ... is NaN", "the vertices of mesh 0 ..."
    bool floats = false;           // every field a float (after a key's tick), refused if NaN or infinite
    std::uint32_t corners = kNone;  // a face array: the section its a, b, c index
    std::uint32_t countOf = kNone;  // its count is `per` times that range's (kNone: any) ...
    std::uint32_t per = 1;
    bool orNone = false;           // ... or 0
};
constexpr SectionInfo kSections[kSectionCount] = {
    {"STRINGS", 1}, {"SCENE", 24}, {"MATERIALS", 100}, {"NODES", 184}, {"MESHES", 120}, {"LIGHTS", 44},
    {"VERTICES", 12, "vertex", "vertices", true},
    {"FACES", 12, "face", "faces", false, kVertices},
    {"TEX_VERTICES", 8, "texture vertex", "texture vertices", true},
    {"TEX_FACES", 12, "texture face", "texture faces", false, kTexVertices, kFaces, 1, true},
    {"WORLD_VERTICES", 12, "world vertex", "world vertices", true, kNone, kVertices},
    {"MTL_IDS", 4, "material id", "material ids", false, kNone, kFaces},
    {"COLOR_VERTICES", 12, "colour vertex", "colour vertices", true},
    {"COLOR_FACES", 12, "colour face", "colour faces", false, kColorVertices, kFaces, 1, true},
    {"SMOOTHING", 4, "smoothing mask", "smoothing masks", false, kNone, kFaces},
    {"FACE_NORMALS", 12, "face normal", "face normals", true, kNone, kFaces, 1, true},
    {"CORNER_NORMALS", 12, "corner normal", "corner normals", true, kNone, kFaceNormals, 3},
    {"POS_KEYS", 16, "position key", "position keys", true},  // AsePosKey: tick, x, y, z
    {"ROT_KEYS", 20, "rotation key", "rotation keys", true},  // AseRotKey: tick, x, y, z, w
    {"SCALE_KEYS", 32, "scale key", "scale keys", true},     // AseScaleKey: tick, x, y, z, then the axes x, y, z, w
};

constexpr std::size_t kHeaderFixed = 40;
constexpr std::size_t kTableEntry = 24;
constexpr std::size_t kHeaderSize = kHeaderFixed + kTableEntry * kSectionCount;  // 520

struct StringRef {
    std::uint32_t offset, length;  // bytes of the kStrings section
};
struct Range {
    std::uint32_t first, count;  // elements of another section
};

// Every record is plain 4-byte fields, so its size is the same on every compiler
// (checked below) and an array of them is read with one memcpy.
struct SceneRecord {
    std::int32_t firstFrame, lastFrame, frameSpeed, ticksPerFrame;
    StringRef textSource;  // the text file this was written from (its bitmaps are beside it)
};
struct MaterialRecord {  // a material, then its sub-materials' records (each a parent of its own, pre-order)
    std::int32_t parent;  // the material this is a *SUBMATERIAL of, an earlier record; -1 at the top
    std::int32_t line;    // where its *SUBMATERIAL block starts (its parent's submaterialLines); 0 at the top
    std::int32_t bitmapLine, numSubMtlsLine;  // numSubMtls: the records that name it as parent
    StringRef name, bitmap;
    float diffuse[3], ambient[3], specular[3];
    float shine, shineStrength, transparency;
    float uv[5];  // AseUvTransform: uOffset, vOffset, uTiling, vTiling, angle
};
struct NodeRecord {
    StringRef name, kind, parentName;
    std::int32_t parent;  // an earlier node, or -1
    std::int32_t line;    // where the text wrote it
    float tmWorld[16];    // GLM's column-major order
    float tmLocal[16];
    Range position, rotation, scale;  // into kPosKeys, kRotKeys, kScaleKeys
};
struct MeshRecord {
    StringRef nodeName;
    std::int32_t node;         // into kNodes: a GEOMOBJECT, after the node of the mesh before
    std::int32_t materialRef;  // into the top-level materials, or -1
    std::uint32_t hasWireColor;
    float wireColor[3];
    Range arrays[kMeshArrayCount];  // into kVertices ... kCornerNormals, in that order
};
struct LightRecord {
    std::int32_t node;       // into kNodes: a LIGHTOBJECT, after the node of the light before
    std::uint32_t type, on;  // AseLight::Type; *LIGHT_USELIGHT
    StringRef typeName;
    float color[3], intensity, hotspot, falloff;
};
static_assert(sizeof(SceneRecord) == 24 && sizeof(MaterialRecord) == 100 && sizeof(NodeRecord) == 184 &&
                  sizeof(MeshRecord) == 120 && sizeof(LightRecord) == 44, "records are packed 4-byte fields");
// The mesh arrays and the keys are copied straight into AseMesh's and AseTrack's vectors.
static_assert(sizeof(AseVertex) == 12 && sizeof(AseFace) == 12 && sizeof(AseTexVertex) == 8 && sizeof(glm::vec3) == 12 &&
                  sizeof(AsePosKey) == 16 && sizeof(AseRotKey) == 20 && sizeof(AseScaleKey) == 32,
              "the arrays are plain 4-byte fields");

// A mesh's arrays with their sections, in MeshRecord::arrays order: the writer and the reader
// both walk them with this, so the two cannot disagree.
template <class Mesh, class Visit>
void ForEachMeshArray(Mesh& mesh, Visit&& visit) {
    visit(kVertices, mesh.vertices), visit(kFaces, mesh.faces), visit(kTexVertices, mesh.tvertices);
    visit(kTexFaces, mesh.tfaces), visit(kWorldVertices, mesh.worldVertices), visit(kMtlIds, mesh.faceMtlIds);
    visit(kColorVertices, mesh.cvertices), visit(kColorFaces, mesh.cfaces), visit(kSmoothing, mesh.faceSmoothing);
    visit(kFaceNormals, mesh.faceNormals), visit(kCornerNormals, mesh.cornerNormals);
}

// The payload's checksum: FNV-1a, 64 bits, a little-endian 32-bit word at a time (no library).
std::uint64_t Fnv1a(const unsigned char* bytes, std::size_t size, std::uint64_t hash = 0xcbf29ce484222325ull);

// binary_writer.cpp: writes `file` to `path`; returns the number of bytes.
// Throws InputError (line 0) when the file cannot be written.
std::uint64_t WriteBinaryFile(const AseFile& file, const std::string& path);

// asa38 (section 3.8), binary_reader.cpp: does the file start "ASEB"? And the file read, every
// count, offset and index checked first; bad input: InputError, line -1, "(offset N)" in WHAT.
bool IsBinaryModelFile(const std::string& path);
AseFile LoadBinaryFile(const std::string& path);

}  // namespace binary

AseFile LoadModelFile(const std::string& path);  // asa38: either kind, chosen by its first bytes

}  // namespace ase
