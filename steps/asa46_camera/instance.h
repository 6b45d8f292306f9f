// instance.h - asa36 (section 3.6): one original, many instances.
//
// The original names the management of instances among what is left after its track
// chapter (the start of its section 2.4). A model's original (geometry, materials, textures,
// tracks, GPU buffers: an AseModel) is loaded once; an instance holds only what
// differs between two copies of it in a scene: where it stands (its placement),
// where it is in its animation (its clock) and the pose that gives (a world matrix
// per node). Instances are made by a creation function from an original, as the
// original's LcAse_Create makes models, and go away without touching it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ase_model.h"
#include "renderer.h"
#include "model.h"

namespace ase {

// An instance's own time: scene seconds = offset + speed * the driver's seconds; past
// the scene's end it starts again (loop) or holds the last frame.
struct InstanceClock {
    double offset = 0;  // where in the scene it is at the driver's time 0 (its phase), in seconds
    double speed = 1;   // scene seconds a driver second
    bool loop = true;
    double SceneSeconds(double seconds, double length) const;
};

class AseInstance {
public:
    const glm::mat4& Placement() const { return placement_; }
    const InstanceClock& Clock() const { return clock_; }
    // A world matrix a node of the original: its animated world at the instance's time, in
    // the original's own space (drawing puts it in place: Placement() * Pose()[node]).
    const std::vector<glm::mat4>& Pose() const { return pose_; }
    const std::vector<float>& Visibility() const { return visibility_; }  // asa44: a node's, at its time
    // The pose update: the instance's time from the driver's, then its pose.
    void FrameMove(double seconds);
    // Draws the original's meshes with this pose: one draw a mesh (the simple way); asa44: the
    // see-through ones kept in `order`.
    void Render(DrawOrder& order) const;
    // The memory this instance holds of its own (the object and its pose).
    std::size_t Bytes() const { return sizeof(*this) + pose_.capacity() * sizeof(glm::mat4); }

private:
    friend AseInstance CreateInstance(const AseModel& original, const glm::mat4& placement, const InstanceClock& clock);
    AseInstance(const AseModel& original, const glm::mat4& placement, const InstanceClock& clock);
    const AseModel* original_;  // not owned: the original outlives its instances
    glm::mat4 placement_;
    InstanceClock clock_;
    std::vector<glm::mat4> pose_;
    std::vector<float> visibility_;
};

// The creation function for instances: an instance of `original`, posed at its clock's time 0.
AseInstance CreateInstance(const AseModel& original, const glm::mat4& placement, const InstanceClock& clock);

// A crowd: the model of a file loaded once and shown `count` times on a grid, each instance
// at its own phase (phaseZero: all at the same one). Drawn per instance (one draw per mesh
// per instance) or instanced (one draw per range of faces, the matrices in one GPU buffer).
struct CrowdOptions {
    int count = 1;
    bool instanced = true;
    bool phaseZero = false;
};
class Crowd : public IModel {
public:
    explicit Crowd(CrowdOptions options) : options_(options) {}
    void Create(const std::string& path) override;
    void Destroy() override;
    void FrameMove(double seconds) override;
    void Render(Renderer& renderer) override;
    glm::vec3 BoundsMin() const override { return boundsMin_; }
    glm::vec3 BoundsMax() const override { return boundsMax_; }
    Timeline SceneTimeline() const override { return original_->SceneTimeline(); }

    const AseModel& Original() const { return *original_; }
    const std::vector<AseInstance>& Instances() const { return instances_; }
    // GPU memory: the original's buffers (once, whatever the count) and the instance buffer.
    std::size_t MeshGpuBytes() const;
    std::size_t InstanceGpuBytes() const { return worldsBuffer_ ? worldsBuffer_->GpuBytes() : 0; }
    // What the crowd cost on the GPU, a line on stdout when it has more than one instance
    // (main.cpp prints it in Destroy, after the draws: the instance buffer is made on the first).
    void PrintGpuSummary() const;

private:
    CrowdOptions options_;
    std::unique_ptr<AseModel> original_;
    std::vector<AseInstance> instances_;
    std::vector<glm::mat4> worlds_;                 // the instanced draw's matrices, mesh by mesh
    std::unique_ptr<InstanceBuffer> worldsBuffer_;  // made on the first instanced draw
    glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};
};

}  // namespace ase
