// tests/unit/keys_test.cpp - asa42 and asa43 (sections 4.2 and 4.3): key-framed tracks. Every key's
// tick gives the key's value (the lesson model and the corpus's key-framed files), the reader's
// layouts, and the splines against formulas written here on their own: de Casteljau for Bezier.
// Compiled against each step from asa42 on (ASE_STEP_NUMBER says which).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"
#if ASE_STEP_NUMBER >= 43
#include "key_spline.h"
#endif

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
    EXPECT_EQ(ExpectKeysHit(kEffect3d + "Job_change.ase"), ASE_STEP_NUMBER >= 43 ? 11 : 8);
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
    node.track.positionShape.resize(2);
    node.track.positionShape[0].out = outA;
    node.track.positionShape[1].in = inB;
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

// Finite keys give finite values, even where a curve's control points leave the float range.
TEST(Keys, HugeValuesAndTangentsStayFinite) {
    ase::AseNode node = BezierNode(glm::vec3(-3e38f), glm::vec3(3e38f), glm::vec3(3e38f), glm::vec3(-3e38f), 1 << 30);
    for (double tick : {100.0 + (1 << 28), 100.0 + (1 << 29)}) {
        glm::vec3 at = PositionAt(node, tick);
        EXPECT_TRUE(std::isfinite(at.x) && std::isfinite(at.y) && std::isfinite(at.z)) << tick;
    }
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
    ase::AseFloatTrack bezier{ase::KeyKind::kBezier, {{0, 0.0f}, {800, 1.0f}}, {{}, {}}};
    bezier.shape[0].out = 0.0017f;
    bezier.shape[1].in = -0.0008f;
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

#if ASE_STEP_NUMBER >= 43
// asa43 (section 4.3): TCB, against formulas written here on their own.

ase::AseNode TcbNode(const std::vector<int>& ticks, const std::vector<glm::vec3>& values, ase::AseTcb tcb) {
    ase::AseNode node;
    node.track.positionKind = ase::KeyKind::kTcb;
    for (size_t i = 0; i < ticks.size(); ++i) {
        node.track.position.push_back({ticks[i], values[i]});
        node.track.positionShape.push_back({glm::vec3(0), glm::vec3(0), tcb});
    }
    return node;
}

// Catmull and Rom's spline through p1 and p2 (the textbook matrix form).
glm::vec3 CatmullRom(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float u) {
    return 0.5f * (2.0f * p1 + (p2 - p0) * u + (2.0f * p0 - 5.0f * p1 + 4.0f * p2 - p3) * u * u +
                   (3.0f * p1 - p0 - 3.0f * p2 + p3) * u * u * u);
}

TEST(Tcb, ZeroTensionContinuityBiasOnEvenKeysIsCatmullRom) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {10, 5, 0}, {20, -3, 4}, {25, 8, 9}, {40, 0, 2}};
    ase::AseNode node = TcbNode({0, 100, 200, 300, 400}, p, {});
    for (size_t i = 1; i + 2 < p.size(); ++i)
        for (float u : {0.2f, 0.5f, 0.85f})
            EXPECT_LT(glm::length(PositionAt(node, 100 * (i + u)) - CatmullRom(p[i - 1], p[i], p[i + 1], p[i + 2], u)), 1e-4f)
                << "segment " << i << " u " << u;
    // The same keys as a float track (one spline code for both).
    ase::AseFloatTrack floats{ase::KeyKind::kTcb, {}, {}};
    for (size_t i = 0; i < p.size(); ++i) floats.keys.push_back({int(100 * i), p[i].y}), floats.shape.push_back({0, 0, {}});
    EXPECT_NEAR(ase::FloatAt(floats, 250), CatmullRom(p[1], p[2], p[3], p[4], 0.5f).y, 1e-4f);
}

TEST(Tcb, ContinuityMinusOneGivesStraightSegments) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {10, 5, 0}, {20, -3, 4}, {25, 8, 9}};
    ase::AseNode node = TcbNode({0, 70, 300, 340}, p, {0.3f, -1, 0.4f, 0, 0});
    for (size_t i = 0; i + 1 < p.size(); ++i)
        for (float u : {0.1f, 0.5f, 0.9f}) {
            glm::vec3 at = PositionAt(node, node.track.position[i].tick + u * (node.track.position[i + 1].tick - node.track.position[i].tick));
            glm::vec3 chord = glm::normalize(p[i + 1] - p[i]);
            EXPECT_LT(glm::length(glm::cross(at - p[i], chord)), 1e-4f) << "segment " << i;  // on the line
        }
    // Evenly spaced with no tension or bias, it is the linear interpolation itself.
    ase::AseNode even = TcbNode({0, 100, 200, 300}, p, {0, -1, 0, 0, 0});
    EXPECT_LT(glm::length(PositionAt(even, 130) - glm::mix(p[1], p[2], 0.3f)), 1e-4f);
}

