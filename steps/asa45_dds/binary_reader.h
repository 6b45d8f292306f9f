// binary_reader.h - asa38 (section 3.8): the reader's parts, inside the step: binary_reader.cpp checks
// the header and the table, binary_decode.cpp the sections; the program calls LoadBinaryFile().
#pragma once

#include <cstring>
#include <sstream>
#include <vector>

#include "binary_format.h"
#include "common/error.h"

namespace ase::binary {

// The file's bytes and, once checked, where each section is.
class Reader {
public:
    // `bytes`: the whole file (mapped into memory by LoadBinaryFile), `size` bytes of it.
    Reader(std::string path, const unsigned char* bytes, std::uint64_t size) : path_(std::move(path)), bytes_(bytes), size_(size) {}

    // "PATH: error: WHAT (offset N)", WHAT the parts in a row (line -1: a binary file has no lines).
    template <class... Parts>
    [[noreturn]] void Fail(std::uint64_t offset, const Parts&... parts) const {
        std::ostringstream what;
        (what << ... << parts) << std::dec << " (offset " << offset << ")";
        throw InputError(path_, -1, what.str());
    }

    void CheckHeader();  // binary_reader.cpp: nothing is allocated from a count before these pass
    void CheckTable();
    void CheckChecksum() const;
    AseFile Decode();  // binary_decode.cpp: every reference and float checked, the arrays copied

private:
    std::uint32_t U32(std::uint64_t at) const { return Get<std::uint32_t>(at); }
    std::uint64_t U64(std::uint64_t at) const { return Get<std::uint64_t>(at); }
    template <class T>  // only at offsets the checks have proved inside the file
    T Get(std::uint64_t at) const { T value; std::memcpy(&value, &bytes_[at], sizeof(T)); return value; }
    // Element `i` of a section, as its record type, and the file offset of one of its fields.
    template <class T>
    T Element(Section id, std::uint64_t i) const { return Get<T>(OffsetOf(id, i)); }
    std::uint64_t OffsetOf(std::uint32_t id, std::uint64_t i, std::size_t field = 0) const { return table_[id].offset + i * kSections[id].elementSize + field; }
    // Elements `range` of section `id` into `out`, one copy, once the range is checked inside
    // the section (their 4-byte fields are aligned in the mapping).
    template <class T>
    void Copy(std::uint32_t id, Range range, std::uint64_t fieldOffset, const std::string& what, std::vector<T>& out) const {
        if (std::uint64_t(range.first) + range.count > table_[id].count)
            Fail(fieldOffset, what, " ", range.first, " to ", std::uint64_t(range.first) + range.count, " are outside section ",
                 kSections[id].name, " (", table_[id].count, " elements)");
        const T* first = reinterpret_cast<const T*>(bytes_ + OffsetOf(id, range.first));
        out.assign(first, first + range.count);
    }

    std::string String(StringRef ref, std::uint64_t fieldOffset) const;
    void CheckFloats(const float* values, std::size_t count, std::uint64_t offset, const std::string& what) const;
    void CheckOwnNode(std::int32_t node, std::int32_t previous, const AseFile& file, const char* kind, std::uint64_t at, const std::string& what) const;
    void DecodeScene(AseFile& file) const;
    void DecodeMaterials(AseFile& file) const;
    void DecodeNode(std::uint64_t i, AseNode& node) const;
    template <class Key>
    void DecodeKeys(std::uint32_t id, Range range, std::uint64_t fieldOffset, const std::string& what, std::vector<Key>& out) const;
    void DecodeMesh(std::uint64_t i, const AseFile& file, AseMesh& mesh) const;
    template <class T>
    void DecodeArray(std::uint32_t id, const MeshRecord& record, std::uint64_t mesh, const std::string& what, std::vector<T>& out) const;
    void DecodeLight(std::uint64_t i, const AseFile& file, AseLight& light) const;

    std::string path_;
    const unsigned char* bytes_;
    std::uint64_t size_;
    struct { std::uint64_t offset = 0, count = 0; } table_[kSectionCount];  // once checked
};

}  // namespace ase::binary
