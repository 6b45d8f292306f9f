#include "common/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <unistd.h>

namespace ase {

bool SavePng(const Image& image, const std::string& path) {
    const std::string temp = path + ".tmp" + std::to_string(::getpid());
    if (!stbi_write_png(temp.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4)) {
        std::fprintf(stderr, "%s: error: cannot write PNG\n", path.c_str());
        std::remove(temp.c_str());
        return false;
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::fprintf(stderr, "%s: error: cannot write PNG (%s)\n", path.c_str(), ec.message().c_str());
        std::remove(temp.c_str());
        return false;
    }
    return true;
}

bool LoadImage(const std::string& path, Image& out) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (pixels == nullptr) return false;
    out.width = w;
    out.height = h;
    out.rgba.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return true;
}

namespace {
int PixelDelta(const std::uint8_t* a, const std::uint8_t* b) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
    return d;
}
}  // namespace

ImageDiff CompareImages(const Image& actual, const Image& expected, int tolerance) {
    ImageDiff diff;
    diff.total = long(expected.width) * long(expected.height);
    diff.sameSize = actual.width == expected.width && actual.height == expected.height &&
                    actual.rgba.size() == expected.rgba.size();
    if (!diff.sameSize) {
        diff.differing = diff.total;
        return diff;
    }
    for (size_t i = 0; i < expected.rgba.size(); i += 4) {
        int d = PixelDelta(&actual.rgba[i], &expected.rgba[i]);
        diff.maxDelta = std::max(diff.maxDelta, d);
        if (d > tolerance) ++diff.differing;
    }
    return diff;
}

Image DiffImage(const Image& actual, const Image& expected, int tolerance) {
    Image out = expected;
    const bool same = actual.width == expected.width && actual.height == expected.height;
    for (size_t i = 0; i < out.rgba.size(); i += 4) {
        int d = same ? PixelDelta(&actual.rgba[i], &expected.rgba[i]) : 255;
        std::uint8_t grey = std::uint8_t((expected.rgba[i] + expected.rgba[i + 1] + expected.rgba[i + 2]) / 12);
        if (d > tolerance) {
            out.rgba[i] = std::uint8_t(std::min(255, 64 + d * 8));
            out.rgba[i + 1] = grey;
            out.rgba[i + 2] = grey;
        } else {
            out.rgba[i] = out.rgba[i + 1] = out.rgba[i + 2] = grey;
        }
        out.rgba[i + 3] = 255;
    }
    return out;
}

}  // namespace ase