TEST(Tcb, EaseZeroIsIdentityAndEaseStartsAndEndsSlow) {
    for (double u : {0.0, 0.13, 0.5, 0.77, 1.0}) EXPECT_EQ(ase::Ease(u, 0, 0), u);
    EXPECT_NEAR(ase::Ease(0.5, 0.5, 0.5), 0.5, 1e-12);  // symmetric
    EXPECT_NEAR(ase::Ease(1, 0.3, 0.6), 1, 1e-12);
    EXPECT_LT(ase::Ease(0.1, 0.4, 0), 0.1);  // slow start
    // Continuous where its pieces meet, and a sum over 1 is scaled to 1.
    EXPECT_NEAR(ase::Ease(0.3 - 1e-9, 0.3, 0.2), ase::Ease(0.3 + 1e-9, 0.3, 0.2), 1e-8);
    EXPECT_NEAR(ase::Ease(0.8 - 1e-9, 0.3, 0.2), ase::Ease(0.8 + 1e-9, 0.3, 0.2), 1e-8);
    EXPECT_NEAR(ase::Ease(0.25, 1, 1), ase::Ease(0.25, 0.5, 0.5), 1e-12);
}

TEST(Tcb, EndpointsHoldAndKeysAreHit) {
    std::vector<glm::vec3> p = {{1, 2, 3}, {4, 0, 1}, {-2, 7, 5}};
    ase::AseNode node = TcbNode({50, 90, 400}, p, {0.2f, 0.3f, -0.5f, 0.4f, 0.1f});
    EXPECT_EQ(PositionAt(node, 0), p[0]);
    EXPECT_EQ(PositionAt(node, 90), p[1]);
    EXPECT_EQ(PositionAt(node, 5000), p[2]);
    EXPECT_LT(glm::length(PositionAt(node, 89.999) - p[1]), 1e-3f);  // no jump at a key
}

// Shoemake's squad, written here from his paper: inner points q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4).
glm::quat QuatLog(glm::quat q) {
    double s = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z), a = std::atan2(s, double(q.w));
    return s < 1e-12 ? glm::quat(0, 0, 0, 0) : glm::quat(0, float(q.x * a / s), float(q.y * a / s), float(q.z * a / s));
}
glm::quat QuatExp(glm::quat v) {
    double a = std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z);
    if (a < 1e-12) return glm::quat(1, 0, 0, 0);
    double k = std::sin(a) / a;
    return glm::quat(float(std::cos(a)), float(v.x * k), float(v.y * k), float(v.z * k));
}
glm::quat SlerpNoFlip(glm::quat a, glm::quat b, double t) {
    double c = std::clamp(double(glm::dot(a, b)), -1.0, 1.0), th = std::acos(c);
    if (th < 1e-6) return a;
    return (a * float(std::sin((1 - t) * th)) + b * float(std::sin(t * th))) * float(1 / std::sin(th));
}

TEST(Tcb, RotationsWithZeroParametersAreShoemakesSquad) {
    std::vector<glm::quat> q = {glm::quat(1, 0, 0, 0), glm::angleAxis(0.8f, glm::normalize(glm::vec3(0, 1, 0.2f))),
                                glm::angleAxis(1.4f, glm::normalize(glm::vec3(1, 1, 0))), glm::angleAxis(0.5f, glm::vec3(0, 0, 1))};
    ase::AseNode node;
    node.track.rotationKind = ase::KeyKind::kTcb;
    for (size_t i = 0; i < q.size(); ++i) {
        if (i > 0 && glm::dot(q[i], q[i - 1]) < 0) q[i] = -q[i];
        node.track.rotation.push_back({int(160 * i), q[i]});
        node.track.rotationTcb.push_back({});
    }
    auto inner = [&](size_t i) {
        return q[i] * QuatExp((QuatLog(glm::inverse(q[i]) * q[i + 1]) + QuatLog(glm::inverse(q[i]) * q[i - 1])) * -0.25f);
    };
    const size_t i = 1;  // the middle segment: both inner points are interior keys'
    for (double u : {0.25, 0.5, 0.8}) {
        glm::quat expected = SlerpNoFlip(SlerpNoFlip(q[i], q[i + 1], u), SlerpNoFlip(inner(i), inner(i + 1), u), 2 * u * (1 - u));
        glm::quat got = PartsOf(ase::LocalAt(node, ase::RestOf(node), 160 * (i + u))).rotation;
        EXPECT_GT(std::abs(glm::dot(glm::normalize(expected), got)), 1 - 1e-6f) << u;
    }
    // The first segment: the first key's inner point is the key itself (no tension).
    glm::quat expected = SlerpNoFlip(SlerpNoFlip(q[0], q[1], 0.5), SlerpNoFlip(q[0], inner(1), 0.5), 0.5);
    EXPECT_GT(std::abs(glm::dot(glm::normalize(expected), PartsOf(ase::LocalAt(node, ase::RestOf(node), 80)).rotation)), 1 - 1e-6f);
}
#endif

}  // namespace
