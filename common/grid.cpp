#include "common/grid.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "common/shader.h"

namespace ase {
namespace {

const char* kLineVertex = R"(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uViewProj;
out vec3 vColor;
void main() {
    vColor = aColor;
    gl_Position = uViewProj * vec4(aPosition, 1.0);
    // The grid lies in the plane y = 0, where models have faces (a base, a floor, the
    // bottom edge of a wall). Pushed back by a fixed depth (4e-5 of the depth range, a
    // few hundred steps of a 24-bit depth buffer), a line never ties with such a face:
    // the face always wins, on every rasteriser (llvmpipe and the browser's SwiftShader
    // broke the tie differently).
    gl_Position.z += 4e-5 * gl_Position.w;
}
)";

const char* kLineFragment = R"(
in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

struct LineVertex {
    glm::vec3 position;
    glm::vec3 color;
};

}  // namespace

Grid::~Grid() {
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (program_) glDeleteProgram(program_);
}

void Grid::Build(const glm::vec3& boxMin, const glm::vec3& boxMax) {
    float reach = std::max({std::abs(boxMin.x), std::abs(boxMax.x), std::abs(boxMin.z), std::abs(boxMax.z),
                            glm::length(boxMax - boxMin) * 0.5f, 1e-3f});
    if (!(reach < 1e30f)) reach = 1;  // a box beyond float (or NaN): keep the cell count a small int
    spacing_ = std::pow(10.0f, std::floor(std::log10(reach)));
    if (reach / spacing_ < 3) spacing_ /= 10;  // keep at least a few cells on each side
    int cells = int(std::ceil(reach * 1.2f / spacing_));
    float half = float(cells) * spacing_;

    std::vector<LineVertex> lines;
    const glm::vec3 minor(0.32f), major(0.45f);
    for (int i = -cells; i <= cells; ++i) {
        float t = float(i) * spacing_;
        glm::vec3 color = (i % 10 == 0) ? major : minor;
        lines.push_back({{t, 0, -half}, color});
        lines.push_back({{t, 0, half}, color});
        lines.push_back({{-half, 0, t}, color});
        lines.push_back({{half, 0, t}, color});
    }
    gridVertices_ = GLsizei(lines.size());
    // The axes start at the origin and reach past the grid's first cell.
    float axis = std::max(half * 0.5f, spacing_);
    const glm::vec3 o(0, spacing_ * 0.002f, 0);  // lifted a hair above the grid lines
    lines.push_back({o, {0.9f, 0.2f, 0.2f}});
    lines.push_back({o + glm::vec3(axis, 0, 0), {0.9f, 0.2f, 0.2f}});
    lines.push_back({o, {0.2f, 0.85f, 0.2f}});
    lines.push_back({o + glm::vec3(0, axis, 0), {0.2f, 0.85f, 0.2f}});
    lines.push_back({o, {0.25f, 0.4f, 1.0f}});
    lines.push_back({o + glm::vec3(0, 0, axis), {0.25f, 0.4f, 1.0f}});
    axisVertices_ = 6;

    if (!program_) {
        program_ = BuildProgram(kLineVertex, kLineFragment);
        viewProjLocation_ = glGetUniformLocation(program_, "uViewProj");
        glGenVertexArrays(1, &vao_);
        glGenBuffers(1, &vbo_);
    }
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(lines.size() * sizeof(LineVertex)), lines.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(offsetof(LineVertex, color)));
    glBindVertexArray(0);
}

void Grid::Draw(const glm::mat4& viewProjection) const {
    if (!program_) return;
    glUseProgram(program_);
    glUniformMatrix4fv(viewProjLocation_, 1, GL_FALSE, glm::value_ptr(viewProjection));
    glBindVertexArray(vao_);
    glDrawArrays(GL_LINES, 0, gridVertices_ + axisVertices_);
    glBindVertexArray(0);
}

}  // namespace ase
