// tests/image_compare - the snapshot comparison as a command (common/image.h does the work).
//
//   image_compare ACTUAL.png EXPECTED.png [--diff DIFF.png] [--exact] [--max-fraction F]
//       Prints the figures of the snapshot rule (docs/testing.md) and PASS or FAIL; exit 0 on PASS.
//       --exact: any differing pixel fails (the determinism test).
//       --max-fraction F: the share of pixels allowed over the tolerance (default 0.001;
//       the browser test's rule, docs/web.md).
//   image_compare --paint IN.png OUT.png
//       Writes IN with a block painted over its middle: a deliberately wrong golden.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "common/image.h"

namespace {

int Paint(const std::string& in, const std::string& out) {
    ase::Image image;
    if (!ase::LoadImage(in, image)) {
        std::fprintf(stderr, "image_compare: cannot read %s\n", in.c_str());
        return 2;
    }
    // A block of 1/10 of each side: 1 % of the pixels, ten times the allowed fraction.
    int w = image.width / 10, h = image.height / 10, x0 = image.width / 2 - w / 2, y0 = image.height / 2 - h / 2;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            std::uint8_t* p = &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
            p[0] = 255, p[1] = 0, p[2] = 255, p[3] = 255;
        }
    return ase::SavePng(image, out) ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--paint") == 0) return Paint(argv[2], argv[3]);
    if (argc < 3) {
        std::fprintf(stderr, "usage: image_compare ACTUAL.png EXPECTED.png [--diff DIFF.png] [--exact] [--max-fraction F]\n"
                             "       image_compare --paint IN.png OUT.png\n");
        return 2;
    }
    std::string actualPath = argv[1], expectedPath = argv[2], diffPath;
    bool exact = false;
    double maxFraction = ase::kSnapshotMaxFraction;
    for (int i = 3; i < argc; ++i) {
        if (std::strcmp(argv[i], "--exact") == 0) exact = true;
        else if (std::strcmp(argv[i], "--max-fraction") == 0 && i + 1 < argc) maxFraction = std::atof(argv[++i]);
        else if (std::strcmp(argv[i], "--diff") == 0 && i + 1 < argc) diffPath = argv[++i];
        else {
            std::fprintf(stderr, "image_compare: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    ase::Image actual, expected;
    if (!ase::LoadImage(actualPath, actual)) {
        std::fprintf(stderr, "image_compare: cannot read %s\n", actualPath.c_str());
        return 2;
    }
    if (!ase::LoadImage(expectedPath, expected)) {
        std::fprintf(stderr, "image_compare: cannot read %s\n", expectedPath.c_str());
        return 2;
    }
    const int tolerance = exact ? 0 : ase::kSnapshotTolerance;
    if (exact) maxFraction = 0.0;
    ase::ImageDiff diff = ase::CompareImages(actual, expected, tolerance);
    bool pass = diff.Passes(maxFraction);
    if (!diff.sameSize)
        std::printf("size differs: actual %dx%d, expected %dx%d\n", actual.width, actual.height, expected.width,
                    expected.height);
    std::printf("pixels over %d/255: %ld of %ld (%.4f %%, limit %.4f %%); largest channel difference %d/255: %s\n",
                tolerance, diff.differing, diff.total, diff.Fraction() * 100, maxFraction * 100, diff.maxDelta,
                pass ? "PASS" : "FAIL");
    if (!pass && !diffPath.empty() && diff.sameSize && ase::SavePng(ase::DiffImage(actual, expected, tolerance), diffPath))
        std::printf("diff image: %s\n", diffPath.c_str());
    return pass ? 0 : 1;
}
