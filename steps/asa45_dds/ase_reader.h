// ase_reader.h - asa01 and asa02 (sections 1.1 and 1.2): read an ASE file line by line, then take each
// line apart into its key and values.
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

// asa02 (section 1.2): key comparison. True when the line's first word is `key`, compared
// without regard to case (as the lesson's _strnicmp did), and the key is whole:
// "*MESH_VERTEX" does not match "*MESH_VERTEX_LIST".
bool KeyIs(std::string_view line, std::string_view key);

// The first word of a line ("*MESH_VERTEX"), or "" for an empty line.
std::string_view KeyOf(std::string_view line);

class LineReader;

// asa02 (section 1.2): the values after the key, read left to right. Numbers are separated
// by blanks or ':' (face lines read "0:  A: 2 B: 0 C: 3"); a quoted string is read
// whole, spaces and all ("Bip01 L Thigh", "C:\maps\box.bmp"). A missing or
// malformed value is an error at this line that names the key and the value.
class ValueScanner {
public:
    ValueScanner(const LineReader& reader, std::string_view line);  // starts after the key

    int Int(const char* what);
    float Float(const char* what);
    std::string Quoted(const char* what);  // the text between the quotes
    void Expect(std::string_view label);   // a fixed word, e.g. "A" before a face's first index
    bool AtEnd();                          // nothing but blanks left

private:
    std::string_view NextToken(const char* what);
    [[noreturn]] void Fail(const std::string& what) const;
    const LineReader& reader_;
    std::string_view key_;
    std::string_view rest_;
};

class LineReader {
public:
    // Opens the file (common/text_file.h: byte-order marks and UTF-16 are handled
    // there). Throws InputError when it cannot be read, or its first line is not
    // *3DSMAX_ASCIIEXPORT.
    explicit LineReader(std::string path);

    // The next line, trimmed; false at the end of the file. Keeps count of the
    // blocks: a "}" with no open block, or the end of the file inside a block, is an error.
    // asa41: a block that only stands at the top (*GEOMOBJECT, *SCENE, ...) opened inside
    // another block closes the blocks left open, with a warning: it is read as a "}" for each
    // of them, then the line itself.
    bool ReadLine(std::string& line);

    int Line() const { return line_; }            // number of the line last read, from 1
    const std::string& Path() const { return path_; }
    int Depth() const { return int(openBlocks_.size()); }  // blocks open after the last line
    void Rewind();                                 // asa11: back to the first line

    // Throws InputError for the line last read: "PATH:LINE: error: WHAT".
    [[noreturn]] void Fail(const std::string& what) const;

private:
    std::string path_;
    TextFile file_;
    int line_ = 0;
    std::vector<int> openBlocks_;  // line numbers of the '{' not yet closed
    // asa41 (section 4.1): the blocks an exporter left open, closed before the line held back.
    void CloseLeftOpen(const std::string& line);
    std::vector<bool> groupBlocks_;  // for each open block: is it a *GROUP (objects stand in it)?
    int closing_ = 0;                // "}" still to give before held_
    bool holding_ = false;
    int warnedTo_ = 0;               // the warnings of the first pass are not given again
    std::string held_;
};

}  // namespace ase
