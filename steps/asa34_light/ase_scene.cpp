// ase_scene.cpp - asa23 (section 2.2): the *SCENE block: the scene's timeline.
#include "ase_parser.h"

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


}  // namespace ase
