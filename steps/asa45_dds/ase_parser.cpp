// ase_parser.cpp - asa03 (section 1.3): the parser's frame: the file's top-level blocks, read
// one after the other, and the helpers every block reader uses.
#include "ase_parser.h"

#include <cstdint>
#include <filesystem>

#include "common/error.h"

namespace ase {

// Reads the next line of the block whose '{' made the reader's depth `depth`;
// false once the block's closing "}" has been read.
bool NextInBlock(LineReader& reader, int depth, std::string& line) {
    return reader.ReadLine(line) && reader.Depth() >= depth;
}

// The line just read opened a block nobody here reads: skip to its "}".
void SkipBlockIfOpened(LineReader& reader, const std::string& line) {
    if (line.empty() || line.back() != '{') return;
    int depth = reader.Depth();
    std::string inner;
    while (NextInBlock(reader, depth, inner)) {
    }
}

// A key that names a block must open it ('{' at the end of its line): its reader
// would otherwise take the closing "}" of the enclosing block, and the lines after
// it, for its own.
bool OpensBlock(LineReader& reader, const std::string& line, const char* key) {
    if (!KeyIs(line, key)) return false;
    if (line.back() != '{') reader.Fail(std::string(key) + " does not open a block (no '{' at the end of its line)");
    return true;
}

// A count read from the file sizes an array: refuse one the file cannot hold
// (every entry needs a line of at least a few bytes), so a broken count cannot
// make us allocate gigabytes.
int ReadCount(LineReader& reader, const std::string& line, const char* what, std::uintmax_t fileSize) {
    ValueScanner values(reader, line);
    int count = values.Int(what);
    if (count < 0) reader.Fail(std::string(KeyOf(line)) + " " + std::to_string(count) + " is negative");
    if (std::uintmax_t(count) > fileSize / 8)
        reader.Fail(std::string(KeyOf(line)) + " " + std::to_string(count) + " is more than a file of " +
                    std::to_string(fileSize) + " bytes can hold");
    return count;
}

AseParser::AseParser(const std::string& path) : reader_(path) {
    std::error_code ec;
    fileSize_ = std::filesystem::file_size(path, ec);
}

AseFile AseParser::Parse() {
    // asa11 (section 1.6): the file does not say how many *GEOMOBJECTs it holds.
    // Count them in a first pass over the top-level blocks (a line that opens
    // one: a "*GEOMOBJECT" line inside another block is not one)...
    int count = 0;
    std::string line;
    while (reader_.ReadLine(line))
        if (reader_.Depth() == 1 && KeyIs(line, "*GEOMOBJECT") && line.back() == '{') ++count;
    if (count == 0) reader_.Fail("the file has no *GEOMOBJECT");

    // ...then rewind, allocate them all, and parse each in a second pass.
    reader_.Rewind();
    AseFile file;
    file.geometries.resize(size_t(count));
    size_t next = 0;
    std::vector<int> materialRefLines(size_t(count), 0);
    while (reader_.ReadLine(line)) {
        if (reader_.Depth() == 1 && KeyIs(line, "*GEOMOBJECT")) {
            int node = NewNode(file, "GEOMOBJECT");
            file.geometries[next].node = node;
            materialRefLines[next] = ReadGeomObject(file, file.geometries[next]);
            ++next;
        } else if (reader_.Depth() == 1 && IsOtherNode(line)) {
            ReadOtherNode(file, std::string(KeyOf(line).substr(1)));
        } else if (reader_.Depth() == 1 && KeyIs(line, "*SCENE")) {
            ReadScene(file.scene);
        } else if (reader_.Depth() == 1 && KeyIs(line, "*MATERIAL_LIST")) {
            ReadMaterialList(file.materials);
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    // asa13 (section 1.7): a *MATERIAL_REF must name a material of the list.
    for (size_t i = 0; i < file.geometries.size(); ++i) {
        int ref = file.geometries[i].materialRef;
        if (ref >= int(file.materials.size()))
            throw InputError(reader_.Path(), materialRefLines[i],
                             "*MATERIAL_REF " + std::to_string(ref) + " is beyond the " +
                                 std::to_string(file.materials.size()) + " materials of *MATERIAL_LIST");
    }
    ResolveParents(file);
    ToLocalSpace(file);
    return file;
}

AseFile LoadAseFile(const std::string& path) { return AseParser(path).Parse(); }

}  // namespace ase
