// binary_reader.cpp - asa31 (section 3.1): the binary file read back into an AseFile.
//
// The file is mapped into memory (one mmap, no read loop); the header and the section table are
// checked against the file's real size BEFORE anything is allocated from a count
// (a count times its element size must fit in the bytes its section has), then the
// checksum. binary_decode.cpp then checks every reference and float and copies the
// arrays. Bad input: InputError with line -1, "PATH: error: WHAT (offset N)".
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "binary_reader.h"

namespace ase::binary {
namespace {

std::string Hex(std::uint64_t value) {
    char text[32];
    std::snprintf(text, sizeof text, "0x%llx", static_cast<unsigned long long>(value));
    return text;
}

// The file mapped into memory, read-only: the kernel pages it in as the reader
// touches it, with no buffer to clear and no copy from a read (sections then go
// straight from the mapping into the model's vectors).
class MappedFile {
public:
    explicit MappedFile(const std::string& path) {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory, not a file");
        int fd = ::open(path.c_str(), O_RDONLY);
        if (fd < 0) throw InputError(path, 0, "cannot open the file");
        struct stat info {};
        if (::fstat(fd, &info) == 0 && info.st_size > 0) {
            void* map = ::mmap(nullptr, std::size_t(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
            if (map != MAP_FAILED) data_ = static_cast<const unsigned char*>(map), size_ = std::uint64_t(info.st_size);
        }
        ::close(fd);
        if (info.st_size > 0 && data_ == nullptr) throw InputError(path, 0, "cannot read the file");
    }
    ~MappedFile() {
        if (data_ != nullptr) ::munmap(const_cast<unsigned char*>(data_), std::size_t(size_));
    }
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    const unsigned char* Data() const { return data_; }
    std::uint64_t Size() const { return size_; }

private:
    const unsigned char* data_ = nullptr;
    std::uint64_t size_ = 0;
};

}  // namespace

void Reader::CheckHeader() {
    const std::uint64_t size = size_;
    for (std::size_t i = 0; i < sizeof kMagic; ++i) {
        if (i >= size) Fail(size, "truncated in the magic: the file has " + std::to_string(size) + " bytes");
        if (bytes_[i] != static_cast<unsigned char>(kMagic[i]))
            Fail(i, "wrong magic: not an ASE binary file (its first 8 bytes should be \"ASEBIN\\x1a\\n\")");
    }
    if (size < kHeaderFixed)
        Fail(size, "truncated in the header: the file has " + std::to_string(size) + " bytes, the header needs " +
                       std::to_string(kHeaderFixed));
    std::uint32_t mark = U32(12);
    if (mark == 0x04030201u) Fail(12, "the byte-order mark reads 0x04030201: the file is big-endian, this reader reads little-endian");
    if (mark != kByteOrderMark) Fail(12, "the byte-order mark is " + Hex(mark) + ", not 0x01020304");
    std::uint32_t version = U32(8);
    if (version > kVersion)
        Fail(8, "format version " + std::to_string(version) + " is newer than this reader's (" + std::to_string(kVersion) + ")");
    if (version == 0) Fail(8, "format version 0 does not exist");
    if (U32(20) != kSectionCount)
        Fail(20, "the header names " + std::to_string(U32(20)) + " sections, version 1 has " + std::to_string(kSectionCount));
    if (U32(16) != kHeaderSize)
        Fail(16, "the header size is " + std::to_string(U32(16)) + ", version 1's is " + std::to_string(kHeaderSize));
    if (size < kHeaderSize)
        Fail(size, "truncated in the section table: the file has " + std::to_string(size) + " bytes, the table ends at " +
                       std::to_string(kHeaderSize));
}

// One entry of the table: its id and element size the version's, its offset aligned and
// after the previous section, and count * size inside the file, tested without multiplying.
void Reader::CheckTableEntry(std::uint32_t id, std::uint64_t& previousEnd) {
    const std::uint64_t size = size_, entry = kHeaderFixed + kTableEntry * id;
    const std::string name = std::string("section ") + SectionName(id);
    if (U32(entry) != id)
        Fail(entry, "table entry " + std::to_string(id) + " is section " + std::to_string(U32(entry)) + ", expected " + SectionName(id));
    if (U32(entry + 4) != kElementSize[id])
        Fail(entry + 4, name + " has elements of " + std::to_string(U32(entry + 4)) + " bytes, version 1's are " +
                            std::to_string(kElementSize[id]));
    const std::uint64_t offset = U64(entry + 8), count = U64(entry + 16), elementSize = kElementSize[id];
    if (offset % kAlignment != 0) Fail(entry + 8, name + " starts at " + std::to_string(offset) + ", not a multiple of 16");
    if (offset < previousEnd)
        Fail(entry + 8, name + " starts at " + std::to_string(offset) + ", inside " +
                            (id == 0 ? std::string("the header") : std::string("section ") + SectionName(id - 1)) +
                            ", which ends at " + std::to_string(previousEnd));
    const bool truncated = U64(24) > size;  // the file is shorter than its header says: cut short
    if (offset > size) {
        if (truncated)
            Fail(size, "truncated: " + name + " starts at " + std::to_string(offset) + ", the file ends at " + std::to_string(size));
        Fail(entry + 8, name + " starts at " + std::to_string(offset) + ", beyond the end of the file (" + std::to_string(size) + " bytes)");
    }
    if (count > (size - offset) / elementSize) {
        if (truncated)
            Fail(size, "truncated: " + name + " needs " + std::to_string(count) + " x " + std::to_string(elementSize) +
                           " bytes from offset " + std::to_string(offset) + ", the file ends at " + std::to_string(size));
        Fail(entry + 16, name + " holds " + std::to_string(count) + " elements of " + std::to_string(elementSize) +
                             " bytes from offset " + std::to_string(offset) + ": more than the file's " + std::to_string(size) + " bytes");
    }
    if (count > 0xffffffffu) Fail(entry + 16, name + " holds " + std::to_string(count) + " elements, more than 2^32 - 1");
    table_[id] = {offset, count};
    previousEnd = offset + count * elementSize;
}

void Reader::CheckTable() {
    const std::uint64_t size = size_, declared = U64(24);
    std::uint64_t end = kHeaderSize;
    for (std::uint32_t id = 0; id < kSectionCount; ++id) CheckTableEntry(id, end);
    if (declared != size)
        Fail(std::min(declared, size), "the header says the file has " + std::to_string(declared) + " bytes, it has " +
                                           std::to_string(size) + (declared > size ? ": truncated" : ""));
    if (end + kAlignment <= size) Fail(end, std::to_string(size - end) + " bytes after the last section belong to no section");
    if (table_[kScene].count != 1)
        Fail(kHeaderFixed + kTableEntry * kScene + 16, "section SCENE must hold 1 element, not " + std::to_string(table_[kScene].count));
}

void Reader::CheckChecksum() const {
    std::uint64_t computed = Fnv1a(bytes_ + kHeaderSize, size_ - kHeaderSize);
    if (computed != U64(32))
        Fail(32, "checksum mismatch: the payload's FNV-1a is " + Hex(computed) + ", the header says " + Hex(U64(32)));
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
    Reader reader(path, mapped.Data(), mapped.Size());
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
