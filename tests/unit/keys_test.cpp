// tests/unit/keys_test.cpp - asa42 and asa43 (sections 4.2 and 4.3): key-framed tracks. Every key's
// tick gives the key's value (the lesson model and the corpus's key-framed files), the reader's
// layouts, and the splines against formulas written here on their own: de Casteljau for Bezier.
// Compiled against each step from asa42 on (ASE_STEP_NUMBER says which).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"

namespace {

const std::string kModels = ASE_SOURCE_DIR "/models/";
const std::string kEffect3d = ASE_CORPUS_DIR "/bear1704-KGCA_C-/DX11Project/PDxProjects/PTool/Effect/Effect3d/";

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

// The local matrix taken apart (the animation's own RestOf, on a node made of it).
ase::LocalParts PartsOf(const glm::mat4& local) {
    ase::AseNode node;
    node.tmLocal = local;
    return ase::RestOf(node);
}

// At every key's tick of every key-framed channel, the local matrix holds that key's value.
int ExpectKeysHit(const std::string& path) {
    ase::AseFile file = ase::LoadAseFile(path);
    int checked = 0;
    for (const ase::AseNode& node : file.nodes) {
        const ase::AseTrack& track = node.track;
        ase::LocalParts rest = ase::RestOf(node);
        auto at = [&](int tick) { return PartsOf(ase::LocalAt(node, rest, tick)); };
        if (track.positionKind != ase::KeyKind::kSampled)
            for (const ase::AsePosKey& key : track.position) {
                EXPECT_LT(glm::length(at(key.tick).position - key.position), 1e-4f * (1 + glm::length(key.position)))
                    << path << " " << node.name << " position at " << key.tick;
                ++checked;
            }
        if (track.rotationKind != ase::KeyKind::kSampled)
            for (const ase::AseRotKey& key : track.rotation) {
                EXPECT_GT(std::abs(glm::dot(at(key.tick).rotation, key.rotation)), 1 - 1e-5f)
                    << path << " " << node.name << " rotation at " << key.tick;
                ++checked;
            }
        if (track.scaleKind != ase::KeyKind::kSampled)
            for (const ase::AseScaleKey& key : track.scale) {
                EXPECT_LT(glm::length(glm::abs(at(key.tick).scale) - key.scale), 1e-4f * (1 + glm::length(key.scale)))
                    << path << " " << node.name << " scale at " << key.tick;
                ++checked;
            }
    }
    return checked;
}

TEST(Keys, EveryKeysTickGivesTheKeysValueInTheLessonModel) { EXPECT_GE(ExpectKeysHit(kModels + "asa00_keys.ASE"), 16); }

TEST(Keys, EveryKeysTickGivesTheKeysValueInTheCorpus) {
    if (!Exists(kEffect3d + "Job_change.ase")) GTEST_SKIP() << "no corpus at " ASE_CORPUS_DIR;
    EXPECT_EQ(ExpectKeysHit(kEffect3d + "Job_change.ase"), ASE_STEP_NUMBER >= 43 ? 13 : 8);
    EXPECT_EQ(ExpectKeysHit(kEffect3d + "1111.ASE"), ASE_STEP_NUMBER >= 43 ? 33 : 0);
}

// The reader: kinds, Max's x y z as x z y (values and tangents), rotation keys relative.
TEST(Keys, ReadsTheControllersLayouts) {
    std::string path = ::testing::TempDir() + "keys_layout.ASE";
    // The pyramid with a *TM_ANIMATION put in before its *PROP_MOTIONBLUR.
    std::ifstream pyramid(kModels + "asa00_pyramid.ASE");
    std::string text((std::istreambuf_iterator<char>(pyramid)), std::istreambuf_iterator<char>());
    size_t at = text.find("*PROP_MOTIONBLUR");
    ASSERT_NE(at, std::string::npos);
    std::ofstream(path) << text.substr(0, at) << "*TM_ANIMATION {\n*NODE_NAME \"Pyramid01\"\n"
                           "*CONTROL_POS_BEZIER {\n*CONTROL_BEZIER_POS_KEY 0\t1 2 3\t4 5 6\t7 8 9\t15\n"
                           "*CONTROL_BEZIER_POS_KEY 160\t1 2 4\t0 0 0\t0 0 0\t0\n}\n"
                           "*CONTROL_ROT_LINEAR {\n*CONTROL_ROT_KEY 0 0 0 1 0.5\n*CONTROL_ROT_KEY 160 0 0 1 0.25\n}\n"
                           "*CONTROL_SCALE_LINEAR {\n*CONTROL_SCALE_KEY 0 1 2 3 0 0 0 0\n}\n}\n" << text.substr(at);
    ase::AseFile file = ase::LoadAseFile(path);
    std::remove(path.c_str());
    ASSERT_EQ(file.nodes.size(), 1u);
    const ase::AseTrack& t = file.nodes[0].track;
    EXPECT_EQ(t.positionKind, ase::KeyKind::kBezier);
    EXPECT_EQ(t.rotationKind, ase::KeyKind::kLinear);
    EXPECT_EQ(t.scaleKind, ase::KeyKind::kLinear);
    ASSERT_EQ(t.position.size(), 2u);
    ASSERT_EQ(t.positionShape.size(), 2u);
    EXPECT_EQ(t.position[1].tick, 160);
    EXPECT_EQ(t.position[0].position, glm::vec3(1, 3, 2));
    EXPECT_EQ(t.positionShape[0].in, glm::vec3(4, 6, 5));
    EXPECT_EQ(t.positionShape[0].out, glm::vec3(7, 9, 8));
    ASSERT_EQ(t.rotation.size(), 2u);  // 0.5 then 0.25 more about the same axis: 0.75 in all
    EXPECT_NEAR(glm::angle(t.rotation[1].rotation), 0.75f, 1e-5f);
    ASSERT_EQ(t.scale.size(), 1u);
    EXPECT_EQ(t.scale[0].scale, glm::vec3(1, 3, 2));
}

// De Casteljau's construction, written here on its own: the Bezier curve by repeated lerps.
glm::vec3 DeCasteljau(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float u) {
    glm::vec3 a = glm::mix(p0, p1, u), b = glm::mix(p1, p2, u), c = glm::mix(p2, p3, u);
    glm::vec3 d = glm::mix(a, b, u), e = glm::mix(b, c, u);
    return glm::mix(d, e, u);
}

ase::AseNode BezierNode(glm::vec3 a, glm::vec3 outA, glm::vec3 b, glm::vec3 inB, int ticks) {
    ase::AseNode node;
    node.track.positionKind = ase::KeyKind::kBezier;
    node.track.position = {{100, a}, {100 + ticks, b}};
    node.track.positionShape = {{glm::vec3(0), outA}, {inB, glm::vec3(0)}};
    return node;
}
glm::vec3 PositionAt(const ase::AseNode& node, double tick) { return glm::vec3(ase::LocalAt(node, ase::RestOf(node), tick)[3]); }

TEST(Keys, BezierWithTheTangentsOfALineIsTheLine) {
    glm::vec3 a(1, 2, 3), b(-5, 8, 30);
    glm::vec3 slope = (b - a) / 300.0f;  // units a tick; the in tangent points back
    ase::AseNode node = BezierNode(a, slope, b, -slope, 300);
    for (double tick : {100.0, 137.0, 250.0, 399.5, 400.0})
        EXPECT_LT(glm::length(PositionAt(node, tick) - (a + (b - a) * float((tick - 100) / 300))), 1e-4f) << tick;
}

TEST(Keys, BezierIsDeCasteljausCurveThroughAThirdOfTheTangents) {
    glm::vec3 a(0, 0, 0), outA(0.3f, -0.1f, 0.02f), b(10, 5, -2), inB(0.05f, 0.2f, -0.1f);
    ase::AseNode node = BezierNode(a, outA, b, inB, 90);
    for (float u : {0.1f, 0.5f, 0.77f})
        EXPECT_LT(glm::length(PositionAt(node, 100 + 90 * u) - DeCasteljau(a, a + outA * 30.0f, b + inB * 30.0f, b, u)), 1e-4f);
}

TEST(Keys, EndpointsHoldTheFirstAndLastKeys) {
    ase::AseNode node = BezierNode(glm::vec3(1, 2, 3), glm::vec3(1), glm::vec3(4, 5, 6), glm::vec3(1), 50);
    node.tmLocal = glm::translate(glm::mat4(1.0f), glm::vec3(-9));  // the static value is not used: the first key holds
    EXPECT_EQ(PositionAt(node, -1000), glm::vec3(1, 2, 3));
    EXPECT_EQ(PositionAt(node, 100), glm::vec3(1, 2, 3));
    EXPECT_EQ(PositionAt(node, 150), glm::vec3(4, 5, 6));
    EXPECT_EQ(PositionAt(node, 1e9), glm::vec3(4, 5, 6));
}

TEST(Keys, EqualTicksTheLaterKeyWins) {
    ase::AseNode node;
    node.track.positionKind = ase::KeyKind::kLinear;
    node.track.position = {{0, glm::vec3(0)}, {100, glm::vec3(1)}, {100, glm::vec3(5)}, {200, glm::vec3(7)}};
    node.track.positionShape.resize(4);
    EXPECT_EQ(PositionAt(node, 100), glm::vec3(5));
    EXPECT_NEAR(PositionAt(node, 50).x, 0.5f, 1e-6f);
    EXPECT_NEAR(PositionAt(node, 150).x, 6.0f, 1e-6f);
}

TEST(Keys, LinearRotationKeysSlerp) {
    ase::AseNode node;
    glm::vec3 up(0, 1, 0);
    node.track.rotationKind = ase::KeyKind::kLinear;
    node.track.rotation = {{0, glm::quat(1, 0, 0, 0)}, {160, glm::angleAxis(1.5f, up)}};
    glm::vec3 x = glm::vec3(ase::LocalAt(node, ase::RestOf(node), 40)[0]);
    EXPECT_NEAR(x.x, std::cos(0.375f), 1e-5f);
    EXPECT_NEAR(x.z, -std::sin(0.375f), 1e-5f);
}

TEST(Keys, FloatTracksSampledLinearAndBezier) {
    ase::AseFloatTrack none;
    EXPECT_EQ(ase::FloatAt(none, 50), 1.0f);  // no track: visible
    ase::AseFloatTrack linear{ase::KeyKind::kLinear, {{0, 0.0f}, {800, 1.0f}}, {{}, {}}};
    EXPECT_NEAR(ase::FloatAt(linear, 200), 0.25f, 1e-6f);
    EXPECT_EQ(ase::FloatAt(linear, -5), 0.0f);
    // Job_change.ase's first visibility segment: 0 to 1 over 800 ticks, out 0.0017, in -0.0008 (a
    // float's in tangent points back from its key too).
    ase::AseFloatTrack bezier{ase::KeyKind::kBezier, {{0, 0.0f}, {800, 1.0f}}, {{0, 0.0017f}, {-0.0008f, 0}}};
    for (float u : {0.25f, 0.5f, 0.9f}) {
        glm::vec3 expected = DeCasteljau(glm::vec3(0), glm::vec3(0.0017f * 800 / 3), glm::vec3(1 - 0.0008f * 800 / 3), glm::vec3(1), u);
        EXPECT_NEAR(ase::FloatAt(bezier, 800 * u), expected.x, 1e-5f);
    }
    // Samples as asa26 plays them: a gap longer than the step holds, then moves in the last step.
    ase::AseFloatTrack sampled{ase::KeyKind::kSampled, {{0, 0.0f}, {160, 1.0f}, {800, 0.0f}}, {}};
    EXPECT_NEAR(ase::FloatAt(sampled, 80), 0.5f, 1e-6f);
    EXPECT_EQ(ase::FloatAt(sampled, 500), 1.0f);
    EXPECT_NEAR(ase::FloatAt(sampled, 720), 0.5f, 1e-6f);
}

// One node that mixes a sampled channel with a key-framed one plays both.
TEST(Keys, TheMixedNodePlaysItsSamplesAndItsKeys) {
    ase::AseFile file = ase::LoadAseFile(kModels + "asa00_keys.ASE");
    for (const ase::AseNode& node : file.nodes) {
        if (node.name != "Mixed") continue;
        ASSERT_EQ(node.track.rotationKind, ase::KeyKind::kSampled);
        ASSERT_EQ(node.track.positionKind, ase::KeyKind::kBezier);
        ase::LocalParts parts = PartsOf(ase::LocalAt(node, ase::RestOf(node), 4000));
        EXPECT_NEAR(parts.position.y, 20.0f, 1e-3f);  // flat tangents: half-way up at half the segment
        EXPECT_GT(std::abs(glm::dot(parts.rotation, node.track.rotation[5].rotation)), 1 - 1e-6f);  // the sample at 4000
        return;
    }
    FAIL() << "no node Mixed";
}

}  // namespace
