// draw_order.cpp - asa44: the visibility, and the draw order of opaque and see-through surfaces.
#include "draw_order.h"

#include <algorithm>
#include <cmath>

#include "animation.h"

namespace ase {

float VisibilityAt(const AseFloatTrack& track, double tick) {
    float value = FloatAt(track, tick);
    return value > 0.0f ? std::min(value, 1.0f) : 0.0f;  // (and a NaN of a broken curve: hidden)
}

void NodeVisibilities(const AseFile& file, double tick, std::vector<float>& visibility) {
    visibility.resize(file.nodes.size());
    for (size_t i = 0; i < file.nodes.size(); ++i) {
        const AseNode& node = file.nodes[i];
        float inherited = node.parent >= 0 && size_t(node.parent) < i ? visibility[size_t(node.parent)] : 1.0f;
        visibility[i] = inherited * VisibilityAt(node.visibility, tick);
    }
}

glm::vec3 RangeCenter(const AseMesh& mesh, const std::vector<std::size_t>& faces) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (std::size_t face : faces) {
        const AseFace& f = mesh.faces[face];
        for (int corner : {f.a, f.b, f.c}) {
            const AseVertex& v = mesh.vertices[std::size_t(corner)];  // checked by the parser
            lo = glm::min(lo, glm::vec3(v.x, v.y, v.z));
            hi = glm::max(hi, glm::vec3(v.x, v.y, v.z));
        }
    }
    return faces.empty() ? glm::vec3(0.0f) : (lo + hi) * 0.5f;
}

void DrawOrder::Add(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface, float visibility) {
    if (visibility <= 0.0f) return;  // hidden: Max does not draw it at all
    if (!surface.SeeThrough() && visibility >= 1.0f) {
        renderer_.DrawLit(mesh, world, surface);
        return;
    }
    Waiting w{&mesh, world, surface, 0.0f};
    w.surface.opacity *= visibility;
    w.distance = glm::length(glm::vec3(world * glm::vec4(surface.center, 1.0f)) - renderer_.Eye());
    if (std::isnan(w.distance)) w.distance = 0.0f;  // (a file's absurd sizes): the sort needs an order
    waiting_.push_back(w);
}

void DrawOrder::DrawSeeThrough() {
    // Stable: two surfaces at the same distance keep the order they were given in.
    std::stable_sort(waiting_.begin(), waiting_.end(),
                     [](const Waiting& a, const Waiting& b) { return a.distance > b.distance; });
    for (const Waiting& w : waiting_) renderer_.DrawLit(*w.mesh, w.world, w.surface);
    waiting_.clear();
}

}  // namespace ase
