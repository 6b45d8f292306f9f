// dds.h - asa45: DDS textures, Direct3D's own texture file (D3DXCreateTextureFromFile opens it).
// A DDS file is "DDS ", a 124-byte DDS_HEADER with its pixel format, then the pixels of each mip
// level, largest first: DXT1, DXT3 or DXT5 blocks of 4x4 pixels, or uncompressed 24- or 32-bit
// pixels. ReadDds checks every size and offset against the file before it is used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ase {

enum class DdsFormat { kDxt1, kDxt3, kDxt5, kUncompressed };

struct DdsLevel {
    int width = 0, height = 0;
    std::size_t offset = 0, size = 0;  // where its bytes are in DdsImage::bytes
};

struct DdsImage {
    DdsFormat format = DdsFormat::kUncompressed;
    int bytesPerPixel = 0;              // uncompressed: 3 or 4
    int channelByte[4] = {0, 0, 0, -1};  // uncompressed: the byte of R, G, B, A in a pixel (-1: A is 255)
    std::vector<unsigned char> bytes;   // the whole file
    std::vector<DdsLevel> levels;       // mip level 0 (the image) first
};

// Reads `bytes` (a whole .dds file) into `image`; false with the reason in `why`.
bool ReadDds(std::vector<unsigned char> bytes, DdsImage& image, std::string& why);
// Reads the file at `path` (at most 256 MB) and then ReadDds.
bool LoadDdsFile(const std::string& path, DdsImage& image, std::string& why);
// Is it a DDS file: named .dds, or starting "DDS "? (A .dds that does not start so is refused by ReadDds.)
bool LooksLikeDds(const std::string& path);
// Mip level `level` decoded to RGBA8, top row first (DXT through libsquish's DecompressImage);
// empty where this build has no decoder (the web build has no libsquish).
std::vector<unsigned char> DecodeDdsLevel(const DdsImage& image, std::size_t level);
// "DXT1", "DXT3", "DXT5" or "RGBA 32-bit", "BGR 24-bit", ...
std::string DdsFormatName(const DdsImage& image);

}  // namespace ase
