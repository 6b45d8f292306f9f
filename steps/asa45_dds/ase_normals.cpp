// ase_normals.cpp - asa33 (section 3.3): what shading needs from the mesh: its *MESH_NORMALS,
// where the file has them; asa34 (section 3.4): each face's smoothing groups.
#include "ase_parser.h"

#include <string_view>
#include <vector>

#include "common/error.h"

namespace ase {

// "*MESH_FACE 3: A: .. *MESH_SMOOTHING 1,3 *MESH_MTLID 2": the groups, one bit each (group g is
// bit g - 1); 0 when the list is empty or missing. Max has 32 groups.
unsigned AseParser::FaceSmoothing(const std::string& line, int face) {
    size_t at = FindKey(line, "*MESH_SMOOTHING");
    if (at == std::string::npos) return 0;
    std::string_view rest = std::string_view(line).substr(at + std::string_view("*MESH_SMOOTHING").size());
    rest = rest.substr(0, rest.find('*'));  // up to the next key (*MESH_MTLID)
    unsigned mask = 0;
    int group = -1;
    auto finish = [&]() {
        if (group < 0) return;
        if (group > 32)
            reader_.Fail("*MESH_FACE " + std::to_string(face) + " has smoothing group " + std::to_string(group) +
                         ", but Max has groups 1 to 32");
        if (group > 0) mask |= 1u << (group - 1);  // some exporters write 0 for none
        group = -1;
    };
    for (char c : rest) {
        if (c >= '0' && c <= '9') {
            group = (group < 0 ? 0 : group) * 10 + (c - '0');
            if (group > 1000) group = 1000;  // clearly out of range; no overflow
        } else if (c == ',' || c == ' ' || c == '\t') {
            finish();
        } else {
            reader_.Fail("*MESH_FACE " + std::to_string(face) + ": *MESH_SMOOTHING wants group numbers, found '" +
                         std::string(1, c) + "'");
        }
    }
    finish();
    return mask;
}

// *MESH_NORMALS { *MESH_FACENORMAL f x y z, then *MESH_VERTEXNORMAL v x y z for its corners A, B, C }.
// A normal is a direction in the same space as the positions, so it is read x, z, y like them; and
// the corners are stored a, c, b like the face's (asa05), so that corner k of the face and of its
// normals is the same vertex.
void AseParser::ReadNormals(AseMesh& mesh, int numFaces, int numVertex) {
    mesh.faceNormals.assign(size_t(numFaces), glm::vec3(0.0f));
    mesh.cornerNormals.assign(size_t(numFaces) * 3, glm::vec3(0.0f));
    std::vector<bool> given(size_t(numFaces), false);  // each face's normals once
    int depth = reader_.Depth(), face = -1, corner = 3, read = 0, faceLine = 0, bareLine = 0;
    std::string line;
    auto checkCorners = [&]() {  // the face before has its three corners
        if (face >= 0 && corner == 0 && bareLine == 0) bareLine = faceLine;  // asa41: or none
        if (face >= 0 && corner != 3 && corner != 0)
            reader_.Fail("*MESH_FACENORMAL " + std::to_string(face) + " has " + std::to_string(corner) +
                         " *MESH_VERTEXNORMAL lines, not 3");
    };
    auto vector = [&](ValueScanner& values) {
        glm::vec3 n;
        n.x = values.Float("x");
        n.z = values.Float("y");
        n.y = values.Float("z");
        return n;
    };
    while (NextInBlock(reader_, depth, line)) {
        if (KeyIs(line, "*MESH_FACENORMAL")) {
            checkCorners();
            ValueScanner values(reader_, line);
            face = values.Int("face number");
            if (face < 0 || face >= numFaces)
                reader_.Fail("*MESH_FACENORMAL " + std::to_string(face) + " is outside *MESH_NUMFACES " + std::to_string(numFaces));
            if (given[size_t(face)]) reader_.Fail("*MESH_FACENORMAL " + std::to_string(face) + " is given a second time");
            given[size_t(face)] = true;
            mesh.faceNormals[size_t(face)] = vector(values);
            corner = 0;
            faceLine = reader_.Line();
            ++read;
        } else if (KeyIs(line, "*MESH_VERTEXNORMAL")) {
            if (face < 0 || corner >= 3) reader_.Fail("*MESH_VERTEXNORMAL is not one of a face's three");
            ValueScanner values(reader_, line);
            int v = values.Int("vertex number");
            if (v < 0 || v >= numVertex)
                reader_.Fail("*MESH_VERTEXNORMAL " + std::to_string(v) + " is outside *MESH_NUMVERTEX " + std::to_string(numVertex));
            static const int kStored[3] = {0, 2, 1};  // the file's A, B, C are our a, c, b
            mesh.cornerNormals[size_t(face) * 3 + size_t(kStored[corner])] = vector(values);
            ++corner;
        } else {
            SkipBlockIfOpened(reader_, line);
        }
    }
    checkCorners();
    if (read != numFaces)
        reader_.Fail("*MESH_NORMALS has " + std::to_string(read) + " face normals, but *MESH_NUMFACES says " +
                     std::to_string(numFaces));
    // asa41 (section 4.1): Q3Map2 writes each *MESH_FACENORMAL with no *MESH_VERTEXNORMAL lines.
    // Without the corners' normals the file's are of no use: shade with the smoothing groups' (asa34).
    if (bareLine > 0) {
        Warn(reader_.Path(), bareLine, "*MESH_FACENORMAL of \"" + mesh.nodeName +
                                           "\" has no *MESH_VERTEXNORMAL lines; its normals come from the smoothing groups");
        mesh.faceNormals.clear();
        mesh.cornerNormals.clear();
    }
}

}  // namespace ase
