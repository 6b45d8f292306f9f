// tests/fuzz/fuzz_common.h - what every fuzz target shares: the input as a file
// (the loaders take a path), the checks that end in __builtin_trap(), and how an
// InputError must look. ASE_STEP_NUMBER (01..26) says which lessons the step has.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

#include "common/error.h"

namespace fuzz {

// A violated invariant is a finding even when nothing crashed: stop here, so
// libFuzzer saves the input.
#define FUZZ_CHECK(condition)                                                  \
    do {                                                                       \
        if (!(condition)) {                                                    \
            std::fprintf(stderr, "fuzz check failed: %s (%s:%d)\n", #condition, \
                         __FILE__, __LINE__);                                  \
            __builtin_trap();                                                  \
        }                                                                      \
    } while (0)

// The input as a file: one memory file a process (memfd), rewritten for every
// input and read back through /proc/self/fd/N, so no disk is touched and two
// fuzzing processes never share a file.
inline const std::string& WriteInput(const std::uint8_t* data, std::size_t size) {
    static int fd = -1;
    static std::string path;
    if (fd < 0) {
        fd = ::memfd_create("ase-fuzz-input", 0);
        FUZZ_CHECK(fd >= 0);
        path = "/proc/self/fd/" + std::to_string(fd);
    }
    FUZZ_CHECK(::ftruncate(fd, 0) == 0);
    std::size_t done = 0;
    while (done < size) {
        ssize_t n = ::pwrite(fd, data + done, size - done, off_t(done));
        FUZZ_CHECK(n > 0);
        done += std::size_t(n);
    }
    return path;
}

// Bad input must be reported as one line "PATH:LINE: error: WHAT": the error
// names this file, a line that exists (0 = the file as a whole), and a WHAT of
// one line.
inline void CheckError(const ase::InputError& e, const std::string& path, std::size_t size) {
    FUZZ_CHECK(e.path() == path);
    FUZZ_CHECK(e.line() >= 0);
    FUZZ_CHECK(std::size_t(e.line()) <= size + 1);  // a file of N bytes has at most N + 1 lines
    FUZZ_CHECK(std::strlen(e.what()) > 0);
    FUZZ_CHECK(std::strchr(e.what(), '\n') == nullptr);
}

inline bool Finite(float v) { return std::isfinite(v); }

template <class Matrix>
bool FiniteMatrix(const Matrix& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

}  // namespace fuzz
