// draw_order.h - asa44: the node's visibility, and the draw order: opaque surfaces first, then
// the see-through ones (faded by the visibility, transparent, opacity-mapped, additive) from back to
// front, since each blends with what is drawn behind it and writes no depth. The unit is a surface
// as the step draws it: one mesh's range of one sub-material.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "gpu_mesh.h"
#include "renderer.h"

namespace ase {

// The visibility track's value at `tick` (asa42's FloatAt) as Max takes it: clamped to 0..1, so
// 0 hides the node, 1 shows it (a curve above 1 too), between fades it. No keys: 1.
float VisibilityAt(const AseFloatTrack& track, double tick);
// Every node's: its own times its parent's (Max's "Inherit Visibility", on unless turned off; the
// exporter does not write it). Parents come first.
void NodeVisibilities(const AseFile& file, double tick, std::vector<float>& visibility);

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
