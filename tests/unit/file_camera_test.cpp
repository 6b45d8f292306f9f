// tests/unit/file_camera_test.cpp - asa46: the view through a camera of the file (compiled against
// each step from asa46 on).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "animation.h"
#include "ase_data.h"
#include "file_camera.h"

namespace {

const std::string kData = ASE_SOURCE_DIR "/tests/data/";
const std::string kCorpus = ASE_CORPUS_DIR "/";

glm::vec2 OnScreen(const ase::CameraView& view, const glm::vec3& point) {
    glm::vec4 clip = view.projection * view.view * glm::vec4(point, 1.0f);
    return glm::vec2(clip) / clip.w;
}

// The target of a target camera is in the middle of its picture at every frame. The camera's
// rotation track and its target's position track are separate data of the file (TargetCameraAnim
// moves both, CameraRollAnim* roll the camera about the line to its target), so this holds only
// if the camera looks down its local -Z, read as the step reads it, at every pose.
TEST(FileCamera, TheTargetIsInTheMiddleOfThePictureAtEveryFrame) {
    if (!std::filesystem::exists(kCorpus + "MANIFEST.md")) GTEST_SKIP() << "no corpus at " << kCorpus;
    for (const char* name : {"TargetCameraAnim.ase", "CameraRollAnim.ase", "CameraRollAnimWithChildObject.ase", "anim2.ASE"}) {
        ase::AseFile file = ase::LoadAseFile(kCorpus + "assimp/test/models/ASE/" + name);
        ASSERT_EQ(file.cameras.size(), 1u) << name;
        const ase::AseCamera& camera = file.cameras[0];
        ASSERT_GE(camera.target, 0) << name;
        ase::Animator animator(file);
        for (int frame = file.scene.firstFrame; frame <= file.scene.lastFrame; frame += 5) {
            animator.Evaluate(file, file.scene.TickAtFrame(frame));
            const auto& worlds = animator.Worlds();
            ase::CameraView view = ase::ViewFromCamera(camera, worlds[size_t(camera.node)], 4.0f / 3.0f,
                                                       glm::vec3(-500.0f), glm::vec3(500.0f));
            glm::vec2 target = OnScreen(view, glm::vec3(worlds[size_t(camera.target)][3]));
            // 0.003 of the half width is under half a pixel of a 480-pixel picture (TargetCameraAnim's
            // sampled rotation trails its target by up to 0.03 degrees).
            EXPECT_NEAR(target.x, 0.0f, 0.003f) << name << " frame " << frame;
            EXPECT_NEAR(target.y, 0.0f, 0.003f) << name << " frame " << frame;
        }
    }
}

// The field of view is the horizontal one: a point seen at half the fov to the side of the view
// direction lands on the picture's right edge, whatever the aspect; and at half the vertical fov
// of that aspect, 2 atan(tan(fov / 2) / aspect), up, on its top edge.
TEST(FileCamera, TheFieldOfViewIsAcrossThePicture) {
    ase::AseFile file = ase::LoadAseFile(kData + "asa46_two_cameras.ASE");
    ASSERT_EQ(file.cameras.size(), 2u);
    for (const ase::AseCamera& camera : file.cameras) {
        const glm::mat4& world = file.nodes[size_t(camera.node)].tmWorld;
        glm::vec3 eye(world[3]), forward = -glm::normalize(glm::vec3(world[1]));
        glm::vec3 right = glm::normalize(glm::vec3(world[0])), up = glm::normalize(glm::vec3(world[2]));
        for (float aspect : {1.0f, 4.0f / 3.0f, 2.0f}) {
            ase::CameraView view = ase::ViewFromCamera(camera, world, aspect, glm::vec3(-50.0f), glm::vec3(50.0f));
            float across = std::tan(camera.fov / 2), upwards = std::tan(ase::VerticalFov(camera.fov, aspect) / 2);
            EXPECT_NEAR(upwards, across / aspect, 1e-5f);
            EXPECT_NEAR(OnScreen(view, eye + 50.0f * (forward + across * right)).x, 1.0f, 1e-4f);  // right edge
            EXPECT_NEAR(OnScreen(view, eye + 50.0f * (forward + upwards * up)).y, 1.0f, 1e-4f);    // top edge
        }
    }
    EXPECT_EQ(file.cameras[0].typeName, "Free");
    EXPECT_EQ(file.cameras[0].target, -1);
    EXPECT_EQ(file.nodes[size_t(file.cameras[1].target)].name, "Corner.Target");
}

// The clip planes: *CAMERA_HITHER and *CAMERA_YON when written; else the scene's box, all of it.
TEST(FileCamera, ClipPlanes) {
    ase::AseFile file = ase::LoadAseFile(kData + "asa46_two_cameras.ASE");
    const ase::AseCamera& front = file.cameras[0];
    const ase::AseCamera& corner = file.cameras[1];
    EXPECT_FLOAT_EQ(corner.hither, 10.0f);
    EXPECT_FLOAT_EQ(corner.yon, 400.0f);
    const glm::mat4& world = file.nodes[size_t(corner.node)].tmWorld;
    ase::CameraView view = ase::ViewFromCamera(corner, world, 1.0f, glm::vec3(-1.0f), glm::vec3(1.0f));
    glm::vec3 eye(world[3]), forward = -glm::normalize(glm::vec3(world[1]));
    auto depth = [&](float distance) {
        glm::vec4 clip = view.projection * view.view * glm::vec4(eye + distance * forward, 1.0f);
        return clip.z / clip.w;
    };
    EXPECT_NEAR(depth(10.0f), -1.0f, 1e-4f);  // the near plane
    EXPECT_NEAR(depth(400.0f), 1.0f, 1e-4f);  // the far plane
    // Front has none: the cube (0..40, -20..20, 0..40 in Max's axes) is all between its planes.
    const glm::mat4& frontWorld = file.nodes[size_t(front.node)].tmWorld;
    ase::CameraView fitted = ase::ViewFromCamera(front, frontWorld, 1.0f, glm::vec3(0, 0, -20), glm::vec3(40, 40, 20));
    for (float x : {0.0f, 40.0f})
        for (float y : {0.0f, 40.0f})
            for (float z : {-20.0f, 20.0f}) {
                glm::vec4 clip = fitted.projection * fitted.view * glm::vec4(x, y, z, 1.0f);
                EXPECT_LT(std::abs(clip.z / clip.w), 1.0f) << x << " " << y << " " << z;
            }
}

}  // namespace
