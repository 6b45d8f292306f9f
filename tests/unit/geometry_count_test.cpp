// tests/unit/geometry_count_test.cpp - asa11 (section 1.6): the parser finds every *GEOMOBJECT,
// on the project's models and on real exports (compiled against each step from asa11 on).
#include <gtest/gtest.h>

#include <filesystem>

#include "ase_data.h"

namespace {

const std::string kModels = ASE_SOURCE_DIR "/models/";
const std::string kCorpus = ASE_CORPUS_DIR "/";

size_t CountIn(const std::string& path) { return ase::LoadAseFile(path).geometries.size(); }

// The corpus of real exports is not part of the project (docs/corpus.md): without
// it, the checks that read it are skipped ("Skipped" in CTest), never failed.
bool HaveCorpus() { return std::filesystem::exists(kCorpus + "MANIFEST.md"); }
std::string NoCorpus() {
    return "no corpus at " ASE_CORPUS_DIR ": set ASE_CORPUS_DIR=/path/to/corpus and re-run cmake (see docs/corpus.md)";
}

TEST(GeometryCount, OneObject) {
    EXPECT_EQ(CountIn(kModels + "asa00_pyramid.ASE"), 1u);
    EXPECT_EQ(CountIn(kModels + "asa00_teapot.ASE"), 1u);
}

TEST(GeometryCount, ThreeObjectsInEveryEncoding) {
    if (!HaveCorpus()) GTEST_SKIP() << NoCorpus();
    EXPECT_EQ(CountIn(kCorpus + "assimp/test/models/ASE/ThreeCubesGreen.ASE"), 3u);
    EXPECT_EQ(CountIn(kCorpus + "assimp/test/models/ASE/ThreeCubesGreen_UTF16LE.ASE"), 3u);
    EXPECT_EQ(CountIn(kCorpus + "assimp/test/models/ASE/ThreeCubesGreen_UTF16BE.ASE"), 3u);
}

TEST(GeometryCount, ManyObjects) {
    ase::AseFile robot = ase::LoadAseFile(kModels + "asa00_robot.ASE");
    ASSERT_EQ(robot.geometries.size(), 20u);
    EXPECT_EQ(robot.geometries.front().nodeName, "Foot_L");
    EXPECT_EQ(robot.geometries.back().nodeName, "Hand_R");
    if (!HaveCorpus()) GTEST_SKIP() << NoCorpus();
    // Helpers (dummies, bones) are not geometry: MotionCaptureROM has 26 meshes and 5 helpers.
    EXPECT_EQ(CountIn(kCorpus + "assimp/test/models/ASE/MotionCaptureROM.ase"), 26u);
    EXPECT_EQ(CountIn(kCorpus + "nlinelast/LastProject/ASE File/Map/Stage_Beta_Box.ASE"), 356u);
}

}  // namespace
