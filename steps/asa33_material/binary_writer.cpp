// binary_writer.cpp - asa31 (section 3.1): an AseFile written as the binary layout of
// binary_format.h. The writer gathers every section into one array of bytes, the
// shared arrays first filled mesh by mesh and node by node, then writes the header,
// the table and the sections in one go.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "binary_format.h"
#include "common/error.h"

namespace ase::binary {

const char* SectionName(std::uint32_t id) {
    static const char* const kNames[kSectionCount] = {"STRINGS",   "SCENE",       "MATERIALS",      "NODES",    "MESHES",
                                                      "VERTICES",  "FACES",       "TEX_VERTICES",   "TEX_FACES",
                                                      "WORLD_VERTICES", "POS_KEYS", "ROT_KEYS",     "SCALE_KEYS"};
    return id < kSectionCount ? kNames[id] : "(unknown)";
}

std::uint64_t Fnv1a(const unsigned char* bytes, std::size_t size, std::uint64_t hash) {
    // FNV-1a taken a 32-bit little-endian word at a time (a quarter of the multiplies of
    // the byte-wise FNV-1a); the bytes after the last whole word, one at a time.
    std::size_t i = 0;
    for (; i + 4 <= size; i += 4) {
        std::uint32_t word;
        std::memcpy(&word, bytes + i, 4);
        hash ^= word;
        hash *= 0x100000001b3ull;  // the 64-bit FNV prime
    }
    for (; i < size; ++i) {
        hash ^= bytes[i];
        hash *= 0x100000001b3ull;
    }
    return hash;
}

namespace {

static_assert(sizeof(float) == 4, "floats are IEEE 754 single precision");

// This writer (and the reader) copy numbers as the machine holds them: both assume
// a little-endian machine, which is every machine the series runs on. The byte-order
// mark lets a reader on another machine tell.
bool LittleEndianMachine() {
    const std::uint32_t probe = 1;
    unsigned char first;
    std::memcpy(&first, &probe, 1);
    return first == 1;
}

// The sections as they are gathered: each a vector of bytes.
struct Sections {
    std::vector<unsigned char> bytes[kSectionCount];
    template <class T>
    std::uint32_t Append(Section id, const T* items, std::size_t count) {  // returns the first element's index
        std::vector<unsigned char>& out = bytes[id];
        std::uint32_t first = std::uint32_t(out.size() / sizeof(T));
        const auto* raw = reinterpret_cast<const unsigned char*>(items);
        out.insert(out.end(), raw, raw + count * sizeof(T));
        return first;
    }
    template <class T>
    Range AppendRange(Section id, const std::vector<T>& items) {
        return {Append(id, items.data(), items.size()), std::uint32_t(items.size())};
    }
    StringRef String(const std::string& text) {
        return {Append(kStrings, text.data(), text.size()), std::uint32_t(text.size())};
    }
};

void CopyMatrix(const glm::mat4& m, float out[16]) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c * 4 + r] = m[c][r];
}

// Materials: each record is followed by its submaterials' (pre-order), which name it as parent.
void AppendMaterial(Sections& sections, const AseMaterial& material, std::int32_t parent) {
    MaterialRecord record{};
    record.parent = parent;
    std::memcpy(record.diffuse, material.diffuse, sizeof record.diffuse);
    record.bitmap = sections.String(material.bitmap);
    std::int32_t self = std::int32_t(sections.Append(kMaterials, &record, 1));
    for (const AseMaterial& sub : material.submaterials) AppendMaterial(sections, sub, self);
}

void Put32(unsigned char* at, std::uint32_t value) { std::memcpy(at, &value, 4); }
void Put64(unsigned char* at, std::uint64_t value) { std::memcpy(at, &value, 8); }

