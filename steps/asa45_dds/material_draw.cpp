// material_draw.cpp - asa31 (section 3.1): one range of faces per sub-material.
#include "material_draw.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/error.h"

namespace ase {

int SubmaterialOf(const AseMaterial& material, int mtlId) {
    if (material.submaterials.empty()) return 0;
    return mtlId % int(material.submaterials.size());  // ids are never negative (the parser says so)
}

const AseMaterial& MaterialOfRange(const AseMaterial& material, int submaterial) {
    return material.submaterials.empty() ? material : material.submaterials[std::size_t(submaterial)];
}

// Max places a map on the (u, v) of the mesh (v up) this way: about the image's centre it is
// tiled (scaled by the tiling), turned by the angle, and moved by the offset:
//   (u', v') = Rotate(angle) * Scale(tiling) * ((u, v) - centre) + centre - offset.
// The lesson stores (u, 1 - v), so the transform is wrapped in that flip on both sides.
glm::mat3 UvTransform(const AseUvTransform& uv) {
    // GLM's mat3 is column-major: mat3(col0, col1, col2); applied to (u, v, 1).
    auto translate = [](float x, float y) { return glm::mat3(1, 0, 0, 0, 1, 0, x, y, 1); };
    glm::mat3 scale(uv.uTiling, 0, 0, 0, uv.vTiling, 0, 0, 0, 1);
    float c = std::cos(uv.angle), s = std::sin(uv.angle);
    glm::mat3 rotate(c, s, 0, -s, c, 0, 0, 0, 1);
    glm::mat3 flip(1, 0, 0, 0, -1, 0, 0, 1, 1);  // (u, v) -> (u, 1 - v), its own inverse
    glm::mat3 max = translate(0.5f - uv.uOffset, 0.5f - uv.vOffset) * rotate * scale * translate(-0.5f, -0.5f);
    return flip * max * flip;
}

// As asa13 did for the one texture of a material, now for each sub-material too (asa44: and
// its self-illumination and opacity maps, three textures a sub-material).
void MaterialDraw::LoadTextures(const AseFile& file, const std::string& path) {
    Clear();
    textures_.resize(file.materials.size());
    dds_.resize(file.materials.size());
    for (std::size_t i = 0; i < file.materials.size(); ++i) {
        const AseMaterial& top = file.materials[i];
        std::size_t count = top.submaterials.empty() ? 1 : top.submaterials.size();
        textures_[i].resize(3 * count);
        dds_[i].resize(3 * count);
        for (std::size_t k = 0; k < 3 * count; ++k) {
            const AseMaterial& material = MaterialOfRange(top, int(k / 3));
            Texture& texture = textures_[i][k];
            const std::string& bitmap = k % 3 == 0 ? material.bitmap : k % 3 == 1 ? material.selfIllumBitmap : material.opacityBitmap;
            if (bitmap.empty()) continue;
            int line = k % 3 == 0 ? material.bitmapLine : k % 3 == 1 ? material.selfIllumLine : material.opacityLine;
            std::string used;  // asa45: the name in another form (another extension, a DOS short name)
            BitmapSearch search = FindBitmapAnyForm(path, bitmap, used);
            // asa38 (section 3.8): a binary file's bitmaps are beside the text file it was written from.
            if (search.found.empty() && !file.textSource.empty()) search = FindBitmapAnyForm(file.textSource, bitmap, used);
            if (!used.empty()) Warn(path, line, "bitmap \"" + bitmap + "\" is not there; using " + search.found + " (" + used + ")");
            std::string why;
            std::string extension = std::filesystem::path(search.found).extension().string();
            bool dds = extension == ".dds" || extension == ".DDS";  // asa45: a DDS file
            if (dds) dds_[i][k] = std::make_unique<DdsTexture>();
            if (search.found.empty()) {
                why = "not found (looked for " + search.searched + ")";
            } else if (dds ? dds_[i][k]->Load(search.found, path, line, why) : texture.Load(search.found, why)) {
                std::printf("bitmap \"%s\" is %s\n", bitmap.c_str(), search.found.c_str());
                continue;
            } else {
                why = "(found as " + search.found + ") cannot be used: " + why;
                dds_[i][k].reset();
            }
            Warn(path, line, "bitmap \"" + bitmap + "\" " + why + "; showing a checker instead");
            texture.MakeChecker();
        }
    }
}

void MaterialDraw::GroupFaces(const AseFile& file, const AseMesh& mesh, std::vector<std::uint32_t>& indices,
                              const glm::vec3& color) {
    std::vector<Surface>& ranges = ranges_.emplace_back();
    if (mesh.materialRef < 0) {  // no material: the whole mesh in its colour
        Surface surface;
        surface.diffuse = color;
        surface.ambient = color;
        surface.hasVertexColors = !mesh.cfaces.empty();
        ranges.push_back(surface);
        return;
    }
    const AseMaterial& top = file.materials[std::size_t(mesh.materialRef)];
    std::size_t count = top.submaterials.empty() ? 1 : top.submaterials.size();
    // The faces of each sub-material, in file order within it.
    std::vector<std::vector<std::size_t>> facesOf(count);
    for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
        int id = i < mesh.faceMtlIds.size() ? mesh.faceMtlIds[i] : 0;  // (none: every face uses the first)
        facesOf[std::size_t(SubmaterialOf(top, id))].push_back(i);
    }
    std::vector<std::uint32_t> grouped;
    grouped.reserve(indices.size());
    for (std::size_t k = 0; k < count; ++k) {
        if (facesOf[k].empty()) continue;
        const AseMaterial& material = MaterialOfRange(top, int(k));
        Surface surface;
        surface.firstIndex = grouped.size();
        for (std::size_t face : facesOf[k]) grouped.insert(grouped.end(), indices.begin() + long(3 * face), indices.begin() + long(3 * face + 3));
        surface.indexCount = grouped.size() - surface.firstIndex;
        surface.diffuse = glm::vec3(material.diffuse[0], material.diffuse[1], material.diffuse[2]);
        std::size_t ref = std::size_t(mesh.materialRef);
        const Texture* maps = ref < textures_.size() && 3 * k + 2 < textures_[ref].size() ? &textures_[ref][3 * k] : nullptr;
        auto mapped = [&](int which) { return !mesh.tfaces.empty() && maps && !maps[which].Empty() ? &maps[which] : nullptr; };
        surface.texture = mapped(0);
        // asa44: the maps need texture coordinates too; an opacity map replaces the transparency.
        surface.selfIllumMap = mapped(1);
        surface.opacityMap = mapped(2);
        surface.selfIllum = material.selfIllum;
        surface.twoSided = material.twoSided;
        surface.blend = Surface::Blend(material.blend);
        surface.center = RangeCenter(mesh, facesOf[k]);
        for (int which = 0; which < 3 && !mesh.tfaces.empty() && ref < dds_.size() && 3 * k + 2 < dds_[ref].size(); ++which)
            surface.dds[which] = dds_[ref][3 * k + std::size_t(which)].get();  // asa45: a map from a DDS file
        surface.uvTransform = UvTransform(material.uv);
        surface.hasVertexColors = !mesh.cfaces.empty();
        surface.opacity = surface.SeeThroughMap() ? 1.0f : 1.0f - material.transparency;
        surface.ambient = glm::vec3(material.ambient[0], material.ambient[1], material.ambient[2]);
        surface.specular = material.shineStrength * glm::vec3(material.specular[0], material.specular[1], material.specular[2]);
        // Max's glossiness (shine, 0 to 1) as a Blinn exponent: 2 at 0.1, 32 at 0.5, 1024 at 1.
        surface.shininess = std::exp2(10.0f * material.shine);
        ranges.push_back(surface);
    }
    indices = std::move(grouped);
}

void MaterialDraw::Draw(DrawOrder& order, std::size_t index, const GpuMesh& mesh, const glm::mat4& world,
                        float visibility) const {
    for (const Surface& surface : ranges_[index]) order.Add(mesh, world, surface, visibility);  // asa33: lit
}

void MaterialDraw::Clear() {
    textures_.clear();
    dds_.clear();
    ranges_.clear();
}

}  // namespace ase
