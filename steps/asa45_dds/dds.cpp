// dds.cpp - asa45: the DDS reader. Every field is read through U32 at a checked offset, every
// mip level's size is computed in 64 bits and checked against the file before it is kept.
#include "dds.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>

#ifndef __EMSCRIPTEN__
#include <squish.h>
#endif

namespace ase {

namespace {

constexpr std::size_t kHeaderEnd = 4 + 124;  // "DDS " and DDS_HEADER
constexpr std::uint32_t kFlagMipCount = 0x20000, kPixelFourCC = 0x4, kPixelRgb = 0x40, kPixelAlpha = 0x1;
constexpr std::uint32_t kCaps2CubeMap = 0x200, kCaps2Volume = 0x200000;
constexpr int kMaxSide = 16384;

std::uint32_t U32(const std::vector<unsigned char>& b, std::size_t at) {  // little-endian; at + 4 <= size
    return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24;
}

std::string FourCCText(std::uint32_t code) {
    std::string text;
    for (int i = 0; i < 4; ++i) {
        char c = char((code >> (8 * i)) & 0xff);
        text += (c >= 32 && c < 127) ? c : '?';
    }
    return text;
}

// The byte of a pixel that a mask covers: 0xff -> 0, 0xff00 -> 1, ...; -1 for a mask that is not one whole byte.
int MaskByte(std::uint32_t mask, int bytesPerPixel) {
    for (int i = 0; i < bytesPerPixel; ++i)
        if (mask == 0xffu << (8 * i)) return i;
    return -1;
}

// The pixel format (DDS_PIXELFORMAT at byte 76): a FourCC this reader knows, or byte-sized masks.
bool ReadPixelFormat(const std::vector<unsigned char>& b, DdsImage& image, std::string& why) {
    std::uint32_t flags = U32(b, 80), fourCC = U32(b, 84);
    if (U32(b, 76) != 32) return why = "the pixel format's size is " + std::to_string(U32(b, 76)) + ", not 32", false;
    if (flags & kPixelFourCC) {
        std::string name = FourCCText(fourCC);
        if (name == "DXT1") image.format = DdsFormat::kDxt1;
        else if (name == "DXT3") image.format = DdsFormat::kDxt3;
        else if (name == "DXT5") image.format = DdsFormat::kDxt5;
        else if (name == "DX10") return why = "it has a DX10 header (DXGI format " + std::to_string(b.size() >= 132 ? U32(b, 128) : 0) + "), which this reader does not read", false;
        else return why = "its FourCC '" + name + "' is not one this reader reads (DXT1, DXT3, DXT5)", false;
        return true;
    }
    std::uint32_t bits = U32(b, 88);
    if (!(flags & kPixelRgb) || (bits != 24 && bits != 32))
        return why = "its pixels are neither DXT nor 24- or 32-bit RGB (flags " + std::to_string(flags) + ", " + std::to_string(bits) + " bits)", false;
    image.format = DdsFormat::kUncompressed;
    image.bytesPerPixel = int(bits / 8);
    for (int c = 0; c < 3; ++c) image.channelByte[c] = MaskByte(U32(b, 92 + 4 * std::size_t(c)), image.bytesPerPixel);
    image.channelByte[3] = (flags & kPixelAlpha) ? MaskByte(U32(b, 104), image.bytesPerPixel) : -1;
    bool alphaBad = (flags & kPixelAlpha) && image.channelByte[3] < 0;
    if (image.channelByte[0] < 0 || image.channelByte[1] < 0 || image.channelByte[2] < 0 || alphaBad)
        return why = "its colour masks are not one byte each (only RGBA/BGRA 32-bit and RGB/BGR 24-bit are read)", false;
    return true;
}

// The bytes of a width x height level: 8 (DXT1) or 16 bytes per 4x4 block, or width * height pixels.
std::uint64_t LevelSize(const DdsImage& image, std::uint64_t width, std::uint64_t height) {
    if (image.format == DdsFormat::kUncompressed) return width * height * std::uint64_t(image.bytesPerPixel);
    std::uint64_t blocks = std::max<std::uint64_t>(1, (width + 3) / 4) * std::max<std::uint64_t>(1, (height + 3) / 4);
    return blocks * (image.format == DdsFormat::kDxt1 ? 8 : 16);
}

}  // namespace

bool ReadDds(std::vector<unsigned char> bytes, DdsImage& image, std::string& why) {
    image = DdsImage{};
    const std::vector<unsigned char>& b = bytes;
    if (b.size() < kHeaderEnd) return why = "the file has " + std::to_string(b.size()) + " bytes, less than a DDS header (128)", false;
    if (b[0] != 'D' || b[1] != 'D' || b[2] != 'S' || b[3] != ' ') return why = "it does not start with \"DDS \"", false;
    if (U32(b, 4) != 124) return why = "its header size is " + std::to_string(U32(b, 4)) + ", not 124", false;
    std::uint32_t height = U32(b, 12), width = U32(b, 16), caps2 = U32(b, 112);
    if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide)
        return why = "it declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels", false;
    if (caps2 & (kCaps2CubeMap | kCaps2Volume)) return why = "it is a cube map or a volume texture, which this reader does not read", false;
    if (!ReadPixelFormat(b, image, why)) return false;
    int most = 1;  // the levels of a full chain: 1 + log2 of the longer side
    for (std::uint32_t side = std::max(width, height); side > 1; side /= 2) ++most;
    std::uint32_t count = (U32(b, 8) & kFlagMipCount) ? std::max<std::uint32_t>(1, U32(b, 28)) : 1;
    if (count > std::uint32_t(most))
        return why = "it declares " + std::to_string(count) + " mip levels; a " + std::to_string(width) + "x" + std::to_string(height) + " image has at most " + std::to_string(most), false;
    std::uint64_t offset = kHeaderEnd;
    std::vector<DdsLevel> levels;  // kept only when every level is in the file
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint64_t w = std::max<std::uint32_t>(1, width >> i), h = std::max<std::uint32_t>(1, height >> i);
        std::uint64_t size = LevelSize(image, w, h);
        if (offset + size > b.size())
            return why = "mip level " + std::to_string(i) + " (" + std::to_string(w) + "x" + std::to_string(h) + ") needs " + std::to_string(size) + " bytes at offset " +
                         std::to_string(offset) + ", but the file has " + std::to_string(b.size()), false;
        levels.push_back({int(w), int(h), std::size_t(offset), std::size_t(size)});
        offset += size;
    }
    image.levels = std::move(levels);
    image.bytes = std::move(bytes);
    return true;
}

