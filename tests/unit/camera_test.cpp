// tests/unit/camera_test.cpp - the orbit camera (common/camera.h) frames any box a model gives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/camera.h"

namespace {

bool Finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Every corner of the box lands inside the picture (clip space, before the divide).
void ExpectFramed(const glm::vec3& lo, const glm::vec3& hi) {
    ase::OrbitCamera camera;
    camera.Frame(lo, hi);
    glm::mat4 viewProjection = camera.Projection(4.0f / 3.0f) * camera.View();
    ASSERT_TRUE(Finite(camera.View()) && Finite(camera.Projection(4.0f / 3.0f)));
    for (int corner = 0; corner < 8; ++corner) {
        glm::vec4 p = viewProjection * glm::vec4(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z, 1);
        EXPECT_GT(p.w, 0.0f) << "corner " << corner;
        EXPECT_LE(std::abs(p.x), p.w) << "corner " << corner;
        EXPECT_LE(std::abs(p.y), p.w) << "corner " << corner;
        EXPECT_LE(std::abs(p.z), p.w) << "corner " << corner;  // between the near and far planes
    }
}

TEST(OrbitCamera, FramesTheLessonPyramid) { ExpectFramed({-40, 0, -40}, {40, 60, 40}); }

// A vertex at 1e20 is a float like any other: the box's size squared is not (glm::length
// overflowed, and the camera's matrices became NaN: an empty picture).
TEST(OrbitCamera, FramesABoxBeyondTheSquareOfFloat) { ExpectFramed({-40, 0, -40}, {40, 1e20f, 40}); }

// The camera frames boxes up to a radius of 1e36 (its distance and far plane are a few times that).
TEST(OrbitCamera, FramesABoxNearTheLargestRadius) { ExpectFramed({-5e35f, -5e35f, -5e35f}, {5e35f, 5e35f, 5e35f}); }

// Beyond what it frames (a posed box can overflow to infinity, or be NaN), the matrices stay finite.
TEST(OrbitCamera, MatricesStayFiniteForAnyBox) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    const float big = std::numeric_limits<float>::max();
    for (auto [lo, hi] : {std::pair(glm::vec3(-big), glm::vec3(big)), std::pair(glm::vec3(-inf), glm::vec3(inf)),
                          std::pair(glm::vec3(nan), glm::vec3(nan)), std::pair(glm::vec3(0, -inf, 0), glm::vec3(1, 2, nan))}) {
        ase::OrbitCamera camera;
        camera.Frame(lo, hi);
        EXPECT_TRUE(Finite(camera.View())) << lo.x << " " << hi.x;
        EXPECT_TRUE(Finite(camera.Projection(1.0f))) << lo.x << " " << hi.x;
        camera.Zoom(0.5f);
        camera.Pan(1, 1);
        EXPECT_TRUE(Finite(camera.View()) && Finite(camera.Projection(1.0f)));
    }
}

}  // namespace
