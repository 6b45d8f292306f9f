// common/web/from_chars_float.h - std::from_chars for float and double, for the web build.
//
// The libc++ of Debian's emscripten (3.1.6) has std::from_chars for integers only. The
// web build force-includes this header (-include) into every file, so the lessons' number
// readers compile unchanged. It keeps from_chars's rules where the lessons rely on them:
// no leading blanks and no '+' (both invalid_argument), no "0x" prefix (reads the 0),
// the end pointer after the last character used, result_out_of_range and the value
// unchanged when the number does not fit, the "C" locale's decimal point.
#pragma once

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace ase_web {

template <class T>
std::from_chars_result FromCharsFloat(const char* first, const char* last, T& value) {
    const char* p = first;
    if (p != last && *p == '-') ++p;
    bool digitsOrName = p != last && ((*p >= '0' && *p <= '9') || *p == '.' || *p == 'i' || *p == 'I' ||
                                      *p == 'n' || *p == 'N');
    if (!digitsOrName) return {first, std::errc::invalid_argument};
    // "0x1p3": from_chars's general format reads the "0" only; strtod would read hex.
    std::string text(first, last);
    size_t zero = size_t(p - first);
    if (zero + 1 < text.size() && text[zero] == '0' && (text[zero + 1] == 'x' || text[zero + 1] == 'X'))
        text.resize(zero + 1);
    char* end = nullptr;
    errno = 0;
    T result = sizeof(T) == sizeof(float) ? T(std::strtof(text.c_str(), &end)) : T(std::strtod(text.c_str(), &end));
    if (end == text.c_str()) return {first, std::errc::invalid_argument};
    const char* stop = first + (end - text.c_str());
    if (errno == ERANGE && std::isinf(result)) return {stop, std::errc::result_out_of_range};
    value = result;  // an underflow keeps the nearest value (0 or a subnormal)
    return {stop, std::errc()};
}

}  // namespace ase_web

namespace std {
inline from_chars_result from_chars(const char* first, const char* last, float& value) {
    return ase_web::FromCharsFloat(first, last, value);
}
inline from_chars_result from_chars(const char* first, const char* last, double& value) {
    return ase_web::FromCharsFloat(first, last, value);
}
}  // namespace std
