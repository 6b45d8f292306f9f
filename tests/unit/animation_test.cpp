// tests/unit/animation_test.cpp - asa25 and asa26 (sections 2.4 and 2.5) on hand-made nodes: the
// track fallbacks, hold or interpolation, the shorter arc, the mirror, the hierarchy.
// Compiled against each step from asa25 on (ASE_STEP_NUMBER says which).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "animation.h"

namespace {

constexpr float kPi = 3.14159265f;

// The node's x axis after its local matrix at `tick`.
glm::vec3 XAxisAt(const ase::AseNode& node, double tick) {
    return glm::vec3(ase::LocalAt(node, ase::RestOf(node), tick)[0]);
}

ase::AseNode TurningNode(float degreesAt0, float degreesAt800) {
    ase::AseNode node;
    glm::vec3 up(0, 1, 0);
    node.tmLocal = glm::rotate(glm::mat4(1.0f), glm::radians(degreesAt0), up);
    node.track.rotation.push_back({0, glm::angleAxis(glm::radians(degreesAt0), up)});
    node.track.rotation.push_back({800, glm::angleAxis(glm::radians(degreesAt800), up)});
    return node;
}

TEST(Animation, ComponentsWithoutATrackComeFromTheStaticLocalMatrix) {
    ase::AseNode node;
    node.tmLocal = glm::translate(glm::mat4(1.0f), glm::vec3(5, 6, 7)) *
                   glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0, 0, 1)) * glm::scale(glm::mat4(1.0f), glm::vec3(2));
    node.track.position.push_back({160, glm::vec3(1, 2, 3)});  // only a position track
    glm::mat4 local = ase::LocalAt(node, ase::RestOf(node), 160);
    EXPECT_NEAR(local[3].x, 1, 1e-5);  // from the track
    for (int c = 0; c < 3; ++c)        // rotation and scale: the static ones, not identity
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(local[c][r], node.tmLocal[c][r], 1e-5);
    // Before the track's first sample the static value holds.
    EXPECT_NEAR(ase::LocalAt(node, ase::RestOf(node), 0)[3].x, 5, 1e-5);
}

TEST(Animation, AMirroredNodeKeepsItsMirrorUnderAScaleTrack) {
    ase::AseNode node;
    node.tmLocal = glm::scale(glm::mat4(1.0f), glm::vec3(-1, -1, -1));
    node.track.scale.push_back({0, glm::vec3(1), glm::quat(1, 0, 0, 0)});  // the file never writes the sign
    glm::mat4 local = ase::LocalAt(node, ase::RestOf(node), 0);
    EXPECT_LT(glm::determinant(glm::mat3(local)), 0);
    EXPECT_NEAR(glm::length(glm::vec3(local[0]) - glm::vec3(-1, 0, 0)), 0, 1e-5);
}

TEST(Animation, WorldIsParentWorldTimesLocalParentsFirst) {
    ase::AseFile file;
    file.nodes.resize(2);
    file.nodes[0].tmLocal = file.nodes[0].tmWorld = glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0));
    file.nodes[1].parent = 0;
    file.nodes[1].tmLocal = glm::rotate(glm::mat4(1.0f), kPi / 2, glm::vec3(0, 1, 0));
    file.nodes[0].track.position.push_back({0, glm::vec3(20, 0, 0)});  // the parent moves
    ase::Animator animator(file);
    animator.Evaluate(file, 0);
    glm::vec4 childOrigin = animator.Worlds()[1] * glm::vec4(0, 0, 0, 1);
    EXPECT_NEAR(childOrigin.x, 20, 1e-5);  // the child goes with its parent
    glm::vec3 childX(animator.Worlds()[1][0]);
    EXPECT_NEAR(childX.z, -1, 1e-5);       // and keeps its own turn
}

