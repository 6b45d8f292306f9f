// common/text_file.h - a file's bytes as 8-bit text, for the line reader of asa01.
//
// Not a lesson: the original reads its files with fopen/fgets and knows only ASCII.
// Real exports also come as UTF-8 with a byte-order mark and as UTF-16 (Unicode
// builds of Max), so this reads the whole file, drops a UTF-8 mark and turns UTF-16
// into UTF-8; keywords and numbers then read the same in every encoding.
#pragma once

#include <string>

namespace ase {

// Throws InputError (line 0) when the file cannot be opened or read, is a directory,
// is empty, or is not text (it holds NUL bytes).
std::string ReadTextFile(const std::string& path);

}  // namespace ase
