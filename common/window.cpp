// common/window.cpp - the window backend: GLFW, GL 3.3 core forward-compatible, vsync,
// keyboard and mouse for the camera. With --screenshot it renders one frame, saves it
// through the same read-back as the headless backend, and closes.
#include "common/gl.h"
#define GLFW_INCLUDE_NONE  // glad provides the GL API
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "common/viewer.h"

namespace ase {
namespace {

struct WindowState {
    Viewer& viewer;
    Clock clock;
    bool screenshotRequested = false;
    int screenshotCount = 0;
    bool dragging = false, panning = false;
    double lastX = 0, lastY = 0;
};

WindowState& StateOf(GLFWwindow* window) { return *static_cast<WindowState*>(glfwGetWindowUserPointer(window)); }

void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    if (action == GLFW_RELEASE) return;
    WindowState& s = StateOf(window);
    OrbitCamera& camera = s.viewer.Camera();
    const float turn = 5.0f, pan = 0.05f;
    switch (key) {
        case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(window, GLFW_TRUE); break;
        case GLFW_KEY_LEFT: camera.Orbit(turn, 0); break;
        case GLFW_KEY_RIGHT: camera.Orbit(-turn, 0); break;
        case GLFW_KEY_UP: camera.Orbit(0, turn); break;
        case GLFW_KEY_DOWN: camera.Orbit(0, -turn); break;
        case GLFW_KEY_W: camera.Zoom(0.9f); break;
        case GLFW_KEY_S: camera.Zoom(1.0f / 0.9f); break;
        case GLFW_KEY_A: camera.Pan(-pan, 0); break;
        case GLFW_KEY_D: camera.Pan(pan, 0); break;
        case GLFW_KEY_Q: camera.Pan(0, -pan); break;
        case GLFW_KEY_E: camera.Pan(0, pan); break;
        case GLFW_KEY_R: camera.Reset(); break;
        case GLFW_KEY_G: if (action == GLFW_PRESS) s.viewer.showGrid = !s.viewer.showGrid; break;
        case GLFW_KEY_F: if (action == GLFW_PRESS) s.viewer.wireframe = !s.viewer.wireframe; break;
        // asa34 on: lit or flat shading (the steps before draw flat only).
        case GLFW_KEY_N: if (action == GLFW_PRESS) s.viewer.flatShading = !s.viewer.flatShading; break;
        case GLFW_KEY_P:
        case GLFW_KEY_F12: if (action == GLFW_PRESS) s.screenshotRequested = true; break;
        // Animation: space plays/pauses, , and . step a frame, [ and ] change the speed, L loops.
        case GLFW_KEY_SPACE: if (action == GLFW_PRESS) s.clock.TogglePlay(); break;
        case GLFW_KEY_COMMA: s.clock.Step(-s.viewer.SecondsPerFrame()); break;
        case GLFW_KEY_PERIOD: s.clock.Step(s.viewer.SecondsPerFrame()); break;
        case GLFW_KEY_LEFT_BRACKET: s.clock.ScaleSpeed(0.5); break;
        case GLFW_KEY_RIGHT_BRACKET: s.clock.ScaleSpeed(2.0); break;
        case GLFW_KEY_L: if (action == GLFW_PRESS) s.clock.ToggleLoop(); break;
        default: break;
    }
}

void OnMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
    WindowState& s = StateOf(window);
    bool down = action == GLFW_PRESS;
    if (button == GLFW_MOUSE_BUTTON_LEFT) s.dragging = down;
    if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) s.panning = down;
    glfwGetCursorPos(window, &s.lastX, &s.lastY);
}

void OnCursor(GLFWwindow* window, double x, double y) {
    WindowState& s = StateOf(window);
    double dx = x - s.lastX, dy = y - s.lastY;
    s.lastX = x;
    s.lastY = y;
    if (s.dragging) s.viewer.Camera().Orbit(float(-dx * 0.4), float(dy * 0.4));
    if (s.panning) s.viewer.Camera().Pan(float(-dx * 0.004), float(dy * 0.004));
}