// Section 2.4 of the original finds no pair of keys after the last one and falls
// to the identity; the last sample must hold to the end of the scene.
TEST(Animation, TheLastSampleHoldsToTheEnd) {
    ase::AseNode node = TurningNode(0, 90);
    EXPECT_NEAR(XAxisAt(node, 800).z, -1, 1e-5);
    EXPECT_NEAR(XAxisAt(node, 5000).z, -1, 1e-5);   // long after the last sample
    EXPECT_NEAR(XAxisAt(node, 5000).x, 0, 1e-5);
}

#if ASE_STEP_NUMBER == 25
TEST(Animation, HoldsTheLastSampleUntilTheNext) {
    ase::AseNode node = TurningNode(0, 90);
    EXPECT_NEAR(XAxisAt(node, 400).x, 1, 1e-5);   // still 0 degrees half-way
    EXPECT_NEAR(XAxisAt(node, 800).z, -1, 1e-5);  // 90 degrees at the second sample
}
#else
TEST(Animation, InterpolatesRotationsBySlerp) {
    ase::AseNode node = TurningNode(0, 90);
    glm::vec3 x = XAxisAt(node, 400);  // half-way: 45 degrees
    EXPECT_NEAR(x.x, std::cos(kPi / 4), 1e-5);
    EXPECT_NEAR(x.z, -std::sin(kPi / 4), 1e-5);
}

// Section 2.5's worked example: samples at 0.5 and 1.5 seconds (ticks 2400 and
// 7200 at 30 frames a second), the time 1.25 s (tick 6000): the weight is
// (1.25 - 0.5) / (1.5 - 0.5) = 0.75, measured from the earlier sample. (The
// section's formula puts (earlier - later) below the line, which gives -0.75.)
TEST(Animation, TheWeightIsMeasuredFromTheEarlierSample) {
    ase::AseNode node;
    node.track.position = {{2400, glm::vec3(0)}, {7200, glm::vec3(4, 0, 0)}};
    node.tmLocal = glm::mat4(1.0f);
    EXPECT_NEAR(ase::LocalAt(node, ase::RestOf(node), 6000)[3].x, 3.0, 1e-5);  // 0.75 of the way
}

// Section 2.5's shortcut q1 + w (q2 - q1) is not a unit quaternion between the
// samples, and its matrix is no rotation; the port's blend stays a rotation.
TEST(Animation, ABlendedRotationIsStillARotation) {
    ase::AseNode node = TurningNode(0, 120);
    glm::mat4 m = ase::LocalAt(node, ase::RestOf(node), 400);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(glm::vec3(m[c])), 1.0f, 1e-5);
    EXPECT_NEAR(glm::determinant(glm::mat3(m)), 1.0f, 1e-5);
    EXPECT_NEAR(glm::vec3(m[0]).x, std::cos(glm::radians(60.0f)), 1e-5);  // half of 120 degrees
}

TEST(Animation, TakesTheShorterArc) {
    // From 170 to -170 degrees is 20 degrees through 180, not 340 through 0.
    ase::AseNode node = TurningNode(170, -170);
    node.track.rotation[1].rotation = -node.track.rotation[1].rotation;  // the same rotation, the far quaternion
    glm::vec3 x = XAxisAt(node, 400);
    EXPECT_NEAR(x.x, -1, 1e-4);  // half-way is 180 degrees
}

TEST(Animation, AGapLongerThanTheStepIsAHold) {
    ase::AseNode node;
    node.track.position = {{0, glm::vec3(0)}, {160, glm::vec3(1, 0, 0)}, {1600, glm::vec3(2, 0, 0)}};
    node.tmLocal = glm::mat4(1.0f);
    auto x = [&](double tick) { return ase::LocalAt(node, ase::RestOf(node), tick)[3].x; };
    EXPECT_NEAR(x(80), 0.5, 1e-6);    // within a step: linear
    EXPECT_NEAR(x(1000), 1.0, 1e-6);  // in the gap: held
    EXPECT_NEAR(x(1520), 1.5, 1e-6);  // the last step before the next sample: moving
    EXPECT_NEAR(x(5000), 2.0, 1e-6);  // after the last sample: held
}
#endif

}  // namespace
