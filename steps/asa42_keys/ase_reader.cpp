#include "ase_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "common/error.h"

namespace ase {
namespace {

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

LineReader::LineReader(std::string path) : path_(std::move(path)), file_(path_) {
    // The first line names the format; anything else is not an ASE export.
    std::string first;
    ReadLine(first);
    if (!StartsWithNoCase(first, "*3DSMAX_ASCIIEXPORT")) Fail("not an ASE file: the first line is not *3DSMAX_ASCIIEXPORT");
    Rewind();
}

bool LineReader::ReadLine(std::string& line) {
    if (closing_ > 0) {  // asa41: a "}" the exporter left out
        --closing_;
        openBlocks_.pop_back();
        groupBlocks_.pop_back();
        line = "}";
        return true;
    }
    if (holding_) {
        holding_ = false;
        line = std::move(held_);
    } else {
        std::string_view raw;
        if (!file_.GetLine(raw)) {
            if (!openBlocks_.empty())
                Fail("the file ends inside the block opened at line " + std::to_string(openBlocks_.back()) +
                     " (truncated?)");
            return false;
        }
        line.assign(Trim(raw));
        ++line_;
        CloseLeftOpen(line);
        if (closing_ > 0) return ReadLine(line);
    }

    if (line == "}") {
        if (openBlocks_.empty()) Fail("'}' closes no open block");
        openBlocks_.pop_back();
        groupBlocks_.pop_back();
    } else if (!line.empty() && line.back() == '{') {
        openBlocks_.push_back(line_);
        groupBlocks_.push_back(KeyIs(line, "*GROUP"));
    }
    return true;
}

// asa41 (section 4.1): Blender 2.5x's script leaves a *MATERIAL open, so its *GEOMOBJECT stands
// inside the *MATERIAL_LIST. An object opens only at the top or in a *GROUP, a *SCENE or
// *MATERIAL_LIST only at the top: such a line inside another block closes the blocks left open.
void LineReader::CloseLeftOpen(const std::string& line) {
    if (openBlocks_.empty() || line.empty() || line.back() != '{') return;
    bool object = KeyIs(line, "*GEOMOBJECT") || KeyIs(line, "*HELPEROBJECT") || KeyIs(line, "*CAMERAOBJECT") ||
                  KeyIs(line, "*LIGHTOBJECT") || KeyIs(line, "*SHAPEOBJECT") || KeyIs(line, "*GROUP");
    if (!object && !KeyIs(line, "*SCENE") && !KeyIs(line, "*MATERIAL_LIST")) return;
    size_t keep = openBlocks_.size();
    while (keep > 0 && !(object && groupBlocks_[keep - 1])) --keep;
    if (keep == openBlocks_.size()) return;
    bool several = openBlocks_.size() - keep > 1;
    std::string lines;
    for (size_t i = keep; i < openBlocks_.size(); ++i) lines += (i > keep ? ", " : "") + std::to_string(openBlocks_[i]);
    if (line_ > warnedTo_)  // once: the parser reads the file twice (asa11)
        Warn(path_, line_, std::string(KeyOf(line)) + " stands inside the block" + (several ? "s opened at lines " : " opened at line ") +
                               lines + "; closing " + (several ? "them" : "it") + " here (left open by the exporter?)");
    warnedTo_ = std::max(warnedTo_, line_);
    closing_ = int(openBlocks_.size() - keep);
    holding_ = true;
    held_ = line;
}

// asa11: back to the first line, for the second pass over the file.
void LineReader::Rewind() {
    file_.SeekStart();
    line_ = 0;
    openBlocks_.clear();
    groupBlocks_.clear();
    closing_ = 0;
    holding_ = false;
}

void LineReader::Fail(const std::string& what) const { throw InputError(path_, line_, what); }

// --- asa02 (section 1.2): keys and values ---------------------------------------------

namespace {
bool IsBlank(char c) { return c == ' ' || c == '\t'; }
bool IsSeparator(char c) { return IsBlank(c) || c == ':'; }
// Keys are ASCII: fold a-z to A-Z, as _strnicmp does in the C locale (std::toupper asks the
// locale for every byte, a call the parser made for every character of every key it tested).
char UpperAscii(char c) { return c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c; }

std::string Shorten(std::string_view text) {
    return text.size() <= 40 ? std::string(text) : std::string(text.substr(0, 40)) + "...";
}
}  // namespace

std::string_view KeyOf(std::string_view line) {
    size_t end = 0;
    while (end < line.size() && !IsBlank(line[end])) ++end;
    return line.substr(0, end);
}

bool KeyIs(std::string_view line, std::string_view key) {
    std::string_view first = KeyOf(line);
    if (first.size() != key.size()) return false;
    for (size_t i = 0; i < key.size(); ++i)
        if (UpperAscii(first[i]) != UpperAscii(key[i])) return false;
    return true;
}

ValueScanner::ValueScanner(const LineReader& reader, std::string_view line)
    : reader_(reader), key_(KeyOf(line)), rest_(line.substr(KeyOf(line).size())) {}

void ValueScanner::Fail(const std::string& what) const { reader_.Fail(std::string(key_) + ": " + what); }

bool ValueScanner::AtEnd() {
    while (!rest_.empty() && IsSeparator(rest_.front())) rest_.remove_prefix(1);
    return rest_.empty();
}

std::string_view ValueScanner::NextToken(const char* what) {
    if (AtEnd()) Fail(std::string("missing ") + what);
    size_t end = 0;
    while (end < rest_.size() && !IsSeparator(rest_[end])) ++end;
    std::string_view token = rest_.substr(0, end);
    rest_.remove_prefix(end);
    return token;
}

// Some exporters write "+2.0000"; std::from_chars reads no '+', so drop it.
std::string_view WithoutPlus(std::string_view token) {
    if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
    return token;
}

int ValueScanner::Int(const char* what) {
    std::string_view token = NextToken(what);
    int value = 0;
    std::string_view digits = WithoutPlus(token);
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) Fail(std::string(what) + " '" + Shorten(token) + "' is out of range");
    if (ec != std::errc() || end != digits.data() + digits.size())
        Fail(std::string("expected a whole number for ") + what + ", found '" + Shorten(token) + "'");
    return value;
}

float ValueScanner::Float(const char* what) {
    std::string_view token = NextToken(what);
    float value = 0;
    std::string_view digits = WithoutPlus(token);
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) Fail(std::string(what) + " '" + Shorten(token) + "' is out of range");
    if (ec != std::errc() || end != digits.data() + digits.size())
        Fail(std::string("expected a number for ") + what + ", found '" + Shorten(token) + "'");
    if (!std::isfinite(value)) Fail(std::string(what) + " is not a finite number ('" + Shorten(token) + "')");
    return value;
}

std::string ValueScanner::Quoted(const char* what) {
    while (!rest_.empty() && IsBlank(rest_.front())) rest_.remove_prefix(1);
    if (rest_.empty() || rest_.front() != '"') Fail(std::string("expected a quoted ") + what);
    size_t close = rest_.find('"', 1);
    if (close == std::string_view::npos) Fail(std::string("the quoted ") + what + " has no closing quote");
    std::string text(rest_.substr(1, close - 1));
    rest_.remove_prefix(close + 1);
    return text;
}

void ValueScanner::Expect(std::string_view label) {
    std::string_view token = NextToken(std::string(label).c_str());
    if (!KeyIs(token, label)) Fail("expected '" + std::string(label) + "', found '" + Shorten(token) + "'");
}

}  // namespace ase
