// tests/unit/dds_test.cpp - asa45: the DDS reader. The files are models/asa45_*.dds, written by
// models/make_dds.py (its own DXT encoder); the decode here is libsquish's, another program.
// The uncompressed file is checked against the source image read by stb_image, and each DXT
// file's decode against the uncompressed one, within what DXT can keep.
#include <gtest/gtest.h>

#include <squish.h>
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dds.h"

namespace {

const std::string kModels = ASE_SOURCE_DIR "/models/";

std::vector<unsigned char> FileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

ase::DdsImage Read(const std::string& name) {
    ase::DdsImage image;
    std::string why;
    EXPECT_TRUE(ase::LoadDdsFile(kModels + name, image, why)) << name << ": " << why;
    return image;
}

void Put32(std::vector<unsigned char>& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = (unsigned char)(v >> (8 * i));
}

std::string Refused(std::vector<unsigned char> bytes) {
    ase::DdsImage image;
    std::string why;
    EXPECT_FALSE(ase::ReadDds(std::move(bytes), image, why));
    EXPECT_TRUE(image.levels.empty());
    return why;
}

TEST(Dds, EveryFormatHasTheFullMipChain) {
    for (const char* name : {"asa45_dxt1.dds", "asa45_dxt3.dds", "asa45_dxt5.dds", "asa45_bgra32.dds", "asa45_rgba32.dds", "asa45_bgr24.dds"}) {
        ase::DdsImage image = Read(name);
        ASSERT_EQ(image.levels.size(), 7u) << name;  // 64, 32, 16, 8, 4, 2, 1
        for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(image.levels[i].width, 64 >> i) << name;
        EXPECT_EQ(image.levels.back().offset + image.levels.back().size, image.bytes.size()) << name;  // nothing left over
    }
    EXPECT_EQ(Read("asa45_dxt3.dds").name, "DXT3");
    EXPECT_EQ(Read("asa45_bgra32.dds").name, "BGRA 32-bit");
    EXPECT_EQ(Read("asa45_rgba32.dds").name, "RGBA 32-bit");
    EXPECT_EQ(Read("asa45_bgr24.dds").name, "BGR 24-bit");
}

// The uncompressed level 0 is the orientation image (256x256, read by stb_image) averaged over
// 4x4 pixels, with alpha x * 255 / 255 averaged the same way: the same pixels in each byte order.
TEST(Dds, UncompressedLevelIsTheSourceImage) {
    int w = 0, h = 0, n = 0;
    unsigned char* bmp = stbi_load((kModels + "asa00_orientation.bmp").c_str(), &w, &h, &n, 3);
    ASSERT_NE(bmp, nullptr);
    ASSERT_EQ(w, 256);
    std::vector<unsigned char> bgra = ase::DecodeDdsLevel(Read("asa45_bgra32.dds"), 0);
    EXPECT_EQ(ase::DecodeDdsLevel(Read("asa45_rgba32.dds"), 0), bgra);
    std::vector<unsigned char> bgr = ase::DecodeDdsLevel(Read("asa45_bgr24.dds"), 0);
    int worst = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 4; ++c) {
                double sum = 0;
                for (int j = 0; j < 4; ++j)
                    for (int i = 0; i < 4; ++i) sum += c < 3 ? bmp[((4 * y + j) * 256 + 4 * x + i) * 3 + c] : 4 * x + i;
                std::size_t at = std::size_t(y * 64 + x) * 4 + std::size_t(c);
                worst = std::max(worst, int(std::fabs(bgra[at] - sum / 16)) );
                EXPECT_EQ(bgr[at], c < 3 ? bgra[at] : 255);  // 24-bit: no alpha
            }
    stbi_image_free(bmp);
    EXPECT_LE(worst, 1);  // rounding only
}

double ColourRms(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
    double squares = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (i % 4 != 3) squares += (int(a[i]) - int(b[i])) * (int(a[i]) - int(b[i]));
    return std::sqrt(squares / double(a.size() / 4 * 3));
}

// DXT keeps 2 colours of 16 bits a block and mixes them: each level's decode is near the source,
// never exact. How near DXT can be is measured with libsquish's own best encoder (iterative cluster
// fit, compressed and decompressed): the file's decode is within 1.5 times that error, plus 3
// (the rounding of a 5:6:5 colour, in steps of 8 and 4).
// Alpha: DXT3 keeps 4 bits (error at most 255 / 15 / 2, rounded up: 9); DXT5 eight steps between
// the block's end points (at most 255 / 7 / 2, rounded up: 19); DXT1 none here (all 255).
TEST(Dds, DecodeMatchesTheSourceWithinDxtError) {
    ase::DdsImage source = Read("asa45_bgra32.dds");
    for (const char* name : {"asa45_dxt1.dds", "asa45_dxt3.dds", "asa45_dxt5.dds"}) {
        ase::DdsImage dxt = Read(name);
        int flags = dxt.format == ase::DdsFormat::kDxt1 ? squish::kDxt1 : dxt.format == ase::DdsFormat::kDxt3 ? squish::kDxt3 : squish::kDxt5;
        for (std::size_t level = 0; level < dxt.levels.size(); ++level) {
            std::vector<unsigned char> want = ase::DecodeDdsLevel(source, level), got = ase::DecodeDdsLevel(dxt, level);
            ASSERT_EQ(got.size(), want.size());
            int w = dxt.levels[level].width, h = dxt.levels[level].height;
            std::vector<unsigned char> blocks(std::size_t(squish::GetStorageRequirements(w, h, flags))), best(want.size());
            std::vector<unsigned char> opaque = want;  // DXT1 keeps no alpha: libsquish would make alpha < 128 black
            if (flags == squish::kDxt1)
                for (std::size_t i = 3; i < opaque.size(); i += 4) opaque[i] = 255;
            squish::CompressImage(opaque.data(), w, h, blocks.data(), flags | squish::kColourIterativeClusterFit);
            squish::DecompressImage(best.data(), w, h, blocks.data(), flags);
            double rms = ColourRms(got, want), dxtRms = ColourRms(best, want);
            EXPECT_LE(rms, 1.5 * dxtRms + 3.0) << name << " level " << level;
            if (w >= 16) {
                EXPECT_GT(rms, 0.0) << name << " level " << level << ": DXT is lossy; an exact decode means the source was read";
            }
            int alphaWorst = 0;
            for (std::size_t i = 3; i < got.size(); i += 4)
                alphaWorst = std::max(alphaWorst, dxt.format == ase::DdsFormat::kDxt1 ? 255 - got[i] : std::abs(int(got[i]) - int(want[i])));
            EXPECT_LE(alphaWorst, dxt.format == ase::DdsFormat::kDxt3 ? 9 : dxt.format == ase::DdsFormat::kDxt5 ? 19 : 0) << name << " level " << level;
            std::printf("%s level %zu (%dx%d): colour RMS %.2f (libsquish's best encoder: %.2f), alpha at most %d off\n", name, level, w, h, rms, dxtRms, alphaWorst);
        }
    }
}

