#include "common/renderer.h"

#include <algorithm>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "common/shader.h"

namespace ase {
namespace {

const char* kMeshVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;
uniform mat4 uWorld;
uniform mat4 uViewProj;
out vec3 vWorld;
out vec2 vUV;
void main() {
    vec4 world = uWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = aUV;
    gl_Position = uViewProj * world;
}
)";

// asa32: the same vertex shader with the world matrix per instance (attributes 2 to 5).
const char* kInstancedVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;
layout(location = 2) in mat4 aWorld;
uniform mat4 uViewProj;
out vec3 vWorld;
out vec2 vUV;
void main() {
    vec4 world = aWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = aUV;
    gl_Position = uViewProj * world;
}
)";

// Flat shading without normals: the face normal is the cross product of the
// position's screen-space derivatives, turned to face the eye.
const char* kMeshFragment = R"(
in vec3 vWorld;
in vec2 vUV;
uniform vec3 uEye;
uniform vec3 uColor;
uniform bool uTextured;
uniform sampler2D uTexture;
out vec4 fragColor;
void main() {
    vec3 toEye = normalize(uEye - vWorld);
    vec3 n = cross(dFdx(vWorld), dFdy(vWorld));
    n = dot(n, n) > 1e-20 ? normalize(n) : toEye;
    if (dot(n, toEye) < 0.0) n = -n;
    const vec3 toLight = normalize(vec3(0.35, 0.8, -0.55));  // from above, front right
    float light = 0.22 + 0.55 * max(dot(n, toLight), 0.0) + 0.23 * max(dot(n, toEye), 0.0);
    vec3 base = uTextured ? texture(uTexture, vUV).rgb : uColor;
    fragColor = vec4(base * light, 1.0);
}
)";

}  // namespace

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

void GpuMesh::Upload(const std::vector<RenderVertex>& vertices, const std::vector<std::uint32_t>& indices) {
    Release();
    if (vertices.empty() || indices.empty()) return;
    pendingVertices_ = vertices;
    pendingIndices_ = indices;
    indexCount_ = GLsizei(indices.size());
}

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
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, uv)));
    glBindVertexArray(0);

    // The wireframe's lines: each edge of each triangle, an edge two triangles share once.
    std::vector<std::uint64_t> edges;
    edges.reserve(indices.size());
    for (size_t i = 0; i + 2 < indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = indices[i + size_t(k)], b = indices[i + size_t((k + 1) % 3)];
            if (a > b) std::swap(a, b);
            edges.push_back((std::uint64_t(a) << 32) | b);
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<std::uint32_t> lines;
    lines.reserve(edges.size() * 2);
    for (std::uint64_t edge : edges) {
        lines.push_back(std::uint32_t(edge >> 32));
        lines.push_back(std::uint32_t(edge));
    }
    glGenBuffers(1, &edgeIbo_);
    glBindVertexArray(vao_);  // the element binding is vertex-array state: set it back below
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, edgeIbo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(lines.size() * sizeof(std::uint32_t)), lines.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    glBindVertexArray(0);
    edgeIndexCount_ = GLsizei(lines.size());

    gpuBytes_ = (vertices.size() * sizeof(RenderVertex)) + (indices.size() + lines.size()) * sizeof(std::uint32_t);
    pendingVertices_ = {};
    pendingIndices_ = {};
}

void GpuMesh::Draw() const {
    if (indexCount_ == 0) return;
    if (vao_ == 0) Realize();
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void GpuMesh::DrawInstanced(GLuint worlds, std::size_t offset, GLsizei count, bool edges) const {
    if (indexCount_ == 0 || count <= 0) return;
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
        glDrawElementsInstanced(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr, count);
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

Renderer::Renderer() {
    program_ = BuildProgram(kMeshVertex, kMeshFragment);
    worldLoc_ = glGetUniformLocation(program_, "uWorld");
    viewProjLoc_ = glGetUniformLocation(program_, "uViewProj");
    eyeLoc_ = glGetUniformLocation(program_, "uEye");
    colorLoc_ = glGetUniformLocation(program_, "uColor");
    texturedLoc_ = glGetUniformLocation(program_, "uTextured");
    glUseProgram(program_);
    glUniform1i(glGetUniformLocation(program_, "uTexture"), 0);  // texture unit 0
    glUseProgram(0);
}

Renderer::~Renderer() {
    glDeleteProgram(program_);
    if (instancedProgram_) glDeleteProgram(instancedProgram_);
}

void Renderer::BeginScene(const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye, bool wireframe) {
    glUseProgram(program_);
    glm::mat4 viewProj = projection * view;
    glUniformMatrix4fv(viewProjLoc_, 1, GL_FALSE, glm::value_ptr(viewProj));
    glUniform3fv(eyeLoc_, 1, glm::value_ptr(eye));
    viewProj_ = viewProj;
    eye_ = eye;
    wireframe_ = wireframe;
}

void Renderer::DrawMesh(const GpuMesh& mesh, const glm::mat4& world, const glm::vec3& color, const Texture* texture) {
    glUniformMatrix4fv(worldLoc_, 1, GL_FALSE, glm::value_ptr(world));
    glUniform3fv(colorLoc_, 1, glm::value_ptr(color));
    bool textured = texture != nullptr && !texture->Empty();
    glUniform1i(texturedLoc_, textured ? 1 : 0);
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture->Id());
    }
    if (wireframe_)
        mesh.DrawEdges();
    else
        mesh.Draw();
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::DrawMeshInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                                 const glm::vec3& color, const Texture* texture) {
    if (instancedProgram_ == 0) {
        instancedProgram_ = BuildProgram(kInstancedVertex, kMeshFragment);
        instancedViewProjLoc_ = glGetUniformLocation(instancedProgram_, "uViewProj");
        instancedEyeLoc_ = glGetUniformLocation(instancedProgram_, "uEye");
        instancedColorLoc_ = glGetUniformLocation(instancedProgram_, "uColor");
        instancedTexturedLoc_ = glGetUniformLocation(instancedProgram_, "uTextured");
        glUseProgram(instancedProgram_);
        glUniform1i(glGetUniformLocation(instancedProgram_, "uTexture"), 0);
    }
    glUseProgram(instancedProgram_);
    glUniformMatrix4fv(instancedViewProjLoc_, 1, GL_FALSE, glm::value_ptr(viewProj_));
    glUniform3fv(instancedEyeLoc_, 1, glm::value_ptr(eye_));
    glUniform3fv(instancedColorLoc_, 1, glm::value_ptr(color));
    bool textured = texture != nullptr && !texture->Empty();
    glUniform1i(instancedTexturedLoc_, textured ? 1 : 0);
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture->Id());
    }
    mesh.DrawInstanced(worlds.Id(), offset, GLsizei(count), wireframe_);
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(program_);  // DrawMesh goes on with the plain program
}

void Renderer::EndScene() {
    wireframe_ = false;
    glUseProgram(0);
}

void SetLessonRenderState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);  // Direct3D's default: clockwise triangles face the viewer
}

}  // namespace ase