bool LoadDdsFile(const std::string& path, DdsImage& image, std::string& why) {
    constexpr std::streamoff kMaxBytes = 256 << 20;
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    std::streamoff size = in ? std::streamoff(in.tellg()) : -1;
    if (size < 0) return why = "cannot open the file", false;
    if (size > kMaxBytes) return why = "the file has " + std::to_string(size) + " bytes, more than 256 MB", false;
    std::vector<unsigned char> bytes(std::size_t(size), 0);
    in.seekg(0);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) return why = "cannot read the file", false;
    return ReadDds(std::move(bytes), image, why);
}

bool LooksLikeDds(const std::string& path) {
    std::string end = path.size() >= 4 ? path.substr(path.size() - 4) : "";
    for (char& c : end) c = char(std::tolower((unsigned char)c));
    char magic[4] = {};
    std::ifstream in(path, std::ios::binary);
    return end == ".dds" || (in.read(magic, 4) && std::string(magic, 4) == "DDS ");
}

std::vector<unsigned char> DecodeDdsLevel(const DdsImage& image, std::size_t level) {
    const DdsLevel& l = image.levels.at(level);
    std::vector<unsigned char> rgba(std::size_t(l.width) * std::size_t(l.height) * 4, 255);
    const unsigned char* in = image.bytes.data() + l.offset;
    if (image.format == DdsFormat::kUncompressed) {
        for (std::size_t p = 0; p < rgba.size() / 4; ++p)
            for (int c = 0; c < 4; ++c)
                if (image.channelByte[c] >= 0) rgba[4 * p + std::size_t(c)] = in[p * std::size_t(image.bytesPerPixel) + std::size_t(image.channelByte[c])];
        return rgba;
    }
#ifdef __EMSCRIPTEN__
    return {};
#else
    int flags = image.format == DdsFormat::kDxt1 ? squish::kDxt1 : image.format == DdsFormat::kDxt3 ? squish::kDxt3 : squish::kDxt5;
    squish::DecompressImage(rgba.data(), l.width, l.height, in, flags);
    return rgba;
#endif
}

std::string DdsFormatName(const DdsImage& image) {
    if (image.format == DdsFormat::kDxt1) return "DXT1";
    if (image.format == DdsFormat::kDxt3) return "DXT3";
    if (image.format == DdsFormat::kDxt5) return "DXT5";
    const int* c = image.channelByte;
    std::string order = c[0] < c[2] ? "RGB" : "BGR";
    return order + (c[3] >= 0 ? "A " : " ") + std::to_string(8 * image.bytesPerPixel) + "-bit";
}

}  // namespace ase
