// light.h - asa35 (section 3.5): the scene's lights at the current pose, for the renderer.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "renderer.h"

namespace ase {

// The ambient light every lit picture has: Max's *SCENE_AMBIENT_STATIC is black in most files,
// which leaves the side away from the lights black; this grey keeps it readable.
constexpr float kAmbientLight = 0.2f;

// Each *LIGHTOBJECT that is on, placed by its node's world matrix at this pose (`worlds`, one a
// node: so a light with tracks moves). A light shines along its local -Z axis (Max's), which
// is (0, -1, 0) in the lesson's axes. A file without lights gets one head light, at the eye.
std::vector<Light> SceneLights(const AseFile& file, const std::vector<glm::mat4>& worlds);

// The diffuse amount a light gives a surface point, max(n . l, 0) (what the lit shader
// computes before the specular term), for the tests: normal and vector in world space.
float Lambert(const glm::vec3& normal, const glm::vec3& toLight);

}  // namespace ase
