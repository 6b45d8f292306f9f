// common/headless.cpp - the headless backend: an OSMesa GL 3.3 core context (Mesa's
// llvmpipe) rendering into memory. No display, no GPU; time is fixed by the command line.
#include "common/gl.h"  // before osmesa.h: glad must come before any GL header

#include <GL/osmesa.h>

#include <cstdio>
#include <vector>

#include "common/viewer.h"

namespace ase {
namespace {

class OsMesaContext {
public:
    OsMesaContext(int width, int height) : pixels_(size_t(width) * size_t(height) * 4) {
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 24,
                                  OSMESA_STENCIL_BITS, 8,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context_ == nullptr) return;
        if (!OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) return;
        auto load = [](const char* name) { return reinterpret_cast<GLADapiproc>(OSMesaGetProcAddress(name)); };
        ready_ = gladLoadGL(load) != 0;
    }
    ~OsMesaContext() {
        if (context_ != nullptr) OSMesaDestroyContext(context_);
    }
    bool Ready() const { return ready_; }

private:
    std::vector<unsigned char> pixels_;
    OSMesaContext context_ = nullptr;
    bool ready_ = false;
};

// Shuts the lesson down before the context it was created in goes away.
struct ShutdownGuard {
    Viewer& viewer;
    ~ShutdownGuard() { viewer.Shutdown(); }
};

}  // namespace

int RunHeadless(Viewer& viewer) {
    const ViewerOptions& options = viewer.Options();
    OsMesaContext context(options.width, options.height);
    if (!context.Ready()) {
        std::fprintf(stderr, "%s: error: cannot create an OSMesa OpenGL 3.3 core context\n", viewer.Step().name.c_str());
        return 3;
    }
    ShutdownGuard guard{viewer};
    viewer.Init();
    viewer.FrameMove(viewer.StartSeconds());
    viewer.Render(options.width, options.height);
    std::string path = options.screenshot.empty() ? viewer.Step().name + ".png" : options.screenshot;
    return WriteScreenshot(viewer.ReadFramebuffer(options.width, options.height), path) ? 0 : 3;
}

}  // namespace ase
