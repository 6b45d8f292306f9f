// bitmap_names.cpp - asa45: the other forms of a missing *BITMAP's name.
#include "bitmap_names.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;

namespace ase {

namespace {
std::string Upper(std::string text) {
    for (char& c : text) c = char(std::toupper((unsigned char)c));
    return text;
}
}  // namespace

std::string ExpandShortName(const std::string& dir, const std::string& shortName) {
    std::string name = Upper(shortName);
    std::size_t tilde = name.find('~'), dot = name.rfind('.');
    if (dot == std::string::npos) dot = name.size();
    if (tilde == std::string::npos || tilde == 0 || tilde > 6 || dot <= tilde + 1 || dot - tilde > 7) return "";
    std::string digits = name.substr(tilde + 1, dot - tilde - 1);
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit((unsigned char)c) != 0; })) return "";
    int wanted = std::stoi(digits);  // at most 6 digits: no overflow
    std::string prefix = name.substr(0, tilde), extension = name.substr(dot);
    std::vector<std::string> matches;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        std::string entry = it->path().filename().string(), squeezed = Upper(it->path().stem().string());
        squeezed.erase(std::remove(squeezed.begin(), squeezed.end(), ' '), squeezed.end());
        if (squeezed.rfind(prefix, 0) == 0 && Upper(it->path().extension().string()) == extension) matches.push_back(entry);
    }
    std::sort(matches.begin(), matches.end());
    if (wanted < 1 || std::size_t(wanted) > matches.size()) return "";
    return (fs::path(dir) / matches[std::size_t(wanted - 1)]).string();
}

BitmapSearch FindBitmapAnyForm(const std::string& aseFile, const std::string& bitmapPath, std::string& used) {
    used.clear();
    BitmapSearch search = FindBitmap(aseFile, bitmapPath);
    std::string name = bitmapPath.substr(bitmapPath.find_last_of("/\\") == std::string::npos ? 0 : bitmapPath.find_last_of("/\\") + 1);
    if (!search.found.empty() || name.empty()) return search;
    fs::path dir = fs::path(aseFile).parent_path();
    std::string expanded = ExpandShortName(dir.empty() ? "." : dir.string(), name);
    if (!expanded.empty()) {
        used = "the DOS short name expanded";
        return {expanded, search.searched};
    }
    std::string stem = fs::path(name).stem().string(), extension = Upper(fs::path(name).extension().string());
    for (const char* other : {".dds", ".tga", ".png", ".jpg"}) {
        if (Upper(other) == extension || stem.empty()) continue;
        BitmapSearch again = FindBitmap(aseFile, stem + other);
        if (!again.found.empty()) {
            used = std::string("the same name as ") + other;
            return again;
        }
    }
    search.searched += ", and the name with .dds, .tga, .png, .jpg";
    return search;
}

}  // namespace ase
