// binary_format.h - asa31 (section 3.1): the model as a binary file, the layout.
//
// The original course ends its chapter on tracks with what is left to do: read a
// binary file instead of text, manage instances, change the exporter. This is the
// first: everything an AseFile holds (ase_data.h), written so that loading it is a
// few large reads straight into the arrays, with no line to split and no number
// to scan. The text stays the source; the binary file is made from it
// (`asa31_binary MODEL.ASE --write MODEL.asb`) and opens the same way
// (`asa31_binary MODEL.asb`): the creation function looks at the first bytes.
//
// The file, byte for byte (every number little-endian; docs/asa31_binary.md has
// the same table):
//
//   offset  size  field
//        0     8  magic "ASEBIN\x1a\n" (the text reader's files never start so)
//        8     4  format version, uint32: 1
//       12     4  byte-order mark, uint32 0x01020304 (bytes 04 03 02 01)
//       16     4  header size, uint32: 40 + 24 * section count (= 352)
//       20     4  section count, uint32: 13
//       24     8  file size, uint64: every byte of the file
//       32     8  checksum, uint64: FNV-1a (64 bits, over 32-bit words) of every byte after the header
//       40   24n  section table: n entries of
//                   +0 uint32 section id (0 .. 12, in this order)
//                   +4 uint32 element size in bytes (fixed per section, below)
//                   +8 uint64 offset of the first element, a multiple of 16
//                  +16 uint64 element count
//      352   ...  the sections, in table order, each starting on 16 bytes, none
//                 overlapping; the gaps between them are zero bytes.
//
// Strings (names, kinds, bitmap paths) live in one section of bytes and are
// referred to by (offset, length) into it. A mesh's vertices, faces, ... are a
// range (first, count) of the big shared arrays; a node's keys the same.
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
    kStrings,        // bytes
    kScene,          // 1 SceneRecord
    kMaterials,      // MaterialRecord, parents before their submaterials
    kNodes,          // NodeRecord, in file order (parents first)
    kMeshes,         // MeshRecord
    kVertices,       // AseVertex: x, y, z floats, in the node's local space
    kFaces,          // AseFace: a, b, c int32
    kTexVertices,    // AseTexVertex: u, v floats
    kTexFaces,       // AseFace
    kWorldVertices,  // AseVertex: as the text wrote them, for --check
    kPosKeys,        // PosKeyRecord
    kRotKeys,        // RotKeyRecord
    kScaleKeys,      // ScaleKeyRecord
    kSectionCount
};

// The sections' names, for messages ("section VERTICES ...").
const char* SectionName(std::uint32_t id);

constexpr std::size_t kHeaderFixed = 40;
constexpr std::size_t kTableEntry = 24;
constexpr std::size_t kHeaderSize = kHeaderFixed + kTableEntry * kSectionCount;

struct StringRef {
    std::uint32_t offset, length;  // bytes of the kStrings section
};
struct Range {
    std::uint32_t first, count;  // elements of another section
};

// Every record is plain 4-byte fields, so its size is the same on every compiler
// (checked below) and an array of them is read with one memcpy.
struct SceneRecord {  // 24 bytes
    std::int32_t firstFrame, lastFrame, frameSpeed, ticksPerFrame;
    StringRef textSource;  // the text file this was written from (its bitmaps are beside it)
};
struct MaterialRecord {  // 24 bytes
    std::int32_t parent;  // the material this is a *SUBMATERIAL of, an earlier record; -1 at the top
    float diffuse[3];
    StringRef bitmap;
};
struct NodeRecord {  // 184 bytes
    StringRef name, kind, parentName;
    std::int32_t parent;  // an earlier node, or -1
    std::int32_t line;    // where the text wrote it
    float tmWorld[16];    // GLM's column-major order
    float tmLocal[16];
    Range position, rotation, scale;  // into kPosKeys, kRotKeys, kScaleKeys
};
struct MeshRecord {  // 72 bytes
    StringRef nodeName;
    std::int32_t node;         // into kNodes
    std::int32_t materialRef;  // into the top-level materials, or -1
    std::uint32_t hasWireColor;
    float wireColor[3];
    Range vertices, faces, tvertices, tfaces;  // tfaces: none or as many as faces
    Range worldVertices;                      // as many as vertices
};
struct PosKeyRecord {  // 16 bytes
    std::int32_t tick;
    float position[3];
};
struct RotKeyRecord {  // 20 bytes
    std::int32_t tick;
    float rotation[4];  // x, y, z, w
};
struct ScaleKeyRecord {  // 32 bytes
    std::int32_t tick;
    float scale[3];
    float axes[4];  // x, y, z, w
};

static_assert(sizeof(SceneRecord) == 24 && sizeof(MaterialRecord) == 24 && sizeof(NodeRecord) == 184 &&
                  sizeof(MeshRecord) == 72 && sizeof(PosKeyRecord) == 16 && sizeof(RotKeyRecord) == 20 &&
                  sizeof(ScaleKeyRecord) == 32,
              "records are packed 4-byte fields");
static_assert(sizeof(AseVertex) == 12 && sizeof(AseFace) == 12 && sizeof(AseTexVertex) == 8,
              "the mesh arrays are read straight into AseMesh's vectors");

// The element size of each section, in Section order.
constexpr std::uint32_t kElementSize[kSectionCount] = {1, 24, 24, 184, 72, 12, 12, 8, 12, 12, 16, 20, 32};

// FNV-1a, 64 bits, taken a little-endian 32-bit word at a time (then the last bytes one
// at a time): the checksum of the payload (a few lines; no library).
std::uint64_t Fnv1a(const unsigned char* bytes, std::size_t size, std::uint64_t hash = 0xcbf29ce484222325ull);

// binary_writer.cpp: writes `file` to `path`; returns the number of bytes.
// Throws InputError (line 0) when the file cannot be written.
std::uint64_t WriteBinaryFile(const AseFile& file, const std::string& path);

// binary_reader.cpp: does the file start with the binary family's first bytes
// ("ASEB")? The creation function chooses the reader by this, not by the name.
bool IsBinaryModelFile(const std::string& path);
// Reads a binary file. Every count, offset and index is checked against the file
// before it is used; bad input throws InputError with line -1 (reported as
// "PATH: error: WHAT (offset N)").
AseFile LoadBinaryFile(const std::string& path);

}  // namespace binary

// Either kind of file, chosen by its first bytes: the binary reader or the text parser.
AseFile LoadModelFile(const std::string& path);

}  // namespace ase
