#include "common/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace ase {

std::optional<double> ToNumber(std::string_view text) {
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

namespace {

// Walks argv; flags take their value from the next argument.
class ArgCursor {
public:
    ArgCursor(int argc, const char* const* argv) : argc_(argc), argv_(argv) {}
    bool Done() const { return i_ >= argc_; }
    std::string_view Next() { return argv_[i_++]; }
    std::string_view Value(std::string_view flag) {
        if (Done()) throw UsageError(std::string(flag) + " needs a value");
        return Next();
    }

private:
    int argc_;
    const char* const* argv_;
    int i_ = 1;  // argv[0] is the program
};

double ParseNumber(std::string_view flag, std::string_view text) {
    std::optional<double> value = ToNumber(text);
    if (!value || *value < 0) throw UsageError(std::string(flag) + " wants a number >= 0, not '" + std::string(text) + "'");
    return *value;
}

void ParseSize(std::string_view text, int& width, int& height) {
    auto bad = [&] { return UsageError("--size wants WxH between 16x16 and 8192x8192, not '" + std::string(text) + "'"); };
    size_t x = text.find('x');
    if (x == std::string_view::npos) throw bad();
    auto number = [&](std::string_view part, int& out) {
        auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
        if (ec != std::errc() || end != part.data() + part.size() || out < 16 || out > 8192) throw bad();
    };
    number(text.substr(0, x), width);
    number(text.substr(x + 1), height);
}

void SetModel(std::string& model, std::string_view arg) {
    if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option '" + std::string(arg) + "'");
    if (!model.empty()) throw UsageError("more than one model given ('" + model + "', '" + std::string(arg) + "')");
    model = std::string(arg);
}

}  // namespace

ViewerOptions ParseViewerOptions(int argc, const char* const* argv, const std::vector<StepOption>& stepOptions) {
    ViewerOptions o;
    ArgCursor args(argc, argv);
    while (!args.Done()) {
        std::string_view a = args.Next();
        auto own = std::find_if(stepOptions.begin(), stepOptions.end(), [&](const StepOption& s) { return s.flag == a; });
        if (own != stepOptions.end()) {
            o.stepOptions[own->flag] = own->valueName.empty() ? "" : std::string(args.Value(a));
            continue;
        }
        if (a == "--help" || a == "-h") o.help = true;
        else if (a == "--headless") o.headless = true;
        else if (a == "--backend") {
            std::string_view name = args.Value(a);
            std::optional<HeadlessBackend> backend = ParseHeadlessBackend(name);
            if (!backend) throw UsageError("--backend wants osmesa, egl or auto, not '" + std::string(name) + "'");
            o.backend = *backend;
            o.headless = true;
        }
        else if (a == "--load-only") o.loadOnly = true;
        else if (a == "--screenshot") {
            o.screenshot = std::string(args.Value(a));
            if (o.screenshot.empty()) throw UsageError("--screenshot needs a file name");
        } else if (a == "--size") ParseSize(args.Value(a), o.width, o.height);
        else if (a == "--frame") o.frame = ParseNumber(a, args.Value(a));
        else if (a == "--time") o.seconds = ParseNumber(a, args.Value(a));
        else if (a == "--bench") {
            double frames = ParseNumber(a, args.Value(a));
            if (frames < 1 || frames > 1e6 || frames != double(int(frames))) throw UsageError("--bench wants a whole number of frames");
            o.benchFrames = int(frames);
            o.headless = true;
        }
        else SetModel(o.model, a);
    }
    if (o.frame && o.seconds) throw UsageError("--frame and --time exclude each other");
    return o;
}

std::optional<HeadlessBackend> ParseHeadlessBackend(std::string_view name) {
    if (name == "osmesa") return HeadlessBackend::OsMesa;
    if (name == "egl") return HeadlessBackend::Egl;
    if (name == "auto") return HeadlessBackend::Auto;
    return std::nullopt;
}

HeadlessBackend ResolveHeadlessBackend(HeadlessBackend given) {
    if (given != HeadlessBackend::Unset) return given;
    const char* value = std::getenv("ASE_HEADLESS_BACKEND");
    if (value == nullptr || *value == '\0') return HeadlessBackend::Auto;
    std::optional<HeadlessBackend> backend = ParseHeadlessBackend(value);
    if (!backend) throw UsageError(std::string("ASE_HEADLESS_BACKEND wants osmesa, egl or auto, not '") + value + "'");
    return *backend;
}

const char* HeadlessBackendName(HeadlessBackend backend) {
    switch (backend) {
    case HeadlessBackend::OsMesa: return "osmesa";
    case HeadlessBackend::Egl: return "egl";
    default: return "auto";
    }
}

TextOptions ParseTextOptions(int argc, const char* const* argv) {
    TextOptions o;
    ArgCursor args(argc, argv);
    while (!args.Done()) {
        std::string_view a = args.Next();
        if (a == "--help" || a == "-h") o.help = true;
        else if (a == "--out") o.out = std::string(args.Value(a));
        else SetModel(o.model, a);
    }
    return o;
}

std::string ViewerUsage(const std::string& step, const std::vector<StepOption>& stepOptions) {
    std::string usage = "usage: " + step + " [MODEL] [--headless] [--backend osmesa|egl] [--screenshot FILE.png] [--size WxH] [--frame N | --time SECONDS]";
    for (const StepOption& option : stepOptions)
        usage += " [" + option.flag + (option.valueName.empty() ? "" : " " + option.valueName) + "]";
    return usage + " [--help]";
}

std::string TextUsage(const std::string& step) {
    return "usage: " + step + " [MODEL] [--out FILE] [--help]";
}

int ReportUsageError(const std::string& step, const UsageError& e, const std::string& usage) {
    std::fprintf(stderr, "%s: error: %s\n%s\n", step.c_str(), e.what(), usage.c_str());
    return 2;
}

}  // namespace ase
