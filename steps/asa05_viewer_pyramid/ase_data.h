// ase_data.h - asa03 (section 1.3): data structures for geometry.
//
// A *GEOMOBJECT's *MESH holds a vertex list and a face list. Their sizes come
// first (*MESH_NUMVERTEX, *MESH_NUMFACES), so the lesson allocates the arrays
// from the counts and then fills them from *MESH_VERTEX_LIST and *MESH_FACE_LIST.
#pragma once

#include <string>
#include <vector>

namespace ase {

// Positions are stored in the viewer's Y-up space: the parser reads Max's x, y, z
// as x, z, y (asa05, section 1.4).
struct AseVertex {
    float x, y, z;
};

struct AseFace {
    int a, b, c;  // indices into the vertex list
};

struct AseMesh {
    std::string nodeName;            // *NODE_NAME of the GEOMOBJECT
    std::vector<AseVertex> vertices;  // *MESH_NUMVERTEX of them
    std::vector<AseFace> faces;       // *MESH_NUMFACES of them
};

// Reads the first *GEOMOBJECT of the file. Throws InputError on bad input.
AseMesh LoadAseMesh(const std::string& path);

}  // namespace ase
