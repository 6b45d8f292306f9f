// draw_order.h - asa44: opaque surfaces first, then the see-through ones from back to front.
// A see-through surface (faded by its node's visibility, transparent, opacity-mapped, additive)
// blends with what is drawn behind it and writes no depth, so what is behind must come first.
// The unit is a surface as the step draws it: one mesh's range of one sub-material.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "gpu_mesh.h"
#include "renderer.h"

namespace ase {

// The centre of the box around the corners of `faces`, in the mesh's space.
glm::vec3 RangeCenter(const AseMesh& mesh, const std::vector<std::size_t>& faces);

class DrawOrder {
public:
    explicit DrawOrder(Renderer& renderer) : renderer_(renderer) {}
    // An opaque surface is drawn now, a hidden one (visibility 0) never; a see-through one, its
    // opacity times `visibility`, waits for DrawSeeThrough.
    void Add(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface, float visibility);
    // The waiting surfaces, the farthest from the camera (to its centre) first.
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
