#include "common/renderer.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#include "common/shader.h"

namespace ase {
namespace {

const char* kMeshVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;
layout(location = 6) in vec3 aColor;   // 2 to 5: asa32's instance matrix
layout(location = 7) in vec3 aNormal;
uniform mat4 uWorld;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProj;
uniform mat3 uUvTransform;
out vec3 vWorld;
out vec2 vUV;
out vec3 vColor;
out vec3 vNormal;
void main() {
    vec4 world = uWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = (uUvTransform * vec3(aUV, 1.0)).xy;
    vColor = aColor;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProj * world;
}
)";

// asa32: the same vertex shader with the world matrix per instance (attributes 2 to 5).
const char* kInstancedVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;
layout(location = 2) in mat4 aWorld;
layout(location = 6) in vec3 aColor;
layout(location = 7) in vec3 aNormal;
uniform mat4 uViewProj;
uniform mat3 uUvTransform;
out vec3 vWorld;
out vec2 vUV;
out vec3 vColor;
out vec3 vNormal;
void main() {
    vec4 world = aWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = (uUvTransform * vec3(aUV, 1.0)).xy;
    vColor = aColor;
    vNormal = transpose(inverse(mat3(aWorld))) * aNormal;  // asa34: the normal matrix, per instance
    gl_Position = uViewProj * world;
}
)";

// Flat shading without normals: the face normal is the cross product of the
// position's screen-space derivatives, turned to face the eye.
const char* kMeshFragment = R"(
in vec3 vWorld;
in vec2 vUV;
in vec3 vColor;
uniform vec3 uEye;
uniform vec3 uColor;
uniform bool uTextured;
uniform bool uVertexColors;
uniform float uOpacity;
uniform sampler2D uTexture;
out vec4 fragColor;
void main() {
    vec3 toEye = normalize(uEye - vWorld);
    vec3 n = cross(dFdx(vWorld), dFdy(vWorld));
    n = dot(n, n) > 1e-20 ? normalize(n) : toEye;
    if (dot(n, toEye) < 0.0) n = -n;
    const vec3 toLight = normalize(vec3(0.35, 0.8, -0.55));  // from above, front right
    float light = 0.22 + 0.55 * max(dot(n, toLight), 0.0) + 0.23 * max(dot(n, toEye), 0.0);
    vec3 base = uVertexColors ? vColor : uTextured ? texture(uTexture, vUV).rgb : uColor;
    fragColor = vec4(base * light, uOpacity);
}
)";

// asa34 on: per-pixel Blinn-Phong. Each light adds diffuse * (n . l) and, for the
// half vector h between the light and the eye, specular * (n . h)^shininess.
const char* kLitFragment = R"(
in vec3 vWorld;
in vec2 vUV;
in vec3 vColor;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uColor;
uniform bool uTextured;
uniform bool uVertexColors;
uniform float uOpacity;
uniform sampler2D uTexture;
uniform vec3 uAmbient;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uAmbientLight;
const int kMaxLights = 8;
uniform int uLightCount;
uniform int uLightKind[kMaxLights];  // 0 omni, 1 spot, 2 directional, 3 at the eye
uniform vec3 uLightColor[kMaxLights];
uniform vec3 uLightPosition[kMaxLights];
uniform vec3 uLightDirection[kMaxLights];
uniform vec2 uLightCone[kMaxLights];  // cosines of the hotspot and the falloff
out vec4 fragColor;
void main() {
    vec3 toEye = normalize(uEye - vWorld);
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;  // a face seen from behind (two-sided parts)
    vec3 base = uVertexColors ? vColor : uTextured ? texture(uTexture, vUV).rgb : uColor;
    vec3 ambient = uTextured || uVertexColors ? base : uAmbient;
    vec3 color = ambient * uAmbientLight;
    for (int i = 0; i < uLightCount; ++i) {
        vec3 toLight;
        float amount = 1.0;
        if (uLightKind[i] == 2) {
            toLight = -uLightDirection[i];
        } else {
            vec3 position = uLightKind[i] == 3 ? uEye : uLightPosition[i];
            toLight = normalize(position - vWorld);
            if (uLightKind[i] == 1)
                amount = smoothstep(uLightCone[i].y, uLightCone[i].x, dot(-toLight, uLightDirection[i]));
        }
        float diffuse = max(dot(n, toLight), 0.0);
        if (diffuse <= 0.0) continue;
        vec3 h = normalize(toLight + toEye);
        float highlight = pow(max(dot(n, h), 0.0), uShininess);
        color += amount * uLightColor[i] * (base * diffuse + uSpecular * highlight);
    }
    fragColor = vec4(color, uOpacity);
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
    glEnableVertexAttribArray(6);  // asa33 on (2 to 5 are asa32's instance matrix)
    glVertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, color)));
    glEnableVertexAttribArray(7);  // asa34 on
    glVertexAttribPointer(7, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex), reinterpret_cast<void*>(offsetof(RenderVertex, normal)));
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

