// binary_decode.cpp - asa31 (section 3.1): the checked sections into an AseFile. Every
// reference is checked against what it points into (strings, ranges, parents, face
// corners, materials), every float for NaN and infinity, as the text reader refuses
// them; the big arrays are copied with one copy each.
#include <cmath>
#include <functional>

#include "binary_reader.h"

namespace ase::binary {

std::string Reader::String(StringRef ref, std::uint64_t fieldOffset) const {
    if (std::uint64_t(ref.offset) + ref.length > table_[kStrings].count)
        Fail(fieldOffset, "string at " + std::to_string(ref.offset) + " of " + std::to_string(ref.length) +
                              " bytes is outside section STRINGS (" + std::to_string(table_[kStrings].count) + " bytes)");
    std::string text(reinterpret_cast<const char*>(&bytes_[table_[kStrings].offset + ref.offset]), ref.length);
    // A name from text is one line: no line break or NUL (and so every message stays one line).
    // A CR is not one: the text reader ends lines at LF only, so a CR can sit inside a quoted name.
    std::size_t bad = text.find_first_of(std::string("\n\0", 2));
    if (bad != std::string::npos)
        Fail(table_[kStrings].offset + ref.offset + bad, "a string holds a line break or NUL byte, which no text file can");
    return text;
}

void Reader::CheckRange(Range range, Section into, std::uint64_t fieldOffset, const std::string& what) const {
    if (std::uint64_t(range.first) + range.count > table_[into].count)
        Fail(fieldOffset, what + " " + std::to_string(range.first) + " to " + std::to_string(std::uint64_t(range.first) + range.count) +
                              " are outside section " + SectionName(into) + " (" + std::to_string(table_[into].count) + " elements)");
}

void Reader::CheckFloats(const float* values, std::size_t count, std::uint64_t offset, const std::string& what) const {
    for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(values[i])) Fail(offset + 4 * i, what + " is " + (std::isnan(values[i]) ? "NaN" : "infinite"));
}

void Reader::DecodeScene(AseFile& file) const {
    SceneRecord scene = Element<SceneRecord>(kScene, 0);
    file.scene = {scene.firstFrame, scene.lastFrame, scene.frameSpeed, scene.ticksPerFrame};
    if (scene.ticksPerFrame <= 0) Fail(OffsetOf(kScene, 0, 12), "the scene has " + std::to_string(scene.ticksPerFrame) + " ticks a frame");
    if (scene.frameSpeed <= 0) Fail(OffsetOf(kScene, 0, 8), "the scene plays " + std::to_string(scene.frameSpeed) + " frames a second");
    if (scene.lastFrame < scene.firstFrame) Fail(OffsetOf(kScene, 0, 4), "the scene's last frame is before its first");
    file.textSource = String(scene.textSource, OffsetOf(kScene, 0, 16));
}

// Materials come parents first: a record's parent is an earlier record (-1 at the top).
void Reader::DecodeMaterials(AseFile& file) const {
    std::vector<AseMaterial> flat(table_[kMaterials].count);
    std::vector<std::vector<std::size_t>> children(flat.size());
    std::vector<std::size_t> top;
    for (std::uint64_t i = 0; i < flat.size(); ++i) {
        MaterialRecord record = Element<MaterialRecord>(kMaterials, i);
        if (record.parent < -1 || record.parent >= std::int64_t(i))
            Fail(OffsetOf(kMaterials, i), "material " + std::to_string(i) + " names material " + std::to_string(record.parent) +
                                              " as its parent, which is not an earlier one");
        CheckFloats(record.diffuse, 3, OffsetOf(kMaterials, i, 4), "the diffuse colour of material " + std::to_string(i));
        std::memcpy(flat[i].diffuse, record.diffuse, sizeof record.diffuse);
        flat[i].bitmap = String(record.bitmap, OffsetOf(kMaterials, i, 16));
        (record.parent < 0 ? top : children[std::size_t(record.parent)]).push_back(i);
    }
    std::function<AseMaterial(std::size_t)> build = [&](std::size_t i) {  // a material with its submaterials
        AseMaterial material = flat[i];
        for (std::size_t child : children[i]) material.submaterials.push_back(build(child));
        return material;
    };
    for (std::size_t i : top) file.materials.push_back(build(i));
}

