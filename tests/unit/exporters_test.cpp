// tests/unit/exporters_test.cpp - asa41 (section 4.1) on: the line reader closes the blocks an
// exporter left open (Blender 2.5x's *MATERIAL) where a block that only stands at the top
// opens, by giving a "}" for each; a *GROUP may hold objects, so it is not closed.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <unistd.h>

#include "ase_reader.h"
#include "common/error.h"

namespace {

std::string WriteFile(const std::string& name, const std::string& bytes) {
    std::string path = testing::TempDir() + "/exporters_test_" + std::to_string(::getpid()) + "_" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// Every line as the reader gives it, with the depth after it: "LINE@DEPTH|".
std::string ReadAll(const std::string& path) {
    ase::LineReader reader(path);
    std::string line, all;
    while (reader.ReadLine(line)) all += line + "@" + std::to_string(reader.Depth()) + "|";
    return all;
}

const std::string kHeader = "*3DSMAX_ASCIIEXPORT\t200\n";

TEST(LeftOpen, AnObjectInsideTheMaterialListClosesTheBlocksLeftOpen) {
    std::string path = WriteFile("open.ASE", kHeader + "*MATERIAL_LIST {\n*MATERIAL 0 {\n*MATERIAL_NAME \"m\"\n"
                                                       "*GEOMOBJECT {\n*NODE_NAME \"g\"\n}\n");
    EXPECT_EQ(ReadAll(path), "*3DSMAX_ASCIIEXPORT\t200@0|*MATERIAL_LIST {@1|*MATERIAL 0 {@2|*MATERIAL_NAME \"m\"@2|"
                             "}@1|}@0|*GEOMOBJECT {@1|*NODE_NAME \"g\"@1|}@0|");
}

TEST(LeftOpen, ReadingAgainAfterRewindGivesTheSameLines) {
    std::string path = WriteFile("rewind.ASE", kHeader + "*SCENE {\n*SCENE_FIRSTFRAME 0\n*MATERIAL_LIST {\n}\n");
    ase::LineReader reader(path);
    std::string line, first, second;
    while (reader.ReadLine(line)) first += line + "|";
    reader.Rewind();
    while (reader.ReadLine(line)) second += line + "|";
    EXPECT_EQ(first, "*3DSMAX_ASCIIEXPORT\t200|*SCENE {|*SCENE_FIRSTFRAME 0|}|*MATERIAL_LIST {|}|");
    EXPECT_EQ(second, first);
}

TEST(LeftOpen, AGroupHoldsObjectsButNotAScene) {
    std::string path = WriteFile("group.ASE", kHeader + "*GROUP \"g\" {\n*GEOMOBJECT {\n}\n*SCENE {\n}\n");
    EXPECT_EQ(ReadAll(path), "*3DSMAX_ASCIIEXPORT\t200@0|*GROUP \"g\" {@1|*GEOMOBJECT {@2|}@1|}@0|*SCENE {@1|}@0|");
}

TEST(LeftOpen, AKeyThatOpensNoBlockClosesNothing) {
    // "*GEOMOBJECT { }" is one line and opens no block (fuzz finding 2's case); the file is truncated.
    std::string path = WriteFile("line.ASE", kHeader + "*MATERIAL_LIST {\n*GEOMOBJECT { }\n");
    try {
        ReadAll(path);
        FAIL() << "no error";
    } catch (const ase::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "the file ends inside the block opened at line 2 (truncated?)");
    }
}

}  // namespace
