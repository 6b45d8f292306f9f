// gpu_mesh.h - asa04 (section 1.4): a triangle mesh on the GPU.
//
// A step builds plain arrays (RenderVertex + 32-bit indices) from what it parsed and
// uploads them once into a GpuMesh; the Renderer (renderer.h) draws it each frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/gl.h"

namespace ase {

// One vertex as the GPU reads it (attributes 0, 1, 6 and 7 of mesh.vert).
struct RenderVertex {
    glm::vec3 position;
    glm::vec2 uv{0.0f};  // asa13 (section 1.7): the texture coordinate
    glm::vec3 color{1.0f};  // asa32 (section 3.2): a vertex colour (white where the file has none)
    glm::vec3 normal{0.0f};  // asa33 (section 3.3): the vertex normal, for lit drawing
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
    void Draw(std::size_t firstIndex, std::size_t count) const;  // asa31: a range of them
    void DrawEdges() const;  // every triangle edge once, as lines (the wireframe)
    // asa36: `count` copies (triangles, or with `edges` the wireframe's lines), each with its
    // own world matrix: the mat4s at byte `offset` of `worlds` (a GL_ARRAY_BUFFER), read as
    // vertex attributes 2 to 5, one per instance, of the range of indices from
    // firstIndex (indexCount 0: all of them).
    void DrawInstanced(GLuint worlds, std::size_t offset, GLsizei count, std::size_t firstIndex,
                       std::size_t indexCount, bool edges) const;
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

// asa36: world matrices on the GPU for instanced draws: one buffer, refilled each frame.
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

}  // namespace ase
