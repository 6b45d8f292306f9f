// dds.cpp - asa45: the DDS reader; each level's size in 64 bits, checked against the file before it is kept.
#include "dds.h"
#include <algorithm>
#include <cstdint>
#include <fstream>
#ifndef __EMSCRIPTEN__
#include <squish.h>
#endif

namespace ase {
namespace {
std::uint32_t U32(const std::vector<unsigned char>& b, std::size_t at) {  // little-endian; at + 4 <= 128
    return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24;
}

// The byte of a pixel that a mask covers (0xff: 0, 0xff00: 1, ...); -1 for a mask that is not one whole byte.
int MaskByte(std::uint32_t mask, int bytesPerPixel) {
    for (int i = 0; i < bytesPerPixel; ++i)
        if (mask == 0xffu << (8 * i)) return i;
    return -1;
}

// DDS_PIXELFORMAT (byte 76): flags, FourCC, bits a pixel, the R, G, B, A masks.
bool ReadPixelFormat(const std::vector<unsigned char>& b, DdsImage& image, std::string& why) {
    std::uint32_t flags = U32(b, 80), bits = U32(b, 88);
    std::string fourCC(b.begin() + 84, b.begin() + 88);
    for (char& c : fourCC) c = (c >= 32 && c < 127) ? c : '?';
    if (U32(b, 76) != 32) return why = "its pixel format's size is " + std::to_string(U32(b, 76)) + ", not 32", false;
    if (flags & 0x4) {  // DDPF_FOURCC
        const char* names[] = {"DXT1", "DXT3", "DXT5"};
        for (int i = 0; i < 3; ++i)
            if (fourCC == names[i]) return image.format = DdsFormat(i), image.name = fourCC, true;
        if (fourCC == "DX10") return why = "it has a DX10 header (a DXGI format), which this reader does not read", false;
        return why = "its FourCC '" + fourCC + "' is not one this reader reads (DXT1, DXT3, DXT5)", false;
    }
    if (!(flags & 0x40) || (bits != 24 && bits != 32))  // DDPF_RGB
        return why = "its pixels are neither DXT nor 24- or 32-bit RGB (" + std::to_string(bits) + " bits)", false;
    image.bytesPerPixel = int(bits / 8);
    for (int c = 0; c < 4; ++c) image.channelByte[c] = MaskByte(U32(b, 92 + 4 * std::size_t(c)), image.bytesPerPixel);
    if (!(flags & 0x1)) image.channelByte[3] = -1;  // no DDPF_ALPHAPIXELS: opaque
    const int* c = image.channelByte;
    if (c[0] < 0 || c[1] < 0 || c[2] < 0 || ((flags & 0x1) && c[3] < 0))
        return why = "its colour masks are not one byte each (RGBA or BGRA 32-bit, RGB or BGR 24-bit are read)", false;
    image.name = std::string(c[0] < c[2] ? "RGB" : "BGR") + (c[3] >= 0 ? "A " : " ") + std::to_string(bits) + "-bit";
    return true;
}

// A level's bytes: 8 (DXT1) or 16 a block of 4x4 pixels, or width * height pixels.
std::uint64_t LevelSize(const DdsImage& image, std::uint64_t w, std::uint64_t h) {
    if (image.format == DdsFormat::kUncompressed) return w * h * std::uint64_t(image.bytesPerPixel);
    return ((w + 3) / 4) * ((h + 3) / 4) * (image.format == DdsFormat::kDxt1 ? 8 : 16);
}
}  // namespace

bool ReadDds(std::vector<unsigned char> bytes, DdsImage& image, std::string& why) {
    image = DdsImage{};
    const std::vector<unsigned char>& b = bytes;
    if (b.size() < 128) return why = "the file has " + std::to_string(b.size()) + " bytes, less than a DDS header (128)", false;
    if (std::string(b.begin(), b.begin() + 4) != "DDS ") return why = "it does not start with \"DDS \"", false;
    if (U32(b, 4) != 124) return why = "its header size is " + std::to_string(U32(b, 4)) + ", not 124", false;
    std::uint32_t height = U32(b, 12), width = U32(b, 16);
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        return why = "it declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels", false;
    if (U32(b, 112) & (0x200 | 0x200000)) return why = "it is a cube map or a volume texture, which this reader does not read", false;
    if (!ReadPixelFormat(b, image, why)) return false;
    std::uint32_t most = 1;  // a full chain: 1 + log2 of the longer side
    for (std::uint32_t side = std::max(width, height); side > 1; side /= 2) ++most;
    std::uint32_t count = (U32(b, 8) & 0x20000) ? std::max<std::uint32_t>(1, U32(b, 28)) : 1;  // DDSD_MIPMAPCOUNT
    if (count > most)
        return why = "it declares " + std::to_string(count) + " mip levels; a " + std::to_string(width) + "x" + std::to_string(height) + " image has at most " + std::to_string(most), false;
    std::uint64_t offset = 128;
    std::vector<DdsLevel> levels;  // kept only when every level is in the file
    for (std::uint32_t i = 0; i < count; ++i) {
        std::uint64_t w = std::max(1u, width >> i), h = std::max(1u, height >> i), size = LevelSize(image, w, h);
        if (offset + size > b.size())
            return why = "mip level " + std::to_string(i) + " (" + std::to_string(w) + "x" + std::to_string(h) + ") needs " + std::to_string(size) +
                         " bytes at offset " + std::to_string(offset) + ", but the file has " + std::to_string(b.size()), false;
        levels.push_back({int(w), int(h), std::size_t(offset), std::size_t(size)});
        offset += size;
    }
    image.levels = std::move(levels);
    image.bytes = std::move(bytes);
    return true;
}

bool LoadDdsFile(const std::string& path, DdsImage& image, std::string& why) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    std::streamoff size = in ? std::streamoff(in.tellg()) : -1;
    if (size < 0 || size > (256 << 20)) return why = size < 0 ? "cannot open the file" : "the file is larger than 256 MB", false;
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    return in.seekg(0) && in.read(reinterpret_cast<char*>(bytes.data()), size) ? ReadDds(std::move(bytes), image, why) : (why = "cannot read the file", false);
}

std::vector<unsigned char> DecodeDdsLevel(const DdsImage& image, std::size_t level) {
    const DdsLevel& l = image.levels.at(level);
    std::vector<unsigned char> rgba(std::size_t(l.width) * std::size_t(l.height) * 4, 255);
    const unsigned char* in = image.bytes.data() + l.offset;
    if (image.format == DdsFormat::kUncompressed) {
        for (std::size_t p = 0; p < rgba.size() / 4; ++p)
            for (std::size_t c = 0; c < 4; ++c)
                if (image.channelByte[c] >= 0) rgba[4 * p + c] = in[p * std::size_t(image.bytesPerPixel) + std::size_t(image.channelByte[c])];
        return rgba;
    }
#ifdef __EMSCRIPTEN__
    return {};
#else
    const int flags[] = {squish::kDxt1, squish::kDxt3, squish::kDxt5};
    squish::DecompressImage(rgba.data(), l.width, l.height, in, flags[int(image.format)]);
    return rgba;
#endif
}

}  // namespace ase
