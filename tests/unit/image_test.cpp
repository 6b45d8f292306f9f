// tests/unit/image_test.cpp - the snapshot comparison (common/image.h) and PNG round trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "common/image.h"

namespace {

ase::Image Solid(int w, int h, std::uint8_t grey) {
    ase::Image image;
    image.width = w;
    image.height = h;
    image.rgba.assign(size_t(w) * size_t(h) * 4, grey);
    return image;
}

void SetPixel(ase::Image& image, int x, int y, std::uint8_t r) {
    image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4] = r;
}

TEST(CompareImages, EqualImagesPass) {
    ase::ImageDiff diff = ase::CompareImages(Solid(100, 100, 50), Solid(100, 100, 50));
    EXPECT_TRUE(diff.Passes(ase::kSnapshotMaxFraction));
    EXPECT_EQ(diff.differing, 0);
    EXPECT_EQ(diff.maxDelta, 0);
}

TEST(CompareImages, DifferencesWithinTheToleranceDoNotCount) {
    ase::ImageDiff diff = ase::CompareImages(Solid(100, 100, 54), Solid(100, 100, 50));
    EXPECT_EQ(diff.differing, 0);
    EXPECT_EQ(diff.maxDelta, 4);
    EXPECT_TRUE(diff.Passes(ase::kSnapshotMaxFraction));
    diff = ase::CompareImages(Solid(100, 100, 55), Solid(100, 100, 50));
    EXPECT_EQ(diff.differing, 10000);
    EXPECT_FALSE(diff.Passes(ase::kSnapshotMaxFraction));
}

TEST(CompareImages, UpToOnePixelInAThousandMayDiffer) {
    ase::Image expected = Solid(100, 100, 50), actual = expected;  // 10000 pixels
    for (int i = 0; i < 10; ++i) SetPixel(actual, i, 0, 200);
    EXPECT_TRUE(ase::CompareImages(actual, expected).Passes(ase::kSnapshotMaxFraction));  // 0.1 %
    SetPixel(actual, 10, 0, 200);
    ase::ImageDiff diff = ase::CompareImages(actual, expected);
    EXPECT_EQ(diff.differing, 11);
    EXPECT_EQ(diff.maxDelta, 150);
    EXPECT_FALSE(diff.Passes(ase::kSnapshotMaxFraction));  // 0.11 %
}

TEST(CompareImages, DifferentSizesNeverMatch) {
    ase::ImageDiff diff = ase::CompareImages(Solid(100, 99, 50), Solid(100, 100, 50));
    EXPECT_FALSE(diff.sameSize);
    EXPECT_FALSE(diff.Passes(1.0));
}

TEST(DiffImage, MarksDifferingPixelsInRed) {
    ase::Image expected = Solid(4, 4, 100), actual = expected;
    SetPixel(actual, 1, 1, 0);
    ase::Image diff = ase::DiffImage(actual, expected);
    const std::uint8_t* marked = &diff.rgba[(1 * 4 + 1) * 4];
    const std::uint8_t* same = &diff.rgba[0];
    EXPECT_EQ(marked[0], 255);
    EXPECT_LT(marked[1], 64);
    EXPECT_EQ(same[0], same[1]);
}

TEST(Png, SavesAndLoadsTheSamePixelsWithoutLeavingTemporaries) {
    ase::Image image = Solid(7, 5, 10);
    SetPixel(image, 3, 2, 222);
    std::string dir = testing::TempDir() + "/png_round_trip_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(ase::SavePng(image, dir + "/a.png"));
    ase::Image loaded;
    ASSERT_TRUE(ase::LoadImage(dir + "/a.png", loaded));
    EXPECT_EQ(loaded.rgba, image.rgba);
    int files = 0;
    for (auto& entry : std::filesystem::directory_iterator(dir)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1);
    EXPECT_FALSE(ase::SavePng(image, dir + "/no/such/dir/a.png"));
}

// The harness must catch a wrong picture: a real golden with a block changed fails.
TEST(Golden, AChangedRegionFailsTheComparison) {
    ase::Image golden;
    ASSERT_TRUE(ase::LoadImage(ASE_SOURCE_DIR "/tests/golden/asa05_viewer_pyramid/default.png", golden));
    ase::Image changed = golden;
    EXPECT_TRUE(ase::CompareImages(changed, golden).Passes(ase::kSnapshotMaxFraction));
    // A 20x20 block near the apex of the pyramid, 0.23 % of a 480x360 frame.
    for (int y = 100; y < 120; ++y)
        for (int x = 230; x < 250; ++x) SetPixel(changed, x, y, std::uint8_t(golden.rgba[(size_t(y) * 480 + size_t(x)) * 4] ^ 0x80));
    ase::ImageDiff diff = ase::CompareImages(changed, golden);
    EXPECT_EQ(diff.differing, 400);
    EXPECT_FALSE(diff.Passes(ase::kSnapshotMaxFraction));
}

}  // namespace
