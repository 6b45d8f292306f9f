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

// The largest box side the camera frames: its distance and far plane (a few times this)
// stay inside the float range. A file can hold any float, and a posed box can overflow.
constexpr double kLargestRadius = 1e36;

void OrbitCamera::Frame(const glm::vec3& boxMin, const glm::vec3& boxMax) {
    // In double: a box from -3e38 to 3e38 is finite, its size and centre in float are not.
    auto bounded = [](float v) { return std::isnan(v) ? 0.0 : std::clamp(double(v), -kLargestRadius, kLargestRadius); };
    glm::dvec3 lo(bounded(boxMin.x), bounded(boxMin.y), bounded(boxMin.z));
    glm::dvec3 hi(bounded(boxMax.x), bounded(boxMax.y), bounded(boxMax.z));
    homeTarget_ = glm::vec3((lo + hi) * 0.5);
    radius_ = float(std::clamp(glm::length(hi - lo) * 0.5, 1e-3, kLargestRadius));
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

// Both in double, then to float: normalising an eye-to-target vector longer than about 1e19
// squares it beyond the float range (the matrices themselves stay inside it).
glm::mat4 OrbitCamera::View() const {
    return glm::mat4(glm::lookAtLH(glm::dvec3(Eye()), glm::dvec3(target_), glm::dvec3(0, 1, 0)));
}

glm::mat4 OrbitCamera::Projection(float aspect) const {
    double distance = distance_, radius = radius_;
    double nearPlane = std::max(distance - radius * 4.0, distance * 0.01);
    double farPlane = distance + radius * 4.0;
    return glm::mat4(glm::perspectiveLH_NO(glm::radians(double(kFieldOfView)), double(aspect), nearPlane, farPlane));
}

}  // namespace ase