Renderer::Program Renderer::Build(const char* vertexSource, const char* fragmentSource) {
    Program p;
    p.id = BuildProgram(vertexSource, fragmentSource);
    auto at = [&](const char* name) { return glGetUniformLocation(p.id, name); };
    p.world = at("uWorld");
    p.normalMatrix = at("uNormalMatrix");
    p.viewProj = at("uViewProj");
    p.eye = at("uEye");
    p.color = at("uColor");
    p.textured = at("uTextured");
    p.uvTransform = at("uUvTransform");
    p.vertexColors = at("uVertexColors");
    p.opacity = at("uOpacity");
    p.ambient = at("uAmbient");
    p.specular = at("uSpecular");
    p.shininess = at("uShininess");
    p.ambientLight = at("uAmbientLight");
    p.lightCount = at("uLightCount");
    p.lightKind = at("uLightKind");
    p.lightColor = at("uLightColor");
    p.lightPosition = at("uLightPosition");
    p.lightDirection = at("uLightDirection");
    p.lightCone = at("uLightCone");
    glUseProgram(p.id);
    glUniform1i(at("uTexture"), 0);  // texture unit 0
    glUniform1f(p.opacity, 1.0f);
    glUniformMatrix3fv(p.uvTransform, 1, GL_FALSE, glm::value_ptr(glm::mat3(1.0f)));
    glUseProgram(0);
    return p;
}

Renderer::Renderer() { flat_ = Build(kMeshVertex, kMeshFragment); }

Renderer::~Renderer() {
    glDeleteProgram(flat_.id);
    if (lit_.id) glDeleteProgram(lit_.id);
    if (instanced_.id) glDeleteProgram(instanced_.id);
    if (litInstanced_.id) glDeleteProgram(litInstanced_.id);
}

void Renderer::BeginScene(const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye, bool wireframe) {
    viewProj_ = projection * view;
    eye_ = eye;
    wireframe_ = wireframe;
    current_ = nullptr;
    Use(flat_);
}

// Makes `program` current with the scene's camera (and, for the lit one, the lights).
void Renderer::Use(const Program& program) {
    if (current_ == &program) return;
    current_ = &program;
    glUseProgram(program.id);
    glUniformMatrix4fv(program.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj_));
    glUniform3fv(program.eye, 1, glm::value_ptr(eye_));
    if (&program != &lit_ && &program != &litInstanced_) return;
    constexpr int kMaxLights = 8;  // as in kLitFragment
    int count = int(std::min<std::size_t>(lights_.size(), kMaxLights));
    glUniform1i(program.lightCount, count);
    glUniform3fv(program.ambientLight, 1, glm::value_ptr(ambientLight_));
    int kinds[kMaxLights];
    glm::vec3 colors[kMaxLights], positions[kMaxLights], directions[kMaxLights];
    glm::vec2 cones[kMaxLights];
    for (int i = 0; i < count; ++i) {
        const Light& light = lights_[std::size_t(i)];
        kinds[i] = int(light.kind);
        colors[i] = light.color;
        positions[i] = light.position;
        directions[i] = glm::normalize(light.direction);
        cones[i] = glm::vec2(light.hotspotCos, light.falloffCos);
    }
    if (count == 0) return;
    glUniform1iv(program.lightKind, count, kinds);
    glUniform3fv(program.lightColor, count, glm::value_ptr(colors[0]));
    glUniform3fv(program.lightPosition, count, glm::value_ptr(positions[0]));
    glUniform3fv(program.lightDirection, count, glm::value_ptr(directions[0]));
    glUniform2fv(program.lightCone, count, glm::value_ptr(cones[0]));
}

