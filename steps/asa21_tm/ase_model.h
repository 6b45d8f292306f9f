// ase_model.h - lesson 1.3: data structures for geometry.
//
// A *GEOMOBJECT's *MESH holds a vertex list and a face list. Their sizes come
// first (*MESH_NUMVERTEX, *MESH_NUMFACES), so the lesson allocates the arrays
// from the counts and then fills them from *MESH_VERTEX_LIST and *MESH_FACE_LIST.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/renderer.h"
#include "common/texture.h"
#include "model.h"

namespace ase {

// Positions are stored in the viewer's Y-up space: the parser reads Max's x, y, z
// as x, z, y (lesson 1.5).
struct AseVertex {
    float x, y, z;
};

struct AseFace {
    int a, b, c;  // indices into the vertex list
};

// Lesson 2.3: a texture vertex, stored as Direct3D wants it: u, 1 - v.
struct AseTexVertex {
    float u, v;
};

struct AseMesh {
    std::string nodeName;            // *NODE_NAME of the GEOMOBJECT
    bool hasWireColor = false;       // lesson 2.2: Max's object colour, *WIREFRAME_COLOR r g b
    float wireColor[3] = {0, 0, 0};
    std::vector<AseVertex> vertices;  // *MESH_NUMVERTEX of them
    std::vector<AseFace> faces;       // *MESH_NUMFACES of them
    // Lesson 2.3: texture coordinates. T-face i gives, for face i's corners, the
    // texture vertices to use (read a, c, b like the faces).
    std::vector<AseTexVertex> tvertices;  // *MESH_NUMTVERTEX of them
    std::vector<AseFace> tfaces;          // *MESH_NUMTVFACES of them (as many as faces)
    int materialRef = -1;                 // *MATERIAL_REF: index into AseFile::materials, -1 for none
    // Lesson 3.1: the node's matrix (*NODE_TM), converted to Direct3D's axes. It is
    // the node's world matrix: the vertices above are already multiplied by it.
    glm::mat4 tmWorld{1.0f};
};

// Lesson 2.3: a *MATERIAL of the *MATERIAL_LIST.
struct AseMaterial {
    std::string name;                      // *MATERIAL_NAME
    float diffuse[3] = {0.8f, 0.8f, 0.8f};  // *MATERIAL_DIFFUSE r g b
    std::string bitmap;                    // *MAP_DIFFUSE's *BITMAP path, as written ("" for none)
    int bitmapLine = 0;                    // where it was written, for the warning when it is missing
    std::vector<AseMaterial> submaterials; // *SUBMATERIAL blocks of a Multi/Sub-Object material
};

// Lesson 2.1: a file holds any number of *GEOMOBJECTs, one AseMesh each.
struct AseFile {
    std::vector<AseMaterial> materials;  // lesson 2.3
    std::vector<AseMesh> geometries;
};

// Reads every *GEOMOBJECT of the file. Throws InputError on bad input.
AseFile LoadAseFile(const std::string& path);

// Lesson 1.6: the ASE model behind the IModel interface.
class AseModel : public IModel {
public:
    ~AseModel() override { Destroy(); }
    void Create(const std::string& path) override;
    void Destroy() override;
    void FrameMove(double seconds) override;
    void Render(Renderer& renderer) override;
    glm::vec3 BoundsMin() const override { return boundsMin_; }
    glm::vec3 BoundsMax() const override { return boundsMax_; }

private:
    AseFile file_;
    std::vector<GpuMesh> gpuMeshes_;  // one a geometry
    std::vector<glm::vec3> colors_;   // lesson 2.2: one a geometry, so each part can be told apart
    std::vector<Texture> textures_;   // lesson 2.3: one a material (empty when it has no bitmap)
    glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};
};

}  // namespace ase
