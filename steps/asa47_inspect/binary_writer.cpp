// binary_writer.cpp - asa37 (section 3.7): an AseFile written as the binary layout of binary_format.h. The
// writer gathers every section into an array of bytes, the shared arrays filled mesh by
// mesh and node by node, then writes the header, the table and the sections in one go.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "binary_format.h"
#include "common/error.h"

namespace ase::binary {

std::uint64_t Fnv1a(const unsigned char* bytes, std::size_t size, std::uint64_t hash) {
    // A 32-bit word at a time (a quarter of the byte-wise FNV-1a's multiplies), then the last bytes.
    std::size_t i = 0;
    for (; i + 4 <= size; i += 4) {
        std::uint32_t word;
        std::memcpy(&word, bytes + i, 4);
        hash = (hash ^ word) * 0x100000001b3ull;  // the 64-bit FNV prime
    }
    for (; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

namespace {

static_assert(sizeof(float) == 4, "floats are IEEE 754 single precision");

// The writer (and the reader) copy numbers as the machine holds them, little-endian on every
// machine the series runs on; the byte-order mark lets a reader on another machine tell.
bool LittleEndianMachine() { const std::uint32_t probe = 1; unsigned char first; std::memcpy(&first, &probe, 1); return first == 1; }

// The sections as they are gathered: each a vector of bytes.
struct Sections {
    std::string path;  // the file being written, for an error
    std::vector<unsigned char> bytes[kSectionCount];
    template <class T>
    std::uint32_t Append(Section id, const T* items, std::size_t count) {  // returns the first element's index
        std::vector<unsigned char>& out = bytes[id];
        if (out.size() / sizeof(T) + count > 0xffffffffu) throw InputError(path, 0, "too big: more than 2^32 - 1 elements in a section");
        std::uint32_t first = std::uint32_t(out.size() / sizeof(T));
        const auto* raw = reinterpret_cast<const unsigned char*>(items);
        out.insert(out.end(), raw, raw + count * sizeof(T));
        return first;
    }
    template <class T>
    Range AppendRange(Section id, const std::vector<T>& items) { return {Append(id, items.data(), items.size()), std::uint32_t(items.size())}; }
    StringRef String(const std::string& text) { return {Append(kStrings, text.data(), text.size()), std::uint32_t(text.size())}; }
};

// A material, then its sub-materials (pre-order), each naming its parent's record.
void AppendMaterial(Sections& sections, const AseMaterial& m, std::int32_t parent, std::int32_t line) {
    const AseUvTransform& uv = m.uv;
    MaterialRecord r{parent, line, m.bitmapLine, m.numSubMtlsLine, sections.String(m.name), sections.String(m.bitmap),
                     {}, {}, {}, m.shine, m.shineStrength, m.transparency,
                     {uv.uOffset, uv.vOffset, uv.uTiling, uv.vTiling, uv.angle}};
    for (int c = 0; c < 3; ++c) r.diffuse[c] = m.diffuse[c], r.ambient[c] = m.ambient[c], r.specular[c] = m.specular[c];
    std::int32_t self = std::int32_t(sections.Append(kMaterials, &r, 1));
    for (std::size_t k = 0; k < m.submaterials.size(); ++k)
        AppendMaterial(sections, m.submaterials[k], self, k < m.submaterialLines.size() ? m.submaterialLines[k] : 0);
}

void AppendNode(Sections& sections, const AseNode& node) {
    NodeRecord r{sections.String(node.name), sections.String(node.kind), sections.String(node.parentName),
                 node.parent, node.line, {}, {}, sections.AppendRange(kPosKeys, node.track.position),
                 sections.AppendRange(kRotKeys, node.track.rotation), sections.AppendRange(kScaleKeys, node.track.scale)};
    std::memcpy(r.tmWorld, &node.tmWorld[0][0], sizeof r.tmWorld);  // glm::mat4: 16 floats, column by column
    std::memcpy(r.tmLocal, &node.tmLocal[0][0], sizeof r.tmLocal);
    sections.Append(kNodes, &r, 1);
}

void AppendMesh(Sections& sections, const AseMesh& mesh) {
    MeshRecord r{sections.String(mesh.nodeName), mesh.node, mesh.materialRef, mesh.hasWireColor ? 1u : 0u, {}, {}};
    std::memcpy(r.wireColor, mesh.wireColor, sizeof r.wireColor);
    ForEachMeshArray(mesh, [&](Section id, const auto& items) { r.arrays[id - kFirstMeshArray] = sections.AppendRange(id, items); });
    sections.Append(kMeshes, &r, 1);
}

void AppendLight(Sections& sections, const AseLight& l) {
    LightRecord r{l.node, std::uint32_t(l.type), l.on ? 1u : 0u, sections.String(l.typeName),
                  {l.color.r, l.color.g, l.color.b}, l.intensity, l.hotspot, l.falloff};
    sections.Append(kLights, &r, 1);
}

void Put32(unsigned char* at, std::uint32_t value) { std::memcpy(at, &value, 4); }
void Put64(unsigned char* at, std::uint64_t value) { std::memcpy(at, &value, 8); }

// The layout: header, table, then each section on a 16-byte boundary.
std::vector<unsigned char> Layout(const Sections& sections) {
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
        Put32(entry + 4, kSections[id].elementSize);
        Put64(entry + 8, out.size());
        Put64(entry + 16, bytes.size() / kSections[id].elementSize);
        out.insert(out.end(), bytes.begin(), bytes.end());
    }
    Put64(&out[24], out.size());
    Put64(&out[32], Fnv1a(out.data() + kHeaderSize, out.size() - kHeaderSize));
    return out;
}

}  // namespace

std::uint64_t WriteBinaryFile(const AseFile& file, const std::string& path) {
    if (!LittleEndianMachine()) throw InputError(path, 0, "this writer runs on little-endian machines only");
    for (const AseNode& node : file.nodes)  // asa42 (section 4.2): the layout holds samples, not keys
        if (node.track.KeyFramed())
            throw InputError(file.textSource, node.line, "\"" + node.name + "\" has key-framed tracks, which the binary file " +
                                                            "cannot hold (only samples); nothing written");
    // asa44: the layout has no visibility tracks and none of asa44's material fields; said, not lost silently.
    for (const AseNode& node : file.nodes)
        if (!node.visibility.keys.empty())
            Warn(file.textSource, node.line, "the visibility track of \"" + node.name + "\" is not written (the binary file has none)");
    for (const AseMaterial& material : file.materials)
        if (material.twoSided || material.selfIllum > 0.0f || material.blend != AseMaterial::kFilter ||
            !material.selfIllumBitmap.empty() || !material.opacityBitmap.empty())
            Warn(file.textSource, material.bitmapLine, "material \"" + material.name + "\": two sides, self-illumination, " +
                                                           "opacity map and blending are not written (asa38's layout)");
    // asa46: nor cameras.
    if (!file.cameras.empty())
        Warn(file.textSource, 0, std::to_string(file.cameras.size()) + " camera(s) not written (the binary file has none)");
    Sections sections;
    sections.path = path;
    const AseScene& s = file.scene;
    SceneRecord scene{s.firstFrame, s.lastFrame, s.frameSpeed, s.ticksPerFrame, sections.String(file.textSource)};
    sections.Append(kScene, &scene, 1);
    for (const AseMaterial& material : file.materials) AppendMaterial(sections, material, -1, 0);
    for (const AseNode& node : file.nodes) AppendNode(sections, node);
    for (const AseMesh& mesh : file.geometries) AppendMesh(sections, mesh);
    for (const AseLight& light : file.lights) AppendLight(sections, light);
    const std::vector<unsigned char> out = Layout(sections);

    std::FILE* f = std::fopen(path.c_str(), "wb");
    bool ok = f != nullptr && std::fwrite(out.data(), 1, out.size(), f) == out.size();
    if (f != nullptr && std::fclose(f) != 0) ok = false;
    if (!ok) throw InputError(path, 0, "cannot write the binary file");
    return out.size();
}

}  // namespace ase::binary
