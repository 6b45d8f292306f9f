#include "ase_model.h"

#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <utility>

#include "animation.h"
#include "binary_format.h"
#include "common/error.h"
#include "light.h"
#include "normals.h"

namespace ase {

namespace {
// asa12 (section 1.6): a part without its own *WIREFRAME_COLOR takes the next colour of this list.
const glm::vec3 kPartColors[] = {{0.89f, 0.72f, 0.36f}, {0.45f, 0.66f, 0.86f}, {0.80f, 0.42f, 0.38f},
                                 {0.52f, 0.76f, 0.47f}, {0.74f, 0.56f, 0.82f}, {0.90f, 0.85f, 0.55f},
                                 {0.45f, 0.78f, 0.74f}, {0.86f, 0.60f, 0.70f}};
}

namespace {
// asa12 (section 1.6): what the model is made of, one line a part (the first 30 of them).
void PrintParts(const AseFile& file) {
    size_t vertices = 0, faces = 0;
    for (const AseMesh& mesh : file.geometries) vertices += mesh.vertices.size(), faces += mesh.faces.size();
    std::printf("%zu geometries, %zu vertices, %zu faces\n", file.geometries.size(), vertices, faces);
    for (size_t i = 0; i < file.geometries.size() && i < 30; ++i) {
        const AseMesh& mesh = file.geometries[i];
        std::printf("  %3zu  %-24s %6zu vertices %6zu faces%s\n", i, mesh.nodeName.c_str(), mesh.vertices.size(),
                    mesh.faces.size(), mesh.hasWireColor ? "  (own colour)" : "");
    }
    if (file.geometries.size() > 30) std::printf("  ... and %zu more\n", file.geometries.size() - 30);
}

// asa25 (section 2.4): a model that moves needs a box that holds all its poses, so the
// camera sees all of it: each mesh's local box, posed at 16 times of the scene.
void GrowBoxOverPoses(const AseFile& file, Animator& animator, glm::vec3& boxMin, glm::vec3& boxMax) {
    const AseScene& scene = file.scene;
    std::vector<std::pair<glm::vec3, glm::vec3>> localBoxes;  // each mesh's, found once
    for (const AseMesh& mesh : file.geometries) {
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const AseVertex& v : mesh.vertices) lo = glm::min(lo, glm::vec3(v.x, v.y, v.z)), hi = glm::max(hi, glm::vec3(v.x, v.y, v.z));
        localBoxes.emplace_back(lo, hi);
    }
    for (int i = 0; i <= 16; ++i) {
        double frame = scene.firstFrame + (double(scene.lastFrame) - scene.firstFrame) * i / 16.0;
        animator.Evaluate(file, scene.TickAtFrame(frame));
        for (size_t m = 0; m < file.geometries.size(); ++m) {
            const AseMesh& mesh = file.geometries[m];
            if (mesh.vertices.empty()) continue;
            const auto& [lo, hi] = localBoxes[m];
            for (int corner = 0; corner < 8; ++corner) {
                glm::vec3 c(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
                glm::vec3 p(animator.Worlds()[size_t(mesh.node)] * glm::vec4(c, 1.0f));
                boxMin = glm::min(boxMin, p);
                boxMax = glm::max(boxMax, p);
            }
        }
    }
}

}  // namespace

AseModel::AseModel() = default;
AseModel::~AseModel() { Destroy(); }

void AseModel::Create(const std::string& path) { CreateFrom(LoadAseFile(path), path); }

void AseModel::CreateFrom(AseFile file, const std::string& path) {
    file_ = std::move(file);
    animator_ = std::make_unique<Animator>(file_);
    PrintParts(file_);
    materials_.LoadTextures(file_, path);  // asa31: every sub-material's too

    // One vertex and index buffer per geometry, as the lesson keeps one per GEOMOBJECT.
    glm::vec3 boxMin(1e30f), boxMax(-1e30f);
    gpuMeshes_.clear();
    colors_.clear();
    for (const AseMesh& mesh : file_.geometries) {
        std::vector<RenderVertex> vertices;
        std::vector<std::uint32_t> indices;
        indices.reserve(3 * mesh.faces.size());
        // asa33 (section 3.3): one builder for every mesh: a render vertex for each different
        // position, texture vertex, colour and normal of a corner (normals.cpp). It replaces
        // asa13's texture split and asa32's colour arrays.
        BuildLitArrays(mesh, CornerNormals(mesh), vertices, indices);
        const glm::mat4& world = file_.nodes[size_t(mesh.node)].tmWorld;  // the box is the world's
        for (const AseVertex& v : mesh.vertices) {
            glm::vec3 p(world * glm::vec4(v.x, v.y, v.z, 1.0f));
            boxMin = glm::min(boxMin, p);
            boxMax = glm::max(boxMax, p);
        }

        // Without a material: Max's object colour, or the next of the palette. asa31: with one,
        // each sub-material's range of faces has its own colour or map (material_draw.cpp).
        glm::vec3 color = kPartColors[colors_.size() % std::size(kPartColors)];
        if (mesh.hasWireColor) color = glm::vec3(mesh.wireColor[0], mesh.wireColor[1], mesh.wireColor[2]);
        colors_.push_back(color);
        materials_.GroupFaces(file_, mesh, indices, color);
        gpuMeshes_.emplace_back().Upload(std::move(vertices), std::move(indices));
    }
    GrowBoxOverPoses(file_, *animator_, boxMin, boxMax);
    animator_->Evaluate(file_, file_.scene.TickAt(0));
    NodeVisibilities(file_, file_.scene.TickAt(0), visibility_);  // asa44
    if (boxMin.x <= boxMax.x) {
        boundsMin_ = boxMin;
        boundsMax_ = boxMax;
    }
}

void AseModel::Destroy() {
    gpuMeshes_.clear();
    colors_.clear();
    materials_.Clear();
}

// asa23 (section 2.2): the model keeps the scene's time, in ticks; asa25 (section 2.4): and poses
// every node for it.
void AseModel::FrameMove(double seconds) {
    currentTick_ = file_.scene.TickAt(seconds);
    if (animator_) animator_->Evaluate(file_, currentTick_);
    NodeVisibilities(file_, currentTick_, visibility_);  // asa44
}

void AseModel::Render(Renderer& renderer) {
    // asa35 (section 3.5): the lights where the pose puts them (a head light when there are none).
    renderer.SetLights(SceneLights(file_, animator_->Worlds()), glm::vec3(kAmbientLight));
    DrawOrder order(renderer);  // asa44: the see-through parts last, from back to front
    for (size_t i = 0; i < gpuMeshes_.size(); ++i) {
        // asa22 (section 2.1): the vertices are in local space: draw them with the node's world
        // matrix; asa25 (section 2.4): the animated one. asa31 (section 3.1): a range of faces
        // a sub-material, each with its own colour or map.
        const size_t node = size_t(file_.geometries[i].node);
        materials_.Draw(order, i, gpuMeshes_[i], animator_->Worlds()[node], visibility_[node]);
    }
    order.DrawSeeThrough();
}

// asa38 (section 3.8): the one place models are made (LcAse_Create's) reads either kind of file.
std::unique_ptr<AseModel> CreateAseModel(const std::string& path) {
    auto model = std::make_unique<AseModel>();
    model->CreateFrom(LoadModelFile(path), path);
    return model;
}

std::unique_ptr<IModel> CreateModel(const std::string& path) { return CreateAseModel(path); }

}  // namespace ase
