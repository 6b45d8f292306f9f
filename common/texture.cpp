#include "common/texture.h"

#include <stb_image.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace ase {

Texture::Texture(Texture&& other) noexcept { *this = std::move(other); }

Texture& Texture::operator=(Texture&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(pending_, other.pending_);
    std::swap(width_, other.width_);
    std::swap(height_, other.height_);
    return *this;
}

Texture::~Texture() {
    if (id_) glDeleteTextures(1, &id_);
}

bool Texture::Load(const std::string& path, std::string& why) {
    constexpr int kMaxSide = 16384;
    int width = 0, height = 0, channels = 0;
    if (!stbi_info(path.c_str(), &width, &height, &channels)) {
        why = std::string("not an image stb_image can read (") + stbi_failure_reason() + ")";
        return false;
    }
    if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
        why = "the image declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels";
        return false;
    }
    unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    if (pixels == nullptr) {
        why = std::string("cannot decode the image (") + stbi_failure_reason() + ")";
        return false;
    }
    Keep(width, height, pixels);  // top row first: no flip (see the header)
    stbi_image_free(pixels);
    return true;
}

void Texture::MakeChecker() {
    constexpr int kSize = 64, kCell = 8;
    std::vector<unsigned char> rgba(kSize * kSize * 4);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            bool odd = ((x / kCell) + (y / kCell)) % 2 != 0;
            unsigned char* p = &rgba[size_t(y * kSize + x) * 4];
            p[0] = odd ? 230 : 90, p[1] = odd ? 40 : 90, p[2] = odd ? 200 : 90, p[3] = 255;
        }
    Keep(kSize, kSize, rgba.data());
}

void Texture::Keep(int width, int height, const unsigned char* rgba) {
    pending_.assign(rgba, rgba + size_t(width) * size_t(height) * 4);
    width_ = width;
    height_ = height;
}

GLuint Texture::Id() const {
    if (id_ != 0 || pending_.empty()) return id_;
    glGenTextures(1, &id_);
    glBindTexture(GL_TEXTURE_2D, id_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, pending_.data());
    pending_ = {};
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, 0);
    return id_;
}

// --- Finding a *BITMAP ---------------------------------------------------------

namespace {

std::string Lower(std::string text) {
    for (char& c : text) c = char(std::tolower((unsigned char)c));
    return text;
}

// The parts of a Windows or Unix path: "D:\a\\b/c.bmp" -> {"D:", "a", "b", "c.bmp"}.
std::vector<std::string> PathParts(const std::string& path) {
    std::vector<std::string> parts;
    std::string part;
    for (char c : path) {
        if (c == '\\' || c == '/') {
            if (!part.empty()) parts.push_back(part);
            part.clear();
        } else {
            part += c;
        }
    }
    if (!part.empty()) parts.push_back(part);
    return parts;
}

// Does a file called `entry` answer to `name` (case-insensitive; a name without
// an extension takes any image extension)?
bool NameMatches(const std::string& entry, const std::string& name) {
    std::string e = Lower(entry), n = Lower(name);
    if (e == n) return true;
    if (fs::path(n).has_extension()) return false;
    for (const char* ext : {".tga", ".bmp", ".png", ".jpg", ".jpeg", ".dds"})
        if (e == n + ext) return true;
    return false;
}

// The entry of `dir` that answers to `name`, or "". An image must be a regular file: a
// path like "..\..\dev\stdin" would otherwise find a device or a pipe, and wait on it.
std::string FindIn(const fs::path& dir, const std::string& name, bool wantDirectory) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (wantDirectory ? !it->is_directory(ec) : !it->is_regular_file(ec)) continue;
        std::string entry = it->path().filename().string();
        if (wantDirectory ? Lower(entry) == Lower(name) : NameMatches(entry, name)) return it->path().string();
    }
    return "";
}

// `name` in `dir` or below it, breadth first, looking at no more than a few thousand folders.
std::string FindBelow(const fs::path& dir, const std::string& name) {
    std::vector<fs::path> queue{dir};
    for (size_t i = 0; i < queue.size() && i < 4000; ++i) {
        std::string hit = FindIn(queue[i], name, false);
        if (!hit.empty()) return hit;
        std::error_code ec;
        std::vector<fs::path> children;
        for (fs::directory_iterator it(queue[i], ec), end; !ec && it != end; it.increment(ec))
            if (it->is_directory(ec) && !it->is_symlink(ec)) children.push_back(it->path());
        std::sort(children.begin(), children.end());  // the same answer on every machine
        queue.insert(queue.end(), children.begin(), children.end());
    }
    return "";
}

// The relative path `parts` (folders then file) below `base`, each part case-insensitively.
std::string FindPath(fs::path base, const std::vector<std::string>& parts) {
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
        std::string next = FindIn(base, parts[i], true);
        if (next.empty()) return "";
        base = next;
    }
    return FindIn(base, parts.back(), false);
}

}  // namespace

BitmapSearch FindBitmap(const std::string& aseFile, const std::string& bitmapPath) {
    BitmapSearch result;
    std::vector<std::string> parts = PathParts(bitmapPath);
    if (parts.empty()) {
        result.searched = "nowhere (the path is empty)";
        return result;
    }
    fs::path aseDir = fs::path(aseFile).parent_path();
    if (aseDir.empty()) aseDir = ".";
    const std::string& name = parts.back();
    result.searched = "'" + name + "' in " + aseDir.string() + " and its sub-folders";

    result.found = FindBelow(aseDir, name);
    if (!result.found.empty()) return result;

    // The path's tail below the folders above: "..\..\3DS\a.png" -> "3DS/a.png",
    // "//base/textures/x/y" -> "textures/x/y" below the mod's root folder, and so on.
    if (parts.size() > 1) {
        fs::path base = aseDir;
        for (int up = 0; up < 4 && base.has_parent_path() && base.parent_path() != base; ++up) {
            base = base.parent_path();
            for (size_t first = 0; first + 1 < parts.size(); ++first) {
                if (parts[first] == ".." || parts[first] == "." || parts[first].find(':') != std::string::npos) continue;
                std::vector<std::string> tail(parts.begin() + long(first), parts.end());
                result.found = FindPath(base, tail);
                if (!result.found.empty()) return result;
            }
        }
        result.searched += ", and the path's last folders below the 4 folders above it";
    }
    return result;
}

}  // namespace ase
