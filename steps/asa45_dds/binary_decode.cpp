// binary_decode.cpp - asa38 (section 3.8): the checked sections into an AseFile. Every reference is checked against
// what it points into (strings, ranges, parents, nodes, corners, materials), every float for NaN
// and infinity, as the text refuses them. One function does all eleven arrays of a mesh.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "binary_reader.h"

namespace ase::binary {

std::string Reader::String(StringRef ref, std::uint64_t fieldOffset) const {
    const std::uint64_t size = table_[kStrings].count, at = table_[kStrings].offset + ref.offset;
    if (std::uint64_t(ref.offset) + ref.length > size)
        Fail(fieldOffset, "string at ", ref.offset, " of ", ref.length, " bytes is outside section STRINGS (", size, " bytes)");
    std::string text(reinterpret_cast<const char*>(&bytes_[at]), ref.length);
    // A name from text is one line: no LF (the text's lines end there; a CR can be inside) or NUL.
    std::size_t bad = text.find_first_of(std::string("\n\0", 2));
    if (bad != std::string::npos) Fail(at + bad, "a string holds a line break or NUL byte, which no text file can");
    return text;
}

void Reader::CheckFloats(const float* values, std::size_t count, std::uint64_t offset, const std::string& what) const {
    for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(values[i])) Fail(offset + 4 * i, what, " is ", std::isnan(values[i]) ? "NaN" : "infinite");
}

// As the text gives them: each mesh (each light) has a node of its own of its kind, in file order.
void Reader::CheckOwnNode(std::int32_t node, std::int32_t previous, const AseFile& file, const char* kind, std::uint64_t at, const std::string& what) const {
    const std::string belongs = what + " belongs to node " + std::to_string(node);
    if (node < 0 || std::uint64_t(node) >= file.nodes.size()) Fail(at, belongs, " of ", file.nodes.size());
    if (file.nodes[std::size_t(node)].kind != kind) Fail(at, belongs, " of kind \"", file.nodes[std::size_t(node)].kind, "\", not a ", kind);
    if (node <= previous) Fail(at, belongs, ", not one after the node of the ", what.substr(0, what.find(' ')), " before it (", previous, ")");
}

void Reader::DecodeScene(AseFile& file) const {
    SceneRecord scene = Element<SceneRecord>(kScene, 0);
    file.scene = {scene.firstFrame, scene.lastFrame, scene.frameSpeed, scene.ticksPerFrame};
    if (scene.ticksPerFrame <= 0) Fail(OffsetOf(kScene, 0, 12), "the scene has ", scene.ticksPerFrame, " ticks a frame");
    if (scene.frameSpeed <= 0) Fail(OffsetOf(kScene, 0, 8), "the scene plays ", scene.frameSpeed, " frames a second");
    if (scene.lastFrame < scene.firstFrame) Fail(OffsetOf(kScene, 0, 4), "the scene's last frame is before its first");
    file.textSource = String(scene.textSource, OffsetOf(kScene, 0, 16));
}

// Materials come parents first: a parent is an earlier record (-1 at the top), at most 4 levels
// down as in the text. The tree is built from the last record back, each moved into its parent.
void Reader::DecodeMaterials(AseFile& file) const {
    std::vector<AseMaterial> flat(table_[kMaterials].count);
    std::vector<std::int32_t> parents(flat.size()), lines(flat.size()), depth(flat.size());
    for (std::uint64_t i = 0; i < flat.size(); ++i) {
        const MaterialRecord r = Element<MaterialRecord>(kMaterials, i);
        if (r.parent < -1 || r.parent >= std::int64_t(i))
            Fail(OffsetOf(kMaterials, i), "material ", i, " names material ", r.parent, " as its parent, which is not an earlier one");
        depth[i] = r.parent < 0 ? 0 : depth[std::size_t(r.parent)] + 1;
        if (depth[i] > 4) Fail(OffsetOf(kMaterials, i), "material ", i, " is a sub-material 5 levels down; the text reads 4");
        CheckFloats(r.diffuse, 17, OffsetOf(kMaterials, i, 32), "a colour or number of material " + std::to_string(i));
        AseMaterial& m = flat[i];
        m.name = String(r.name, OffsetOf(kMaterials, i, 16));
        m.bitmap = String(r.bitmap, OffsetOf(kMaterials, i, 24));
        m.bitmapLine = r.bitmapLine, m.numSubMtlsLine = r.numSubMtlsLine;
        for (int c = 0; c < 3; ++c) m.diffuse[c] = r.diffuse[c], m.ambient[c] = r.ambient[c], m.specular[c] = r.specular[c];
        m.shine = r.shine, m.shineStrength = r.shineStrength, m.transparency = r.transparency;
        m.uv = {r.uv[0], r.uv[1], r.uv[2], r.uv[3], r.uv[4]};
        parents[i] = r.parent, lines[i] = r.line;
    }
    for (std::size_t i = flat.size(); i-- > 0;) {  // its sub-materials came last first: turn them round
        AseMaterial& m = flat[i];
        std::reverse(m.submaterials.begin(), m.submaterials.end());
        std::reverse(m.submaterialLines.begin(), m.submaterialLines.end());
        m.numSubMtls = int(m.submaterials.size());
        if (parents[i] < 0) continue;
        flat[std::size_t(parents[i])].submaterials.push_back(std::move(m));
        flat[std::size_t(parents[i])].submaterialLines.push_back(lines[i]);
    }
    for (std::size_t i = 0; i < flat.size(); ++i)
        if (parents[i] < 0) file.materials.push_back(std::move(flat[i]));
}

