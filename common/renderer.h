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

    void Upload(const std::vector<RenderVertex>& vertices, const std::vector<std::uint32_t>& indices);
    void Draw() const;       // indexed triangles
    void DrawEdges() const;  // every triangle edge once, as lines (the wireframe)
    // asa32: `count` copies (triangles, or with `edges` the wireframe's lines), each with its
    // own world matrix: the mat4s at byte `offset` of `worlds` (a GL_ARRAY_BUFFER), read as
    // vertex attributes 2 to 5, one an instance.
    void DrawInstanced(GLuint worlds, std::size_t offset, GLsizei count, bool edges = false) const;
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
    void EndScene();

private:
    GLuint program_ = 0;
    GLint worldLoc_ = -1, viewProjLoc_ = -1, eyeLoc_ = -1, colorLoc_ = -1, texturedLoc_ = -1;
    // asa32: the instanced variant and what BeginScene set, for it.
    GLuint instancedProgram_ = 0;
    GLint instancedViewProjLoc_ = -1, instancedEyeLoc_ = -1, instancedColorLoc_ = -1, instancedTexturedLoc_ = -1;
    glm::mat4 viewProj_{1.0f};
    glm::vec3 eye_{0.0f};
    bool wireframe_ = false;
};

// Render state every frame starts from: depth test, back faces culled, and
// clockwise front faces as in Direct3D (see camera.h and docs/conventions.md).
void SetLessonRenderState();

}  // namespace ase
