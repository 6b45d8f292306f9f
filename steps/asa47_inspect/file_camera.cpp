// file_camera.cpp - asa46: the view from a camera of the file (ase_camera.cpp reads it).
#include "file_camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"
#include "common/error.h"

namespace ase {

glm::mat4 CameraViewMatrix(const glm::mat4& world) {
    glm::dvec3 eye(world[3]), forward = -glm::dvec3(world[1]), up(world[2]);  // Max's -Z and +Y, read x z y
    // A camera scaled to nothing has no direction: it looks along +z, as the orbit camera's home does.
    if (!(glm::length(forward) > 0) || !(glm::length(glm::cross(forward, up)) > 0)) forward = {0, 0, 1}, up = {0, 1, 0};
    return glm::mat4(glm::lookAtLH(eye, eye + glm::normalize(forward), glm::normalize(up)));
}

float VerticalFov(float horizontalFov, float aspect) {
    return 2.0f * std::atan(std::tan(horizontalFov * 0.5f) / aspect);
}

CameraView ViewFromCamera(const AseCamera& camera, const glm::mat4& world, float aspect, const glm::vec3& boxMin,
                          const glm::vec3& boxMax) {
    CameraView v;
    v.view = CameraViewMatrix(world);
    v.eye = glm::vec3(world[3]);
    double nearPlane = camera.hither, farPlane = camera.yon;
    if (!(nearPlane > 0 && farPlane > nearPlane)) {  // no clip planes in the file: hold the whole box
        glm::dvec3 centre = (glm::dvec3(boxMin) + glm::dvec3(boxMax)) * 0.5;
        double radius = glm::length(glm::dvec3(boxMax) - glm::dvec3(boxMin)) * 0.5;
        farPlane = std::clamp((glm::length(glm::dvec3(v.eye) - centre) + radius) * 1.01, 1e-3, 1e36);
        nearPlane = farPlane * 1e-3;
    }
    v.projection = glm::mat4(glm::perspectiveLH_NO(double(VerticalFov(camera.fov, aspect)), double(aspect), nearPlane, farPlane));
    return v;
}

int FindCamera(const AseFile& file, const std::string& name) {
    std::string names;
    for (size_t i = 0; i < file.cameras.size(); ++i) {
        const std::string& own = file.nodes[size_t(file.cameras[i].node)].name;
        if (own == name) return int(i);
        names += (i > 0 ? ", \"" : "\"") + own + "\"";
    }
    throw UsageError("--camera: the file has no camera \"" + name + "\"; its cameras: " + (names.empty() ? "none" : names));
}

void PrintCameras(const AseFile& file, double frame) {
    Animator animator(file);
    animator.Evaluate(file, file.scene.TickAtFrame(frame));
    const std::vector<glm::mat4>& worlds = animator.Worlds();
    std::printf("%zu cameras\n", file.cameras.size());
    for (const AseCamera& c : file.cameras) {
        const AseNode& node = file.nodes[size_t(c.node)];
        std::printf("  %s: *CAMERA_TYPE %s, fov %.4f (%.1f degrees across, %.1f up a 4:3 window), near %.4f, far %.4f, "
                    "hither %.4f, yon %.4f, tdist %.4f, target %s%s\n",
                    node.name.c_str(), c.typeName.c_str(), c.fov, glm::degrees(c.fov), glm::degrees(VerticalFov(c.fov, 4.0f / 3.0f)),
                    c.nearRange, c.farRange, c.hither, c.yon,
                    c.targetDistance, c.target >= 0 ? ("\"" + file.nodes[size_t(c.target)].name + "\"").c_str() : "(none)",
                    node.track.Empty() && (c.target < 0 || file.nodes[size_t(c.target)].track.Empty()) ? "" : ", animated");
        const glm::mat4& world = worlds[size_t(c.node)];
        glm::vec3 eye(world[3]), forward = glm::normalize(-glm::vec3(world[1])), up = glm::normalize(glm::vec3(world[2]));
        auto r = [](float v) { return double(std::round(v * 1e4f) / 1e4f) + 0.0; };  // no "-0.0000"
        std::printf("    frame %g: eye (%.2f, %.2f, %.2f), looking (%.4f, %.4f, %.4f), up (%.4f, %.4f, %.4f)\n", frame, eye.x,
                    eye.y, eye.z, r(forward.x), r(forward.y), r(forward.z), r(up.x), r(up.y), r(up.z));
        if (c.target < 0) continue;
        glm::vec3 toTarget = glm::vec3(worlds[size_t(c.target)][3]) - eye;
        double off = glm::degrees(std::acos(std::clamp(double(glm::dot(glm::normalize(toTarget), forward)), -1.0, 1.0)));
        std::printf("    target at %.2f, %.2f degrees off the view direction\n", glm::length(toTarget), off);
    }
}

}  // namespace ase
