// binary_reader.cpp - asa38 (section 3.8): the binary file, mapped into memory; its header and
// section table checked against its real size BEFORE anything is allocated from a count (count
// times element size inside the section's bytes), then its checksum. binary_decode.cpp follows.
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "binary_reader.h"

namespace ase::binary {
namespace {

// The file mapped read-only: paged in as it is read, no buffer, no copy (straight into the vectors).
struct MappedFile {
    const unsigned char* data = nullptr;
    std::uint64_t size = 0;
    explicit MappedFile(const std::string& path) {
        int fd = ::open(path.c_str(), O_RDONLY);
        if (fd < 0) throw InputError(path, 0, "cannot open the file");
        struct stat info {};
        if (::fstat(fd, &info) == 0 && info.st_size > 0) {
            void* map = ::mmap(nullptr, std::size_t(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
            if (map != MAP_FAILED) data = static_cast<const unsigned char*>(map), size = std::uint64_t(info.st_size);
        }
        ::close(fd);
        if (info.st_size > 0 && data == nullptr) throw InputError(path, 0, "cannot read the file");
    }
    ~MappedFile() { if (data != nullptr) ::munmap(const_cast<unsigned char*>(data), std::size_t(size)); }
    MappedFile(const MappedFile&) = delete;  // one unmap
    MappedFile& operator=(const MappedFile&) = delete;
};

}  // namespace

void Reader::CheckHeader() {
    const std::uint64_t size = size_;
    for (std::size_t i = 0; i < sizeof kMagic; ++i) {
        if (i >= size) Fail(size, "truncated in the magic: the file has ", size, " bytes");
        if (bytes_[i] != static_cast<unsigned char>(kMagic[i]))
            Fail(i, "wrong magic: not an ASE binary file (its first 8 bytes should be \"ASEBIN\\x1a\\n\")");
    }
    if (size < kHeaderFixed) Fail(size, "truncated in the header: the file has ", size, " bytes, the header needs ", kHeaderFixed);
    const std::uint32_t mark = U32(12), version = U32(8);
    if (mark == 0x04030201u) Fail(12, "the byte-order mark reads 0x04030201: the file is big-endian, this reader reads little-endian");
    if (mark != kByteOrderMark) Fail(12, "the byte-order mark is 0x", std::hex, mark, ", not 0x01020304");
    if (version > kVersion) Fail(8, "format version ", version, " is newer than this reader's (", kVersion, ")");
    if (version == 0) Fail(8, "format version 0 does not exist");
    if (U32(20) != kSectionCount) Fail(20, "the header names ", U32(20), " sections, version 1 has ", kSectionCount);
    if (U32(16) != kHeaderSize) Fail(16, "the header size is ", U32(16), ", version 1's is ", kHeaderSize);
    if (size < kHeaderSize) Fail(size, "truncated in the section table: the file has ", size, " bytes, the table ends at ", kHeaderSize);
}

// Each entry: the version's id and element size, aligned after the section before, count * size inside the file (no multiply).
void Reader::CheckTable() {
    const std::uint64_t size = size_, declared = U64(24);
    const bool truncated = declared > size;  // the file is shorter than its header says: cut short
    std::uint64_t end = kHeaderSize;
    for (std::uint32_t id = 0; id < kSectionCount; ++id) {
        const std::uint64_t entry = kHeaderFixed + kTableEntry * id, elementSize = kSections[id].elementSize;
        const std::string name = std::string("section ") + kSections[id].name;
        if (U32(entry) != id) Fail(entry, "table entry ", id, " is section ", U32(entry), ", expected ", kSections[id].name);
        if (U32(entry + 4) != elementSize) Fail(entry + 4, name, " has elements of ", U32(entry + 4), " bytes, version 1's are ", elementSize);
        const std::uint64_t offset = U64(entry + 8), count = U64(entry + 16);
        if (offset % kAlignment != 0) Fail(entry + 8, name, " starts at ", offset, ", not a multiple of 16");
        if (offset < end)
            Fail(entry + 8, name, " starts at ", offset, ", inside ", id == 0 ? "the header" : "section ",
                 id == 0 ? "" : kSections[id - 1].name, ", which ends at ", end);
        if (offset > size && truncated) Fail(size, "truncated: ", name, " starts at ", offset, ", the file ends at ", size);
        if (offset > size) Fail(entry + 8, name, " starts at ", offset, ", beyond the end of the file (", size, " bytes)");
        if (count > (size - offset) / elementSize && truncated)
            Fail(size, "truncated: ", name, " needs ", count, " x ", elementSize, " bytes from offset ", offset, ", the file ends at ", size);
        if (count > (size - offset) / elementSize)
            Fail(entry + 16, name, " holds ", count, " elements of ", elementSize, " bytes from offset ", offset,
                 ": more than the file's ", size, " bytes");
        if (count > 0xffffffffu) Fail(entry + 16, name, " holds ", count, " elements, more than 2^32 - 1");
        table_[id] = {offset, count};
        end = offset + count * elementSize;
    }
    if (declared != size)
        Fail(std::min(declared, size), "the header says the file has ", declared, " bytes, it has ", size, truncated ? ": truncated" : "");
    if (end + kAlignment <= size) Fail(end, size - end, " bytes after the last section belong to no section");
    if (table_[kScene].count != 1) Fail(kHeaderFixed + kTableEntry * kScene + 16, "section SCENE must hold 1 element, not ", table_[kScene].count);
    if (table_[kMeshes].count == 0) Fail(kHeaderFixed + kTableEntry * kMeshes + 16, "section MESHES is empty: a model has a mesh, as the text has a *GEOMOBJECT");
}

void Reader::CheckChecksum() const {
    const std::uint64_t computed = Fnv1a(bytes_ + kHeaderSize, size_ - kHeaderSize);
    if (computed != U64(32)) Fail(32, "checksum mismatch: the payload's FNV-1a is 0x", std::hex, computed, ", the header says 0x", U64(32));
}

bool IsBinaryModelFile(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return false;  // the text reader says why it cannot be opened
    char first[4] = {};
    bool binary = std::fread(first, 1, 4, f) == 4 && std::memcmp(first, kMagic, 4) == 0;
    std::fclose(f);
    return binary;
}

AseFile LoadBinaryFile(const std::string& path) {
    MappedFile mapped(path);
    Reader reader(path, mapped.data, mapped.size);
    reader.CheckHeader();
    reader.CheckTable();
    reader.CheckChecksum();
    return reader.Decode();
}

}  // namespace ase::binary

namespace ase {

AseFile LoadModelFile(const std::string& path) {
    return binary::IsBinaryModelFile(path) ? binary::LoadBinaryFile(path) : LoadAseFile(path);
}

}  // namespace ase
