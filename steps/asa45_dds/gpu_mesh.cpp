#include "gpu_mesh.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <utility>

#include "common/wireframe.h"

namespace ase {

GpuMesh::GpuMesh(GpuMesh&& other) noexcept { *this = std::move(other); }

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
    if (this != &other) {
        Release();
        std::swap(vao_, other.vao_);
        std::swap(vbo_, other.vbo_);
        std::swap(ibo_, other.ibo_);
        std::swap(edgeIbo_, other.edgeIbo_);
        std::swap(indexCount_, other.indexCount_);
        std::swap(gpuBytes_, other.gpuBytes_);
        std::swap(edgeIndexCount_, other.edgeIndexCount_);
        std::swap(pendingVertices_, other.pendingVertices_);
        std::swap(pendingIndices_, other.pendingIndices_);
    }
    return *this;
}

GpuMesh::~GpuMesh() { Release(); }

void GpuMesh::Release() {
    if (edgeIbo_) glDeleteBuffers(1, &edgeIbo_);
    if (ibo_) glDeleteBuffers(1, &ibo_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    vao_ = vbo_ = ibo_ = edgeIbo_ = 0;
    indexCount_ = edgeIndexCount_ = 0;
    gpuBytes_ = 0;
    pendingVertices_.clear();
    pendingIndices_.clear();
}

void GpuMesh::Upload(std::vector<RenderVertex> vertices, std::vector<std::uint32_t> indices) {
    Release();
    if (vertices.empty() || indices.empty()) return;
    // Every index names a vertex of the mesh (the steps check the file's; the fuzz targets and
    // the sanitizer build, which keep asserts, prove the arrays built from them).
    assert(std::all_of(indices.begin(), indices.end(), [&](std::uint32_t i) { return i < vertices.size(); }));
    indexCount_ = GLsizei(indices.size());
    pendingVertices_ = std::move(vertices);
    pendingIndices_ = std::move(indices);
}

// The vertex array says where each attribute of mesh.vert is in the vertex buffer.
void GpuMesh::Realize() const {
    const std::vector<RenderVertex>& vertices = pendingVertices_;
    const std::vector<std::uint32_t>& indices = pendingIndices_;
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ibo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(RenderVertex)), vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, position)));
    glEnableVertexAttribArray(1);  // asa13: the texture coordinate
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, uv)));
    glEnableVertexAttribArray(6);  // asa32: the vertex colour (2 to 5 are kept for asa36's instance matrix)
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, color)));
    glEnableVertexAttribArray(7);  // asa33: the vertex normal
    glVertexAttribPointer(7, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, normal)));
    // The wireframe's lines (key F), each triangle edge once, in an index buffer of their own.
    std::vector<std::uint32_t> lines = EdgeLines(indices);
    edgeIndexCount_ = GLsizei(lines.size());
    glGenBuffers(1, &edgeIbo_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(lines.size() * sizeof(std::uint32_t)), lines.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);  // the vertex array keeps this binding: the triangles
    glBindVertexArray(0);
    gpuBytes_ = (vertices.size() * sizeof(RenderVertex)) + (indices.size() + lines.size()) * sizeof(std::uint32_t);
    pendingVertices_ = {};
    pendingIndices_ = {};
}

void GpuMesh::Draw() const { Draw(0, std::size_t(indexCount_)); }

void GpuMesh::Draw(std::size_t firstIndex, std::size_t count) const {
    if (firstIndex >= std::size_t(indexCount_) || count == 0) return;
    count = std::min(count, std::size_t(indexCount_) - firstIndex);
    if (vao_ == 0) Realize();
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                   reinterpret_cast<void*>(firstIndex * sizeof(std::uint32_t)));
    glBindVertexArray(0);
}

// asa36: the instance matrices as attributes 2 to 5, advancing once per instance.
void GpuMesh::DrawInstanced(GLuint worlds, std::size_t offset, GLsizei count, std::size_t firstIndex,
                            std::size_t indexCount, bool edges) const {
    if (indexCount == 0) indexCount = std::size_t(indexCount_);
    if (firstIndex >= std::size_t(indexCount_) || count <= 0) return;
    indexCount = std::min(indexCount, std::size_t(indexCount_) - firstIndex);
    if (vao_ == 0) Realize();
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, worlds);
    for (GLuint column = 0; column < 4; ++column) {  // a mat4 attribute is four vec4 columns
        glEnableVertexAttribArray(2 + column);
        glVertexAttribPointer(2 + column, 4, GL_FLOAT, GL_FALSE, sizeof(glm::mat4),
                              reinterpret_cast<void*>(offset + column * sizeof(glm::vec4)));
        glVertexAttribDivisor(2 + column, 1);
    }
    if (edges) {  // the wireframe: the edge lines, as DrawEdges draws them
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);
        glDrawElementsInstanced(GL_LINES, edgeIndexCount_, GL_UNSIGNED_INT, nullptr, count);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    } else {
        glDrawElementsInstanced(GL_TRIANGLES, GLsizei(indexCount), GL_UNSIGNED_INT,
                                reinterpret_cast<void*>(firstIndex * sizeof(std::uint32_t)), count);
    }
    for (GLuint column = 0; column < 4; ++column) glDisableVertexAttribArray(2 + column);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindVertexArray(0);
}

InstanceBuffer::~InstanceBuffer() {
    if (buffer_) glDeleteBuffers(1, &buffer_);
}

void InstanceBuffer::Upload(const std::vector<glm::mat4>& worlds) {
    if (buffer_ == 0) glGenBuffers(1, &buffer_);
    glBindBuffer(GL_ARRAY_BUFFER, buffer_);
    if (worlds.size() > capacity_) {  // grow once; later frames only overwrite
        capacity_ = worlds.size();
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_ * sizeof(glm::mat4)), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(worlds.size() * sizeof(glm::mat4)), worlds.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void GpuMesh::DrawEdges() const {
    if (indexCount_ == 0) return;
    if (vao_ == 0) Realize();
    glBindVertexArray(vao_);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);  // the vertex array's index buffer, for this draw
    glDrawElements(GL_LINES, edgeIndexCount_, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBindVertexArray(0);
}

}  // namespace ase
