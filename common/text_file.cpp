#include "common/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.h"

namespace ase {
namespace {

// UTF-16 to 8-bit text: ASCII stays as it is, anything else becomes UTF-8.
std::string FromUtf16(const std::string& bytes, bool bigEndian) {
    std::string out;
    out.reserve(bytes.size() / 2);
    auto unit = [&](size_t i) {
        unsigned char hi = bytes[i + (bigEndian ? 0 : 1)], lo = bytes[i + (bigEndian ? 1 : 0)];
        return unsigned(hi) << 8 | lo;
    };
    for (size_t i = 2; i + 1 < bytes.size(); i += 2) {
        unsigned code = unit(i);
        if (code >= 0xD800 && code < 0xDC00 && i + 3 < bytes.size()) {  // surrogate pair
            unsigned low = unit(i + 2);
            if (low >= 0xDC00 && low < 0xE000) {
                code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
                i += 2;
            }
        }
        if (code < 0x80) {
            out += char(code);
        } else if (code < 0x800) {
            out += char(0xC0 | code >> 6);
            out += char(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
            out += char(0xE0 | code >> 12);
            out += char(0x80 | (code >> 6 & 0x3F));
            out += char(0x80 | (code & 0x3F));
        } else {
            out += char(0xF0 | code >> 18);
            out += char(0x80 | (code >> 12 & 0x3F));
            out += char(0x80 | (code >> 6 & 0x3F));
            out += char(0x80 | (code & 0x3F));
        }
    }
    return out;
}

bool OnlyBlanks(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

}  // namespace

std::string ReadTextFile(const std::string& path) {
    auto fail = [&](const std::string& what) { throw InputError(path, 0, what); };
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail("is a directory, not an ASE file");
    std::ifstream file(path, std::ios::binary);
    if (!file) fail("cannot open file (" + std::string(std::strerror(errno)) + ")");
    std::string text(std::istreambuf_iterator<char>(file), {});
    if (file.bad()) fail("cannot read file");

    // Byte-order marks: UTF-8 is dropped, UTF-16 is converted.
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    else if (text.compare(0, 2, "\xFF\xFE") == 0) text = FromUtf16(text, false);
    else if (text.compare(0, 2, "\xFE\xFF") == 0) text = FromUtf16(text, true);

    if (OnlyBlanks(text)) fail("file is empty");
    if (text.find('\0') != std::string::npos) fail("not a text file (it holds NUL bytes)");
    return text;
}

}  // namespace ase
