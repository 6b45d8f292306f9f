// common/image.h - RGBA8 images: PNG files (stb), framebuffer read-back and snapshot comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ase {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // top row first, 4 bytes a pixel
};

// Writes a PNG through a temporary file renamed into place, so a failed run
// never leaves a half-written image. Returns false (and says why on stderr) on failure.
bool SavePng(const Image& image, const std::string& path);

// Loads any image stb_image reads, converted to RGBA8. Returns false on failure.
bool LoadImage(const std::string& path, Image& out);

// The snapshot rule (docs/index.md, from the project conventions): a pixel differs when any
// channel differs by more than `tolerance`/255; a comparison passes while at most
// `maxFraction` of the pixels differ. Images of different sizes never match.
struct ImageDiff {
    bool sameSize = false;
    long differing = 0;  // pixels over the tolerance
    long total = 0;
    int maxDelta = 0;    // largest channel difference seen
    double Fraction() const { return total > 0 ? double(differing) / double(total) : 1.0; }
    bool Passes(double maxFraction) const { return sameSize && Fraction() <= maxFraction; }
};
constexpr int kSnapshotTolerance = 4;
constexpr double kSnapshotMaxFraction = 0.001;

ImageDiff CompareImages(const Image& actual, const Image& expected, int tolerance = kSnapshotTolerance);

// A picture of where two images differ: the expected image dimmed, differing pixels
// in red scaled by their difference (x8), so small errors stay visible.
Image DiffImage(const Image& actual, const Image& expected, int tolerance = kSnapshotTolerance);

}  // namespace ase
