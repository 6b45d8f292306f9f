#include "renderer.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "common/shader.h"

namespace ase {
namespace {

// The shader files beside this one, as string literals (the build writes each .inc).
const char* kMeshVertex =
#include "shaders/mesh.vert.inc"
    ;
const char* kMeshFragment =
#include "shaders/mesh.frag.inc"
    ;
const char* kInstancedVertex =  // asa36
#include "shaders/instanced.vert.inc"
    ;
const char* kLitFragment =  // asa33
#include "shaders/lit.frag.inc"
    ;

}  // namespace

Renderer::Program Renderer::Build(const char* vertexSource, const char* fragmentSource) {
    Program p;
    p.id = BuildProgram(vertexSource, fragmentSource);
    p.world = glGetUniformLocation(p.id, "uWorld");
    p.viewProj = glGetUniformLocation(p.id, "uViewProj");
    p.eye = glGetUniformLocation(p.id, "uEye");
    p.color = glGetUniformLocation(p.id, "uColor");
    p.textured = glGetUniformLocation(p.id, "uTextured");
    p.uvTransform = glGetUniformLocation(p.id, "uUvTransform");
    p.vertexColors = glGetUniformLocation(p.id, "uVertexColors");
    p.opacity = glGetUniformLocation(p.id, "uOpacity");
    p.normalMatrix = glGetUniformLocation(p.id, "uNormalMatrix");  // asa33
    p.ambient = glGetUniformLocation(p.id, "uAmbient");  // asa35
    p.specular = glGetUniformLocation(p.id, "uSpecular");
    p.shininess = glGetUniformLocation(p.id, "uShininess");
    p.ambientLight = glGetUniformLocation(p.id, "uAmbientLight");
    p.lightCount = glGetUniformLocation(p.id, "uLightCount");
    p.lightKind = glGetUniformLocation(p.id, "uLightKind");
    p.lightColor = glGetUniformLocation(p.id, "uLightColor");
    p.lightPosition = glGetUniformLocation(p.id, "uLightPosition");
    p.lightDirection = glGetUniformLocation(p.id, "uLightDirection");
    p.lightCone = glGetUniformLocation(p.id, "uLightCone");
    p.selfIllum = glGetUniformLocation(p.id, "uSelfIllum");  // asa44
    p.selfIllumMapped = glGetUniformLocation(p.id, "uSelfIllumMapped");
    p.opacityMapped = glGetUniformLocation(p.id, "uOpacityMapped");
    glUseProgram(p.id);
    glUniform1i(glGetUniformLocation(p.id, "uTexture"), 0);  // the sampler reads texture unit 0
    glUniform1i(glGetUniformLocation(p.id, "uSelfIllumMap"), 1);  // asa44: units 1 and 2
    glUniform1i(glGetUniformLocation(p.id, "uOpacityMap"), 2);
    glUseProgram(0);
    return p;
}

void Renderer::Release() {
    for (Program* program : {&flat_, &instanced_, &lit_, &litInstanced_}) {
        if (program->id) glDeleteProgram(program->id);
        *program = Program();
    }
    current_ = nullptr;
}

void Renderer::BeginScene(const Frame& frame) {
    if (flat_.id == 0) flat_ = Build(kMeshVertex, kMeshFragment);
    wireframe_ = frame.wireframe;
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // asa32: the frame's alpha stays 1
    viewProj_ = frame.projection * frame.view;
    eye_ = frame.eye;
    current_ = nullptr;
    Use(flat_);
}

// asa33: two programs now, the flat one and the lit one, so each is made current with the
// scene's camera when it is first used; asa35: the lit one with the lights too.
void Renderer::Use(const Program& program) {
    if (current_ == &program) return;
    current_ = &program;
    glUseProgram(program.id);
    glUniformMatrix4fv(program.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj_));
    glUniform3fv(program.eye, 1, glm::value_ptr(eye_));
    if (!IsLit(program)) return;
    constexpr int kMaxLights = 8;  // as in lit.frag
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

// asa44: a map of unit `unit` bound, or none; the shader is told which.
static void BindMap(GLint mapped, int unit, const Texture* map, const DdsTexture* dds) {
    GLuint id = dds != nullptr ? dds->Id() : map != nullptr && !map->Empty() ? map->Id() : 0;  // asa45: or a DDS file's
    glUniform1i(mapped, id != 0 ? 1 : 0);
    if (id == 0) return;
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, id);
    glActiveTexture(GL_TEXTURE0);
}