void AppendNode(Sections& sections, const AseNode& node) {
    NodeRecord record{};
    record.name = sections.String(node.name);
    record.kind = sections.String(node.kind);
    record.parentName = sections.String(node.parentName);
    record.parent = node.parent;
    record.line = node.line;
    CopyMatrix(node.tmWorld, record.tmWorld);
    CopyMatrix(node.tmLocal, record.tmLocal);
    std::vector<PosKeyRecord> positions;
    for (const AsePosKey& key : node.track.position) positions.push_back({key.tick, {key.position.x, key.position.y, key.position.z}});
    std::vector<RotKeyRecord> rotations;
    for (const AseRotKey& key : node.track.rotation)
        rotations.push_back({key.tick, {key.rotation.x, key.rotation.y, key.rotation.z, key.rotation.w}});
    std::vector<ScaleKeyRecord> scales;
    for (const AseScaleKey& key : node.track.scale)
        scales.push_back({key.tick, {key.scale.x, key.scale.y, key.scale.z}, {key.axes.x, key.axes.y, key.axes.z, key.axes.w}});
    record.position = sections.AppendRange(kPosKeys, positions);
    record.rotation = sections.AppendRange(kRotKeys, rotations);
    record.scale = sections.AppendRange(kScaleKeys, scales);
    sections.Append(kNodes, &record, 1);
}

void AppendMesh(Sections& sections, const AseMesh& mesh) {
    MeshRecord record{};
    record.nodeName = sections.String(mesh.nodeName);
    record.node = mesh.node;
    record.materialRef = mesh.materialRef;
    record.hasWireColor = mesh.hasWireColor ? 1 : 0;
    std::memcpy(record.wireColor, mesh.wireColor, sizeof record.wireColor);
    record.vertices = sections.AppendRange(kVertices, mesh.vertices);
    record.faces = sections.AppendRange(kFaces, mesh.faces);
    record.tvertices = sections.AppendRange(kTexVertices, mesh.tvertices);
    record.tfaces = sections.AppendRange(kTexFaces, mesh.tfaces);
    record.worldVertices = sections.AppendRange(kWorldVertices, mesh.worldVertices);
    sections.Append(kMeshes, &record, 1);
}

}  // namespace

std::uint64_t WriteBinaryFile(const AseFile& file, const std::string& path) {
    if (!LittleEndianMachine()) throw InputError(path, 0, "this writer runs on little-endian machines only");
    Sections sections;

    SceneRecord scene{file.scene.firstFrame, file.scene.lastFrame, file.scene.frameSpeed, file.scene.ticksPerFrame,
                      sections.String(file.textSource)};
    sections.Append(kScene, &scene, 1);

    for (const AseMaterial& material : file.materials) AppendMaterial(sections, material, -1);

    for (const AseNode& node : file.nodes) AppendNode(sections, node);
    for (const AseMesh& mesh : file.geometries) AppendMesh(sections, mesh);

    // The layout: header, table, then each section on a 16-byte boundary.
    std::vector<unsigned char> out(kHeaderSize, 0);
    std::memcpy(out.data(), kMagic, sizeof kMagic);
    Put32(&out[8], kVersion);
    Put32(&out[12], kByteOrderMark);
    Put32(&out[16], std::uint32_t(kHeaderSize));
    Put32(&out[20], kSectionCount);
    for (std::uint32_t id = 0; id < kSectionCount; ++id) {
        out.resize((out.size() + kAlignment - 1) / kAlignment * kAlignment, 0);
        unsigned char* entry = &out[kHeaderFixed + kTableEntry * id];
        const std::vector<unsigned char>& bytes = sections.bytes[id];
        Put32(entry, id);
        Put32(entry + 4, kElementSize[id]);
        Put64(entry + 8, out.size());
        Put64(entry + 16, bytes.size() / kElementSize[id]);
        out.insert(out.end(), bytes.begin(), bytes.end());
    }
    Put64(&out[24], out.size());
    Put64(&out[32], Fnv1a(out.data() + kHeaderSize, out.size() - kHeaderSize));

    std::FILE* f = std::fopen(path.c_str(), "wb");
    bool ok = f != nullptr && std::fwrite(out.data(), 1, out.size(), f) == out.size();
    if (f != nullptr && std::fclose(f) != 0) ok = false;
    if (!ok) throw InputError(path, 0, "cannot write the binary file");
    return out.size();
}

}  // namespace ase::binary
