#include "ase_model.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>

#include "ase_reader.h"

namespace ase {
namespace {

// Reads the next line of the block whose '{' made the reader's depth `depth`;
// false once the block's closing "}" has been read.
bool NextInBlock(LineReader& reader, int depth, std::string& line) {
    return reader.ReadLine(line) && reader.Depth() >= depth;
}

// The line just read opened a block nobody here reads: skip to its "}".
void SkipBlockIfOpened(LineReader& reader, const std::string& line) {
    if (line.empty() || line.back() != '{') return;
    int depth = reader.Depth();
    std::string inner;
    while (NextInBlock(reader, depth, inner)) {
    }
}

// A key that names a block must open it ('{' at the end of its line): its reader
// would otherwise take the closing "}" of the enclosing block, and the lines after
// it, for its own.
bool OpensBlock(LineReader& reader, const std::string& line, const char* key) {
    if (!KeyIs(line, key)) return false;
    if (line.back() != '{') reader.Fail(std::string(key) + " does not open a block (no '{' at the end of its line)");
    return true;
}

// A count read from the file sizes an array: refuse one the file cannot hold
// (every entry needs a line of at least a few bytes), so a broken count cannot
// make us allocate gigabytes.
int ReadCount(LineReader& reader, const std::string& line, const char* what, std::uintmax_t fileSize) {
    ValueScanner values(reader, line);
    int count = values.Int(what);
    if (count < 0) reader.Fail(std::string(KeyOf(line)) + " " + std::to_string(count) + " is negative");
    if (std::uintmax_t(count) > fileSize / 8)
        reader.Fail(std::string(KeyOf(line)) + " " + std::to_string(count) + " is more than a file of " +
                    std::to_string(fileSize) + " bytes can hold");
    return count;
}

class MeshParser {
public:
    explicit MeshParser(const std::string& path) : reader_(path) {
        std::error_code ec;
        fileSize_ = std::filesystem::file_size(path, ec);
    }

    AseMesh Parse() {
        AseMesh mesh;
        std::string line;
        while (reader_.ReadLine(line)) {
            if (OpensBlock(reader_, line, "*GEOMOBJECT")) {
                ReadGeomObject(mesh);
                return mesh;
            }
            SkipBlockIfOpened(reader_, line);
        }
        reader_.Fail("the file has no *GEOMOBJECT");
    }

private:
    void ReadGeomObject(AseMesh& mesh) {
        int depth = reader_.Depth();
        bool haveMesh = false;
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*NODE_NAME")) {
                mesh.nodeName = ValueScanner(reader_, line).Quoted("node name");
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
    }

    void ReadMesh(AseMesh& mesh) {
        int depth = reader_.Depth();
        int numVertex = -1, numFaces = -1;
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
    void ReadVertexList(AseMesh& mesh, int count) {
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
            // Lesson 1.5: Max is Z up, Direct3D is Y up: read x, z, y.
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

    // *MESH_FACE i: A: a B: b C: c AB: .. (the edge flags, smoothing group and material id are not read yet)
    void ReadFaceList(AseMesh& mesh, int count, int numVertex) {
        mesh.faces.assign(size_t(count), AseFace{0, 0, 0});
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
            // Lesson 1.5: swapping y and z mirrors the model, which turns every
            // triangle over; reading the corners a, c, b turns it back.
            values.Expect("A");
            f.a = VertexIndex(values, "A", index, numVertex);
            values.Expect("B");
            f.c = VertexIndex(values, "B", index, numVertex);
            values.Expect("C");
            f.b = VertexIndex(values, "C", index, numVertex);
            ++read;
        }
        if (read != count)
            reader_.Fail("*MESH_FACE_LIST has " + std::to_string(read) + " faces, but *MESH_NUMFACES says " +
                         std::to_string(count));
    }

    int VertexIndex(ValueScanner& values, const char* corner, int face, int numVertex) {
        int v = values.Int(corner);
        if (v < 0 || v >= numVertex)
            reader_.Fail("*MESH_FACE " + std::to_string(face) + " uses vertex " + std::to_string(v) + ", but the mesh has " +
                         std::to_string(std::max(numVertex, 0)) + " vertices");
        return v;
    }

    LineReader reader_;
    std::uintmax_t fileSize_ = 0;
};

}  // namespace

AseMesh LoadAseMesh(const std::string& path) { return MeshParser(path).Parse(); }

// --- Lesson 1.6: the model object ---------------------------------------------

namespace {
const glm::vec3 kModelColor(0.89f, 0.72f, 0.36f);
}

void AseModel::Create(const std::string& path) {
    mesh_ = LoadAseMesh(path);

    std::vector<RenderVertex> vertices;
    glm::vec3 boxMin(1e30f), boxMax(-1e30f);
    for (const AseVertex& v : mesh_.vertices) {
        glm::vec3 p(v.x, v.y, v.z);  // already Y up: the parser swapped y and z
        vertices.push_back({p});
        boxMin = glm::min(boxMin, p);
        boxMax = glm::max(boxMax, p);
    }
    std::vector<std::uint32_t> indices;
    for (const AseFace& f : mesh_.faces) indices.insert(indices.end(), {std::uint32_t(f.a), std::uint32_t(f.b), std::uint32_t(f.c)});
    gpuMesh_.Upload(vertices, indices);
    if (!vertices.empty()) {
        boundsMin_ = boxMin;
        boundsMax_ = boxMax;
    }
}

void AseModel::Destroy() { gpuMesh_ = GpuMesh(); }

void AseModel::FrameMove(double /*seconds*/) {}  // a static mesh: nothing moves yet

void AseModel::Render(Renderer& renderer) { renderer.DrawMesh(gpuMesh_, glm::mat4(1.0f), kModelColor); }

std::unique_ptr<IModel> CreateModel(const std::string& path) {
    auto model = std::make_unique<AseModel>();
    model->Create(path);
    return model;
}

}  // namespace ase
