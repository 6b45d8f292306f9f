// common/renderer.h - draws the lessons' triangle meshes.
//
// A step builds plain arrays (RenderVertex + 32-bit indices) from what it parsed,
// uploads them once into a GpuMesh, and draws them each frame with a world matrix.
// The shader needs no normals: it shades each triangle flat from the screen-space
// derivatives of its position, so the shape reads as soon as the positions are right.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/gl.h"
#include "common/texture.h"

namespace ase {

struct RenderVertex {
    glm::vec3 position;
    glm::vec2 uv{0.0f};
    glm::vec3 color{1.0f};   // asa33 on: a vertex colour (white where the file has none)
    glm::vec3 normal{0.0f};  // asa34 on: the vertex normal, for lit drawing
};

// asa33 on: what one range of a mesh's triangles is drawn with. DrawMesh is a Surface
// of the whole mesh with a colour or a texture and nothing else.
struct Surface {
    std::size_t firstIndex = 0, indexCount = 0;  // the range of the mesh's indices (count 0: all)
    glm::vec3 diffuse{0.8f};          // the colour where there is no texture
    const Texture* texture = nullptr; // replaces the diffuse colour
    glm::mat3 uvTransform{1.0f};      // the texture is sampled at uvTransform * (u, v, 1)
    bool hasVertexColors = false;     // the mesh's vertices carry colours of their own
    float opacity = 1.0f;             // 1 - transparency (below 1: blended)
    // asa34 on, for DrawLit: Blinn-Phong.
    glm::vec3 ambient{0.0f};          // the colour in ambient light
    glm::vec3 specular{0.0f};         // the highlight's colour (already times its strength)
    float shininess = 1.0f;           // the highlight's exponent
};

// asa34 on: a light, in world space.
struct Light {
    enum Kind { kOmni, kSpot, kDirectional, kHead } kind = kOmni;  // kHead: at the eye
    glm::vec3 color{1.0f};          // colour times intensity
    glm::vec3 position{0.0f};       // omni and spot
    glm::vec3 direction{0, -1, 0};  // spot and directional: the way the light travels
    float hotspotCos = 1.0f, falloffCos = 0.0f;  // spot: full inside the hotspot, none outside the falloff
};

// Vertex and index buffers of one mesh on the GPU (owns them; move-only). Upload
// keeps the arrays and the first Draw sends them to the GPU, so a step can build
// its meshes in Init before the framework has made the GL context (the model is
// read, and bad input reported, before any window or OpenGL is started).
class GpuMesh {
public:
    GpuMesh() = default;
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;
    ~GpuMesh();

    // Takes the arrays (a step hands them over with std::move: a big mesh is not copied).
    void Upload(std::vector<RenderVertex> vertices, std::vector<std::uint32_t> indices);
    void Draw() const;       // indexed triangles
    void Draw(std::size_t firstIndex, std::size_t count) const;  // asa33 on: a range of them
    void DrawEdges() const;  // every triangle edge once, as lines (the wireframe)
    // asa32: `count` copies (triangles, or with `edges` the wireframe's lines), each with its
    // own world matrix: the mat4s at byte `offset` of `worlds` (a GL_ARRAY_BUFFER), read as
    // vertex attributes 2 to 5, one an instance. asa33 on: of the range of indices from
    // firstIndex (indexCount 0: all of them).
    void DrawInstanced(GLuint worlds, std::size_t offset, GLsizei count, std::size_t firstIndex = 0,
                       std::size_t indexCount = 0, bool edges = false) const;
    std::size_t GpuBytes() const { return gpuBytes_; }  // what its buffers hold (0 before the first draw)

private:
    void Release();
    void Realize() const;  // the pending arrays into GL buffers
    mutable std::vector<RenderVertex> pendingVertices_;
    mutable std::vector<std::uint32_t> pendingIndices_;
    mutable GLuint vao_ = 0, vbo_ = 0, ibo_ = 0, edgeIbo_ = 0;
    mutable std::size_t gpuBytes_ = 0;
    GLsizei indexCount_ = 0;
    mutable GLsizei edgeIndexCount_ = 0;
};

// asa32: world matrices on the GPU for instanced draws: one buffer, refilled each frame.
class InstanceBuffer {
public:
    InstanceBuffer() = default;
    InstanceBuffer(const InstanceBuffer&) = delete;
    InstanceBuffer& operator=(const InstanceBuffer&) = delete;
    ~InstanceBuffer();
    void Upload(const std::vector<glm::mat4>& worlds);  // needs a current GL context
    GLuint Id() const { return buffer_; }
    std::size_t GpuBytes() const { return capacity_ * sizeof(glm::mat4); }

private:
    GLuint buffer_ = 0;
    std::size_t capacity_ = 0;  // matrices the buffer has room for
};

// The scene pass: the framework calls BeginScene, the step's Render draws meshes.
class Renderer {
public:
    Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    ~Renderer();