void Reader::DecodeKeys(const NodeRecord& record, const std::string& what, AseTrack& track) const {
    int previous = 0;
    auto tick = [&](std::int32_t t, std::uint32_t k, std::uint64_t at) {
        if (k > 0 && t < previous) Fail(at, "a key of " + what + " goes back in time, to tick " + std::to_string(t));
        previous = t;
    };
    for (std::uint32_t k = 0; k < record.position.count; ++k) {
        auto key = Element<PosKeyRecord>(kPosKeys, record.position.first + k);
        std::uint64_t at = OffsetOf(kPosKeys, record.position.first + k);
        tick(key.tick, k, at);
        CheckFloats(key.position, 3, at + 4, "a position key of " + what);
        track.position.push_back({key.tick, glm::vec3(key.position[0], key.position[1], key.position[2])});
    }
    for (std::uint32_t k = 0; k < record.rotation.count; ++k) {
        auto key = Element<RotKeyRecord>(kRotKeys, record.rotation.first + k);
        std::uint64_t at = OffsetOf(kRotKeys, record.rotation.first + k);
        tick(key.tick, k, at);
        CheckFloats(key.rotation, 4, at + 4, "a rotation key of " + what);
        track.rotation.push_back({key.tick, glm::quat(key.rotation[3], key.rotation[0], key.rotation[1], key.rotation[2])});
    }
    for (std::uint32_t k = 0; k < record.scale.count; ++k) {
        auto key = Element<ScaleKeyRecord>(kScaleKeys, record.scale.first + k);
        std::uint64_t at = OffsetOf(kScaleKeys, record.scale.first + k);
        tick(key.tick, k, at);
        CheckFloats(key.scale, 7, at + 4, "a scale key of " + what);  // the factors and the axes
        track.scale.push_back({key.tick, glm::vec3(key.scale[0], key.scale[1], key.scale[2]),
                               glm::quat(key.axes[3], key.axes[0], key.axes[1], key.axes[2])});
    }
}

// Nodes come parents first, as in the text (asa22 (section 2.1)).
void Reader::DecodeNode(std::uint64_t i, AseNode& node) const {
    NodeRecord record = Element<NodeRecord>(kNodes, i);
    node.name = String(record.name, OffsetOf(kNodes, i, 0));
    node.kind = String(record.kind, OffsetOf(kNodes, i, 8));
    node.parentName = String(record.parentName, OffsetOf(kNodes, i, 16));
    const std::string what = "node " + std::to_string(i) + " (\"" + node.name + "\")";
    if (record.parent < -1 || record.parent >= std::int64_t(i))
        Fail(OffsetOf(kNodes, i, 24), what + " has parent " + std::to_string(record.parent) + ", which is not an earlier node");
    node.parent = record.parent;
    node.line = record.line;
    CheckFloats(record.tmWorld, 32, OffsetOf(kNodes, i, 32), "a matrix value of " + what);  // both matrices
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node.tmWorld[c][r] = record.tmWorld[c * 4 + r], node.tmLocal[c][r] = record.tmLocal[c * 4 + r];
    CheckRange(record.position, kPosKeys, OffsetOf(kNodes, i, 160), "the position keys of " + what);
    CheckRange(record.rotation, kRotKeys, OffsetOf(kNodes, i, 168), "the rotation keys of " + what);
    CheckRange(record.scale, kScaleKeys, OffsetOf(kNodes, i, 176), "the scale keys of " + what);
    DecodeKeys(record, what, node.track);
}

void Reader::CheckCorners(const std::vector<AseFace>& faces, Section id, Range range, std::size_t limit,
                          const std::string& what) const {
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const int corners[3] = {faces[f].a, faces[f].b, faces[f].c};
        for (int k = 0; k < 3; ++k)
            if (corners[k] < 0 || std::size_t(corners[k]) >= limit)
                Fail(OffsetOf(id, range.first + f, 4 * std::size_t(k)),
                     std::string(id == kFaces ? "face " : "texture face ") + std::to_string(f) + " of " + what + " uses " +
                         (id == kFaces ? "vertex " : "texture vertex ") + std::to_string(corners[k]) + ", but the mesh has " +
                         std::to_string(limit));
    }
}

