// common/error.h - how every step reports bad input: one line "PATH:LINE: error: WHAT";
// warnings in the same form, and bad command lines (UsageError).
//
// Lesson code throws InputError where it finds a problem; main() catches it and
// prints it with ReportError(). Line 0 means "the file as a whole" (it cannot be
// opened, it is empty, ...).
#pragma once

#include <stdexcept>
#include <string>

namespace ase {

class InputError : public std::runtime_error {
public:
    InputError(std::string path, int line, const std::string& what)
        : std::runtime_error(what), path_(std::move(path)), line_(line) {}
    const std::string& path() const { return path_; }
    int line() const { return line_; }

private:
    std::string path_;
    int line_;
};

// A bad command line: main prints it with the usage line (common/options.h).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "PATH:LINE: error: WHAT"
std::string FormatError(const InputError& e);

// Prints "PATH:LINE: warning: WHAT" on stderr: something is odd, the run goes on.
void Warn(const std::string& path, int line, const std::string& what);

// Prints FormatError(e) on stderr and returns the exit code for bad input (1).
int ReportError(const InputError& e);

}  // namespace ase
