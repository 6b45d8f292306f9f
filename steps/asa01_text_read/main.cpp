// asa01_text_read - section 1.1: read an ASE file line by line.
//
// Reads the model a line at a time, trims spaces, tabs and line ends from both
// ends of each line, and writes the trimmed text out (the lesson's "confirm" file)
// so you can check that nothing was lost. Output goes to stdout, or to --out FILE.
//
//   asa01_text_read [MODEL] [--out FILE]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "ase_reader.h"
#include "common/error.h"
#include "common/model_path.h"
#include "common/options.h"

int main(int argc, char** argv) {
    // --- Command line --------------------------------------------------------
    const std::string step = ASE_STEP_NAME;
    ase::TextOptions options;
    try {
        options = ase::ParseTextOptions(argc, argv);
    } catch (const ase::UsageError& e) {
        return ase::ReportUsageError(step, e, ase::TextUsage(step));
    }
    if (options.help) {
        std::printf("%s\n  Writes the model's lines, trimmed, to stdout or FILE.\n", ase::TextUsage(step).c_str());
        return 0;
    }
    const std::string path = ase::ResolveModelPath(options.model, "asa00_pyramid.ASE");

    std::ofstream file;
    if (!options.out.empty()) {
        file.open(options.out, std::ios::binary);
        if (!file) {
            std::fprintf(stderr, "%s: error: cannot write %s\n", step.c_str(), options.out.c_str());
            return 2;
        }
    }
    std::ostream& out = options.out.empty() ? std::cout : file;

    // --- The lesson: read a line, trim it, write it -------------------------
    try {
        ase::LineReader reader(path);
        std::string line;
        while (reader.ReadLine(line)) out << line << '\n';
    } catch (const ase::InputError& e) {
        out.flush();
        return ase::ReportError(e);
    }
    out.flush();
    return out ? 0 : 2;
}
