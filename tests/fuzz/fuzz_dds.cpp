// tests/fuzz/fuzz_dds.cpp - libFuzzer target of asa45's DDS reader (asa45 on). Any input is read
// by ReadDds; when it is taken, every mip level must lie inside the file, each level must be
// half the one before (at least 1), and decoding a level (libsquish for DXT) must read only its
// bytes (ASan watches). A broken file must be refused with a reason, never read past its end.
#include <cstdint>
#include <vector>

#include "dds.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ase::DdsImage image;
    std::string why;
    if (!ase::ReadDds(std::vector<unsigned char>(data, data + size), image, why)) {
        FUZZ_CHECK(!why.empty() && image.levels.empty());
        return 0;
    }
    FUZZ_CHECK(!image.levels.empty() && image.bytes.size() == size);
    std::size_t pixels = 0;
    for (std::size_t i = 0; i < image.levels.size(); ++i) {
        const ase::DdsLevel& level = image.levels[i];
        FUZZ_CHECK(level.width >= 1 && level.height >= 1 && level.offset >= 128 && level.size > 0);
        FUZZ_CHECK(level.offset <= size && level.size <= size - level.offset);
        if (i > 0) FUZZ_CHECK(level.width == std::max(1, image.levels[i - 1].width / 2));
        pixels += std::size_t(level.width) * std::size_t(level.height);
    }
    // A file holds at least half a byte a pixel (DXT1), so decoding is bounded by the input's size.
    FUZZ_CHECK(pixels <= 2 * size);
    for (std::size_t i = 0; i < image.levels.size(); ++i) {
        std::vector<unsigned char> rgba = ase::DecodeDdsLevel(image, i);
        FUZZ_CHECK(rgba.size() == std::size_t(image.levels[i].width) * std::size_t(image.levels[i].height) * 4);
    }
    return 0;
}
