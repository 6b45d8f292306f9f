// light.cpp - asa35 (section 3.5): the scene's lights at the current pose.
#include "light.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "animation.h"
#include "inspect.h"

namespace ase {

std::vector<Light> SceneLights(const AseFile& file, const std::vector<glm::mat4>& worlds) {
    std::vector<Light> lights;
    for (const AseLight& light : file.lights) {
        if (!light.on || light.node < 0) continue;
        const glm::mat4& world = worlds[std::size_t(light.node)];
        Light l;
        l.color = light.color * light.intensity;
        l.position = glm::vec3(world[3]);
        l.direction = glm::mat3(world) * glm::vec3(0, -1, 0);
        if (glm::length(l.direction) <= 0) l.direction = glm::vec3(0, -1, 0);
        l.kind = light.type == AseLight::kDirectional ? Light::kDirectional : light.type == AseLight::kSpot ? Light::kSpot : Light::kOmni;
        if (l.kind == Light::kSpot) {
            if (light.falloff <= 0) {
                l.kind = Light::kOmni;  // a spot with no cone (anim2's "Sky01"): light all round
            } else {
                // Full cone angles in degrees; the shader compares cosines of the half angles.
                l.falloffCos = std::cos(glm::radians(light.falloff * 0.5f));
                l.hotspotCos = std::cos(glm::radians(std::min(light.hotspot, light.falloff) * 0.5f));
                if (l.hotspotCos <= l.falloffCos) l.hotspotCos = l.falloffCos + 1e-4f;
            }
        }
        lights.push_back(l);
    }
    if (lights.empty()) {
        Light head;
        head.kind = Light::kHead;
        lights.push_back(head);
    }
    return lights;
}

float Lambert(const glm::vec3& normal, const glm::vec3& toLight) {
    return std::max(glm::dot(glm::normalize(normal), glm::normalize(toLight)), 0.0f);
}

// asa35 --print-lights: the file's lights and where they are at frame 0.
void PrintLights(const AseFile& file) {
    static const char* kKinds[] = {"omni", "spot", "directional", "head light"};
    Animator animator(file);
    animator.Evaluate(file, file.scene.TickAt(0));
    std::printf("%zu lights\n", file.lights.size());
    for (const AseLight& l : file.lights)
        std::printf("  %s: *LIGHT_TYPE %s, colour %.4f %.4f %.4f, intensity %.4f, hotspot %.1f, falloff %.1f%s%s\n",
                    file.nodes[size_t(l.node)].name.c_str(), l.typeName.c_str(), l.color.r, l.color.g, l.color.b,
                    l.intensity, l.hotspot, l.falloff, l.on ? "" : " (off)",
                    file.nodes[size_t(l.node)].track.Empty() ? "" : ", animated");
    for (const Light& l : SceneLights(file, animator.Worlds()))
        std::printf("  drawn as %s at (%.2f, %.2f, %.2f) towards (%.4f, %.4f, %.4f), colour %.4f %.4f %.4f\n",
                    kKinds[l.kind], l.position.x, l.position.y, l.position.z, l.direction.x, l.direction.y,
                    l.direction.z, l.color.r, l.color.g, l.color.b);
}

}  // namespace ase
