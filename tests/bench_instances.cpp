// tests/bench_instances - section 3.2's crowd without OpenGL: the pose update of 100,
// 1,000 and 10,000 instances of the robot arm a frame, and the memory each instance
// holds of its own. Prints figures; it is a benchmark, not a test.
//
//   bench_instances [MODEL]
#include <chrono>
#include <cstdio>
#include <string>

#include "instance.h"

int main(int argc, char** argv) {
    std::string path = argc > 1 ? argv[1] : std::string(ASE_SOURCE_DIR) + "/models/asa00_robot_arm.ASE";
    for (int count : {100, 1000, 10000}) {
        ase::CrowdOptions options;
        options.count = count;
        ase::Crowd crowd(options);
        crowd.Create(path);  // no GL context: the GPU buffers are never made
        const int frames = count >= 10000 ? 20 : 200;
        auto start = std::chrono::steady_clock::now();
        for (int f = 0; f < frames; ++f) crowd.FrameMove(f / 30.0);
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
        const ase::AseInstance& one = crowd.Instances().front();
        std::printf("pose update, %5d instances of %zu nodes: %8.3f ms a frame (%.2f us an instance); "
                    "%zu bytes an instance (%zu + %zu x 64 for the pose)\n",
                    count, one.Pose().size(), ms, 1000 * ms / count, one.Bytes(), one.Bytes() - 64 * one.Pose().size(),
                    one.Pose().size());
        crowd.Destroy();
    }
}
