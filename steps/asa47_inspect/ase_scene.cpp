// ase_scene.cpp - asa23 (section 2.2): the *SCENE block: the scene's timeline.
#include "ase_parser.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "inspect.h"

namespace ase {

// asa41 (section 4.1): the letters to change, add or drop to make one key the other (case aside).
namespace {
size_t EditDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            size_t above = row[j];
            bool same = std::toupper((unsigned char)a[i - 1]) == std::toupper((unsigned char)b[j - 1]);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}
}  // namespace

// A *SCENE_ key that is no key of the block but one or two letters from exactly one, as that
// key, with a warning ("*SCENE_TICKSPERFxRAME" has been seen in a real export).
std::string AseParser::SceneKey(const std::string& line) {
    static const char* const kKnown[] = {"*SCENE_FIRSTFRAME", "*SCENE_LASTFRAME", "*SCENE_FRAMESPEED",
                                         "*SCENE_TICKSPERFRAME", "*SCENE_FILENAME", "*SCENE_BACKGROUND_STATIC",
                                         "*SCENE_AMBIENT_STATIC", "*SCENE_BACKGROUND_ANIM", "*SCENE_AMBIENT_ANIM",
                                         "*SCENE_ENVMAP"};
    std::string_view key = KeyOf(line);
    if (key.size() < 7 || !KeyIs(key.substr(0, 7), "*SCENE_")) return line;
    const char* nearest = nullptr;
    size_t best = 3, ties = 0;
    for (const char* known : kKnown) {
        if (key.size() > std::string_view(known).size() + 2) continue;  // more than two letters longer (a line of megabytes)
        size_t distance = EditDistance(key, known);
        if (distance == 0) return line;
        if (distance < best) best = distance, nearest = known, ties = 0;
        else if (distance == best) ++ties;
    }
    if (nearest == nullptr || ties > 0) return line;
    Warn(reader_.Path(), reader_.Line(), std::string(key) + " is no *SCENE key; read as " + nearest);
    return nearest + line.substr(key.size());
}

// asa23 (section 2.2): *SCENE { *SCENE_FIRSTFRAME  *SCENE_LASTFRAME  *SCENE_FRAMESPEED  *SCENE_TICKSPERFRAME }
void AseParser::ReadScene(AseScene& scene) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        line = SceneKey(line);  // asa41
        if (KeyIs(line, "*SCENE_FIRSTFRAME")) {
            scene.firstFrame = ValueScanner(reader_, line).Int("first frame");
        } else if (KeyIs(line, "*SCENE_LASTFRAME")) {
            scene.lastFrame = ValueScanner(reader_, line).Int("last frame");
        } else if (KeyIs(line, "*SCENE_FRAMESPEED")) {
            scene.frameSpeed = ValueScanner(reader_, line).Int("frames a second");
            if (scene.frameSpeed <= 0) reader_.Fail("*SCENE_FRAMESPEED must be at least 1 frame a second");
        } else if (KeyIs(line, "*SCENE_TICKSPERFRAME")) {
            scene.ticksPerFrame = ValueScanner(reader_, line).Int("ticks a frame");
            if (scene.ticksPerFrame <= 0) reader_.Fail("*SCENE_TICKSPERFRAME must be at least 1 tick a frame");
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    if (scene.lastFrame < scene.firstFrame)  // at the block's "}": the two may come in any order
        reader_.Fail("*SCENE_LASTFRAME " + std::to_string(scene.lastFrame) + " comes before *SCENE_FIRSTFRAME " +
                     std::to_string(scene.firstFrame));
}

// --print-scene: the scene's timing, and where --frame or --time falls in it.
void PrintScene(const AseScene& scene, const ViewerOptions& options) {
    const Timeline times = scene.Times();
    double seconds = options.seconds ? *options.seconds : options.frame ? times.SecondsAt(*options.frame) : 0.0;
    double tick = scene.TickAt(seconds);
    std::printf("frames %d to %d, %d frames a second, %d ticks a frame: %.4f seconds\n", scene.firstFrame,
                scene.lastFrame, scene.frameSpeed, scene.ticksPerFrame,
                times.Length());
    std::printf("%.4f seconds after the first frame = frame %.4f = tick %.1f\n", seconds, scene.FrameAtTick(tick), tick);
}

}  // namespace ase
