// common/gl.h - the OpenGL 3.3 core API, through the glad 2 loader generated at configure time.
#pragma once

#include <glad/gl.h>
