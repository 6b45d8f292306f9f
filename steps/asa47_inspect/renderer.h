// renderer.h - asa04 (section 1.4): how the test driver draws a triangle mesh.
//
// Render calls BeginScene with the framework's camera, draws each GpuMesh with a
// world matrix and a colour, and calls EndScene. The shaders are shaders/mesh.vert
// and shaders/mesh.frag beside this file (the build puts them into the program as
// strings).
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "common/app.h"
#include "common/gl.h"
#include "gpu_mesh.h"
#include "common/texture.h"
#include "dds.h"

namespace ase {

// asa31: what one range of a mesh's triangles is drawn with.
struct Surface {
    std::size_t firstIndex = 0, indexCount = 0;  // the range of the mesh's indices (count 0: all)
    glm::vec3 diffuse{0.8f};          // the colour where there is no texture
    const Texture* texture = nullptr; // replaces the diffuse colour
    glm::mat3 uvTransform{1.0f};      // the texture is sampled at uvTransform * (u, v, 1)
    bool hasVertexColors = false;     // the mesh's vertices carry colours of their own
    float opacity = 1.0f;             // 1 - transparency (below 1: blended)
    // asa35, for DrawLit: Blinn-Phong.
    glm::vec3 ambient{0.0f};          // the colour in ambient light
    glm::vec3 specular{0.0f};         // the highlight's colour (already times its strength)
    float shininess = 1.0f;           // the highlight's exponent
    // asa44: both sides drawn; lit by itself (0 to 1, or per pixel by a map's brightness); the
    // opacity map's brightness times `opacity`; how it is blended; where it is, for the draw order.
    bool twoSided = false;
    float selfIllum = 0.0f;
    const Texture* selfIllumMap = nullptr;
    const Texture* opacityMap = nullptr;
    enum Blend { kFilter, kSubtractive, kAdditive } blend = kFilter;  // as AseMaterial::Blend
    glm::vec3 center{0.0f};           // the centre of the range's box, in the mesh's space
    // asa45: a DDS file's texture for the diffuse, self-illumination and opacity map, instead of the Texture.
    const DdsTexture* dds[3] = {};
    bool SeeThroughMap() const { return opacityMap != nullptr || dds[2] != nullptr; }
    bool SeeThrough() const { return opacity < 1.0f || SeeThroughMap(); }
};

// asa35: a light, in world space.
struct Light {
    enum Kind { kOmni, kSpot, kDirectional, kHead } kind = kOmni;  // kHead: at the eye
    glm::vec3 color{1.0f};          // colour times intensity
    glm::vec3 position{0.0f};       // omni and spot
    glm::vec3 direction{0, -1, 0};  // spot and directional: the way the light travels
    float hotspotCos = 1.0f, falloffCos = 0.0f;  // spot: full inside the hotspot, none outside the falloff
};

// The scene pass. The shader program is built on the first BeginScene (it needs the
// GL context) and given back by Release.
class Renderer {
public:
    Renderer() = default;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    ~Renderer() { Release(); }

    // frame.wireframe: meshes are drawn as their triangle edges (lines), on the desktop
    // and in WebGL 2 alike (which has no glPolygonMode); hidden edges show too.
    void BeginScene(const Frame& frame);
    // asa31: a range of the mesh with its own colour or texture (asa32: texture placement
    // and vertex colours, shown when showVertexColors is set).
    void DrawSurface(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    // asa36: `count` copies of the mesh in one draw, the world matrix of copy i at byte
    // offset + 64 i of `worlds` (the same shading; shaders/instanced.vert reads the matrix
    // per instance instead of from a uniform, built on the first call).
    void DrawSurfaceInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                              const Surface& surface);
    // asa35: per-pixel Blinn-Phong (shaders/lit.frag) from the vertex normals and the lights
    // of SetLights (DrawSurface instead while flatShading is set).
    void SetLights(const std::vector<Light>& lights, const glm::vec3& ambientLight);
    void DrawLit(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    void DrawLitInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                          const Surface& surface);
    void EndScene();
    void Release();  // the GL objects, while the context still exists
    glm::vec3 Eye() const { return eye_; }  // asa44: the camera's place, for the draw order

    bool showVertexColors = false;  // asa32: vertex colours instead of the material's (a step option)
    bool flatShading = false;       // asa33: the viewer's toggle (key N, or --flat)

private:
    struct Program {
        GLuint id = 0;
        GLint world = -1, viewProj = -1, eye = -1, color = -1, textured = -1, uvTransform = -1, vertexColors = -1,
              opacity = -1;
        // asa33: the normal matrix; asa35: the material and the lights.
        GLint normalMatrix = -1, ambient = -1, specular = -1, shininess = -1, ambientLight = -1, lightCount = -1,
              lightKind = -1, lightColor = -1, lightPosition = -1, lightDirection = -1, lightCone = -1;
        GLint selfIllum = -1, selfIllumMapped = -1, opacityMapped = -1;  // asa44
    };
    static Program Build(const char* vertexSource, const char* fragmentSource);
    void Use(const Program& program);
    bool ApplySurface(const Program& program, const Surface& surface);
    void Draw(const Program& program, const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    void DrawInstanced(const Program& program, const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset,
                       std::size_t count, const Surface& surface);
    bool IsLit(const Program& program) const { return &program == &lit_ || &program == &litInstanced_; }
    Program flat_, instanced_;  // instanced_: asa36's variant
    Program lit_, litInstanced_;  // asa33: with lit.frag
    const Program* current_ = nullptr;
    glm::mat4 viewProj_{1.0f};
    glm::vec3 eye_{0.0f};
    bool wireframe_ = false;
    std::vector<Light> lights_;  // asa35
    glm::vec3 ambientLight_{0.0f};
};

// asa33: the matrix that moves normals with `world`: the inverse transpose of its 3x3 part.
// For a rotation it is the rotation itself; where the matrix scales unevenly it keeps normals
// at right angles to the surface, and where it mirrors it turns them as the surface turns.
glm::mat3 NormalMatrix(const glm::mat4& world);

}  // namespace ase
