// common/headless_egl.cpp - the second headless backend: an OpenGL 3.3 core context
// through EGL, with no window system and no surface at all. Mesa 25.1 removed OSMesa;
// this is how a headless run works on it.
//
// The display: Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), which needs
// neither X, Wayland nor a GPU; only when it is missing or fails, a device of
// EGL_EXT_platform_device (the software device first), and last the default display.
// The context has no surface (EGL_KHR_surfaceless_context), so there is no default
// framebuffer: the frame is drawn into a framebuffer object of the requested size, an
// RGBA8 colour and a 24-bit depth, 8-bit stencil renderbuffer (the buffers OSMesa
// gives), bound for drawing and reading, and Viewer::ReadFramebuffer reads it back
// with glReadPixels as on OSMesa.
//
// The same bits as OSMesa: OSMesa's buffer is a window-system framebuffer, which Mesa
// draws with window y pointing down, while it draws a framebuffer object y up. The
// rasteriser is the same, but the pictures are not: a pixel centre exactly on a
// triangle's edge falls to the other side under the top-left rule, and the colours
// interpolated across a triangle round differently in a few pixels (measured on
// asa05: 22 pixels off by 1/255; on asa26's arm at frame 50: 1 edge pixel). So this backend puts
// the clip-space origin at the upper left (GL_ARB_clip_control, which llvmpipe has):
// llvmpipe then draws the framebuffer object as it draws OSMesa's, to the bit, and
// glReadPixels returns the rows top first. Without the extension the rows come
// bottom first as usual and the pictures agree within the snapshot rule.
//
// libEGL is opened at run time (dlopen), like libOSMesa, rather than linked, because
//  - a run that only reads a model (--load-only, a --print option) or opens a window
//    never loads libEGL, Mesa and LLVM, and starts in milliseconds;
//  - a system without a working libEGL can still run every step with OSMesa or in a
//    window, and the automatic choice (headless.cpp) can say in one line why EGL failed,
//    where a linked libEGL would stop the program before main.
// The build still needs Debian's libegl-dev, for the headers and the library's path.
//
// The goldens were made with llvmpipe. On a machine with a GPU the surfaceless
// platform would pick the GPU's driver, so this backend asks Mesa for its software
// rasteriser (LIBGL_ALWAYS_SOFTWARE=1) unless that variable is already set:
// LIBGL_ALWAYS_SOFTWARE=0 lets EGL use the GPU, with pictures that may differ.
#define EGL_NO_X11 1  // eglplatform.h: no Xlib types; we use no window system

#include "common/gl.h"  // glad first, before any other GL header

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/headless.h"

namespace ase {
namespace {

// True when the space-separated extension list has `name` as one of its words.
bool HasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const size_t length = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
        bool starts = p == list || p[-1] == ' ';
        bool ends = p[length] == ' ' || p[length] == '\0';
        if (starts && ends) return true;
    }
    return false;
}

std::string Hex(EGLint code) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", unsigned(code));
    return text;
}

// The EGL functions we use: the core ones from the library, the extensions through
// eglGetProcAddress.
struct EglApi {
    decltype(&eglGetProcAddress) getProcAddress = nullptr;
    decltype(&eglQueryString) queryString = nullptr;
    decltype(&eglGetError) getError = nullptr;
    decltype(&eglGetDisplay) getDisplay = nullptr;
    decltype(&eglInitialize) initialize = nullptr;
    decltype(&eglTerminate) terminate = nullptr;
    decltype(&eglChooseConfig) chooseConfig = nullptr;
    decltype(&eglBindAPI) bindApi = nullptr;
    decltype(&eglCreateContext) createContext = nullptr;
    decltype(&eglMakeCurrent) makeCurrent = nullptr;
    decltype(&eglDestroyContext) destroyContext = nullptr;
    decltype(&eglReleaseThread) releaseThread = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;  // EGL_EXT_platform_base
    PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;               // EGL_EXT_device_enumeration
    PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;     // EGL_EXT_device_query
    std::string error;  // why the library cannot be used; empty when it can

