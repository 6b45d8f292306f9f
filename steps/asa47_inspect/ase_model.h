// ase_model.h - asa06 (section 1.5): the ASE model behind the IModel interface.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "renderer.h"
#include "common/texture.h"
#include "material_draw.h"
#include "model.h"

namespace ase {

class Animator;  // animation.h

class AseModel : public IModel {
public:
    AseModel();
    ~AseModel() override;
    void Create(const std::string& path) override;
    // asa38 (section 3.8): a model from a file already read (the text's or the binary's).
    void CreateFrom(AseFile file, const std::string& path);
    void Destroy() override;
    void FrameMove(double seconds) override;
    void Render(Renderer& renderer) override;
    glm::vec3 BoundsMin() const override { return boundsMin_; }
    glm::vec3 BoundsMax() const override { return boundsMax_; }
    Timeline SceneTimeline() const override { return file_.scene.Times(); }  // asa23

    // asa36 (section 3.6): what the instances of this model share, read-only.
    const AseFile& File() const { return file_; }
    const Animator& Poser() const { return *animator_; }
    const std::vector<GpuMesh>& Meshes() const { return gpuMeshes_; }
    const MaterialDraw& Materials() const { return materials_; }  // each mesh's ranges of faces
    const std::vector<float>& Visibility() const { return visibility_; }  // asa44: a node's, at currentTick_

private:
    AseFile file_;
    std::vector<GpuMesh> gpuMeshes_;  // one per geometry
    std::vector<glm::vec3> colors_;   // asa12 (section 1.6): one per geometry, so each part can be told apart
    MaterialDraw materials_;          // asa31 (section 3.1): the textures, and each geometry's ranges of faces
    double currentTick_ = 0;  // asa23 (section 2.2): where FrameMove put the model in the scene's time
    std::unique_ptr<Animator> animator_;  // asa25 (section 2.4): every node's world matrix at currentTick_
    std::vector<float> visibility_;       // asa44: every node's visibility at currentTick_
    glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};
};

// asa47: the arrays geometry `mesh` uploads, its indices grouped into `materials`' ranges
// (one per sub-material): what AseModel draws, and what --print-surfaces shows.
void BuildMeshArrays(const AseFile& file, const AseMesh& mesh, MaterialDraw& materials, const glm::vec3& color,
                     std::vector<RenderVertex>& vertices, std::vector<std::uint32_t>& indices);

// asa36 (section 3.6): the creation function, for callers that need the AseModel itself.
std::unique_ptr<AseModel> CreateAseModel(const std::string& path);

}  // namespace ase