// A track's keys (AsePosKey, AseRotKey, AseScaleKey: a tick, then floats), in time order.
template <class Key>
void Reader::DecodeKeys(std::uint32_t id, Range range, std::uint64_t fieldOffset, const std::string& what, std::vector<Key>& out) const {
    Copy(id, range, fieldOffset, std::string("the ") + kSections[id].plural + " of " + what, out);
    for (std::size_t k = 0; k < out.size(); ++k) {
        const std::uint64_t at = OffsetOf(id, range.first + k);
        if (k > 0 && out[k].tick < out[k - 1].tick) Fail(at, "a key of ", what, " goes back in time, to tick ", out[k].tick);
        CheckFloats(reinterpret_cast<const float*>(&out[k]) + 1, sizeof(Key) / 4 - 1, at + 4, std::string("a ") + kSections[id].element + " of " + what);
    }
}

// Nodes come parents first, as in the text.
void Reader::DecodeNode(std::uint64_t i, AseNode& node) const {
    const NodeRecord record = Element<NodeRecord>(kNodes, i);
    node.name = String(record.name, OffsetOf(kNodes, i, 0));
    node.kind = String(record.kind, OffsetOf(kNodes, i, 8));
    node.parentName = String(record.parentName, OffsetOf(kNodes, i, 16));
    const std::string what = "node " + std::to_string(i) + " (\"" + node.name + "\")";
    if (record.parent < -1 || record.parent >= std::int64_t(i))
        Fail(OffsetOf(kNodes, i, 24), what, " has parent ", record.parent, ", which is not an earlier node");
    node.parent = record.parent, node.line = record.line;
    CheckFloats(record.tmWorld, 32, OffsetOf(kNodes, i, 32), "a matrix value of " + what);  // both matrices
    std::memcpy(&node.tmWorld[0][0], record.tmWorld, sizeof record.tmWorld);  // glm::mat4: 16 floats, column by column
    std::memcpy(&node.tmLocal[0][0], record.tmLocal, sizeof record.tmLocal);
    DecodeKeys(kPosKeys, record.position, OffsetOf(kNodes, i, 160), what, node.track.position);
    DecodeKeys(kRotKeys, record.rotation, OffsetOf(kNodes, i, 168), what, node.track.rotation);
    DecodeKeys(kScaleKeys, record.scale, OffsetOf(kNodes, i, 176), what, node.track.scale);
}

