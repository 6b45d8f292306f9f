// material_draw.h - asa31 (section 3.1): a mesh drawn in one range of faces per sub-material,
// each range with its own map or colour; asa32 (section 3.2): the map placed by its offset,
// tiling and angle.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "draw_order.h"
#include "renderer.h"
#include "common/texture.h"
#include "dds.h"

namespace ase {

// The sub-material a face uses: its *MESH_MTLID modulo the number of sub-materials, as Max
// does (a Standard material, or none, is used by every face).
int SubmaterialOf(const AseMaterial& material, int mtlId);

// The material a range is drawn with: a sub-material, or the material itself.
const AseMaterial& MaterialOfRange(const AseMaterial& material, int submaterial);

// The texture transform of a map's placement, for coordinates stored as (u, 1 - v).
glm::mat3 UvTransform(const AseUvTransform& uv);

class MaterialDraw {
public:
    // The texture of every material and sub-material that has a bitmap (a checker, with a
    // warning, where it is missing or broken).
    void LoadTextures(const AseFile& file, const std::string& path);
    // `indices` holds three per face, in face order: reorders them so that the faces of one
    // sub-material follow each other, and keeps each range and what it is drawn with.
    // `color` is the mesh's colour when it has no material (asa12).
    void GroupFaces(const AseFile& file, const AseMesh& mesh, std::vector<std::uint32_t>& indices, const glm::vec3& color);
    // The ranges of geometry `index` (GroupFaces was called for the geometries in order).
    const std::vector<Surface>& Ranges(std::size_t index) const { return ranges_[index]; }
    // Draws them lit (DrawLit: flat while the viewer's flatShading is set); asa44: through `order`,
    // faded by the node's `visibility`.
    void Draw(DrawOrder& order, std::size_t index, const GpuMesh& mesh, const glm::mat4& world, float visibility) const;
    void Clear();

private:
    // [material][3 * sub-material + map] (one sub-material for a Standard material); asa44: map 0
    // is the diffuse one, 1 the self-illumination's, 2 the opacity's.
    std::vector<std::vector<Texture>> textures_;
    std::vector<std::vector<std::unique_ptr<DdsTexture>>> dds_;  // asa45: the same, for a DDS file
    std::vector<std::vector<Surface>> ranges_;    // [geometry][range]
};

}  // namespace ase
