// common/shader.h - compiles and links a shader program; a compile error is fatal
// (shaders are part of the framework, not user input).
//
// The sources are written once, without a #version line, in the GLSL that both
// GLSL 3.30 core and GLSL ES 3.00 accept. BuildProgram puts the prelude in front:
// "#version 330 core" on the desktop, "#version 300 es" and default precisions
// in the web build (WebGL 2).
#pragma once

#include "common/gl.h"

namespace ase {

GLuint BuildProgram(const char* vertexSource, const char* fragmentSource);

// The line BuildProgram puts before every shader source (for messages and tests).
const char* ShaderPrelude();

}  // namespace ase
