// common/clock.h - the viewer's clock. Headless and screenshot runs never read the
// wall clock: their time comes only from --frame / --time, so every render of the
// same command is the same picture. In a window the clock runs from that start time.
#pragma once

#include <algorithm>
#include <cmath>

namespace ase {

class Clock {
public:
    explicit Clock(double startSeconds = 0) : seconds_(startSeconds) {}

    double Seconds() const { return seconds_; }
    bool Playing() const { return playing_; }
    bool Looping() const { return looping_; }
    double Speed() const { return speed_; }

    // Called once a frame in a window with the wall time that passed.
    void Advance(double wallSeconds) {
        if (playing_) seconds_ += wallSeconds * speed_;
    }
    void TogglePlay() { playing_ = !playing_; }
    void Step(double seconds) { seconds_ = std::max(0.0, seconds_ + seconds); playing_ = false; }
    void ScaleSpeed(double factor) { speed_ = std::clamp(speed_ * factor, 1.0 / 16, 16.0); }
    void ToggleLoop() { looping_ = !looping_; }

    // Keeps the time inside a timeline of `length` seconds: round again when
    // looping, else stop at its end.
    void Wrap(double length) {
        if (length <= 0 || seconds_ <= length) return;
        if (looping_) {
            seconds_ = std::fmod(seconds_, length);
        } else {
            seconds_ = length;
            playing_ = false;
        }
    }

private:
    double seconds_;
    bool playing_ = true;
    bool looping_ = true;
    double speed_ = 1;
};

}  // namespace ase