void OnScroll(GLFWwindow* window, double /*dx*/, double dy) {
    StateOf(window).viewer.Camera().Zoom(float(std::pow(0.9, dy)));
}

void OnGlfwError(int code, const char* description) {
    std::fprintf(stderr, "GLFW error %d: %s\n", code, description);
}

std::string FileName(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Owns GLFW and the window; shuts the lesson down first (it holds GL objects).
class GlfwWindow {
public:
    GlfwWindow(const std::string& title, int width, int height) {
        glfwSetErrorCallback(OnGlfwError);
        if (!glfwInit()) return;
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, 0);  // no MSAA: the same pixels as the headless backend
        window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
        if (window_ == nullptr) return;
        glfwMakeContextCurrent(window_);
        ready_ = gladLoadGL(glfwGetProcAddress) != 0;
        glfwSwapInterval(1);  // vsync
    }
    ~GlfwWindow() {
        if (window_ != nullptr) glfwDestroyWindow(window_);
        glfwTerminate();
    }
    bool Ready() const { return ready_; }
    GLFWwindow* Handle() const { return window_; }

private:
    GLFWwindow* window_ = nullptr;
    bool ready_ = false;
};


}  // namespace

int RunWindowed(Viewer& viewer) {
    const ViewerOptions& options = viewer.Options();
    const std::string title = viewer.Step().name + " - " + FileName(viewer.ModelPath());
    GlfwWindow window(title, options.width, options.height);
    if (!window.Ready()) return -1;  // the caller falls back to headless
    ShutdownGuard guard{viewer};
    viewer.CreateDevice();

    WindowState state{viewer, Clock(viewer.StartSeconds())};
    GLFWwindow* handle = window.Handle();
    glfwSetWindowUserPointer(handle, &state);
    glfwSetKeyCallback(handle, OnKey);
    glfwSetMouseButtonCallback(handle, OnMouseButton);
    glfwSetCursorPosCallback(handle, OnCursor);
    glfwSetScrollCallback(handle, OnScroll);

    const bool oneShot = !options.screenshot.empty();
    double lastTime = glfwGetTime(), titleTime = lastTime;
    int framesSinceTitle = 0;
    while (!glfwWindowShouldClose(handle)) {
        double now = glfwGetTime();
        if (!oneShot) state.clock.Advance(now - lastTime);
        lastTime = now;
        state.clock.Wrap(viewer.LoopSeconds());  // a static scene has no timeline

        int width = 0, height = 0;
        glfwGetFramebufferSize(handle, &width, &height);  // pixels, not screen units (HiDPI)
        viewer.FrameMove(state.clock.Seconds());
        if (width > 0 && height > 0) viewer.Render(width, height);

        if (oneShot || state.screenshotRequested) {
            std::string path = oneShot ? options.screenshot
                                       : viewer.Step().name + "-" + std::to_string(++state.screenshotCount) + ".png";
            state.screenshotRequested = false;
            bool ok = WriteScreenshot(viewer.ReadFramebuffer(width, height), path);
            if (oneShot) return ok ? 0 : 3;
        }
        glfwSwapBuffers(handle);
        glfwPollEvents();

        ++framesSinceTitle;
        if (now - titleTime >= 0.5) {
            char text[512];
            std::snprintf(text, sizeof text, "%s - frame %.1f%s x%g%s - %.0f fps", title.c_str(),
                          viewer.FrameAt(state.clock.Seconds()), state.clock.Playing() ? "" : " (paused)",
                          state.clock.Speed(), state.clock.Looping() ? "" : " no loop",
                          framesSinceTitle / (now - titleTime));
            glfwSetWindowTitle(handle, text);
            titleTime = now;
            framesSinceTitle = 0;
        }
    }
    return 0;
}

}  // namespace ase
