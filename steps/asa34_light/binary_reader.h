// binary_reader.h - asa31 (section 3.1): the binary reader's parts, internal to the step:
// binary_reader.cpp checks the header and the section table, binary_decode.cpp turns the
// checked sections into an AseFile. The rest of the program calls LoadBinaryFile().
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "binary_format.h"
#include "common/error.h"

namespace ase::binary {

// The file's bytes and, once checked, where each section is.
class Reader {
public:
    // `bytes`: the whole file (mapped into memory by LoadBinaryFile), `size` bytes of it.
    Reader(std::string path, const unsigned char* bytes, std::uint64_t size) : path_(std::move(path)), bytes_(bytes), size_(size) {}

    // "PATH: error: WHAT (offset N)": line -1 tells FormatError that a binary file has no lines.
    [[noreturn]] void Fail(std::uint64_t offset, const std::string& what) const {
        throw InputError(path_, -1, what + " (offset " + std::to_string(offset) + ")");
    }

    // binary_reader.cpp: nothing is allocated from the file's counts before these pass.
    void CheckHeader();
    void CheckTable();
    void CheckChecksum() const;
    // binary_decode.cpp: every reference and float checked, the arrays copied.
    AseFile Decode();

private:
    struct TableEntry {
        std::uint64_t offset = 0, count = 0;
    };
    std::uint32_t U32(std::uint64_t at) const { return Get<std::uint32_t>(at); }
    std::uint64_t U64(std::uint64_t at) const { return Get<std::uint64_t>(at); }
    template <class T>
    T Get(std::uint64_t at) const {  // only at offsets the checks have proved inside the file
        T value;
        std::memcpy(&value, &bytes_[at], sizeof(T));
        return value;
    }
    // Element `i` of a section, as its record type, and the file offset of one of its fields.
    template <class T>
    T Element(Section id, std::uint64_t i) const { return Get<T>(OffsetOf(id, i)); }
    std::uint64_t OffsetOf(Section id, std::uint64_t i, std::size_t field = 0) const {
        return table_[id].offset + i * kElementSize[id] + field;
    }
    // One copy into the vector: the section's bytes are the elements (4-byte fields at an
    // offset that is a multiple of 16 from the mapping's start, so they are aligned).
    template <class T>
    void CopyRange(Section id, Range range, std::vector<T>& out) const {
        const T* first = reinterpret_cast<const T*>(bytes_ + OffsetOf(id, range.first));
        out.assign(first, first + range.count);
    }

    void CheckTableEntry(std::uint32_t id, std::uint64_t& previousEnd);
    std::string String(StringRef ref, std::uint64_t fieldOffset) const;
    void CheckRange(Range range, Section into, std::uint64_t fieldOffset, const std::string& what) const;
    void CheckFloats(const float* values, std::size_t count, std::uint64_t offset, const std::string& what) const;
    void DecodeScene(AseFile& file) const;
    void DecodeMaterials(AseFile& file) const;
    void DecodeNode(std::uint64_t i, AseNode& node) const;
    void DecodeKeys(const NodeRecord& record, const std::string& what, AseTrack& track) const;
    void DecodeMesh(std::uint64_t i, const AseFile& file, AseMesh& mesh) const;
    void CheckCorners(const std::vector<AseFace>& faces, Section id, Range range, std::size_t limit,
                      const std::string& what) const;

    std::string path_;
    const unsigned char* bytes_;
    std::uint64_t size_;
    TableEntry table_[kSectionCount];
};

}  // namespace ase::binary
