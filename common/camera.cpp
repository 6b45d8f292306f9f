#include "common/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace ase {
namespace {
constexpr float kHomeYaw = -40.0f;   // degrees: a three-quarter view from the front left
constexpr float kHomePitch = 30.0f;  // looking slightly down
constexpr float kFieldOfView = 45.0f;
}  // namespace

void OrbitCamera::Frame(const glm::vec3& boxMin, const glm::vec3& boxMax) {
    homeTarget_ = (boxMin + boxMax) * 0.5f;
    radius_ = std::max(glm::length(boxMax - boxMin) * 0.5f, 1e-3f);
    Reset();
}

void OrbitCamera::Reset() {
    target_ = homeTarget_;
    yaw_ = kHomeYaw;
    pitch_ = kHomePitch;
    // The bounding sphere fits the vertical field of view with a little margin.
    distance_ = radius_ / std::sin(glm::radians(kFieldOfView * 0.5f)) * 1.1f;
}

void OrbitCamera::Orbit(float yawDegrees, float pitchDegrees) {
    yaw_ = std::fmod(yaw_ + yawDegrees, 360.0f);
    pitch_ = std::clamp(pitch_ + pitchDegrees, -89.0f, 89.0f);
}

void OrbitCamera::Zoom(float factor) {
    distance_ = std::clamp(distance_ * factor, radius_ * 0.05f, radius_ * 100.0f);
}

void OrbitCamera::Pan(float rightUnits, float upUnits) {
    glm::mat4 view = View();
    glm::vec3 right(view[0][0], view[1][0], view[2][0]);
    glm::vec3 up(view[0][1], view[1][1], view[2][1]);
    target_ += (right * rightUnits + up * upUnits) * radius_;
}

glm::vec3 OrbitCamera::Eye() const {
    float yaw = glm::radians(yaw_), pitch = glm::radians(pitch_);
    // Left-handed, +z into the screen: yaw 0 puts the eye on -z, looking towards +z.
    glm::vec3 offset(std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch));
    return target_ + offset * distance_;
}

glm::mat4 OrbitCamera::View() const {
    return glm::lookAtLH(Eye(), target_, glm::vec3(0, 1, 0));
}

glm::mat4 OrbitCamera::Projection(float aspect) const {
    float nearPlane = std::max(distance_ - radius_ * 4.0f, distance_ * 0.01f);
    float farPlane = distance_ + radius_ * 4.0f;
    return glm::perspectiveLH_NO(glm::radians(kFieldOfView), aspect, nearPlane, farPlane);
}

}  // namespace ase
