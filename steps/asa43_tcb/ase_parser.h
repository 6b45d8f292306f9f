// ase_parser.h - asa03 (section 1.3): the parser, one reader of a block a method. Each
// lesson that reads a new block adds its methods here and a file that defines them.
// Internal to the step: the rest of the program calls LoadAse... (ase_data.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ase_data.h"
#include "ase_reader.h"

namespace ase {

// Block helpers (ase_parser.cpp).
bool NextInBlock(LineReader& reader, int depth, std::string& line);
void SkipBlockIfOpened(LineReader& reader, const std::string& line);
bool OpensBlock(LineReader& reader, const std::string& line, const char* key);
int ReadCount(LineReader& reader, const std::string& line, const char* what, std::uintmax_t fileSize);
// asa31: where `key` starts in a line that holds several "*KEY values" (a face line), or npos.
size_t FindKey(std::string_view line, std::string_view key);

class AseParser {
public:
    explicit AseParser(const std::string& path);
    AseFile Parse();

private:
    // ase_mesh.cpp (asa03)
    int ReadGeomObject(AseFile& file, AseMesh& mesh);
    void ReadMesh(AseMesh& mesh);
    void ReadVertexList(AseMesh& mesh, int count);
    void ReadFaceList(AseMesh& mesh, int count, int numVertex);
    int VertexIndex(ValueScanner& values, const char* corner, int face, int numVertex);
    // ase_material.cpp (asa13)
    void ReadMaterialList(std::vector<AseMaterial>& materials);
    void ReadMaterial(AseMaterial& material, int nesting);
    void ReadDiffuseMap(AseMaterial& material);
    void ReadTexVertexList(AseMesh& mesh, int count);
    void ReadTexFaceList(AseMesh& mesh, int count, int numTVertex);
    int TexVertexIndex(ValueScanner& values, int face, int numTVertex);
    // ase_submaterial.cpp (asa31, asa32)
    bool ReadMaterialValue(AseMaterial& material, const std::string& line, int nesting);
    void CheckSubmaterials(const AseMaterial& material);
    bool ReadMapPlacement(AseMaterial& material, const std::string& line);
    int FaceMtlId(const std::string& line, int face);
    bool ReadMeshColors(AseMesh& mesh, const std::string& line, int numFaces, int& numCVertex, int& numCVFaces);
    void ReadColorVertexList(AseMesh& mesh, int count);
    void ReadColorFaceList(AseMesh& mesh, int count, int numCVertex);
    // ase_normals.cpp (asa33, asa34)
    unsigned FaceSmoothing(const std::string& line, int face);
    void ReadNormals(AseMesh& mesh, int numFaces, int numVertex);
    // ase_light.cpp (asa35)
    bool ReadLightLine(AseFile& file, int node, const std::string& line);
    void ReadLightSettings(AseLight& light);
    // ase_node.cpp (asa21)
    glm::mat4 ReadNodeTm(std::string* name);
    // ase_hierarchy.cpp (asa22)
    static bool IsOtherNode(const std::string& line);
    int NewNode(AseFile& file, std::string kind);
    bool ReadNodeLine(AseFile& file, int node, int& nodeTms, const std::string& line);
    void ReadOtherNode(AseFile& file, std::string kind);
    void ResolveParents(AseFile& file);
    void ToLocalSpace(AseFile& file);
    // ase_scene.cpp (asa23)
    void ReadScene(AseScene& scene);
    std::string SceneKey(const std::string& line);  // asa41
    // ase_track.cpp (asa24)
    AseTrack ReadTmAnimation(std::string& name);
    int ReadTick(ValueScanner& values, int previous, bool first);
    glm::vec3 ReadVector(ValueScanner& values);
    glm::quat ReadAxisAngle(ValueScanner& values);
    void ReadPositionTrack(std::vector<AsePosKey>& keys);
    void ReadRotationTrack(std::vector<AseRotKey>& keys);
    void ReadScaleTrack(std::vector<AseScaleKey>& keys);
    // ase_keys.cpp (asa42)
    void ReadKeyLines(const char* key, const std::function<void(int, ValueScanner&)>& read);
    AseKeyShape<glm::vec3> ReadShape(ValueScanner& values, KeyKind kind);
    AseTcb ReadTcb(ValueScanner& values);  // asa43
    bool ReadKeyedChannel(AseTrack& track, const std::string& line);
    void ReadFloatKey(AseFloatTrack& track, int tick, ValueScanner& values);
    void ReadFloatTrack(AseFloatTrack& track);  // from the line after its block's '{'

    LineReader reader_;
    std::uintmax_t fileSize_ = 0;
};

}  // namespace ase
