#include "common/app.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "common/error.h"
#include "common/gl.h"
#include "common/model_path.h"
#include "common/viewer.h"

namespace ase {
namespace {

// Render state every frame starts from: depth test, back faces culled, and
// clockwise front faces as in Direct3D (see camera.h and docs/conventions.md).
void SetLessonRenderState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);  // Direct3D's default: clockwise triangles face the viewer
}

}  // namespace

void Context::SetTimeline(const Timeline& timeline) {
    timeline_ = timeline;
    timeline_.lastFrame = std::max(timeline.firstFrame, timeline.lastFrame);
    if (timeline.framesPerSecond <= 0) timeline_.framesPerSecond = 30;
}

Viewer::Viewer(const StepInfo& step, Lesson& lesson, Context context)
    : step_(step), lesson_(lesson), context_(std::move(context)) {}

Viewer::~Viewer() { Shutdown(); }

void Viewer::Init() {
    initialized_ = true;  // from here on Shutdown must call Destroy, even if Init throws
    lesson_.Init(context_);
    camera_.Frame(context_.BoundsMin(), context_.BoundsMax());
}

void Viewer::CreateDevice() {
    grid_ = std::make_unique<Grid>();
    grid_->Build(context_.BoundsMin(), context_.BoundsMax());
}

void Viewer::Shutdown() {
    if (!initialized_) return;
    initialized_ = false;
    lesson_.Destroy();
    grid_.reset();
}

void Viewer::Reload(const std::string& modelPath) {
    lesson_.Destroy();
    context_ = Context(modelPath, context_.Options());
    lesson_.Init(context_);
    camera_.Frame(context_.BoundsMin(), context_.BoundsMax());
    if (grid_) grid_->Build(context_.BoundsMin(), context_.BoundsMax());
}

void Viewer::FrameMove(double seconds) { lesson_.FrameMove(seconds); }

void Viewer::Render(int width, int height) {
    glViewport(0, 0, width, height);
    glClearColor(0.15f, 0.16f, 0.19f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    SetLessonRenderState();
    float aspect = float(width) / float(std::max(height, 1));
    Frame frame;
    frame.view = camera_.View();
    frame.projection = camera_.Projection(aspect);
    frame.eye = camera_.Eye();
    frame.wireframe = wireframe;
    if (showGrid) grid_->Draw(frame.projection * frame.view);
    lesson_.Render(frame);
}

void Viewer::LessonKey(int key) {
    for (const StepKey& k : step_.keys)
        if (key == k.key) lesson_.OnKey(k.key);
}

Image Viewer::ReadFramebuffer(int width, int height, bool topRowFirst) const {
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glFinish();
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows start at the bottom; PNG rows start at the top.
    const size_t row = size_t(width) * 4;
    for (int y = 0; !topRowFirst && y < height / 2; ++y)
        std::swap_ranges(image.rgba.begin() + long(y * row), image.rgba.begin() + long((y + 1) * row),
                         image.rgba.begin() + long((height - 1 - y) * row));
    for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
    return image;
}

double Viewer::StartSeconds() const {
    const ViewerOptions& options = context_.Options();
    if (options.seconds) return *options.seconds;
    if (options.frame) return std::max(0.0, context_.Times().SecondsAt(*options.frame));
    return 0;
}

double Viewer::LoopSeconds() const { return context_.Times().Length(); }

bool WriteScreenshot(const Image& image, const std::string& path) {
    if (!SavePng(image, path)) return false;
    std::error_code ec;
    auto absolute = std::filesystem::absolute(path, ec);
    std::printf("wrote %s\n", (ec ? path : absolute.lexically_normal().string()).c_str());
    std::fflush(stdout);
    return true;
}

bool DisplayAvailable() {
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(name);
        if (value != nullptr && *value != '\0') return true;
    }
    return false;
}

