// tests/bench_animation - the time per frame of the animation update alone
// (asa26's Animator::Evaluate) on synthetic hierarchies of 1,000 to 100,000
// nodes. The update must be linear in the node count: the time per node stays flat.
// Prints figures; it is a benchmark, not a test.
#include <chrono>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"

namespace {

// A tree with four children a node, written parents first as a file is, every
// node with a position and a rotation track of 101 samples (every 5 frames).
ase::AseFile SyntheticHierarchy(int count) {
    ase::AseFile file;
    file.nodes.resize(size_t(count));
    for (int i = 0; i < count; ++i) {
        ase::AseNode& node = file.nodes[size_t(i)];
        node.parent = i == 0 ? -1 : (i - 1) / 4;
        node.tmLocal = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
        for (int k = 0; k <= 100; ++k) {
            int tick = k * 800;
            node.track.position.push_back({tick, glm::vec3(1, 0.01f * k, 0)});
            node.track.rotation.push_back({tick, glm::angleAxis(0.01f * k, glm::vec3(0, 1, 0))});
        }
    }
    return file;
}

}  // namespace

int main() {
    std::printf("%-34s %12s %14s\n", "animation update (Animator::Evaluate)", "per frame", "per node");
    for (int count : {1000, 10000, 100000}) {
        ase::AseFile file = SyntheticHierarchy(count);
        ase::Animator animator(file);
        const int frames = count >= 100000 ? 20 : 200;
        auto start = std::chrono::steady_clock::now();
        for (int f = 0; f < frames; ++f) animator.Evaluate(file, 80000.0 * f / frames + 37.5);  // between samples
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / frames;
        std::printf("  %6d nodes                       %9.3f ms %11.1f ns\n", count, seconds * 1e3, seconds * 1e9 / count);
    }
    return 0;
}
