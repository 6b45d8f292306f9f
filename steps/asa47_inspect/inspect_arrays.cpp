// inspect_arrays.cpp - asa47: a look inside the render arrays. --print-surfaces lists what each
// surface (a geometry's range of faces for one sub-material, drawn with one call) uploads;
// --print-vertices SURFACE prints its vertices in the file's axes, to compare with the file.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ase_model.h"
#include "common/error.h"
#include "common/options.h"
#include "inspect.h"

namespace ase {

namespace {

// One geometry's arrays, as AseModel::CreateFrom builds and uploads them, and its ranges.
struct UploadedMesh {
    std::vector<RenderVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<Surface> ranges;
};

std::vector<UploadedMesh> BuildUploads(const AseFile& file) {
    MaterialDraw materials;  // no textures loaded: they choose how a range looks, not its arrays
    std::vector<UploadedMesh> meshes;
    for (const AseMesh& mesh : file.geometries) {
        UploadedMesh& m = meshes.emplace_back();
        BuildMeshArrays(file, mesh, materials, glm::vec3(1.0f), m.vertices, m.indices);
        m.ranges = materials.Ranges(meshes.size() - 1);
    }
    return meshes;
}

// A surface: range `range` of geometry `mesh`.
struct SurfaceRef {
    std::size_t mesh, range;
};

std::vector<SurfaceRef> AllSurfaces(const std::vector<UploadedMesh>& meshes) {
    std::vector<SurfaceRef> surfaces;
    for (std::size_t m = 0; m < meshes.size(); ++m)
        for (std::size_t r = 0; r < meshes[m].ranges.size(); ++r) surfaces.push_back({m, r});
    return surfaces;
}

// The indices a range draws (a count of 0 draws them all, as Renderer::DrawLit does).
std::vector<std::uint32_t> RangeIndices(const UploadedMesh& m, const Surface& range) {
    std::size_t first = std::min(range.firstIndex, m.indices.size());
    std::size_t count = range.indexCount == 0 ? m.indices.size() - first : std::min(range.indexCount, m.indices.size() - first);
    return std::vector<std::uint32_t>(m.indices.begin() + long(first), m.indices.begin() + long(first + count));
}

// The vertices it uses: each once, in the order they are in the vertex buffer.
std::set<std::uint32_t> UsedVertices(const std::vector<std::uint32_t>& indices) {
    return std::set<std::uint32_t>(indices.begin(), indices.end());
}

// What range r of the geometry is drawn with: its material, or for a Multi/Sub-Object one, the
// sub-material of its faces (the ranges are the sub-materials that have faces, in order).
std::string RangeMaterial(const AseFile& file, const AseMesh& mesh, std::size_t r) {
    if (mesh.materialRef < 0) return "(no material)";
    const AseMaterial& top = file.materials[std::size_t(mesh.materialRef)];
    if (top.submaterials.empty()) return "\"" + top.name + "\"";
    std::vector<bool> used(top.submaterials.size(), false);
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
        used[std::size_t(SubmaterialOf(top, i < mesh.faceMtlIds.size() ? mesh.faceMtlIds[i] : 0))] = true;
    for (std::size_t k = 0, seen = 0; k < used.size(); ++k)
        if (used[k] && seen++ == r) return "\"" + top.name + "\" sub " + std::to_string(k) + " \"" + top.submaterials[k].name + "\"";
    return "\"" + top.name + "\"";
}

}  // namespace

// --print-surfaces: one line a surface, then the totals.
void PrintSurfaces(const AseFile& file) {
    std::vector<UploadedMesh> meshes = BuildUploads(file);
    std::vector<SurfaceRef> surfaces = AllSurfaces(meshes);
    std::printf("surface  mesh  range  vertices  triangles  geometry, material\n");
    std::size_t uploaded = 0, triangles = 0;
    for (const UploadedMesh& m : meshes) uploaded += m.vertices.size(), triangles += m.indices.size() / 3;
    for (std::size_t s = 0; s < surfaces.size(); ++s) {
        const UploadedMesh& m = meshes[surfaces[s].mesh];
        std::vector<std::uint32_t> indices = RangeIndices(m, m.ranges[surfaces[s].range]);
        const AseMesh& mesh = file.geometries[surfaces[s].mesh];
        std::printf("%7zu %5zu %6zu %9zu %10zu  \"%s\", %s\n", s, surfaces[s].mesh, surfaces[s].range,
                    UsedVertices(indices).size(), indices.size() / 3, mesh.nodeName.c_str(),
                    RangeMaterial(file, mesh, surfaces[s].range).c_str());
    }
    std::printf("%zu surfaces in %zu geometries: %zu vertices uploaded, %zu triangles\n", surfaces.size(),
                meshes.size(), uploaded, triangles);
}

// --print-vertices SURFACE: each vertex of the surface as the file has it: the node matrix
// applied (as the draw at frame 0 does), Max's x y z (the lesson keeps x z y), v as written
// (the lesson keeps 1 - v), the colour, and the normal made unit length.
void PrintVertices(const AseFile& file, const std::string& which) {
    std::vector<UploadedMesh> meshes = BuildUploads(file);
    std::vector<SurfaceRef> surfaces = AllSurfaces(meshes);
    std::optional<double> number = ToNumber(which);
    if (surfaces.empty()) throw UsageError("--print-vertices: the model has no surfaces");
    if (!number || !(*number >= 0) || *number >= double(surfaces.size()) || *number != std::floor(*number))
        throw UsageError("--print-vertices wants a surface number from 0 to " + std::to_string(surfaces.size() - 1) +
                         " (see --print-surfaces), not '" + which + "'");
    SurfaceRef ref = surfaces[std::size_t(*number)];
    const UploadedMesh& m = meshes[ref.mesh];
    const AseMesh& mesh = file.geometries[ref.mesh];
    std::vector<std::uint32_t> indices = RangeIndices(m, m.ranges[ref.range]);
    std::set<std::uint32_t> used = UsedVertices(indices);
    const glm::mat4& world = file.nodes[std::size_t(mesh.node)].tmWorld;
    glm::mat3 normalMatrix = NormalMatrix(world);  // as the renderer moves normals
    std::printf("surface %zu: geometry %zu \"%s\", range %zu: %zu vertices, %zu triangles\n", std::size_t(*number),
                ref.mesh, mesh.nodeName.c_str(), ref.range, used.size(), indices.size() / 3);
    std::printf("vertex          x           y           z        u        v       r      g      b        nx       ny       nz\n");
    for (std::uint32_t i : used) {
        const RenderVertex& v = m.vertices[i];
        glm::vec3 p(world * glm::vec4(v.position, 1.0f));
        glm::vec3 n = normalMatrix * v.normal;
        if (glm::length(n) > 0) n = glm::normalize(n);
        std::printf("%6u %11.4f %11.4f %11.4f %8.4f %8.4f %6.4f %6.4f %6.4f %9.4f %8.4f %8.4f\n", i, p.x, p.z, p.y,
                    v.uv.x, 1.0f - v.uv.y, v.color.r, v.color.g, v.color.b, n.x, n.z, n.y);
    }
}

}  // namespace ase
