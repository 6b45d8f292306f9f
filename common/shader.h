// common/shader.h - compiles and links a GLSL 330 core program; a compile error is fatal
// (shaders are part of the framework, not user input).
#pragma once

#include "common/gl.h"

namespace ase {

GLuint BuildProgram(const char* vertexSource, const char* fragmentSource);

}  // namespace ase
