// common/headless.h - internal to common/: the two headless backends RunHeadless
// (headless.cpp) chooses between. Both give a current OpenGL 3.3 core context with
// glad loaded, drawing into an RGBA8 colour buffer with 24-bit depth and 8-bit stencil
// of the requested size, which glReadPixels reads back (Viewer::ReadFramebuffer).
#pragma once

#include <memory>
#include <string>

namespace ase {

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    virtual const char* Name() const = 0;  // "osmesa" or "egl", as --backend spells it
    // True when window row 0 is the top of the picture (Viewer::ReadFramebuffer).
    virtual bool TopRowFirst() const { return false; }
};

// Each returns nullptr and sets `why` (a short phrase, no newline) when it cannot.
// OSMesa (headless.cpp): libOSMesa, gone from Mesa 25.1 on.
std::unique_ptr<HeadlessContext> CreateOsMesaContext(int width, int height, std::string& why);
// EGL (headless_egl.cpp): Mesa's surfaceless platform, no window system, a framebuffer object.
std::unique_ptr<HeadlessContext> CreateEglContext(int width, int height, std::string& why);

}  // namespace ase
