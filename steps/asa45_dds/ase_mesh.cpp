// ase_mesh.cpp - asa03 (section 1.3): a *GEOMOBJECT and its *MESH: the vertex and face
// arrays, sized from their counts; from asa05 (section 1.4) on, Max's axes to Direct3D's.
#include "ase_parser.h"

#include <algorithm>

namespace ase {

// Returns the line of the object's *MATERIAL_REF (0 for none).
int AseParser::ReadGeomObject(AseFile& file, AseMesh& mesh) {
    int depth = reader_.Depth(), materialRefLine = 0, nodeTms = 0;
    bool haveMesh = false;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*MATERIAL_REF")) {
            mesh.materialRef = ValueScanner(reader_, line).Int("material number");
            if (mesh.materialRef < 0) reader_.Fail("*MATERIAL_REF " + std::to_string(mesh.materialRef) + " is negative");
            materialRefLine = reader_.Line();
        } else if (ReadNodeLine(file, mesh.node, nodeTms, line)) {
            mesh.nodeName = file.nodes[size_t(mesh.node)].name;
        } else if (KeyIs(line, "*WIREFRAME_COLOR")) {
            ValueScanner values(reader_, line);
            for (float& c : mesh.wireColor) c = values.Float("colour");
            mesh.hasWireColor = true;
        } else if (OpensBlock(reader_, line, "*MESH")) {
            // A second *MESH would mix its counts with the first one's lists.
            if (haveMesh) reader_.Fail("*GEOMOBJECT \"" + mesh.nodeName + "\" has a second *MESH");
            ReadMesh(mesh);
            haveMesh = true;
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    if (!haveMesh) reader_.Fail("*GEOMOBJECT \"" + mesh.nodeName + "\" has no *MESH");
    return materialRefLine;
}

void AseParser::ReadMesh(AseMesh& mesh) {
    int depth = reader_.Depth();
    int numVertex = -1, numFaces = -1, numTVertex = -1, numTVFaces = -1, numCVertex = -1, numCVFaces = -1;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        // A count given twice could leave a list read with the first one (faces
        // using vertices that the second one dropped): one count each.
        if (KeyIs(line, "*MESH_NUMVERTEX")) {
            if (numVertex >= 0) reader_.Fail("*MESH_NUMVERTEX is given a second time in this *MESH");
            numVertex = ReadCount(reader_, line, "vertex count", fileSize_);
        } else if (KeyIs(line, "*MESH_NUMFACES")) {
            if (numFaces >= 0) reader_.Fail("*MESH_NUMFACES is given a second time in this *MESH");
            numFaces = ReadCount(reader_, line, "face count", fileSize_);
        } else if (OpensBlock(reader_, line, "*MESH_VERTEX_LIST")) {
            if (numVertex < 0) reader_.Fail("*MESH_VERTEX_LIST comes before *MESH_NUMVERTEX");
            ReadVertexList(mesh, numVertex);
        } else if (OpensBlock(reader_, line, "*MESH_FACE_LIST")) {
            if (numFaces < 0) reader_.Fail("*MESH_FACE_LIST comes before *MESH_NUMFACES");
            ReadFaceList(mesh, numFaces, numVertex);
        } else if (KeyIs(line, "*MESH_NUMTVERTEX")) {
            if (numTVertex >= 0) reader_.Fail("*MESH_NUMTVERTEX is given a second time in this *MESH");
            numTVertex = ReadCount(reader_, line, "texture vertex count", fileSize_);
        } else if (OpensBlock(reader_, line, "*MESH_TVERTLIST")) {
            if (numTVertex < 0) reader_.Fail("*MESH_TVERTLIST comes before *MESH_NUMTVERTEX");
            ReadTexVertexList(mesh, numTVertex);
        } else if (KeyIs(line, "*MESH_NUMTVFACES")) {
            if (numTVFaces >= 0) reader_.Fail("*MESH_NUMTVFACES is given a second time in this *MESH");
            numTVFaces = ReadCount(reader_, line, "texture face count", fileSize_);
            if (numTVFaces != std::max(numFaces, 0))
                reader_.Fail("*MESH_NUMTVFACES " + std::to_string(numTVFaces) + " differs from *MESH_NUMFACES " +
                             std::to_string(std::max(numFaces, 0)));
        } else if (OpensBlock(reader_, line, "*MESH_TFACELIST")) {
            if (numTVFaces < 0) reader_.Fail("*MESH_TFACELIST comes before *MESH_NUMTVFACES");
            ReadTexFaceList(mesh, numTVFaces, int(mesh.tvertices.size()));
        } else if (ReadMeshColors(mesh, line, numFaces, numCVertex, numCVFaces)) {  // asa32: ase_submaterial.cpp
        } else if (OpensBlock(reader_, line, "*MESH_NORMALS")) {  // asa33: ase_normals.cpp
            ReadNormals(mesh, std::max(numFaces, 0), std::max(numVertex, 0));
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    if (int(mesh.vertices.size()) != std::max(numVertex, 0))
        reader_.Fail("the *MESH has no *MESH_VERTEX_LIST for its " + std::to_string(numVertex) + " vertices");
    if (int(mesh.faces.size()) != std::max(numFaces, 0))
        reader_.Fail("the *MESH has no *MESH_FACE_LIST for its " + std::to_string(numFaces) + " faces");
}

// *MESH_VERTEX i x y z, i from 0 to count-1.
void AseParser::ReadVertexList(AseMesh& mesh, int count) {
    mesh.vertices.assign(size_t(count), AseVertex{0, 0, 0});
    int depth = reader_.Depth(), read = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_VERTEX")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("vertex number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_VERTEX " + std::to_string(index) + " is outside *MESH_NUMVERTEX " + std::to_string(count));
        // asa05 (section 1.4): Max is Z up, Direct3D is Y up: read x, z, y.
        AseVertex& v = mesh.vertices[size_t(index)];
        v.x = values.Float("x");
        v.z = values.Float("y");
        v.y = values.Float("z");
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_VERTEX_LIST has " + std::to_string(read) + " vertices, but *MESH_NUMVERTEX says " +
                     std::to_string(count));
}

// *MESH_FACE i: A: a B: b C: c AB: .. (the edge flags are not read; asa31 reads *MESH_MTLID, asa34 *MESH_SMOOTHING)
void AseParser::ReadFaceList(AseMesh& mesh, int count, int numVertex) {
    mesh.faces.assign(size_t(count), AseFace{0, 0, 0});
    mesh.faceMtlIds.assign(size_t(count), 0);  // asa31
    mesh.faceSmoothing.assign(size_t(count), 0);  // asa34
    int depth = reader_.Depth(), read = 0;
    std::string line;
    while (NextInBlock(reader_, depth, line)) {
        if (!KeyIs(line, "*MESH_FACE")) {
            SkipBlockIfOpened(reader_, line);
            continue;
        }
        ValueScanner values(reader_, line);
        int index = values.Int("face number");
        if (index < 0 || index >= count)
            reader_.Fail("*MESH_FACE " + std::to_string(index) + " is outside *MESH_NUMFACES " + std::to_string(count));
        AseFace& f = mesh.faces[size_t(index)];
        // asa05 (section 1.4): swapping y and z mirrors the model, which turns every
        // triangle over; reading the corners a, c, b turns it back.
        values.Expect("A");
        f.a = VertexIndex(values, "A", index, numVertex);
        values.Expect("B");
        f.c = VertexIndex(values, "B", index, numVertex);
        values.Expect("C");
        f.b = VertexIndex(values, "C", index, numVertex);
        mesh.faceMtlIds[size_t(index)] = FaceMtlId(line, index);  // asa31: ase_submaterial.cpp
        mesh.faceSmoothing[size_t(index)] = FaceSmoothing(line, index);  // asa34: ase_normals.cpp
        ++read;
    }
    if (read != count)
        reader_.Fail("*MESH_FACE_LIST has " + std::to_string(read) + " faces, but *MESH_NUMFACES says " +
                     std::to_string(count));
}

int AseParser::VertexIndex(ValueScanner& values, const char* corner, int face, int numVertex) {
    int v = values.Int(corner);
    if (v < 0 || v >= numVertex)
        reader_.Fail("*MESH_FACE " + std::to_string(face) + " uses vertex " + std::to_string(v) + ", but the mesh has " +
                     std::to_string(std::max(numVertex, 0)) + " vertices");
    return v;
}


}  // namespace ase
