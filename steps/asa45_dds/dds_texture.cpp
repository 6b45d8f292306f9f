// dds_texture.cpp - asa45: a DDS file's mip levels uploaded, compressed or decoded.
#include "dds_texture.h"

#include <chrono>
#include <cstring>

#include "common/error.h"

namespace ase {

namespace {
// The S3TC formats (GL_EXT_texture_compression_s3tc); glad's core 3.3 header has no extensions.
constexpr GLenum kRgbaDxt1 = 0x83F1, kRgbaDxt3 = 0x83F2, kRgbaDxt5 = 0x83F3;
}  // namespace

bool DdsTexture::forceDecode = false;
DdsUploadStats DdsTexture::stats;

DdsTexture& DdsTexture::operator=(DdsTexture&& other) noexcept {
    std::swap(image_, other.image_), std::swap(path_, other.path_), std::swap(where_, other.where_);
    std::swap(line_, other.line_), std::swap(id_, other.id_), std::swap(checker_, other.checker_);
    return *this;
}

DdsTexture::~DdsTexture() {
    if (id_) glDeleteTextures(1, &id_);
}

bool DdsTexture::Load(const std::string& path, const std::string& where, int line, std::string& why) {
    path_ = path, where_ = where, line_ = line;
    return LoadDdsFile(path, image_, why);
}

bool DdsTexture::ContextHasS3tc() {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const char* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (name != nullptr && (std::strstr(name, "texture_compression_s3tc") || std::strstr(name, "compressed_texture_s3tc"))) return true;
    }
    return false;
}

GLuint DdsTexture::Id() const {
    if (id_ != 0) return id_;
    if (image_.levels.empty()) return checker_.Empty() ? 0 : checker_.Id();
    Upload();
    image_ = DdsImage{};  // the file's bytes are on the GPU now
    return id_ != 0 ? id_ : checker_.Id();
}

// Each mip level of the file, as it is (DXT blocks, glCompressedTexImage2D) or as RGBA8 pixels.
void DdsTexture::Upload() const {
    auto start = std::chrono::steady_clock::now();
    bool compressed = image_.format != DdsFormat::kUncompressed && !forceDecode && ContextHasS3tc();
    GLenum format = image_.format == DdsFormat::kDxt1 ? kRgbaDxt1 : image_.format == DdsFormat::kDxt3 ? kRgbaDxt3 : kRgbaDxt5;
    std::size_t bytes = 0;
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t i = 0; i < image_.levels.size() && id_ != 0; ++i) {
        const DdsLevel& level = image_.levels[i];
        if (compressed) {
            glCompressedTexImage2D(GL_TEXTURE_2D, GLint(i), format, level.width, level.height, 0, GLsizei(level.size),
                                   image_.bytes.data() + level.offset);
            bytes += level.size;
            continue;
        }
        std::vector<unsigned char> rgba = DecodeDdsLevel(image_, i);
        if (rgba.empty()) {  // the web build without WEBGL_compressed_texture_s3tc: nothing can read DXT
            Warn(where_, line_, "bitmap \"" + path_ + "\" is " + DdsFormatName(image_) + ", which this browser's WebGL cannot read; showing a checker instead");
            glDeleteTextures(1, &id_);
            id_ = 0;
            checker_.MakeChecker();
            return;
        }
        glTexImage2D(GL_TEXTURE_2D, GLint(i), GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        bytes += rgba.size();
    }
    // The levels the file has, no more (both ways the same, so both draw the same picture).
    GLint last = GLint(image_.levels.size()) - 1;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, last);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, last > 0 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    glFinish();  // the time below is the upload's, not the driver's queue
    stats.textures += 1, stats.compressed += compressed ? 1 : 0, stats.bytes += bytes;
    stats.milliseconds += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace ase
