// ase_node.cpp - asa21 (section 2.1): the node matrix *NODE_TM, in Direct3D's axes.
#include "ase_parser.h"

#include <cstdio>
#include <utility>

#include "inspect.h"

namespace ase {

// asa21 (section 2.1): *NODE_TM { *TM_ROW0 .. *TM_ROW3 }. The rows are those of a
// row-vector matrix like a D3DXMATRIX: rows 0-2 are the node's x, y, z axes,
// row 3 its position. (D3DX row i is GLM column i: the same 16 floats.)
glm::mat4 AseParser::ReadNodeTm(std::string* name) {
    glm::mat4 tm(1.0f);
    int depth = reader_.Depth();
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (name != nullptr && KeyIs(line, "*NODE_NAME")) *name = ValueScanner(reader_, line).Quoted("node name");
        static const char* const kRows[] = {"*TM_ROW0", "*TM_ROW1", "*TM_ROW2", "*TM_ROW3"};
        for (int row = 0; row < 4; ++row) {
            if (!KeyIs(line, kRows[row])) continue;
            ValueScanner values(reader_, line);
            float x = values.Float("x"), y = values.Float("y"), z = values.Float("z");
            tm[row] = glm::vec4(x, y, z, row == 3 ? 1.0f : 0.0f);  // the 4th column is 0 0 0 1
        }
        SkipBlockIfOpened(reader_, line);
    }
    // Max to Direct3D, as for the vertices: swap rows 2 and 3, then columns 2 and 3.
    std::swap(tm[1], tm[2]);
    for (int column = 0; column < 4; ++column) std::swap(tm[column][1], tm[column][2]);
    return tm;
}

// --print-tm: every node with its parent, world and local matrix, as D3DX rows.
void PrintMatrices(const AseFile& file) {
    for (const AseNode& node : file.nodes) {
        const char* parent = node.parent >= 0 ? file.nodes[size_t(node.parent)].name.c_str() : "(root)";
        std::printf("%s  %s  parent %s\n", node.kind.c_str(), node.name.c_str(), parent);
        for (int row = 0; row < 4; ++row)
            std::printf("    world %10.4f %10.4f %10.4f %10.4f    local %10.4f %10.4f %10.4f %10.4f\n",
                        node.tmWorld[row][0], node.tmWorld[row][1], node.tmWorld[row][2], node.tmWorld[row][3],
                        node.tmLocal[row][0], node.tmLocal[row][1], node.tmLocal[row][2], node.tmLocal[row][3]);
    }
}

}  // namespace ase