// asa31: a surface's colour (asa32: map placement, vertex colours and opacity), and its texture
// bound; true when it is textured.
bool Renderer::ApplySurface(const Program& program, const Surface& surface) {
    glUniform3fv(program.color, 1, glm::value_ptr(surface.diffuse));
    glUniformMatrix3fv(program.uvTransform, 1, GL_FALSE, glm::value_ptr(surface.uvTransform));
    glUniform1i(program.vertexColors, surface.hasVertexColors && showVertexColors ? 1 : 0);
    glUniform1f(program.opacity, surface.opacity);
    // asa32: a transparent material is blended over what is behind it (BeginScene sets how) and
    // writes no depth. EndScene turns both back.
    bool blended = surface.SeeThrough();  // asa44: an opacity map too
    if (blended) glEnable(GL_BLEND);
    else glDisable(GL_BLEND);
    glDepthMask(blended ? GL_FALSE : GL_TRUE);
    // asa44: Additive adds the colour (times its opacity) to what is behind, Subtractive takes it away.
    if (blended) {
        bool adds = surface.blend != Surface::kFilter;
        glBlendFuncSeparate(GL_SRC_ALPHA, adds ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        glBlendEquation(surface.blend == Surface::kSubtractive ? GL_FUNC_REVERSE_SUBTRACT : GL_FUNC_ADD);
    }
    if (surface.twoSided) glDisable(GL_CULL_FACE);  // asa44: *MATERIAL_TWOSIDED
    else glEnable(GL_CULL_FACE);
    glUniform1f(program.selfIllum, surface.selfIllum);
    BindMap(program.selfIllumMapped, 1, surface.selfIllumMap, surface.dds[1]);
    BindMap(program.opacityMapped, 2, surface.opacityMap, surface.dds[2]);
    if (IsLit(program)) {  // asa35: the material's Blinn-Phong colours
        glUniform3fv(program.ambient, 1, glm::value_ptr(surface.ambient));
        glUniform3fv(program.specular, 1, glm::value_ptr(surface.specular));
        glUniform1f(program.shininess, surface.shininess);
    }
    const Texture* texture = surface.texture;
    GLuint id = surface.dds[0] != nullptr ? surface.dds[0]->Id() : texture != nullptr && !texture->Empty() ? texture->Id() : 0;
    bool textured = id != 0;
    glUniform1i(program.textured, textured ? 1 : 0);
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, id);
    }
    return textured;
}

void Renderer::DrawSurface(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    Draw(flat_, mesh, world, surface);
}

// asa33: one draw with either program: the flat one or the lit one.
void Renderer::Draw(const Program& program, const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    Use(program);
    glUniformMatrix4fv(program.world, 1, GL_FALSE, glm::value_ptr(world));
    if (program.normalMatrix >= 0) {
        glm::mat3 normalMatrix = NormalMatrix(world);
        glUniformMatrix3fv(program.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
    }
    bool textured = ApplySurface(program, surface);
    if (wireframe_) {  // the whole mesh's edges (WebGL 2 has no glPolygonMode), once: with its first range
        if (surface.firstIndex == 0) mesh.DrawEdges();
    } else if (surface.indexCount == 0) {
        mesh.Draw();
    } else {
        mesh.Draw(surface.firstIndex, surface.indexCount);
    }
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::DrawSurfaceInstanced(const GpuMesh& mesh, const InstanceBuffer& worlds, std::size_t offset,
                                    std::size_t count, const Surface& surface) {
    if (instanced_.id == 0) instanced_ = Build(kInstancedVertex, kMeshFragment);  // built on the first call
    DrawInstanced(instanced_, mesh, worlds, offset, count, surface);
}

void Renderer::DrawInstanced(const Program& program, const GpuMesh& mesh, const InstanceBuffer& worlds,
                             std::size_t offset, std::size_t count, const Surface& surface) {
    if (wireframe_ && surface.firstIndex != 0) return;  // the edges once per mesh, with its first range
    Use(program);
    bool textured = ApplySurface(program, surface);
    mesh.DrawInstanced(worlds.Id(), offset, GLsizei(count), surface.firstIndex, surface.indexCount, wireframe_);
    if (textured) glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::SetLights(const std::vector<Light>& lights, const glm::vec3& ambientLight) {
    lights_ = lights;
    ambientLight_ = ambientLight;
    if (current_ != nullptr && IsLit(*current_)) current_ = nullptr;  // upload them on the next lit draw
}

void Renderer::DrawLit(const GpuMesh& mesh, const glm::mat4& world, const Surface& surface) {
    if (flatShading) {
        Draw(flat_, mesh, world, surface);
        return;
    }
    if (lit_.id == 0) lit_ = Build(kMeshVertex, kLitFragment);  // built when first needed
    Draw(lit_, mesh, world, surface);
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

glm::mat3 NormalMatrix(const glm::mat4& world) { return glm::transpose(glm::inverse(glm::mat3(world))); }

void Renderer::EndScene() {
    wireframe_ = false;
    glDisable(GL_BLEND);  // asa32
    glBlendEquation(GL_FUNC_ADD);  // asa44
    glEnable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glUseProgram(0);
    current_ = nullptr;
}

}  // namespace ase