namespace {

// --help: the usage line, every option, the window's keys, and the step's own options.
void PrintViewerHelp(const StepInfo& step) {
    std::printf("%s\n\n"
                "  MODEL              an ASE file (default: %s in %s)\n"
                "  --headless         render offscreen, write a PNG, exit\n"
                "  --backend NAME     the headless backend, implies --headless: osmesa, egl\n"
                "                     (Mesa's surfaceless EGL) or auto (the default: OSMesa when\n"
                "                     it works, else EGL; ASE_HEADLESS_BACKEND=NAME changes it)\n"
                "  --screenshot FILE  render one frame to FILE (PNG) and exit\n"
                "  --size WxH         frame size in pixels (default 800x600)\n"
                "%s"
                "  --load-only        read the model and its textures, report problems, exit:\n"
                "                     no window, no OpenGL (exit 0 when the model loads)\n"
                "  --bench N          render N frames headless, a scene frame apart, and print\n"
                "                     the frame rate (the last frame is the screenshot)\n"
                "\nIn the window: drag or arrows orbit, right-drag or A/D/Q/E pan, wheel or W/S zoom,\n"
                "R resets the camera, G toggles the grid, F toggles wireframe, P or F12 saves a\n"
                "screenshot, Esc quits.%s\n",
                ViewerUsage(step.name, step.options).c_str(), step.defaultModel.c_str(), ModelsDir().c_str(),
                step.timeline ? "  --frame N          show the scene at frame N\n"
                                "  --time SECONDS     show the scene SECONDS after its first frame\n"
                              : "",
                step.timeline ? " Space plays or pauses, , and . step a frame, [ and ] change\n"
                                "the speed, L turns looping on and off. The time runs only in a window; headless\n"
                                "runs are fixed."
                              : "");
    for (const StepKey& key : step.keys) std::printf("%c: %s\n", key.key, key.help.c_str());
    if (!step.options.empty()) std::printf("\nThis step's own options:\n");
    for (const StepOption& option : step.options) {
        std::string flag = option.flag + (option.valueName.empty() ? "" : " " + option.valueName);
        std::printf("  %-20s %s\n", flag.c_str(), option.help.c_str());
    }
}

// Mesa's software renderer (llvmpipe) takes fresh memory for its vertex buffers on every
// draw. With glibc's defaults a block over 128 KB is mapped anew and unmapped when freed,
// and a freed top of the heap goes back to the system, so each frame page-faults the same
// memory in again: a quarter of the lit crowd's frame time in asa36 (docs/performance.md).
void KeepFreedMemory() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD, 32 << 20);   // glibc's largest: blocks up to 32 MB come from the heap
    mallopt(M_TRIM_THRESHOLD, 128 << 20);  // and the heap keeps up to 128 MB it no longer uses
#endif
}

}  // namespace

int RunViewer(int argc, char** argv, const StepInfo& step, Lesson& lesson) {
    KeepFreedMemory();
    ViewerOptions options;
    try {
        options = ParseViewerOptions(argc, argv, step.options);
        options.backend = ResolveHeadlessBackend(options.backend);
    } catch (const UsageError& e) {
        return ReportUsageError(step.name, e, ViewerUsage(step.name, step.options));
    }
    if (options.help) {
        PrintViewerHelp(step);
        return 0;
    }

    Context context(ResolveModelPath(options.model, step.defaultModel), options);
    try {
        int exitCode = 0;
        if (lesson.RunCommand(context, exitCode)) return exitCode;
    } catch (const InputError& e) {
        return ReportError(e);
    } catch (const UsageError& e) {  // a step option's value it cannot use
        return ReportUsageError(step.name, e, ViewerUsage(step.name, step.options));
    }

    // The model is read before any window or GL context is made: bad input is
    // reported at once, and a --headless run that fails never starts OpenGL.
#ifdef __EMSCRIPTEN__
    // In the browser emscripten_set_main_loop (window.cpp) unwinds the stack of the
    // functions that called it, this one included: the viewer lives on the heap, as long
    // as the page. (main's frame, which holds the lesson, stays: it was entered first.)
    Viewer& viewer = *new Viewer(step, lesson, std::move(context));
#else
    Viewer viewer(step, lesson, std::move(context));
#endif
    try {
        viewer.Init();
        if (options.loadOnly) {
            viewer.Shutdown();
            return 0;
        }
#ifdef __EMSCRIPTEN__
        return RunWindowed(viewer);  // the page's canvas; there is no headless backend
#else
        if (!options.headless) {
            if (DisplayAvailable()) {
                int result = RunWindowed(viewer);
                if (result >= 0) return result;
                std::fprintf(stderr, "%s: no window could be opened, rendering headless instead\n", step.name.c_str());
            } else {
                std::fprintf(stderr, "%s: no display found, rendering headless (--headless silences this)\n",
                             step.name.c_str());
            }
        }
        return RunHeadless(viewer);
#endif
    } catch (const InputError& e) {
        viewer.Shutdown();  // no GL objects were made yet: Destroy only frees memory
        return ReportError(e);
    } catch (const UsageError& e) {  // a step option's value that Init cannot use (--instances 0)
        viewer.Shutdown();
        return ReportUsageError(step.name, e, ViewerUsage(step.name, step.options));
    }
}

}  // namespace ase
