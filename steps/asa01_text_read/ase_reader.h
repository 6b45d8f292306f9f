// ase_reader.h - asa01 (section 1.1): read an ASE file line by line.
//
// An ASE file is text: one keyword and its values a line, blocks opened by a line
// ending in '{' and closed by a line "}". The lesson reads it a line at a time and
// trims each line (spaces, tabs, CR and LF at both ends), so that the parser only
// ever sees "*KEY values". Where the original read into a fixed char buffer with
// fgets, this reader holds lines in std::string: a line of any length is read whole.
// Like fgets, it reads the file a buffer at a time (common/text_file.h): never all of it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "common/text_file.h"

namespace ase {

// The line without spaces, tabs, CR and LF at either end.
std::string_view Trim(std::string_view line);

class LineReader {
public:
    // Opens the file (common/text_file.h: byte-order marks and UTF-16 are handled
    // there). Throws InputError when it cannot be read, or its first line is not
    // *3DSMAX_ASCIIEXPORT.
    explicit LineReader(std::string path);

    // The next line, trimmed; false at the end of the file. Keeps count of the
    // blocks: a "}" with no open block, or the end of the file inside a block, is an error.
    bool ReadLine(std::string& line);

    int Line() const { return line_; }            // number of the line last read, from 1
    const std::string& Path() const { return path_; }
    int Depth() const { return int(openBlocks_.size()); }  // blocks open after the last line

    // Throws InputError for the line last read: "PATH:LINE: error: WHAT".
    [[noreturn]] void Fail(const std::string& what) const;

private:
    std::string path_;
    TextFile file_;
    int line_ = 0;
    std::vector<int> openBlocks_;  // line numbers of the '{' not yet closed
};

}  // namespace ase
