#include "common/error.h"

#include <cstdio>

namespace ase {

std::string FormatError(const InputError& e) {
    return e.path() + ":" + std::to_string(e.line()) + ": error: " + e.what();
}

int ReportError(const InputError& e) {
    std::fprintf(stderr, "%s\n", FormatError(e).c_str());
    return 1;
}

}  // namespace ase
