// tests/fuzz/fuzz_reader.cpp - libFuzzer target of asa01 and asa02 (sections 1.1 and 1.2), built
// against every step's own copy: the line reader (every step) and, from asa02 on,
// the key test and the value scanner, on every line of the input.
#include <string>
#include <vector>

#include "ase_reader.h"
#include "fuzz_common.h"

namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Every line comes out trimmed, numbered one after the other, with the open blocks
// counted; returns the lines (reading them again after Rewind must give the same).
std::vector<std::string> ReadAll(ase::LineReader& reader) {
    std::vector<std::string> lines;
    std::string line;
    int last = 0;
    while (reader.ReadLine(line)) {
#if ASE_STEP_NUMBER >= 41
        // asa41: the "}" of blocks an exporter left open, and the line that closes them, share its number.
        FUZZ_CHECK(reader.Line() == last + 1 || (reader.Line() == last && !lines.empty() && lines.back() == "}"));
#else
        FUZZ_CHECK(reader.Line() == int(lines.size()) + 1);
#endif
        last = reader.Line();
        FUZZ_CHECK(reader.Depth() >= 0);
        FUZZ_CHECK(line.empty() || (!IsBlank(line.front()) && !IsBlank(line.back())));
        FUZZ_CHECK(line.find('\n') == std::string::npos);
        FUZZ_CHECK(ase::Trim(line) == line);
        lines.push_back(line);
    }
    FUZZ_CHECK(reader.Depth() == 0);  // the end inside a block is an error, not a return
    return lines;
}

#if ASE_STEP_NUMBER >= 2
// Takes a line apart one of four ways (the next line the next way): all whole
// numbers, all numbers, quoted strings, or face labels and numbers.
// An error must be this line's, one line long.
void ScanLine(const ase::LineReader& reader, const std::string& line, int way, std::size_t size) {
    std::string_view key = ase::KeyOf(line);
    FUZZ_CHECK(ase::KeyIs(line, key) || key.empty());
    FUZZ_CHECK(key.find(' ') == std::string_view::npos && key.find('\t') == std::string_view::npos);
    {
        try {
            ase::ValueScanner values(reader, line);
            for (int n = 0; !values.AtEnd(); ++n) {
                FUZZ_CHECK(n <= int(line.size()));  // every value read uses up some of the line
                switch (way % 4) {
                    case 0: values.Int("n"); break;
                    case 1: FUZZ_CHECK(fuzz::Finite(values.Float("x"))); break;
                    case 2: values.Quoted("q"); break;
                    default: n % 2 ? (void)values.Int("i") : values.Expect("A"); break;
                }
            }
        } catch (const ase::InputError& e) {
            fuzz::CheckError(e, reader.Path(), size);
            FUZZ_CHECK(e.line() == reader.Line());
        }
    }
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string& path = fuzz::WriteInput(data, size);
    try {
        ase::LineReader reader(path);
        std::vector<std::string> lines = ReadAll(reader);
        std::string line;
#if ASE_STEP_NUMBER >= 11  // Rewind is asa11's: the second pass must read the same lines
        reader.Rewind();
        FUZZ_CHECK(reader.Line() == 0 && reader.Depth() == 0);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            FUZZ_CHECK(reader.ReadLine(line));
            FUZZ_CHECK(line == lines[i]);
#if ASE_STEP_NUMBER >= 2
            ScanLine(reader, line, int(i), size);
#endif
        }
#elif ASE_STEP_NUMBER >= 2
        ase::LineReader again(path);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            FUZZ_CHECK(again.ReadLine(line));
            FUZZ_CHECK(line == lines[i]);
            ScanLine(again, line, int(i), size);
        }
#endif
        FUZZ_CHECK(!reader.ReadLine(line));
    } catch (const ase::InputError& e) {
        fuzz::CheckError(e, path, size);
    }
    return 0;
}
