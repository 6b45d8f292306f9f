// file_camera.h - asa46: the view from one of the file's cameras, at the current pose.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "ase_data.h"

namespace ase {

struct CameraView {
    glm::mat4 view{1.0f}, projection{1.0f};
    glm::vec3 eye{0.0f};
};

// The view matrix of a camera whose node has this world matrix (the lesson's axes): the eye at
// its position, looking down its local -Z (Max's; (0, -1, 0) in the lesson's axes) with its
// local +Y (Max's; (0, 0, 1) here) up. A target camera's matrix already looks at its target.
glm::mat4 CameraViewMatrix(const glm::mat4& world);

// Max's *CAMERA_FOV is the horizontal field of view: the vertical one of a window of this aspect
// (width / height), as glm::perspectiveLH_NO wants it: 2 atan(tan(horizontal / 2) / aspect).
float VerticalFov(float horizontalFov, float aspect);

// The whole view from `camera`, its node at `world`. The clip planes are *CAMERA_HITHER and
// *CAMERA_YON when the file has them; else the far plane just holds the scene's box and the near
// one is a thousandth of it.
CameraView ViewFromCamera(const AseCamera& camera, const glm::mat4& world, float aspect, const glm::vec3& boxMin,
                          const glm::vec3& boxMax);

// --camera NAME: the index in file.cameras of the camera of that name; a UsageError naming the file's cameras if none.
int FindCamera(const AseFile& file, const std::string& name);

// --print-cameras: each camera's settings, and where it is and looks at `frame`.
void PrintCameras(const AseFile& file, double frame);

}  // namespace ase