// A surface's colour, map placement, vertex colours, opacity and (lit programs) material,
// and its texture bound; true when it is textured.
bool Renderer::ApplySurface(const Program& program, const Surface& surface) {
    glUniform3fv(program.color, 1, glm::value_ptr(surface.diffuse));
    glUniformMatrix3fv(program.uvTransform, 1, GL_FALSE, glm::value_ptr(surface.uvTransform));
    glUniform1i(program.vertexColors, surface.hasVertexColors && showVertexColors ? 1 : 0);
    glUniform1f(program.opacity, surface.opacity);
    if (&program == &lit_ || &program == &litInstanced_) {
        glUniform3fv(program.ambient, 1, glm::value_ptr(surface.ambient));
        glUniform3fv(program.specular, 1, glm::value_ptr(surface.specular));
        glUniform1f(program.shininess, surface.shininess);
    }
    bool textured = surface.texture != nullptr && !surface.texture->Empty();
    glUniform1i(program.textured, textured ? 1 : 0);
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, surface.texture->Id());
    }
    return textured;
}

void Renderer::Draw(const Program& program, const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    Use(program);
    glUniformMatrix4fv(program.world, 1, GL_FALSE, glm::value_ptr(world));
    if (program.normalMatrix >= 0) {
        glm::mat3 normalMatrix = NormalMatrix(world);
        glUniformMatrix3fv(program.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    }
    bool textured = ApplySurface(program, surface);
    bool blended = surface.opacity < 1.0f;
    if (blended) {
        glEnable(GL_BLEND);  // the frame's alpha stays 1 (screenshots are RGBA)
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glDepthMask(GL_FALSE);
    }
    if (wireframe_) mesh.DrawEdges();  // the whole mesh's edges (WebGL 2 has no glPolygonMode)
    else if (surface.indexCount == 0) mesh.Draw();
    else mesh.Draw(surface.firstIndex, surface.indexCount);
    if (blended) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::DrawMesh(const GpuMesh& mesh, const glm::mat4& world, const glm::vec3& color, const Texture* texture) {
    Surface surface;
    surface.diffuse = color;
    surface.texture = texture;
    Draw(flat_, mesh, world, surface);
}

void Renderer::DrawMeshInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset, std::size_t count,
                                 const glm::vec3& color, const Texture* texture) {
    Surface surface;
    surface.diffuse = color;
    surface.texture = texture;
    DrawSurfaceInstanced(mesh, worlds, offset, count, surface);
}

void Renderer::DrawSurfaceInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset,
                                    std::size_t count, const Surface& surface) {
    if (instanced_.id == 0) instanced_ = Build(kInstancedVertex, kMeshFragment);  // built on the first call
    DrawInstanced(instanced_, mesh, worlds, offset, count, surface);
}

void Renderer::DrawLitInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset,
                                std::size_t count, const Surface& surface) {
    if (flatShading) {
        DrawSurfaceInstanced(mesh, worlds, offset, count, surface);
        return;
    }
    if (litInstanced_.id == 0) litInstanced_ = Build(kInstancedVertex, kLitFragment);
    DrawInstanced(litInstanced_, mesh, worlds, offset, count, surface);
}

void Renderer::DrawInstanced(const Program& program, const GpuMesh& mesh, const InstanceBuffer& worlds,
                             std::size_t offset, std::size_t count, const Surface& surface) {
    Use(program);
    bool textured = ApplySurface(program, surface);
    mesh.DrawInstanced(worlds.Id(), offset, GLsizei(count), surface.firstIndex, surface.indexCount, wireframe_);
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::DrawSurface(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    Draw(flat_, mesh, world, surface);
}

void Renderer::SetLights(const std::vector<Light>& lights, const glm::vec3& ambientLight) {
    lights_ = lights;
    ambientLight_ = ambientLight;
    if (current_ == &lit_ || current_ == &litInstanced_) current_ = nullptr;  // upload them on the next lit draw
}

void Renderer::DrawLit(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    if (flatShading) {
        Draw(flat_, mesh, world, surface);
        return;
    }
    if (lit_.id == 0) lit_ = Build(kMeshVertex, kLitFragment);  // built when first needed: earlier steps never build it
    Draw(lit_, mesh, world, surface);
}

void Renderer::EndScene() {
    wireframe_ = false;
    glUseProgram(0);
    current_ = nullptr;
}

glm::mat3 NormalMatrix(const glm::mat4& world) { return glm::transpose(glm::inverse(glm::mat3(world))); }

void SetLessonRenderState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);  // Direct3D's default: clockwise triangles face the viewer
}

}  // namespace ase
