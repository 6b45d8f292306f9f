// common/headless.cpp - the headless run: no display, no GPU, time fixed by the command
// line. Its OpenGL 3.3 core context comes from one of two backends (common/headless.h):
// OSMesa here, Mesa's llvmpipe rendering into memory, or EGL (headless_egl.cpp).
// libOSMesa (and the LLVM it brings, a large library) is opened only when a frame
// is rendered, so a run that only reads a model starts in milliseconds.
#include "common/gl.h"  // before osmesa.h: glad must come before any GL header

#ifdef ASE_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#include <dlfcn.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/headless.h"
#include "common/viewer.h"

namespace ase {

#ifdef ASE_HAVE_OSMESA
namespace {

// The four OSMesa functions we use, from the library opened at run time.
struct OsMesaApi {
    decltype(&OSMesaCreateContextAttribs) createContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    std::string error;  // why the library cannot be used; empty when it can

    static const OsMesaApi& Get() {
        static const OsMesaApi api = [] {
            OsMesaApi a;
            void* library = dlopen(ASE_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
            if (library == nullptr) {
                a.error = std::string("cannot open ") + dlerror();
                return a;
            }
            a.createContext = reinterpret_cast<decltype(a.createContext)>(dlsym(library, "OSMesaCreateContextAttribs"));
            a.makeCurrent = reinterpret_cast<decltype(a.makeCurrent)>(dlsym(library, "OSMesaMakeCurrent"));
            a.getProcAddress = reinterpret_cast<decltype(a.getProcAddress)>(dlsym(library, "OSMesaGetProcAddress"));
            a.destroyContext = reinterpret_cast<decltype(a.destroyContext)>(dlsym(library, "OSMesaDestroyContext"));
            if (!a.createContext || !a.makeCurrent || !a.getProcAddress || !a.destroyContext)
                a.error = std::string(ASE_OSMESA_LIBRARY) + " lacks the OSMesa functions";
            return a;
        }();
        return api;
    }
};

// OSMesa renders into memory we own: the colour buffer is pixels_.
class OsMesaContext : public HeadlessContext {
public:
    OsMesaContext(int width, int height, std::string& why) : pixels_(size_t(width) * size_t(height) * 4) {
        const OsMesaApi& api = OsMesaApi::Get();
        if (!api.error.empty()) {
            why = api.error;
            return;
        }
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS, 24,
                                  OSMESA_STENCIL_BITS, 8,
                                  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                  OSMESA_CONTEXT_MINOR_VERSION, 3,
                                  0};
        context_ = api.createContext(attributes, nullptr);
        if (context_ == nullptr) {
            why = "OSMesaCreateContextAttribs failed";
            return;
        }
        if (!api.makeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
            why = "OSMesaMakeCurrent failed";
            return;
        }
        auto load = [](const char* name) { return reinterpret_cast<GLADapiproc>(OsMesaApi::Get().getProcAddress(name)); };
        ready_ = gladLoadGL(load) != 0;
        if (!ready_) why = "glad cannot load OpenGL 3.3 core through OSMesaGetProcAddress";
    }
    const char* Name() const override { return "osmesa"; }
    ~OsMesaContext() override {
        if (context_ != nullptr) OsMesaApi::Get().destroyContext(context_);
    }
    bool Ready() const { return ready_; }

private:
    std::vector<unsigned char> pixels_;
    OSMesaContext context_ = nullptr;
    bool ready_ = false;
};

}  // namespace

std::unique_ptr<HeadlessContext> CreateOsMesaContext(int width, int height, std::string& why) {
    auto context = std::make_unique<OsMesaContext>(width, height, why);
    if (!context->Ready()) return nullptr;
    return context;
}
#else
// Built without OSMesa (Mesa 25.1 and later have none): EGL is the headless backend.
std::unique_ptr<HeadlessContext> CreateOsMesaContext(int, int, std::string& why) {
    why = "this build has no OSMesa (Mesa 25.1 removed it); use --backend egl";
    return nullptr;
}
#endif

namespace {

// The backend: --backend or ASE_HEADLESS_BACKEND (resolved by RunViewer), or, by
// default, OSMesa when it works and EGL when it does not (Mesa 25.1 and later have
// no OSMesa). A backend asked for by name is the only one tried.
std::unique_ptr<HeadlessContext> CreateHeadlessContext(const Viewer& viewer) {
    const ViewerOptions& options = viewer.Options();
    const char* step = viewer.Step().name.c_str();
    std::string osmesaWhy, eglWhy;
    std::unique_ptr<HeadlessContext> context;
    if (options.backend != HeadlessBackend::Egl) context = CreateOsMesaContext(options.width, options.height, osmesaWhy);
    if (context) return context;
    if (options.backend != HeadlessBackend::OsMesa) context = CreateEglContext(options.width, options.height, eglWhy);
    if (context) return context;
    if (options.backend == HeadlessBackend::OsMesa)
        std::fprintf(stderr, "%s: error: no OSMesa OpenGL 3.3 core context: %s\n", step, osmesaWhy.c_str());
    else if (options.backend == HeadlessBackend::Egl)
        std::fprintf(stderr, "%s: error: no EGL OpenGL 3.3 core context: %s\n", step, eglWhy.c_str());
    else
        std::fprintf(stderr, "%s: error: no headless OpenGL 3.3 core context: OSMesa: %s; EGL: %s\n", step,
                     osmesaWhy.c_str(), eglWhy.c_str());
    return nullptr;
}

}  // namespace

int RunHeadless(Viewer& viewer) {
    const ViewerOptions& options = viewer.Options();
    std::unique_ptr<HeadlessContext> context = CreateHeadlessContext(viewer);
    if (!context) return 3;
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
        std::printf("%d frames of %dx%d in %.3f s: %.1f frames a second (%s, %s)\n", options.benchFrames,
                    options.width, options.height, seconds, options.benchFrames / seconds, context->Name(),
                    reinterpret_cast<const char*>(glGetString(GL_RENDERER)));
    }
    std::string path = options.screenshot.empty() ? viewer.Step().name + ".png" : options.screenshot;
    return WriteScreenshot(viewer.ReadFramebuffer(options.width, options.height, context->TopRowFirst()), path) ? 0 : 3;
}

}  // namespace ase
