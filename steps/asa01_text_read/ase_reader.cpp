#include "ase_reader.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/error.h"

namespace ase {
namespace {

// UTF-16 (from Unicode Max exports) to 8-bit text: ASCII stays as it is, anything
// else becomes UTF-8, so keywords and numbers read the same as in an ASCII file.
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

bool StartsWithNoCase(std::string_view text, std::string_view prefix) {
    if (text.size() < prefix.size()) return false;
    for (size_t i = 0; i < prefix.size(); ++i)
        if (std::toupper((unsigned char)text[i]) != std::toupper((unsigned char)prefix[i])) return false;
    return true;
}

}  // namespace

std::string_view Trim(std::string_view line) {
    const char* blanks = " \t\r\n";
    size_t first = line.find_first_not_of(blanks);
    if (first == std::string_view::npos) return {};
    size_t last = line.find_last_not_of(blanks);
    return line.substr(first, last - first + 1);
}

LineReader::LineReader(std::string path) : path_(std::move(path)) {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec)) Fail("is a directory, not an ASE file");
    std::ifstream file(path_, std::ios::binary);
    if (!file) Fail("cannot open file (" + std::string(std::strerror(errno)) + ")");
    text_.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    if (file.bad()) Fail("cannot read file");

    // Byte-order marks: UTF-8 is skipped, UTF-16 is converted.
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) next_ = 3;
    else if (text_.compare(0, 2, "\xFF\xFE") == 0) text_ = FromUtf16(text_, false);
    else if (text_.compare(0, 2, "\xFE\xFF") == 0) text_ = FromUtf16(text_, true);

    if (Trim(std::string_view(text_).substr(next_)).empty()) Fail("file is empty");
    if (text_.find('\0') != std::string::npos) Fail("not a text file (it holds NUL bytes)");

    // The first line names the format; anything else is not an ASE export.
    size_t start = next_;
    std::string first;
    ReadLine(first);
    if (!StartsWithNoCase(first, "*3DSMAX_ASCIIEXPORT")) Fail("not an ASE file: the first line is not *3DSMAX_ASCIIEXPORT");
    next_ = start;
    line_ = 0;
}

bool LineReader::ReadLine(std::string& line) {
    if (next_ >= text_.size()) {
        if (!openBlocks_.empty())
            Fail("the file ends inside the block opened at line " + std::to_string(openBlocks_.back()) +
                 " (truncated?)");
        return false;
    }
    size_t end = text_.find('\n', next_);
    if (end == std::string::npos) end = text_.size();
    line.assign(Trim(std::string_view(text_).substr(next_, end - next_)));
    next_ = end + 1;
    ++line_;

    if (line == "}") {
        if (openBlocks_.empty()) Fail("'}' closes no open block");
        openBlocks_.pop_back();
    } else if (!line.empty() && line.back() == '{') {
        openBlocks_.push_back(line_);
    }
    return true;
}

void LineReader::Rewind() {
    next_ = text_.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    line_ = 0;
    openBlocks_.clear();
}

void LineReader::Fail(const std::string& what) const { throw InputError(path_, line_, what); }

}  // namespace ase