TEST(Dds, BrokenHeadersAreRefused) {
    std::vector<unsigned char> good = FileBytes(kModels + "asa45_dxt1.dds");
    ASSERT_GT(good.size(), 128u);
    EXPECT_NE(Refused({good.begin(), good.begin() + 100}).find("less than a DDS header"), std::string::npos);
    auto with = [&](std::size_t at, std::uint32_t value) { std::vector<unsigned char> b = good; Put32(b, at, value); return b; };
    EXPECT_NE(Refused(with(0, 0x20534444 + 1)).find("does not start with"), std::string::npos);
    EXPECT_NE(Refused(with(4, 100)).find("header size is 100"), std::string::npos);
    EXPECT_NE(Refused(with(16, 0)).find("declares 0x64 pixels"), std::string::npos);
    EXPECT_NE(Refused(with(12, 1u << 30)).find("declares 64x1073741824 pixels"), std::string::npos);
    EXPECT_NE(Refused(with(28, 40)).find("40 mip levels; a 64x64 image has at most 7"), std::string::npos);
    EXPECT_NE(Refused(with(84, 0x32495441)).find("FourCC 'ATI2'"), std::string::npos);
    EXPECT_NE(Refused(with(84, 0x30315844)).find("DX10 header"), std::string::npos);
    EXPECT_NE(Refused(with(112, 0x200)).find("cube map"), std::string::npos);
    EXPECT_NE(Refused({good.begin(), good.end() - 1}).find("mip level 6 (1x1) needs 8 bytes at offset 2864"), std::string::npos);
    // A 16384x16384 DXT1 declared in a file of the same few bytes: refused before anything is made.
    EXPECT_NE(Refused(with(16, 16384)).find("mip level 0 (16384x64)"), std::string::npos);
    std::vector<unsigned char> rgb = FileBytes(kModels + "asa45_bgr24.dds");
    Put32(rgb, 88, 16);
    EXPECT_NE(Refused(rgb).find("neither DXT nor 24- or 32-bit RGB"), std::string::npos);
    Put32(rgb, 88, 24), Put32(rgb, 92, 0xf800);
    EXPECT_NE(Refused(rgb).find("masks are not one byte each"), std::string::npos);
}

// Every file cut short anywhere is refused (each declares its whole chain), never read past its end.
TEST(Dds, EveryTruncationIsRefused) {
    for (const char* name : {"asa45_dxt5.dds", "asa45_bgr24.dds"}) {
        std::vector<unsigned char> good = FileBytes(kModels + name);
        for (std::size_t size = 0; size < good.size(); size += 7) Refused({good.begin(), good.begin() + long(size)});
    }
}

TEST(Dds, ShortNamesExpandAgainstTheFolder) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "ase_dds_short_names";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const char* name : {"cir_blue flame.dds", "cir_blast.dds", "cir_blast.tga", "other.dds"}) std::ofstream(dir / name) << "x";
    std::string model = (dir / "model.ASE").string(), used;
    auto found = [&](const char* bitmap) { return std::filesystem::path(ase::FindBitmapAnyForm(model, bitmap, used).found).filename().string(); };
    EXPECT_EQ(found("CIR_BL~1.DDS"), "cir_blast.dds");  // the first in name order: "cir_blast" < "cir_blue flame"
    EXPECT_EQ(used, "the DOS short name expanded");
    EXPECT_EQ(found("D:\\fx\\cir_bl~2.dds"), "cir_blue flame.dds");
    EXPECT_EQ(found("CIR_BL~3.DDS"), "");
    EXPECT_EQ(found("CIR_BL~0.DDS"), "");
    EXPECT_EQ(found("~1.DDS"), "");
    EXPECT_EQ(found("CIR_BL~1.BMP"), "");  // no cir_bl*.bmp; and no CIR_BL~1 under another extension
    EXPECT_EQ(found("cir_blast.bmp"), "cir_blast.dds");  // .dds comes before .tga
    EXPECT_EQ(used, "the same name as .dds");
    EXPECT_EQ(found("D:\\maps\\other.bmp"), "other.dds");
    std::filesystem::remove_all(dir);
}

}  // namespace
