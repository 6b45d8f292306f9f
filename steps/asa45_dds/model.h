// model.h - asa06 (section 1.5): the model interface.
//
// The test driver should not care what kind of model it shows. Every model offers
// the same four operations, and one creation function makes the model for a
// file (here always an AseModel; a viewer of several formats would choose here). Later lessons change what a model does inside (many objects,
// textures, animation) without touching the driver.
#pragma once

#include <memory>
#include <string>

#include <glm/glm.hpp>

#include "renderer.h"
#include "common/timeline.h"

namespace ase {

class IModel {
public:
    virtual ~IModel() = default;
    virtual void Create(const std::string& path) = 0;  // load the file and build GPU buffers; throws InputError
    virtual void Destroy() = 0;                        // release the GPU buffers
    virtual void FrameMove(double seconds) = 0;        // bring the model to a time
    virtual void Render(Renderer& renderer) = 0;       // draw it

    virtual glm::vec3 BoundsMin() const = 0;  // the box the camera frames
    virtual glm::vec3 BoundsMax() const = 0;
    // asa23: the scene's frames and their rate, for the driver's clock.
    virtual Timeline SceneTimeline() const = 0;
};

// The creation function: makes the model for an .ASE file and calls its Create.
std::unique_ptr<IModel> CreateModel(const std::string& path);

}  // namespace ase
