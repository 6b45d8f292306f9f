// normals.h - asa33 (section 3.3): the normal of every face corner, from the file's *MESH_NORMALS
// or, where it has none, from the smoothing groups (asa34); the render arrays that carry them.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "ase_data.h"
#include "renderer.h"

namespace ase {

// The outward normal of face i (its corners a, b, c as stored), unit length; (0, 1, 0) for a
// face of no area.
glm::vec3 FaceNormal(const AseMesh& mesh, std::size_t face);

// Three a face, in the node's local space: at each corner, the normals of the faces around that
// vertex which share a smoothing group with the face, each weighted by the face's angle at the
// vertex, added and made unit length. A face in no group keeps its own normal.
std::vector<glm::vec3> SmoothingNormals(const AseMesh& mesh);

// The normals to shade with: the file's, else the smoothing groups'.
std::vector<glm::vec3> CornerNormals(const AseMesh& mesh);

// How far the file's corner normals are from the computed ones, in degrees.
struct NormalAgreement {
    std::size_t corners = 0;   // compared: corners of faces in a smoothing group
    double largest = 0;        // the largest angle among them
    double mean = 0;
    std::size_t flatCorners = 0;  // corners of faces in no group
    double largestFlat = 0;       // the largest angle there (the file smooths them anyway?)
};
// Both are in the node's local space.
NormalAgreement CompareNormals(const AseMesh& mesh);

// One render vertex for each different (position, texture vertex, colour vertex, normal) of a
// face corner; indices three per face, in face order (as asa32's arrays, which material_draw groups).
void BuildLitArrays(const AseMesh& mesh, const std::vector<glm::vec3>& normals, std::vector<RenderVertex>& vertices,
                    std::vector<std::uint32_t>& indices);

}  // namespace ase
