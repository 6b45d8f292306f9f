// common/gl.h - the OpenGL API: on the desktop OpenGL 3.3 core through the glad 2
// loader generated at configure time; in the web build (emscripten) OpenGL ES 3.0,
// which the browser runs as WebGL 2. The framework uses only what both have.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif
