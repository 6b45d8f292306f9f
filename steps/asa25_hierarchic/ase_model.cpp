#include "ase_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <iterator>
#include <map>
#include <unordered_map>
#include <utility>

#include "animation.h"
#include "ase_reader.h"
#include "common/error.h"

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

    AseFile Parse() {
        // Lesson 2.1: the file does not say how many *GEOMOBJECTs it holds.
        // Count them in a first pass over the top-level blocks (a line that opens
        // one: a "*GEOMOBJECT" line inside another block is not one)...
        int count = 0;
        std::string line;
        while (reader_.ReadLine(line))
            if (reader_.Depth() == 1 && KeyIs(line, "*GEOMOBJECT") && line.back() == '{') ++count;
        if (count == 0) reader_.Fail("the file has no *GEOMOBJECT");

        // ...then rewind, allocate them all, and parse each in a second pass.
        reader_.Rewind();
        AseFile file;
        file.geometries.resize(size_t(count));
        size_t next = 0;
        std::vector<int> materialRefLines(size_t(count), 0);
        while (reader_.ReadLine(line)) {
            if (reader_.Depth() == 1 && KeyIs(line, "*GEOMOBJECT")) {
                int node = NewNode(file, "GEOMOBJECT");
                file.nodes[size_t(node)].geometry = int(next);
                file.geometries[next].node = node;
                materialRefLines[next] = ReadGeomObject(file, file.geometries[next]);
                ++next;
            } else if (reader_.Depth() == 1 && IsOtherNode(line)) {
                ReadOtherNode(file, std::string(KeyOf(line).substr(1)));
            } else if (reader_.Depth() == 1 && KeyIs(line, "*SCENE")) {
                ReadScene(file.scene);
            } else if (reader_.Depth() == 1 && KeyIs(line, "*MATERIAL_LIST")) {
                ReadMaterialList(file.materials);
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
        // Lesson 2.3: a *MATERIAL_REF must name a material of the list.
        for (size_t i = 0; i < file.geometries.size(); ++i) {
            int ref = file.geometries[i].materialRef;
            if (ref >= int(file.materials.size()))
                throw InputError(reader_.Path(), materialRefLines[i],
                                 "*MATERIAL_REF " + std::to_string(ref) + " is beyond the " +
                                     std::to_string(file.materials.size()) + " materials of *MATERIAL_LIST");
        }
        ResolveParents(file);
        ToLocalSpace(file);
        return file;
    }

private:
    // --- Lesson 3.2: nodes and their hierarchy -------------------------------

    static bool IsOtherNode(const std::string& line) {
        return KeyIs(line, "*HELPEROBJECT") || KeyIs(line, "*CAMERAOBJECT") || KeyIs(line, "*LIGHTOBJECT") ||
               KeyIs(line, "*SHAPEOBJECT");
    }

    int NewNode(AseFile& file, std::string kind) {
        file.nodes.emplace_back();
        file.nodes.back().kind = std::move(kind);
        file.nodes.back().line = reader_.Line();
        return int(file.nodes.size()) - 1;
    }

    // The lines every node kind has: *NODE_NAME, *NODE_PARENT, *NODE_TM. A second
    // *NODE_TM (cameras, lights) is the target's: a node of its own. True if handled.
    bool ReadNodeLine(AseFile& file, int node, int& nodeTms, const std::string& line) {
        if (KeyIs(line, "*NODE_NAME")) {
            file.nodes[size_t(node)].name = ValueScanner(reader_, line).Quoted("node name");
        } else if (KeyIs(line, "*NODE_PARENT")) {
            file.nodes[size_t(node)].parentName = ValueScanner(reader_, line).Quoted("parent name");
        } else if (OpensBlock(reader_, line, "*NODE_TM") && nodeTms++ == 0) {
            file.nodes[size_t(node)].tmWorld = ReadNodeTm(nullptr);
        } else if (OpensBlock(reader_, line, "*NODE_TM")) {
            int target = NewNode(file, "TARGET");
            std::string name = file.nodes[size_t(node)].name + ".Target";
            file.nodes[size_t(target)].tmWorld = ReadNodeTm(&name);
            file.nodes[size_t(target)].name = name;
        } else if (OpensBlock(reader_, line, "*TM_ANIMATION")) {
            // Lesson 3.4: the block names its node: the object's, or (the second
            // block of a camera or light) its target's, the node made last.
            std::string name;
            AseTrack track = ReadTmAnimation(name);
            AseNode& last = file.nodes.back();
            (last.kind == "TARGET" && name == last.name ? last : file.nodes[size_t(node)]).track = std::move(track);
        } else if (KeyIs(line, "*CONTROL_POS_TRACK") || KeyIs(line, "*CONTROL_ROT_TRACK") ||
                   KeyIs(line, "*CONTROL_SCALE_TRACK")) {
            reader_.Fail(std::string(KeyOf(line)) + " outside a *TM_ANIMATION block");
        } else {
            return false;
        }
        return true;
    }

    // --- Lesson 3.4: tracks ------------------------------------------------------

    // *TM_ANIMATION { *NODE_NAME "name"  *CONTROL_POS_TRACK {..}  *CONTROL_ROT_TRACK {..}  *CONTROL_SCALE_TRACK {..} }
    AseTrack ReadTmAnimation(std::string& name) {
        AseTrack track;
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*NODE_NAME")) name = ValueScanner(reader_, line).Quoted("node name");
            else if (OpensBlock(reader_, line, "*CONTROL_POS_TRACK")) ReadPositionTrack(track.position);
            else if (OpensBlock(reader_, line, "*CONTROL_ROT_TRACK")) ReadRotationTrack(track.rotation);
            else if (OpensBlock(reader_, line, "*CONTROL_SCALE_TRACK")) ReadScaleTrack(track.scale);
            else if (!line.empty() && line.back() == '{' && KeyOf(line).substr(0, 9) == "*CONTROL_") {
                // Key-framed controllers (TCB, Bezier, linear) are not this lesson's:
                // the exporter writes sampled tracks unless told otherwise.
                std::fprintf(stderr, "%s:%d: warning: %s is not read (only sampled tracks are); \"%s\" keeps the static value for it\n",
                             reader_.Path().c_str(), reader_.Line(), std::string(KeyOf(line)).c_str(), name.c_str());
                SkipBlockIfOpened(reader_, line);
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
        return track;
    }

    // Every sample line starts with its tick, and the ticks must not go back.
    int ReadTick(ValueScanner& values, int previous, bool first) {
        int tick = values.Int("tick");
        if (!first && tick < previous)
            reader_.Fail("tick " + std::to_string(tick) + " comes before the previous sample's tick " + std::to_string(previous));
        return tick;
    }

    // Max's x, y, z as Direct3D's x, z, y, like the vertices (lesson 1.5).
    glm::vec3 ReadVector(ValueScanner& values) {
        float x = values.Float("x"), y = values.Float("y"), z = values.Float("z");
        return glm::vec3(x, z, y);
    }

    // An axis and angle as a quaternion. In Max's axes the rotation is
    // angleAxis(-angle, axis) (Max's angle is left-handed); the y/z swap reverses it
    // once more, so in Direct3D's axes it is angleAxis(angle, (x, z, y)). A zero
    // axis (Max writes 0 0 0 0 for "no change") is no rotation.
    glm::quat ReadAxisAngle(ValueScanner& values) {
        glm::vec3 axis = ReadVector(values);
        float angle = values.Float("angle");
        if (glm::length(axis) < 1e-6f) return glm::quat(1, 0, 0, 0);
        return glm::angleAxis(angle, glm::normalize(axis));
    }

    // *CONTROL_POS_SAMPLE tick x y z: where the node is in its parent at that tick.
    void ReadPositionTrack(std::vector<AsePosKey>& keys) {
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (!KeyIs(line, "*CONTROL_POS_SAMPLE")) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
            keys.push_back({tick, ReadVector(values)});
        }
    }

    // *CONTROL_ROT_SAMPLE tick ax ay az angle: the rotation since the previous sample.
    // As the lesson does, each delta is turned into a quaternion and accumulated
    // from identity: "previous, then delta" (D3DXQuaternionMultiply(&r, &prev, &delta)),
    // which with GLM's column vectors is delta * previous.
    void ReadRotationTrack(std::vector<AseRotKey>& keys) {
        int depth = reader_.Depth();
        std::string line;
        glm::quat accumulated(1, 0, 0, 0);
        while (NextInBlock(reader_, depth, line)) {
            if (!KeyIs(line, "*CONTROL_ROT_SAMPLE")) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
            accumulated = glm::normalize(ReadAxisAngle(values) * accumulated);
            keys.push_back({tick, accumulated});
        }
    }

    // *CONTROL_SCALE_SAMPLE tick sx sy sz ax ay az angle: scale factors along the
    // axes the axis and angle turn to (most exports write 0 0 0 0: the node's own).
    void ReadScaleTrack(std::vector<AseScaleKey>& keys) {
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (!KeyIs(line, "*CONTROL_SCALE_SAMPLE")) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int tick = ReadTick(values, keys.empty() ? 0 : keys.back().tick, keys.empty());
            glm::vec3 scale = ReadVector(values);
            keys.push_back({tick, scale, ReadAxisAngle(values)});
        }
    }

    // *HELPEROBJECT, *CAMERAOBJECT, ...: a node without a mesh.
    void ReadOtherNode(AseFile& file, std::string kind) {
        int node = NewNode(file, std::move(kind)), nodeTms = 0, depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line))
            if (!ReadNodeLine(file, node, nodeTms, line)) SkipBlockIfOpened(reader_, line);
    }

    // *NODE_PARENT names the parent. Nodes are written parents first, so the
    // parent is the nearest node of that name written BEFORE this one (names can
    // repeat). A parent that is not there (a partial export, a node naming itself
    // or a later node) leaves the node at the root, with a warning. Looking only
    // backwards also means the hierarchy can have no cycle.
    void ResolveParents(AseFile& file) {
        std::unordered_map<std::string, int> latest;  // name -> the last node of that name so far
        for (size_t i = 0; i < file.nodes.size(); ++i) {
            AseNode& node = file.nodes[i];
            if (!node.parentName.empty()) {
                auto found = latest.find(node.parentName);
                if (found != latest.end()) {
                    node.parent = found->second;
                } else {
                    std::fprintf(stderr, "%s:%d: warning: *NODE_PARENT \"%s\" of \"%s\" is no node written before it; "
                                 "\"%s\" stays at the root\n", reader_.Path().c_str(), node.line,
                                 node.parentName.c_str(), node.name.c_str(), node.name.c_str());
                }
            }
            latest[node.name] = int(i);
        }
    }

    // local = inverse(parent's world) * world; the vertices, which Max wrote in
    // world space, move into their node's local space: v_local = inverse(world) * v_world.
    void ToLocalSpace(AseFile& file) {
        for (AseNode& node : file.nodes) {
            if (std::abs(glm::determinant(node.tmWorld)) < 1e-12f)
                throw InputError(reader_.Path(), node.line, "the *NODE_TM of \"" + node.name + "\" cannot be inverted (a zero scale?)");
            glm::mat4 parentWorld = node.parent >= 0 ? file.nodes[size_t(node.parent)].tmWorld : glm::mat4(1.0f);
            node.tmLocal = glm::inverse(parentWorld) * node.tmWorld;
        }
        for (AseMesh& mesh : file.geometries) {
            mesh.worldVertices = mesh.vertices;
            glm::mat4 toLocal = glm::inverse(file.nodes[size_t(mesh.node)].tmWorld);
            for (AseVertex& v : mesh.vertices) {
                glm::vec4 local = toLocal * glm::vec4(v.x, v.y, v.z, 1.0f);
                v = AseVertex{local.x, local.y, local.z};
            }
        }
    }

    // Lesson 3.3: *SCENE { *SCENE_FIRSTFRAME  *SCENE_LASTFRAME  *SCENE_FRAMESPEED  *SCENE_TICKSPERFRAME }
    void ReadScene(AseScene& scene) {
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*SCENE_FIRSTFRAME")) {
                scene.firstFrame = ValueScanner(reader_, line).Int("first frame");
            } else if (KeyIs(line, "*SCENE_LASTFRAME")) {
                scene.lastFrame = ValueScanner(reader_, line).Int("last frame");
            } else if (KeyIs(line, "*SCENE_FRAMESPEED")) {
                scene.frameSpeed = ValueScanner(reader_, line).Int("frames a second");
                if (scene.frameSpeed <= 0) reader_.Fail("*SCENE_FRAMESPEED must be at least 1 frame a second");
            } else if (KeyIs(line, "*SCENE_TICKSPERFRAME")) {
                scene.ticksPerFrame = ValueScanner(reader_, line).Int("ticks a frame");
                if (scene.ticksPerFrame <= 0) reader_.Fail("*SCENE_TICKSPERFRAME must be at least 1 tick a frame");
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
        if (scene.lastFrame < scene.firstFrame)  // at the block's "}": the two may come in any order
            reader_.Fail("*SCENE_LASTFRAME " + std::to_string(scene.lastFrame) + " comes before *SCENE_FIRSTFRAME " +
                         std::to_string(scene.firstFrame));
    }

    // Lesson 2.3: *MATERIAL_LIST { *MATERIAL_COUNT n  *MATERIAL i { ... } ... }
    void ReadMaterialList(std::vector<AseMaterial>& materials) {
        int depth = reader_.Depth(), count = -1;
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*MATERIAL_COUNT")) {
                count = ReadCount(reader_, line, "material count", fileSize_);
                materials.assign(size_t(count), AseMaterial());
            } else if (OpensBlock(reader_, line, "*MATERIAL")) {
                int index = ValueScanner(reader_, line).Int("material number");
                if (index < 0 || index >= count)
                    reader_.Fail("*MATERIAL " + std::to_string(index) + " is outside *MATERIAL_COUNT " + std::to_string(count));
                ReadMaterial(materials[size_t(index)], 0);
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
    }

    // The inside of a *MATERIAL or *SUBMATERIAL block.
    void ReadMaterial(AseMaterial& material, int nesting) {
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*MATERIAL_NAME")) {
                material.name = ValueScanner(reader_, line).Quoted("material name");
            } else if (KeyIs(line, "*MATERIAL_DIFFUSE")) {
                ValueScanner values(reader_, line);
                for (float& c : material.diffuse) c = values.Float("colour");
            } else if (OpensBlock(reader_, line, "*MAP_DIFFUSE")) {
                ReadDiffuseMap(material);
            } else if (OpensBlock(reader_, line, "*SUBMATERIAL") && nesting < 4) {  // real files nest one level
                material.submaterials.emplace_back();
                ReadMaterial(material.submaterials.back(), nesting + 1);
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
    }

    // *MAP_DIFFUSE { ... *BITMAP "path" ... }
    void ReadDiffuseMap(AseMaterial& material) {
        int depth = reader_.Depth();
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (KeyIs(line, "*BITMAP")) {
                material.bitmap = ValueScanner(reader_, line).Quoted("bitmap path");
                material.bitmapLine = reader_.Line();
            } else {
                SkipBlockIfOpened(reader_, line);
            }
        }
    }

    // Lesson 3.1: *NODE_TM { *TM_ROW0 .. *TM_ROW3 }. The rows are those of a
    // row-vector matrix like a D3DXMATRIX: rows 0-2 are the node's x, y, z axes,
    // row 3 its position. (D3DX row i is GLM column i: the same 16 floats.)
    glm::mat4 ReadNodeTm(std::string* name) {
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

    // Returns the line of the object's *MATERIAL_REF (0 for none).
    int ReadGeomObject(AseFile& file, AseMesh& mesh) {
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

    void ReadMesh(AseMesh& mesh) {
        int depth = reader_.Depth();
        int numVertex = -1, numFaces = -1, numTVertex = -1, numTVFaces = -1;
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

    // Lesson 2.3: *MESH_TVERT i u v w, stored as u, 1 - v (Max's v runs up the
    // image, Direct3D's down; w is not used).
    void ReadTexVertexList(AseMesh& mesh, int count) {
        mesh.tvertices.assign(size_t(count), AseTexVertex{0, 0});
        int depth = reader_.Depth(), read = 0;
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (!KeyIs(line, "*MESH_TVERT")) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int index = values.Int("texture vertex number");
            if (index < 0 || index >= count)
                reader_.Fail("*MESH_TVERT " + std::to_string(index) + " is outside *MESH_NUMTVERTEX " + std::to_string(count));
            AseTexVertex& t = mesh.tvertices[size_t(index)];
            t.u = values.Float("u");
            t.v = 1.0f - values.Float("v");
            ++read;
        }
        if (read != count)
            reader_.Fail("*MESH_TVERTLIST has " + std::to_string(read) + " texture vertices, but *MESH_NUMTVERTEX says " +
                         std::to_string(count));
    }

    // Lesson 2.3: *MESH_TFACE i a b c, read a, c, b like the faces.
    void ReadTexFaceList(AseMesh& mesh, int count, int numTVertex) {
        mesh.tfaces.assign(size_t(count), AseFace{0, 0, 0});
        int depth = reader_.Depth(), read = 0;
        std::string line;
        while (NextInBlock(reader_, depth, line)) {
            if (!KeyIs(line, "*MESH_TFACE")) {
                SkipBlockIfOpened(reader_, line);
                continue;
            }
            ValueScanner values(reader_, line);
            int index = values.Int("texture face number");
            if (index < 0 || index >= count)
                reader_.Fail("*MESH_TFACE " + std::to_string(index) + " is outside *MESH_NUMTVFACES " + std::to_string(count));
            AseFace& f = mesh.tfaces[size_t(index)];
            f.a = TexVertexIndex(values, index, numTVertex);
            f.c = TexVertexIndex(values, index, numTVertex);
            f.b = TexVertexIndex(values, index, numTVertex);
            ++read;
        }
        if (read != count)
            reader_.Fail("*MESH_TFACELIST has " + std::to_string(read) + " texture faces, but *MESH_NUMTVFACES says " +
                         std::to_string(count));
    }

    int TexVertexIndex(ValueScanner& values, int face, int numTVertex) {
        int t = values.Int("texture vertex");
        if (t < 0 || t >= numTVertex)
            reader_.Fail("*MESH_TFACE " + std::to_string(face) + " uses texture vertex " + std::to_string(t) +
                         ", but the mesh has " + std::to_string(numTVertex) + " texture vertices");
        return t;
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

AseFile LoadAseFile(const std::string& path) { return MeshParser(path).Parse(); }

// --- Lesson 1.6: the model object ---------------------------------------------

namespace {
// Lesson 2.2: a part without its own *WIREFRAME_COLOR takes the next colour of this list.
const glm::vec3 kPartColors[] = {{0.89f, 0.72f, 0.36f}, {0.45f, 0.66f, 0.86f}, {0.80f, 0.42f, 0.38f},
                                 {0.52f, 0.76f, 0.47f}, {0.74f, 0.56f, 0.82f}, {0.90f, 0.85f, 0.55f},
                                 {0.45f, 0.78f, 0.74f}, {0.86f, 0.60f, 0.70f}};
}

namespace {
// Lesson 2.2: what the model is made of, one line a part (the first 30 of them).
void PrintParts(const AseFile& file) {
    size_t vertices = 0, faces = 0;
    for (const AseMesh& mesh : file.geometries) vertices += mesh.vertices.size(), faces += mesh.faces.size();
    std::printf("%zu geometries, %zu vertices, %zu faces\n", file.geometries.size(), vertices, faces);
    for (size_t i = 0; i < file.geometries.size() && i < 30; ++i) {
        const AseMesh& mesh = file.geometries[i];
        std::printf("  %3zu  %-24s %6zu vertices %6zu faces%s\n", i, mesh.nodeName.c_str(), mesh.vertices.size(),
                    mesh.faces.size(), mesh.hasWireColor ? "  (own colour)" : "");
    }
    if (file.geometries.size() > 30) std::printf("  ... and %zu more\n", file.geometries.size() - 30);
}


// Lesson 2.3: the arrays the GPU draws, for a mesh with texture coordinates.
// The render vertices follow the texture vertices: render vertex t gets texture
// vertex t's (u, v), and each T-face corner copies the position of the same
// corner of the face. Where two faces use one texture vertex with two different
// positions (a seam Max maps with one UV), copying would keep only the last one,
// so that corner gets a new render vertex of its own: the vertex is split.
size_t BuildTexturedArrays(const AseMesh& mesh, std::vector<RenderVertex>& vertices, std::vector<std::uint32_t>& indices) {
    auto position = [&](int p) { return glm::vec3(mesh.vertices[size_t(p)].x, mesh.vertices[size_t(p)].y, mesh.vertices[size_t(p)].z); };
    auto uv = [&](int t) { return glm::vec2(mesh.tvertices[size_t(t)].u, mesh.tvertices[size_t(t)].v); };
    vertices.assign(mesh.tvertices.size(), RenderVertex{});
    std::vector<int> positionOf(mesh.tvertices.size(), -1);  // which position each render vertex holds
    std::map<std::pair<int, int>, std::uint32_t> splits;    // (texture vertex, position) -> render vertex
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        const AseFace& face = mesh.faces[i];
        const AseFace& tface = mesh.tfaces[i];
        for (auto [t, p] : {std::pair(tface.a, face.a), std::pair(tface.b, face.b), std::pair(tface.c, face.c)}) {
            std::uint32_t index = std::uint32_t(t);
            if (positionOf[size_t(t)] < 0) {
                positionOf[size_t(t)] = p;
                vertices[size_t(t)] = {position(p), uv(t)};
            } else if (positionOf[size_t(t)] != p) {
                auto [it, added] = splits.try_emplace({t, p}, std::uint32_t(vertices.size()));
                if (added) vertices.push_back({position(p), uv(t)});
                index = it->second;
            }
            indices.push_back(index);
        }
    }
    return splits.size();
}

// The texture of each material: its *BITMAP found on this machine (or a checker
// when it is missing or broken, with a warning that says where we looked).
// A Multi/Sub-Object material is not this lesson's: it shows its first submaterial.
std::vector<Texture> LoadTextures(const AseFile& file, const std::string& path) {
    std::vector<Texture> textures(file.materials.size());
    for (size_t i = 0; i < file.materials.size(); ++i) {
        const AseMaterial& top = file.materials[i];
        const AseMaterial& material = top.submaterials.empty() ? top : top.submaterials.front();
        if (material.bitmap.empty()) continue;
        BitmapSearch search = FindBitmap(path, material.bitmap);
        std::string why;
        if (search.found.empty()) {
            why = "not found (looked for " + search.searched + ")";
        } else if (textures[i].Load(search.found, why)) {
            std::printf("bitmap \"%s\" is %s\n", material.bitmap.c_str(), search.found.c_str());
            continue;
        } else {
            why = "(found as " + search.found + ") cannot be used: " + why;
        }
        std::fprintf(stderr, "%s:%d: warning: bitmap \"%s\" %s; showing a checker instead\n", path.c_str(),
                     material.bitmapLine, material.bitmap.c_str(), why.c_str());
        textures[i].MakeChecker();
    }
    return textures;
}

}  // namespace

AseModel::AseModel() = default;
AseModel::~AseModel() { Destroy(); }

void AseModel::Create(const std::string& path) {
    file_ = LoadAseFile(path);
    animator_ = std::make_unique<Animator>(file_);
    animator_->Evaluate(file_, file_.scene.TickAt(0));
    PrintParts(file_);
    textures_ = LoadTextures(file_, path);

    // One vertex and index buffer a geometry, as the lesson keeps one a GEOMOBJECT.
    glm::vec3 boxMin(1e30f), boxMax(-1e30f);
    gpuMeshes_.clear();
    colors_.clear();
    size_t splitVertices = 0;
    for (const AseMesh& mesh : file_.geometries) {
        std::vector<RenderVertex> vertices;
        std::vector<std::uint32_t> indices;
        if (!mesh.tfaces.empty()) {
            splitVertices += BuildTexturedArrays(mesh, vertices, indices);
        } else {
            for (const AseVertex& v : mesh.vertices) vertices.push_back({glm::vec3(v.x, v.y, v.z)});
            for (const AseFace& f : mesh.faces) indices.insert(indices.end(), {std::uint32_t(f.a), std::uint32_t(f.b), std::uint32_t(f.c)});
        }
        const glm::mat4& world = file_.nodes[size_t(mesh.node)].tmWorld;  // the box is the world's
        for (const AseVertex& v : mesh.vertices) {
            glm::vec3 p(world * glm::vec4(v.x, v.y, v.z, 1.0f));
            boxMin = glm::min(boxMin, p);
            boxMax = glm::max(boxMax, p);
        }
        gpuMeshes_.emplace_back().Upload(vertices, indices);

        // The colour: the material's diffuse (its first submaterial's), else Max's object colour.
        glm::vec3 color = kPartColors[colors_.size() % std::size(kPartColors)];
        if (mesh.materialRef >= 0) {
            const AseMaterial& top = file_.materials[size_t(mesh.materialRef)];
            const AseMaterial& material = top.submaterials.empty() ? top : top.submaterials.front();
            color = glm::vec3(material.diffuse[0], material.diffuse[1], material.diffuse[2]);
        } else if (mesh.hasWireColor) {
            color = glm::vec3(mesh.wireColor[0], mesh.wireColor[1], mesh.wireColor[2]);
        }
        colors_.push_back(color);
    }
    if (splitVertices > 0)
        std::printf("%zu texture vertices were used with more than one position: split into vertices of their own\n",
                    splitVertices);
    // Lesson 3.5: a model that moves needs a box that holds all its poses, so the
    // camera sees all of it: each mesh's local box, posed at 16 times of the scene.
    const AseScene& scene = file_.scene;
    for (int i = 0; i <= 16; ++i) {
        double frame = scene.firstFrame + (double(scene.lastFrame) - scene.firstFrame) * i / 16.0;
        animator_->Evaluate(file_, frame * scene.ticksPerFrame);
        for (const AseMesh& mesh : file_.geometries) {
            if (mesh.vertices.empty()) continue;
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (const AseVertex& v : mesh.vertices) lo = glm::min(lo, glm::vec3(v.x, v.y, v.z)), hi = glm::max(hi, glm::vec3(v.x, v.y, v.z));
            for (int corner = 0; corner < 8; ++corner) {
                glm::vec3 c(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
                glm::vec3 p(animator_->Worlds()[size_t(mesh.node)] * glm::vec4(c, 1.0f));
                boxMin = glm::min(boxMin, p);
                boxMax = glm::max(boxMax, p);
            }
        }
    }
    animator_->Evaluate(file_, scene.TickAt(0));
    if (boxMin.x <= boxMax.x) {
        boundsMin_ = boxMin;
        boundsMax_ = boxMax;
    }
}

void AseModel::Destroy() {
    gpuMeshes_.clear();
    colors_.clear();
    textures_.clear();
}

// Lesson 3.3: the model keeps the scene's time, in ticks; lesson 3.5: and poses
// every node for it.
void AseModel::FrameMove(double seconds) {
    currentTick_ = file_.scene.TickAt(seconds);
    if (animator_) animator_->Evaluate(file_, currentTick_);
}

void AseModel::Render(Renderer& renderer) {
    for (size_t i = 0; i < gpuMeshes_.size(); ++i) {
        int ref = file_.geometries[i].materialRef;
        // Texture coordinates and a bitmap: textured; otherwise the flat colour.
        const Texture* texture = (ref >= 0 && !file_.geometries[i].tfaces.empty()) ? &textures_[size_t(ref)] : nullptr;
        // Lesson 3.2: the vertices are in local space: draw them with the node's world
        // matrix; lesson 3.5: the animated one.
        const glm::mat4& world = animator_->Worlds()[size_t(file_.geometries[i].node)];
        renderer.DrawMesh(gpuMeshes_[i], world, colors_[i], texture);
    }
}

std::unique_ptr<IModel> CreateModel(const std::string& path) {
    auto model = std::make_unique<AseModel>();
    model->Create(path);
    return model;
}

}  // namespace ase
