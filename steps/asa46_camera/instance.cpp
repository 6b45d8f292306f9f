// instance.cpp - asa36 (section 3.6): instances of an original, and a crowd of them.
#include "instance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"
#include "light.h"

namespace ase {

double InstanceClock::SceneSeconds(double seconds, double length) const {
    double t = offset + speed * seconds;
    if (length <= 0) return 0;
    if (t > length) t = loop ? std::fmod(t, length) : length;
    return std::max(t, 0.0);
}

AseInstance::AseInstance(const AseModel& original, const glm::mat4& placement, const InstanceClock& clock)
    : original_(&original), placement_(placement), clock_(clock), pose_(original.File().nodes.size()) {
    FrameMove(0);
}

AseInstance CreateInstance(const AseModel& original, const glm::mat4& placement, const InstanceClock& clock) {
    return AseInstance(original, placement, clock);
}

void AseInstance::FrameMove(double seconds) {
    const AseFile& file = original_->File();
    double tick = file.scene.TickAt(clock_.SceneSeconds(seconds, file.scene.Times().Length()));
    original_->Poser().EvaluateInto(file, tick, pose_.data());  // the shared tracks, this instance's pose
    NodeVisibilities(file, tick, visibility_);  // asa44
}

void AseInstance::Render(DrawOrder& order) const {
    const AseFile& file = original_->File();
    for (size_t i = 0; i < original_->Meshes().size(); ++i) {
        const size_t node = size_t(file.geometries[i].node);
        original_->Materials().Draw(order, i, original_->Meshes()[i], placement_ * pose_[node], visibility_[node]);
    }
}

void Crowd::Create(const std::string& path) {
    original_ = CreateAseModel(path);  // the original: read, its arrays built, once
    const glm::vec3 lo = original_->BoundsMin(), hi = original_->BoundsMax();
    const glm::vec3 size = hi - lo;
    const int count = std::max(options_.count, 1);
    const int columns = int(std::ceil(std::sqrt(double(count))));
    const int rows = (count + columns - 1) / columns;
    const float spacing = 1.25f * std::max(std::max(size.x, size.z), 1e-3f);
    const double length = original_->SceneTimeline().Length();
    instances_.clear();
    instances_.reserve(size_t(count));
    boundsMin_ = glm::vec3(1e30f);
    boundsMax_ = glm::vec3(-1e30f);
    for (int i = 0; i < count; ++i) {
        // The grid is centred on the original's place: one instance stands where the original does.
        glm::vec3 cell((i % columns - (columns - 1) * 0.5f) * spacing, 0.0f, (i / columns - (rows - 1) * 0.5f) * spacing);
        InstanceClock clock;
        if (!options_.phaseZero) clock.offset = std::fmod(i * 0.6180339887, 1.0) * length;  // spread evenly over the scene
        instances_.push_back(CreateInstance(*original_, glm::translate(glm::mat4(1.0f), cell), clock));
        boundsMin_ = glm::min(boundsMin_, lo + cell);
        boundsMax_ = glm::max(boundsMax_, hi + cell);
    }
    if (count > 1)
        std::printf("%d instances on a %d x %d grid, %s: %zu bytes each of their own\n", count, columns, rows,
                    options_.instanced ? "instanced draws" : "one draw per mesh per instance", instances_.front().Bytes());
}

void Crowd::Destroy() {
    instances_.clear();  // the instances go; the original is untouched until it goes itself
    worldsBuffer_.reset();
    if (original_) original_->Destroy();
}

void Crowd::FrameMove(double seconds) {
    for (AseInstance& instance : instances_) instance.FrameMove(seconds);
}

void Crowd::Render(Renderer& renderer) {
    // asa35 (section 3.5): the lights where the first instance's pose puts them (placed with it).
    if (!instances_.empty()) {
        std::vector<glm::mat4> worlds(instances_.front().Pose().begin(), instances_.front().Pose().end());
        for (glm::mat4& w : worlds) w = instances_.front().Placement() * w;
        renderer.SetLights(SceneLights(original_->File(), worlds), glm::vec3(kAmbientLight));
    }
    DrawOrder order(renderer);  // asa44: the see-through parts last, from back to front
    if (!options_.instanced) {
        for (const AseInstance& instance : instances_) instance.Render(order);
        order.DrawSeeThrough();
        return;
    }
    // Instanced: every instance's matrix for mesh 0, then mesh 1, ... in one buffer, sent once a frame.
    const AseFile& file = original_->File();
    const size_t meshes = original_->Meshes().size(), n = instances_.size();
    worlds_.resize(meshes * n);
    for (size_t m = 0; m < meshes; ++m) {
        const size_t node = size_t(file.geometries[m].node);
        for (size_t k = 0; k < n; ++k) worlds_[m * n + k] = instances_[k].Placement() * instances_[k].Pose()[node];
    }
    if (!worldsBuffer_) worldsBuffer_ = std::make_unique<InstanceBuffer>();
    worldsBuffer_->Upload(worlds_);
    for (size_t m = 0; m < meshes; ++m) {
        const size_t node = size_t(file.geometries[m].node);
        bool shown = std::all_of(instances_.begin(), instances_.end(), [&](auto& i) { return i.Visibility()[node] >= 1.0f; });
        for (const Surface& range : original_->Materials().Ranges(m)) {  // asa31: a draw per sub-material; asa33: lit
            if (shown && !range.SeeThrough()) {
                renderer.DrawLitInstanced(original_->Meshes()[m], *worldsBuffer_, m * n * sizeof(glm::mat4), n, range);
                continue;
            }
            // asa44: a see-through or faded range, instance by instance, sorted with the others.
            for (size_t k = 0; k < n; ++k) order.Add(original_->Meshes()[m], worlds_[m * n + k], range, instances_[k].Visibility()[node]);
        }
    }
    order.DrawSeeThrough();
}

std::size_t Crowd::MeshGpuBytes() const {
    std::size_t bytes = 0;
    for (const GpuMesh& mesh : original_->Meshes()) bytes += mesh.GpuBytes();
    return bytes;
}

// The original's buffers (vertices, triangles, wireframe edges: three per mesh) once, whatever the count.
void Crowd::PrintGpuSummary() const {
    if (Instances().size() > 1 && MeshGpuBytes() > 0)
        std::printf("GPU: %zu meshes in %zu buffers, %zu bytes, for any number of instances; %s\n",
                    Original().Meshes().size(), 3 * Original().Meshes().size(), MeshGpuBytes(),
                    InstanceGpuBytes() > 0
                        ? ("1 instance buffer of " + std::to_string(InstanceGpuBytes()) + " bytes (64 per instance per mesh)").c_str()
                        : "no instance buffer (one draw per mesh per instance)");
}

}  // namespace ase
