// common/options.h - the command line shared by every step.
//
// Viewer steps (asa04 on):
//   STEP [MODEL] [--headless] [--backend osmesa|egl] [--screenshot FILE.png] [--size WxH]
//        [--frame N | --time SECONDS] [STEP OPTIONS] [--help]
// and, for tests and benchmarks, --load-only and --bench N.
// Text steps (asa01-asa03):
//   STEP [MODEL] [--out FILE] [--help]
// Unknown flags and bad values throw UsageError; main prints it with the usage line.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/error.h"

namespace ase {

// An option of one step's own (asa21's --print-tm, asa25's --check, ...).
struct StepOption {
    std::string flag;       // "--print-world"
    std::string valueName;  // "FRAME", or "" for a switch
    std::string help;       // one line for --help
};

// The headless backend (common/headless.cpp): OSMesa, or EGL on Mesa's surfaceless
// platform; Auto takes OSMesa when it works, else EGL.
enum class HeadlessBackend { Unset, Auto, OsMesa, Egl };

struct ViewerOptions {
    std::string model;       // as given; empty = the step's lesson model
    bool headless = false;   // --headless
    HeadlessBackend backend = HeadlessBackend::Unset;  // --backend osmesa|egl|auto (implies --headless)
    std::string screenshot;  // --screenshot FILE.png: render one frame, save it, exit
    int width = 800;         // --size WxH
    int height = 600;
    std::optional<double> frame;    // --frame N   (a frame number of the scene)
    std::optional<double> seconds;  // --time SECONDS
    int benchFrames = 0;             // --bench N: render N frames headless, print the frame rate
    bool loadOnly = false;           // --load-only: read the model and its textures, then exit
    bool help = false;
    std::map<std::string, std::string> stepOptions;  // the step's own options given: flag -> value ("" for a switch)
};

struct TextOptions {
    std::string model;  // as given; empty = the step's lesson model
    std::string out;    // --out FILE; empty = stdout
    bool help = false;
};

// A command-line number: the whole text, finite; nothing otherwise.
std::optional<double> ToNumber(std::string_view text);

ViewerOptions ParseViewerOptions(int argc, const char* const* argv, const std::vector<StepOption>& stepOptions = {});
TextOptions ParseTextOptions(int argc, const char* const* argv);

// "osmesa", "egl" or "auto"; nullopt for any other name.
std::optional<HeadlessBackend> ParseHeadlessBackend(std::string_view name);
// An Unset backend takes its value from the environment variable ASE_HEADLESS_BACKEND
// (osmesa, egl or auto), else Auto. A bad value throws UsageError.
HeadlessBackend ResolveHeadlessBackend(HeadlessBackend given);
const char* HeadlessBackendName(HeadlessBackend backend);  // "osmesa", "egl", "auto"

std::string ViewerUsage(const std::string& step, const std::vector<StepOption>& stepOptions = {});
std::string TextUsage(const std::string& step);

// Prints "STEP: error: WHAT" and the usage line on stderr; returns the exit code for usage errors (2).
int ReportUsageError(const std::string& step, const UsageError& e, const std::string& usage);

}  // namespace ase