// A mesh: ranges of the shared arrays, copied with one memcpy each, then checked where they landed.
void Reader::DecodeMesh(std::uint64_t i, const AseFile& file, AseMesh& mesh) const {
    MeshRecord record = Element<MeshRecord>(kMeshes, i);
    mesh.nodeName = String(record.nodeName, OffsetOf(kMeshes, i, 0));
    const std::string what = "mesh " + std::to_string(i) + " (\"" + mesh.nodeName + "\")";
    if (record.node < 0 || std::uint64_t(record.node) >= file.nodes.size())
        Fail(OffsetOf(kMeshes, i, 8), what + " belongs to node " + std::to_string(record.node) + " of " + std::to_string(file.nodes.size()));
    // As the text gives them: each mesh has a GEOMOBJECT node of its own, in file order.
    const AseNode& node = file.nodes[std::size_t(record.node)];
    if (node.kind != "GEOMOBJECT")
        Fail(OffsetOf(kMeshes, i, 8), what + " belongs to node " + std::to_string(record.node) + " of kind \"" +
                                          node.kind + "\", not a GEOMOBJECT");
    if (i > 0 && record.node <= file.geometries[i - 1].node)
        Fail(OffsetOf(kMeshes, i, 8), what + " belongs to node " + std::to_string(record.node) +
                                          ", not one after the node of the mesh before it (" +
                                          std::to_string(file.geometries[i - 1].node) + ")");
    if (record.materialRef < -1 || record.materialRef >= std::int64_t(file.materials.size()))
        Fail(OffsetOf(kMeshes, i, 12), what + " uses material " + std::to_string(record.materialRef) + " of " +
                                           std::to_string(file.materials.size()));
    CheckFloats(record.wireColor, 3, OffsetOf(kMeshes, i, 20), "the colour of " + what);
    mesh.node = record.node;
    mesh.materialRef = record.materialRef;
    mesh.hasWireColor = record.hasWireColor != 0;
    std::memcpy(mesh.wireColor, record.wireColor, sizeof mesh.wireColor);
    const Range* ranges[5] = {&record.vertices, &record.faces, &record.tvertices, &record.tfaces, &record.worldVertices};
    const Section sections[5] = {kVertices, kFaces, kTexVertices, kTexFaces, kWorldVertices};
    const char* names[5] = {"the vertices of ", "the faces of ", "the texture vertices of ", "the texture faces of ", "the world vertices of "};
    for (int r = 0; r < 5; ++r) CheckRange(*ranges[r], sections[r], OffsetOf(kMeshes, i, 32 + 8 * std::size_t(r)), names[r] + what);
    if (record.tfaces.count != 0 && record.tfaces.count != record.faces.count)
        Fail(OffsetOf(kMeshes, i, 60), what + " has " + std::to_string(record.tfaces.count) + " texture faces for " +
                                           std::to_string(record.faces.count) + " faces");
    if (record.worldVertices.count != record.vertices.count)
        Fail(OffsetOf(kMeshes, i, 68), what + " has " + std::to_string(record.worldVertices.count) + " world vertices for " +
                                           std::to_string(record.vertices.count) + " vertices");
    CopyRange(kVertices, record.vertices, mesh.vertices);
    CopyRange(kFaces, record.faces, mesh.faces);
    CopyRange(kTexVertices, record.tvertices, mesh.tvertices);
    CopyRange(kTexFaces, record.tfaces, mesh.tfaces);
    CopyRange(kWorldVertices, record.worldVertices, mesh.worldVertices);
    auto floats = [](const auto& items) { return reinterpret_cast<const float*>(items.data()); };
    CheckFloats(floats(mesh.vertices), 3 * mesh.vertices.size(), OffsetOf(kVertices, record.vertices.first), "a vertex of " + what);
    CheckFloats(floats(mesh.tvertices), 2 * mesh.tvertices.size(), OffsetOf(kTexVertices, record.tvertices.first), "a texture vertex of " + what);
    CheckFloats(floats(mesh.worldVertices), 3 * mesh.worldVertices.size(), OffsetOf(kWorldVertices, record.worldVertices.first),
                "a world vertex of " + what);
    CheckCorners(mesh.faces, kFaces, record.faces, mesh.vertices.size(), what);
    CheckCorners(mesh.tfaces, kTexFaces, record.tfaces, mesh.tvertices.size(), what);
}

AseFile Reader::Decode() {
    AseFile file;
    DecodeScene(file);
    DecodeMaterials(file);
    file.nodes.resize(table_[kNodes].count);
    for (std::uint64_t i = 0; i < file.nodes.size(); ++i) DecodeNode(i, file.nodes[i]);
    file.geometries.resize(table_[kMeshes].count);
    for (std::uint64_t i = 0; i < file.geometries.size(); ++i) DecodeMesh(i, file, file.geometries[i]);
    return file;
}

}  // namespace ase::binary
