// tests/fuzz/fuzz_anim.cpp - libFuzzer target of asa25 and asa26 (sections 2.4 and 2.5) (asa25 on):
// LoadAseFile, then every node posed by Animator::Evaluate at a few ticks (the
// scene's first, middle and last frame, before and after it, at and between the
// samples of the tracks), and the --check oracle. Every world matrix must be finite; from asa44
// on every node's visibility at those ticks is from 0 to 1.
#include <cstdio>

#include "animation.h"
#include "fuzz_model.h"
#if ASE_STEP_NUMBER >= 44
#include "draw_order.h"  // asa44: NodeVisibilities
#endif

namespace {

void Pose(ase::Animator& animator, const ase::AseFile& file, double tick) {
    animator.Evaluate(file, tick);
    FUZZ_CHECK(animator.Worlds().size() == file.nodes.size());
    for (const glm::mat4& world : animator.Worlds()) FUZZ_CHECK(fuzz::FiniteMatrix(world));
}

template <class Keys>
void PoseAtKeys(ase::Animator& animator, const ase::AseFile& file, const Keys& keys) {
    for (std::size_t i = 0; i < keys.size() && i < 4; ++i) {
        Pose(animator, file, keys[i].tick);
        Pose(animator, file, keys[i].tick + 0.5);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static std::FILE* devNull = std::fopen("/dev/null", "w");
    const std::string& path = fuzz::WriteInput(data, size);
    try {
        ase::AseFile file = ase::LoadAseFile(path);
        fuzz::CheckFile(file);
        ase::Animator animator(file);
        const ase::AseScene& scene = file.scene;
        double first = double(scene.firstFrame) * scene.ticksPerFrame, last = double(scene.lastFrame) * scene.ticksPerFrame;
        for (double tick : {first, (first + last) / 2, last, first - 1000, last + 1000, scene.TickAt(0.5)}) {
            Pose(animator, file, tick);
#if ASE_STEP_NUMBER >= 44
            // asa44: every node's visibility is a number from 0 to 1 (a NaN fails both tests).
            std::vector<float> visibility;
            ase::NodeVisibilities(file, tick, visibility);
            FUZZ_CHECK(visibility.size() == file.nodes.size());
            for (float v : visibility) FUZZ_CHECK(v >= 0.0f && v <= 1.0f);
#endif
        }
        for (std::size_t n = 0; n < file.nodes.size() && n < 4; ++n) {
            PoseAtKeys(animator, file, file.nodes[n].track.position);
            PoseAtKeys(animator, file, file.nodes[n].track.rotation);
            PoseAtKeys(animator, file, file.nodes[n].track.scale);
        }
        ase::CheckAgainstFile(file, devNull);
    } catch (const ase::InputError& e) {
        fuzz::CheckError(e, path, size);
    }
    return 0;
}
