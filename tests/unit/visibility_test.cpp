// tests/unit/visibility_test.cpp - asa44: the visibility track and the see-through materials.
// Compiled against each step from asa44 on. No OpenGL.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "ase_data.h"
#include "draw_order.h"

namespace {

const std::string kModels = std::string(ASE_SOURCE_DIR) + "/models/";
const std::string kEffects = ASE_CORPUS_DIR "/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d/";

// Max's Bezier segment written as its four control points and evaluated by de Casteljau's
// construction: an independent form of the cubic the step evaluates as a Hermite curve. The
// tangents are slopes in value a tick; Max's control points sit a third of the span along them,
// the in tangent pointing back in time.
double Casteljau(double v0, double out0, double v1, double in1, double span, double s) {
    double p[4] = {v0, v0 + out0 * span / 3, v1 + in1 * span / 3, v1};
    for (int level = 3; level > 0; --level)
        for (int i = 0; i < level; ++i) p[i] = p[i] + (p[i + 1] - p[i]) * s;
    return p[0];
}

// A track of asa42's float type: keys (tick, value) and, for a Bezier one, (in, out) tangents.
ase::AseFloatTrack Track(ase::KeyKind kind, std::vector<ase::AseFloatKey> keys, std::vector<ase::AseKeyShape<float>> shape = {}) {
    ase::AseFloatTrack track;
    track.kind = kind;
    track.keys = std::move(keys);
    track.shape = shape.empty() ? std::vector<ase::AseKeyShape<float>>(track.keys.size()) : std::move(shape);
    return track;
}

TEST(Visibility, NoTrackIsFullyVisible) { EXPECT_EQ(ase::VisibilityAt(ase::AseFloatTrack{}, 1234), 1.0f); }

TEST(Visibility, LinearKeysAreJoinedByStraightLinesAndHoldAtTheEnds) {
    ase::AseFloatTrack track = Track(ase::KeyKind::kLinear, {{100, 0.2f}, {300, 0.6f}, {400, 0.0f}});
    EXPECT_FLOAT_EQ(ase::VisibilityAt(track, 0), 0.2f);      // before the first key: its value
    EXPECT_FLOAT_EQ(ase::VisibilityAt(track, 200), 0.4f);    // half way from 0.2 to 0.6
    EXPECT_FLOAT_EQ(ase::VisibilityAt(track, 350), 0.3f);
    EXPECT_FLOAT_EQ(ase::VisibilityAt(track, 9999), 0.0f);   // after the last: its value
}

TEST(Visibility, BezierSegmentsAreMaxsCubic) {
    // Job_change.ase's first segment: 0 at tick 0 leaving with slope 0.0017, 1 at tick 800
    // with in tangent -0.0008 (arriving with slope +0.0008).
    ase::AseFloatTrack track = Track(ase::KeyKind::kBezier, {{0, 0.0f}, {800, 1.0f}}, {{0.0f, 0.0017f}, {-0.0008f, 0.0008f}});
    for (double s : {0.1, 0.25, 0.4, 0.5, 0.75, 0.9}) {
        double expected = Casteljau(0.0, 0.0017, 1.0, -0.0008, 800, s);
        EXPECT_NEAR(ase::VisibilityAt(track, 800 * s), expected, 1e-5) << "at s = " << s;
    }
}

TEST(Visibility, ValuesBeyondZeroAndOneAreClamped) {
    // From 1 with a steep rising tangent: the curve goes above 1 and Max shows the node fully.
    ase::AseFloatTrack over = Track(ase::KeyKind::kBezier, {{0, 1.0f}, {1000, 1.0f}}, {{0.0f, 0.01f}, {0.01f, 0.0f}});
    ASSERT_GT(Casteljau(1.0, 0.01, 1.0, 0.01, 1000, 0.5), 1.5);
    EXPECT_EQ(ase::VisibilityAt(over, 500), 1.0f);
    ase::AseFloatTrack samples = Track(ase::KeyKind::kLinear, {{0, -2.0f}, {10, 3.0f}});
    EXPECT_EQ(ase::VisibilityAt(samples, 0), 0.0f);  // a negative value hides it
    EXPECT_EQ(ase::VisibilityAt(samples, 10), 1.0f);
    EXPECT_FLOAT_EQ(ase::VisibilityAt(samples, 5), 0.5f);  // -2 + 5 / 10 * 5
}

TEST(Visibility, ANodeInheritsItsParentsVisibility) {
    ase::AseFile file;
    file.nodes.resize(3);
    file.nodes[0].visibility = Track(ase::KeyKind::kLinear, {{0, 0.5f}});
    file.nodes[1].parent = 0;
    file.nodes[1].visibility = Track(ase::KeyKind::kLinear, {{0, 0.5f}});
    file.nodes[2].parent = 1;  // no track of its own
    std::vector<float> visibility;
    ase::NodeVisibilities(file, 0, visibility);
    ASSERT_EQ(visibility.size(), 3u);
    EXPECT_FLOAT_EQ(visibility[0], 0.5f);
    EXPECT_FLOAT_EQ(visibility[1], 0.25f);
    EXPECT_FLOAT_EQ(visibility[2], 0.25f);
}

// The lesson model: its materials as make_models.py wrote them, and the Ghost's track.
TEST(Visibility, LessonModelMaterialsAndTrack) {
    ase::AseFile file = ase::LoadAseFile(kModels + "asa00_visibility.ASE");
    ASSERT_EQ(file.materials.size(), 9u);
    EXPECT_FLOAT_EQ(file.materials[2].transparency, 0.6f);
    EXPECT_EQ(file.materials[2].blend, ase::AseMaterial::kFilter);
    EXPECT_EQ(file.materials[3].blend, ase::AseMaterial::kAdditive);
    EXPECT_FLOAT_EQ(file.materials[4].selfIllum, 1.0f);
    EXPECT_TRUE(file.materials[5].twoSided);
    EXPECT_FALSE(file.materials[6].twoSided);
    EXPECT_EQ(file.materials[8].opacityBitmap, "C:\\3dsmax\\maps\\asa00_glow.bmp");
    EXPECT_EQ(file.materials[8].selfIllumBitmap, "C:\\3dsmax\\maps\\asa00_glow.bmp");
    EXPECT_TRUE(file.materials[8].bitmap.empty());
    std::vector<float> visibility;
    const int ghost = 7;  // Wall, Opaque, Glass, Glow, Lamp, Sign_TwoSided, Sign_OneSided, Ghost
    ASSERT_EQ(file.nodes[ghost].name, "Ghost");
    for (auto [frame, expected] : {std::pair{0.0, 1.0}, {25.0, 0.65}, {50.0, 0.3}, {75.0, 0.15}, {100.0, 0.0}}) {
        ase::NodeVisibilities(file, file.scene.TickAtFrame(frame), visibility);
        EXPECT_NEAR(visibility[ghost], expected, 1e-6) << "frame " << frame;  // flat tangents: the halfway value
        EXPECT_EQ(visibility[0], 1.0f);  // the wall has no track
    }
}

// The corpus's effect: Cylinder03 appears by frame 5, stays (its curve above 1, clamped) and is
// gone from frame 24 on; Cylinder01 has no track.
TEST(Visibility, JobChangeFadesInAndOut) {
    if (!std::filesystem::exists(kEffects + "Job_change.ase")) GTEST_SKIP() << "no corpus at " ASE_CORPUS_DIR;
    ase::AseFile file = ase::LoadAseFile(kEffects + "Job_change.ase");
    ASSERT_EQ(file.nodes.size(), 2u);
    ASSERT_EQ(file.nodes[0].visibility.keys.size(), 4u);
    EXPECT_EQ(file.nodes[0].visibility.kind, ase::KeyKind::kBezier);
    EXPECT_TRUE(file.nodes[1].visibility.keys.empty());
    EXPECT_TRUE(file.materials[0].twoSided);
    EXPECT_FLOAT_EQ(file.materials[0].selfIllum, 1.0f);
    EXPECT_FALSE(file.materials[0].opacityBitmap.empty());
    const ase::AseFloatTrack& track = file.nodes[0].visibility;
    EXPECT_EQ(ase::VisibilityAt(track, 0), 0.0f);
    EXPECT_NEAR(ase::VisibilityAt(track, 320), Casteljau(0, 0.0017, 1, -0.0008, 800, 0.4), 1e-5);
    EXPECT_GT(Casteljau(1, 0.0008, 1, 0.0004, 1600, 0.5), 1.0);  // the curve overshoots ...
    EXPECT_EQ(ase::VisibilityAt(track, 1600), 1.0f);               // ... and is shown fully
    EXPECT_EQ(ase::VisibilityAt(track, 3840), 0.0f);
    EXPECT_EQ(ase::VisibilityAt(track, 6400), 0.0f);
}

}  // namespace
