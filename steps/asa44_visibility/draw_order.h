// draw_order.h - asa44: opaque parts first, then the see-through ones from back to front.
//
// A see-through part (faded by its visibility, a transparent material, an opacity map, additive
// or subtractive) blends with what is already drawn behind it and writes no depth, so what lies
// behind it must be drawn before it. Opaque parts are drawn at once; see-through ones wait, and
// at the end are drawn sorted by the distance from the camera to their centre, the farthest
// first. The unit is a surface: one mesh's range of one sub-material, as the step draws them.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "gpu_mesh.h"
#include "renderer.h"

namespace ase {

// The centre of the box around the corners of `faces` (in the mesh's own space).
glm::vec3 RangeCenter(const AseMesh& mesh, const std::vector<std::size_t>& faces);

class DrawOrder {
public:
    explicit DrawOrder(Renderer& renderer) : renderer_(renderer) {}
    // Draws an opaque surface now; keeps a see-through one (its opacity times `visibility`) for
    // DrawSeeThrough. A hidden one (visibility 0) is not drawn.
    void Add(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface, float visibility);
    // The see-through surfaces kept, from the farthest to the nearest; then none is kept.
    void DrawSeeThrough();

private:
    struct Waiting {
        const GpuMesh* mesh;
        glm::mat4 world;
        Surface surface;
        float distance;
    };
    Renderer& renderer_;
    std::vector<Waiting> waiting_;
};

}  // namespace ase
