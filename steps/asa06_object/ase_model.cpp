#include "ase_model.h"

#include <cstdint>
#include <utility>

namespace ase {

namespace {
const glm::vec3 kModelColor(0.89f, 0.72f, 0.36f);
}

void AseModel::Create(const std::string& path) {
    mesh_ = LoadAseMesh(path);

    std::vector<RenderVertex> vertices;
    glm::vec3 boxMin(1e30f), boxMax(-1e30f);
    vertices.reserve(mesh_.vertices.size());
    for (const AseVertex& v : mesh_.vertices) {
        glm::vec3 p(v.x, v.y, v.z);  // already Y up: the parser swapped y and z
        vertices.push_back({p});
        boxMin = glm::min(boxMin, p);
        boxMax = glm::max(boxMax, p);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh_.faces.size());
    for (const AseFace& f : mesh_.faces) indices.insert(indices.end(), {std::uint32_t(f.a), std::uint32_t(f.b), std::uint32_t(f.c)});
    gpuMesh_.Upload(std::move(vertices), std::move(indices));
    if (!mesh_.vertices.empty()) {
        boundsMin_ = boxMin;
        boundsMax_ = boxMax;
    }
}

void AseModel::Destroy() { gpuMesh_ = GpuMesh(); }

void AseModel::FrameMove(double /*seconds*/) {}  // a static mesh: nothing moves yet

void AseModel::Render(Renderer& renderer) { renderer.DrawMesh(gpuMesh_, glm::mat4(1.0f), kModelColor); }

std::unique_ptr<IModel> CreateModel(const std::string& path) {
    auto model = std::make_unique<AseModel>();
    model->Create(path);
    return model;
}

}  // namespace ase
