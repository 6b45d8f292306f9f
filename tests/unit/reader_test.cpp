// tests/unit/reader_test.cpp - the lessons' text helpers (ase_reader.h), compiled
// once against every step's own copy, so a fix that misses a later step fails here.
// ASE_STEP_NUMBER says which lessons the copy has: 1 = Trim and LineReader,
// 2 on = KeyIs and ValueScanner too.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include "ase_reader.h"
#include "common/error.h"

namespace {

// A file in the test's temporary folder holding exactly `bytes`. CTest runs the
// tests of all steps at once, each test in its own process: the name is the
// process's own, so no two tests write the same file.
std::string WriteFile(const std::string& name, const std::string& bytes) {
    std::string path = testing::TempDir() + "/ase_reader_test_" + std::to_string(::getpid()) + "_" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string ReadAll(ase::LineReader& reader) {
    std::string line, all;
    while (reader.ReadLine(line)) all += line + "|";
    return all;
}

// Runs f and returns "LINE: WHAT" of the InputError it throws ("" when none).
template <class F>
std::string ErrorOf(F f) {
    try {
        f();
    } catch (const ase::InputError& e) {
        return std::to_string(e.line()) + ": " + e.what();
    }
    return "";
}

const std::string kHeader = "*3DSMAX_ASCIIEXPORT\t200\n";

TEST(Trim, RemovesSpacesTabsAndLineEndsAtBothEnds) {
    EXPECT_EQ(ase::Trim(" \t*MESH_VERTEX 0 1 2\t \r\n"), "*MESH_VERTEX 0 1 2");
    EXPECT_EQ(ase::Trim("\t\t}\r"), "}");
    EXPECT_EQ(ase::Trim("inner \t space"), "inner \t space");
    EXPECT_EQ(ase::Trim(""), "");
    EXPECT_EQ(ase::Trim(" \t\r\n"), "");
}

TEST(LineReader, ReadsTrimmedLinesAndCountsThem) {
    ase::LineReader reader(WriteFile("lines.ASE", kHeader + "\t*SCENE {\r\n\t\t*SCENE_FIRSTFRAME 0\r\n}\r\n"));
    std::string line;
    ASSERT_TRUE(reader.ReadLine(line));
    EXPECT_EQ(line, "*3DSMAX_ASCIIEXPORT\t200");
    ASSERT_TRUE(reader.ReadLine(line));
    EXPECT_EQ(line, "*SCENE {");
    EXPECT_EQ(reader.Depth(), 1);
    ASSERT_TRUE(reader.ReadLine(line));
    EXPECT_EQ(reader.Line(), 3);
    ASSERT_TRUE(reader.ReadLine(line));
    EXPECT_EQ(line, "}");
    EXPECT_EQ(reader.Depth(), 0);
    EXPECT_FALSE(reader.ReadLine(line));
}

TEST(LineReader, ReadsALineOfAnyLength) {
    std::string longName(1 << 20, 'n');
    ase::LineReader reader(WriteFile("long.ASE", kHeader + "*NODE_NAME \"" + longName + "\"\n"));
    std::string line;
    reader.ReadLine(line);
    reader.ReadLine(line);
    EXPECT_EQ(line.size(), longName.size() + 13);
}

// The reader takes the file a buffer (64 KB) at a time: lines that cross from one buffer
// into the next, and a last line with no '\n', come back whole and in order.
TEST(LineReader, ReadsLinesAcrossItsBuffers) {
    std::string text = kHeader, expected = "*3DSMAX_ASCIIEXPORT\t200|";
    for (int i = 0; text.size() < 300000; ++i) {
        std::string line = "*MESH_VERTEX " + std::string(size_t(i % 97), 'x') + " " + std::to_string(i);
        text += line + (i % 3 ? "\n" : "\r\n");
        expected += line + "|";
    }
    text += "*LAST";
    ase::LineReader reader(WriteFile("buffers.ASE", text));
    EXPECT_EQ(ReadAll(reader), expected + "*LAST|");
}

TEST(LineReader, FindsANulByteBeyondTheFirstBuffer) {
    std::string text = kHeader + std::string(200000, ' ') + "\n" + std::string("a\0b\n", 4);
    ase::LineReader reader(WriteFile("late_nul.ASE", text));
    EXPECT_EQ(ErrorOf([&] { ReadAll(reader); }), "0: not a text file (it holds NUL bytes)");
}

TEST(LineReader, SkipsAUtf8ByteOrderMark) {
    ase::LineReader reader(WriteFile("bom.ASE", "\xEF\xBB\xBF" + kHeader + "*COMMENT \"x\"\n"));
    EXPECT_EQ(ReadAll(reader), "*3DSMAX_ASCIIEXPORT\t200|*COMMENT \"x\"|");
}

TEST(LineReader, ConvertsUtf16LittleAndBigEndian) {
    std::u16string units = u"*3DSMAX_ASCIIEXPORT\t200\n*NODE_NAME \"K\u00FC\"\r\n";
    std::string le = "\xFF\xFE", be = "\xFE\xFF";
    for (char16_t u : units) {
        le += char(u & 0xFF), le += char(u >> 8);
        be += char(u >> 8), be += char(u & 0xFF);
    }
    ase::LineReader little(WriteFile("le.ASE", le)), big(WriteFile("be.ASE", be));
    EXPECT_EQ(ReadAll(little), "*3DSMAX_ASCIIEXPORT\t200|*NODE_NAME \"K\xC3\xBC\"|");  // "Kü", as UTF-8
    EXPECT_EQ(ReadAll(big), "*3DSMAX_ASCIIEXPORT\t200|*NODE_NAME \"K\xC3\xBC\"|");
}

TEST(LineReader, RejectsWhatIsNotAnAseFile) {
    EXPECT_EQ(ErrorOf([] { ase::LineReader r(WriteFile("empty.ASE", "")); }), "0: file is empty");
    EXPECT_EQ(ErrorOf([] { ase::LineReader r(WriteFile("blank.ASE", " \r\n\t\n")); }), "0: file is empty");
    EXPECT_EQ(ErrorOf([] { ase::LineReader r(WriteFile("nul.ASE", kHeader + std::string("a\0b", 3))); }),
              "0: not a text file (it holds NUL bytes)");
    EXPECT_EQ(ErrorOf([] { ase::LineReader r(WriteFile("obj.ASE", "v 1 2 3\n")); }),
              "1: not an ASE file: the first line is not *3DSMAX_ASCIIEXPORT");
    EXPECT_EQ(ErrorOf([] { ase::LineReader r(testing::TempDir()); }), "0: is a directory, not an ASE file");
    EXPECT_NE(ErrorOf([] { ase::LineReader r(testing::TempDir() + "/does/not/exist.ASE"); }).find("cannot open"),
              std::string::npos);
}

TEST(LineReader, FindsTruncatedFilesAndStrayBraces) {
    ase::LineReader truncated(WriteFile("cut.ASE", kHeader + "*GEOMOBJECT {\n*MESH {\n*MESH_NUMVERTEX 3\n"));
    EXPECT_EQ(ErrorOf([&] { ReadAll(truncated); }), "4: the file ends inside the block opened at line 3 (truncated?)");
    ase::LineReader stray(WriteFile("stray.ASE", kHeader + "}\n"));
    EXPECT_EQ(ErrorOf([&] { ReadAll(stray); }), "2: '}' closes no open block");
}

#if ASE_STEP_NUMBER >= 11  // Rewind is asa11's: the second pass over the file
TEST(LineReader, RewindsToTheFirstLine) {
    ase::LineReader reader(WriteFile("rewind.ASE", kHeader + "*A {\n}\n"));
    std::string first = ReadAll(reader);
    reader.Rewind();
    EXPECT_EQ(reader.Line(), 0);
    EXPECT_EQ(ReadAll(reader), first);
    ase::LineReader marked(WriteFile("rewind_bom.ASE", "\xEF\xBB\xBF" + kHeader + "*A {\n}\n"));
    ReadAll(marked);
    marked.Rewind();  // back to the first byte after the mark
    EXPECT_EQ(ReadAll(marked), first);
}
#endif

#if ASE_STEP_NUMBER >= 2
TEST(KeyIs, ComparesTheWholeFirstWordWithoutCase) {
    EXPECT_TRUE(ase::KeyIs("*MESH_VERTEX 0 1 2 3", "*MESH_VERTEX"));
    EXPECT_TRUE(ase::KeyIs("*mesh_vertex\t0", "*MESH_VERTEX"));
    EXPECT_TRUE(ase::KeyIs("*MESH", "*MESH"));
    EXPECT_FALSE(ase::KeyIs("*MESH_VERTEX_LIST {", "*MESH_VERTEX"));
    EXPECT_FALSE(ase::KeyIs("*MESH_VERTEX", "*MESH_VERTEX_LIST"));
    EXPECT_FALSE(ase::KeyIs("", "*MESH"));
    EXPECT_EQ(ase::KeyOf("*NODE_NAME \"a b\""), "*NODE_NAME");
}

class ValueScannerTest : public testing::Test {
protected:
    ValueScannerTest() : reader_(WriteFile("values.ASE", kHeader)) {}
    ase::LineReader reader_;
};

TEST_F(ValueScannerTest, ReadsNumbersAfterTheKey) {
    ase::ValueScanner values(reader_, "*MESH_VERTEX    3\t-40.0000\t40.5\t1e2");
    EXPECT_EQ(values.Int("n"), 3);
    EXPECT_FLOAT_EQ(values.Float("x"), -40.0f);
    EXPECT_FLOAT_EQ(values.Float("y"), 40.5f);
    EXPECT_FLOAT_EQ(values.Float("z"), 100.0f);
    EXPECT_TRUE(values.AtEnd());
}

TEST_F(ValueScannerTest, ReadsALeadingPlusAsSomeExportersWriteIt) {
    ase::ValueScanner values(reader_, "*MESH_VERTEX +3\t+2.0000\t-0.5");
    EXPECT_EQ(values.Int("n"), 3);
    EXPECT_FLOAT_EQ(values.Float("x"), 2.0f);
    EXPECT_FLOAT_EQ(values.Float("y"), -0.5f);
    EXPECT_NE(ErrorOf([&] { ase::ValueScanner(reader_, "*MESH_VERTEX +-1").Int("n"); }), "");
    EXPECT_NE(ErrorOf([&] { ase::ValueScanner(reader_, "*MESH_VERTEX +").Float("x"); }), "");
}

TEST_F(ValueScannerTest, ReadsAFaceLineWithItsLabels) {
    ase::ValueScanner values(reader_, "*MESH_FACE    7:    A:    5 B:    7 C:    1 AB:    1");
    EXPECT_EQ(values.Int("face"), 7);
    values.Expect("A");
    EXPECT_EQ(values.Int("a"), 5);
    values.Expect("b");  // labels compare without case too
    EXPECT_EQ(values.Int("b"), 7);
    values.Expect("C");
    EXPECT_EQ(values.Int("c"), 1);
    EXPECT_NE(ErrorOf([&] { values.Expect("C"); }).find("expected 'C', found 'AB'"), std::string::npos);
}

TEST_F(ValueScannerTest, ReadsQuotedStringsWithSpacesAndBackslashes) {
    ase::ValueScanner name(reader_, "*NODE_NAME \"Bip01 L Thigh\"");
    EXPECT_EQ(name.Quoted("name"), "Bip01 L Thigh");
    ase::ValueScanner bitmap(reader_, "*BITMAP \"C:\\3dsmax\\maps\\box.bmp\"");
    EXPECT_EQ(bitmap.Quoted("path"), "C:\\3dsmax\\maps\\box.bmp");
    ase::ValueScanner empty(reader_, "*SCENE_FILENAME \"\"");
    EXPECT_EQ(empty.Quoted("name"), "");
}

// Section 1.2 of the original prints its quote test as 'W' == *p; the quote is '"',
// and a W in a name is just a letter.
TEST_F(ValueScannerTest, TheQuoteIsTheDoubleQuoteNotW) {
    ase::ValueScanner name(reader_, "*NODE_NAME \"Wall West W01\"");
    EXPECT_EQ(name.Quoted("name"), "Wall West W01");
    EXPECT_TRUE(name.AtEnd());
}

TEST_F(ValueScannerTest, NamesTheKeyAndTheValueInItsErrors) {
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner v(reader_, "*MESH_VERTEX 0 abc"); v.Int("n"); v.Float("x"); }),
              "0: *MESH_VERTEX: expected a number for x, found 'abc'");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner v(reader_, "*MESH_VERTEX 0"); v.Int("n"); v.Float("x"); }),
              "0: *MESH_VERTEX: missing x");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner(reader_, "*MESH_NUMVERTEX 1.5").Int("count"); }),
              "0: *MESH_NUMVERTEX: expected a whole number for count, found '1.5'");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner(reader_, "*MESH_NUMVERTEX 99999999999").Int("count"); }),
              "0: *MESH_NUMVERTEX: count '99999999999' is out of range");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner(reader_, "*MESH_VERTEX inf").Float("x"); }),
              "0: *MESH_VERTEX: x is not a finite number ('inf')");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner(reader_, "*NODE_NAME \"open").Quoted("name"); }),
              "0: *NODE_NAME: the quoted name has no closing quote");
    EXPECT_EQ(ErrorOf([&] { ase::ValueScanner(reader_, "*NODE_NAME open").Quoted("name"); }),
              "0: *NODE_NAME: expected a quoted name");
}
#endif

}  // namespace
