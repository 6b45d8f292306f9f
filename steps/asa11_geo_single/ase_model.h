// ase_model.h - lesson 1.3: data structures for geometry.
//
// A *GEOMOBJECT's *MESH holds a vertex list and a face list. Their sizes come
// first (*MESH_NUMVERTEX, *MESH_NUMFACES), so the lesson allocates the arrays
// from the counts and then fills them from *MESH_VERTEX_LIST and *MESH_FACE_LIST.
#pragma once

#include <string>
#include <vector>

#include "common/renderer.h"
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

struct AseMesh {
    std::string nodeName;            // *NODE_NAME of the GEOMOBJECT
    std::vector<AseVertex> vertices;  // *MESH_NUMVERTEX of them
    std::vector<AseFace> faces;       // *MESH_NUMFACES of them
};

// Lesson 2.1: a file holds any number of *GEOMOBJECTs, one AseMesh each.
struct AseFile {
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
    glm::vec3 boundsMin_{-1.0f}, boundsMax_{1.0f};
};

}  // namespace ase
