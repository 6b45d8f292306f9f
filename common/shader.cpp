#include "common/shader.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace ase {
namespace {

#ifdef __EMSCRIPTEN__
// GLSL ES has no default precision for float in the fragment stage: say it for both.
const char* kPrelude = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
#else
const char* kPrelude = "#version 330 core\n";
#endif

GLuint Compile(GLenum kind, const char* source) {
    GLuint shader = glCreateShader(kind);
    const char* parts[] = {kPrelude, source};
    glShaderSource(shader, 2, parts, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::fprintf(stderr, "internal error: shader does not compile:\n%s\n", log);
        std::abort();
    }
    return shader;
}

}  // namespace

const char* ShaderPrelude() { return kPrelude; }

GLuint BuildProgram(const char* vertexSource, const char* fragmentSource) {
    GLuint vs = Compile(GL_VERTEX_SHADER, vertexSource);
    GLuint fs = Compile(GL_FRAGMENT_SHADER, fragmentSource);
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetProgramInfoLog(program, sizeof log, nullptr, log);
        std::fprintf(stderr, "internal error: shader program does not link:\n%s\n", log);
        std::abort();
    }
    return program;
}

}  // namespace ase