    static const EglApi& Get() {
        static const EglApi api = Load();
        return api;
    }

private:
    static EglApi Load() {
        EglApi a;
        // The library found at configure time, else libEGL by its soname (a binary
        // moved to another machine).
        void* library = dlopen(ASE_EGL_LIBRARY, RTLD_NOW | RTLD_LOCAL);
        if (library == nullptr) {
            std::string first = dlerror();
            library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
            if (library == nullptr) {
                a.error = "cannot open " + first + ", nor libEGL.so.1";
                return a;
            }
        }
        auto symbol = [&](auto& function, const char* name) {
            function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(dlsym(library, name));
            if (function == nullptr && a.error.empty()) a.error = std::string("libEGL has no ") + name;
        };
        symbol(a.getProcAddress, "eglGetProcAddress");
        symbol(a.queryString, "eglQueryString");
        symbol(a.getError, "eglGetError");
        symbol(a.getDisplay, "eglGetDisplay");
        symbol(a.initialize, "eglInitialize");
        symbol(a.terminate, "eglTerminate");
        symbol(a.chooseConfig, "eglChooseConfig");
        symbol(a.bindApi, "eglBindAPI");
        symbol(a.createContext, "eglCreateContext");
        symbol(a.makeCurrent, "eglMakeCurrent");
        symbol(a.destroyContext, "eglDestroyContext");
        symbol(a.releaseThread, "eglReleaseThread");
        if (!a.error.empty()) return a;
        a.getPlatformDisplay =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(a.getProcAddress("eglGetPlatformDisplayEXT"));
        a.queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(a.getProcAddress("eglQueryDevicesEXT"));
        a.queryDeviceString =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(a.getProcAddress("eglQueryDeviceStringEXT"));
        return a;
    }
};

// One display to try, and what to call it in a message.
struct DisplayCandidate {
    EGLDisplay display;
    std::string name;
};

// The displays to try (see the top of this file): with `fallbacks` false the
// surfaceless one, with `fallbacks` true the devices and the default display. When
// there is none, `why` says so.
std::vector<DisplayCandidate> Displays(const EglApi& egl, bool fallbacks, std::string& why) {
    std::vector<DisplayCandidate> displays;
    // NULL when the library lacks EGL_EXT_client_extensions; the checks below then fail.
    const char* client = egl.queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    bool platforms = HasExtension(client, "EGL_EXT_platform_base") && egl.getPlatformDisplay != nullptr;
    if (!fallbacks) {
        if (!platforms || !HasExtension(client, "EGL_MESA_platform_surfaceless")) {
            why = "no EGL_MESA_platform_surfaceless";
            return displays;
        }
        EGLDisplay display = egl.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display != EGL_NO_DISPLAY)
            displays.push_back({display, "the surfaceless platform"});
        else
            why = "no surfaceless display (" + Hex(egl.getError()) + ")";
        return displays;
    }
    if (platforms && HasExtension(client, "EGL_EXT_platform_device") && egl.queryDevices != nullptr) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (egl.queryDevices(16, devices, &count)) {
            // Mesa's software device (EGL_MESA_device_software) first: the goldens' rasteriser.
            std::vector<DisplayCandidate> hardware;
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay display = egl.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (display == EGL_NO_DISPLAY) continue;
                const char* extensions =
                    egl.queryDeviceString != nullptr ? egl.queryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
                std::string name = "EGL device " + std::to_string(i);
                if (HasExtension(extensions, "EGL_MESA_device_software"))
                    displays.push_back({display, name + " (software)"});
                else
                    hardware.push_back({display, name});
            }
            displays.insert(displays.end(), hardware.begin(), hardware.end());
        }
    }
    EGLDisplay display = egl.getDisplay(EGL_DEFAULT_DISPLAY);
    if (display != EGL_NO_DISPLAY)
        displays.push_back({display, "the default display"});
    else
        why += std::string(why.empty() ? "" : ", ") + "no default display";
    return displays;
}

class EglContext : public HeadlessContext {
public:
    EglContext(int width, int height, std::string& why) : egl_(EglApi::Get()) {
        if (!egl_.error.empty()) {
            why = egl_.error;
            return;
        }
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);  // llvmpipe, as the goldens (see the top)
        // Surfaceless first; the others only when it is missing or fails.
        std::string reasons;
        for (bool fallbacks : {false, true}) {
            std::string none;
            for (const DisplayCandidate& candidate : Displays(egl_, fallbacks, none)) {
                std::string reason;
                if (MakeCurrent(candidate.display, reason)) break;
                reasons += (reasons.empty() ? "" : ", ") + candidate.name + ": " + reason;
            }
            if (!none.empty()) reasons += (reasons.empty() ? "" : ", ") + none;
            if (context_ != EGL_NO_CONTEXT) break;
        }
        if (context_ == EGL_NO_CONTEXT) {
            why = reasons.empty() ? "no EGL display" : reasons;
            return;
        }
        auto load = [](const char* name) { return reinterpret_cast<GLADapiproc>(EglApi::Get().getProcAddress(name)); };
        if (gladLoadGL(load) == 0) {
            why = "glad cannot load OpenGL 3.3 core through eglGetProcAddress";
            return;
        }
        ready_ = CreateFramebuffer(width, height, why);
        if (ready_) topRowFirst_ = PutOriginAtUpperLeft();
    }

    ~EglContext() override {
        if (context_ == EGL_NO_CONTEXT) return;
        if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
        if (renderbuffers_[0] != 0) glDeleteRenderbuffers(2, renderbuffers_);
        egl_.makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        egl_.destroyContext(display_, context_);
        // No eglTerminate: it would unload Mesa's driver, and LeakSanitizer (the asan
        // suite) could not name the module of the few bytes Mesa leaves allocated. The
        // display lives until the process ends, as the opened libOSMesa does.
        egl_.releaseThread();
    }

    const char* Name() const override { return "egl"; }
    bool TopRowFirst() const override { return topRowFirst_; }
    bool Ready() const { return ready_; }

