// ase_scene.cpp - asa23 (section 2.2): the *SCENE block: the scene's timeline.
#include "ase_parser.h"

#include <cstdio>

#include "inspect.h"

namespace ase {

// asa23 (section 2.2): *SCENE { *SCENE_FIRSTFRAME  *SCENE_LASTFRAME  *SCENE_FRAMESPEED  *SCENE_TICKSPERFRAME }
void AseParser::ReadScene(AseScene& scene) {
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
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
