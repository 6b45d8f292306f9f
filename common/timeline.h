// common/timeline.h - a scene's time, and the one place that converts it.
//
// 3ds Max counts time in ticks (asa23, section 2.2): a frame is ticksPerFrame ticks,
// and the scene plays framesPerSecond frames a second from its first frame. The
// driver's clock counts seconds after the first frame; the model works in ticks.
#pragma once

namespace ase {

struct Timeline {
    double firstFrame = 0;
    double lastFrame = 0;
    double framesPerSecond = 30;
    double ticksPerFrame = 160;  // Max's default

    double FrameAt(double seconds) const { return firstFrame + seconds * framesPerSecond; }
    double SecondsAt(double frame) const { return (frame - firstFrame) / framesPerSecond; }
    double TickAt(double seconds) const { return FrameAt(seconds) * ticksPerFrame; }
    double TickAtFrame(double frame) const { return frame * ticksPerFrame; }
    double FrameAtTick(double tick) const { return tick / ticksPerFrame; }
    double Length() const { return (lastFrame - firstFrame) / framesPerSecond; }  // in seconds
};

}  // namespace ase