private:
    // Initialises the display and makes an OpenGL 3.3 core context current on it
    // without a surface. On failure leaves nothing behind and says why.
    bool MakeCurrent(EGLDisplay display, std::string& why) {
        EGLint major = 0, minor = 0;
        if (!egl_.initialize(display, &major, &minor)) {
            why = "eglInitialize failed (" + Hex(egl_.getError()) + ")";
            return false;
        }
        auto fail = [&](const std::string& what) {
            why = what;
            egl_.terminate(display);
            return false;
        };
        const char* extensions = egl_.queryString(display, EGL_EXTENSIONS);
        if (!HasExtension(extensions, "EGL_KHR_surfaceless_context")) return fail("no EGL_KHR_surfaceless_context");
        // The version and profile attributes are EGL 1.5's, or EGL_KHR_create_context's (same values).
        if ((major == 1 && minor < 5) && !HasExtension(extensions, "EGL_KHR_create_context"))
            return fail("EGL " + std::to_string(major) + "." + std::to_string(minor) + " without EGL_KHR_create_context");
        if (!egl_.bindApi(EGL_OPENGL_API)) return fail("no desktop OpenGL (eglBindAPI failed)");

        // Any config that renders OpenGL; no surface type is needed, as there is no surface.
        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!egl_.chooseConfig(display, configAttributes, &config, 1, &configs) || configs < 1) {
            if (!HasExtension(extensions, "EGL_KHR_no_config_context")) return fail("no OpenGL config");
            config = EGL_NO_CONFIG_KHR;
        }
        const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                            EGL_CONTEXT_MINOR_VERSION, 3,
                                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                            EGL_NONE};
        EGLContext context = egl_.createContext(display, config, EGL_NO_CONTEXT, contextAttributes);
        if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context (" + Hex(egl_.getError()) + ")");
        if (!egl_.makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
            why = "eglMakeCurrent without a surface failed (" + Hex(egl_.getError()) + ")";
            egl_.destroyContext(display, context);
            egl_.terminate(display);
            return false;
        }
        display_ = display;
        context_ = context;
        return true;
    }

    // The frame's buffers: what OSMesa's attributes ask for (headless.cpp).
    bool CreateFramebuffer(int width, int height, std::string& why) {
        glGenRenderbuffers(2, renderbuffers_);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);  // for drawing and for glReadPixels
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        GLenum error = glGetError();
        if (status == GL_FRAMEBUFFER_COMPLETE && error == GL_NO_ERROR) return true;
        why = "no " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer object (status " +
              Hex(EGLint(status)) + ", error " + Hex(EGLint(error)) + ")";
        return false;
    }

    // glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE) when the context has
    // GL_ARB_clip_control (see the top of this file): window y then points down, and the
    // facing of triangles stays as it was. Looked up here, not through glad, so it does
    // not depend on the extensions the loader was generated with.
    bool PutOriginAtUpperLeft() {
        GLint count = 0;
        glGetIntegerv(GL_NUM_EXTENSIONS, &count);
        bool found = false;
        for (GLint i = 0; i < count && !found; ++i)
            found = std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))),
                                "GL_ARB_clip_control") == 0;
        using ClipControl = void(GLAD_API_PTR*)(GLenum origin, GLenum depth);
        auto clipControl = reinterpret_cast<ClipControl>(egl_.getProcAddress("glClipControl"));
        if (!found || clipControl == nullptr) return false;
        const GLenum upperLeft = 0x8CA2, negativeOneToOne = 0x935E;  // GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE
        clipControl(upperLeft, negativeOneToOne);
        return glGetError() == GL_NO_ERROR;
    }

    const EglApi& egl_;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint renderbuffers_[2] = {0, 0};  // colour, depth and stencil
    GLuint framebuffer_ = 0;
    bool ready_ = false;
    bool topRowFirst_ = false;
};

}  // namespace

std::unique_ptr<HeadlessContext> CreateEglContext(int width, int height, std::string& why) {
    auto context = std::make_unique<EglContext>(width, height, why);
    if (!context->Ready()) return nullptr;
    return context;
}

}  // namespace ase
