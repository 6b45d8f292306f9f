// common/headless.cpp - the headless backend: an OSMesa GL 3.3 core context (Mesa's
// llvmpipe) rendering into memory. No display, no GPU; time is fixed by the command line.
// libOSMesa (and the LLVM it brings, a large library) is opened only when a frame
// is rendered, so a run that only reads a model starts in milliseconds.
#include "common/gl.h"  // before osmesa.h: glad must come before any GL header

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "common/viewer.h"

namespace ase {
namespace {

// The four OSMesa functions we use, from the library opened at run time.
struct OsMesaApi {
    decltype(&OSMesaCreateContextAttribs) createContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;

    static const OsMesaApi* Get() {
        static const OsMesaApi api = [] {
            OsMesaApi a;
            void* library = dlopen(ASE_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
            if (library == nullptr) {
                std::fprintf(stderr, "cannot open %s: %s\n", ASE_OSMESA_LIBRARY, dlerror());
                return a;
            }
            a.createContext = reinterpret_cast<decltype(a.createContext)>(dlsym(library, "OSMesaCreateContextAttribs"));
            a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(library, "OSMesaMakeCurrent"));
            a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(library, "OSMesaGetProcAddress"));
            a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(library, "OSMesaDestroyContext"));
            return a;
        }();
        bool complete = api.createContext && api.makeCurrent && api.getProcAddress && api.destroyContext;
        return complete ? &api : nullptr;
    }
};

class OsMesaContext {
public:
    OsMesaContext(int width, int height) : api_(OsMesaApi::Get()), pixels_(size_t(width) * size_t(height) * 4) {
        if (api_ == nullptr) return;
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 24,
                                  OSMESA_STENCIL_BITS, 8,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        context_ = api_->createContext(attributes, nullptr);
        if (context_ == nullptr) return;
        if (!api_->makeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) return;
        auto load = [](const char* name) { return reinterpret_cast<GLADapiproc>(OsMesaApi::Get()->getProcAddress(name)); };
        ready_ = gladLoadGL(load) != 0;
    }
    ~OsMesaContext() {
        if (context_ != nullptr) api_->destroyContext(context_);
    }
    bool Ready() const { return ready_; }

private:
    const OsMesaApi* api_;
    std::vector<unsigned char> pixels_;
    OSMesaContext context_ = nullptr;
    bool ready_ = false;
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
    viewer.CreateDevice();
    viewer.FrameMove(viewer.StartSeconds());
    viewer.Render(options.width, options.height);
    if (options.benchFrames > 0) {
        // --bench: frame after frame of the scene, each finished (glFinish) before the next.
        auto start = std::chrono::steady_clock::now();
        for (int i = 1; i <= options.benchFrames; ++i) {
            viewer.FrameMove(viewer.StartSeconds() + i * viewer.SecondsPerFrame());
            viewer.Render(options.width, options.height);
            glFinish();
        }
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%d frames of %dx%d in %.3f s: %.1f frames a second\n", options.benchFrames, options.width,
                    options.height, seconds, options.benchFrames / seconds);
    }
    std::string path = options.screenshot.empty() ? viewer.Step().name + ".png" : options.screenshot;
    return WriteScreenshot(viewer.ReadFramebuffer(options.width, options.height), path) ? 0 : 3;
}

}  // namespace ase
