// dds_texture.h - asa45: a DDS file as a GL texture. Its DXT blocks go to the GPU as they are
// (glCompressedTexImage2D, each mip level) where the context reads S3TC; elsewhere they are
// decoded to RGBA first (libsquish), and where that cannot be done either, a checker is shown.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "common/gl.h"
#include "common/texture.h"
#include "dds.h"

namespace ase {

// What the DDS textures cost, for --dds-stats: the bytes given to GL and the time it took.
struct DdsUploadStats {
    int textures = 0, compressed = 0;
    std::size_t bytes = 0;
    double milliseconds = 0;
};

class DdsTexture {
public:
    DdsTexture() = default;
    DdsTexture(DdsTexture&& other) noexcept { *this = std::move(other); }
    DdsTexture& operator=(DdsTexture&& other) noexcept;
    ~DdsTexture();
    // Reads and checks `path`; the upload waits for the first draw. `where` and `line` (the
    // ASE file and its *BITMAP line) are for a warning at the upload.
    bool Load(const std::string& path, const std::string& where, int line, std::string& why);
    bool Empty() const { return image_.levels.empty() && id_ == 0; }
    GLuint Id() const;  // made on the first call (needs the GL context)

    static bool forceDecode;       // --decode-dds: decode even where S3TC can be uploaded
    static DdsUploadStats stats;   // every DDS texture so far
    static bool ContextHasS3tc();  // GL_EXT_texture_compression_s3tc, or WebGL's WEBGL_compressed_texture_s3tc

private:
    void Upload() const;
    mutable DdsImage image_;  // until uploaded
    std::string path_, where_;
    int line_ = 0;
    mutable GLuint id_ = 0;
    mutable Texture checker_;  // where it can be neither uploaded nor decoded
};

}  // namespace ase
