// dds_texture.cpp - asa45: a DDS file's mip levels uploaded, compressed or decoded; a *BITMAP's other names.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include "common/error.h"
#include "dds.h"

namespace ase {
bool DdsTexture::forceDecode = false;
DdsTexture::~DdsTexture() { if (id_) glDeleteTextures(1, &id_); }  // (--load-only has no GL)
bool DdsTexture::Load(const std::string& path, const std::string& where, int line, std::string& why) {
    path_ = path, where_ = where, line_ = line;
    return LoadDdsFile(path, image_, why);
}
static bool ContextHasS3tc() {  // GL_EXT_texture_compression_s3tc, or WebGL's WEBGL_compressed_texture_s3tc
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const char* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (name && (std::strstr(name, "texture_compression_s3tc") || std::strstr(name, "compressed_texture_s3tc"))) return true;
    }
    return false;
}
GLuint DdsTexture::Id() const {
    if (id_ == 0 && !image_.levels.empty()) Upload();
    image_ = DdsImage{};  // the file's bytes are on the GPU now
    return id_ != 0 ? id_ : checker_.Empty() ? 0 : checker_.Id();
}
// Each mip level of the file, as it is (DXT blocks) or decoded to RGBA8; only the levels it has.
void DdsTexture::Upload() const {
    constexpr GLenum kS3tc[] = {0x83F1, 0x83F2, 0x83F3};  // GL_COMPRESSED_RGBA_S3TC_DXT1/3/5_EXT (glad's core header has none)
    bool compressed = image_.format != DdsFormat::kUncompressed && !forceDecode && ContextHasS3tc();
    std::size_t bytes = 0;
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t i = 0; i < image_.levels.size(); ++i) {
        const DdsLevel& l = image_.levels[i];
        std::vector<unsigned char> rgba = compressed ? std::vector<unsigned char>() : DecodeDdsLevel(image_, i);
        if (compressed) {
            glCompressedTexImage2D(GL_TEXTURE_2D, GLint(i), kS3tc[int(image_.format)], l.width, l.height, 0, GLsizei(l.size), image_.bytes.data() + l.offset);
        } else if (!rgba.empty()) {
            glTexImage2D(GL_TEXTURE_2D, GLint(i), GL_RGBA8, l.width, l.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        } else {  // the web build, in a browser without WEBGL_compressed_texture_s3tc: nothing reads DXT
            Warn(where_, line_, "bitmap \"" + path_ + "\" is " + image_.name + ", which this WebGL cannot read; showing a checker instead");
            glDeleteTextures(1, &id_);
            id_ = 0;
            return checker_.MakeChecker();
        }
        bytes += compressed ? l.size : rgba.size();
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(image_.levels.size()) - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, image_.levels.size() > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    std::printf("texture %s: %s %dx%d, mip levels %zu, %zu bytes to GL %s\n", path_.c_str(), image_.name.c_str(), image_.levels[0].width,
                image_.levels[0].height, image_.levels.size(), bytes, compressed ? "as DXT blocks" : "as RGBA pixels");
}

static std::string Upper(std::string text) {
    for (char& c : text) c = char(std::toupper((unsigned char)c));
    return text;
}

// The Nth file of `dir`, in name order, that starts with the letters before "~N" and has the same extension.
static std::string ExpandShortName(const std::string& dir, const std::string& shortName) {
    std::string name = Upper(shortName), digits;
    std::size_t tilde = name.find('~'), dot = std::min(name.rfind('.'), name.size());
    if (tilde == std::string::npos || tilde == 0 || tilde > 6 || dot <= tilde + 1 || dot > tilde + 7) return "";
    digits = name.substr(tilde + 1, dot - tilde - 1);  // at most 6 digits: no overflow
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit((unsigned char)c) != 0; }) || std::stoi(digits) < 1) return "";
    std::vector<std::string> matches;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && Upper(it->path().stem().string()).rfind(name.substr(0, tilde), 0) == 0 && Upper(it->path().extension().string()) == name.substr(dot))
            matches.push_back(it->path().string());
    }
    std::sort(matches.begin(), matches.end());
    return std::size_t(std::stoi(digits)) <= matches.size() ? matches[std::size_t(std::stoi(digits)) - 1] : "";
}

BitmapSearch FindBitmapAnyForm(const std::string& aseFile, const std::string& bitmapPath, std::string& used) {
    BitmapSearch search = FindBitmap(aseFile, bitmapPath);
    std::string name = bitmapPath.substr(bitmapPath.find_last_of("/\\") + 1), dir = std::filesystem::path(aseFile).parent_path().string();
    used.clear();
    if (!search.found.empty() || name.empty()) return search;
    std::string expanded = ExpandShortName(dir.empty() ? "." : dir, name);
    if (!expanded.empty()) return used = "the DOS short name expanded", BitmapSearch{expanded, search.searched};
    std::string stem = std::filesystem::path(name).stem().string(), extension = Upper(std::filesystem::path(name).extension().string());
    for (const char* other : {".dds", ".tga", ".png", ".jpg"}) {
        BitmapSearch again = Upper(other) == extension ? BitmapSearch{} : FindBitmap(aseFile, stem + other);
        if (!again.found.empty()) return used = std::string("the same name as ") + other, again;
    }
    search.searched += ", and the name with .dds, .tga, .png, .jpg";
    return search;
}

}  // namespace ase