// One array of mesh `m`, as its section's row of kSections says: its range inside the section,
// its count against the faces' (or the vertices'), then its floats finite or its corners inside.
template <class T>
void Reader::DecodeArray(std::uint32_t id, const MeshRecord& record, std::uint64_t m, const std::string& what, std::vector<T>& out) const {
    const SectionInfo& info = kSections[id];
    const Range range = record.arrays[id - kFirstMeshArray];
    const std::uint64_t field = OffsetOf(kMeshes, m, 32 + 8 * (id - kFirstMeshArray)), at = OffsetOf(id, range.first);
    Copy(id, range, field, std::string("the ") + info.plural + " of " + what, out);
    const std::uint64_t of = info.countOf == kNone ? 0 : std::uint64_t(info.per) * record.arrays[info.countOf - kFirstMeshArray].count;
    if (info.countOf != kNone && range.count != of && !(info.orNone && range.count == 0))
        Fail(field + 4, what, " has ", range.count, " ", info.plural, " for ", of / info.per, " ", kSections[info.countOf].plural,
             info.per > 1 ? " (3 each)" : "");
    const std::string one = std::string(info.element) + " of " + what;
    if (info.floats) CheckFloats(reinterpret_cast<const float*>(out.data()), out.size() * sizeof(T) / 4, at, "a " + one);
    for (std::size_t f = 0; f < out.size(); ++f) {
        if constexpr (std::is_same_v<T, AseFace>) {
            const std::uint32_t limit = record.arrays[info.corners - kFirstMeshArray].count;
            const int corners[3] = {out[f].a, out[f].b, out[f].c};
            for (std::size_t k = 0; k < 3; ++k)
                if (corners[k] < 0 || std::uint32_t(corners[k]) >= limit)
                    Fail(at + 12 * f + 4 * k, info.element, " ", f, " of ", what, " uses ", kSections[info.corners].element, " ",
                         corners[k], ", but the mesh has ", limit);
        }
        if constexpr (std::is_same_v<T, int>)  // material ids, which the model takes modulo the count
            if (out[f] < 0) Fail(at + 4 * f, "a ", one, " is ", out[f], ", which is negative");
    }
}

void Reader::DecodeMesh(std::uint64_t i, const AseFile& file, AseMesh& mesh) const {
    const MeshRecord record = Element<MeshRecord>(kMeshes, i);
    mesh.nodeName = String(record.nodeName, OffsetOf(kMeshes, i, 0));
    const std::string what = "mesh " + std::to_string(i) + " (\"" + mesh.nodeName + "\")";
    CheckOwnNode(record.node, i > 0 ? file.geometries[i - 1].node : -1, file, "GEOMOBJECT", OffsetOf(kMeshes, i, 8), what);
    if (record.materialRef < -1 || record.materialRef >= std::int64_t(file.materials.size()))
        Fail(OffsetOf(kMeshes, i, 12), what, " uses material ", record.materialRef, " of ", file.materials.size());
    CheckFloats(record.wireColor, 3, OffsetOf(kMeshes, i, 20), "the colour of " + what);
    mesh.node = record.node, mesh.materialRef = record.materialRef, mesh.hasWireColor = record.hasWireColor != 0;
    std::memcpy(mesh.wireColor, record.wireColor, sizeof mesh.wireColor);
    ForEachMeshArray(mesh, [&](Section id, auto& items) { DecodeArray(id, record, i, what, items); });
}

void Reader::DecodeLight(std::uint64_t i, const AseFile& file, AseLight& light) const {
    const LightRecord record = Element<LightRecord>(kLights, i);
    const std::string what = "light " + std::to_string(i);
    CheckOwnNode(record.node, i > 0 ? file.lights[i - 1].node : -1, file, "LIGHTOBJECT", OffsetOf(kLights, i, 0), what);
    if (record.type > AseLight::kDirectional)
        Fail(OffsetOf(kLights, i, 4), what, " has type ", record.type, ", not 0 (omni), 1 (spot) or 2 (directional)");
    CheckFloats(record.color, 6, OffsetOf(kLights, i, 20), "a colour or number of " + what);  // colour, intensity, cone
    light = {AseLight::Type(record.type), String(record.typeName, OffsetOf(kLights, i, 12)), record.node,
             glm::vec3(record.color[0], record.color[1], record.color[2]), record.intensity, record.hotspot, record.falloff,
             record.on != 0};
}

AseFile Reader::Decode() {
    AseFile file;
    DecodeScene(file);
    DecodeMaterials(file);
    file.nodes.resize(table_[kNodes].count);
    for (std::uint64_t i = 0; i < file.nodes.size(); ++i) DecodeNode(i, file.nodes[i]);
    file.geometries.resize(table_[kMeshes].count);
    for (std::uint64_t i = 0; i < file.geometries.size(); ++i) DecodeMesh(i, file, file.geometries[i]);
    file.lights.resize(table_[kLights].count);
    for (std::uint64_t i = 0; i < file.lights.size(); ++i) DecodeLight(i, file, file.lights[i]);
    return file;
}

}  // namespace ase::binary
