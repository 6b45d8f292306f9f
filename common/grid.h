// common/grid.h - the ground grid (the y = 0 plane, Direct3D's floor) and the x, y, z axes
// (red, green, blue), so a model's size and orientation can be read from the picture.
#pragma once

#include <glm/glm.hpp>

#include "common/gl.h"

namespace ase {

class Grid {
public:
    Grid() = default;
    Grid(const Grid&) = delete;
    Grid& operator=(const Grid&) = delete;
    ~Grid();

    // Sizes the grid to cover the box: lines every power of ten that fits.
    void Build(const glm::vec3& boxMin, const glm::vec3& boxMax);
    void Draw(const glm::mat4& viewProjection) const;

private:
    GLuint program_ = 0, vao_ = 0, vbo_ = 0;
    GLint viewProjLocation_ = -1;
    GLsizei gridVertices_ = 0, axisVertices_ = 0;
    float spacing_ = 1;
};

}  // namespace ase
