// dds.h - asa45: DDS, Direct3D's own texture file: "DDS ", a 124-byte DDS_HEADER with its pixel
// format, then each mip level, largest first: DXT1, DXT3 or DXT5 blocks of 4x4 pixels, or 24- or 32-bit pixels.
#pragma once

#include <cstddef>
#include <string>
#include <vector>
#include "common/gl.h"
#include "common/texture.h"

namespace ase {

enum class DdsFormat { kDxt1, kDxt3, kDxt5, kUncompressed };
struct DdsLevel { int width = 0, height = 0; std::size_t offset = 0, size = 0; };  // its bytes: DdsImage::bytes[offset, +size)
struct DdsImage {
    DdsFormat format = DdsFormat::kUncompressed;
    std::string name;                    // "DXT1", "DXT3", "DXT5", "BGRA 32-bit", "RGB 24-bit", ...
    int bytesPerPixel = 0;               // uncompressed: 3 or 4
    int channelByte[4] = {0, 0, 0, -1};  // uncompressed: the byte of R, G, B, A in a pixel (-1: A is 255)
    std::vector<unsigned char> bytes;    // the whole file
    std::vector<DdsLevel> levels;        // level 0 (the image) first
};

// `bytes` (a whole .dds file) into `image`; false, with the reason in `why`, for a file it cannot use.
bool ReadDds(std::vector<unsigned char> bytes, DdsImage& image, std::string& why);
bool LoadDdsFile(const std::string& path, DdsImage& image, std::string& why);  // at most 256 MB
// Level `level` as RGBA8, top row first (DXT by libsquish); empty in the web build, which has no libsquish.
std::vector<unsigned char> DecodeDdsLevel(const DdsImage& image, std::size_t level);

// A DDS file as a GL texture (dds_texture.cpp): its DXT blocks as they are where the context reads
// S3TC, decoded to RGBA elsewhere; where neither can be done (a browser without S3TC), a checker.
class DdsTexture {
public:
    ~DdsTexture();  // (no copies: Texture has none)
    // Reads and checks `path`; the upload waits for the first draw (`where`, `line`: for a warning then).
    bool Load(const std::string& path, const std::string& where, int line, std::string& why);
    GLuint Id() const;  // uploaded on the first call (needs the GL context), which prints what it cost

    static bool forceDecode;       // --decode-dds: decode even where the context reads S3TC
private:
    void Upload() const;
    mutable DdsImage image_;  // until uploaded
    std::string path_, where_;
    int line_ = 0;
    mutable GLuint id_ = 0;
    mutable Texture checker_;
};

// FindBitmap, then a DOS 8.3 name ("CIR_BL~1.DDS") expanded or another extension; `used` says which.
BitmapSearch FindBitmapAnyForm(const std::string& aseFile, const std::string& bitmapPath, std::string& used);

}  // namespace ase