    // wireframe: meshes are drawn as their triangle edges (lines), on the desktop and
    // in WebGL 2 alike (which has no glPolygonMode); hidden edges show too.
    void BeginScene(const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye, bool wireframe);
    // Draws with a flat colour, or with a texture (which then replaces the colour).
    void DrawMesh(const GpuMesh& mesh, const glm::mat4& world, const glm::vec3& color, const Texture* texture = nullptr);
    // asa32: `count` copies of the mesh in one draw, the world matrix of copy i at byte
    // offset + 64 i of `worlds` (the same shading; a shader variant reads the matrix
    // per instance instead of from a uniform, built on the first call).
    void DrawMeshInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                           const glm::vec3& color, const Texture* texture = nullptr);
    // asa33 on: the same for a Surface (its range, colour or texture, placement, vertex colours).
    void DrawSurfaceInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                              const Surface& surface);
    // asa33 on: a range of the mesh with its own colour or texture, texture placement and
    // vertex colours (shown when showVertexColors is set), flat-shaded as DrawMesh.
    void DrawSurface(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    // asa34 on: per-pixel Blinn-Phong from the vertex normals and the lights of SetLights
    // (DrawSurface instead while flatShading is set).
    void SetLights(const std::vector<Light>& lights, const glm::vec3& ambientLight);
    void DrawLit(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    void DrawLitInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                          const Surface& surface);
    void EndScene();

    bool showVertexColors = false;  // asa33 on: vertex colours instead of the material's (a step option)
    bool flatShading = false;       // asa34 on: the viewer's toggle (key N, or --flat)

private:
    struct Program {
        GLuint id = 0;
        GLint world = -1, normalMatrix = -1, viewProj = -1, eye = -1, color = -1, textured = -1, uvTransform = -1,
              vertexColors = -1, opacity = -1, ambient = -1, specular = -1, shininess = -1, ambientLight = -1,
              lightCount = -1, lightKind = -1, lightColor = -1, lightPosition = -1, lightDirection = -1, lightCone = -1;
    };
    static Program Build(const char* vertexSource, const char* fragmentSource);
    void Use(const Program& program);
    bool ApplySurface(const Program& program, const Surface& surface);
    void Draw(const Program& program, const GpuMesh& mesh, const glm::mat4& world, const Surface& surface);
    void DrawInstanced(const Program& program, const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset,
                       std::size_t count, const Surface& surface);
    Program flat_, lit_, instanced_, litInstanced_;  // the instanced ones: asa32's variants
    const Program* current_ = nullptr;
    glm::mat4 viewProj_{1.0f};
    glm::vec3 eye_{0.0f};
    bool wireframe_ = false;
    std::vector<Light> lights_;
    glm::vec3 ambientLight_{0.0f};
};

// asa34 on: the matrix that moves normals with `world`: the inverse transpose of its 3x3 part.
// For a rotation it is the rotation itself; where the matrix scales unevenly it keeps normals
// at right angles to the surface, and where it mirrors it turns them as the surface turns.
glm::mat3 NormalMatrix(const glm::mat4& world);

// Render state every frame starts from: depth test, back faces culled, and
// clockwise front faces as in Direct3D (see camera.h and docs/conventions.md).
void SetLessonRenderState();

}  // namespace ase
